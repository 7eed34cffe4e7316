from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.names_refs import unused_scope


class UnusedRoutine(Rule):
    """A PROC, FUNC or TRAP that nothing in the task calls or connects.

    ## What
    A FUNC never called, a PROC with parameters never called, a LOCAL routine its module never calls, a TRAP no
    CONNECT names (it never runs), and a global PROC without parameters (it may be a service routine started from
    the FlexPendant or an event routine named in the system parameters). Info: a routine that never runs makes
    no program fail (see the severity policy in docs/policy.md). Never
    reported: the entry routine, routines of system modules, of modules shared by several programs, global routines
    of tasks without an entry routine and of modules that no other module uses and that hold no entry routine
    (libraries for programs not given), routines named in a string (late binding `%"name"%`, `CallByVar`), every
    PROC when the task calls procedures by computed names, and anything when a file or routine has syntax errors.

    ## Why
    Dead routines hide what the program really does; an unconnected TRAP is usually a missing CONNECT.

    ## Example
    ```rapid
    PROC main()
      Stop;
    ENDPROC
    FUNC num twice(num x)
      RETURN 2 * x;
    ENDFUNC
    ```

    ## Fix
    Call or connect it, or delete it.
    """

    code = "RL218"
    name = "unused-routine"
    tier = Tier.semantic
    severity = Severity.info
    summary = "Routine that is never called (TRAP never connected)"
    examples_pass = ("MODULE m\n  VAR num a;\n  PROC main()\n    a := twice(2);\n  ENDPROC\n"
                     "  FUNC num twice(num x)\n    RETURN 2 * x;\n  ENDFUNC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    Stop;\n  ENDPROC\n"
                     "  FUNC num twice(num x)\n    RETURN 2 * x;\n  ENDFUNC\nENDMODULE\n",)

    def check(self, ctx):
        scope = unused_scope(ctx)
        if scope is None:
            return
        refs, globals_judged = scope
        f, task = ctx.file, ctx.task
        table = refs.table
        entry = task.entry.lower()
        if any(not pf.syntax_ok or any(r.syntax_errors for r in pf.routines) for pf in task.files):
            return  # calls may have been lost to syntax errors anywhere in the task
        for module in f.modules:
            judge_globals = globals_judged(module)
            for routine in module.routines:
                sym = next((s for s in table.module_symbols(module).get(routine.name.key, ())
                            if s.node is routine), None)
                if sym is None or refs.use_count(sym) or refs.used_by_name(sym):
                    continue
                if routine.kind == "PROC" and (routine.name.key == entry or refs.dynamic_calls):
                    continue
                if not sym.local and not judge_globals:
                    continue
                yield _finding(routine, sym)


def _finding(routine, sym):
    name = routine.name.text
    if routine.kind == "TRAP":
        return Violation(f"TRAP {name} is never connected to an interrupt, so it never runs", routine.name.span,
                         hint=f"CONNECT an intnum WITH {name} and order the interrupt (ISignalDI, ITimer …), "
                              "or delete the TRAP")
    if routine.kind == "PROC" and not routine.params and not sym.local:
        return Violation(f"PROC {name} is not called from the program", routine.name.span,
                         hint="fine if it is a service routine or an event routine; otherwise call it or delete it")
    kind = "FUNC" if routine.kind == "FUNC" else ("LOCAL PROC" if sym.local else "PROC")
    return Violation(f"{kind} {name} is never called", routine.name.span, hint="call it or delete it")
