"""The recording's storage: one growable table per declared table, the memory bound that
forgets the oldest ticks as a whole, and the rows of the tables beyond version 1's.

`Recording` (recording.py) adds what its version-1 tables mean (frames, trails, events) on
top of this; the registry of tables is `tables.py`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .chunk import Chunk
from .columns import Columns
from .kept import carry_runs, runs_in_force
from .tables import EVENT_KINDS, EVENTS, ROWS, SEGMENTS, TABLES, VERSION_1_TABLES, Table

DEFAULT_MAX_SEGMENTS = SEGMENTS.max_rows or 0
DEFAULT_MAX_FRAME_ROWS = ROWS.max_rows or 0
DEFAULT_MAX_EVENTS = EVENTS.max_rows or 0
LARGEST_TICK = 2**31 - 1  # ticks are int32 on the wire
# Tables a further table's index may number: those that forget their oldest rows in order.
INDEXABLE = ("rows", "segments")


def check_finite(what: str, columns: Sequence[ArrayLike], dtype: type = np.float32) -> None:
    """Raise ValueError unless every value is finite as the `dtype` the columns store."""
    with np.errstate(over="ignore", invalid="ignore"):
        values: NDArray = np.asarray(np.stack([np.asarray(c, np.float64) for c in columns]), dtype)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{what} with values that are not finite {np.dtype(dtype).name} numbers")


def _checked_tables(tables: Sequence[Table]) -> tuple[Table, ...]:
    tables = tuple(tables)
    names = [table.name for table in tables]
    if tables[: len(VERSION_1_TABLES)] != VERSION_1_TABLES or len(set(names)) != len(names):
        raise ValueError("a recording's tables are version 1's, then others of new names")
    for table in tables[len(VERSION_1_TABLES) :]:
        if not table.ticked or table.max_rows is None or table.max_rows < 4:
            raise ValueError(f"table {table.name!r} needs an int32 tick first and a bound")
        for column, of in table.indexes.items():
            if of not in (*INDEXABLE, *names[len(VERSION_1_TABLES) :]):
                raise ValueError(f"column {column!r} of {table.name!r} cannot number {of!r}")
    return tables


def registered(declared: Sequence[Table], chunk: Chunk) -> list[Table]:
    """Give the registry's table for each declared one of the same columns (its bound kept),
    else the declared one; either with room for the chunk's rows."""
    known = {table.name: table for table in TABLES}
    chosen = []
    for table in declared:
        mine = known.get(table.name)
        kept = mine if mine is not None and mine.declaration() == table.declaration() else table
        chosen.append(replace(kept, max_rows=max(kept.max_rows or 0, chunk.count(kept.name))))
    return chosen


def sent_tables(further: Sequence[Table], wire: dict[str, dict[str, NDArray]]) -> tuple[Table, ...]:
    """Give the further tables a chunk carries: those with rows in it and those they number,
    and those these number in turn (a fill numbers the marks, which number the characters);
    a chunk of nothing but version 1's records keeps version 1's bytes."""
    sent = {t.name for t in further if len(wire[t.name][t.names[0]])}
    while True:
        numbered = {of for t in further if t.name in sent for of in t.indexes.values()} - sent
        if not numbered:
            return tuple(t for t in further if t.name in sent)
        sent |= numbered


def columns_of(names: tuple[str, ...], rows: Sequence[tuple]) -> dict[str, NDArray]:
    """Give rows of values as named numpy columns (none at all for no rows)."""
    if not rows:
        return {}
    width = len(names)
    if any(len(row) != width for row in rows):
        raise ValueError("rows of another width than the names")
    # A list per column, not zip(*rows): that makes an iterator per row, and with a million
    # objects alive the collector's passes they start took 90% of writing out 20 000 rows.
    return {name: np.asarray([row[place] for row in rows]) for place, name in enumerate(names)}


class RecordStore:
    """The tables of a page's recording and the bound on their memory."""

    def __init__(
        self,
        *,
        page_width: float = 640.0,
        page_height: float = 480.0,
        max_segments: int = DEFAULT_MAX_SEGMENTS,
        max_frame_rows: int = DEFAULT_MAX_FRAME_ROWS,
        max_events: int = DEFAULT_MAX_EVENTS,
        tables: Sequence[Table] = TABLES,
    ) -> None:
        if min(max_segments, max_frame_rows, max_events) < 4:
            raise ValueError("max_segments, max_frame_rows and max_events must be at least 4")
        self.page_width = float(page_width)
        self.page_height = float(page_height)
        self.max_segments = max_segments
        self.max_frame_rows = max_frame_rows
        self.max_events = max_events
        self.tables = _checked_tables(tables)
        self._further = {table.name: table for table in self.tables[len(VERSION_1_TABLES) :]}
        self._names: list[str] = []
        self._tables = {table.name: Columns(table.dtypes) for table in self.tables}
        # How many rows of each table the memory bound has forgotten so far.
        self._dropped = dict.fromkeys(self._tables, 0)
        self._last_tick = 0
        self._horizon = 0
        # Each turtle's position in the latest frame (NaN when absent): where a move that
        # starts this tick starts from.
        self._latest_x = np.empty(0, np.float32)
        self._latest_y = np.empty(0, np.float32)

    # The version-1 tables by name (the events' table is rebuilt when events are forgotten).
    @property
    def _frames(self) -> Columns:
        return self._tables["frames"]

    @property
    def _rows(self) -> Columns:
        return self._tables["rows"]

    @property
    def _segments(self) -> Columns:
        return self._tables["segments"]

    @property
    def _events(self) -> Columns:
        return self._tables["events"]

    def __repr__(self) -> str:
        return (
            f"Recording(turtles={len(self._names)}, ticks={self._horizon}..{self._last_tick}, "
            f"frames={self._frames.length}, segments={self._segments.length}, "
            f"events={self._events.length})"
        )

    # --- what it holds ----------------------------------------------------------------

    @property
    def last_tick(self) -> int:
        """Give the latest tick the recording holds: the latest anything was recorded at,
        or that the clock reached (`reach`); 0 for a new recording."""
        return self._last_tick

    def reach(self, tick: int) -> None:
        """The clock ran on to `tick` with nothing new to record: the recording holds the
        ticks up to it (the still ticks at the end of a run are shown, not cut off)."""
        self._last_tick = self._checked_tick(tick)

    @property
    def horizon(self) -> int:
        """Give the earliest tick still described: everything before it was forgotten."""
        return self._horizon

    @property
    def turtle_names(self) -> tuple[str, ...]:
        """Give the name of every turtle ever added, by index."""
        return tuple(self._names)

    @property
    def segment_count(self) -> int:
        """Give how many trail segments are held (not counting forgotten ones)."""
        return self._segments.length

    @property
    def dropped_segments(self) -> int:
        """Give how many trail segments the memory bound has forgotten so far."""
        return self._dropped["segments"]

    @property
    def dropped_events(self) -> int:
        """Give how many events the memory bound has forgotten so far."""
        return self._dropped["events"]

    def rows_added(self, table: str) -> int:
        """Give how many rows were ever added to a table, forgotten ones too: the value an
        index into it (`Column.index`) gives the next row."""
        return self._dropped[table] + self._tables[table].length

    @property
    def frame_count(self) -> int:
        """Give how many distinct frames are held."""
        return self._frames.length

    @property
    def nbytes(self) -> int:
        """Give the memory held by the tables, spare capacity included."""
        return sum(table.nbytes for table in self._tables.values())

    def index_of(self, name: str) -> int:
        """Give the index of the newest turtle called `name` (case-insensitive)."""
        wanted = name.casefold()
        for index in range(len(self._names) - 1, -1, -1):
            if self._names[index].casefold() == wanted:
                return index
        raise ValueError(f"no turtle called {name!r}")

    # --- checks -----------------------------------------------------------------------

    def _checked_tick(self, tick: int | None) -> int:
        tick = self._last_tick if tick is None else int(tick)
        if tick < self._last_tick:
            raise ValueError(f"tick {tick} is before the last recorded tick {self._last_tick}")
        if tick > LARGEST_TICK:
            raise ValueError(f"tick {tick} does not fit in 32 bits")
        return tick

    def _checked_further_tick(self, table: str, tick: int | None) -> int:
        """A further table's rows come in tick order among themselves, from the horizon on:
        a page writes a tick's own rows (frames, segments) before those it noted meanwhile."""
        tick = self._last_tick if tick is None else int(tick)
        stored = self._tables[table]
        last = int(stored.value("tick", stored.length - 1)) if stored.length else self._horizon
        if tick < max(last, self._horizon):
            raise ValueError(f"tick {tick} is before the last recorded tick {last} of {table}")
        if tick > LARGEST_TICK:
            raise ValueError(f"tick {tick} does not fit in 32 bits")
        return tick

    def _checked_turtles(self, turtles: NDArray) -> None:
        if turtles.size and (turtles.min() < 0 or turtles.max() >= len(self._names)):
            raise ValueError(f"unknown turtle index in {turtles.tolist()}")

    def _add_name(self, name: str) -> int:
        self._names.append(str(name))
        self._latest_x = np.append(self._latest_x, np.float32(np.nan))
        self._latest_y = np.append(self._latest_y, np.float32(np.nan))
        return len(self._names) - 1

    def _remember_latest_frame(
        self, turtles: NDArray, x: NDArray, y: NDArray, first_row: int = 0
    ) -> None:
        self._latest_x[:] = np.nan
        self._latest_y[:] = np.nan
        self._latest_x[turtles[first_row:]] = x[first_row:]
        self._latest_y[turtles[first_row:]] = y[first_row:]

    def _replace_frame_of(self, tick: int) -> None:
        """One frame a tick: a frame for the tick of the last one stored replaces it (a
        page writes out a tick still running when its recording is read)."""
        last = self._frames.length - 1
        if last < 0 or self._frame_tick(last) != tick:
            return
        start, stop = self._row_range(last)
        self._frames.drop_back(1)
        self._rows.drop_back(stop - start)
        self._latest_x[:] = np.nan
        self._latest_y[:] = np.nan
        if last > 0:  # moves start from the frame now latest, until the new one comes
            start, stop = self._row_range(last - 1)
            self._remember_latest_frame(
                self._rows.column("turtle", start, stop).astype(np.int64),
                self._rows.column("x", start, stop),
                self._rows.column("y", start, stop),
            )

    # --- the tables beyond version 1's ------------------------------------------------

    def add_records(self, table: str, tick: int | None, **columns: ArrayLike) -> None:
        """Record rows of `table` (one the recording was made with beyond version 1's) at
        `tick`: every column but `tick`, each an array or a scalar (broadcast).

        An index column counts every row ever added to the table it numbers (forgotten ones
        too), as an event's `mark` counts segments.
        """
        values, count = self._further_rows(table, columns)
        tick = self._checked_further_tick(table, tick)
        self._last_tick = max(self._last_tick, tick)
        skipped = self._make_room(table, count, tick)
        kept = {name: array[skipped:] for name, array in values.items()}
        self._tables[table].extend(count - skipped, {**kept, "tick": tick})

    def add_records_of_ticks(self, table: str, ticks: ArrayLike, **columns: ArrayLike) -> None:
        """Record rows of `table` of several ticks in one append, `ticks` giving each row's
        (in order): what a page noted over many ticks (a plot's values, one note a tick)
        costs one append, not one a tick. As `add_records` row for row."""
        ticks = np.asarray(ticks, dtype=np.int64)
        if not len(ticks):
            return
        if (np.diff(ticks) < 0).any():
            raise ValueError(f"the rows of {table!r} must come in tick order")
        values, count = self._further_rows(table, columns)
        first = self._checked_further_tick(table, int(ticks[0]))
        last = self._checked_further_tick(table, int(ticks[-1]))
        if count != len(ticks):
            raise ValueError(f"{len(ticks)} ticks for {count} rows of {table!r}")
        stored = self._tables[table]
        if stored.length + count > self._bound(table):  # the oldest go: tick by tick
            starts = np.flatnonzero(np.diff(ticks, prepend=first - 1))
            for start, stop in zip(starts, [*starts[1:], count], strict=True):
                part = {name: array[start:stop] for name, array in values.items()}
                self.add_records(table, int(ticks[start]), **part)
            return
        self._last_tick = max(self._last_tick, last)
        stored.extend(count, {**values, "tick": ticks})

    def _further_rows(
        self, table: str, columns: dict[str, ArrayLike]
    ) -> tuple[dict[str, NDArray], int]:
        """Give the rows of a further table as an array a column (scalars broadcast), and
        how many, checked: every column there, floats finite."""
        declared = self._further.get(table)
        if declared is None:
            raise ValueError(f"this recording has no table {table!r}")
        names = declared.names[1:]
        if set(columns) != set(names):
            raise ValueError(f"the rows of {table!r} need the columns {', '.join(names)}")
        arrays = np.broadcast_arrays(*(np.atleast_1d(np.asarray(columns[n])) for n in names))
        values = dict(zip(names, arrays, strict=True))
        for column in declared.columns[1:]:
            if np.dtype(column.dtype).kind == "f":
                check_finite(f"rows of {table}", [values[column.name]], np.dtype(column.dtype).type)
        return values, len(arrays[0]) if arrays else 1

    def records(
        self, table: str, tick_from: int = 0, tick_to: int | None = None
    ) -> dict[str, NDArray]:
        """Give the held rows of `table` of ticks [tick_from, tick_to], column by column
        (read-only); an index column counts the held rows of the table it numbers."""
        if table not in self._further:
            raise ValueError(f"this recording has no further table {table!r}")
        stored = self._tables[table]
        start, stop = self._tick_range(stored, tick_from, tick_to)
        columns = {name: stored.column(name, start, stop) for name in self._further[table].names}
        for name, of in self._further[table].indexes.items():
            columns[name] = np.maximum(columns[name] - self._dropped[of], 0)
        return columns

    def visible_records(self, table: str, tick: int | None = None) -> dict[str, NDArray]:
        """Give the rows of `table` (a further table with a `mark` into the segments: fills,
        stamps) on the page at `tick`: made up to it and not erased by its last clean, their
        `mark` counted from the first segment visible then (`visible_segments`).

        A row of a clean's tick with the clean's mark (no segment drawn between them) comes
        after the clean: `cg fill` keeps its fill."""
        tick = self._last_tick if tick is None else tick
        if table not in self._further:  # a chunk without any row of it was read
            known = {declared.name: declared for declared in TABLES}
            if table not in known:
                raise ValueError(f"no table {table!r} is known")
            return {name: np.empty(0, dtype) for name, dtype in known[table].dtypes.items()}
        rows = self.records(table, 0, tick)
        stop = int(np.searchsorted(self._events.column("tick"), tick, "right"))
        cleans = np.flatnonzero(self._events.column("kind", 0, stop) == EVENT_KINDS["clean"])
        if not len(cleans):
            return rows
        clean_tick = int(self._events.value("tick", int(cleans[-1])))
        clean_mark = max(
            int(self._events.value("mark", int(cleans[-1]))) - self._dropped["segments"], 0
        )
        marks, ticks = rows["mark"], rows["tick"]
        kept = (marks > clean_mark) | ((marks == clean_mark) & (ticks >= clean_tick))
        return {
            **{name: values[kept] for name, values in rows.items()},
            "mark": marks[kept] - clean_mark,
        }

    # --- the memory bound -------------------------------------------------------------

    def _bound(self, table: str) -> int:
        if table == "segments":
            return self.max_segments
        return self._further[table].max_rows or 0

    def _make_room(self, table: str, incoming: int, tick: int) -> int:
        """Forget the oldest ticks so `incoming` more rows of `tick` fit the bound of `table`
        (the segments, or a further table).

        Gives how many of the incoming rows (the oldest) to skip: only when one tick adds
        more than the bound by itself.
        """
        columns, bound = self._tables[table], self._bound(table)
        held = columns.length
        if held + incoming <= bound:
            return 0
        # Down to 3/4 of the bound, so the copying is amortised over many appends.
        target = (bound * 3) // 4
        excess = held + incoming - target
        ticks = columns.column("tick")
        horizon = int(ticks[excess - 1]) + 1 if excess <= held else tick + 1
        if horizon <= tick:
            self._forget_before(horizon)
            return 0
        # This tick alone is over the budget: keep its newest rows.
        self._forget_before(tick)
        held = columns.length
        gone = min(held, held + incoming - target)
        columns.drop_front(gone)
        skipped = max(0, incoming - target)
        self._dropped[table] += gone + skipped
        return skipped

    def _make_room_for_rows(self, incoming: int, tick: int) -> None:
        """Forget the oldest ticks so a frame of `incoming` rows fits the bound (the frame in
        force is always kept)."""
        if self._rows.length + incoming <= self.max_frame_rows or self._frames.length < 2:
            return  # (the latest frame is always kept: with one, there is nothing to forget)
        excess = self._rows.length + incoming - (self.max_frame_rows * 3) // 4
        starts = self._frames.column("start") - self._dropped["rows"]
        frame = int(np.searchsorted(starts, excess - 1, "right")) - 1
        # Frames up to that one go: the next one (or the new one) becomes the oldest.
        self._forget_before(self._frame_tick(frame + 1) if frame + 1 < len(starts) else tick)

    def _make_room_for_events(self, tick: int) -> None:
        """Forget the oldest ticks so one more event of `tick` fits the bound; a tick with
        more events than the bound by itself keeps its newest (its older cleans are
        superseded by the later ones anyway)."""
        held = self._events.length
        if held < self.max_events:
            return
        # Down to 3/4 of the bound, with room for the two events in force that stay.
        excess = held + 3 - (self.max_events * 3) // 4
        if excess <= held:
            horizon = int(self._events.value("tick", excess - 1)) + 1
            if horizon <= tick:
                self._forget_before(horizon)
                return
        self._forget_before(tick)
        held = self._events.length
        self._forget_events(min(held, held + 3 - (self.max_events * 3) // 4))

    def _forget_events(self, stop: int) -> None:
        """Forget the events [0, stop), except the last observer and background events among
        them: they are still in force after."""
        if stop <= 0:
            return
        kinds = self._events.column("kind", 0, stop)
        kept = [
            int(found[-1])
            for kind in ("observer", "background")
            if len(found := np.flatnonzero(kinds == EVENT_KINDS[kind]))
        ]
        rows = np.concatenate((sorted(kept), np.arange(stop, self._events.length))).astype(int)
        columns = {name: self._events.column(name)[rows] for name in EVENTS.names}
        events = Columns(EVENTS.dtypes)
        events.extend(len(rows), columns)
        self._tables["events"] = events
        self._dropped["events"] += stop - len(kept)

    def _keep_latest(self, table: str, key: str, stop: int) -> None:
        """Forget the rows [0, stop) of a table of states but the latest of each `key` among
        them: they are still in force after."""
        stored = self._tables[table]
        keys = stored.column(key, 0, stop)
        _, last_from_end = np.unique(keys[::-1], return_index=True)
        kept = np.sort(stop - 1 - last_from_end)
        rows = np.concatenate((kept, np.arange(stop, stored.length))).astype(int)
        declared = self._further[table]
        columns = {name: stored.column(name)[rows] for name in declared.names}
        fresh = Columns(declared.dtypes)
        fresh.extend(len(rows), columns)
        self._tables[table] = fresh
        self._dropped[table] += stop - len(kept)

    def _forget_before(self, horizon: int) -> None:
        """Forget the rows of ticks before `horizon`, keeping the frame and the events in
        force at the horizon."""
        if horizon <= self._horizon:
            return
        carried = runs_in_force(self._further, self._tables, self._dropped, horizon)
        for table in ("segments", *self._further):
            if table in self._further and self._further[table].kept:
                continue  # declarations stay in force (tables.py, `kept`)
            columns = self._tables[table]
            gone = int(np.searchsorted(columns.column("tick"), horizon, "left"))
            key = self._further[table].keeps_latest_of if table in self._further else None
            if key is not None and gone:
                self._keep_latest(table, key, gone)
                continue
            columns.drop_front(gone)
            self._dropped[table] += gone
        in_force = self._frame_index(horizon)
        if in_force > 0:
            rows_gone = int(self._frames.value("start", in_force)) - self._dropped["rows"]
            self._frames.drop_front(in_force)
            self._rows.drop_front(rows_gone)
            self._dropped["rows"] += rows_gone
        # Events before the horizon go too, but the observer and background in force there.
        self._forget_events(int(np.searchsorted(self._events.column("tick"), horizon, "left")))
        self._horizon = horizon
        carry_runs(carried, self._further, self._tables, self._dropped, horizon)

    # --- where things are -------------------------------------------------------------

    def _tick_range(self, table: Columns, tick_from: int, tick_to: int | None) -> tuple[int, int]:
        """Give the rows [start, stop) of `table` whose tick is in [tick_from, tick_to]."""
        ticks = table.column("tick")
        tick_to = self._last_tick if tick_to is None else tick_to
        start = int(np.searchsorted(ticks, tick_from, "left"))
        return start, max(start, int(np.searchsorted(ticks, tick_to, "right")))

    def _frame_tick(self, frame: int) -> int:
        return int(self._frames.value("tick", frame)) if self._frames.length else -1

    def _frame_index(self, tick: int) -> int:
        """Give the index of the frame in force at `tick` (the latest at or before), or -1."""
        return int(np.searchsorted(self._frames.column("tick"), tick, "right")) - 1

    def _row_range(self, frame: int) -> tuple[int, int]:
        start = self._frames.value("start", frame) - self._dropped["rows"]
        if frame + 1 < self._frames.length:
            stop = self._frames.value("start", frame + 1) - self._dropped["rows"]
        else:
            stop = self._rows.length
        return int(start), int(stop)
