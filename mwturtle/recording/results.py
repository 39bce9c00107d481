"""What the recording's queries give: frozen dataclasses of parallel, read-only numpy arrays."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Frame:
    """The state of every live turtle at one tick: parallel arrays, one entry per turtle.

    `tick` is the tick this state was recorded at (the latest change), -1 if none yet.
    """

    tick: int
    turtle: NDArray[np.int32]
    x: NDArray[np.floating]
    y: NDArray[np.floating]
    heading: NDArray[np.floating]
    visible: NDArray[np.bool_]
    size: NDArray[np.float32]
    color: NDArray[np.float32]

    def __len__(self) -> int:
        return len(self.turtle)


@dataclass(frozen=True)
class Segments:
    """Trail segments in drawing order: parallel arrays, one entry per segment.

    Coordinates are float32 as recorded, float64 once a view has mapped them.
    `tick` is the tick the segment was drawn in; `start_tick` the tick at which its start
    point was reached (the previous tick when a move starts from where the last tick left it).
    """

    tick: NDArray[np.int32]
    start_tick: NDArray[np.int32]
    turtle: NDArray[np.int32]
    x0: NDArray[np.floating]
    y0: NDArray[np.floating]
    x1: NDArray[np.floating]
    y1: NDArray[np.floating]
    color: NDArray[np.float32]
    width: NDArray[np.float32]

    def __len__(self) -> int:
        return len(self.tick)


@dataclass(frozen=True)
class Events:
    """Events in order: parallel arrays. `kind` holds codes from `tables.EVENT_KINDS`; `mark` counts
    the segments (of the same query) drawn before each event."""

    tick: NDArray[np.int32]
    kind: NDArray[np.int32]
    turtle: NDArray[np.int32]
    mark: NDArray[np.int64]
    value: NDArray[np.float64]

    def __len__(self) -> int:
        return len(self.tick)
