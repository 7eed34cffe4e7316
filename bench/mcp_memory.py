"""The MCP server's memory over many generated tool calls, over stdio, as an agent drives it.

Run:  python bench/mcp_memory.py [--calls N] [--seed S]

It builds the fuzz run's server root (bench/fuzz_long.py: a program, a .pgf, a FIFO, a link out, the seed cell, a
secret outside), generates tool calls with the fuzz run's strategy (paths, inline configurations and cells; a
fixed seed, so runs compare), starts ``python -m rapidlint.mcp_server --root ROOT`` and sends the calls one after
the other through the official client, reading the server's resident set (VmRSS) from /proc every 1 000 calls.
It prints the samples and the growth per call after the first 1 000 (start-up and warm caches excluded).

Why a benchmark and not a test: a test counts objects (tests/security/test_mcp_concurrency.py); what a user sees
is the process's memory, which depends on the allocator and takes minutes to measure.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "bench"))


def generated_calls(n: int, seed: int) -> list[tuple]:
    from hypothesis import HealthCheck, Phase, given, seed as hyp_seed, settings

    import fuzz_long

    cases: list[tuple] = []

    @hyp_seed(seed)
    @settings(max_examples=n, deadline=None, database=None, suppress_health_check=list(HealthCheck),
              phases=[Phase.generate])
    @given(fuzz_long.mcp_calls())
    def collect(case):
        cases.append(case)

    collect()
    return cases


def tool_arguments(cases: list[tuple]) -> tuple[Path, list[tuple[str, dict]]]:
    """The server root and each case as (tool, arguments), built exactly as the fuzz run builds them."""
    import fuzz_long

    world = fuzz_long._McpWorld()
    world._make()
    root = world.tools.root
    calls: list[tuple[str, dict]] = []

    class Recorder:
        def __getattr__(self, tool):
            def record(**arguments):
                calls.append((tool, {k: v for k, v in arguments.items() if v is not None}))
                raise _Recorded()
            return record

    world.tools = Recorder()
    for case in cases:
        try:
            world.call(*case)
        except _Recorded:
            pass
    return root, calls


class _Recorded(Exception):
    pass


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def server_pid(root: Path) -> int | None:
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            cmd = Path(f"/proc/{entry}/cmdline").read_bytes()
        except OSError:
            continue
        if b"rapidlint.mcp_server" in cmd and str(root).encode() in cmd:
            return int(entry)
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=10_000)
    ap.add_argument("--distinct", type=int, default=6_000, help="distinct generated calls (repeated to --calls)")
    ap.add_argument("--seed", type=int, default=14)
    args = ap.parse_args()

    import anyio
    from mcp import Client, StdioServerParameters

    root, calls = tool_arguments(generated_calls(args.distinct, args.seed))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(REPO), os.environ.get("PYTHONPATH")]))}
    params = StdioServerParameters(command=sys.executable, args=["-m", "rapidlint.mcp_server", "--root", str(root)],
                                   env=env, cwd=str(root))
    samples: list[tuple[int, float]] = []
    errors = 0

    async def drive():
        nonlocal errors
        async with Client(params) as client:
            pid = server_pid(root)
            start = time.monotonic()
            for i in range(args.calls):
                tool, arguments = calls[i % len(calls)]
                try:
                    with anyio.fail_after(150):
                        await client.call_tool(tool, arguments)
                except Exception:  # noqa: BLE001 - a transport failure is counted, the run goes on
                    errors += 1
                if (i + 1) % 1000 == 0 and pid is not None:
                    samples.append((i + 1, rss_mb(pid)))
                    print(f"{i + 1:>7} calls  server RSS {samples[-1][1]:7.1f} MB  "
                          f"{time.monotonic() - start:6.0f} s", flush=True)

    anyio.run(drive)
    if len(samples) >= 2:
        (n0, r0), (n1, r1) = samples[0], samples[-1]
        print(f"growth after the first {n0} calls: {r1 - r0:+.1f} MB over {n1 - n0} calls "
              f"({(r1 - r0) * 1024 / (n1 - n0):.2f} kB per call); transport errors {errors}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
