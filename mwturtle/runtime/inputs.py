"""What the runtime makes of a primitive's inputs: numbers, truth values, tick counts, and
the error for an input of the wrong kind.

Shared by the primitive families, the scheduler (`when`'s test, `wait`'s ticks) and the
helpers of generated code (`_truth`, `_repeat_count`, `_wait_ticks`): it imports no family,
so the scheduler and the interpreter need none of them.
"""

from __future__ import annotations

from typing import Any

from ..errors import LogoError
from ..language.values import FALSE, TRUE, Value, as_number, quoted_form

TICKS_PER_TENTH = 6  # 60 ticks per second of simulated time; `wait 1` is a tenth


def doesnt_like(name: str, value: Any) -> LogoError:
    """The error for an input of the wrong kind, worded as Logo does."""
    if value is None:
        return LogoError("no_input", name=name)
    return LogoError("doesnt_like", name=name, value=quoted_form(value))


def number(name: str, value: Value) -> int | float:
    """Gives the value as a number, or raises `name doesn't like ... as input`."""
    if value.__class__ is int or value.__class__ is float:
        return value
    converted = as_number(value) if value.__class__ is str else None
    if converted is None:
        raise doesnt_like(name, value)
    return converted


def integer(name: str, value: Value) -> int:
    """Gives the value as an integer (3.0 is 3), or raises the Logo error."""
    converted = number(name, value)
    if converted.__class__ is int:
        return converted
    if not float.is_integer(converted):  # a float: `number` gives only int and float
        raise doesnt_like(name, value)
    return int(converted)


def truth(value: Any, name: str = "if") -> bool:
    """Gives the Python bool of a Logo truth value, or raises `name doesn't like ...`."""
    if value is TRUE:
        return True
    if value is FALSE:
        return False
    if type(value) is str:
        lowered = value.lower()
        if lowered == TRUE:
            return True
        if lowered == FALSE:
            return False
    raise doesnt_like(name, value)


def repeat_count(value: Value) -> int:
    """Gives how many times `repeat` runs: a whole number, 0 or more (as UCBLogo)."""
    count = number("repeat", value)
    if (type(count) is float and not count.is_integer()) or count < 0:
        raise doesnt_like("repeat", value)
    return int(count)


def wait_ticks(tenths: Value) -> int:
    """Gives the ticks `wait n` sleeps: n tenths of a second at 60 ticks a second."""
    duration = number("wait", tenths)
    if not 0 <= duration < float("inf"):
        raise doesnt_like("wait", tenths)
    return round(duration * TICKS_PER_TENTH)
