"""Glass planes: stick_to chains and trees against an independent model, arcs, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mwturtle import LogoError, Project

NAMES = ["a", "b", "c", "d", "e"]


def rigid(x: float, y: float, heading: float) -> np.ndarray:
    """The page pose as a 3x3 matrix (headings clockwise from north)."""
    h = math.radians(heading)
    return np.array([[math.cos(h), math.sin(h), x], [-math.sin(h), math.cos(h), y], [0, 0, 1]])


def motion_of(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    return after @ np.linalg.inv(before)


class Model:
    """Page poses only, moved as rigid bodies: an independent account of stick_to."""

    def __init__(self, starts: dict[str, tuple[float, float, float]]) -> None:
        self.pose = {name: rigid(*start) for name, start in starts.items()}
        self.carrier: dict[str, str | None] = dict.fromkeys(starts)

    def carried(self, name: str) -> list[str]:
        found, frontier = [], [name]
        while frontier:
            current = frontier.pop()
            for other, carrier in self.carrier.items():
                if carrier == current:
                    found.append(other)
                    frontier.append(other)
        return found

    def move(self, name: str, after: np.ndarray) -> None:
        motion = motion_of(self.pose[name], after)
        for other in [name, *self.carried(name)]:
            self.pose[other] = motion @ self.pose[other]

    def forward(self, name: str, distance: float) -> None:
        pose = self.pose[name]
        ahead = pose[:2, :2] @ np.array([0.0, 1.0])
        after = pose.copy()
        after[:2, 2] += distance * ahead
        self.move(name, after)

    def right(self, name: str, degrees: float) -> None:
        self.move(name, self.pose[name] @ rigid(0, 0, degrees))


operations = st.lists(
    st.tuples(
        st.sampled_from(["fd", "rt", "stick", "unstick"]),
        st.sampled_from(NAMES),
        st.sampled_from(NAMES),
        st.floats(-50, 50, allow_nan=False),
    ),
    max_size=40,
)


@settings(max_examples=150, deadline=None)
@given(operations)
def test_stuck_planes_move_as_rigid_bodies_without_drift(ops: list) -> None:
    starts = {name: (30.0 * i - 60, 10.0 * i, 40.0 * i) for i, name in enumerate(NAMES)}
    project = Project()
    for name, (x, y, heading) in starts.items():
        project.run(f'newturtle "{name} setpos [{x} {y}] seth {heading}')
    model = Model(starts)
    for op, name, other, amount in ops:
        if op == "fd":
            project.run(f"{name}, fd {amount!r}")
            model.forward(name, amount)
        elif op == "rt":
            project.run(f"{name}, rt {amount!r}")
            model.right(name, amount)
        elif op == "stick":
            try:
                project.run(f'{name}, stick_to "{other}')
            except LogoError as error:
                # sticking to oneself or to one's own passenger is refused
                assert other == name or name in [other, *_carriers(model, other)], error
                continue
            model.carrier[name] = other
        else:
            project.run(f"{name}, unstick")
            model.carrier[name] = None
    for name in NAMES:
        pose = project.page.turtles[name].page_pose()
        expected = model.pose[name]
        assert (pose.x, pose.y) == pytest.approx((expected[0, 2], expected[1, 2]), abs=1e-7)
        heading = math.degrees(math.atan2(expected[0, 1], expected[0, 0])) % 360
        assert math.cos(math.radians(pose.heading - heading)) == pytest.approx(1.0, abs=1e-9)


def _carriers(model: Model, name: str) -> list[str]:
    chain, carrier = [], model.carrier[name]
    while carrier is not None:
        chain.append(carrier)
        carrier = model.carrier[carrier]
    return chain


def test_stick_to_does_not_move_the_turtle() -> None:
    project = Project()
    project.run('newturtle "b setpos [10 20] rt 30 newturtle "a setpos [50 -5] rt 70')
    before = project.page.turtles["a"].page_pose()
    project.run('a, stick_to "b')
    assert project.page.turtles["a"].page_pose().isclose(before)
    assert project.run("a, print pos print heading") == "50 -5\n70\n"


def test_sticking_to_oneself_or_making_a_cycle_is_an_error() -> None:
    project = Project()
    project.run('newturtle "a newturtle "b newturtle "c a, stick_to "b b, stick_to "c')
    with pytest.raises(LogoError, match="can't stick to itself"):
        project.run('a, stick_to "a')
    with pytest.raises(LogoError, match="can't stick to a: a is stuck to it"):
        project.run('c, stick_to "a')
    with pytest.raises(LogoError, match="there is no turtle named nosuch"):
        project.run('a, stick_to "nosuch')


def test_a_carried_pen_draws_an_arc_not_a_chord() -> None:
    project = Project()
    project.run('newturtle "hub newturtle "rim setpos [100 0] pd stick_to "hub hub, rt 90')
    segments = project.page.recording.segments()
    points = np.column_stack([segments.x1, segments.y1])
    # 90 degrees in chords of at most 2 degrees, every end on the circle of radius 100
    assert len(points) >= 45
    assert np.hypot(points[:, 0], points[:, 1]) == pytest.approx(100.0, abs=1e-4)
    assert (points[-1] == pytest.approx((0.0, -100.0), abs=1e-4))


def test_unstick_leaves_the_turtle_where_it_is_and_abspos_reads_the_page() -> None:
    project = Project()
    project.run('newturtle "hub newturtle "rim setpos [100 0] stick_to "hub hub, rt 90')
    assert project.run("rim, show pos show abspos print absheading") == (
        "[100 0]\n[0 -100]\n90\n"
    )
    project.run("rim, unstick hub, rt 90")
    assert project.run("rim, show abspos show pos") == "[0 -100]\n[0 -100]\n"
