"""Before parsing a damaged file: constructs of other languages and pasted text, each reported once.

Comments (`//`, `/* */`, `#`), error handling (TRY/CATCH, ON ERROR, throw), keywords spelled as in other languages
(`END_IF`, `ELSIF`), editor placeholders (`...`, `{{name}}`), a MODULE header glued into a line (a module pasted at
the cursor) and text after the last ENDMODULE (a stale tail) are recognised on the tokens, reported, and replaced by
what RAPID means (or dropped), so that the parser sees RAPID and reports nothing more about them.
"""

from __future__ import annotations

from rapidlint.syntax import problems as P
from rapidlint.syntax.lexer import Tok

ROUTINE_START = {"PROC", "FUNC", "TRAP"}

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


class Prefilter:
    """Mixin of the recovery: needs ``report``, ``line``, ``source``, ``in_try`` and ``glued``."""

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
