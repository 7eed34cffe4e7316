from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule
from rapidlint.semantic.types import issue_violations


class UnknownArgument(Rule):
    """An argument names a parameter the called routine does not have.

    ## What
    `\\Name`, `\\Name:=value` or `Name:=value` where the instruction, function or user routine has no parameter
    called `Name` (checked against the built-in catalog and the task's own PROC/FUNC declarations; routines the
    catalog knows only partly are not checked).

    ## Why
    The controller refuses to load the module ("argument error"). Generated code often invents optional
    arguments (`\\Speed:=`, `\\Timeout:=`) or misspells real ones (`\\Wobj` is fine, `\\WorkObj` is not).

    ## Example
    ```rapid
    MoveL p10, v100, z10, tool0 \\WorkObject:=wobj1;
    ```

    ## Fix
    Use the parameter's real name (the hint lists the close ones and the routine's optional parameters).
    """

    code = "RL240"
    name = "unknown-argument"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Argument names a parameter the routine does not have"
    examples_pass = ("MODULE m\n  PROC main()\n    MoveL Offs(CRobT(),0,0,10), v100, fine, tool0 \\WObj:=wobj0;\n"
                     "  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    MoveL Offs(CRobT(),0,0,10), v100, fine, tool0 \\WorkObject:=wobj0;\n"
                     "  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  PROC main()\n    go \\Fast;\n  ENDPROC\n  PROC go(\\switch Slow)\n    Stop;\n"
                     "  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        yield from issue_violations(ctx, "arg-unknown")
