from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.symbols import task_symbols

_KIND_WORDS = {"data": "data", "param": "parameter", "routine": "routine", "record": "record type",
               "alias": "alias type", "label": "label"}


class DuplicateDeclaration(Rule):
    """Two declarations of one name in the same scope.

    ## What
    Within one module (data, routines, RECORD and ALIAS types, LOCAL or not) or one routine (parameters, routine
    data and labels) every name must be unique; RAPID ignores case, so `Count` and `COUNT` are the same name.
    Reported at the second and later declarations.

    ## Why
    The controller refuses to load the module ("name already defined"). Generated code often declares a target
    twice, or names a routine variable like a parameter.

    ## Example
    ```rapid
    VAR num count := 0;
    VAR num Count := 1;
    ```

    ## Fix
    Rename or delete one of them.
    """

    code = "RL210"
    name = "duplicate-declaration"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Name declared twice in one module or routine"
    examples_pass = ("MODULE m\n  VAR num count := 0;\n  PROC main()\n    VAR num n;\n    n := count;\n"
                     "  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  VAR num count := 0;\n  VAR num Count := 1;\n  PROC main()\n    Stop;\n"
                     "  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  PROC p(num x)\n    VAR num x;\n    Stop;\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        table = ctx.analysis(task_symbols)
        for module in ctx.file.modules:
            yield from _duplicates(table.module_symbols(module), f"module {module.name.text}")
            for routine in module.routines:
                yield from _duplicates(table.routine_symbols(routine), f"routine {routine.name.text}")


def _duplicates(scope, where):
    for syms in scope.values():
        if len(syms) < 2:
            continue
        first = syms[0]
        line = first.file.location(first.span).line
        for sym in syms[1:]:
            if sym.span is None:
                continue
            yield Violation(
                f"`{sym.name}` is declared twice in {where}: this {_KIND_WORDS.get(sym.kind, sym.kind)} and the "
                f"{_KIND_WORDS.get(first.kind, first.kind)} `{first.name}` on line {line}",
                sym.span, hint="RAPID names ignore case; rename or delete one of the declarations",
                related=((f"first declaration of {first.name}", first.span, first.file),))
