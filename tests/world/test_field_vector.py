"""The field for every turtle at once (world/fieldplan.py): it agrees with the per-turtle
path, falls back to it silently where it cannot prove the field pure, and its errors are
the per-turtle path's. The moves of many free turtles as arrays (world/bulkmove.py) record
exactly what moving them one by one records.

Each comparison runs the same program twice, `vectorize` on and off, and checks the vector
path was taken (or not): a test that could pass without it would prove nothing.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from mwturtle import LogoError, Project
from mwturtle.world import bulkmove, fieldpath
from tests.helpers import body_states as state

EXAMPLES = Path(__file__).parents[2] / "examples"
sys.path.insert(0, str(Path(__file__).parents[2] / "bench"))
from bench_dynamics import NBODY, NBODY_RECURSIVE  # noqa: E402

REL = 1e-12


def run(source: str, ticks: int, *, vectorize: bool, setup: str = "") -> Project:
    project = Project()
    project.run(source)
    if setup:
        project.run(setup)
    dynamics = project.page.dynamics
    assert dynamics is not None
    dynamics.vectorize = vectorize
    dynamics.vector_field.few_lanes = 1  # E7-E9 have 1 or 2 bodies: take the path anyway
    dynamics.vector_field.scalar_below = 0  # and not the scalar path (test_field_scalar.py)
    project.run("", ticks=ticks)
    return project


def assert_agree(source: str, ticks: int, setup: str = "") -> Project:
    per_turtle = run(source, ticks, vectorize=False, setup=setup)
    vector = run(source, ticks, vectorize=True, setup=setup)
    assert per_turtle.page.dynamics.vector_field.evaluations == 0  # type: ignore[union-attr]
    assert vector.page.dynamics.vector_field.evaluations > 0  # type: ignore[union-attr]
    expected, found = state(per_turtle), state(vector)
    assert expected.keys() == found.keys()
    for name, values in expected.items():
        for p, q in zip(values, found[name], strict=True):
            assert abs(p - q) <= REL * max(1.0, abs(p)), (name, values, found[name])
    return vector


def example(name: str) -> str:
    return (EXAMPLES / name).read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("name", "ticks"),
    [("e7_projectiles.logo", 100), ("e8_spring.logo", 300), ("e9_planets_fixed.logo", 500)],
)
def test_the_papers_fields_agree_with_the_per_turtle_path(name: str, ticks: int) -> None:
    assert_agree(example(name), ticks)


@pytest.mark.parametrize("spelling", ["repeat", "recursion"])
@pytest.mark.parametrize("count", [5, 30])
def test_an_n_body_field_agrees_with_the_per_turtle_path(spelling: str, count: int) -> None:
    source = NBODY if spelling == "repeat" else NBODY_RECURSIVE
    assert_agree(source + f"\nring {count}", 15)


@pytest.mark.parametrize(
    "setup", ['setintegrator "verlet', 'setintegrator "rk4', "setsubsteps 3",
              'setintegrator "rk4 setsubsteps 2']
)
def test_integrators_and_substeps_agree_in_both_paths(setup: str) -> None:
    assert_agree(NBODY + "\nring 8", 6, setup=setup)


def test_fixed_turtles_stay_out_and_are_still_pulled_towards() -> None:
    assert_agree(NBODY + "\nring 8\nask \"p3 [setfixed \"true]\nask \"p5 [setfixed \"true]", 10)


def test_conditions_on_the_turtle_are_masks_and_locals_keep_their_value_elsewhere() -> None:
    source = """
to field
  let [a [0 0]  x xcor]
  ifelse :x > 0 [make "a list -0.01 * :x 0] [make "a list 0 0.02]
  if who = "p2 [output [0.5 0.5]]
  if and (ycor < 0) (:x < 0) [output v-mul 2 :a]
  output v-sum :a list 0 ifelse heading > 180 [0.001] [-0.001]
end
""" + NBODY[NBODY.index("to ring") :] + "\nring 12\nask \"p4 [rt 200]"
    assert_agree(source, 20)


def test_a_loop_that_carries_more_than_a_sum_runs_iteration_by_iteration() -> None:
    # :last depends on the iteration before: not a sum, so not run as pairs, still right.
    source = """
to field
  let [last 0  total 0]
  repeat count turtles [
    if (item repcount turtles) = who [make "last repcount]
    make "total :total + :last
  ]
  output list :total / 1000 0
end
""" + NBODY[NBODY.index("to ring") :] + "\nring 6"
    assert_agree(source, 5)


@pytest.mark.parametrize(
    "impure",
    ['print who', 'make "seen who', "make \"r random 10", "fd 1", "setpos pos"],
)
def test_a_field_with_side_effects_takes_the_per_turtle_path(impure: str) -> None:
    source = NBODY.replace("  output :total\n", f"  {impure}\n  output :total\n")
    assert source != NBODY
    printed: list[list[str]] = []
    results = []
    for vectorize in (False, True):
        project = Project(seed=5)
        lines: list[str] = []
        project.interpreter.on_output = lines.append
        project.run(source + "\nring 6")
        project.page.dynamics.vectorize = vectorize  # type: ignore[union-attr]
        project.run("", ticks=3)
        assert project.page.dynamics.vector_field.evaluations == 0  # type: ignore[union-attr]
        printed.append(lines)
        results.append(state(project))
    assert results[0] == results[1]
    assert printed[0] == printed[1]


def error_of(source: str, vectorize: bool) -> LogoError:
    project = Project()
    project.run(source)
    project.page.dynamics.vectorize = vectorize  # type: ignore[union-attr]
    project.page.dynamics.vector_field.scalar_below = 0  # type: ignore[union-attr]
    with pytest.raises(LogoError) as caught:
        project.run("", ticks=10)
    return caught.value


@pytest.mark.parametrize(
    "fault",
    [
        'if who = "p4 [output list 1 / (xcor - xcor) 0]',  # a division by zero
        'if ycor < 0 [output list sqrt ycor 0]',  # the square root of a negative number
        'if who = "p2 [output [1 2 3]]',  # a bad output
        'if who = "p5 [output v-unit [0 0]]',
    ],
)
def test_errors_name_the_same_turtle_and_tick_in_both_paths(fault: str) -> None:
    source = NBODY.replace("  output :total\n", f"  {fault}\n  output :total\n") + "\nring 6"
    expected, found = error_of(source, False), error_of(source, True)
    assert found.message == expected.message
    assert (found.line, found.column, found.procedure) == (
        expected.line, expected.column, expected.procedure
    )
    assert found.data["turtle"] == expected.data["turtle"]
    assert found.data["tick"] == expected.data["tick"]


def test_moving_many_free_turtles_at_once_records_what_one_by_one_records(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    source = NBODY + "\nring 40\nask \"p7 [pu]\nask \"p9 [setpensize 3 setc 15]"
    recordings = []
    for few in (bulkmove.FEW_TURTLES, 10**9):
        monkeypatch.setattr(bulkmove, "FEW_TURTLES", few)
        project = Project()
        project.run(source)
        project.run("", ticks=8)
        project.run('ask "p3 [fd 5]', ticks=4)  # a process's segment among the bulk ones
        recordings.append(project.page.recording.to_bytes())
    assert recordings[0] == recordings[1]


def test_globals_are_read_and_callees_see_their_callers_locals() -> None:
    # :strength is a global (read, never made); `towards-centre` reads `here`, a local of
    # field, as Logo's dynamic scope lets it.
    source = """
make "strength 0.001
to field
  let [here pos]
  output towards-centre
end
to towards-centre
  output v-mul (0 - :strength) * mass :here
end
""" + NBODY[NBODY.index("to ring") :] + "\nring 10"
    assert_agree(source, 10)


@pytest.mark.parametrize("spelling", ["repeat", "recursion"])
def test_lanes_in_one_chunk_or_many_give_the_same_bytes(
    spelling: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    # 70 bodies, two of them fixed: the chunk is 68 lanes wide (as many pairs as
    # CHUNK_PAIRS allow), or the 64 lanes at least with CHUNK_PAIRS small: 64 + 4.
    source = (NBODY if spelling == "repeat" else NBODY_RECURSIVE) + (
        "\nring 70\nask \"p3 [setfixed \"true]\nask \"p40 [setfixed \"true]"
    )
    recordings = []
    for pairs in (fieldpath.CHUNK_PAIRS, 1):
        monkeypatch.setattr(fieldpath, "CHUNK_PAIRS", pairs)
        project = run(source, 6, vectorize=True)
        assert project.page.dynamics.vector_field.evaluations == 6  # type: ignore[union-attr]
        recordings.append(project.page.recording.to_bytes())
    assert recordings[0] == recordings[1]
    assert_agree(source, 6)
