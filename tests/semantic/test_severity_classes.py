"""The classes of false errors found on real controller code (issue 11 §3), each fixed as a class."""

from __future__ import annotations

from pathlib import Path

import pytest

from rapidlint import lint_source
from rapidlint.semantic.conditions import complementary
from rapidlint.syntax import parse
from rapidlint.source import SourceFile

SEED_CELL = Path(__file__).resolve().parents[2] / "fixtures" / "cells" / "seed_pick_place.yaml"


def found(text: str, *codes: str, inputs=None):
    report = lint_source(text, path="m.mod", inputs=inputs)
    return [(d.code, d.location.line, d.severity.value) for d in report.diagnostics if d.code in codes]


def module(body: str, decls: str = "", routines: str = "") -> str:
    return f"MODULE m\n{decls}  PROC main()\n{body}  ENDPROC\n{routines}ENDMODULE\n"


def test_ref_parameters_accept_constants_and_loop_variables():
    text = module("    FOR i FROM 1 TO Dim(arr, 1) DO\n      TPWrite Type(arr{i});\n    ENDFOR\n"
                  "    IF Dim(grid, 2) > 1 TPWrite \"wide\";\n",
                  "  CONST num arr{3} := [1, 2, 3];\n  CONST num grid{2,2} := [[1,2],[3,4]];\n")
    assert found(text, "RL246") == []
    # a VAR parameter still needs data: a constant passed to GetDataVal's Value is an error
    bad = module("    GetDataVal \"x\", arr{1};\n", "  CONST num arr{3} := [1, 2, 3];\n")
    assert [c for c, _, s in found(bad, "RL246") if s == "error"] == ["RL246"]


def _cond(src: str):
    text = f"MODULE m\n  PROC p()\n    IF {src} THEN\n      Stop;\n    ENDIF\n  ENDPROC\nENDMODULE\n"
    result = parse(SourceFile.from_text(text, "c.mod"))
    return result.program.modules[0].routines[0].body[0].branches[0].condition


@pytest.mark.parametrize("a, b, expected", [
    ("x <= lim", "x > lim", True),
    ("x < lim", "lim <= x", True),
    ("n = 1", "n <> 1", True),
    ("bDone", "NOT bDone", True),
    ("p.trans.z >= 10", "p.trans.z < 10", True),
    ("x <= lim", "x >= lim", False),
    ("x < lim", "y >= lim", False),
    ("DInput(di1) = 1", "DInput(di1) <> 1", False),  # a call may read another value the second time
])
def test_complementary_conditions(a, b, expected):
    assert complementary(_cond(a), _cond(b)) is expected


def test_func_fall_through_severity():
    never = ("  FUNC num half(num x)\n    x := x / 2;\n  ENDFUNC\n")
    some = ("  FUNC speeddata speed(num n)\n    TEST n\n      CASE 0:\n        RETURN v100;\n"
            "      CASE 1:\n        RETURN v200;\n    ENDTEST\n  ENDFUNC\n")
    chain = ("  FUNC num clip(num x, num lim)\n    IF x <= lim THEN\n      RETURN x;\n"
             "    ELSEIF x > lim THEN\n      RETURN lim;\n    ENDIF\n  ENDFUNC\n")
    text = module("    Stop;\n", routines=never + some + chain)
    assert found(text, "RL262") == [("RL262", 5, "error"), ("RL262", 8, "warning")]


def test_zero_mass_tool_severity_by_use():
    tool = "[TRUE,[[0,0,150],[1,0,0,0]],[0,[0,0,0],[1,0,0,0],0,0,0]]"
    moved = module("    MoveL Offs(CRobT(),0,0,5), v100, fine, tGrip;\n", f"  PERS tooldata tGrip := {tool};\n")
    assert found(moved, "RL271") == [("RL271", 2, "error")]
    unused = module("    Stop;\n", f"  PERS tooldata tGrip := {tool};\n")
    assert found(unused, "RL271") == [("RL271", 2, "warning")]
    assigned = module("    tGrip := tReal;\n    MoveL Offs(CRobT(),0,0,5), v100, fine, tGrip;\n",
                      f"  PERS tooldata tGrip := {tool};\n"
                      "  PERS tooldata tReal := [TRUE,[[0,0,150],[1,0,0,0]],[2,[0,0,50],[1,0,0,0],0,0,0]];\n")
    assert found(assigned, "RL271") == []
    buffer = module(f"    VAR tooldata tX := {tool};\n    GetDataVal \"tCurrent\", tX;\n"
                    "    MoveL Offs(CRobT(),0,0,5), v100, fine, tX;\n")
    assert found(buffer, "RL271") == []
    assert found(module("    GripLoad lNone;\n", "  PERS loaddata lNone := [0,[0,0,0],[1,0,0,0],0,0,0];\n"),
                 "RL271") == []


def test_incomplete_catalog_entry_gives_a_warning_for_an_unknown_optional_argument():
    text = module("    ArcMoveExtJ jt, v100, fine \\WObj:=wobj0;\n    MoveL Offs(CRobT(),0,0,5), v100, fine, "
                  "tool0 \\WorkObject:=wobj0;\n",
                  "  CONST jointtarget jt := [[0,0,0,0,90,0],[0,9E9,9E9,9E9,9E9,9E9]];\n")
    assert found(text, "RL240") == [("RL240", 4, "warning"), ("RL240", 5, "error")]


def test_any_joint_move_gives_a_known_start_pose():
    literal = "[[500,0,400],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]]"
    text = module(f"    MoveJ {literal}, v100, fine, tool0;\n    MoveL pWork, v100, fine, tool0;\n",
                  f"  VAR robtarget pWork := {literal};\n")
    assert found(text, "RL283") == []
    assert found(module("    MoveL pWork, v100, fine, tool0;\n", f"  VAR robtarget pWork := {literal};\n"),
                 "RL283") == [("RL283", 4, "warning")]


def test_library_without_main_is_info():
    lib = "MODULE lib\n  PROC GoTo(robtarget p)\n    MoveJ p, v100, fine, tool0;\n  ENDPROC\nENDMODULE\n"
    assert found(lib, "RL112") == [("RL112", 1, "info")]
    program = "MODULE prog\n  PROC run()\n    MoveJ CRobT(), v100, fine, tool0;\n  ENDPROC\nENDMODULE\n"
    assert found(program, "RL112") == [("RL112", 1, "warning")]


@pytest.mark.skipif(not SEED_CELL.is_file(), reason="seed cell not available")
def test_loop_waiting_for_an_outside_input_is_a_simulation_limit():
    from rapidlint.cell import load_cell

    inputs = {"cell": load_cell(SEED_CELL)}
    waiting = "MODULE m\n  PERS bool bReady := FALSE;\n  PROC main()\n    WHILE NOT bReady DO\n    ENDWHILE\n" \
              "  ENDPROC\nENDMODULE\n"
    assert found(waiting, "RL391", inputs=inputs) == [("RL391", 4, "info")]
    busy = "MODULE m\n  VAR num n;\n  VAR num m;\n  PROC main()\n    WHILE n < 10 DO\n      m := m + 1;\n" \
           "    ENDWHILE\n  ENDPROC\nENDMODULE\n"
    assert found(busy, "RL391", inputs=inputs) == [("RL391", 5, "error")]
