from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


class TimeBudgetExhausted(SimulationRule):
    """The program was still running when the simulation's time budget (one hour of robot time) ran out.

    ## What
    The simulation runs one start of ``main`` and stops after a simulated hour (3600 s by default). A
    program that is still running then cycles without end, typically a ``WHILE TRUE`` production loop that
    picks and places as long as parts come. The finding says how far the run got (moves, parts placed).

    ## Why
    This is usually intended, and then only information: the execution checks cover the simulated hour, so a
    problem that appears only after that (a drift over hundreds of cycles) is not seen. When the program was
    meant to end, the cycle's exit condition is never met.

    ## Example
    ```rapid
    WHILE TRUE DO
      PickAndPlace;
    ENDWHILE
    ```

    ## Fix
    Nothing, when the endless cycle is intended. Otherwise make the loop's exit condition reachable.
    """

    code = "RL392"
    name = "time-budget-exhausted"
    severity = Severity.info
    summary = "Program still running after the simulated time budget: an endless cycle"
    examples_pass = (seed_module("    WaitTime 60;\n"),)
    examples_fail = (seed_module("    WHILE TRUE DO\n      WaitTime 60;\n    ENDWHILE\n"),)

    def check(self, ctx):
        from rapidlint.execution.trace import Termination  # here, not at the top: registering stays light

        trace = self.trace(ctx)
        if trace.termination is not Termination.time_budget:
            return
        src = trace.termination_source
        if src is None or src.span is None:
            return
        placed = sum(1 for g in trace.grips if g.kind == "release" and g.part is not None)
        progress = f"{len(trace.segments)} moves"
        if placed:
            progress += f", {placed} parts released"
        yield Violation(
            f"the program was still running after {trace.time_budget_s:g} s of simulated time ({progress}): "
            "an endless cycle; the execution checks cover this part of the run",
            src.span, related=call_sites(src),
            hint="nothing to fix if the endless cycle is intended; otherwise make its exit condition reachable",
        )
