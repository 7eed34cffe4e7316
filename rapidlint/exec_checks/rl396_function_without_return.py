from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation


class FunctionWithoutReturn(SimulationRule):
    """A FUNC that reached its end without RETURN on a path the run took (ERR_FNCNORET).

    ## What
    During the simulated run a function's body ended without executing a ``RETURN value;`` (for example an
    IF without ELSE around the only RETURN, or a TEST without DEFAULT), and no ERROR handler took the error.
    The finding is at the function's name, with the call that took that path.

    ## Why
    The controller raises ERR_FNCNORET and stops the program. The static checks see only that *some* path
    lacks a RETURN; the simulation shows that the program really takes it.

    ## Example
    ```rapid
    FUNC num layerOf(num n)
      IF n <= 9 RETURN 0;
      IF n <= 13 RETURN 1;
    ENDFUNC          ! layerOf(14)
    ```

    ## Fix
    End every path of the function with RETURN (add the ELSE / DEFAULT case).
    """

    code = "RL396"
    name = "function-without-return"
    severity = Severity.error
    summary = "Function ended without RETURN at run time (ERR_FNCNORET)"
    examples_pass = (seed_module("    x := f(1);\n", "  VAR num x;\n",
                                 "  FUNC num f(num n)\n    RETURN n;\n  ENDFUNC\n"),)
    examples_fail = (seed_module("    x := f(1);\n", "  VAR num x;\n",
                                 "  FUNC num f(num n)\n    IF n > 5 RETURN n;\n  ENDFUNC\n"),)

    def check(self, ctx):
        for err in self.unhandled(self.trace(ctx), frozenset({"ERR_FNCNORET"})):
            if err.source.span is None:
                continue
            yield Violation(
                f"function {err.source.routine or ''} ended without RETURN at run time (ERR_FNCNORET); the "
                "controller stops the program".replace("function  ", "function "),
                err.source.span, related=call_sites(err.source),
                hint="end every path of the function with RETURN (add the missing `ELSE` or `DEFAULT:` case with "
                     "a `RETURN value;`)",
            )
