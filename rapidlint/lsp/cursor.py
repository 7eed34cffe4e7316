"""What is under the cursor: the file, the offset, the chain of syntax nodes down to it, and what a name means.

Resolution uses the task's symbol table (:func:`rapidlint.semantic.symbols.task_symbols`), so a name means here
what it means to the semantic tier: RAPID's look-up order, LOCAL declarations, FOR variables, labels.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rapidlint.context import ParsedFile, TaskContext
from rapidlint.lsp.convert import absolute, uri_to_path
from rapidlint.syntax import ast


@dataclass
class Cursor:
    path: Path
    file: ParsedFile
    offset: int
    context: TaskContext | None
    chain: list[Any]  # module … innermost node containing the offset

    @property
    def name(self) -> ast.Name | None:
        node = self.chain[-1] if self.chain else None
        return node if isinstance(node, ast.Name) else None

    @property
    def parent(self) -> Any:
        return self.chain[-2] if len(self.chain) >= 2 else None

    def symbols(self):
        if self.context is None:
            return None
        from rapidlint.semantic.symbols import task_symbols

        try:
            return self.context.analysis(task_symbols)
        except Exception:  # noqa: BLE001 - a failed analysis is an RL001 finding already
            return None


def cursor_at(ls: Any, uri: str, position: Any) -> Cursor | None:
    path = uri_to_path(uri)
    if path is None:
        return None
    path = absolute(str(path))
    pf = ls.ws.file(path)
    if pf is None:
        return None
    offset = pf.source.lines.editor_offset(position.line, position.character, ls.unit)
    return Cursor(path, pf, offset, ls.ws.context(path), node_chain(pf, offset))


def node_chain(pf: ParsedFile, offset: int) -> list[Any]:
    """The nodes whose span holds ``offset`` (a cursor just after a name is on that name), outermost first."""
    chain: list[Any] = []
    level: list[Any] = list(pf.modules)
    while True:
        inner = None
        for node in level:
            span = getattr(node, "span", None)
            if span is not None and span.start <= offset <= span.end:
                inner = node
                if span.start <= offset < span.end:
                    break  # strictly inside beats touching the end
        if inner is None:
            return chain
        chain.append(inner)
        level = list(inner.children())


def resolve(cur: Cursor, name: ast.Name | None = None, parent: Any = None):
    """The symbol a name means at its place, or None (a record component, an argument name, unknown)."""
    table = cur.symbols()
    if table is None:
        return None
    name = name or cur.name
    if name is None:
        return None
    if parent is None and name is cur.name:
        parent = cur.parent
    if isinstance(parent, ast.Component) and parent.name is name:
        return None
    if isinstance(parent, ast.Argument) and parent.name is name:
        return None
    if isinstance(parent, (ast.Goto, ast.Label)):
        routine = cur.file.routine_at(name.span.start)
        return table.label(name.text, routine) if routine is not None else None
    if (isinstance(parent, (ast.DataDecl, ast.Param, ast.RecordComponent)) and parent.type is name) or \
            (isinstance(parent, ast.Routine) and parent.return_type is name):
        return table.lookup_type(name.text, file=cur.file, at=name.span.start)
    if isinstance(parent, ast.AliasDef) and parent.base is name:
        return table.lookup_type(name.text, file=cur.file, at=name.span.start)
    if isinstance(parent, (ast.RecordDef, ast.AliasDef)) and parent.name is name:
        return table.lookup_type(name.text, file=cur.file, at=name.span.start)
    if isinstance(parent, (ast.ProcCall, ast.Call)) and parent.name is name:
        return table.routine(name.text, file=cur.file, at=name.span.start) or \
            table.lookup(name.text, file=cur.file, at=name.span.start)
    if isinstance(parent, ast.Module):
        return None
    return table.lookup(name.text, file=cur.file, at=name.span.start)


def callee_of_argument(cur: Cursor):
    """For a cursor on an argument's name (``\\WObj``), the called routine's symbol and the argument."""
    for i in range(len(cur.chain) - 1, 0, -1):
        node = cur.chain[i]
        if isinstance(node, ast.Argument):
            call = cur.chain[i - 1]
            if isinstance(call, (ast.ProcCall, ast.Call)):
                table = cur.symbols()
                if table is None:
                    return None, node
                return table.routine(call.name.text, file=cur.file, at=call.span.start), node
    return None, None
