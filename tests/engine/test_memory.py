"""A dropped report is freed by reference counting: a run leaves no reference cycles behind.

The engine runs with the cyclic collector off and hands the run's objects to the oldest generation at the end
(see ``rapidlint.gc_pause``), which the collector rarely visits. Any cycle that holds a report would keep
a whole run's trees, analyses and trace alive in a long-lived process (an editor, the MCP server, a generation
loop), so there must be none.
"""

from __future__ import annotations

import gc
from collections import Counter
from pathlib import Path

import pytest

from rapidlint.config import Config
from rapidlint.engine import Linter

REPO = Path(__file__).resolve().parents[2]
FIX = REPO / "fixtures"


def cyclic_garbage_of(lint) -> Counter:
    lint()  # the first run imports and caches; only a later one must leave nothing behind
    gc.collect()
    report = lint()
    assert report.files
    del report
    gc.set_debug(gc.DEBUG_SAVEALL)
    try:
        gc.collect()
        return Counter(type(o).__name__ for o in gc.garbage)
    finally:
        gc.set_debug(0)
        gc.garbage.clear()


@pytest.mark.parametrize("path", [
    "fixtures/examples/llm_generated.mod",  # semantic findings, fixes
    "fixtures/syntax/fail",  # every kind of syntax error: the recovery path
    "fixtures/syntax/pass",
    "fixtures/semantic",
])
def test_a_dropped_report_leaves_no_cycles(path):
    linter = Linter(no_plugins=True, config=Config(select=["ALL"]))
    garbage = cyclic_garbage_of(lambda: linter.lint_paths([REPO / path]))
    assert not garbage, garbage.most_common(10)


def test_a_dropped_simulation_leaves_no_cycles():
    pytest.importorskip("pinocchio")
    from rapidlint.cell import load_cell

    cell = load_cell(FIX / "cells" / "seed_pick_place.yaml")
    linter = Linter(no_plugins=True, config=Config(select=["ALL"]), inputs={"cell": cell})
    program = FIX / "programs" / "seed" / "orange_pyramid.mod"
    garbage = cyclic_garbage_of(lambda: linter.lint_paths([program]))
    assert not garbage, garbage.most_common(10)
