"""The paper's dynamics vocabulary: velocity, mass, fixed turtles, and the integrator.

Velocity is in units per tick on the turtle's own plane; the `field` procedure, if there is
one, gives accelerations (see `dynamics.py`). `ask :who [mass]` reads another turtle's.
"""

from __future__ import annotations

from ...errors import LogoError
from ...language.values import FALSE, TRUE, Value, logo_bool, quoted_form
from ...runtime.inputs import doesnt_like, integer
from ..dynamics import INTEGRATORS, MAX_SUBSTEPS, Dynamics
from ..ports import WorldRuntime
from . import current_turtle, finite_input, number_out, point_input, world_primitive


def _dynamics(runtime: WorldRuntime) -> Dynamics:
    """Gives the current page's dynamics, putting one in if it was taken out."""
    page = runtime.world.page
    if page.dynamics is None:
        page.dynamics = Dynamics(runtime)
    return page.dynamics


@world_primitive("velocity", arity=(0, 0, 0))
def velocity(runtime: WorldRuntime) -> tuple:
    """velocity: [vx vy], how far the turtle goes each tick on its plane."""
    vx, vy = current_turtle(runtime).velocity
    return (number_out(vx), number_out(vy))


@world_primitive("setvelocity", arity=(1, 1, 1), outputs=False)
def setvelocity(runtime: WorldRuntime, value: Value) -> None:
    """setvelocity [vx vy]: from now on the turtle goes vx, vy each tick (changed by the
    field, if there is one)."""
    current_turtle(runtime).velocity = point_input("setvelocity", value)


@world_primitive("mass", arity=(0, 0, 0))
def mass(runtime: WorldRuntime) -> float:
    """mass: the turtle's mass (1 unless set)."""
    return number_out(current_turtle(runtime).mass)


@world_primitive("setmass", arity=(1, 1, 1), outputs=False)
def setmass(runtime: WorldRuntime, value: Value) -> None:
    """setmass n: the turtle's mass, a number more than 0."""
    amount = finite_input("setmass", value)
    if amount <= 0:
        raise LogoError("mass_not_positive", value=quoted_form(value))
    current_turtle(runtime).mass = amount


@world_primitive("setfixed", arity=(1, 1, 1), outputs=False)
def setfixed(runtime: WorldRuntime, value: Value) -> None:
    """setfixed "true: the field does not act on the turtle (a pivot, a tractor); it still
    goes on at its velocity. setfixed "false puts it back under the field."""
    word = str(value).lower() if type(value) is not tuple else None
    if word not in {TRUE, FALSE}:
        raise doesnt_like("setfixed", value)
    current_turtle(runtime).fixed = word == TRUE


@world_primitive("fixed?", "fixedp", arity=(0, 0, 0))
def fixed_p(runtime: WorldRuntime) -> str:
    """fixed?: true if the field does not act on the turtle."""
    return logo_bool(current_turtle(runtime).fixed)


@world_primitive("setintegrator", arity=(1, 1, 1), outputs=False)
def setintegrator(runtime: WorldRuntime, value: Value) -> None:
    """setintegrator "euler (the paper's, the default), "verlet or "rk4: how the page's
    dynamics step is computed."""
    word = str(value).lower() if type(value) is not tuple else None
    if word not in INTEGRATORS:
        raise LogoError(
            "bad_integrator", value=quoted_form(value), choices=", ".join(INTEGRATORS)
        )
    _dynamics(runtime).integrator = word


@world_primitive("integrator", arity=(0, 0, 0))
def integrator(runtime: WorldRuntime) -> str:
    """integrator: the page's integrator, euler, verlet or rk4."""
    return _dynamics(runtime).integrator


@world_primitive("setsubsteps", arity=(1, 1, 1), outputs=False)
def setsubsteps(runtime: WorldRuntime, value: Value) -> None:
    """setsubsteps n: the dynamics step of each tick is done as n steps of 1/n tick."""
    count = integer("setsubsteps", value)
    if not 1 <= count <= MAX_SUBSTEPS:
        raise doesnt_like("setsubsteps", value)
    _dynamics(runtime).substeps = count


@world_primitive("substeps", arity=(0, 0, 0))
def substeps(runtime: WorldRuntime) -> int:
    """substeps: how many steps the page's dynamics takes each tick."""
    return _dynamics(runtime).substeps
