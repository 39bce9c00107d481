"""The observer transform: the page seen from one turtle."""

from __future__ import annotations

import numpy as np
import pytest

from mwturtle.recording import Recording
from mwturtle.views.observer import observe, observed_frame, observed_segments
from mwturtle.world.frames import Pose


def record_tick(recording: Recording, tick: int, poses: dict[int, tuple[Pose, Pose]]) -> None:
    """Each turtle moved from the first pose to the second during `tick`, pen down."""
    for turtle, (before, after) in poses.items():
        recording.add_segment(tick, turtle, before.x, before.y, after.x, after.y, 15, 1)
    turtles = list(poses)
    ends = [after for _, after in poses.values()]
    recording.add_frame(
        tick,
        turtles,
        [p.x for p in ends],
        [p.y for p in ends],
        [p.heading for p in ends],
        True,
        1,
        15,
    )


def circling_pair(ticks: int = 90) -> tuple[Recording, int, int]:
    """A leader going round a circle (fd 3 rt 4 per tick) and a rider stuck to it."""
    recording = Recording()
    leader, rider = recording.add_turtle("leader"), recording.add_turtle("rider")
    offset = Pose(20, -10, 45)  # the rider's place on the leader's plane
    leader_pose = Pose(-50, 30, 10)
    recording.add_frame(
        0,
        [leader, rider],
        [leader_pose.x, (leader_pose @ offset).x],
        [leader_pose.y, (leader_pose @ offset).y],
        [leader_pose.heading, (leader_pose @ offset).heading],
        True,
        1,
        15,
    )
    for tick in range(1, ticks + 1):
        after = leader_pose.forward(3).turned(4)
        record_tick(
            recording,
            tick,
            {
                leader: (leader_pose, after),
                rider: (leader_pose @ offset, after @ offset),
            },
        )
        leader_pose = after
    return recording, leader, rider


def test_the_observer_s_own_trail_collapses_to_the_origin() -> None:
    recording, leader, _ = circling_pair()
    scene = observe(recording, observer=leader)
    mine = scene.segments.turtle == leader
    assert mine.sum() == 90
    for name in ("x0", "y0", "x1", "y1"):
        assert np.allclose(getattr(scene.segments, name)[mine], 0, atol=1e-3)
    at = np.flatnonzero(scene.turtles.turtle == leader)[0]
    seen = Pose(scene.turtles.x[at], scene.turtles.y[at], scene.turtles.heading[at])
    assert seen.isclose(Pose(0, 0, 0), abs_tol=1e-3)


def test_a_turtle_carried_rigidly_stands_still_in_the_observer_s_view() -> None:
    recording, leader, rider = circling_pair()
    expected = Pose(20, -10, 45)
    for tick in (0, 1, 30, 90):
        scene = observe(recording, tick, observer=leader)
        at = np.flatnonzero(scene.turtles.turtle == rider)[0]
        seen = Pose(scene.turtles.x[at], scene.turtles.y[at], scene.turtles.heading[at])
        assert seen.isclose(expected, abs_tol=1e-3)
    trail = observe(recording, observer=leader).segments
    ridden = trail.turtle == rider
    assert np.allclose(trail.x0[ridden], 20, atol=1e-3)
    assert np.allclose(trail.y1[ridden], -10, atol=1e-3)


def test_the_page_view_is_the_recording_itself() -> None:
    recording, leader, _ = circling_pair(10)
    scene = observe(recording)
    assert scene.observer is None
    assert np.array_equal(scene.segments.x1, recording.visible_segments().x1)
    assert np.array_equal(scene.turtles.heading, recording.frame_at().heading)
    # On the page the leader really goes round: its trail is far from the origin.
    assert np.abs(scene.segments.x1[scene.segments.turtle == leader]).max() > 10


def test_a_page_point_seen_from_a_turning_observer() -> None:
    recording = Recording()
    observer, still = recording.add_turtle("o"), recording.add_turtle("s")
    recording.add_frame(1, [observer, still], [100, 0], [0, 50], [90, 0], True, 1, 15)
    scene = observe(recording, 1, observer)
    at = np.flatnonzero(scene.turtles.turtle == still)[0]
    # Facing east from (100, 0), a point at (0, 50) is 100 behind and 50 to the left.
    assert scene.turtles.x[at] == pytest.approx(-50)
    assert scene.turtles.y[at] == pytest.approx(-100)
    assert scene.turtles.heading[at] == pytest.approx(270)


def test_each_point_is_mapped_with_the_observer_pose_of_its_own_tick() -> None:
    recording = Recording()
    observer, painter = recording.add_turtle("o"), recording.add_turtle("p")
    recording.add_frame(0, [observer, painter], [0, 0], [0, 10], 0, True, 1, 15)
    # The observer moves 5 east each tick; the painter draws one fixed vertical dash at tick 1.
    recording.add_segment(1, painter, 0, 10, 0, 20, 15, 1)
    for tick in range(1, 4):
        recording.add_frame(tick, [observer, painter], [5 * tick, 0], [0, 20], 0, True, 1, 15)
    dash = observed_segments(recording, recording.visible_segments(3), observer)
    # The start was reached at tick 0 (observer at 0), the end at tick 1 (observer at 5).
    assert (dash.x0[0], dash.y0[0], dash.x1[0], dash.y1[0]) == pytest.approx((0, 10, -5, 20))
    frame = observed_frame(recording, recording.frame_at(3), observer, 3)
    assert frame.x.tolist() == pytest.approx([0, -15])


def test_an_observer_without_frames_sees_the_page() -> None:
    recording = Recording()
    a = recording.add_turtle("a")
    recording.add_segment(0, a, 1, 2, 3, 4, 15, 1)
    b = recording.add_turtle("b")
    assert observe(recording, observer=b).segments.x1.tolist() == [3]


def test_an_unknown_observer_is_an_error() -> None:
    recording = Recording()
    recording.add_turtle("a")
    with pytest.raises(ValueError):
        observe(recording, observer=3)
