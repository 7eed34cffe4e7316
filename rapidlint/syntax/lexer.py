"""A fast RAPID tokenizer that feeds lark's LALR parser.

The terminals are declared in ``rapid.lark``; this module implements the same token set with one compiled regular
expression, because lark's generic lexer spends most of a parse in per-token bookkeeping (measured on the
59 000-line corpus: 1.4 s for lark's lexer, 0.2 s for the bare regular expression). Keywords are case-insensitive reserved
words recognised after an identifier match.

Characters no terminal accepts become ``BADCHAR`` tokens and unterminated strings ``BADSTRING`` tokens: the parser
rejects them like any unexpected token, so the error-recovery path reports them with a RAPID-level message
instead of the lexer aborting the file.
"""

from __future__ import annotations

import re
from typing import Iterator


# Identifiers may contain Latin-1 letters (seen in real programs); the hygiene rules report them.
_LETTER = "A-Za-z\u00c0-\u00d6\u00d8-\u00f6\u00f8-\u00ff"

# Alternatives in order of frequency (names and numbers first), except that `!=` and comments must come before
# the punctuation, which also knows `!=`.
_TOKEN_RE = re.compile(
    r"(?P<WS>[ \t\f\r\n\v\u00a0\u1680\u2000-\u200b\u2028\u2029\u202f\u205f\u3000\ufeff]+)"
    rf"|(?P<NAME>[{_LETTER}][{_LETTER}0-9_]*)"
    r"|(?P<NUMBER>0[xX][0-9a-fA-F]+|0[oO][0-7]+|0[bB][01]+|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)"
    # `a != b` is C, not RAPID (where `!` starts a comment); taken as an operator only right after an operand and
    # before one, so that comment rulers like `!=====` stay comments.
    r"|(?P<BADNE>(?=!=)(?:(?<=[\w)\]\"])|(?<=[\w)\]\"] ))!=(?=[ \t]*[\w\"(\-]))"
    r"|(?P<COMMENT>![^\r\n]*)"
    r'|(?P<STRING>"(?:[^"\r\n]|"")*")'
    r'|(?P<BADSTRING>"[^\r\n]*)'
    r"|(?P<PLACEHOLDER><(?:TDN|DDN|RDN|PAR|ALT|DIM|SMT|VAR|EIT|CSE|EXP|ARG|ID)>)"
    r"|(?P<OLD_HEADER>%%%[\s\S]*?%%%)"
    r"|(?P<PUNCT>:=|<=|>=|<>|==|!=|&&|\|\||[;,:(){}\[\]\\|?%.<>=+\-*/])"
    r"|(?P<BADCHAR>.)",
    re.DOTALL,
)

KEYWORDS = frozenset(
    """ALIAS AND BACKWARD CASE CONNECT CONST DEFAULT DIV DO ELSE ELSEIF ENDFOR ENDFUNC ENDIF ENDMODULE ENDPROC
    ENDRECORD ENDTEST ENDTRAP ENDWHILE ERROR EXIT FALSE FOR FROM FUNC GOTO IF INOUT LOCAL MOD MODULE NOT OR PERS
    PROC RAISE RECORD RETRY RETURN STEP TASK TEST THEN TO TRAP TRUE TRYNEXT UNDO VAR WHILE WITH XOR""".split()
)

# Reserved words that no grammar rule needs as a keyword: they lex as NAME so that module attribute lists parse
# as names, and the structural tier reports any other use of them as a name.
RESERVED_NAMES = frozenset("NOSTEPIN NOVIEW READONLY SYSMODULE VIEWONLY".split())
RESERVED_WORDS = KEYWORDS | RESERVED_NAMES

_OPERATOR_TYPES = {
    "<=": "REL_OP", ">=": "REL_OP", "<>": "REL_OP", "<": "REL_OP", ">": "REL_OP", "=": "REL_OP",
    "+": "ADD_OP", "-": "ADD_OP", "*": "STAR", "/": "SLASH",
    # Operators of other languages that LLMs write; the parser rejects them and recovery explains the RAPID way.
    "==": "BADOP", "!=": "BADOP", "&&": "BADOP", "||": "BADOP",
}


def punctuation_types(grammar_punctuation: dict[str, str]) -> dict[str, str]:
    """Map each literal punctuation string to its terminal name: the grammar's, plus other languages' operators."""
    types = dict(_OPERATOR_TYPES)
    for text, name in grammar_punctuation.items():
        types.setdefault(text, name)
    return types


class Tok:
    """A token: terminal name, text, and ``[start_pos, end_pos)`` offsets into the file's text.

    Lighter than lark's ``Token`` (a ``str`` subclass); the LALR driver and the tree builder need nothing more.
    """

    __slots__ = ("type", "value", "start_pos", "end_pos")

    def __init__(self, type: str, value: str, start_pos: int, end_pos: int) -> None:  # noqa: A002
        self.type = type
        self.value = value
        self.start_pos = start_pos
        self.end_pos = end_pos

    def __repr__(self) -> str:
        return f"Tok({self.type}, {self.value!r}, {self.start_pos})"


def tokenize(text: str, punct_types: dict[str, str], start: int = 0, end: int | None = None) -> Iterator[Tok]:
    """Yield the tokens of ``text[start:end]``, skipping white space, comments and the ``%%%`` header."""
    keywords = KEYWORDS
    new = Tok
    finditer = _TOKEN_RE.finditer
    matches = finditer(text, start) if end is None else finditer(text, start, end)
    for m in matches:
        kind = m.lastgroup
        if kind == "WS" or kind == "COMMENT" or kind == "OLD_HEADER":
            continue
        value = m.group()
        if kind == "NAME":
            upper = value.upper()
            if upper in keywords:
                kind = upper
        elif kind == "PUNCT":
            kind = punct_types.get(value, "BADCHAR")
        elif kind == "BADNE":
            kind = "BADOP"
        yield new(kind, value, m.start(), m.end())


def iter_comments(text: str) -> Iterator[tuple[int, int, str]]:
    """(start, end, text) of every ``!`` comment, skipping ``!`` inside strings — used by suppressions."""
    for m in _COMMENT_SCAN.finditer(text):
        if m.lastgroup == "C":
            yield m.start(), m.end(), m.group()


_COMMENT_SCAN = re.compile(r'"(?:[^"\r\n]|"")*"?|(?P<C>![^\r\n]*)')
