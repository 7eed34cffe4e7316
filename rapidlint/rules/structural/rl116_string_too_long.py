from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.rules.structural._syntax import module
from rapidlint.syntax import ast

MAX_STRING = 80


class StringTooLong(Rule):
    """A string literal longer than 80 characters.

    ## What
    A RAPID `string` holds at most 80 characters (after `""` and `\\hh` escapes are resolved).

    ## Why
    A longer literal is rejected, and strings built at run time beyond 80 characters raise ERR_STRTOOLNG.

    ## Example
    ```rapid
    TPWrite "This message explains in great detail what the operator should do next before pressing start";
    ```

    ## Fix
    Split the text over several TPWrite calls or shorten it.
    """

    code = "RL116"
    name = "string-too-long"
    tier = Tier.structural
    severity = Severity.error
    summary = "String literal longer than 80 characters"
    examples_pass = (module('    TPWrite "short";\n'),)
    examples_fail = (module('    TPWrite "' + "x" * 81 + '";\n'),)

    def check(self, ctx):
        for node in ctx.file.program.nodes(ast.StrLit):
            if len(node.value) > MAX_STRING:
                yield Violation(f"string of {len(node.value)} characters; RAPID strings hold {MAX_STRING}",
                                node.span, hint=f"shorten it by {len(node.value) - MAX_STRING} characters or split it: "
                                                f"`TPWrite \"{node.value[:20]}…\";` twice, or join parts with `+` "
                                                f"into a string variable")
