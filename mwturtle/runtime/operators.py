"""The infix operators of generated code: `+ - * /`, comparisons, unary minus.

The compiler writes `_add(a, b)` for `a + b` (`language/interface.py`, `OPERATORS`); these
are the functions behind those names (`OPERATOR_FUNCTIONS`, part of the namespace of
`runtime/namespace.py`). Integers stay integers while they fit in 64 bits (as in UCBLogo),
then become floats. Each helper tries the plain Python operation first and only looks at
types when the result is not a number, which keeps `:n - 1` one call.
"""

from __future__ import annotations

import operator
from collections.abc import Callable
from typing import Any

from ..language.values import FALSE, TRUE, Value, equal
from .inputs import doesnt_like, number

_INT64 = 2**63


def fit(result: int | float) -> int | float:
    """Gives an integer result as it is while it fits in 64 bits, else as a float."""
    if type(result) is int and not -_INT64 <= result < _INT64:
        return float(result)
    return result


def _slow(op: str, a: Value, b: Value) -> int | float:
    x, y = number(op, a), number(op, b)
    if op == "+":
        return fit(x + y)
    if op == "-":
        return fit(x - y)
    if op == "*":
        return fit(x * y)
    return op_div(x, y)


def op_add(a: Any, b: Any) -> Any:
    try:
        result = a + b
    except TypeError:
        return _slow("+", a, b)
    if result.__class__ is int:
        # Literal bounds, not _INT64: a constant is cheaper than a global on this hot path.
        if -9223372036854775808 <= result <= 9223372036854775807:
            return result
        return float(result)
    if result.__class__ is float:
        return result
    return _slow("+", a, b)


def op_sub(a: Any, b: Any) -> Any:
    try:
        result = a - b
    except TypeError:
        return _slow("-", a, b)
    if result.__class__ is int:
        # Literal bounds, not _INT64: a constant is cheaper than a global on this hot path.
        if -9223372036854775808 <= result <= 9223372036854775807:
            return result
        return float(result)
    if result.__class__ is float:
        return result
    return _slow("-", a, b)


def op_mul(a: Any, b: Any) -> Any:
    if (a.__class__ is float or a.__class__ is int) and (
        b.__class__ is float or b.__class__ is int
    ):
        return fit(a * b)
    return _slow("*", a, b)


def op_div(a: Any, b: Any) -> Any:
    if not (a.__class__ is float or a.__class__ is int) or not (
        b.__class__ is float or b.__class__ is int
    ):
        return _slow("/", a, b)
    if b == 0:
        raise doesnt_like("/", b)
    return a / b


def op_neg(a: Any) -> Any:
    if a.__class__ is int or a.__class__ is float:
        return -a
    return -number("-", a)


def _compare(op: str, a: Any, b: Any) -> tuple[int | float, int | float]:
    a_is_number = a.__class__ is int or a.__class__ is float
    if a_is_number and (b.__class__ is int or b.__class__ is float):
        return a, b
    return number(op, a), number(op, b)


def _comparison(op: str, compare: Callable[[Any, Any], bool]) -> tuple[Callable, Callable]:
    """Gives the two forms of an ordering operator: a Python bool (for `if` tests) and
    a Logo word (for values)."""

    def as_bool(a: Any, b: Any) -> bool:
        x, y = _compare(op, a, b)
        return compare(x, y)

    def as_word(a: Any, b: Any) -> str:
        return TRUE if as_bool(a, b) else FALSE

    return as_bool, as_word


op_lt_b, op_lt = _comparison("<", operator.lt)
op_gt_b, op_gt = _comparison(">", operator.gt)
op_le_b, op_le = _comparison("<=", operator.le)
op_ge_b, op_ge = _comparison(">=", operator.ge)


def op_eq_b(a: Any, b: Any) -> bool:
    return equal(a, b)


def op_ne_b(a: Any, b: Any) -> bool:
    return not equal(a, b)


def op_eq(a: Any, b: Any) -> str:
    return TRUE if equal(a, b) else FALSE


def op_ne(a: Any, b: Any) -> str:
    return FALSE if equal(a, b) else TRUE


OPERATOR_FUNCTIONS = {
    "_add": op_add,
    "_sub": op_sub,
    "_mul": op_mul,
    "_div": op_div,
    "_neg": op_neg,
    "_eq": op_eq,
    "_ne": op_ne,
    "_lt": op_lt,
    "_gt": op_gt,
    "_le": op_le,
    "_ge": op_ge,
    "_eq_b": op_eq_b,
    "_ne_b": op_ne_b,
    "_lt_b": op_lt_b,
    "_gt_b": op_gt_b,
    "_le_b": op_le_b,
    "_ge_b": op_ge_b,
}
