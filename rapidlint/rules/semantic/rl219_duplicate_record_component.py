from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.syntax import ast


class DuplicateRecordComponent(Rule):
    """Two components of one RECORD with the same name.

    ## What
    A RECORD definition whose component names are not unique; RAPID ignores case, so `Speed` and `SPEED` are the
    same name. Reported at the second and later components.

    ## Why
    The controller refuses to load the module: `rec.speed` could not say which component it means.

    ## Example
    ```rapid
    RECORD station
      num id;
      string name;
      num ID;
    ENDRECORD
    ```

    ## Fix
    Rename or delete one of the components.
    """

    code = "RL219"
    name = "duplicate-record-component"
    tier = Tier.semantic
    severity = Severity.error
    summary = "RECORD declares two components with the same name"
    examples_pass = ("MODULE m\n  RECORD pair\n    num a;\n    num b;\n  ENDRECORD\n  PROC main()\n    Stop;\n"
                     "  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  RECORD pair\n    num a;\n    num A;\n  ENDRECORD\n  PROC main()\n    Stop;\n"
                     "  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        for module in ctx.file.modules:
            for item in module.items:
                if not isinstance(item, ast.RecordDef):
                    continue
                first: dict[str, ast.RecordComponent] = {}
                for comp in item.components:
                    seen = first.setdefault(comp.name.key, comp)
                    if seen is comp:
                        continue
                    line = ctx.file.location(seen.name.span).line
                    yield Violation(f"record `{item.name.text}` has two components named `{comp.name.text}` "
                                    f"(the first at line {line})", comp.name.span,
                                    hint="the controller rejects the module: rename or delete one of them",
                                    related=((f"`{seen.name.text}` is declared here", seen.name.span,
                                              ctx.file),))
