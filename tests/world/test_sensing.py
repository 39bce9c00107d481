"""Sensing the page: colorunder, over?, touching?, fill, and the picture they read (made at
the first sense, then painted mark by mark)."""

from __future__ import annotations

import io
from itertools import groupby

import numpy as np
import pytest
from PIL import Image

from mwturtle import LogoError, Project
from mwturtle.views.animation import render_animation
from mwturtle.views.png import render_png
from mwturtle.views.svg import render_svg
from mwturtle.world.colors import rgb
from mwturtle.world.sensing import built_picture, page_picture

SQUARE = """to square :side
repeat 4 [fd :side rt 90]
end
"""
# A red square of side 100 from (-50, -50), the turtle left inside it with its pen up.
RED_SQUARE = SQUARE + 'pu setpos [-50 -50] pd setc "red square 100 pu setpos [0 0]\n'


@pytest.fixture
def project() -> Project:
    project = Project()
    project.run('newturtle "t1')
    return project


def pixel(png: bytes, x: float, y: float) -> tuple[int, int, int]:
    """The colour of the PNG (640x480, the page's view) at a page point."""
    image = Image.open(io.BytesIO(png)).convert("RGB")
    return image.getpixel((int(320 + x), int(240 - y)))  # type: ignore[return-value]


@pytest.mark.parametrize(
    ("source", "printed"),
    [
        ("print colorunder", "9\n"),  # the page, white
        ("setbg 105 print colorunder", "105\n"),
        ('setc "red pd fd 20 print colorunder', "15\n"),  # its own trail, under its pen
        ("setc 15.3 pd fd 20 print colorunder", "15.3\n"),  # as the recording holds it
        ('setc "red pd fd 20 pu bk 10 rt 90 fd 5 print colorunder', "9\n"),  # beside it
        ('setc "red pd fd 20 pu bk 10 rt 90 fd 0.4 print colorunder', "15\n"),  # one pixel
        ('setc "red setpensize 10 pd fd 20 pu bk 10 rt 90 fd 4 print colorunder', "15\n"),
        ('setc "red pd fd 20 clean print colorunder', "9\n"),
        ('setc "red pd fd 20 pe bk 20 print colorunder', "9\n"),  # rubbed out
        ("pu setpos [400 0] print colorunder", "9\n"),  # off the page: the page's colour
    ],
)
def test_colorunder(project: Project, source: str, printed: str) -> None:
    assert project.run(source) == printed


def test_colorunder_sees_fills_and_the_trails_over_them(project: Project) -> None:
    printed = project.run(
        RED_SQUARE
        + 'print colorunder setc "blue fill print colorunder\n'
        + "setpos [-50 0] print colorunder setpos [-60 0] print colorunder\n"
        + 'setpos [-40 -40] setc "green pd fd 80 print colorunder pu setpos [-30 0] '
        + "print colorunder\n"
    )
    assert printed == "9\n105\n15\n9\n55\n105\n"


def test_over_looks_under_the_whole_turtle(project: Project) -> None:
    printed = project.run(
        RED_SQUARE
        + 'print over? "red print over? "white print over? 9 setpos [-45 0] print over? "red\n'
        + 'setsize 20 print over? "red print over? "white setpos [-50 0] print over? 15\n'
        + 'setpos [1000 0] print over? "white print over? "red'
    )
    # Half the turtle's height (8 at size 40, 4 at 20) from (-45, 0) reaches x = -50 at
    # size 40 only; off the page nothing is under it.
    assert printed == "false\ntrue\ntrue\ntrue\nfalse\ntrue\ntrue\nfalse\nfalse\n"


# A red line down x = 30 from y = -50 to 50; the turtle home, blue, its pen up.
RED_LINE = 'pu setpos [30 -50] setc "red pd setpos [30 50] pu home setc "blue '


@pytest.mark.parametrize(
    ("source", "over"),
    [
        # A car is 36 wide: 13 from the line its bumper is on it, 11 away it is not (the
        # disc of half a turtle, 8 whatever the shape, reached neither).
        ('setsh "car setx 13', True),
        ('setsh "car setx 11', False),
        # A box turns with the heading: turned 45 degrees its corner reaches 17 out.
        ('setsh "box setx 14', False),
        ('setsh "box seth 45 setx 14', True),
        # A person's arm (6 to 9 right of it) reaches the line from 22, not from 20.
        ('setsh "person setx 22', True),
        ('setsh "person setx 20', False),
    ],
)
def test_over_looks_under_the_outline_the_turtle_wears(
    project: Project, source: str, over: bool
) -> None:
    assert project.run(RED_LINE + source + ' print over? "red') == f"{str(over).lower()}\n"


@pytest.mark.parametrize(("shape", "color"), [("box", 55), ("sun", 25), ("star", 55), ("car", 0)])
def test_a_turtle_on_its_stamp_is_over_its_colours_and_nothing_else(
    project: Project, shape: str, color: int
) -> None:
    # The outline covers the pixels its stamp painted, to the edge: no page shows beside it
    # (a sun's rays in orange, a car's wheels in black, a box and a star in the ink, green).
    printed = project.run(
        f'pu setpos [0.3 0.7] seth 30 setsh "{shape} setc "green stamp setc "blue '
        f"print over? {color} print over? 9"
    )
    assert printed.splitlines() == ["true", "false"]


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ('print touching? "t1 "nobody', "there is no turtle named nobody"),
        ('print touching? [t1] "t1', "touching? doesn't like [t1] as input"),
        ("print over? [1 2]", "over? doesn't like [1 2] as input"),
        ('print over? "mauve', "over? doesn't like mauve as input"),
    ],
)
def test_bad_sensing_inputs_are_logo_errors(project: Project, source: str, message: str) -> None:
    with pytest.raises(LogoError, match=message.replace("?", r"\?").replace("[", r"\[")):
        project.run(source)
    assert project.run("print colorunder") == "9\n"  # the project goes on


def test_fill_paints_the_closed_region_and_records_it(project: Project) -> None:
    project.run(RED_SQUARE + 'setc "blue fill')
    fills = project.page.recording.records("fills")
    # The inside of the square, one box: the pixels up to the red line's.
    assert fills["color"].tolist() == [105.0]
    assert (fills["x0"][0], fills["y0"][0], fills["x1"][0], fills["y1"][0]) == (-49, 49, 50, -50)
    assert fills["mark"].tolist() == [4]  # after the square's four segments
    png = render_png(project.page.recording)
    assert pixel(png, 0, 0) == rgb(105) and pixel(png, 60, 0) == rgb(9)
    assert 'class="fill" fill="#2846c8"' in render_svg(project.page.recording)


def test_a_gif_shows_the_fill_from_its_tick_on(project: Project) -> None:
    project.run(RED_SQUARE + 'ht launch [wait 1 setc "blue fill]', ticks=12)
    gif = Image.open(io.BytesIO(render_animation(project.page.recording, width=640, height=480)))
    frames = []
    for index in range(gif.n_frames):
        gif.seek(index)
        frames.append(gif.convert("RGB").getpixel((320, 240)))
    assert frames[0] == rgb(9) and frames[-1] == rgb(105)  # the page's centre: white, blue
    assert frames.count(rgb(105)) < len(frames)


def test_fill_of_an_open_shape_floods_the_page(project: Project) -> None:
    project.run(SQUARE + 'pu setpos [-50 -50] pd setc "red repeat 3 [fd 100 rt 90] pu home')
    project.run('setc "blue fill setpos [200 200] print colorunder')
    assert project.run("setpos [200 200] print colorunder") == "105\n"


def test_fill_on_its_own_colour_or_off_the_page_does_nothing(project: Project) -> None:
    project.run(RED_SQUARE + 'setc "white fill setpos [1000 0] setc "blue fill')
    assert len(project.page.recording.records("fills")["tick"]) == 0


def test_a_diagonal_line_one_pixel_wide_closes_a_region(project: Project) -> None:
    project.run(
        'pu setpos [-100 -100] pd setc "red setpos [100 100] setpos [100 -100] '
        'setpos [-100 -100] pu setpos [50 -50] setc "blue fill'
    )
    assert project.run("setpos [-50 50] print colorunder setpos [50 -50] print colorunder") == (
        "9\n105\n"
    )


def test_a_fill_after_a_clean_in_its_tick_stays_and_one_before_goes(project: Project) -> None:
    project.run(RED_SQUARE + 'setc "blue fill clean')
    assert project.run("print colorunder") == "9\n"
    project.run(RED_SQUARE + 'cg setc "red square 100 fill')  # cg, then a fill, one tick
    assert project.run("print colorunder") == "15\n"
    png = render_png(project.page.recording)
    assert pixel(png, 50, 50) == rgb(15)  # the fill inside the new square is red
    assert len(project.page.recording.visible_records("fills")["tick"]) >= 1


def test_the_picture_waits_for_the_first_sense(project: Project) -> None:
    project.run(RED_SQUARE + "fd 30")
    assert project.page.picture is None  # drawing alone makes none
    project.run("print colorunder")
    picture = project.page.picture
    assert picture is not None
    painted = picture.painted
    assert painted == 4  # the square, painted from the recording
    project.run('setc "blue pd fd 10 rt 90 fd 10 print colorunder')
    assert picture.painted == painted + 2  # only the two new segments


def test_the_picture_built_late_is_the_picture_kept_all_along() -> None:
    program = RED_SQUARE + 'setc "blue fill pd setc "green rt 30 fd 200 setpensize 7 rt 100 fd 90'
    late, early = Project(), Project()
    for project in (late, early):
        project.run('newturtle "t1')
    early.run("print colorunder")  # the picture exists before anything is drawn
    for project in (late, early):
        project.run(program)
    kept_picture = page_picture(early.page)
    built_late = built_picture(late.page)
    kept, built = kept_picture.pixels(), built_late.pixels()  # (each painted up to now)
    assert (built > 0).sum() > 1000  # the fill and the lines
    assert np.array_equal(
        np.array(built_late.colors)[built], np.array(kept_picture.colors)[kept], equal_nan=True
    )


def test_a_stuck_turtle_senses_where_it_stands_on_the_page(project: Project) -> None:
    printed = project.run(
        RED_SQUARE
        + 'setc "blue fill newturtle "rider rider, pu setpos [100 0] stick_to "t1\n'
        + "t1, rt 90 rider, show pos print colorunder t1, setpos [0 100] "
        + "rider, show pos show abspos print colorunder"
    )
    # The turn carries the rider to the page's (0, -100), outside the square; the move
    # to (0, 0), the blue inside. On its own plane it never moved.
    assert printed.splitlines() == ["[100 0]", "9", "[100 0]", "[0 0]", "105"]


def test_a_bouncing_ball_on_a_red_floor() -> None:
    project = Project()
    project.run(
        """to floor
setc "red setpensize 20 pu setpos [-300 -100] seth 90 pd fd 600 pu
end
newturtle "painter painter, floor
newturtle "ball ball, pu setpos [0 95] make "vy 0
ball, forever [make "vy :vy - 1 sety ycor + :vy]
ball, when [colorunder = 15] [make "vy abs :vy]
""",
        ticks=140,
    )
    recording = project.page.recording
    heights = np.array([recording.page_pose_of(1, tick).y for tick in range(141)])
    lowest = [t for t in range(1, 140) if heights[t - 1] > heights[t] <= heights[t + 1]]
    # It falls 1, 2, 3 ... a tick: at tick 19 it is at -95, in the floor (y -110 to -90),
    # and turns up; each bounce comes a tick after the move, so it loses a unit of speed.
    assert lowest == [19, 56, 91, 124]
    assert heights[lowest].tolist() == [-95.0] * 4
    assert heights.min() == -95.0  # it never goes through the floor
    assert heights[37] == 76.0  # the top of the first bounce


def test_colorunder_in_a_when_condition_fires_once_per_crossing(project: Project) -> None:
    project.run(
        'pu setpos [0 50] setc "red pd setpos [0 -50] pu home make "hits 0 seth 90 '
        "forever [fd 10 if xcor > 100 [setx -100]] "
        'when [colorunder = 15] [make "hits :hits + 1]',
        ticks=63,
    )
    # From -100 to 100 and back to -100 every 21 ticks: at x = 0, on the line, at ticks
    # 21, 42 and 63 (at tick 0 it stood there before the process first looked).
    assert project.run("print :hits") == "3\n"


def test_colorunder_in_waituntil(project: Project) -> None:
    try:
        project.run("waituntil [true]")
    except LogoError as error:
        if "know how to waituntil" in str(error):
            pytest.skip("waituntil comes with the turtles' branch")
        raise
    project.run(
        'pu setpos [-100 -100] pd setc "red setpos [-100 100] pu home seth 270 '
        'launch [waituntil [colorunder = 15] make "found xcor] forever [fd 1]',
        ticks=150,
    )
    assert project.run("print :found") == "-100\n"


def test_a_picture_in_wrap_mode_holds_each_piece_where_it_was_drawn(project: Project) -> None:
    project.run('wrap pu setpos [300 0] setc "red seth 90 pd fd 60 pu')
    assert project.run("setpos [-290 0] print colorunder setpos [310 0] print colorunder") == (
        "15\n15\n"
    )


# --- stamps are part of the picture ---------------------------------------------------


def test_colorunder_on_a_stamp_is_the_stamps_colour(project: Project) -> None:
    # A box is 24 units a side at size 40: 5 units in from its centre is still on it.
    printed = project.run(
        'setsh "box setc "red stamp pu fd 5 print colorunder setc "blue fd 20 print colorunder'
    )
    assert printed.splitlines() == ["15", "9"]


def test_a_stamp_with_a_part_of_its_own_colour_is_sensed_by_part(project: Project) -> None:
    # The target: red rings about a white one, whatever the turtle's colour.
    printed = project.run('setsh "target setc "blue stamp pu fd 7 print colorunder '
                          "fd 5 print colorunder bk 12 print colorunder")
    assert printed.splitlines() == ["9", "15", "15"]


def test_a_fill_stops_at_a_stamps_edge(project: Project) -> None:
    # A big box stamped in the middle of the red square: the fill around it leaves it red.
    printed = project.run(
        RED_SQUARE + 'setsh "box setsize 80 setc "green stamp pu setpos [-40 -40] setc "blue '
        "fill print colorunder setpos [0 0] print colorunder setpos [20 20] print colorunder"
    )
    assert printed.splitlines() == ["105", "55", "55"]  # the box reaches 24 units out


def test_a_stamp_lies_over_the_trails_before_it_and_under_those_after(project: Project) -> None:
    printed = project.run(
        'setc "red pd fd 50 bk 50 setsh "box setc "green stamp setc "blue rt 90 fd 50 bk 50 '
        "pu setpos [0 5] print colorunder setpos [5 0] print colorunder"
    )
    assert printed.splitlines() == ["55", "105"]


def test_a_picture_built_late_holds_the_stamps_as_one_kept_all_along() -> None:
    program = (
        RED_SQUARE + 'setsh "star setc "green stamp setsh "rocket rt 30 setsize 60 setc "blue '
        "pu fd 30 stamp pd fd 40 rt 90 fill setsh [[0 20] [-10 -10] [10 -10]] setc 45 pu "
        "bk 70 stamp clean pd fd 10 stamp fd 10 setsh \"house stamp"
    )
    late, early = Project(), Project()
    for project in (late, early):
        project.run('newturtle "t1')
    early.run("print colorunder")
    for project in (late, early):
        project.run(program)
        project.run('setsh "box pu setpos [-150 -100] stamp setsh [[0 20] [-10 -10] [10 -10]] '
                    "setpos [150 100] stamp")
    kept_picture = page_picture(early.page)
    built_late = built_picture(late.page)
    kept, built = kept_picture.pixels(), built_late.pixels()
    assert (built > 0).sum() > 1000
    assert np.array_equal(
        np.array(built_late.colors)[built], np.array(kept_picture.colors)[kept], equal_nan=True
    )


def test_clean_wipes_the_stamps_from_the_picture(project: Project) -> None:
    printed = project.run(
        'setsh "box setc "red stamp print colorunder clean print colorunder '
        "stamp clean print colorunder"
    )
    assert printed.splitlines() == ["15", "9", "9"]
    late = Project()
    late.run('newturtle "t1 setsh "box setc "red stamp clean setc "blue stamp pu fd 30 stamp '
             "clean print colorunder")
    assert late.run("bk 30 print colorunder").strip() == "9"  # the first sense after both


# --- labels are part of the picture ----------------------------------------------------

BLOCK = "\u2588"  # a full block: it covers its advance from the font's descent to its ascent


def test_colorunder_on_a_labels_glyphs_is_its_colour(project: Project) -> None:
    # At height 40 the block is 31 wide and reaches from 10 below the baseline to 38 above.
    printed = project.run(
        f'pu setc "red setlabelheight 40 label "{BLOCK} setpos [15 20] print colorunder '
        "setpos [15 -8] print colorunder setpos [15 45] print colorunder "
        "setpos [35 20] print colorunder"
    )
    assert printed.splitlines() == ["15", "15", "9", "9"]


def test_a_labels_letters_are_sensed_where_the_png_inks_them(project: Project) -> None:
    project.run('ht pu setpos [-300 0] setc "red label "|Hello, World! gjpqy 0123@#|')
    sensed = page_picture(project.page).pixels() > 0
    drawn = np.array(Image.open(io.BytesIO(render_png(project.page.recording))).convert("RGB"))
    inked = np.abs(drawn.astype(int) - rgb(15)).sum(axis=2) < np.abs(drawn.astype(int) - 255).sum(
        axis=2
    )
    # Every sensed pixel within a pixel of one the PNG inks, and the other way round (at
    # the default height, 12: measured 455 sensed pixels, 412 inked, 1 of them 2 away).
    near_inked = np.zeros_like(inked)
    near_sensed = np.zeros_like(sensed)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            near_inked |= np.roll(np.roll(inked, dy, 0), dx, 1)
            near_sensed |= np.roll(np.roll(sensed, dy, 0), dx, 1)
    assert sensed.sum() > 300
    assert (sensed & ~near_inked).sum() + (inked & ~near_sensed).sum() <= 3


def test_over_and_fill_see_a_label(project: Project) -> None:
    printed = project.run(
        RED_SQUARE + f'setc "blue setlabelheight 30 pu setpos [-20 -20] label "{BLOCK} '
        'setpos [-25 -25] print over? "blue setpos [-40 40] print over? "blue setc "green fill '
        "setpos [-10 -10] print colorunder setpos [-40 40] print colorunder"
    )
    assert printed.splitlines() == ["true", "false", "105", "55"]  # the fill went round it


def test_a_turtle_walking_across_a_label_senses_each_stroke_and_the_page_between(
    project: Project,
) -> None:
    # "HI" 40 high: along a row above the H's bar, its two stems and the I's one.
    walked = project.run(
        'ht pu setc "red setlabelheight 40 label "HI setpos [-2 25] seth 90 '
        "repeat 60 [type colorunder type \"| | fd 1]"
    ).split()
    runs = [(color, len(list(group))) for color, group in groupby(walked)]
    assert [color for color, _ in runs] == ["9", "15", "9", "15", "9", "15", "9"]
    assert all(3 <= width <= 6 for color, width in runs if color == "15")
    # Where it sensed red the PNG shows red within a pixel, and the other way round (the
    # PNG's letters are anti-aliased).
    row = np.array(Image.open(io.BytesIO(render_png(project.page.recording))).convert("RGB"))
    row = row[240 - 25].astype(int)
    png_red = np.abs(row - rgb(15)).sum(axis=1) < np.abs(row - 255).sum(axis=1)
    sensed = {320 - 2 + step for step, color in enumerate(walked) if color == "15"}
    inked = {int(column) for column in np.flatnonzero(png_red[318:378]) + 318}
    assert all({column - 1, column, column + 1} & inked for column in sensed)
    assert all({column - 1, column, column + 1} & sensed for column in inked)


def test_a_fill_inside_a_big_letter_o_stops_at_its_ring(project: Project) -> None:
    # An "O" 200 high spans x 0..157 and y -3..148 from the turtle; its hole is about (78, 73).
    printed = project.run(
        'pu setc "red setlabelheight 200 label "O setpos [78 73] setc "green fill '
        "print colorunder setpos [78 142] print colorunder setpos [78 160] print colorunder "
        "setpos [-50 -50] print colorunder"
    )
    assert printed.splitlines() == ["55", "15", "9", "9"]  # the hole, the ring, outside
    fills = project.page.recording.visible_records("fills", project.page.tick)
    assert fills["x0"].min() > 20 and fills["x1"].max() < 137  # within the ring
    assert fills["y1"].min() > 0 and fills["y0"].max() < 145


def test_a_picture_built_late_holds_labels_and_the_order_of_a_stamp_and_a_fill() -> None:
    program = (
        RED_SQUARE + f'setc "blue setlabelheight 30 setpos [-20 -20] label "{BLOCK}A '
        'setsh "box setpos [100 100] setc "green stamp setc "blue fill '  # the fill on the stamp
        'setc "orange setpos [-100 100] fill setsh "star stamp label "ünï '
        'setpos [100 -100] setc "red stamp setc 45 fill setc 65 stamp'  # a stamp on the fill
    )
    late, early = Project(), Project()
    for project in (late, early):
        project.run('newturtle "t1')
    early.run("print colorunder")
    for project in (late, early):
        project.run(program)
    kept_picture = page_picture(early.page)
    built_late = built_picture(late.page)
    kept, built = kept_picture.pixels(), built_late.pixels()
    assert np.array_equal(
        np.array(built_late.colors)[built], np.array(kept_picture.colors)[kept], equal_nan=True
    )
    late.page.picture = built_late
    assert late.run(
        "setpos [100 100] print colorunder setpos [100 -100] print colorunder "
        "setpos [-15 -10] print colorunder"
    ).splitlines() == ["105", "65", "105"]
