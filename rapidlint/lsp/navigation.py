"""Go to definition, find references and rename across the task; document and workspace symbols.

A reference is a name that the task's symbol table resolves, at its own place, to the same declaration: a LOCAL
routine of another module, a FOR variable of another loop or a record component that happens to share the name is
not a reference. Names inside comments and strings are not names.
"""

from __future__ import annotations

import re
from typing import Any, Iterator

from lsprotocol import types as lsp

from rapidlint.lsp.convert import absolute, path_to_uri, to_range
from rapidlint.lsp.cursor import Cursor, cursor_at, node_chain, resolve
from rapidlint.syntax import ast

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,31}$")


def _location(ls: Any, pf: Any, span: ast.Span) -> lsp.Location:
    return lsp.Location(uri=path_to_uri(absolute(pf.source.path)),
                        range=to_range(pf.source.lines, span.start, span.end, ls.unit))


def _target(ls: Any, params: Any):
    cur = cursor_at(ls, params.text_document.uri, params.position)
    if cur is None or cur.name is None:
        return cur, None
    return cur, resolve(cur)


def definition(ls: Any, params: lsp.DefinitionParams):
    cur, sym = _target(ls, params)
    if sym is None or sym.file is None or sym.span is None:
        return None
    return _location(ls, sym.file, sym.span)


def _occurrences(cur: Cursor, sym: Any) -> Iterator[tuple[Any, ast.Name]]:
    """Every name of the task resolving to ``sym``, with its file (the declaration included)."""
    files = cur.context.task.files if cur.context is not None else [cur.file]
    if sym.local and sym.file is not None:
        files = [sym.file]
    for pf in files:
        for name in pf.program.nodes(ast.Name):
            if name.key != sym.key:
                continue
            chain = node_chain(pf, name.span.start)
            # the innermost chain element is the Name itself only when it is the one at this offset
            if not chain or chain[-1] is not name:
                chain = _chain_to(pf, name)
                if chain is None:
                    continue
            probe = Cursor(cur.path, pf, name.span.start, cur.context, chain)
            if resolve(probe, name, chain[-2] if len(chain) >= 2 else None) is sym:
                yield pf, name


def _chain_to(pf: Any, name: ast.Name) -> list | None:
    for module in pf.modules:
        found = _search(module, name, [])
        if found is not None:
            return found
    return None


def _search(node: Any, name: ast.Name, path: list) -> list | None:
    path = path + [node]
    if node is name:
        return path
    span = getattr(node, "span", None)
    if span is not None and not (span.start <= name.span.start <= span.end):
        return None
    for child in node.children():
        found = _search(child, name, path)
        if found is not None:
            return found
    return None


def references(ls: Any, params: lsp.ReferenceParams):
    cur, sym = _target(ls, params)
    if sym is None or not sym.is_user:
        return None
    out = []
    for pf, name in _occurrences(cur, sym):
        if not params.context.include_declaration and name.span is sym.span:
            continue
        out.append(_location(ls, pf, name.span))
    return out


def prepare_rename(ls: Any, params: lsp.PrepareRenameParams):
    cur, sym = _target(ls, params)
    if sym is None or not sym.is_user or cur.name is None:
        return None
    return to_range(cur.file.source.lines, cur.name.span.start, cur.name.span.end, ls.unit)


def rename(ls: Any, params: lsp.RenameParams):
    cur, sym = _target(ls, params)
    if sym is None or not sym.is_user:
        return None
    if not _NAME.match(params.new_name):
        from pygls.exceptions import JsonRpcInvalidParams

        raise JsonRpcInvalidParams(f"{params.new_name!r} is not a RAPID name (a letter, then letters, digits or _, "
                         "at most 32 characters)")
    changes: dict[str, list[lsp.TextEdit]] = {}
    for pf, name in _occurrences(cur, sym):
        changes.setdefault(path_to_uri(absolute(pf.source.path)), []).append(
            lsp.TextEdit(range=to_range(pf.source.lines, name.span.start, name.span.end, ls.unit),
                         new_text=params.new_name))
    return lsp.WorkspaceEdit(changes=changes)


# --------------------------------------------------------------------------------------------------- symbols

_KIND = {"PROC": lsp.SymbolKind.Function, "FUNC": lsp.SymbolKind.Function, "TRAP": lsp.SymbolKind.Event}


def _data_kind(decl: ast.DataDecl) -> lsp.SymbolKind:
    return lsp.SymbolKind.Constant if decl.storage == "CONST" else lsp.SymbolKind.Variable


def _symbol(ls, pf, name: ast.Name, span: ast.Span, kind, detail: str, children=None) -> lsp.DocumentSymbol:
    lines = pf.source.lines
    return lsp.DocumentSymbol(name=name.text, kind=kind, detail=detail,
                              range=to_range(lines, span.start, span.end, ls.unit),
                              selection_range=to_range(lines, name.span.start, name.span.end, ls.unit),
                              children=children)


def file_symbols(ls: Any, pf: Any) -> list[lsp.DocumentSymbol]:
    """MODULE → its data, records, aliases and routines → a routine's data, for the outline."""
    out = []
    for module in pf.modules:
        children = []
        for item in module.items:
            if isinstance(item, ast.Routine):
                inner = [_symbol(ls, pf, d.name, d.span, _data_kind(d), f"{d.storage} {d.type.text}")
                         for d in item.decls]
                detail = f"{item.kind}" + (f" {item.return_type.text}" if item.return_type else "")
                children.append(_symbol(ls, pf, item.name, item.span, _KIND.get(item.kind, lsp.SymbolKind.Function),
                                        detail, inner))
            elif isinstance(item, ast.DataDecl):
                children.append(_symbol(ls, pf, item.name, item.span, _data_kind(item),
                                        f"{item.storage} {item.type.text}"))
            elif isinstance(item, ast.RecordDef):
                comps = [_symbol(ls, pf, c.name, c.span, lsp.SymbolKind.Field, c.type.text) for c in item.components]
                children.append(_symbol(ls, pf, item.name, item.span, lsp.SymbolKind.Struct, "RECORD", comps))
            elif isinstance(item, ast.AliasDef):
                children.append(_symbol(ls, pf, item.name, item.span, lsp.SymbolKind.TypeParameter,
                                        f"ALIAS {item.base.text}"))
        out.append(_symbol(ls, pf, module.name, module.span, lsp.SymbolKind.Module, "MODULE", children))
    return out


def document_symbols(ls: Any, params: lsp.DocumentSymbolParams):
    from rapidlint.lsp.convert import uri_to_path

    path = uri_to_path(params.text_document.uri)
    pf = ls.ws.file(absolute(str(path))) if path is not None else None
    return file_symbols(ls, pf) if pf is not None else []


def workspace_symbols(ls: Any, params: lsp.WorkspaceSymbolParams):
    query = params.query.lower()
    out = []
    if not ls.ws.everything_checked:  # the first search reads every task of the workspace, not just the open ones
        ls.ws.check_everything()

    def walk(pf, symbols, container=None):
        for s in symbols:
            if not query or query in s.name.lower():
                out.append(lsp.SymbolInformation(name=s.name, kind=s.kind, container_name=container,
                                                 location=lsp.Location(uri=path_to_uri(absolute(pf.source.path)),
                                                                       range=s.selection_range)))
            if s.kind in (lsp.SymbolKind.Module, lsp.SymbolKind.Struct):
                walk(pf, s.children or [], s.name)

    for path in ls.ws.all_files():
        pf = ls.ws.file(path)
        walk(pf, file_symbols(ls, pf))
        if len(out) > 2000:
            break
    return out
