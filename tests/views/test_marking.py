"""Stamps, labels and fills drawn in the order they were made, among the trails, in every
static view (views/marking.py): a trail drawn after a stamp covers it, a fill after a stamp
covers it, a stamp after a fill lies on it."""

from __future__ import annotations

import io
import re

import numpy as np
import pytest
from ipycanvas import Canvas
from PIL import Image

from mwturtle import Project
from mwturtle.views.animation import render_animation
from mwturtle.views.canvas import draw
from mwturtle.views.png import render_png
from mwturtle.views.svg import render_svg
from mwturtle.world.colors import rgb
from tests.views.scenes import pixels
from tests.views.test_canvas import Commands

BLOCK = "\u2588"
# A red box stamped at the centre, a blue line 6 wide across it after; a green block label
# at (100, 0) with an orange line across it after; a box stamped at (-100, 0), filled blue
# on itself, and a lime box stamped on a yellow fill at (0, 100).
PROGRAM = (
    'ht setsh "box setc "red stamp setc "blue setpensize 6 pd rt 90 fd 40 pu '
    f'setpos [100 -5] setc "green setlabelheight 30 label "{BLOCK} setc "orange setpos [95 5] pd '
    "fd 30 pu setpensize 1 "
    'setpos [-100 0] setc "red stamp setc "blue fill '
    'setpos [-30 70] pd setc "black repeat 4 [fd 60 lt 90] pu setpos [0 100] setc "yellow fill '
    "setc 65 stamp"
)
EXPECTED = {(10, 0): "blue", (0, 8): "red", (110, 5): "orange", (110, 15): "green",
            (-100, 0): "blue", (0, 100): 65, (-25, 75): "yellow"}


@pytest.fixture(scope="module")
def project() -> Project:
    project = Project()
    project.run('newturtle "t1\n' + PROGRAM)
    return project


def near(color: tuple[int, int, int], wanted: str | float) -> bool:
    return int(np.abs(np.array(color) - rgb(wanted)).sum()) < 40


def test_the_png_draws_the_marks_in_the_order_they_were_made(project: Project) -> None:
    image = pixels(render_png(project.page.recording))
    for (x, y), wanted in EXPECTED.items():
        assert near(tuple(image[240 - y, 320 + x]), wanted), (x, y, wanted)


def test_the_gif_draws_them_so_too(project: Project) -> None:
    animation = render_animation(project.page.recording, width=640, height=480, frames=1)
    gif = Image.open(io.BytesIO(animation))
    image = np.asarray(gif.convert("RGB"), dtype=np.int64)
    for (x, y), wanted in EXPECTED.items():
        assert near(tuple(image[240 - y, 320 + x]), wanted), (x, y, wanted)


def test_the_sensed_picture_agrees(project: Project) -> None:
    sensed = project.run(
        " ".join(f"setpos [{x} {y}] print colorunder" for x, y in EXPECTED)
    ).split()
    assert [float(value) for value in sensed] == [105, 15, 25, 55, 105, 65, 45]


def test_the_svg_interleaves_the_groups_in_that_order(project: Project) -> None:
    document = render_svg(project.page.recording)
    groups = re.findall(r'<g class="(\w+)"', document)
    # (The first trails group is always there: a picture with no marks is as it was.)
    assert groups == ["trails", "stamps", "trails", "labels", "trails", "stamps", "trails",
                      "stamps", "turtles"]
    # The red box first, then the blue line over it.
    red, blue = (f'"#{"".join(f"{c:02x}" for c in rgb(name))}"' for name in ("red", "blue"))
    assert document.index(f"fill={red}") < document.index(f"stroke={blue}")


def test_the_canvas_bridge_draws_them_in_that_order(project: Project) -> None:
    canvas = Canvas(width=640, height=480)
    commands = Commands(canvas)
    draw(project.page, canvas)
    names = [name for name, _ in commands.decoded() if name in
             ("strokeLineSegments", "fillPolygons", "fillStyledPolygons", "fillText")]
    assert names == ["fillStyledPolygons", "strokeLineSegments", "fillText",
                     "strokeLineSegments", "fillStyledPolygons", "fillPolygons",
                     "strokeLineSegments", "fillPolygons", "fillStyledPolygons"]  # (turtle hidden)


# A turtle crossing its own mark, each way round: the pixel where they cross has the colour
# of what was made later, in every view. (x, y) is the crossing, on the page.
CROSSINGS = {
    "a stamp, then a thick trail over it": (
        'ht setsh "box setc "red stamp setc "blue setpensize 8 pd rt 90 fd 40', (10, 0), "blue"),
    "a thick trail, then a stamp on it": (
        'ht setc "blue setpensize 8 pd rt 90 fd 40 pu setpos [10 0] setsh "box setc "red stamp',
        (10, 0), "red"),
    "a label, then a thick trail over it": (
        f'ht setc "green setlabelheight 30 label "{BLOCK} pu setpos [6 -10] setc "blue '
        "setpensize 6 pd setpos [6 40]", (6, 10), "blue"),
    "a thick trail, then a label on it": (
        'ht pu setpos [6 -10] setc "blue setpensize 6 pd setpos [6 40] pu setpos [0 0] '
        f'setc "green setlabelheight 30 label "{BLOCK}', (6, 10), "green"),
}


def crossing(name: str) -> tuple[Project, tuple[int, int], str]:
    program, point, later = CROSSINGS[name]
    project = Project()
    project.run('newturtle "t1\n' + program)
    return project, point, later


@pytest.mark.parametrize("name", CROSSINGS)
def test_where_a_mark_and_a_trail_cross_the_png_and_gif_show_the_later(name: str) -> None:
    project, (x, y), later = crossing(name)
    recording = project.page.recording
    image = pixels(render_png(recording))
    assert near(tuple(image[240 - y, 320 + x]), later), name
    gif = Image.open(io.BytesIO(render_animation(recording, width=640, height=480, frames=1)))
    frame = np.asarray(gif.convert("RGB"), dtype=np.int64)
    assert near(tuple(frame[240 - y, 320 + x]), later), name


def _hex(name: str) -> str:
    return "#" + "".join(f"{channel:02x}" for channel in rgb(name))


@pytest.mark.parametrize("name", CROSSINGS)
def test_the_svg_and_the_canvas_bridge_draw_the_later_after(name: str) -> None:
    project, _, later = crossing(name)
    document = render_svg(project.page.recording)
    mark = f'fill="{_hex("red")}"' if "stamp" in name else "<text "
    trail = f'stroke="{_hex("blue")}"'
    assert (document.index(mark) > document.index(trail)) == (later != "blue"), name
    canvas = Canvas(width=640, height=480)
    commands = Commands(canvas)
    draw(project.page, canvas)
    names = [name for name, _ in commands.decoded()
             if name in ("strokeLineSegments", "fillStyledPolygons", "fillText")]
    drawn_mark = "fillStyledPolygons" if "stamp" in name else "fillText"
    assert (names.index(drawn_mark) > names.index("strokeLineSegments")) == (later != "blue")
