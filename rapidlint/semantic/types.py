"""Expression types of a RAPID task, and the type, call and declaration problems found while computing them.

:func:`task_types` is a task analysis (``ctx.analysis(task_types)``): one pass over every declaration and
statement of the task that

* gives every expression an :class:`RType` — literals, data names (through the symbol table), record components
  (catalog records and user RECORDs), array elements, function results (catalog and user FUNCs), operators
  (rapid-syntax.md §7) — with aliases resolved (``errnum`` → num, ``dionum`` → num, user ``ALIAS``);
* checks aggregates against the record or array shape their context expects (a robtarget aggregate is
  ``[[x,y,z],[q1,q2,q3,q4],[cf1,cf4,cf6,cfx],[e1,…,e6]]``);
* binds the arguments of every call (:mod:`rapidlint.semantic.arguments`) and checks their types and, for VAR/
  PERS/INOUT parameters, that they are data;
* collects declaration and statement problems that need the same information (assignments to constants, CONST
  initialisers, RETURN values, RETRY outside a handler …).

Problems are :class:`Issue` objects filed by *kind*; each rule module of the semantic tier reports one or a few
kinds, so the whole task is walked once, not once per rule.

Anything the checker cannot know — an undefined name, a type of an option that the catalog does not describe, a
routine with a damaged body — has the type :data:`UNKNOWN`, which is compatible with everything: unknown things
never produce a type error (undefined names are the symbol rules' business).

Recursion over expressions and statements is bounded (:data:`MAX_DEPTH`): deeper nesting is typed as unknown
instead of overflowing Python's stack.
"""

from __future__ import annotations

import weakref

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Iterator

from rapidlint.semantic import values
from rapidlint.semantic.arguments import (ArgProblem, Binding, FormalParam, Signature, bind, catalog_signature,
                                          user_signature)
from rapidlint.semantic.symbols import Symbol, TaskSymbols, task_symbols
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile, TaskContext
    from rapidlint.diagnostics import Fix

MAX_DEPTH = 150

NUMERIC = frozenset({"num", "dnum"})
SIGNAL_TYPES = frozenset({"signaldi", "signaldo", "signalgi", "signalgo", "signalai", "signalao"})
# Records the arithmetic operators are defined for (rapid-syntax.md §7).
VECTOR_TYPES = frozenset({"pos", "orient", "pose"})

CTIME_HINT = ("CTime returns a string hh:mm:ss; use ClkRead/ClkStart for elapsed seconds, GetTime(\\Sec) "
              "for a number")


# ------------------------------------------------------------------------------------------------------ types


@dataclass(frozen=True, slots=True)
class RType:
    """A RAPID type as the checker sees it.

    Attributes:
        key: lower-case name of the type after alias resolution (``num`` for ``errnum``); ``?`` when unknown;
            ``anytype`` for the catalog's "any type" parameters.
        dims: array dimensions (0 for a scalar).
        shape: the size of each dimension when known (None entries when not), empty for scalars.
        display: the spelling shown in messages (ignored for equality).
        record: the symbol of a user RECORD (ignored for equality), None for built-in and atomic types.
    """

    key: str
    dims: int = 0
    shape: tuple[int | None, ...] = ()
    display: str = field(default="", compare=False)
    record: Symbol | None = field(default=None, compare=False, repr=False)
    known: bool = field(default=False, init=False, compare=False, repr=False)  # not unknown, not anytype

    def __post_init__(self) -> None:
        object.__setattr__(self, "known", self.key not in ("?", "anytype"))

    @property
    def is_array(self) -> bool:
        return self.dims > 0

    def element(self) -> "RType":
        """The type of one element of an array (the type itself for a scalar)."""
        if self.dims == 0:
            return self
        return RType(self.key, self.dims - 1, self.shape[1:], self.display, self.record)

    def scalar(self) -> "RType":
        return self if self.dims == 0 else RType(self.key, 0, (), self.display, self.record)

    def array(self, shape: tuple[int | None, ...]) -> "RType":
        return RType(self.key, len(shape), shape, self.display, self.record)

    def __str__(self) -> str:
        if self.key == "?":
            return "unknown"
        name = self.display or self.key
        if self.dims:
            sizes = ",".join(str(s) if s is not None else "*" for s in (self.shape or (None,) * self.dims))
            return f"{name}{{{sizes}}}"
        return name


UNKNOWN = RType("?")
ANY = RType("anytype")
NUM = RType("num", display="num")
DNUM = RType("dnum", display="dnum")
BOOL = RType("bool", display="bool")
STRING = RType("string", display="string")
POS = RType("pos", display="pos")
ORIENT = RType("orient", display="orient")


def value_key(t: RType) -> str:
    """The key a value of ``t`` has in an expression: signals read as num (dionum)."""
    return "num" if t.key in SIGNAL_TYPES else t.key


def compatible(expected: RType, actual: RType) -> bool:
    """Whether a value of type ``actual`` may be used where ``expected`` is required (assignment, IN argument).

    Unknown types are compatible with everything; num and dnum mix (the controller converts); a signal reads as
    its numeric value.
    """
    if not expected.known or not actual.known:
        return True
    if expected.dims != actual.dims:
        return False
    e = expected.key
    a = actual.key if e in SIGNAL_TYPES else value_key(actual)
    if e == a:
        return True
    if e in NUMERIC and a in NUMERIC:
        return True
    if e in SIGNAL_TYPES and a in SIGNAL_TYPES:
        return True  # the I/O rules report signal kind mismatches with better words
    return False


# ------------------------------------------------------------------------------------------------------ issues


@dataclass(slots=True)
class Issue:
    """One problem found by the type checker; :attr:`kind` says which rule reports it."""

    kind: str
    file: "ParsedFile"
    span: ast.Span
    message: str
    hint: str | None = None
    fix: "Fix | None" = None
    related: tuple = ()


@dataclass(slots=True)
class CallSite:
    """One call of the task with its resolved routine and argument binding.

    Attributes:
        node: the ProcCall statement or Call expression.
        file, routine: where the call is.
        symbol: what the name resolved to (user routine or built-in), None when unknown.
        signature, binding: None when the callee is unknown or of the wrong kind.
    """

    node: ast.ProcCall | ast.Call
    file: "ParsedFile"
    routine: ast.Routine | None
    symbol: Symbol | None
    signature: Signature | None
    binding: Binding | None

    @property
    def name(self) -> str:
        return self.node.name.text

    @property
    def key(self) -> str:
        return self.node.name.key

    @property
    def args(self) -> list[ast.Argument]:
        return self.node.args

    def argument(self, name: str) -> ast.Argument | None:
        """The argument given for parameter ``name`` (or another alternative of its slot), if any."""
        if self.binding is None:
            return None
        return self.binding.argument_in_slot(self.node.args, name)

    def has_argument(self, name: str) -> bool:
        """Whether the call names parameter ``name`` (bound or not: ``\\MaxTime`` counts even when unknown)."""
        key = name.lower()
        return any(a.name is not None and a.name.key == key for a in self.node.args)


@dataclass(slots=True)
class AggregateSite:
    """An aggregate checked against a known type, the data declaration it is part of (if any), and whether it is a
    component of an enclosing record aggregate (False for a whole value: an initialiser, an argument, an array
    element)."""

    node: ast.Aggregate
    type: RType
    file: "ParsedFile"
    routine: ast.Routine | None
    decl: ast.DataDecl | None
    component: bool = False


class TaskTypes:
    """The result of :func:`task_types` (see the module docstring).

    Files are checked lazily, the first time something about them is asked: a file-scope rule needs only its own
    file, and a module shared by several tasks of a split is then checked only in the task whose rules run on it.
    Ask through the methods that take a file (:meth:`issues_in`, :meth:`calls_in`, :meth:`aggregates_in`) or call
    :meth:`ensure` before :meth:`of`, :meth:`symbol_of` and :meth:`call`.
    """

    def __init__(self, symbols: TaskSymbols, catalog: Any) -> None:
        self.symbols = symbols
        self.catalog = catalog
        self.env = TypeEnv(symbols, catalog)
        self._issues: dict[int, dict[str, list[Issue]]] = {}
        self._calls: dict[int, list[CallSite]] = {}
        self._aggregates: dict[int, list[AggregateSite]] = {}
        self._types: dict[int, RType] = {}
        self._refs: dict[int, Symbol] = {}
        self._call_by_node: dict[int, CallSite] = {}
        self._const_values: dict[int, Any] = {}
        self._evaluating: set[int] = set()
        self._checked: set[int] = set()
        self._placeholders: dict[int, set[int]] = {}
        self._bodies: dict[int, list[tuple[ast.Routine | None, list]]] = {}
        self._aggregate_index: dict[int, dict[str, list[AggregateSite]]] = {}
        self._lower: dict[int, str] = {}
        self._checker = _Checker(self)

    def ensure(self, file: "ParsedFile") -> None:
        """Check ``file`` now unless it was checked already."""
        if id(file) in self._checked:
            return
        self._checked.add(id(file))
        self._issues.setdefault(id(file), {})
        self._calls.setdefault(id(file), [])
        self._aggregates.setdefault(id(file), [])
        self._checker.check_file(file)

    # ------------------------------------------------------------------------------------------------ queries

    def issues_in(self, file: "ParsedFile", kind: str) -> list[Issue]:
        """Issues of one kind in one file, in source walk order."""
        self.ensure(file)
        return self._issues[id(file)].get(kind, [])

    def all_issues(self, file: "ParsedFile") -> dict[str, list[Issue]]:
        """Every issue of one file by kind."""
        self.ensure(file)
        return self._issues[id(file)]

    def bodies_in(self, file: "ParsedFile") -> list[tuple[ast.Routine | None, list]]:
        """Every statement list of one file's routines (bodies, handlers, nested blocks) with its routine; routines
        with syntax errors are not included."""
        self.ensure(file)
        return self._bodies.get(id(file), [])

    def calls_in(self, file: "ParsedFile") -> list[CallSite]:
        """Every call (statement or function call) in one file."""
        self.ensure(file)
        return self._calls[id(file)]

    def aggregates_in(self, file: "ParsedFile") -> list[AggregateSite]:
        """Every aggregate of one file whose expected type was known, outermost first."""
        self.ensure(file)
        return self._aggregates[id(file)]

    def aggregates_of(self, file: "ParsedFile", *keys: str) -> list[AggregateSite]:
        """The aggregates of one file checked against one of the (scalar) type keys, each node once."""
        index = self._aggregate_index.get(id(file))
        if index is None:
            index = self._aggregate_index[id(file)] = {}
            seen: set[int] = set()
            for site in self.aggregates_in(file):
                if not site.type.dims and id(site.node) not in seen:
                    seen.add(id(site.node))
                    index.setdefault(site.type.key, []).append(site)
        if len(keys) == 1:
            return index.get(keys[0], [])
        return [site for key in keys for site in index.get(key, [])]

    def lower_text(self, file: "ParsedFile") -> str:
        """The file's text in lower case (cached), for quick case-insensitive name searches."""
        hit = self._lower.get(id(file))
        if hit is None:
            hit = self._lower[id(file)] = file.text.lower()
        return hit

    def placeholders(self, file: "ParsedFile") -> set[int]:
        """Ids of the aggregates of one file that are (inside) an all-zero record value such as
        ``[[0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0,0,0]]``: slots of data arrays that were never taught, which
        controllers store that way. Data-sanity rules leave them alone."""
        cached = self._placeholders.get(id(file))
        if cached is not None:
            return cached
        out: set[int] = set()
        for site in self.aggregates_in(file):
            if site.type.dims or site.component or id(site.node) in out:
                continue
            nodes = list(_aggregate_nodes(site.node))
            leaves = [n for n in nodes if not isinstance(n, ast.Aggregate)]
            if leaves and all(_is_zero_literal(n) for n in leaves):
                out.update(id(n) for n in nodes if isinstance(n, ast.Aggregate))
        self._placeholders[id(file)] = out
        return out

    def of(self, expr: ast.Node) -> RType:
        """The type computed for an expression node (UNKNOWN for nodes never typed)."""
        return self._types.get(id(expr), UNKNOWN)

    def symbol_of(self, ref: ast.NameRef) -> Symbol | None:
        """The symbol a name reference resolved to, when it resolved."""
        return self._refs.get(id(ref))

    def call(self, node: ast.Node) -> CallSite | None:
        """The call site of a ProcCall or Call node."""
        return self._call_by_node.get(id(node))

    # ------------------------------------------------------------------------------------------------- values

    def value(self, expr: ast.Node, *, data: bool = False) -> Any:
        """The load-time value of ``expr`` (:data:`values.UNKNOWN` when not known).

        Named CONSTs (user and built-in) are followed. With ``data`` True the initial values of VAR and PERS data
        count too — what a move sees when nothing assigned the data since the module was loaded; good enough for
        the heuristics of the data-sanity and motion rules, never for errors.
        """
        return values.evaluate(expr, lambda ref: self._name_value(ref, data), self._component_value)

    def value_in(self, expr: ast.Node, file: "ParsedFile | None", routine: ast.Routine | None,
                 *, data: bool = False) -> Any:
        """Like :meth:`value`, for an expression of a file that may not be checked yet: names are looked up where
        the expression is written."""
        def names(ref: ast.NameRef) -> Any:
            found = self._refs.get(id(ref)) or self.symbols.lookup(
                ref.name.text, file=file, routine=routine, at=ref.span.start)
            return self.symbol_value(found, data=data) if found is not None else values.UNKNOWN

        return values.evaluate(expr, names, self._component_value)

    def symbol_value(self, sym: Symbol, *, data: bool = False) -> Any:  # noqa: C901 - one case per kind
        """The value of a data symbol (its initialiser, or the catalog's value of a built-in)."""
        if sym.kind == "builtin-data":
            item = sym.node
            if sym.storage != "CONST" and not data:
                return values.UNKNOWN
            return _json_value(getattr(item, "value", None))
        if sym.kind != "data" or not isinstance(sym.node, ast.DataDecl):
            return values.UNKNOWN
        decl = sym.node
        if decl.init is None or (decl.storage != "CONST" and not data):
            return values.UNKNOWN
        key = id(decl)
        if key in self._const_values:
            return self._const_values[key]
        if key in self._evaluating:  # a constant defined through itself
            return values.UNKNOWN
        self._evaluating.add(key)
        try:
            # The initialiser's names are looked up where it is written (its file may not be checked yet).
            def names(ref: ast.NameRef) -> Any:
                found = self._refs.get(id(ref)) or self.symbols.lookup(
                    ref.name.text, file=sym.file, routine=sym.routine, at=ref.span.start)
                if found is None or found is sym:
                    return values.UNKNOWN
                return self.symbol_value(found, data=data)

            v = values.evaluate(decl.init, names, self._component_value)
        finally:
            self._evaluating.discard(key)
        if decl.storage == "CONST":
            self._const_values[key] = v
        return v

    def _name_value(self, ref: ast.NameRef, data: bool) -> Any:
        sym = self._refs.get(id(ref))
        if sym is None:
            return values.UNKNOWN
        return self.symbol_value(sym, data=data)

    def _component_value(self, node: ast.Component, base_value: Any) -> Any:
        if not isinstance(base_value, list):
            return values.UNKNOWN
        comps = self.env.components(self.of(node.base))
        if not comps:
            return values.UNKNOWN
        for i, (name, _) in enumerate(comps):
            if name.lower() == node.name.key and i < len(base_value):
                return base_value[i]
        return values.UNKNOWN


def _aggregate_nodes(node: ast.Aggregate) -> Iterator[ast.Node]:
    stack: list[ast.Node] = [node]
    while stack:
        n = stack.pop()
        yield n
        if isinstance(n, ast.Aggregate):
            stack.extend(n.items)


def _is_zero_literal(n: ast.Node) -> bool:
    v = values.literal_number(n)
    if v is not None:
        return v == 0
    if isinstance(n, ast.BoolLit):
        return n.value is False
    if isinstance(n, ast.StrLit):
        return n.value == ""
    return False


def _json_value(v: Any) -> Any:
    if v is None:
        return values.UNKNOWN
    if isinstance(v, bool):
        return v
    if isinstance(v, (int, float)):
        return float(v)
    if isinstance(v, str):
        return v
    if isinstance(v, list):
        out = [_json_value(x) for x in v]
        return values.UNKNOWN if any(x is values.UNKNOWN for x in out) else out
    return values.UNKNOWN


# ---------------------------------------------------------------------------------------------- type names


class TypeEnv:
    """Resolves type names (user RECORD/ALIAS first, then the catalog) and record components."""

    def __init__(self, symbols: TaskSymbols, catalog: Any) -> None:
        self.symbols = symbols
        self.catalog = catalog
        self._named: dict[tuple[str, int], RType] = {}
        self._components: dict[tuple[str, int], list[tuple[str, RType]] | None] = {}
        self._builtin: dict[str, RType] = {}

    def named(self, name: str | None, file: "ParsedFile | None", at: int | None = None) -> RType:
        """The type a type name denotes where it is written; UNKNOWN when the name is not a known type."""
        if not name:
            return UNKNOWN
        module = self.symbols.module_at(file, at) if file is not None else None
        cache_key = (name.lower(), id(module))
        hit = self._named.get(cache_key)
        if hit is not None:
            return hit
        t = self._resolve(name, file, at, set())
        self._named[cache_key] = t
        return t

    def _resolve(self, name: str, file: "ParsedFile | None", at: int | None, seen: set[str]) -> RType:
        key = name.lower()
        if key in ("anytype",):
            return ANY
        if key in seen:
            return UNKNOWN  # alias cycle: the symbol rules report it
        seen.add(key)
        sym = self.symbols.lookup_type(name, file=file, at=at) if file is not None else self.symbols.builtin(key)
        if sym is None or not sym.is_type:
            return UNKNOWN
        if sym.kind == "alias":
            node = sym.node
            base = node.base.text if isinstance(node, ast.AliasDef) else sym.type
            start = node.span.start if isinstance(node, ast.AliasDef) else None
            return self._resolve(base, sym.file, start, seen)
        if sym.kind == "record":
            return RType(key, display=sym.name, record=sym)
        return self.builtin(key)

    def builtin(self, name: str) -> RType:
        """A catalog type by name, aliases followed (never a user type)."""
        hit = self._builtin.get(name)
        if hit is None:
            hit = self._builtin[name] = self._builtin_uncached(name)
        return hit

    def _builtin_uncached(self, name: str) -> RType:
        base = self.catalog.base_type(name) if self.catalog is not None else None
        if base is None:
            return UNKNOWN
        dt = self.catalog.datatype(base)
        if dt is None or dt.kind == "pseudo":
            return ANY if base.lower() == "anytype" else UNKNOWN
        return RType(base.lower(), display=dt.name)

    def components(self, t: RType) -> list[tuple[str, RType]] | None:
        """Ordered ``(name, type)`` components of a record type; None for non-records and records whose
        components are not known."""
        if not t.known or t.dims:
            return None
        cache_key = (t.key, id(t.record))
        if cache_key in self._components:
            return self._components[cache_key]
        comps: list[tuple[str, RType]] | None = None
        if t.record is not None:
            node = t.record.node
            if isinstance(node, ast.RecordDef) and node.components:
                comps = [(c.name.text, self.named(c.type.text, t.record.file, c.span.start))
                         for c in node.components]
        elif self.catalog is not None:
            raw = self.catalog.record_components(t.key)
            if raw:
                comps = [(c.name, self.builtin(c.type)) for c in raw]
        self._components[cache_key] = comps
        return comps

    def is_atomic(self, t: RType) -> bool:
        """A known non-record type (num, bool, string, …): an aggregate can never be one."""
        if not t.known or t.dims or t.record is not None:
            return False
        dt = self.catalog.datatype(t.key) if self.catalog is not None else None
        return dt is not None and dt.kind == "atomic"

    def value_class(self, t: RType) -> str | None:
        if t.record is not None:
            return "value"
        return self.catalog.value_class(t.key) if self.catalog is not None and t.known else None

    def shape_text(self, t: RType) -> str:
        """``[trans, rot, robconf, extax] = 3+4+4+6 numbers`` style description of a record's aggregate."""
        comps = self.components(t)
        if not comps:
            return str(t)
        names = ", ".join(name for name, _ in comps)
        sizes = [self.leaf_count(ct) for _, ct in comps]
        if all(s is not None for s in sizes) and any(s != 1 for s in sizes):
            return f"[{names}] = {'+'.join(str(s) for s in sizes)} values"
        return f"[{names}]"

    def leaf_count(self, t: RType, depth: int = 0) -> int | None:
        if depth > 20:
            return None
        comps = self.components(t)
        if comps is None:
            return 1 if self.is_atomic(t) else None
        total = 0
        for _, ct in comps:
            n = self.leaf_count(ct, depth + 1)
            if n is None:
                return None
            total += n
        return total


# ---------------------------------------------------------------------------------------------------- checker


def task_types(tctx: "TaskContext") -> TaskTypes:
    """Types, call bindings and type problems of the task (use as ``ctx.analysis(task_types)``)."""
    return TaskTypes(tctx.analysis(task_symbols), tctx.catalog)


@dataclass(slots=True)
class _Where:
    file: "ParsedFile"
    routine: ast.Routine | None = None
    handler: str | None = None  # 'ERROR', 'BACKWARD', 'UNDO' while inside one
    decl: ast.DataDecl | None = None
    module: ast.Module | None = None
    # name key -> (symbol, type) resolved in this scope; FOR variables (position-dependent) are never cached
    names: dict | None = None
    fors: frozenset = frozenset()


class _Checker:
    """Walks one file at a time and fills the :class:`TaskTypes` it belongs to."""

    def __init__(self, out: TaskTypes) -> None:
        # TaskTypes owns its checker: a weak reference back (and the hot dicts held directly) keeps the two from
        # forming a cycle, so a dropped report is freed by reference counting, without the cyclic collector.
        self.out = weakref.proxy(out)
        self._types_out = out._types
        self._refs_out = out._refs
        self.symbols = out.symbols
        self.catalog = out.catalog
        self.env = out.env
        self.where = _Where(None)  # type: ignore[arg-type]
        self._sym_types: dict[int, RType] = {}
        self._signatures: dict[int, Signature | None] = {}
        self._bindings: dict[int, dict[str, tuple]] = {}
        self._param_types: dict[int, tuple] = {}
        self._lookups: dict[int, dict[str, tuple[Symbol | None, RType]]] = {}
        self._routines: dict[int, dict[str, Symbol | None]] = {}
        self._component_item = False  # the next aggregate typed is a record component (see AggregateSite)

    # -------------------------------------------------------------------------------------------- reporting

    def issue(self, kind: str, span: ast.Span, message: str, hint: str | None = None, *, fix=None,
              related: tuple = ()) -> None:
        f = self.where.file
        self.out._issues.setdefault(id(f), {}).setdefault(kind, []).append(
            Issue(kind, f, span, message, hint, fix, related))

    # ------------------------------------------------------------------------------------------------ walking

    def check_file(self, f: "ParsedFile") -> None:
        saved = self.where
        try:
            for module in f.modules:
                for item in module.items:
                    if isinstance(item, ast.DataDecl):
                        self.where = self._scope(f, module, None)
                        self.declaration(item)
                    elif isinstance(item, ast.Routine):
                        self.where = self._scope(f, module, item)
                        self.routine(f, item)
        finally:
            self.where = saved

    def _scope(self, f: "ParsedFile", module: ast.Module | None, routine: ast.Routine | None) -> _Where:
        """The look-up context of a module-level declaration (routine None) or of a routine."""
        scope = routine if routine is not None else module
        names = self._lookups.get(id(scope))
        if names is None:
            names = self._lookups[id(scope)] = {}
        fors = frozenset(s.key for s in self.symbols.for_symbols(routine)) if routine is not None else frozenset()
        return _Where(f, routine, module=module, names=names, fors=fors)

    def routine(self, f: "ParsedFile", r: ast.Routine) -> None:
        for d in r.decls:
            self.where.decl = None
            self.declaration(d)
        self.where.decl = None
        # A routine damaged by a syntax error is checked too: what recovery skipped is not in the tree, names it
        # declared are UNKNOWN (compatible with everything), and the engine drops findings in the skipped text.
        self._routine_declaration_order(r)
        self.statements(r.body, 0)
        for h in r.handlers:
            self.where.handler = h.kind
            for e in h.errors:
                self.expr(e, None, 0)
            self.statements(h.body, 0)
        self.where.handler = None

    def _routine_declaration_order(self, r: ast.Routine) -> None:
        first = r.body[0].span.start if r.body else None
        for d in r.decls:
            if d.storage == "PERS" or d.scope is not None:
                what = "PERS" if d.storage == "PERS" else d.scope
                self.issue("routine-data", d.span,
                           f"`{d.name.text}`: {what} data cannot be declared inside routine {r.name.text}",
                           hint="routine data is VAR or CONST; declare persistents (and LOCAL/TASK data) at "
                                "module level")
            if first is not None and d.span.start > first:
                self.issue("decl-order", d.span,
                           f"declaration of `{d.name.text}` after the first statement of {r.name.text}",
                           hint="RAPID wants all routine data declared before the first statement: move it up")

    def statements(self, body: list, depth: int) -> None:
        if depth > MAX_DEPTH:
            return
        if body:
            self.out._bodies.setdefault(id(self.where.file), []).append((self.where.routine, body))
        for s in body:
            self.statement(s, depth)

    def statement(self, s: ast.Node, depth: int) -> None:
        if isinstance(s, ast.Assignment):
            self.assignment(s)
        elif isinstance(s, ast.ProcCall):
            self.proc_call(s)
        elif isinstance(s, ast.If):
            for b in s.branches:
                self.condition(b.condition, "IF")
                self.statements(b.body, depth + 1)
            if s.else_body:
                self.statements(s.else_body, depth + 1)
        elif isinstance(s, ast.CompactIf):
            self.condition(s.condition, "IF")
            self.statement(s.statement, depth + 1)
        elif isinstance(s, ast.While):
            self.condition(s.condition, "WHILE")
            self.statements(s.body, depth + 1)
        elif isinstance(s, ast.For):
            for label, e in (("FROM", s.start), ("TO", s.stop), ("STEP", s.step)):
                if e is None:
                    continue
                t = self.expr(e, NUM, 0)
                if t.known and (value_key(t) not in NUMERIC or t.dims):
                    self.issue("for-bound", e.span, f"FOR {label} value is {t}, not a number",
                               hint=_ctime_or(e, "FOR loop bounds and STEP are num expressions"))
            self.statements(s.body, depth + 1)
        elif isinstance(s, ast.Test):
            subject = self.expr(s.subject, None, 0)
            for c in s.cases:
                for v in c.values:
                    t = self.expr(v, subject if subject.known else None, 0)
                    if not _comparable(subject, t):
                        self.issue("operator", v.span, f"CASE value of type {t} cannot match the TEST "
                                   f"expression of type {subject}",
                                   hint="TEST compares with `=`: each CASE value must have the type of the "
                                        "TEST expression")
                self.statements(c.body, depth + 1)
            if s.default:
                self.statements(s.default, depth + 1)
        elif isinstance(s, ast.Return):
            self.return_stmt(s)
        elif isinstance(s, ast.Raise):
            if s.value is not None:
                t = self.expr(s.value, NUM, 0)
                if t.known and value_key(t) not in NUMERIC:
                    self.issue("assign-type", s.value.span, f"RAISE needs an error number, not {t}",
                               hint="RAISE takes a num/errnum: 1..90 or an errnum booked with BookErrNo")
            elif self.where.handler != "ERROR":
                self.issue("raise-outside", s.span, "RAISE without an error number outside an ERROR handler",
                           hint="a bare RAISE passes the current error on and exists only in an ERROR handler; "
                                "elsewhere write RAISE with a number (1..90 or a booked errnum)")
        elif isinstance(s, (ast.Retry, ast.TryNext)):
            if self.where.handler != "ERROR":
                word = "RETRY" if isinstance(s, ast.Retry) else "TRYNEXT"
                self.issue("handler-only", s.span, f"{word} outside an ERROR handler",
                           hint=f"{word} resumes after an error and is allowed only in a routine's ERROR handler "
                                "(the controller reports ERR_RETRYNO/a load error otherwise)")
        elif isinstance(s, ast.Connect):
            self.reference_target(s.target, "CONNECT")
            self.expr(s.target, None, 0)
        elif isinstance(s, ast.LateCall):
            t = self.expr(s.target, STRING, 0)
            if t.known and t.key != "string":
                self.issue("assign-type", s.target.span, f"late-bound procedure name is {t}, not a string",
                           hint="%expr% needs a string expression naming a procedure")
            for a in s.args:
                if a.value is not None and a.kind != "conditional":
                    self.expr(a.value, None, 0)

    # ---------------------------------------------------------------------------------------------- pieces

    def declaration(self, d: ast.DataDecl) -> None:
        self.where.decl = d
        decl_t = self.decl_type(d)
        for e in d.dims:
            t = self.out.of(e)
            if t.known and value_key(t) not in NUMERIC:
                self.issue("assign-type", e.span, f"array size of `{d.name.text}` is {t}, not a number")
        if d.storage == "CONST" and d.init is None:
            self.issue("const-init", d.span, f"CONST `{d.name.text}` has no value",
                       hint="a CONST must be declared with `:= value`; use VAR for data assigned later")
        if d.init is not None:
            t = self.expr(d.init, decl_t, 0)
            # Signal data can have no initial value at all: RL223 (invalid-signal-declaration) says so, once.
            if not isinstance(d.init, ast.Aggregate) and not compatible(decl_t, t) \
                    and not d.type.key.startswith("signal"):
                self.mismatch(d.init, decl_t, t, f"initial value of `{d.name.text}`")
            if d.storage == "CONST":
                bad = self.non_constant(d.init)
                if bad is not None:
                    node, why = bad
                    self.issue("const-init", node.span,
                               f"the value of CONST `{d.name.text}` is not a constant expression: {why}",
                               hint="a CONST initialiser may use only literals, aggregates, operators and other "
                                    "constants; declare it VAR (or PERS) and assign it in a routine instead")
        self.where.decl = None

    def decl_type(self, d: ast.DataDecl) -> RType:
        base = self.env.named(d.type.text, self.where.file, d.span.start)
        if not d.dims:
            return base
        if not base.known:
            return UNKNOWN
        shape: list[int | None] = []
        for e in d.dims:
            self.expr(e, NUM, 0)
            v = self.out.value_in(e, self.where.file, self.where.routine)
            shape.append(int(v) if values.is_number(v) and v == int(v) and v > 0 else None)
        return base.array(tuple(shape))

    def assignment(self, s: ast.Assignment) -> None:
        target_t = self.expr(s.target, None, 0)
        self.reference_target(s.target, "assignment")
        t = self.expr(s.value, target_t if target_t.known else None, 0)
        if not isinstance(s.value, ast.Aggregate) and not compatible(target_t, t):
            self.mismatch(s.value, target_t, t, f"assignment to `{_text(self.where.file, s.target)}`")

    def return_stmt(self, s: ast.Return) -> None:
        r = self.where.routine
        if r is None:
            return
        if r.kind == "FUNC" and self.where.handler != "UNDO":
            rt = self.env.named(r.return_type.text if r.return_type else None, self.where.file, r.span.start)
            if s.value is None:
                self.issue("return-value", s.span, f"RETURN without a value in FUNC {r.name.text}",
                           hint=f"a FUNC returns a {rt if rt.known else 'value'}: write `RETURN value;` "
                                "(leaving without one raises ERR_FNCNORET)")
                return
            t = self.expr(s.value, rt if rt.known else None, 0)
            if not isinstance(s.value, ast.Aggregate) and not compatible(rt, t):
                self.mismatch(s.value, rt, t, f"RETURN value of FUNC {r.name.text}")
        elif s.value is not None:
            self.expr(s.value, None, 0)
            if r.kind in ("PROC", "TRAP"):
                self.issue("return-value", s.value.span, f"RETURN with a value in {r.kind} {r.name.text}",
                           hint=f"only a FUNC returns a value; in a {r.kind} write `RETURN;` — or make it a FUNC")

    def condition(self, e: ast.Node, word: str) -> None:
        t = self.expr(e, BOOL, 0)
        if not t.known or (t.key == "bool" and not t.dims):
            return
        if _is_ctime(e):
            self.issue("ctime", e.span, f"{word} condition is CTime(), a string", hint=CTIME_HINT)
            return
        if value_key(t) in NUMERIC and not t.dims:
            text = _text(self.where.file, e)
            hint = f"RAPID does not treat numbers as truth values: compare explicitly, e.g. `{text} = 1`"
        else:
            hint = "conditions must be bool expressions (comparisons, bool data, AND/OR/NOT)"
        self.issue("condition", e.span, f"{word} condition has type {t}, not bool", hint=hint)

    def reference_target(self, target: ast.Node, what: str) -> None:
        """Report writing to data that cannot be written (CONST, read-only system data, FOR variables)."""
        base = _base_name(target)
        if base is None:
            return
        sym = self.out.symbol_of(base) or self._lookup(base)
        if sym is None:
            return
        name = base.name.text
        if sym.kind == "data" and sym.storage == "CONST":
            self.issue("readonly", target.span, f"{what} to CONST `{name}`",
                       hint="a CONST cannot change; declare it VAR or PERS if the program must change it",
                       related=_related_decl(sym))
        elif sym.kind == "builtin-data" and getattr(sym.node, "readonly", False):
            hints = {"errno": "ERRNO is set by the controller when an error occurs; read it in the ERROR handler",
                     "intno": "INTNO holds the number of the current interrupt; it is read-only",
                     "c_motset": "change motion settings with VelSet, AccSet, ConfL, ConfJ, SingArea …",
                     "c_progdisp": "change the program displacement with PDispOn/PDispSet/EOffsSet"}
            self.issue("readonly", target.span, f"{what} to read-only system data `{name}`",
                       hint=hints.get(sym.key, f"`{name}` is predefined read-only data ({sym.storage})"))
        elif sym.kind == "for":
            self.issue("readonly", target.span, f"{what} to FOR loop variable `{name}`",
                       hint="the loop variable is read-only inside its loop; use a WHILE loop with your own VAR "
                            "to change the counter")
        elif sym.kind in ("data", "param", "signal") and (sym.type or "") in SIGNAL_TYPES and what == "assignment":
            setter = {"signaldo": "SetDO/Set/Reset", "signalao": "SetAO", "signalgo": "SetGO"}.get(sym.type or "")
            self.issue("readonly", target.span, f"assignment to signal `{name}`",
                       hint=f"signals cannot be assigned; write an output with {setter}" if setter else
                       "signals cannot be assigned; an input is set by the hardware (bind signal data with AliasIO)")

    # ------------------------------------------------------------------------------------------- expressions

    def expr(self, e: ast.Node, expected: RType | None, depth: int) -> RType:
        """Type ``e`` (``expected`` guides aggregates and is never checked here), record it and return it."""
        if depth > MAX_DEPTH:
            return UNKNOWN
        cls = type(e)
        if cls is ast.NameRef:  # the most common node: resolved through the scope's cache
            sym, t = self._resolve(e)
            if sym is not None:
                self._refs_out[id(e)] = sym
        else:
            t = _LITERALS.get(cls)
            if t is None:
                handler = _EXPRESSION_HANDLERS.get(cls)
                t = handler(self, e, expected, depth) if handler is not None else UNKNOWN  # placeholders
        self._types_out[id(e)] = t
        return t

    def _resolve(self, ref: ast.NameRef) -> tuple[Symbol | None, RType]:
        w = self.where
        key = ref.name.key
        names = w.names
        if names is None or key in w.fors:
            sym = self._lookup(ref)
            return sym, (self.symbol_type(sym) if sym is not None else UNKNOWN)
        hit = names.get(key)
        if hit is None:
            sym = self.symbols.lookup(key, file=w.file, routine=w.routine, at=ref.span.start, module=w.module)
            hit = names[key] = (sym, self.symbol_type(sym) if sym is not None else UNKNOWN)
        sym = hit[0]
        if sym is not None and w.decl is not None and sym.node is w.decl:
            return None, UNKNOWN  # `VAR num x := x + 1;` refers to an outer x, or is an error reported elsewhere
        return hit

    def _component(self, e: ast.Component, expected: RType | None, depth: int) -> RType:
        base = self.expr(e.base, None, depth + 1)
        if not base.known or base.dims:
            return UNKNOWN  # the symbol rules report components of arrays
        comps = self.env.components(base)
        if comps is None:
            return UNKNOWN
        key = e.name.key
        for name, ct in comps:
            if name.lower() == key:
                return ct
        return UNKNOWN  # an unknown component: the symbol rules report it

    def _index(self, e: ast.Index, expected: RType | None, depth: int) -> RType:
        base = self.expr(e.base, None, depth + 1)
        for i in e.indices:
            it = self.expr(i, NUM, depth + 1)
            if it.known and value_key(it) not in NUMERIC:
                self.issue("operator", i.span, f"array index is {it}, not a number",
                           hint=_ctime_or(i, "array indices are num expressions (1-based)"))
        if not base.known or base.dims < len(e.indices):
            return UNKNOWN
        t = base
        for _ in e.indices:
            t = t.element()
        return t

    def _lookup(self, ref: ast.NameRef) -> Symbol | None:
        """Uncached look-up of a name where it is written."""
        w = self.where
        sym = self.symbols.lookup(ref.name.text, file=w.file, routine=w.routine, at=ref.span.start, module=w.module)
        if sym is not None and w.decl is not None and sym.node is w.decl:
            return None
        return sym

    def symbol_type(self, sym: Symbol) -> RType:
        hit = self._sym_types.get(id(sym))
        if hit is not None:
            return hit
        t = UNKNOWN
        if sym.is_data and sym.type:
            if sym.kind == "builtin-data":
                base = self.env.builtin(sym.type)
            else:
                at = sym.span.start if sym.span is not None else None
                base = self.env.named(sym.type, sym.file, at) if sym.file is not None else self.env.builtin(sym.type)
            if sym.kind == "data" and isinstance(sym.node, ast.DataDecl) and sym.node.dims:
                t = self._declared_shape(sym, base)
            elif sym.dims and base.known:
                t = base.array((None,) * sym.dims)
            else:
                t = base
        self._sym_types[id(sym)] = t
        return t

    def _declared_shape(self, sym: Symbol, base: RType) -> RType:
        if not base.known:
            return UNKNOWN
        shape: list[int | None] = []
        for e in sym.node.dims:
            v = self.out.value_in(e, sym.file, sym.routine)
            shape.append(int(v) if values.is_number(v) and v == int(v) and v > 0 else None)
        return base.array(tuple(shape))

    def unary(self, e: ast.Unary, t: RType) -> RType:
        if not t.known:
            return UNKNOWN
        k = value_key(t)
        if e.op.upper() == "NOT":
            if k != "bool" or t.dims:
                self.issue("operator", e.span, f"NOT needs a bool operand, not {t}",
                           hint="NOT negates a condition; for numbers compare first, e.g. `NOT (x = 0)`")
                return BOOL
            return BOOL
        if k == "num" and not t.dims:
            return NUM
        if k in ("dnum", "pos") and not t.dims:
            return t
        if k in VECTOR_TYPES and not t.dims:
            return UNKNOWN  # not in the reference tables: not reported
        if _is_ctime(e.operand):
            self.issue("ctime", e.span, f"unary {e.op} applied to CTime(), a string", hint=CTIME_HINT)
        else:
            self.issue("operator", e.span, f"unary {e.op} needs a number, not {t}")
        return UNKNOWN

    def binary(self, e: ast.Binary, depth: int) -> RType:
        op = e.op.upper()
        left = self.expr(e.left, None, depth + 1)
        # The right side of a comparison or concatenation takes the left side's type as its context (aggregates).
        right = self.expr(e.right, left if left.known and op in ("=", "<>") else None, depth + 1)
        if isinstance(e.left, ast.Aggregate) and right.known and op in ("=", "<>"):
            self.expr(e.left, right, depth + 1)
            left = right
        result, problem = binary_type(op, left, right)
        if problem is not None:
            if _is_ctime(e.left) or _is_ctime(e.right):
                self.issue("ctime", e.span, f"CTime() used as a number: {problem}", hint=CTIME_HINT)
            else:
                self.issue("operator", e.span, problem, hint=_operator_hint(op, left, right))
        return result

    # ------------------------------------------------------------------------------------------- aggregates

    def aggregate(self, e: ast.Aggregate, expected: RType | None, depth: int) -> RType:
        if expected is None or not expected.known:
            for item in e.items:
                self.expr(item, None, depth + 1)
            return UNKNOWN
        component, self._component_item = self._component_item, False
        self.out._aggregates[id(self.where.file)].append(
            AggregateSite(e, expected, self.where.file, self.where.routine, self.where.decl, component))
        if expected.dims:
            size = expected.shape[0] if expected.shape else None
            if size is not None and len(e.items) != size:
                self.issue("aggregate", e.span,
                           f"array aggregate has {len(e.items)} element{'s' if len(e.items) != 1 else ''}; "
                           f"{expected} needs {size}",
                           hint=f"give exactly {size} values, one per element")
            elem = expected.element()
            for item in e.items:
                self._aggregate_item(item, elem, depth, None)
            return expected
        comps = self.env.components(expected)
        if comps is None:
            if self.env.is_atomic(expected):
                self.issue("aggregate", e.span, f"aggregate where a {expected} is expected",
                           hint=f"a {expected} is a single value, not a [..] list")
                for item in e.items:
                    self.expr(item, None, depth + 1)
            else:
                for item in e.items:
                    self.expr(item, None, depth + 1)
            return expected
        if len(e.items) != len(comps):
            n = len(comps)
            self.issue("aggregate", e.span,
                       f"{expected} aggregate has {len(e.items)} component{'s' if len(e.items) != 1 else ''}; "
                       f"a {expected} has {n}",
                       hint=f"{expected} = {self.env.shape_text(expected)}")
            for i, item in enumerate(e.items):
                self._aggregate_item(item, comps[i][1] if i < n else None, depth, None)
            return expected
        for item, (name, ct) in zip(e.items, comps):
            self._aggregate_item(item, ct, depth, (expected, name))
        return expected

    def _aggregate_item(self, item: ast.Node, ct: RType | None, depth: int,
                        owner: tuple[RType, str] | None) -> None:
        self._component_item = owner is not None and isinstance(item, ast.Aggregate)
        t = self.expr(item, ct, depth + 1)
        self._component_item = False
        if ct is None or isinstance(item, ast.Aggregate) or compatible(ct, t):
            return
        where = f"component `{owner[1]}` of {owner[0]}" if owner else "array element"
        if _is_ctime(item):
            self.issue("ctime", item.span, f"{where} is CTime(), a string; {ct} expected", hint=CTIME_HINT)
            return
        comps = self.env.components(ct)
        hint = f"{ct} is written {self.env.shape_text(ct)}" if comps else None
        self.issue("aggregate", item.span, f"{where} must be {ct}, not {t}", hint=hint)

    # ------------------------------------------------------------------------------------------------ calls

    def signature(self, sym: Symbol | None, want: str) -> Signature | None:
        """The signature of a routine symbol when it is of the wanted kind (``proc`` or ``func``)."""
        if sym is None:
            return None
        hit = self._signatures.get(id(sym), False)
        if hit is False:
            sig = None
            if sym.kind == "routine" and isinstance(sym.node, ast.Routine):
                sig = user_signature(sym.node)
            elif sym.kind == "builtin-routine" and sym.node is not None:
                sig = catalog_signature(sym.node)
            self._signatures[id(sym)] = sig
            hit = sig
        if hit is None:
            return None
        if want == "proc" and hit.kind not in ("instruction", "PROC"):
            return None
        if want == "func" and hit.kind not in ("function", "FUNC"):
            return None
        return hit

    def routine_symbol(self, node: ast.ProcCall | ast.Call) -> Symbol | None:
        f = self.where.file
        module = self.symbols.module_at(f, node.span.start)
        table = self._routines.get(id(module))
        if table is None:
            table = self._routines[id(module)] = {}
        key = node.name.key
        if key in table:
            return table[key]
        sym = table[key] = self.symbols.routine(node.name.text, file=f, at=node.span.start)
        return sym

    def proc_call(self, s: ast.ProcCall) -> None:
        sym = self.routine_symbol(s)
        sig = self.signature(sym, "proc")
        self.arguments(s, sym, sig, 0)

    def call(self, e: ast.Call, depth: int) -> RType:
        sym = self.routine_symbol(e)
        sig = self.signature(sym, "func")
        self.arguments(e, sym, sig, depth)
        if sig is None or not sig.returns:
            return UNKNOWN
        if sig.builtin:
            return self.env.builtin(sig.returns)
        node = sig.node
        return self.env.named(node.return_type.text, sym.file, node.span.start) if node.return_type else UNKNOWN

    def bind(self, sig: Signature, node: ast.ProcCall | ast.Call) -> Binding:
        """:func:`~rapidlint.semantic.arguments.bind`, cached by the shape of the argument list: real programs
        repeat the same few call shapes (``MoveL p, v, z, t \\WObj:=w``) thousands of times."""
        args = node.args
        shape = "|".join(f"{a.kind}:{a.name.key if a.name is not None else ''}"
                         f"{'<>' if isinstance(a.value, ast.Placeholder) else ''}" for a in args)
        table = self._bindings.get(id(sig))
        if table is None:
            table = self._bindings[id(sig)] = {}
        key = f"{node.name.text}/{shape}"
        hit = table.get(key)
        if hit is None:
            b = bind(sig, args, node.name.span, call_name=node.name.text)
            spans = {id(a.span): i for i, a in enumerate(args)}
            problems = [(p.kind, p.message, p.hint, spans.get(id(p.span), -1)) for p in b.problems]
            table[key] = (b.params, b.slots, problems)
            return b
        params, slots, problems = hit
        out = Binding(params, slots)
        for kind, message, hint, i in problems:
            out.problems.append(ArgProblem(kind, message, args[i].span if i >= 0 else node.name.span, hint))
        return out

    def arguments(self, node: ast.ProcCall | ast.Call, sym: Symbol | None, sig: Signature | None,
                  depth: int) -> None:
        binding = self.bind(sig, node) if sig is not None else None
        site = CallSite(node, self.where.file, self.where.routine, sym, sig, binding)
        self.out._calls[id(self.where.file)].append(site)
        self.out._call_by_node[id(node)] = site
        if sig is None or binding is None:
            for a in node.args:
                if a.value is not None:
                    self.expr(a.value, None, depth + 1)
            return
        shifted = False
        if sig.trusted:
            for p in binding.problems:
                if p.kind in ("exclusive", "order") and sig.confidence != "high":
                    continue  # the catalog is not sure enough of the slot structure
                self.issue("arg-" + p.kind, p.span, p.message, p.hint)
            # With a required argument missing or extra, positional arguments sit in the wrong slots: their
            # type errors would only repeat the count problem.
            shifted = any(p.kind in ("missing", "too-many") for p in binding.problems)
        for arg, param, slot in zip(node.args, binding.params, binding.slots):
            if arg.value is None:
                continue
            if arg.kind == "conditional":
                self.conditional(arg, param, sig)
                continue
            if param is None or not sig.trusted:
                self.expr(arg.value, None, depth + 1)
                continue
            candidates = slot.params if slot is not None and arg.kind == "positional" else (param,)
            self.argument(node, sig, arg, candidates, depth, quiet=shifted and arg.kind == "positional")

    def argument(self, node: ast.Node, sig: Signature, arg: ast.Argument, candidates: tuple[FormalParam, ...],
                 depth: int, quiet: bool = False) -> None:
        # Every (parameter, accepted type) pair: alternatives of the slot and the members of a union type.
        pairs = self.accepted(sig, candidates)
        expected = [t for _, t in pairs]
        single = expected[0] if len(expected) == 1 else None
        t = self.expr(arg.value, single if single is not None and single.known else None, depth + 1)
        if isinstance(arg.value, ast.Aggregate):
            chosen = candidates[0]
        else:
            fits = [p for p, et in pairs if compatible(et, t)]
            if not fits:
                if not quiet:
                    self.argument_mismatch(sig, arg, candidates, expected, t)
                return
            chosen = fits[0]
        if chosen.by_reference and not chosen.switch:
            self.reference_argument(sig, arg, chosen)

    def accepted(self, sig: Signature, candidates: tuple[FormalParam, ...]) -> list[tuple[FormalParam, RType]]:
        """``(parameter, type)`` for each parameter of ``candidates`` and each type it accepts (cached)."""
        # A slot's alternatives are one persistent tuple; a single parameter is keyed by itself.
        cache_key = id(candidates[0]) if len(candidates) == 1 else id(candidates)
        hit = self._param_types.get(cache_key)
        if hit is None or hit[0] is not candidates[0]:
            hit = self._param_types[cache_key] = (candidates[0], [(p, self.param_type(sig, p, name))
                                                                  for p in candidates for name in p.types])
        return hit[1]

    def param_type(self, sig: Signature, p: FormalParam, name: str) -> RType:
        """The type ``name`` (one member of the parameter's accepted types) as the parameter expects it."""
        if p.switch:
            return ANY
        if sig.builtin:
            base = self.env.builtin(name)
        else:
            node = sig.node
            home = self.symbols.home(node) if node is not None else None
            base = self.env.named(name, home[0] if home else None, node.span.start if node is not None else None)
        if p.dims and base.known:
            return base.array((None,) * p.dims)
        return base

    def argument_mismatch(self, sig: Signature, arg: ast.Argument, candidates: tuple[FormalParam, ...],
                          expected: list[RType], t: RType) -> None:
        names = " | ".join(p.name for p in candidates)
        want = " or ".join(str(x) for x in expected) if all(x.known for x in expected) else \
            "|".join(ty for p in candidates for ty in p.types)
        keys = {x.key for x in expected}
        callee = sig.name
        if _is_ctime(arg.value) and (keys & NUMERIC):
            self.issue("ctime", arg.value.span, f"argument {names} of {callee} is CTime(), a string; {want} "
                       "expected", hint=CTIME_HINT)
            return
        if "robtarget" in keys and t.key == "jointtarget" and not t.dims:
            self.issue("target-mixup", arg.value.span,
                       f"{callee} moves to a robtarget, but `{_text(self.where.file, arg.value)}` is a jointtarget",
                       hint="for a joint target use MoveAbsJ; to get a robtarget from it use CalcRobT(jt, tool)")
            return
        if "jointtarget" in keys and t.key == "robtarget" and not t.dims:
            self.issue("target-mixup", arg.value.span,
                       f"{callee} moves to a jointtarget, but `{_text(self.where.file, arg.value)}` is a robtarget",
                       hint="for a robtarget use MoveJ or MoveL; to get joint angles use CalcJointT(p, tool)")
            return
        hint = None
        if "string" in keys and value_key(t) in NUMERIC:
            hint = "convert with NumToStr(value, decimals) or ValToStr(value)"
        elif keys & NUMERIC and t.key == "string":
            hint = "convert with StrToVal(text, num_var) first"
        self.issue("arg-type", arg.value.span, f"argument {names} of {callee} must be {want}, not {t}",
                   hint=hint or f"signature: {sig.text()}")

    def reference_argument(self, sig: Signature, arg: ast.Argument, p: FormalParam) -> None:
        """A VAR/PERS/INOUT/REF parameter needs data (a variable, persistent, element or component)."""
        kind = self.reference_kind(arg.value)
        if kind is None:
            return
        mode = p.mode.upper()
        if p.mode == "ref" and kind != "expr":
            # REF (Dim, Present, Type, IRMQMessage) passes the data object itself so the built-in can look at it;
            # none writes through it, so a constant, a FOR variable or read-only system data is fine
            return
        text = _text(self.where.file, arg.value)
        bad = None
        if kind == "expr":
            bad = f"`{text}` is a value, not data"
        elif kind == "const":
            bad = f"`{text}` is a constant"
        elif kind == "for":
            bad = f"`{text}` is a FOR loop variable (read-only)"
        elif kind == "readonly":
            bad = f"`{text}` is read-only system data"
        elif p.mode == "pers" and kind == "var":
            bad = f"`{text}` is a variable, not a persistent"
        if bad is None:
            return
        if p.mode == "pers":
            need = "a PERS data object"
        elif p.mode == "var":
            need = "a VAR data object (or an element/component of one)"
        elif p.mode == "ref":
            need = "a data object"
        else:
            need = "a VAR or PERS data object"
        self.issue("arg-reference", arg.value.span,
                   f"parameter {p.name} of {sig.name} is {mode}: {bad}",
                   hint=f"{sig.name} writes through {p.name}, so it needs {need}; declare one and pass it")

    def reference_kind(self, e: ast.Node) -> str | None:
        """``var``/``pers``/``inout``/``const``/``for``/``readonly`` for data references, ``expr`` for values,
        None when unknown."""
        base = e
        while isinstance(base, (ast.Index, ast.Component)):
            base = base.base
        if not isinstance(base, ast.NameRef):
            return "expr"
        sym = self.out.symbol_of(base)
        if sym is None:
            return None
        if sym.kind == "data":
            return {"VAR": "var", "PERS": "pers", "CONST": "const"}.get(sym.storage or "", None)
        if sym.kind == "param":
            return {None: "var", "VAR": "var", "PERS": "pers", "INOUT": "inout"}.get(sym.storage, None)
        if sym.kind == "for":
            return "for"
        if sym.kind == "builtin-data":
            if sym.storage == "CONST":
                return "const"
            if getattr(sym.node, "readonly", False):
                return "readonly"
            return {"VAR": "var", "PERS": "pers"}.get(sym.storage or "", None)
        if sym.kind == "signal":
            return "var"
        return None

    def conditional(self, arg: ast.Argument, param: FormalParam | None, sig: Signature) -> None:
        """``\\Name?p``: p must be an optional parameter of the calling routine."""
        value = arg.value
        if not isinstance(value, ast.NameRef):
            return
        sym = self._lookup(value)
        if sym is not None:
            self._refs_out[id(value)] = sym
        if sym is None:
            return
        if sym.kind == "param" and sym.optional:
            return
        what = "a required parameter" if sym.kind == "param" else f"not a parameter of {self._routine_name()}"
        self.issue("arg-conditional", value.span,
                   f"`\\{arg.name.text if arg.name else '?'}?{value.name.text}`: `{value.name.text}` is {what}",
                   hint="the conditional form `\\Arg?p` passes the caller's optional parameter p on only when it "
                        "is present; for other data write `\\Arg:=value`")

    def _routine_name(self) -> str:
        r = self.where.routine
        return r.name.text if r is not None else "a routine"

    # ------------------------------------------------------------------------------------------------ checks

    def mismatch(self, e: ast.Node, expected: RType, actual: RType, what: str) -> None:
        if _is_ctime(e) and expected.key in NUMERIC:
            self.issue("ctime", e.span, f"{what}: CTime() returns a string, not {expected}", hint=CTIME_HINT)
            return
        hint = None
        if expected.key == "string" and value_key(actual) in NUMERIC:
            hint = "convert with NumToStr(value, decimals) or ValToStr(value)"
        elif expected.key in NUMERIC and actual.key == "string":
            hint = "convert with StrToVal(text, num_var)"
        elif expected.key == "robtarget" and actual.key == "jointtarget":
            hint = "convert with CalcRobT(jointpos, tool)"
        elif expected.key == "jointtarget" and actual.key == "robtarget":
            hint = "convert with CalcJointT(robtarget, tool)"
        elif expected.dims != actual.dims:
            hint = "array and scalar (or arrays of different dimensions) cannot be mixed"
        self.issue("assign-type", e.span, f"{what}: {actual} value where {expected} is required", hint=hint)

    def non_constant(self, e: ast.Node) -> tuple[ast.Node, str] | None:
        """The first part of ``e`` that is not constant, with why; None when ``e`` is a constant expression."""
        stack = [e]
        while stack:
            n = stack.pop()
            if isinstance(n, ast.Call):
                return n, f"`{n.name.text}(…)` is a function call"
            if isinstance(n, ast.NameRef):
                sym = self.out.symbol_of(n)
                if sym is None:
                    continue
                if sym.kind == "data" and sym.storage in ("VAR", "PERS"):
                    return n, f"`{n.name.text}` is {sym.storage} data"
                if sym.kind == "param":
                    return n, f"`{n.name.text}` is a parameter"
                if sym.kind == "builtin-data" and sym.storage != "CONST":
                    return n, f"`{n.name.text}` is {sym.storage} data"
                continue
            stack.extend(reversed(_operand_nodes(n)))
        return None


# Expression node type → how _Checker.expr types it (functions of the checker, not bound methods held by it).
_EXPRESSION_HANDLERS = {
    ast.Paren: lambda c, e, x, d: c.expr(e.inner, x, d + 1),
    ast.Component: _Checker._component,
    ast.Index: _Checker._index,
    ast.Call: lambda c, e, x, d: c.call(e, d),
    ast.Aggregate: _Checker.aggregate,
    ast.Unary: lambda c, e, x, d: c.unary(e, c.expr(e.operand, None, d + 1)),
    ast.Binary: lambda c, e, x, d: c.binary(e, d),
}


_LITERALS = {ast.NumLit: NUM, ast.StrLit: STRING, ast.BoolLit: BOOL}


def _operand_nodes(n: ast.Node) -> list[ast.Node]:
    if isinstance(n, ast.Binary):
        return [n.left, n.right]
    if isinstance(n, ast.Unary):
        return [n.operand]
    if isinstance(n, ast.Paren):
        return [n.inner]
    if isinstance(n, ast.Aggregate):
        return list(n.items)
    if isinstance(n, ast.Index):
        return [n.base, *n.indices]
    if isinstance(n, ast.Component):
        return [n.base]
    return []


# --------------------------------------------------------------------------------------------------- operators


def binary_type(op: str, left: RType, right: RType) -> tuple[RType, str | None]:
    """The result type of ``left op right`` and, when RAPID does not define the operation, why.

    Only combinations that are certainly wrong are reported (a string or bool in arithmetic, a number in AND,
    records other than pos/orient/pose in arithmetic, comparisons of different types); a vector combination the
    reference tables do not list gives an unknown result instead.
    """
    op = op.upper()
    comparison = op in ("=", "<>", "<", "<=", ">", ">=")
    if not left.known or not right.known:
        if comparison:
            return BOOL, None
        if op in ("AND", "OR", "XOR"):
            return BOOL, None
        return UNKNOWN, None
    lk, rk = value_key(left), value_key(right)
    lt, rt = left, right
    if op in ("AND", "OR", "XOR"):
        if lk == "bool" and rk == "bool" and not lt.dims and not rt.dims:
            return BOOL, None
        return BOOL, f"{op} needs bool operands, not {lt} and {rt}"
    if comparison:
        if op in ("=", "<>"):
            if _comparable(lt, rt):
                return BOOL, None
            return BOOL, f"cannot compare {lt} with {rt}"
        if lk in NUMERIC and rk in NUMERIC and not lt.dims and not rt.dims:
            return BOOL, None
        return BOOL, f"`{op}` compares numbers, not {lt} and {rt}"
    if lt.dims or rt.dims:
        return UNKNOWN, f"operator {op} is not defined for arrays ({lt}, {rt})"
    if lk in NUMERIC and rk in NUMERIC:
        if op in ("DIV", "MOD", "+", "-", "*", "/"):
            return (DNUM if "dnum" in (lk, rk) else NUM), None
    if op == "+" and lk == "string" and rk == "string":
        return STRING, None
    simple = ("num", "dnum", "string", "bool")
    if lk in VECTOR_TYPES or rk in VECTOR_TYPES:
        if lk in ("string", "bool") or rk in ("string", "bool"):
            return UNKNOWN, f"operator {op} is not defined for {lt} and {rt}"
        if op in ("+", "-") and lk == "pos" and rk == "pos":
            return POS, None
        if op == "*" and {lk, rk} <= {"pos", "num", "dnum"}:
            return POS, None
        if op == "*" and lk == "orient" and rk == "orient":
            return ORIENT, None
        other = [k for k in (lk, rk) if k not in VECTOR_TYPES and k not in NUMERIC]
        if other:
            return UNKNOWN, f"operator {op} is not defined for {lt} and {rt}"
        return UNKNOWN, None  # e.g. pos / num: not in the reference tables, so not reported
    if lk in simple and rk in simple:
        return UNKNOWN, f"operator {op} is not defined for {lt} and {rt}"
    # records without arithmetic (robtarget + pos, …)
    return UNKNOWN, f"operator {op} is not defined for {lt} and {rt}"


def _comparable(a: RType, b: RType) -> bool:
    if not a.known or not b.known:
        return True
    if a.dims or b.dims:
        return a.dims == b.dims and a.key == b.key
    ak, bk = value_key(a), value_key(b)
    return ak == bk or (ak in NUMERIC and bk in NUMERIC)


def _operator_hint(op: str, left: RType, right: RType) -> str | None:
    lk, rk = value_key(left), value_key(right)
    if op == "+" and "string" in (lk, rk) and (lk in NUMERIC or rk in NUMERIC):
        return "RAPID does not convert numbers to text implicitly: use NumToStr(value, decimals) or ValToStr(value)"
    if op == "+" and "string" in (lk, rk) and "bool" in (lk, rk):
        return "convert the bool with ValToStr(value)"
    if op in ("<", "<=", ">", ">=") and lk == "string" and rk == "string":
        return "order strings with StrOrder(a, b, STR_UPPER)"
    if op in ("AND", "OR", "XOR") and (lk in NUMERIC or rk in NUMERIC):
        return "compare numbers (and signal values) explicitly: `di1 = 1 AND di2 = 1`"
    if op in ("=", "<>") and {lk, rk} == {"bool", "num"}:
        return "a bool is TRUE or FALSE, not 1/0; a signal's value is a number: compare it with 1 or 0"
    if op in ("+", "-") and lk == "robtarget":
        return "offset a robtarget with Offs(p, dx, dy, dz) or RelTool(p, dx, dy, dz), or change p.trans"
    return None


# ------------------------------------------------------------------------------------------------------ helpers


def _is_ctime(e: ast.Node | None) -> bool:
    while isinstance(e, ast.Paren):
        e = e.inner
    return isinstance(e, ast.Call) and e.name.key == "ctime"


def _ctime_or(e: ast.Node, hint: str) -> str:
    return CTIME_HINT if _is_ctime(e) else hint


def _base_name(target: ast.Node) -> ast.NameRef | None:
    while isinstance(target, (ast.Index, ast.Component)):
        target = target.base
    return target if isinstance(target, ast.NameRef) else None


def _text(f: "ParsedFile", node: ast.Node) -> str:
    text = f.span_text(node.span) if f is not None else ""
    return " ".join(text.split()) if len(text) <= 60 else text[:57] + "..."


def _related_decl(sym: Symbol) -> tuple:
    span = sym.span
    if span is None or sym.file is None:
        return ()
    return ((f"`{sym.name}` is declared here", span, sym.file),)


# ------------------------------------------------------------------------------------------------------ rules


def issue_violations(ctx: Any, *kinds: str) -> Iterator[Any]:
    """The issues of ``kinds`` in the rule's file as violations (for the rules that report checker issues)."""
    from rapidlint.rules.base import Violation

    found = ctx.analysis(task_types)
    for kind in kinds:
        for i in found.issues_in(ctx.file, kind):
            yield Violation(i.message, i.span, hint=i.hint, fix=i.fix, related=i.related)
