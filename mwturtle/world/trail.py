"""When a trail segment's start point was reached: the one rule, used by the page as it
draws and by the recording for a segment added without its start tick."""

from __future__ import annotations

from typing import overload

import numpy as np
from numpy.typing import NDArray


@overload
def start_tick(tick: int, frame_tick: int, at_latest_position: bool) -> int: ...
@overload
def start_tick(
    tick: int, frame_tick: int, at_latest_position: NDArray[np.bool_]
) -> NDArray[np.int64]: ...
def start_tick(
    tick: int, frame_tick: int, at_latest_position: bool | NDArray[np.bool_]
) -> int | NDArray[np.int64]:
    """Give the tick a segment drawn in `tick` started at (for one segment or an array).

    A segment that starts where the latest frame, of an earlier tick (`frame_tick`), left its
    turtle is a move that began as this tick began: its start belongs to the tick before (the
    observer transform maps it with that tick's pose). Any other start was reached in `tick`.
    """
    return tick - (at_latest_position & (frame_tick < tick))
