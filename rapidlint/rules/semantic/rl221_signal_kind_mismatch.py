from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.io import INPUT_KINDS, KIND_WORDS, signal_kind_of_type
from rapidlint.semantic.names_args import bound_types
from rapidlint.semantic.names_refs import task_references
from rapidlint.syntax import ast

# Instruction families: which member handles which signal kind.
_FAMILIES = (
    {"di": None, "do": "SetDO", "ao": "SetAO", "go": "SetGO"},
    {"di": "WaitDI", "do": "WaitDO", "ai": "WaitAI", "ao": "WaitAO", "gi": "WaitGI", "go": "WaitGO"},
    {"di": "DInput", "do": "DOutput", "ai": "AInput", "ao": "AOutput", "gi": "GInput", "go": "GOutput"},
)
_WRITERS = frozenset({"setdo", "set", "reset", "pulsedo", "invertdo", "setao", "setgo"})


class SignalKindMismatch(Rule):
    """A signal of the wrong kind passed to an I/O instruction or function: an input set, an output waited on as
    an input, an analog signal used as digital.

    ## What
    Each signal parameter takes one kind: `SetDO`, `Set`, `Reset`, `PulseDO` and `InvertDO` a digital output,
    `SetAO` an analog output, `SetGO` a group output, `WaitDI` a digital input, `WaitDO` a digital output,
    `DInput` a digital input … The kind of the argument comes from its declaration (`VAR signaldi`, a
    `signaldo` parameter) or from the I/O configuration (EIO.cfg or the cell's signals). A mismatch is reported
    with the instruction that fits the signal.

    ## Why
    The controller rejects the call (type mismatch) when the module loads; writing an input is impossible, and a
    program that waits on the wrong signal never continues.

    ## Example
    ```rapid
    VAR signaldi diPart;
    PROC main()
      SetDO diPart, 1;   ! an input cannot be set
    ENDPROC
    ```

    ## Fix
    Use the signal of the right kind, or the instruction for this kind (`WaitDI diPart, 1;`).
    """

    code = "RL221"
    name = "signal-kind-mismatch"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Signal of the wrong kind for the I/O instruction (input set, output waited on, analog as digital)"
    examples_pass = ("MODULE m\n  VAR signaldi diPart;\n  VAR signaldo doGrip;\n  PROC main()\n"
                     "    WaitDI diPart, 1;\n    SetDO doGrip, 1;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  VAR signaldi diPart;\n  PROC main()\n    SetDO diPart, 1;\n  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  VAR signaldo doGrip;\n  PROC main()\n    WaitDI doGrip, 1;\n  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  VAR signalao aoSpeed;\n  PROC main()\n    SetDO aoSpeed, 1;\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        refs = ctx.analysis(task_references)
        table = refs.table
        for io in refs.io_calls:
            if io.file is not ctx.file:
                continue
            call = io.call
            callee = io.callee
            for arg in call.args:
                value = arg.value
                if not isinstance(value, ast.NameRef):
                    continue
                types = bound_types(callee.node, call.args, arg)
                if not types:
                    continue
                wanted = {k for k in (signal_kind_of_type(t) for t in types) if k}
                if not wanted or "string" in types:
                    continue
                sym = table.lookup(value.name.text, file=io.file, routine=io.routine, at=value.span.start,
                                   module=io.module)
                kind = signal_kind_of_type(sym.type) if sym is not None and sym.is_data else None
                if kind is None or kind in wanted:
                    continue
                yield Violation(_message(callee, wanted, value.name.text, kind), value.span,
                                hint=_hint(callee.name, wanted, kind))


def _kinds(kinds) -> str:
    return " or ".join(f"{KIND_WORDS[k]} (signal{k})" for k in sorted(kinds))


def _message(callee, wanted, name, kind) -> str:
    return f"{callee.name} expects a {_kinds(wanted)}, but `{name}` is a {KIND_WORDS[kind]} (signal{kind})"


def _hint(callee_name: str, wanted, kind) -> str:
    key = callee_name.lower()
    if key in _WRITERS and kind in INPUT_KINDS:
        return (f"an input is set by the process, not by the program; to wait for it use "
                f"{_FAMILIES[1][kind]}, to read it use the signal in an expression or {_FAMILIES[2][kind]}")
    for family in _FAMILIES:
        members = {v.lower() for v in family.values() if v}
        if key in members or (family is _FAMILIES[0] and key in _WRITERS):
            fitting = family.get(kind)
            if fitting:
                return f"for a {KIND_WORDS[kind]} use {fitting}"
    return f"pass a {_kinds(wanted)}"
