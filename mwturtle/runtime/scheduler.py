"""Processes and the deterministic round: `forever`, `launch`, `every`, `when`.

A page's clock advances one tick per round; in each round every live process runs, in
launch order, until it yields: at the end of each pass of a `forever` body, or at `wait`.
The same program therefore always makes the same moves.

A process body that cannot reach `wait` is a plain function, called once per tick. One that
can is a generator (compiled in generator mode) that yields the ticks it wants to sleep.
Variables are shallow-bound, so a process suspended inside a procedure takes its bindings
out of the shared table while others run (`variables.swap_out`), and puts them back when resumed.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from ..errors import LogoError
from ..language.values import Value
from .primitives import doesnt_like
from .primitives.logic import truth
from .primitives.math import number
from .variables import swap_in, swap_out

TICKS_PER_TENTH = 6  # 60 ticks per second of simulated time; `wait 1` is a tenth
# The latest process errors a page keeps (`forever [launch [fd "x]]` fails every tick): the
# older are counted, not kept. Each is printed when it happens.
KEPT_ERRORS = 100


def wait_ticks(tenths: Value) -> int:
    """Gives the ticks `wait n` sleeps: n tenths of a second at 60 ticks a second."""
    duration = number("wait", tenths)
    if not 0 <= duration < float("inf"):
        raise doesnt_like("wait", tenths)
    return round(duration * TICKS_PER_TENTH)


@dataclass(eq=False)
class Process:
    """One running process: its kind, the list it runs, and the turtle it belongs to."""

    kind: str  # "forever" | "launch" | "every" | "when"
    body: tuple
    owner: Any
    step_plain: Callable[[], Any] | None = None
    generator: Iterator[int] | None = None
    condition: tuple | None = None  # a `when` process's condition list
    wake_tick: int = 0
    generation: int = 0  # the interpreter's generation its plain body was compiled in
    alive: bool = True
    bindings: list[tuple[str, Any]] = field(default_factory=list)
    suspended_values: list[Any] = field(default_factory=list)


@dataclass
class ProcessError:
    """An error that stopped a process: which turtle's, at which tick, and the error."""

    owner_name: str
    tick: int
    error: LogoError

    def describe(self) -> str:
        """One line: the turtle, the tick, the error with its place."""
        return f"{self.owner_name} (tick {self.tick}): {self.error.describe()}"


class Scheduler:
    """The processes of one page, run one round per tick."""

    def __init__(self, runtime: Any) -> None:
        self.runtime = runtime
        self.processes: list[Process] = []
        self.errors: deque[ProcessError] = deque(maxlen=KEPT_ERRORS)  # the latest ones
        self.errors_dropped = 0  # older errors no longer in `errors`

    @property
    def alive(self) -> bool:
        """Whether any process is still running."""
        return any(process.alive for process in self.processes)

    def launch(
        self,
        kind: str,
        body: tuple,
        owner: Any,
        *,
        start_tick: int,
        period: int = 1,
        condition: tuple | None = None,
    ) -> Process:
        """Starts a process; it first runs in the next round at or after `start_tick`."""
        process = Process(kind=kind, body=body, owner=owner, wake_tick=start_tick)
        runtime = self.runtime
        waits = runtime.list_may_wait(body)
        if kind == "forever" and not waits:
            process.step_plain = runtime.compiled_commands(body)
            process.generation = runtime.generation
        elif kind == "when":
            assert condition is not None
            process.condition = condition
            process.generator = _when(runtime, condition, body)
        else:
            process.generator = _body_loop(runtime, kind, body, waits, period)
        self.processes.append(process)
        return process

    def run_round(self, tick: int) -> None:
        """Step (1) of a tick: every live process runs until it yields, in launch order."""
        for process in list(self.processes):
            if process.alive and process.wake_tick <= tick:
                self._run(process, tick)
        if any(not process.alive for process in self.processes):
            self.processes = [process for process in self.processes if process.alive]

    def _run(self, process: Process, tick: int) -> None:
        runtime = self.runtime
        world = runtime.world
        previous_owner = world.current_owner()
        world.set_current_owner(process.owner)
        runtime.bindings = process.bindings
        if process.suspended_values:
            swap_in(runtime.variables, process.bindings, process.suspended_values)
            process.suspended_values = []
        runtime.in_process = True
        try:
            if process.step_plain is not None:
                if process.generation != runtime.generation:
                    # Procedures were defined since: compile the body again (new arities).
                    process.step_plain = runtime.compiled_commands(process.body)
                    process.generation = runtime.generation
                runtime.check_result(process.step_plain())
                process.wake_tick = tick + 1
            else:
                assert process.generator is not None
                process.wake_tick = tick + max(1, next(process.generator))
        except StopIteration:
            process.alive = False
        except BaseException as failure:
            process.alive = False
            process.bindings.clear()
            # Kept (in `errors`) without the frames of the failure: its place is in it already.
            error = runtime.as_logo_error(failure).with_traceback(None)
            error.__context__ = None
            if error.kind == "stopped":
                raise error from None
            if not getattr(error, "stop_signal", False):
                owner_name = getattr(process.owner, "name", "") or "page"
                report = ProcessError(owner_name, tick, error)
                if len(self.errors) == KEPT_ERRORS:
                    self.errors_dropped += 1
                self.errors.append(report)
                runtime.write(report.describe() + "\n")
        finally:
            runtime.in_process = False
            if process.alive:
                process.owner = world.current_owner()
            if process.bindings:
                process.suspended_values = swap_out(runtime.variables, process.bindings)
            runtime.bindings = runtime.main_bindings
            world.set_current_owner(previous_owner)

    def cancel(self, body: Value) -> int:
        """Stops the processes running this list (or, for `when`, with this condition)."""
        stopped = 0
        for process in self.processes:
            if process.alive and body in (process.body, process.condition):
                process.alive = False
                stopped += 1
        return stopped

    def stop_owned_by(self, owner: Any) -> None:
        """Stops the processes of one turtle (it is being removed)."""
        for process in self.processes:
            if process.owner is owner:
                process.alive = False

    def stop_all(self) -> None:
        """Stops every process."""
        for process in self.processes:
            process.alive = False
        self.processes.clear()


def _body_loop(runtime: Any, kind: str, body: tuple, waits: bool, period: int) -> Iterator[int]:
    """The generator of a launch/every/forever process: run the body, sleep, again. The
    body's code is looked up each time (a cached lookup), so redefinitions take effect."""
    while True:
        waited = False
        if waits:
            pass_through = runtime.compiled_generator(body)()
            try:
                sleep = next(pass_through)
                while True:
                    waited = True
                    yield sleep
                    sleep = next(pass_through)
            except StopIteration as finished:
                result = finished.value
        else:
            result = runtime.compiled_commands(body)()
        runtime.check_result(result)
        if kind == "launch":
            return
        # A forever pass that waited has yielded already: the next pass starts as it wakes,
        # so `forever [fd 10 wait 1]` moves every 6 ticks, not 7.
        if kind == "every" or not waited:
            yield period


def _when(runtime: Any, condition: tuple, body: tuple) -> Iterator[int]:
    """A `when` process: each tick test the condition; run the body each time it turns
    from false to true (so a lasting condition fires once, not every tick)."""
    was_true = False
    while True:
        value = runtime.compiled_list(condition)()
        try:
            now_true = truth(value, "when")
        except LogoError as error:
            # The test ran fine but gave no true/false: point at the condition list.
            line, column = runtime.list_position(condition)
            raise error.locate(line, column, None) from None
        if now_true and not was_true:
            runtime.check_result(runtime.compiled_commands(body)())
        was_true = now_true
        yield 1
