"""When two conditions of an IF/ELSEIF chain cover every case between them (``a <= b`` then ``a > b``).

An ELSEIF whose condition is the negation of an earlier branch's condition is reached exactly when the IF would
have taken an ELSE, so the chain has no fall-through path: ``IF x <= lim THEN RETURN 1; ELSEIF x > lim THEN
RETURN 2; ENDIF`` returns on every path. Only side-effect-free operands count (names, literals, record
components, array elements with such indices, arithmetic on them): a function call may return a different value
the second time it is evaluated (``DInput(di1)`` read twice), so two conditions with calls are never taken as
complementary.
"""

from __future__ import annotations

from rapidlint.syntax import ast

# The comparison that is true exactly when the other one is false (for numbers; = and <> for every type).
_NEGATED = {"<": ">=", ">=": "<", "<=": ">", ">": "<=", "=": "<>", "<>": "="}
# The same comparison with its operands swapped (a < b is b > a).
_SWAPPED = {"<": ">", ">": "<", "<=": ">=", ">=": "<=", "=": "=", "<>": "<>"}


def _key(e: ast.Node):
    """A comparable shape of a side-effect-free expression, or None."""
    while isinstance(e, ast.Paren):
        e = e.inner
    if isinstance(e, ast.NameRef):
        return ("n", e.name.key)
    if isinstance(e, ast.NumLit):
        return ("#", e.value)
    if isinstance(e, ast.StrLit):
        return ("s", e.value)
    if isinstance(e, ast.BoolLit):
        return ("b", e.value)
    if isinstance(e, ast.Component):
        base = _key(e.base)
        return None if base is None else ("c", base, e.name.key)
    if isinstance(e, ast.Index):
        parts = [_key(e.base)] + [_key(i) for i in e.indices]
        return None if any(p is None for p in parts) else ("i", *parts)
    if isinstance(e, ast.Unary):
        inner = _key(e.operand)
        return None if inner is None else ("u", e.op.upper(), inner)
    if isinstance(e, ast.Binary):
        left, right = _key(e.left), _key(e.right)
        return None if left is None or right is None else ("o", e.op.upper(), left, right)
    return None


def _comparison(e: ast.Node):
    """``(op, left key, right key)`` of a comparison, or None."""
    while isinstance(e, ast.Paren):
        e = e.inner
    if isinstance(e, ast.Binary) and e.op in _NEGATED:
        left, right = _key(e.left), _key(e.right)
        if left is not None and right is not None:
            return e.op, left, right
    return None


def complementary(a: ast.Node, b: ast.Node) -> bool:
    """True when ``b`` holds exactly when ``a`` does not (``a <= b`` / ``a > b``, ``x = 1`` / ``x <> 1``,
    ``c`` / ``NOT c``), for side-effect-free operands."""
    for x, y in ((a, b), (b, a)):
        while isinstance(y, ast.Paren):
            y = y.inner
        if isinstance(y, ast.Unary) and y.op.upper() == "NOT":
            kx, ky = _key(x), _key(y.operand)
            if kx is not None and kx == ky:
                return True
    ca, cb = _comparison(a), _comparison(b)
    if ca is None or cb is None:
        return False
    op, left, right = ca
    negated = _NEGATED[op]
    return cb == (negated, left, right) or cb == (_SWAPPED[negated], right, left)


def covers_every_case(conditions: list[ast.Node]) -> bool:
    """True when some condition of an IF/ELSEIF chain is the complement of an earlier one: one branch is then
    always taken, as if the chain had an ELSE."""
    return any(complementary(conditions[j], conditions[i]) for i in range(1, len(conditions)) for j in range(i))
