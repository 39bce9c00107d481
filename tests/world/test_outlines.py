"""touching? and clicks by the outline a turtle wears (world/outlines.py): its shape at its
size and heading, an upright costume kept upright."""

from __future__ import annotations

import pytest

from mwturtle import Project
from mwturtle.world.input import turtle_at
from mwturtle.world.outlines import contains, overlap, placed_outline
from mwturtle.world.shapes import shape_named

SETUP = 'newturtle "a newturtle "b ask [a b] [pu]\n'


@pytest.mark.parametrize(
    ("source", "touching"),
    [
        # Two turtles (triangles 12 wide): 15 apart they do not touch, though discs half a
        # turtle tall (8 each) would; 12 apart their base corners meet.
        ("b, setx 15", False),
        ("b, setx 12", True),
        ("b, setx 12.01", False),
        # Two boxes 24 wide: 20 apart they overlap, where discs of 8 would not.
        ('ask [a b] [setsh "box] b, setx 20', True),
        ('ask [a b] [setsh "box] b, setx 24', True),  # edge on edge
        ('ask [a b] [setsh "box] b, setx 24.5', False),
        ('ask [a b] [setsh "box] b, setsize 80 setx 36', True),  # 12 + 24
        ('ask [a b] [setsh "box] b, setsize 80 setx 36.5', False),
        # Boxes turn with the heading: turned 45 degrees, a corner reaches 17 units out.
        ('ask [a b] [setsh "box] b, setx 28.9 a, seth 45', True),
        ('ask [a b] [setsh "box] b, setx 28.9', False),
        # Arrows (4 wide, 36 long, wings 14 wide) side by side: apart, then along one line.
        ('ask [a b] [setsh "arrow] b, setx 20', False),
        ('ask [a b] [setsh "arrow seth 90] b, setx 20', True),
        # Crossed shafts, an X: no corner of either inside the other, only edges crossing.
        ('ask [a b] [setsh "arrow] b, setpos [0 -10] seth 90', True),
        ('ask [a b] [setsh "arrow] b, setpos [0 -10] seth 90 setx 19', False),
        # People keep upright whatever the heading: turned, they still do not meet.
        ('ask [a b] [setsh "person] b, setx 20', False),
        ('ask [a b] [setsh "person seth 90] b, setx 20', False),
        ('ask [a b] [setsh "person] b, setx 18', True),
        # One wholly inside the other, no edge crossing: a dot in the middle of a box.
        ('a, setsh "box b, setsh "dot setx 3', True),
        # A star's tips reach where its disc would not, and miss between them.
        ('ask [a b] [setsh "star] b, setx 28', True),
        ('ask [a b] [setsh "star] b, setsh "dot setpos [7.05 9.71]', False),  # 12 out
        # Hidden turtles touch as they sense.
        ('ask [a b] [ht setsh "box] b, setx 20', True),
    ],
)
def test_touching_is_the_worn_outlines_overlapping(source: str, touching: bool) -> None:
    project = Project()
    printed = project.run(SETUP + source + '\nprint touching? "a "b print touching? "b "a')
    assert printed == f"{str(touching).lower()}\n" * 2


def test_a_turtle_touches_itself_and_a_user_shape_touches_by_its_points() -> None:
    project = Project()
    printed = project.run(
        SETUP + 'print touching? "a "a a, setsh [[0 0] [40 0] [40 2]] b, setpos [39 -5] '
        'print touching? "a "b b, setpos [20 -12] print touching? "a "b'
    )
    # The thin wedge reaches 40 right; the second turtle's tip (10.7 above it) reaches it at
    # x 39, and at x 20 it is below it.
    assert printed.splitlines() == ["true", "true", "false"]


def test_the_outline_helpers_answer_for_points_and_parts() -> None:
    box = placed_outline(shape_named("box"), 100, 0, 0, 40)  # type: ignore[arg-type]
    assert contains(box, 112, 12) and contains(box, 100, 0) and not contains(box, 112.5, 0)
    turned = placed_outline(shape_named("box"), 0, 0, 45, 40)  # type: ignore[arg-type]
    assert contains(turned, 16.9, 0) and not contains(turned, 12, 12)
    person = placed_outline(shape_named("person"), 0, 0, 90, 40)  # type: ignore[arg-type]
    assert contains(person, 0, 15)  # the head, still on top
    assert not overlap(box, turned)


def test_a_click_is_on_a_turtle_inside_the_outline_it_wears() -> None:
    project = Project()
    project.run('newturtle "t setsh "box setx 100')
    page = project.page
    assert turtle_at(page, 111, 11) is page.turtles["t"]
    assert turtle_at(page, 113, 0) is None
    project.run('setsh "turtle')
    assert turtle_at(page, 100, 10) is page.turtles["t"]  # the triangle's tip
    assert turtle_at(page, 105, 8) is None  # beside it, within the old disc of its reach
