"""Code actions: each finding's fix (safe ones preferred, unsafe ones marked so), "ignore RLxxx on this line"
(writing the suppression comment), and "fix all" for the file (every safe fix, as ``rapidlint check --fix``
would apply them in one pass).

Fixes carry offsets into the text that was checked; when the buffer has changed since (a check is pending), no
action is offered rather than a wrong edit.
"""

from __future__ import annotations

import re
from typing import Any

from lsprotocol import types as lsp

from rapidlint.fixes import apply_fixes, fixable_in
from rapidlint.lsp.convert import absolute, to_range, uri_to_path
from rapidlint.report import Report

FIX_ALL_KIND = lsp.CodeActionKind.SourceFixAll + ".rapidlint"
_TRAILING = re.compile(r"!\s*rapidlint\s*:\s*ignore\s*\[(?P<codes>[^\]]*)\]", re.IGNORECASE)


def _comment_start(line: str) -> int | None:
    """Offset of the ``!`` that starts a comment on ``line`` (not one inside a string), or None."""
    in_string = False
    for i, c in enumerate(line):
        if c == '"':
            in_string = not in_string
        elif c == "!" and not in_string:
            return i
    return None


def code_actions(ls: Any, params: lsp.CodeActionParams) -> list[lsp.CodeAction]:
    path = uri_to_path(params.text_document.uri)
    if path is None:
        return []
    path = absolute(str(path))
    pf = ls.ws.file(path)
    if pf is None or ls.ws.text_of(path) != pf.source.text:
        return []
    lines = pf.source.lines
    uri = params.text_document.uri
    start = lines.editor_offset(params.range.start.line, params.range.start.character, ls.unit)
    end = lines.editor_offset(params.range.end.line, params.range.end.character, ls.unit)
    first_line, _ = lines.line_col(start)
    last_line, _ = lines.line_col(end)
    diagnostics = ls.ws.diagnostics.get(path, [])
    only = params.context.only
    out: list[lsp.CodeAction] = []
    want_quickfix = not only or any(k.startswith(lsp.CodeActionKind.QuickFix) for k in only)
    if want_quickfix:
        ignored: set[tuple[str, int]] = set()
        for d in diagnostics:
            if not (d.location.line <= last_line and d.location.end_line >= first_line):
                continue
            if d.fix is not None and all(e.end <= len(pf.source.text) for e in d.fix.edits):
                edits = [lsp.TextEdit(range=to_range(lines, e.start, e.end, ls.unit), new_text=e.content)
                         for e in d.fix.edits]
                unsafe = d.fix.applicability == "unsafe"
                out.append(lsp.CodeAction(
                    title=f"{d.code}: {d.fix.message}" + (" (unsafe: check the result)" if unsafe else ""),
                    kind=lsp.CodeActionKind.QuickFix, is_preferred=not unsafe,
                    edit=lsp.WorkspaceEdit(changes={uri: edits})))
            if d.tier.value != "meta" and (d.code, d.location.line) not in ignored:
                ignored.add((d.code, d.location.line))
                out.append(_ignore_action(ls, pf, uri, d.code, d.location.line))
    want_fix_all = not only or any(FIX_ALL_KIND.startswith(k) or k.startswith(lsp.CodeActionKind.SourceFixAll)
                                   or k == lsp.CodeActionKind.Source for k in only)
    if want_fix_all:
        action = fix_all(ls, pf, uri, diagnostics)
        if action is not None:
            out.append(action)
    return out


def _ignore_action(ls: Any, pf: Any, uri: str, code: str, line: int) -> lsp.CodeAction:
    """``! rapidlint: ignore[code]`` at the end of the line, added to an existing one, or on a line of its own
    above when the line already ends in another comment."""
    lines = pf.source.lines
    text = lines.line_text(line)
    line_start = lines.offset(line, 1)
    existing = _TRAILING.search(text)
    if existing is not None:
        codes = existing.group("codes").strip()
        at = line_start + existing.end("codes")
        edit = lsp.TextEdit(range=to_range(lines, at, at, ls.unit), new_text=f", {code}" if codes else code)
    elif _comment_start(text) is None:
        at = line_start + len(text.rstrip())
        edit = lsp.TextEdit(range=to_range(lines, at, line_start + len(text), ls.unit),
                            new_text=f" ! rapidlint: ignore[{code}]")
    else:
        indent = text[: len(text) - len(text.lstrip())]
        newline = lines.breaks[line - 1] if line - 1 < len(lines.breaks) else "\n"
        edit = lsp.TextEdit(range=to_range(lines, line_start, line_start, ls.unit),
                            new_text=f"{indent}! rapidlint: ignore[{code}]{newline}")
    return lsp.CodeAction(title=f"Ignore {code} on this line", kind=lsp.CodeActionKind.QuickFix,
                          edit=lsp.WorkspaceEdit(changes={uri: [edit]}))


def fix_all(ls: Any, pf: Any, uri: str, diagnostics: list) -> lsp.CodeAction | None:
    report = Report(diagnostics=list(diagnostics), parsed={pf.path: pf})
    fixes = fixable_in(report, unsafe=False).get(pf.path, [])
    if not fixes:
        return None
    new_text, applied = apply_fixes(pf.source.text, fixes)
    if not applied or new_text == pf.source.text:
        return None
    lines = pf.source.lines
    edit = lsp.TextEdit(range=to_range(lines, 0, len(pf.source.text), ls.unit), new_text=new_text)
    return lsp.CodeAction(title=f"rapidlint: fix all ({applied} safe fix{'es' if applied != 1 else ''})",
                          kind=FIX_ALL_KIND, edit=lsp.WorkspaceEdit(changes={uri: [edit]}))
