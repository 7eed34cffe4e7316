"""How recovery names tokens and the sets of tokens the parser expected, in RAPID's words."""

from __future__ import annotations

from rapidlint.syntax.lexer import Tok

RAPID_SPELLING = {
    "SEMICOLON": "`;`", "COMMA": "`,`", "LPAR": "`(`", "RPAR": "`)`", "LSQB": "`[`", "RSQB": "`]`",
    "LBRACE": "`{`", "RBRACE": "`}`", "COLON": "`:`", "DOT": "`.`", "BACKSLASH": "`\\`", "VBAR": "`|`",
    "QMARK": "`?`", "PERCENT": "`%`", "REL_OP": "a comparison", "ADD_OP": "`+`/`-`", "STAR": "`*`",
    "SLASH": "`/`", "NAME": "a name", "NUMBER": "a number", "STRING": "a string", "PLACEHOLDER": "a placeholder",
    "$END": "the end of the file",
}


def describe(tok: Tok) -> str:
    if tok.type == "$END":
        return "the end of the file"
    if tok.type in ("NAME", "NUMBER", "STRING", "PLACEHOLDER"):
        return f"`{tok.value}`"
    return f"`{tok.value}`" if tok.value else tok.type


_EXPRESSION_START = {"NAME", "NUMBER", "STRING", "LPAR", "LSQB", "NOT", "ADD_OP", "TRUE", "FALSE", "PLACEHOLDER"}


def expected_text(expected: frozenset[str], spelling: dict[str, str] | None = None) -> str:
    words = []
    if {"NAME", "NUMBER", "STRING"} <= expected:
        words.append("an expression")
        expected = expected - _EXPRESSION_START
    for term in sorted(expected, key=_expected_order):
        if term.startswith("__") or term == "$END":
            continue
        words.append(RAPID_SPELLING.get(term) or (spelling or {}).get(term) or term)
        if len(words) == 6:
            break
    if not words:
        return ""
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + " or " + words[-1]


def _expected_order(term: str) -> tuple[int, str]:
    priority = {"SEMICOLON": 0, "THEN": 1, "DO": 1, "RPAR": 2, "RSQB": 2, "RBRACE": 2, "COMMA": 3}
    return priority.get(term, 5), term
