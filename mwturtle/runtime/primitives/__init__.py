"""The primitive table: name → arity, whether it outputs, and the Python function.

Each family module registers its primitives with `@primitive(...)` when imported;
`all_primitives()` imports them all and gives the table.
"""

from __future__ import annotations

from collections.abc import Callable, Generator
from dataclasses import dataclass
from typing import Any

from ...errors import LogoError
from ...language.treeify import Arity
from ...language.values import quoted_form


@dataclass(frozen=True)
class Primitive:
    """One primitive: its names, arity, output behaviour and function.

    `outputs` is True for reporters, False for commands, None when it depends on the inputs
    (`run`, `ifelse`). A function with `needs_runtime` takes the interpreter first.

    `runs` lists the inputs that are instructions the primitive runs in place (`-1`: every
    input that is a list), as `repeat`'s second. Such a primitive is written once, as a
    generator that yields each list to run and is sent back its value
    (`result = yield instructions`): the runtime drives it plainly, or, in a process, on
    the process's own stack, so the list may `wait` (`runtime/trampoline.py`).
    """

    name: str
    arity: Arity
    outputs: bool | None
    function: Callable[..., Any]
    needs_runtime: bool = False
    doc: str = ""
    runs: tuple[int, ...] | None = None


# A stepwise primitive (`runs=`): yields each instruction list it runs, is sent its value.
Steps = Generator[tuple, Any, Any]

PRIMITIVES: dict[str, Primitive] = {}


def primitive(
    *names: str,
    arity: tuple[int, int, int],
    outputs: bool | None = True,
    needs_runtime: bool = False,
    runs: tuple[int, ...] | None = None,
    table: dict[str, Primitive] | None = None,
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Registers a function as the primitive `names[0]`, the other names being aliases, in
    the language's table or in `table` (later stages keep their vocabulary apart)."""
    target = PRIMITIVES if table is None else table

    def register(function: Callable[..., Any]) -> Callable[..., Any]:
        entry = Primitive(
            name=names[0],
            arity=Arity(*arity),
            outputs=outputs,
            function=function,
            needs_runtime=needs_runtime,
            doc=(function.__doc__ or "").strip(),
            runs=runs,
        )
        for name in names:
            target[name] = entry
        return function

    return register


def all_primitives() -> dict[str, Primitive]:
    """Gives the whole table, every family loaded."""
    # Imported here, not at the top: the family modules import this one for `primitive`.
    from . import (  # noqa: F401, PLC0415
        arrays,
        control,
        lists,
        logic,
        math,
        output,
        procedures,
        processes,
        variables,
        vectors,
        workspace,
    )

    return PRIMITIVES


def doesnt_like(name: str, value: Any) -> LogoError:
    """The error for an input of the wrong kind, worded as Logo does."""
    if value is None:
        return LogoError("custom", text=f"{name} got no input (something didn't output)")
    return LogoError("doesnt_like", name=name, value=quoted_form(value))
