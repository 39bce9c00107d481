"""Recordings built by hand for the view tests, and small helpers to look at pixels."""

from __future__ import annotations

import io

import numpy as np
from PIL import Image

from mwturtle.recording import Recording
from mwturtle.world.frames import Pose


def pixels(png: bytes) -> np.ndarray:
    """The PNG as an (height, width, 3) int array."""
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int64)


def circle(
    recording: Recording,
    tick: int,
    turtle: int,
    center: tuple[float, float],
    radius: float,
    *,
    color: float,
    width: float,
    steps: int = 72,
) -> None:
    """A closed circle of `steps` chords, drawn in one tick."""
    angles = np.radians(np.linspace(0, 360, steps + 1))
    x = center[0] + radius * np.sin(angles)
    y = center[1] + radius * np.cos(angles)
    recording.add_segments(tick, turtle, x[:-1], y[:-1], x[1:], y[1:], color, width)


def page_scene() -> Recording:
    """A 640x480 page: a red circle of radius 100 at the origin, width 3, and two turtles."""
    recording = Recording()
    painter, walker, hidden = (recording.add_turtle(name) for name in ("painter", "walker", "h"))
    circle(recording, 1, painter, (0, 0), 100, color=15, width=3)
    recording.add_frame(
        1,
        [painter, walker, hidden],
        [0, 200, -200],
        [50, -150, 150],
        [90, 0, 0],
        [True, True, False],
        [1, 2, 1],
        [105, 55, 15],
    )
    return recording


def small_scene() -> Recording:
    """A 160x120 page for the golden images: a circle, a line, three turtles."""
    recording = Recording(page_width=160, page_height=120)
    a, b, c = (recording.add_turtle(name) for name in ("a", "b", "c"))
    circle(recording, 1, a, (-20, 0), 40, color=15, width=2)
    recording.add_segments(1, b, [-70, 0], [-50, -50], [0, 70], [-50, 50], 105, 4)
    recording.add_frame(
        1, [a, b, c], [-20, 70, 40], [40, 50, 20], [90, 45, 200], True, [1, 1.5, 1], [15, 105, 25]
    )
    return recording


def riding_scene() -> Recording:
    """A leader going round (fd 3 rt 6 per tick, pen down) and a painter drawing a line."""
    recording = Recording(page_width=160, page_height=120)
    leader, painter = recording.add_turtle("leader"), recording.add_turtle("painter")
    pose, paint = Pose(-10, -30, 0), Pose(-60, 40, 90)
    recording.add_frame(
        0,
        [leader, painter],
        [pose.x, paint.x],
        [pose.y, paint.y],
        [pose.heading, paint.heading],
        True,
        1,
        [15, 105],
    )
    for tick in range(1, 41):
        after, paint_after = pose.forward(3).turned(6), paint.forward(3)
        recording.add_segment(tick, leader, pose.x, pose.y, after.x, after.y, 15, 2)
        recording.add_segment(tick, painter, paint.x, paint.y, paint_after.x, paint_after.y, 105, 2)
        pose, paint = after, paint_after
        recording.add_frame(
            tick,
            [leader, painter],
            [pose.x, paint.x],
            [pose.y, paint.y],
            [pose.heading, paint.heading],
            True,
            1,
            [15, 105],
        )
    return recording
