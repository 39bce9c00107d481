"""The recording stage: what happened on a page, tick by tick, in tables declared as data.

- `tables.py` — the registry: every table, its columns and their dtypes (and js/tables.js,
  generated from it);
- `columns.py` — growable numpy columns;
- `store.py` — the tables of one recording and the memory bound;
- `recording.py` — `Recording`: what version 1's tables mean, the queries, the bytes;
- `results.py` — what the queries give;
- `chunk.py` — the byte layout the browser player reads.
"""

from .chunk import SCHEMA_VERSION
from .recording import Recording
from .results import Events, Frame, Segments
from .tables import TABLES, Column, Table

__all__ = [
    "SCHEMA_VERSION",
    "TABLES",
    "Column",
    "Events",
    "Frame",
    "Recording",
    "Segments",
    "Table",
]
