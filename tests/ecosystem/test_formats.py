"""The ecosystem output formats: SARIF 2.1.0 (validated against a subset schema), GitHub annotations, JUnit XML,
and their registration through the formats hook."""

from __future__ import annotations

import json
import re
import urllib.parse
import xml.etree.ElementTree as ET
from pathlib import Path

import jsonschema
import pytest

from rapidlint.config import Config
from rapidlint.diagnostics import Diagnostic, Location, Severity, Tier
from rapidlint.engine import Linter, Report
from rapidlint.output import extra_formats
from rapidlint.output.github import GithubFormatter, annotation, escape_data, escape_property
from rapidlint.output.junit import JunitFormatter, JunitRulesFormatter
from rapidlint.output.sarif import FINGERPRINT_KEY, SarifFormatter, sarif_log
from rapidlint.plugins import PluginHost

SCHEMA = json.loads((Path(__file__).with_name("sarif-2.1.0-subset.schema.json")).read_text(encoding="utf-8"))
STABLE = Config(ignore=["RL002"])

FIXY = """MODULE Fixy
  PROC main()
    MoveL pHome, v100, fine, tool0;
    MoveL pHome, v100, fine, tool0
    IF nCount == 1 THEN
      Stop;
    ENDIF
  ENDFUNC
ENDMODULE
"""


@pytest.fixture
def project(tmp_path, monkeypatch):
    """A repository with a RAPID module in a sub-directory; rapidlint runs from that sub-directory."""
    (tmp_path / ".git").mkdir()
    sub = tmp_path / "robot prog"
    sub.mkdir()
    (sub / "Fixy.mod").write_text(FIXY, encoding="utf-8")
    monkeypatch.chdir(sub)
    return tmp_path


def _lint(path: str = "Fixy.mod") -> Report:
    return Linter(config=Config()).lint_paths([path])


# ---------------------------------------------------------------------------------------------------- SARIF


def test_sarif_validates_against_the_schema(project):
    log = sarif_log(_lint())
    jsonschema.Draft7Validator.check_schema(SCHEMA)
    errors = sorted(jsonschema.Draft7Validator(SCHEMA).iter_errors(log), key=lambda e: list(e.path))
    assert not errors, "\n".join(f"{list(e.path)}: {e.message}" for e in errors)


def test_sarif_rules_results_and_locations(project):
    report = _lint()
    log = json.loads(SarifFormatter().format(report))
    run = log["runs"][0]
    rules = run["tool"]["driver"]["rules"]
    ids = [r["id"] for r in rules]
    assert ids == sorted(set(ids)) == sorted({d.code for d in report.diagnostics})
    for rule in rules:
        assert rule["shortDescription"]["text"] and rule["fullDescription"]["text"] and rule["help"]["text"]
        assert rule["name"] and re.fullmatch(r"[a-z0-9-]+", rule["name"])
    results = run["results"]
    assert len(results) == len(report.diagnostics)
    for result, d in zip(results, report.diagnostics):
        assert rules[result["ruleIndex"]]["id"] == result["ruleId"] == d.code
        assert result["level"] == {"error": "error", "warning": "warning", "info": "note", "hint": "note"}[
            d.severity.value]
        loc = result["locations"][0]["physicalLocation"]
        # repository-relative, percent-encoded, under %SRCROOT% — although rapidlint ran in the sub-directory
        assert loc["artifactLocation"] == {"uri": "robot%20prog/Fixy.mod", "uriBaseId": "%SRCROOT%", "index": 0}
        assert urllib.parse.unquote(loc["artifactLocation"]["uri"]) == "robot prog/Fixy.mod"
        region = loc["region"]
        assert (region["startLine"], region["startColumn"], region["endLine"], region["endColumn"]) == (
            d.location.line, d.location.column, d.location.end_line, d.location.end_column)
        assert d.message in result["message"]["text"]
    assert run["columnKind"] == "unicodeCodePoints"
    (invocation,) = run["invocations"]
    assert invocation["executionSuccessful"] is True
    # the rules that did not run (no cell, no spec) are run metadata: notifications, not results
    notes = invocation["toolExecutionNotifications"]
    assert report.not_run and [n["properties"]["input"] for n in notes] == [x.input for x in report.not_run]
    assert all(n["level"] == "note" and n["descriptor"] == {"id": "RL002"} for n in notes)
    assert "RL002" not in ids
    # the file has syntax errors: the fix of RL110 is withheld (as --fix does), and the result says why
    (held,) = [r for r in results if r["ruleId"] == "RL110"]
    assert "fixes" not in held and "syntax error at 4:30" in held["properties"]["fixWithheld"]
    # once the file parses, the safe fix of RL110 travels as a SARIF fix
    Path("Fixy.mod").write_text(FIXY.replace("tool0\n", "tool0;\n").replace("==", "="), encoding="utf-8")
    results = json.loads(SarifFormatter().format(_lint()))["runs"][0]["results"]
    fixed = [r for r in results if r["ruleId"] == "RL110"]
    assert fixed and fixed[0]["fixes"][0]["artifactChanges"][0]["replacements"][0]["insertedContent"] == {
        "text": "ENDPROC"}


def test_sarif_fingerprints_survive_inserted_lines(project):
    before = sarif_log(_lint())
    module = Path("Fixy.mod")
    module.write_text("! a comment\n! and another one\n" + FIXY.replace("MODULE Fixy\n", "MODULE Fixy\n\n"),
                      encoding="utf-8")
    after = sarif_log(_lint())

    def prints(log):
        return {(r["ruleId"], r["partialFingerprints"][FINGERPRINT_KEY]) for r in log["runs"][0]["results"]}

    def lines(log):
        return {r["locations"][0]["physicalLocation"]["region"]["startLine"] for r in log["runs"][0]["results"]
                if r["ruleId"] != "RL002"}

    assert lines(before) != lines(after)
    assert {p for p in prints(before) if p[0] != "RL002"} == {p for p in prints(after) if p[0] != "RL002"}


def test_sarif_identical_lines_get_distinct_fingerprints():
    text = ("MODULE Twice\n  PROC main()\n    IF nA == 1 THEN\n      Stop;\n    ENDIF\n"
            "    IF nA == 1 THEN\n      Stop;\n    ENDIF\n  ENDPROC\nENDMODULE\n")
    results = sarif_log(Linter(config=STABLE).lint_source(text, "Twice.mod"))["runs"][0]["results"]
    prints = [r["partialFingerprints"][FINGERPRINT_KEY] for r in results if r["ruleId"] == "RL104"]
    assert len(prints) == 2
    (h1, n1), (h2, n2) = (p.split(":") for p in prints)
    assert h1 == h2 and (n1, n2) == ("1", "2")  # same line text: one hash, an occurrence counter


def test_sarif_outside_root_and_stdin(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / ".git").mkdir()
    elsewhere = tmp_path.parent / f"{tmp_path.name}-outside.mod"
    elsewhere.write_text(FIXY, encoding="utf-8")
    try:
        log = sarif_log(Linter(config=STABLE).lint_paths([elsewhere]))
        uri = log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]
        assert uri["uri"].startswith("file:///") and "uriBaseId" not in uri
    finally:
        elsewhere.unlink()
    stdin = sarif_log(Linter(config=STABLE).lint_source(FIXY))
    assert not list(jsonschema.Draft7Validator(SCHEMA).iter_errors(stdin))


def test_sarif_reports_plugin_errors_as_notifications(project):
    report = _lint()
    report.errors.append("plugin 'broken': failed to import broken.plugin: ImportError: nope")
    log = sarif_log(report)
    invocation = log["runs"][0]["invocations"][0]
    assert invocation["executionSuccessful"] is False
    assert invocation["toolExecutionNotifications"][0]["message"]["text"].startswith("plugin 'broken'")
    assert not list(jsonschema.Draft7Validator(SCHEMA).iter_errors(log))


# --------------------------------------------------------------------------------------------------- GitHub


def test_github_escaping():
    assert escape_data("100% done\r\nnext") == "100%25 done%0D%0Anext"
    assert escape_property("a:b,c%\n") == "a%3Ab%2Cc%25%0A"


def _synthetic(path="prog/main.mod"):
    return [
        Diagnostic(code="RL102", name="missing-semicolon", severity=Severity.error, tier=Tier.structural,
                   message="expected `;` at the end of the statement", hint="every statement ends with `;`",
                   location=Location(path=path, line=4, column=30, end_line=4, end_column=31), routine="main"),
        Diagnostic(code="RL311", name="release-drop-height", severity=Severity.warning, tier=Tier.execution,
                   message="part falls 60 mm (allowed: 20 mm), 100% of the box height: release lower, at z=140",
                   location=Location(path=path, line=12, column=5, end_line=13, end_column=9), routine="place"),
        Diagnostic(code="RL204", name="assumed-external-name", severity=Severity.info, tier=Tier.semantic,
                   message="`tGrip` is assumed to come from another module",
                   location=Location(path="a,b:c.mod", line=1, column=1, end_line=1, end_column=1)),
    ]


def test_github_annotations_are_pinned(golden, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    report = Report(diagnostics=_synthetic(), files=["prog/main.mod", "a,b:c.mod"])
    report.errors.append("plugin 'x': failed to import x: ImportError: no module x")
    text = GithubFormatter(root=tmp_path).format(report)
    golden("github_annotations.txt", text)
    first = text.splitlines()[0]
    assert first == ("::error file=prog/main.mod,line=4,col=30,endLine=4,endColumn=30,"
                     "title=RL102 missing-semicolon::expected `;` at the end of the statement%0A"
                     "hint: every statement ends with `;`")
    assert "::warning file=prog/main.mod,line=12,col=5,endLine=13,endColumn=8," in text
    assert "100%25 of the box height" in text
    assert "::notice file=a%2Cb%3Ac.mod," in text


def test_github_paths_are_repository_relative(project):
    line = GithubFormatter().format(_lint()).splitlines()[0]
    assert line.startswith("::") and "file=robot prog/Fixy.mod," in line


def test_github_annotation_single_character_span():
    d = _synthetic()[0].model_copy(update={"location": Location(path="m.mod", line=2, column=7, end_line=2,
                                                                 end_column=7)})
    assert ",col=7,endLine=2,endColumn=7," in annotation(d)


# ---------------------------------------------------------------------------------------------------- JUnit


def test_junit_one_case_per_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "bad.mod").write_text(FIXY, encoding="utf-8")
    (tmp_path / "good.mod").write_text("MODULE Good\n  PROC helper()\n    Stop;\n  ENDPROC\nENDMODULE\n",
                                       encoding="utf-8")
    report = Linter(config=Config()).lint_paths(["bad.mod", "good.mod"])
    root = ET.fromstring(JunitFormatter().format(report))
    suite = root.find("testsuite")
    cases = {c.get("name"): c for c in suite.findall("testcase")}
    assert set(cases) == {"bad.mod", "good.mod"}
    assert root.get("tests") == suite.get("tests") == "2"
    assert root.get("failures") == "1" and root.get("errors") == "0"
    failure = cases["bad.mod"].find("failure")
    assert failure.get("type") == "error" and re.fullmatch(r"\d+ problems \(\d+ errors?(, \d+ warnings?)?\)",
                                                            failure.get("message"))
    assert "bad.mod:5:15: RL104 foreign-operator [error] `==` is not a RAPID operator" in failure.text
    assert cases["good.mod"].find("failure") is None
    infos = [d for d in report.diagnostics if d.severity.value in ("info", "hint")]
    if infos:  # e.g. RL002: listed, never a failure
        outs = "".join(c.findtext("system-out") or "" for c in cases.values())
        assert all(d.code in outs for d in infos)


def test_junit_per_rule_and_internal_errors():
    diagnostics = _synthetic() + [Diagnostic(
        code="RL001", name="internal-error", severity=Severity.error, tier=Tier.meta,
        message="rule XT101 crashed", location=Location(path="prog/main.mod", line=1, column=1, end_line=1,
                                                        end_column=1))]
    report = Report(diagnostics=diagnostics, files=["prog/main.mod"])
    root = ET.fromstring(JunitRulesFormatter().format(report))
    cases = {c.get("name"): c for c in root.iter("testcase")}
    assert set(cases) == {"RL001 internal-error", "RL102 missing-semicolon", "RL204 assumed-external-name",
                          "RL311 release-drop-height"}
    assert cases["RL001 internal-error"].find("error") is not None
    assert cases["RL204 assumed-external-name"].find("failure") is None  # info never fails
    assert root.get("failures") == "2" and root.get("errors") == "1" and root.get("tests") == "4"
    empty = ET.fromstring(JunitRulesFormatter().format(Report()))
    assert [c.get("name") for c in empty.iter("testcase")] == ["all rules"] and empty.get("failures") == "0"


def test_junit_is_deterministic(project):
    assert JunitFormatter().format(_lint()) == JunitFormatter().format(_lint())


# ------------------------------------------------------------------------------------------ registration


def test_formats_register_through_the_hook():
    host = PluginHost(load_entrypoints=False)
    assert host.register(extra_formats, "rapidlint.formats-ecosystem")
    formats = host.formats
    for name in ("sarif", "github", "junit", "junit-rules", "llm"):
        assert name in formats and formats[name].name == name
    assert not host.errors


def test_installed_core_offers_the_formats():
    formats = PluginHost(third_party=False).formats
    if "sarif" not in formats:
        pytest.skip("rapidlint.output does not merge rapidlint.output.extra_formats yet")
    assert {"sarif", "github", "junit", "junit-rules", "llm"} <= set(formats)


def test_cli_output_formats(project, capsys):
    from rapidlint.cli import main

    if "sarif" not in PluginHost(third_party=False).formats:
        pytest.skip("rapidlint.output does not merge rapidlint.output.extra_formats yet")
    assert main(["check", "Fixy.mod", "--output-format", "sarif", "--no-plugins"]) == 1
    log = json.loads(capsys.readouterr().out)
    assert not list(jsonschema.Draft7Validator(SCHEMA).iter_errors(log))
    assert main(["check", "Fixy.mod", "--output-format", "github", "--no-plugins"]) == 1
    assert capsys.readouterr().out.startswith("::")
    assert main(["check", "Fixy.mod", "--output-format", "llm", "--no-plugins"]) == 1
    assert "Return the complete corrected module" in capsys.readouterr().out
