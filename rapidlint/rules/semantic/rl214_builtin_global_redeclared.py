from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.symbols import task_symbols


class BuiltinGlobalRedeclared(Rule):
    """A global declaration of data that a controller system module already declares globally (tool0, wobj0, load0).

    ## What
    `tool0`, `wobj0` and `load0` are global `PERS` in the system module BASE, which every task holds (`reg1`…`reg5`
    and `clock1` are in the default USER module). A module-level declaration of one of them without `LOCAL` is a
    second global object with the same name in the task. BASE is reported as an error; USER as a warning because a
    controller may run without the default USER module. A LOCAL or routine-level declaration only shadows the
    built-in (RL215).

    ## Why
    Two global objects with one name in a task make the controller refuse to load the module ("ambiguous"), and
    BASE cannot be edited. Generators redeclare `tool0` with their own values.

    ## Example
    ```rapid
    PERS tooldata tool0 := [TRUE,[[0,0,100],[1,0,0,0]],[1,[0,0,1],[1,0,0,0],0,0,0]];
    ```

    ## Fix
    Declare your own tool (`PERS tooldata tGripper := …;`) and use it in the moves.
    """

    code = "RL214"
    name = "builtin-global-redeclared"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Global redeclaration of tool0, wobj0, load0 or other system-module data"
    examples_pass = ("MODULE m\n  PERS tooldata tGrip := [TRUE,[[0,0,100],[1,0,0,0]],[1,[0,0,1],[1,0,0,0],0,0,0]];\n"
                     "  PROC main()\n    MoveJ [[500,0,500],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], v100, "
                     "fine, tGrip;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PERS tooldata tool0 := [TRUE,[[0,0,100],[1,0,0,0]],[1,[0,0,1],[1,0,0,0],0,0,0]];\n"
                     "  PROC main()\n    MoveJ [[500,0,500],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], v100, "
                     "fine, tool0;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        table = ctx.analysis(task_symbols)
        catalog = table.catalog
        for module in ctx.file.modules:
            for syms in table.module_symbols(module).values():
                for sym in syms:
                    if sym.local or sym.span is None:
                        continue
                    datum = catalog.datum(sym.key)
                    home = system_module_of(datum)
                    if home is None or home.lower() == module.name.key:
                        continue  # not system-module data, or this is that system module itself
                    base = home.upper() == "BASE"
                    yield Violation(
                        f"global `{sym.name}` duplicates the {datum.storage.upper()} {datum.type} {datum.name} of "
                        f"system module {home}: two global objects with one name make the task ambiguous",
                        sym.span, severity=None if base else Severity.warning,
                        hint=f"use a name of your own (e.g. PERS {datum.type} my{datum.name[0].upper()}"
                             f"{datum.name[1:]} := …;), or declare it LOCAL if this module must hide {datum.name}"
                             + ("" if base else f"; this only clashes when module {home} is loaded"))


def system_module_of(datum) -> str | None:
    """The system module that declares a built-in datum (BASE, USER …), or None for kernel-predefined data."""
    if datum is None:
        return None
    module = getattr(datum, "module", "kernel") or "kernel"
    return None if module.lower() == "kernel" else module
