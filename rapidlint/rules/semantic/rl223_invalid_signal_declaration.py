from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation, replace
from rapidlint.semantic.io import signal_kind_of_type
from rapidlint.syntax import ast
from rapidlint.syntax.ast import Span


class InvalidSignalDeclaration(Rule):
    """Signal data declared with an initial value, or as PERS or CONST.

    ## What
    Signals of the I/O configuration are predefined and need no declaration. Signal data declared in RAPID
    (`signaldi`, `signaldo`, `signalai`, `signalao`, `signalgi`, `signalgo`) is an alias bound at run time with
    `AliasIO`: it is declared `VAR` (or `LOCAL VAR`) without an initial value. An initial value, `PERS` or
    `CONST` is reported. Parameters (`VAR signaldo sig`) are fine, and so are routine-level declarations: ABB's own
    YuMi gripper driver declares `VAR signalgo` inside a routine and binds it with AliasIO there.

    ## Why
    Signal data cannot be assigned or initialised; the controller rejects such declarations. Generated programs
    write `VAR signaldo doGrip := 1;` or `CONST signaldi diStart := "DI_1";`.

    ## Example
    ```rapid
    VAR signaldo doGrip := 0;
    ```

    ## Fix
    Use the configured signal directly, or declare `VAR signaldo doGrip;` and bind it with `AliasIO "DO_1", doGrip;`
    before use.
    """

    code = "RL223"
    name = "invalid-signal-declaration"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Signal data with an initial value, or declared PERS or CONST"
    fixable = True
    examples_pass = ("MODULE m\n  VAR signaldo doGrip;\n  PROC main()\n    AliasIO \"DO_1\", doGrip;\n"
                     "    SetDO doGrip, 1;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  VAR signaldo doGrip := 0;\n  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n",
                     "MODULE m\n  PERS signaldi diStart;\n  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n")

    def check(self, ctx):
        for module in ctx.file.modules:
            for item in module.items:
                if isinstance(item, ast.DataDecl):
                    yield from self._decl(ctx.file, item)
                elif isinstance(item, ast.Routine):
                    for d in item.decls:
                        yield from self._decl(ctx.file, d)

    def _decl(self, f, d: ast.DataDecl):
        kind = signal_kind_of_type(d.type.text)
        if kind is None:
            return
        t = d.type.text
        if d.storage != "VAR":
            yield Violation(
                f"signal data `{d.name.text}` is declared {d.storage}; signal data can only be VAR", d.name.span,
                hint=f"declare `VAR {t} {d.name.text};` and bind it with AliasIO, or use the configured signal "
                     "directly",
                fix=_storage_fix(f, d))
        if d.init is not None:
            start = _assign_start(f, d)
            yield Violation(
                f"signal data `{d.name.text}` has an initial value; signals cannot be initialised or assigned",
                d.init.span,
                hint=f"remove the value; bind the variable to a configured signal with "
                     f"`AliasIO \"<signal>\", {d.name.text};`",
                fix=replace(Span(start, d.init.span.end, d.init.span.index), "",
                            f"remove the initial value of {d.name.text}") if start is not None else None)


def _assign_start(f, d):
    # The `:=` before the initial value (with the blanks before it), so that removing it leaves `VAR t name;`.
    text = f.text
    i = text.rfind(":=", d.name.span.end, d.init.span.start)
    if i < 0:
        return None
    while i > d.name.span.end and text[i - 1] in " \t":
        i -= 1
    return i


def _storage_fix(f, d):
    text = f.text
    i = text.find(d.storage, d.span.start, d.type.span.start)
    if i < 0 and d.storage:
        lowered = text[d.span.start:d.type.span.start].upper()
        j = lowered.find(d.storage)
        i = d.span.start + j if j >= 0 else -1
    if i < 0:
        return None
    return replace(Span(i, i + len(d.storage), d.span.index), "VAR", f"declare {d.name.text} as VAR", unsafe=True)
