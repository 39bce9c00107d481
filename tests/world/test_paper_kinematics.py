"""The paper's kinematics programs (E1-E6 in examples/) against their analytic results.

The live turtles are read after each tick (float64), so tolerances are rounding-level:
1e-9 px on a few hundred px after a few hundred composed rotations (each compose rounds
at ~1e-16 relative; errors add up linearly, far below 1e-9).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mwturtle import Project
from mwturtle.views.observer import observe

EXAMPLES = Path(__file__).parents[2] / "examples"
TIGHT = 1e-9


def load(name: str) -> Project:
    project = Project()
    project.run((EXAMPLES / name).read_text(encoding="utf-8"))
    return project


def positions(project: Project, names: list[str], ticks: int) -> list[dict[str, tuple]]:
    """The page positions of some turtles after each of `ticks` ticks (index 0: before)."""
    track = []
    for tick in range(ticks + 1):
        if tick:
            project.world.run_ticks(1)
        track.append({name: project.page.turtles[name].page_pose().position for name in names})
    return track


def direction(heading: float) -> tuple[float, float]:
    return math.sin(math.radians(heading)), math.cos(math.radians(heading))


def test_e1_gray_circles_black_at_constant_radius() -> None:
    project = load("e1_circle.logo")
    for tick, where in enumerate(positions(project, ["gray", "black"], 360)):
        (x, y), (bx, by) = where["gray"], where["black"]
        assert (bx, by) == (0.0, 0.0)
        assert math.hypot(x - bx, y - by) == pytest.approx(100.0, abs=TIGHT)
        # black turns right (clockwise) 1 degree a tick and carries gray round with it
        assert x == pytest.approx(100 * math.cos(math.radians(tick)), abs=TIGHT)
        assert y == pytest.approx(-100 * math.sin(math.radians(tick)), abs=TIGHT)
    assert len(project.page.recording.segments()) >= 360


def test_e2_spiral_radius_grows_as_gray_walks_its_plane() -> None:
    project = load("e2_spiral.logo")
    for tick, where in enumerate(positions(project, ["gray"], 720)):
        x, y = where["gray"]
        # on its plane gray is at (100, 0.1 t); the plane has turned t degrees clockwise
        assert math.hypot(x, y) == pytest.approx(math.hypot(100, 0.1 * tick), abs=TIGHT)


def test_e3_cycloid_is_the_exact_discrete_arch_with_cusps_360_ticks_apart() -> None:
    project = load("e3_cycloid.logo")
    track = positions(project, ["gray"], 800)
    # gray's plane moves 1 east a tick; on it gray walks the 360-gon fd 1 rt 1 from heading 270
    vertex = [-300.0, 0.0]
    for tick in range(1, 801):
        step = direction(270 + tick - 1)
        vertex = [vertex[0] + step[0], vertex[1] + step[1]]
        x, y = track[tick]["gray"]
        assert x == pytest.approx(vertex[0] + tick, abs=1e-8)
        assert y == pytest.approx(vertex[1], abs=1e-8)
    steps = [
        math.dist(track[tick]["gray"], track[tick - 1]["gray"]) for tick in range(1, 801)
    ]
    cusps = [tick for tick, length in enumerate(steps, start=1) if length < 1e-9]
    assert cusps == [1, 361, 721]
    # the arch between cusps is as long as 8 radii of the wheel (r = 180/pi), up to the
    # polygon's approximation of the circle (relative error ~ 1e-5 for a 360-gon)
    arch = sum(steps[0:360])
    assert arch == pytest.approx(8 * 180 / math.pi, rel=1e-4)


def test_e4_sum_of_rotations_is_an_oscillation_2d_cos_t_over_the_big_turtle() -> None:
    project = load("e4_oscillation.logo")
    d = 50.0
    track = positions(project, ["small", "big", "tractor"], 720)
    for tick, where in enumerate(track):
        (sx, sy), (bx, by) = where["small"], where["big"]
        assert sx - bx == pytest.approx(2 * d * math.cos(math.radians(tick)), abs=TIGHT)
        assert sy - by == pytest.approx(0.0, abs=TIGHT)
        # the tractor drags big north one step a tick: small draws a sine wave
        assert by == pytest.approx(-200.0 + tick, abs=TIGHT)
    small = project.page.turtles["small"]
    # small's heading on the page never changes: rt 1 - 2 + 1 = 0 a tick
    assert small.page_pose().heading == pytest.approx(0.0, abs=1e-6)


def test_e6_pursuers_close_at_their_own_speed_and_meet_after_side_over_speed() -> None:
    project = load("e6_pursuit.logo")
    side = 200.0
    sides = []
    for _tick in range(260):
        page = project.page
        t1, t2 = page.turtles["t1"].page_pose(), page.turtles["t2"].page_pose()
        sides.append(math.dist(t1.position, t2.position))
        project.world.run_ticks(1)
    # the side shrinks by one step a tick, less a second-order term of 1/(2 s) from the
    # discrete step (moving 1 towards a point at distance s that then moves 1 at right
    # angles leaves sqrt((s-1)^2 + 1) ~ s - 1 + 1/(2s))
    for tick in range(1, 150):
        shrink = sides[tick - 1] - sides[tick]
        assert shrink == pytest.approx(1.0, abs=1.5 / sides[tick - 1])
    meeting = next(tick for tick, s in enumerate(sides) if s <= 1.0)
    # side/speed = 200, plus the sum of the 1/(2s) terms ~ ln(200)/2 ~ 2.7, plus the
    # sequential order of moves within a tick (a tick's worth): within 200 .. 205
    assert side <= meeting <= side + 5


def test_e6_matches_a_plain_python_pursuit_exactly() -> None:
    project = load("e6_pursuit.logo")
    corners = [(-100.0, -100.0), (-100.0, 100.0), (100.0, 100.0), (100.0, -100.0)]
    for _tick in range(150):
        for index in range(4):
            x, y = corners[index]
            tx, ty = corners[(index + 1) % 4]
            length = math.hypot(tx - x, ty - y)
            corners[index] = (x + (tx - x) / length, y + (ty - y) / length)
    project.world.run_ticks(150)
    for index, name in enumerate(["t1", "t2", "t3", "t4"]):
        assert project.page.turtles[name].page_pose().position == pytest.approx(
            corners[index], abs=1e-9
        )


def test_e5_from_grays_point_of_view_grays_trail_is_a_point() -> None:
    project = load("e5_transfix.logo")
    project.run("gray, transfix", ticks=360)
    recording = project.page.recording
    gray, black = recording.index_of("gray"), recording.index_of("black")
    assert recording.observer_at() == gray
    page_view = observe(recording, observer=None)
    gray_view = observe(recording, observer=gray)
    mine = gray_view.segments.turtle == gray
    assert mine.sum() == 360
    # every point of gray's own trail maps to gray itself, the centre of its view
    # (float32 storage: 1e-3 px on coordinates of a few hundred)
    for coordinate in ("x0", "y0", "x1", "y1"):
        assert np.abs(getattr(gray_view.segments, coordinate)[mine]).max() < 1e-3
    # black's trail, seen from gray, is another curve than on the page
    theirs = page_view.segments.turtle == black
    moved = np.hypot(
        gray_view.segments.x1[theirs] - page_view.segments.x1[theirs],
        gray_view.segments.y1[theirs] - page_view.segments.y1[theirs],
    )
    assert moved.max() > 100
    # and gray sits at the centre, heading up
    row = list(gray_view.turtles.turtle).index(gray)
    assert (gray_view.turtles.x[row], gray_view.turtles.y[row]) == pytest.approx((0, 0), abs=1e-3)
    assert gray_view.turtles.heading[row] == pytest.approx(0, abs=1e-3)


def test_e5_black_trail_seen_from_black_is_a_point_too() -> None:
    project = load("e5_transfix.logo")
    project.run("", ticks=100)
    recording = project.page.recording
    black = recording.index_of("black")
    view = observe(recording, observer=black)
    mine = view.segments.turtle == black
    assert np.abs(view.segments.x1[mine]).max() < 1e-3
    assert np.abs(view.segments.y0[mine]).max() < 1e-3
