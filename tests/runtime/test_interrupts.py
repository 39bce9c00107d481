"""Ctrl-C (a kernel interrupt) wherever it lands: the run is "Stopped!", every process is
stopped with its variables put back, the log says the run was interrupted, and a
recomputation replays only what ran.

As in tests/test_errors.py, `_thread.interrupt_main` delivers SIGINT to the main thread, as
the kernel's interrupt does; one case sends a real SIGINT to a subprocess.
"""

from __future__ import annotations

import _thread
import dis
import os
import signal
import subprocess
import sys
import textwrap
import threading
import weakref
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from types import CodeType, FrameType
from typing import Any

import pytest

import mwturtle
from mwturtle import Project
from mwturtle.errors import LogoError
from mwturtle.recording import Recording
from mwturtle.runtime.interpreter import Interpreter

ROOT = Path(__file__).parents[2]
RUNTIME = str(Path(mwturtle.__file__).parent / "runtime")
WALK = 'make "k 5\nto walk :k\nfd 1\nwait 0\nwalk :k + 1\nend\nnewturtle "ant\nlaunch [walk 0]'


@contextmanager
def interrupt_after(seconds: float, *, lost: int = 0) -> Iterator[None]:
    """Sends the main thread SIGINT, as a kernel interrupt does. Should that interrupt be
    lost (a bug), more follow, one every few seconds, so the test fails instead of running
    for ever; the test then fails on the count of interrupts it needed (more than `lost`
    may be lost: a known defect's allowance, said where it is given)."""
    done = threading.Event()
    sent = []

    def interrupt() -> None:
        wait = seconds
        while not done.wait(wait):
            sent.append(1)
            _thread.interrupt_main()
            wait = 5.0

    thread = threading.Thread(target=interrupt, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
    assert len(sent) <= 1 + lost, f"{len(sent)} interrupts were needed: the first was lost"


@pytest.mark.parametrize("seconds", [0.3, 0.7, 1.1])
def test_an_interrupt_deep_in_a_waiting_recursion_leaks_no_local(seconds: float) -> None:
    project = Project()
    project.run(WALK, ticks=200)  # 200 levels deep: each tick swaps 200 bindings in and out
    with interrupt_after(seconds), pytest.raises(LogoError) as caught:
        project.run("", ticks=10**9)
    assert caught.value.kind == "stopped"
    entry = project.log[-1]
    assert (entry.interrupted, entry.failed_in) == (True, "ticks")
    assert project.run("print :k") == "5\n"
    assert not project.page.scheduler.alive  # stopped, as by the stop button
    assert entry.ticks_run > 0
    project.run("launch [walk 0]", ticks=3)
    assert project.run("print :k") == "5\n"


def test_the_recomputation_of_an_interrupted_run_stops_its_processes_too() -> None:
    project = Project()
    project.run(WALK)
    with interrupt_after(0.5), pytest.raises(LogoError):
        project.run("", ticks=10**9)
    ticks = project.page.tick
    project.recompute()
    assert project.page.tick == ticks
    assert not project.page.scheduler.alive
    assert project.run("print :k") == "5\n"


def test_an_interrupt_while_a_long_cell_is_read_is_logged_and_not_replayed() -> None:
    project = Project()
    project.run("newturtle \"ant")
    # Reading 5 000 lines takes seconds: the interrupt lands while the cell is read (if the
    # machine is fast, in its last line's endless loop: the log is the same).
    source = 'newturtle "ghost\n' + "fd 1 rt 1 print [a b c]\n" * 5000 + "repeat 1e12 [fd 0]"
    with interrupt_after(0.5), pytest.raises(LogoError) as caught:
        project.run(source)
    assert caught.value.kind == "stopped"
    entry = project.log[-1]
    assert (entry.interrupted, entry.failed_in) == (True, "source")
    project.recompute()
    assert sorted(project.page.turtles) == ["ant"]
    assert project.run("print 6 * 7") == "42\n"


def test_a_real_sigint_to_a_kernel_like_process_stops_the_run_cleanly() -> None:
    program = textwrap.dedent(f"""
        import sys
        from mwturtle import Project
        from mwturtle.errors import LogoError
        project = Project()
        project.run({WALK!r}, ticks=100)
        print("running", flush=True)
        try:
            project.run("", ticks=10**9)
        except LogoError as error:
            print(error.kind)
        print(project.log[-1].interrupted, project.page.scheduler.alive)
        print(project.run("print :k"), end="")
        print(project.run("print 6 * 7"), end="")
    """)
    environment = {**os.environ, "PYTHONPATH": str(ROOT)}
    child = subprocess.Popen(
        [sys.executable, "-c", program], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, env=environment,
    )
    assert child.stdout is not None
    assert child.stdout.readline() == "running\n"
    threading.Event().wait(0.5)  # let the clock run a while
    child.send_signal(signal.SIGINT)
    output, errors = child.communicate()
    assert child.returncode == 0, errors
    assert output == "stopped\nTrue False\n5\n42\n"


# --- an interrupt placed at a chosen point -----------------------------------------------
# Python takes a signal at a call or a backward jump. Tracing every instruction of the
# generated code and of the runtime (variables, trampoline, scheduler), the interrupt is
# delivered, through the interpreter's own handler, at the n-th such point of a run: each
# point in turn, so none depends on timing.

_LANDINGS: dict[CodeType, frozenset[int]] = {}
UNWINDING = ("variables.py", "trampoline.py", "scheduler.py")


def _landings(code: CodeType) -> frozenset[int]:
    if code not in _LANDINGS:
        _LANDINGS[code] = frozenset(
            instruction.offset for instruction in dis.get_instructions(code)
            if instruction.opname.startswith("CALL") or instruction.opname == "JUMP_BACKWARD"
        )
    return _LANDINGS[code]


def _traced(code: CodeType) -> bool:
    name = code.co_filename
    return name.startswith("<logo:") or (
        name.startswith(RUNTIME) and name.endswith(UNWINDING)
    )


def run_interrupted_at(
    project: Project, source: str, ticks: int, point: int,
    traced: Callable[[CodeType], bool] = _traced,
) -> tuple[str, int]:
    """Runs `source` with an interrupt at landing point `point` (counted from 0) of the code
    `traced` picks: gives how the run ended ("ok" when it has fewer points) and how many
    points it passed."""
    interrupts = project.interpreter.interrupts
    passed = 0

    def each_instruction(frame: FrameType, event: str, _arg: Any) -> Any:
        nonlocal passed
        # Only while the interpreter's handler is in place (as it is put in and taken out
        # too), as a real signal would find it.
        if (event == "opcode" and passed <= point
                and signal.getsignal(signal.SIGINT) == interrupts._handle
                and frame.f_lasti in _landings(frame.f_code)):
            passed += 1
            if passed == point + 1:
                interrupts._handle(signal.SIGINT, frame)  # raises, or waits if held
        return each_instruction

    def each_call(frame: FrameType, _event: str, _arg: Any) -> Any:
        if passed > point or not traced(frame.f_code):
            return None
        frame.f_trace_opcodes = True
        return each_instruction

    sys.settrace(each_call)
    try:
        project.run(source, ticks=ticks)
        ended = "ok"
    except LogoError as error:
        ended = error.kind
    except KeyboardInterrupt:
        ended = "escaped"  # out of the run: the defect
    finally:
        sys.settrace(None)
    return ended, passed


PLAIN = (
    'make "k 5\nto f :n :m\nlocal "z make "z :n\nif :n < 1 [output :m]\n'
    "output f :n - 1 one :m\nend\nto one :n\noutput :n + 1\nend"
)
WAITING = (
    'make "k 5\nto g :n\nif :n < 1 [stop]\ng :n - 1\nwait 1\nend\n'
    'to h :n\nfd 1\nwait 0\nh :n + 1\nend\nnewturtle "t'
)


@pytest.mark.parametrize(("definitions", "source", "ticks"), [
    (PLAIN, "print f 3 0", 0),  # plain procedures: inputs and a local, returning
    (WAITING, "launch [forever [g 2]] launch [h 0]", 5),  # in processes, suspended too
])
def test_an_interrupt_at_any_point_of_the_calls_leaves_no_local(
    definitions: str, source: str, ticks: int
) -> None:
    def ready() -> Project:
        project = Project()
        project.run(definitions)
        return project

    _, points = run_interrupted_at(ready(), source, ticks, 10**9)
    assert points > 40
    for point in range(points):
        project = ready()
        ended, _ = run_interrupted_at(project, source, ticks, point)
        entry = project.log[-1]
        assert (ended, entry.interrupted) == ("stopped", True), point
        for name in ("n", "m", "z"):
            assert project.run(f'print name? "{name}') == "false\n", (point, name)
        assert project.run("print :k") == "5\n"
        assert not project.page.scheduler.alive


def _where_runs_begin_and_end(code: CodeType) -> bool:
    name = code.co_filename
    return name.endswith(("interpreter.py", "interrupts.py", "project.py")) and (
        name.startswith(RUNTIME) or name.endswith("mwturtle/project.py")
    )


@pytest.mark.parametrize(("source", "ticks"), [
    ('newturtle "t launch [forever [fd 1]]', 2),  # a run that ends well
    ('newturtle "t launch [fd 1 wait 1 fd "x]', 3),  # an error in a process
    ('print 1 fd "x', 0),  # an error in the cell
])
def test_an_interrupt_where_a_run_begins_or_ends_never_escapes_it(source: str, ticks: int) -> None:
    # Found by the long fuzz run: an interrupt in the `except` or `finally` where a run ends
    # was raised there, out of the run's `try`, as a bare KeyboardInterrupt.
    _, points = run_interrupted_at(Project(), source, ticks, 10**9, _where_runs_begin_and_end)
    assert points > 50
    endings = set()
    handler, hook = signal.getsignal(signal.SIGINT), sys.unraisablehook
    for point in range(points):
        project = Project()
        ended, _ = run_interrupted_at(project, source, ticks, point, _where_runs_begin_and_end)
        endings.add(ended)
        # Found so: an interrupt in a nested run's `__exit__` skipped its count, and the
        # outer run left its handler in place, taking every later Ctrl-C for a dead run.
        assert (signal.getsignal(signal.SIGINT), sys.unraisablehook) == (handler, hook), point
        assert project.run("print 1 + 1") == "2\n", point
    assert "stopped" in endings  # the interrupt inside the body stops the run
    assert endings <= {"stopped", "ok", "doesnt_like"}


def test_an_interrupt_python_swallows_is_delivered_again() -> None:
    """Python drops an exception raised in code the garbage collector runs (here a weakref
    callback): the interrupt landing there is sent again, and stops the run."""
    project = Project()
    interrupts = project.interpreter.interrupts

    class Dying:
        pass

    def dies(_reference: Any) -> None:
        interrupts._handle(signal.SIGINT, sys._getframe())  # as if the signal were taken here

    def drop_one() -> None:
        dying = Dying()
        keep.append(weakref.ref(dying, dies))
        del dying  # its callback runs now, and the interrupt raised in it is swallowed

    keep: list[Any] = []
    with pytest.raises(LogoError) as caught:  # lost, the long loop would end and return
        project.interpreter.guarded(lambda: (drop_one(), [None for _ in range(10**7)]))
    assert caught.value.kind == "stopped"


def test_an_interrupt_while_a_recomputation_builds_its_fresh_project_is_stopped() -> None:
    """Outside any Logo code (the fresh interpreter being made), the interrupt is the same
    "Stopped!", and the project stays as it was."""
    project = Project()
    project.run(WALK, ticks=5)
    before = (project.page.tick, project.page.recording.to_bytes(), project.interpreter)

    def interrupt_in_init(frame: FrameType, event: str, _arg: Any) -> Any:
        if event == "call" and frame.f_code is Interpreter.__init__.__code__:
            sys.settrace(None)
            raise KeyboardInterrupt  # as if the signal were taken right here
        return None

    sys.settrace(interrupt_in_init)
    try:
        project.recompute()
        ended = "ran"
    except LogoError as error:
        ended = error.kind
    except KeyboardInterrupt:
        ended = "a raw KeyboardInterrupt"
    finally:
        sys.settrace(None)
    assert ended == "stopped"
    assert (project.page.tick, project.page.recording.to_bytes(), project.interpreter) == before
    assert project.run("print :k") == "5\n"


def test_an_interrupt_as_the_page_writes_out_its_rows_neither_loses_nor_repeats_them() -> None:
    """The signal arrives just as the bulk append returns, before the page forgets what it
    held (found by the long fuzz run): the rows are written once, and the recording reads."""
    project = Project()
    project.run(WALK, ticks=5)
    page = project.page
    interrupts = project.interpreter.interrupts

    def on_return(frame: FrameType, event: str, _arg: Any) -> Any:
        if event == "return":
            sys.settrace(None)
            interrupts._handle(signal.SIGINT, frame)  # as if the signal were taken here
        return on_return

    def at_the_append(frame: FrameType, event: str, _arg: Any) -> Any:
        if event == "call" and frame.f_code is Recording.add_tick_rows.__code__:
            return on_return
        return None

    sys.settrace(at_the_append)
    try:
        with pytest.raises(LogoError) as stopped:
            project.interpreter.guarded(page.flush)
    finally:
        sys.settrace(None)
    assert stopped.value.kind == "stopped"
    uninterrupted = Project()
    uninterrupted.run(WALK, ticks=5)
    assert page.recording.to_bytes(0) == uninterrupted.page.recording.to_bytes(0)
