"""The recording's schema: its columns, what its queries give, and the byte layout of a chunk.

A chunk is what leaves Python for the browser player (and comes back for tests): a 48-byte
header, then the turtle names as JSON, then the four tables column by column, every array
starting at a multiple of 8 bytes. `docs/recording.md` gives the same layout as a table;
this module is the one place the code spells it out.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

SCHEMA_VERSION = 1
MAGIC = b"MWTR"
EVENT_KINDS: dict[str, int] = {"new": 1, "remove": 2, "clean": 3, "observer": 4, "background": 5}
WHITE = 9.0  # the page's colour until a "background" event says otherwise
PAGE = -1  # the observer value of the page frame

# Column name -> little-endian dtype, in storage and wire order.
FRAME_COLUMNS: dict[str, str] = {"tick": "<i4", "start": "<i8"}
ROW_COLUMNS: dict[str, str] = {
    "turtle": "<i4",
    "x": "<f4",
    "y": "<f4",
    "heading": "<f4",
    "size": "<f4",
    "color": "<f4",
    "visible": "u1",
}
SEGMENT_COLUMNS: dict[str, str] = {
    "tick": "<i4",
    "start_tick": "<i4",
    "turtle": "<i4",
    "x0": "<f4",
    "y0": "<f4",
    "x1": "<f4",
    "y1": "<f4",
    "color": "<f4",
    "width": "<f4",
}
EVENT_COLUMNS: dict[str, str] = {
    "tick": "<i4",
    "kind": "<i4",
    "turtle": "<i4",
    "mark": "<i8",
    "value": "<f8",
}
# In memory a frame's `start` and an event's `mark` are absolute (they count forgotten rows
# too); on the wire they count from the chunk's first row and first segment, as uint32.
WIRE_TABLES: dict[str, dict[str, str]] = {
    "frames": {**FRAME_COLUMNS, "start": "<u4"},
    "rows": ROW_COLUMNS,
    "segments": SEGMENT_COLUMNS,
    "events": {**EVENT_COLUMNS, "mark": "<u4"},
}

# magic, version, header size, tick_from, tick_to, horizon, page width, page height,
# then the byte length of the names and the row counts of the four tables.
HEADER = struct.Struct("<4sHHiiiffIIIII")
ALIGNMENT = 8


@dataclass(frozen=True)
class Chunk:
    """The records of ticks [tick_from, tick_to] of a recording, table by table.

    Each table maps column names (as in `WIRE_TABLES`) to equal-length arrays.
    """

    tick_from: int
    tick_to: int
    horizon: int
    page_width: float
    page_height: float
    names: list[str]
    frames: dict[str, NDArray]
    rows: dict[str, NDArray]
    segments: dict[str, NDArray]
    events: dict[str, NDArray]

    def table(self, name: str) -> dict[str, NDArray]:
        """Give one of the four tables by name."""
        return getattr(self, name)

    def count(self, name: str) -> int:
        """Give the number of rows of one table."""
        columns = self.table(name)
        return len(next(iter(columns.values())))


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
    """Events in order: parallel arrays. `kind` holds codes from `EVENT_KINDS`; `mark` counts
    the segments (of the same query) drawn before each event."""

    tick: NDArray[np.int32]
    kind: NDArray[np.int32]
    turtle: NDArray[np.int32]
    mark: NDArray[np.int64]
    value: NDArray[np.float64]

    def __len__(self) -> int:
        return len(self.tick)


def _padded(data: bytes) -> list[bytes]:
    return [data, bytes(-len(data) % ALIGNMENT)]


def encode(chunk: Chunk) -> bytes:
    """Give the chunk as bytes, in the layout of docs/recording.md."""
    # A lone surrogate (possible in a Python string) has no UTF-8: it can only stand inside
    # a JSON string here, where its backslash escape is the JSON escape of that code unit.
    names = json.dumps(chunk.names, ensure_ascii=False).encode("utf-8", "backslashreplace")
    header = HEADER.pack(
        MAGIC,
        SCHEMA_VERSION,
        HEADER.size,
        chunk.tick_from,
        chunk.tick_to,
        chunk.horizon,
        chunk.page_width,
        chunk.page_height,
        len(names),
        *(chunk.count(table) for table in WIRE_TABLES),
    )
    parts = [header, *_padded(names)]
    for table, columns in WIRE_TABLES.items():
        values = chunk.table(table)
        for column, dtype in columns.items():
            parts += _padded(np.ascontiguousarray(values[column], dtype=dtype).tobytes())
    return b"".join(parts)


def decode(data: bytes) -> Chunk:
    """Give the chunk that `encode` made of `data`; the arrays are read-only views of it.

    Raises ValueError for bytes that are not a chunk of this schema version.
    """
    if len(data) < HEADER.size or data[:4] != MAGIC:
        raise ValueError("not a mwturtle recording chunk")
    fields = HEADER.unpack_from(data)
    version, header_size = fields[1], fields[2]
    tick_from, tick_to, horizon, page_width, page_height = fields[3:8]
    names_length, *counts = fields[8:]
    if version != SCHEMA_VERSION:
        raise ValueError(f"recording schema {version}; this mwturtle reads {SCHEMA_VERSION}")
    offset = header_size

    def take(dtype: str, count: int) -> NDArray:
        nonlocal offset
        size = np.dtype(dtype).itemsize * count
        if offset + size > len(data):
            raise ValueError("recording chunk is truncated")
        array = np.frombuffer(data, dtype, count, offset)
        offset += size + (-size % ALIGNMENT)
        return array

    names = json.loads(take("u1", names_length).tobytes().decode("utf-8"))
    tables = {
        table: {column: take(dtype, count) for column, dtype in columns.items()}
        for (table, columns), count in zip(WIRE_TABLES.items(), counts, strict=True)
    }
    return Chunk(tick_from, tick_to, horizon, page_width, page_height, names, **tables)
