from rapidlint.diagnostics import Severity, Tier
from rapidlint.rules.base import Rule, Violation
from rapidlint.semantic.types import task_types
from rapidlint.semantic.values import format_num, literal_number


class ToolMassNotPositive(Rule):
    """tooldata (or loaddata) with a load mass of zero or less.

    ## What
    The `tload` of a tooldata aggregate — `[robhold, tframe, [mass, cog, aom, ix, iy, iz]]` — has mass ≤ 0 kg
    (error). A loaddata aggregate (payloads for GripLoad, \\TLoad) with mass ≤ 0 is a warning.

    ## Why
    Motion with an undefined load stops with event 41438 "Undefined load"; a wrong load also degrades path
    accuracy and collision detection. `tool0` itself carries 0.001 kg for this reason.

    ## Example
    ```rapid
    PERS tooldata tGripper := [TRUE,[[0,0,150],[1,0,0,0]],[0,[0,0,0],[1,0,0,0],0,0,0]];
    ```

    ## Fix
    Enter the tool's real mass in kg and its centre of gravity (or identify them with LoadIdentify).
    """

    code = "RL271"
    name = "tool-mass-not-positive"
    tier = Tier.semantic
    severity = Severity.error
    partial_routines = True
    summary = "tooldata/loaddata load mass ≤ 0 (event 41438 Undefined load)"
    examples_pass = ("MODULE m\n  PERS tooldata tGrip := [TRUE,[[0,0,150],[1,0,0,0]],[1.5,[0,0,60],[1,0,0,0],0,0,0]];\n"
                     "ENDMODULE\n",)
    examples_fail = ("MODULE m\n  PERS tooldata tGrip := [TRUE,[[0,0,150],[1,0,0,0]],[0,[0,0,0],[1,0,0,0],0,0,0]];\n"
                     "ENDMODULE\n",
                     "MODULE m\n  PERS loaddata lBox := [-1,[0,0,20],[1,0,0,0],0,0,0];\nENDMODULE\n")

    def check(self, ctx):
        types = ctx.analysis(task_types)
        inside_tools: set[int] = set()
        for site in types.aggregates_of(ctx.file, "tooldata"):
            items = site.node.items
            if len(items) != 3 or not hasattr(items[2], "items") or not items[2].items:
                continue
            inside_tools.add(id(items[2]))
            mass = literal_number(items[2].items[0])
            if mass is not None and mass <= 0:
                name = f"tooldata `{site.decl.name.text}`" if site.decl is not None else "this tooldata"
                yield Violation(f"{name} has load mass {format_num(mass)} kg", items[2].items[0].span,
                                hint="a tool's mass must be > 0 kg, or motion stops with event 41438 (Undefined "
                                     "load): enter the mass and centre of gravity, or run LoadIdentify")
        for site in types.aggregates_of(ctx.file, "loaddata"):
            if id(site.node) in inside_tools or not site.node.items:
                continue
            mass = literal_number(site.node.items[0])
            if mass is not None and mass <= 0:
                name = f"loaddata `{site.decl.name.text}`" if site.decl is not None else "this loaddata"
                yield Violation(f"{name} has mass {format_num(mass)} kg", site.node.items[0].span,
                                severity=Severity.warning,
                                hint="a load used with GripLoad or \\TLoad needs mass > 0 kg (event 41438 "
                                     "Undefined load); use load0 for no payload")
