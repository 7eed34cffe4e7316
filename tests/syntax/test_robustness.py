"""Inputs that must never produce a traceback: each gives a clean result, a diagnostic or a clear message."""

from __future__ import annotations

import subprocess
import sys

import pytest

from rapidlint import lint_source
from rapidlint.source import SourceFile
from rapidlint.syntax import parse


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "rapidlint", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


@pytest.mark.parametrize("content", [
    b"",
    b"! only a comment\n! and another\n",
    b"\x00\x01\x02\xff\xfe binary \x00",
    "MODULE m\n  CONST string s := \"Se\xf1al\";\nENDMODULE\n".encode("latin-1"),
    b"MODULE m\n  PROC main()\n    TPWrite \"open\n  ENDPROC\nENDMODULE\n",
    b"MODULE m\n  PROC main(\n",
    b"ENDMODULE ENDMODULE ENDPROC ) ] } ; ; :=",
    b"\xef\xbb\xbfMODULE m\r\r\n\tPROC main()\r\r\n\t\tStop;\r\r\n\tENDPROC\r\r\nENDMODULE",
])
def test_no_traceback_on_odd_files(tmp_path, content: bytes) -> None:
    path = tmp_path / "odd.mod"
    path.write_bytes(content)
    proc = run_cli("check", str(path), "--output-format", "concise")
    assert "Traceback" not in proc.stderr, proc.stderr
    assert proc.returncode in (0, 1), proc.stderr


def test_directory_without_rapid_files(tmp_path) -> None:
    (tmp_path / "go.mod").write_text("module example.com/x\n\ngo 1.22\n")
    (tmp_path / "notes.txt").write_text("nothing here")
    proc = run_cli("check", str(tmp_path))
    assert "Traceback" not in proc.stderr
    # A path that holds no RAPID file is a usage error that names the path (exit 2), not a clean run.
    assert proc.returncode == 2
    assert "no rapid file found" in proc.stderr.lower() and tmp_path.name in proc.stderr


def test_thousand_nested_ifs() -> None:
    depth = 1000
    body = "".join("  " * 0 + "IF reg1 = 1 THEN\n" for _ in range(depth)) + "Stop;\n" + "ENDIF\n" * depth
    report = lint_source(f"MODULE m\nPROC main()\n{body}ENDPROC\nENDMODULE\n")
    assert not [d for d in report.diagnostics if d.severity.value == "error"]


def test_deep_expression_nesting() -> None:
    expr = "(" * 3000 + "1" + ")" * 3000
    result = parse(SourceFile.from_text(f"MODULE m\nPROC main()\nreg1 := {expr};\nENDPROC\nENDMODULE\n"))
    assert result.problems == []


def test_ten_megabyte_file() -> None:
    line = "    reg1 := reg1 + 1; ! padding padding padding padding padding padding padding\n"
    count = 10_000_000 // len(line)
    text = "MODULE big\nPROC main()\n" + line * count + "ENDPROC\nENDMODULE\n"
    result = parse(SourceFile.from_text(text))
    assert result.problems == []
    assert len(result.program.modules[0].routines[0].body) == count


def test_broken_ten_megabyte_file_is_bounded() -> None:
    line = "    reg1 := == 1\n"
    text = "MODULE big\nPROC main()\n" + line * (2_000_000 // len(line)) + "ENDPROC\nENDMODULE\n"
    result = parse(SourceFile.from_text(text))
    assert 0 < len(result.problems) <= 500
