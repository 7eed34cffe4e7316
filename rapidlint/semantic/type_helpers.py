"""Small helpers shared by the statement/expression walk and the call checks of the type checker: CTime
detection, the short source text quoted in messages, the base name of a target, the related declaration.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rapidlint.semantic.symbols import Symbol
from rapidlint.semantic.type_algebra import CTIME_HINT
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.context import ParsedFile


# ------------------------------------------------------------------------------------------------------ helpers


def _is_ctime(e: ast.Node | None) -> bool:
    while isinstance(e, ast.Paren):
        e = e.inner
    return isinstance(e, ast.Call) and e.name.key == "ctime"


def _ctime_or(e: ast.Node, hint: str) -> str:
    return CTIME_HINT if _is_ctime(e) else hint


def _base_name(target: ast.Node) -> ast.NameRef | None:
    while isinstance(target, (ast.Index, ast.Component)):
        target = target.base
    return target if isinstance(target, ast.NameRef) else None


def _text(f: "ParsedFile", node: ast.Node) -> str:
    text = f.span_text(node.span) if f is not None else ""
    return " ".join(text.split()) if len(text) <= 60 else text[:57] + "..."


def _related_decl(sym: Symbol) -> tuple:
    span = sym.span
    if span is None or sym.file is None:
        return ()
    return ((f"`{sym.name}` is declared here", span, sym.file),)
