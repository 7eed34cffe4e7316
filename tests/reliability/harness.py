"""The fuzzing property, shared by the tests and ``bench/fuzz_long.py``.

Every input must end in a clean result or diagnostics: no exception escapes the engine, no internal-error
diagnostic (RL001) and no plugin error, no NaN or infinity in what is reported, within :data:`TIME_BOUND_S` —
and linting it a second time gives the same JSON.

The time bound is a hang detector, not a speed target: it is two orders of magnitude above the time these small
inputs take, so a failure means a loop that does not end or work that explodes, not a slow machine.
"""

from __future__ import annotations

import json
import re
import time
from dataclasses import dataclass
from typing import Any, Mapping

#: Seconds of CPU one input (both runs) may take before it counts as a hang.
TIME_BOUND_S = 20.0

_NON_FINITE = re.compile(r"\b(nan|-?inf(inity)?)\b", re.I)
_QUOTED = re.compile(r"`[^`]*`")  # names and code quoted in messages are the user's, not computed numbers


class PropertyFailure(AssertionError):
    """An input broke the property; the message says how."""


@dataclass
class Outcome:
    codes: list[str]
    seconds: float
    report_json: dict[str, Any]


def _make_linter():
    from rapidlint.engine import Linter

    return Linter(no_plugins=True)


_LINTER = None


def default_linter():
    """One linter (core rules, no third-party plugins) reused across inputs, as an editor integration would."""
    global _LINTER
    if _LINTER is None:
        _LINTER = _make_linter()
    return _LINTER


def _run(linter, data: bytes | str, path: str) -> dict[str, Any]:
    report = linter.lint_source(data, path)
    internal = [d for d in report.diagnostics if d.code == "RL001"]
    if internal or report.errors:
        details = "; ".join([d.message for d in internal] + list(report.errors))
        tb = report.tracebacks[-1] if report.tracebacks else ""
        raise PropertyFailure(f"internal error: {details}\n{tb}")
    out = report.to_json()
    source = data.decode("utf-8", "replace") if isinstance(data, bytes) else data
    for d in out["diagnostics"]:
        for text in (d.get("message") or "", d.get("hint") or ""):
            if computed_non_finite(text, source):
                raise PropertyFailure(f"non-finite number in {d['code']}: {text}")
    return out


def computed_non_finite(text: str, source: str) -> str | None:
    """A ``nan``/``inf`` word in a message that rapidlint computed, or None. Code quoted in backticks is the
    user's; so is such a word when the input itself has it (quoted code may hold a backtick of its own, as in
    ``MoveL "a`b", "INF"``, which no quote-stripping can pair up)."""
    for m in _NON_FINITE.finditer(_QUOTED.sub("", text)):
        if not re.search(rf"(?<![A-Za-z0-9_]){re.escape(m.group(0))}(?![A-Za-z0-9_])", source, re.I):
            return m.group(0)
    return None


def check_input(data: bytes | str, path: str = "fuzz.mod", *, linter=None,
                inputs: Mapping[str, Any] | None = None) -> Outcome:
    """Lint ``data`` twice and check the property; raises :class:`PropertyFailure` (or the escaped exception).

    ``inputs`` (such as ``{"cell": cell}``) need a linter of their own: a fresh one is made for them.
    """
    if linter is None:
        if inputs:
            from rapidlint.engine import Linter

            linter = Linter(no_plugins=True, inputs=inputs)
        else:
            linter = default_linter()
    start = time.process_time()  # CPU time: on a loaded shared machine wall time measures the neighbours
    first = _run(linter, data, path)
    second = _run(linter, data, path)
    seconds = time.process_time() - start
    if json.dumps(first, sort_keys=True) != json.dumps(second, sort_keys=True):
        raise PropertyFailure("the same input gave different diagnostics on a second run:\n"
                              f"{_diff(first, second)}")
    if seconds > TIME_BOUND_S:
        raise PropertyFailure(f"took {seconds:.1f} s (bound {TIME_BOUND_S:.0f} s)")
    return Outcome([d["code"] for d in first["diagnostics"]], seconds, first)


def _diff(a: dict, b: dict) -> str:
    la = [json.dumps(d, sort_keys=True) for d in a["diagnostics"]]
    lb = [json.dumps(d, sort_keys=True) for d in b["diagnostics"]]
    only_a = [x for x in la if x not in lb][:3]
    only_b = [x for x in lb if x not in la][:3]
    return "first only: " + "\n".join(only_a) + "\nsecond only: " + "\n".join(only_b)


def non_finite_numbers(obj: Any, path: str = "trace", _seen: set[int] | None = None) -> list[str]:
    """Paths of the float NaN/infinity values inside ``obj`` (dataclasses, pydantic models, containers)."""
    import math
    from dataclasses import fields, is_dataclass

    seen = _seen if _seen is not None else set()
    if id(obj) in seen:
        return []
    found: list[str] = []
    if isinstance(obj, float):
        return [path] if not math.isfinite(obj) else []
    if isinstance(obj, (str, bytes, int, bool)) or obj is None:
        return []
    seen.add(id(obj))
    if isinstance(obj, Mapping):
        for k, v in obj.items():
            found += non_finite_numbers(v, f"{path}[{k!r}]", seen)
    elif isinstance(obj, (list, tuple, set, frozenset)):
        for i, v in enumerate(obj):
            found += non_finite_numbers(v, f"{path}[{i}]", seen)
    elif is_dataclass(obj):
        for f in fields(obj):
            found += non_finite_numbers(getattr(obj, f.name, None), f"{path}.{f.name}", seen)
    elif hasattr(obj, "model_dump"):
        found += non_finite_numbers(obj.model_dump(), path, seen)
    elif hasattr(obj, "__slots__"):
        for name in obj.__slots__:
            found += non_finite_numbers(getattr(obj, name, None), f"{path}.{name}", seen)
    return found
