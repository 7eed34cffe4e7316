import math

from pydantic import BaseModel, Field

from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.semantic.rl276_number_out_of_range import out_of_num_range
from rapidlint.rules.base import Rule, Violation, replace
from rapidlint.semantic.types import task_types
from rapidlint.semantic.values import format_num, literal_number


class QuaternionOptions(BaseModel):
    tolerance: float = Field(default=1e-4, gt=0, lt=1,
                             description="largest accepted deviation of the quaternion's norm from 1")


class NonUnitQuaternion(Rule):
    """An orientation aggregate whose quaternion is not of unit length.

    ## What
    Every `orient` aggregate written out in numbers — the `rot` of a robtarget, the orientation of a pose,
    tooldata `tframe`, wobjdata `uframe`/`oframe`, loaddata `aom` — must satisfy q1²+q2²+q3²+q4² = 1. Reported when
    the norm differs from 1 by more than the tolerance (default 0.0001), and for `[0,0,0,0]` — except inside an
    all-zero record (array slots a controller stores as never taught), as the initial value of a VAR orient that
    is computed later, and as the inertia axes of a load without moments of inertia.

    ## Why
    The controller rejects or silently normalises bad quaternions; hand-typed or rounded values (`[0.7,0,0.7,0]`)
    and CAM output that was not normalised put the TCP somewhere else than intended.

    ## Example
    ```rapid
    CONST robtarget p10 := [[500,0,400],[0.7,0,0.7,0],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]];
    ```

    ## Fix
    Use the normalised quaternion (offered as a safe fix: each component divided by the norm), or compute it
    with OrientZYX / NOrient.
    """

    code = "RL270"
    name = "non-unit-quaternion"
    tier = Tier.semantic
    severity = Severity.warning
    summary = "Orientation quaternion in an aggregate is not normalised"
    config_model = QuaternionOptions
    fixable = True
    examples_pass = ("MODULE m\n  CONST robtarget p10 := [[500,0,400],[0.707107,0,0.707107,0],[0,0,0,0],"
                     "[9E9,9E9,9E9,9E9,9E9,9E9]];\nENDMODULE\n",)
    examples_fail = ("MODULE m\n  CONST robtarget p10 := [[500,0,400],[0.7,0,0.7,0],[0,0,0,0],"
                     "[9E9,9E9,9E9,9E9,9E9,9E9]];\nENDMODULE\n",
                     "MODULE m\n  PERS tooldata tGrip := [TRUE,[[0,0,100],[0,0,0,0]],[1,[0,0,50],[1,0,0,0],0,0,0]];\n"
                     "ENDMODULE\n")

    def check(self, ctx):
        tolerance = ctx.options.tolerance if ctx.options is not None else 1e-4
        types = ctx.analysis(task_types)
        placeholders = types.placeholders(ctx.file)
        unused_aom = _unused_axes_of_moment(types, ctx.file)
        for site in types.aggregates_of(ctx.file, "orient"):
            if id(site.node) in placeholders:
                continue  # an all-zero record: data that was never set, as controllers store it
            q = [literal_number(item) for item in site.node.items]
            if len(q) != 4 or any(v is None for v in q):
                continue
            if any(out_of_num_range(v) for v in q):
                continue  # RL276 reports the number; a norm of "inf" says nothing more
            norm = math.sqrt(sum(v * v for v in q))
            text = "[" + ",".join(format_num(v) for v in q) + "]"
            if norm == 0:
                if id(site.node) in unused_aom:
                    continue
                if site.decl is not None and site.decl.storage == "VAR" and site.decl.init is site.node:
                    continue  # `VAR orient q := [0,0,0,0];` — a variable to be computed, not an orientation
                yield Violation(f"orientation {text} is the zero quaternion, not a rotation", site.node.span,
                                hint="a unit quaternion has q1²+q2²+q3²+q4² = 1; no rotation is [1,0,0,0]")
                continue
            if abs(norm - 1) <= tolerance:
                continue
            fixed = "[" + ",".join(format_num(v / norm) for v in q) + "]"
            yield Violation(f"orientation {text} has norm {norm:.6g}, not 1", site.node.span,
                            hint=f"quaternions must be normalised (q1²+q2²+q3²+q4² = 1); normalised: {fixed}",
                            fix=replace(site.node.span, fixed, f"normalise to {fixed}"))


def _unused_axes_of_moment(types, file) -> set[int]:
    """aom aggregates of loads whose moments of inertia are all zero: the axes are then irrelevant."""
    out: set[int] = set()
    for site in types.aggregates_of(file, "loaddata"):
        items = site.node.items
        if len(items) == 6 and all(literal_number(x) == 0 for x in items[3:]):
            out.add(id(items[2]))
    return out
