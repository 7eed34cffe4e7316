"""The documentation promises nothing that does not exist: no release on a package index, no release tag."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DOCS = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]


def _tags() -> set[str]:
    import subprocess

    try:
        out = subprocess.run(["git", "tag"], cwd=REPO, capture_output=True, text=True, timeout=60, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    return set(out.stdout.split())


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.name)
def test_no_install_from_a_registry_and_no_missing_tag(doc):
    text = doc.read_text(encoding="utf-8")
    # `pip install rapidlint` (or rapidlint[exec]) without a `@ git+…` source asks a package index for a release
    registry = [m.group(0) for m in re.finditer(r"pip install [\"']?rapidlint(?:\[[a-z,]+\])?+[\"']?+(?!\s*@)", text)]
    assert not registry, f"{doc.name}: {registry}"
    tags = _tags()
    pinned = [t for t in re.findall(r"rev:\s*(v[0-9][^\s#]*)", text) if t not in tags]
    assert not pinned, f"{doc.name}: rev {pinned} is not a tag of this repository"
