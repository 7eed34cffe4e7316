"""The interpreter's pieces: every name the interpreter module offered before its split is still importable there,
and is the same object as in its new home (plugins and older code import from ``rapidlint.execution.interpreter``)."""

import importlib

import pytest

HOMES = {
    "limits": ["DEFAULT_STEP_BUDGET", "DEFAULT_TIME_BUDGET_S", "DEFAULT_MAX_DEPTH", "DEFAULT_BUSY_STEPS",
               "MAX_ARRAY_VALUES", "VALUES_PER_STEP", "DEFAULT_MAX_MOVES", "NUM_MAX", "NO_OP_CATEGORIES",
               "SILENT_NO_OPS", "EXTRA_CONSTANTS"],
    "frames": ["NotPresent", "RoutineInfo", "Frame", "ErrorNumbers"],
}


@pytest.mark.parametrize("home, name", [(h, n) for h, names in HOMES.items() for n in names])
def test_old_path_offers_the_same_object(home, name):
    old = importlib.import_module("rapidlint.execution.interpreter")
    new = importlib.import_module(f"rapidlint.execution.{home}")
    assert getattr(old, name) is getattr(new, name)
    assert name in old.__all__


def test_the_interpreter_is_made_of_its_mixins():
    from rapidlint.execution.calls import CallsMixin
    from rapidlint.execution.expressions import ExpressionsMixin
    from rapidlint.execution.interpreter import Interpreter
    from rapidlint.execution.statements import StatementsMixin
    from rapidlint.execution.storage import StorageMixin

    for mixin in (CallsMixin, StatementsMixin, ExpressionsMixin, StorageMixin):
        assert issubclass(Interpreter, mixin)
    # one definition per method: no mixin shadows another's method or the interpreter's own
    seen: dict[str, type] = {}
    for cls in Interpreter.__mro__[:-1]:
        for attr in vars(cls):
            if not attr.startswith("__"):
                assert attr not in seen, f"{attr} defined in {seen.get(attr)} and {cls}"
                seen[attr] = cls
