"""Paper programs headless: ticks per second, recording bytes per tick, and E6 against the
same pursuit written in plain Python (one run, ratio printed).

    python bench/bench_world.py [--ticks N]

The plain-Python pursuit does what mwturtle does per tick and turtle: turn towards the
next turtle (a heading in degrees, from atan2), step forward along the heading (sin/cos),
and keep the trail segment and the pose of the tick, so both sides do the same work.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from mwturtle import Project

EXAMPLES = Path(__file__).parents[1] / "examples"


def mwturtle_rate(example: str, ticks: int) -> tuple[float, float]:
    """Ticks per second running the example for `ticks` ticks, and bytes a tick of the
    recording as it is sent to the browser (`to_bytes`)."""
    project = Project()
    project.run((EXAMPLES / example).read_text(encoding="utf-8"))
    start = time.perf_counter()
    project.run("", ticks=ticks)
    recording = project.page.recording  # reading it writes out what is buffered
    elapsed = time.perf_counter() - start
    return ticks / elapsed, len(recording.to_bytes()) / ticks


def plain_python_pursuit_rate(ticks: int) -> float:
    """Ticks per second of the E6 pursuit in plain Python."""
    corners = [(-100.0, -100.0), (-100.0, 100.0), (100.0, 100.0), (100.0, -100.0)]
    turtles = [[x, y, 0.0] for x, y in corners]
    trail: list[tuple] = []
    poses: list[tuple] = []
    start = time.perf_counter()
    for tick in range(1, ticks + 1):
        for index, turtle in enumerate(turtles):
            target = turtles[(index + 1) % 4]
            dx, dy = target[0] - turtle[0], target[1] - turtle[1]
            if dx or dy:
                turtle[2] = math.degrees(math.atan2(dx, dy)) % 360.0
            radians = math.radians(turtle[2])
            x0, y0 = turtle[0], turtle[1]
            turtle[0] += math.sin(radians)
            turtle[1] += math.cos(radians)
            trail.append((tick, index, x0, y0, turtle[0], turtle[1]))
        poses.extend((tick, index, *turtle) for index, turtle in enumerate(turtles))
    return ticks / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--ticks", type=int, default=5000)
    arguments = parser.parse_args()
    ticks = arguments.ticks
    print(f"{'program':<22}{'ticks/s':>12}{'bytes/tick':>12}")
    rates = {}
    for example in ("e1_circle.logo", "e3_cycloid.logo", "e4_oscillation.logo", "e6_pursuit.logo"):
        rate, size = mwturtle_rate(example, ticks)
        rates[example] = rate
        print(f"{example:<22}{rate:>12.0f}{size:>12.1f}")
    python_rate = plain_python_pursuit_rate(ticks)
    ratio = python_rate / rates["e6_pursuit.logo"]
    print(f"{'E6 in plain Python':<22}{python_rate:>12.0f}")
    print(f"E6: mwturtle takes {ratio:.1f}x the time of plain Python (bar: within 20x)")


if __name__ == "__main__":
    main()
