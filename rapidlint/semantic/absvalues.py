"""Abstract values for the data-flow analysis (:mod:`rapidlint.semantic.dataflow`).

An abstract value stands for the set of values a datum can hold at one point of a routine:

* a plain Python value (``float``, ``bool``, ``str``, ``list`` for an aggregate) — exactly that value, as
  :mod:`rapidlint.semantic.values` represents constants;
* :class:`Range` — a number between two bounds (inclusive); ``taken`` marks the counter of a FOR loop with constant
  bounds, which takes *every* value of its progression, so ``a{i}`` with the range leaving ``a``'s dimension fails
  on one of the iterations (a range from a comparison like ``x < 5`` only says where the value is not);
* :class:`Token` — one value that is not known but is the same wherever the token appears (a parameter passed by
  value, the answer of ``Present(p)``), so ``y := x; … y = x`` is known to be TRUE;
* :data:`UNKNOWN` — anything.

Operations never raise: anything they cannot decide is UNKNOWN. They are exact where they answer, so a verdict
built from them ("always TRUE") holds on every run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from rapidlint.semantic.values import UNKNOWN, _binary, _unary, is_number


@dataclass(frozen=True, slots=True)
class Range:
    lo: float
    hi: float
    taken: bool = False  # every value of a FOR progression is actually reached


@dataclass(frozen=True, slots=True)
class Token:
    """An unknown value with an identity: ``key`` is ``("param", name)`` or ``("present", name)``."""

    key: tuple


def known(v: Any) -> bool:
    """A single concrete value."""
    return v is not UNKNOWN and not isinstance(v, (Range, Token))


def same(a: Any, b: Any) -> bool:
    """Whether two abstract values are the same abstract value (not just possibly equal)."""
    if a is UNKNOWN or b is UNKNOWN:
        return a is b
    if type(a) is not type(b) and not (is_number(a) and is_number(b)):
        return False
    return a == b


def join(a: Any, b: Any) -> Any:
    """The least abstract value covering both (as far as this domain can say)."""
    if same(a, b):
        return a
    ra, rb = bounds(a), bounds(b)
    if ra is not None and rb is not None:
        return Range(min(ra[0], rb[0]), max(ra[1], rb[1]))
    return UNKNOWN


def bounds(v: Any) -> tuple[float, float] | None:
    """Lower and upper bound of a numeric abstract value, None when it is not one."""
    if is_number(v):
        return (float(v), float(v))
    if isinstance(v, Range):
        return (v.lo, v.hi)
    return None


def unary(op: str, v: Any) -> Any:
    if known(v):
        return _unary(op, v)
    if isinstance(v, Range) and op == "-":
        return Range(-v.hi, -v.lo)
    return UNKNOWN


def binary(op: str, a: Any, b: Any) -> Any:
    op = op.upper()
    if op in ("AND", "OR"):
        # FALSE AND x, TRUE OR x are known whatever x is
        for x in (a, b):
            if x is (op == "OR"):
                return op == "OR"
        if known(a) and known(b):
            return _binary(op, a, b)
        return UNKNOWN
    if known(a) and known(b):
        return _binary(op, a, b)
    if isinstance(a, Token) and a == b:
        return {"=": True, "<>": False, "<=": True, ">=": True, "<": False, ">": False}.get(op, UNKNOWN)
    ra, rb = bounds(a), bounds(b)
    if ra is None or rb is None:
        return UNKNOWN
    if op in ("+", "-") and (isinstance(a, Range) and a.taken and is_number(b) or
                             op == "+" and isinstance(b, Range) and b.taken and is_number(a)):
        shifted = _range_arith(op, ra, rb)  # a FOR counter plus a constant still takes every value
        return Range(shifted.lo, shifted.hi, taken=True) if isinstance(shifted, Range) else shifted
    return _compare_ranges(op, ra, rb) if op in _COMPARISONS else _range_arith(op, ra, rb)


_COMPARISONS = frozenset({"=", "<>", "<", "<=", ">", ">="})


def _compare_ranges(op: str, a: tuple[float, float], b: tuple[float, float]) -> Any:
    (alo, ahi), (blo, bhi) = a, b
    if op in ("=", "<>"):
        if ahi < blo or bhi < alo:
            return op == "<>"
        return UNKNOWN  # overlapping ranges: even two equal points of ranges need not be the same value
    if op == "<":
        return True if ahi < blo else False if alo >= bhi else UNKNOWN
    if op == "<=":
        return True if ahi <= blo else False if alo > bhi else UNKNOWN
    if op == ">":
        return True if alo > bhi else False if ahi <= blo else UNKNOWN
    if op == ">=":
        return True if alo >= bhi else False if ahi < blo else UNKNOWN
    return UNKNOWN


def _range_arith(op: str, a: tuple[float, float], b: tuple[float, float]) -> Any:
    (alo, ahi), (blo, bhi) = a, b
    if op == "+":
        lo, hi = alo + blo, ahi + bhi
    elif op == "-":
        lo, hi = alo - bhi, ahi - blo
    elif op == "*" and all(math.isfinite(x) for x in (alo, ahi, blo, bhi)):
        products = (alo * blo, alo * bhi, ahi * blo, ahi * bhi)
        lo, hi = min(products), max(products)
    else:
        return UNKNOWN
    if math.isnan(lo) or math.isnan(hi):
        return UNKNOWN
    return Range(lo, hi)


def describe(v: Any) -> str:
    """The value as a RAPID reader would write it (for messages)."""
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if is_number(v):
        return f"{v:g}"
    if isinstance(v, str):
        return '"' + v.replace('"', '""') + '"'
    if isinstance(v, Range):
        return f"between {v.lo:g} and {v.hi:g}"
    if isinstance(v, list):
        return "[" + ", ".join(describe(x) for x in v) + "]"
    return "unknown"
