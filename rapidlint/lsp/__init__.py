"""The rapidlint language server (``rapidlint lsp``): every tier's findings, the catalog and the cell, in the editor.

Only the ``lsp`` command imports this package (pygls and lsprotocol come with the ``lsp`` extra); the rest of
rapidlint never loads it. :mod:`.server` speaks the protocol, :mod:`.workspace` keeps buffers, tasks and findings
through the engine, and one module per feature answers the requests.
"""

from __future__ import annotations

MISSING = ("the language server needs pygls and lsprotocol: install rapidlint with its lsp extra "
           "(pip install 'rapidlint[lsp]')")


def main(argv: list[str] | None = None) -> int:
    try:
        import lsprotocol  # noqa: F401
        import pygls  # noqa: F401
    except ImportError:
        import sys

        print(f"rapidlint lsp: error: {MISSING}", file=sys.stderr)
        return 2
    from rapidlint.lsp.server import main as serve

    return serve(argv)
