"""The recording: values, clean semantics, the memory bound, bytes, append-only storage."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from mwturtle.recording import SCHEMA_VERSION, Recording
from mwturtle.recording.chunk import HEADER, MAGIC, WIRE_TABLES, decode
from mwturtle.recording.columns import Columns
from mwturtle.recording.tables import EVENT_KINDS
from mwturtle.world.frames import Pose


def one_turtle(name: str = "t1") -> tuple[Recording, int]:
    recording = Recording()
    return recording, recording.add_turtle(name)


def frame(recording: Recording, tick: int, poses: dict[int, tuple[float, float, float]]) -> bool:
    turtles = list(poses)
    x, y, heading = zip(*poses.values(), strict=True) if poses else ((), (), ())
    count = len(turtles)
    return recording.add_frame(
        tick, turtles, x, y, heading, [True] * count, [1] * count, [15] * count
    )


def walk(recording: Recording, turtle: int, ticks: int) -> None:
    """One `fd 1` east per tick from x = tick - 1, pen down, as a process would."""
    first = recording.last_tick + 1
    for tick in range(first, first + ticks):
        recording.add_segment(tick, turtle, tick - 1, 0, tick, 0, 15, 1)
        frame(recording, tick, {turtle: (tick, 0, 90)})


# --- turtles, frames, events ---------------------------------------------------------------


def test_turtles_get_indices_and_new_events() -> None:
    recording = Recording()
    assert recording.add_turtle("a") == 0
    assert recording.add_turtle("b", tick=3) == 1
    assert recording.turtle_names == ("a", "b")
    assert recording.last_tick == 3
    events = recording.events()
    assert events.kind.tolist() == [EVENT_KINDS["new"]] * 2
    assert events.turtle.tolist() == [0, 1]
    assert events.tick.tolist() == [0, 3]
    recording.remove_turtle(0, tick=4)
    second_a = recording.add_turtle("A")
    assert recording.index_of("a") == second_a
    with pytest.raises(ValueError):
        recording.index_of("nobody")


def test_frame_at_is_the_latest_frame_at_or_before() -> None:
    recording, turtle = one_turtle()
    assert recording.frame_at(0).tick == -1
    assert len(recording.frame_at(0)) == 0
    frame(recording, 2, {turtle: (10, 20, 30)})
    frame(recording, 5, {turtle: (11, 21, 31)})
    assert recording.frame_at(1).tick == -1
    assert recording.frame_at(2).x.tolist() == [10]
    assert recording.frame_at(4).heading.tolist() == [30]
    assert recording.frame_at(5).y.tolist() == [21]
    assert recording.frame_at(99).tick == 5
    latest = recording.frame_at()
    assert latest.visible.dtype == np.bool_
    assert latest.visible.tolist() == [True]
    assert latest.size.tolist() == [1]
    assert latest.color.tolist() == [15]
    assert recording.page_pose_of(turtle, 3) == Pose(10, 20, 30)
    assert recording.page_pose_of(turtle, 1) is None


def test_an_unchanged_frame_is_not_stored_again() -> None:
    recording, turtle = one_turtle()
    assert frame(recording, 1, {turtle: (0, 0, 0)})
    assert not frame(recording, 2, {turtle: (0, 0, 0)})
    assert not frame(recording, 3, {turtle: (0, 0, 360)})  # the same heading
    assert recording.frame_count == 1
    assert recording.last_tick == 3
    assert recording.frame_at(3).tick == 1
    assert frame(recording, 4, {turtle: (0, 0, 1)})


def test_a_later_frame_of_the_same_tick_wins() -> None:
    recording, turtle = one_turtle()
    frame(recording, 1, {turtle: (0, 0, 0)})
    frame(recording, 1, {turtle: (5, 0, 0)})
    assert recording.frame_at(1).x.tolist() == [5]


def test_removed_turtles_leave_the_frames() -> None:
    recording = Recording()
    a, b = recording.add_turtle("a"), recording.add_turtle("b")
    frame(recording, 1, {a: (1, 1, 0), b: (2, 2, 0)})
    recording.remove_turtle(a, 2)
    frame(recording, 2, {b: (2, 2, 0)})
    assert recording.frame_at(2).turtle.tolist() == [b]
    assert recording.page_pose_of(a, 2) is None
    assert recording.page_pose_of(a, 1) == Pose(1, 1, 0)


def test_observer_at() -> None:
    recording = Recording()
    a, b = recording.add_turtle("a"), recording.add_turtle("b")
    assert recording.observer_at(0) is None
    recording.add_event(2, "observer", value=b)
    recording.add_event(5, "observer", value=-1)
    recording.add_event(7, "observer", value=a)
    assert [recording.observer_at(t) for t in (1, 2, 4, 5, 6, 7)] == [None, b, b, None, None, a]


def test_pose_track_holds_still_outside_the_turtle_s_life() -> None:
    recording = Recording()
    a = recording.add_turtle("a")
    frame(recording, 3, {a: (1, 0, 0)})
    frame(recording, 4, {a: (2, 0, 0)})
    frame(recording, 6, {})  # a is gone
    track = recording.pose_track(a, [0, 3, 4, 5, 9])
    assert track is not None
    assert track[0].tolist() == [1, 1, 2, 2, 2]
    b = recording.add_turtle("b")
    assert recording.pose_track(b, [0]) is None


def test_ticks_never_go_backwards() -> None:
    recording, turtle = one_turtle()
    frame(recording, 5, {turtle: (0, 0, 0)})
    with pytest.raises(ValueError):
        recording.add_segment(4, turtle, 0, 0, 1, 1, 0, 1)
    with pytest.raises(ValueError):
        recording.add_event(4, "clean")
    recording.add_segment(5, turtle, 0, 0, 1, 1, 0, 1)  # the same tick is fine
    recording.add_event(None, "clean")  # None: at the last tick
    assert recording.events().tick.tolist()[-1] == 5


@pytest.mark.parametrize(
    "call",
    [
        lambda r: r.add_segment(0, 7, 0, 0, 1, 1, 0, 1),
        lambda r: r.add_segment(0, 0, float("nan"), 0, 1, 1, 0, 1),
        lambda r: r.add_segments(0, [0, 9], 0, 0, 1, 1, 0, 1),
        lambda r: r.add_segments(0, 0, [0, float("inf")], 0, 1, 1, 0, 1),
        lambda r: r.add_frame(0, [0, 0], [0, 0], [0, 0], [0, 0], [1, 1], [1, 1], [0, 0]),
        lambda r: r.add_frame(0, [0], [0, 1], [0], [0], [1], [1], [0]),
        lambda r: r.add_frame(0, [0], [float("nan")], [0], [0], [1], [1], [0]),
        lambda r: r.add_event(0, "explode"),
        lambda r: r.add_event(0, "observer", value=3),
        lambda r: r.add_event(0, "new", turtle=5),
        lambda r: r.add_event(2**31, "clean"),
    ],
)
def test_bad_records_raise_value_error(call: object) -> None:
    recording, _ = one_turtle()
    with pytest.raises(ValueError):
        call(recording)  # type: ignore[operator]


# --- segments and clean ----------------------------------------------------------------------


def test_segments_by_tick_range() -> None:
    recording, turtle = one_turtle()
    walk(recording, turtle, 5)
    assert len(recording.segments()) == 5
    part = recording.segments(2, 3)
    assert part.tick.tolist() == [2, 3]
    assert part.x0.tolist() == [1, 2]
    assert part.x1.tolist() == [2, 3]
    assert part.color.tolist() == [15, 15]
    assert part.width.tolist() == [1, 1]
    assert len(recording.segments(6, 9)) == 0


def test_bulk_segments_broadcast_scalars() -> None:
    recording, turtle = one_turtle()
    x = np.arange(4.0)
    recording.add_segments(2, turtle, x[:-1], 0, x[1:], 0, 55, 3)
    segments = recording.segments()
    assert segments.x0.tolist() == [0, 1, 2]
    assert segments.x1.tolist() == [1, 2, 3]
    assert segments.tick.tolist() == [2, 2, 2]
    assert segments.color.tolist() == [55] * 3
    assert segments.width.tolist() == [3] * 3


def test_clean_erases_what_was_drawn_before_it() -> None:
    recording, turtle = one_turtle()
    walk(recording, turtle, 3)
    recording.add_event(3, "clean")
    recording.add_segment(3, turtle, 3, 0, 3, 5, 15, 1)  # drawn after the clean, same tick
    walk_on = [(4, 3, 5, 3, 6)]
    for tick, x0, y0, x1, y1 in walk_on:
        recording.add_segment(tick, turtle, x0, y0, x1, y1, 15, 1)
    assert recording.visible_segments(2).tick.tolist() == [1, 2]  # before the clean: all there
    assert recording.visible_segments(3).y1.tolist() == [5]
    assert recording.visible_segments(4).tick.tolist() == [3, 4]
    assert len(recording.segments()) == 5  # nothing is deleted: scrubbing back still works


def test_clean_with_nothing_after_it_leaves_an_empty_page() -> None:
    recording, turtle = one_turtle()
    walk(recording, turtle, 3)
    recording.add_event(5, "clean")
    assert len(recording.visible_segments(4)) == 3
    assert len(recording.visible_segments(5)) == 0
    assert len(recording.visible_segments()) == 0


def test_start_tick_of_a_move_from_the_last_tick_s_pose() -> None:
    recording, turtle = one_turtle()
    frame(recording, 0, {turtle: (0, 0, 90)})
    # A process moves twice in tick 1: the first move starts where tick 0 left the turtle.
    recording.add_segment(1, turtle, 0, 0, 1, 0, 15, 1)
    recording.add_segment(1, turtle, 1, 0, 2, 0, 15, 1)
    frame(recording, 1, {turtle: (2, 0, 90)})
    # Standing still for a while (no new frame stored), then moving again.
    frame(recording, 5, {turtle: (2, 0, 90)})
    recording.add_segments(9, turtle, [2, 3], 0, [3, 4], 0, 15, 1)
    frame(recording, 9, {turtle: (4, 0, 90)})
    # A cell's instruction at tick 9, after tick 9's frame: it happens at tick 9.
    recording.add_segment(9, turtle, 4, 0, 5, 0, 15, 1)
    recording.add_segment(9, turtle, 7, 7, 8, 8, 15, 1, start_tick=3)  # given explicitly
    assert recording.segments().start_tick.tolist() == [0, 1, 8, 9, 9, 3]


# --- append-only storage -------------------------------------------------------------------


def test_arrays_handed_out_never_change_and_are_read_only() -> None:
    recording, turtle = one_turtle()
    walk(recording, turtle, 10)
    before = recording.segments()
    snapshot = before.x1.copy()
    frame_before = recording.frame_at(5)
    walk_more = Recording(max_segments=4)
    walk_more.add_turtle("t")
    walk(walk_more, 0, 3)
    held = walk_more.segments()
    held_copy = held.x0.copy()
    walk(recording, turtle, 1000)  # grows the blocks several times
    walk_more.add_segment(walk_more.last_tick + 1, 0, 9, 9, 9, 9, 0, 1)
    walk_more.add_segment(walk_more.last_tick + 1, 0, 9, 9, 9, 9, 0, 1)  # drops the oldest
    assert np.array_equal(before.x1, snapshot)
    assert frame_before.x.tolist() == [5]
    assert np.array_equal(held.x0, held_copy)
    with pytest.raises(ValueError):
        before.x1[0] = 99


def test_columns_grow_by_doubling() -> None:
    table = Columns({"a": "<i4"}, capacity=4)
    capacities = []
    for value in range(100):
        table.append({"a": value})
        capacities.append(table.capacity)
    assert sorted(set(capacities)) == [4, 8, 16, 32, 64, 128]
    table.extend(3, {"a": [7, 8, 9]})
    assert table.column("a")[-3:].tolist() == [7, 8, 9]
    table.drop_front(100)
    assert table.column("a").tolist() == [7, 8, 9]
    assert table.value("a", -1) == 9


# --- the memory bound ------------------------------------------------------------------------


def test_the_oldest_ticks_are_forgotten_past_max_segments() -> None:
    recording = Recording(max_segments=100)
    turtle = recording.add_turtle("t")
    for tick in range(1, 1001):
        recording.add_segment(tick, turtle, tick - 1, 0, tick, 0, 15, 1)
        frame(recording, tick, {turtle: (tick, 0, 90)})
        assert recording.segment_count <= 100
    assert recording.segment_count + recording.dropped_segments == 1000
    kept = recording.segments()
    assert kept.tick.tolist() == list(range(kept.tick[0], 1001))  # the newest, in order
    assert recording.horizon == kept.tick[0]
    assert recording.frame_at(recording.horizon).x.tolist() == [recording.horizon]
    assert recording.frame_at(1000).x.tolist() == [1000]
    assert recording.frame_at(recording.horizon - 1).tick == -1  # forgotten with its segments
    assert np.array_equal(recording.visible_segments().tick, kept.tick)


def test_a_tick_larger_than_the_bound_keeps_its_newest_segments() -> None:
    recording = Recording(max_segments=100)
    turtle = recording.add_turtle("t")
    walk(recording, turtle, 10)
    x = np.arange(301.0)
    recording.add_segments(11, turtle, x[:-1], 1, x[1:], 1, 15, 1)
    kept = recording.segments()
    assert len(kept) == 75
    assert kept.x1.tolist() == list(range(226, 301))
    assert recording.horizon == 11


def test_a_clean_whose_segments_were_forgotten_still_erases() -> None:
    recording = Recording(max_segments=8)
    turtle = recording.add_turtle("t")
    walk(recording, turtle, 4)
    recording.add_event(4, "clean")
    for tick in range(5, 12):
        recording.add_segment(tick, turtle, 0, tick, 1, tick, 15, 1)
    assert recording.horizon == 4
    assert recording.segments().tick.tolist() == [4, *range(5, 12)]
    assert recording.visible_segments().tick.tolist() == list(range(5, 12))


def test_frame_rows_are_bounded_too() -> None:
    recording = Recording(max_frame_rows=40)
    turtles = [recording.add_turtle(f"t{i}") for i in range(4)]
    sizes = []
    for tick in range(1, 400):
        recording.add_frame(tick, turtles, np.full(4, tick), 0, 0, True, 1, 0)
        assert recording.frame_at().x.tolist() == [tick] * 4
        assert recording.frame_count <= 10
        sizes.append(recording.nbytes)
    assert recording.horizon > 350
    assert recording.frame_at(recording.horizon).x.tolist() == [recording.horizon] * 4
    assert len(set(sizes[100:])) == 1  # memory stays flat


# --- bytes -------------------------------------------------------------------------------------


def busy_recording() -> Recording:
    recording = Recording(page_width=800, page_height=600)
    a, b = recording.add_turtle("ä"), recording.add_turtle("b")
    for tick in range(1, 6):
        recording.add_segment(tick, a, tick - 1, 0, tick, 0, 15, 2)
        recording.add_segment(tick, b, 0, tick - 1, 0, tick, 105.5, 1)
        recording.add_frame(
            tick, [a, b], [tick, 0], [0, tick], [90, 0], [True, tick % 2], [1, 2], [15, 105.5]
        )
        if tick == 3:
            recording.add_event(3, "clean")
            recording.add_event(3, "observer", value=b)
    recording.add_segment(5, a, 9, 9, 8, 8, 25, 4)
    recording.add_event(6, "observer", value=-1)
    return recording


def assert_same_records(left: Recording, right: Recording, tick_from: int = 0) -> None:
    assert left.turtle_names == right.turtle_names
    for tick in range(tick_from, min(left.last_tick, right.last_tick) + 1):
        for name in ("turtle", "x", "y", "heading", "visible", "size", "color"):
            assert np.array_equal(
                getattr(left.frame_at(tick), name), getattr(right.frame_at(tick), name)
            )
        for name in ("tick", "start_tick", "turtle", "x0", "y0", "x1", "y1", "color", "width"):
            assert np.array_equal(
                getattr(left.visible_segments(tick), name),
                getattr(right.visible_segments(tick), name),
            )
        assert left.observer_at(tick) == right.observer_at(tick)


def test_bytes_round_trip() -> None:
    recording = busy_recording()
    data = recording.to_bytes()
    copy = Recording.from_bytes(data)
    assert (copy.page_width, copy.page_height) == (800, 600)
    assert copy.last_tick == recording.last_tick == 6
    assert_same_records(recording, copy)
    for name in ("tick", "kind", "turtle", "mark", "value"):
        assert np.array_equal(getattr(copy.events(), name), getattr(recording.events(), name))
    assert copy.to_bytes() == data
    # The copy goes on recording like the original.
    copy.add_segment(7, 0, 5, 0, 6, 0, 15, 2)
    assert copy.segments(7).start_tick.tolist() == [6]


def test_a_chunk_of_later_ticks() -> None:
    recording = busy_recording()
    chunk = decode(recording.to_bytes(3, 5))
    assert (chunk.tick_from, chunk.tick_to) == (3, 5)
    assert chunk.frames["tick"].tolist() == [3, 4, 5]
    assert chunk.frames["start"].tolist() == [0, 2, 4]
    assert chunk.segments["tick"].tolist() == [3, 3, 4, 4, 5, 5, 5]
    # The clean came after tick 3's two segments: its mark counts within the chunk.
    assert chunk.events["mark"].tolist() == [2, 2]
    assert chunk.events["kind"].tolist() == [EVENT_KINDS["clean"], EVENT_KINDS["observer"]]
    copy = Recording.from_bytes(recording.to_bytes(3, 5))
    assert copy.horizon == 3
    assert_same_records(recording, copy, tick_from=3)


def test_the_header_and_alignment() -> None:
    recording = busy_recording()
    data = recording.to_bytes()
    fields = HEADER.unpack_from(data)
    assert fields[:3] == (MAGIC, SCHEMA_VERSION, 48)
    assert fields[3:6] == (0, 6, 0)
    names_length, frames, rows, segments, events = fields[8:]
    assert (frames, rows, segments, events) == (5, 10, 11, 5)
    assert data[48 : 48 + names_length].decode("utf-8") == '["ä", "b"]'
    size = 48 + names_length + (-names_length % 8)
    counts = dict(zip(WIRE_TABLES, (frames, rows, segments, events), strict=True))
    for table, columns in WIRE_TABLES.items():
        for dtype in columns.values():
            length = np.dtype(dtype).itemsize * counts[table]
            size += length + (-length % 8)
    assert len(data) == size
    # Every array of the decoded chunk starts on an 8-byte boundary, ready for typed arrays.
    chunk = decode(data)
    base = np.frombuffer(data, np.uint8).ctypes.data
    for table in WIRE_TABLES:
        for array in chunk.table(table).values():
            assert (array.ctypes.data - base) % 8 == 0 or len(array) == 0


def test_bad_bytes_raise_value_error() -> None:
    data = busy_recording().to_bytes()
    with pytest.raises(ValueError):
        Recording.from_bytes(b"nope" + data[4:])
    with pytest.raises(ValueError):
        Recording.from_bytes(data[:100])
    wrong_version = data[:4] + struct.pack("<H", SCHEMA_VERSION + 1) + data[6:]
    with pytest.raises(ValueError):
        Recording.from_bytes(wrong_version)


def test_the_default_bound_holds_about_two_million_segments() -> None:
    recording = Recording()
    turtle = recording.add_turtle("t")
    x = np.arange(300_001, dtype=np.float64)
    for tick in range(1, 9):  # 2.4 million segments in all
        recording.add_segments(tick, turtle, x[:-1], tick, x[1:], tick, 15, 1)
        assert recording.segment_count <= recording.max_segments
    assert recording.max_segments == 2**21
    assert recording.segment_count + recording.dropped_segments == 2_400_000
    assert recording.visible_segments().tick[-1] == 8
    assert recording.nbytes < 100 * 2**20


# --- the events' bound -------------------------------------------------------------------


def test_a_repeated_event_is_stored_once() -> None:
    recording = Recording()
    recording.add_turtle("t")
    for _ in range(50):
        recording.add_event(1, "clean")
    recording.add_segment(1, 0, 0, 0, 5, 5, 15, 1)
    recording.add_event(1, "clean")
    assert recording.events().kind.tolist() == [EVENT_KINDS["new"]] + [EVENT_KINDS["clean"]] * 2
    assert len(recording.visible_segments(1)) == 0


def test_events_stay_within_their_bound_and_keep_what_is_in_force() -> None:
    recording = Recording(max_events=16)
    recording.add_turtle("t")
    recording.add_event(0, "observer", value=0)
    recording.add_event(0, "background", value=15)
    for tick in range(1, 301):
        recording.add_segment(tick, 0, 0, 0, 1, tick, 15, 1)
        if tick % 3:
            recording.add_event(tick, "clean")
        assert len(recording.events()) <= 16
    assert recording.horizon > 250
    assert recording.dropped_events > 180  # of the 200 cleans
    assert (recording.observer_at(), recording.background_at()) == (0, 15.0)
    # The last clean was at tick 299: only tick 300's segment shows.
    assert recording.visible_segments().tick.tolist() == [300]
    copy = Recording.from_bytes(recording.to_bytes())
    assert (copy.observer_at(), copy.background_at()) == (0, 15.0)


def test_one_tick_of_many_events_keeps_its_newest() -> None:
    recording = Recording(max_events=16)
    recording.add_turtle("t")
    recording.add_event(0, "background", value=25)
    for index in range(100):
        recording.add_segment(5, 0, 0, 0, 1, index, 15, 1)
        recording.add_event(5, "clean")
        assert len(recording.events()) <= 16
    recording.add_segment(5, 0, 0, 0, 2, 2, 15, 1)
    assert len(recording.visible_segments()) == 1
    assert recording.background_at() == 25.0
