"""Suggestions by value for unknown names that encode a quantity: speeddata ``v<mm/s>`` and zonedata ``z<mm>``.

Spelling is the wrong measure for these names: ``v250`` is one edit from ``v2500``, ten times faster, and ``z3``
one edit from ``z30``. A model applies a did-you-mean without judgement, so for such a name the suggestion is made
by value — the predefined data nearest below and above the number (``v250`` → ``v200`` / ``v300``; ``z3`` →
``z1`` / ``z5``), the task's own declarations with exactly that TCP speed or zone, and for a speed the
declaration that would make the name mean what it says. A faster speed or a larger zone is never the only
choice: the slower / smaller neighbour (or the declaration) always comes first.

:func:`value_suggestion` is the one entry point; the unknown-name rules (RL202/RL204 through the did-you-mean of
:mod:`rapidlint.semantic.names_policy`) call it before spelling.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from rapidlint.semantic.values import format_num, literal_number

_SPEED_NAME = re.compile(r"v(\d+(?:_\d+)?)")
_ZONE_NAME = re.compile(r"z(\d+(?:_\d+)?)")
# The value pattern of the predefined speeds (v100 = [100,500,5000,1000]), for a declaration that makes an
# unknown vN mean N mm/s.
_SPEED_REST = (500, 5000, 1000)


@dataclass(frozen=True)
class Quantity:
    """A name that encodes a number: ``kind`` ``speed`` (mm/s) or ``zone`` (mm of TCP path zone)."""

    kind: str
    value: float


def quantity_of(name: str) -> Quantity | None:
    """``v250`` → speed 250; ``z3`` → zone 3; ``v2_5`` → speed 2.5; anything else → None."""
    key = name.lower()
    for kind, rx in (("speed", _SPEED_NAME), ("zone", _ZONE_NAME)):
        m = rx.fullmatch(key)
        if m:
            return Quantity(kind, float(m.group(1).replace("_", ".")))
    return None


def _predefined(catalog: Any, kind: str) -> list[tuple[float, str]]:
    """(quantity, name) of the catalog's predefined speeds (``v5`` … ``v7000``) or zones (``fine``, ``z0`` …)."""
    out: list[tuple[float, str]] = []
    if catalog is None:
        return out
    type_name = "speeddata" if kind == "speed" else "zonedata"
    for item in _catalog_data(catalog):
        if getattr(item, "type", None) != type_name:
            continue
        name = item.name
        value = getattr(item, "value", None)
        if kind == "speed":
            if _SPEED_NAME.fullmatch(name.lower()) and isinstance(value, (list, tuple)) and value:
                out.append((float(value[0]), name))
        elif name.lower() == "fine":
            out.append((0.0, name))
        elif _ZONE_NAME.fullmatch(name.lower()) and isinstance(value, (list, tuple)) and len(value) > 1:
            out.append((float(value[1]), name))
    return sorted(out)


def _catalog_data(catalog: Any):
    data = getattr(catalog, "data", None)
    return list(data.values()) if data is not None else []


def _declared(table: Any, kind: str, value: float) -> list[str]:
    """Data of the task of the right type whose literal initial value has exactly that TCP speed / zone."""
    type_name = "speeddata" if kind == "speed" else "zonedata"
    index = 0 if kind == "speed" else 1
    found = []
    for sym in table.symbols:
        if sym.kind != "data" or sym.type != type_name or sym.dims:
            continue
        init = getattr(sym.node, "init", None)
        items = getattr(init, "items", None)
        if not items or len(items) <= index:
            continue
        v = literal_number(items[index])
        if v is not None and v == value:
            found.append(sym.name)
    return sorted(set(found), key=str.lower)


def neighbours(catalog: Any, q: Quantity) -> tuple[tuple[float, str] | None, tuple[float, str] | None]:
    """The predefined data nearest below and nearest above ``q`` (either may be None)."""
    table = _predefined(catalog, q.kind)
    below = [t for t in table if t[0] < q.value]
    above = [t for t in table if t[0] > q.value]
    return (below[-1] if below else None), (above[0] if above else None)


def value_suggestion(name: str, table: Any) -> str | None:
    """The hint for an unknown ``name`` that encodes a speed or a zone, or None for other names.

    ``table`` is the task's symbol table (its ``catalog`` and ``symbols``).
    """
    q = quantity_of(name)
    if q is None:
        return None
    catalog = getattr(table, "catalog", None)
    below, above = neighbours(catalog, q)
    if below is None and above is None:
        return None
    unit = "mm/s" if q.kind == "speed" else "mm"
    what = "speed" if q.kind == "speed" else "zone"
    slower, faster = ("slower", "faster") if q.kind == "speed" else ("smaller", "larger")
    options = []
    declared = _declared(table, q.kind, q.value)
    for own in declared:
        options.append(f"`{own}` (declared in this task, {format_num(q.value)} {unit})")
    if below is not None:
        options.append(f"`{below[1]}` ({_describe(below, unit)}, {slower})")
    if above is not None:
        options.append(f"`{above[1]}` ({_describe(above, unit)}, {faster})")
    declaration = None
    if q.kind == "speed":
        rest = ",".join(str(v) for v in _SPEED_REST)
        declaration = f"`CONST speeddata {name} := [{format_num(q.value)},{rest}];`"
    head = f"`{name}` is not a predefined {what}data"
    if below is None and not declared and declaration is not None:
        # nothing slower exists: the declaration comes first, so that a faster speed is never the first choice
        return f"{head}; declare it: {declaration}, or use " + " or ".join(options) + "."
    text = f"{head}; by value ({format_num(q.value)} {unit}) the nearest are " + " or ".join(options)
    if declaration is not None:
        text += f", or declare it: {declaration}"
    return text + "."


def _describe(item: tuple[float, str], unit: str) -> str:
    value, name = item
    if name.lower() == "fine":
        return "stop point"
    return f"{format_num(value)} {unit}"
