from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule
from rapidlint.semantic.names_policy import LOCAL_ELSEWHERE, violations


class LocalFromOtherModule(Rule):
    """A name that only a LOCAL declaration of another module declares.

    ## What
    `LOCAL` data, routines and types are visible only inside their own module. A use of such a name from another
    module, where no other declaration is visible, resolves to nothing.

    ## Why
    The controller reports an unknown reference when the module is loaded; the declaration exists, which makes the
    error confusing to read.

    ## Example
    ```rapid
    MODULE Lib
      LOCAL PROC grip()
      ENDPROC
    ENDMODULE
    MODULE Main
      PROC main()
        grip;
      ENDPROC
    ENDMODULE
    ```

    ## Fix
    Remove `LOCAL` from the declaration (making it task-global), or move the code that uses it into that module.
    """

    code = LOCAL_ELSEWHERE
    name = "local-from-other-module"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "LOCAL symbol used from another module"
    examples_pass = ("MODULE m\n  LOCAL VAR num n;\n  PROC main()\n    n := 1;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    grip;\n  ENDPROC\nENDMODULE\n"
                     "MODULE lib\n  LOCAL PROC grip()\n    Stop;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        yield from violations(ctx, self.code)
