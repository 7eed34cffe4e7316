"""Calls of user routines inside the data-flow analysis: what a FUNC returns and what a PROC leaves in the data
passed to its VAR/INOUT parameters, for the argument values at one call.

A *summary* walks the callee once with its parameters bound to the caller's values (IN parameters to the
argument's value, VAR/INOUT parameters tracked from the caller's value of the routine data passed) and collects
its exits: every RETURN with its value, and the end of a PROC's body. A FUNC's value is known when every RETURN
gives the same known value (or numbers, joined into a range); a PROC's effect on a VAR/INOUT argument is known
when every exit agrees the same way. Anything else is unknown, exactly as without the summary.

It is deliberately narrow, so that the walks stay cheap and never make a caller's condition look constant by
mistake:

* only calls whose IN arguments all have a value that the caller knows, and at least one argument (a FUNC
  without parameters that returns a constant is a configuration switch, not a finding);
* only callees without handlers and without GOTO (an ERROR handler can return another value), whose parameter
  list is trusted, at most :data:`MAX_DEPTH` calls deep and not recursive;
* never in a caller whose ERROR handler resumes with TRYNEXT (a callee that fails half-way would leave the
  argument in a state the summary does not describe);
* a VAR/INOUT argument must be routine data of the caller (module data can change behind the callee's back).

Summaries are cached per callee and argument values for the whole task.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rapidlint.semantic import absvalues as av
from rapidlint.semantic.dataflow_eval import At, Fact
from rapidlint.semantic.flow import iter_statements, routine_bodies
from rapidlint.semantic.values import UNKNOWN
from rapidlint.syntax import ast

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.semantic.dataflow import _Walker

MAX_DEPTH = 3  # nested summaries (a FUNC calling a FUNC calling a FUNC)
MAX_STATEMENTS = 400  # callees larger than this are not summarised
FALLS = object()  # the exit at the end of a routine body


def _sig(v: Any) -> Any:
    if isinstance(v, list):
        return tuple(_sig(x) for x in v)
    return (type(v).__name__, v) if not isinstance(v, (av.Range, av.Token)) else v


def summarise(walker: "_Walker", call: ast.Node, st: dict) -> tuple[list, dict[str, Any]] | None:
    """Walk the callee of ``call`` (a Call or ProcCall) for the values of state ``st``: its exits
    ``[(state, value or FALLS)]`` and the caller's key of each VAR/INOUT parameter tracked, by parameter key;
    None when the call is not summarised."""
    if walker.summary_depth >= MAX_DEPTH or walker.resumes or not call.args or walker.owner is None:
        return None
    owner = walker.owner
    static = owner.static_callees.get(id(call), False)
    if static is False:
        static = owner.static_callees[id(call)] = _static(walker.types, call, owner)
    if static is None:
        return None
    site, callee, cfile, shape, params = static
    if id(callee) in walker.stack or callee is walker.r:
        return None
    types = walker.types
    override: dict = {}
    refs: dict[str, Any] = {}
    present: set[str] = set()
    why = At(f"passed to {callee.name.text} at line {{line}}", call)
    for a, p, slot in zip(call.args, site.binding.params, site.binding.slots):
        if p is None or a.kind == "conditional" or (slot is not None and len(slot.params) > 1 and a.name is None):
            # unbound, \Arg?x (present only if the caller's caller passed it), or a positional argument of a
            # slot with alternatives (which one it binds is the type checker's guess)
            return None
        sym = params.get(p.key)
        if sym is None:
            return None
        present.add(p.key)
        if p.switch or a.value is None:
            continue
        if p.mode == "in":
            v = walker.ev(a.value, st)
            if v is UNKNOWN:
                return None
            override[id(sym)] = Fact(v, why)
        elif p.mode in ("var", "inout"):
            ref = a.value
            while isinstance(ref, ast.Paren):
                ref = ref.inner
            k = walker.key(ref) if isinstance(ref, ast.NameRef) else None
            f = st.get(k) if k is not None else None
            if f is None:
                return None
            override[id(sym)] = Fact(f.value, why)
            refs[p.key] = k
        else:
            return None  # PERS parameters refer to persistent data
    for key in shape.optional:
        override[("p", key)] = Fact(key in present, why)
    cache_key = (id(callee), tuple(sorted((repr(k), _sig(f.value)) for k, f in override.items())))
    hit = owner.summaries.get(cache_key)
    if hit is None:
        sub = type(walker)(callee, cfile, types, owner.calls_of(cfile, callee), owner=owner,
                           ref_params=frozenset(refs), summary_depth=walker.summary_depth + 1,
                           stack=walker.stack + (id(walker.r),))
        sub.entry_override = override
        sub.exits = []
        sub.run()
        hit = owner.summaries[cache_key] = (sub.exits, {p: id(params[p]) for p in refs})
    exits, param_keys = hit
    return exits, {p: (refs[p], param_keys[p]) for p in refs}


def _static(types, call: ast.Node, owner) -> tuple | None:
    """What does not depend on the state: the call site, the callee, its file and shape, its parameters; None
    when the callee is not a user routine that can be summarised."""
    site = types.call(call)
    sig = site.signature if site is not None else None
    if sig is None or sig.builtin or not sig.trusted or site.binding is None or not isinstance(sig.node, ast.Routine):
        return None
    if site.binding.problems:
        return None
    callee: ast.Routine = sig.node
    if callee.syntax_errors or callee.handlers:
        return None
    home = types.symbols.home(callee)
    shape = owner.callee_shape(callee) if home is not None else None
    if shape is None:
        return None
    params = {k: sym for k, syms in types.symbols.routine_symbols(callee).items() for sym in syms
              if sym.kind == "param" and sym.routine is callee}
    return site, callee, home[0], shape, params


def function_value(walker: "_Walker", call: ast.Call, st: dict) -> Any:
    """The value a user FUNC returns for the arguments of ``st``, or UNKNOWN."""
    got = summarise(walker, call, st)
    if got is None:
        return UNKNOWN
    exits, refs = got
    if refs:
        return UNKNOWN  # it also writes an argument: the caller's reads around the call would need ordering
    values = [v for _, v in exits if v is not FALLS]
    if not values or any(v is None for v in values):
        return UNKNOWN
    out = values[0]
    for v in values[1:]:
        out = av.join(out, v)
        if out is UNKNOWN:
            break
    return out


def procedure_effect(walker: "_Walker", call: ast.ProcCall, st: dict) -> dict[Any, Any] | None:
    """The values a user PROC leaves in the caller's routine data passed to its VAR/INOUT parameters (caller key
    → value, UNKNOWN when the exits disagree), or None when the call is not summarised."""
    got = summarise(walker, call, st)
    if got is None:
        return None
    exits, refs = got
    if not exits or not refs:
        return None
    out: dict[Any, Any] = {}
    for caller_key, param_key in refs.values():
        v: Any = None
        for state, _ in exits:
            f = state.get(param_key)
            nv = f.value if f is not None else UNKNOWN
            v = nv if v is None else av.join(v, nv)
            if v is UNKNOWN:
                break
        out[caller_key] = UNKNOWN if v is None else v
    return out


class CalleeShape:
    """What a summary needs to know about a callee once: its optional parameters (the rest of the checks are
    about whether it can be summarised at all)."""

    def __init__(self, optional: list[str]):
        self.optional = optional


def callee_shape(callee: ast.Routine) -> CalleeShape | None:
    """None when the callee cannot be summarised: GOTO in it, or too large."""
    count = 0
    for body in routine_bodies(callee):
        for s in iter_statements(body):
            count += 1
            if isinstance(s, ast.Goto) or count > MAX_STATEMENTS:
                return None
    optional = [p.name.key for g in callee.params if g.optional for p in g.alternatives if isinstance(p, ast.Param)]
    return CalleeShape(optional)
