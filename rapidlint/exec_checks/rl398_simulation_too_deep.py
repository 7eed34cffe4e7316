from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


class SimulationTooDeep(SimulationRule):
    """The simulation stopped because blocks or expressions are nested deeper than it evaluates.

    ## What
    The offline interpreter evaluates nested IF/WHILE/FOR blocks and nested expressions by recursion in Python,
    which has a fixed depth. A program that nests thousands of levels (machine-generated code, usually) is beyond
    it; the run stops there and the execution checks cover only the part of the run before that statement.

    ## Why
    This is a limit of the simulation, not a defect the controller would report; it is said so that a clean
    execution tier is not mistaken for a fully simulated run.

    ## Example
    ```rapid
    reg1 := ((((((…1…))))));   ! thousands of levels
    ```

    ## Fix
    Nothing is wrong in the program because of this finding. Flatter code (intermediate variables, fewer nested
    blocks) can be simulated completely.
    """

    code = "RL398"
    name = "simulation-too-deep"
    severity = Severity.info
    summary = "Simulation stopped: blocks or expressions nested deeper than it evaluates"
    examples_pass = (seed_module("    reg1 := (((1)));\n"),)
    examples_fail = (seed_module("    reg1 := " + "(" * 4000 + "1" + ")" * 4000 + ";\n"),)

    def check(self, ctx):
        from rapidlint.execution.trace import Termination  # here, not at the top: registering stays light

        trace = self.trace(ctx)
        if trace.termination is not Termination.too_deep:
            return
        src = trace.termination_source
        span = src.span if src is not None else None
        yield Violation(
            f"the simulation stopped here: {trace.termination_message}; the execution checks cover the run "
            f"up to this statement ({len(trace.segments)} moves)",
            span, related=call_sites(src) if src is not None else (),
            hint="not a program error; flatter code (intermediate variables, fewer nested blocks) simulates fully",
        )
