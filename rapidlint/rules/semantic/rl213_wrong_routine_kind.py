from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.names_refs import CALL, DATA, FUNC, TRAP, WRITE, task_references


class WrongRoutineKind(Rule):
    """A name used as the wrong kind of thing: a FUNC called as a procedure, a PROC in an expression, data called.

    ## What
    RAPID has three kinds of routine with fixed uses: a PROC (or built-in instruction) is a statement, a FUNC (or
    built-in function) is called inside an expression and returns a value, a TRAP runs only when an interrupt
    CONNECTed to it fires. Reported: a FUNC or data object called as a statement, a PROC or data called in an
    expression, a TRAP called, a routine or type read as a value, and CONNECT to something that is not a TRAP.

    ## Why
    The controller rejects these when the module is loaded. Generators mix them up: `CTime;` as a statement,
    `x := MoveL(...)`, a FUNC used without parentheses.

    ## Example
    ```rapid
    FUNC num area(num w, num h)
      RETURN w * h;
    ENDFUNC
    PROC main()
      area 2, 3;          ! a FUNC called as a procedure
    ENDPROC
    ```

    ## Fix
    Use a FUNC's value (`a := area(2, 3);`), call a PROC as a statement, CONNECT interrupts to a TRAP.
    """

    code = "RL213"
    name = "wrong-routine-kind"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "FUNC called as a procedure, PROC used in an expression, or similar"
    examples_pass = ("MODULE m\n  VAR num a;\n  FUNC num area(num w, num h)\n    RETURN w * h;\n  ENDFUNC\n"
                     "  PROC main()\n    a := area(2, 3);\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  FUNC num area(num w, num h)\n    RETURN w * h;\n  ENDFUNC\n"
                     "  PROC main()\n    area 2, 3;\n  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  VAR num a;\n  PROC pick()\n    Stop;\n  ENDPROC\n"
                     "  PROC main()\n    a := pick();\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        refs = ctx.analysis(task_references)
        for ref in refs.mismatched:
            if ref.file is not ctx.file or (ref.damaged and ref.key in ref.file.lost_names):
                continue
            text = _explain(ref)
            if text is not None:
                message, hint = text
                yield Violation(message, ref.name.span, hint=hint,
                                related=_declared(ref.symbol))


def _what(sym) -> str:
    kind = sym.kind
    if kind == "routine":
        return {"PROC": "a PROC", "FUNC": "a FUNC", "TRAP": "a TRAP"}[sym.routine_kind]
    if kind == "builtin-routine":
        return "a built-in instruction" if sym.routine_kind == "instruction" else "a built-in function"
    if kind in ("record", "alias", "builtin-type"):
        return "a data type"
    if kind == "signal":
        return "an I/O signal"
    if kind == "for":
        return "a FOR variable"
    if kind == "label":
        return "a label"
    typ = sym.type or "data"
    article = "an" if typ[0] in "aeiou" else "a"
    return f"{article} {typ} {'parameter' if kind == 'param' else 'data object'}"


def _explain(ref):
    sym = ref.symbol
    name = ref.name.text
    what = _what(sym)
    role = ref.role
    if role == CALL:
        if sym.is_function:
            ret = f" (it returns {sym.type})" if sym.type else ""
            return (f"`{name}` is {what}{ret} and cannot be called as a procedure statement",
                    f"use its value, e.g. `result := {sym.name}(...);`")
        if sym.kind == "routine" and sym.routine_kind == "TRAP":
            return (f"`{name}` is a TRAP and cannot be called", "a TRAP runs when an interrupt connected to it "
                    f"fires: `CONNECT intr WITH {sym.name};` then ISignalDI/ITimer …")
        return (f"`{name}` is {what}, not a procedure", "only a PROC or a built-in instruction can be a statement; "
                "for a procedure whose name is in a string use late binding: `%procName%;`")
    if role == FUNC:
        if sym.is_procedure:
            return (f"`{name}` is {what} and cannot be used in an expression: it returns no value",
                    f"call it as a statement (`{sym.name} …;`), or write a FUNC that returns the value")
        if sym.kind == "routine" and sym.routine_kind == "TRAP":
            return (f"`{name}` is a TRAP and cannot be called", None)
        if sym.dims:
            return (f"`{name}` is an array, not a function", f"index arrays with braces: `{sym.name}{{i}}`")
        return (f"`{name}` is {what}, not a function", None)
    if role in (DATA, WRITE):
        if sym.is_function:
            return (f"`{name}` is {what}; a function's value needs a call with parentheses",
                    f"write `{sym.name}(...)`")
        return (f"`{name}` is {what} and has no value", None)
    if role == TRAP:
        return (f"CONNECT needs a TRAP routine, but `{name}` is {what}",
                f"declare `TRAP {name} … ENDTRAP`, or connect the interrupt to an existing TRAP")
    return None


def _declared(sym):
    if sym.file is not None and sym.span is not None:
        return ((f"declaration of {sym.name}", sym.span, sym.file),)
    return ()
