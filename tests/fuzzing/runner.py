"""Runs cases in forked worker processes, so that a crash or a hang is a verdict, not the
end of the run.

Each worker (forked from this process, the package already imported) judges a batch of
cases one after another, telling the parent each step as it begins. The parent watches
every worker: one that dies by a signal crashed on the case it was judging; one whose step
goes on `2 * seconds + grace` did not respond to the interrupt (the oracle sends SIGINT
after `seconds`, `2 * seconds` for a recomputation), a hang. Python's
faulthandler writes the worker's stack when it dies (SIGSEGV) or is asked to (SIGUSR1,
before a hung worker is killed): that stack says where in the package it happened. The
rest of the batch goes to a new worker.

A crash or hang is then run again alone; when it needs the cases before it, the shortest
run of them that still crashes is found by bisection. `minimize` shrinks a reproducer while
its signature stays the same.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import re
import resource
import signal
import tempfile
import time
import warnings
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path
from typing import Any

from .generators import Case, tokens_of
from .oracle import RUN_SECONDS, Verdict, judge

HANG_GRACE = 5.0  # seconds after the interrupt within which a program must stop
BATCH = 100  # cases per worker process (a fresh process bounds what leaks between cases)
MEMORY = 3 << 30  # address space of a worker: a runaway allocation is a MemoryError
_FORK = multiprocessing.get_context("fork")


@dataclass
class Result:
    """A case and its verdict; `context` the cases the same worker judged before it."""

    index: int
    case: Case
    verdict: Verdict
    context: tuple[int, ...] = ()


def _worker(conn: Connection, cases: Sequence[Case], indices: list[int], errors: str,
            seconds: float) -> None:
    """The worker process: judge the cases, telling the parent each step."""
    import faulthandler  # noqa: PLC0415 - only the worker installs it

    descriptor = os.open(errors, os.O_WRONLY | os.O_APPEND)
    os.dup2(descriptor, 2)
    faulthandler.enable(file=2, all_threads=False)
    faulthandler.register(signal.SIGUSR1, file=2, all_threads=False)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    warnings.simplefilter("ignore")
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    for index in indices:
        conn.send(("start", index))

        def stage(name: str, index: int = index) -> None:
            conn.send(("stage", index, name))

        try:
            verdict = judge(cases[index], stage, seconds)
        except Exception as failure:  # the fuzzer's own mistake: shown, not a crash
            verdict = Verdict("finding", f"the oracle failed: {type(failure).__name__}",
                              repr(failure))
        conn.send(("done", index, verdict))
    conn.send(("finished",))
    conn.close()
    os._exit(0)  # no atexit of the parent's (pytest's) in a forked child


def stack_origin(errors: Path) -> str:
    """The innermost frame of the package in the last stack faulthandler wrote."""
    text = errors.read_text(errors="replace") if errors.exists() else ""
    _, marker, stack = text.rpartition("(most recent call first):")
    if not marker:
        return "?"
    frames = re.findall(r'File "([^"]+)", line \d+ in (\S+)', stack)
    ours = [(path, name) for path, name in frames if "/mwturtle/" in path]
    if not ours:  # the innermost 100 frames are all generated code: a deep recursion
        inner = re.sub(r"<logo:\d+:", "<logo:", f"{frames[0][0]}:{frames[0][1]}") if frames else "?"
        return f"generated code {inner}, 100+ frames deep"
    path, name = ours[0]
    return f"{path.split('/mwturtle/')[-1]}:{name}"


@dataclass
class Lane:
    """One worker process at a time, judging a batch."""

    runner: Runner
    pending: list[int] = field(default_factory=list)
    process: Any = None
    conn: Connection | None = None
    current: int | None = None
    stage: str = ""
    since: float = 0.0
    ran: list[int] = field(default_factory=list)
    errors: Path | None = None

    @property
    def busy(self) -> bool:
        return self.process is not None

    def start(self, indices: list[int]) -> None:
        self.pending, self.current, self.ran = list(indices), None, []
        if not indices:
            self.process = self.conn = None
            return
        handle, name = tempfile.mkstemp(prefix="fuzz-worker-", suffix=".txt")
        os.close(handle)
        self.errors = Path(name)
        receive, send = _FORK.Pipe(duplex=False)
        self.process = _FORK.Process(
            target=_worker,
            args=(send, self.runner.cases, self.pending, name, self.runner.seconds),
        )
        self.process.start()
        send.close()
        self.conn, self.since = receive, time.monotonic()

    def receive(self) -> None:
        assert self.conn is not None
        try:
            message = self.conn.recv()
        except (EOFError, OSError):
            self.ended(self.stopped_worker())
            return
        if message[0] == "start":
            self.current, self.stage, self.since = message[1], "run", time.monotonic()
        elif message[0] == "stage":
            self.stage, self.since = message[2], time.monotonic()
        elif message[0] == "done":
            self.runner.record(message[1], message[2], tuple(self.ran))
            self.ran.append(message[1])
            self.current = None
        else:
            self.ended(self.stopped_worker())

    def check(self, now: float) -> None:
        """A step that goes on long after the interrupt is a hang."""
        limit = self.runner.seconds * 2 + self.runner.grace
        if self.current is None or now - self.since <= limit:
            return
        with contextlib.suppress(ProcessLookupError):
            os.kill(self.process.pid, signal.SIGUSR1)  # faulthandler writes the stack
        time.sleep(0.5)
        self.process.kill()
        self.process.join()
        verdict = Verdict("finding", f"hang in {self.stage} @ {self._origin()}",
                          f"no answer {self.runner.grace:.0f} s after the interrupt, "
                          f"in {self.stage}")
        self._fail_current(verdict)

    def stopped_worker(self) -> int:
        self.process.join(timeout=30)
        return self.process.exitcode if self.process.exitcode is not None else -999

    def ended(self, exitcode: int) -> None:
        if self.current is not None:
            name = signal.Signals(-exitcode).name if exitcode < 0 and -exitcode < 65 else exitcode
            verdict = Verdict("finding", f"crash ({name}) @ {self._origin()}",
                              f"the worker died (exit code {exitcode}) in {self.stage}")
            self._fail_current(verdict)
        else:
            self._next()

    def _origin(self) -> str:
        assert self.errors is not None
        return stack_origin(self.errors)

    def _fail_current(self, verdict: Verdict) -> None:
        assert self.current is not None
        self.runner.record(self.current, verdict, tuple(self.ran))
        rest = self.pending[self.pending.index(self.current) + 1 :]
        self._cleanup()
        self.start(rest) if rest else self._next()

    def _next(self) -> None:
        self._cleanup()
        self.start(self.runner.next_batch())

    def _cleanup(self) -> None:
        if self.conn is not None:
            self.conn.close()
        if self.process is not None:
            self.process.join()
        if self.errors is not None:
            self.errors.unlink(missing_ok=True)
        self.process = self.conn = self.errors = None


class Runner:
    """Judges cases in `workers` processes; `progress` is called with the results so far."""

    def __init__(self, cases: Sequence[Case], *, workers: int = 2,
                 seconds: float = RUN_SECONDS, grace: float = HANG_GRACE, batch: int = BATCH,
                 progress: Callable[[Result], None] | None = None) -> None:
        self.cases, self.seconds, self.grace, self.progress = cases, seconds, grace, progress
        self.results: dict[int, Result] = {}
        self.batches = deque(
            list(range(start, min(start + batch, len(cases))))
            for start in range(0, len(cases), batch)
        )
        self.lanes = [Lane(self) for _ in range(workers)]

    def next_batch(self) -> list[int]:
        return self.batches.popleft() if self.batches else []

    def record(self, index: int, verdict: Verdict, context: tuple[int, ...]) -> None:
        result = self.results[index] = Result(index, self.cases[index], verdict, context)
        if self.progress is not None:
            self.progress(result)

    def run(self) -> list[Result]:
        """Judges every case; on Ctrl-C, stops the workers and gives what was judged."""
        for lane in self.lanes:
            lane.start(self.next_batch())
        try:
            self._watch()
        except KeyboardInterrupt:
            self.batches.clear()
            for lane in self.lanes:
                if lane.busy:
                    lane.process.kill()
                    lane._cleanup()
        return [self.results[index] for index in sorted(self.results)]

    def _watch(self) -> None:
        while any(lane.busy for lane in self.lanes):
            busy = {lane.conn: lane for lane in self.lanes if lane.conn is not None}
            for conn in wait(list(busy), timeout=0.25):
                lane = busy[conn]  # type: ignore[index]
                if lane.conn is conn:
                    lane.receive()
            now = time.monotonic()
            for lane in self.lanes:
                if lane.busy:
                    lane.check(now)


def judge_alone(case: Case, seconds: float = RUN_SECONDS,
                before: Sequence[Case] = ()) -> Verdict:
    """The verdict of one case in a fresh worker (after `before`, in the same worker)."""
    results = Runner([*before, case], workers=1, seconds=seconds).run()
    return results[-1].verdict


def bisect_context(case: Case, context: Sequence[Case], signature: str,
                   seconds: float = RUN_SECONDS) -> int | None:
    """How many of the cases before it a crash needs (0: none), None if not even all."""
    if judge_alone(case, seconds).signature == signature:
        return 0
    if judge_alone(case, seconds, context).signature != signature:
        return None
    low, high = 1, len(context)  # the shortest tail of the context that still crashes
    while low < high:
        middle = (low + high) // 2
        if judge_alone(case, seconds, context[-middle:]).signature == signature:
            high = middle
        else:
            low = middle + 1
    return low


# --- minimizing ---------------------------------------------------------------------------


def _pieces(case: Case) -> tuple[list[Any], Callable[[list[Any]], Case]]:
    """The parts a case is minimized over, and how to put a case back together."""
    if case.family == "widget":
        from .widget_cases import dumps, loads  # noqa: PLC0415

        actions = loads(case.source)
        return actions[1:], lambda parts: case.with_source(dumps([actions[0], *parts]))
    tokens = tokens_of(case.source)
    return tokens, lambda parts: case.with_source(" ".join(parts).replace(" \n ", "\n"))


def minimize(case: Case, signature: str, *, budget: int = 80,
             seconds: float = RUN_SECONDS) -> Case:
    """Removes parts of a case (halves, then quarters... then single tokens: ddmin's
    complement steps) while it keeps giving the same signature, within `budget` runs."""
    if case.expected is not None:
        return case  # removing a part changes the output it must print: nothing to learn
    parts, build = _pieces(case)
    granularity = 2
    runs = 0
    while len(parts) >= 1 and runs < budget:
        size = max(1, len(parts) // granularity)
        shrunk = False
        for start in range(0, len(parts), size):
            candidate = parts[:start] + parts[start + size :]
            runs += 1
            if judge_alone(build(candidate), seconds).signature == signature:
                parts, shrunk = candidate, True
                granularity = max(granularity - 1, 2)
                break
            if runs >= budget:
                break
        if not shrunk:
            if size == 1:
                break
            granularity = min(len(parts), granularity * 2)
    return build(parts)
