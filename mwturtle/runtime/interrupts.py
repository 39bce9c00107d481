"""Ctrl-C (a kernel interrupt) while Logo runs, taken at points where nothing is half done.

Python raises `KeyboardInterrupt` between any two bytecodes. Most of the time that is fine:
the exception unwinds the Logo calls, and each puts back the variables it bound. But a few
pieces of bookkeeping must not be cut in two: swapping a suspended process's bindings in or
out of the variable table (an interrupt half-way left a process's locals as globals), and
putting back what a stopped process bound. While Logo runs (`Interrupts.watching`), SIGINT
goes to a handler that raises at once, except inside `held()`, where it waits for the end
of the section (generated code holds it by hand, counting `holding`, where a procedure puts
back what its inputs hid: language/compiler.py). The interpreter turns the interrupt into
the "Stopped!" error in one place (`Interpreter.guarded`). It is raised only inside the body
of a run (`run_body`): where a run begins or ends, in the `except` and `finally` around it,
it would escape the run, so it waits to the body's start, or is forgotten as the run ends.

The handler runs wherever Python is when the signal is taken, and that may be code the
garbage collector runs: a weakref callback, a `__del__`, the `finally` of a dropped
generator. Python swallows an exception raised there (it only reports it as "Exception
ignored"), so the interrupt would be lost and the run go on. While Logo runs, such a
swallowed interrupt is delivered again, to be raised where the run is.
"""

from __future__ import annotations

import _thread
import signal
import sys
import threading
from collections.abc import Callable
from types import FrameType
from typing import Any, TypeVar

# How long after Python swallowed an interrupt it is sent again (the garbage collector's
# code that swallowed it is over by then; if not, it is sent once more).
AGAIN_SECONDS = 0.002
T = TypeVar("T")


class Interrupts:
    """The SIGINT handler of a running interpreter, with sections that it must not cut."""

    def __init__(self) -> None:
        self.holding = 0
        self.pending = False
        self._watching = 0
        self._previous: Any = None
        self._previous_unraisable: Any = None
        self._in_hook = False
        self._starting = False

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

    def raise_pending(self) -> None:
        """Raises the interrupt that came during a section held by hand (generated code
        counts `holding` itself: entering a `with` is a call, where an interrupt lands)."""
        self.pending = False
        raise KeyboardInterrupt

    def run_body(self, function: Callable[[], T]) -> T:
        """Calls the body of a run: the interrupt is raised only where this call is on the
        stack. Anywhere else while Logo runs (where the run begins, or in the `except` and
        `finally` where it ends) it would escape the run's `try`: it waits there instead, and
        is raised here as the body begins, or forgotten as the run ends (the run is over)."""
        if self.take_pending():
            raise KeyboardInterrupt
        return function()

    def _handle(self, _signum: int, frame: FrameType | None) -> None:
        if self._in_hook:
            return  # it is being sent again already
        if not self._watching:
            # Put in, not yet counted: the run is starting, and is stopped as its body
            # begins. Otherwise the handler is being taken down as the run ends: it is over.
            self.pending = self.pending or self._starting
            return
        if self.holding or not _in_run_body(frame):
            self.pending = True
            return
        raise KeyboardInterrupt

    def _unraisable(self, unraisable: Any) -> None:
        """sys.unraisablehook while Logo runs: an interrupt Python swallowed is sent again.
        From another thread, a moment later: sent from here, Python would take it here, in
        the hook, and swallow it once more."""
        if self._watching and issubclass(unraisable.exc_type, KeyboardInterrupt):
            self._in_hook = True
            try:
                self._send_later()
            finally:
                self._in_hook = False
            return
        (self._previous_unraisable or sys.__unraisablehook__)(unraisable)

    def _send_later(self) -> None:
        again = threading.Timer(AGAIN_SECONDS, self._send_again)
        again.daemon = True
        again.start()

    def _send_again(self) -> None:
        if not self._watching:  # not once the run is over
            return
        if self._in_hook:  # the hook that asked is still running: taken there, it would be lost
            self._send_later()
            return
        _thread.interrupt_main()


class _Watching:
    """The outermost use puts the handler in and takes it out; nested ones only count.

    An interrupt can land in a nested use's `__exit__` (or just before it is called), inside
    the outer run's body, and skip its count: so the outermost use does not trust the count
    but ends the watching itself. Each step is ordered so that wherever an interrupt lands,
    the handler and the unraisable hook are either both in place or both as they were."""

    def __init__(self, interrupts: Interrupts) -> None:
        self.interrupts = interrupts
        self.outermost = False

    def __enter__(self) -> None:
        interrupts = self.interrupts
        if not interrupts._watching:
            self.outermost = True
            # A run starts clean, whatever an earlier one cut short.
            interrupts.holding, interrupts.pending = 0, False
            if threading.current_thread() is threading.main_thread():
                interrupts._previous_unraisable = sys.unraisablehook
                interrupts._starting = True
                previous = signal.signal(signal.SIGINT, interrupts._handle)
                # A handler set from C reads as None: Python's own is put back then.
                interrupts._previous = previous or signal.default_int_handler
                sys.unraisablehook = interrupts._unraisable
        interrupts._watching += 1
        interrupts._starting = False

    def __exit__(self, *_exc: object) -> None:
        interrupts = self.interrupts
        if not self.outermost:
            interrupts._watching -= 1
            return
        interrupts._watching = 0  # from here the handler lets an interrupt go: the run is over
        interrupts.holding, interrupts.pending = 0, False
        previous, interrupts._previous = interrupts._previous, None
        if previous is not None:
            sys.unraisablehook = interrupts._previous_unraisable
            interrupts._previous_unraisable = None
            signal.signal(signal.SIGINT, previous)  # last: a Ctrl-C after it is the caller's


class _Held:
    def __init__(self, interrupts: Interrupts) -> None:
        self.interrupts = interrupts

    def __enter__(self) -> None:
        self.interrupts.holding += 1

    def __exit__(self, *_exc: object) -> None:
        interrupts = self.interrupts
        interrupts.holding = max(0, interrupts.holding - 1)
        # Raised even over an error leaving the section: the interrupt must not be lost.
        # Not where a run ends, outside its body: there it would escape the run.
        if not interrupts.holding and interrupts.pending and _in_run_body(sys._getframe(1)):
            interrupts.pending = False
            raise KeyboardInterrupt


def _in_run_body(frame: FrameType | None) -> bool:
    """Whether `Interrupts.run_body` is on the stack from `frame` out (only an interrupt
    walks it: the cost is paid once a Ctrl-C)."""
    while frame is not None:
        if frame.f_code is _RUN_BODY:
            return True
        frame = frame.f_back
    return False


_RUN_BODY = Interrupts.run_body.__code__
