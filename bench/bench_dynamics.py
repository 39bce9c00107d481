"""The dynamics in ticks per second: E9 (the paper's `gravity`/`field` in Logo) against the
same physics in plain Python, one run, ratio printed; then an N-body `field` in Logo (each
turtle pulled by all the others through `ask`) from 10 to 100 turtles.

    python bench/bench_dynamics.py [--ticks N] [--nbody-ticks N] [--repeats N]

The plain-Python E9 does per tick what mwturtle does: for each planet, `field` calls
`gravity`, which builds the vector, its length, its direction and the acceleration with
small vector functions; then semi-implicit Euler moves both, keeping each trail segment and
each pose of the tick, as the page keeps them for its recording. Each rate is the best of
`--repeats` runs (the machine may be busy with something else).
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from pathlib import Path

from mwturtle import Project

EXAMPLES = Path(__file__).parents[1] / "examples"

# Each turtle is pulled by every other, softened (+25 in d^2) so close passes stay finite.
NBODY = """
to field
  let [me who  here pos  total [0 0]  others turtles]
  repeat count :others [
    let [other item repcount :others]
    if not :other = :me [make "total v-sum :total pull :other :here]
  ]
  output :total
end

to pull :other :here
  let [vector v-diff ask :other [pos] :here
       d2 (v-dot :vector :vector) + 25]
  output v-mul (ask :other [mass]) / (:d2 * sqrt :d2) :vector
end

to ring :n
  repeat :n [
    newturtle word "p repcount
    setpos list 150 * cos repcount * 360 / :n 150 * sin repcount * 360 / :n
    setvelocity list -0.3 * sin repcount * 360 / :n 0.3 * cos repcount * 360 / :n
    setmass 0.5 pd
  ]
end
"""


def mwturtle_rate(source: str, ticks: int) -> float:
    """Ticks per second of a program's clock, recording written out included."""
    project = Project()
    project.run(source)
    start = time.perf_counter()
    project.run("", ticks=ticks)
    _ = project.page.recording  # reading it writes out what the page holds
    return ticks / (time.perf_counter() - start)


def plain_python_planets_rate(ticks: int) -> float:
    """Ticks per second of E9 in plain Python."""
    bodies = {
        "sun": {"pos": (-50.0, 0.0), "velocity": (0.0, -0.4714), "mass": 200.0},
        "earth": {"pos": (100.0, 0.0), "velocity": (0.0, 0.9428), "mass": 100.0},
    }

    def v_diff(a: tuple, b: tuple) -> tuple:
        return (a[0] - b[0], a[1] - b[1])

    def v_magnitude(a: tuple) -> float:
        return math.hypot(a[0], a[1])

    def v_unit(a: tuple) -> tuple:
        length = math.hypot(a[0], a[1])
        return (a[0] / length, a[1] / length)

    def v_mul(k: float, a: tuple) -> tuple:
        return (k * a[0], k * a[1])

    def gravity(who: str, whom: str) -> tuple:
        vector = v_diff(bodies[who]["pos"], bodies[whom]["pos"])
        distance = v_magnitude(vector)
        direction = v_unit(vector)
        acceleration = bodies[who]["mass"] / (distance * distance)
        return v_mul(acceleration, direction)

    def field(name: str) -> tuple:
        return gravity("sun", "earth") if name == "earth" else gravity("earth", "sun")

    trail: list[tuple] = []
    poses: list[tuple] = []
    start = time.perf_counter()
    for tick in range(1, ticks + 1):
        accelerations = [field(name) for name in bodies]
        for index, (body, (ax, ay)) in enumerate(zip(bodies.values(), accelerations, strict=True)):
            vx, vy = body["velocity"]
            vx, vy = vx + ax, vy + ay
            body["velocity"] = (vx, vy)
            x0, y0 = body["pos"]
            body["pos"] = (x0 + vx, y0 + vy)
            trail.append((tick, index, x0, y0, *body["pos"]))
        poses.extend((tick, i, *body["pos"], 0.0) for i, body in enumerate(bodies.values()))
    return ticks / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--ticks", type=int, default=5000)
    parser.add_argument("--nbody-ticks", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    arguments = parser.parse_args()
    planets = (EXAMPLES / "e9_planets_fixed.logo").read_text(encoding="utf-8")

    def best(rate: Callable[..., float], *inputs: object) -> float:
        return max(rate(*inputs) for _ in range(arguments.repeats))

    print(f"{'E9 two planets':<32}{'ticks/s':>12}")
    logo_rate = best(mwturtle_rate, planets, arguments.ticks)
    python_rate = best(plain_python_planets_rate, arguments.ticks)
    print(f"{'  mwturtle (Logo field)':<32}{logo_rate:>12.0f}")
    print(f"{'  plain Python':<32}{python_rate:>12.0f}")
    for integrator in ("verlet", "rk4"):
        rate = best(mwturtle_rate, planets + f'\nsetintegrator "{integrator}', arguments.ticks)
        print(f"{'  mwturtle, ' + integrator:<32}{rate:>12.0f}")
    ratio = python_rate / logo_rate
    print(f"E9: mwturtle takes {ratio:.1f}x the time of plain Python (bar: within 15x)")

    print(f"\n{'N-body field in Logo':<32}{'ticks/s':>12}{'pulls/s':>12}")
    rates = {}
    for count in (10, 20, 50, 100):
        rates[count] = best(mwturtle_rate, NBODY + f"\nring {count}", arguments.nbody_ticks)
        pulls = rates[count] * count * (count - 1)
        print(f"{f'  {count} turtles':<32}{rates[count]:>12.1f}{pulls:>12.0f}")
    slowdown = rates[10] / rates[100]
    print(f"10 -> 100 turtles: each tick takes {slowdown:.0f}x longer (N^2 pulls: 110x)")


if __name__ == "__main__":
    main()
