from rapidlint.rules.structural._syntax import SyntaxProblemRule, module
from rapidlint.syntax import problems as P


class ForeignOperator(SyntaxProblemRule):
    """An operator from C, Python or Java: `==`, `!=`, `&&`, `||`.

    ## What
    RAPID compares with `=` and `<>`, and combines conditions with the keywords `AND`, `OR`, `XOR`, `NOT`.
    `!` starts a comment in RAPID, so `a != b` silently drops the rest of the line.

    ## Why
    Code generators trained mostly on other languages write these; the controller rejects the module.

    ## Example
    ```rapid
    IF nCount == 3 && bReady THEN
    ```

    ## Fix
    Write `IF nCount = 3 AND bReady THEN`.
    """

    code = "RL104"
    name = "foreign-operator"
    fixable = True
    summary = "Operator of another language (==, !=, &&, ||) instead of RAPID's"
    kinds = frozenset({P.FOREIGN_OPERATOR})
    examples_pass = (module("    IF reg1 = 3 AND reg2 <> 1 THEN\n      Stop;\n    ENDIF\n"),)
    examples_fail = (
        module("    IF reg1 == 3 THEN\n      Stop;\n    ENDIF\n"),
        module("    IF reg1 != 3 THEN\n      Stop;\n    ENDIF\n"),
        module("    IF reg1 = 3 && reg2 = 1 THEN\n      Stop;\n    ENDIF\n"),
    )
