"""A rule's documentation as plain terminal text (``rapidlint rule``).

Rule docstrings are Markdown (``## What`` … sections, fenced ``rapid`` examples, `code` spans) and a few carry
reST roles from the library's API docs (``:mod:`x```, double back-quotes). A terminal shows neither: headings
become bare titles, fenced code is indented, the marks around code spans and roles are dropped.
"""

from __future__ import annotations

import re

_FENCE = re.compile(r"^\s*```")
_HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")
_ROLE = re.compile(r":(?:[a-z]+:)?[a-z]+:`~?([^`]+)`")  # :mod:`x`, :py:class:`~a.B`
_DOUBLE = re.compile(r"``(.+?)``")
_SINGLE = re.compile(r"(?<![`\w])`([^`\n]+)`(?!`)")
_BOLD = re.compile(r"\*\*(.+?)\*\*")


def inline(text: str) -> str:
    """Inline markup removed: roles, code spans, bold."""
    text = _ROLE.sub(lambda m: m.group(1).rsplit(".", 1)[-1] if m.group(0).find("~") >= 0 else m.group(1), text)
    text = _DOUBLE.sub(r"\1", text)
    text = _SINGLE.sub(r"\1", text)
    return _BOLD.sub(r"\1", text)


def terminal_text(markdown: str) -> str:
    """``markdown`` rendered for a terminal: headings as titles, code blocks indented by four spaces."""
    out: list[str] = []
    in_code = False
    for line in markdown.splitlines():
        if _FENCE.match(line):
            in_code = not in_code
            continue
        if in_code:
            out.append("    " + line if line.strip() else "")
            continue
        heading = _HEADING.match(line)
        if heading:
            if out and out[-1] != "":
                out.append("")
            out.append(inline(heading.group(1)) + ":")
            continue
        out.append(inline(line))
    while out and out[-1] == "":
        out.pop()
    return "\n".join(out)


def without_lead(rule) -> str:
    """The documentation without its opening paragraph when sections follow (it restates the summary)."""
    doc = rule.documentation()
    sections = rule.doc_sections()
    if len(sections) > 1 and sections.get(""):
        start = doc.find("\n#")
        return doc[start + 1:] if start >= 0 else doc
    return doc
