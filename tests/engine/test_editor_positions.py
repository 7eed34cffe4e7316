"""Editor positions (the Language Server Protocol's 0-based line and UTF-16 column) from character offsets and back,
in the one place that converts positions (rapidlint.source)."""

from __future__ import annotations

import pytest

from rapidlint.source import LineIndex

TEXT = "ab\r\nx\U0001F600y\r\r\nzz\rq"  # CRLF, an astral character, CR CR LF, bare CR


@pytest.mark.parametrize("unit, column_of_y", [("utf-16", 3), ("utf-8", 5), ("utf-32", 2)])
def test_round_trip_in_each_unit(unit, column_of_y):
    lines = LineIndex(TEXT)
    y = TEXT.index("y")
    assert lines.editor_position(y, unit) == (1, column_of_y)
    assert lines.editor_offset(1, column_of_y, unit) == y
    for offset in range(len(TEXT) + 1):
        if offset < len(TEXT) and TEXT[offset] == "\n" and offset > 0 and TEXT[offset - 1] == "\r":
            continue  # inside a CRLF: no editor position points there
        if offset < len(TEXT) and TEXT[offset] == "\r" and offset > 0 and TEXT[offset - 1] == "\r":
            continue  # inside a CR CR LF
        line, col = lines.editor_position(offset, unit)
        assert lines.editor_offset(line, col, unit) == offset, (unit, offset)


def test_lines_after_each_kind_of_break():
    lines = LineIndex(TEXT)
    assert lines.editor_position(TEXT.index("zz")) == (2, 0)
    assert lines.editor_position(TEXT.index("q")) == (3, 0)


def test_clamping():
    lines = LineIndex(TEXT)
    assert lines.editor_offset(99, 0) == len(TEXT)
    assert lines.editor_offset(0, 99) == 2  # the end of "ab", before its line break
