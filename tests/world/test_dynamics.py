"""Dynamics: mass, velocity and the `field` procedure (E7-E10 in examples/), against
analytic results and independent plain-Python integrations.

The live turtles are read (float64). The plain-Python integrations below do the paper's
arithmetic in the same order as the Logo programs, so they agree to rounding; the
tolerance 1e-9 relative leaves room for a different order of the same sums.
"""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from mwturtle import LogoError, Project
from mwturtle.cli import main as cli_main
from mwturtle.views.png import render_png

EXAMPLES = Path(__file__).parents[2] / "examples"
Vector = tuple[float, float]


def load(name: str, *extra: str) -> Project:
    project = Project()
    project.run((EXAMPLES / name).read_text(encoding="utf-8"))
    for source in extra:
        project.run(source)
    return project


def track(project: Project, names: list[str], ticks: int) -> list[dict[str, Vector]]:
    """The positions of some turtles on their planes after each tick (index 0: before)."""
    turtles = project.page.turtles
    positions = [{name: turtles[name].pose.position for name in names}]
    for _ in range(ticks):
        project.world.run_ticks(1)
        positions.append({name: turtles[name].pose.position for name in names})
    return positions


def close(a: Vector, b: Vector, rel: float = 1e-9) -> bool:
    scale = max(1.0, *map(abs, b))
    return all(abs(p - q) <= rel * scale for p, q in zip(a, b, strict=True))


# --- E7: a constant field -------------------------------------------------------------------


def test_e7_two_turtles_follow_the_exact_discrete_parabola() -> None:
    project = load("e7_projectiles.logo")
    starts = {"red": ((-250.0, -150.0), (1.2, 1.8)), "blue": ((-250.0, -150.0), (2.0, 1.2))}
    for tick, where in enumerate(track(project, ["red", "blue"], 360)):
        for name, ((x0, y0), (vx0, vy0)) in starts.items():
            x, y = where[name]
            # v(t) = v0 - 0.01 t, and pos(t) = pos0 + v(1) + ... + v(t): semi-implicit Euler
            assert x == pytest.approx(x0 + vx0 * tick, abs=1e-9)
            assert y == pytest.approx(y0 + vy0 * tick - 0.01 * tick * (tick + 1) / 2, abs=1e-9)
    red = project.page.turtles["red"]
    assert red.velocity == pytest.approx((1.2, 1.8 - 0.01 * 360), abs=1e-12)
    assert red.pose.heading == 0.0  # the field moves turtles, it never turns them
    # the pens drew the parabolas: one segment a tick each
    assert len(project.page.recording.segments()) == 2 * 360


# --- E8: the spring pendulum ----------------------------------------------------------------


def spring_pendulum(position: Vector, velocity: Vector, ticks: int) -> list[Vector]:
    """E8 in plain Python: gravity [0 -0.1] plus a spring of length 100, coefficient 0.04,
    hung from [0 100]; semi-implicit Euler, one step a tick."""
    (x, y), (vx, vy) = position, velocity
    path = [(x, y)]
    for _ in range(ticks):
        sx, sy = 0 - x, 100 - y
        length = math.hypot(sx, sy)
        ux, uy = sx / length, sy / length
        pull = 0.04 * (length - 100)
        ax, ay = 0 + pull * ux, -0.1 + pull * uy
        vx, vy = vx + ax, vy + ay
        x, y = x + vx, y + vy
        path.append((x, y))
    return path


def test_e8_matches_an_independent_integration() -> None:
    project = load("e8_spring.logo")
    expected = spring_pendulum((120.0, 60.0), (0.0, 0.0), 2000)
    for tick, where in enumerate(track(project, ["bob", "pivot"], 2000)):
        assert close(where["bob"], expected[tick]), tick
        assert where["pivot"] == (0.0, 100.0)  # fixed: the field does not pull it


def spring_energy(project: Project) -> float:
    bob = project.page.turtles["bob"]
    (x, y), (vx, vy) = bob.pose.position, bob.velocity
    stretch = math.hypot(x - 0, y - 100) - 100
    return (vx * vx + vy * vy) / 2 + 0.1 * y + 0.04 / 2 * stretch * stretch


def energy_drift(integrator: str, ticks: int, substeps: int = 1) -> float:
    project = load("e8_spring.logo", f'setintegrator "{integrator} setsubsteps {substeps}')
    start = spring_energy(project)
    worst = 0.0
    for _ in range(ticks // 100):
        project.world.run_ticks(100)
        worst = max(worst, abs(spring_energy(project) - start))
    return worst


def test_verlet_keeps_the_spring_pendulums_energy_better_than_euler() -> None:
    euler, verlet = energy_drift("euler", 10_000), energy_drift("verlet", 10_000)
    # Both are symplectic, so neither drifts away; Euler's error is first order in the
    # step, Verlet's second order: about 1.7 against 0.14 (the energy is about 20).
    assert verlet < euler / 5
    assert euler < 3.0  # bounded, not growing: semi-implicit Euler is symplectic too


def harmonic(integrator: str, substeps: int, ticks: int = 100) -> float:
    """The error of an integrator on x'' = -0.01 x after `ticks` ticks (exact: cos)."""
    project = Project()
    project.run(f'to field\noutput list -0.01 * xcor 0\nend\nsetintegrator "{integrator}')
    project.run(f"setsubsteps {substeps} setpos [100 0]", ticks=ticks)
    return abs(project.page.turtles["t1"].pose.x - 100 * math.cos(0.1 * ticks))


def test_more_accurate_integrators_and_substeps_are_more_accurate() -> None:
    euler, euler_fine = harmonic("euler", 1), harmonic("euler", 10)
    verlet, rk4 = harmonic("verlet", 1), harmonic("rk4", 1)
    assert euler_fine < euler / 5
    assert verlet < euler / 5
    assert rk4 < 1e-3 < verlet
    assert harmonic("rk4", 4) < rk4 / 100  # fourth order: 4^4 = 256 times better


# --- E9: two planets ------------------------------------------------------------------------


def planets(ticks: int) -> list[dict[str, Vector]]:
    """E9 in plain Python: each pulled by the other with acceleration m / d^2."""
    bodies = {
        "sun": [(-50.0, 0.0), (0.0, -0.4714), 200.0],
        "earth": [(100.0, 0.0), (0.0, 0.9428), 100.0],
    }

    def gravity(who: str, whom: str) -> Vector:
        (x1, y1), (x2, y2) = bodies[who][0], bodies[whom][0]
        vector = (x1 - x2, y1 - y2)
        distance = math.hypot(*vector)
        direction = (vector[0] / distance, vector[1] / distance)
        acceleration = bodies[who][2] / (distance * distance)
        return (acceleration * direction[0], acceleration * direction[1])

    path = [{name: body[0] for name, body in bodies.items()}]
    for _ in range(ticks):
        pulls = {"sun": gravity("earth", "sun"), "earth": gravity("sun", "earth")}
        for name, body in bodies.items():
            (x, y), (vx, vy) = body[0], body[1]
            vx, vy = vx + pulls[name][0], vy + pulls[name][1]
            body[0], body[1] = (x + vx, y + vy), (vx, vy)
        path.append({name: body[0] for name, body in bodies.items()})
    return path


def test_e9_matches_an_independent_integration() -> None:
    project = load("e9_planets_fixed.logo")
    expected = planets(2000)
    for tick, where in enumerate(track(project, ["sun", "earth"], 2000)):
        assert close(where["sun"], expected[tick]["sun"]), tick
        assert close(where["earth"], expected[tick]["earth"]), tick


def test_e9_conserves_total_momentum_to_rounding() -> None:
    project = load("e9_planets_fixed.logo")
    turtles = project.page.turtles.values()

    def momentum() -> Vector:
        return (
            sum(t.mass * t.velocity[0] for t in turtles),
            sum(t.mass * t.velocity[1] for t in turtles),
        )

    # the start is chosen with zero total momentum: 100 * 0.9428 = 200 * 0.4714
    assert momentum() == pytest.approx((0.0, 0.0), abs=1e-12)
    for _ in range(3000):
        project.world.run_ticks(1)
        assert momentum() == pytest.approx((0.0, 0.0), abs=1e-11)


def test_e9_near_circular_orbit_closes_after_keplers_period() -> None:
    project = load("e9_planets_fixed.logo")
    separation = []
    for where in track(project, ["sun", "earth"], 666):
        (ex, ey), (sx, sy) = where["earth"], where["sun"]
        separation.append(math.hypot(ex - sx, ey - sy))
    # circular speed for r = 150, G M = 300 is sqrt(2) = 0.9428 + 0.4714 (to 4 digits)
    assert min(separation) > 149.0 and max(separation) < 151.0
    # Kepler: T = 2 pi sqrt(r^3 / (G M)) = 666.4 ticks; by then the earth is back
    earth = project.page.turtles["earth"].pose.position
    assert math.dist(earth, (100.0, 0.0)) < 1.0
    # and the centre of mass has not moved
    sun = project.page.turtles["sun"].pose.position
    assert (100 * earth[0] + 200 * sun[0], 100 * earth[1] + 200 * sun[1]) == pytest.approx(
        (0.0, 0.0), abs=1e-6
    )


def test_e9_as_printed_stops_at_the_typo_suggesting_the_colon() -> None:
    source = (EXAMPLES / "e9_planets.logo").read_text(encoding="utf-8")
    project = Project()
    project.run(source)
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=100)
    error = caught.value
    assert "not enough inputs to distance" in error.message
    assert error.hint == "did you mean :distance ?"
    # the line and column point into the paper's `(distance * distance)`
    line = source.splitlines()[error.line - 1]
    typo = line.index("(distance * distance)")
    assert typo < error.column - 1 < typo + len("(distance * distance)")
    assert error.procedure == "gravity"
    # the clock stopped cleanly at the first tick; nothing moved, the project goes on
    assert project.page.tick == 1
    assert project.page.turtles["earth"].pose.position == (100.0, 0.0)
    definitions = source[: source.index("newturtle")]
    project.run(definitions.replace("(distance * distance)", "(:distance * :distance)"), ticks=10)
    assert project.page.tick == 11


# --- E10: the earth's point of view ---------------------------------------------------------


def test_e10_the_earth_turns_in_parallel_and_moves_as_in_e9() -> None:
    project = load("e10_earth_view.logo")
    expected = load("e9_planets_fixed.logo")
    for _ in range(200):
        project.world.run_ticks(1)
        expected.world.run_ticks(1)
    earth = project.page.turtles["earth"]
    assert earth.pose.position == expected.page.turtles["earth"].pose.position
    assert earth.pose.heading == pytest.approx(3 * 200 % 360)
    assert project.page.observer is earth


def orange_pixels(png: bytes) -> np.ndarray:
    image = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    red, green, blue = image[..., 0], image[..., 1], image[..., 2]
    rows, columns = np.nonzero((red > 200) & (green > 90) & (green < 170) & (blue < 90))
    return np.hypot(columns - image.shape[1] / 2, rows - image.shape[0] / 2)


def test_e10_renders_from_the_earth_the_sun_circling_it(tmp_path: Path) -> None:
    picture = tmp_path / "e10.png"
    status = cli_main(
        ["run", str(EXAMPLES / "e10_earth_view.logo"), "--ticks", "700", "--png", str(picture),
         "--observer", "earth"]
    )
    assert status == 0
    radii = orange_pixels(picture.read_bytes())
    # the sun's trail, seen from the earth at the centre: a circle of radius about 150
    assert len(radii) > 500
    assert np.percentile(radii, 5) > 135 and np.percentile(radii, 95) < 165
    # from the page (the same run) the sun's orbit is the small circle of radius 50
    page_view = orange_pixels(render_png(load_run("e10_earth_view.logo", 700), observer=None))
    assert np.percentile(page_view, 95) < 65


def load_run(name: str, ticks: int) -> object:
    project = load(name)
    project.run("", ticks=ticks)
    return project.page.recording


# --- the semantics --------------------------------------------------------------------------


def test_without_a_field_turtles_drift_at_their_velocity_and_draw() -> None:
    project = Project()
    project.run("newturtle \"a pd setvelocity [1 -2] newturtle \"b", ticks=10)
    a, b = project.page.turtles["a"], project.page.turtles["b"]
    assert a.pose.position == (10.0, -20.0)
    assert b.pose.position == (0.0, 0.0)
    assert project.run('print ask "a [velocity] print ask "b [velocity]') == "1 -2\n0 0\n"
    assert len(project.page.recording.segments()) == 10


def test_accelerations_all_come_from_the_same_state() -> None:
    # Two equal turtles pulling each other: if the first moved before the second's pull was
    # computed, the pair would go lopsided at once.
    project = Project()
    project.run(
        "to field\noutput v-mul 0.001 v-diff ask other [pos] pos\nend\n"
        'to other\noutput ifelse who = "a ["b] ["a]\nend\n'
        'newturtle "a setpos [-100 0] setvelocity [0 1]\n'
        'newturtle "b setpos [100 0] setvelocity [0 -1]',
        ticks=50,
    )
    (ax, ay), (bx, by) = (project.page.turtles[n].pose.position for n in "ab")
    assert (ax, ay) == pytest.approx((-bx, -by), abs=1e-12)


def test_the_field_sees_who_mass_and_velocity_of_the_turtle_it_is_for() -> None:
    project = Project()
    project.run(
        'to field\nmake "seen lput (list who mass velocity) :seen\noutput [0 0]\nend\n'
        'make "seen []\nnewturtle "a setmass 2 setvelocity [1 0]\nnewturtle "b setmass 3',
        ticks=1,
    )
    assert project.run("show :seen") == "[[a 2 [1 0]] [b 3 [0 0]]]\n"
    assert project.run("show who") == "b\n"  # the current turtle is given back


def test_fixed_turtles_are_out_of_the_field_but_keep_their_velocity() -> None:
    project = Project()
    project.run(
        'to field\noutput [0 -1]\nend\nnewturtle "pivot setfixed "true\n'
        'newturtle "tractor setfixed "true setvelocity [2 0]\nnewturtle "ball',
        ticks=10,
    )
    turtles = project.page.turtles
    assert turtles["pivot"].pose.position == (0.0, 0.0)
    assert turtles["tractor"].pose.position == (20.0, 0.0)
    assert turtles["ball"].pose.position == (0.0, -55.0)
    assert project.run('print ask "pivot [fixed?] print ask "ball [fixed?]') == "true\nfalse\n"
    project.run('pivot, setfixed "false', ticks=1)
    assert turtles["pivot"].pose.position == (0.0, -1.0)


def test_velocity_is_on_the_turtles_own_plane() -> None:
    # A turtle stuck to a carrier that turns 90 degrees a tick: its velocity moves it on
    # the carrier's plane, which goes on carrying it (the carrier does not move it aside).
    project = Project()
    project.run(
        'newturtle "carrier\nnewturtle "rider setpos [10 0] stick_to "carrier\n'
        'rider, setvelocity [1 0]\ncarrier, forever [rt 90]',
        ticks=3,
    )
    rider = project.page.turtles["rider"]
    assert rider.pose.position == (13.0, 0.0)  # on its plane: 10 + 3 ticks of 1
    # the plane turned 270 degrees clockwise with the carrier: (13, 0) is now at (0, 13)
    assert rider.page_pose().position == pytest.approx((0.0, 13.0), abs=1e-12)
    assert project.run('print ask "rider [velocity]') == "1 0\n"


def test_a_turtles_own_processes_run_alongside_the_field() -> None:
    project = Project()
    project.run('to field\noutput [0 0]\nend\nnewturtle "a setvelocity [1 0] forever [fd 1]')
    project.run("", ticks=5)
    # each tick: the process goes 1 north, then the dynamics 1 east
    assert project.page.turtles["a"].pose.position == pytest.approx((5.0, 5.0))


# --- bad inputs -----------------------------------------------------------------------------

FIELDS = {
    "a word": ('output "up', "field output up for ball at tick 1"),
    "a list of one": ("output [1]", "field output [1] for ball at tick 1"),
    "a list of three": ("output [1 2 3]", "field output [1 2 3] for ball at tick 1"),
    "not numbers": ("output [a b]", "field output [a b] for ball at tick 1"),
    "a nested list": ("output [[1] 2]", "field output [[1] 2] for ball at tick 1"),
    "infinity": ("output list power 10 400 0", "field output [inf 0] for ball at tick 1"),
    "not a number": (
        "output list 0 (power 10 400) - (power 10 400)",
        "field output [0 nan] for ball at tick 1",
    ),
    "nothing": ("if 1 = 2 [output [0 0]]", "field didn't output for ball at tick 1"),
}


@pytest.mark.parametrize("case", list(FIELDS))
def test_a_bad_field_value_names_the_turtle_the_value_and_the_tick(case: str) -> None:
    body, start = FIELDS[case]
    project = Project()
    project.run(f'to field\n{body}\nend\nnewturtle "ball setvelocity [1 0] pd', ticks=0)
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=5)
    message = caught.value.message
    assert message.startswith(start), message
    assert message.endswith("it must output [ax ay], two finite numbers")
    assert caught.value.data["turtle"] == "ball" and caught.value.data["tick"] == 1
    # the clock stopped at once; the tick was recorded; the project goes on
    assert project.page.tick == 1
    assert project.page.turtles["ball"].pose.position == (0.0, 0.0)
    project.run("to field\noutput [0 0]\nend", ticks=2)
    assert project.page.turtles["ball"].pose.position == (2.0, 0.0)


def test_a_field_that_fails_later_keeps_what_was_done() -> None:
    project = Project()
    project.run(
        "to field\nif ticks > 3 [output [1]]\noutput [0 0]\nend\n"
        'newturtle "ball setvelocity [1 0] pd'
    )
    with pytest.raises(LogoError, match="at tick 4"):
        project.run("", ticks=10)
    assert project.page.tick == 4
    assert project.page.turtles["ball"].pose.position == (3.0, 0.0)
    recording = project.page.recording
    assert len(recording.segments()) == 3


def test_an_error_inside_field_says_where_and_for_whom() -> None:
    project = Project()
    project.run('to field\noutput list 1 / 0 0\nend\nnewturtle "ball')
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=3)
    error = caught.value
    assert error.message == "field failed for ball at tick 1: / doesn't like 0 as input"
    assert (error.line, error.column, error.procedure) == (2, 15, "field")
    assert error.cause.message == "/ doesn't like 0 as input"


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("to field :x\noutput [0 0]\nend", "field must take no inputs"),
        ("to field\nwait 1\noutput [0 0]\nend", "field failed for t1 at tick 1: wait can't"),
    ],
)
def test_fields_that_cannot_work(source: str, message: str) -> None:
    project = Project()
    project.run(source + "\nnewturtle \"t1")
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=1)
    assert caught.value.message.startswith(message)


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("setmass 0", "setmass doesn't like 0: a mass must be more than 0"),
        ("setmass -2", "setmass doesn't like -2: a mass must be more than 0"),
        ('setmass "heavy', "setmass doesn't like heavy as input"),
        ("setvelocity [1]", "setvelocity doesn't like [1] as input"),
        ("setvelocity [1 a]", "setvelocity doesn't like a as input"),
        ("setvelocity 3", "setvelocity doesn't like 3 as input"),
        ('setfixed "maybe', "setfixed doesn't like maybe as input"),
        ('setintegrator "leapfrog', "setintegrator doesn't like leapfrog as input"),
        ("setsubsteps 0", "setsubsteps doesn't like 0 as input"),
        ("setsubsteps 2.5", "setsubsteps doesn't like 2.5 as input"),
    ],
)
def test_bad_dynamics_inputs(source: str, message: str) -> None:
    project = Project()
    with pytest.raises(LogoError) as caught:
        project.run(source)
    assert caught.value.message.startswith(message)
    assert project.run("print mass") == "1\n"


def test_the_dynamics_vocabulary_reads_back() -> None:
    project = Project()
    printed = project.run(
        "print mass print velocity print fixed? print integrator print substeps\n"
        'setmass 2.5 setvelocity [3 -4] setfixed "true setintegrator "rk4 setsubsteps 4\n'
        "print mass print velocity print fixed? print integrator print substeps"
    )
    assert printed == "1\n0 0\nfalse\neuler\n1\n2.5\n3 -4\ntrue\nrk4\n4\n"


def test_a_failing_field_in_a_trial_state_changes_nothing() -> None:
    # rk4 reads the field at trial states; a failure there must leave the turtle as it was.
    project = Project()
    project.run(
        'to field\nmake "calls :calls + 1\nif :calls = 3 [output "broken]\noutput [0 -1]\nend\n'
        'make "calls 0 setintegrator "rk4 newturtle "ball setvelocity [1 0]'
    )
    with pytest.raises(LogoError, match="field output broken"):
        project.run("", ticks=1)
    ball = project.page.turtles["ball"]
    assert (ball.pose.position, ball.velocity) == ((0.0, 0.0), (1.0, 0.0))



def test_a_failed_field_stops_the_dynamics_and_is_reported_once() -> None:
    project = Project()
    project.run(
        'to field\noutput list 1 / 0 0\nend\nnewturtle "ball setvelocity [1 0]\n'
        'make "n 0 forever [make "n :n + 1]'
    )
    with pytest.raises(LogoError, match="at tick 1"):
        project.run("", ticks=3)
    # later ticks: no error again, the processes go on, the dynamics stay stopped
    assert project.run("", ticks=3) == ""
    assert project.page.tick == 4
    assert project.run("print :n") == "4\n"
    assert project.page.turtles["ball"].pose.position == (0.0, 0.0)
    # a new field starts them again
    project.run("to field\noutput [0 0]\nend", ticks=2)
    assert project.page.turtles["ball"].pose.position == (2.0, 0.0)


# --- where an error of the dynamics step points (docs/decisions.md) ----------------------


@pytest.mark.parametrize(("field", "line", "message"), [
    # a bad value: at the one `output` of field
    ("to field\nmake \"a 1\noutput list :a \"x\nend", 3, "field output [1 x] for t at tick 1"),
    # a value so big the move leaves the reach: there too
    ("to field\nmake \"a 1\nop [1e308 0]\nend", 3, "the field would take t out of reach"),
    # no output, or several (which one ran is not known): at `to field`
    ("to field\nmake \"a 1\nend", 1, "field didn't output for t at tick 1"),
    ("to field\nif 1 > 2 [op [0 0]]\nop [a 0]\nend", 1, "field output [a 0] for t at tick 1"),
])
def test_an_error_of_the_field_points_at_where_it_outputs(
    field: str, line: int, message: str
) -> None:
    project = Project()
    with pytest.raises(LogoError) as caught:
        project.run(field + '\nnewturtle "t', ticks=2)
    error = caught.value
    assert message in error.message
    assert (error.line, error.procedure) == (line, "field")
    assert error.column is not None


def test_a_velocity_alone_out_of_reach_names_the_turtle_and_the_tick() -> None:
    project = Project()
    project.run('newturtle "t')
    project.run("setvelocity [1e38 0]")
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=3)
    error = caught.value
    # No instruction of that tick moved it: the error is placed in time, not in the text.
    assert (error.line, error.data["turtle"], error.data["tick"]) == (None, "t", 2)
    assert error.message.startswith("its velocity would take t out of reach at tick 2")
