"""UCBLogo as a differential oracle: run many Logo cases in one UCBLogo process.

Debian's UCBLogo is the wxWidgets build, so it needs a display (we give it one with
``xvfb-run``) and prints into its own window. We therefore make it write to a file:

* every case is opened with ``openappend``/``setwrite`` and closed again before the next one,
  so the file on disk always holds every finished case -- a watchdog reads it to see progress;
* the case's top-level lines run inside ``catch "error [...]``; its ``to ... end`` definitions
  are loaded before the catch (UCBLogo cannot define procedures inside a list);
* after the catch we write the error list (code, message, procedure, line) when there was one,
  then ``erall`` so the next case starts from a clean workspace, as a fresh ``Project()`` does;
* unique marker lines separate the cases.

An error that escapes ``catch "error`` (or a case that waits for input) leaves UCBLogo at its
interactive prompt, where it waits for ever; the watchdog kills it after ``case_timeout``
seconds without progress, marks that one case as hung and carries on with the rest in a new
process. Nothing is cached on disk: each batch uses a temporary directory that is removed.

`time_ucblogo` times a program inside one UCBLogo process, reading the clock through
``shell [date +%s%N]`` before and after the program; an empty program measured the same way in
the same process gives the overhead (the clock calls themselves), which is subtracted, so
neither start-up nor the X server is counted.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

MARK = "@@mwt-oracle-5c1e@@"
OUT_NAME = "mwtoracle.out"
ERR_VAR = "mwt.oracle.err"

INSTALL_HINT = (
    "UCBLogo is needed as the differential oracle: install it with "
    "`apt-get install -y ucblogo xvfb` (the tests need both `ucblogo` and `xvfb-run` on PATH)"
)


class UcblogoMissingError(RuntimeError):
    """`ucblogo` or `xvfb-run` is not on PATH."""


class UcblogoFailedError(RuntimeError):
    """UCBLogo did not produce the expected output file or markers."""


def missing_tools() -> list[str]:
    """The names of the tools the oracle needs that are not on PATH."""
    return [tool for tool in ("ucblogo", "xvfb-run") if shutil.which(tool) is None]


def require_ucblogo() -> None:
    """Raise `UcblogoMissingError` with an installation hint if the oracle cannot run."""
    missing = missing_tools()
    if missing:
        raise UcblogoMissingError(f"{', '.join(missing)} not found on PATH. {INSTALL_HINT}")


@dataclass(frozen=True)
class CaseResult:
    """What UCBLogo did with one case.

    `output` is everything print/show/type wrote (also when an error stopped the case part way).
    `error` is UCBLogo's message (``item 2 error``), `code` its number, `procedure` the
    procedure the error happened in (``item 3 error``, None at top level) and `line` the
    offending line as ``show`` writes it. `hung` says the watchdog had to kill UCBLogo.
    """

    output: str
    error: str | None = None
    code: int | None = None
    procedure: str | None = None
    line: str | None = None
    hung: bool = False

    def as_text(self) -> str:
        """The output, or ``ERROR: message`` when the case ended in an error."""
        if self.error is not None:
            return f"ERROR: {self.error}"
        return self.output


# --------------------------------------------------------------------------------------------
# Building the program file


def split_program(text: str) -> tuple[str, str]:
    """Split Logo source into (procedure definitions, top-level lines).

    A definition runs from a line whose first word is ``to`` to the next line that is just
    ``end`` (case-insensitive), as in a UCBLogo load file.
    """
    definitions: list[str] = []
    body: list[str] = []
    inside = False
    for line in text.splitlines():
        words = line.split()
        if not inside and words and words[0].lower() == "to":
            inside = True
        if inside:
            definitions.append(line)
            if [w.lower() for w in words] == ["end"]:
                inside = False
        else:
            body.append(line)
    if inside:
        raise ValueError("a `to` without a matching `end` cannot be loaded into UCBLogo")
    return "\n".join(definitions), "\n".join(body)


def check_brackets(body: str) -> None:
    """Raise ValueError if the top-level lines would not fit inside ``catch "error [ ... ]``."""
    depth = 0
    in_bars = False
    escaped = False
    for char in body:
        if escaped:
            escaped = False
        elif char == "\\":
            escaped = True
        elif char == "|":
            in_bars = not in_bars
        elif in_bars:
            continue
        elif char == "[":
            depth += 1
        elif char == "]":
            depth -= 1
            if depth < 0:
                break
    if depth != 0 or in_bars:
        raise ValueError(
            "the top-level lines of a case must have balanced brackets and bars, "
            f"since they run inside catch \"error [...]: {body!r}"
        )


def _marker(kind: str, index: int) -> str:
    return f"{MARK}{kind}:{index}{MARK}"


def _word(text: str) -> str:
    """A Logo quoted word for `text` (which holds no bar), e.g. a marker or a file name."""
    return f'"|{text}|'


def _case_source(index: int, case: str) -> str:
    definitions, body = split_program(case)
    check_brackets(body)
    out = _word(OUT_NAME)
    err = f":{ERR_VAR}"
    parts = [
        definitions,
        f"openappend {out}",
        f"setwrite {out}",
        f"print {_word(_marker('begin', index))}",
        'catch "error [',
        body,
        "]",
        f'make "{ERR_VAR} error',
        f"type {_word(_marker('end', index))}",
        f"if not empty? {err} [(print) print item 1 {err} print item 2 {err} "
        f"print item 3 {err} show item 4 {err}]",
        f"print {_word(_marker('done', index))}",
        "setwrite []",
        f"close {out}",
        "erall",
    ]
    return "\n".join(part for part in parts if part) + "\n"


# --------------------------------------------------------------------------------------------
# Running UCBLogo


def _start(program: Path, console: IO[bytes]) -> subprocess.Popen[bytes]:
    return subprocess.Popen(
        ["xvfb-run", "-a", "ucblogo", program.name],
        cwd=program.parent,
        stdin=subprocess.DEVNULL,
        stdout=console,  # a file, not a pipe: a full pipe would stall UCBLogo
        stderr=subprocess.STDOUT,
        start_new_session=True,  # its own process group: xvfb-run, Xvfb and ucblogo
    )


def _stop(proc: subprocess.Popen[bytes]) -> None:
    """End the process group this module started (by its id), then reap it."""
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGTERM)
            proc.wait(timeout=3)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def _read(path: Path) -> str:
    try:
        return path.read_bytes().decode("utf-8", errors="replace")
    except FileNotFoundError:
        return ""


def _run_file(
    directory: Path,
    source: str,
    done_marker: Callable[[str], int],
    case_timeout: float,
    total_timeout: float,
) -> tuple[str, bool, str]:
    """Run `source` in UCBLogo; return (file text, whether it was killed, UCBLogo's console).

    `done_marker(text)` counts finished cases in the file text; the watchdog kills UCBLogo
    when that count has not grown for `case_timeout` seconds or `total_timeout` has passed.
    """
    program = directory / "mwtoracle.lg"
    out = directory / OUT_NAME
    out.unlink(missing_ok=True)
    program.write_text(source + "bye\n", encoding="utf-8")
    console_path = directory / "console.txt"
    with console_path.open("wb") as console:
        proc = _start(program, console)
        started = last_progress = time.monotonic()
        done = 0
        killed = False
        while proc.poll() is None:
            time.sleep(0.02)
            now = time.monotonic()
            count = done_marker(_read(out))
            if count != done:
                done, last_progress = count, now
            if now - last_progress > case_timeout or now - started > total_timeout:
                _stop(proc)
                killed = True
                break
    return _read(out), killed, _read(console_path)


def _parse_case(index: int, chunk: str) -> CaseResult:
    begin = _marker("begin", index) + "\n"
    end = _marker("end", index)
    if not chunk.startswith(begin) or end not in chunk:
        raise UcblogoFailedError(f"case {index}: markers missing in UCBLogo output {chunk!r}")
    output, _, tail = chunk[len(begin) :].partition(end)
    if not tail.strip():
        return CaseResult(output=output)
    lines = tail.split("\n")
    # tail is "\n<code>\n<message>\n<procedure>\n<line>\n"
    code_text, message, procedure, line = [*lines[1:5], "", "", "", ""][:4]
    return CaseResult(
        output=output,
        error=message,
        code=int(code_text) if code_text.strip().lstrip("-").isdigit() else None,
        procedure=procedure or None,
        line=line,
    )


# No case of the suite is meant to hang (each test calls a hung case its own mistake), so the
# watchdog's wait costs nothing in a good run: it is long enough that a heavy case on a machine
# at load 16 (a deep list recursion took over 10 s so) is not taken for a hang.
CASE_TIMEOUT = 60.0


def run_ucblogo_results(
    cases: Sequence[str], *, case_timeout: float = CASE_TIMEOUT, total_timeout: float = 600.0
) -> list[CaseResult]:
    """Run every case in as few UCBLogo processes as possible; one `CaseResult` per case.

    A case is Logo source: ``to ... end`` definitions plus top-level lines. Each case sees a
    clean workspace. A case that makes UCBLogo hang or quit gets ``hung=True`` and an error
    text saying so; the cases after it run in a fresh process.
    """
    require_ucblogo()
    sources = [_case_source(i, case) for i, case in enumerate(cases)]
    results: dict[int, CaseResult] = {}
    done_re = re.compile(re.escape(MARK) + r"done:(\d+)" + re.escape(MARK))
    deadline = time.monotonic() + total_timeout
    with tempfile.TemporaryDirectory(prefix="mwt-ucblogo-") as tmp:
        directory = Path(tmp)
        start = 0
        while start < len(cases):
            source = "".join(sources[start:])
            text, killed, console = _run_file(
                directory,
                source,
                lambda t: len(done_re.findall(t)),
                case_timeout,
                max(1.0, deadline - time.monotonic()),
            )
            finished = [int(m) for m in done_re.findall(text)]
            for index in finished:
                begin = text.index(_marker("begin", index))
                stop = text.index(_marker("done", index))
                results[index] = _parse_case(index, text[begin:stop])
            next_start = start + len(finished)
            if next_start < len(cases):
                if not finished and not text and not killed:
                    raise UcblogoFailedError(
                        f"UCBLogo wrote nothing (did it start?); its console said:\n{console}"
                    )
                if time.monotonic() >= deadline:
                    raise UcblogoFailedError(f"UCBLogo batch exceeded {total_timeout} s")
                why = (
                    f"UCBLogo hung (no progress for {case_timeout} s): an error escaped "
                    "catch \"error, or the case waited for input"
                    if killed
                    else "UCBLogo quit during this case"
                )
                begin = _marker("begin", next_start) + "\n"
                output = text.partition(begin)[2] if begin in text else ""
                results[next_start] = CaseResult(output=output, error=why, hung=True)
                next_start += 1
            start = next_start
    return [results[i] for i in range(len(cases))]


def run_ucblogo(cases: Sequence[str], **options: float) -> list[str]:
    """Run the cases in one UCBLogo process: output text per case, or ``ERROR: message``."""
    return [result.as_text() for result in run_ucblogo_results(cases, **options)]


# --------------------------------------------------------------------------------------------
# Timing


@dataclass(frozen=True)
class Timing:
    """Best net time of a program in UCBLogo, the raw bests, and what the program wrote."""

    seconds: float
    best_raw: float
    overhead: float
    output: str


# Readings of UCBLogo's clocks, in nanoseconds: the wall clock, or the CPU time its threads
# have had (the kernel's schedstat; the shell's parent is UCBLogo).
CLOCKS = {
    "wall": "first first shell [date +%s%N]",
    "cpu": 'apply "sum map "first shell [cat /proc/$PPID/task/*/schedstat]',
}


def time_ucblogo(
    program: str, *, setup: str = "", repeats: int = 3, timeout: float = 600.0,
    clock: str = "wall",
) -> Timing:
    """Time `program` (definitions plus top-level lines) in one UCBLogo process.

    The definitions are loaded once, untimed, and the top-level lines of `setup` (say, a
    ``make`` of the input data) run once, untimed. The program's top-level lines run
    `repeats` times, each
    between two clock readings (``shell [date +%s%N]``); an empty program is timed the same
    way in the same process and its best time -- the clock overhead -- is subtracted from the
    program's best time. Start-up of UCBLogo and of the X server are never inside the clock.
    With `clock="cpu"` the readings are UCBLogo's CPU time (`CLOCKS`), which other work on a
    busy machine disturbs less.
    """
    require_ucblogo()
    definitions, body = split_program(program)
    check_brackets(body)
    setup_definitions, setup_body = split_program(setup)
    definitions = "\n".join(part for part in (setup_definitions, definitions, setup_body) if part)
    out = _word(OUT_NAME)

    def timed(tag: str, lines: str) -> str:
        return "\n".join(
            [
                f"openappend {out}",
                f"setwrite {out}",
                f"print {_word(MARK + 'begin:' + tag + MARK)}",
                f'make "mwt.oracle.t0 {CLOCKS[clock]}',
                'catch "error [',
                lines,
                "]",
                f'make "mwt.oracle.t1 {CLOCKS[clock]}',
                f'make "{ERR_VAR} error',
                f"type {_word(MARK + 'end:' + tag + MARK)}",
                'print :mwt.oracle.t0 print :mwt.oracle.t1',
                f"if not empty? :{ERR_VAR} [print item 2 :{ERR_VAR}]",
                f"print {_word(MARK + 'done' + MARK)}",
                "setwrite []",
                f"close {out}",
            ]
        ) + "\n"

    runs = [("empty", "")] * max(repeats, 3) + [("program", body)] * repeats
    source = definitions + "\n" + "".join(timed(tag, lines) for tag, lines in runs)
    with tempfile.TemporaryDirectory(prefix="mwt-ucblogo-") as tmp:
        text, killed, console = _run_file(
            Path(tmp), source, lambda t: t.count(MARK + "done" + MARK), timeout, timeout
        )
    if killed:
        raise UcblogoFailedError(f"UCBLogo timing run killed after {timeout} s")
    pattern = re.compile(
        re.escape(MARK) + r"begin:(\w+)" + re.escape(MARK) + r"\n(.*?)"
        + re.escape(MARK) + r"end:\w+" + re.escape(MARK) + r"(\d+)\n(\d+)\n(.*?)"
        + re.escape(MARK) + "done" + re.escape(MARK),
        re.DOTALL,
    )
    best: dict[str, float] = {}
    outputs: list[str] = []
    for tag, output, t0, t1, error in pattern.findall(text):
        if error.strip():
            raise UcblogoFailedError(f"UCBLogo error while timing: {error.strip()}")
        seconds = (int(t1) - int(t0)) / 1e9
        best[tag] = min(best.get(tag, seconds), seconds)
        if tag == "program":
            outputs.append(output)
    if "program" not in best or len(outputs) != repeats:
        raise UcblogoFailedError(f"UCBLogo timing output incomplete; console:\n{console}")
    if len(set(outputs)) != 1:
        raise UcblogoFailedError("the program wrote different output on different runs")
    overhead = best.get("empty", 0.0)
    return Timing(
        seconds=max(0.0, best["program"] - overhead),
        best_raw=best["program"],
        overhead=overhead,
        output=outputs[0],
    )
