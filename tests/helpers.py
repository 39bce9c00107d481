"""Shared test helpers: golden-file loaders and a kernel of our own."""

from __future__ import annotations

import _thread
import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

FIXTURES = Path(__file__).parent / "fixtures"
ROOT = Path(__file__).resolve().parents[1]
KERNEL_REPLY_SECONDS = 120  # a bound on each reply, so a hung kernel fails instead of hanging


def golden_cases(name: str) -> list[tuple[str, list[str]]]:
    """Gives (source line, expected lines) pairs from a fixture file: a source line, its
    expected lines, a blank line; lines starting with # are comments."""
    cases: list[tuple[str, list[str]]] = []
    block: list[str] = []
    for raw in [*(FIXTURES / name).read_text(encoding="utf-8").splitlines(), ""]:
        if raw.startswith("#"):
            continue
        if raw.strip():
            block.append(raw)
        elif block:
            cases.append((block[0], block[1:]))
            block = []
    return cases


@contextmanager
def started_kernel() -> Iterator[tuple[Any, Any]]:
    """A fresh IPython kernel that imports this checkout's mwturtle: its manager and a
    ready client (needs the test extra's jupyter_client)."""
    import jupyter_client  # noqa: PLC0415 - only the kernel tests need it

    path = str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")
    environment = dict(os.environ, PYTHONPATH=path)
    environment.pop("VSCODE_PID", None)  # the kernel is no VS Code's
    manager = jupyter_client.KernelManager(kernel_name="python3")
    manager.start_kernel(env=environment)
    client = manager.client()
    client.start_channels()
    try:
        client.wait_for_ready(timeout=KERNEL_REPLY_SECONDS)
        yield manager, client
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


@contextmanager
def interrupt_after(seconds: float) -> Iterator[None]:
    """Interrupts the main thread after `seconds` as a kernel interrupt does: a SIGINT, to
    whatever handler is in place (the interpreter's while Logo runs, which holds it through
    the steps that must not be cut in two; raising KeyboardInterrupt from the alarm itself
    cut them, and left a process's input in the global table)."""

    def interrupt(_signum: int, _frame: object) -> None:
        _thread.interrupt_main()

    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def body_states(project: Any) -> dict[str, tuple[float, ...]]:
    """Each turtle's position and velocity by name: what the field tests compare between the
    paths a field can take (per turtle, scalar, vector, compiled kernel)."""
    return {
        name: (*turtle.pose.position, *turtle.velocity)
        for name, turtle in project.page.turtles.items()
    }
