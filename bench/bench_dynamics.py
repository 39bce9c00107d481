"""The dynamics in ticks per second: E9 (the paper's `gravity`/`field` in Logo) against the
same physics in plain Python, one run, ratio printed; then an N-body `field` in Logo (each
turtle pulled by all the others through `ask`) with 10 to 1 000 turtles, written two ways —
a `repeat` with `item` and a recursion over `turtles` — in the vector path (the field for
every turtle at once, docs/dynamics.md) and, for comparison, turtle by turtle.

    python bench/bench_dynamics.py [--ticks N] [--nbody-ticks N] [--repeats N] [--quick]

The plain-Python E9 does per tick what mwturtle does: for each planet, `field` calls
`gravity`, which builds the vector, its length, its direction and the acceleration with
small vector functions; then semi-implicit Euler moves both, keeping each trail segment and
each pose of the tick, as the page keeps them for its recording. Each rate is the best of
`--repeats` runs (the machine may be busy with something else). Last, the textbook's
1 000-body disc (`examples/nbody_disc.logo`, chapter 04) in ticks per second.
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from pathlib import Path

from mwturtle import Project
from mwturtle.world import fieldkernel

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


# The same field as a recursion over the list of turtles (a fold: `fieldfolds.py`).
NBODY_RECURSIVE = NBODY.replace(
    NBODY[NBODY.index("to field") : NBODY.index("to pull :other")],
    """to field
  output pulls turtles who pos
end

to pulls :others :me :here
  if empty? :others [output [0 0]]
  output v-sum (pull-from first :others :me :here) (pulls bf :others :me :here)
end

to pull-from :other :me :here
  if :other = :me [output [0 0]]
  output pull :other :here
end

""",
)


# The rate of each mwturtle run in this process's own processor time (the wall clock's rate
# is the one the targets speak of; on a shared machine this one says what the program costs).
PROCESSOR_RATES: list[float] = []


def mwturtle_rate(source: str, ticks: int, vectorize: bool = True, kernel: bool = True) -> float:
    """Ticks per second of a program's clock, recording written out included; with
    `vectorize` False, `field` is evaluated turtle by turtle (the path before the vector
    one, and the one any field that is not provably pure takes); with `kernel` False, never
    by the compiled kernel (`world/fieldkernel.py`: numba, for many bodies)."""
    project = Project()
    project.run(source)
    if project.page.dynamics is not None:
        project.page.dynamics.vectorize = vectorize
        if not kernel:
            project.page.dynamics.vector_field.kernel_pairs = float("inf")
    start, processor = time.perf_counter(), time.process_time()
    project.run("", ticks=ticks)
    _ = project.page.recording  # reading it writes out what the page holds
    PROCESSOR_RATES.append(ticks / max(1e-9, time.process_time() - processor))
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
    start, processor = time.perf_counter(), time.process_time()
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
    PROCESSOR_RATES.append(ticks / max(1e-9, time.process_time() - processor))
    return ticks / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--ticks", type=int, default=5000)
    parser.add_argument("--nbody-ticks", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="fewer ticks and repeats")
    arguments = parser.parse_args()
    if arguments.quick:
        arguments.ticks, arguments.nbody_ticks, arguments.repeats = 1000, 5, 1
    planets = (EXAMPLES / "e9_planets_fixed.logo").read_text(encoding="utf-8")

    def best(rate: Callable[..., float], *inputs: object) -> float:
        PROCESSOR_RATES.clear()
        return max(rate(*inputs) for _ in range(arguments.repeats))

    def cpu() -> str:
        return f"{max(PROCESSOR_RATES):>12.1f}" if PROCESSOR_RATES else ""

    print(f"{'E9 two planets':<40}{'ticks/s':>12}{'cpu':>12}")
    logo_rate = best(mwturtle_rate, planets, arguments.ticks)
    logo_cpu = max(PROCESSOR_RATES)
    print(f"{'  mwturtle (Logo field)':<40}{logo_rate:>12.0f}{cpu()}")
    turtle_rate = best(mwturtle_rate, planets, arguments.ticks, False)
    print(f"{'  mwturtle, turtle by turtle':<40}{turtle_rate:>12.0f}{cpu()}")
    python_rate = best(plain_python_planets_rate, arguments.ticks)
    python_cpu = max(PROCESSOR_RATES)
    print(f"{'  plain Python':<40}{python_rate:>12.0f}{cpu()}")
    for integrator in ("verlet", "rk4"):
        rate = best(mwturtle_rate, planets + f'\nsetintegrator "{integrator}', arguments.ticks)
        print(f"{'  mwturtle, ' + integrator:<40}{rate:>12.0f}{cpu()}")
    ratio, cpu_ratio = python_rate / logo_rate, python_cpu / logo_cpu
    print(
        f"E9: mwturtle takes {ratio:.1f}x the time of plain Python, {cpu_ratio:.1f}x its "
        "processor time (target: within 3x)"
    )

    if fieldkernel.available():
        # The kernel's compilation, once a process (and again for a new field): the first
        # tick of 1 000 bodies, against a later one.
        fieldkernel.clear_compiled()
        project = Project()
        project.run(NBODY + "\nring 1000")
        start, processor = time.perf_counter(), time.process_time()
        project.run("", ticks=1)
        print(
            f"\nfield kernel: the first tick of 1 000 bodies (numba compiles) took "
            f"{time.process_time() - processor:.2f} s of processor time, "
            f"{time.perf_counter() - start:.2f} s wall"
        )
    else:
        print("\nfield kernel: numba is not installed (pip install mwturtle[fast])")
    print(f"\n{'N-body field in Logo':<40}{'ticks/s':>12}{'cpu':>12}{'pulls/s':>14}{'target':>10}")
    targets = {(100, "repeat"): 300, (1000, "repeat"): 30, (1000, "recursion"): 10}
    rates = {}
    for count in (10, 100, 1000):
        ticks = max(10, arguments.nbody_ticks * 100 // count) if count > 100 else (
            arguments.nbody_ticks * 10
        )
        for spelling, source in (("repeat", NBODY), ("recursion", NBODY_RECURSIVE)):
            rate = best(mwturtle_rate, source + f"\nring {count}", ticks)
            rates[count, spelling] = rate
            target = targets.get((count, spelling))
            shown = f">= {target}" if target else ""
            label = f"  {count} turtles, {spelling}"
            pulls = rate * count * (count - 1)
            print(f"{label:<40}{rate:>12.1f}{cpu()}{pulls:>14.0f}{shown:>10}")
        if count > 100:
            rate = best(mwturtle_rate, NBODY + f"\nring {count}", ticks, True, False)
            label = f"  {count} turtles, repeat, numpy (no kernel)"
            print(f"{label:<40}{rate:>12.1f}{cpu()}{rate * count * (count - 1):>14.0f}")
        if count <= 100:
            rate = best(mwturtle_rate, NBODY + f"\nring {count}", arguments.nbody_ticks, False)
            label = f"  {count} turtles, repeat, turtle by turtle"
            print(f"{label:<40}{rate:>12.1f}{cpu()}{rate * count * (count - 1):>14.0f}")

    # The textbook's demonstration (chapter 04): a self-gravitating disc of 1 000 bodies.
    disc = (EXAMPLES / "nbody_disc.logo").read_text(encoding="utf-8")
    rate = best(mwturtle_rate, disc, max(10, arguments.nbody_ticks))
    print(f"\n{'examples/nbody_disc.logo, 1 000 bodies':<40}{rate:>12.1f}{cpu()}")


if __name__ == "__main__":
    main()
