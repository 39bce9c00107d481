"""What the user does while a page plays: key presses, the pointer, clicks, each at a tick.

An event reaches Logo at the start of a tick of its page, before that tick's processes run
(`world/input.py` hands it over: a key to `readchar` and `key?`, the pointer to `mousepos`,
a click to the turtle under it). Whoever receives it (the page widget, a test) queues it
with `EventQueue.queue`, for the next tick its page has not run yet; the queue keeps every
event with its tick (`log`), so a recomputation delivers the same events at the same ticks
and the run takes the same path.

A key queued before a cell began is on its way to it (`key_coming`): `readchar` typed in a
cell runs the clock until that key's tick, as `wait` does there. Only those: `horizon` is
how many events were queued when the cell began (a recomputation sets it again from the
log), so a key sent after a cell gave up does not make its replay wait for it.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass

KEY, POINTER, CLICK = "key", "pointer", "click"
EVENT_KINDS = (KEY, POINTER, CLICK)


@dataclass(frozen=True)
class InputEvent:
    """One thing the user did: on page `page`, delivered at the start of tick `tick`.

    A key is one character (`key`); a pointer move and a click are page coordinates."""

    page: str
    tick: int
    kind: str  # KEY, POINTER or CLICK
    key: str = ""
    x: float = 0.0
    y: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in EVENT_KINDS:
            raise ValueError(f"an input event is a {', '.join(EVENT_KINDS)}, not {self.kind!r}")
        if self.kind == KEY and len(self.key) != 1:
            raise ValueError(f"a key is one character, not {self.key!r}")
        if not (math.isfinite(self.x) and math.isfinite(self.y)):
            raise ValueError(f"a point is two finite numbers, not {self.x!r} {self.y!r}")


class EventQueue:
    """The events not yet delivered, by page in tick order, and every event queued."""

    def __init__(self, replay: Iterable[InputEvent] = ()) -> None:
        self.log: list[InputEvent] = []
        self.horizon: int | None = None  # the events a cell may wait for (None: all queued)
        self._sequence: dict[int, int] = {}  # id of a waiting event -> its place in the log
        self._waiting: dict[str, deque[InputEvent]] = {}
        for event in replay:
            self._add(event)

    def queue(self, event: InputEvent) -> None:
        """Keeps an event for its tick; a tick before one queued for its page is that one's
        (ticks of one page never go back)."""
        waiting = self._waiting.get(event.page)
        if waiting and waiting[-1].tick > event.tick:
            event = dataclasses.replace(event, tick=waiting[-1].tick)
        self._add(event)

    def _add(self, event: InputEvent) -> None:
        self._sequence[id(event)] = len(self.log)
        self.log.append(event)
        self._waiting.setdefault(event.page, deque()).append(event)

    def due(self, page: str, tick: int) -> list[InputEvent]:
        """Takes the events of `page` due at or before `tick`, in the order they came."""
        waiting = self._waiting.get(page)
        taken: list[InputEvent] = []
        while waiting and waiting[0].tick <= tick:
            event = waiting.popleft()
            self._sequence.pop(id(event), None)
            taken.append(event)
        return taken

    def first_tick(self, page: str) -> int | None:
        """The tick of the first event waiting for `page`, or None when none waits."""
        waiting = self._waiting.get(page)
        return waiting[0].tick if waiting else None

    def key_coming(self, page: str) -> bool:
        """Whether a key for `page` waits to be delivered, queued within the horizon."""
        horizon = len(self.log) if self.horizon is None else self.horizon
        return any(
            event.kind == KEY and self._sequence.get(id(event), horizon) < horizon
            for event in self._waiting.get(page, ())
        )

    def again(self) -> EventQueue:
        """A queue that delivers every event this one was given, at the same ticks."""
        return EventQueue(self.log)
