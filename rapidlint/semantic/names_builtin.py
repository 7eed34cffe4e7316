"""Which built-in routine an unknown instruction or function name most likely meant, and the call rewritten.

A model that half-knows RAPID writes the routine it means in the words of another API: ``SetDigitalOutput`` for
``SetDO``, ``MoveLinear`` for ``MoveL``. Spelling similarity alone misses these (``SetDigitalOutput`` and ``SetDO``
share little), so candidates from the catalog are ranked on three things:

* spelling: difflib's ratio of the two names;
* word parts: the built-in name read as the first letters of the written name's words (``Set·D·O`` from
  ``Set·Digital·Output``, ``Move·L`` from ``Move·Linear``), which is how ABB abbreviates;
* the call's argument shapes: the candidate's parameters accept the arguments as written (count, names and the
  types known of them).

A candidate is *meant* when its name matches closely (a ratio of at least 0.85, or a word-part reading that uses
every word) and the arguments fit it. The name rules then report the built-in, with the call rewritten in the
hint and an unsafe fix that renames it (unsafe: the program may really call a routine of a module that is not
given). The curated hallucination table (catalog/data/hallucinations.json) keeps its advice; its ``see`` entries
are ranked the same way, so that its hint can quote the rewritten call too.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from typing import Any, Iterable

from rapidlint.diagnostics import Edit, Fix
from rapidlint.semantic.arguments import bind, catalog_signature
from rapidlint.syntax import ast

_WORD = re.compile(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+")
STRONG_RATIO = 0.85


@dataclass(slots=True)
class Meant:
    """The built-in a name most likely meant: its spelling, the rewritten call and a fix that renames."""

    name: str
    call: str
    fix: Fix
    score: float


def word_parts(name: str) -> list[str]:
    """``SetDigitalOutput`` → ``["set", "digital", "output"]``; ``DIRead`` → ``["di", "read"]``; ``set_do`` →
    ``["set", "do"]``."""
    return [w.lower() for w in _WORD.findall(name)]


def parts_reading(candidate: str, words: list[str]) -> float:
    """The share of ``words`` used when ``candidate`` (lower case) is read as non-empty prefixes of some of the
    words, in order, starting with the first word; 0 when it cannot be read so."""
    used = _words_used(candidate, tuple(words), 0, 0, {})
    return used / len(words) if used > 0 and words else 0.0


def _words_used(candidate: str, words: tuple[str, ...], ci: int, wi: int, memo: dict) -> int:
    """The most words usable to spell ``candidate[ci:]`` from ``words[wi:]`` (the first chunk from the first
    word); -1 when impossible. A module-level function: a recursive closure would be a reference cycle."""
    if ci == len(candidate):
        return 0
    key = (ci, wi)
    if key in memo:
        return memo[key]
    found = -1
    for w in range(wi, len(words) if ci else min(1, len(words))):
        word = words[w]
        k = 0
        while k < len(word) and ci + k < len(candidate) and candidate[ci + k] == word[k]:
            k += 1
            rest = _words_used(candidate, words, ci + k, w + 1, memo)
            if rest >= 0:
                found = max(found, rest + 1)
    memo[key] = found
    return found


def name_score(written: str, candidate: str) -> float:
    """How close ``candidate`` is to the written name: the larger of the spelling ratio and the word-part reading
    (a reading that uses every word scores 1)."""
    w, c = written.lower(), candidate.lower()
    ratio = difflib.SequenceMatcher(None, w, c).ratio()
    words = word_parts(written)
    reading = parts_reading(c, words) if len(words) > 1 else 0.0
    return max(ratio, reading if reading == 1.0 else 0.6 * reading)


def arguments_fit(routine: Any, node: Any, types: Any) -> bool:
    """Whether the call's arguments bind to the built-in ``routine`` without a problem, and their known types
    are accepted."""
    from rapidlint.semantic.type_algebra import compatible

    sig = catalog_signature(routine)
    args = node.args
    if not args and sig.slots and all(s.optional for s in sig.slots):
        return False  # GetTime() alone: the call is only meaningful with an argument the writer did not choose
    b = bind(sig, args, node.name.span)
    if b.problems:
        return False
    if types is None:
        return True
    for arg, p in zip(args, b.params):
        if p is None or arg.value is None or p.switch:
            continue
        t = types.of(arg.value)
        if not t.known:
            continue
        accepted = [types.env.builtin(name) for name in p.types]
        if any(not a.known for a in accepted):
            continue
        if p.dims:
            accepted = [a.array((None,) * p.dims) for a in accepted]
        if not any(compatible(a, t) for a in accepted):
            return False
    return True


def meant_builtin(written: str, node: Any, pool: dict[str, Any], types: Any, file: Any, *,
                  among: Iterable[str] | None = None, strict: bool = True) -> Meant | None:
    """The built-in of ``pool`` (key → catalog routine) that ``written`` most likely meant at the call ``node``.

    ``among`` restricts the candidates (the curated table's ``see`` names; then any whose arguments fit will do);
    ``strict`` asks for a close name as well as fitting arguments.
    """
    if node is None or not hasattr(node, "args"):
        return None
    if among is not None:
        keys = [k.lower() for k in among if k.lower() in pool]
    else:
        first = written[:1].lower()
        keys = [k for k in pool if k[:1] == first]
    scored = []
    for k in keys:
        s = name_score(written, pool[k].name)
        if among is None and strict and s < STRONG_RATIO:
            continue
        scored.append((s, k))
    scored.sort(key=lambda x: -x[0])
    for s, k in scored:
        routine = pool[k]
        if arguments_fit(routine, node, types):
            return _rewrite(written, routine.name, node, file, s)
    return None


def _rewrite(written: str, name: str, node: Any, file: Any, score: float) -> Meant:
    text = file.text
    tail = text[node.name.span.end:node.span.end]
    call = " ".join((name + tail).split())
    if isinstance(node, ast.ProcCall) and not call.endswith(";"):
        call += ";"
    fix = Fix(message=f"Rename `{written}` to `{name}`", applicability="unsafe",
              edits=(Edit(start=node.name.span.start, end=node.name.span.end, content=name),))
    return Meant(name, call, fix, score)
