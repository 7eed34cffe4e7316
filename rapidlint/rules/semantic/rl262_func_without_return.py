from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.flow import reachability


class FuncWithoutReturn(Rule):
    """A FUNC whose body can reach ENDFUNC without `RETURN value`.

    ## What
    Some path through the function body ends without a RETURN: an IF without ELSE, a TEST without DEFAULT, a
    FOR loop at the end, code after a loop that may run zero times. Paths that end in RAISE, EXIT, GOTO or
    an endless `WHILE TRUE` loop do not count.

    An IF/ELSEIF chain whose later condition is the complement of an earlier one (`x <= lim` / `x > lim`)
    always takes a branch, so it has no such path.

    ## Why
    At run time the controller stops the program with ERR_FNCNORET when the function ends without a value. The
    controller loads such a module (the check happens when the end is reached), so the severity follows what
    happens when the function runs: an **error** when no path returns a value (every call fails), a **warning**
    when only some paths fall through — an IF without ELSE, a TEST without DEFAULT whose CASEs cover the values
    the program passes (as in controller code that maps a PLC number to speeddata).

    ## Example
    ```rapid
    FUNC num sign(num x)
      IF x > 0 THEN
        RETURN 1;
      ELSEIF x < 0 THEN
        RETURN -1;
      ENDIF
    ENDFUNC
    ```

    ## Fix
    End every path with `RETURN value;` — typically a final RETURN after the IF.
    """

    code = "RL262"
    name = "func-without-return"
    tier = Tier.semantic
    severity = Severity.error
    summary = "FUNC can end without RETURN value (ERR_FNCNORET)"
    examples_pass = ("MODULE m\n  FUNC num sign(num x)\n    IF x > 0 THEN\n      RETURN 1;\n    ENDIF\n"
                     "    RETURN -1;\n  ENDFUNC\nENDMODULE\n",
                     "MODULE m\n  FUNC num clip(num x, num lim)\n    IF x <= lim THEN\n      RETURN x;\n"
                     "    ELSEIF x > lim THEN\n      RETURN lim;\n    ENDIF\n  ENDFUNC\nENDMODULE\n")
    examples_fail = ("MODULE m\n  FUNC num sign(num x)\n    IF x > 0 THEN\n      RETURN 1;\n    ENDIF\n"
                     "  ENDFUNC\nENDMODULE\n",
                     "MODULE m\n  FUNC num half(num x)\n    x := x / 2;\n  ENDFUNC\nENDMODULE\n")

    def check(self, ctx):
        for r in ctx.file.routines:
            if r.kind != "FUNC" or r.syntax_errors:
                continue
            reach = reachability(r)
            if not reach.falls_through:
                continue
            if reach.returns:  # some paths return a value: it fails only for the values that take the others
                yield Violation(f"FUNC {r.name.text} can reach its end without RETURN on some paths", r.name.span,
                                severity=Severity.warning,
                                hint="add an ELSE (or a DEFAULT to the TEST) or a final `RETURN value;` before "
                                     "ENDFUNC — a call that takes such a path stops with ERR_FNCNORET")
            else:
                yield Violation(f"FUNC {r.name.text} never returns a value: every call ends in ERR_FNCNORET",
                                r.name.span,
                                hint=f"end the function with `RETURN value;` — a {_type(r)} value")


def _type(r) -> str:
    return r.return_type.text if r.return_type is not None else "return"
