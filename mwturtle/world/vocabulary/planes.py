"""The paper's frames of reference: `stick_to`, `unstick`, `transfix`, `untransfix`."""

from __future__ import annotations

from ...errors import LogoError
from ...language.values import Value
from ..ports import WorldRuntime
from . import current_turtle, name_input, world_primitive


@world_primitive("stick_to", arity=(1, 1, 1), outputs=False)
def stick_to(runtime: WorldRuntime, name: Value) -> None:
    """stick_to "name: glue the current turtle's plane to that turtle as it is now; from
    then on that turtle's moves and turns carry this one's plane, and the turtle with it."""
    me = current_turtle(runtime)
    carrier = runtime.world.page.turtle(name_input("stick_to", name))
    if carrier is me:
        raise LogoError("stick_to_itself", turtle=me.name)
    if me in carrier.carriers():
        raise LogoError("stick_to_passenger", turtle=me.name, carrier=carrier.name)
    me.stick_to(carrier)


@world_primitive("unstick", arity=(0, 0, 0), outputs=False)
def unstick(runtime: WorldRuntime) -> None:
    """unstick: put the current turtle's plane back on the page, where it is now."""
    current_turtle(runtime).unstick()


@world_primitive("transfix", arity=(0, 0, 0), outputs=False)
def transfix(runtime: WorldRuntime) -> None:
    """transfix: show the page from the current turtle's point of view: it stays in the
    middle, heading up, and everything else moves round it."""
    runtime.world.page.set_observer(current_turtle(runtime))


@world_primitive("untransfix", arity=(0, 0, 0), outputs=False)
def untransfix(runtime: WorldRuntime) -> None:
    """untransfix: show the page itself again."""
    runtime.world.page.set_observer(None)
