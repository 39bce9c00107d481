"""Time series from the recording, for plots: a turtle's track, speed, distances.

    track = series(project.page.recording, "earth")
    plt.plot(track.tick, track.x)

Values come from the recording (float32 positions: about 1e-5 of a page unit on a page of
a few hundred), once per tick from 0 to the last tick; a view never reads the live turtles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..recording import Recording
from ..world.frames import points_to_local


@dataclass(frozen=True)
class Series:
    """A turtle's page pose at every tick: `tick`, `x`, `y`, `heading` (numpy arrays)."""

    name: str
    tick: NDArray[np.int64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    heading: NDArray[np.float64]

    @property
    def speed(self) -> NDArray[np.float64]:
        """Gives the distance moved in each tick (0 for the first)."""
        steps = np.hypot(np.diff(self.x), np.diff(self.y))
        return np.concatenate(([0.0], steps))


def series(
    recording: Recording, name: str, observer: str | None = None, tick_to: int | None = None
) -> Series:
    """Gives a turtle's track from tick 0 to `tick_to` (default: the last), on the page or
    as `observer` sees it (mapped through the observer's pose at each tick)."""
    last = recording.last_tick if tick_to is None else tick_to
    ticks = np.arange(recording.horizon, last + 1)
    track = recording.pose_track(recording.index_of(name), ticks)
    if track is None:
        raise ValueError(f"the recording holds no pose of {name}")
    x, y, heading = track
    if observer is not None:
        seen_from = recording.pose_track(recording.index_of(observer), ticks)
        if seen_from is None:
            raise ValueError(f"the recording holds no pose of {observer}")
        ox, oy, oheading = seen_from
        x, y = points_to_local(x, y, ox, oy, oheading)
        heading = np.mod(heading - oheading, 360.0)
    return Series(name=name, tick=ticks, x=x, y=y, heading=heading)


def distance(recording: Recording, first: str, second: str) -> tuple[NDArray, NDArray]:
    """Gives (ticks, the distance between two turtles at each tick)."""
    a, b = series(recording, first), series(recording, second)
    return a.tick, np.hypot(a.x - b.x, a.y - b.y)
