"""The language server as an editor sees it: latency of new diagnostics after a one-line edit, memory over many
edits, and time to first diagnostics with the real corpus as the workspace.

Run: python bench/bench_lsp.py [--edits N] [--memory-edits N] [--corpus DIR] [--debounce MS]

The server runs as ``python -m rapidlint lsp`` (stdio), driven by pygls's client:

* latency: the 2 000-line bench module (bench/gen_module.py) is opened in an empty workspace; each edit changes
  one line (a numeric literal, so the text stays valid) and the time is taken from sending ``didChange`` to
  receiving ``publishDiagnostics`` for that document version; the next edit follows ``--pause`` ms later (typing
  speed). The server checks an edit after a quiet spell at once and waits its debounce (30 ms) only while edits
  keep coming, so with a pause longer than the debounce the latency is the check itself.
  The same minutes, the engine alone lints the module in the benchmark's process (``engine_lint_median_ms``):
  the machine's speed varies with its load, the difference is the server's own cost.
* memory: the server's resident set size (``/proc/<pid>/status`` VmRSS) after every 100 of ``--memory-edits``
  edits; flat means the last samples stay within a few MB of the first ones.
* corpus: the corpus directory is the workspace folder and one module is opened: the time to its first
  diagnostics (discovery of the whole folder, reading and parsing what the split needs, checking its task).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from gen_module import generate  # noqa: E402

from rapidlint.lsp.convert import path_to_uri  # noqa: E402


class Client(LanguageClient):
    def __init__(self):
        super().__init__("bench", "1")
        self.arrived: dict[str, list[tuple[float, int | None, int]]] = {}
        self.waiters: list[tuple[str, int | None, asyncio.Future]] = []

        @self.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def on_diagnostics(params: lsp.PublishDiagnosticsParams) -> None:
            now = time.perf_counter()
            self.arrived.setdefault(params.uri, []).append((now, params.version, len(params.diagnostics)))
            for waiter in list(self.waiters):
                uri, version, fut = waiter
                if uri == params.uri and (version is None or params.version == version) and not fut.done():
                    fut.set_result(now)
                    self.waiters.remove(waiter)

        @self.feature(lsp.WINDOW_LOG_MESSAGE)
        def on_log(params: lsp.LogMessageParams) -> None:
            if params.type == lsp.MessageType.Error:
                print("server:", params.message[:500], file=sys.stderr)

    def wait_for(self, uri: str, version: int | None) -> asyncio.Future:
        fut = asyncio.get_running_loop().create_future()
        self.waiters.append((uri, version, fut))
        return fut


async def _start(root: Path, debounce_ms: float | None) -> Client:
    client = Client()
    await client.start_io(sys.executable, "-m", "rapidlint", "lsp", "--no-plugins")
    options = {} if debounce_ms is None else {"debounce": debounce_ms}
    await client.initialize_async(lsp.InitializeParams(
        capabilities=lsp.ClientCapabilities(), root_uri=path_to_uri(root),
        workspace_folders=[lsp.WorkspaceFolder(uri=path_to_uri(root), name=root.name)],
        initialization_options=options))
    client.initialized(lsp.InitializedParams())
    return client


async def _stop(client: Client) -> None:
    await client.shutdown_async(None)
    client.exit(None)
    await client.stop()


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def _edit_line(lines: list[str], original: list[str], i: int) -> tuple[int, str]:
    """A statement line of some routine (spread over the module) and the same line with a changed trailing
    comment: one line of new text, as when the user types on it."""
    candidates = [n for n, line in enumerate(original) if line.startswith("    ") and line.rstrip().endswith(";")
                  and '"' not in line]
    n = candidates[(i * 37) % len(candidates)]
    return n, f"{original[n]} ! edit {i}"


_LINTER = None


def _engine_lint_ms(module: Path, text: str) -> float:
    """One structural + semantic lint of the module's whole text by the engine (what a ``check`` of the file
    costs, parse included): the baseline the server's latency compares with on a machine whose speed varies."""
    global _LINTER
    from rapidlint.diagnostics import Tier
    from rapidlint.engine import Linter
    from rapidlint.source import SourceFile

    if _LINTER is None:
        _LINTER = Linter(no_plugins=True, tiers={Tier.structural, Tier.semantic})
    t0 = time.perf_counter()
    _LINTER.lint_paths([module], sources={module: SourceFile.from_text(text, str(module))})
    return (time.perf_counter() - t0) * 1e3


async def latency_and_memory(edits: int, memory_edits: int, debounce_ms: float | None, pause_s: float) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp).resolve()
        module = root / "BenchModule.mod"
        text = generate(1)
        module.write_text(text)
        client = await _start(root, debounce_ms)
        uri = path_to_uri(module)
        first = client.wait_for(uri, 1)
        t0 = time.perf_counter()
        client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(
            uri=uri, language_id="rapid", version=1, text=text)))
        open_s = await asyncio.wait_for(first, 60) - t0
        lines = text.splitlines()
        original = list(lines)
        samples: list[float] = []
        engine: list[float] = []
        rss: list[tuple[int, float]] = [(0, _rss_mb(client._server.pid))]
        version = 1
        total = max(edits, memory_edits)
        for i in range(total):
            version += 1
            n, new_line = _edit_line(lines, original, i)
            done = client.wait_for(uri, version)
            sent = time.perf_counter()
            client.text_document_did_change(lsp.DidChangeTextDocumentParams(
                text_document=lsp.VersionedTextDocumentIdentifier(uri=uri, version=version),
                content_changes=[lsp.TextDocumentContentChangePartial(
                    range=lsp.Range(lsp.Position(n, 0), lsp.Position(n, len(lines[n]))), text=new_line)]))
            lines[n] = new_line
            arrived = await asyncio.wait_for(done, 60)
            await asyncio.sleep(pause_s)  # the user's next keystroke comes a little later
            if i < edits:
                samples.append((arrived - sent) * 1e3)
            if (i + 1) % 100 == 0:
                rss.append((i + 1, _rss_mb(client._server.pid)))
            if i < edits and i % 5 == 0:  # the engine alone, in this process, over the same minutes
                engine.append(_engine_lint_ms(module, "\n".join(lines) + "\n"))
        await _stop(client)
    samples.sort()
    return {
        "module_lines": len(text.splitlines()),
        "debounce_ms": 30 if debounce_ms is None else debounce_ms,
        "pause_between_edits_ms": pause_s * 1e3,
        "open_to_first_diagnostics_ms": round(open_s * 1e3, 1),
        "edits": edits,
        "edit": "a trailing comment changed on one statement line (varying lines)",
        "latency_median_ms": round(statistics.median(samples), 1),
        "engine_lint_median_ms": round(statistics.median(engine), 1),
        "latency_p90_ms": round(samples[int(len(samples) * 0.9) - 1], 1),
        "latency_min_ms": round(samples[0], 1),
        "latency_max_ms": round(samples[-1], 1),
        "memory_edits": memory_edits,
        "rss_mb_after_edits": [(n, round(mb, 1)) for n, mb in rss],
    }


async def corpus_first_diagnostics(corpus: Path) -> dict:
    modules = sorted(p for p in corpus.rglob("*") if p.suffix.lower() in (".mod", ".modx") and p.is_file())
    if not modules:
        return {"corpus": "absent"}
    target = modules[len(modules) // 2].resolve()
    client = await _start(corpus.resolve(), None)
    uri = path_to_uri(target)
    done = client.wait_for(uri, 1)
    t0 = time.perf_counter()
    client.text_document_did_open(lsp.DidOpenTextDocumentParams(lsp.TextDocumentItem(
        uri=uri, language_id="rapid", version=1, text=target.read_text(encoding="latin-1"))))
    first = await asyncio.wait_for(done, 600) - t0
    published = len(client.arrived)
    rss = _rss_mb(client._server.pid)
    await _stop(client)
    return {"corpus_files": len(modules), "opened": str(target.relative_to(corpus.resolve())),
            "first_diagnostics_s": round(first, 2), "files_published": published, "rss_mb": round(rss, 1)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--edits", type=int, default=100, help="edits timed for the latency (default 100)")
    parser.add_argument("--memory-edits", type=int, default=1000, help="edits for the memory curve (default 1000)")
    parser.add_argument("--corpus", default=str(ROOT.parent / "shared" / "corpus" / "rapid"))
    parser.add_argument("--debounce", type=float, default=None, help="the server's pause in ms (default: its own)")
    parser.add_argument("--pause", type=float, default=100.0,
                        help="ms between an edit's diagnostics and the next edit (default 100: typing speed)")
    args = parser.parse_args()
    os.chdir(ROOT)
    result = asyncio.run(latency_and_memory(args.edits, args.memory_edits, args.debounce, args.pause / 1000))
    corpus = Path(args.corpus)
    result["corpus"] = asyncio.run(corpus_first_diagnostics(corpus)) if corpus.is_dir() else "absent"
    print(json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
