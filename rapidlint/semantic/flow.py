"""Control flow inside one routine: which statements can complete, what is unreachable, which data is read
before it is written, which optional parameters are used without ``Present``.

RAPID's control flow is structured (IF, FOR, WHILE, TEST) plus GOTO to labels of the same routine, RETURN, EXIT,
RAISE and the error-handler statements RETRY/TRYNEXT. The analyses here are deliberately conservative — they run on
programs that work on real controllers and must not invent problems:

* a label that some GOTO targets makes the code after it reachable again;
* RAISE resumes after itself when the routine's ERROR handler contains TRYNEXT;
* an IF/ELSEIF chain one of whose conditions complements an earlier one (``a <= b`` / ``a > b``) always takes a
  branch (:mod:`rapidlint.semantic.conditions`);
* ``WHILE TRUE`` never ends unless its body holds a GOTO; ``Stop`` only pauses, so code after it is reachable;
* data read before it is written is reported only when *no* path could have written it first (loops, labels and
  RETRY make everything written anywhere in them count as possibly written).

Statement recursion is bounded by :data:`MAX_DEPTH`; deeper nesting is treated as "can complete" and not analysed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Iterator

from rapidlint.semantic.conditions import covers_every_case
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile
    from rapidlint.semantic.symbols import Symbol
    from rapidlint.semantic.types import TaskTypes

MAX_DEPTH = 200

# Procedures that never return to the statement after them.
ENDS_CYCLE = frozenset({"exitcycle"})
# Procedures that raise an error, like RAISE.
RAISING_CALLS = frozenset({"errraise", "raisetouser"})


def is_true_literal(e: ast.Node) -> bool:
    while isinstance(e, ast.Paren):
        e = e.inner
    return isinstance(e, ast.BoolLit) and e.value is True


def _if_bodies(stmt: ast.If) -> list[list]:
    out = [b.body for b in stmt.branches]
    if stmt.else_body:
        out.append(stmt.else_body)
    return out


def _test_bodies(stmt: ast.Test) -> list[list]:
    out = [c.body for c in stmt.cases]
    if stmt.default:
        out.append(stmt.default)
    return out


# Dispatch on the node class: these run for every statement and expression node, where isinstance chains cost.
_BODIES = {
    ast.If: _if_bodies,
    ast.For: lambda s: [s.body],
    ast.While: lambda s: [s.body],
    ast.CompactIf: lambda s: [[s.statement]],
    ast.Test: _test_bodies,
}


def nested_bodies(stmt: ast.Node) -> list[list]:
    """The statement lists directly inside a compound statement."""
    f = _BODIES.get(type(stmt))
    return f(stmt) if f is not None else []


def iter_statements(body: list) -> Iterator[ast.Node]:
    """Every statement of ``body`` and of the lists nested in it, in source order (iterative)."""
    stack = list(reversed(body))
    while stack:
        stmt = stack.pop()
        yield stmt
        for inner in reversed(nested_bodies(stmt)):
            stack.extend(reversed(inner))


def statement_expressions(stmt: ast.Node) -> list[ast.Node]:
    """The expressions a statement evaluates itself (not those of nested statements), in source order."""
    if isinstance(stmt, ast.Assignment):
        return [stmt.target, stmt.value]
    if isinstance(stmt, (ast.ProcCall,)):
        return [a.value for a in stmt.args if a.value is not None]
    if isinstance(stmt, ast.LateCall):
        return [stmt.target] + [a.value for a in stmt.args if a.value is not None]
    if isinstance(stmt, ast.If):
        return [b.condition for b in stmt.branches]
    if isinstance(stmt, (ast.CompactIf, ast.While)):
        return [stmt.condition]
    if isinstance(stmt, ast.For):
        return [e for e in (stmt.start, stmt.stop, stmt.step) if e is not None]
    if isinstance(stmt, ast.Test):
        return [stmt.subject] + [v for c in stmt.cases for v in c.values]
    if isinstance(stmt, (ast.Return, ast.Raise)):
        return [stmt.value] if stmt.value is not None else []
    if isinstance(stmt, ast.Connect):
        return [stmt.target]
    return []


def iter_nodes(expr: ast.Node) -> Iterator[ast.Node]:
    """Every node of an expression, pre-order (iterative)."""
    stack = [expr]
    while stack:
        n = stack.pop()
        yield n
        kids = _children(n)
        if kids:
            stack.extend(reversed(kids))


_CHILDREN = {
    ast.Binary: lambda n: [n.left, n.right],
    ast.Unary: lambda n: [n.operand],
    ast.Paren: lambda n: [n.inner],
    ast.Aggregate: lambda n: n.items,
    ast.Index: lambda n: [n.base, *n.indices],
    ast.Component: lambda n: [n.base],
    ast.Call: lambda n: [a.value for a in n.args if a.value is not None],
}


def _children(n: ast.Node) -> list[ast.Node]:
    f = _CHILDREN.get(type(n))
    return f(n) if f is not None else []


def routine_bodies(r: ast.Routine) -> list[list]:
    return [r.body] + [h.body for h in r.handlers]


# ------------------------------------------------------------------------------------------------ reachability


@dataclass(slots=True)
class Reachability:
    """What can run in one routine.

    Attributes:
        falls_through: the end of the routine body can be reached (a FUNC then ends without RETURN value).
        returns: some reachable statement of the body is a RETURN (with ``falls_through``: the routine ends without
            a value only on some paths, not every time it runs).
        dead: first statement of each run of statements that can never run, with the statement that ends the
            run before it.
    """

    falls_through: bool
    dead: list[tuple[ast.Node, ast.Node]] = field(default_factory=list)
    returns: bool = False


def reachability(r: ast.Routine) -> Reachability:
    """Reachability of the body and handlers of ``r`` (see the module docstring for the rules)."""
    targets = {s.label.key for body in routine_bodies(r) for s in iter_statements(body) if isinstance(s, ast.Goto)}
    error = r.handler("ERROR")
    resumes = error is not None and any(isinstance(s, ast.TryNext) for s in iter_statements(error.body))
    walker = _Reach(targets, resumes)
    falls = walker.seq(r.body, 0)
    returns = walker.returns
    for h in r.handlers:
        walker.seq(h.body, 0)
    return Reachability(falls, walker.dead, returns)


class _Reach:
    def __init__(self, targets: set[str], raise_resumes: bool):
        self.targets = targets
        self.raise_resumes = raise_resumes
        self.dead: list[tuple[ast.Node, ast.Node]] = []
        self.returns = False

    def seq(self, stmts: list, depth: int) -> bool:
        if depth > MAX_DEPTH:
            return True
        reachable = True
        ender: ast.Node | None = None
        reported = False
        for s in stmts:
            if isinstance(s, ast.Label):
                if s.name.key in self.targets:
                    reachable, reported = True, False
                continue
            if not reachable:
                if not reported and ender is not None:
                    self.dead.append((s, ender))
                    reported = True
                continue
            reachable = self.stmt(s, depth)
            if not reachable:
                ender = s
        return reachable

    def stmt(self, s: ast.Node, depth: int) -> bool:
        if isinstance(s, ast.Return):
            self.returns = True
            return False
        if isinstance(s, (ast.Exit, ast.Goto, ast.Retry, ast.TryNext)):
            return False
        if isinstance(s, ast.Raise):
            return self.raise_resumes
        if isinstance(s, ast.ProcCall):
            key = s.name.key
            if key in ENDS_CYCLE:
                return False
            if key in RAISING_CALLS:
                return self.raise_resumes
            return True
        if isinstance(s, ast.If):
            results = [self.seq(b.body, depth + 1) for b in s.branches]
            if s.else_body is not None:
                rest = self.seq(s.else_body, depth + 1)
            else:  # no ELSE: the chain falls through unless one branch's condition complements an earlier one
                rest = not covers_every_case([b.condition for b in s.branches])
            return any(results) or rest
        if isinstance(s, ast.CompactIf):
            self.seq([s.statement], depth + 1)
            return True
        if isinstance(s, ast.While):
            self.seq(s.body, depth + 1)
            if is_true_literal(s.condition):
                return any(isinstance(x, ast.Goto) for x in iter_statements(s.body))
            return True
        if isinstance(s, ast.For):
            self.seq(s.body, depth + 1)
            return True
        if isinstance(s, ast.Test):
            results = [self.seq(c.body, depth + 1) for c in s.cases]
            rest = self.seq(s.default, depth + 1) if s.default is not None else True
            return any(results) or rest
        return True


# ------------------------------------------------------------------------------------------ definite assignment


# Value types whose default value is part of the normal idiom (an interrupt number is deleted before it is
# connected: `IDelete ir; CONNECT ir WITH t;`).
_IDIOMATIC_DEFAULTS = frozenset({"intnum"})


def unassigned_reads(r: ast.Routine, file: "ParsedFile", types: "TaskTypes") -> list[tuple[ast.NameRef, "Symbol"]]:
    """Reads of routine VAR data (value types, no initialiser) at points no path could have written it.

    Only the first such read of each variable is returned. Writing one component or element counts as writing
    the variable; passing it to a VAR/INOUT/PERS parameter, or to a routine whose parameters are unknown, counts
    as writing it.
    """
    types.ensure(file)
    candidates = _candidates(r, types)
    if not candidates:
        return []
    analysis = _Assign(candidates, types, types.lower_text(file))
    # Function calls in expressions that may write a candidate, by position (found once from the call sites,
    # so written_in never walks expressions).
    for site in types.calls_in(file):
        if site.routine is r and isinstance(site.node, ast.Call):
            keys = analysis._ref_args(site.node)
            if keys:
                analysis.expression_writes.append((site.node.span.start, keys))
    everything = set()
    for body in routine_bodies(r):
        everything |= analysis.written_in(body)
    analysis.all_written = everything
    retries = any(isinstance(s, (ast.Retry, ast.TryNext)) for h in r.handlers for s in iter_statements(h.body))
    start = set(everything) if retries else set()
    analysis.seq(r.body, start, 0)
    body_written = analysis.written_in(r.body)
    for h in r.handlers:
        analysis.seq(h.body, set(body_written) | everything if h.kind != "ERROR" else set(everything), 0)
    return analysis.reports


def _candidates(r: ast.Routine, types: "TaskTypes") -> dict[str, "Symbol"]:
    out: dict[str, "Symbol"] = {}
    env = types.env
    for key, syms in types.symbols.routine_symbols(r).items():
        for sym in syms:
            node = sym.node
            if sym.kind != "data" or not isinstance(node, ast.DataDecl):
                continue
            if node.storage != "VAR" or node.init is not None:
                continue
            if node.type.key in _IDIOMATIC_DEFAULTS:
                continue
            t = env.named(node.type.text, sym.file, node.span.start)
            if t.known and env.value_class(t) == "value":
                out[key] = sym
    return out


class _Assign:
    def __init__(self, candidates: dict[str, "Symbol"], types: "TaskTypes", lower_text: str):
        self.candidates = candidates
        self.types = types
        self.text = lower_text
        self._names = re.compile("|".join(re.escape(k) for k in sorted(candidates, key=len, reverse=True)))
        self.reports: list[tuple[ast.NameRef, "Symbol"]] = []
        self.reported: set[str] = set()
        self.all_written: set[str] = set()
        self._written_cache: dict[int, set[str]] = {}
        self.expression_writes: list[tuple[int, set[str]]] = []
        self._written_args_cache: dict[int, list[ast.Argument]] = {}

    def _mentions(self, start: int, end: int) -> bool:
        """Whether the source text between the offsets contains a candidate's name at all: most code does not,
        and a substring test is much cheaper than walking the syntax tree."""
        return self._names.search(self.text, start, end) is not None

    # -- what a piece of code may write ---------------------------------------------------------------------

    def _candidate(self, ref: ast.NameRef) -> str | None:
        sym = self.candidates.get(ref.name.key)
        if sym is None or self.types.symbol_of(ref) is not sym:
            return None
        return ref.name.key

    def _target(self, e: ast.Node) -> str | None:
        while isinstance(e, (ast.Index, ast.Component)):
            e = e.base
        return self._candidate(e) if isinstance(e, ast.NameRef) else None

    def written_in(self, stmts: list) -> set[str]:
        if not stmts:
            return set()
        cached = self._written_cache.get(id(stmts))
        if cached is not None:
            return set(cached)
        out: set[str] = set()
        start, end = stmts[0].span.start, stmts[-1].span.end
        if self._mentions(start, end):
            self._collect_writes(stmts, out)
            for offset, keys in self.expression_writes:
                if start <= offset < end:
                    out |= keys
        self._written_cache[id(stmts)] = out
        return set(out)

    def _collect_writes(self, stmts: list, out: set[str]) -> None:
        for s in iter_statements(stmts):
            if isinstance(s, ast.Assignment):
                k = self._target(s.target)
                if k:
                    out.add(k)
            elif isinstance(s, ast.Connect):
                k = self._target(s.target)
                if k:
                    out.add(k)
            elif isinstance(s, (ast.ProcCall, ast.LateCall)):
                out |= self._ref_args(s)

    def _ref_args(self, call: ast.Node) -> set[str]:
        """Candidates passed where the callee may write them."""
        out: set[str] = set()
        for arg in self._written_args(call):
            k = self._target(arg.value)
            if k:
                out.add(k)
        return out

    def _written_args(self, call: ast.Node) -> list[ast.Argument]:
        hit = self._written_args_cache.get(id(call))
        if hit is None:
            hit = self._written_args_cache[id(call)] = self._find_written_args(call)
        return hit

    def _find_written_args(self, call: ast.Node) -> list[ast.Argument]:
        return written_arguments(self.types, call)

    # -- the walk ------------------------------------------------------------------------------------------

    def read(self, e: ast.Node, assigned: set[str]) -> None:
        """Check the reads of expression ``e``; data a function writes through a reference parameter counts as
        assigned from there on."""
        if not self._mentions(e.span.start, e.span.end):
            return
        skip: set[int] = set()
        for n in iter_nodes(e):
            if id(n) in skip:
                continue
            if isinstance(n, ast.Call):
                for a in self._written_args(n):
                    skip.add(id(a.value))
                    self._skip_base(a.value, skip, assigned)
                    k = self._target(a.value)
                    if k:  # the function writes it; what follows in the expression sees the new value
                        assigned.add(k)
            elif isinstance(n, ast.NameRef):
                self._check(n, assigned)

    def _skip_base(self, e: ast.Node, skip: set[int], assigned: set[str]) -> None:
        # In `f(a{i})` with a written, `i` is still read; `a` is not.
        while isinstance(e, (ast.Index, ast.Component)):
            if isinstance(e, ast.Index):
                for i in e.indices:
                    self.read(i, assigned)
            skip.add(id(e.base))
            e = e.base

    def _check(self, ref: ast.NameRef, assigned: set[str]) -> None:
        k = self._candidate(ref)
        if k is None or k in assigned or k in self.reported:
            return
        self.reported.add(k)
        self.reports.append((ref, self.candidates[k]))

    def call(self, s: ast.ProcCall | ast.LateCall, assigned: set[str]) -> None:
        written = self._written_args(s)
        written_ids = {id(a.value) for a in written}
        if isinstance(s, ast.LateCall):
            self.read(s.target, assigned)
        for a in s.args:
            if a.value is None or a.kind == "conditional":
                continue
            if id(a.value) in written_ids:
                skip: set[int] = set()
                self._skip_base(a.value, skip, assigned)
                continue
            self.read(a.value, assigned)
        for a in written:
            k = self._target(a.value)
            if k:
                assigned.add(k)

    def seq(self, stmts: list, assigned: set[str], depth: int) -> set[str]:
        if depth > MAX_DEPTH:
            assigned |= self.all_written
            return assigned
        for s in stmts:
            self.stmt(s, assigned, depth)
        return assigned

    def stmt(self, s: ast.Node, assigned: set[str], depth: int) -> None:
        if isinstance(s, ast.Label):
            assigned |= self.all_written  # a GOTO from anywhere may arrive here
        elif isinstance(s, ast.Assignment):
            self.read(s.value, assigned)
            t = s.target
            while isinstance(t, (ast.Index, ast.Component)):
                if isinstance(t, ast.Index):
                    for i in t.indices:
                        self.read(i, assigned)
                t = t.base
            k = self._target(s.target)
            if k:
                assigned.add(k)
        elif isinstance(s, (ast.ProcCall, ast.LateCall)):
            self.call(s, assigned)
        elif isinstance(s, ast.If):
            outs = []
            for b in s.branches:
                self.read(b.condition, assigned)
                outs.append(self.seq(b.body, set(assigned), depth + 1))
            outs.append(self.seq(s.else_body, set(assigned), depth + 1) if s.else_body is not None else set(assigned))
            for o in outs:
                assigned |= o
        elif isinstance(s, ast.CompactIf):
            self.read(s.condition, assigned)
            assigned |= self.seq([s.statement], set(assigned), depth + 1)
        elif isinstance(s, (ast.While, ast.For)):
            if isinstance(s, ast.For):
                for e in (s.start, s.stop, s.step):
                    if e is not None:
                        self.read(e, assigned)
            assigned |= self.written_in(s.body)  # a later iteration sees what an earlier one wrote
            if isinstance(s, ast.While):
                self.read(s.condition, assigned)
            self.seq(s.body, set(assigned), depth + 1)
        elif isinstance(s, ast.Test):
            self.read(s.subject, assigned)
            outs = []
            for c in s.cases:
                for v in c.values:
                    self.read(v, assigned)
                outs.append(self.seq(c.body, set(assigned), depth + 1))
            outs.append(self.seq(s.default, set(assigned), depth + 1) if s.default is not None else set(assigned))
            for o in outs:
                assigned |= o
        elif isinstance(s, ast.Connect):
            k = self._target(s.target)
            if k:
                assigned.add(k)
        else:
            for e in statement_expressions(s):
                self.read(e, assigned)


def written_arguments(types: "TaskTypes", call: ast.Node, *, ref: bool = True) -> list[ast.Argument]:
    """The arguments of a call (ProcCall, Call or LateCall) that the callee may write: those bound to VAR, INOUT or
    PERS parameters, and every argument of a callee whose parameters are unknown or only partly known. With
    ``ref`` False the catalog's REF parameters do not count: the built-ins that have them (Present, Dim, Type,
    IRMQMessage) take the data object itself and never change it."""
    site = types.call(call) if not isinstance(call, ast.LateCall) else None
    args = [a for a in call.args if a.value is not None and a.kind != "conditional"]
    if site is None or site.binding is None or not site.signature.trusted:
        return args  # unknown callee: it may write any argument
    out = []
    for a, p, slot in zip(call.args, site.binding.params, site.binding.slots):
        if a.value is None or a.kind == "conditional":
            continue
        if p is None:
            out.append(a)
            continue
        params = slot.params if slot is not None else (p,)
        if any(x.by_reference and (ref or x.mode != "ref") for x in params):
            out.append(a)
    return out


# ----------------------------------------------------------------------------------------- optional parameters


def unguarded_optionals(r: ast.Routine, file: "ParsedFile", types: "TaskTypes",
                        skip: frozenset[int] | set[int] = frozenset()) -> list[tuple[ast.NameRef, "Symbol"]]:
    """Uses of optional (non-switch) parameters of ``r`` with no ``Present(p)`` test before them; uses whose id is
    in ``skip`` (already reported otherwise) are passed over.

    A use counts as tested when any ``Present(p)`` call comes earlier in the routine's text — the usual shapes
    (``IF Present(p) THEN … p …``, ``IF NOT Present(p) RETURN;``, a flag set from Present) all have it first.
    Passing the parameter on with the conditional form ``\\Arg?p`` is not a use. One finding per parameter.
    """
    types.ensure(file)
    optional = {}
    for group in r.params:
        if not group.optional:
            continue
        for p in group.alternatives:
            if isinstance(p, ast.Param) and not p.is_switch:
                optional[p.name.key] = p
    if not optional:
        return []
    params = {k: sym for k, syms in types.symbols.routine_symbols(r).items() for sym in syms
              if sym.kind == "param" and k in optional}
    first_present: dict[str, int] = {}
    uses: list[tuple[ast.NameRef, "Symbol"]] = []
    excluded: set[int] = set()
    for body in routine_bodies(r):
        for s in iter_statements(body):
            exprs = statement_expressions(s)
            if isinstance(s, ast.ProcCall):
                for a in s.args:
                    if a.kind == "conditional" and a.value is not None:
                        excluded.add(id(a.value))
            for e in exprs:
                for n in iter_nodes(e):
                    if isinstance(n, ast.Call):
                        for a in n.args:
                            if a.kind == "conditional" and a.value is not None:
                                excluded.add(id(a.value))
                        if n.name.key == "present":
                            for a in n.args:
                                v = a.value
                                if isinstance(v, ast.NameRef) and v.name.key in params:
                                    excluded.add(id(v))
                                    start = first_present.get(v.name.key)
                                    if start is None or n.span.start < start:
                                        first_present[v.name.key] = n.span.start
                    elif isinstance(n, ast.NameRef) and n.name.key in params:
                        if types.symbol_of(n) is params[n.name.key]:
                            uses.append((n, params[n.name.key]))
    out = []
    seen: set[str] = set()
    for ref, sym in sorted(uses, key=lambda u: u[0].span.start):
        k = ref.name.key
        if id(ref) in excluded or k in seen or id(ref) in skip:
            continue
        guard = first_present.get(k)
        if guard is not None and guard < ref.span.start:
            continue
        seen.add(k)
        out.append((ref, sym))
    return out


# ---------------------------------------------------------------------------------------------- helpers


def first_statement(r: ast.Routine) -> ast.Node | None:
    """The first statement of a routine body (labels skipped)."""
    for s in r.body:
        if not isinstance(s, ast.Label):
            return s
    return None

