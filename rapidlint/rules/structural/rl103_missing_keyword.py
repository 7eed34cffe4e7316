from rapidlint.rules.structural._syntax import SyntaxProblemRule, module
from rapidlint.syntax import problems as P


class MissingKeyword(SyntaxProblemRule):
    """`THEN` or `DO` left out of an IF, WHILE or FOR header.

    ## What
    `IF cond` without `THEN`, `WHILE cond` or `FOR i FROM a TO b` without `DO`. An IF without THEN is read as a
    one-statement compact IF, so the error often shows at the ENDIF that then has no IF; rapidlint reports it at
    the IF line where the keyword belongs.

    ## Why
    The block structure breaks and the module does not load.

    ## Example
    ```rapid
    WHILE reg1 < 10
      reg1 := reg1 + 1;
    ENDWHILE
    ```

    ## Fix
    End the header with `THEN` (IF, ELSEIF) or `DO` (WHILE, FOR).
    """

    code = "RL103"
    name = "missing-keyword"
    fixable = True
    summary = "THEN or DO missing after an IF, WHILE or FOR header"
    kinds = frozenset({P.MISSING_KEYWORD})
    examples_pass = (module("    WHILE reg1 < 10 DO\n      reg1 := reg1 + 1;\n    ENDWHILE\n"),)
    examples_fail = (
        module("    WHILE reg1 < 10\n      reg1 := reg1 + 1;\n    ENDWHILE\n"),
        module("    IF reg1 = 1\n      reg2 := 2;\n    ENDIF\n"),
    )
