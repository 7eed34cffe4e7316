"""The repair the parser offers for a loop written in Python's form (the hint text and the edit).

``FOR i IN range(1, 5) DO`` is Python's loop: RAPID counts with ``FOR i FROM 1 TO 4 DO`` — ``range`` stops before
its end, RAPID's ``TO`` includes it, so the end is one less (computed when it is a number, written ``b - 1``
otherwise). ``range(n)`` starts at 0, ``range(a, b, s)`` has a STEP.
"""

from __future__ import annotations


def for_in_repair(tokens, i: int, text: str) -> tuple[str, tuple[int, int, str] | None, str | None]:
    """Hint, edit and title for ``FOR name IN …`` where ``tokens[i]`` is the ``IN``."""
    var = tokens[i - 1].value
    args, end = _range_args(tokens, i + 1, text)
    if args is None or not 1 <= len(args) <= 3:
        form = f"FOR {var} FROM 1 TO 10 DO … ENDFOR"
        return f"RAPID counts with FROM … TO: `{form}`", None, None
    start, stop = ("0", args[0]) if len(args) == 1 else (args[0], args[1])
    step = args[2] if len(args) == 3 else None
    last = _minus_one(stop, step)
    head = f"FROM {start} TO {last}" + (f" STEP {step}" if step is not None else "")
    hint = (f"RAPID counts with FROM … TO, and TO includes its end (range stops before it): write "
            f"`FOR {var} {head} DO`")
    return hint, (tokens[i].start_pos, end, head), f"Write `FOR {var} {head} DO`"


def _range_args(tokens, k: int, text: str) -> tuple[list[str] | None, int]:
    """The argument texts of ``range( … )`` starting at ``tokens[k]`` and the offset after its ``)``."""
    if k + 1 >= len(tokens) or tokens[k].value.lower() != "range" or tokens[k + 1].type != "LPAR":
        return None, 0
    depth = 0
    args: list[str] = []
    begin = tokens[k + 1].end_pos
    for t in tokens[k + 1:]:
        if t.type in ("LPAR", "LSQB"):
            depth += 1
        elif t.type in ("RPAR", "RSQB"):
            depth -= 1
            if depth == 0:
                args.append(" ".join(text[begin:t.start_pos].split()))
                return [a for a in args if a] or None, t.end_pos
        elif t.type == "COMMA" and depth == 1:
            args.append(" ".join(text[begin:t.start_pos].split()))
            begin = t.end_pos
        elif t.type in ("SEMICOLON", "DO"):
            break
    return None, 0


def _minus_one(stop: str, step: str | None) -> str:
    negative = step is not None and step.strip().startswith("-")
    try:
        value = float(stop)
    except ValueError:
        return f"{stop} + 1" if negative else f"{stop} - 1"
    value = value + 1 if negative else value - 1
    return str(int(value)) if value == int(value) else str(value)
