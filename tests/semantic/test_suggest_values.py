"""Unknown speed and zone names are answered by value (v250 → v200 / v300), never by spelling (v2500)."""

from __future__ import annotations

import re

import pytest

from rapidlint import lint_source
from rapidlint.catalog import load_catalog
from rapidlint.semantic.suggest_values import neighbours, quantity_of, value_suggestion

TARGET = "[[500,0,400],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]"

# unknown name → (the name offered below (slower / smaller), the name offered above), in the hint in this order
TABLE = [
    ("v250", "v200", "v300"),
    ("v7", "v5", "v10"),
    ("v1", None, "v5"),          # below the slowest predefined: the declaration is offered first
    ("v450", "v400", "v500"),
    ("v9000", "v7000", None),
    ("v2_5", None, "v5"),
    ("z3", "z1", "z5"),
    ("z25", "z20", "z30"),
    ("z300", "z200", None),
    ("z7", "z5", "z10"),
]


class _Table:
    def __init__(self, catalog, symbols=()):
        self.catalog = catalog
        self.symbols = list(symbols)


@pytest.fixture(scope="module")
def catalog():
    return load_catalog()


@pytest.mark.parametrize("name, below, above", TABLE)
def test_suggestion_table(catalog, name, below, above):
    hint = value_suggestion(name, _Table(catalog))
    offered = re.findall(r"`(\w+)` \(", hint)
    assert offered == [n for n in (below, above) if n], hint
    q = quantity_of(name)
    if q.kind == "speed":  # the declaration that makes the name mean its number is always offered
        assert f"CONST speeddata {name} := [" in hint
        assert "slower" in hint or below is None
    # never a faster (larger) one as the only or the first choice
    assert below is not None or hint.index("declare it") < hint.index(f"`{above}`")


def test_spelling_neighbours_are_not_offered(catalog):
    hint = value_suggestion("v250", _Table(catalog))
    assert "v2500" not in hint and "v50" not in hint
    assert value_suggestion("z3", _Table(catalog)).count("z30") == 0


def test_other_names_are_left_to_spelling(catalog):
    assert value_suggestion("vfast", _Table(catalog)) is None
    assert value_suggestion("pHome", _Table(catalog)) is None
    assert quantity_of("v100") is not None and neighbours(catalog, quantity_of("v100")) == ((80.0, "v80"),
                                                                                          (150.0, "v150"))


def test_in_the_program_hint_and_declared_speed():
    text = (f"MODULE m\n  CONST speeddata vMid := [250,500,5000,1000];\n  CONST robtarget p := {TARGET};\n"
            "  PROC main()\n    MoveJ p, v250, z3, tool0;\n    MoveL p, vMid, fine, tool0;\n  ENDPROC\nENDMODULE\n")
    found = {d.message.split("`")[1]: d for d in lint_source(text, path="m.mod").diagnostics
             if d.code in ("RL202", "RL204")}
    assert "`vMid` (declared in this task, 250 mm/s)" in found["v250"].hint
    assert "`v200` (200 mm/s, slower)" in found["v250"].hint and "v2500" not in found["v250"].hint
    assert "`z1` (1 mm, smaller) or `z5` (5 mm, larger)" in found["z3"].hint
