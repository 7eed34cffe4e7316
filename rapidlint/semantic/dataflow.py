"""Data flow inside one routine: an abstract interpretation of the values its data can hold at each statement.

One forward walk over the structured statements of a routine carries a *flow*: a short list of states, each
mapping the routine's trackable data to an abstract value (:mod:`rapidlint.semantic.absvalues`) with the reason it
holds it ("assigned at line 3"). Keeping a few states apart instead of joining them at once lets a later test use
what an earlier branch established (``IF c THEN a := 1; b := 2; ELSE a := -1; b := -2; ENDIF`` then
``IF a < 0 THEN`` knows ``b = -2``); past :data:`MAX_STATES` they are joined into one.

What is tracked — only what nothing outside the routine can change between two statements:

* routine VAR data (its initial value, or the type's default when it has none) and CONST data;
* parameters passed by value (a :class:`~absvalues.Token` on entry: unknown, but equal to itself);
* FOR counters (the range of their progression);
* whether each optional parameter is present (refined by ``Present(p)``; present ⇒ its alternatives are absent).

Module data, PERS and VAR/INOUT/PERS parameters are never tracked: another task, a TRAP or any called routine may
change them. A write (assignment, CONNECT, an argument bound to a VAR/INOUT/PERS parameter, any argument of an
unknown routine or of a late-bound call) replaces the value. Conditions refine the states of their branches (IF,
ELSEIF, compact IF, WHILE, TEST/CASE). Loops are widened before their first iteration: whatever the body (or the
condition) may write is unknown at the head, which is a fixed point at once, so every statement is walked once.

Control transfers are handled conservatively: a label that a GOTO targets starts from the *generic* state (only
data written nowhere in the routine keeps its value), handlers start from it too, data written in an ERROR
handler that can RETRY or TRYNEXT is not tracked at all, and a RAISE that the handler resumes continues from the
generic state. RETURN, EXIT, GOTO, RETRY, TRYNEXT, RAISE, ExitCycle end a path.

Per the RAPID manual a FOR loop runs while its counter lies between the start and end values (either order,
inclusive), so its body always runs at least once: ``FOR i FROM 1 TO 0`` is *not* an empty loop (the execution
tier's interpreter does the same).

The walk yields the findings of several rules (constant conditions, dead branches and code, static index
out-of-bounds, absent optional parameters); :func:`task_dataflow` computes each routine once per task.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from rapidlint.semantic import absvalues as av
from rapidlint.semantic.absvalues import Range, Token
from rapidlint.semantic.flow import ENDS_CYCLE, RAISING_CALLS, MAX_DEPTH, is_true_literal, iter_nodes, \
    iter_statements, routine_bodies, written_arguments
from rapidlint.semantic.types import task_types
from rapidlint.semantic.values import UNKNOWN, _index, is_number
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile, TaskContext
    from rapidlint.semantic.symbols import Symbol
    from rapidlint.semantic.types import TaskTypes

MAX_STATES = 6  # states kept apart per program point before they are joined
MAX_EXPR_DEPTH = 60

_DEFAULTS = {"num": 0.0, "dnum": 0.0, "bool": False, "string": ""}


@dataclass(frozen=True, slots=True)
class Fact:
    value: Any
    why: str  # "assigned at line 3", "its initial value (line 2)" …


State = dict  # key → Fact; a missing key is UNKNOWN


# --------------------------------------------------------------------------------------------------- results


@dataclass(slots=True)
class ConstantCondition:
    """A condition with the same truth value on every path that reaches it."""

    node: ast.Node  # the condition expression
    statement: ast.Node  # IF, CompactIf or WHILE
    value: bool
    reasons: list[str]  # why, one sentence per datum read
    only_constants: bool  # reads no routine data: literals, CONST data, Present() only


@dataclass(slots=True)
class DeadCode:
    """The first statement of a run that can never run, and why."""

    statement: ast.Node
    kind: str  # "after" (a statement that leaves), "branch" (a condition that never holds), "else", "case"
    cause: ast.Node  # the statement that leaves, or the condition / TEST
    reasons: list[str] = field(default_factory=list)
    configuration: bool = False  # decided by CONST data alone (a configuration switch), not by routine data


@dataclass(slots=True)
class IndexProblem:
    """An array index outside the declared dimension on every path (``certain``) or on some iteration/path."""

    node: ast.Node  # the index expression
    array: str  # the array as written
    dimension: int  # 1-based
    size: int
    value: Any  # the index value (a number or a Range)
    certain: bool
    reasons: list[str]


@dataclass(slots=True)
class AbsentUse:
    """A use of an optional parameter that is absent on every path (``always``) or on some path."""

    ref: ast.NameRef
    param: "Symbol"
    always: bool
    reasons: list[str]


@dataclass(slots=True)
class RoutineFlow:
    conditions: list[ConstantCondition] = field(default_factory=list)
    dead: list[DeadCode] = field(default_factory=list)
    indexes: list[IndexProblem] = field(default_factory=list)
    absent: list[AbsentUse] = field(default_factory=list)
    present: set[int] = field(default_factory=set)  # ids of optional-parameter uses present on every path


class DataFlow:
    """The per-task cache: :meth:`of` analyses a routine the first time it is asked."""

    def __init__(self, types: "TaskTypes"):
        self.types = types
        self._done: dict[int, RoutineFlow] = {}

    def of(self, r: ast.Routine, file: "ParsedFile") -> RoutineFlow:
        hit = self._done.get(id(r))
        if hit is None:
            self.types.ensure(file)
            hit = self._done[id(r)] = RoutineFlow() if r.syntax_errors else _Walker(r, file, self.types).run()
        return hit


def task_dataflow(tctx: "TaskContext") -> DataFlow:
    return DataFlow(tctx.analysis(task_types))


# ---------------------------------------------------------------------------------------------------- walker


def _strip(e: ast.Node) -> ast.Node:
    while isinstance(e, ast.Paren):
        e = e.inner
    return e


def _sig(v: Any) -> Any:
    if isinstance(v, list):
        return tuple(_sig(x) for x in v)
    if isinstance(v, bool):
        return ("b", v)
    if is_number(v):
        return float(v)
    return v


def _base_ref(e: ast.Node) -> ast.NameRef | None:
    while isinstance(e, (ast.Index, ast.Component, ast.Paren)):
        e = e.inner if isinstance(e, ast.Paren) else e.base
    return e if isinstance(e, ast.NameRef) else None


class _Walker:
    def __init__(self, r: ast.Routine, file: "ParsedFile", types: "TaskTypes"):
        self.r = r
        self.file = file
        self.types = types
        self.out = RoutineFlow()
        self.text = types.lower_text(file)
        self._keys: dict[int, Any] = {}
        self._written: dict[int, frozenset] = {}
        self._generic: State | None = None
        self.targets = {s.label.key for body in routine_bodies(r) for s in iter_statements(body)
                        if isinstance(s, ast.Goto)}
        error = r.handler("ERROR")
        self.resumes = error is not None and any(isinstance(s, ast.TryNext) for s in iter_statements(error.body))
        # params: key → symbol; optional ones; alternatives of each optional parameter
        self.params: dict[str, "Symbol"] = {}
        self.optional: dict[str, "Symbol"] = {}
        self.siblings: dict[str, list[str]] = {}
        for k, syms in types.symbols.routine_symbols(r).items():
            for sym in syms:
                if sym.kind == "param" and sym.routine is r:
                    self.params[k] = sym
        for group in r.params:
            names = [p.name.key for p in group.alternatives if isinstance(p, ast.Param)]
            for p in group.alternatives:
                if isinstance(p, ast.Param) and group.optional and p.name.key in self.params:
                    if not p.is_switch:
                        self.optional[p.name.key] = self.params[p.name.key]
                    self.siblings[p.name.key] = [n for n in names if n != p.name.key]
        self._opt_names = re.compile(r"\b(?:" + "|".join(re.escape(k) for k in self.optional) + r")\b") \
            if self.optional else None
        # Function calls that may write routine data, by position (found once from the task's call sites).
        self._call_writes: list[tuple[int, int, ast.Node]] = sorted(
            (site.node.span.start, site.node.span.end, site.node) for site in types.calls_in(file)
            if site.routine is r and isinstance(site.node, ast.Call) and _writes(types, site.node))
        self._call_starts = [c[0] for c in self._call_writes]
        self.volatile: set = set()
        for h in r.handlers:
            if h.kind == "ERROR" and any(isinstance(s, (ast.Retry, ast.TryNext)) for s in iter_statements(h.body)):
                self.volatile |= self.written(h.body)

    # -- what is tracked -------------------------------------------------------------------------------------

    def key(self, ref: ast.NameRef) -> Any:
        """The state key of a tracked name reference, or None."""
        hit = self._keys.get(id(ref), 0)
        if hit != 0:
            return hit
        sym = self.types.symbol_of(ref)
        k = None
        if sym is not None and sym.routine is self.r:
            if sym.kind == "data" and sym.storage == "VAR" and isinstance(sym.node, ast.DataDecl):
                k = id(sym)
            elif sym.kind == "param" and sym.storage is None:
                k = id(sym)
            elif sym.kind == "for":
                k = id(sym)
        if k is not None and k in self.volatile:
            k = None
        self._keys[id(ref)] = k
        return k

    def written(self, stmts: list) -> frozenset:
        """Keys that the statements may write (cached per statement list)."""
        hit = self._written.get(id(stmts))
        if hit is not None:
            return hit
        out: set = set()
        if stmts:
            for s in iter_statements(stmts):
                if isinstance(s, (ast.Assignment, ast.Connect)):
                    self._add_target(s.target, out)
                elif isinstance(s, (ast.ProcCall, ast.LateCall)):
                    for a in _writes(self.types, s):
                        self._add_target(a.value, out)
            start, end = stmts[0].span.start, stmts[-1].span.end
            for call in self._calls_between(start, end):
                for a in _writes(self.types, call):
                    self._add_target(a.value, out)
        hit = self._written[id(stmts)] = frozenset(out)
        return hit

    def _add_target(self, e: ast.Node, out: set) -> None:
        ref = _base_ref(e)
        if ref is not None:
            k = self.key(ref)
            if k is not None:
                out.add(k)
            sym = self.types.symbol_of(ref)
            if sym is not None and sym.kind == "param" and sym.key in self.optional:
                out.add(("p", sym.key))  # assigning an optional parameter: its presence is no longer known

    def _calls_between(self, start: int, end: int) -> list[ast.Node]:
        i = bisect.bisect_left(self._call_starts, start)
        out = []
        while i < len(self._call_writes) and self._call_writes[i][0] < end:
            out.append(self._call_writes[i][2])
            i += 1
        return out

    # -- states ------------------------------------------------------------------------------------------------

    def entry(self) -> State:
        st: State = {}
        for group in self.r.params:
            for p in group.alternatives:
                if isinstance(p, ast.Param) and p.mode is None and p.name.key in self.params:
                    k = id(self.params[p.name.key])
                    if k not in self.volatile:
                        st[k] = Fact(Token(("param", p.name.text)), "the value passed by value on the call")
        for sym_list in self.types.symbols.routine_symbols(self.r).values():
            for sym in sym_list:
                d = sym.node
                if sym.kind != "data" or not isinstance(d, ast.DataDecl) or d.storage != "VAR" or id(sym) in \
                        self.volatile:
                    continue
                line = self.line(d)
                if d.init is not None:
                    v = self.types.value_in(d.init, self.file, self.r)
                    if v is not UNKNOWN:
                        st[id(sym)] = Fact(v, f"its initial value (line {line})")
                elif not d.dims and d.type.key in _DEFAULTS:
                    v = _DEFAULTS[d.type.key]
                    st[id(sym)] = Fact(v, f"the default of a VAR declared without a value (line {line})")
        return st

    def generic(self) -> State:
        """What holds anywhere in the routine: the entry values of data written nowhere; no presence known."""
        if self._generic is None:
            everything: set = set()
            for body in routine_bodies(self.r):
                everything |= self.written(body)
            self._generic = {k: f for k, f in self.entry().items() if k not in everything}
        return dict(self._generic)

    def line(self, node: ast.Node) -> int:
        return self.file.location(node.span).line

    @staticmethod
    def merge(flow: list[State]) -> list[State]:
        if len(flow) <= 1:
            return flow
        seen: dict[tuple, int] = {}
        out: list[State] = []
        for st in flow:
            sig = tuple(sorted(((repr(k), _sig(f.value)) for k, f in st.items()), key=lambda x: x[0]))
            i = seen.get(sig)
            if i is None:
                seen[sig] = len(out)
                out.append(st)
            else:
                prev = out[i]
                if any(prev[k].why != st[k].why for k in st):
                    out[i] = {k: f if f.why == st[k].why else Fact(f.value, "so on every path that reaches it")
                              for k, f in prev.items()}
        if len(out) <= MAX_STATES:
            return out
        first, rest = out[0], out[1:]
        joined: State = {}
        for k, f in first.items():
            v, why = f.value, f.why
            for st in rest:
                g = st.get(k)
                if g is None:
                    v = UNKNOWN
                    break
                v = av.join(v, g.value)
                if g.why != why:
                    why = "so on every path that reaches it"
                if v is UNKNOWN:
                    break
            if v is not UNKNOWN:
                joined[k] = Fact(v, why)
        return [joined]

    # -- expressions ------------------------------------------------------------------------------------------

    def ev(self, e: ast.Node, st: State, depth: int = 0) -> Any:  # noqa: C901 - one case per node class
        if depth > MAX_EXPR_DEPTH:
            return UNKNOWN
        t = type(e)
        if t is ast.NumLit:
            return float(e.value)
        if t is ast.BoolLit:
            return bool(e.value)
        if t is ast.StrLit:
            return e.value
        if t is ast.NameRef:
            k = self.key(e)
            if k is not None:
                f = st.get(k)
                return f.value if f is not None else UNKNOWN
            sym = self.types.symbol_of(e)
            if sym is not None and sym.storage == "CONST" and sym.kind in ("data", "builtin-data"):
                return self.types.symbol_value(sym)
            return UNKNOWN
        if t is ast.Paren:
            return self.ev(e.inner, st, depth + 1)
        if t is ast.Unary:
            return av.unary(e.op.upper(), self.ev(e.operand, st, depth + 1))
        if t is ast.Binary:
            return av.binary(e.op, self.ev(e.left, st, depth + 1), self.ev(e.right, st, depth + 1))
        if t is ast.Call:
            return self.call_value(e, st)
        if t is ast.Index:
            base = self.ev(e.base, st, depth + 1)
            if not isinstance(base, list):
                return UNKNOWN
            idx = [self.ev(i, st, depth + 1) for i in e.indices]
            if any(not av.known(i) for i in idx):
                return UNKNOWN
            return _index(base, idx)
        if t is ast.Component:
            base = self.ev(e.base, st, depth + 1)
            if not isinstance(base, list):
                return UNKNOWN
            return self.types._component_value(e, base)
        if t is ast.Aggregate:
            items = [self.ev(i, st, depth + 1) for i in e.items]
            return items if items and all(av.known(i) for i in items) else UNKNOWN
        return UNKNOWN

    def call_value(self, e: ast.Call, st: State) -> Any:
        key = e.name.key
        if key == "present" and len(e.args) == 1:
            p = self.present_param(e)
            if p is not None:
                f = st.get(("p", p))
                return f.value if f is not None else Token(("present", self.params[p].name))
        if key == "dim" and len(e.args) == 2 and e.args[0].value is not None and e.args[1].value is not None:
            shape = self.types.of(e.args[0].value).shape
            k = self.ev(e.args[1].value, st)
            if is_number(k) and k == int(k) and 1 <= k <= len(shape) and shape[int(k) - 1] is not None:
                return float(shape[int(k) - 1])
        return UNKNOWN

    def present_param(self, e: ast.Call) -> str | None:
        v = e.args[0].value
        if isinstance(v, ast.NameRef) and v.name.key in self.params and \
                self.types.symbol_of(v) is self.params[v.name.key] and self.params[v.name.key].optional:
            return v.name.key
        return None

    # -- refinement ------------------------------------------------------------------------------------------

    def split(self, cond: ast.Node, flow: list[State]) -> tuple[list[State], list[State]]:
        yes, no = [], []
        for st in flow:
            yes += self.refine(cond, True, st, 0)
            no += self.refine(cond, False, st, 0)
        return self.merge(yes), self.merge(no)

    def refine(self, e: ast.Node, t: bool, st: State, depth: int) -> list[State]:  # noqa: C901
        v = self.ev(e, st)
        if isinstance(v, bool):
            return [st] if v is t else []
        if depth > MAX_EXPR_DEPTH:
            return [st]
        e = _strip(e)
        why = f"the condition at line {self.line(e)} {'holds' if t else 'fails'} on this path"
        if isinstance(e, ast.Unary) and e.op.upper() == "NOT":
            return self.refine(e.operand, not t, st, depth + 1)
        if isinstance(e, ast.Binary):
            op = e.op.upper()
            if op in ("AND", "OR"):
                both = (op == "AND") == t  # both sides have the value t
                if both:
                    return [s2 for s1 in self.refine(e.left, t, st, depth + 1)
                            for s2 in self.refine(e.right, t, s1, depth + 1)]
                return self.refine(e.left, t, st, depth + 1) + [
                    s2 for s1 in self.refine(e.left, not t, st, depth + 1)
                    for s2 in self.refine(e.right, t, s1, depth + 1)]
            if op in ("=", "<>", "<", "<=", ">", ">="):
                return [self.narrow(e, op, t, st, why)]
        if isinstance(v, Token):
            return [self.substitute(st, v, t, why)]
        if isinstance(e, ast.NameRef):
            k = self.key(e)
            if k is not None:
                out = dict(st)
                out[k] = Fact(t, why)
                return [out]
        return [st]

    def substitute(self, st: State, tok: Token, value: Any, why: str) -> State:
        out = {k: (Fact(value, why) if f.value == tok else f) for k, f in st.items()}
        if tok.key[0] == "present" and isinstance(value, bool):
            line = why.split("line ", 1)[-1].split(" ", 1)[0]  # the line of the test, from refine's sentence
            self.set_presence(out, tok.key[1].lower(), value,
                              f"Present({tok.key[1]}) is {'TRUE' if value else 'FALSE'} on this path (line {line})")
        return out

    def set_presence(self, st: State, p: str, present: bool, why: str) -> None:
        st[("p", p)] = Fact(present, why)
        if present:
            for other in self.siblings.get(p, ()):
                st[("p", other)] = Fact(False, f"its alternative `{self.params[p].name}` is present: {why}")

    def narrow(self, e: ast.Binary, op: str, t: bool, st: State, why: str) -> State:
        if not t:
            op = {"=": "<>", "<>": "=", "<": ">=", "<=": ">", ">": "<=", ">=": "<"}[op]
        for side, other, flipped in ((e.left, e.right, False), (e.right, e.left, True)):
            side = _strip(side)
            if not isinstance(side, ast.NameRef):
                continue
            k = self.key(side)
            if k is None:
                continue
            c = self.ev(other, st)
            if not av.known(c):
                continue
            if flipped:
                op = {"<": ">", "<=": ">=", ">": "<", ">=": "<="}.get(op, op)
            cur = st.get(k)
            cur_v = cur.value if cur is not None else UNKNOWN
            new: Any = UNKNOWN
            if op == "=":
                new = c
            elif op == "<>" and isinstance(c, bool):
                new = not c
            elif op in ("<", "<=", ">", ">=") and is_number(c):
                lo, hi = av.bounds(cur_v) or (float("-inf"), float("inf"))
                if op in ("<", "<="):
                    hi = min(hi, float(c))
                else:
                    lo = max(lo, float(c))
                new = Range(lo, hi) if lo < hi else float(lo) if lo == hi else UNKNOWN
            if new is UNKNOWN:
                return st
            if isinstance(cur_v, Token):
                return self.substitute(st, cur_v, new, why)
            out = dict(st)
            out[k] = Fact(new, why)
            return out
        return st

    # -- reasons -----------------------------------------------------------------------------------------------

    def reasons(self, e: ast.Node, flow: list[State]) -> tuple[list[str], bool]:
        """One sentence per datum the expression reads whose value is known; and whether it reads no routine
        data at all (only literals, CONST data and Present)."""
        out: list[str] = []
        only_constants = True
        seen: set = set()
        for n in iter_nodes(e):
            if isinstance(n, ast.Call) and n.name.key == "present" and len(n.args) == 1:
                p = self.present_param(n)
                if p is not None and p not in seen:
                    seen.add(p)
                    facts = [st.get(("p", p)) for st in flow]
                    if facts and all(f is not None for f in facts):
                        word = "present" if facts[0].value else "absent"
                        out.append(f"`{self.params[p].name}` is {word} here: {_why(facts)}")
            if not isinstance(n, ast.NameRef) or n.name.key in seen:
                continue
            k = self.key(n)
            if k is not None:
                only_constants = False
                seen.add(n.name.key)
                facts = [st.get(k) for st in flow]
                if facts and all(f is not None and isinstance(f.value, Token) and
                                     f.value.key == ("param", self.params.get(n.name.key, n).name) for f in facts):
                    continue  # a parameter still holding what was passed: nothing to explain
                if facts and all(f is not None for f in facts) and all(
                        av.same(f.value, facts[0].value) for f in facts):
                    why = _why(facts)
                    if why.startswith(("assigned at", "its initial value", "the default of")):
                        why += ", not changed since"
                    out.append(f"`{n.name.text}` is {_describe(facts[0].value)} here: {why}")
                continue
            sym = self.types.symbol_of(n)
            if sym is not None and sym.storage == "CONST" and sym.kind in ("data", "builtin-data"):
                seen.add(n.name.key)
                v = self.types.symbol_value(sym)
                if v is not UNKNOWN:
                    where = f" (line {self.line_of(sym)})" if sym.span is not None and sym.file is self.file else ""
                    out.append(f"`{n.name.text}` is the constant {av.describe(v)}{where}")
            elif sym is not None and sym.kind not in ("builtin-routine", "routine"):
                only_constants = False
        return out, only_constants

    def line_of(self, sym: "Symbol") -> int:
        return self.file.location(sym.span).line

    # -- uses inside expressions: indexes and optional parameters ------------------------------------------------

    def inspect(self, e: ast.Node | None, flow: list[State], *, target: bool = False) -> None:
        if e is None or not flow:
            return
        start, end = e.span.start, e.span.end
        has_index = self.text.find("{", start, end) >= 0
        has_optional = self._opt_names is not None and self._opt_names.search(self.text, start, end) is not None
        if not (has_index or has_optional):
            return
        skip: set[int] = set()
        if target:
            ref = _base_ref(e)
            if ref is not None:
                skip.add(id(ref))
        for n in iter_nodes(e):
            if isinstance(n, ast.Call):
                for a in n.args:
                    if a.value is not None and (a.kind == "conditional" or n.name.key == "present"):
                        skip.add(id(a.value))
            elif isinstance(n, ast.Index) and has_index:
                self.check_index(n, flow)
            elif isinstance(n, ast.NameRef) and has_optional and id(n) not in skip and n.name.key in self.optional:
                self.check_optional(n, flow)

    def inspect_args(self, call: ast.Node, flow: list[State]) -> None:
        for a in call.args:
            if a.value is None:
                continue
            if a.kind == "conditional":
                continue  # \Arg?p passes the parameter on only when it is present
            self.inspect(a.value, flow)

    def check_optional(self, ref: ast.NameRef, flow: list[State]) -> None:
        sym = self.optional[ref.name.key]
        if self.types.symbol_of(ref) is not sym:
            return
        facts = [st.get(("p", ref.name.key)) for st in flow]
        absent = [f for f in facts if f is not None and f.value is False]
        if not absent:
            if all(f is not None and f.value is True for f in facts):
                self.out.present.add(id(ref))
            return
        always = len(absent) == len(facts)
        self.out.absent.append(AbsentUse(ref, sym, always, [absent[0].why]))

    def check_index(self, n: ast.Index, flow: list[State]) -> None:
        shape = self.types.of(n.base).shape
        if not shape:
            return
        for dim, idx in enumerate(n.indices):
            if dim >= len(shape) or shape[dim] is None:
                continue
            size = shape[dim]
            values = [self.ev(idx, st) for st in flow]
            bad = []
            for v in values:
                if is_number(v) and (v != int(v) or not 1 <= v <= size):  # 1.5 is no index either
                    bad.append(v)
                elif isinstance(v, Range) and v.taken and (v.lo < 1 or v.hi > size):
                    bad.append(v)
            if not bad:
                continue
            certain = len(bad) == len(values) and all(is_number(v) for v in bad)
            reasons, _ = self.reasons(idx, flow) if not isinstance(_strip(idx), ast.NumLit) else ([], True)
            base = _base_ref(n.base)
            name = base.name.text if base is not None else "the array"
            self.out.indexes.append(IndexProblem(idx, name, dim + 1, size, bad[0], certain, reasons))

    def invalidate_calls(self, e: ast.Node | None, flow: list[State]) -> list[State]:
        """Forget data that function calls inside ``e`` may write through their arguments."""
        if e is None or not flow or not self._call_writes:
            return flow
        keys: set = set()
        for call in self._calls_between(e.span.start, e.span.end):
            for a in _writes(self.types, call):
                self._add_target(a.value, keys)
        return self.forget(flow, keys) if keys else flow

    def forget(self, flow: list[State], keys) -> list[State]:
        if not keys:
            return flow
        return self.merge([{k: f for k, f in st.items() if k not in keys} for st in flow])

    # -- statements ------------------------------------------------------------------------------------------

    def run(self) -> RoutineFlow:
        self.seq(self.r.body, [self.entry()], 0)
        for h in self.r.handlers:
            self.seq(h.body, [self.generic()], 0)
        return self.out

    def seq(self, stmts: list, flow: list[State], depth: int, dead: DeadCode | None = None) -> list[State]:
        if depth > MAX_DEPTH:
            return [self.generic()]
        reported = dead is None  # a dead body is reported at its first statement, and only there
        ender: ast.Node | None = None
        for s in stmts:
            if isinstance(s, ast.Label):
                if s.name.key in self.targets:
                    flow, reported, ender = [self.generic()], True, None
                continue
            if not flow:
                if not reported:
                    if dead is not None:
                        dead.statement = s
                        self.out.dead.append(dead)
                    elif ender is not None:
                        self.out.dead.append(DeadCode(s, "after", ender))
                    reported = True
                flow = self.stmt(s, [], depth)  # still walked: a label inside may be a GOTO target
                continue
            flow = self.stmt(s, flow, depth)
            if not flow:
                ender, reported, dead = s, False, None
        return flow

    def stmt(self, s: ast.Node, flow: list[State], depth: int) -> list[State]:  # noqa: C901
        t = type(s)
        if t is ast.Assignment:
            return self.assignment(s, flow)
        if t is ast.ProcCall or t is ast.LateCall:
            if t is ast.LateCall:
                self.inspect(s.target, flow)
            self.inspect_args(s, flow)
            keys: set = set()
            for a in _writes(self.types, s):
                self._add_target(a.value, keys)
            flow = self.forget(flow, keys)
            for a in s.args:
                flow = self.invalidate_calls(a.value, flow)
            if t is ast.ProcCall:
                if s.name.key in ENDS_CYCLE:
                    return []
                if s.name.key in RAISING_CALLS:
                    return [self.generic()] if self.resumes and flow else []
            return flow
        if t is ast.If:
            return self.if_stmt(s, flow, depth)
        if t is ast.CompactIf:
            self.condition(s.condition, s, flow)
            self.inspect(s.condition, flow)
            yes, no = self.split(s.condition, flow)
            yes, no = self.invalidate_calls(s.condition, yes), self.invalidate_calls(s.condition, no)
            reason = self.branch_dead(s.condition, yes, flow)
            return self.merge(self.seq([s.statement], yes, depth + 1, reason) + no)
        if t is ast.While:
            head = self.forget(flow, self.written(s.body) | self._expr_writes(s.condition))
            if not is_true_literal(s.condition):
                self.condition(s.condition, s, head)
            self.inspect(s.condition, head)
            yes, no = self.split(s.condition, head)
            self.seq(s.body, yes, depth + 1, self.branch_dead(s.condition, yes, head))
            return self.invalidate_calls(s.condition, no)
        if t is ast.For:
            return self.for_stmt(s, flow, depth)
        if t is ast.Test:
            return self.test_stmt(s, flow, depth)
        if t in (ast.Return, ast.Raise):
            self.inspect(s.value, flow)
            if t is ast.Raise and self.resumes and flow:
                return [self.generic()]
            return []
        if t in (ast.Exit, ast.Goto, ast.Retry, ast.TryNext):
            return []
        if t is ast.Connect:
            keys = set()
            self._add_target(s.target, keys)
            return self.forget(flow, keys)
        return flow

    def _expr_writes(self, e: ast.Node) -> set:
        keys: set = set()
        for call in self._calls_between(e.span.start, e.span.end):
            for a in _writes(self.types, call):
                self._add_target(a.value, keys)
        return keys

    def assignment(self, s: ast.Assignment, flow: list[State]) -> list[State]:
        self.inspect(s.value, flow)
        self.inspect(s.target, flow, target=True)
        flow = self.invalidate_calls(s.value, flow)
        ref = _base_ref(s.target)
        if ref is None or not flow:
            return flow
        sym = self.types.symbol_of(ref)
        if sym is not None and sym.kind == "param" and sym.key in self.optional:
            flow = self.forget(flow, {("p", sym.key)})
        k = self.key(ref)
        if k is None:
            return flow
        why = f"assigned at line {self.line(s)}"
        out = []
        for st in flow:
            new = dict(st)
            if s.target is ref:
                v = self.ev(s.value, st)
            else:
                v = self.element_update(s.target, st, self.ev(s.value, st))
            if v is UNKNOWN:
                new.pop(k, None)
            else:
                new[k] = Fact(v, why)
            out.append(new)
        return self.merge(out)

    def element_update(self, target: ast.Node, st: State, value: Any) -> Any:
        """The whole value of ``a{i}.c := value``'s variable after the write, when every step is known."""
        path = []
        e = target
        while isinstance(e, (ast.Index, ast.Component)):
            path.append(e)
            e = e.base
        whole = self.ev(e, st)
        if not isinstance(whole, list) or value is UNKNOWN:
            return UNKNOWN
        root = _deep_copy(whole)
        cur: Any = root
        steps: list[int] = []
        for node in reversed(path):
            if isinstance(node, ast.Index):
                for i in node.indices:
                    iv = self.ev(i, st)
                    if not is_number(iv) or iv != int(iv):
                        return UNKNOWN
                    steps.append(int(iv) - 1)
            else:
                comps = self.types.env.components(self.types.of(node.base))
                names = [c[0].lower() for c in comps] if comps else []
                if node.name.key not in names:
                    return UNKNOWN
                steps.append(names.index(node.name.key))
        for j, i in enumerate(steps):
            if not isinstance(cur, list) or not 0 <= i < len(cur):
                return UNKNOWN
            if j == len(steps) - 1:
                cur[i] = value
            else:
                cur = cur[i]
        return root

    def condition(self, cond: ast.Node, stmt: ast.Node, flow: list[State]) -> None:
        if not flow:
            return
        vals = [self.ev(cond, st) for st in flow]
        first = vals[0]
        if not isinstance(first, bool) or any(v is not first for v in vals):
            return
        if isinstance(_strip(cond), ast.BoolLit):
            return  # IF FALSE / IF TRUE is written on purpose; RL285 reports the dead code it makes
        reasons, only_constants = self.reasons(cond, flow)
        self.out.conditions.append(ConstantCondition(cond, stmt, first, reasons, only_constants))

    def branch_dead(self, cond: ast.Node, taken: list[State], before: list[State]) -> DeadCode | None:
        if taken or not before:
            return None
        reasons, only_constants = self.reasons(cond, before)
        return DeadCode(cond, "branch", cond, reasons, only_constants and bool(reasons))

    def else_dead(self, at: ast.Node, last: ast.Node, flow: list[State]) -> DeadCode:
        reasons, only_constants = self.reasons(last, flow)
        return DeadCode(at, "else", last, reasons, only_constants and bool(reasons))

    def if_stmt(self, s: ast.If, flow: list[State], depth: int) -> list[State]:
        out: list[State] = []
        rest = flow
        last = None
        for b in s.branches:
            self.condition(b.condition, s, rest)
            self.inspect(b.condition, rest)
            yes, no = self.split(b.condition, rest)
            yes, no = self.invalidate_calls(b.condition, yes), self.invalidate_calls(b.condition, no)
            dead = self.branch_dead(b.condition, yes, rest)
            if last is not None and flow:  # an earlier condition always holds: this ELSEIF is never tested
                dead = self.else_dead(b.condition, last, flow)
            out += self.seq(b.body, yes, depth + 1, dead)
            if rest and not no:
                last = b.condition
            rest = no
        if s.else_body is not None:
            dead = None
            if last is not None and flow:
                dead = self.else_dead(last, last, flow)
            out += self.seq(s.else_body, rest, depth + 1, dead)
        else:
            out += rest
        return self.merge(out)

    def for_stmt(self, s: ast.For, flow: list[State], depth: int) -> list[State]:
        for e in (s.start, s.stop, s.step):
            self.inspect(e, flow)
        sym = next((x for x in self.types.symbols.for_symbols(self.r) if x.node is s), None)
        head = self.forget(flow, self.written(s.body))
        if sym is not None and head:
            counter = self.progression(s, head)
            why = f"the FOR loop at line {self.line(s)} counts " + (
                f"from {counter.lo:g} to {counter.hi:g}" if isinstance(counter, Range) else
                f"only {av.describe(counter)}")
            head = [({**st, id(sym): Fact(counter, why)} if counter is not UNKNOWN else st) for st in head]
        self.seq(s.body, head, depth + 1)
        if sym is not None:
            head = [{k: f for k, f in st.items() if k != id(sym)} for st in head]
        return self.merge(head)

    def progression(self, s: ast.For, flow: list[State]) -> Any:
        """The values the counter takes, when the bounds are the same known numbers on every path."""
        def one(e: ast.Node | None) -> Any:
            if e is None:
                return None
            vals = [self.ev(e, st) for st in flow]
            return vals[0] if all(is_number(v) and v == vals[0] for v in vals) else UNKNOWN

        a, b, c = one(s.start), one(s.stop), one(s.step)
        if a is UNKNOWN or b is UNKNOWN or c is UNKNOWN:
            return UNKNOWN
        if c is None:
            c = 1.0 if a <= b else -1.0
        if c == 0 or (b - a) * c < 0:
            return float(a)  # the start lies in the range, the next step leaves it: one pass
        n = int((b - a) / c + 1e-9)
        last = a + n * c
        if n == 0:
            return float(a)
        return Range(min(a, last), max(a, last), taken=True)

    def test_stmt(self, s: ast.Test, flow: list[State], depth: int) -> list[State]:
        self.inspect(s.subject, flow)
        out: list[State] = []
        rest = flow
        subject = _strip(s.subject)
        for case in s.cases:
            taken: list[State] = []
            left: list[State] = []
            for st in rest:
                sv = self.ev(s.subject, st)
                hit = False
                open_ = False
                for v in case.values:
                    r = av.binary("=", sv, self.ev(v, st))
                    if r is True:
                        hit = True
                    elif r is not False:
                        open_ = True
                if hit:
                    taken.append(st)
                elif open_:
                    taken.append(self.refine_case(subject, case, st))
                    left.append(self.refine_not_case(subject, case, st))
                else:
                    left.append(st)
            dead = None
            if rest and not taken:
                dead = DeadCode(case, "case", s, self.reasons(s.subject, rest)[0])
            out += self.seq(case.body, self.merge(taken), depth + 1, dead)
            rest = self.merge(left)
        if s.default is not None:
            dead = DeadCode(s, "default", s, self.reasons(s.subject, flow)[0]) if flow and not rest else None
            out += self.seq(s.default, rest, depth + 1, dead)
        else:
            out += rest
        return self.merge(out)

    def refine_case(self, subject: ast.Node, case: ast.Case, st: State) -> State:
        if len(case.values) == 1 and isinstance(subject, ast.NameRef) and self.key(subject) is not None:
            c = self.ev(case.values[0], st)
            if av.known(c):
                return self.narrow(ast.Binary("=", subject, case.values[0], subject.span), "=", True, st,
                                   f"CASE at line {self.line(case)} is taken on this path")
        return st

    def refine_not_case(self, subject: ast.Node, case: ast.Case, st: State) -> State:
        if isinstance(subject, ast.NameRef) and self.key(subject) is not None:
            for v in case.values:
                c = self.ev(v, st)
                if isinstance(c, bool):
                    st = self.narrow(ast.Binary("=", subject, v, subject.span), "=", False, st,
                                     f"CASE at line {self.line(case)} is not taken on this path")
        return st


def _writes(types: "TaskTypes", call: ast.Node) -> list[ast.Argument]:
    """The arguments a call may write. A built-in whose catalog entry is not fully verified (confidence below
    ``high``) may write any of them: such entries have been seen to list an output parameter as IN
    (GetTaskName's ``\\TaskNo``), and a value wrongly kept would make a condition look constant."""
    site = types.call(call) if not isinstance(call, ast.LateCall) else None
    if site is not None and site.signature is not None and site.signature.builtin and \
            site.signature.confidence != "high":
        return [a for a in call.args if a.value is not None and a.kind != "conditional"]
    return written_arguments(types, call, ref=False)


def _deep_copy(v: Any) -> Any:
    return [_deep_copy(x) for x in v] if isinstance(v, list) else v


def _describe(v: Any) -> str:
    if isinstance(v, Token):
        return f"the value passed for `{v.key[1]}`" if v.key[0] == "param" else f"the answer of Present({v.key[1]})"
    return av.describe(v)


def _why(facts: list[Fact]) -> str:
    whys = {f.why for f in facts}
    return facts[0].why if len(whys) == 1 else "so on every path that reaches it"
