import bisect
import re

from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.rules.structural._syntax import module
from rapidlint.syntax.ast import Span
from rapidlint.syntax.lexer import iter_comments

# Template syntax of code generators and prompt templates: {{name}}, ${name}, <%= name %>, [[PLACEHOLDER]].
_TEMPLATE = re.compile(r"\{\{[^{}\r\n]{0,80}\}\}|\$\{[^{}\r\n]{1,80}\}|<%=?[^%\r\n]{0,80}%>")
# A line that is only `...` or `…`: code left out by a generator.
_ELLIPSIS_LINE = re.compile(r"^[ \t]*(\.\.\.|\u2026)[ \t]*;?[ \t]*(?:![^\r\n]*)?$", re.MULTILINE)
_TODO = re.compile(r"\b(TODO|FIXME|TBD)\b")


class TemplateToken(Rule):
    """Template syntax (`{{name}}`, `${name}`), `...` lines or TODO notes left in generated code.

    ## What
    Reports template tokens of code generators and prompt templates anywhere outside comments (also inside strings,
    where they would be printed literally), lines that consist of `...` standing for code left out, and comments
    marking work as TODO/FIXME (at info).

    ## Why
    They show that a template was not filled in or that code was omitted. Outside strings the controller rejects
    them; inside strings they print nonsense.

    ## Example
    ```rapid
    CONST num nPort := {{PORT}};
    ```

    ## Fix
    Put in the real value or code.
    """

    code = "RL114"
    name = "template-token"
    tier = Tier.structural
    severity = Severity.error
    summary = "Template token, `...` line or TODO left in generated code"
    examples_pass = (module("    TPWrite \"ready\";\n"),)
    examples_fail = ("MODULE m\n  CONST num nPort := {{PORT}};\nENDMODULE\n", module("    ...\n"),
                     module("    TPWrite \"${name}\";\n"))

    def check(self, ctx):
        text = ctx.file.text
        # Most files have none of the markers: substring tests (in C) decide that before any scan.
        templates = ("{{" in text or "${" in text or "<%" in text)
        ellipses = ("..." in text or "\u2026" in text)
        todos = "TODO" in text or "FIXME" in text or "TBD" in text
        if not (templates or ellipses or todos):
            return
        index = ctx.file.source.lines
        comments = list(iter_comments(text))
        comment_starts = [c[0] for c in comments]

        def in_comment(offset: int) -> bool:
            i = bisect.bisect_right(comment_starts, offset) - 1
            return i >= 0 and comments[i][0] <= offset < comments[i][1]

        for m in _TEMPLATE.finditer(text) if templates else ():
            if not in_comment(m.start()):
                yield Violation(f"template token `{m.group()}` left in the code", Span(m.start(), m.end(), index),
                                hint=f"replace `{m.group()}` with the real value")
        for m in _ELLIPSIS_LINE.finditer(text) if ellipses else ():
            start = m.start(1)
            if not in_comment(start):
                yield Violation("`...` stands for code that was left out", Span(start, m.end(1), index),
                                hint="write the missing statements in place of `...`")
        for start, end, comment in comments if todos else ():
            t = _TODO.search(comment)
            if t:
                yield Violation(f"comment marks unfinished work: {comment[1:].strip()[:60]}",
                                Span(start + t.start(), start + t.end(), index), severity=Severity.info,
                                hint="finish the work, or remove the note")
