from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


def _why(message: str) -> str:
    marker = "; the ERROR handler of "
    if marker in message:
        return "the ERROR handler of " + message.split(marker, 1)[1]
    return "no ERROR handler takes it"


class DivisionByZero(SimulationRule):
    """A division by zero that no ERROR handler takes: the controller stops the program (ERR_DIVZERO).

    ## What
    During the simulated run an expression divided by zero (``/``, ``DIV`` or ``MOD``) and neither the routine
    nor any caller has an ERROR handler that deals with ERR_DIVZERO. The finding is at the statement, with the
    calls that led there.

    ## Why
    The controller raises ERR_DIVZERO and, unhandled, stops the program with an error: the cell stands still
    in the middle of a cycle.

    ## Example
    ```rapid
    pitch := width / (count - 1);   ! count is 1
    ```

    ## Fix
    Guard the divisor (``IF count > 1 THEN … ENDIF``) or handle ERR_DIVZERO in an ERROR handler.
    """

    code = "RL393"
    name = "division-by-zero"
    severity = Severity.error
    summary = "Division by zero at run time without an error handler (ERR_DIVZERO)"
    examples_pass = (seed_module("    IF d <> 0 x := 1 / d;\n", "  VAR num d := 0;\n  VAR num x;\n"),)
    examples_fail = (seed_module("    x := 1 / d;\n", "  VAR num d := 0;\n  VAR num x;\n"),)

    def check(self, ctx):
        for err in self.unhandled(self.trace(ctx), frozenset({"ERR_DIVZERO"})):
            if err.source.span is None:
                continue
            yield Violation(
                f"division by zero at run time (ERR_DIVZERO, {err.time:.1f} s into the run): {_why(err.message)}, "
                "so the controller stops the program",
                err.source.span, related=call_sites(err.source),
                hint="check the divisor before dividing (`IF d <> 0 THEN … ENDIF`), or handle ERR_DIVZERO in an "
                     "ERROR handler (`ERROR IF ERRNO = ERR_DIVZERO THEN … TRYNEXT; ENDIF`)",
            )
