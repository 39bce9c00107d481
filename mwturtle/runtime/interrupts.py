"""Ctrl-C (a kernel interrupt) while Logo runs, taken at points where nothing is half done.

Python raises `KeyboardInterrupt` between any two bytecodes. Most of the time that is fine:
the exception unwinds the Logo calls, and each puts back the variables it bound. But a few
pieces of bookkeeping must not be cut in two: swapping a suspended process's bindings in or
out of the variable table (an interrupt half-way left a process's locals as globals), and
putting back what a stopped process bound. While Logo runs (`Interrupts.watching`), SIGINT
goes to a handler that raises at once, except inside `held()`, where it waits for the end
of the section. The interpreter turns the interrupt into the "Stopped!" error in one place
(`Interpreter.guarded`).
"""

from __future__ import annotations

import signal
import threading
from types import FrameType, TracebackType
from typing import Any


class Interrupts:
    """The SIGINT handler of a running interpreter, with sections that it must not cut."""

    def __init__(self) -> None:
        self.holding = 0
        self.pending = False
        self._watching = 0
        self._previous: Any = None

    def watching(self) -> _Watching:
        """Installs the handler for as long as Logo runs (nested uses are one)."""
        return _Watching(self)

    def held(self) -> _Held:
        """A section an interrupt must not cut: it is raised as the section ends."""
        return _Held(self)

    def take_pending(self) -> bool:
        """Gives whether an interrupt came during a held section, and forgets it."""
        pending, self.pending = self.pending, False
        return pending

    def _handle(self, _signum: int, _frame: FrameType | None) -> None:
        if self.holding and self._watching:
            self.pending = True
            return
        raise KeyboardInterrupt


class _Watching:
    def __init__(self, interrupts: Interrupts) -> None:
        self.interrupts = interrupts

    def __enter__(self) -> None:
        interrupts = self.interrupts
        interrupts._watching += 1
        if interrupts._watching == 1:
            # A run starts clean, whatever an earlier one cut short.
            interrupts.holding, interrupts.pending = 0, False
            if threading.current_thread() is threading.main_thread():
                previous = signal.signal(signal.SIGINT, interrupts._handle)
                # A handler set from C reads as None: Python's own is put back then.
                interrupts._previous = previous or signal.default_int_handler

    def __exit__(self, *_exc: object) -> None:
        interrupts = self.interrupts
        interrupts._watching -= 1
        if interrupts._watching == 0:
            if interrupts._previous is not None:
                signal.signal(signal.SIGINT, interrupts._previous)
                interrupts._previous = None
            interrupts.holding, interrupts.pending = 0, False


class _Held:
    def __init__(self, interrupts: Interrupts) -> None:
        self.interrupts = interrupts

    def __enter__(self) -> None:
        self.interrupts.holding += 1

    def __exit__(
        self,
        kind: type[BaseException] | None,
        _error: BaseException | None,
        _traceback: TracebackType | None,
    ) -> None:
        interrupts = self.interrupts
        interrupts.holding = max(0, interrupts.holding - 1)
        if not interrupts.holding and kind is None and interrupts.take_pending():
            raise KeyboardInterrupt
