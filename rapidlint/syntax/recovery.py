"""Error recovery: every syntax error of a file in one run, each explained in RAPID terms.

Used only when the fast whole-file parse fails. The file is cut into pieces at the module level — module
headers, runs of declarations, routines (``PROC``/``FUNC``/``TRAP`` … ``END…``) — by looking at tokens only, so
that a damaged routine cannot swallow its neighbours. Each piece is parsed on its own by the LALR driver, which
takes a snapshot at every statement boundary. At a bad token the recovery, in this order:

1. replaces operators of other languages (``==`` ``!=`` ``&&`` ``||``) by their RAPID spelling and goes on;
2. inserts a missing ``;``, ``THEN``, ``DO``, ``,`` or a missing block end (``ENDIF`` …) when that lets the
   parse continue;
3. drops a stray block end (``ENDIF`` with no ``IF``) or a bad character;
4. otherwise returns to the last statement boundary and skips to the end of the broken statement, keeping an
   ``IF``/``WHILE``/``FOR`` header's block open so its ``ENDIF`` still matches.

Foreign comments (``//``, ``/* */``) and foreign error handling (``TRY``/``CATCH``, ``ON ERROR``) are recognised
before parsing and reported once each. Only the first error of a statement is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

from rapidlint.source import SourceFile
from rapidlint.syntax import ast
from rapidlint.syntax import problems as P
from rapidlint.syntax.ast import Span
from rapidlint.syntax.lalr import Driver, ParseFailure
from rapidlint.syntax.lexer import Tok
from rapidlint.syntax.problems import SyntaxProblem

MAX_PROBLEMS_PER_FILE = 500

ROUTINE_START = {"PROC", "FUNC", "TRAP"}
ROUTINE_END = {"ENDPROC": "PROC", "ENDFUNC": "FUNC", "ENDTRAP": "TRAP"}
BLOCK_OPEN = {"IF": "ENDIF", "FOR": "ENDFOR", "WHILE": "ENDWHILE", "TEST": "ENDTEST", "RECORD": "ENDRECORD"}
BLOCK_END = {"ENDIF", "ENDFOR", "ENDWHILE", "ENDTEST", "ENDRECORD"}
# Tokens after which the parser stands between two statements: snapshots are taken there.
SYNC_AFTER = {"SEMICOLON", "THEN", "DO", "ELSE", "ENDIF", "ENDFOR", "ENDWHILE", "ENDTEST", "COLON", "ENDRECORD"}
# Tokens that start a module item: recovery can go back to them to skip a whole broken RECORD.
BRACE_CLOSER = {"IF": "ENDIF", "ELSEIF": "ENDIF", "WHILE": "ENDWHILE", "FOR": "ENDFOR"}
ITEM_START = {"RECORD", "ALIAS", "LOCAL", "TASK", "VAR", "PERS", "CONST"}
# Tokens that start a statement or a clause: panic-mode skipping stops before them when they begin a line.
LINE_SYNC = {
    "IF", "ELSEIF", "ELSE", "ENDIF", "FOR", "ENDFOR", "WHILE", "ENDWHILE", "TEST", "CASE", "DEFAULT", "ENDTEST",
    "GOTO", "RETURN", "RAISE", "EXIT", "RETRY", "TRYNEXT", "CONNECT", "ERROR", "BACKWARD", "UNDO", "ENDPROC",
    "ENDFUNC", "ENDTRAP", "VAR", "PERS", "CONST", "NAME", "PLACEHOLDER",
}

RAPID_SPELLING = {
    "SEMICOLON": "`;`", "COMMA": "`,`", "LPAR": "`(`", "RPAR": "`)`", "LSQB": "`[`", "RSQB": "`]`",
    "LBRACE": "`{`", "RBRACE": "`}`", "COLON": "`:`", "DOT": "`.`", "BACKSLASH": "`\\`", "VBAR": "`|`",
    "QMARK": "`?`", "PERCENT": "`%`", "REL_OP": "a comparison", "ADD_OP": "`+`/`-`", "STAR": "`*`",
    "SLASH": "`/`", "NAME": "a name", "NUMBER": "a number", "STRING": "a string", "PLACEHOLDER": "a placeholder",
    "$END": "the end of the file",
}
FOREIGN_OPERATORS = {
    "==": ("REL_OP", "=", "RAPID compares with a single `=`"),
    "!=": ("REL_OP", "<>", "RAPID writes 'not equal' as `<>`"),
    "&&": ("AND", "AND", "RAPID's logical and is the keyword `AND`"),
    "||": ("OR", "OR", "RAPID's logical or is the keyword `OR`"),
}
FOREIGN_KEYWORDS = {
    "ELSIF": "ELSEIF", "ELIF": "ELSEIF", "ELSE_IF": "ELSEIF", "ELSEIF_": "ELSEIF",
    "END_IF": "ENDIF", "END_FOR": "ENDFOR", "END_WHILE": "ENDWHILE", "END_TEST": "ENDTEST", "END_CASE": "ENDTEST",
    "END_PROC": "ENDPROC", "END_FUNC": "ENDFUNC", "END_TRAP": "ENDTRAP", "END_MODULE": "ENDMODULE",
    "END_RECORD": "ENDRECORD", "ENDFUNCTION": "ENDFUNC", "END_FUNCTION": "ENDFUNC", "ENDPROCEDURE": "ENDPROC",
    "END_PROCEDURE": "ENDPROC",
}
FOREIGN_KEYWORD_HINT = ("RAPID's keywords are one word: ELSEIF, ENDIF, ENDFOR, ENDWHILE, ENDTEST, ENDPROC, ENDFUNC, "
                        "ENDTRAP, ENDMODULE")
FOREIGN_ERROR_WORDS = {"TRY", "CATCH", "ENDTRY", "END_TRY", "FINALLY", "EXCEPT", "THROW"}
ERROR_HANDLER_HINT = (
    "RAPID has no TRY/CATCH: put an ERROR handler at the end of the routine, before ENDPROC — "
    "`ERROR IF ERRNO = ERR_X THEN … RETRY; ENDIF` — and use RAISE to pass an error on"
)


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


class _Retokenized(Exception):
    """A repair that changes the tokens of a piece: parse it again with ``tokens``, reporting ``problems``."""

    def __init__(self, tokens: list[Tok], problems: list[SyntaxProblem]) -> None:
        super().__init__("parse the piece again")
        self.tokens = tokens
        self.problems = problems


@dataclass(slots=True)
class _Chunk:
    kind: str  # 'module_open', 'module_items', 'routine_chunk', 'endmodule'
    tokens: list[Tok]


class _Recovery:
    def __init__(self, parser, source: SourceFile) -> None:
        self.parser = parser
        self.source = source
        self.lines = source.lines
        self.problems: list[SyntaxProblem] = []
        self.in_try = False
        self.glued: set[int] = set()  # offsets where a pasted MODULE header was split off the word before it
        self.reported: list[SyntaxProblem] = []  # findings of the repairs that made a piece be parsed again
        self.sync_here = False  # a repair left the parser between two statements
        self.lost_spans: list[tuple[int, int]] = []  # text that recovery skipped, in file order
        self.spelling = {name: f"`{literal}`" for literal, name in parser.punct_types.items()}

    # -- reporting --------------------------------------------------------------------------------------------
    def span(self, start: int, end: int) -> Span:
        return Span(start, max(end, start), self.lines)

    def report(self, kind: str, message: str, start: int, end: int, hint: str | None = None,
               fix: tuple[int, int, str] | None = None, fix_title: str | None = None) -> None:
        if len(self.problems) < MAX_PROBLEMS_PER_FILE:
            self.problems.append(SyntaxProblem(kind, message, self.span(start, end), hint, None, fix, fix_title))

    def line(self, offset: int) -> int:
        return self.lines.line_col(offset)[0]

    # -- pre-filtering of constructs from other languages ---------------------------------------------------
    def prefilter(self, tokens: list[Tok]) -> list[Tok]:
        out: list[Tok] = []
        i = 0
        n = len(tokens)
        line_of = self.line
        # Routine names the file declares: `try "init";` calls a user PROC named try, it is not TRY/CATCH.
        routines = {tokens[k + 1].value.upper() for k in range(n - 1)
                    if tokens[k].type in ROUTINE_START and tokens[k + 1].type == "NAME"}
        while i < n:
            tok = tokens[i]
            if tok.type == "NAME" and self.glued_module(tokens, i):
                cut = tok.start_pos + len(tok.value) - len("MODULE")
                head, module_tok = tok.value[:-len("MODULE")], Tok("MODULE", tok.value[-len("MODULE"):], cut, tok.end_pos)
                name = tokens[i + 1]
                self.report(P.UNEXPECTED_TOKEN, f"`MODULE {name.value}` starts in the middle of line "
                            f"{line_of(tok.start_pos)}, glued to `{head}`: the text of a second module was pasted "
                            "into this one", tok.start_pos, name.end_pos,
                            f"put module {name.value} in a file of its own, and restore the text it cut in two "
                            "(the rest follows its ENDMODULE)")
                self.glued.add(cut)
                out.append(Tok("NAME", head, tok.start_pos, cut))
                out.append(module_tok)
                i += 1
                continue
            first_on_line = not out or line_of(out[-1].end_pos) != line_of(tok.start_pos)
            nxt = tokens[i + 1] if i + 1 < n else None
            # `//` comment: drop the rest of the line.
            if tok.type == "SLASH" and nxt is not None and nxt.type in ("SLASH", "STAR") and nxt.start_pos == tok.end_pos:
                if nxt.type == "SLASH":
                    line = line_of(tok.start_pos)
                    j = i
                    while j < n and line_of(tokens[j].start_pos) == line:
                        j += 1
                    self.report(P.FOREIGN_COMMENT, "`//` does not start a comment in RAPID", tok.start_pos,
                                nxt.end_pos, "RAPID comments start with `!` and run to the end of the line",
                                (tok.start_pos, nxt.end_pos, "!"), "Replace `//` with `!`")
                else:  # /* … */
                    j = i + 2
                    while j + 1 < n and not (tokens[j].type == "STAR" and tokens[j + 1].type == "SLASH"):
                        j += 1
                    j = min(j + 2, n)
                    self.report(P.FOREIGN_COMMENT, "`/* … */` block comments do not exist in RAPID",
                                tok.start_pos, tokens[j - 1].end_pos,
                                "write each comment line with `!` at its start")
                i = j
                continue
            if tok.type == "BADCHAR" and tok.value == "#" and first_on_line:
                line = line_of(tok.start_pos)
                j = i
                while j < n and line_of(tokens[j].start_pos) == line:
                    j += 1
                self.report(P.FOREIGN_COMMENT, "`#` does not start a comment in RAPID", tok.start_pos, tok.end_pos,
                            "RAPID comments start with `!`", (tok.start_pos, tok.end_pos, "!"), "Replace `#` with `!`")
                i = j
                continue
            # TRY / CATCH / ON ERROR: report, drop the keyword line, keep the statements inside.
            if (first_on_line and tok.type == "NAME" and tok.value.upper() in FOREIGN_ERROR_WORDS
                    and not self.is_call(tokens, i, routines)):
                word = tok.value.upper()
                if word == "THROW":
                    j = i
                    while j < n and tokens[j].type != "SEMICOLON":
                        j += 1
                    self.report(P.FOREIGN_ERROR_HANDLING, "`throw` is not RAPID", tok.start_pos, tok.end_pos,
                                "raise an error with `RAISE ERR_X;` (book your own number with BookErrNo)")
                    i = j + 1
                    continue
                line = line_of(tok.start_pos)
                j = i + 1
                while j < n and line_of(tokens[j].start_pos) == line and tokens[j].type in (
                        "LBRACE", "RBRACE", "LPAR", "RPAR", "NAME", "COLON", "SEMICOLON"):
                    j += 1
                # One finding per TRY … ENDTRY construct: CATCH/FINALLY/ENDTRY after a TRY are part of it.
                if word == "TRY" or not self.in_try:
                    self.report(P.FOREIGN_ERROR_HANDLING,
                                f"`{tok.value}` is not RAPID: RAPID has no TRY/CATCH blocks",
                                tok.start_pos, tok.end_pos, ERROR_HANDLER_HINT)
                self.in_try = word not in ("ENDTRY", "END_TRY")
                i = j
                continue
            if (first_on_line and tok.type == "NAME" and tok.value.upper() == "ON" and nxt is not None
                    and nxt.type == "ERROR" and line_of(nxt.start_pos) == line_of(tok.start_pos)):
                line = line_of(tok.start_pos)
                j = i
                while j < n and line_of(tokens[j].start_pos) == line:
                    j += 1
                self.report(P.FOREIGN_ERROR_HANDLING, "`ON ERROR` is not RAPID", tok.start_pos, nxt.end_pos,
                            ERROR_HANDLER_HINT)
                i = j
                continue
            # END_IF, ELSIF, END_PROC …: keywords of other languages (or RAPID's written apart) that stand where
            # RAPID's keyword belongs; one finding each, read as the keyword.
            keyword = self.foreign_keyword(tokens, i) if first_on_line and tok.type == "NAME" else None
            if keyword is not None:
                self.report(P.UNEXPECTED_TOKEN, f"`{tok.value}` is not a RAPID keyword: write {keyword}",
                            tok.start_pos, tok.end_pos, FOREIGN_KEYWORD_HINT,
                            (tok.start_pos, tok.end_pos, keyword), f"Replace `{tok.value}` with {keyword}")
                out.append(Tok(keyword, tok.value, tok.start_pos, tok.end_pos))
                i += 1
                continue
            # `...` / `…` standing for left-out code: one placeholder token, reported by the template-token rule.
            if (tok.type == "DOT" and i + 2 < n and tokens[i + 1].type == "DOT" and tokens[i + 2].type == "DOT"
                    and tokens[i + 1].start_pos == tok.end_pos and tokens[i + 2].start_pos == tokens[i + 1].end_pos):
                out.append(Tok("PLACEHOLDER", "...", tok.start_pos, tokens[i + 2].end_pos))
                i += 3
                continue
            if tok.type == "BADCHAR" and tok.value == "\u2026":
                out.append(Tok("PLACEHOLDER", tok.value, tok.start_pos, tok.end_pos))
                i += 1
                continue
            # {{template}} tokens: one placeholder token, reported by the template-token rule.
            if tok.type == "LBRACE" and nxt is not None and nxt.type == "LBRACE" and nxt.start_pos == tok.end_pos:
                j = i + 2
                while j + 1 < n and not (tokens[j].type == "RBRACE" and tokens[j + 1].type == "RBRACE"):
                    j += 1
                if j + 1 < n:
                    end = tokens[j + 1].end_pos
                    out.append(Tok("PLACEHOLDER", self.source.text[tok.start_pos:end], tok.start_pos, end))
                    i = j + 2
                    continue
            out.append(tok)
            i += 1
        return out

    def foreign_keyword(self, tokens: list[Tok], i: int) -> str | None:
        """The RAPID keyword that the name at ``tokens[i]`` (first on its line) stands for: `END_IF` alone on its
        line (a `;` may follow), `ELSIF cond THEN`."""
        tok = tokens[i]
        word = FOREIGN_KEYWORDS.get(tok.value.upper())
        if word is None:
            return None
        line = self.line(tok.start_pos)
        rest = []
        for t in tokens[i + 1:i + 200]:
            if self.line(t.start_pos) != line:
                break
            rest.append(t.type)
        if word == "ELSEIF":
            return word if "THEN" in rest else None
        return word if rest in ([], ["SEMICOLON"]) else None

    def is_call(self, tokens: list[Tok], i: int, routines: set[str]) -> bool:
        """Whether the word at ``tokens[i]`` (TRY, CATCH, …) is a call of a procedure of that name: one the file
        declares, or one written as RAPID calls are — followed on its line by an argument or by `;`."""
        word = tokens[i].value.upper()
        if i + 1 >= len(tokens):
            return False
        nxt = tokens[i + 1]
        if self.line(nxt.start_pos) != self.line(tokens[i].end_pos):
            return False  # alone on its line: `TRY`, `CATCH`, `FINALLY` of another language
        if word in routines and nxt.type not in ("LBRACE", "COLON"):
            return True
        if word == "THROW":
            return False
        if nxt.type in ("STRING", "NUMBER", "BACKSLASH", "SEMICOLON"):
            return True
        after = tokens[i + 2] if i + 2 < len(tokens) else None
        return nxt.type == "NAME" and after is not None and after.type in ("SEMICOLON", "COMMA", "BACKSLASH")

    def glued_module(self, tokens: list[Tok], i: int) -> bool:
        """A name that ends in MODULE followed on its line by a lone name (`ERR_XMODULE Other`): a module header
        pasted at the cursor in the middle of a line, glued to the word before it."""
        tok = tokens[i]
        if len(tok.value) <= len("MODULE") or not tok.value.upper().endswith("MODULE") or i + 1 >= len(tokens):
            return False
        name = tokens[i + 1]
        line = self.line(tok.start_pos)
        if name.type != "NAME" or self.line(name.start_pos) != line:
            return False
        after = tokens[i + 2] if i + 2 < len(tokens) else None
        return after is None or self.line(after.start_pos) != line or after.type == "LPAR"

    def stale_tail(self, tokens: list[Tok]) -> list[Tok]:
        """Drop, and report once, what follows the ENDMODULE of the file's last module when it holds no module
        of its own: the end of an older version of the file left behind by an editor, or the rest of a module
        that a pasted module cut in two."""
        last_module = max((k for k, t in enumerate(tokens) if t.type == "MODULE"), default=None)
        if last_module is None:
            return tokens
        end = next((k for k in range(last_module + 1, len(tokens)) if tokens[k].type == "ENDMODULE"), None)
        if end is None or end + 1 >= len(tokens):
            return tokens
        first, last = tokens[end + 1], tokens[-1]
        a, b = self.line(first.start_pos), self.line(last.end_pos)
        where = f"line {a}" if a == b else f"lines {a}-{b}"
        if self.glued:
            why = "the rest of the module that the pasted module cut in two"
        else:
            why = "left over after the module's end, as when an editor saves over a longer file"
        self.report(P.UNEXPECTED_TOKEN, f"text after ENDMODULE (line {self.line(tokens[end].start_pos)}): "
                    f"{where} are {why}", first.start_pos, first.end_pos,
                    "delete everything after ENDMODULE, or move what is still needed inside the module",
                    (tokens[end].end_pos, len(self.source.text), "\n"), "Delete the text after ENDMODULE")
        return tokens[:end + 1]

    # -- cutting the file into pieces -----------------------------------------------------------------------
    def chunks(self, tokens: list[Tok]) -> list[_Chunk]:
        chunks: list[_Chunk] = []
        i, n = 0, len(tokens)
        while i < n:
            tok = tokens[i]
            kind = tok.type
            if kind == "MODULE":
                j = i + 1
                if j < n and tokens[j].type == "NAME":
                    j += 1
                    if j < n and tokens[j].type == "LPAR":
                        k = j + 1
                        while k < n and tokens[k].type in ("NAME", "COMMA"):
                            k += 1
                        j = k + 1 if k < n and tokens[k].type == "RPAR" else k
                chunks.append(_Chunk("module_open", tokens[i:j]))
                i = j
            elif kind == "ENDMODULE":
                chunks.append(_Chunk("endmodule", [tok]))
                i += 1
            elif kind in ROUTINE_START or (kind == "LOCAL" and i + 1 < n and tokens[i + 1].type in ROUTINE_START):
                j = i + (2 if kind == "LOCAL" else 1)
                while j < n and tokens[j].type not in ROUTINE_END and tokens[j].type not in ROUTINE_START \
                        and tokens[j].type not in ("MODULE", "ENDMODULE") \
                        and not (tokens[j].type == "LOCAL" and j + 1 < n and tokens[j + 1].type in ROUTINE_START):
                    j += 1
                if j < n and tokens[j].type in ROUTINE_END:
                    j += 1
                chunks.append(_Chunk("routine_chunk", tokens[i:j]))
                i = j
            else:
                j = i
                while j < n and tokens[j].type not in ROUTINE_START and tokens[j].type not in ("MODULE", "ENDMODULE") \
                        and not (tokens[j].type == "LOCAL" and j + 1 < n and tokens[j + 1].type in ROUTINE_START):
                    j += 1
                chunks.append(_Chunk("module_items", tokens[i:j]))
                i = j
        return chunks

    # -- parsing one piece with recovery --------------------------------------------------------------------
    def parse_chunk(self, chunk: _Chunk):
        """Parse one piece; when a repair needs different tokens (`ELSE IF` read as ELSEIF), parse it again with
        them, keeping only the findings of the last pass."""
        problems_at, lost_at = len(self.problems), len(self.lost_spans)
        self.reported = []
        for _ in range(20):
            try:
                return self._parse_chunk(chunk)
            except _Retokenized as again:
                del self.problems[problems_at:]
                del self.lost_spans[lost_at:]
                self.reported.extend(again.problems)
                chunk = _Chunk(chunk.kind, again.tokens)
        return self._parse_chunk(chunk)

    def _parse_chunk(self, chunk: _Chunk):
        tokens = chunk.tokens
        for problem in self.reported:
            if len(self.problems) < MAX_PROBLEMS_PER_FILE:
                self.problems.append(problem)
        tables = self.parser.tables
        driver = Driver(tables, chunk.kind)
        checkpoint = (driver.copy(), 0)
        i, n = 0, len(tokens)
        quiet_until = -1  # errors before this token index belong to a statement already reported
        errors = 0
        self.lost = 0
        self.braces: list[str] = []  # closers of the blocks opened with `{`
        self.brace_reported = False
        self.item_points: dict[int, Driver] = {0: checkpoint[0]}  # module items' starts (RECORD, ALIAS, data)
        self.params = self.parameter_range(tokens) if chunk.kind == "routine_chunk" else None
        self.param_points: dict[int, Driver] = {}
        self.commas = None  # (statement start, finding, [(offset, token)]) of the missing commas reported
        self.end_word(chunk, tokens)
        while i < n:
            tok = tokens[i]
            if self.params is not None and self.params[0] <= i - 1 < self.params[1] and \
                    tokens[i - 1].type in ("LPAR", "COMMA", "BACKSLASH", "VBAR", "SEMICOLON"):
                self.param_points[i] = driver.copy()
            try:
                driver.feed(tok)
            except ParseFailure as failure:
                errors += 1
                if errors > 200:
                    break
                self.sync_here = False
                i, driver, quiet_until = self.recover_token(tokens, i, driver, failure, checkpoint, quiet_until)
                if i <= checkpoint[1] or self.sync_here:
                    checkpoint = (driver.copy(), i)
                continue
            i += 1
            if tok.type in SYNC_AFTER or (i < n and tokens[i].type in ("ERROR", "BACKWARD", "UNDO")) or (
                    tok.type in ("RPAR", "NAME") and i < n and self.line(tokens[i].start_pos) != self.line(tok.end_pos)
                    and not driver.expected() & {"SEMICOLON", "COMMA"}):
                checkpoint = (driver.copy(), i)
                if i < n and tokens[i].type in ITEM_START:
                    self.item_points[i] = checkpoint[0]
        result = self.finish_chunk(chunk, driver, tokens)
        if result is None:
            self.lost = max(self.lost, 1)
            self.mark_lost(tokens, 0, n)
        # A routine counts as damaged only when text was skipped; a repaired `==` or an inserted `;` loses nothing.
        return result, self.lost

    def finish_chunk(self, chunk: _Chunk, driver: Driver, tokens: list[Tok]):
        last = tokens[-1] if tokens else None
        for _ in range(100):
            try:
                return driver.finish(last)
            except ParseFailure as failure:
                if "SEMICOLON" in failure.expected and last is not None:
                    self.report(P.MISSING_SEMICOLON, "expected `;` at the end of the statement", last.start_pos,
                                last.end_pos, "every RAPID statement and declaration ends with `;`",
                                (last.end_pos, last.end_pos, ";"), "Insert `;`")
                    try:
                        driver.feed(Tok("SEMICOLON", ";", last.end_pos, last.end_pos))
                        continue
                    except ParseFailure:
                        return None
                closer = self.closer_for(failure.expected)
                if closer is not None and self.open_block(tokens, len(tokens), closer) is None:
                    closer = None  # LALR state merging offers a closer, but no such block is open
                if closer is None:
                    end = last.end_pos if last else 0
                    if chunk.kind == "routine_chunk" and {"ENDPROC", "ENDFUNC", "ENDTRAP"} & failure.expected:
                        head = next((t for t in tokens if t.type in ROUTINE_START), tokens[0])
                        name = next((t.value for t in tokens if t.type == "NAME"), "?")
                        end_kw = "END" + head.type
                        self.report(P.UNCLOSED_BLOCK, f"{head.type} {name} has no {end_kw}", head.start_pos,
                                    head.end_pos, f"close the routine with {end_kw} before the next routine or "
                                    "ENDMODULE", (end, end, f"\n{end_kw}"), f"Insert {end_kw}")
                        try:
                            driver.feed(Tok(end_kw, end_kw, end, end))
                        except ParseFailure:
                            return None
                        continue
                    self.report(P.UNEXPECTED_TOKEN, f"unexpected end of input; expected "
                                f"{expected_text(failure.expected)}", end, end)
                    return None
                opener = self.open_block(tokens, len(tokens), closer)
                where = opener.start_pos if opener else (last.end_pos if last else 0)
                self.report(P.UNCLOSED_BLOCK, f"{closer[3:]} block has no {closer}", where,
                            opener.end_pos if opener else where, f"add {closer} where the block ends")
                try:
                    driver.feed(Tok(closer, closer, last.end_pos if last else 0, last.end_pos if last else 0))
                except ParseFailure:
                    return None
        return None

    @staticmethod
    def closer_for(expected: frozenset[str]) -> str | None:
        for closer in ("ENDIF", "ENDFOR", "ENDWHILE", "ENDTEST", "ENDRECORD"):
            if closer in expected:
                return closer
        return None

    def open_block(self, tokens: list[Tok], upto: int, closer: str) -> Tok | None:
        """The innermost still-open block opener before ``tokens[upto]`` whose end keyword is ``closer``."""
        stack: list[Tok] = []
        for tok in tokens[:upto]:
            t = tok.type
            if t in ("FOR", "WHILE", "TEST", "RECORD"):
                stack.append(tok)
            elif t == "IF":
                stack.append(tok)
            elif t == "THEN":
                pass
            elif t in BLOCK_END:
                for k in range(len(stack) - 1, -1, -1):
                    if BLOCK_OPEN.get(stack[k].type) == t:
                        del stack[k:]
                        break
        for tok in reversed(stack):
            if BLOCK_OPEN.get(tok.type) == closer:
                return tok
        return None

    def recover_token(self, tokens, i, driver, failure, checkpoint, quiet_until):
        tok = tokens[i]
        prev = tokens[i - 1] if i else None
        expected = failure.expected
        loud = i >= quiet_until

        def note(kind, message, start, end, hint=None, fix=None, fix_title=None):
            if loud:
                self.report(kind, message, start, end, hint, fix, fix_title)

        # 1. operators of other languages
        if tok.value in FOREIGN_OPERATORS:
            ttype, value, why = FOREIGN_OPERATORS[tok.value]
            probe = driver.copy()
            try:
                probe.feed(Tok(ttype, value, tok.start_pos, tok.end_pos))
            except ParseFailure:
                probe = None
            note(P.FOREIGN_OPERATOR, f"`{tok.value}` is not a RAPID operator", tok.start_pos, tok.end_pos,
                 f"{why}: write `{value}`", (tok.start_pos, tok.end_pos, value), f"Replace `{tok.value}` with `{value}`")
            if probe is not None:
                return i + 1, probe, quiet_until
            return self.panic(tokens, i, checkpoint)

        if tok.type == "BADSTRING":
            note(P.UNTERMINATED_STRING, "string is not closed on its line", tok.start_pos, tok.end_pos,
                 'end the string with `"` on the same line (write `""` for a quote inside it)',
                 (tok.end_pos, tok.end_pos, '"'), 'Insert the closing `"`')
            fixed = Tok("STRING", tok.value + '"', tok.start_pos, tok.end_pos)
            probe = driver.copy()
            try:
                probe.feed(fixed)
                # The string swallowed the rest of the line, `;` included: the next error is part of this one.
                return i + 1, probe, max(quiet_until, i + 2)
            except ParseFailure:
                return self.panic(tokens, i, checkpoint)

        if tok.type == "BADCHAR":
            note(P.BAD_CHARACTER, f"unexpected character `{tok.value}`", tok.start_pos, tok.end_pos,
                 "this character has no meaning in RAPID outside strings and comments")
            self.lost += 1
            self.mark_lost(tokens, i, i + 1)
            # Whatever else goes wrong in this statement follows from the bad character.
            j = i
            while j < len(tokens) and tokens[j].type != "SEMICOLON":
                j += 1
            return i + 1, driver, max(quiet_until, j + 1)

        # `IF cond {` … `}`: a brace block is one defect, repaired as THEN … ENDIF (DO … ENDWHILE/ENDFOR)
        if tok.type in ("LBRACE", "RBRACE") or self.brace_at(tokens, checkpoint[1], i) is not None:
            repaired = self.brace_block(tokens, i, driver, checkpoint, note)
            if repaired is not None:
                return repaired[0], repaired[1], quiet_until

        # 2. insertions
        new_line = prev is not None and self.line(prev.end_pos) != self.line(tok.start_pos)
        candidates = []
        if "SEMICOLON" in expected and (new_line or tok.type in LINE_SYNC - {"NAME"}):
            candidates.append("SEMICOLON")
        for kw in ("THEN", "DO"):
            if kw in expected:
                candidates.append(kw)
        if "COMMA" in expected and not new_line and tok.type in ("NAME", "NUMBER", "STRING", "LSQB"):
            candidates.append("COMMA")
        if tok.type in ROUTINE_END or tok.type in ("ELSE", "ELSEIF", "CASE", "DEFAULT", "ERROR", "BACKWARD",
                                                    "UNDO", "ENDMODULE") or tok.type in BLOCK_END:
            closer = self.closer_for(expected)
            if closer and closer != tok.type:
                candidates.append(closer)
        at = prev.end_pos if prev is not None else tok.start_pos
        for cand in candidates:
            probe = driver.copy()
            try:
                probe.feed(Tok(cand, "", at, at))
                probe.feed(tok)
            except ParseFailure:
                continue
            if cand == "SEMICOLON":
                note(P.MISSING_SEMICOLON, "expected `;` at the end of the statement", prev.start_pos, prev.end_pos,
                     "every RAPID statement and declaration ends with `;`", (at, at, ";"), "Insert `;`")
            elif cand in ("THEN", "DO"):
                head = self.header_keyword(tokens, i, cand)
                what = f"the {head} condition" if cand == "THEN" or head == "WHILE" else f"the {head} loop header"
                note(P.MISSING_KEYWORD, f"expected {cand} after {what}", at, at,
                     f"write `{cand}` at the end of the {head} line", (at, at, f" {cand}"), f"Insert {cand}")
            elif cand == "COMMA":
                if not self.more_commas(checkpoint[1], at, tok):
                    note(P.UNEXPECTED_TOKEN, f"expected `,` before {describe(tok)}", at, tok.start_pos,
                         "arguments are separated by commas (an optional `\\Arg` may follow without one)",
                         (at, at, ","), "Insert `,`")
                    if loud and self.problems:
                        self.commas = (checkpoint[1], self.problems[-1], [(at, describe(tok))])
            else:
                opener = self.open_block(tokens, i, cand)
                where = opener or tok
                hint = f"add {cand} where the {cand[3:]} block ends"
                else_if = self.else_if(tokens, opener, i) if opener is not None and opener.type == "IF" else None
                if else_if is not None:
                    # The defect is the `ELSE IF` line, not the IF that it leaves open: report it there and read
                    # the piece again with ELSEIF, so the statements after the IF stay where they were written.
                    a, b = else_if
                    problem = SyntaxProblem(
                        P.UNCLOSED_BLOCK, "`ELSE IF` opens a nested IF that is never closed: RAPID writes ELSEIF "
                        "as one word", self.span(a.start_pos, b.end_pos),
                        "write ELSEIF (one word); `ELSE IF` would need its own ENDIF", None,
                        (a.start_pos, b.end_pos, "ELSEIF"), "Replace `ELSE IF` with `ELSEIF`")
                    k = tokens.index(a)
                    merged = tokens[:k] + [Tok("ELSEIF", "ELSEIF", a.start_pos, b.end_pos)] + tokens[k + 2:]
                    raise _Retokenized(merged, [problem] if loud else [])
                else:
                    note(P.UNCLOSED_BLOCK, f"{cand[3:]} is not closed: expected {cand} before {describe(tok)} on "
                         f"line {self.line(tok.start_pos)}", where.start_pos, where.end_pos, hint)
            return i + 1, probe, max(quiet_until, i + 1) if cand not in ("SEMICOLON",) else quiet_until

        # `VAR num{3} a;`: the dimensions before the name — one finding, read in RAPID's order
        reordered = self.dims_before_name(tokens, i, checkpoint, note)
        if reordered is not None:
            return reordered[0], reordered[1], quiet_until

        # a broken parameter: one finding, the parameter becomes a placeholder and the header goes on
        if self.params is not None and self.params[0] < i <= self.params[1]:
            repaired = self.broken_parameter(tokens, i, failure, note, driver, quiet_until)
            if repaired is not None:
                return repaired

        # `RECORD name` `ENDRECORD`: a record needs a component; the whole definition is one unit
        if tok.type == "ENDRECORD":
            opener = self.open_block(tokens, i, "ENDRECORD")
            if opener is not None:
                k = tokens.index(opener)
                k = k - 1 if k and tokens[k - 1].type == "LOCAL" else k
                point = self.item_points.get(k)
                if point is not None:
                    name = tokens[k + 2].value if k + 2 < len(tokens) and tokens[k + 2].type == "NAME" else \
                        (tokens[k + 1].value if tokens[k + 1].type == "NAME" else "")
                    note(P.UNEXPECTED_TOKEN, f"RECORD {name} has no components".replace("  ", " "),
                         opener.start_pos, opener.end_pos, "declare at least one component (`num x;`) before "
                         "ENDRECORD, or delete the RECORD")
                    self.lost += 1
                    self.mark_lost(tokens, k, i + 1)
                    self.sync_here = True
                    return i + 1, point.copy(), i + 1

        # 3. stray block ends
        if tok.type in BLOCK_END or tok.type in ROUTINE_END:
            if tok.type == "ENDIF":
                compact = self.compact_if_before(tokens, i)
                if compact is not None:
                    cond_end = self.condition_end(tokens, compact)
                    note(P.MISSING_KEYWORD, "expected THEN after the IF condition "
                         f"(the ENDIF on line {self.line(tok.start_pos)} has no IF)", cond_end.start_pos,
                         cond_end.end_pos, "without THEN, RAPID reads `IF cond statement;` as a one-line compact IF",
                         (cond_end.end_pos, cond_end.end_pos, " THEN"), "Insert THEN")
                    return i + 1, driver, quiet_until
            opener = tok.type[3:]
            self.lost += 1
            self.mark_lost(tokens, i, i + 1)
            note(P.UNMATCHED_END, f"{tok.value} without an open {opener}", tok.start_pos, tok.end_pos,
                 f"remove it, or add the {opener} it should close")
            return i + 1, driver, quiet_until

        # `x = 1;` — an assignment written with `=`
        if (tok.type == "REL_OP" and tok.value == "=" and checkpoint[1] < len(tokens)
                and tokens[checkpoint[1]].type == "NAME"
                and all(t.type in ("NAME", "DOT", "LBRACE", "RBRACE", "NUMBER", "COMMA")
                        for t in tokens[checkpoint[1]:i])):
            note(P.FOREIGN_OPERATOR, "RAPID assigns with `:=`, not `=`", tok.start_pos, tok.end_pos,
                 "write `name := value;` (`=` compares)")
            return self.panic(tokens, i, checkpoint)

        # 4. generic: explain and skip the statement
        what = expected_text(self.plausible(tokens, checkpoint[1], i, expected), self.spelling)
        if tok.type in ROUTINE_START or tok.type == "ENDMODULE" or tok.type == "MODULE":
            msg = f"unexpected {describe(tok)}"
        else:
            msg = f"unexpected {describe(tok)}" + (f"; expected {what}" if what else "")
        hint = None
        if tok.type == "NAME" and tok.value.upper() in ("ELSE_IF", "ELIF", "ELSIF"):
            hint = "RAPID writes ELSEIF as one word"
        elif tok.type == "NAME" and tok.value.upper() in ("END", "END_IF", "ENDPROCEDURE"):
            hint = "RAPID closes blocks with ENDIF, ENDFOR, ENDWHILE, ENDTEST, ENDPROC, ENDFUNC, ENDTRAP"
        elif tok.type == "LBRACE" or tok.type == "RBRACE":
            hint = "RAPID blocks are not written with braces: use IF … THEN … ENDIF, WHILE … DO … ENDWHILE"
        if hint is None:
            hint = self.declaration_form(tokens, checkpoint[1], i)
        note(P.UNEXPECTED_TOKEN, msg, tok.start_pos, tok.end_pos, hint)
        return self.panic(tokens, i, checkpoint)

    def declaration_form(self, tokens: list[Tok], start: int, i: int) -> str | None:
        """How the declaration broken at ``tokens[i]`` is written, when the statement is one."""
        head = tokens[start].type if start < len(tokens) else ""
        if head == "LOCAL" and start + 1 < len(tokens):
            head = tokens[start + 1].type
        if head == "ALIAS":
            return "an alias is written `ALIAS basetype name;` (`ALIAS num count;`)"
        if head in ("VAR", "PERS", "CONST", "TASK"):
            return "a declaration is written `VAR type name;`, `VAR type name{n} := value;`"
        if head == "NAME" and self.open_block(tokens, i, "ENDRECORD") is not None:
            return "a record component is written `type name;` (`num x;`)"
        return None

    @staticmethod
    def plausible(tokens, start: int, i: int, expected: frozenset[str]) -> frozenset[str]:
        """Drop what LALR state merging adds to the expected set but this statement cannot take."""
        head = tokens[start].type if start < len(tokens) else ""
        drop = set()
        if head not in ("IF", "ELSEIF"):
            drop.add("THEN")
        if head not in ("WHILE", "FOR"):
            drop.add("DO")
        if head != "FOR":
            drop.update({"TO", "STEP"})
        if head not in ("TEST", "CASE"):
            drop.update({"CASE", "DEFAULT", "ENDTEST"})
        depth = {"LPAR": 0, "LSQB": 0, "LBRACE": 0}
        closing = {"RPAR": "LPAR", "RSQB": "LSQB", "RBRACE": "LBRACE"}
        for t in tokens[start:i]:
            if t.type in depth:
                depth[t.type] += 1
            elif t.type in closing:
                depth[closing[t.type]] -= 1
        for close, open_ in closing.items():
            if depth[open_] <= 0:
                drop.add(close)
        kept = expected - drop
        return kept or expected

    def header_keyword(self, tokens, i, keyword: str) -> str:
        wanted = ("IF", "ELSEIF") if keyword == "THEN" else ("WHILE", "FOR")
        for k in range(i - 1, -1, -1):
            if tokens[k].type in wanted:
                return tokens[k].type
            if tokens[k].type in ("SEMICOLON", "THEN", "DO"):
                break
        return wanted[0]

    def condition_end(self, tokens, if_tok: Tok) -> Tok:
        """The last token on the line of ``if_tok`` (where THEN belongs)."""
        k = tokens.index(if_tok)
        line = self.line(if_tok.start_pos)
        while k + 1 < len(tokens) and self.line(tokens[k + 1].start_pos) == line:
            k += 1
        return tokens[k]

    def compact_if_before(self, tokens, i) -> Tok | None:
        """The nearest IF before ``i`` written without THEN (so it parsed as a compact IF)."""
        for k in range(i - 1, -1, -1):
            t = tokens[k]
            if t.type == "ENDIF":
                return None
            if t.type == "IF":
                line = self.line(t.start_pos)
                j = k + 1
                while j < i and self.line(tokens[j].start_pos) == line:
                    if tokens[j].type == "THEN":
                        return None
                    j += 1
                return t
        return None

    def panic(self, tokens, i, checkpoint):
        """Back to the last statement boundary; skip the broken statement, keeping a block header's block open."""
        self.lost += 1
        snapshot, start = checkpoint
        driver = snapshot.copy()
        n = len(tokens)
        head = tokens[start] if start < n else None
        j = max(i, start)
        line_of = self.line
        bad_line = line_of(tokens[i].start_pos) if i < n else -1
        while j < n:
            t = tokens[j]
            if t.type == "SEMICOLON":
                j += 1
                break
            if t.type in ("THEN", "DO") and head is not None and head.type in ("IF", "ELSEIF", "WHILE", "FOR"):
                synthetic = self.synthetic_header(head, t, tokens[start + 1] if start + 1 < n else None)
                probe = driver.copy()
                try:
                    for s in synthetic:
                        probe.feed(s)
                    self.mark_lost(tokens, min(start, i), j + 1)
                    return j + 1, probe, j + 1
                except ParseFailure:
                    pass
            if j > i and line_of(t.start_pos) != bad_line and t.type in LINE_SYNC and self.starts_line(tokens, j):
                break
            if t.type in ROUTINE_END or t.type in ("ENDMODULE",):
                break
            j += 1
        if j == i:  # always make progress
            j = i + 1
        self.mark_lost(tokens, min(start, i), j)
        return j, self.declaration_stub(tokens, start, j, driver), j

    def more_commas(self, start: int, at: int, tok: Tok) -> bool:
        """Another comma missing in the statement whose first missing comma was reported: one finding for the
        statement (`MoveJ p10 v100 fine tool0;`), its fix inserting every comma."""
        if self.commas is None or self.commas[0] != start or not self.problems or self.problems[-1] is not \
                self.commas[1]:
            return False
        _, problem, places = self.commas
        places.append((at, describe(tok)))
        a, b = places[0][0], places[-1][0]
        text = self.source.text
        repaired, prev = [], a
        for offset, _ in places:
            repaired.append(text[prev:offset] + ",")
            prev = offset
        names = [what for _, what in places]
        problem.message = "expected `,` between the arguments, before " + ", ".join(names[:-1]) + " and " + names[-1]
        problem.fix = (a, b, "".join(repaired))
        problem.fix_title = f"Insert {len(places)} commas"
        problem.span = self.span(problem.span.start, tok.start_pos)
        return True

    # -- units repaired whole: brace blocks, parameters ------------------------------------------------------
    def else_if(self, tokens: list[Tok], opener: Tok, i: int) -> tuple[Tok, Tok] | None:
        """The `ELSE IF` (two words on one line) after ``opener`` and before ``tokens[i]``, if any."""
        k = tokens.index(opener)
        for a, b in zip(tokens[k:i], tokens[k + 1:i]):
            if a.type == "ELSE" and b.type == "IF" and self.line(a.start_pos) == self.line(b.start_pos):
                return a, b
        return None

    def brace_at(self, tokens: list[Tok], start: int, i: int) -> int | None:
        """The index of a `{` that ends the line of the block header at ``tokens[start]`` (`IF cond {`)."""
        n = len(tokens)
        if start >= n or tokens[start].type not in BRACE_CLOSER:
            return None
        line = self.line(tokens[start].start_pos)
        for b in range(start + 1, min(i + 1, n)):
            t = tokens[b]
            if self.line(t.start_pos) != line:
                return None
            if t.type == "LBRACE" and (b + 1 == n or self.line(tokens[b + 1].start_pos) != line):
                return b
        return None

    def brace_block(self, tokens: list[Tok], i: int, driver: Driver, checkpoint, note):
        """Repair a block written with braces: its `{` is reported once and read as THEN/DO, the matching `}`
        as the block's END keyword, `} ELSE {` as ELSE."""
        tok = tokens[i]
        snapshot, start = checkpoint
        b = self.brace_at(tokens, start, i)
        if b is not None:
            head, brace = tokens[start], tokens[b]
            kw = "THEN" if head.type in ("IF", "ELSEIF") else "DO"
            closer = BRACE_CLOSER[head.type]
            note(P.UNEXPECTED_TOKEN, f"RAPID blocks are not written with braces: {head.type} … needs `{kw}` here "
                 f"and {closer} at the end of the block", brace.start_pos, brace.end_pos,
                 f"write `{kw}` instead of `{{` and `{closer}` instead of the matching `}}`",
                 (brace.start_pos, brace.end_pos, kw), f"Replace `{{` with {kw}")
            probe = snapshot.copy()
            try:
                for t in tokens[start:b]:
                    probe.feed(t)
                probe.feed(Tok(kw, "", brace.start_pos, brace.end_pos))
            except ParseFailure:
                # the header itself is broken too (`FOR i IN range(3) {`): it is skipped as in panic mode
                probe = snapshot.copy()
                try:
                    for t in self.synthetic_header(head, brace, tokens[start + 1] if start + 1 < b else None):
                        probe.feed(t)
                except ParseFailure:
                    return None
                self.lost += 1
                self.mark_lost(tokens, start, b + 1)
            self.braces.append(closer)
            self.sync_here = True
            return b + 1, probe
        nxt = tokens[i + 1] if i + 1 < len(tokens) else None
        same_line = nxt is not None and self.line(nxt.start_pos) == self.line(tok.start_pos)
        if tok.type == "LBRACE" and i and tokens[i - 1].type in ("THEN", "DO", "ELSE") and not same_line \
                and not (tokens[i - 1].type == "ELSE" and self.braces):
            # `IF c THEN {` … `}` … ENDIF: the block is already delimited; both braces are one defect
            note(P.UNEXPECTED_TOKEN, f"RAPID blocks are not written with braces: the block after "
                 f"{tokens[i - 1].type} ends with its END keyword, so `{{` and its `}}` go",
                 tok.start_pos, tok.end_pos, "delete the `{` and the matching `}`",
                 (tokens[i - 1].end_pos, tok.end_pos, ""), "Delete `{`")
            self.braces.append("")
            self.sync_here = True
            return i + 1, driver
        if not self.braces:
            return None
        if tok.type == "LBRACE" and i and tokens[i - 1].type == "ELSE" and not same_line:
            self.sync_here = True
            return i + 1, driver  # `ELSE {`: the brace belongs to the block already reported
        if tok.type == "RBRACE" and self.starts_line(tokens, i):
            if same_line and nxt.type in ("ELSE", "ELSEIF"):
                return i + 1, driver  # `} ELSE {`: the block goes on
            if not self.braces[-1]:  # the `}` of `THEN {`, reported with it
                self.braces.pop()
                self.sync_here = True
                return i + 1, driver
            probe = driver.copy()
            try:
                probe.feed(Tok(self.braces[-1], "", tok.start_pos, tok.end_pos))
            except ParseFailure:
                return None
            self.braces.pop()
            self.sync_here = True
            return i + 1, probe
        return None

    def end_word(self, chunk: _Chunk, tokens: list[Tok]) -> None:
        """`END_FUNC`, `END`, `ENDPROCEDURE` … closing a routine: one finding, read as the routine's END keyword."""
        if chunk.kind != "routine_chunk" or len(tokens) < 3 or tokens[-1].type != "NAME":
            return
        last = tokens[-1]
        word = last.value.upper().replace("_", "")
        head = next((t for t in tokens[:3] if t.type in ROUTINE_START), None)
        if head is None or not (word == "END" or (word.startswith("END") and word[3:] in (
                "PROC", "FUNC", "TRAP", "PROCEDURE", "FUNCTION", "SUB", "ROUTINE"))):
            return
        if tokens[-2].type not in SYNC_AFTER and self.line(tokens[-2].end_pos) == self.line(last.start_pos):
            return
        end_kw = "END" + head.type
        self.report(P.UNEXPECTED_TOKEN, f"`{last.value}` does not close a routine in RAPID: write {end_kw}",
                    last.start_pos, last.end_pos, f"RAPID ends a {head.type} with {end_kw}",
                    (last.start_pos, last.end_pos, end_kw), f"Replace with {end_kw}")
        tokens[-1] = Tok(end_kw, last.value, last.start_pos, last.end_pos)

    def dims_before_name(self, tokens: list[Tok], i: int, checkpoint, note):
        """`VAR num{3} a := …;` (dimensions written after the type, as in C): reported once with the declaration
        rewritten, and read as `VAR num a{3} := …;`."""
        snapshot, start = checkpoint
        k = start + 1 if start < len(tokens) and tokens[start].type in ("LOCAL", "TASK") else start
        if not (tokens[i].type == "LBRACE" and i == k + 2 and tokens[k].type in ("VAR", "PERS", "CONST")
                and tokens[k + 1].type == "NAME"):
            return None
        m = i + 1
        while m < len(tokens) and tokens[m].type in ("NUMBER", "COMMA", "NAME", "STAR", "ADD_OP"):
            m += 1
        if m + 1 >= len(tokens) or tokens[m].type != "RBRACE" or tokens[m + 1].type != "NAME":
            return None
        name = tokens[m + 1]
        probe = snapshot.copy()
        try:
            for t in tokens[start:i] + [name] + tokens[i:m + 1]:
                probe.feed(t)
        except ParseFailure:
            return None
        text = self.source.text
        dims = text[tokens[i].start_pos:tokens[m].end_pos]
        note(P.UNEXPECTED_TOKEN, f"the dimensions of `{name.value}` go after its name, not after the type",
             tokens[i].start_pos, name.end_pos, f"write `{tokens[k].value} {tokens[k + 1].value} {name.value}{dims}`",
             (tokens[i].start_pos, name.end_pos, f" {name.value}{dims}"), "Move the dimensions after the name")
        return m + 2, probe

    def parameter_range(self, tokens: list[Tok]) -> tuple[int, int] | None:
        """(index of the `(`, index of the `)`) of a PROC/FUNC header's parameter list; without a `)`, the index
        of the first token that cannot be part of the list."""
        n = len(tokens)
        k = 1 if n and tokens[0].type == "LOCAL" else 0
        if k >= n or tokens[k].type not in ("PROC", "FUNC"):
            return None
        k += 3 if tokens[k].type == "FUNC" else 2
        if k >= n or tokens[k].type != "LPAR":
            return None
        for m in range(k + 1, n):
            t = tokens[m].type
            if t == "RPAR":
                return k, m
            if t == "SEMICOLON" and any(x.type == "RPAR" for x in tokens[m + 1:m + 8]
                                        if self.line(x.start_pos) == self.line(tokens[m].start_pos)):
                continue  # `(num a; num b)`: a `;` typed for `,` — the list goes on to its `)`
            if t == "SEMICOLON" or (t in LINE_SYNC and t not in ("NAME", "VAR", "PERS", "PLACEHOLDER")):
                return k, m
        return k, n

    def broken_parameter(self, tokens: list[Tok], i: int, failure: ParseFailure, note, driver: Driver,
                         quiet_until: int):
        """One bad parameter (`num{*,*} x`) is one finding: it is read as a placeholder and the header goes on,
        so neither the routine's other parameters nor its body are lost."""
        lp, rp = self.params
        tok = tokens[i]
        if tok.type == "SEMICOLON" and "COMMA" in failure.expected:
            probe = driver.copy()
            try:
                probe.feed(Tok("COMMA", ",", tok.start_pos, tok.end_pos))
            except ParseFailure:
                probe = None
            if probe is not None:
                note(P.UNEXPECTED_TOKEN, "parameters are separated by `,`, not `;`", tok.start_pos, tok.end_pos,
                     "write `,` between the parameters", (tok.start_pos, tok.end_pos, ","), "Replace `;` with `,`")
                return i + 1, probe, quiet_until
        depth, p = 0, lp + 1
        for m in range(lp + 1, i):
            t = tokens[m].type
            if t == "LBRACE":
                depth += 1
            elif t == "RBRACE":
                depth = max(depth - 1, 0)
            elif depth == 0 and t in ("COMMA", "BACKSLASH", "VBAR", "SEMICOLON"):
                p = m + 1
        e = i
        while e < rp:  # the parameter ends at the next `,` `\\` `|` outside its braces, or at the `)`
            t = tokens[e].type
            if t == "LBRACE":
                depth += 1
            elif t == "RBRACE":
                depth = max(depth - 1, 0)
            elif depth == 0 and t in ("COMMA", "BACKSLASH", "VBAR", "SEMICOLON"):
                break
            e += 1
        point = self.param_points.get(p)
        if point is None:
            return None
        a = tokens[p].start_pos if p < e else tok.start_pos
        b = tokens[e - 1].end_pos if p < e else tok.start_pos
        probe = point.copy()
        try:
            probe.feed(Tok("PLACEHOLDER", "", a, b))  # no `<…>` text: not an editor placeholder for RL113
        except ParseFailure:
            return None
        text = self.source.text[a:b] if p < e else ""
        kinds = [t.type for t in tokens[p:e]]
        first = 1 if kinds and kinds[0] in ("VAR", "PERS", "INOUT") else 0
        if (len(kinds) >= first + 4 and kinds[first] == "NAME" and kinds[first + 1] == "LBRACE"
                and kinds[-1] == "NAME" and kinds[-2] == "RBRACE"):
            mode = tokens[p].value + " " if first else ""
            dims = "".join(t.value for t in tokens[p + first + 1:e - 1])
            note(P.UNEXPECTED_TOKEN, f"parameter `{text}`: the dimensions go after the parameter's name",
                 a, b, f"write `{mode}{tokens[p + first].value} {tokens[e - 1].value}{dims}`",
                 (a, b, f"{mode}{tokens[p + first].value} {tokens[e - 1].value}{dims}"), "Move the dimensions")
        else:
            what = expected_text(failure.expected, self.spelling)
            where = f" in parameter `{text}`" if text else ""
            note(P.UNEXPECTED_TOKEN, f"unexpected {describe(tok)}{where}" + (f"; expected {what}" if what else ""),
                 tok.start_pos, tok.end_pos, "a parameter is `[VAR|PERS|INOUT] type name`, with `{*}` after the "
                 "name for an open array; optional parameters start with `\\`")
        self.lost += 1
        self.mark_lost(tokens, p, e)
        return e, probe, e

    def mark_lost(self, tokens: list[Tok], a: int, b: int) -> None:
        """Note that ``tokens[a:b]`` did not reach the tree (the semantic tier keeps out of that text)."""
        b = min(b, len(tokens))
        if a < b:
            self.lost_spans.append((tokens[a].start_pos, tokens[b - 1].end_pos))

    def declaration_stub(self, tokens: list[Tok], start: int, end: int, driver: Driver) -> Driver:
        """A skipped data declaration still declares its name: `VAR num n := {1, 2};` becomes `VAR num n;`, so
        that the statements using ``n`` are checked against its type instead of reported as undefined."""
        k = start
        if k < end and tokens[k].type in ("LOCAL", "TASK"):
            k += 1
        if not (k + 2 < end and tokens[k].type in ("VAR", "PERS", "CONST") and tokens[k + 1].type == "NAME"
                and tokens[k + 2].type == "NAME"):
            return driver
        at = tokens[end - 1].end_pos
        for upto in (self.dims_end(tokens, k + 3, end), k + 3):
            probe = driver.copy()
            try:
                for t in tokens[start:upto]:
                    probe.feed(t)
                probe.feed(Tok("SEMICOLON", "", at, at))
            except ParseFailure:
                continue
            return probe
        return driver

    @staticmethod
    def dims_end(tokens: list[Tok], k: int, end: int) -> int:
        """The index after a declaration's `{…}` dimensions starting at ``k`` (``k`` when there are none)."""
        if k >= end or tokens[k].type != "LBRACE":
            return k
        for m in range(k + 1, end):
            if tokens[m].type == "RBRACE":
                return m + 1
            if tokens[m].type not in ("NUMBER", "COMMA", "NAME"):
                break
        return k

    def starts_line(self, tokens, j) -> bool:
        return j == 0 or self.line(tokens[j - 1].end_pos) != self.line(tokens[j].start_pos)

    @staticmethod
    def synthetic_header(head: Tok, closer: Tok, var: Tok | None = None) -> list[Tok]:
        """A header that parses, standing for a broken one (a FOR keeps its own loop variable's name)."""
        a, b = head.start_pos, closer.end_pos
        if head.type in ("IF", "ELSEIF"):
            return [Tok(head.type, head.value, a, a), Tok("TRUE", "TRUE", a, b), Tok("THEN", "THEN", b, b)]
        if head.type == "WHILE":
            return [Tok("WHILE", "WHILE", a, a), Tok("TRUE", "TRUE", a, b), Tok("DO", "DO", b, b)]
        name = var.value if var is not None and var.type == "NAME" else "i"
        return [Tok("FOR", "FOR", a, a), Tok("NAME", name, a, a), Tok("FROM", "FROM", a, a), Tok("NUMBER", "1", a, a),
                Tok("TO", "TO", a, a), Tok("NUMBER", "1", a, b), Tok("DO", "DO", b, b)]


def recover(parser, source: SourceFile):
    """Parse a file that failed the fast path, piece by piece; returns a ``ParseResult``."""
    from rapidlint.syntax.parser import ParseResult

    rec = _Recovery(parser, source)
    parser.builder.begin(source.lines)
    tokens = rec.stale_tail(rec.prefilter(list(parser.tokens(source.text))))
    modules: list[ast.Module] = []
    current: ast.Module | None = None
    orphans: list = []
    chunks = rec.chunks(tokens)
    for k, chunk in enumerate(chunks):
        if chunk.kind == "endmodule":
            tok = chunk.tokens[0]
            if current is None:
                rec.report(P.UNMATCHED_END, "ENDMODULE without MODULE", tok.start_pos, tok.end_pos,
                           "every module starts with `MODULE name`")
            else:
                current.span = Span(current.span.start, tok.end_pos, source.lines)
                current.has_end = True
                current = None
            continue
        if chunk.kind == "module_open" and current is not None and chunk.tokens[0].start_pos not in rec.glued:
            rec.report(P.UNCLOSED_BLOCK, f"MODULE {current.name.text} has no ENDMODULE",
                       current.name.span.start, current.name.span.end, "close each module with ENDMODULE")
            current = None
        before = len(rec.problems)
        result, errors = rec.parse_chunk(chunk)
        nxt = chunks[k + 1].tokens[0] if k + 1 < len(chunks) else None
        if nxt is not None and nxt.start_pos in rec.glued:
            # The pasted module cut this piece off: its unfinished end is the paste, reported once already.
            cut_line = rec.line(nxt.start_pos)
            rec.problems[before:] = [p for p in rec.problems[before:] if p.kind != P.UNCLOSED_BLOCK
                                     and p.span.line < cut_line]
            errors = max(errors, 1)
        if chunk.kind == "module_open":
            if isinstance(result, ast.Module):
                current = result
                modules.append(current)
            continue
        items = result if isinstance(result, list) else ([result] if result is not None else [])
        if chunk.kind == "routine_chunk" and (errors or len(rec.problems) > before):
            for item in items:
                if isinstance(item, ast.Routine):
                    item.syntax_errors = errors
                    for prob in rec.problems[before:]:
                        prob.routine = item.name.text
            if result is None:  # keep the routine's name and kind visible to the semantic tier
                stub = _routine_stub(chunk.tokens, source)
                if stub is not None:
                    stub.syntax_errors = errors
                    stub.header_ok = False
                    for prob in rec.problems[before:]:
                        prob.routine = stub.name.text
                    items = [stub]
        if current is None:
            orphans.extend(items)
        else:
            current.items.extend(items)
            if items:
                end = items[-1].span.end
                current.span = Span(current.span.start, max(current.span.end, end), source.lines)
    if current is not None:
        rec.report(P.UNCLOSED_BLOCK, f"MODULE {current.name.text} has no ENDMODULE", current.name.span.start,
                   current.name.span.end, "close the module with ENDMODULE at the end of the file",
                   (len(source.text), len(source.text), "\nENDMODULE\n"), "Append ENDMODULE")
        current.has_end = False
    if orphans:
        first = orphans[0]
        if not modules:
            rec.report(P.NO_MODULE, "no MODULE … ENDMODULE around the code", first.span.start, first.span.start,
                       "RAPID code lives inside `MODULE name` … `ENDMODULE`")
        else:
            rec.report(P.UNEXPECTED_TOKEN, "code outside a MODULE", first.span.start, first.span.end,
                       "move it between MODULE and ENDMODULE")
        stem = source.path.replace("\\", "/").rsplit("/", 1)[-1].split(".", 1)[0] or "module"
        synthetic = ast.Module(ast.Name(stem, Span(0, 0, source.lines)), [], orphans,
                               Span(orphans[0].span.start, orphans[-1].span.end, source.lines), has_end=False)
        modules.append(synthetic)
    modules.sort(key=lambda m: m.span.start)
    span = Span(modules[0].span.start, modules[-1].span.end, source.lines) if modules else Span(0, 0, source.lines)
    rec.problems.sort(key=lambda p: p.span.start)
    program = ast.Program(modules, span)
    program.lost = sorted(rec.lost_spans)
    return ParseResult(program, rec.problems)


def _routine_stub(tokens: list[Tok], source: SourceFile) -> ast.Routine | None:
    """A bodiless Routine for a routine whose text could not be parsed at all: its name still resolves."""
    kinds = [t for t in tokens[:3] if t.type in ROUTINE_START]
    if not kinds:
        return None
    head = kinds[0]
    k = tokens.index(head)
    names = [t for t in tokens[k + 1:k + 3] if t.type == "NAME"]
    if not names:
        return None
    ret = None
    name_tok = names[0]
    if head.type == "FUNC" and len(names) > 1:
        ret = ast.Name(names[0].value, Span(names[0].start_pos, names[0].end_pos, source.lines))
        name_tok = names[1]
    name = ast.Name(name_tok.value, Span(name_tok.start_pos, name_tok.end_pos, source.lines))
    span = Span(tokens[0].start_pos, tokens[-1].end_pos, source.lines)
    local = tokens[0].type == "LOCAL"
    end_kw = tokens[-1].type if tokens[-1].type in ROUTINE_END else "END" + head.type
    return ast.Routine(head.type, local, name, ret, [], [], [], [], end_kw, span)
