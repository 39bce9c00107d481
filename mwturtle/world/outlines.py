"""The outline a turtle wears on the page: its shape's polygons at its size, position and
heading, and the two questions asked of it, whether a point is inside (a click,
world/input.py) and whether two outlines overlap (`touching?`, world/sensing.py).

A shape's parts are placed by `shapes.shape_offsets` (all parts at once, the arithmetic of
`shapes.part_offsets`, the geometry the views draw turtles and stamps with), turned by the
turtle's page heading when the shape rotates and kept upright (heading 0 on the page) when
it does not: the outline is the picture the page shows. A point or outline touches an
outline when they share a point: edges that meet or cross, one inside the other, or
touching at a corner (outlines are closed sets, their edges included). A part is tested by
itself: a point inside any part is inside the turtle.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .shapes import NORMAL_SIZE, Shape, shape_offsets

if TYPE_CHECKING:
    from .page import Page
    from .turtle import Turtle

Polygon = NDArray[np.float64]  # (n, 2): page x, y of its corners in order


def placed_corners(shape: Shape, x: float, y: float, heading: float, size: float) -> Polygon:
    """Give the corners of all the parts of `shape` worn at page point (x, y), page `heading`
    and `size` (40 normal), in one array (the parts ending at `shape.part_ends`): turned
    only when the shape rotates."""
    scale = max(size, 0.0) / NORMAL_SIZE
    return shape_offsets(shape, scale, heading if shape.rotates else 0.0) + np.array([x, y])


def placed_outline(shape: Shape, x: float, y: float, heading: float, size: float) -> list[Polygon]:
    """Give the polygons of `shape` worn at page point (x, y), page `heading` and `size`."""
    return np.split(placed_corners(shape, x, y, heading, size), shape.part_ends)


def turtle_outline(page: Page, turtle: Turtle) -> list[Polygon]:
    """Give the polygons of the shape a turtle wears, where it stands on the page."""
    pose = turtle.page_pose()
    return placed_outline(page.worn_shape(turtle), pose.x, pose.y, pose.heading, turtle.size)


def _following(polygon: Polygon) -> Polygon:
    """Give each corner's next one, the last's the first: the other ends of the edges."""
    return np.concatenate([polygon[1:], polygon[:1]])


def _inside(polygon: Polygon, x: float, y: float) -> bool:
    """Whether a point is inside a polygon or on its edge (even-odd rule)."""
    xs, ys = polygon[:, 0], polygon[:, 1]
    following = _following(polygon)
    next_xs, next_ys = following[:, 0], following[:, 1]
    # On an edge: collinear with it and within its box.
    cross = (next_xs - xs) * (y - ys) - (next_ys - ys) * (x - xs)
    within = (
        (np.minimum(xs, next_xs) <= x) & (x <= np.maximum(xs, next_xs))
        & (np.minimum(ys, next_ys) <= y) & (y <= np.maximum(ys, next_ys))
    )
    if bool((within & (np.abs(cross) <= 1e-9)).any()):
        return True
    straddles = (ys > y) != (next_ys > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing_x = xs + (y - ys) * (next_xs - xs) / (next_ys - ys)
    return bool(np.count_nonzero(straddles & (x < crossing_x)) % 2)


def contains(outline: list[Polygon], x: float, y: float) -> bool:
    """Whether a page point is inside (or on the edge of) any part of an outline."""
    for polygon in outline:
        low, high = polygon.min(axis=0), polygon.max(axis=0)
        if low[0] <= x <= high[0] and low[1] <= y <= high[1] and _inside(polygon, x, y):
            return True
    return False


def _edges_near(polygon: Polygon, low: NDArray, high: NDArray) -> tuple[NDArray, NDArray]:
    """Give the edges of a polygon (their two ends) whose boxes meet the box [low, high]."""
    ends = _following(polygon)
    near = ((np.minimum(polygon, ends) <= high) & (np.maximum(polygon, ends) >= low)).all(axis=1)
    return polygon[near], ends[near]


def _cross(p: NDArray, q: NDArray, r: NDArray) -> NDArray:
    """The z of (q - p) x (r - p): which side of the line p q the point r is on."""
    return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (
        r[..., 0] - p[..., 0]
    )


def _edges_meet(one: Polygon, other: Polygon) -> bool:
    """Whether an edge of one polygon meets an edge of the other (crossing or touching); only
    the edges that reach into the other's box are compared."""
    a, b = _edges_near(one, other.min(axis=0), other.max(axis=0))
    c, d = _edges_near(other, one.min(axis=0), one.max(axis=0))
    if not len(a) or not len(c):
        return False
    a, b, c, d = a[:, None, :], b[:, None, :], c[None, :, :], d[None, :, :]
    straddle = (_cross(a, b, c) * _cross(a, b, d) <= 0) & (_cross(c, d, a) * _cross(c, d, b) <= 0)
    # The boxes of the two edges overlap (this rules out collinear edges that do not meet).
    boxes = (
        (np.minimum(a, b) <= np.maximum(c, d)).all(axis=2)
        & (np.minimum(c, d) <= np.maximum(a, b)).all(axis=2)
    )
    return bool((straddle & boxes).any())


def overlap(one: list[Polygon], other: list[Polygon]) -> bool:
    """Whether two outlines share a point: an edge of a part meets an edge of a part of the
    other, or a part lies wholly inside one of the other's."""
    for first in one:
        low, high = first.min(axis=0), first.max(axis=0)
        for second in other:
            if (second.min(axis=0) > high).any() or (second.max(axis=0) < low).any():
                continue
            # One inside the other first: a corner's test is cheaper than the edges'.
            if _inside(second, float(first[0, 0]), float(first[0, 1])) or _inside(
                first, float(second[0, 0]), float(second[0, 1])
            ):
                return True
            if _edges_meet(first, second):
                return True
    return False
