from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule
from rapidlint.semantic.types import issue_violations


class MissingArgument(Rule):
    """A call leaves out a required argument.

    ## What
    A required (non-`\\`) parameter of the instruction, function or user routine gets no argument.

    ## Why
    The module does not load. A common slip is dropping the zone or the tool of a move instruction.

    ## Example
    ```rapid
    MoveL p10, v100, tool0;          ! Zone missing
    ```

    ## Fix
    Give every required argument, in order; the hint shows the signature.
    """

    code = "RL241"
    name = "missing-argument"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Required argument missing in a call"
    examples_pass = ("MODULE m\n  PROC main()\n    MoveL Offs(CRobT(),0,0,10), v100, z10, tool0;\n"
                     "  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    MoveL Offs(CRobT(),0,0,10), v100, tool0;\n  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  PROC main()\n    VAR num n;\n    n := Abs();\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        yield from issue_violations(ctx, "arg-missing")
