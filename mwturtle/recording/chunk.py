"""The byte layout of a chunk: what leaves Python for the browser player (and comes back).

A chunk is a 48-byte header, the table directory when there are tables beyond version 1's,
then the turtle names as JSON, then every table column by column (the four of version 1
first, then those of the directory, in its order), every array starting at a multiple of 8
bytes. `docs/recording.md` gives the same layout as a table; the columns are those the
registry declares (`tables.py`); `js/decode.js` reads it back.
"""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .tables import VERSION_1_TABLES, Table

SCHEMA_VERSION = 1
MAGIC = b"MWTR"
# Column name -> little-endian dtype on the wire, for each of version 1's tables.
WIRE_TABLES: dict[str, dict[str, str]] = {
    table.name: table.wire_dtypes for table in VERSION_1_TABLES
}

# magic, version, header size, tick_from, tick_to, horizon, page width, page height,
# then the byte length of the names and the row counts of version 1's four tables. The
# table directory, if any, fills the header from here to its size.
HEADER = struct.Struct("<4sHHiiiffIIIII")
ALIGNMENT = 8
LARGEST_HEADER = 2**16 - 1  # the header size is a uint16


@dataclass(frozen=True)
class Chunk:
    """The records of ticks [tick_from, tick_to] of a recording, table by table.

    Each table maps column names (as on the wire) to equal-length arrays; `further` holds
    the tables beyond version 1's, declared by `further_tables`.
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
    further_tables: tuple[Table, ...] = ()
    further: dict[str, dict[str, NDArray]] = field(default_factory=dict)

    @property
    def tables(self) -> tuple[Table, ...]:
        """Give the declarations of every table the chunk holds, in wire order."""
        return (*VERSION_1_TABLES, *self.further_tables)

    def table(self, name: str) -> dict[str, NDArray]:
        """Give one table by name."""
        if name in self.further:
            return self.further[name]
        return getattr(self, name)

    def count(self, name: str) -> int:
        """Give the number of rows of one table."""
        columns = self.table(name)
        return len(next(iter(columns.values())))


def _padded(data: bytes, fill: bytes = b"\0") -> list[bytes]:
    return [data, fill * (-len(data) % ALIGNMENT)]


def _directory(chunk: Chunk) -> bytes:
    """Give the header's listing of the further tables: their declarations and row counts,
    as JSON padded with spaces to a multiple of 8 bytes (empty when there are none)."""
    if not chunk.further_tables:
        return b""
    listing = [
        {**table.declaration(), "count": chunk.count(table.name)}
        for table in chunk.further_tables
    ]
    return b"".join(_padded(json.dumps(listing).encode("ascii"), b" "))


def encode(chunk: Chunk) -> bytes:
    """Give the chunk as bytes, in the layout of docs/recording.md."""
    # A lone surrogate (possible in a Python string) has no UTF-8: it can only stand inside
    # a JSON string here, where its backslash escape is the JSON escape of that code unit.
    names = json.dumps(chunk.names, ensure_ascii=False).encode("utf-8", "backslashreplace")
    directory = _directory(chunk)
    if HEADER.size + len(directory) > LARGEST_HEADER:
        raise ValueError("too many tables for one chunk's header")
    header = HEADER.pack(
        MAGIC,
        SCHEMA_VERSION,
        HEADER.size + len(directory),
        chunk.tick_from,
        chunk.tick_to,
        chunk.horizon,
        chunk.page_width,
        chunk.page_height,
        len(names),
        *(chunk.count(table.name) for table in VERSION_1_TABLES),
    )
    parts = [header, directory, *_padded(names)]
    for table in chunk.tables:
        values = chunk.table(table.name)
        for column, dtype in table.wire_dtypes.items():
            parts += _padded(np.ascontiguousarray(values[column], dtype=dtype).tobytes())
    return b"".join(parts)


def _read_directory(text: bytes) -> list[tuple[Table, int]]:
    """Give the further tables a header lists, each with its row count."""
    try:
        listing: list[dict[str, Any]] = json.loads(text.decode("ascii"))
        further = [(Table.from_declaration(entry), int(entry["count"])) for entry in listing]
    except (UnicodeDecodeError, ValueError, TypeError, KeyError) as error:
        raise ValueError(f"recording chunk has a bad table directory ({error})") from None
    names = [table.name for table in (*VERSION_1_TABLES, *(table for table, _ in further))]
    if len(set(names)) != len(names) or any(count < 0 for _, count in further):
        raise ValueError("recording chunk has a bad table directory (names or counts)")
    return further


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
    if not HEADER.size <= header_size <= len(data):
        raise ValueError("recording chunk is truncated")
    further = _read_directory(data[HEADER.size : header_size]) if header_size > HEADER.size else []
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
    listed = [*zip(VERSION_1_TABLES, counts, strict=True), *further]
    tables = {
        table.name: {column: take(dtype, count) for column, dtype in table.wire_dtypes.items()}
        for table, count in listed
    }
    version_1 = {table.name: tables.pop(table.name) for table in VERSION_1_TABLES}
    return Chunk(
        tick_from,
        tick_to,
        horizon,
        page_width,
        page_height,
        names,
        **version_1,
        further_tables=tuple(table for table, _ in further),
        further=tables,
    )
