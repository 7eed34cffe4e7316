"""The engine's run: skipped rules, crashes, analyses, routines, cascades, files that cannot be read."""

from __future__ import annotations

from pathlib import Path

import pytest
from pydantic import BaseModel, ConfigDict

from rapidlint.config import Config
from rapidlint.diagnostics import Severity, Tier
from rapidlint.engine import Linter
from rapidlint.rules.base import Rule, Violation
from rapidlint.syntax import ast

from engine_fakes import PROGRAM, AssignmentRule, StopRule, codes, lint, make_host


class NeedsCell(Rule):
    code = "TST301"
    name = "needs-cell"
    tier = Tier.execution
    severity = Severity.error
    summary = "needs the cell"
    requires = frozenset({"cell"})

    def check(self, ctx):
        yield Violation(f"cell is {ctx.inputs['cell']}")


class NeedsCellToo(NeedsCell):
    code = "TST302"
    name = "needs-cell-too"


class Crashes(Rule):
    code = "TST102"
    name = "crashes"
    tier = Tier.structural
    severity = Severity.error
    summary = "raises"

    def check(self, ctx):
        raise KeyError("no such thing")


def test_rule_needing_a_missing_input_is_skipped_and_said_once_as_run_metadata():
    report = lint(PROGRAM, NeedsCell, NeedsCellToo, StopRule)
    assert codes(report) == ["TST201"]  # not a finding: a clean file stays clean
    (note,) = report.not_run
    assert note.input == "cell" and note.rules == ("TST301", "TST302")
    assert note.message == 'execution tier skipped (needs cell): pass --cell CELL.yaml (or set cell = "…" in the configuration)'
    assert report.to_json()["not_run"] == [{"input": "cell", "message": note.message, "rules": ["TST301", "TST302"]}]


def test_ignoring_rl002_drops_the_not_run_note():
    report = lint(PROGRAM, NeedsCell, StopRule, config=Config(ignore=["RL002"]))
    assert codes(report) == ["TST201"] and report.not_run == []


def test_given_input_runs_the_rule():
    report = lint(PROGRAM, NeedsCell, inputs={"cell": "CELL"})
    assert [(d.code, d.message) for d in report.diagnostics] == [("TST301", "cell is CELL")]


def test_raising_rule_becomes_internal_error_and_run_continues():
    report = lint(PROGRAM, Crashes, StopRule)
    assert codes(report) == ["RL001", "TST201"]
    err = report.diagnostics[0]
    assert "TST102 crashes" in err.message and "'fake'" in err.message and "KeyError" in err.message
    assert report.exit_code() == 2
    assert report.tracebacks and "KeyError" in report.tracebacks[0]


def test_analysis_is_computed_once_per_task_and_shared():
    calls = []

    def symbols(tctx):
        calls.append(tctx.task.name)
        return {r.name.key for f in tctx.task.files for r in f.routines}

    class A(Rule):
        code = "TST211"
        name = "uses-symbols-a"
        tier = Tier.semantic
        severity = Severity.info
        summary = "a"
        scope = "task"

        def check(self, ctx):
            assert ctx.file is None
            yield Violation(f"routines {sorted(ctx.analysis(symbols))}")

    class B(A):
        code = "TST212"
        name = "uses-symbols-b"

    report = lint(PROGRAM, A, B)
    assert calls == ["prog"]
    assert [d.message for d in report.diagnostics] == ["routines ['main']"] * 2


def test_failing_analysis_is_reported_once_naming_the_rules():
    def broken(tctx):
        raise ValueError("bad table")

    class A(Rule):
        code = "TST221"
        name = "analysis-a"
        tier = Tier.semantic
        severity = Severity.info
        summary = "a"

        def check(self, ctx):
            ctx.analysis(broken)
            return ()

    class B(A):
        code = "TST222"
        name = "analysis-b"

    report = lint(PROGRAM, A, B)
    assert codes(report) == ["RL001"]
    message = report.diagnostics[0].message
    assert "broken" in message and "bad table" in message and "TST221, TST222" in message


def test_routine_is_filled_from_the_span():
    report = lint(PROGRAM, StopRule)
    assert report.diagnostics[0].routine == "main"
    loc = report.diagnostics[0].location
    assert (loc.line, loc.column, loc.end_line, loc.end_column) == (4, 5, 4, 9)


def test_task_scope_violation_finds_its_file_from_the_span(tmp_path):
    (tmp_path / "a.mod").write_text("MODULE a\n  PROC main()\n    helper;\n  ENDPROC\nENDMODULE\n")
    (tmp_path / "b.mod").write_text("MODULE b\n  PROC helper()\n    Stop;\n  ENDPROC\nENDMODULE\n")

    class LastRoutine(Rule):
        code = "TST231"
        name = "last-routine"
        tier = Tier.semantic
        severity = Severity.info
        summary = "x"
        scope = "task"

        def check(self, ctx):
            first, last = ctx.task.files[0], ctx.task.files[-1]
            yield Violation("last", last.routines[0].name.span,
                            related=(("first", first.routines[0].name.span, None),))

    report = Linter(host=make_host(LastRoutine), config=Config()).lint_paths([tmp_path])
    d = report.diagnostics[0]
    assert d.location.path.endswith("b.mod") and d.routine == "helper"
    assert d.related[0].location.path.endswith("a.mod") and d.related[0].location.line == 2


def test_semantic_findings_in_a_routine_with_syntax_errors_are_dropped():
    text = ("MODULE m\n  PROC broken()\n    x := ;\n    Stop;\n  ENDPROC\n"
            "  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n")
    report = lint(text, StopRule)
    assert [(d.code, d.routine) for d in report.diagnostics] == [("TST201", "main")]


def test_structural_findings_survive_syntax_errors():
    text = "MODULE m\n  PROC broken()\n    x := ;\n    y := 2;\n  ENDPROC\nENDMODULE\n"
    report = lint(text, AssignmentRule)
    assert "TST101" in codes(report)


def test_binary_and_unreadable_files_are_findings_not_crashes(tmp_path):
    (tmp_path / "enc.sysx").write_bytes(b"\x00\x01\x02ENCRYPTED")
    (tmp_path / "ok.mod").write_text(PROGRAM)
    report = Linter(host=make_host(StopRule), config=Config()).lint_paths([tmp_path])
    assert sorted(codes(report)) == ["RL005", "TST201"]
    rl005 = next(d for d in report.diagnostics if d.code == "RL005")
    assert "binary" in rl005.message and rl005.location.path.endswith("enc.sysx")
    assert [Path(f).name for f in report.files] == ["ok.mod"]


def test_latin1_file_is_read(tmp_path):
    (tmp_path / "l1.mod").write_bytes("MODULE m\n  ! Größe\n  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n"
                                      .encode("latin-1"))
    report = Linter(host=make_host(StopRule), config=Config()).lint_paths([tmp_path / "l1.mod"])
    assert codes(report) == ["TST201"] and report.diagnostics[0].location.line == 4


def test_select_ignore_by_code_prefix_and_name():
    def run(**cfg):
        return codes(lint(PROGRAM, AssignmentRule, StopRule, config=Config(**cfg)))

    assert run() == ["TST101", "TST201"]
    assert run(select=["TST2"]) == ["TST201"]
    assert run(select=["no-assignment"]) == ["TST101"]
    assert run(ignore=["TST"]) == []
    assert run(select=["TST201"], ignore=["TST"]) == ["TST201"]  # the more specific selector wins
    assert run(select=["TST"], ignore=["no-stop"]) == ["TST101"]
    assert run(select=["ALL"], ignore=["ALL"]) == []
    assert run(select=["tst101"]) == ["TST101"]  # codes ignore case


def test_default_disabled_rule_needs_explicit_selection():
    class Opinion(AssignmentRule):
        code = "TST150"
        name = "opinion"
        default_enabled = False

    assert "TST150" not in codes(lint(PROGRAM, Opinion))
    assert "TST150" in codes(lint(PROGRAM, Opinion, config=Config(extend_select=["opinion"])))
    assert "TST150" in codes(lint(PROGRAM, Opinion, config=Config(select=["ALL"])))


def test_rule_options_from_config_model():
    class Options(BaseModel):
        model_config = ConfigDict(extra="forbid")
        word: str = "default"

    class Configurable(AssignmentRule):
        code = "TST160"
        name = "configurable"
        config_model = Options

        def check(self, ctx):
            yield Violation(f"word={ctx.options.word}")

    assert lint(PROGRAM, Configurable).diagnostics[0].message == "word=default"
    cfg = Config(rules={"configurable": {"word": "custom"}})
    assert lint(PROGRAM, Configurable, config=cfg).diagnostics[0].message == "word=custom"


def test_violation_severity_override_and_non_violation_yield():
    class Override(StopRule):
        code = "TST241"
        name = "override"

        def check(self, ctx):
            yield Violation("soft", severity=Severity.hint)

    class Garbage(StopRule):
        code = "TST242"
        name = "garbage"

        def check(self, ctx):
            yield "not a violation"

    report = lint(PROGRAM, Override, Garbage)
    assert [(d.code, d.severity) for d in report.diagnostics] == [("RL001", Severity.error),
                                                                  ("TST241", Severity.hint)]
    assert "not a rapidlint Violation" in report.diagnostics[0].message


def test_fix_edits_get_locations():
    d = lint(PROGRAM, AssignmentRule).diagnostics[0]
    edit = d.fix.edits[0]
    assert (edit.location.line, edit.location.column) == (3, 5)


def test_exit_codes():
    report = lint(PROGRAM, AssignmentRule)  # one warning
    assert report.exit_code("error") == 0
    assert report.exit_code("warning") == 1
    assert report.exit_code("never") == 0
    assert lint(PROGRAM, StopRule).exit_code() == 1


def test_parser_crash_is_an_internal_error(monkeypatch):
    import rapidlint.syntax as syntax

    def explode(source):
        raise RecursionError("too deep")

    monkeypatch.setattr(syntax, "parse", explode)
    report = lint(PROGRAM, StopRule)
    assert codes(report) == ["RL001"] and "parser crashed" in report.diagnostics[0].message


@pytest.mark.parametrize("text", ["", "\n\n", "   ! only a comment\n"])
def test_empty_files_do_not_crash(text):
    report = lint(text, AssignmentRule, StopRule)
    assert "RL001" not in codes(report)
