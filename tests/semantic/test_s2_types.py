"""The expression type checker (rapidlint.semantic.types)."""

from __future__ import annotations

import pytest

from rapidlint.semantic.names_testing import task_context
from rapidlint.semantic.types import (BOOL, NUM, STRING, UNKNOWN, RType, binary_type, compatible, task_types)
from rapidlint.syntax import ast

MODULE = """MODULE Typed
  ALIAS num standno;
  RECORD part
    num id;
    pos where;
  ENDRECORD
  CONST num N := 3;
  VAR num arr{N, 2};
  VAR robtarget p;
  VAR part pt;
  VAR errnum err;
  VAR standno st;
  FUNC string label(num n)
    RETURN NumToStr(n, 0);
  ENDFUNC
  PROC main()
    VAR num x;
    x := 1;
    x := p.trans.x;
    x := arr{1, 2};
    x := pt.where.z;
    x := err;
    x := st;
    x := CTime();
    x := label(2);
    x := di1;
  ENDPROC
ENDMODULE
"""


def _checked(text: str, **files: str):
    tctx = task_context({"main.mod": text, **files})
    types = tctx.analysis(task_types)
    f = tctx.task.files[0]
    types.ensure(f)
    return tctx, types, f


def _values_of_assignments(types, f):
    main = next(r for r in f.routines if r.name.key == "main")
    return [types.of(s.value) for s in main.body if isinstance(s, ast.Assignment)]


def test_types_of_names_components_indexes_calls_aliases():
    _, types, f = _checked(MODULE)
    got = [str(t) for t in _values_of_assignments(types, f)]
    # literal, record component, array element, user record component, catalog alias, user alias, CTime, user FUNC,
    # undeclared name (unknown: never a type error)
    assert got == ["num", "num", "num", "num", "num", "num", "string", "string", "unknown"]


def test_declared_array_shape_uses_constants():
    _, types, f = _checked(MODULE)
    decl = next(d for d in f.modules[0].data if d.name.key == "arr")
    sym = types.symbols.lookup("arr", file=f)
    assert types._checker.symbol_type(sym) == RType("num", 2, (3, 2))
    assert decl.dims and types.value(decl.dims[0]) == 3.0


def test_compatibility_rules():
    dnum = RType("dnum")
    assert compatible(NUM, dnum) and compatible(dnum, NUM)
    assert compatible(NUM, RType("signaldi"))  # a signal reads as its value
    assert compatible(UNKNOWN, STRING) and compatible(STRING, UNKNOWN)
    assert not compatible(NUM, STRING) and not compatible(BOOL, NUM)
    assert not compatible(RType("robtarget"), RType("jointtarget"))
    assert not compatible(RType("num", 1, (3,)), NUM)


@pytest.mark.parametrize("op, left, right, result, ok", [
    ("+", "num", "num", "num", True),
    ("+", "num", "dnum", "dnum", True),
    ("+", "string", "string", "string", True),
    ("+", "string", "num", "?", False),
    ("+", "pos", "pos", "pos", True),
    ("*", "num", "pos", "pos", True),
    ("*", "orient", "orient", "orient", True),
    ("/", "pos", "num", "?", True),  # not in the reference tables: unknown, not reported
    ("-", "robtarget", "pos", "?", False),
    ("DIV", "num", "num", "num", True),
    ("MOD", "string", "num", "?", False),
    ("<", "string", "string", "bool", False),
    ("=", "robtarget", "robtarget", "bool", True),
    ("=", "bool", "num", "bool", False),
    ("=", "signaldi", "num", "bool", True),
    ("AND", "bool", "bool", "bool", True),
    ("AND", "signaldi", "signaldi", "bool", False),
    ("OR", "?", "bool", "bool", True),
])
def test_operator_table(op, left, right, result, ok):
    t, problem = binary_type(op, RType(left), RType(right))
    assert t.key == result
    assert (problem is None) == ok


ISSUES = """MODULE m
  VAR num n;
  VAR string s;
  VAR bool b;
  CONST robtarget pShort := [[1,2,3],[1,0,0,0],[0,0,0,0]];
  CONST robtarget pBadRot := [[1,2,3],[1,0,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
  CONST jointtarget jHome := [[0,0,0,0,90,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
  VAR num arr{3} := [1,2];
  PROC main()
    n := CTime() * 2;
    n := CTime();
    s := "n=" + n;
    IF n THEN
      n := 1;
    ENDIF
    b := n AND b;
    MoveL jHome, v100, fine, tool0;
    MoveAbsJ pShort, v100, fine, tool0;
    TPWrite "x" \\Num:="1";
    s := 5;
  ENDPROC
ENDMODULE
"""


def _issues(types, f):
    return sorted((kind, i.span.line) for kind, found in types.all_issues(f).items() for i in found)


def test_issues_by_kind_and_line():
    _, types, f = _checked(ISSUES)
    assert _issues(types, f) == sorted([
        ("aggregate", 5), ("aggregate", 6), ("aggregate", 8),
        ("ctime", 10), ("ctime", 11), ("operator", 12), ("condition", 13), ("operator", 16),
        ("target-mixup", 17), ("target-mixup", 18), ("arg-type", 19), ("assign-type", 20),
    ])


def test_aggregate_messages_describe_the_shape():
    _, types, f = _checked(ISSUES)
    short = types.issues_in(f, "aggregate")[0]
    assert "4" in short.message and "3+4+4+6" in short.hint
    rot = types.issues_in(f, "aggregate")[1]
    assert "orient" in rot.message


def test_ctime_hint_names_the_rapid_way():
    _, types, f = _checked(ISSUES)
    hints = {i.hint for i in types.issues_in(f, "ctime")}
    assert hints == {"CTime returns a string hh:mm:ss; for elapsed seconds use a clock (`ClkStart clk;` … "
                     "`ClkRead(clk)`), for the time of day as a number `GetTime(\\Sec)`"}


def test_unknown_names_and_types_never_give_type_errors():
    _, types, f = _checked("MODULE m\n  VAR mystery x;\n  PROC main()\n    x := undefined + 1;\n"
                           "    IF nowhere THEN\n      Foo x, 3;\n    ENDIF\n    y := Bar(1) * \"s\";\n"
                           "  ENDPROC\nENDMODULE\n")
    assert _issues(types, f) == []


def test_aggregates_of_user_records_and_arrays():
    _, types, f = _checked("MODULE m\n  RECORD part\n    num id;\n    string name;\n  ENDRECORD\n"
                           "  CONST part good := [1, \"a\"];\n  CONST part bad := [1, 2];\n"
                           "  CONST num m{2,3} := [[1,2,3],[4,5]];\nENDMODULE\n")
    assert _issues(types, f) == [("aggregate", 7), ("aggregate", 8)]


def test_deep_expression_is_bounded():
    deep = "(" * 600 + "1" + ")" * 600
    long = " + ".join(["n"] * 3000)
    _, types, f = _checked(f"MODULE m\n  VAR num n;\n  PROC main()\n    n := {deep};\n    n := {long};\n"
                           "  ENDPROC\nENDMODULE\n")
    assert _issues(types, f) == []


def test_lazy_per_file_and_values():
    tctx, types, f = _checked("MODULE a\n  PROC main()\n    MoveL p10, v100, zBig, tool0;\n  ENDPROC\nENDMODULE\n",
                              **{"data.mod": "MODULE b\n  CONST zonedata zBig := [FALSE, 50, 80, 80, 8, 80, 8];\n"
                                             "  PERS robtarget p10 := [[1,2,3],[1,0,0,0],[0,0,0,0],"
                                             "[9E9,9E9,9E9,9E9,9E9,9E9]];\nENDMODULE\n"})
    other = tctx.task.files[1]
    assert id(other) not in types._checked  # not asked yet
    site = types.calls_in(f)[0]
    zone = site.argument("Zone")
    assert types.value(zone.value) == [False, 50.0, 80.0, 80.0, 8.0, 80.0, 8.0]
    assert types.value(site.argument("Speed").value) == [100.0, 500.0, 5000.0, 1000.0]  # catalog v100
    assert types.value(site.argument("ToPoint").value) is not None
    from rapidlint.semantic.values import UNKNOWN as U
    assert types.value(site.argument("ToPoint").value) is U  # PERS: not a load-time constant
    assert types.value(site.argument("ToPoint").value, data=True)[0] == [1.0, 2.0, 3.0]
