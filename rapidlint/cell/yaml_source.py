"""Reading YAML/JSON cell text together with the line of every key, for error messages.

PyYAML's composed node tree carries a start mark (line, column) for each key and value; this module
builds the data from that tree and keeps a map from key path (``("robot", "model")``,
``("scene", 2, "size")``) to line, so a pydantic error location can be turned into ``file:line: key``.
It also rejects what plain ``yaml.safe_load`` silently accepts: duplicate keys, and keys that YAML
turns into something other than text (``on:`` becomes ``True``, ``1:`` becomes an int).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field

import yaml
import yaml.reader
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from .errors import CellError

Path_ = tuple[str | int, ...]
_STR_TAG = "tag:yaml.org,2002:str"


@dataclass
class Located:
    """Data read from a cell file and the line (1-based) of each key path in it."""

    data: object
    lines: dict[Path_, int] = field(default_factory=dict)

    def resolve(self, loc: Sequence[str | int]) -> tuple[Path_, int | None]:
        """The longest key path present in the data that ``loc`` names, and its line.

        ``loc`` segments the data does not have are skipped: pydantic adds some of its own (the tag
        of a tagged union, ``[key]`` for a dict key), and a missing key is not in the file at all, so
        its parent is the best place to point at.
        """
        path: Path_ = ()
        node = self.data
        for seg in loc:
            if isinstance(node, dict) and isinstance(seg, str) and seg in node:
                node = node[seg]
            elif isinstance(node, list) and isinstance(seg, int) and 0 <= seg < len(node):
                node = node[seg]
            else:
                continue
            path = (*path, seg)
        return path, self.lines.get(path)


def read_cell_text(text: str, path: str | None) -> Located:
    """Parse YAML (JSON is YAML too) with line information; raise :class:`CellError` on bad syntax."""
    from rapidlint.text_limits import nesting_problem, size_problem

    too_big = size_problem(text)
    if too_big:
        raise CellError(f"the cell description is {too_big}", path=path)
    deep = nesting_problem(text)
    if deep:
        raise CellError(f"the YAML is {deep[0]}; a cell description is far flatter", path=path, line=deep[1])
    lines_count = text.count("\n")
    if lines_count > MAX_LINES:  # refused in milliseconds, before PyYAML spends seconds composing it
        raise CellError(f"the cell description has {lines_count:,} lines; rapidlint reads cells of at most "
                        f"{MAX_LINES:,} (a cell has hundreds: is a scene generated box by box?)", path=path,
                        line=MAX_LINES + 1)
    try:
        loader = yaml.SafeLoader(text)  # the reader checks the characters here (NUL and control characters)
    except yaml.reader.ReaderError as exc:
        raise CellError(f"invalid YAML: character {exc.character:#06x} is not allowed in YAML text", path=path,
                        line=text.count("\n", 0, exc.position) + 1) from None
    try:
        node = loader.get_single_node()
        if node is None:
            return Located(None, {(): 1})
        problems: list[CellError] = []
        lines: dict[Path_, int] = {(): node.start_mark.line + 1}
        try:
            _index(node, (), lines, problems, path, set())
        except RecursionError:
            raise CellError("the YAML is nested too deeply to be a cell description", path=path) from None
        if problems:
            raise CellError(problems[0].message, path=path, line=problems[0].line, key=problems[0].key,
                            others=problems[1:])
        data = loader.construct_document(node)
    except RecursionError:
        raise CellError("the YAML is nested too deeply to be a cell description", path=path) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        what = exc.problem or exc.context or "syntax error"
        if exc.context and exc.problem:
            what = f"{exc.problem} ({exc.context})"
        raise CellError(f"invalid YAML: {what}", path=path, line=mark.line + 1 if mark else None) from None
    except yaml.YAMLError as exc:
        raise CellError(f"invalid YAML: {exc}", path=path) from None
    finally:
        loader.dispose()
    lines.pop(_CHARS, None)
    return Located(data, lines)


def read_json_text(text: str, path: str | None) -> Located:
    """Parse JSON without line information (used when the YAML reader refuses a valid JSON file,
    e.g. one indented with tabs)."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise CellError(f"invalid JSON: {exc.msg}", path=path, line=exc.lineno) from None
    return Located(data, {(): 1})


MAX_VALUES = 100_000  # a real cell has hundreds; aliases that expand beyond this are an alias bomb
MAX_CHARS = 5_000_000  # characters of all scalars once aliases are expanded
MAX_LINES = 50_000  # the seed cell has 200; 20 000 scene boxes written out are 80 000
_CHARS = ("<chars>",)  # the running character count, kept in the lines table (never a real key path)
_INT_TAG = "tag:yaml.org,2002:int"
_FLOAT_TAG = "tag:yaml.org,2002:float"


def _index(node: Node, here: Path_, lines: dict[Path_, int], problems: list[CellError], path: str | None,
           active: set[int]) -> None:
    if isinstance(node, ScalarNode):
        # Aliases of one long string multiply it: count the characters as they expand (the old error path
        # repr()'d the whole expanded value: 2.7 GB), and refuse numbers Python will not convert (> 4 300 digits).
        budget = lines.setdefault(_CHARS, 0) + len(node.value)
        lines[_CHARS] = budget
        if budget > MAX_CHARS:
            raise CellError(f"YAML aliases expand to more than {MAX_CHARS:,} characters; a cell description is far "
                            "smaller (repeated `*alias` references?)", path=path, line=node.start_mark.line + 1,
                            key=dotted(here))
        if node.tag in (_INT_TAG, _FLOAT_TAG) and len(node.value) > 400:
            problems.append(CellError(f"a number of {len(node.value)} digits; write it with an exponent (1E300)",
                                      path=path, line=node.start_mark.line + 1, key=dotted(here)))
    if len(lines) > MAX_VALUES:
        raise CellError(f"the cell holds more than {MAX_VALUES:,} values (with `*alias` references expanded); a "
                        "cell description holds hundreds", path=path, line=node.start_mark.line + 1,
                        key=dotted(here))
    if isinstance(node, (MappingNode, SequenceNode)):
        # An alias may point at a node that contains it (`loop: &a [*a]`): a cycle, never a cell value.
        if id(node) in active:
            raise CellError("recursive YAML alias: a value contains itself", path=path,
                            line=node.start_mark.line + 1, key=dotted(here))
        active = active | {id(node)}
    if isinstance(node, MappingNode):
        seen: dict[str, int] = {}
        for key_node, value_node in node.value:
            line = key_node.start_mark.line + 1
            if not isinstance(key_node, ScalarNode):
                problems.append(CellError("a key must be a plain name, not a list or mapping",
                                          path=path, line=line, key=dotted(here)))
                continue
            key = key_node.value
            if key_node.tag != _STR_TAG:
                problems.append(CellError(
                    f"key {key!r} is read by YAML as {_yaml_type(key_node)}, not as a name; put it in quotes",
                    path=path, line=line, key=dotted(here)))
                continue
            if key == "<<":
                problems.append(CellError("YAML merge keys ('<<') are not supported in cell files",
                                          path=path, line=line, key=dotted(here)))
                continue
            if key in seen:
                problems.append(CellError(f"key {key!r} appears twice (first on line {seen[key]})",
                                          path=path, line=line, key=dotted((*here, key))))
                continue
            seen[key] = line
            lines[(*here, key)] = line
            _index(value_node, (*here, key), lines, problems, path, active)
    elif isinstance(node, SequenceNode):
        for i, item in enumerate(node.value):
            lines[(*here, i)] = item.start_mark.line + 1
            _index(item, (*here, i), lines, problems, path, active)


def _yaml_type(node: ScalarNode) -> str:
    kind = node.tag.rsplit(":", 1)[-1]
    return {"bool": "true/false", "int": "a number", "float": "a number", "null": "null"}.get(kind, kind)


def dotted(path: Sequence[str | int]) -> str:
    """``("scene", 2, "size")`` -> ``scene[2].size``."""
    out = ""
    for seg in path:
        if isinstance(seg, int):
            out += f"[{seg}]"
        else:
            out += f".{seg}" if out else str(seg)
    return out
