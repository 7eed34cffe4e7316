"""Parse ABB configuration-file text (EIO.cfg, MOC.cfg, SYS.cfg, ...) into a :class:`CfgFile`."""

from __future__ import annotations

import functools
import re
from pathlib import Path
from typing import TYPE_CHECKING

from .errors import CfgError
from .model import AttrValue, CfgFile, Instance

if TYPE_CHECKING:  # lark is imported lazily so that importing rapidlint.cfg stays cheap
    from lark import Lark, Token

_GRAMMAR_FILE = Path(__file__).with_name("cfg.lark")
_HEADER_LINE = re.compile(r"\s*[A-Za-z][A-Za-z0-9_]*\s*:\s*CFG_")


@functools.cache
def _parser() -> "Lark":
    from lark import Lark

    # cache=True stores the built LALR tables in the system temp directory (keyed on grammar,
    # options and lark version), never in the repository.
    return Lark(
        _GRAMMAR_FILE.read_text(encoding="utf-8"),
        parser="lalr",
        lexer="contextual",
        cache=True,
        maybe_placeholders=True,
    )


def parse_cfg(text: str, path: str | Path | None = None) -> CfgFile:
    """Parse the text of an ABB configuration file.

    ``path`` is only used in error messages and stored on the result. Raises :class:`CfgError` naming
    file and line for any syntax error, an instance outside a type section or an attribute given
    twice in one instance.
    """
    shown = None if path is None else str(path)
    if text.startswith("\ufeff"):
        text = text[1:]
    if not text.strip():
        raise CfgError("empty file: expected a header line such as 'EIO:CFG_1.0:6:1::'", path=shown, line=1)
    if not text.endswith(("\n", "\r")):
        text += "\n"

    from lark.exceptions import UnexpectedInput

    try:
        tree = _parser().parse(text)
    except UnexpectedInput as exc:
        raise _syntax_error(exc, text, shown) from None
    return _build(tree, shown)


def load_cfg(path: str | Path) -> CfgFile:
    """Read and parse a configuration file. Unreadable files raise :class:`CfgError`."""
    try:
        from rapidlint import safe_read

        data = safe_read.read_bytes(Path(path))
    except OSError as exc:
        raise CfgError(f"cannot read configuration file: {exc.strerror or exc}", path=str(path)) from None
    return parse_cfg(_decode(data), path)


def _decode(data: bytes) -> str:
    # Controllers write these files in UTF-8 on recent RobotWare and ISO-8859-1 on older systems;
    # Latin-1 decodes any byte, so the fallback cannot fail.
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _build(tree, path: str | None) -> CfgFile:
    header_tok: Token = tree.children[0].children[0]
    domain, version, fields = _split_header(str(header_tok), path, header_tok.line)
    sections: dict[str, list[Instance]] = {}
    type_lines: dict[str, int] = {}
    current: str | None = None
    for child in tree.children[1:]:
        if not hasattr(child, "data"):
            continue  # a COMMENT token
        if child.data == "type_head":
            tok = child.children[0]
            current = str(tok).rstrip(": \t")
            sections.setdefault(current, [])
            type_lines.setdefault(current, tok.line)
        elif child.data == "instance":
            first: Token = child.children[0].children[0]
            if current is None:
                raise CfgError(
                    f"instance {first} ... comes before any type line; expected a line such as 'EIO_SIGNAL:' first",
                    path=path, line=first.line, column=first.column,
                )
            sections[current].append(_instance(current, child, path))
    return CfgFile(
        domain=domain,
        version=version,
        header_fields=fields,
        sections={k: tuple(v) for k, v in sections.items()},
        path=path,
        type_lines=dict(type_lines),
    )


def _split_header(text: str, path: str | None, line: int) -> tuple[str, str, tuple[str, ...]]:
    parts = [p.strip() for p in text.split(":")]
    domain, fmt = parts[0], parts[1]
    version = fmt[len("CFG_"):]
    if not version:
        raise CfgError(f"header {text!r} has no format version after 'CFG_'", path=path, line=line)
    return domain, version, tuple(parts[2:])


def _instance(type_name: str, node, path: str | None) -> Instance:
    attrs: dict[str, AttrValue] = {}
    seen: dict[str, int] = {}
    for attribute in node.children:
        name_tok, value_tok = attribute.children
        name = str(name_tok)[1:]
        key = name.casefold()
        if key in seen:
            raise CfgError(
                f"attribute -{name} given twice in one instance (first on line {seen[key]})",
                path=path, line=name_tok.line, column=name_tok.column,
            )
        seen[key] = name_tok.line
        if value_tok is None:
            attrs[name] = True
        elif value_tok.type == "STRING":
            attrs[name] = str(value_tok)[1:-1]
        else:
            attrs[name] = str(value_tok)
    first = node.children[0].children[0]
    return Instance(type=type_name, attrs=attrs, line=first.line)


_WHAT = {
    "TYPE_NAME": "a type line such as 'EIO_SIGNAL:'",
    "ATTR_NAME": "an attribute such as -Name",
    "STRING": "a quoted value",
    "BARE": "a value",
    "_NL": "the end of the line",
    "COMMENT": "a '#' line",
    "$END": "the end of the file",
}


def _syntax_error(exc, text: str, path: str | None) -> CfgError:
    from lark.exceptions import UnexpectedCharacters, UnexpectedToken

    line = getattr(exc, "line", None)
    column = getattr(exc, "column", None)
    if not isinstance(line, int) or line < 1:
        line, column = None, None
    expected = set(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    pos = getattr(exc, "pos_in_stream", None)
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        pos = exc.token.start_pos
    if not isinstance(pos, int) or pos < 0:
        pos = len(text)
    rest = text[pos:]
    word = rest.split(None, 1)[0] if rest.strip() else ""
    source_line = _line_at(text, pos)

    if "HEADER" in expected:
        message = f"expected a header line such as 'EIO:CFG_1.0:6:1::' as the first line, not {word!r}"
    elif isinstance(exc, UnexpectedToken) and exc.token.type == "$END":
        if text.rstrip().endswith("\\"):
            message = "the file ends with a continuation backslash; the last instance is cut off"
        else:
            message = f"unexpected end of file; expected {_expected(expected)}"
    elif _HEADER_LINE.match(source_line):
        message = "a second header line; the header may only be the first line of the file"
    elif source_line.count('"') % 2 == 1:
        message = "unterminated string: this line has an unmatched '\"'; a quoted value must end on its line"
    elif rest.startswith("\\"):
        message = "a backslash continues a line only as the last character of the line"
    elif "TYPE_NAME" in expected:
        message = (f"unexpected {word!r}: a line must be a type line ('EIO_SIGNAL:'), "
                   "an instance ('-Name \"x\" ...') or a '#' line")
    elif isinstance(exc, UnexpectedToken) and exc.token.type in ("STRING", "BARE"):
        message = f"value {str(exc.token)!r} without an attribute name: each value follows its -Attr"
    elif isinstance(exc, UnexpectedCharacters):
        message = f"unexpected character {text[pos:pos + 1]!r}; expected {_expected(expected)}"
    else:
        message = f"unexpected {word!r}; expected {_expected(expected)}"
    return CfgError(message, path=path, line=line, column=column)


def _line_at(text: str, pos: int) -> str:
    begin = max(text.rfind("\n", 0, pos), text.rfind("\r", 0, pos)) + 1
    ends = [i for i in (text.find("\n", pos), text.find("\r", pos)) if i >= 0]
    return text[begin:min(ends) if ends else len(text)]


def _expected(names) -> str:
    described = sorted({_WHAT.get(n, n) for n in names})
    if not described:
        return "something else"
    return " or ".join(described)
