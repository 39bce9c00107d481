"""The shapes a turtle can wear (`setsh`), declared once as data: every renderer draws them
from here (the PNG, SVG, GIF and the ipycanvas bridge through `views/layout.py`, the browser
player and the offline HTML through `js/shape_library.js`, generated from this module by
`python -m mwturtle.views.shape_javascript > js/shape_library.js`).

A shape is polygons in page units at the normal size (`setsize 40`), as (right, ahead)
offsets from the turtle's position: x to the turtle's right, y ahead when the shape rotates
with the heading, else to the page's right and up. Circles are declared as polygons of
`CIRCLE_SIDES` sides, so every renderer fills the same points. A part's colour is a colour
number, or `INK`: the turtle's colour (so `setc` recolours it). Each part is filled and
outlined in a darker shade of its fill, drawn in order (later parts on top).

Whether a shape turns with the heading follows MicroWorlds, where a costume keeps its
orientation whatever the heading and only the turtle itself turns (docs/decisions.md,
"Shapes"); the few costumes that show a direction (rocket, arrow, car, ...) are declared
`rotates=True`, as a MicroWorlds user would draw one costume per heading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from .frames import points_to_parent

INK = -1.0  # a part in the turtle's own colour
CIRCLE_SIDES = 32
NORMAL_SIZE = 40.0  # MicroWorlds' size of a turtle at its normal scale

Point = tuple[float, float]


@dataclass(frozen=True)
class Part:
    """One filled polygon of a shape: its points (right, ahead) and its colour."""

    points: tuple[Point, ...]
    color: float = INK


@dataclass(frozen=True)
class Shape:
    """A named, numbered picture a turtle wears."""

    name: str
    number: int
    parts: tuple[Part, ...]
    rotates: bool = False

    @cached_property
    def corners(self) -> NDArray[np.float64]:
        """Give the points of all its parts in order, as one (n, 2) array."""
        return np.array([point for part in self.parts for point in part.points], np.float64)

    @cached_property
    def part_ends(self) -> list[int]:
        """Give where each part's points end in `corners`, the last part's left out."""
        return np.cumsum([len(part.points) for part in self.parts])[:-1].tolist()

    @cached_property
    def reach(self) -> float:
        """Give the distance from the turtle's position to the farthest point, at size 40."""
        return max(math.hypot(x, y) for part in self.parts for x, y in part.points)


def _rounded(points: list[Point]) -> tuple[Point, ...]:
    return tuple((round(x, 9) + 0.0, round(y, 9) + 0.0) for x, y in points)


def polygon(*points: Point, color: float = INK) -> Part:
    return Part(_rounded(list(points)), color)


def ellipse(cx: float, cy: float, rx: float, ry: float, color: float = INK, *,
            sides: int = CIRCLE_SIDES) -> Part:
    turns = [2 * math.pi * k / sides for k in range(sides)]
    return Part(_rounded([(cx + rx * math.cos(t), cy + ry * math.sin(t)) for t in turns]), color)


def circle(cx: float, cy: float, r: float, color: float = INK) -> Part:
    return ellipse(cx, cy, r, r, color)


def rect(left: float, bottom: float, right: float, top: float, color: float = INK) -> Part:
    return polygon((left, bottom), (right, bottom), (right, top), (left, top), color=color)


def star(cx: float, cy: float, outer: float, inner: float, tips: int, *,
         color: float = INK, turn: float = 0.0) -> Part:
    points = []
    for k in range(2 * tips):
        angle = math.radians(turn + 180.0 * k / tips)
        radius = outer if k % 2 == 0 else inner
        points.append((cx + radius * math.sin(angle), cy + radius * math.cos(angle)))
    return Part(_rounded(points), color)


def _rays(count: int, inner: float, outer: float, half: float, color: float) -> list[Part]:
    parts = []
    for k in range(count):
        angle = 2 * math.pi * k / count
        ahead, right = math.cos(angle), math.sin(angle)
        parts.append(polygon(
            (inner * right - half * ahead, inner * ahead + half * right),
            (outer * right, outer * ahead),
            (inner * right + half * ahead, inner * ahead - half * right),
            color=color,
        ))
    return parts


def _spring() -> Part:
    # A zigzag band from bottom to top, drawn as one closed outline of width 2.
    zigs = [(0.0 if k in (0, 10) else (-7.0 if k % 2 else 7.0), -18.0 + 3.6 * k) for k in range(11)]
    left = [(x - 1.0, y) for x, y in zigs]
    right = [(x + 1.0, y) for x, y in reversed(zigs)]
    return polygon(*left, *right)


BLACK, WHITE, GRAY, DARK_GRAY = 0.0, 9.0, 5.0, 3.0
RED, ORANGE, BROWN, YELLOW, GREEN = 15.0, 25.0, 35.0, 45.0, 55.0
SKY, BLUE, LIGHT_YELLOW, DARK_BROWN, LIGHT_SKY = 95.0, 105.0, 48.0, 33.0, 98.0

# The turtle: the isosceles triangle every view drew before shapes, 16 units tall and 12
# wide, its centroid on the position (so the paper's figures keep their turtles).
TURTLE = Shape("turtle", 0, (polygon((0.0, 32 / 3), (-6.0, -16 / 3), (6.0, -16 / 3)),),
               rotates=True)

SHAPES: tuple[Shape, ...] = (
    TURTLE,
    Shape("ball", 1, (circle(0, 0, 10),)),
    Shape("dot", 2, (circle(0, 0, 4),)),
    Shape("bob", 3, (rect(-1.5, 10, 1.5, 16, DARK_GRAY), circle(0, 0, 11))),
    Shape("planet", 4, (ellipse(0, 0, 19, 5, BROWN), circle(0, 0, 12),
                        ellipse(0, -1, 19, 3, LIGHT_YELLOW))),
    Shape("earth", 5, (circle(0, 0, 14, BLUE),
                       polygon((-9, 8), (-2, 11), (1, 5), (-3, 1), (-8, 2), color=GREEN),
                       polygon((3, -1), (10, 3), (11, -6), (5, -11), (2, -7), color=GREEN))),
    Shape("moon", 6, (circle(0, 0, 13, LIGHT_YELLOW), circle(-4, 4, 3, 46.0),
                      circle(5, -3, 2.5, 46.0), circle(-2, -7, 2, 46.0))),
    Shape("sun", 7, (*_rays(12, 12, 19, 3, ORANGE), circle(0, 0, 12, YELLOW))),
    Shape("star", 8, (star(0, 0, 15, 6, 5),)),
    Shape("comet", 9, (polygon((-4, 3), (18, 16), (-3, -4), color=LIGHT_SKY),
                       circle(-6, -6, 6))),
    Shape("satellite", 10, (rect(-19, -3, -7, 3, SKY), rect(7, -3, 19, 3, SKY),
                            rect(-7, -1, 7, 1, DARK_GRAY), rect(-5, -5, 5, 5))),
    Shape("rocket", 11, (polygon((-5, -10), (-11, -16), (-5, -4), color=RED),
                         polygon((5, -10), (11, -16), (5, -4), color=RED),
                         polygon((-3, -12), (0, -19), (3, -12), color=ORANGE),
                         polygon((-5, -12), (5, -12), (5, 8), (0, 18), (-5, 8)),
                         circle(0, 4, 2.5, LIGHT_SKY)), rotates=True),
    Shape("car", 12, (polygon((-18, -6), (18, -6), (18, 2), (9, 3), (4, 10), (-9, 10),
                              (-13, 3), (-18, 2)),
                      polygon((-8, 4), (-6, 8), (-1, 8), (-1, 4), color=LIGHT_SKY),
                      polygon((1, 4), (1, 8), (3, 8), (6, 4), color=LIGHT_SKY),
                      circle(-10, -7, 4.5, BLACK), circle(10, -7, 4.5, BLACK),
                      circle(-10, -7, 1.8, GRAY), circle(10, -7, 1.8, GRAY)), rotates=True),
    Shape("cart", 13, (rect(-16, -4, 16, 6), rect(-16, 6, -14, 12, DARK_GRAY),
                       circle(-9, -8, 4, BLACK), circle(9, -8, 4, BLACK)), rotates=True),
    Shape("wheel", 14, (circle(0, 0, 14, BLACK), circle(0, 0, 11, GRAY),
                        rect(-1, -11, 1, 11, DARK_GRAY), rect(-11, -1, 11, 1, DARK_GRAY),
                        circle(0, 0, 3)), rotates=True),
    Shape("box", 15, (rect(-12, -12, 12, 12),), rotates=True),
    Shape("arrow", 16, (polygon((-2, -16), (2, -16), (2, 6), (7, 6), (0, 18), (-7, 6),
                                (-2, 6)),), rotates=True),
    Shape("spring", 17, (_spring(),), rotates=True),
    Shape("person", 18, (circle(0, 13, 5), rect(-5, -4, 5, 8),
                         rect(-9, 0, -6, 8), rect(6, 0, 9, 8),
                         rect(-5, -18, -1, -4), rect(1, -18, 5, -4))),
    Shape("boat", 19, (polygon((-17, -4), (17, -4), (11, -12), (-11, -12), color=BROWN),
                       rect(-1, -4, 1, 16, DARK_BROWN), polygon((2, 15), (14, -2), (2, -2))),
          rotates=True),
    Shape("plane", 20, (polygon((-2, -16), (2, -16), (2, 14), (0, 18), (-2, 14)),
                        polygon((-18, -2), (18, -2), (2, 6), (-2, 6)),
                        polygon((-7, -16), (7, -16), (2, -11), (-2, -11))), rotates=True),
    Shape("bird", 21, (polygon((-18, 6), (-9, 8), (0, 0), (9, 8), (18, 6), (9, 11),
                               (0, 5), (-9, 11)),)),
    Shape("tree", 22, (rect(-3, -18, 3, -4, BROWN), circle(0, 5, 12, GREEN))),
    Shape("house", 23, (rect(-14, -16, 14, 4), polygon((-18, 4), (18, 4), (0, 18), color=RED),
                        rect(-4, -16, 4, -4, BROWN), rect(6, -6, 11, -1, LIGHT_SKY))),
    Shape("flag", 24, (rect(-12, -18, -10, 18, DARK_GRAY), rect(-10, 4, 14, 18))),
    Shape("target", 25, (circle(0, 0, 15, RED), circle(0, 0, 10, WHITE), circle(0, 0, 5, RED))),
    Shape("cloud", 26, (circle(-8, -2, 7, WHITE), circle(2, 3, 9, WHITE), circle(10, -3, 6, WHITE),
                        rect(-8, -9, 10, -3, WHITE))),
    Shape("triangle", 27, (polygon((0, 14), (-13, -8), (13, -8)),), rotates=True),
    Shape("square", 28, (rect(-14, -14, 14, 14),)),
)
BY_NAME = {shape.name: shape for shape in SHAPES}
BY_NUMBER = {shape.number: shape for shape in SHAPES}
assert len(BY_NAME) == len(BY_NUMBER) == len(SHAPES)
assert [shape.number for shape in SHAPES] == list(range(len(SHAPES)))


# Shapes made in Logo (`setsh [[0 10] [-5 -5] [5 -5]]`) are numbered from here, in the order
# a page first meets them: one polygon in the turtle's colour that turns with the heading.
FIRST_USER_SHAPE = 1000
LARGEST_OUTLINE = 1000.0  # page units at the normal size, either way
MOST_OUTLINE_POINTS = 1000


def user_shape(number: int, points: tuple[Point, ...]) -> Shape:
    """Give the shape of an outline made in Logo."""
    return Shape(f"shape{number}", number, (Part(points),), rotates=True)


def shape_named(name: str) -> Shape | None:
    """Give the shape of this name (any case), or None."""
    return BY_NAME.get(name.lower())


def shape_numbered(number: int) -> Shape | None:
    """Give the shape of this number, or None."""
    return BY_NUMBER.get(number)


def part_offsets(part: Part, scale: float, heading: float) -> NDArray[np.float64]:
    """Give a part's points as (x, y) offsets from the turtle's position on the page (x to the
    right, y up), scaled by `scale` (1 = the shape as declared, at size 40) and turned by
    `heading`: the geometry of a turtle's picture, of its stamp, and of a stamp sensed."""
    offsets = np.asarray(part.points, dtype=np.float64) * scale
    dx, dy = points_to_parent(offsets[:, 0], offsets[:, 1], 0.0, 0.0, heading)
    return np.stack([dx, dy], axis=1)


def shape_offsets(shape: Shape, scale: float, heading: float) -> NDArray[np.float64]:
    """Give the points of every part (`Shape.corners`, the parts ending at `Shape.part_ends`)
    as `part_offsets` gives each, in one transform of them all (the same arithmetic point by
    point): the outline a turtle wears, sensed and touched."""
    offsets = shape.corners * scale
    dx, dy = points_to_parent(offsets[:, 0], offsets[:, 1], 0.0, 0.0, heading)
    return np.stack([dx, dy], axis=1)
