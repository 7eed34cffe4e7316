"""``github``: GitHub Actions workflow commands, one annotation per finding.

::

    ::error file=prog/main.mod,line=4,col=30,endLine=4,endColumn=30,title=RL102 missing-semicolon::expected …

Errors become ``::error``, warnings ``::warning``, info and hints ``::notice``. Files are named relative to the
repository root (as the annotation needs), whatever directory rapidlint runs in. Column ranges are inclusive
(``endColumn`` is the last character of the span). Values are escaped as the runner expects: in the message
``%`` → ``%25``, CR → ``%0D``, LF → ``%0A``; in property values additionally ``:`` → ``%3A`` and ``,`` → ``%2C``.
The hint follows the message on a second line. Problems outside any file (a plugin that failed to load) are
annotations without a file. The usual summary lines close the output (plain log lines to the runner).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from rapidlint.diagnostics import Diagnostic
from rapidlint.output.base import Formatter
from rapidlint.output.sarif import find_repo_root, repo_relative

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.report import Report

COMMANDS = {"error": "error", "warning": "warning", "info": "notice", "hint": "notice"}


def escape_data(text: str) -> str:
    """Escape the message part of a workflow command."""
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def escape_property(text: str) -> str:
    """Escape a property value (``file=…``, ``title=…``) of a workflow command."""
    return escape_data(text).replace(":", "%3A").replace(",", "%2C")


def annotation(d: Diagnostic, *, root: Path | None = None) -> str:
    """The workflow command for one diagnostic."""
    loc = d.location
    path = repo_relative(loc.path, root) if root is not None else None
    props = [("file", path if path is not None else loc.path), ("line", str(loc.line)), ("col", str(loc.column))]
    end_column = loc.end_column - 1 if loc.end_column > 1 else loc.end_column
    if loc.end_line == loc.line:
        end_column = max(end_column, loc.column)
    props += [("endLine", str(loc.end_line)), ("endColumn", str(end_column)), ("title", f"{d.code} {d.name}")]
    text = d.message if not d.hint else f"{d.message}\nhint: {d.hint}"
    head = ",".join(f"{key}={escape_property(value)}" for key, value in props)
    return f"::{COMMANDS[d.severity.value]} {head}::{escape_data(text)}"


class GithubFormatter(Formatter):
    name = "github"
    description = "GitHub Actions annotations (::error file=…,line=…::message)"

    def __init__(self, options: Any = None, *, root: Path | None = None):
        super().__init__(options)
        self.root = root

    def format(self, report: "Report") -> str:
        root = self.root.resolve() if self.root is not None else find_repo_root()
        lines = [annotation(d, root=root) for d in report.diagnostics]
        for error in getattr(report, "errors", []) or []:
            lines.append(f"::error title={escape_property('rapidlint')}::{escape_data(error)}")
        lines.extend(self.summary_lines(report))
        return "\n".join(lines) + "\n" if lines else ""


__all__ = ["COMMANDS", "GithubFormatter", "annotation", "escape_data", "escape_property"]
