"""Chapter 7, MicroWorlds projects: what its text says, checked against the recording.

The chapter's cells are run in order, as the notebook runs them (tests/notebooks/chapters.py),
once for the module; each test then measures one claim (the strobe's gaps, the car's crash,
the bounces' ticks and heights, what `colorunder` saw, the saved file) and checks the number
as the markdown writes it. The solutions are measured here too (test_solutions.py checks
their form).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from mwturtle import Project
from mwturtle.recording.marks import LABEL, STAMP, visible_marks
from mwturtle.views.series import quantity, series
from mwturtle.world.interface import interface_of
from mwturtle.world.outlines import overlap, placed_outline, turtle_outline
from mwturtle.world.page import Page
from mwturtle.world.shapes import BY_NAME
from tests.notebooks.chapters import Chapter

STEM = "07-microworlds-projects"
MINUS = "\u2212"
REFERENCE = Path(__file__).parents[2] / "docs" / "reference.md"


@dataclass
class Ran:
    """What a cell printed, and the page it left current (its recording goes on growing
    when a later cell runs on the same page: read it with `tick_to`)."""

    printed: str
    page: Page
    tick: int  # the page's tick when the cell ended


@pytest.fixture(scope="module")
def chapter(tmp_path_factory: pytest.TempPathFactory) -> tuple[Chapter, dict[int, Ran]]:
    """Runs every `%%logo` cell of the chapter in order (the solutions too), in a folder of
    its own (the chapter saves and loads a file); gives the chapter and what each cell did."""
    chapter = Chapter(STEM)
    folder = tmp_path_factory.mktemp("projects")
    ran: dict[int, Ran] = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(folder)
        for index, cell in enumerate(chapter.cells):
            if cell.cell_type != "code" or not cell.source.startswith("%%logo"):
                continue
            if "skip-execution" in cell.metadata.get("tags", []):
                continue
            page = chapter.run(index).page
            ran[index] = Ran(chapter.printed, page, page.tick)
        saved = folder / "bouncing-ball.logo"
        chapter.saved = saved.read_text(encoding="utf-8")  # type: ignore[attr-defined]
    return chapter, ran


def cell(chapter: tuple[Chapter, dict[int, Ran]], *needles: str) -> Ran:
    book, ran = chapter
    return ran[book.find(*needles)]


def numbers(text: str) -> list[float]:
    return [float(word) for word in text.split()]


def bounces(printed: str) -> list[tuple[int, int]]:
    """The text box `bounces` as printed: (tick, height) of each bounce."""
    return [
        (int(tick), int(height))
        for tick, height in re.findall(r"^tick (\d+) height (-?\d+)$", printed, re.MULTILINE)
    ]


def width(outline: list[np.ndarray]) -> float:
    xs = np.concatenate([polygon[:, 0] for polygon in outline])
    return float(xs.max() - xs.min())


# --- the chapter's own claims (its shape: test_chapter_shape.py, with every chapter's) ----------


def test_the_cover_is_the_ball_bouncing_off_the_red_floor(chapter) -> None:
    # The chapter's shape itself is checked with every chapter's by test_chapter_shape.py.
    book, _ran = chapter
    assert book.cells[0].source.startswith("# 7. MicroWorlds projects\n")
    covers = [cell for cell in book.cells if "cover" in cell.metadata.get("tags", [])]
    assert len(covers) == 1 and "colorunder = 15" in covers[0].source


def test_the_tables_words_are_primitives(chapter) -> None:
    # Each mwturtle word the table names is a documented primitive (or the magic's option).
    book, _ran = chapter
    holding = book.source(book.find("| MicroWorlds | mwturtle |", kind="markdown"))
    table = "\n".join(line for line in holding.splitlines() if line.startswith("|"))
    documented = set(re.findall(r"^### (.+)$", REFERENCE.read_text(encoding="utf-8"), re.M))
    primitives = {name.strip() for heading in documented for name in heading.split(",")}
    used = set()
    for code in re.findall(r"`([^`]+)`", table):
        word = code.lstrip("(").split()[0]
        if word.startswith(("%%", "to")) or word in {"field", "setup", "drop"}:  # procedures
            continue
        used.add(word)
        assert word in primitives, word
    assert {
        "newslider",
        "newbutton",
        "newtext",
        "settext",
        "addtext",
        "announce",
        "plot",
        "save",
        "load",
        "setsh",
        "setsize",
        "when",
        "launch",
        "forever",
    } <= used
    assert "when [colorunder = 15] [...]" in table


# --- costumes ------------------------------------------------------------------------------


def test_the_costumes_are_as_big_as_their_size(chapter) -> None:
    ran = cell(chapter, "to wear :costume")
    assert ran.printed == "sizes 20 40 80\n"
    page = ran.page
    widths = [
        width(turtle_outline(page, page.turtles[name])) for name in ("small", "normal", "big")
    ]
    assert widths == pytest.approx([10, 20, 40], abs=0.5)  # the ball: 20 across at 40
    assert "t1" not in page.turtles  # the wardrobe holds only its costumes
    # The rocket turns with its heading, the planet does not.
    rocket, planet = BY_NAME["rocket"], BY_NAME["planet"]
    assert rocket.rotates and not planet.rotates
    assert page.turtles["lander"].page_pose().heading == 45
    upright, leaning = (placed_outline(rocket, 0, 0, heading, 40) for heading in (0, 45))
    assert width(leaning) > width(upright) + 5
    across = {
        name: width(placed_outline(BY_NAME[name], 0, 0, 0, 40)) for name in ("ball", "earth", "sun")
    }
    assert across == {"ball": 20, "earth": 28, "sun": 38}
    text = chapter[0].text("The three red balls")
    assert "the ball is 20 across, the earth 28, the sun 38" in text
    assert "sizes 20, 40 and 80: 10, 20 and 40 steps across" in text


# --- the strobe ----------------------------------------------------------------------------


def test_the_strobes_gaps_grow_by_g_times_n_squared(chapter) -> None:
    ran = cell(chapter, "to flash", 'newturtle "scribe')
    recording = ran.page.recording
    marks = visible_marks(recording, ran.tick)
    stamps = marks.kind == STAMP
    ticks, heights = marks.tick[stamps], marks.y[stamps].astype(float)
    assert list(ticks) == list(range(1, 90, 6))  # every tenth of a second, from tick 1
    assert heights[0] == 200  # the first flash comes before the ball has moved
    gaps = -np.diff(heights)
    assert np.diff(gaps) == pytest.approx(0.1 * 6**2, abs=1e-3)  # g·N²
    printed = numbers(ran.printed)
    assert printed == [round(gap, 1) for gap in gaps]
    labels = [text for text, kind in zip(marks.texts, marks.kind, strict=True) if kind == LABEL]
    assert [float(text) for text in labels] == printed[2:]  # from the fourth flash on
    text = chapter[0].text("The first flash comes at tick 1")
    assert "2.1, 5.7, 9.3, 12.9" in text and printed[:4] == [2.1, 5.7, 9.3, 12.9]
    assert "each one 3.6 steps longer" in text and "0.1 · 6² = 3.6" in text


# --- the car and the wall ------------------------------------------------------------------


def test_the_car_touches_the_wall_at_the_predicted_tick(chapter) -> None:
    ran = cell(chapter, 'touching? "car "wall', 'setsh "car')
    assert ran.printed == "Crash at tick 155 at x = 108\n"
    car = series(ran.page.recording, "car")
    assert car.x[154] == 108 and car.x[-1] == 108  # 154 ticks of 2 steps, then stopped
    car_shape, box = BY_NAME["car"], BY_NAME["box"]
    wall = placed_outline(box, 150, 0, 0, 80)
    assert width(wall) == 48 and width(placed_outline(car_shape, 0, 0, 0, 40)) == 36
    assert overlap(placed_outline(car_shape, 108, 0, 0, 40), wall)
    assert not overlap(placed_outline(car_shape, 106, 0, 0, 40), wall)
    text = chapter[0].text("The car's front reaches the wall's face")
    assert "x + 18 = 126, at x = 108, after 154 ticks" in text
    assert "*Crash at tick 155 at x = 108*" in text
    assert "36 steps long" in chapter[0].text('`touching? "car "wall` is true')


# --- the bouncing ball ---------------------------------------------------------------------

HEIGHTS = [250, 153, 93, 56, 33, 18, 10, 5]
TICKS = [72, 184, 271, 339, 392, 432, 461, 482]


def test_the_ball_bounces_where_colorunder_finds_red(chapter) -> None:
    ran = cell(chapter, "colorunder = 15", "wait 100")
    printed = ran.printed
    assert printed.startswith("The ball is at rest.\n")
    found = bounces(printed)
    assert found == list(zip(TICKS, HEIGHTS, strict=True))
    ball = series(ran.page.recording, "ball", tick_to=600)
    floor = -150
    for tick, _height in found:
        # The rule runs at the start of its tick: it sees where the ball was after tick - 1,
        # in the floor for the first time since it came down.
        assert ball.y[tick - 1] <= floor < ball.y[tick - 2]
        if tick != TICKS[-1]:  # the last one stops it
            assert ball.y[tick] > ball.y[tick - 1]  # on its way up
    tops = [round(ball.y[: TICKS[0]].max() - floor)]
    for start, stop in pairwise(TICKS):
        tops.append(round(ball.y[start:stop].max() - floor))
    assert tops == HEIGHTS
    assert ball.y[500:600].max() - ball.y[500:600].min() < 1e-9  # at rest
    # The plot is the ball's height; no stamp lies over the floor.
    height = quantity(ran.page.recording, "height")
    assert height.y[:600] == pytest.approx(ball.y[height.x[:600].astype(int)], abs=1e-4)
    marks = visible_marks(ran.page.recording, 600)
    assert (marks.y[marks.kind == STAMP] > -130).all() and (marks.kind == STAMP).sum() > 50
    text = chapter[0].text("`colorunder` found red at tick 72")
    assert "250, 153, 93, 56, 33, 18, 10 and 5 steps" in text
    ratios = [round(after / before, 2) for before, after in pairwise(HEIGHTS[:5])]
    assert ratios == [0.61, 0.61, 0.60, 0.59]
    assert "153/250 = 0.61, then 0.61, 0.60, 0.59" in text and "e² = 0.64" in text
    intervals = list(np.diff(TICKS)[:4])
    assert intervals == [112, 87, 68, 53]
    assert all(0.75 < later / earlier < 0.8 for earlier, later in pairwise(intervals))
    assert "112, 87, 68, 53 ticks, by about e" in text and "After eight bounces" in text


def test_colorunder_reports_red_at_each_bounce(chapter) -> None:
    book, _ran = chapter
    index = book.find("colorunder = 15", "wait 100")
    seeing = book.source(index).replace("to bounce\n", "to bounce\n  print colorunder\n")
    assert seeing != book.source(index)
    probe = Chapter(STEM)
    probe.run(index, source=seeing)
    assert probe.printed.count("15\n") == len(TICKS)
    assert re.findall(r"^(\d+)$", probe.printed, re.MULTILINE) == ["15"] * len(TICKS)


def test_the_drop_button_drops_the_ball_again(chapter) -> None:
    ran = cell(chapter, "drop\nwait 30")
    assert ran.printed == "250\n" and ran.tick == 780
    ball = series(ran.page.recording, "ball")
    assert (ball.x[600], ball.y[600]) == (-280, 100)  # dropped at the tick of the click
    assert ball.y[671] <= -150 < ball.y[670]  # the rule sees red at tick 672
    text = chapter[0].text("The ball falls again from 100")
    assert "meets the floor 72 ticks after the click" in text


def test_a_click_and_a_slider_move_do_what_the_text_says() -> None:
    # The widget's own ways: Project.press and Project.move_slider.
    book = Chapter(STEM)
    project = Project()
    project.run(book.logo(book.find("colorunder = 15", "wait 100")))
    assert project.page.tick == 600
    (button,) = interface_of(project.world).buttons.values()
    assert button.name == "drop"
    project.press("drop")
    project.run("wait 30")
    assert bounces(project.run("print bounces"))[-1] == (672, 250)  # 72 ticks after the click
    project.move_slider("e", 1)  # from tick 0, with e at 1
    assert project.page.tick == 780
    assert bounces(project.run("print bounces"))[:4] == [
        (72, 250),
        (213, 243),
        (352, 236),
        (489, 229),
    ]


def test_the_elastic_bounce_loses_one_ticks_fall(chapter) -> None:
    ran = cell(chapter, "--page elastic")
    found = bounces(ran.printed)
    assert [height for _tick, height in found] == [250, 243, 236, 229]
    speed = math.sqrt(2 * 0.1 * 250)
    assert round(speed) == 7 and all(
        before - after == 7 for (_t, before), (_u, after) in pairwise(found)
    )
    ball = series(ran.page.recording, "ball")
    impact = -min(np.diff(ball.y[: found[0][0]]))  # the last step down before the bounce
    assert impact == pytest.approx(7.1, abs=0.1)
    text = chapter[0].text("Not quite: the heights are")
    assert "250, 243, 236, 229" in text and "loses 7 steps each time" in text
    assert "√(2·0.1·250) ≈ 7 steps" in text


# --- saving and loading ----------------------------------------------------------------------


def test_save_writes_the_interface_and_load_makes_it_again(chapter) -> None:
    book, _ran = chapter
    saved = book.saved  # type: ignore[attr-defined]
    assert 'newslider "e [0 1 0.9]' in saved and 'newslider "g [0 0.2 0.1]' in saved
    assert 'newbutton "drop [drop]' in saved and 'newtext "bounces' in saved
    for procedure in ("setup", "bounce", "drop", "field"):
        assert f"to {procedure}\n" in saved
    assert "newturtle" not in saved.replace('newturtle "floor', "").replace(
        'newturtle "ball', ""
    )  # turtles are made by setup, not saved
    assert 'Path("bouncing-ball.logo").read_text()' in book.source(book.find("read_text"))
    assert "unlink()" in book.source(book.find(".unlink()"))
    loaded = cell(chapter, 'load "bouncing-ball.logo')
    found = bounces(loaded.printed)
    heights = [height for _tick, height in found]
    assert heights == [250, 195, 153, 119, 92, 71]
    ratios = [round(after / before, 2) for before, after in pairwise(heights)]
    assert ratios == [0.78, 0.78, 0.78, 0.77, 0.77]
    text = book.text("At e = 0.9 the heights are")
    assert "250, 195, 153, 119, 92, 71: each 0.77 or 0.78 of the last" in text
    assert "e² = 0.81" in text and round(0.9**2, 2) == 0.81


# --- the solutions ---------------------------------------------------------------------------


def test_solution_1_the_throws_gaps(chapter) -> None:
    book, ran = chapter
    first, _second, _third = book.solutions()
    printed = ran[first].printed.splitlines()
    across, down = numbers(printed[0]), numbers(printed[1])
    assert across == [12.0] * 14
    assert down[:4] == [2.1, 5.7, 9.3, 12.9] and np.diff(down) == pytest.approx(3.6, abs=0.01)
    ball = series(ran[first].page.recording, "ball")
    assert np.abs(ball.y).max() < 240 - 10  # the whole throw on the page
    text = book.text("Solution 1, explained")
    assert "every gap is 12 steps" in text and "2.1, 5.7, 9.3" in text


def test_solution_2_the_bounce_that_keeps_its_height(chapter) -> None:
    book, ran = chapter
    second = book.solutions()[1]
    found = bounces(ran[second].printed)
    assert [height for _tick, height in found] == [250, 250, 250, 250]
    assert "250, 250, 250, 250" in book.text("Solution 2, explained")


def test_solution_3_the_cart_goes_back_and_forth(chapter) -> None:
    book, ran = chapter
    third = book.solutions()[2]
    turns = re.findall(r"^turn (\d) at tick (\d+) at x (-?\d+)$", ran[third].printed, re.M)
    assert [(int(t), int(x)) for _n, t, x in turns] == [
        (75, 222),
        (223, -222),
        (371, 222),
        (519, -222),
    ]
    assert 250 - 24 / 2 - 32 / 2 == 222 and 444 / 3 == 148
    text = book.text("Solution 3, explained")
    assert "ticks 75, 223, 371 and 519" in text and "a round trip 296" in text
    assert f"x = {MINUS}222" in text
