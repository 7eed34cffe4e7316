from collections import Counter

from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.syntax.ast import Span

_NAMES = {"\n": "LF", "\r\n": "CRLF", "\r\r\n": "CR CR LF", "\r": "CR"}


class MixedLineEndings(Rule):
    """A file that mixes line endings (LF, CRLF, CR CR LF, bare CR).

    ## What
    Reports the first line whose ending differs from the file's most common one, and how many lines differ.
    `CR CR LF` — a file converted twice — is reported even when it is used throughout.

    ## Why
    Editors, diff tools and version control then show phantom changes or doubled blank lines; RobotStudio saves
    CRLF. Line numbers in controller messages may not match what an editor shows.

    ## Example
    A module edited on Linux after being exported from RobotStudio.

    ## Fix
    Convert the file to one line ending (CRLF for controllers, or what the repository uses).
    """

    code = "RL117"
    name = "mixed-line-endings"
    tier = Tier.structural
    severity = Severity.info
    summary = "File mixes line endings"
    examples_pass = ("MODULE m\r\nENDMODULE\r\n",)
    examples_fail = ("MODULE m\r\n  VAR num n;\nENDMODULE\r\n", "MODULE m\r\r\nENDMODULE\r\r\n")

    def check(self, ctx):
        index = ctx.file.source.lines
        breaks = index.breaks
        if not breaks:
            return
        counts = Counter(breaks)
        common, _ = counts.most_common(1)[0]
        crcrlf = "\r\r\n"
        if crcrlf in counts:
            line = breaks.index(crcrlf) + 1
            start = index.starts[line] - 3
            yield Violation(f"{counts[crcrlf]} lines end with CR CR LF (a file converted twice)",
                            Span(start, start, index), hint="convert the line endings to CRLF")
        if len(counts) > 1 and not (len(counts) == 2 and "\r\r\n" in counts and common == "\r\r\n"):
            odd = [b for b in counts if b != common and b != "\r\r\n"]
            if not odd:
                return
            first = min(breaks.index(b) for b in odd)
            total = sum(counts[b] for b in odd)
            start = index.starts[first + 1] - len(breaks[first])
            yield Violation(f"{total} line(s) end with {', '.join(_NAMES[b] for b in odd)}; the rest with "
                            f"{_NAMES[common]}", Span(start, start, index),
                            hint=f"convert all line endings to {_NAMES[common]}")
