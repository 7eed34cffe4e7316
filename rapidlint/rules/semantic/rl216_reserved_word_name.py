from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.symbols import task_symbols
from rapidlint.syntax.lexer import RESERVED_WORDS


class ReservedWordName(Rule):
    """A module, routine, data object, type, parameter or label named with a reserved word.

    ## What
    RAPID's reserved words can never be names. Most of them (`IF`, `PROC`, `VAR` …) cannot even be parsed as a
    name; the module attribute words `SYSMODULE`, `NOSTEPIN`, `NOVIEW`, `READONLY` and `VIEWONLY` are reserved
    too, and this rule reports them when a declaration uses one.

    ## Why
    The controller rejects the declaration.

    ## Example
    ```rapid
    VAR num readonly := 1;
    ```

    ## Fix
    Choose another name (`isReadOnly`).
    """

    code = "RL216"
    name = "reserved-word-name"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Reserved word used as a name"
    examples_pass = ("MODULE m\n  VAR num isReadOnly := 1;\n  PROC main()\n    isReadOnly := 0;\n  ENDPROC\n"
                     "ENDMODULE\n",)
    examples_fail = ("MODULE m\n  VAR num readonly := 1;\n  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        table = ctx.analysis(task_symbols)
        for module in ctx.file.modules:
            if module.name.text.upper() in RESERVED_WORDS:
                yield Violation(f"module name `{module.name.text}` is a reserved word", module.name.span,
                                hint="rename the module")
        for sym in table.declarations():
            if sym.file is ctx.file and sym.name.upper() in RESERVED_WORDS and sym.span is not None:
                yield Violation(f"`{sym.name}` is a reserved word and cannot name a {sym.kind}", sym.span,
                                hint=f"rename it, e.g. `my{sym.name.capitalize()}`")
