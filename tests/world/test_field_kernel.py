"""The field's compiled kernel (world/fieldkernel.py): it agrees with the per-turtle path
to 1e-12 and with the vector path's recording byte for byte, falls back to the vector path
where Logo would stop (and the error is then the per-turtle path's), and is not written for
the forms it does not know.

Each run sets `kernel_pairs` to 0 so a few bodies take the kernel, and checks how many
evaluations it made: a test that could pass without the kernel would prove nothing. The
kernel needs numba (an optional dependency); without it these tests are skipped, and the
last one checks the vector path runs alone.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from mwturtle import LogoError, Project
from mwturtle.world import fieldkernel
from tests.helpers import body_states as state

EXAMPLES = Path(__file__).parents[2] / "examples"
sys.path.insert(0, str(Path(__file__).parents[2] / "bench"))
from bench_dynamics import NBODY, NBODY_RECURSIVE  # noqa: E402

REL = 1e-12
needs_numba = pytest.mark.skipif(not fieldkernel.available(), reason="numba is not installed")


def run(source: str, ticks: int, *, kernel: bool, vectorize: bool = True) -> Project:
    project = Project()
    project.run(source)
    dynamics = project.page.dynamics
    assert dynamics is not None
    dynamics.vectorize = vectorize
    field = dynamics.vector_field
    field.scalar_below = 0  # not the scalar path (test_field_scalar.py)
    field.kernel_pairs = 0 if kernel else float("inf")
    project.run("", ticks=ticks)
    return project


def kernel_evaluations(project: Project) -> int:
    assert project.page.dynamics is not None
    return project.page.dynamics.vector_field.kernel_evaluations


def assert_agree(source: str, ticks: int) -> Project:
    """The kernel's run against the per-turtle path (1e-12) and the vector path (bytes)."""
    per_turtle = run(source, ticks, kernel=False, vectorize=False)
    vector = run(source, ticks, kernel=False)
    compiled = run(source, ticks, kernel=True)
    assert kernel_evaluations(compiled) == ticks
    assert kernel_evaluations(vector) == 0
    expected, found = state(per_turtle), state(compiled)
    assert expected.keys() == found.keys()
    for name, values in expected.items():
        for p, q in zip(values, found[name], strict=True):
            assert abs(p - q) <= REL * max(1.0, abs(p)), (name, values, found[name])
    assert compiled.page.recording.to_bytes() == vector.page.recording.to_bytes()
    return compiled


@needs_numba
def test_the_n_body_field_agrees_with_both_other_paths() -> None:
    assert_agree(NBODY + "\nring 30", 12)


@needs_numba
def test_the_textbook_disc_agrees_with_both_other_paths() -> None:
    disc = (EXAMPLES / "nbody_disc.logo").read_text(encoding="utf-8")
    assert "disc 999 200 100" in disc
    assert_agree(disc.replace("disc 999 200 100", "disc 40 200 100"), 10)


@needs_numba
def test_pulls_that_cancel_agree_too() -> None:
    # A square of four equal bodies and one at its centre: the centre's pulls cancel to
    # about 0 (a sum of terms of opposite signs, where any change of order would show).
    source = NBODY + """
to square
  foreach [[100 0] [0 100] [-100 0] [0 -100] [0 0] [70.7 70.7] [-70.7 -70.7]] [
    newturtle word "q # setpos ? setmass 2 pd
  ]
end
square
"""
    compiled = assert_agree(source, 20)
    centre = compiled.page.turtles["q5"]
    assert abs(centre.pose.x) < 1e-9 and abs(centre.pose.y) < 1e-9


FAULTS = [
    # a division by zero
    "  if :me = item 4 turtles [output list 1 / (xcor - xcor) 0]\n",
    # a local bound to at least 25, then made 0: what was known of it no longer holds (and
    # 1 / (1 / 0) would be a finite 0 in IEEE arithmetic: only the test of the divisor
    # can tell)
    "  let [soft 25]\n  if :me = item 2 turtles [make \"soft 0]\n"
    "  output v-sum :total list 1 / (1 / :soft) 0\n",
    # the square root of a negative number
    "  if :me = item 5 turtles [output list sqrt (0 - 1 - (v-dot :here :here)) 0]\n",
]


@needs_numba
@pytest.mark.parametrize("fault", FAULTS)
def test_where_logo_would_stop_the_error_is_the_per_turtle_paths(fault: str) -> None:
    source = NBODY.replace("  output :total\n", fault + "  output :total\n") + "\nring 6"
    errors = []
    for kernel, vectorize in ((False, False), (True, True)):
        with pytest.raises(LogoError) as caught:
            run(source, 10, kernel=kernel, vectorize=vectorize)
        errors.append(caught.value)
    expected, found = errors
    assert found.message == expected.message
    assert (found.line, found.column, found.data["turtle"], found.data["tick"]) == (
        expected.line, expected.column, expected.data["turtle"], expected.data["tick"]
    )


@needs_numba
def test_a_tick_the_kernel_cannot_finish_takes_the_vector_path() -> None:
    # The kernel computes both branches of an `ifelse` value: the division by zero of the
    # branch no turtle takes stops it, and each tick is made by the vector path instead.
    source = NBODY.replace(
        "  output :total\n",
        "  output v-sum :total list (ifelse xcor > 1e6 [1 / (xcor - xcor)] [0.001]) 0\n",
    ) + "\nring 6"
    per_turtle = run(source, 5, kernel=False, vectorize=False)
    compiled = run(source, 5, kernel=True)
    assert kernel_evaluations(compiled) == 0
    assert compiled.page.dynamics is not None
    assert compiled.page.dynamics.vector_field.evaluations == 5
    for name, values in state(per_turtle).items():
        for p, q in zip(values, state(compiled)[name], strict=True):
            assert abs(p - q) <= REL * max(1.0, abs(p))


@needs_numba
@pytest.mark.parametrize(
    "source",
    [
        NBODY.replace("(v-dot :vector :vector) + 25", "(v-dot :vector :vector) + :soft")
        + '\nmake "soft 25',  # a global
        NBODY_RECURSIVE,  # a recursion
    ],
)
def test_forms_the_writer_does_not_know_keep_the_vector_path(source: str) -> None:
    project = Project()
    project.run(source + "\nring 6")
    dynamics = project.page.dynamics
    assert dynamics is not None
    runtime = dynamics.runtime
    plan = dynamics.vector_field.plan(runtime)
    assert plan is not None
    assert fieldkernel.kernel_of(runtime, plan.procedures) is None
    dynamics.vector_field.kernel_pairs = 0
    dynamics.vector_field.scalar_below = 0
    project.run("", ticks=3)
    assert dynamics.vector_field.kernel_evaluations == 0
    assert dynamics.vector_field.evaluations == 3


def test_without_numba_the_vector_path_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fieldkernel, "available", lambda: False)
    project = run(NBODY + "\nring 8", 3, kernel=True)
    assert kernel_evaluations(project) == 0
    assert project.page.dynamics is not None
    assert project.page.dynamics.vector_field.evaluations == 3
