"""Run-time values of the RAPID interpreter and the places that hold them.

Values: ``float`` (num, dnum and their aliases), ``bool``, ``str``, :class:`Record` (any record type, built-in or
user-defined), :class:`Array` (1-based, any number of dimensions, stored flat), :class:`Signal` (an I/O signal of the
cell), :class:`Opaque` (non-value data the simulation only carries around: clock, iodev, triggdata …). Records and
arrays are mutable; assignment and IN arguments copy them (:func:`copy_value`), as RAPID does.

Places (*slots*) have ``get()``/``set()``: :class:`Var` (a data object), :class:`ElemSlot` (an array element),
:class:`CompSlot` (a record component). VAR, INOUT and PERS parameters are bound to the caller's slot, which gives
them RAPID's by-reference semantics without copying.

:class:`TypeSystem` knows every type of the task: the catalog's built-in types and the task's own RECORD and ALIAS
definitions. It builds default values and turns aggregates (plain Python lists, as an ``[a, b, …]`` expression
evaluates) into records and arrays of the declared type.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Iterable

from rapidlint.execution.errors import RapidError

NUMERIC_BASES = frozenset({"num", "dnum"})


# ------------------------------------------------------------------------------------------------------ values


class RecordType:
    """The shape of one record type: component names (as declared) and their type names (lower case)."""

    __slots__ = ("name", "names", "types", "index")

    def __init__(self, name: str, components: Iterable[tuple[str, str]]):
        self.name = name.lower()
        comps = list(components)
        self.names = tuple(n for n, _ in comps)
        self.types = tuple(t.lower() for _, t in comps)
        self.index = {n.lower(): i for i, n in enumerate(self.names)}

    def __repr__(self) -> str:
        return f"RecordType({self.name})"


class Record:
    """A record value; ``values`` in component order."""

    __slots__ = ("rtype", "values")

    def __init__(self, rtype: RecordType, values: list[Any]):
        self.rtype = rtype
        self.values = values

    @property
    def type_name(self) -> str:
        return self.rtype.name

    def component(self, name: str) -> Any:
        return self.values[self.rtype.index[name.lower()]]

    def __repr__(self) -> str:
        inner = ",".join(f"{n}={v!r}" for n, v in zip(self.rtype.names, self.values))
        return f"{self.rtype.name}[{inner}]"


class Array:
    """A RAPID array: ``dims`` sizes, elements flat in row-major order, indices from 1."""

    __slots__ = ("elem_type", "dims", "items")

    def __init__(self, elem_type: str, dims: tuple[int, ...], items: list[Any]):
        self.elem_type = elem_type
        self.dims = dims
        self.items = items

    def flat_index(self, indices: list[int]) -> int:
        if len(indices) != len(self.dims):
            raise RapidError("ERR_OUTOFBND", f"{len(indices)} indices for an array of {len(self.dims)} dimension(s)")
        flat = 0
        for i, (idx, size) in enumerate(zip(indices, self.dims)):
            if idx < 1 or idx > size:
                raise RapidError(
                    "ERR_OUTOFBND",
                    f"index {idx} of dimension {i + 1} is outside 1..{size}",
                )
            flat = flat * size + (idx - 1)
        return flat

    def __repr__(self) -> str:
        return f"Array({self.elem_type}{list(self.dims)})"


@dataclass(frozen=True, slots=True)
class Signal:
    """An I/O signal as RAPID data (signaldi, signaldo, …): its cell name and kind."""

    name: str
    kind: str  # di, do, ai, ao, gi, go


@dataclass(slots=True)
class Opaque:
    """Non-value data the simulation carries but does not model (iodev, socketdev …); ``state`` is free-form."""

    type_name: str
    state: dict[str, Any] = field(default_factory=dict)


# ------------------------------------------------------------------------------------------------------- slots


class Var:
    """A data object (declared data, a routine's local, an IN parameter, a FOR variable)."""

    __slots__ = ("name", "type_name", "storage", "value", "dims", "init", "module", "state")

    UNINIT = "uninit"
    READY = "ready"
    BUSY = "busy"

    def __init__(self, name: str, type_name: str, storage: str, value: Any = None, dims: tuple[int, ...] = ()):
        self.name = name
        self.type_name = type_name
        self.storage = storage  # VAR, PERS, CONST, IN (parameter), FOR
        self.value = value
        self.dims = dims
        self.init = None  # (DataDecl, module) while the initial value is still to be computed
        self.module = None
        self.state = Var.READY

    def get(self) -> Any:
        return self.value

    def set(self, value: Any) -> None:
        self.value = value

    def __repr__(self) -> str:
        return f"Var({self.storage} {self.type_name} {self.name}={self.value!r})"


class ElemSlot:
    __slots__ = ("array", "index")

    def __init__(self, array: Array, index: int):
        self.array = array
        self.index = index

    def get(self) -> Any:
        return self.array.items[self.index]

    def set(self, value: Any) -> None:
        self.array.items[self.index] = value


class CompSlot:
    __slots__ = ("record", "index")

    def __init__(self, record: Record, index: int):
        self.record = record
        self.index = index

    def get(self) -> Any:
        return self.record.values[self.index]

    def set(self, value: Any) -> None:
        self.record.values[self.index] = value


class ValueSlot:
    """A read-only place for a computed value passed where a reference is expected (an expression given for an
    INOUT/VAR parameter is a program error the semantic tier reports; the simulation passes a temporary)."""

    __slots__ = ("value",)

    def __init__(self, value: Any):
        self.value = value

    def get(self) -> Any:
        return self.value

    def set(self, value: Any) -> None:
        self.value = value


def copy_value(v: Any) -> Any:
    """A deep copy of records and arrays (RAPID value semantics); other values are immutable."""
    if isinstance(v, Record):
        return Record(v.rtype, [copy_value(x) for x in v.values])
    if isinstance(v, Array):
        return Array(v.elem_type, v.dims, [copy_value(x) for x in v.items])
    return v


# ------------------------------------------------------------------------------------------------- type system


class TypeSystem:
    """Built-in types (from the catalog) and the task's RECORD/ALIAS definitions."""

    def __init__(self, catalog: Any):
        self.catalog = catalog
        self._records: dict[str, RecordType | None] = {}
        self._user_records: dict[str, list[tuple[str, str]]] = {}
        self._aliases: dict[str, str] = {}
        self._base_cache: dict[str, str] = {}

    def add_record(self, name: str, components: list[tuple[str, str]]) -> None:
        self._user_records[name.lower()] = components
        self._base_cache.clear()

    def add_alias(self, name: str, base: str) -> None:
        self._aliases[name.lower()] = base.lower()
        self._base_cache.clear()

    def base(self, type_name: str) -> str:
        """The base type name (lower case) with aliases followed; the name itself when unknown."""
        hit = self._base_cache.get(type_name)
        if hit is not None:
            return hit
        result = self._base(type_name)
        self._base_cache[type_name] = result
        return result

    def _base(self, type_name: str) -> str:
        t = type_name.lower()
        seen = set()
        while t in self._aliases and t not in seen:
            seen.add(t)
            t = self._aliases[t]
        if t in self._user_records:
            return t
        b = self.catalog.base_type(t) if self.catalog is not None else None
        return b.lower() if b else t

    def is_numeric(self, type_name: str) -> bool:
        return self.base(type_name) in NUMERIC_BASES

    def record_type(self, type_name: str) -> RecordType | None:
        """The record shape of a type (aliases resolved), or None for non-records / uncatalogued records."""
        t = self.base(type_name)
        if t in self._records:
            return self._records[t]
        rt: RecordType | None = None
        if t in self._user_records:
            rt = RecordType(t, self._user_records[t])
        elif self.catalog is not None:
            comps = self.catalog.record_components(t)
            if comps:
                rt = RecordType(t, [(c.name, c.type) for c in comps])
        self._records[t] = rt
        return rt

    def default(self, type_name: str, dims: tuple[int, ...] = ()) -> Any:
        """The value a declaration without initial value gets: 0, FALSE, "", records of defaults, arrays."""
        if dims:
            n = 1
            for d in dims:
                n *= d
            if n <= 0:
                return Array(type_name.lower(), dims, [])
            first = self.default(type_name)
            if isinstance(first, (float, bool, str)):  # immutable: one value shared by every element
                return Array(type_name.lower(), dims, [first] * n)
            return Array(type_name.lower(), dims, [first] + [self.default(type_name) for _ in range(n - 1)])
        t = self.base(type_name)
        if t in NUMERIC_BASES:
            return 0.0
        if t == "bool":
            return False
        if t == "string":
            return ""
        rt = self.record_type(t)
        if rt is not None:
            return Record(rt, [self.default(ct) for ct in rt.types])
        return Opaque(t)

    def coerce(self, value: Any, type_name: str, dims: tuple[int, ...] | None = None) -> Any:
        """``value`` as data of ``type_name``: aggregates (lists) become records or arrays, numbers stay floats.

        ``dims`` is the declared array shape (None: not an array, or take the shape from the value).
        Raises :class:`RapidError` ``ERR_ARGVALERR``-style type mismatches as ``TYPE`` errors: the semantic tier
        reports them; the simulation cannot continue with such a statement.
        """
        if dims:
            return self._coerce_array(value, type_name, dims)
        if isinstance(value, Array):
            return copy_value(value)
        t = self.base(type_name)
        if t in NUMERIC_BASES:
            if isinstance(value, bool):
                raise RapidError("TYPE", f"a bool where a {type_name} is expected")
            if isinstance(value, (int, float)):
                return float(value)
            if isinstance(value, Signal):
                return value  # resolved to its value by the reader (a signal passed for a num)
            raise RapidError("TYPE", f"{_describe(value)} where a {type_name} is expected")
        if t == "bool":
            if isinstance(value, bool):
                return value
            raise RapidError("TYPE", f"{_describe(value)} where a bool is expected")
        if t == "string":
            if isinstance(value, str):
                return value
            raise RapidError("TYPE", f"{_describe(value)} where a string is expected")
        rt = self.record_type(t)
        if rt is not None:
            if isinstance(value, Record):
                if value.rtype.name != rt.name and len(value.values) == len(rt.names):
                    # A record of another type with the same shape (e.g. a user alias): keep the values.
                    return Record(rt, [self.coerce(v, ct) for v, ct in zip(value.values, rt.types)])
                return copy_value(value)
            if isinstance(value, list):
                if len(value) != len(rt.names):
                    raise RapidError(
                        "TYPE", f"an aggregate of {len(value)} items for {rt.name}, which has {len(rt.names)} components"
                    )
                return Record(rt, [self.coerce(v, ct) for v, ct in zip(value, rt.types)])
            raise RapidError("TYPE", f"{_describe(value)} where a {rt.name} is expected")
        return value  # atomic non-value types (signals, opaque data): taken as they are

    def _coerce_array(self, value: Any, type_name: str, dims: tuple[int, ...]) -> Array:
        if isinstance(value, Array):
            if value.dims != dims:
                raise RapidError("TYPE", f"an array of shape {list(value.dims)} where {list(dims)} is expected")
            return copy_value(value)
        if not isinstance(value, list):
            raise RapidError("TYPE", f"{_describe(value)} where an array is expected")
        items: list[Any] = []

        def walk(v: Any, level: int) -> None:
            if level == len(dims):
                items.append(self.coerce(v, type_name))
                return
            if not isinstance(v, list) or len(v) != dims[level]:
                got = len(v) if isinstance(v, list) else 1
                raise RapidError("TYPE", f"dimension {level + 1} has {got} items, the declaration {dims[level]}")
            for x in v:
                walk(x, level + 1)

        walk(value, 0)
        return Array(type_name.lower(), dims, items)


def _describe(value: Any) -> str:
    if isinstance(value, bool):
        return "a bool"
    if isinstance(value, (int, float)):
        return "a num"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, Record):
        return f"a {value.rtype.name}"
    if isinstance(value, list):
        return "an aggregate"
    if isinstance(value, Signal):
        return f"signal {value.name}"
    if isinstance(value, Opaque):
        return f"{value.type_name} data without a value the simulation knows"
    return f"a {type(value).__name__}"


# --------------------------------------------------------------------------------------- records <-> geometry


def pos_of(r: Record) -> tuple[float, float, float]:
    v = r.values
    return (float(v[0]), float(v[1]), float(v[2]))


def quat_of(r: Record) -> tuple[float, float, float, float]:
    v = r.values
    return (float(v[0]), float(v[1]), float(v[2]), float(v[3]))


def pose_of(r: Record) -> tuple[tuple[float, float, float], tuple[float, float, float, float]]:
    """A pose-shaped record (pose, or the first two components of robtarget) as a ``(pos, quat)`` tuple."""
    return (pos_of(r.values[0]), quat_of(r.values[1]))


def is_finite_number(x: Any) -> bool:
    return isinstance(x, float) and math.isfinite(x)
