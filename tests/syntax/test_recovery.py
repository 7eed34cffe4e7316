"""Statement-level recovery: one finding per damaged statement or declaration, and every tier still checks the
intact statements of a damaged routine (fixtures/syntax/recovery, annotated with `! expect RLxxx`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from rapidlint import lint_paths
from rapidlint.source import SourceFile
from rapidlint.syntax import parse, parse_text

from tests.syntax.test_fixtures import FIXTURES, expected_findings

RECOVERY = sorted((FIXTURES / "recovery").glob("*.mod"))


def findings(path: Path) -> list[tuple[int, str]]:
    report = lint_paths([path])
    return sorted((d.location.line, d.code) for d in report.diagnostics if d.severity.value in ("error", "warning"))


@pytest.mark.parametrize("path", RECOVERY, ids=lambda p: p.name)
def test_every_defect_once_and_nothing_else(path: Path) -> None:
    assert findings(path) == expected_findings(path)


def test_the_damaged_routine_keeps_its_intact_statements() -> None:
    result = parse(SourceFile.read(FIXTURES / "recovery" / "partial_routine.mod"))
    main = next(r for r in result.program.modules[0].routines if r.name.text == "main")
    assert main.syntax_errors >= 1
    kinds = [type(s).__name__ for s in main.body]
    # MoveAbsJ, the FOR (its broken header stands in), SetDO, MoveL, the brace IF, WaitTime, the ELSE IF chain, MoveAbsJ
    assert kinds == ["ProcCall", "For", "ProcCall", "ProcCall", "If", "ProcCall", "If", "ProcCall"]
    assert len(main.body[6].branches) == 2  # `else if` read as ELSEIF
    assert main.body[1].var.text == "k"  # the FOR keeps its own loop variable
    assert [type(s).__name__ for s in main.body[4].branches[0].body] == ["Assignment"]
    place = next(r for r in result.program.modules[0].routines if r.name.text == "place")
    assert [d.name.text for d in place.decls] == ["nTries"]  # the broken declaration still declares its name


UNREACHABLE = """MODULE m
  PROC main()
    MoveJ p10, v100, fine, tool0;
    RETURN;
    Stop;
{broken}  ENDPROC
ENDMODULE
"""


def codes(text: str, tmp_path: Path) -> set[str]:
    path = tmp_path / "m.mod"
    path.write_text(text)
    return {d.code for d in lint_paths([path]).diagnostics}


def test_whole_routine_rules_stay_quiet_in_a_damaged_routine(tmp_path: Path) -> None:
    # Unreachable code is a verdict on the whole routine: text the recovery skipped could change it.
    assert "RL285" in codes(UNREACHABLE.format(broken=""), tmp_path)
    damaged = codes(UNREACHABLE.format(broken="    FOR i IN range(3) DO\n    ENDFOR\n"), tmp_path)
    assert "RL101" in damaged and "RL285" not in damaged


def test_nothing_is_reported_inside_the_skipped_text(tmp_path: Path) -> None:
    # `Frobnicate` stands in the skipped statement: only the syntax error speaks about it.
    text = "MODULE m\n  PROC main()\n    Frobnicate 1 2 3 := ;\n    MoveL p10, v100, tool0;\n  ENDPROC\nENDMODULE\n"
    got = {(d.location.line, d.code) for d in lint_paths([_write(tmp_path, text)]).diagnostics
           if d.severity.value != "info"}
    assert (3, "RL101") in got and (4, "RL241") in got
    assert {line for line, _ in got} == {3, 4} and len([1 for line, _ in got if line == 3]) == 1


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "m.mod"
    path.write_text(text)
    return path


def test_brace_blocks_else_and_while() -> None:
    text = ("MODULE m\n  PROC main()\n    WHILE TRUE {\n      IF a > 1 {\n        Stop;\n      } ELSE {\n"
            "        Stop;\n      }\n    }\n  ENDPROC\nENDMODULE\n")
    result = parse_text(text)
    assert [(p.span.line, p.kind) for p in result.problems] == [(3, "unexpected-token"), (4, "unexpected-token")]
    loop = result.program.modules[0].routines[0].body[0]
    assert type(loop).__name__ == "While" and loop.body[0].else_body
    assert result.problems[0].fix[2] == "DO" and result.problems[1].fix[2] == "THEN"


def test_one_finding_per_broken_declaration() -> None:
    text = ("MODULE m\n  RECORD empty\n  ENDRECORD\n  ALIAS num;\n  RECORD pt\n    num x;\n  ENDRECORD\n"
            "  VAR pt p1;\n  PROC bar(num{*} a, \\num b)\n    Stop;\n  ENDPROC\nENDMODULE\n")
    result = parse_text(text)
    assert [p.span.line for p in result.problems] == [2, 4, 9]
    module = result.program.modules[0]
    assert [t.name.text for t in module.types] == ["pt"] and [d.name.text for d in module.data] == ["p1"]
    bar = module.routines[0]
    assert result.problems[2].fix[2] == "num a{*}"
    assert [type(a).__name__ for g in bar.params for a in g.alternatives] == ["Placeholder", "Param"]
    assert bar.body and bar.header_ok


def test_try_is_a_call_unless_it_stands_alone() -> None:
    calls = parse_text('MODULE m\n  PROC main()\n    try "init";\n    catch x, 1;\n  ENDPROC\nENDMODULE\n')
    assert calls.problems == []
    foreign = parse_text("MODULE m\n  PROC main()\n    TRY\n      Stop;\n    CATCH\n    ENDTRY\n  ENDPROC\nENDMODULE\n")
    assert [p.kind for p in foreign.problems] == ["foreign-error-handling"]


def test_braces_inside_a_delimited_block_are_one_finding() -> None:
    # `IF c THEN {` … `}` … ENDIF: the block already has its keywords; the brace pair is one defect.
    text = ("MODULE m\n  PROC main()\n    WHILE TRUE DO {\n      IF a > 1 THEN {\n        Stop;\n      } ELSE {\n"
            "        Stop;\n      }\n      ENDIF\n    }\n    ENDWHILE\n  ENDPROC\nENDMODULE\n")
    result = parse_text(text)
    assert [p.span.line for p in result.problems] == [3, 4]
    loop = result.program.modules[0].routines[0].body[0]
    assert loop.body[0].else_body and result.problems[1].fix == (text.index("THEN {") + 4, text.index("THEN {") + 6, "")
