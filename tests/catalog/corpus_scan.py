"""A cheap, regex-based scan of RAPID source for called names (test helper).

It is deliberately not the real parser: it only needs to find, per repository,
which procedure and function names are called and which names the repository
declares, so the catalog can be checked against real code.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

RAPID_SUFFIXES = (".mod", ".sys", ".modx", ".sysx", ".prg")

KEYWORDS = frozenset(
    """ALIAS AND BACKWARD CASE CONNECT CONST DEFAULT DIV DO ELSE ELSEIF ENDFOR ENDFUNC ENDIF ENDMODULE
    ENDPROC ENDRECORD ENDTEST ENDTRAP ENDWHILE ERROR EXIT FALSE FOR FROM FUNC GOTO IF INOUT LOCAL MOD
    MODULE NOSTEPIN NOT NOVIEW OR PERS PROC RAISE READONLY RECORD RETRY RETURN STEP SYSMODULE TASK TEST
    THEN TO TRAP TRUE TRYNEXT UNDO VAR VIEWONLY WHILE WITH XOR""".lower().split()
)

_STRINGS_AND_COMMENTS = re.compile(r'"(?:[^"\n]|"")*"|![^\n]*')
_HEADER = re.compile(r"\A\s*%%%.*?%%%", re.S)
_RECORD_BODY = re.compile(r"\bRECORD\b.*?\bENDRECORD\b", re.S | re.I)
_ROUTINE_HEAD = re.compile(r"\b(?:PROC|FUNC\s+\w+|TRAP)\s+(\w+)\s*(?:\(([^)]*)\))?", re.I)
_DECL = re.compile(
    r"\b(?:MODULE|RECORD|ALIAS\s+\w+|(?:VAR|PERS|CONST)\s+\w+)\s+(\w+)", re.I
)
_LABEL = re.compile(r"(?:^|;)[ \t]*([A-Za-z]\w*)[ \t]*:(?!=)", re.M)
# First identifier of a statement: at a line start, after ';' or after THEN/ELSE/DO.
_STMT_START = re.compile(r"(?:^|;|\bTHEN\b|\bELSE\b|\bDO\b)[ \t]*([A-Za-z]\w*)", re.M | re.I)
_FUNC_CALL = re.compile(r"\b([A-Za-z]\w*)\s*\(")
_OPT_ARG = re.compile(r"\\\s*([A-Za-z]\w*)")
_PARENS = re.compile(r"\([^()]*\)")


def clean(text: str) -> str:
    """Source text with line ends normalised and strings, comments and the %%% header removed."""
    text = text.replace("\r\n", "\n").replace("\r", "\n")
    text = _HEADER.sub("", text)
    return _STRINGS_AND_COMMENTS.sub(lambda m: '""' if m.group(0).startswith('"') else "", text)


def declared_names(text: str) -> set[str]:
    names = {m.lower() for m in _DECL.findall(text)}
    for name, params in _ROUTINE_HEAD.findall(text):
        names.add(name.lower())
        for part in re.split(r"[,|]", params or ""):
            words = re.findall(r"[A-Za-z]\w*", part)
            if words:
                names.add(words[-1].lower())
    names |= {m.lower() for m in _LABEL.findall(text)}
    return names


@dataclass
class Call:
    name: str
    kind: str  # "instruction", "function" or "either"
    optional_args: tuple[str, ...]
    file: Path
    line: int


def _call_args(text: str, start: int) -> str:
    """Text of a procedure call's arguments, up to the ';' that ends the statement."""
    end = text.find(";", start)
    return text[start : end if end >= 0 else len(text)]


def _func_args(text: str, open_paren: int) -> str:
    depth = 0
    for i in range(open_paren, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return text[open_paren + 1 : i]
    return text[open_paren + 1 :]


def _top_level_options(args: str) -> tuple[str, ...]:
    # Drop nested calls so that CRobT(\Tool:=t) inside MoveL is not taken as a MoveL argument.
    previous = None
    while previous != args:
        previous, args = args, _PARENS.sub("", args)
    return tuple(_OPT_ARG.findall(args))


_OPERATOR_WORDS = {"and", "or", "xor", "not", "div", "mod", "return", "to", "from", "step", "if", "elseif",
                   "while", "test", "case", "raise", "then", "else", "do"}
_LAST_WORD = re.compile(r"(\w+)$")


def _after_operand(text: str, start: int) -> bool:
    before = text[:start].rstrip(" \t")
    if not before:
        return False
    if before[-1] in ')"}':
        return True
    word = _LAST_WORD.search(before[-40:])
    return word is not None and word.group(1).lower() not in _OPERATOR_WORDS


def calls_in(text: str, path: Path) -> list[Call]:
    body = _RECORD_BODY.sub("", text)
    out: list[Call] = []
    statement_starts: set[int] = set()
    for m in _STMT_START.finditer(body):
        name = m.group(1)
        if name.lower() in KEYWORDS:
            continue
        nxt = body[m.end(1) :].lstrip(" \t\n")[:1]
        # A call is followed by ';', '\\' or its first argument (which may start with
        # '(').  Assignments, labels, component or element access and expression
        # continuations are not calls.
        if not nxt or nxt in ":={.<>+-*/,)|]":
            continue
        statement_starts.add(m.start(1))
        line = body.count("\n", 0, m.start(1)) + 1
        args = _call_args(body, m.end(1))
        # "Name (" at a line start is a procedure call with a parenthesised first
        # argument, or a function call on a continuation line: either is fine.
        kind = "either" if nxt == "(" else "instruction"
        out.append(Call(name, kind, _top_level_options(args), path, line))
    for m in _FUNC_CALL.finditer(body):
        name = m.group(1)
        if name.lower() in KEYWORDS or m.start(1) in statement_starts:
            continue
        line = body.count("\n", 0, m.start(1)) + 1
        args = _func_args(body, m.end(0) - 1)
        # Right after an operand (`)`, a value, a name that is not an operator word) no expression can go on: this
        # is the statement of a compact IF, `IF IsFile(f) RemoveFile(f);` — a procedure call with a parenthesised
        # argument, or a function: either is fine.
        kind = "either" if _after_operand(body, m.start(1)) else "function"
        out.append(Call(name, kind, _top_level_options(args), path, line))
    return out


@dataclass
class RepoScan:
    repo: str
    declared: set[str] = field(default_factory=set)
    calls: list[Call] = field(default_factory=list)

    def undeclared_calls(self) -> list[Call]:
        return [c for c in self.calls if c.name.lower() not in self.declared]


def scan_corpus(root: Path) -> list[RepoScan]:
    """One RepoScan per top-level repository folder of the corpus."""
    scans = []
    for repo_dir in sorted(p for p in root.iterdir() if p.is_dir()):
        scan = RepoScan(repo_dir.name)
        texts = []
        for f in sorted(repo_dir.rglob("*")):
            if f.is_file() and f.suffix.lower() in RAPID_SUFFIXES:
                text = clean(f.read_bytes().decode("latin-1"))
                texts.append((f, text))
                scan.declared |= declared_names(text)
        for f, text in texts:
            scan.calls.extend(calls_in(text, f))
        scans.append(scan)
    return scans
