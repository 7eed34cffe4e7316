from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation

ATTRIBUTE_ORDER = ("sysmodule", "noview", "nostepin", "viewonly", "readonly")
_EXCLUSIVE = {"noview", "viewonly", "readonly"}


class ModuleAttributes(Rule):
    """Unknown, repeated, conflicting or out-of-order module attributes.

    ## What
    `MODULE name (attr, …)` accepts SYSMODULE, NOVIEW, NOSTEPIN, VIEWONLY and READONLY, each at most once, in that
    order; NOVIEW, VIEWONLY and READONLY exclude one another. An unknown attribute is an error; the rest warnings.

    ## Why
    The controller rejects an unknown attribute; repeated or conflicting ones show a misunderstanding of what the
    module is meant to be (a system module that can still be edited, …).

    ## Example
    ```rapid
    MODULE Tools (NOSTEPIN, SYSMODULE, VIEWONLY, READONLY)
    ```

    ## Fix
    `MODULE Tools (SYSMODULE, NOSTEPIN, VIEWONLY)`.
    """

    code = "RL120"
    name = "module-attributes"
    tier = Tier.structural
    severity = Severity.warning
    summary = "Unknown, repeated, conflicting or misordered module attributes"
    examples_pass = ("MODULE m (SYSMODULE, NOSTEPIN, VIEWONLY)\nENDMODULE\n",)
    examples_fail = ("MODULE m (NOSTEPIN, SYSMODULE)\nENDMODULE\n", "MODULE m (SYSTEM)\nENDMODULE\n",
                     "MODULE m (VIEWONLY, READONLY)\nENDMODULE\n")

    def check(self, ctx):
        for mod in ctx.file.modules:
            seen: list[str] = []
            for attr in mod.attributes:
                key = attr.key
                if key not in ATTRIBUTE_ORDER:
                    yield Violation(f"`{attr.text}` is not a module attribute", attr.span, severity=Severity.error,
                                    hint=f"remove `{attr.text}`: module attributes are `SYSMODULE`, `NOVIEW`, "
                                         "`NOSTEPIN`, `VIEWONLY`, `READONLY`")
                    continue
                if key in seen:
                    yield Violation(f"module attribute {attr.text.upper()} is given twice", attr.span,
                                    hint="remove the repetition")
                    continue
                if seen and ATTRIBUTE_ORDER.index(key) < ATTRIBUTE_ORDER.index(seen[-1]):
                    yield Violation(f"{attr.text.upper()} should come before {seen[-1].upper()}", attr.span,
                                    hint="order: " + ", ".join(a.upper() for a in ATTRIBUTE_ORDER))
                seen.append(key)
            clash = [a for a in seen if a in _EXCLUSIVE]
            if len(clash) > 1:
                yield Violation(" and ".join(a.upper() for a in clash) + " exclude each other", mod.name.span,
                                hint="keep one of NOVIEW, VIEWONLY, READONLY")
