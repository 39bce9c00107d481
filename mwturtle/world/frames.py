"""Rigid frames of the plane: a turtle's pose, and a plane's placement on its parent.

Conventions (MicroWorlds/UCBLogo): the page origin is at the centre, y points up, headings are
in degrees with 0 = north (up) and turning clockwise, so heading 90 points to +x.

A `Pose(x, y, heading)` is the rigid transform "rotate by heading, then translate by (x, y)".
A point given in the pose's own frame, (right, ahead), lands in the parent's frame at
``(x + right*cos h + ahead*sin h,  y - right*sin h + ahead*cos h)``: a turtle's "ahead" axis
is its heading, its "right" axis is its heading + 90.

`outer @ inner` composes: `inner` is expressed in `outer`'s frame, the result in `outer`'s
parent's frame. So a turtle on a plane stuck to a carrier has page pose
``carrier_page_pose @ plane_placement @ turtle_pose_on_plane``.

The scalar `Pose` is for the world's bookkeeping; `points_to_parent` and `points_to_local`
apply the same convention to numpy arrays, for the views.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Point = tuple[float, float]


def normalize_heading(degrees: float) -> float:
    """Give the heading in [0, 360) equal to `degrees` modulo 360."""
    heading = math.fmod(degrees, 360.0)
    if heading < 0.0:
        heading += 360.0
    # -1e-17 + 360 rounds to 360.0, which is outside the range.
    return 0.0 if heading >= 360.0 else heading + 0.0  # + 0.0 turns -0.0 into 0.0


def sin_cos(degrees: float) -> Point:
    """Give (sin, cos) of an angle in degrees, exact at multiples of 90.

    `math.sin(math.radians(180))` is 1.2e-16, not 0: a turtle at heading 180 that goes
    `fd 10` would drift sideways. Reducing to a quadrant first keeps right angles exact.
    """
    quadrant, rest = divmod(normalize_heading(degrees), 90.0)
    radians = math.radians(rest)
    sine, cosine = math.sin(radians), math.cos(radians)
    # Rotating (sin, cos) by a whole quadrant only swaps and negates: no rounding.
    if quadrant == 0.0:
        return (sine, cosine)
    if quadrant == 1.0:
        return (cosine, -sine)
    if quadrant == 2.0:
        return (-sine, -cosine)
    return (-cosine, sine)


def heading_of(dx: float, dy: float) -> float:
    """Give the heading of the direction (dx, dy), or 0 for the zero vector."""
    if dx == 0.0 and dy == 0.0:
        return 0.0
    # atan2(dx, dy), not atan2(dy, dx): headings start at north and run clockwise.
    return normalize_heading(math.degrees(math.atan2(dx, dy)))


def heading_difference(a: float, b: float) -> float:
    """Give the signed turn in (-180, 180] that takes heading `b` to heading `a`."""
    difference = normalize_heading(a - b)
    return difference - 360.0 if difference > 180.0 else difference


@dataclass(frozen=True, slots=True)
class Pose:
    """A rigid transform of the plane: rotate by `heading` degrees clockwise, then translate.

    Immutable; the heading is normalised to [0, 360) on construction.
    """

    x: float = 0.0
    y: float = 0.0
    heading: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "x", float(self.x))
        object.__setattr__(self, "y", float(self.y))
        object.__setattr__(self, "heading", normalize_heading(float(self.heading)))

    @property
    def position(self) -> Point:
        """Give the translation part, (x, y)."""
        return (self.x, self.y)

    @property
    def direction(self) -> Point:
        """Give the unit vector the heading points along."""
        return sin_cos(self.heading)

    def apply(self, point: Point) -> Point:
        """Give the parent coordinates of `point`, given in this pose's local frame."""
        right, ahead = point
        sine, cosine = sin_cos(self.heading)
        return (
            self.x + right * cosine + ahead * sine,
            self.y - right * sine + ahead * cosine,
        )

    def apply_inverse(self, point: Point) -> Point:
        """Give the local coordinates of `point`, given in the parent's frame."""
        dx, dy = point[0] - self.x, point[1] - self.y
        sine, cosine = sin_cos(self.heading)
        return (dx * cosine - dy * sine, dx * sine + dy * cosine)

    def compose(self, inner: Pose) -> Pose:
        """Give `inner` (a pose in this pose's frame) expressed in this pose's parent frame."""
        x, y = self.apply(inner.position)
        return Pose(x, y, self.heading + inner.heading)

    def __matmul__(self, inner: Pose) -> Pose:
        return self.compose(inner)

    def inverse(self) -> Pose:
        """Give the pose that undoes this one: `p @ p.inverse()` is the identity."""
        # The parent's origin seen from this frame, with the heading turned back.
        x, y = self.apply_inverse((0.0, 0.0))
        return Pose(x, y, -self.heading)

    def relative_to(self, frame: Pose) -> Pose:
        """Give this pose expressed in `frame`'s coordinates (both given in the same parent).

        The round trip is `frame @ pose.relative_to(frame) == pose` (up to rounding).
        """
        x, y = frame.apply_inverse(self.position)
        return Pose(x, y, self.heading - frame.heading)

    def forward(self, distance: float) -> Pose:
        """Give this pose moved `distance` along its heading (negative: backwards)."""
        sine, cosine = sin_cos(self.heading)
        return Pose(self.x + distance * sine, self.y + distance * cosine, self.heading)

    def turned(self, degrees: float) -> Pose:
        """Give this pose turned clockwise by `degrees` (Logo's `rt`; negative is `lt`)."""
        return Pose(self.x, self.y, self.heading + degrees)

    def moved_to(self, x: float, y: float) -> Pose:
        """Give this pose with its position replaced, heading kept."""
        return Pose(x, y, self.heading)

    def isclose(self, other: Pose, abs_tol: float = 1e-9) -> bool:
        """Give whether the two poses agree within `abs_tol`, headings compared modulo 360."""
        return (
            math.isclose(self.x, other.x, abs_tol=abs_tol)
            and math.isclose(self.y, other.y, abs_tol=abs_tol)
            and abs(heading_difference(self.heading, other.heading)) <= abs_tol
        )


IDENTITY = Pose()


def compose(outer: Pose, inner: Pose) -> Pose:
    """Give `inner`, a pose in `outer`'s frame, expressed in `outer`'s parent frame."""
    return outer.compose(inner)


def points_to_parent(
    right: ArrayLike, ahead: ArrayLike, x: ArrayLike, y: ArrayLike, heading: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Give the parent coordinates of local points, under poses (x, y, heading); broadcasts.

    The array form of `Pose.apply`.
    """
    radians = np.radians(np.asarray(heading, dtype=np.float64))
    sine, cosine = np.sin(radians), np.cos(radians)
    right, ahead = np.asarray(right, dtype=np.float64), np.asarray(ahead, dtype=np.float64)
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    return x + right * cosine + ahead * sine, y - right * sine + ahead * cosine


def points_to_local(
    px: ArrayLike, py: ArrayLike, x: ArrayLike, y: ArrayLike, heading: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Give the local (right, ahead) coordinates of parent points under poses; broadcasts.

    The array form of `Pose.apply_inverse`.
    """
    radians = np.radians(np.asarray(heading, dtype=np.float64))
    sine, cosine = np.sin(radians), np.cos(radians)
    dx = np.asarray(px, dtype=np.float64) - np.asarray(x, dtype=np.float64)
    dy = np.asarray(py, dtype=np.float64) - np.asarray(y, dtype=np.float64)
    return dx * cosine - dy * sine, dx * sine + dy * cosine


def headings_to_local(heading: ArrayLike, frame_heading: ArrayLike) -> NDArray[np.float64]:
    """Give headings expressed relative to frames with the given headings, in [0, 360)."""
    local = np.mod(
        np.asarray(heading, dtype=np.float64) - np.asarray(frame_heading, dtype=np.float64), 360.0
    )
    # np.mod can return 360.0 for tiny negative inputs.
    return np.where(local >= 360.0, 0.0, local)
