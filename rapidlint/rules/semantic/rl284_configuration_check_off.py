from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.types import task_types


class ConfigurationCheckOff(Rule):
    """`ConfJ \\Off` or `ConfL \\Off`: the robot may reach targets in another arm configuration.

    ## What
    Turning the configuration check off for joint (ConfJ) or linear/circular (ConfL) moves.

    ## Why
    With the check off the controller picks the joint solution nearest the current position instead of the
    programmed confdata, so the same program can move the arm differently from cycle to cycle (wrist flips, cable
    wrap-up, collisions) depending on where it starts.

    ## Example
    ```rapid
    ConfL \\Off;
    MoveL p20, v500, z10, tool0;
    ```

    ## Fix
    Keep the check on (the default) and give targets their proper confdata, or switch it back with `ConfL \\On`
    right after the section that needs it.
    """

    code = "RL284"
    name = "configuration-check-off"
    tier = Tier.semantic
    severity = Severity.warning
    partial_routines = True
    summary = "ConfJ \\Off / ConfL \\Off: arm configuration may drift between cycles"
    examples_pass = ("MODULE m\n  PROC main()\n    ConfL \\On;\n    ConfJ \\On;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    ConfL \\Off;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        types = ctx.analysis(task_types)
        for site in types.calls_in(ctx.file):
            if site.key not in ("confj", "confl") or site.signature is None or not site.signature.builtin:
                continue
            if site.has_argument("Off"):
                kind = "joint" if site.key == "confj" else "linear and circular"
                yield Violation(f"{site.name} \\Off: {kind} moves may reach their targets in another arm "
                                "configuration than programmed", site.node.span,
                                hint=f"with the check off the configuration can differ between cycles; keep "
                                     f"{site.name} \\On and fix the targets' confdata, or switch it \\On again "
                                     "after the section that needs it")
