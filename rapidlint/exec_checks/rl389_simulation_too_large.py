from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


class SimulationTooLarge(SimulationRule):
    """The simulation stopped: an array larger than it holds, or more moves than it simulates in one run.

    ## What
    The offline interpreter holds an array of at most 1 000 000 values (a num counts one, a robtarget 17). A
    declaration beyond that (``VAR num a{100000000};``, ``PERS num x{1E9};``) ends the run at that declaration
    instead of allocating gigabytes (a warning). It also simulates at most 1 000 moves per run: a longer cycle
    is checked up to there (an info: nothing is wrong with the program because of it).

    ## Why
    A RobotWare task's program memory holds a few megabytes of data, so the controller cannot load such an array
    either; and a simulation that tried would exhaust the machine it runs on (a CI runner, an editor's server).
    Each simulated move costs milliseconds of kinematics and collision checks, so the move bound keeps one file's
    check within seconds.

    ## Example
    ```rapid
    VAR num samples{100000000};
    ```

    ## Fix
    Declare the array as large as the program needs (real programs stay below a few thousand values), or keep
    bulk data in a file the program reads in parts.
    """

    code = "RL389"
    name = "simulation-too-large"
    severity = Severity.warning
    summary = "Simulation stopped: an array larger than it holds (1 000 000 values), or past 1 000 moves"
    examples_pass = (seed_module("    buf{1} := 1;\n", "  VAR num buf{1000};\n"),)
    examples_fail = (seed_module("    buf{1} := 1;\n", "  VAR num buf{100000000};\n"),)

    def check(self, ctx):
        from rapidlint.execution.trace import Termination  # here, not at the top: registering stays light

        trace = self.trace(ctx)
        if trace.termination is not Termination.too_large:
            return
        src = trace.termination_source
        moves = trace.termination_message.startswith("more than") and "moves" in trace.termination_message
        yield Violation(
            f"the simulation stopped here: {trace.termination_message}; the execution checks cover the run up to "
            f"this point ({len(trace.segments)} moves)",
            src.span if src is not None else None, related=call_sites(src) if src is not None else (),
            hint=("not a program error: the rest of the cycle is not simulated" if moves else
                  "declare the array as large as the program needs; the controller's program memory is a few MB"),
            severity=Severity.info if moves else None,
        )
