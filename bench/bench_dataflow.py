"""What the data-flow analysis (rapidlint.semantic.dataflow) costs the semantic tier.

Run:  python bench/bench_dataflow.py [--repeats N] [--json FILE]

Rows, each the median of in-process (warm) runs of the semantic tier (``RL2`` selected; the structural tier's
parse is shared and included, as every semantic run needs it):

* the generated 2 000-line module (bench/gen_module.py) and the whole real corpus (../shared/corpus/rapid);
* for each: the semantic tier with every rule, the same without the rules that read the data-flow analysis
  (RL285, RL287, RL288, RL289 — they are the only readers, so the difference is the analysis plus those rules),
  and the share of the first that the difference is.

The target is a share of at most 25 %. Runs of both selections alternate, so both see the same drift of a shared
machine. Nothing here asserts a figure; bench/run.py prints the same rows in its table.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CORPUS = REPO.parent / "shared" / "corpus" / "rapid"
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "bench"))

import gen_module  # noqa: E402

# The rules that read the data-flow analysis (ignoring them means the analysis never runs).
FLOW_RULES = ["RL285", "RL287", "RL288", "RL289"]


def _linters():
    from rapidlint.config import Config
    from rapidlint.engine import Linter

    with_flow = Linter(config=Config(select=["RL2"]), no_plugins=True)
    known = set(with_flow.host.registry.by_code)
    ignore = [c for c in FLOW_RULES if c in known]  # before this branch only RL285 and RL287 exist
    without = Linter(config=Config(select=["RL2"], ignore=ignore), no_plugins=True)
    return with_flow, without



def measure(repeats: int) -> dict:
    with_flow, without = _linters()
    text = gen_module.generate(1)
    jobs = {"module (2 000 lines)": lambda linter: linter.lint_source(text, "bench_module.mod")}
    if CORPUS.is_dir():
        jobs["real corpus"] = lambda linter: linter.lint_paths([CORPUS])
    out = {}
    for name, job in jobs.items():
        job(with_flow), job(without)  # warm-up: catalog, parse tables, bytecode
        a, b = [], []
        for _ in range(repeats):
            for linter, samples in ((with_flow, a), (without, b)):
                t0 = time.perf_counter()
                job(linter)
                samples.append(time.perf_counter() - t0)
        full, rest = statistics.median(a), statistics.median(b)
        out[name] = {"semantic tier": full, "without data-flow rules": rest,
                     "share": (full - rest) / full if full > 0 else 0.0, "runs": repeats}
    return out


def rows(results: dict) -> list[tuple[str, str, str]]:
    """(section, label, figure) rows for bench/run.py's table."""
    out = []
    for name, r in results.items():
        section = f"data-flow analysis, {name}"
        out.append((section, "semantic tier (RL2), in-process (warm)", f"{r['semantic tier'] * 1000:.0f} ms"))
        out.append((section, "  without RL285/RL287/RL288/RL289", f"{r['without data-flow rules'] * 1000:.0f} ms"))
        out.append((section, "  share of the tier (target <= 25 %)", f"{r['share'] * 100:.1f} %"))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    results = measure(args.repeats)
    for section, label, figure in rows(results):
        print(f"{section:45s} {label:45s} {figure:>10s}")
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
