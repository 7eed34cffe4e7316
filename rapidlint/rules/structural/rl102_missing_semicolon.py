from rapidlint.rules.structural._syntax import SyntaxProblemRule, module
from rapidlint.syntax import problems as P


class MissingSemicolon(SyntaxProblemRule):
    """A statement or declaration without its closing `;`.

    ## What
    The statement ends at a line break but RAPID needs `;` after every statement and data declaration
    (compound statements end with their END keyword instead).

    ## Why
    Without the `;` the next line is read as part of the same statement and the module does not load.

    ## Example
    ```rapid
    MoveL pPick, v100, fine, tool0
    ```

    ## Fix
    Add `;` at the end of the statement.
    """

    code = "RL102"
    name = "missing-semicolon"
    fixable = True
    summary = "Statement or declaration not ended with `;`"
    kinds = frozenset({P.MISSING_SEMICOLON})
    examples_pass = (module("    reg1 := 1;\n    reg2 := 2;\n"),)
    examples_fail = (module("    reg1 := 1\n    reg2 := 2;\n"), "MODULE m\n  VAR num n := 0\nENDMODULE\n")
