"""``junit`` and ``junit-rules``: JUnit XML for CI systems that show test reports (GitLab, Jenkins, Azure).

``junit`` has one test case per file checked; ``junit-rules`` one per rule that reported something (and one
passing case when nothing was reported). A case *fails* when it holds an error or a warning: the ``<failure>``
element's ``message`` counts them and its text lists every finding as ``path:line:col: CODE name [severity]
message`` with the hint below. Info and hint findings never fail a case; they are listed in its
``<system-out>``. An internal error of rapidlint (RL001) or a plugin that failed to load is an ``<error>``, as
a crashed test would be. The output carries no timestamps or durations, so the same run gives the same bytes.
"""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING, Iterable

from rapidlint.diagnostics import Diagnostic
from rapidlint.output.base import Formatter

if TYPE_CHECKING:  # pragma: no cover
    import xml.etree.ElementTree as ET

    from rapidlint.report import Report

FAILING = frozenset({"error", "warning"})
SUITE_NAME = "rapidlint"


def _line(d: Diagnostic) -> str:
    loc = d.location
    text = f"{loc.path}:{loc.line}:{loc.column}: {d.code} {d.name} [{d.severity.value}] {d.message}"
    return text + (f"\n    hint: {d.hint}" if d.hint else "")


def _counts(diagnostics: Iterable[Diagnostic]) -> str:
    counts = Counter(d.severity.value for d in diagnostics)
    parts = [f"{counts[s]} {s}{'s' if counts[s] != 1 else ''}" for s in ("error", "warning") if counts[s]]
    return ", ".join(parts)


def _case(suite: ET.Element, classname: str, name: str, diagnostics: list[Diagnostic], *,
          file: str | None = None) -> tuple[int, int]:
    """Add one test case; returns (failures, errors) it counts for."""
    import xml.etree.ElementTree as ET

    attrs = {"classname": classname, "name": name}
    if file is not None:
        attrs["file"] = file
    case = ET.SubElement(suite, "testcase", attrs)
    internal = [d for d in diagnostics if d.code == "RL001"]
    failing = [d for d in diagnostics if d.severity.value in FAILING and d.code != "RL001"]
    quiet = [d for d in diagnostics if d.severity.value not in FAILING and d.code != "RL001"]
    if internal:
        error = ET.SubElement(case, "error", {"type": "RL001", "message": internal[0].message})
        error.text = "\n".join(_line(d) for d in internal) + "\n"
    if failing:
        n = len(failing)
        failure = ET.SubElement(case, "failure", {
            "type": max(failing, key=lambda d: d.severity.rank).severity.value,
            "message": f"{n} problem{'s' if n != 1 else ''} ({_counts(failing)})"})
        failure.text = "\n".join(_line(d) for d in failing) + "\n"
    if quiet:
        out = ET.SubElement(case, "system-out")
        out.text = "\n".join(_line(d) for d in quiet) + "\n"
    return (1 if failing else 0), (1 if internal else 0)


def junit_xml(report: "Report", *, group_by: str = "file") -> str:
    """The JUnit XML document of ``report``; ``group_by`` is ``"file"`` or ``"rule"``."""
    if group_by not in ("file", "rule"):
        raise ValueError(f"group_by must be 'file' or 'rule', not {group_by!r}")
    # Imported here: every run registers this format, few use it.
    import xml.etree.ElementTree as ET

    suites = ET.Element("testsuites", {"name": SUITE_NAME})
    suite = ET.SubElement(suites, "testsuite", {"name": SUITE_NAME if group_by == "file" else f"{SUITE_NAME}.rules"})
    diagnostics = list(report.diagnostics)
    tests = failures = errors = 0
    if group_by == "file":
        paths: list[str] = []
        for p in list(getattr(report, "files", []) or []) + [d.location.path for d in diagnostics]:
            if p not in paths:
                paths.append(p)
        for p in paths:
            f, e = _case(suite, SUITE_NAME, p, [d for d in diagnostics if d.location.path == p], file=p)
            tests, failures, errors = tests + 1, failures + f, errors + e
    else:
        codes = sorted({d.code for d in diagnostics})
        for code in codes:
            own = [d for d in diagnostics if d.code == code]
            f, e = _case(suite, f"{SUITE_NAME}.{own[0].tier.value}", f"{code} {own[0].name}", own)
            tests, failures, errors = tests + 1, failures + f, errors + e
        if not codes:
            _case(suite, SUITE_NAME, "all rules", [])
            tests += 1
    for message in getattr(report, "errors", []) or []:
        case = ET.SubElement(suite, "testcase", {"classname": SUITE_NAME, "name": "plugins"})
        ET.SubElement(case, "error", {"type": "plugin", "message": message}).text = message + "\n"
        tests, errors = tests + 1, errors + 1
    for element in (suites, suite):
        element.set("tests", str(tests))
        element.set("failures", str(failures))
        element.set("errors", str(errors))
    suite.set("skipped", "0")
    ET.indent(suites, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


class JunitFormatter(Formatter):
    name = "junit"
    description = "JUnit XML, one test case per file"
    group_by = "file"

    def format(self, report: "Report") -> str:
        return junit_xml(report, group_by=self.group_by)


class JunitRulesFormatter(JunitFormatter):
    name = "junit-rules"
    description = "JUnit XML, one test case per rule with findings"
    group_by = "rule"


__all__ = ["JunitFormatter", "JunitRulesFormatter", "junit_xml"]
