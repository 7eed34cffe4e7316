from rapidlint.diagnostics import Severity
from rapidlint.exec_checks.rl39_support import SimulationRule, call_sites, seed_module
from rapidlint.rules.base import Violation
from rapidlint.syntax import ast

#: Below this much simulated time, a run that used up its statements never moved or waited: a busy loop.
BUSY_S = 1.0


def _enclosing_loop(ctx, span):
    """The innermost WHILE (else FOR) of the routine around ``span``, with its file."""
    f = ctx.task_context.file_of(span)
    if f is None:
        return None
    routine = f.routine_at(span.start)
    if routine is None:
        return None
    best = None
    for node in ast.walk(routine):
        if isinstance(node, (ast.While, ast.For)) and node.span.start <= span.start and span.end <= node.span.end:
            if best is None or isinstance(node, ast.While) and not isinstance(best, ast.While) or \
                    (isinstance(node, type(best)) and node.span.start >= best.span.start):
                best = node
    return (f, best) if best is not None else None


class EndlessLoop(SimulationRule):
    """The run executed more statements than the simulation's budget, or nested calls without end.

    ## What
    The simulation stops after a fixed number of statements (200 000 by default), after 50 000 statements in a
    row during which the robot neither moves nor waits, or after 100 nested calls. A program that reaches that
    is in a loop that does not end: a WHILE whose condition never becomes FALSE, a GOTO back without an exit, or
    a routine that calls itself without a base case. A loop that neither moves the robot nor waits is a busy
    loop, reported as an error; one that does is reported as a warning, since a production loop with much logic
    per cycle looks the same.

    ## Why
    On the controller a busy loop blocks the task (and starves the other tasks of the same priority);
    endless recursion ends with an execution stack overflow that stops the program.

    ## Example
    ```rapid
    WHILE count < 10 DO
      TPWrite "waiting";     ! count never changes
    ENDWHILE
    ```

    ## Fix
    Make the loop's condition reachable (update the variable it tests), add the missing exit or base case, and
    put a wait (WaitTime, WaitDI) in loops that poll.
    """

    code = "RL391"
    name = "endless-loop"
    severity = Severity.warning
    summary = "Run exhausted the simulation's statement or call-depth budget: an endless loop or recursion"
    examples_pass = (seed_module("    FOR i FROM 1 TO 10 DO\n      n := n + i;\n    ENDFOR\n", "  VAR num n;\n"),)
    examples_fail = (seed_module("    WHILE n < 10 DO\n      m := m + 1;\n    ENDWHILE\n",
                                 "  VAR num n;\n  VAR num m;\n"),)

    def check(self, ctx):
        from rapidlint.execution.trace import Termination  # here, not at the top: registering stays light

        trace = self.trace(ctx)
        if trace.termination is not Termination.step_budget:
            return
        src = trace.termination_source
        if src is None or src.span is None:
            return
        if "nested calls" in trace.termination_message:
            yield Violation(
                f"endless recursion: {trace.termination_message}",
                src.span, severity=Severity.error, related=call_sites(src)[-3:],
                hint="give the recursive routine a case that returns without calling itself again",
            )
            return
        busy = trace.termination_message.startswith("busy loop") or trace.sim_time_s < BUSY_S
        where = None
        for candidate in (src, *reversed(src.call_stack)):
            if candidate.span is not None:
                where = _enclosing_loop(ctx, candidate.span)
                if where is not None:
                    break
        kind = "WHILE" if where is not None and isinstance(where[1], ast.While) else "loop"
        if trace.termination_message.startswith("busy loop"):
            detail = trace.termination_message[len("busy loop: "):]
        else:
            detail = (f"{trace.steps} statements ran in {trace.sim_time_s:.1f} s of simulated time without the "
                      f"program ending")
        if busy:
            message = f"busy endless {kind}: {detail}"
            if not trace.termination_message.startswith("busy loop"):
                message += "; it never moves the robot or waits"
            hint = "make the loop condition become FALSE (update what it tests) or leave the loop with an exit"
        else:
            message = f"endless {kind}? {detail} (the simulation's statement budget)"
            hint = ("if this is the production cycle, nothing is wrong; otherwise make the loop's exit condition "
                    "reachable")
        span = where[1].span if where is not None else src.span
        file = where[0] if where is not None else None
        outside = _external_inputs(ctx, where[0], where[1]) if where is not None else []
        if outside:
            names = ", ".join(f"`{n}`" for n in outside)
            yield Violation(f"simulation limit: the {kind} waits for {names}, which nothing in the simulated task "
                            f"or the cell changes, so the run stopped at its statement budget", span, file=file,
                            severity=Severity.info, related=(("the simulation stopped here", src.span, None),),
                            hint="on the controller another task, the I/O or the operator changes it; to simulate "
                                 "the rest of the program, give the cell that signal (with an event) or set the "
                                 "value before the loop")
            return
        yield Violation(message, span, file=file, hint=hint, severity=Severity.error if busy else None,
                        related=(("the simulation stopped here", src.span, None),))


def _external_inputs(ctx, file, loop) -> list[str]:
    """Names in a WHILE condition that only something outside the simulation can change: PERS data that no
    statement of the loop writes, and signal data the program declares itself (not a signal of the cell)."""
    if not isinstance(loop, ast.While):
        return []
    from rapidlint.semantic.flow import iter_nodes, iter_statements
    from rapidlint.semantic.types import task_types

    types = ctx.analysis(task_types)
    types.ensure(file)
    written = set()
    for s in iter_statements(loop.body):
        if isinstance(s, ast.Assignment):
            base = s.target
            while isinstance(base, (ast.Index, ast.Component)):
                base = base.base
            if isinstance(base, ast.NameRef):
                written.add(base.name.key)
    out: list[str] = []
    for node in iter_nodes(loop.condition):
        if not isinstance(node, ast.NameRef) or node.name.key in written:
            continue
        sym = types.symbol_of(node)
        if sym is None or sym.kind != "data":
            continue
        if (sym.storage == "PERS" or (sym.type or "").startswith("signal")) and sym.name not in out:
            out.append(sym.name)
    return out
