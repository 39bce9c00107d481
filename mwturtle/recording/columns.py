"""Growable columnar tables: named numpy columns of one length, for append-only records."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray


class Columns:
    """Named numpy columns sharing one length, stored in blocks whose capacity doubles.

    Appends are amortised O(1). A stored row is never written again: growing and dropping
    copy into fresh blocks, so every array that `column` has handed out stays a valid,
    unchanging snapshot however the table grows afterwards.
    """

    def __init__(self, dtypes: Mapping[str, DTypeLike], capacity: int = 256) -> None:
        self._blocks: dict[str, NDArray] = {
            name: np.empty(capacity, dtype=dtype) for name, dtype in dtypes.items()
        }
        self.length = 0

    @property
    def capacity(self) -> int:
        """Give how many rows fit before the blocks grow again."""
        return len(next(iter(self._blocks.values())))

    @property
    def nbytes(self) -> int:
        """Give the bytes held by the blocks, spare capacity included."""
        return sum(block.nbytes for block in self._blocks.values())

    def dtype(self, name: str) -> np.dtype:
        """Give the dtype of one column."""
        return self._blocks[name].dtype

    def _reallocate(self, capacity: int, first_row: int) -> None:
        # Copy rows [first_row, length) to the start of new blocks; old blocks stay untouched.
        for name, block in self._blocks.items():
            fresh = np.empty(capacity, dtype=block.dtype)
            fresh[: self.length - first_row] = block[first_row : self.length]
            self._blocks[name] = fresh
        self.length -= first_row

    def _reserve(self, extra: int) -> None:
        needed = self.length + extra
        capacity = self.capacity
        if needed <= capacity:
            return
        while capacity < needed:
            capacity *= 2
        self._reallocate(capacity, 0)

    def append(self, row: Mapping[str, object]) -> None:
        """Add one row, given as a value per column."""
        self._reserve(1)
        for name, block in self._blocks.items():
            block[self.length] = row[name]
        self.length += 1

    def extend(self, count: int, columns: Mapping[str, ArrayLike]) -> None:
        """Add `count` rows, given as an array (or a scalar, broadcast) per column."""
        self._reserve(count)
        stop = self.length + count
        for name, block in self._blocks.items():
            block[self.length : stop] = columns[name]
        self.length = stop

    def column(self, name: str, start: int = 0, stop: int | None = None) -> NDArray:
        """Give a read-only view of rows [start, stop) of one column."""
        stop = self.length if stop is None else min(stop, self.length)
        view = self._blocks[name][start:stop]
        view.flags.writeable = False
        return view

    def value(self, name: str, row: int) -> int | float:
        """Give one stored value, as a Python number; negative rows count from the end."""
        if row < 0:
            row += self.length
        if not 0 <= row < self.length:
            raise IndexError(row)
        return self._blocks[name][row].item()

    def drop_back(self, count: int) -> None:
        """Forget the last `count` rows (into fresh blocks: the rows handed out stay)."""
        if count > 0:
            self.length = max(0, self.length - count)
            self._reallocate(self.capacity, 0)

    def drop_front(self, count: int) -> None:
        """Forget the first `count` rows, keeping the capacity."""
        if count > 0:
            self._reallocate(max(self.capacity, self.length - count), min(count, self.length))
