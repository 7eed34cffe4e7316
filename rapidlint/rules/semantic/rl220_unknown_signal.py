from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule
from rapidlint.semantic.names_policy import UNKNOWN_SIGNAL, violations


class UnknownSignal(Rule):
    """An I/O signal that the program does not declare and the I/O configuration does not define.

    ## What
    A name passed where a signal is expected (`SetDO`, `WaitDI`, `DInput`, `ISignalDI`, a user routine's
    `VAR signaldo` parameter …), or an undeclared name spelt like a signal (`diPart`, `DO_Grip`). Signals normally
    come from the controller's I/O configuration (EIO.cfg) and need no declaration. With an I/O source (an
    EIO.cfg via `--io`/`io =`, or a cell description) the signals are known and an unknown one is an **error**
    with the closest configured names. Without one the rule says once per name, as **info**, that it is assumed
    to be a configured signal of the kind the call expects.

    ## Why
    A misspelt signal name stops the module from loading; signal names are the part of a program that a generator
    can least guess.

    ## Example
    ```rapid
    SetDO doGripOpen, 1;   ! the EIO.cfg defines doGripperOpen
    ```

    ## Fix
    Use a signal of the I/O configuration, or declare signal data (`VAR signaldo doAlias;`) and bind it with
    `AliasIO`.
    """

    code = UNKNOWN_SIGNAL
    name = "unknown-signal"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "I/O signal that is neither declared nor configured"
    examples_pass = ("MODULE m\n  VAR signaldo doGrip;\n  PROC main()\n    AliasIO \"DO_1\", doGrip;\n"
                     "    SetDO doGrip, 1;\n  ENDPROC\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  PROC main()\n    SetDO doGrip, 1;\n  ENDPROC\nENDMODULE\n",)

    def check(self, ctx):
        yield from violations(ctx, self.code)
