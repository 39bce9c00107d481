"""Which page widgets are on screen, so that the kernel keeps only those alive.

A widget is closed (its comm and models go, the browser drops its view and shows the
cell's PNG in its place) when:

* the cell that showed it runs again, or is deleted: JupyterLab and Notebook 7 send the
  cell's id (`cellId`) and the ids of deleted cells (`deletedCells`) with each execution;
* the browser took away its last view (the output was cleared);
* more than `MAX_LIVE` widgets are alive (front ends that send no cell ids, such as a
  script driving the kernel): the oldest goes.

So the live models grow with the cells on screen, not with executions.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

MAX_LIVE = 64  # live page widgets in one kernel, at most


class Closable(Protocol):
    def close(self) -> None: ...


class OnScreen:
    """The live widgets, in the order shown, with the cell that showed each."""

    def __init__(self, limit: int = MAX_LIVE) -> None:
        self.limit = limit
        self.cell: str | None = None  # the cell running now, if the front end said
        self._shown: dict[int, tuple[str | None, Closable]] = {}

    def cell_started(self, cell_id: str | None, deleted: list[str] | tuple[str, ...] = ()) -> None:
        """A cell starts running: close what it showed before, and what deleted cells did."""
        self.cell = cell_id if isinstance(cell_id, str) and cell_id else None
        gone = {cell for cell in deleted if isinstance(cell, str)}
        if self.cell is not None:
            gone.add(self.cell)
        for key, (cell, widget) in list(self._shown.items()):
            if cell is not None and cell in gone:
                self._shown.pop(key, None)
                widget.close()

    def shown(self, widget: Closable) -> None:
        """A widget was displayed by the cell running now."""
        key = id(widget)
        self._shown.pop(key, None)
        self._shown[key] = (self.cell, widget)
        while len(self._shown) > self.limit:
            oldest = next(iter(self._shown))
            _cell, old = self._shown.pop(oldest)
            old.close()

    def forget(self, widget: Closable) -> None:
        """A widget was closed (by the kernel or by its last view going away)."""
        self._shown.pop(id(widget), None)

    def __len__(self) -> int:
        return len(self._shown)


on_screen = OnScreen()


def execution_cell(shell: Any, info: Any = None) -> tuple[str | None, list[str]]:
    """Give the id of the cell being run and the ids of deleted cells, as the front end
    sent them with the execute request (IPython's `info.cell_id`, or its metadata)."""
    header = getattr(shell, "parent_header", None) or {}
    metadata = header.get("metadata") if isinstance(header, dict) else None
    metadata = metadata if isinstance(metadata, dict) else {}
    cell_id = getattr(info, "cell_id", None) or metadata.get("cellId")
    deleted = metadata.get("deletedCells") or []
    return (
        cell_id if isinstance(cell_id, str) else None,
        [cell for cell in deleted if isinstance(cell, str)],
    )


def watch_cells(shell: Any) -> Callable[[Any], None]:
    """Tell `on_screen` when each cell starts (an IPython `pre_run_cell` callback)."""

    def pre_run_cell(info: Any = None) -> None:
        cell_id, deleted = execution_cell(shell, info)
        on_screen.cell_started(cell_id, deleted)

    shell.events.register("pre_run_cell", pre_run_cell)
    return pre_run_cell
