from __future__ import annotations

import asyncio
import os
import sys
from pathlib import Path

from lsprotocol import types as lsp
from pytest_lsp import ClientServerConfig, LanguageClient, client_capabilities

from rapidlint.lsp.convert import path_to_uri



def server_command(*extra: str) -> list[str]:
    return [sys.executable, "-m", "rapidlint", "lsp", "--no-plugins", *extra]


async def start(root: Path, *, pull: bool = False, options: dict | None = None, cwd: Path | None = None,
                extra: tuple[str, ...] = (), env: dict | None = None) -> LanguageClient:
    config = ClientServerConfig(server_command=server_command(*extra),
                                server_env={**os.environ, **env} if env else None)
    client = await config.start()
    caps = client_capabilities("visual-studio-code")
    if not pull:
        caps.text_document.diagnostic = None
    await client.initialize_session(lsp.InitializeParams(
        capabilities=caps, root_uri=path_to_uri(root),
        workspace_folders=[lsp.WorkspaceFolder(uri=path_to_uri(root), name=root.name)],
        initialization_options={"debounce": 0, **(options or {})}))
    return client


async def wait_diagnostics(client: LanguageClient, path: Path, predicate=lambda ds: True, timeout: float = 30):
    """The diagnostics last published for ``path`` once ``predicate`` holds for them."""
    uri = path_to_uri(path.resolve())
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout
    while True:
        ds = client.diagnostics.get(uri)
        if ds is not None and predicate(ds):
            return ds
        if loop.time() > deadline:
            raise AssertionError(f"no matching diagnostics for {path.name}: {ds}")
        await asyncio.sleep(0.02)


def open_doc(client: LanguageClient, path: Path, text: str | None = None, version: int = 1) -> str:
    uri = path_to_uri(path.resolve())
    client.text_document_did_open(lsp.DidOpenTextDocumentParams(text_document=lsp.TextDocumentItem(
        uri=uri, language_id="rapid", version=version, text=path.read_text() if text is None else text)))
    return uri


def codes(ds) -> set[str]:
    return {d.code for d in ds}
