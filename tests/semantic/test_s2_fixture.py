"""The ungrounded-generator fixture for S2's rules: every defect is flagged at its line with a hint naming the
RAPID way, and nothing else of S2's is reported."""

from __future__ import annotations

from pathlib import Path

from rapidlint import lint_paths

FIXTURE = Path(__file__).resolve().parents[2] / "fixtures" / "semantic" / "s2" / "llm_cell_program.mod"

# line -> (code, severity, a word the hint must contain)
EXPECTED = {
    3: ("RL255", "error", "3+4+4+6"),
    4: ("RL270", "warning", "[0.707107,0,0.707107,0]"),
    5: ("RL260", "error", "VAR"),
    7: ("RL271", "error", "41438"),
    8: ("RL275", "error", "v100"),
    13: ("RL283", "warning", "MoveAbsJ"),
    14: ("RL254", "error", "ClkRead"),
    15: ("RL282", "warning", "\\MaxTime"),
    16: ("RL281", "warning", "500 mm/s"),
    17: ("RL280", "warning", "fine"),
    18: ("RL257", "error", "NumToStr"),
    19: ("RL250", "error", "= 1"),
    22: ("RL256", "error", "MoveAbsJ"),
    23: ("RL284", "warning", "\\On"),
    24: ("RL246", "error", "VAR or PERS"),
    25: ("RL240", "error", "WObj"),
    28: ("RL285", "warning", "delete"),
    33: ("RL287", "warning", "Present(offset)"),
    34: ("RL286", "warning", "pDrop"),
    37: ("RL262", "warning", "ERR_FNCNORET"),  # only weight <= 0 falls through
}


def test_fixture_defects_at_their_lines():
    report = lint_paths([FIXTURE], no_plugins=True)
    ours = {(d.location.line, d.code): d for d in report.diagnostics
            if d.code.startswith("RL2") and int(d.code[2:]) >= 240}
    for line, (code, severity, word) in EXPECTED.items():
        d = ours.get((line, code))
        assert d is not None, f"line {line}: no {code}; got {sorted(ours)}"
        assert d.severity.value == severity and word in (d.hint or ""), (line, d.message, d.hint)
    assert set(ours) == {(line, code) for line, (code, _, _) in EXPECTED.items()}


def test_fixes_offered_for_the_fixture():
    report = lint_paths([FIXTURE], no_plugins=True)
    by_code = {d.code: d for d in report.diagnostics}
    # [0.7,0,0.7,0] has norm 0.99: too far from 1 for rounding, so normalising is a guess (unsafe)
    assert by_code["RL270"].fix.applicability == "unsafe"
    assert by_code["RL280"].fix.applicability == "unsafe" and by_code["RL280"].fix.edits[0].content == "fine"
