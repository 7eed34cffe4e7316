"""The execution tier of one task, in a process of its own (started by the language server, killed by a newer edit).

Reads one JSON request on stdin — ``files`` (the task's files), ``only`` (the file the task is found by),
``sources`` (open buffers: path → text), ``config`` and ``no_plugins`` — and writes the execution tier's findings
and the texts they were computed on as JSON to stdout.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main() -> int:
    from rapidlint.diagnostics import Tier
    from rapidlint.engine import Linter
    from rapidlint.source import SourceFile

    request = json.load(sys.stdin)
    linter = Linter(no_plugins=bool(request.get("no_plugins")), config=request.get("config"),
                    tiers={Tier.execution})
    sources = {Path(p): SourceFile.from_text(t, p) for p, t in request.get("sources", {}).items()}
    files = [Path(p) for p in request["files"]]
    report = linter.lint_discovered(linter.discover(files), sources=sources, only=request.get("only"))
    texts = {}
    for display, source in report.sources.items():
        p = Path(display)
        texts[str(p if p.is_absolute() else (Path.cwd() / p).resolve())] = source.text
    json.dump({"diagnostics": [d.to_json() for d in report.diagnostics if d.tier is Tier.execution],
               "texts": texts}, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
