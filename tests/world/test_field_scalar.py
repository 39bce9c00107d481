"""The field of a few bodies written as plain Python (world/fieldscalar.py): the same numbers
as the per-turtle path, bit for bit, the same recording, and the same errors; forms it does
not write keep the other paths.

Each comparison runs the same program twice, `vectorize` off (turtle by turtle) and on, and
checks that the scalar path was taken (or not): a test that could pass without it would
prove nothing.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from mwturtle import LogoError, Project
from mwturtle.world import fieldplan, fieldscalar
from tests.helpers import body_states as state

EXAMPLES = Path(__file__).parents[2] / "examples"


def example(name: str) -> str:
    return (EXAMPLES / name).read_text(encoding="utf-8")


def run(source: str, ticks: int, *, vectorize: bool) -> Project:
    project = Project()
    project.run(source)
    dynamics = project.page.dynamics
    assert dynamics is not None
    dynamics.vectorize = vectorize
    project.run("", ticks=ticks)
    return project


def scalar_evaluations(project: Project) -> int:
    dynamics = project.page.dynamics
    assert dynamics is not None
    return dynamics.vector_field.scalar_evaluations


def assert_same(source: str, ticks: int) -> Project:
    per_turtle = run(source, ticks, vectorize=False)
    scalar = run(source, ticks, vectorize=True)
    assert scalar_evaluations(per_turtle) == 0
    assert scalar_evaluations(scalar) > 0
    assert state(scalar) == state(per_turtle)  # bit for bit, not within a tolerance
    assert scalar.page.recording.to_bytes() == per_turtle.page.recording.to_bytes()
    return scalar


@pytest.mark.parametrize(
    ("name", "ticks"),
    [("e7_projectiles.logo", 100), ("e8_spring.logo", 300), ("e9_planets_fixed.logo", 700)],
)
def test_the_papers_fields_give_the_same_numbers_and_recording(name: str, ticks: int) -> None:
    assert_same(example(name), ticks)


@pytest.mark.parametrize(
    "setup", ['setintegrator "verlet', 'setintegrator "rk4', "setsubsteps 3"]
)
def test_integrators_and_substeps_give_the_same_numbers(setup: str) -> None:
    assert_same(example("e9_planets_fixed.logo") + "\n" + setup, 200)


THREE_BODIES = """
to field
  let [total [0 0]  me who]
  repeat count turtles [
    let [other item repcount turtles]
    if not :other = :me [make "total v-sum :total pull :other]
  ]
  output :total
end
to pull :other
  let [d v-diff ask :other [pos] pos]
  let [r2 (v-dot :d :d) + 25]
  output v-mul (ask :other [mass]) / (:r2 * sqrt :r2) :d
end
newturtle "a setpos [0 0] setmass 50 pd
newturtle "b setpos [80 0] setvelocity [0 0.7] setmass 1 pd
newturtle "c setpos [-60 10] setvelocity [0.1 -0.8] setmass 2 pu
"""


def test_loops_locals_and_a_turtle_fixed_give_the_same_numbers() -> None:
    assert_same(THREE_BODIES, 300)
    assert_same(THREE_BODIES + 'ask "a [setfixed "true]', 300)


def test_conditions_ifelse_values_and_comparisons_give_the_same_numbers() -> None:
    source = """
to field
  let [a [0 0]  x xcor]
  ifelse :x > 0 [make "a list -0.001 * :x 0] [make "a list 0 0.002]
  if who = "B [output [0.01 -0.01]]
  if who <> "a [output v-sum :a list 0 ifelse heading > 180 [0.001] [-0.001]]
  output v-mul -0.5 v-unit v-diff pos [1 1]
end
newturtle "a setpos [10 20] pd
newturtle "b setpos [-30 5] rt 200 pd
newturtle "c setpos [40 -40] pd
"""
    assert_same(source, 200)


def test_globals_are_read_as_the_per_turtle_path_reads_them() -> None:
    source = 'make "k 0.5\n' + example("e9_planets_fixed.logo").replace(
        "output v-mul :acceleration", "output v-mul :k * :acceleration"
    )
    assert_same(source, 200)


def test_the_written_python_keeps_locals_in_python_and_asks_by_name() -> None:
    project = Project()
    project.run(example("e9_planets_fixed.logo"))
    plan = fieldplan.plan_field(project.interpreter)
    assert plan is not None
    written = fieldscalar.scalar_field(project.interpreter, plan.procedures)
    assert written is not None
    assert "_turtles[v0]" in written.source  # ask :who [pos]: a read of that turtle
    assert "_V[" not in written.source  # no variable of the table: every local is Python's
    assert "_hypot(" in written.source  # v-magnitude of a plane vector, inline


@pytest.mark.parametrize(
    "form",
    [
        # A callee reading its caller's local (dynamic scope) is not written.
        ("to field\n  let [here pos]\n  output helper\nend\n"
         "to helper\n  output v-mul -0.001 :here\nend\n"),
        # `and` runs its inputs as lists in Logo: not a pure primitive.
        'to field\n  if and (xcor > 0) (ycor > 0) [output [0 0.01]]\n  output [0 0]\nend\n',
    ],
)
def test_forms_it_does_not_write_keep_the_other_paths(form: str) -> None:
    source = form + 'newturtle "a setpos [10 20] pd\nnewturtle "b setpos [-5 5] pd\n'
    per_turtle = run(source, 50, vectorize=False)
    other = run(source, 50, vectorize=True)
    assert scalar_evaluations(other) == 0
    assert state(other) == state(per_turtle)


def error_of(source: str, vectorize: bool) -> tuple[LogoError, int]:
    project = Project()
    project.run(source)
    project.page.dynamics.vectorize = vectorize  # type: ignore[union-attr]
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=400)
    return caught.value, scalar_evaluations(project)


@pytest.mark.parametrize(
    "fault",
    [
        'if who = "b [if xcor < -40 [output list 1 / (xcor - xcor) 0]]',  # division by zero
        'if ycor < -35 [output list sqrt ycor 0]',  # the square root of a negative number
        'if who = "c [if xcor > 41 [output [1 2 3]]]',  # a bad output
        'if who = "a [if ycor > 21 [output v-unit [0 0]]]',
        'if xcor > 42 [output ask "nobody [pos]]',  # no such turtle
        'if xcor > 43 [output nothing]',  # a procedure that does not output
    ],
)
def test_errors_name_the_same_turtle_tick_and_place(fault: str) -> None:
    source = f"""
to nothing
end
to field
  {fault}
  output v-mul 0.01 v-unit v-diff pos [0 0]
end
newturtle "a setpos [10 20] setvelocity [0.1 0.2] pd
newturtle "b setpos [-30 5] setvelocity [-0.1 -0.1] pd
newturtle "c setpos [40 -30] setvelocity [0.05 -0.1] pd
"""
    (expected, _), (found, evaluations) = error_of(source, False), error_of(source, True)
    assert evaluations > 0  # the scalar path ran until the tick that failed
    assert found.message == expected.message
    assert (found.line, found.column, found.procedure) == (
        expected.line, expected.column, expected.procedure
    )
    assert found.data["turtle"] == expected.data["turtle"]
    assert found.data["tick"] == expected.data["tick"]


def test_a_slider_read_in_the_field_takes_the_scalar_path() -> None:
    # `newslider "k` makes `k`, a procedure that outputs `slidervalue "k`: a reader of the
    # world no field can change within a step (laneops.READERS).
    source = 'newslider "k [0.5 1.5 1.2]\n' + example("e9_planets_fixed.logo").replace(
        "acceleration (ask :who [mass])", "acceleration k * (ask :who [mass])"
    )
    assert "k * (ask" in source
    scalar = assert_same(source, 300)
    plain = run(example("e9_planets_fixed.logo"), 300, vectorize=True)
    assert state(scalar) != state(plain)  # the slider's 1.2 is in the numbers


@pytest.mark.parametrize("spelling", ["repeat", "recursion"])
def test_a_few_bodies_of_the_n_body_field_take_the_scalar_path(spelling: str) -> None:
    import sys  # noqa: PLC0415 - the bench's programs, as test_field_vector takes them

    sys.path.insert(0, str(Path(__file__).parents[2] / "bench"))
    from bench_dynamics import NBODY, NBODY_RECURSIVE  # noqa: PLC0415

    source = NBODY if spelling == "repeat" else NBODY_RECURSIVE
    assert_same(source + "\nring 6", 40)
