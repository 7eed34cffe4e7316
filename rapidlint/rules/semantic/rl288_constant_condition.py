from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.dataflow import task_dataflow


class ConstantCondition(Rule):
    """A condition that has the same value on every path that reaches it.

    ## What
    The condition of an IF, ELSEIF, compact IF or WHILE that is always TRUE or always FALSE given the values that
    can reach it: routine data assigned a constant and not changed since (a call that takes it as VAR/INOUT
    changes it), a parameter passed by value compared with itself through a copy, a test already decided by an
    enclosing condition (`IF x = 2 THEN IF x > 0 …`), comparisons of CONST data. The message says which values
    decide it. `WHILE TRUE`, `IF TRUE` and `IF FALSE` are written on purpose and not reported (RL285 reports the
    code a constant FALSE makes dead). A condition decided by CONST data alone is reported as info: it is usually
    a configuration switch.

    ## Why
    A test that cannot change its outcome is either redundant or, more often, tests the wrong datum: an assignment
    was forgotten, a copy was compared instead of the source, a counter is never incremented.

    ## Example
    ```rapid
    VAR num nTries := 0;
    IF nTries > 3 THEN
      Stop;
    ENDIF
    ```

    ## Fix
    Test the datum that actually changes, assign it before the test, or drop the test and keep the branch that
    always runs.
    """

    code = "RL288"
    name = "constant-condition"
    tier = Tier.semantic
    severity = Severity.warning
    summary = "Condition is always TRUE or always FALSE on every path that reaches it"
    examples_pass = (
        "MODULE m\n  PROC main(num x)\n    VAR num n := 0;\n    IF x > 0 n := 1;\n    IF n = 1 THEN\n"
        "      Stop;\n    ENDIF\n  ENDPROC\nENDMODULE\n",
        "MODULE m\n  PROC main()\n    WHILE TRUE DO\n      WaitTime 1;\n    ENDWHILE\n  ENDPROC\nENDMODULE\n",
    )
    examples_fail = (
        "MODULE m\n  PROC main()\n    VAR num v := -1;\n    IF v = 1 THEN\n      Stop;\n    ENDIF\n"
        "  ENDPROC\nENDMODULE\n",
        "MODULE m\n  PROC main(num x)\n    IF x = 2 THEN\n      IF x > 0 Stop;\n    ENDIF\n  ENDPROC\nENDMODULE\n",
    )

    def check(self, ctx):
        flow = ctx.analysis(task_dataflow)
        for r in ctx.file.routines:
            for c in flow.of(r, ctx.file).conditions:
                word = "TRUE" if c.value else "FALSE"
                why = ": " + "; ".join(c.reasons) if c.reasons else ""
                only_const = c.only_constants and c.reasons
                branch = "the branch always runs" if c.value else "the branch never runs"
                yield Violation(f"this condition is always {word}{why}", c.node.span,
                                severity=Severity.info if only_const else None,
                                hint=(f"{branch}; if this is a configuration switch, that is intended"
                                      if only_const else
                                      f"{branch}: test the datum that actually changes, or drop the test"))
