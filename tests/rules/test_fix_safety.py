"""Every fix rapidlint offers, with its class (safe / unsafe) and the program before and after it.

The table is the audit of docs/policy.md: each row applies one fix — with ``--fix`` for a safe one, with
``--unsafe-fixes`` for an unsafe one — and compares the whole program after it, and says why the class is right.
An unsafe fix is also checked not to be applied by ``--fix`` alone. A rule that offers a fix (in its fail
examples) whose code and class are not in the table fails the coverage test: a new fix needs a row here and in
docs/policy.md.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import pytest

from rapidlint.config import Config
from rapidlint.engine import Linter
from rapidlint.fixes import fix_source

DOCS = Path(__file__).resolve().parents[2] / "docs" / "policy.md"
ROBTARGET_REST = "[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];"


class Case(NamedTuple):
    code: str
    applicability: str
    before: str
    after: str
    why: str


def _m(body: str, decls: str = "") -> str:
    return f"MODULE m\n{decls}  PROC main()\n{body}  ENDPROC\nENDMODULE\n"


CASES = [
    Case("RL003", "safe",
         _m("    Stop; ! rapidlint: ignore[RL217]\n"),
         _m("    Stop;\n"),
         "a comment: the statements are the same"),
    Case("RL110", "safe",
         "MODULE m\n  FUNC num twice(num x)\n    RETURN 2 * x;\n  ENDPROC\n  PROC main()\n    TPWrite "
         "ValToStr(twice(2));\n  ENDPROC\nENDMODULE\n",
         "MODULE m\n  FUNC num twice(num x)\n    RETURN 2 * x;\n  ENDFUNC\n  PROC main()\n    TPWrite "
         "ValToStr(twice(2));\n  ENDPROC\nENDMODULE\n",
         "the header says FUNC; the END keyword only closes the routine"),
    Case("RL217", "safe",
         _m("    VAR num unused := 5;\n    Stop;\n"),
         _m("    Stop;\n"),
         "nothing refers to it and its initialiser is a constant: no statement sees a difference"),
    Case("RL217", "unsafe",
         _m("    Stop;\n", "  VAR num count := 0;\n"),
         _m("    Stop;\n"),
         "global data may be read by name from outside the task (Robot Web Services, GetDataVal)"),
    Case("RL223", "safe",
         _m("    Stop;\n", "  VAR signaldo doGrip := 0;\n"),
         _m("    Stop;\n", "  VAR signaldo doGrip;\n"),
         "signal data cannot hold a value the program gives it, so the initialiser meant nothing"),
    Case("RL223", "unsafe",
         _m("    Stop;\n", "  PERS signaldi diStart;\n"),
         _m("    Stop;\n", "  VAR signaldi diStart;\n"),
         "a PERS is shared with other tasks; as a VAR it is this task's own"),
    Case("RL270", "safe",
         _m("    MoveL p10, v100, fine, tool0;\n",
            f"  CONST robtarget p10 := [[500,0,400],[0.707,0,0.707,0],{ROBTARGET_REST}\n"),
         _m("    MoveL p10, v100, fine, tool0;\n",
            f"  CONST robtarget p10 := [[500,0,400],[0.707107,0,0.707107,0],{ROBTARGET_REST}\n"),
         "norm 0.99985: rounding to three decimals; the rotation moves by less than 0.11 degrees"),
    Case("RL270", "unsafe",
         _m("    MoveL p10, v100, fine, tool0;\n",
            f"  CONST robtarget p10 := [[500,0,400],[0,0.7,0.7,0.5],{ROBTARGET_REST}\n"),
         _m("    MoveL p10, v100, fine, tool0;\n",
            f"  CONST robtarget p10 := [[500,0,400],[0,0.631169,0.631169,0.450835],{ROBTARGET_REST}\n"),
         "norm 1.109: a wrong number, not rounding; normalising guesses an orientation 53.6 degrees from "
         "[0,0.7071,0.7071,0]"),
    Case("RL274", "unsafe",
         _m("    MoveL p10, v100, fine, tool0;\n",
            "  CONST robtarget p10 := [[500,0,400],[1,0,0,0],[0,0,0,0],[9E9,0,9E9,9E9,9E9,9E9]];\n"),
         _m("    MoveL p10, v100, fine, tool0;\n",
            "  CONST robtarget p10 := [[500,0,400],[1,0,0,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];\n"),
         "0 may be a real position of a connected external axis"),
    Case("RL280", "unsafe",
         _m("    MoveL p10, v100, z10, tool0;\n    SetDO doVacuum, 1;\n",
            f"  CONST robtarget p10 := [[500,0,400],[1,0,0,0],{ROBTARGET_REST}\n"),
         _m("    MoveL p10, v100, fine, tool0;\n    SetDO doVacuum, 1;\n",
            f"  CONST robtarget p10 := [[500,0,400],[1,0,0,0],{ROBTARGET_REST}\n"),
         "a stop point changes the path and the cycle time"),
]


def _linter(code: str) -> Linter:
    # RL003 reports a suppression of an enabled rule that suppresses nothing: enable the suppressed rule too
    return Linter(config=Config(select=[code, "RL217"] if code == "RL003" else [code]), no_plugins=True)


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c.code}-{c.applicability}")
def test_fix_keeps_or_changes_meaning_as_classified(case: Case):
    linter = _linter(case.code)
    report = linter.lint_source(case.before, "prog.mod")
    fixes = [d.fix for d in report.diagnostics if d.code == case.code and d.fix is not None]
    assert [f.applicability for f in fixes] == [case.applicability], (case.why, fixes)
    result = fix_source(linter, case.before, "prog.mod", unsafe=case.applicability == "unsafe")
    after = result.changed["prog.mod"][1] if result.changed else case.before
    assert after == case.after, case.why
    assert not [d for d in result.report.diagnostics if d.code == case.code and d.fix is not None]
    if case.applicability == "unsafe":  # --fix alone leaves the program as it was
        assert not fix_source(linter, case.before, "prog.mod", unsafe=False).changed


def _offered_fixes() -> set[tuple[str, str]]:
    """(code, class) of every fix the rules' fail examples produce (execution rules in their example cell)."""
    from rapidlint import lint_source

    from test_rule_examples import RULES, inputs_for

    found = set()
    for rule in RULES:
        for example in rule.examples_fail:
            report = lint_source(example, path="example.mod", inputs=inputs_for(rule))
            found.update((d.code, d.fix.applicability) for d in report.diagnostics
                         if d.code == rule.code and d.fix is not None)
    return found


def test_every_offered_fix_is_classified_in_the_table():
    table = {(c.code, c.applicability) for c in CASES}
    missing = _offered_fixes() - table
    assert not missing, f"fixes without a row in CASES and docs/policy.md: {sorted(missing)}"


def test_docs_table_lists_every_fixing_rule():
    text = DOCS.read_text(encoding="utf-8")
    for case in CASES:
        assert f"| {case.code} " in text and case.applicability in text, case.code
