"""End-to-end tests of ``rapidlint lsp`` over stdio with pytest-lsp (a real JSON-RPC client in this process, the
server in a subprocess)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

pytest.importorskip("pygls", reason="the lsp extra (pygls) is not installed")
pytest_lsp = pytest.importorskip("pytest_lsp", reason="pytest-lsp (dev extra) is not installed")

FIXTURE = Path(__file__).resolve().parents[2] / "fixtures" / "lsp" / "task"


@pytest.fixture
def task_dir(tmp_path: Path) -> Path:
    """A copy of the fixture task (tests edit and save files)."""
    target = tmp_path / "task"
    shutil.copytree(FIXTURE, target)
    return target
