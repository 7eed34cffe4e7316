from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation


class ByteOrderMark(Rule):
    """A UTF-8 byte-order mark at the start of a `.mod`, `.sys` or `.prg` file.

    ## What
    RobotWare 6 and earlier read `.mod`/`.sys`/`.prg` files as ISO-8859-1; the three BOM bytes are then text before
    `MODULE`. RobotWare 7 `.modx`/`.sysx` files are UTF-8, where a BOM is harmless (reported at info).

    ## Why
    The controller does not load a module whose first characters are not RAPID. Editors on Windows add a BOM
    when saving as UTF-8.

    ## Example
    A `.mod` file saved as "UTF-8 with BOM".

    ## Fix
    Save the file without BOM (as ISO-8859-1 / Latin-1 for `.mod`).
    """

    code = "RL119"
    name = "byte-order-mark"
    tier = Tier.structural
    severity = Severity.error
    summary = "UTF-8 byte-order mark where the controller reads Latin-1"
    examples_pass = ("MODULE m\nENDMODULE\n",)
    examples_fail = ("\ufeffMODULE m\nENDMODULE\n",)

    def check(self, ctx):
        source = ctx.file.source
        has_bom = source.had_bom or source.text.startswith("\ufeff")
        if not has_bom:
            return
        if ctx.file.path.lower().endswith((".modx", ".sysx")):
            yield Violation("file starts with a UTF-8 byte-order mark", None, severity=Severity.info,
                            hint="RobotWare 7 reads .modx as UTF-8; the BOM is not needed")
        else:
            yield Violation("file starts with a UTF-8 byte-order mark; RobotWare reads this file as Latin-1",
                            None, hint="save the file without BOM (the 3 bytes `EF BB BF` before `MODULE`), in Latin-1")
