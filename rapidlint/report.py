"""The report model: what a run produced (findings, files, tasks, errors), as the engine returns it.

It lives below the engine so that formatters, hook specifications and clients (CLI, MCP, LSP) can use it without
importing the engine.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Mapping

from rapidlint.diagnostics import JSON_FORMAT_VERSION, Diagnostic, Severity

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile, TaskContext
    from rapidlint.source import SourceFile


@dataclass
class TaskSummary:
    name: str
    discovery: str
    files: list[str]
    robotware: str


@dataclass
class Report:
    """The result of a run.

    Attributes:
        diagnostics: the findings, sorted by path, line, column, tier and code.
        files: display paths of the files checked (parsed), in discovery order.
        tasks: the tasks formed.
        errors: problems outside any file — plugins that failed to load or hooks that raised.
        sources: display path → source, for formatters that show source lines.
        skipped: ``(path, reason)`` of files left out silently (shown with ``-v``).
        tracebacks: tracebacks of internal errors (shown with ``-v``).
        fixed: number of fixes applied (``--fix``).
        parsed: display path → parsed file (syntax tree and syntax problems), for tools built on the engine.
    """

    diagnostics: list[Diagnostic] = field(default_factory=list)
    files: list[str] = field(default_factory=list)
    tasks: list[TaskSummary] = field(default_factory=list)
    errors: list[str] = field(default_factory=list)
    sources: dict[str, SourceFile] = field(default_factory=dict, repr=False)
    skipped: list[tuple[str, str]] = field(default_factory=list)
    tracebacks: list[str] = field(default_factory=list, repr=False)
    fixed: int = 0
    parsed: dict[str, ParsedFile] = field(default_factory=dict, repr=False)
    # The run's rule registry (formats describe exactly the rules that ran), the optional inputs of the first
    # task (cell, spec … as loaded), and every task's context (its cached analyses: symbols, simulation trace).
    registry: Any = field(default=None, repr=False)
    inputs: Mapping[str, Any] = field(default_factory=dict, repr=False)
    contexts: list[TaskContext] = field(default_factory=list, repr=False)

    def counts_by_severity(self) -> dict[str, int]:
        counts = Counter(d.severity.value for d in self.diagnostics)
        return {s.value: counts.get(s.value, 0) for s in Severity}

    def counts_by_code(self) -> dict[str, int]:
        return dict(sorted(Counter(d.code for d in self.diagnostics).items()))

    def fixable(self, *, unsafe: bool = False) -> list[Diagnostic]:
        return [d for d in self.diagnostics
                if d.fix is not None and (unsafe or d.fix.applicability == "safe")]

    @property
    def summary(self) -> dict[str, Any]:
        return {
            "files": len(self.files),
            "tasks": len(self.tasks),
            "diagnostics": len(self.diagnostics),
            "by_severity": self.counts_by_severity(),
            "by_code": self.counts_by_code(),
            "fixable": len(self.fixable()),
            "fixable_unsafe": len(self.fixable(unsafe=True)) - len(self.fixable()),
            "fixed": self.fixed,
        }

    def to_json(self) -> dict[str, Any]:
        """The JSON contract of ``--output-format json`` (validated by ``rapidlint/output/json_schema.json``)."""
        return {
            "version": JSON_FORMAT_VERSION,
            "diagnostics": [d.to_json() for d in self.diagnostics],
            "summary": self.summary,
            "errors": list(self.errors),
        }

    @property
    def has_internal_error(self) -> bool:
        return bool(self.errors) or any(d.code == "RL001" for d in self.diagnostics)

    def exit_code(self, fail_on: str = "error") -> int:
        """0 clean, 1 findings at or above ``fail_on``, 2 when a rule, analysis or plugin failed."""
        if self.has_internal_error:
            return 2
        if fail_on == "never":
            return 0
        threshold = Severity(fail_on)
        return 1 if any(d.severity.rank >= threshold.rank for d in self.diagnostics) else 0
