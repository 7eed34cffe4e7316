"""The long fuzz run: the reliability properties with a large, randomised budget; prints inputs run and failures.

Run:  python bench/fuzz_long.py [--minutes M] [--engine auto|hypothesis|atheris] [--atheris-share F]

Two engines, one property (tests/reliability/harness.py: no escaped exception, no RL001, no NaN, within the hang
bound, the same JSON on a second run):

* hypothesis — the structured generators of tests/reliability: grammar-built programs (clean and with misplaced
  tokens), mutations of the fixtures and of every RAPID file of ../shared/corpus/rapid (no size cap here), and
  random motion programs in random cells for the execution tier. Unlike the CI run it is not derandomised: every
  run explores new inputs. A property is run in rounds; a failure ends its round (after hypothesis shrinks it),
  is recorded, and the next round starts.
* atheris — coverage-guided byte fuzzing of the whole linter (``lint_source`` on raw bytes), seeded with the same
  files, when atheris is installed (``pip install atheris`` into the venv; it is not a project dependency). It
  runs in a child process because libFuzzer ends the process when its time is up.

Failures are written to bench/out/fuzz_failures/ (git-ignored), one file per distinct failure, with the input.
"""

from __future__ import annotations

import argparse
import gc
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
OUT = REPO / "bench" / "out" / "fuzz_failures"


# ------------------------------------------------------------------------------------------------ failures


class Failures:
    """Distinct failures (by kind and first line of the message), each saved once with its input."""

    def __init__(self) -> None:
        self.seen: dict[str, int] = {}

    def record(self, prop: str, exc: BaseException, data: bytes | str | None) -> bool:
        first = (str(exc).strip().splitlines() or [""])[0][:200]
        key = f"{prop}|{type(exc).__name__}|{first}"
        if key in self.seen:
            self.seen[key] += 1
            return False
        self.seen[key] = 1
        OUT.mkdir(parents=True, exist_ok=True)
        digest = hashlib.sha1(key.encode()).hexdigest()[:10]
        body = data if isinstance(data, bytes) else (data or "").encode("utf-8", "surrogateescape")
        (OUT / f"{prop}-{digest}.txt").write_bytes(
            f"property: {prop}\nfailure: {type(exc).__name__}: {first}\n\n".encode()
            + "".join(traceback.format_exception(exc)).encode() + b"\n---- input ----\n" + body)
        return True


# ----------------------------------------------------------------------------------------- hypothesis engine


def _hypothesis_properties(seeds):
    from hypothesis import strategies as st

    from tests.reliability.harness import check_input, non_finite_numbers
    from tests.reliability.mutations import mutated_files
    from tests.reliability.strategies import cells_with_programs, programs

    def grammatical(text):
        from rapidlint.source import SourceFile
        from rapidlint.syntax import parse

        result = parse(SourceFile.from_text(text, "gen.mod"))
        if result.problems:
            raise AssertionError(f"grammatical program with a syntax problem: {result.problems[0].message}")
        check_input(text, "gen.mod")
        return text

    def misplaced(text):
        check_input(text, "gen.mod")
        return text

    def mutated(case):
        seed, data, _ = case
        check_input(data, "mutant" + Path(seed).suffix.lower())
        return data

    def execution(case):
        from rapidlint.cell import CellError, cell_from_data

        data, text = case
        try:
            cell = cell_from_data(data, "fuzz_cell.yaml")
        except CellError:
            return text
        check_input(text, "fuzz.mod", inputs={"cell": cell})
        trace = _trace(text, cell)
        bad = non_finite_numbers(trace)
        if bad:
            raise AssertionError(f"non-finite numbers in the trace: {bad[:5]}")
        return text

    def mutated_exec(case):
        seed, data, _ = case
        check_input(data, "mutant" + Path(seed).suffix.lower(), linter=_exec_linter())
        return data

    mcp = _McpWorld()

    def mcp_call(case):
        mcp.call(*case)
        return repr(case)

    props = [
        ("grammar-programs", programs(grammatical=True), grammatical),
        ("misplaced-tokens", programs(grammatical=False), misplaced),
        ("mutated-files", mutated_files(seeds), mutated),
        ("mutated-files-exec", mutated_files(seeds), mutated_exec),
        ("mcp-tool-calls", mcp_calls(), mcp_call),
    ]
    try:
        import rapidlint.execution.interpreter  # noqa: F401

        props.append(("execution-tier", cells_with_programs(), execution))
    except ImportError as exc:
        print(f"execution tier not importable ({exc}); its property is skipped")
    return props, st


_CATALOG = None
_CELL = None
#: issue #14's criteria: an input taking longer than this, or the process passing RSS_LIMIT_KB, is a failure. The
#: time is the process's CPU time (on a shared 2-core machine at load 13 wall time says little); libFuzzer's own
#: wall-clock timeout (WALL_BACKSTOP_S) catches an input that blocks without using CPU.
HANG_S = 10.0
WALL_BACKSTOP_S = 60
RSS_LIMIT_KB = 1024 * 1024


def _seed_cell():
    global _CELL
    if _CELL is None:
        from rapidlint.cell import load_cell

        _CELL = load_cell(REPO / "fixtures" / "cells" / "seed_pick_place.yaml")
    return _CELL


_EXEC_LINTER = None


def _exec_linter():
    """One linter with the seed cell, reused (as an editor integration would): the execution tier on."""
    global _EXEC_LINTER
    if _EXEC_LINTER is None:
        from rapidlint.engine import Linter

        _EXEC_LINTER = Linter(no_plugins=True, inputs={"cell": _seed_cell()})
    return _EXEC_LINTER


def _reset_peak_rss() -> bool:
    """Reset the kernel's peak-RSS mark of this process (Linux: ``/proc/self/clear_refs``), so that the next
    :func:`_peak_rss_kb` is the peak of one input alone; False where that is not possible."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def _peak_rss_kb() -> int:
    """The process's peak RSS since the last reset (``VmHWM``), else since it started (``ru_maxrss``)."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def _start_input() -> float:
    _reset_peak_rss()
    return time.process_time()


def _bounded(start: float) -> None:
    """Raise when the input just run took more than HANG_S of CPU or the process's RSS peaked over 1 GB while it
    ran. The failure's first line names only the kind (the figures follow), so that every input over a bound is
    one distinct failure, not one per figure."""
    took = time.process_time() - start
    if took > HANG_S:
        raise AssertionError(f"hang: one input took more than {HANG_S:g} s of CPU\n{took:.1f} s")
    rss = _peak_rss_kb()
    if rss > RSS_LIMIT_KB:
        raise AssertionError(f"memory: the process's RSS peaked over 1 GB\npeak {rss // 1024} MB")


# Made at run time: hypothesis draws string constants it finds in the code under test, so a secret written here
# came back as a generated path, and the tool's "no such file" answer echoing it looked like a leak.
SECRET = "fuzz-" + os.urandom(8).hex()
#: Paths an attacker would try, inside and outside the root (the root and the outside directory are made below).
PATHS = ["prog/x.mod", "prog", ".", "prog/link.mod", "prog/pipe.mod", "prog/p.pgf", "../outside/secret.mod",
         "{outside}/secret.mod", "{outside}/*", "/etc/passwd", "/etc/hostname", "/dev/zero", "/proc/self/environ",
         "~/.netrc", "~", "prog/../../outside/secret.mod", "prog/x\x00.mod", "a" * 5000, "cells/seed.yaml",
         "cfg/MOC.cfg", "**/*.mod", "prog/*.mod", "[z-a]", "*a" * 25 + "*b", ""]


def mcp_calls():
    """(tool, arguments) with generated paths, inline configurations and cells."""
    from hypothesis import strategies as st

    path = st.one_of(st.sampled_from(PATHS), st.text(max_size=40))
    paths = st.lists(path, min_size=1, max_size=3)
    toml_list = paths.map(lambda ps: "[" + ", ".join('"' + p.replace("\\", "\\\\").replace('"', '\\"')
                                                      .replace("\x00", "\\u0000") + '"' for p in ps) + "]")
    config = st.one_of(
        toml_list.map(lambda ps: f"[tasks.t]\nfiles = {ps}\n"),
        toml_list.map(lambda ps: f"exclude = {ps}\n"),
        st.tuples(path, toml_list).map(lambda t: f'per-file-ignores = {{ "{t[0][:60]}" = ["RL1"] }}\n'),
        st.sampled_from(["cell = \"/etc/passwd\"\n", "io = \"{outside}/secret.mod\"\n", "spec = \"~/.netrc\"\n",
                         "a = " + "[" * 5000 + "]" * 5000 + "\n", "select = [\"RL1\"]\n"]),
        st.text(max_size=200),
    )
    cell_key = st.sampled_from(["model", "moc_cfg", "model_file"])
    cell = st.one_of(
        st.tuples(cell_key, path).map(lambda t: ("cell-ref",) + t),
        st.sampled_from([("cell-text", "robot: &a [" + "*a, " * 10 + "]\n"),
                         ("cell-text", "a: &x " + "y" * 100_000 + "\nb: [" + ", ".join(["*x"] * 300) + "]\n"),
                         ("cell-text", "robot: " + "[" * 20_000 + "]" * 20_000 + "\n"),
                         ("cell-text", "robot:\n  model: " + "9" * 5000 + "\n"),
                         ("cell-text", "robot:\n  model: a\x00b\n")]),
        st.text(max_size=300).map(lambda t: ("cell-text", t)),
    )
    program = st.sampled_from([None, "MODULE m\n  PROC main()\n    reg1 := 1;\n  ENDPROC\nENDMODULE\n"])
    return st.tuples(st.sampled_from(["validate_rapid", "build_correction_prompt", "simulate_rapid"]),
                     st.one_of(st.none(), path), st.one_of(st.none(), config), st.one_of(st.none(), cell), program)


class _McpWorld:
    """A server root with a program, a .pgf, a FIFO, a link out, the seed cell — and a secret outside it."""

    def __init__(self) -> None:
        self.tools = None

    def _make(self):
        import shutil

        from rapidlint.mcp_server import RapidlintTools

        base = Path(tempfile.mkdtemp(prefix="rapidlint-mcp-fuzz-"))
        root, outside = base / "root", base / "outside"
        (root / "prog").mkdir(parents=True)
        (root / "cells").mkdir()
        (root / "cfg").mkdir()
        outside.mkdir()
        (outside / "secret.mod").write_text(f"{SECRET} := 1;\nMODULE s\nENDMODULE\n")
        (root / "prog" / "x.mod").write_text("MODULE x\n  PROC main()\n    reg1 := 1;\n  ENDPROC\nENDMODULE\n")
        (root / "prog" / "p.pgf").write_text(f"<Program><Module>x.mod</Module><Module>{outside}/secret.mod</Module>"
                                             "<Module>../../outside/secret.mod</Module></Program>")
        os.mkfifo(root / "prog" / "pipe.mod")
        (root / "prog" / "link.mod").symlink_to(outside / "secret.mod")
        shutil.copy(REPO / "fixtures" / "cells" / "seed_pick_place.yaml", root / "cells" / "seed.yaml")
        shutil.copy(REPO / "fixtures" / "cfg" / "MOC.cfg", root / "cfg" / "MOC.cfg")
        self.outside = outside
        self.cell_text = (root / "cells" / "seed.yaml").read_text()
        self.tools = RapidlintTools(root, no_plugins=True)

    def call(self, tool, path, config, cell, program) -> None:
        import re

        from rapidlint.mcp_server import ToolInputError

        if self.tools is None:
            self._make()
        fill = lambda v: v.replace("{outside}", str(self.outside)) if isinstance(v, str) else v  # noqa: E731
        args = {"config": fill(config)}
        if program is not None or path is None:
            args["source"] = program or ""
        else:
            args["path"] = fill(path)
        if cell is not None:
            if cell[0] == "cell-ref":
                key, value = cell[1], fill(cell[2]).replace("\n", " ")
                text = re.sub(rf"(?m)^(\s*){key}:.*$", lambda m: f"{m.group(1)}{key}: '{value}'", self.cell_text,
                              count=1)
                if key not in self.cell_text:
                    text = self.cell_text.replace("robot:\n", f"robot:\n  {key}: '{value}'\n", 1)
                args["cell"] = text
            else:
                args["cell"] = cell[1]
        elif tool == "simulate_rapid":
            args["cell"] = "cells/seed.yaml"
        try:
            out = getattr(self.tools, tool)(**args).model_dump_json()
        except ToolInputError as exc:
            out = str(exc)
            if "internal error" in out:
                raise AssertionError(f"internal error from {tool}: {out[:500]}") from None
        if SECRET in out:
            raise AssertionError(f"{tool} leaked the secret outside the root: {args!r}")


def _trace(text, cell):
    global _CATALOG
    from rapidlint.context import ParsedFile
    from rapidlint.execution.interpreter import simulate_files
    from rapidlint.source import SourceFile
    from rapidlint.syntax import parse

    if _CATALOG is None:
        from rapidlint.catalog import load_catalog

        _CATALOG = load_catalog()
    source = SourceFile.from_text(text, "fuzz.mod")
    result = parse(source)
    return simulate_files([ParsedFile("fuzz.mod", source, result.program, result.problems)], cell,
                          catalog=_CATALOG, step_budget=20_000)


def _counting(body, state):
    """The property body, counting inputs, remembering the last one (hypothesis replays the minimal failing
    example last) and holding each to issue #14's bounds (:func:`_bounded`)."""
    def counted(value):
        state["count"] += 1
        state["input"] = value
        start = _start_input()
        body(value)
        _bounded(start)

    return counted


def run_hypothesis(seconds: float, failures: Failures, only: str | None = None) -> list[tuple[str, int, int]]:
    from hypothesis import HealthCheck, Phase, given, settings

    from tests.reliability.mutations import seed_files

    seeds = seed_files(max_bytes=None)
    props, _ = _hypothesis_properties(seeds)
    if only:
        props = [p for p in props if only in p[0]]
    rows = []
    share = seconds / len(props)
    for name, strategy, body in props:
        found = 0
        state: dict[str, object] = {"count": 0, "input": None}
        deadline = time.monotonic() + share
        test = settings(max_examples=50, deadline=None, database=None, derandomize=False,
                        suppress_health_check=list(HealthCheck),
                        phases=[Phase.generate, Phase.shrink])(given(strategy)(_counting(body, state)))
        while time.monotonic() < deadline:
            try:
                test()
            except Exception as exc:  # noqa: BLE001 - every failure is recorded, then the next round starts
                value = state["input"]  # the last input run: after shrinking, the minimal failing one
                data = value[1] if isinstance(value, tuple) else value
                if failures.record(name, exc, data if isinstance(data, (bytes, str)) else repr(value)):
                    found += 1
                del exc
                # Shrinking kept every failing example's exception, traceback and frames (the reports in them):
                # the fuzzer's own garbage, hundreds of MB; collect it now rather than count it against the next
                # inputs' memory bound.
                gc.collect()
        count = state["count"]
        rows.append((f"hypothesis: {name}", count, found))
        print(f"  {name}: {count} inputs, {found} distinct failures", flush=True)
    return rows


# -------------------------------------------------------------------------------------------- atheris engine


def atheris_available() -> bool:
    try:
        import atheris  # noqa: F401
    except ImportError:
        return False
    return True


def run_atheris_child(seconds: float, exec_tier: bool = False) -> tuple[int, int]:
    """Run the atheris child process; returns (inputs, distinct failures) from its last JSON line. With
    ``exec_tier`` every input is linted with the seed cell, so the interpreter runs the mutated programs."""
    from tests.reliability.mutations import seed_files

    with tempfile.TemporaryDirectory(prefix="rapidlint-fuzz-") as corpus:
        for i, seed in enumerate(seed_files(max_bytes=65_536)):
            (Path(corpus) / f"seed{i:04d}{seed.suffix.lower()}").write_bytes(seed.read_bytes())
        stats = Path(corpus) / "stats.json"
        # issue #14's bounds: an input over 10 s or a process over 1 GB is a failure (libFuzzer stops on it)
        cmd = [sys.executable, str(Path(__file__).resolve()), "--atheris-child", f"-max_total_time={int(seconds)}",
               "-max_len=65536", f"-rss_limit_mb={RSS_LIMIT_KB // 1024}", f"-timeout={WALL_BACKSTOP_S}", corpus]
        env = {**os.environ, "RAPIDLINT_FUZZ_STATS": str(stats), "RAPIDLINT_FUZZ_EXEC": "1" if exec_tier else ""}
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=seconds + 600, env=env)
        # libFuzzer ends the process itself (no atexit), so the child keeps its counts in a file.
        if not stats.is_file():
            tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-15:])
            raise RuntimeError(f"the atheris child ran no input (exit {proc.returncode}):\n{tail}")
        summary = json.loads(stats.read_text())
        if proc.returncode not in (0,) and "Done " not in proc.stderr:  # libFuzzer stopped on a crash/timeout/OOM
            tail = "\n".join(proc.stderr.splitlines()[-12:])
            print(f"atheris child stopped early (exit {proc.returncode}):\n{tail}", flush=True)
            summary["failures"] += 1
    return summary["inputs"], summary["failures"]


def _atheris_child_main(argv: list[str]) -> None:
    import atheris

    with atheris.instrument_imports(include=["rapidlint"]):
        import rapidlint.engine  # noqa: F401
        import rapidlint.rules.semantic  # noqa: F401
        import rapidlint.rules.structural  # noqa: F401
        import rapidlint.syntax  # noqa: F401

    from tests.reliability.harness import check_input

    failures = Failures()
    stats = {"inputs": 0, "failures": 0}
    stats_file = Path(os.environ["RAPIDLINT_FUZZ_STATS"])
    linter = _exec_linter() if os.environ.get("RAPIDLINT_FUZZ_EXEC") else None

    def one_input(data: bytes) -> None:
        stats["inputs"] += 1
        try:
            start = _start_input()
            check_input(data, "fuzz.mod", linter=linter)
            _bounded(start)
        except Exception as exc:  # noqa: BLE001 - recorded and counted; fuzzing goes on
            if failures.record("atheris-bytes", exc, data):
                stats["failures"] += 1
        stats_file.write_text(json.dumps(stats))

    atheris.Setup([sys.argv[0], *argv], one_input)
    atheris.Fuzz()


# ------------------------------------------------------------------------------------------------------ main


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "--atheris-child":
        _atheris_child_main(sys.argv[2:])
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=5.0, help="total fuzzing time (default 5)")
    ap.add_argument("--engine", choices=("auto", "hypothesis", "atheris"), default="auto",
                    help="auto: hypothesis, then atheris if installed")
    ap.add_argument("--atheris-share", type=float, default=0.4,
                    help="fraction of the time given to atheris in auto mode (default 0.4)")
    ap.add_argument("--property", help="hypothesis: run only the properties whose name contains this")
    ap.add_argument("--atheris-exec", action="store_true",
                    help="atheris lints every input with the seed cell (the execution tier runs the mutants)")
    args = ap.parse_args()
    os.environ.setdefault("RAPIDLINT_NO_PLUGINS", "1")
    total = args.minutes * 60
    use_atheris = args.engine == "atheris" or (args.engine == "auto" and atheris_available())
    if args.engine == "atheris" and not atheris_available():
        print("atheris is not installed (pip install atheris into the venv)", file=sys.stderr)
        return 2
    hyp_seconds = 0.0 if args.engine == "atheris" else (total * (1 - args.atheris_share) if use_atheris else total)
    failures = Failures()
    rows: list[tuple[str, int, int]] = []
    start = time.monotonic()
    if hyp_seconds > 0:
        print(f"hypothesis: {hyp_seconds:.0f} s over the structured properties", flush=True)
        rows += run_hypothesis(hyp_seconds, failures, args.property)
    if use_atheris:
        seconds = max(10.0, total - (time.monotonic() - start))
        print(f"atheris: {seconds:.0f} s of coverage-guided byte fuzzing", flush=True)
        inputs, found = run_atheris_child(seconds, exec_tier=args.atheris_exec)
        rows.append(("atheris: raw bytes" + (" + execution tier" if args.atheris_exec else ""), inputs, found))
    elapsed = time.monotonic() - start
    width = max(len(r[0]) for r in rows)
    print(f"\n{'engine: property'.ljust(width)}  {'inputs':>9}  {'failures':>8}")
    for name, inputs, found in rows:
        print(f"{name.ljust(width)}  {inputs:>9}  {found:>8}")
    total_inputs = sum(r[1] for r in rows)
    total_failures = sum(r[2] for r in rows)
    print(f"{'total'.ljust(width)}  {total_inputs:>9}  {total_failures:>8}   ({elapsed / 60:.1f} min)")
    if total_failures:
        print(f"failures written to {OUT.relative_to(REPO)}/")
    return 1 if total_failures else 0


if __name__ == "__main__":
    raise SystemExit(main())
