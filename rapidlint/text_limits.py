"""Up-front caps on structured text (YAML cells and specifications, TOML configurations): checked before a parser
that recurses per level (PyYAML's composer, ``tomllib``) or expands aliases sees the text, so a 20 000-deep list
is one clear message naming file and line instead of a ``RecursionError``."""

from __future__ import annotations

#: Nesting levels of ``[``/``{`` (and of YAML indentation) a configuration or cell may use; real ones use < 10.
MAX_DEPTH = 200
#: Characters of a cell, specification or configuration given as text; real ones are a few kB.
MAX_CHARS = 5_000_000


def nesting_problem(text: str, *, limit: int = MAX_DEPTH) -> tuple[str, int] | None:
    """``(message, line)`` when ``text`` nests brackets or indentation deeper than ``limit``, else None.

    Brackets inside quoted strings and comments do not count (a rough scanner: enough for a bound, and it never
    rejects what a parser of the format would accept at a sane depth)."""
    depth = 0
    line = 1
    quote = ""
    comment = False
    at_line_start = True
    indent = 0
    for c in text:
        if c == "\n":
            line += 1
            comment = False
            at_line_start = True
            indent = 0
            if quote in ("'", '"'):
                quote = ""  # TOML/YAML flow strings do not span lines (multi-line ones are rare in these files)
            continue
        if at_line_start:
            if c == " ":
                indent += 1
                if indent // 2 > limit:
                    return f"indented more than {limit} levels deep", line
                continue
            at_line_start = False
        if comment:
            continue
        if quote:
            if c == quote:
                quote = ""
            continue
        if c in "'\"":
            quote = c
        elif c == "#":
            comment = True
        elif c in "[{":
            depth += 1
            if depth > limit:
                return f"nested more than {limit} levels deep ([ or {{)", line
        elif c in "]}":
            depth = max(0, depth - 1)
    return None


def size_problem(text: str, *, limit: int = MAX_CHARS) -> str | None:
    return f"{len(text):,} characters, more than the {limit:,} rapidlint reads" if len(text) > limit else None
