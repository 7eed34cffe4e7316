"""Census of the real corpus: error findings by code, and how each repository's files were grouped into tasks.

Run:  python bench/corpus_census.py [CORPUS] [--json OUT] [--tasks]

CORPUS defaults to ``../shared/corpus/rapid`` beside the repository. Two passes, as a user would run them:

* the whole corpus in one ``rapidlint check CORPUS`` (every rule with its default selection): the error-severity
  findings by code, then each one with its place and message;
* each repository on its own (``rapidlint check CORPUS/<repo>``): which repositories were split into several
  programs and which had modules defining ``main`` kept together (RL006), with the tasks formed (``--tasks``
  lists every task's files).

``--json OUT`` writes both passes as one JSON document, so two versions can be compared.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def main(argv: list[str] | None = None) -> int:
    from rapidlint.engine import Linter

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("corpus", nargs="?", default=str(REPO.parent / "shared" / "corpus" / "rapid"))
    parser.add_argument("--json", dest="json_out")
    parser.add_argument("--tasks", action="store_true", help="list the files of every task of a split repository")
    args = parser.parse_args(argv)
    corpus = Path(args.corpus)
    if not corpus.is_dir():
        print(f"corpus not found: {corpus}", file=sys.stderr)
        return 2

    report = Linter(no_plugins=True).lint_paths([corpus])
    errors = [d for d in report.diagnostics if d.severity.value == "error"]
    by_code = Counter(d.code for d in errors)
    print(f"whole corpus: {len(report.files)} files, {len(report.tasks)} tasks, {len(errors)} error findings")
    for code, n in sorted(by_code.items()):
        print(f"  {code} {n}")
    for d in errors:
        rel = Path(d.location.path).resolve().relative_to(corpus.resolve()).as_posix()
        print(f"    {rel}:{d.location.line}: {d.code} {d.message}")

    repos = []
    for repo in sorted(p for p in corpus.iterdir() if p.is_dir()):
        rep = Linter(no_plugins=True).lint_paths([repo])
        notes = [d for d in rep.diagnostics if d.code == "RL006"]
        tasks = [(t.name, t.discovery, sorted(Path(f).resolve().relative_to(repo.resolve()).as_posix()
                                             for f in t.files)) for t in rep.tasks]
        repos.append({"repo": repo.name, "rl006": [(d.message, d.hint) for d in notes], "tasks": tasks})
    split = [r for r in repos if any(t[1] == "split" for t in r["tasks"])]
    together = [r for r in repos if any("use each other's names" in m + (h or "") for m, h in r["rl006"])]
    print(f"\nper repository: {len(repos)} repositories, {len(split)} split into several programs, "
          f"{len(together)} with modules defining main kept together by names")
    for r in repos:
        if not r["rl006"]:
            continue
        n_split = sum(1 for t in r["tasks"] if t[1] == "split")
        print(f"  {r['repo']}: {n_split} split task(s)")
        for message, hint in r["rl006"]:
            print(f"    RL006 {message[:400]}")
            print(f"      hint: {(hint or '')[:400]}")
        if args.tasks:
            for name, discovery, files in r["tasks"]:
                print(f"      [{discovery}] {name}: {', '.join(files)}")
    if args.json_out:
        Path(args.json_out).write_text(json.dumps({
            "errors": [{"code": d.code, "path": d.location.path, "line": d.location.line, "message": d.message}
                       for d in errors],
            "by_code": dict(by_code), "repos": repos}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
