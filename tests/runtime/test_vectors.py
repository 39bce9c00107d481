"""The vector library: the paper's v-sum v-diff v-unit v-magnitude v-mul, and v-dot,
v-rotate, v-heading. Angles are turtle angles: clockwise from north."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from mwturtle import LogoError, Project
from mwturtle.runtime.primitives.vectors import (
    v_diff,
    v_dot,
    v_heading,
    v_magnitude,
    v_mul,
    v_rotate,
    v_sum,
    v_unit,
)


@pytest.fixture
def project() -> Project:
    return Project()


@pytest.mark.parametrize(
    ("source", "printed"),
    [
        ("show v-sum [1 2] [3 4]", "[4 6]"),
        ("show (v-sum [1 2] [3 4] [5 6])", "[9 12]"),
        ("show v-sum [1 2 3] [1 1 1]", "[2 3 4]"),
        ("show v-diff [1 2] [3 5]", "[-2 -3]"),
        ("show v-mul 2 [1 -2]", "[2 -4]"),
        ("show v-mul [1 2] 0.5", "[0.5 1]"),
        ("show v-mul :k :v", "[3 6]"),
        ("show v-magnitude [3 4]", "5"),
        ("show v-magnitude [-3 -4]", "5"),
        ("show v-unit [3 4]", "[0.6 0.8]"),
        ("show v-unit [0 -2]", "[0 -1]"),
        ("show v-dot [1 2] [3 4]", "11"),
        ("show v-dot [1 0] [0 1]", "0"),
        ("show v-rotate [0 1] 90", "[1 0]"),
        ("show v-rotate [1 0] 90", "[0 -1]"),
        ("show v-rotate [0 1] -90", "[-1 0]"),
        ("show v-rotate [3 4] 360", "[3 4]"),
        ("show v-rotate [3 4] 180", "[-3 -4]"),
        ("show v-heading [0 1]", "0"),
        ("show v-heading [1 0]", "90"),
        ("show v-heading [0 -5]", "180"),
        ("show v-heading [-1 0]", "270"),
        ("show v-heading [0 0]", "0"),
        ("show v-sum \"1 \"2", None),
        ('show v-sum (list "1 "2) [3 4]', "[4 6]"),
    ],
)
def test_vector_primitives(project: Project, source: str, printed: str | None) -> None:
    project.run('make "k 3 make "v [1 2]')
    if printed is None:
        with pytest.raises(LogoError, match="doesn't like"):
            project.run(source)
    else:
        assert project.run(source) == printed + "\n"


def test_the_unit_of_the_zero_vector_is_a_clear_error(project: Project) -> None:
    with pytest.raises(LogoError) as caught:
        project.run("show v-unit [0 0]")
    assert caught.value.message == "v-unit can't make [0 0] a unit vector: it has no direction"
    assert (caught.value.line, caught.value.column) == (1, 6)


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("show v-sum [1 2] [1 2 3]", "v-sum wants vectors of one length, not 2 and 3"),
        ("show v-diff [1] [1 2]", "v-diff wants vectors of one length, not 1 and 2"),
        ("show v-dot [1 2] [1]", "v-dot wants vectors of one length, not 2 and 1"),
        ("show v-rotate [1 2 3] 90", "v-rotate doesn't like [1 2 3] as input"),
        ("show v-heading [1]", "v-heading doesn't like [1] as input"),
        ("show v-unit []", "v-unit doesn't like [] as input"),
        ('show v-magnitude "a', "v-magnitude doesn't like a as input"),
        ("show v-sum [1 a] [1 2]", "v-sum doesn't like a as input"),
        ("show v-mul [1] [2]", "v-mul doesn't like [1] as input"),
        ('show v-rotate [1 0] "x', "v-rotate doesn't like x as input"),
    ],
)
def test_bad_vectors_are_logo_errors(project: Project, source: str, message: str) -> None:
    with pytest.raises(LogoError) as caught:
        project.run(source)
    assert caught.value.message == message


def test_the_paper_spring_uses_the_library_as_printed(project: Project) -> None:
    # `v-mul :coeff * :delta :direction`: the infix product is v-mul's first input.
    project.run("make \"coeff 0.5 make \"delta 4 make \"direction [0.6 0.8]")
    assert project.run("show v-mul :coeff * :delta :direction") == "[1.2 1.6]\n"


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
plane = st.tuples(finite, finite)


@given(plane, plane)
def test_sum_and_difference_undo_each_other(a: tuple, b: tuple) -> None:
    back = v_diff(v_sum(a, b), b)
    assert back == pytest.approx(a, abs=1e-9 * (1 + max(map(abs, (*a, *b)))))


@given(plane, st.floats(min_value=-720, max_value=720, allow_nan=False))
def test_rotation_keeps_length_and_turns_the_heading(vector: tuple, degrees: float) -> None:
    turned = v_rotate(vector, degrees)
    length = v_magnitude(vector)
    assert v_magnitude(turned) == pytest.approx(length, rel=1e-12, abs=1e-9)
    if length > 1e-3:
        change = (v_heading(turned) - v_heading(vector) - degrees) % 360
        assert min(change, 360 - change) == pytest.approx(0, abs=1e-6)


@given(plane)
def test_unit_vectors_have_length_one_and_the_same_heading(vector: tuple) -> None:
    if v_magnitude(vector) < 1e-300:
        return  # zero has no direction; among subnormals a quotient loses its precision
    unit = v_unit(vector)
    assert v_magnitude(unit) == pytest.approx(1.0, rel=1e-12)
    assert v_dot(unit, vector) == pytest.approx(v_magnitude(vector), rel=1e-9)
    assert v_mul(v_magnitude(vector), unit) == pytest.approx(vector, rel=1e-9, abs=1e-9)


def test_headings_are_the_turtles() -> None:
    # A turtle at heading h going forward moves along (sin h, cos h).
    for heading in range(0, 360, 15):
        radians = math.radians(heading)
        assert v_heading((math.sin(radians), math.cos(radians))) == pytest.approx(heading)
