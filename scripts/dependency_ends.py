"""Print pip constraints that pin every dependency of pyproject.toml at one end of its range.

    python scripts/dependency_ends.py floors   # name==floor for each `name>=floor` (core and every extra)
    python scripts/dependency_ends.py list     # the ranges as declared, one a line

Used by scripts/check-ends.sh. Only the standard library: it runs before anything is installed.
"""

from __future__ import annotations

import re
import sys
import tomllib
from pathlib import Path

_REQ = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*(\[[^\]]*\])?\s*(.*?)\s*(;.*)?$")


def requirements(pyproject: Path) -> list[str]:
    """Every requirement string of the project (core and extras), without the project's own extras."""
    project = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]
    name = project["name"].lower()
    found = list(project.get("dependencies", []))
    for group in project.get("optional-dependencies", {}).values():
        found += [r for r in group if _REQ.match(r).group(1).lower() != name]
    return found


def floors(reqs: list[str]) -> list[str]:
    """``name==floor`` for every requirement with a ``>=`` floor; a requirement without one is an error."""
    out: dict[str, str] = {}
    for text in reqs:
        m = _REQ.match(text)
        name, spec = m.group(1).lower(), m.group(3)
        floor = re.search(r">=\s*([0-9][^,\s]*)", spec)
        if floor is None:
            raise SystemExit(f"pyproject.toml: {text!r} has no floor (>=); every dependency needs one")
        previous = out.get(name)
        if previous is not None and previous != floor.group(1):
            raise SystemExit(f"pyproject.toml: {name} has two floors ({previous}, {floor.group(1)})")
        out[name] = floor.group(1)
    return [f"{name}=={version}" for name, version in sorted(out.items())]


def main(argv: list[str]) -> int:
    what = argv[1] if len(argv) > 1 else "floors"
    pyproject = Path(__file__).resolve().parent.parent / "pyproject.toml"
    reqs = requirements(pyproject)
    if what == "floors":
        print("\n".join(floors(reqs)))
    elif what == "list":
        print("\n".join(reqs))
    else:
        print(f"usage: {argv[0]} floors|list", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
