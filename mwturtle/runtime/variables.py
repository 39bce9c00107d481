"""The variable table: shallow binding, one dict of every variable's current value.

A procedure call saves the values its inputs hide and puts them back when it returns;
`local` and `let` do the same for the names they make. Reading `:x` is one dict lookup,
whatever the depth of the call stack.
"""

from __future__ import annotations

from typing import Any

from ..errors import LogoError, hint
from ..language.values import Value

UNBOUND: Any = object()  # what a binding hid when the name had no value before
# Saved bindings: each name with the value it hid (UNBOUND when it had none), oldest first.
Bindings = list[tuple[str, Any]]


class Variables(dict):
    """Every variable's current value; reading a missing one is a Logo error."""

    __slots__ = ()

    def __missing__(self, name: str) -> Value:
        left, dash, right = name.partition("-")
        if dash and left in self:
            # `:x-1` is the variable "x-1": a - between letters is part of a name.
            raise LogoError("no_value", name=name, hint=hint("dash_in_name", left=f":{left}",
                                                            right=right))
        raise LogoError("no_value", name=name)


def restore(variables: Variables, saved: Bindings, mark: int = 0) -> None:
    """Puts back the values hidden by the bindings above `mark`, newest first.

    A binding leaves `saved` only once its value is back: an interrupt anywhere in here
    leaves the rest on the list for whoever unwinds next (the caller's level, the
    scheduler), and doing one again is harmless."""
    while len(saved) > mark:
        name, value = saved[-1]
        if value is UNBOUND:
            variables.pop(name, None)
        else:
            variables[name] = value
        del saved[-1]


def make_local(variables: Variables, saved: Bindings, name: str) -> None:
    """Hides the variable's value until the owner of `saved` ends; it has no value now."""
    saved.append((name, variables.pop(name, UNBOUND)))


def swap_out(variables: Variables, bindings: Bindings) -> list[Any]:
    """Takes a suspended process's bindings out of the table; gives their values, newest
    first, for `swap_in`."""
    values = []
    for name, hidden in reversed(bindings):
        values.append(variables.get(name, UNBOUND))
        if hidden is UNBOUND:
            variables.pop(name, None)
        else:
            variables[name] = hidden
    return values


def swap_in(variables: Variables, bindings: Bindings, values: list[Any]) -> None:
    """Puts a resumed process's bindings back, oldest first."""
    for (name, _hidden), value in zip(bindings, reversed(values), strict=True):
        if value is UNBOUND:
            variables.pop(name, None)
        else:
            variables[name] = value
