from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


class IndexOutOfBounds(SimulationRule):
    """An array index (or string position) outside its bounds at run time, unhandled (ERR_OUTOFBND).

    ## What
    During the simulated run an array was indexed below 1 or above its size (RAPID arrays start at 1), or a
    string function was given a position outside the string, and no ERROR handler took ERR_OUTOFBND. The
    finding gives the index and the bounds.

    ## Why
    The controller raises ERR_OUTOFBND and stops the program. Off-by-one loops (``FOR i FROM 0 TO n``, or
    ``TO n + 1``) and counters that are never reset are the usual causes.

    ## Example
    ```rapid
    VAR robtarget places{9};
    FOR i FROM 1 TO 10 DO
      MoveL places{i}, v500, fine, tool0;   ! i = 10
    ENDFOR
    ```

    ## Fix
    Keep the index within 1..Dim(array, n): check the loop bounds, or use ``Dim()`` instead of a literal size.
    """

    code = "RL394"
    name = "index-out-of-bounds"
    severity = Severity.error
    summary = "Array index or string position out of bounds at run time (ERR_OUTOFBND)"
    examples_pass = (seed_module("    a{3} := 1;\n", "  VAR num a{3};\n"),)
    examples_fail = (seed_module("    FOR i FROM 1 TO 4 DO\n      a{i} := i;\n    ENDFOR\n", "  VAR num a{3};\n"),)

    def check(self, ctx):
        for err in self.unhandled(self.trace(ctx), frozenset({"ERR_OUTOFBND"})):
            if err.source.span is None:
                continue
            yield Violation(
                f"out of bounds at run time (ERR_OUTOFBND): {err.message}; the controller stops the program",
                err.source.span, related=call_sites(err.source),
                hint="keep the index within 1..Dim(array, dimension); check the loop bounds "
                     "(`FOR i FROM 1 TO Dim(a, 1) DO`)",
            )
