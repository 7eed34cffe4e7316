from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.names_args import bound_types
from rapidlint.semantic.names_refs import task_references
from rapidlint.syntax import ast

# Interrupt triggers also accept 2 (edge: both transitions).
_EDGE_OK = frozenset({"isignaldi", "isignaldo"})


class DigitalValueNotBinary(Rule):
    """A digital value other than 0 or 1 given to SetDO, WaitDI, WaitDO, MoveLDO and other `dionum` parameters.

    ## What
    A digital signal is 0 or 1. A constant value (a literal, or a CONST with a literal value) passed for a
    `dionum` parameter that is anything else is reported; `ISignalDI`/`ISignalDO` also accept 2 (edge).

    ## Why
    The controller stops with a value error at run time; a generated `SetDO doGrip, 100;` (a percentage) or
    `WaitDI diPart, TRUE;` is a misunderstanding of digital I/O.

    ## Example
    ```rapid
    SetDO doVacuum, 2;
    ```

    ## Fix
    Write 0 or 1; for a level use an analog (`SetAO`) or group signal (`SetGO`).
    """

    code = "RL222"
    name = "digital-value-not-binary"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "Digital signal value other than 0 or 1"
    examples_pass = ("MODULE m\n  VAR signaldo doVacuum;\n  PROC main()\n    SetDO doVacuum, 1;\n"
                     "    SetDO doVacuum, 0;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  VAR signaldo doVacuum;\n  PROC main()\n    SetDO doVacuum, 2;\n"
                     "  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        refs = ctx.analysis(task_references)
        table = refs.table
        for io in refs.io_calls:
            if io.file is not ctx.file:
                continue
            call = io.call
            allowed = (0.0, 1.0, 2.0) if io.callee.key in _EDGE_OK else (0.0, 1.0)
            for arg in call.args:
                if arg.value is None:
                    continue
                types = bound_types(io.callee.node, call.args, arg)
                if not types or "dionum" not in types:
                    continue
                value = _constant(arg.value, table, io)
                if value is None or value in allowed:
                    continue
                shown = " ".join(ctx.file.span_text(arg.value.span).split())
                if len(shown) > 40:
                    shown = shown[:37] + "…"
                yield Violation(
                    f"{io.callee.name} is given the digital value {shown}"
                    + (f" (= {value:g})" if shown.strip() != f"{value:g}" else "")
                    + f"; a digital signal is {' or '.join(f'{v:g}' for v in allowed)}",
                    arg.value.span,
                    hint="write 1 (on) or 0 (off); for a level use an analog (SetAO) or group (SetGO) signal")


def _constant(expr, table, io):
    """The numeric value of a constant expression: a literal, -literal, TRUE/FALSE, or a CONST/built-in constant."""
    sign = 1.0
    while isinstance(expr, (ast.Paren, ast.Unary)):  # a loop, not recursion: generated code nests deeply
        if isinstance(expr, ast.Paren):
            expr = expr.inner
        elif expr.op == "-":
            sign, expr = -sign, expr.operand
        elif expr.op == "+":
            expr = expr.operand
        else:
            return None
    value = _plain_constant(expr, table, io)
    return sign * value if value is not None else None


def _plain_constant(expr, table, io):
    if isinstance(expr, ast.NumLit):
        return float(expr.value)
    if isinstance(expr, ast.BoolLit):
        return 1.0 if expr.value else 0.0
    if isinstance(expr, ast.NameRef):
        sym = table.lookup(expr.name.text, file=io.file, routine=io.routine, at=expr.span.start, module=io.module)
        if sym is None or sym.storage != "CONST":
            return None
        if sym.kind == "data" and isinstance(sym.node.init, ast.NumLit):
            return float(sym.node.init.value)
        if sym.kind == "builtin-data" and isinstance(sym.node.value, (int, float)) and not isinstance(
                sym.node.value, bool):
            return float(sym.node.value)
    return None
