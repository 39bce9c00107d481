"""Ticks of a page whose only motion is a few free bodies under a pure field, in one loop.

E9's tick (two planets, `field` proved pure and written as Python, no process) spent most
of its time around the physics: the tick's input, the scheduler's round, the dynamics'
call and its checks, the moves one by one through `bulkmove.move_few` and `Page.draw`, the
frame through `Page.record`. When nothing but the bodies can change during the ticks asked
for, `run_free_ticks` does the same work in one Python loop: the field's values
(`fieldscalar.py`), the semi-implicit Euler step in the integrator's own arithmetic and
order, each pen's segment as `Page._line` holds it, and the frame as `Page.record` notes it.
The rows held are the same, so the recording is the same to the byte (tests compare it).

Anything the loop does not know — a field that falls back (an error to place, an output
to check), a position out of reach or not a float, an input event due — ends the loop
before that tick changes anything: the page's general tick then runs it, and gives the
same error at the same tick as before.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .bulkmove import REACH
from .dynamics import FIELD, ZERO
from .frames import IDENTITY, Pose
from .shapes import NORMAL_SIZE
from .turtle import PEN_ERASE, PEN_UP

isfinite = math.isfinite
new_pose = Pose.__new__
set_x, set_y, set_heading = (Pose.__dict__[name].__set__ for name in ("x", "y", "heading"))

if TYPE_CHECKING:
    from .fieldscalar import ScalarField
    from .page import Page
    from .turtle import Turtle


def run_free_ticks(page: Page, count: int, flush_rows: int) -> int:
    """Runs up to `count` ticks of the page in the tight loop; gives how many it ran (0 when
    the page is not such a page: the caller runs the rest tick by tick)."""
    plan = _plan(page, count)
    if plan is None:
        return 0
    scalar, bodies, ticks = plan
    vector_field = page.dynamics.vector_field  # type: ignore[union-attr] # _plan saw it
    done = 0
    # The segments drawn, as columns in the order of a row (`Page._line`'s): held as one
    # block, a conversion a column, where rows cost a transposition too (a fifth of E9).
    columns: tuple[list, ...] = tuple([] for _ in range(9))
    try:
        done = _loop(page, scalar, bodies, ticks, flush_rows=flush_rows, columns=columns)
    except BaseException:
        _hold(page, columns)
        page.touch()  # an interrupt: the frame of the tick it cut, as the general tick's
        page.record()
        raise
    finally:
        _hold(page, columns)
        vector_field.note_scalar(done)
    return done


def _plan(page: Page, count: int) -> tuple[ScalarField, list[Turtle], int] | None:
    """The field, the bodies and how many ticks the loop may run, or None."""
    dynamics = page.dynamics
    if (
        dynamics is None
        or page.scheduler.processes
        or page.plots.curves
        or page.mode != "window"
        or page.picture is not None
        or dynamics.integrator != "euler"
        or dynamics.substeps != 1
        or not dynamics.vectorize
    ):
        return None
    runtime = dynamics.runtime
    procedure = runtime.procedures.get(FIELD)
    if procedure is None or procedure.definition is dynamics.failed_field:
        return None
    definition = procedure.definition
    if definition.inputs or definition.optional or definition.rest is not None:
        return None  # the general tick's error
    turtles = page.turtles.values()
    bodies = [t for t in turtles if not t.fixed or t.velocity != ZERO]
    scalar = dynamics.vector_field.scalar_for(runtime, bodies) if bodies else None
    if scalar is None or any(
        t.carrier is not None or t.placement is not IDENTITY or t.passengers for t in turtles
    ):
        return None
    due = runtime.keyboard.events.first_tick(page.name)
    ticks = count if due is None else min(count, due - page.tick - 1)
    return (scalar, bodies, ticks) if ticks > 0 else None


def _loop(page: Page, scalar: ScalarField, bodies: list[Turtle], ticks: int, *,
          flush_rows: int, columns: tuple[list, ...]) -> int:
    """The ticks; gives how many ran (each one wholly, or not at all)."""
    rows, plan = _rows_and_plan(page, bodies)
    frames = page._frames
    append_tick, append_start, append_turtle, append_x0, append_y0, append_x1, append_y1, \
        append_ink, append_width = (column.append for column in columns)
    field = scalar.function
    scalar.prepare(page)
    h = 1.0  # the integrator's step (1 / substeps): the very arithmetic of `_euler`
    for done in range(ticks):
        moves = []
        for body, _place, _ink, pulled in plan:
            # `ScalarField.accelerations`: what it takes without a conversion, else the
            # general tick's paths (a raise there, a Logo error placed turtle by turtle).
            if pulled:
                try:
                    value = field(body)
                except Exception:
                    return done
                if not (type(value) is tuple and len(value) == 2 and _finite(*value)):
                    return done
                ax, ay = value
            else:
                ax, ay = ZERO
            vx, vy = body.velocity
            vx, vy = vx + ax * h, vy + ay * h
            pose = body.pose
            x, y = pose.x + vx * h, pose.y + vy * h
            if not (x.__class__ is float and y.__class__ is float
                    and -REACH <= x <= REACH and -REACH <= y <= REACH):
                return done  # `Page.move`'s error, or its conversion, in the general tick
            moves.append((pose, x, y, (vx, vy)))
        # Checked: the tick happens, in the order of the general tick's moves.
        tick = page.tick = page.tick + 1
        frame_tick, latest = page._frame_tick, page._frame_positions
        changed = False
        for (body, place, ink, _), (pose, x, y, velocity) in zip(plan, moves, strict=True):
            # `bulkmove._moved`, its slots set through their descriptors (a third faster)
            body.pose = moved = new_pose(Pose)
            set_x(moved, x)
            set_y(moved, y)
            set_heading(moved, pose.heading)
            body.velocity = velocity
            start = (pose.x, pose.y)
            if start != (x, y):
                changed = True
                if ink is not None:
                    # `Page._line`'s row (window mode: one piece).
                    append_tick(tick)
                    append_start(tick - (latest.get(body.index) == start and frame_tick < tick))
                    append_turtle(body.index)
                    append_x0(pose.x)
                    append_y0(pose.y)
                    append_x1(x)
                    append_y1(y)
                    append_ink(ink)
                    append_width(body.pen_size)
                rows[place] = (body.index, x, y, *rows[place][3:])
        if changed:
            _note_frame(page, tick, rows, plan)
        if len(frames) + len(page._segments) + len(columns[0]) > flush_rows:
            _hold(page, columns)
            page.flush()
    return ticks


def _note_frame(page: Page, tick: int, rows: list[tuple], plan: list[tuple]) -> None:
    """`Page.record` for a tick where a body moved: the rows were the last noted (it ran
    at the end of the tick before), so they make a new frame."""
    page._last_state = tuple(rows)
    page._frames.extend([(tick, *row) for row in rows])
    page._frame_tick = tick
    latest = page._frame_positions
    for body, place, _, _ in plan:
        latest[body.index] = rows[place][1:3]


def _finite(ax: object, ay: object) -> bool:
    """Two ints or floats, finite."""
    return (
        (type(ax) is float or type(ax) is int)
        and (type(ay) is float or type(ay) is int)
        and isfinite(ax)  # type: ignore[arg-type]
        and isfinite(ay)  # type: ignore[arg-type]
    )


def _rows_and_plan(page: Page, bodies: list[Turtle]) -> tuple[list[tuple], list[tuple]]:
    """The frame rows of every turtle, as `Page.record` writes them (the bodies' change),
    and each body with its place among them, its pen's colour (None when up), whether
    the field pulls it."""
    turtles = list(page.turtles.values())
    rows = [
        (t.index, t.pose.x, t.pose.y, t.pose.heading, t.size / NORMAL_SIZE, t.color, t.visible)
        for t in turtles
    ]
    background = page.background
    plan = [
        (
            body,
            turtles.index(body),
            None if body.pen == PEN_UP else background if body.pen == PEN_ERASE else body.color,
            not body.fixed,
        )
        for body in bodies
    ]
    return rows, plan


def _hold(page: Page, columns: tuple[list, ...]) -> None:
    """Gives the page the segments the loop drew, as a block of columns."""
    if columns[0]:
        page.hold_segments(tuple(np.asarray(column) for column in columns))
        for column in columns:
            column.clear()

