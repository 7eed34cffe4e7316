"""Splitting a directory into programs by the names its modules use of each other (rapidlint/task_split.py)."""

from __future__ import annotations

from pathlib import Path

from rapidlint.engine import Linter

from test_task import mod, run, write

LIB = """MODULE Lib
  CONST robtarget pHome := [[500,0,600],[0,0,1,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
  PERS bool nCount := FALSE;
  PROC main()
    ! a test entry left in the library
    Pick;
  ENDPROC
  PROC Pick()
    MoveL Offs(pHome, 0, 0, -100), v100, fine, tool0;
    Helper;
  ENDPROC
  LOCAL PROC Helper()
    TPWrite "picked";
  ENDPROC
ENDMODULE
"""

MAIN = """MODULE MainModule
  PERS num nCount := 0;
  PROC main()
    MoveJ pHome, v200, fine, tool0;
    Pick;
    Helper;
    nCount := nCount + 1;
  ENDPROC
ENDMODULE
"""


def _findings(report, code):
    return [d for d in report.diagnostics if d.code == code]


def test_two_modules_using_each_other_with_two_mains_are_one_task(tmp_path):
    write(tmp_path / "cell" / "MainModule.mod", MAIN)
    write(tmp_path / "cell" / "Lib.mod", LIB)
    report = Linter(no_plugins=True).lint_paths([tmp_path / "cell"])
    assert len(report.tasks) == 1 and len(report.tasks[0].files) == 2
    ambiguous = {d.message.split("`")[1]: d.severity.value for d in _findings(report, "RL211")}
    assert ambiguous == {"main": "error", "nCount": "error"}  # the duplicate main; a PERS with two types
    assert [d.severity.value for d in _findings(report, "RL212")] == ["error"]  # LOCAL Helper used from MainModule
    assert not _findings(report, "RL218") and not _findings(report, "RL204")  # no "never called", no "assumed"
    (note,) = _findings(report, "RL006")
    assert "use each other's names" in note.message and "one task" in note.message
    assert "uses `Pick` of" in note.message and "uses `pHome` of" in note.message


def test_programs_that_use_none_of_each_others_names_are_split(tmp_path):
    write(tmp_path / "a.mod", mod("a", main=True))
    write(tmp_path / "b.mod", mod("b", main=True))
    report, groups = run(tmp_path)
    assert groups == ["split:a.mod", "split:b.mod"]
    (note,) = _findings(report, "RL006")
    assert "none of them uses a name another one declares" in note.hint


def test_library_joins_only_the_program_that_uses_it(tmp_path):
    write(tmp_path / "repo" / "progA" / "a.mod",
          "MODULE a\n  PROC main()\n    util_go;\n  ENDPROC\nENDMODULE\n")
    write(tmp_path / "repo" / "progB" / "b.mod", mod("b", main=True))
    write(tmp_path / "repo" / "lib" / "util.mod", "MODULE util\n  PROC util_go()\n    Stop;\n  ENDPROC\nENDMODULE\n")
    write(tmp_path / "repo" / "lib" / "other.mod", mod("other"))  # used by nobody: serves both, as before
    report, groups = run(tmp_path)  # from above the repository: its folders share a directory below the root
    assert groups == ["split:a.mod,other.mod,util.mod", "split:b.mod,other.mod"]
    (note,) = _findings(report, "RL006")
    assert "1 module(s) without main joined the programs that use their names" in note.hint


def test_sibling_task_folders_never_tie(tmp_path):
    # two tasks of one controller: T_ROB_L reads a PERS only T_ROB_R declares (shared through the controller)
    write(tmp_path / "T_ROB_L" / "Module1.mod", "MODULE Module1\n  PROC main()\n    WaitUntil bRightReady;\n"
                                                  "  ENDPROC\nENDMODULE\n")
    write(tmp_path / "T_ROB_R" / "Module1.mod", "MODULE Module1\n  PERS bool bRightReady := FALSE;\n"
                                                  "  PROC main()\n    bRightReady := TRUE;\n  ENDPROC\nENDMODULE\n")
    report, groups = run(tmp_path)
    assert len(groups) == 2 and all(g.startswith("split:") for g in groups)
    assert not [d for d in report.diagnostics if d.code == "RL211"]


def test_task_folder_inside_a_task_folder_is_its_own_task(tmp_path):
    backup = tmp_path / "Backup"
    write(backup / "RAPID" / "TASK1" / "PROGMOD" / "m1.mod", mod("m1", main=True))
    write(backup / "RAPID" / "TASK1" / "TASK2" / "PROGMOD" / "m2.mod", mod("m2", main=True))
    report, groups = run(tmp_path)
    assert groups == ["backup:m1.mod", "backup:m2.mod"]
    assert {t.name for t in report.tasks} == {"Backup/TASK1", "Backup/TASK2"}
    assert not [d for d in report.diagnostics if d.code == "RL211"]


def test_outline_names(tmp_path):
    from rapidlint.task_split import FileOutline

    path = write(tmp_path / "MainModule.mod", MAIN)
    report = Linter(no_plugins=True).lint_paths([path])
    outline = FileOutline.of(report.parsed[str(path)] if str(path) in report.parsed else
                             next(iter(report.parsed.values())))
    assert set(outline.declares) == {"ncount", "main"}
    assert {"phome", "pick", "helper"} <= outline.uses and "ncount" not in outline.uses
    assert Path(outline.path).name == "MainModule.mod"
