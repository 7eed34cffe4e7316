"""The bounds table: each limit case of tests/reliability/limit_cases.py at full size, in its own process.

Run:  python bench/limits.py [--only SUBSTRING] [--ci-size]

For every case it prints the outcome (the diagnostic codes, and whether the property held: no RL001, the
expected codes present), the time of the lint call (wall and CPU, after a warm-up lint in the same process so
parser tables and the catalog are loaded), and memory: the process's peak resident set (VmHWM) and how much of
it the case added over the warmed-up baseline. Each case runs in a fresh interpreter so peaks do not mix.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tests.reliability.limit_cases import EXEC_CASES, LIMIT_CASES  # noqa: E402

SEED_CELL = REPO / "fixtures" / "cells" / "seed_pick_place.yaml"
CASES = {c.name: c for c in (*LIMIT_CASES, *EXEC_CASES)}


# ------------------------------------------------------------- issue #14 cases that are not one lint call


def _glob_bomb():
    from rapidlint.config import glob_match

    return "matched" if glob_match("*a" * 25 + "*b", "a" * 30) else "no match"


def _cell_error(text: str) -> str:
    from rapidlint.cell import CellError, parse_cell

    try:
        parse_cell(text, "cell.yaml")
    except CellError as exc:
        return "refused: " + str(exc)[:70]
    return "accepted"


def _seed_text() -> str:
    return SEED_CELL.read_text(encoding="utf-8")


def _string_alias_bomb():
    return _cell_error("a: &x " + "y" * 1_000_000 + "\nb: [" + ", ".join(["*x"] * 3000) + "]\n")


def _deep_yaml():
    return _cell_error("robot: " + "[" * 20_000 + "]" * 20_000 + "\n")


def _deep_toml():
    import tempfile

    from rapidlint.config import load_config
    from rapidlint.errors import ConfigError

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "rapidlint.toml"
        path.write_text("select = " + "[" * 20_000 + "]" * 20_000 + "\n")
        try:
            load_config(path)
        except ConfigError as exc:
            return "refused: " + str(exc).split(": ", 1)[1][:60]
    return "accepted"


def _scene_20000():
    boxes = "".join(f"  - name: b{i}\n    role: obstacle\n    size: [10, 10, 10]\n    pose: {{pos: [{i}, 3000, 0]}}\n"
                    for i in range(20_000))
    return _cell_error(_seed_text().replace("scene:\n", "scene:\n" + boxes, 1))


def _mcp_root():
    import shutil
    import tempfile

    root = Path(tempfile.mkdtemp(prefix="rapidlint-limits-"))
    (root / "cells").mkdir()
    (root / "cfg").mkdir()
    shutil.copy(SEED_CELL, root / "cells" / "seed.yaml")
    shutil.copy(REPO / "fixtures" / "cfg" / "MOC.cfg", root / "cfg" / "MOC.cfg")
    return root


def _mcp_other_call_latency():
    """validate_rapid answered while a 10 s simulate_rapid runs (one global lock made it wait for the whole run)."""
    import threading

    import anyio

    from rapidlint.mcp_server import RapidlintTools, _CallRunner

    tools = RapidlintTools(_mcp_root(), no_plugins=True)
    runner = _CallRunner()
    slow = ("MODULE m\n  VAR num n;\n  PROC main()\n    WHILE TRUE DO\n      n := n + 1;\n    ENDWHILE\n"
            "  ENDPROC\nENDMODULE\n")
    started = threading.Event()
    out = {}

    def slow_call():
        started.set()
        for _ in range(30):
            tools.simulate_rapid(cell="cells/seed.yaml", source=slow)

    async def main():
        async with anyio.create_task_group() as tg:
            scope = anyio.CancelScope()

            async def run_slow():
                with scope:
                    await runner.run(slow_call, {})
            tg.start_soon(run_slow)
            while not started.is_set():
                await anyio.sleep(0.01)
            t0 = time.perf_counter()
            await runner.run(tools.validate_rapid, {"source": "MODULE q\n  PROC main()\n  ENDPROC\nENDMODULE\n"})
            out["latency"] = time.perf_counter() - t0
            scope.cancel()
    anyio.run(main)
    return f"answered in {out['latency']:.2f} s"


def _mcp_memory_1000_calls():
    import tracemalloc

    from rapidlint.mcp_server import RapidlintTools

    tools = RapidlintTools(_mcp_root(), no_plugins=True)
    q = "MODULE q\n  PROC main()\n    reg1 := 1;\n  ENDPROC\nENDMODULE\n"
    for _ in range(50):
        tools.validate_rapid(source=q)
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    for _ in range(1000):
        tools.validate_rapid(source=q)
    grown = tracemalloc.get_traced_memory()[0] - before
    return f"{grown / 1000:.0f} kB grown ({grown / 1e6:.2f} kB per call)"


#: name -> (function returning the outcome, CPU seconds bound, MB bound, expected words in the outcome)
EXTRA_CASES = {
    "glob '*a'x25+'*b' on a 30-char name": (_glob_bomb, 0.1, 10, "no match"),
    "YAML string alias bomb (1 MB x 3 000)": (_string_alias_bomb, 2, 100, "refused"),
    "YAML nested 20 000 deep": (_deep_yaml, 1, 50, "refused"),
    "TOML nested 20 000 deep": (_deep_toml, 1, 50, "refused"),
    "cell with a 20 000-box scene": (_scene_20000, 2, 100, "refused"),
    "MCP: other call during a long simulate": (_mcp_other_call_latency, 30, 300, "answered"),
    "MCP: memory over 1 000 validate calls": (_mcp_memory_1000_calls, 120, 100, "kB grown"),
}


def extra_child(name: str) -> None:
    fn, bound_s, bound_mb, expect = EXTRA_CASES[name]
    import rapidlint.cell  # noqa: F401 - imports are not the case's work
    import rapidlint.config  # noqa: F401

    base = _rss_kb("VmRSS")
    c0, w0 = time.process_time(), time.perf_counter()
    outcome = fn()
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    added_mb = (_rss_kb("VmHWM") - base) / 1024
    ok = expect in outcome and (name.startswith("MCP: other") or cpu <= bound_s) and added_mb <= bound_mb
    if name.startswith("MCP: other"):  # the bound is on the other call's latency, not the whole case
        ok = ok and float(outcome.split()[2]) <= 2.0
    print(json.dumps({"name": name, "outcome": outcome, "wall": wall, "cpu": cpu, "peak_kb": _rss_kb("VmHWM"),
                      "base_kb": base, "ok": ok, "bound": f"{bound_s:g} s, {bound_mb:g} MB"}))


def _rss_kb(field: str) -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    return 0


def child(name: str, ci_size: bool) -> None:
    from rapidlint.engine import Linter

    case = CASES[name]
    inputs = None
    if case.needs_cell:
        from rapidlint.cell import load_cell

        inputs = {"cell": load_cell(SEED_CELL)}
    linter = Linter(no_plugins=True, inputs=inputs)
    linter.lint_source("MODULE w\n  PROC main()\n    reg1 := 1;\n  ENDPROC\nENDMODULE\n", "warm.mod")
    size = case.ci_size if ci_size else case.full_size
    text = case.build(size)
    base = _rss_kb("VmRSS")
    c0, w0 = time.process_time(), time.perf_counter()
    report = linter.lint_source(text, "limit.mod")
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    counts = report.counts_by_code()
    ok = "RL001" not in counts and not report.errors and all(c in counts for c in case.expect_codes)
    if case.max_per_code is not None and counts:
        ok = ok and max(counts.values()) <= case.max_per_code
    added_mb = (_rss_kb("VmHWM") - base) / 1024
    if case.bound_s is not None and not ci_size:  # the stated bound (issue #14 cases), in CPU seconds
        ok = ok and cpu <= case.bound_s and added_mb <= (case.bound_mb or float("inf"))
    print(json.dumps({"name": name, "size": size, "bytes": len(text.encode("utf-8", "surrogateescape")),
                      "wall": wall, "cpu": cpu, "peak_kb": _rss_kb("VmHWM"), "base_kb": base, "counts": counts,
                      "ok": ok}))


def main() -> int:
    if len(sys.argv) > 2 and sys.argv[1] == "--child":
        child(sys.argv[2], "--ci-size" in sys.argv[3:])
        return 0
    if len(sys.argv) > 2 and sys.argv[1] == "--extra-child":
        extra_child(sys.argv[2])
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", help="run only the cases whose name contains this")
    ap.add_argument("--ci-size", action="store_true", help="use the test suite's sizes instead of the full ones")
    ap.add_argument("--bounded", action="store_true",
                    help="only the cases with a stated bound (issue #14, section 2) and the non-lint cases")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per case before it counts as a hang")
    args = ap.parse_args()
    env = {**os.environ, "RAPIDLINT_NO_PLUGINS": "1"}
    rows = []
    for name, case in CASES.items():
        if args.only and args.only.lower() not in name.lower():
            continue
        if args.bounded and case.bound_s is None:
            continue
        cmd = [sys.executable, str(Path(__file__).resolve()), "--child", name] + (["--ci-size"] if args.ci_size else [])
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout, env=env)
        except subprocess.TimeoutExpired:
            rows.append((name, case, None, f"HANG (> {args.timeout:.0f} s)"))
            print(f"{name}: hang", flush=True)
            continue
        line = next((x for x in reversed(proc.stdout.splitlines()) if x.startswith("{")), None)
        if line is None:
            rows.append((name, case, None, f"crashed (exit {proc.returncode}): {proc.stderr.strip()[-200:]}"))
            continue
        data = json.loads(line)
        rows.append((name, case, data, ""))
        print(f"{name}: {data['wall']:.2f} s", flush=True)
    extra_rows = []
    for name in EXTRA_CASES:
        if args.only and args.only.lower() not in name.lower():
            continue
        cmd = [sys.executable, str(Path(__file__).resolve()), "--extra-child", name]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout, env=env)
        except subprocess.TimeoutExpired:
            extra_rows.append((name, None, f"HANG (> {args.timeout:.0f} s)"))
            continue
        line = next((x for x in reversed(proc.stdout.splitlines()) if x.startswith("{")), None)
        extra_rows.append((name, json.loads(line) if line else None,
                           "" if line else f"crashed (exit {proc.returncode}): {proc.stderr.strip()[-200:]}"))
        print(f"{name}: done", flush=True)
    print()
    head = f"{'input':<36} {'size':>16} {'outcome':<34} {'wall':>8} {'cpu':>8} {'peak RSS':>9} {'added':>8}"
    print(head)
    print("-" * len(head))
    for name, case, data, problem in rows:
        if data is None:
            print(f"{name:<36} {'':>16} {problem}")
            continue
        size = f"{data['size']:,} {case.size_label}".strip() if case.size_label else "-"
        shown = {k: v for k, v in data["counts"].items() if k != "RL002"}
        codes = ", ".join(f"{k}×{v}" if v > 1 else k for k, v in shown.items()) or "clean"
        outcome = ("ok: " if data["ok"] else "FAILED: ") + codes
        bound = f"  (bound {case.bound_s:g} s CPU, {case.bound_mb:g} MB)" if case.bound_s is not None else ""
        print(f"{name:<36} {size:>16} {outcome[:34]:<34} {data['wall']:>7.2f}s {data['cpu']:>7.2f}s "
              f"{data['peak_kb'] / 1024:>7.0f}MB {(data['peak_kb'] - data['base_kb']) / 1024:>6.0f}MB{bound}")
    if extra_rows:
        print()
        head = f"{'input':<42} {'outcome':<58} {'bound':>14} {'wall':>8} {'cpu':>8} {'added':>8}"
        print(head)
        print("-" * len(head))
        for name, data, problem in extra_rows:
            if data is None:
                print(f"{name:<42} {problem}")
                continue
            outcome = ("ok: " if data["ok"] else "FAILED: ") + data["outcome"]
            print(f"{name:<42} {outcome[:58]:<58} {data['bound']:>14} {data['wall']:>7.2f}s {data['cpu']:>7.2f}s "
                  f"{(data['peak_kb'] - data['base_kb']) / 1024:>6.0f}MB")
    return 0 if all(d is not None and d["ok"] for _, _, d, _ in rows) and all(
        d is not None and d["ok"] for _, d, _ in extra_rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
