from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation

_ORDER = ("BACKWARD", "ERROR", "UNDO")


class HandlerPlacement(Rule):
    """BACKWARD, ERROR and UNDO handlers that are repeated, out of order or in the wrong kind of routine.

    ## What
    A routine has at most one of each handler, in the order BACKWARD, ERROR, UNDO. BACKWARD is allowed only in a
    PROC; ERROR and UNDO in PROC, FUNC and TRAP.

    ## Why
    The controller rejects the module.

    ## Example
    ```rapid
    FUNC num area(num r)
      RETURN pi * r * r;
    BACKWARD
      Stop;
    ENDFUNC
    ```

    ## Fix
    Remove the BACKWARD handler from the FUNC/TRAP, merge repeated handlers, and order them BACKWARD, ERROR, UNDO.
    """

    code = "RL121"
    name = "handler-placement"
    tier = Tier.structural
    severity = Severity.error
    summary = "BACKWARD/ERROR/UNDO handler repeated, misordered or in the wrong routine kind"
    examples_pass = ("MODULE m\n  PROC main()\n    Stop;\n  ERROR\n    RETRY;\n  UNDO\n    Stop;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  FUNC num f()\n    RETURN 1;\n  BACKWARD\n    Stop;\n  ENDFUNC\nENDMODULE\n",
                     "MODULE m\n  PROC main()\n    Stop;\n  UNDO\n    Stop;\n  ERROR\n    RETRY;\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        for routine in ctx.file.routines:
            last = -1
            seen: set[str] = set()
            for h in routine.handlers:
                head = type(h.span)(h.span.start, h.span.start + len(h.kind), h.span.index)
                if h.kind == "BACKWARD" and routine.kind != "PROC":
                    yield Violation(f"a {routine.kind} cannot have a BACKWARD handler", head,
                                    hint=f"BACKWARD handlers exist only in PROC routines: remove the `BACKWARD` "
                                         f"part, or make {routine.name.text} a `PROC`")
                if h.kind in seen:
                    yield Violation(f"second {h.kind} handler in {routine.name.text}", head,
                                    hint=f"a routine has at most one {h.kind} handler: merge them")
                elif _ORDER.index(h.kind) < last:
                    yield Violation(f"{h.kind} handler after {_ORDER[last]}", head,
                                    hint=f"handlers come in the order `BACKWARD`, `ERROR`, `UNDO`: move `{h.kind}` "
                                         f"before `{_ORDER[last]}`")
                seen.add(h.kind)
                last = max(last, _ORDER.index(h.kind))
