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

# How the user provides each core input (for the RL002 message).
INPUT_HINTS = {
    "cell": "pass --cell CELL.yaml (or set cell = \"…\" in the configuration)",
    "io": "pass --io EIO.cfg (or set io = \"…\" in the configuration)",
    "spec": "pass --spec SPEC (or set spec = \"…\" in the configuration)",
}


@dataclass
class TaskSummary:
    name: str
    discovery: str
    files: list[str]
    robotware: str


@dataclass(frozen=True)
class NotRun:
    """Rules that did not run because an input they need was missing: run metadata, not a finding (RL002).

    Attributes:
        input: the missing input (``cell``, ``io``, ``spec`` or a plugin's).
        what: ``"execution tier"`` when every enabled rule of a tier needed it, else ``"N rules"``.
        how: how to give the input.
        rules: the codes of the rules that did not run.
    """

    input: str
    what: str
    how: str
    rules: tuple[str, ...]

    @property
    def message(self) -> str:
        return f"{self.what} skipped (needs {self.input}): {self.how}"

    @property
    def short(self) -> str:
        flag = f"--{self.input}" if self.input in INPUT_HINTS else self.input
        return f"{self.what} (needs {flag})"

    def to_json(self) -> dict[str, Any]:
        return {"input": self.input, "message": self.message, "rules": list(self.rules)}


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
        not_run: rules skipped for a missing input, once per input (RL002; unless RL002 is ignored).
        empty_paths: paths given to :meth:`Linter.lint_paths` that yielded no RAPID file and no finding (an empty
            or mistyped directory): a usage problem, exit status 2.
        hidden: findings below ``min_severity`` that were dropped, by severity.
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
    not_run: list[NotRun] = field(default_factory=list)
    empty_paths: list[str] = field(default_factory=list)
    hidden: dict[str, int] = field(default_factory=dict)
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
            "hidden": dict(self.hidden),
        }

    def to_json(self) -> dict[str, Any]:
        """The JSON contract of ``--output-format json`` (validated by ``rapidlint/output/json_schema.json``)."""
        return {
            "version": JSON_FORMAT_VERSION,
            "diagnostics": [d.to_json() for d in self.diagnostics],
            "summary": self.summary,
            "errors": list(self.errors),
            "not_run": [n.to_json() for n in self.not_run],
        }

    @property
    def has_internal_error(self) -> bool:
        return bool(self.errors) or any(d.code == "RL001" for d in self.diagnostics)

    def exit_code(self, fail_on: str = "error") -> int:
        """0 clean, 1 findings at or above ``fail_on``, 2 when a rule, analysis or plugin failed or a path given
        yielded no RAPID file (the exit status of ``rapidlint check``)."""
        if self.has_internal_error or self.empty_paths:
            return 2
        if fail_on == "never":
            return 0
        threshold = Severity(fail_on)
        return 1 if any(d.severity.rank >= threshold.rank for d in self.diagnostics) else 0
