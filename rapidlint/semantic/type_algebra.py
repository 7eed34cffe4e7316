"""The type algebra of the RAPID type checker: :class:`RType`, its compatibility and operator tables, and the
:class:`TypeEnv` that resolves type names and record components.

Pure functions of types; nothing here walks code (that is :mod:`rapidlint.semantic.type_checker`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from rapidlint.semantic.symbols import Symbol, TaskSymbols
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile

MAX_DEPTH = 150

NUMERIC = frozenset({"num", "dnum"})
SIGNAL_TYPES = frozenset({"signaldi", "signaldo", "signalgi", "signalgo", "signalai", "signalao"})
# Records the arithmetic operators are defined for (rapid-syntax.md §7).
VECTOR_TYPES = frozenset({"pos", "orient", "pose"})

CTIME_HINT = ("CTime returns a string hh:mm:ss; for elapsed seconds use a clock (`ClkStart clk;` … "
              "`ClkRead(clk)`), for the time of day as a number `GetTime(\\Sec)`")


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


# Literal node type → its type.
_LITERALS = {ast.NumLit: NUM, ast.StrLit: STRING, ast.BoolLit: BOOL}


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
