"""MicroWorlds' animation: `setsh [a b c]` wears the shapes of a list in turn, the next at each
forward or back (each step of a glide); a list of [x y] lists stays a polygon."""

from __future__ import annotations

import io
import re

import numpy as np
import pytest
from PIL import Image

from mwturtle import LogoError, Project
from mwturtle.recording.marks import shapes_at
from mwturtle.views.png import render_png
from mwturtle.views.svg import render_svg


@pytest.fixture
def project() -> Project:
    project = Project()
    project.run('newturtle "t1')
    return project


def worn(project: Project) -> int:
    return project.page.turtles["t1"].shape


def test_each_move_puts_on_the_next_costume_round_and_round(project: Project) -> None:
    project.run('setsh [ball star 15]')
    seen = [worn(project)]
    for _ in range(4):
        project.run("fd 10")
        seen.append(worn(project))
    project.run("bk 10")
    seen.append(worn(project))
    assert seen == [1, 8, 15, 1, 8, 15]  # ball, star, box, ball, star, box
    project.run("rt 90 lt 45 setpos [0 0] seth 10")  # turns and jumps are not moves
    assert worn(project) == 15
    assert project.run("show shape") == "[ball star 15]\n"  # as it was given


def test_a_glide_puts_on_the_next_costume_each_tick(project: Project) -> None:
    project.run("setsh [dot ball] glide 50 10")  # five steps, one a tick from tick 0
    recording = project.page.recording
    ticks = range(recording.last_tick + 1)
    shapes = [int(shapes_at(recording, np.array([0]), tick)[0]) for tick in ticks]
    assert shapes == [1, 2, 1, 2, 1, 1]  # the dot put on again, then the ball, ...


def test_a_word_or_a_polygon_ends_the_animation(project: Project) -> None:
    project.run('setsh [ball star] fd 1 setsh "car fd 1 fd 1')
    assert worn(project) == 12
    project.run("setsh [[0 10] [-5 -5] [5 -5]] fd 1")
    assert worn(project) == 1000  # a polygon made in Logo, whatever the moves
    assert project.run("show shape") == "[[0 10] [-5 -5] [5 -5]]\n"
    project.run("setsh [3 4] fd 1 fd 1 fd 1")
    assert worn(project) == 4


def test_every_turtle_talked_to_animates_and_a_clone_goes_on_from_its_costume() -> None:
    project = Project()
    project.run('newturtle "a newturtle "b talkto [a b] setsh [ball star box] fd 5')
    assert [project.page.turtles[name].shape for name in "ab"] == [8, 8]
    project.run('a, clone "a')
    copy = project.page.turtles["t1"]
    project.run("t1, fd 5")
    assert copy.shape == 15 and project.page.turtles["a"].shape == 8


@pytest.mark.parametrize("given", ["[]", "[ball mauve]", "[ball [1 2]]", "[[1 2] ball]", "[1.5]"])
def test_a_list_that_is_neither_costumes_nor_points_is_a_logo_error(
    project: Project, given: str
) -> None:
    with pytest.raises(LogoError, match=r"setsh doesn't like \["):
        project.run(f"setsh {given}")
    assert project.run("fd 10 show shape") == "turtle\n"  # nothing changed


def inked_pixels(png: bytes) -> int:
    return int((np.array(Image.open(io.BytesIO(png)).convert("L")) < 250).sum())


def test_the_views_draw_each_costume_of_a_glide_at_its_tick(project: Project) -> None:
    # Each costume change is a `looks` row: the PNG and the SVG of a tick show the costume
    # worn then, as a turtle standing still in it would be drawn.
    project.run("pu setsh [dot box] glide 50 10")  # five steps, ticks 0-4: box, dot, ...
    recording = project.page.recording
    still = {}
    for name in ("dot", "box"):
        alone = Project()
        alone.run(f'newturtle "t1 pu setsh "{name}')
        still[name] = inked_pixels(render_png(alone.page.recording))
    assert still["box"] > 5 * still["dot"]
    ticks = range(recording.last_tick + 1)
    drawn = [inked_pixels(render_png(recording, tick)) for tick in ticks]
    assert drawn == [still[name] for name in ("box", "dot", "box", "dot", "box", "box")]
    corners = [len(re.findall(r'points="([^"]*)"', render_svg(recording, tick))[0].split()) // 2
               for tick in ticks]  # fmt: skip
    assert corners == [4, 32, 4, 32, 4, 4]  # a box, a dot (a 32-gon), ...
