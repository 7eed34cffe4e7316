"""Issue #14, section 3: --fix never loses an edit and never stops half-way on a file it cannot write."""

from __future__ import annotations

import os

import pytest

from rapidlint.cli import main
from rapidlint.engine import Linter
from rapidlint.fixes import fix_paths

BROKEN = "MODULE m\n  PROC main()\n    Stop;\n  ENDFUNC\nENDMODULE\n"  # RL110: fixable (ENDFUNC -> ENDPROC)


def test_an_edit_saved_during_the_run_is_kept(tmp_path):
    path = tmp_path / "a.mod"
    path.write_text(BROKEN)
    result = fix_paths(Linter(no_plugins=True), [path])
    assert result.changed
    edited = BROKEN.replace("Stop;", "Stop;\n    ! the user's edit")
    path.write_text(edited)  # saved by the editor while rapidlint was running
    assert result.write() == []
    assert path.read_text() == edited  # kept, not overwritten by the fix computed on the old text
    assert result.not_written and "changed since it was read" in result.not_written[0][1]


def test_fix_goes_through_a_temporary_file_and_keeps_the_mode(tmp_path):
    path = tmp_path / "a.mod"
    path.write_text(BROKEN)
    path.chmod(0o640)
    result = fix_paths(Linter(no_plugins=True), [path])
    assert result.write() == [str(path)]
    assert "ENDPROC" in path.read_text() and "ENDFUNC" not in path.read_text()
    assert path.stat().st_mode & 0o777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.mod"]  # no temporary file left


def test_unwritable_file_is_reported_and_the_others_are_fixed(tmp_path, monkeypatch, capsys):
    (tmp_path / "a.mod").write_text(BROKEN.replace("MODULE m", "MODULE a"))
    (tmp_path / "b.mod").write_text(BROKEN.replace("MODULE m", "MODULE b"))
    real_replace = os.replace

    def replace(src, dst, *a, **k):  # as with `chattr +i b.mod` (root ignores permission bits)
        if str(dst).endswith("b.mod"):
            raise PermissionError(1, "Operation not permitted")
        return real_replace(src, dst, *a, **k)

    monkeypatch.setattr(os, "replace", replace)
    code = main(["check", "--no-plugins", "--fix", str(tmp_path / "a.mod"), str(tmp_path / "b.mod")])
    err = capsys.readouterr().err
    assert code == 2
    assert "internal error" not in err and "b.mod: cannot be written: Operation not permitted" in err, err
    assert "ENDPROC" in (tmp_path / "a.mod").read_text()
    assert "ENDFUNC" in (tmp_path / "b.mod").read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.mod", "b.mod"]
