"""The turtle vocabulary of MicroWorlds, and the paper's frames of reference.

Motion, pen and position primitives work in the current turtle's own plane; `abspos` and
`absheading` give the pose on the page. `stick_to "name` glues the current turtle's plane to
that turtle, `transfix` shows the page from the current turtle's point of view.

These register in `WORLD_PRIMITIVES`, which a `Project` adds to the language's table.
"""

from __future__ import annotations

import math
from typing import Any

from ..errors import LogoError
from ..language.values import FALSE, TRUE, Value, logo_bool
from ..runtime.primitives import Primitive, doesnt_like, primitive
from ..runtime.primitives.math import number
from .colors import color_number
from .frames import Pose, heading_of
from .page import PAGE_MODES
from .turtle import PEN_DOWN, PEN_ERASE, PEN_UP, Turtle

WORLD_PRIMITIVES: dict[str, Primitive] = {}


def world_primitive(*names: str, **options: Any) -> Any:
    """Registers a primitive of the world's vocabulary (it takes the runtime first)."""
    return primitive(*names, table=WORLD_PRIMITIVES, needs_runtime=True, **options)


def _me(runtime: Any) -> Turtle:
    return runtime.world.current_turtle()


def _name(primitive_name: str, value: Value) -> str:
    if type(value) is tuple or value == "":
        raise doesnt_like(primitive_name, value)
    return str(value).lower()


def _point(primitive_name: str, value: Value) -> tuple[float, float]:
    if type(value) is not tuple or len(value) != 2:
        raise doesnt_like(primitive_name, value)
    x, y = (number(primitive_name, item) for item in value)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise doesnt_like(primitive_name, value)
    return float(x), float(y)


def _finite(primitive_name: str, value: Value) -> float:
    result = number(primitive_name, value)
    if not math.isfinite(result):
        raise doesnt_like(primitive_name, value)
    return float(result)


def _number_out(value: float) -> int | float:
    """Positions print as Logo numbers: 10.0 is 10, and -0.0 is 0."""
    return value + 0.0


# --- turtles -------------------------------------------------------------------------------


@world_primitive("newturtle", arity=(1, 1, 1), outputs=False)
def newturtle(runtime: Any, name: Value) -> None:
    """newturtle "name: a new turtle at home, heading north, pen up; it becomes the one
    you talk to."""
    turtle = runtime.world.page.new_turtle(_name("newturtle", name))
    runtime.world.set_current_owner(turtle)


@world_primitive("remove", arity=(1, 1, 1), outputs=False)
def remove(runtime: Any, name: Value) -> None:
    """remove "name: take the turtle off the page."""
    page = runtime.world.page
    page.remove(page.turtle(_name("remove", name)))


@world_primitive("clearturtles", arity=(0, 0, 0), outputs=False)
def clearturtles(runtime: Any) -> None:
    """clearturtles: remove every turtle from the page."""
    page = runtime.world.page
    for turtle in list(page.turtles.values()):
        page.remove(turtle)


@world_primitive("turtles", arity=(0, 0, 0))
def turtles(runtime: Any) -> tuple:
    """turtles: the names of the turtles on the page, oldest first."""
    return tuple(runtime.world.page.turtles)


@world_primitive("who", arity=(0, 0, 0))
def who(runtime: Any) -> str:
    """who: the name of the turtle being talked to."""
    return _me(runtime).name


@world_primitive("talkto", "tto", arity=(1, 1, 1), outputs=False)
def talkto(runtime: Any, name: Value) -> None:
    """talkto "name (tto; or `name,` before instructions): talk to that turtle from now on."""
    world = runtime.world
    world.set_current_owner(world.page.turtle(_name("talkto", name)))


def _ask_each(runtime: Any, names: Value, instructions: Value) -> list[Any]:
    if type(instructions) is not tuple:
        raise doesnt_like("ask", instructions)
    world = runtime.world
    page = world.page
    chosen = names if type(names) is tuple else (names,)
    targets = [page.turtle(_name("ask", name)) for name in chosen]
    previous = world.current_owner()
    results = []
    try:
        for target in targets:
            world.set_current_owner(target)
            results.append(runtime.run_list(instructions))
    finally:
        world.set_current_owner(previous)
    return results


@world_primitive("ask", arity=(2, 2, 2), outputs=None)
def ask(runtime: Any, names: Value, instructions: Value) -> Value | None:
    """ask "name [instructions], ask [t1 t2] [instructions]: those turtles run the
    instructions; ask "name [pos] outputs what they output (a list of outputs for a list)."""
    if type(names) is str and type(instructions) is tuple:
        # One turtle: the common case (`ask :who [pos]` in a field), kept short.
        page = runtime.world.page
        target = page.turtles.get(names) or page.turtle(_name("ask", names))
        previous = page.current
        page.current = target
        try:
            return runtime.run_list(instructions)
        finally:
            page.current = previous
    results = _ask_each(runtime, names, instructions)
    if type(names) is not tuple:
        return results[0]
    if all(result is None for result in results):
        return None
    return tuple(results)


@world_primitive("everyone", arity=(1, 1, 1), outputs=False)
def everyone(runtime: Any, instructions: Value) -> None:
    """everyone [instructions]: every turtle on the page runs the instructions in turn."""
    names = tuple(runtime.world.page.turtles)
    for result in _ask_each(runtime, names, instructions):
        runtime.check_result(result)


# --- motion (in the turtle's own plane) ----------------------------------------------------


def _go(runtime: Any, turtle: Turtle, pose: Pose, turn: float = 0.0) -> None:
    runtime.world.page.move(turtle, pose, turn)


@world_primitive("forward", "fd", arity=(1, 1, 1), outputs=False)
def forward(runtime: Any, distance: Value) -> None:
    """forward n (fd): move n steps ahead."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.forward(_finite("forward", distance)))


@world_primitive("back", "bk", arity=(1, 1, 1), outputs=False)
def back(runtime: Any, distance: Value) -> None:
    """back n (bk): move n steps back."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.forward(-_finite("back", distance)))


@world_primitive("right", "rt", arity=(1, 1, 1), outputs=False)
def right(runtime: Any, degrees: Value) -> None:
    """right n (rt): turn n degrees clockwise; turtles stuck to this one swing round it."""
    turtle = _me(runtime)
    angle = _finite("right", degrees)
    _go(runtime, turtle, turtle.pose.turned(angle), angle)


@world_primitive("left", "lt", arity=(1, 1, 1), outputs=False)
def left(runtime: Any, degrees: Value) -> None:
    """left n (lt): turn n degrees counterclockwise."""
    turtle = _me(runtime)
    angle = -_finite("left", degrees)
    _go(runtime, turtle, turtle.pose.turned(angle), angle)


def _turn_to(runtime: Any, turtle: Turtle, heading: float) -> None:
    turn = (heading - turtle.pose.heading + 180.0) % 360.0 - 180.0
    _go(runtime, turtle, Pose(turtle.pose.x, turtle.pose.y, heading), turn)


@world_primitive("setheading", "seth", arity=(1, 1, 1), outputs=False)
def setheading(runtime: Any, heading: Value) -> None:
    """setheading n (seth): face heading n (0 north, 90 east) on the turtle's plane."""
    _turn_to(runtime, _me(runtime), _finite("setheading", heading))


@world_primitive("home", arity=(0, 0, 0), outputs=False)
def home(runtime: Any) -> None:
    """home: go to [0 0] facing north."""
    turtle = _me(runtime)
    turn = (-turtle.pose.heading + 180.0) % 360.0 - 180.0
    _go(runtime, turtle, Pose(0.0, 0.0, 0.0), turn)


@world_primitive("setpos", arity=(1, 1, 1), outputs=False)
def setpos(runtime: Any, position: Value) -> None:
    """setpos [x y]: go to that point of the turtle's plane."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.moved_to(*_point("setpos", position)))


@world_primitive("setxy", arity=(2, 2, 2), outputs=False)
def setxy(runtime: Any, x: Value, y: Value) -> None:
    """setxy x y: go to the point (x, y)."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.moved_to(_finite("setxy", x), _finite("setxy", y)))


@world_primitive("setx", arity=(1, 1, 1), outputs=False)
def setx(runtime: Any, x: Value) -> None:
    """setx x: go sideways to x."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.moved_to(_finite("setx", x), turtle.pose.y))


@world_primitive("sety", arity=(1, 1, 1), outputs=False)
def sety(runtime: Any, y: Value) -> None:
    """sety y: go up or down to y."""
    turtle = _me(runtime)
    _go(runtime, turtle, turtle.pose.moved_to(turtle.pose.x, _finite("sety", y)))


@world_primitive("pos", arity=(0, 0, 0))
def pos(runtime: Any) -> tuple:
    """pos: [x y], where the turtle is on its plane."""
    pose = _me(runtime).pose
    return (_number_out(pose.x), _number_out(pose.y))


@world_primitive("xcor", arity=(0, 0, 0))
def xcor(runtime: Any) -> float:
    """xcor: the turtle's x on its plane."""
    return _number_out(_me(runtime).pose.x)


@world_primitive("ycor", arity=(0, 0, 0))
def ycor(runtime: Any) -> float:
    """ycor: the turtle's y on its plane."""
    return _number_out(_me(runtime).pose.y)


@world_primitive("heading", arity=(0, 0, 0))
def heading(runtime: Any) -> float:
    """heading: the turtle's heading on its plane, 0 to 360."""
    return _number_out(_me(runtime).pose.heading)


@world_primitive("abspos", arity=(0, 0, 0))
def abspos(runtime: Any) -> tuple:
    """abspos: [x y], where the turtle is on the page, whatever plane it is on."""
    pose = _me(runtime).page_pose()
    return (_number_out(pose.x), _number_out(pose.y))


@world_primitive("absheading", arity=(0, 0, 0))
def absheading(runtime: Any) -> float:
    """absheading: the turtle's heading on the page."""
    return _number_out(_me(runtime).page_pose().heading)


def _target_on_my_plane(runtime: Any, primitive_name: str, target: Value) -> tuple[float, float]:
    """Where a target (a turtle's name, or [x y] on my plane) is, in my plane's terms."""
    me = _me(runtime)
    if type(target) is tuple:
        return _point(primitive_name, target)
    other = runtime.world.page.turtle(_name(primitive_name, target))
    return me.plane_frame().apply_inverse(other.page_pose().position)


@world_primitive("towards", arity=(1, 1, 1), outputs=False)
def towards(runtime: Any, target: Value) -> None:
    """towards "name: turn to face that turtle (MicroWorlds: a command); towards [x y]
    faces a point of the turtle's plane."""
    me = _me(runtime)
    x, y = _target_on_my_plane(runtime, "towards", target)
    if (x, y) != me.pose.position:
        _turn_to(runtime, me, heading_of(x - me.pose.x, y - me.pose.y))


@world_primitive("distance", arity=(1, 1, 1))
def distance(runtime: Any, target: Value) -> float:
    """distance "name: how far that turtle is; distance [x y]: how far that point is."""
    me = _me(runtime)
    x, y = _target_on_my_plane(runtime, "distance", target)
    return math.hypot(x - me.pose.x, y - me.pose.y)


# --- pen and looks -------------------------------------------------------------------------


def _set_pen(runtime: Any, state: str) -> None:
    _me(runtime).pen = state


@world_primitive("pendown", "pd", arity=(0, 0, 0), outputs=False)
def pendown(runtime: Any) -> None:
    """pendown (pd): draw when moving."""
    _set_pen(runtime, PEN_DOWN)


@world_primitive("penup", "pu", arity=(0, 0, 0), outputs=False)
def penup(runtime: Any) -> None:
    """penup (pu): move without drawing."""
    _set_pen(runtime, PEN_UP)


@world_primitive("penerase", "pe", arity=(0, 0, 0), outputs=False)
def penerase(runtime: Any) -> None:
    """penerase (pe): moving rubs out, drawing in the background colour."""
    _set_pen(runtime, PEN_ERASE)


@world_primitive("pendown?", "pendownp", arity=(0, 0, 0))
def pendown_p(runtime: Any) -> str:
    """pendown?: true if the pen is down."""
    return logo_bool(_me(runtime).pen == PEN_DOWN)


def _color(primitive_name: str, value: Value) -> float:
    if type(value) is tuple:
        raise doesnt_like(primitive_name, value)
    try:
        return color_number(value if type(value) is not str else value.lower())
    except (ValueError, TypeError):
        raise doesnt_like(primitive_name, value) from None


@world_primitive("setcolor", "setc", arity=(1, 1, 1), outputs=False)
def setcolor(runtime: Any, color: Value) -> None:
    """setcolor n (setc): the turtle's and its pen's colour: a number 0-139 or a name such
    as "red (see the colour table)."""
    turtle = _me(runtime)
    turtle.color = _color("setcolor", color)
    runtime.world.page.touch()


@world_primitive("color", arity=(0, 0, 0))
def color(runtime: Any) -> float:
    """color: the turtle's colour number."""
    return _number_out(_me(runtime).color)


@world_primitive("setpensize", arity=(1, 1, 1), outputs=False)
def setpensize(runtime: Any, size: Value) -> None:
    """setpensize n: the pen's width in pixels (1 to 100)."""
    width = _finite("setpensize", size)
    if not 0 < width <= 100:
        raise doesnt_like("setpensize", size)
    _me(runtime).pen_size = width


@world_primitive("pensize", arity=(0, 0, 0))
def pensize(runtime: Any) -> float:
    """pensize: the pen's width."""
    return _number_out(_me(runtime).pen_size)


@world_primitive("showturtle", "st", arity=(0, 0, 0), outputs=False)
def showturtle(runtime: Any) -> None:
    """showturtle (st): show the turtle."""
    _me(runtime).visible = True
    runtime.world.page.touch()


@world_primitive("hideturtle", "ht", arity=(0, 0, 0), outputs=False)
def hideturtle(runtime: Any) -> None:
    """hideturtle (ht): hide the turtle (its pen still draws)."""
    _me(runtime).visible = False
    runtime.world.page.touch()


@world_primitive("shown?", "shownp", arity=(0, 0, 0))
def shown_p(runtime: Any) -> str:
    """shown?: true if the turtle is shown."""
    return TRUE if _me(runtime).visible else FALSE


@world_primitive("setsize", arity=(1, 1, 1), outputs=False)
def setsize(runtime: Any, size: Value) -> None:
    """setsize n: the turtle's size (1 is the standard size)."""
    value = _finite("setsize", size)
    if value <= 0:
        raise doesnt_like("setsize", size)
    _me(runtime).size = value
    runtime.world.page.touch()


@world_primitive("size", arity=(0, 0, 0))
def size(runtime: Any) -> float:
    """size: the turtle's size."""
    return _number_out(_me(runtime).size)


# --- the page --------------------------------------------------------------------------------


@world_primitive("clean", arity=(0, 0, 0), outputs=False)
def clean(runtime: Any) -> None:
    """clean: erase the drawing; the turtles stay where they are."""
    runtime.world.page.clean()


@world_primitive("cg", "cleargraphics", arity=(0, 0, 0), outputs=False)
def cg(runtime: Any) -> None:
    """cg: erase the drawing and send the current turtle home."""
    home(runtime)  # first, so that the way home is erased too
    runtime.world.page.clean()


@world_primitive("newpage", arity=(1, 1, 1), outputs=False)
def newpage(runtime: Any, name: Value) -> None:
    """newpage "name: a new empty page, which becomes the current one."""
    runtime.world.new_page(_name("newpage", name))


@world_primitive("getpage", arity=(1, 1, 1), outputs=False)
def getpage(runtime: Any, name: Value) -> None:
    """getpage "name: go to that page."""
    runtime.world.get_page(_name("getpage", name))


@world_primitive("page", arity=(0, 0, 0))
def page(runtime: Any) -> str:
    """page: the name of the current page."""
    return runtime.world.page.name


def _set_mode(runtime: Any, mode: str) -> None:
    assert mode in PAGE_MODES
    runtime.world.page.mode = mode


@world_primitive("wrap", arity=(0, 0, 0), outputs=False)
def wrap(runtime: Any) -> None:
    """wrap: turtles leaving the page come back on the other side (the page is a torus)."""
    _set_mode(runtime, "wrap")


@world_primitive("fence", arity=(0, 0, 0), outputs=False)
def fence(runtime: Any) -> None:
    """fence: a turtle may not leave the page (moving out is an error)."""
    _set_mode(runtime, "fence")


@world_primitive("window", arity=(0, 0, 0), outputs=False)
def window(runtime: Any) -> None:
    """window: the plane has no edge (the default; physics needs it)."""
    _set_mode(runtime, "window")


@world_primitive("ticks", arity=(0, 0, 0))
def ticks(runtime: Any) -> int:
    """ticks: how many ticks the page's clock has run."""
    return runtime.world.page.tick


@world_primitive("resett", arity=(0, 0, 0), outputs=False)
def resett(runtime: Any) -> None:
    """resett: set the timer back to 0."""
    page_ = runtime.world.page
    page_.timer_zero = page_.tick


@world_primitive("timer", arity=(0, 0, 0))
def timer(runtime: Any) -> float:
    """timer: tenths of a second of page time since resett (6 ticks a tenth)."""
    page_ = runtime.world.page
    return (page_.tick - page_.timer_zero) / 6


@world_primitive("setbg", arity=(1, 1, 1), outputs=False)
def setbg(runtime: Any, color_value: Value) -> None:
    """setbg n: the page's background colour."""
    runtime.world.page.background = _color("setbg", color_value)


# --- frames of reference (the paper) ---------------------------------------------------------


@world_primitive("stick_to", arity=(1, 1, 1), outputs=False)
def stick_to(runtime: Any, name: Value) -> None:
    """stick_to "name: glue the current turtle's plane to that turtle as it is now; from
    then on that turtle's moves and turns carry this one's plane, and the turtle with it."""
    me = _me(runtime)
    carrier = runtime.world.page.turtle(_name("stick_to", name))
    if carrier is me:
        raise LogoError("custom", text=f"{me.name} can't stick to itself")
    if me in carrier.carriers():
        raise LogoError(
            "custom", text=f"{me.name} can't stick to {carrier.name}: {carrier.name} is stuck to it"
        )
    me.stick_to(carrier)


@world_primitive("unstick", arity=(0, 0, 0), outputs=False)
def unstick(runtime: Any) -> None:
    """unstick: put the current turtle's plane back on the page, where it is now."""
    _me(runtime).unstick()


@world_primitive("transfix", arity=(0, 0, 0), outputs=False)
def transfix(runtime: Any) -> None:
    """transfix: show the page from the current turtle's point of view: it stays in the
    middle, heading up, and everything else moves round it."""
    runtime.world.page.set_observer(_me(runtime))


@world_primitive("untransfix", arity=(0, 0, 0), outputs=False)
def untransfix(runtime: Any) -> None:
    """untransfix: show the page itself again."""
    runtime.world.page.set_observer(None)
