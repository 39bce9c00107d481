"""The page widget's live side: what the user does on a playing page reaches the project,
and what a view says about how a run ends.

Input: the browser sends `{type: "input", page, tick, events}` (`messages.InputBatch`); each
event goes to `Project.send_input` and so reaches Logo at the start of the page's next tick,
kept with that tick for recomputations. While a page `listens` (world/running.py), the view
keeps the kernel's clock within a few ticks of the playhead (js/schedule.js), so "the next
tick" is a tick or two after the one on screen.

Ending: a run that goes on plays on at its end (`goes_on`); one that has ended says why, in
the status line and in the summary (`ending`).

Log: each widget keeps the last messages it took and answered (`LiveLog`, `widget.live_log`),
with the wall and CPU time each took, so a view that stalls can be told from a kernel that
did not answer (js/livelog.js keeps the browser's side). Nothing is printed.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from ..project import Project
from ..world.page import Page
from .messages import InputBatch, MessageError


def take_input(project: Project, batch: InputBatch) -> None:
    """Queue the batch's events for their page's next tick (MessageError if it is gone)."""
    if batch.page not in project.world.pages:
        raise MessageError(f"there is no page named {batch.page}")
    for kind, key, x, y in batch.events:
        try:
            project.send_input(kind, key=key, x=x, y=y, page=batch.page)
        except ValueError as error:
            raise MessageError(str(error)) from None


def ending(project: Project, page: Page) -> str:
    """Why the page's run stopped where it did (`Project.ending`; "" if it goes on)."""
    return project.ending(page)


LOG_ENTRIES = 200
_KEPT = ("type", "page", "from_tick", "advance", "generation", "tick", "name")


class LiveLog:
    """The last LOG_ENTRIES messages a widget took from the browser and what it sent back."""

    def __init__(self) -> None:
        self.entries: deque[dict[str, Any]] = deque(maxlen=LOG_ENTRIES)
        self._start = time.monotonic()

    def _now(self) -> float:
        return round(time.monotonic() - self._start, 3)

    @contextmanager
    def taking(self, content: Any) -> Iterator[dict[str, Any]]:
        """Log a message from the browser while it is handled: when, and how long it took
        (wall and CPU seconds), or the error it raised."""
        entry: dict[str, Any] = {"at": self._now(), "took": "browser"}
        if isinstance(content, dict):
            entry.update({key: content[key] for key in _KEPT if key in content})
            if isinstance(content.get("events"), list):
                entry["events"] = len(content["events"])
        self.entries.append(entry)
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            yield entry
        except BaseException as error:
            entry["raised"] = f"{type(error).__name__}: {error}"
            raise
        finally:
            entry["wall"] = round(time.perf_counter() - wall, 6)
            entry["cpu"] = round(time.process_time() - cpu, 6)

    def sent(self, kind: str, **fields: Any) -> None:
        """Log a message sent to the browser."""
        self.entries.append({"at": self._now(), "sent": kind, **fields})
