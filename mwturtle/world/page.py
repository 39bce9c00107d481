"""A page: its turtles, its clock and processes, its observer, and its recording.

Moving a turtle moves everything stuck to it. The page works out every pen's path on the
page: a turtle's own move is a straight line on its (still) plane; a turn of a carrier
sweeps its passengers along arcs, drawn as chords of at most `ARC_STEP_DEGREES`.

What happens is written to the page's `Recording` (trail segments as they are drawn, the
turtles' page poses at the end of every tick): the views read that, never the live turtles.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import LogoError
from ..language.values import show_form
from ..runtime.ports import Runtime
from ..runtime.scheduler import Scheduler
from .colors import PAGE_COLOR, color_number
from .dynamics import Dynamics
from .frames import IDENTITY, Pose
from .freeticks import run_free_ticks
from .input import deliver_input
from .plots import Plots
from .raster import CLEAN_KIND, LABEL_KIND, STAMP_KIND, LabelMark, Picture, SegmentMark, StampMark
from .shapes import (
    FIRST_USER_SHAPE,
    NORMAL_SIZE,
    TURTLE,
    Point,
    Shape,
    shape_numbered,
    user_shape,
)
from .trail import start_tick
from .turtle import PEN_ERASE, Turtle

# Rows held before they are written out to the recording in one go.
FLUSH_ROWS = 50_000
# A column given as one of these holds a value a row (`add_records`); else a value for all.
ROWS_OF = (list, np.ndarray)

# A carried pen's arc is drawn as chords of this many degrees at most: at 300 px from the
# centre of the turn a chord then strays less than 0.05 px from the true arc.
ARC_STEP_DEGREES = 2.0
# How far from the page's centre a turtle may go, in page units either way: the recording
# keeps positions as float32 (at most about 3.4e38), and a move past this (or to infinity, or
# to NaN) is refused with a Logo error rather than recorded as something no view can draw.
REACH = 1e38
# In wrap mode, how many times one move may cross the page (each crossing is a segment).
MOST_CROSSINGS = 10_000
PAGE_MODES = ("window", "wrap", "fence")
DEFAULT_WIDTH, DEFAULT_HEIGHT = 640, 480
# The turtle a fresh page holds (as a new MicroWorlds project does): made when first needed.
FIRST_TURTLE = "t1"
# New turtles whose name is not a colour take these colours in turn.
TURTLE_COLORS = (15.0, 105.0, 55.0, 25.0, 115.0, 85.0, 125.0, 35.0)


# What a clone does not take from its original: who it is, and the planes it carries or
# hangs from (set apart: the clone hangs from the same carrier).
_NOT_CLONED = frozenset({"name", "index", "carrier", "passengers", "owned", "alive"})


class Page:
    """One page of a project: turtles on glass planes, a clock, processes, a recording."""

    def __init__(
        self,
        name: str,
        runtime: Runtime,
        make_recording: Callable[[int, int], Any],
        width: int = DEFAULT_WIDTH,
        height: int = DEFAULT_HEIGHT,
    ) -> None:
        self.name = name
        self.width, self.height = width, height
        self.turtles: dict[str, Turtle] = {}
        self.tick = 0
        self.timer_zero = 0
        self.mode = "window"
        self.background = PAGE_COLOR
        self.observer: Turtle | None = None
        # Who the running code talks to on this page, and the last turtle talked to.
        self.current: Turtle | None = None
        self.latest: Turtle | None = None
        # The turtles `talkto [t1 t2]` talks to (current is the first), else None; and
        # whether a command asked for the current turtle (so a group repeats it).
        self.group: tuple[Turtle, ...] | None = None
        self.turtle_used = False
        self.scheduler = Scheduler(runtime)
        self._interrupts = runtime.interrupts
        # The recording is a later stage of the pipeline: the project hands in how to make
        # one (mwturtle.recording.Recording), so the world never imports it.
        self._recording = make_recording(width, height)
        # The dynamics step of a tick (mass, velocity, field); it also sets the initial
        # values given from Python when the clock first leaves zero.
        self.dynamics: Dynamics | None = Dynamics(runtime)
        # What the ticks drew and left, held here and written out in bulk (`flush`): one
        # numpy append per many ticks instead of several per tick. The rows' values are in
        # the order of the recording's columns (`Recording.add_tick_rows`).
        self._segments: list[tuple[int, int, int, float, float, float, float, float, float]] = []
        self._frames: list[tuple[int, int, float, float, float, float, float, bool]] = []
        # Segments held as columns (a bulk move of the dynamics, `bulkmove.py`), in order
        # with the rows: rows held before a block are made a block of their own first.
        self._segment_blocks: list[tuple[Any, ...]] = []
        self._block_rows = 0  # the segments in those blocks (summed at every tick, it cost)
        # Rows of the recording's further tables noted at a tick (a text box's new text ...),
        # written out after the ticks' own rows: in tick order, and without a flush each.
        self._records: list[tuple[str, int, int, dict[str, Any]]] = []  # table, tick, rows
        self._records_held: dict[str, int] = {}  # rows held, by table
        self._last_state: tuple | None = None
        self._frame_tick = -1
        self._frame_positions: dict[int, tuple[float, float]] = {}
        self._frame_dirty = True
        self._marked = False  # a stamp or label drawn since the last clean
        self._outlines: dict[tuple[Point, ...], Shape] = {}  # the shapes made in Logo
        # The page's pixels, for sensing: made the first time a turtle senses
        # (world/sensing.py); from then on every mark is noted on it too.
        self.picture: Picture | None = None
        # The plots made in Logo (`plot`, `plotxy`): sampled at the end of every tick.
        self.plots = Plots(runtime)

    def __repr__(self) -> str:
        return f"Page({self.name!r}, tick={self.tick}, turtles={list(self.turtles)})"

    @property
    def recording(self) -> Any:
        """The page's recording, everything up to now written out, up to the clock."""
        self.flush()
        self._recording.reach(self.tick)
        return self._recording

    # --- turtles -------------------------------------------------------------------------

    def new_turtle(self, name: str) -> Turtle:
        """Gives a new turtle at home, heading north, pen up (as in MicroWorlds)."""
        if name in self.turtles:
            raise LogoError("turtle_exists", name=name)
        try:
            color = color_number(name)
        except ValueError:
            color = TURTLE_COLORS[len(self.turtles) % len(TURTLE_COLORS)]
        self.flush()
        index = self._recording.add_turtle(name, tick=self.tick)
        turtle = Turtle(name=name, index=index, color=color)
        self.turtles[name] = turtle
        self._frame_dirty = True
        return turtle

    @property
    def fresh(self) -> bool:
        """Whether the page is as it was made: no turtle, nobody talked to. It holds t1 in
        waiting: whatever first needs a turtle (a turtle command, `who`, `turtles`, `t1,`)
        makes it; a first `newturtle` makes its own turtle instead."""
        return not self.turtles and self.current is None

    def first_turtle(self) -> Turtle:
        """Makes the turtle a fresh page holds."""
        return self.new_turtle(FIRST_TURTLE)

    def clone(self, original: Turtle) -> Turtle:
        """Makes a copy of a turtle, named t2, t3... (the first free): its pose on the same
        plane, pen, looks, velocity, mass and `turtlesown` values; not its passengers."""
        number = 1
        while f"t{number}" in self.turtles:
            number += 1
        copy = self.new_turtle(f"t{number}")
        for field in dataclasses.fields(Turtle):
            if field.name not in _NOT_CLONED:
                setattr(copy, field.name, getattr(original, field.name))
        copy.owned = dict(original.owned)
        if original.carrier is not None:
            copy.carrier = original.carrier
            original.carrier.passengers.append(copy)
        return copy

    def turtle(self, name: str) -> Turtle:
        """Gives the turtle with that name, or the Logo error that names it."""
        turtle = self.turtles.get(name.lower())
        if turtle is None:
            if name.lower() == FIRST_TURTLE and self.fresh:
                return self.first_turtle()
            raise LogoError("no_turtle", name=name)
        return turtle

    def remove(self, turtle: Turtle) -> None:
        """Removes a turtle; its passengers' planes go back on the page where they are."""
        for passenger in list(turtle.passengers):
            passenger.unstick()
        turtle.detach()
        if self.observer is turtle:
            self.set_observer(None)
        self.scheduler.stop_owned_by(turtle)
        if self.group is not None and turtle in self.group:
            # The group talks to the turtles left; one left is talked to as itself.
            rest = tuple(member for member in self.group if member is not turtle)
            self.group = rest if len(rest) > 1 else None
            self.current = rest[0]
        turtle.alive = False
        del self.turtles[turtle.name]
        self.flush()
        self._recording.remove_turtle(turtle.index, tick=self.tick)
        self._frame_dirty = True

    # --- motion and pens -----------------------------------------------------------------

    def move(self, turtle: Turtle, new_pose: Pose, turn: float = 0.0, by: str = "a move") -> None:
        """Moves a turtle on its plane to `new_pose`, turning by `turn` degrees on the way
        (the turn decides how its passengers sweep), and draws every pen that moves.

        A move that would take it or a turtle it carries out of `REACH` is refused with a
        Logo error naming `by` (the primitive, or the dynamics): nothing moves."""
        if self.mode == "fence" and turtle.carrier is None:
            self._check_fence(turtle, new_pose)
        elif self.mode == "wrap" and turtle.carrier is None and turtle.pen_down:
            self._check_crossings(turtle, new_pose, by)
        carried = turtle.carried()
        if (
            carried
            or turtle.carrier is not None
            or turtle.placement is not IDENTITY
            or not (-REACH <= new_pose.x <= REACH and -REACH <= new_pose.y <= REACH)
        ):
            self._check_reach(turtle, new_pose, carried, by)
        if abs(turn) > 360.0:
            # Sweeping more than a full turn draws the same circle again: one turn and the rest.
            turn = math.copysign(360.0 + abs(turn) % 360.0, turn)
        pens = [t for t in (turtle, *carried) if t.pen_down]
        if not pens:
            turtle.pose = new_pose
        elif not carried:
            start = turtle.page_pose()
            turtle.pose = new_pose
            self._line(turtle, start.position, turtle.page_pose().position)
        else:
            self._sweep(turtle, new_pose, turn, pens)
        if self.mode != "window" and turtle.carrier is None:
            self._keep_on_page(turtle)
        self._frame_dirty = True

    def _sweep(self, turtle: Turtle, new_pose: Pose, turn: float, pens: list[Turtle]) -> None:
        old_pose = turtle.pose
        steps = max(1, math.ceil(abs(turn) / ARC_STEP_DEGREES))
        previous = [pen.page_pose().position for pen in pens]
        for step in range(1, steps + 1):
            if step == steps:
                turtle.pose = new_pose
            else:
                fraction = step / steps
                turtle.pose = Pose(
                    old_pose.x + (new_pose.x - old_pose.x) * fraction,
                    old_pose.y + (new_pose.y - old_pose.y) * fraction,
                    old_pose.heading + turn * fraction,
                )
            current = [pen.page_pose().position for pen in pens]
            for pen, start, end in zip(pens, previous, current, strict=True):
                self._line(pen, start, end)
            previous = current

    def draw(self, turtle: Turtle, start: tuple[float, float], end: tuple[float, float]) -> None:
        """Draws a turtle's pen from `start` to `end` on the page, as a move of it there
        does (for the dynamics' moves of free turtles, `bulkmove.py`)."""
        self._line(turtle, start, end)

    def _line(self, turtle: Turtle, start: tuple[float, float], end: tuple[float, float]) -> None:
        if start == end:
            return
        color = self.background if turtle.pen == PEN_ERASE else turtle.color
        tick = self.tick
        at_latest = self._frame_positions.get(turtle.index) == start
        started = start_tick(tick, self._frame_tick, at_latest)
        pieces = (
            self._wrapped_pieces(start, end)
            if self.mode == "wrap" and turtle.carrier is None
            else ((start, end),)
        )
        for piece_start, piece_end in pieces:
            self._segments.append(
                (tick, started, turtle.index, *piece_start, *piece_end, color, turtle.pen_size)
            )
            if self.picture is not None:
                self.picture.note(SegmentMark(*piece_start, *piece_end, color, turtle.pen_size))
        if len(self._segments) > FLUSH_ROWS:
            # A long loop in one cell draws within one tick: keep the buffer bounded too.
            self.flush()

    def _wrapped_pieces(
        self, start: tuple[float, float], end: tuple[float, float]
    ) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """Splits a line where it crosses the page edges, each piece moved onto the page."""
        half_w, half_h = self.width / 2, self.height / 2
        (x0, y0), (x1, y1) = start, end
        cuts = {0.0, 1.0}
        for low, size, a, b in ((-half_w, self.width, x0, x1), (-half_h, self.height, y0, y1)):
            if a != b:
                first, last = sorted((a, b))
                k = math.ceil((first - low) / size)
                while low + k * size < last:
                    cuts.add((low + k * size - a) / (b - a))
                    k += 1
        ordered = sorted(t for t in cuts if 0.0 <= t <= 1.0)
        pieces = []
        for t0, t1 in itertools.pairwise(ordered):
            mid_x, mid_y = x0 + (x1 - x0) * (t0 + t1) / 2, y0 + (y1 - y0) * (t0 + t1) / 2
            shift_x = math.floor((mid_x + half_w) / self.width) * self.width
            shift_y = math.floor((mid_y + half_h) / self.height) * self.height
            pieces.append(
                (
                    (x0 + (x1 - x0) * t0 - shift_x, y0 + (y1 - y0) * t0 - shift_y),
                    (x0 + (x1 - x0) * t1 - shift_x, y0 + (y1 - y0) * t1 - shift_y),
                )
            )
        return pieces

    def _check_reach(
        self, turtle: Turtle, new_pose: Pose, carried: list[Turtle], by: str
    ) -> None:
        """Raises the error of a move that would take a turtle out of `REACH`."""
        old_pose = turtle.pose
        turtle.pose = new_pose
        try:
            for moved in (turtle, *carried):
                x, y = moved.page_pose().position
                if not (-REACH <= x <= REACH and -REACH <= y <= REACH):
                    raise self._out_of_reach(by, moved, (x, y))
        finally:
            turtle.pose = old_pose

    def _check_crossings(self, turtle: Turtle, new_pose: Pose, by: str) -> None:
        """In wrap mode a line is drawn in one piece per crossing of the page: a move across
        it more than `MOST_CROSSINGS` times is refused (the page would only fill up)."""
        (x0, y0), (x1, y1) = turtle.page_pose().position, turtle.placement.apply(new_pose.position)
        crossings = abs(x1 - x0) / self.width + abs(y1 - y0) / self.height
        if not crossings <= MOST_CROSSINGS:
            raise LogoError(
                "too_many_crossings",
                name=by,
                turtle=turtle.name,
                most=MOST_CROSSINGS,
                tick=self.tick,
            )

    def check_position(self, turtle: Turtle, by: str) -> None:
        """Raises the Logo error of a turtle put out of `REACH` (by `by`) other than by a
        move: an initial position given from Python."""
        x, y = turtle.page_pose().position
        if not (-REACH <= x <= REACH and -REACH <= y <= REACH):
            raise self._out_of_reach(by, turtle, (x, y))

    def _out_of_reach(self, by: str, turtle: Turtle, position: tuple[float, float]) -> LogoError:
        return LogoError(
            "out_of_reach",
            name=by,
            turtle=turtle.name,
            tick=self.tick,
            position=show_form(position),
            reach=f"{REACH:g}",
        )

    def _on_page(self, position: tuple[float, float]) -> bool:
        x, y = position
        half_w, half_h = self.width / 2, self.height / 2
        return -half_w <= x < half_w and -half_h <= y < half_h

    def _check_fence(self, turtle: Turtle, new_pose: Pose) -> None:
        """In fence mode a move that would leave the page is refused: the turtle stays."""
        if not self._on_page(turtle.placement.apply(new_pose.position)):
            raise LogoError("hit_fence", turtle=turtle.name)

    def _keep_on_page(self, turtle: Turtle) -> None:
        x, y = turtle.page_pose().position
        if self.mode != "wrap" or self._on_page((x, y)):
            return
        half_w, half_h = self.width / 2, self.height / 2
        wrapped_x = (x + half_w) % self.width - half_w
        wrapped_y = (y + half_h) % self.height - half_h
        on_plane = turtle.placement.apply_inverse((wrapped_x, wrapped_y))
        turtle.pose = turtle.pose.moved_to(*on_plane)

    def latest_positions(self, indices: list[int]) -> Any:
        """Gives where the latest frame left these turtles (NaN for one it has not)."""
        nowhere = (math.nan, math.nan)
        found = self._frame_positions
        return np.array([found.get(index, nowhere) for index in indices], dtype=np.float64)

    @property
    def frame_tick(self) -> int:
        """The tick of the latest frame noted (-1 before any)."""
        return self._frame_tick

    def hold_segments(self, columns: tuple[Any, ...]) -> None:
        """Holds many segments drawn this tick, as columns in the order of a row."""
        if self._segments:
            self._segment_blocks.append(tuple(map(np.asarray, zip(*self._segments, strict=True))))
            self._block_rows += len(self._segments)
            self._segments.clear()
        self._segment_blocks.append(columns)
        self._block_rows += len(columns[0])
        if self._block_rows > FLUSH_ROWS:
            self.flush()

    def touch(self) -> None:
        """Notes that a turtle's looks changed, so the tick's frame is written again."""
        self._frame_dirty = True

    def clean(self) -> None:
        """Erases the drawing, stamps and labels too (turtles stay)."""
        self.flush()
        self._recording.add_event(self.tick, "clean")
        if self._marked:  # the marks' own clean, in order among them
            self._add_mark(CLEAN_KIND, None, text=b"")
            self._marked = False
        if self.picture is not None:
            self.picture.clear()

    # --- shapes and marks: the tables `looks`, `marks` and `characters` ------------------

    def set_shape(self, turtle: Turtle, shape: Shape) -> None:
        """Dresses a turtle in a shape from now on."""
        if shape.number == turtle.shape:
            return
        turtle.shape = shape.number
        self.flush()
        self.add_records("looks", turtle=turtle.index, shape=shape.number)
        self._frame_dirty = True

    def worn_shape(self, turtle: Turtle) -> Shape:
        """Gives the shape a turtle wears: the library's, or one made in Logo on this page."""
        return self.shape_of(turtle.shape)

    def shape_of(self, number: int) -> Shape:
        """Gives the shape of a number: the library's, or one made in Logo on this page (the
        turtle for an unknown one)."""
        shape = shape_numbered(number)
        if shape is not None:
            return shape
        made = (shape for shape in self._outlines.values() if shape.number == number)
        return next(made, TURTLE)

    def outline_shape(self, points: tuple[Point, ...]) -> Shape:
        """Gives the shape of an outline made in Logo, recorded the first time it is met."""
        shape = self._outlines.get(points)
        if shape is None:
            shape = user_shape(FIRST_USER_SHAPE + len(self._outlines), points)
            self.flush()
            xs, ys = zip(*points, strict=True)
            self.add_records("outlines", shape=shape.number, x=list(xs), y=list(ys))
            self._outlines[points] = shape
        return shape

    def stamp(self, turtle: Turtle) -> None:
        """Leaves the turtle's picture on the page, where it stands."""
        self._add_mark(STAMP_KIND, turtle, text=b"")

    def label(self, turtle: Turtle, text: str) -> None:
        """Writes text on the page at the turtle, in its colour, `label_height` tall."""
        self._add_mark(LABEL_KIND, turtle, text=text.encode("utf-8", "surrogatepass"))

    def _add_mark(self, kind: int, turtle: Turtle | None, text: bytes) -> None:
        self.flush()
        recording = self._recording
        columns: dict[str, Any] = dict.fromkeys(("x", "y", "heading", "size", "color"), 0.0)
        columns.update(turtle=-1, shape=0)
        if turtle is not None:
            pose = turtle.page_pose()
            shape = shape_numbered(turtle.shape)  # (None for a shape made in Logo: it turns)
            # A label lies along the page; a picture turns with the heading if its shape does.
            rotates = kind != LABEL_KIND and (shape is None or shape.rotates)
            size = turtle.label_height if kind == LABEL_KIND else turtle.size / NORMAL_SIZE
            columns.update(
                turtle=turtle.index, x=pose.x, y=pose.y, heading=pose.heading if rotates else 0.0,
                size=size, color=turtle.color, shape=turtle.shape,
            )
            self._marked = True
            if self.picture is not None:  # sensing sees stamps and labels
                self.picture.note(
                    StampMark(self.worn_shape(turtle), pose.x, pose.y, columns["heading"], size,
                              turtle.color)
                    if kind == STAMP_KIND
                    else LabelMark(text.decode("utf-8", "replace"), pose.x, pose.y, size,
                                   turtle.color)
                )
        columns["mark"] = recording.dropped_segments + recording.segment_count
        columns["text"] = self.noted_rows("characters")
        columns["length"] = len(text)
        self.add_records("marks", kind=kind, **columns)
        if text:
            self.add_records("characters", byte=list(text))

    def record_fill(  # noqa: PLR0917 - the columns of a fill's boxes
        self,
        turtle: Turtle,
        color: float,
        x0: Any,
        y0: Any,
        x1: Any,
        y1: Any,
    ) -> None:
        """Records a fill: boxes of the page (corners in page units) painted in `color`
        after every segment drawn so far (world/sensing.py finds them)."""
        self.flush()
        recording = self._recording
        mark = recording.dropped_segments + recording.segment_count
        self.add_records(
            "fills", turtle=turtle.index, mark=mark, color=color, x0=x0, y0=y0, x1=x1, y1=y1,
            marks=self.noted_rows("marks"),
        )

    def set_background(self, color: float) -> None:
        """Paints the page (the eraser pen draws in this colour from now on)."""
        self.background = color
        self.flush()
        self._recording.add_event(self.tick, "background", value=color)

    def set_observer(self, turtle: Turtle | None) -> None:
        """Shows the page from this turtle's point of view (None: the page itself)."""
        self.observer = turtle
        observer = -1 if turtle is None else turtle.index
        self.flush()
        self._recording.add_event(self.tick, "observer", value=observer)

    # --- time ----------------------------------------------------------------------------

    def run_ticks(self, count: int) -> None:
        """Runs the clock: each tick, the user's input due then (`world/input.py`), every
        process runs until it yields, then the dynamics step, the plots' values
        (`world/plots.py`), then the recording of the tick."""
        if count > 0 and self.tick == 0 and self.dynamics is not None:
            self.dynamics.start(self)
        if count > 0:
            # The state the clock leaves: its frame (a cell that made turtles and waits
            # would else start the recording at tick 1) and the new plots' first values.
            self.record()
            if self.plots.curves:
                self.plots.sample(self, only_new=True)
        left = count
        while left > 0:
            # A page of free bodies under a pure field runs its ticks in one loop.
            left -= run_free_ticks(self, left, FLUSH_ROWS)
            if left == 0:
                break
            left -= 1
            self.tick += 1
            try:
                deliver_input(self, self.tick)  # what the user did, before the processes
                self.scheduler.run_round(self.tick)
                if self.dynamics is not None:
                    self.dynamics(self)
                if self.plots.curves:
                    self.plots.sample(self)  # after the tick's motion
            finally:
                self._frame_dirty = True
                self.record()

    def record(self) -> None:
        """Notes the turtles' state at the current tick (written out with the next flush);
        a state equal to the last one noted is not noted again."""
        if not self._frame_dirty:
            return
        self._frame_dirty = False
        state = [
            (turtle.index, pose.x, pose.y, pose.heading, turtle.size / NORMAL_SIZE,
             turtle.color, turtle.visible)
            for turtle in self.turtles.values()
            for pose in (turtle.page_pose(),)
        ]
        state_tuple = tuple(state)
        if state_tuple == self._last_state and self._frame_tick >= 0:
            return
        self._last_state = state_tuple
        tick = self.tick
        # One frame a tick: a second note within a tick replaces the rows still held (or,
        # once the recording was read and they were written out, the recording's own).
        while self._frames and self._frames[-1][0] == tick:
            self._frames.pop()
        self._frames.extend([(tick, *row) for row in state])
        self._frame_tick = tick
        self._frame_positions = {row[0]: (row[1], row[2]) for row in state}
        if len(self._frames) + len(self._segments) > FLUSH_ROWS:
            self.flush()

    def add_records(self, table: str, **columns: Any) -> int:
        """Notes rows of a further table of the recording (`columns` as for
        `Recording.add_records`: lists or scalars) at the tick now, written out with the next
        flush; gives the index its first row will have in that table."""
        count = max([len(v) for v in columns.values() if isinstance(v, ROWS_OF)], default=1)
        first = self.noted_rows(table)
        self.note_records(table, count, columns)
        return first

    def note_records(self, table: str, count: int, columns: dict[str, Any]) -> None:
        """Notes `count` rows as `add_records` does, giving nothing back: the lean way of a
        plot's values, noted every tick."""
        self._records.append((table, self.tick, count, columns))
        self._records_held[table] = self._records_held.get(table, 0) + count
        if len(self._records) > FLUSH_ROWS // 8:
            self.flush()

    def _records_by_table(self) -> dict[str, tuple[list[int], dict[str, list]]]:
        """Give the rows noted of each further table, in the order noted: a tick and a
        list a column (a scalar given for several rows repeated), for one append a table."""
        tables: dict[str, tuple[list[int], dict[str, list]]] = {}
        for table, tick, count, values in self._records:
            ticks, columns = tables.setdefault(table, ([], {name: [] for name in values}))
            ticks.extend([tick] * count)
            for name, value in values.items():
                columns[name].extend(value if isinstance(value, ROWS_OF) else [value] * count)
        return tables

    def noted_rows(self, table: str) -> int:
        """Gives how many rows a further table has, those noted and not yet written too."""
        return self._recording.rows_added(table) + self._records_held.get(table, 0)

    def flush(self) -> None:
        """Writes what the page holds into its recording, in one bulk append."""
        if not (self._segments or self._frames or self._segment_blocks or self._records):
            return
        # Forgotten only once written: a batch the recording refuses is still here. Held off
        # an interrupt: one between the append and the forgetting would write them twice.
        with self._interrupts.held():
            if self._segment_blocks:
                blocks = list(self._segment_blocks)
                if self._segments:
                    blocks.append(tuple(map(np.asarray, zip(*self._segments, strict=True))))
                joined = tuple(np.concatenate(column) for column in zip(*blocks, strict=True))
                self._recording.add_tick_columns(joined, self._frames)
            elif self._segments or self._frames:
                self._recording.add_tick_rows(self._segments, self._frames)
            self._segments.clear()
            self._segment_blocks.clear()
            self._block_rows = 0
            self._frames.clear()
            for table, (ticks, columns) in self._records_by_table().items():
                self._recording.add_records_of_ticks(table, ticks, **columns)
            self._records.clear()
            self._records_held.clear()
