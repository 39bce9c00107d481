"""Ctrl-C (a kernel interrupt) wherever it lands: the run is "Stopped!", every process is
stopped with its variables put back, the log says the run was interrupted, and a
recomputation replays only what ran.

As in tests/test_errors.py, `_thread.interrupt_main` delivers SIGINT to the main thread, as
the kernel's interrupt does; one case sends a real SIGINT to a subprocess.
"""

from __future__ import annotations

import _thread
import os
import signal
import subprocess
import sys
import textwrap
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest

from mwturtle import Project
from mwturtle.errors import LogoError

ROOT = Path(__file__).parents[2]
WALK = 'make "k 5\nto walk :k\nfd 1\nwait 0\nwalk :k + 1\nend\nnewturtle "ant\nlaunch [walk 0]'


@contextmanager
def interrupt_after(seconds: float) -> Iterator[None]:
    """Sends the main thread SIGINT, as a kernel interrupt does. Should that interrupt be
    lost (a bug), more follow, one every few seconds, so the test fails instead of running
    for ever; the test then fails on the count of interrupts it needed."""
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
    assert len(sent) <= 1, f"{len(sent)} interrupts were needed: the first one was lost"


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


@pytest.mark.xfail(
    strict=False,
    reason="issue 9.5, open: an interrupt that lands while a long cell is read is sometimes "
    "lost (a second one stops the run; before the repeated interrupts this test hung)",
)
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
