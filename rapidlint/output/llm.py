"""``llm``: the correction prompt of :func:`rapidlint.correction.build_prompt`, ready to paste into a model.

One prompt per file that has errors or warnings a model can act on; several prompts are separated by a line
``===== path =====`` so that each can be sent on its own. A report without such findings gives the prompt of
its only file (saying that nothing was found), or one line when several files were checked.

The task specification and the cell of the run (``--spec``, ``--cell``) are shown in the prompt when the report
carries the run's inputs (``Report.inputs``); a formatter built with ``task=`` / ``cell=`` uses those instead.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rapidlint.diagnostics import Severity
from rapidlint.output.base import Formatter

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.report import Report


class LlmFormatter(Formatter):
    name = "llm"
    description = "a correction prompt for a language model (findings, grounding, the program)"

    def __init__(self, options: Any = None, *, task: Any = None, cell: Any = None, catalog: Any = None):
        super().__init__(options)
        self.task = task
        self.cell = cell
        self.catalog = catalog

    def format(self, report: "Report") -> str:
        # Imported here: every run registers this format, few use it.
        from rapidlint.correction import actionable_diagnostics, build_prompt

        sources = getattr(report, "sources", None) or {}
        with_findings: list[str] = []
        for d in actionable_diagnostics(report.diagnostics):
            if d.severity.rank >= Severity.warning.rank and d.location.path not in with_findings:
                with_findings.append(d.location.path)
        paths = [p for p in with_findings if p in sources]
        if not paths:
            files = [p for p in (getattr(report, "files", []) or []) if p in sources]
            if len(files) == 1:
                paths = files
            else:
                n = len(files)
                return f"rapidlint found nothing to correct in {n} file{'s' if n != 1 else ''}.\n"
        task, cell = self.task, self.cell
        if task is None:
            task = _input(report, "spec")
        if cell is None:
            cell = _input(report, "cell")
        prompts = [build_prompt(sources[p].text, report, task=task, cell=cell, path=p, catalog=self.catalog)
                   for p in paths]
        if len(prompts) == 1:
            return prompts[0]
        return "\n".join(f"===== {p} =====\n{prompt}" for p, prompt in zip(paths, prompts))


def _input(report: Any, name: str) -> Any:
    """An input of the run (``--spec``, ``--cell``) when the report carries the run's inputs, else None."""
    inputs = getattr(report, "inputs", None)
    if not inputs or name not in inputs:
        return None
    try:
        return inputs[name]
    except Exception:  # noqa: BLE001 - a prompt without the spec is still a prompt; the lint run reported the input
        return None


__all__ = ["LlmFormatter"]
