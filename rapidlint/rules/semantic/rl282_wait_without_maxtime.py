from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.flow import is_true_literal
from rapidlint.semantic.types import task_types

_WAITS = frozenset({"waitdi", "waitdo", "waituntil", "waitgi", "waitgo", "waitai", "waitao"})


class WaitWithoutMaxTime(Rule):
    """A wait for a signal or condition without `\\MaxTime`.

    ## What
    WaitDI, WaitDO, WaitGI, WaitGO, WaitAI, WaitAO and WaitUntil without a `\\MaxTime` argument. `WaitUntil
    TRUE` (used with `\\InPos` to wait for the robot to stop) is not reported.

    ## Why
    If the signal never comes — a sensor fails, a part is missing, the PLC is stopped — the program hangs
    silently at that line; an operator sees a robot standing still with no message.

    ## Example
    ```rapid
    WaitDI diPartPresent, 1;
    ```

    ## Fix
    `WaitDI diPartPresent, 1 \\MaxTime:=10;` and handle ERR_WAIT_MAXTIME in the ERROR handler (message, retry,
    safe position), or use `\\TimeFlag` to branch.
    """

    code = "RL282"
    name = "wait-without-maxtime"
    tier = Tier.semantic
    severity = Severity.warning
    partial_routines = True
    summary = "WaitDI/WaitDO/WaitUntil without \\MaxTime can hang forever"
    examples_pass = ("MODULE m\n  PROC main()\n    WaitDI di1, 1 \\MaxTime:=5;\n    WaitUntil \\InPos, TRUE;\n"
                     "  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    WaitDI di1, 1;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        types = ctx.analysis(task_types)
        for site in types.calls_in(ctx.file):
            if site.key not in _WAITS or site.signature is None or not site.signature.builtin:
                continue
            if site.has_argument("MaxTime"):
                continue
            if site.key == "waituntil":
                cond = site.argument("Cond")
                if cond is not None and cond.value is not None and is_true_literal(cond.value):
                    continue
            yield Violation(f"{site.name} without \\MaxTime waits forever if the condition never comes",
                            site.node.span,
                            hint=f"add \\MaxTime:=<seconds> and handle ERR_WAIT_MAXTIME in an ERROR handler "
                                 f"(or use \\TimeFlag), e.g. `{site.name} … \\MaxTime:=10;`")
