"""Unused data and routines, and the cases that must stay quiet."""

from __future__ import annotations

from rapidlint import Config, lint_source

CODES = ["RL217", "RL218"]


def findings(text):
    report = lint_source(text, path="prog.mod", config=Config(select=CODES))
    return [(d.code, d.severity.value, d.location.line, d.message) for d in report.diagnostics if d.code in CODES]


def test_unused_kinds_and_severities():
    text = ("MODULE m\n  VAR num globalVar;\n  LOCAL VAR num localVar;\n  PERS num persistent := 1;\n"
            "  VAR intnum ir;\n"
            "  PROC main()\n    VAR num unused;\n    FOR i FROM 1 TO 2 DO\n      Stop;\n    ENDFOR\n  ENDPROC\n"
            "  PROC service()\n    Stop;\n  ENDPROC\n"
            "  PROC helper(num x)\n    Stop;\n  ENDPROC\n"
            "  FUNC num twice(num x)\n    RETURN 2 * x;\n  ENDFUNC\n"
            "  TRAP onPart\n    Stop;\n  ENDTRAP\nENDMODULE\n")
    got = findings(text)
    assert [(c, s, line) for c, s, line, _ in got] == [
        # unused declarations are info: they never make a program fail (docs/policy.md)
        ("RL217", "info", 2), ("RL217", "info", 3), ("RL217", "info", 5), ("RL217", "info", 7),
        ("RL218", "info", 12), ("RL218", "info", 15), ("RL218", "info", 18), ("RL218", "info", 21)]
    assert "never connected" in got[-1][3]


def test_for_loop_shadowing_hint():
    text = "MODULE m\n  PROC main()\n    VAR num i;\n    FOR i FROM 1 TO 2 DO\n      Stop;\n    ENDFOR\n  ENDPROC\nENDMODULE\n"
    report = lint_source(text, path="prog.mod", config=Config(select=CODES))
    (d,) = report.diagnostics
    assert d.code == "RL217" and "FOR loop declares its own counter" in d.hint


def test_used_by_name_connected_and_dynamic():
    text = ("MODULE m\n  VAR num counter;\n  VAR intnum ir;\n"
            "  PROC main()\n    GetDataVal \"counter\", counter;\n    %\"pick\"%;\n    CONNECT ir WITH onPart;\n"
            "    ISignalDI diPart, 1, ir;\n  ENDPROC\n"
            "  PROC pick()\n    Stop;\n  ENDPROC\n  TRAP onPart\n    Stop;\n  ENDTRAP\nENDMODULE\n")
    assert findings(text) == []
    dynamic = ("MODULE m\n  VAR string name := \"p\";\n  PROC main()\n    CallByVar name, 1;\n  ENDPROC\n"
               "  PROC p1(num x)\n    Stop;\n  ENDPROC\nENDMODULE\n")
    assert findings(dynamic) == []


def test_libraries_system_modules_and_damaged_files_are_quiet():
    library = "MODULE lib\n  VAR num n;\n  PROC helper()\n    Stop;\n  ENDPROC\nENDMODULE\n"
    assert findings(library) == []
    system = "MODULE util (SYSMODULE)\n  VAR num n;\n  PROC main()\n    Stop;\n  ENDPROC\nENDMODULE\n"
    assert findings(system) == []
    damaged = "MODULE m\n  VAR num n;\n  PROC main()\n    n := := 1;\n  ENDPROC\nENDMODULE\n"
    assert findings(damaged) == []
