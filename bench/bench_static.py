"""The static pictures: milliseconds per PNG for the paper's programs (E1-E10), as a `%%logo`
cell's output draws them (640x480, the page at its last tick), and seconds per 60-frame
animation at 640x480 (GIF, animated WebP, APNG) for the longer ones.

    python bench/bench_static.py [--repeats N]

Each program runs once (untimed) for the ticks its docs give; each time is the best of
`--repeats` renders (the machine may be busy with something else). The bars: a PNG in
**20 ms or less**, a 60-frame GIF in **1 s or less**.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable
from pathlib import Path

from mwturtle import Project
from mwturtle.recording import Recording
from mwturtle.views.animation import render_animation
from mwturtle.views.png import render_png

EXAMPLES = Path(__file__).parents[1] / "examples"
PROGRAMS = [  # example, ticks (those of docs/examples.md and the programs' own comments)
    ("e1_circle", 360),
    ("e2_spiral", 1440),
    ("e3_cycloid", 700),
    ("e4_oscillation", 460),
    ("e5_transfix", 360),
    ("e6_pursuit", 210),
    ("e7_projectiles", 360),
    ("e8_spring", 600),
    ("e9_planets_fixed", 700),
    ("e10_earth_view", 700),
]
ANIMATED = ["e2_spiral", "e3_cycloid", "e6_pursuit", "e10_earth_view"]
PNG_BAR_MS = 20.0
GIF_BAR_S = 1.0


def best_of(repeats: int, work: Callable[[], object]) -> tuple[float, float]:
    """Give the shortest of `repeats` timings of `work` in seconds: wall-clock time, and the
    process's CPU time (which other programs on a busy machine disturb less)."""
    walls, cpus = [], []
    for _ in range(repeats):
        wall, cpu = time.perf_counter(), time.process_time()
        work()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return min(walls), min(cpus)


def recording_of(example: str, ticks: int) -> Recording:
    """Give the recording of an example run for `ticks` ticks."""
    project = Project()
    project.run((EXAMPLES / f"{example}.logo").read_text(encoding="utf-8"), ticks=ticks)
    return project.page.recording


def main() -> int:
    """Print the table; gives 1 if a bar is missed."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=5)
    repeats = parser.parse_args().repeats
    missed = False
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"{'program':18} {'segments':>8} {'PNG ms':>7} {'CPU ms':>7}   (bar {PNG_BAR_MS:.0f} ms)")
    recordings = {}
    for example, ticks in PROGRAMS:
        recording = recordings[example] = recording_of(example, ticks)
        observer = recording.observer_at()
        wall, cpu = best_of(repeats, lambda r=recording, o=observer: render_png(r, None, o))
        missed |= wall * 1000 > PNG_BAR_MS
        segments = len(recording.visible_segments())
        print(f"{example:18} {segments:8} {wall * 1000:7.1f} {cpu * 1000:7.1f}")
    print()
    print(f"{'60 frames, 640x480':18} {'GIF s':>7} {'WebP s':>7} {'APNG s':>7}   (GIF bar 1 s)")
    print(f"{'':18} {'(wall; CPU in brackets)':>23}")
    for example in ANIMATED:
        recording = recordings[example]
        observer = recording.observer_at()
        row = []
        for kind in ("gif", "webp", "apng"):
            wall, cpu = best_of(
                max(1, repeats // 2),
                lambda r=recording, o=observer, k=kind: render_animation(
                    r, o, k, width=640, height=480, frames=60
                ),
            )
            row.append((wall, cpu))
        missed |= row[0][0] > GIF_BAR_S
        cells = " ".join(f"{wall:5.2f} ({cpu:4.2f})" for wall, cpu in row)
        print(f"{example:18} {cells}")
    return 1 if missed else 0


if __name__ == "__main__":
    raise SystemExit(main())
