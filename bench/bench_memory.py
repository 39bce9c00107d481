"""Memory of a long live run: one hour of simulated time (216 000 ticks at 60 a second) run the
way the widget runs it, in short chunks, for E6 and for programs that make a new `run` list,
print or fail every tick. Prints the process's resident memory as the run goes, and what the
project holds at the end (recording, caches, source maps, process errors, log).

    python bench/bench_memory.py [--ticks N] [--chunk N] [--program NAME ...]

Not part of the test suite (it takes minutes); the bounds it shows are tested, without a
clock, in tests/runtime/test_bounds.py and tests/test_recording.py. The figures are in
docs/decisions.md.
"""

from __future__ import annotations

import argparse
import gc
import resource
import time
from pathlib import Path

from mwturtle import Project
from mwturtle.language.sourcemap import _SOURCE_MAPS

EXAMPLES = Path(__file__).parents[1] / "examples"
HOUR = 216_000  # ticks: an hour at 60 ticks a second
PROGRAMS = {
    "e6": (EXAMPLES / "e6_pursuit.logo").read_text(encoding="utf-8"),
    # A new list every tick, never the same twice: each is compiled once and dropped later.
    "run": 'newturtle "t pd make "k 0\n'
    'forever [make "k :k + 1 run (list "fd (remainder :k 7) "rt :k)]',
    # Prints and fails every tick, with a clean of many cleans.
    "noisy": 'newturtle "t pd forever [fd 1 rt 1 repeat 50 [clean] launch [fd "x] print ticks]',
}


def resident_mb() -> float:
    """The process's resident memory now, in MB (Linux)."""
    pages = int(Path("/proc/self/statm").read_text(encoding="ascii").split()[1])
    return pages * resource.getpagesize() / 1e6


def held(project: Project) -> dict[str, int]:
    """What the project holds that could grow: sizes of its caches and logs."""
    interpreter = project.interpreter
    gc.collect()
    return {
        "recording_bytes": project.page.recording.nbytes,
        "compiled_lists": len(interpreter._compiled_lists)
        + len(interpreter._compiled_commands)
        + len(interpreter._compiled_generators),
        "list_sources": len(interpreter.namespace["_list_sources"]),
        "source_maps": len(_SOURCE_MAPS),
        "process_errors": len(project.page.scheduler.errors),
        "errors_dropped": project.page.scheduler.errors_dropped,
        "log_entries": len(project.log),
    }


def live_run(name: str, ticks: int, chunk: int) -> None:
    project = Project()
    printed = [0]

    def count(text: str) -> None:  # output streams (as in the CLI and the magic)
        printed[0] += len(text)

    project.interpreter.on_output = count
    project.run(PROGRAMS[name])
    gc.collect()
    start_mb = resident_mb()
    peak_mb = start_mb
    began = time.perf_counter()
    samples = []
    for done in range(chunk, ticks + 1, chunk):
        project.run("", ticks=chunk)
        project.page.recording  # the widget reads it after every chunk  # noqa: B018
        if done % (ticks // 10) < chunk:
            gc.collect()
            now = resident_mb()
            peak_mb = max(peak_mb, now)
            samples.append(f"{now:.0f}")
    elapsed = time.perf_counter() - began
    print(
        f"{name}: {ticks} ticks in {elapsed:.0f} s; resident MB {start_mb:.0f} at the start, "
        f"by tenths {' '.join(samples)}; peak {peak_mb:.0f}; printed {printed[0]} characters"
    )
    print(f"  held at the end: {held(project)}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--ticks", type=int, default=HOUR)
    parser.add_argument("--chunk", type=int, default=600, help="ticks per live request")
    parser.add_argument("--program", nargs="*", default=list(PROGRAMS), choices=list(PROGRAMS))
    arguments = parser.parse_args()
    for name in arguments.program:
        live_run(name, arguments.ticks, arguments.chunk)


if __name__ == "__main__":
    main()
