"""Frames: the heading conventions, and the algebra of poses (hypothesis)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mwturtle.world.frames import (
    IDENTITY,
    Pose,
    compose,
    heading_difference,
    heading_of,
    headings_to_local,
    normalize_heading,
    points_to_local,
    points_to_parent,
    sin_cos,
)

coordinates = st.floats(-1e4, 1e4, allow_nan=False)
angles = st.floats(-1080, 1080, allow_nan=False)
poses = st.builds(Pose, coordinates, coordinates, angles)
points = st.tuples(coordinates, coordinates)

# Poses reach 1e4 and are composed three deep: rounding is a few ulps of 1e4 * 3.
TOLERANCE = 1e-7


def close_points(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return math.isclose(a[0], b[0], abs_tol=TOLERANCE) and math.isclose(
        a[1], b[1], abs_tol=TOLERANCE
    )


# --- conventions -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("heading", "expected"),
    [(0, (0.0, 10.0)), (90, (10.0, 0.0)), (180, (0.0, -10.0)), (270, (-10.0, 0.0))],
)
def test_forward_at_right_angles_is_exact(heading: float, expected: tuple[float, float]) -> None:
    assert Pose(heading=heading).forward(10).position == expected


def test_heading_90_points_to_plus_x_and_turns_are_clockwise() -> None:
    assert Pose().turned(90).direction == (1.0, 0.0)
    assert Pose().turned(-90).heading == 270.0
    assert Pose(heading=45).forward(math.sqrt(2)).isclose(Pose(1, 1, 45))


def test_local_axes_are_right_and_ahead() -> None:
    east = Pose(5, 5, 90)
    assert east.apply((0, 1)) == (6.0, 5.0)  # ahead is east
    assert east.apply((1, 0)) == (5.0, 4.0)  # right is south


@pytest.mark.parametrize(
    ("degrees", "expected"),
    [(360, 0.0), (-90, 270.0), (720.5, 0.5), (-1e-17, 0.0), (-0.0, 0.0), (359.5, 359.5)],
)
def test_normalize_heading(degrees: float, expected: float) -> None:
    result = normalize_heading(degrees)
    assert result == expected
    assert math.copysign(1.0, result) == 1.0


def test_headings_are_normalised_on_construction() -> None:
    assert Pose(heading=-45).heading == 315.0
    assert Pose(heading=1e-300 - 360).heading < 360.0


def test_heading_of_and_difference() -> None:
    assert heading_of(1, 0) == 90.0
    assert heading_of(0, -1) == 180.0
    assert heading_of(-1, 1) == 315.0
    assert heading_of(0, 0) == 0.0
    assert heading_difference(10, 350) == 20.0
    assert heading_difference(350, 10) == -20.0
    assert heading_difference(180, 0) == 180.0


@given(angles)
def test_sin_cos_matches_math(degrees: float) -> None:
    sine, cosine = sin_cos(degrees)
    assert math.isclose(sine, math.sin(math.radians(degrees)), abs_tol=1e-12)
    assert math.isclose(cosine, math.cos(math.radians(degrees)), abs_tol=1e-12)


# --- algebra -----------------------------------------------------------------------------


@given(poses, poses, poses)
def test_composition_is_associative(a: Pose, b: Pose, c: Pose) -> None:
    assert ((a @ b) @ c).isclose(a @ (b @ c), abs_tol=TOLERANCE)


@given(poses)
def test_inverse_undoes(pose: Pose) -> None:
    assert (pose @ pose.inverse()).isclose(IDENTITY, abs_tol=TOLERANCE)
    assert (pose.inverse() @ pose).isclose(IDENTITY, abs_tol=TOLERANCE)


@given(poses)
def test_identity_is_neutral(pose: Pose) -> None:
    assert (IDENTITY @ pose).isclose(pose, abs_tol=0)
    assert (pose @ IDENTITY).isclose(pose, abs_tol=TOLERANCE)


@given(poses, poses, points)
def test_apply_is_consistent_with_compose(a: Pose, b: Pose, point: tuple[float, float]) -> None:
    assert close_points(compose(a, b).apply(point), a.apply(b.apply(point)))
    assert close_points(a.apply_inverse(a.apply(point)), point)
    assert close_points(a.inverse().apply(point), a.apply_inverse(point))


@given(poses, poses)
def test_relative_to_round_trips(pose: Pose, frame: Pose) -> None:
    relative = pose.relative_to(frame)
    assert (frame @ relative).isclose(pose, abs_tol=TOLERANCE)
    assert relative.isclose(frame.inverse() @ pose, abs_tol=TOLERANCE)


@given(poses, poses, st.floats(-1e3, 1e3), angles)
def test_moves_on_a_plane_are_carried_rigidly(
    frame: Pose, pose: Pose, distance: float, degrees: float
) -> None:
    # Moving in a plane and then placing the plane gives what moving on the page would.
    assert (frame @ pose.forward(distance)).isclose((frame @ pose).forward(distance), TOLERANCE)
    assert (frame @ pose.turned(degrees)).isclose((frame @ pose).turned(degrees), TOLERANCE)


@given(poses, points)
def test_array_forms_match_the_scalar_ones(pose: Pose, point: tuple[float, float]) -> None:
    parent = points_to_parent(point[0], point[1], pose.x, pose.y, pose.heading)
    assert close_points((float(parent[0]), float(parent[1])), pose.apply(point))
    local = points_to_local(point[0], point[1], pose.x, pose.y, pose.heading)
    assert close_points((float(local[0]), float(local[1])), pose.apply_inverse(point))


def test_headings_to_local_stays_in_range() -> None:
    # 0 - 1e-14 is within rounding of 360: it must come back as 0, not 360.
    local = headings_to_local(np.array([10.0, 0.0, 0.0, 350.0]), [20.0, 1e-14, 1e-9, 350.0])
    assert np.all((local >= 0) & (local < 360))
    assert np.allclose(local, [350.0, 0.0, 360.0 - 1e-9, 0.0], rtol=0, atol=1e-12)


def test_poses_are_immutable() -> None:
    with pytest.raises(AttributeError):
        Pose().x = 3  # type: ignore[misc]
