"""The execution tier in the editor: with a cell in the configuration, the simulation's findings arrive after
open, in a worker process; an edit makes them stale (they are dropped until the next save simulates again)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from lsprotocol import types as lsp
from lsp_helpers import codes, open_doc, start, wait_diagnostics

pytest.importorskip("pinocchio", reason="the exec extra is not installed")

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.asyncio


async def test_simulation_findings_arrive_and_go_stale(tmp_path: Path):
    task = tmp_path / "cell_task"
    task.mkdir()
    module = task / "green_out_of_reach.mod"
    shutil.copy(ROOT / "fixtures" / "programs" / "seed" / "green_out_of_reach.mod", module)
    # A configuration reads only files inside its project tree: the cell comes along, with the MOC.cfg it names.
    (task / "cells").mkdir()
    (task / "cfg").mkdir()
    shutil.copy(ROOT / "fixtures" / "cells" / "seed_pick_place.yaml", task / "cells" / "seed_pick_place.yaml")
    shutil.copy(ROOT / "fixtures" / "cfg" / "MOC.cfg", task / "cfg" / "MOC.cfg")
    (task / "rapidlint.toml").write_text('cell = "cells/seed_pick_place.yaml"\n')
    client = await start(task)
    try:
        uri = open_doc(client, module)
        ds = await wait_diagnostics(client, module, lambda ds: "RL300" in codes(ds), timeout=240)
        rl300 = next(d for d in ds if d.code == "RL300")
        assert rl300.severity == lsp.DiagnosticSeverity.Error and rl300.range.start.line == 65
        assert "out of reach" in rl300.message
        # hover on a robtarget used by moves: where the simulated robot ended there
        text = module.read_text().splitlines()
        line = next(i for i, t in enumerate(text) if "MoveJ" in t and "pHome" in t)
        col = text[line].index("pHome") + 1
        h = await client.text_document_hover_async(lsp.HoverParams(
            text_document=lsp.TextDocumentIdentifier(uri), position=lsp.Position(line, col)))
        assert "Simulated" in h.contents.value and "reach margin" in h.contents.value, h.contents.value
        assert "joints (deg)" in h.contents.value and " mm |" in h.contents.value
        # an unsaved edit: the simulated findings no longer match the text, the others are recomputed
        client.text_document_did_change(lsp.DidChangeTextDocumentParams(
            text_document=lsp.VersionedTextDocumentIdentifier(uri=uri, version=2),
            content_changes=[lsp.TextDocumentContentChangePartial(
                range=lsp.Range(lsp.Position(0, 0), lsp.Position(0, 0)), text="! edited\n")]))
        await wait_diagnostics(client, module, lambda ds: "RL300" not in codes(ds))
    finally:
        await client.shutdown_session()
