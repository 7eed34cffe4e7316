"""The built wheel holds every file the package needs (the full install check is scripts/check-ends.sh wheel).

An editable install reads data files from the source tree, so a data file missing from the package data would
only show after a real install: here the wheel is built as pip builds it for a user (an isolated build with the
build-system requirements of pyproject.toml, from the same index the install used) and every file under
rapidlint/ that git tracks must be in it, with the licence in its metadata.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

def tracked_files() -> list[str]:
    try:
        out = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True, check=True,
                             timeout=60).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return [line for line in out.splitlines() if line and (REPO / line).is_file()]


def test_wheel_holds_every_package_file_and_the_licence(tmp_path):
    # Built from a copy of the tracked files: a clean tree, as a fresh clone is (no stale build/ directory).
    source = tmp_path / "src"
    files = tracked_files()
    for rel in files:
        target = source / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(REPO / rel, target)
    out = tmp_path / "dist"
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "--wheel-dir", str(out),
                           str(source)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    (wheel,) = out.glob("rapidlint-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    missing = sorted({f for f in files if f.startswith("rapidlint/")} - names)
    assert not missing, f"files of the package missing from the wheel: {missing}"
    assert any(n.endswith(".dist-info/licenses/LICENSE") or n.endswith(".dist-info/LICENSE") for n in names), (
        "the wheel carries no LICENSE")
    assert "rapidlint/catalog/data/data.json" in names and "rapidlint/output/json_schema.json" in names
