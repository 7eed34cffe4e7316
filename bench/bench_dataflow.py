"""What the data-flow analysis (rapidlint.semantic.dataflow) costs the semantic tier.

Run:  python bench/bench_dataflow.py [--repeats N] [--json FILE]

Rows, each the median of in-process (warm) runs of the semantic tier (``RL2`` selected; the structural tier's
parse is shared and included, as every semantic run needs it):

* the generated 2 000-line module (bench/gen_module.py) and the whole real corpus (../shared/corpus/rapid);
* for each: the semantic tier with every rule, the same without the rules that read the data-flow analysis
  (RL285, RL287, RL288, RL289 — the only readers, so the analysis does not run), the time spent inside the
  analysis during the first (``DataFlow.of`` is wrapped by this script), and its share of the tier — also as the
  difference of the two runs, which includes the four rules but carries the noise of two measurements.

The target is a share of at most 25 %. Figures are CPU time of this process (on a shared machine wall time
drifts with the load); runs of both selections alternate. Nothing here asserts a figure; bench/run.py prints the
same rows in its table. Run against a tree without the analysis, the analysis rows read 0.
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



def _analysis_clock():
    """Wrap DataFlow.of so that the CPU time spent inside the analysis is summed (None before this branch)."""
    try:
        from rapidlint.semantic import dataflow
    except ImportError:
        return None
    spent = [0.0]
    original = dataflow.DataFlow.of

    def timed(self, r, file):
        t0 = time.process_time()
        try:
            return original(self, r, file)
        finally:
            spent[0] += time.process_time() - t0

    dataflow.DataFlow.of = timed
    return spent


def measure(repeats: int) -> dict:
    with_flow, without = _linters()
    spent = _analysis_clock()
    text = gen_module.generate(1)
    jobs = {"module (2 000 lines)": lambda linter: linter.lint_source(text, "bench_module.mod")}
    if CORPUS.is_dir():
        jobs["real corpus"] = lambda linter: linter.lint_paths([CORPUS])
    out = {}
    for name, job in jobs.items():
        job(with_flow), job(without)  # warm-up: catalog, parse tables, bytecode
        a, b, inside = [], [], []
        for _ in range(repeats):
            for linter, samples in ((with_flow, a), (without, b)):
                before = spent[0] if spent else 0.0
                t0 = time.process_time()
                job(linter)
                samples.append(time.process_time() - t0)
                if linter is with_flow and spent is not None:
                    inside.append(spent[0] - before)
        full, rest = statistics.median(a), statistics.median(b)
        analysis = statistics.median(inside) if inside else 0.0
        out[name] = {"semantic tier": full, "without data-flow rules": rest, "analysis": analysis,
                     "share": analysis / full if full > 0 else 0.0,
                     "share by difference": (full - rest) / full if full > 0 else 0.0, "runs": repeats}
    return out


def rows(results: dict) -> list[tuple[str, str, str]]:
    """(section, label, figure) rows for bench/run.py's table."""
    out = []
    for name, r in results.items():
        section = f"data-flow analysis, {name}"
        out.append((section, "semantic tier (RL2), CPU, in-process (warm)", f"{r['semantic tier'] * 1000:.0f} ms"))
        out.append((section, "  without RL285/RL287/RL288/RL289", f"{r['without data-flow rules'] * 1000:.0f} ms"))
        out.append((section, "  inside the analysis (DataFlow.of)", f"{r['analysis'] * 1000:.0f} ms"))
        out.append((section, "  its share of the tier (target <= 25 %)", f"{r['share'] * 100:.1f} %"))
        out.append((section, "  share by difference of the two runs", f"{r['share by difference'] * 100:.1f} %"))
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
