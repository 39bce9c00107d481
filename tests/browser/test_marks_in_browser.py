"""Stamps, labels and fills among the trails in a real browser: the offline HTML player,
opened in chromium as a file, paints them in the order they were made, as the PNG does (a
trail drawn after a stamp covers it), and paints them once, not every frame."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from mwturtle import Project
from mwturtle.notebook.export import render_html
from mwturtle.views.png import render_image
from mwturtle.views.svg import render_svg
from mwturtle.world.colors import rgb
from tests.browser.test_fills_in_browser import player, shown_at
from tests.views.test_marking import CROSSINGS, crossing

# Tick 0: a red box, a blue line across it; a green block label, an orange line across it;
# a box stamped then filled blue on itself. A few ticks on: a purple star over it all.
PROGRAM = (
    'newturtle "t1 ht setsh "box setc "red stamp setc "blue setpensize 6 pd rt 90 fd 40 pu '
    'setpos [100 -5] setc "green setlabelheight 30 label "\u2588 setc "orange setpos [95 5] '
    'pd fd 30 pu setpensize 1 setpos [-100 0] setc "red stamp setc "blue fill\n'
    'launch [wait 0.1 setc "violet setsh "star setpos [0 0] stamp]'
)
POINTS = {(10, 0): "blue", (0, 8): "red", (110, 5): "orange", (110, 15): "green",
          (-100, 0): "blue"}
__all__ = ["player"]  # the offline HTML player of this module's recording (a fixture)


@pytest.fixture(scope="module")
def recording() -> Any:
    project = Project()
    project.run(PROGRAM, ticks=12)
    return project.page.recording


def test_the_player_paints_the_marks_in_the_order_the_png_does(player: Any, recording: Any) -> None:
    star_tick = int(recording.records("marks")["tick"][-1])
    for tick in (0, star_tick, 0):  # before the star, with it, and back
        shown = shown_at(player, tick)
        expected = np.asarray(render_image(recording, tick), dtype=np.int16)
        for (x, y), color in POINTS.items():
            wanted = rgb("violet") if tick and (x, y) == (0, 8) else rgb(color)
            assert tuple(shown[240 - y, 320 + x]) == wanted, (tick, x, y)
            assert np.abs(expected[240 - y, 320 + x] - wanted).max() < 8
        # Only anti-aliased edges (and the label's glyph edges) may differ.
        differs = np.abs(shown - expected).max(axis=2) > 60
        assert differs.mean() < 0.003


def test_the_marks_are_painted_once_not_every_frame(player: Any, recording: Any) -> None:
    shown_at(player, recording.last_tick)
    painted = player.evaluate("() => window.mwturtleView.player.marksPainted")
    for _ in range(3):
        player.evaluate("() => window.mwturtleView.player.draw(window.mwturtleView.tick)")
    assert player.evaluate("() => window.mwturtleView.player.marksPainted") == painted
    assert player.evaluate("() => window.mwturtleView.player.marksDrawn") == 4  # 3 and a label


def _opened(browser: Any, html: str, tmp_path: Path, name: str) -> Any:
    path = tmp_path / name
    path.write_text(html, encoding="utf-8")
    context = browser.new_context(viewport={"width": 900, "height": 700}, device_scale_factor=1)
    page = context.new_page()
    page.goto(path.as_uri())
    return page


@pytest.mark.parametrize("name", CROSSINGS)
def test_where_a_mark_and_a_trail_cross_the_player_and_the_svg_show_the_later(
    browser: Any, tmp_path: Path, name: str
) -> None:
    project, (x, y), later = crossing(name)
    recording = project.page.recording
    page = _opened(browser, render_html(recording), tmp_path, "crossing.html")
    try:
        page.wait_for_function("window.mwturtleView && window.mwturtleView.player.lastDrawn")
        shown = shown_at(page, recording.last_tick)
        assert tuple(shown[240 - y, 320 + x]) == rgb(later), name
        # The SVG, rasterised by the same browser.
        page.set_content(f"<body style='margin:0'>{render_svg(recording)}</body>")
        picture = Image.open(io.BytesIO(page.screenshot(clip={"x": 0, "y": 0, "width": 640,
                                                              "height": 480})))
        svg_pixel = np.asarray(picture.convert("RGB"), dtype=np.int16)[240 - y, 320 + x]
        assert np.abs(svg_pixel - rgb(later)).max() < 8, name
    finally:
        page.context.close()


# Seen from a turtle that moves (transfix): "spin" circles while "s" walks, stamping a star
# every few ticks with its pen down. A mark, like a segment, is mapped through the observer's
# pose at its own tick, so the layer painted tick by tick is the page drawn at once.
MOVING_OBSERVER = (
    'newturtle "spin newturtle "s\n'
    "spin, pu forever [fd 3 rt 4]\n"
    's, setsh "star setsize 30 setc "red setpensize 3 pd '
    "forever [repeat 3 [fd 4 rt 9] stamp]"
)


def test_stamps_seen_from_a_moving_turtle_and_a_seek_back_from_the_layers_copies(
    browser: Any, tmp_path: Path
) -> None:
    project = Project()
    project.run(MOVING_OBSERVER, ticks=40)
    recording = project.page.recording
    assert len(recording.records("marks")["tick"]) > 30
    page = _opened(browser, render_html(recording, 0, tick=0), tmp_path, "moving.html")
    try:
        page.wait_for_function("window.mwturtleView && window.mwturtleView.player.lastDrawn")
        assert page.evaluate("() => window.mwturtleView.player.observer") == 0

        def agrees(tick: int) -> None:
            shown = shown_at(page, tick)
            expected = np.asarray(render_image(recording, tick, 0), dtype=np.int16)
            assert (np.abs(shown - rgb("red")).max(axis=2) < 4).sum() > 200, tick
            assert (np.abs(shown - expected).max(axis=2) > 60).mean() < 0.005, tick

        for tick in range(1, 41):  # played forward: only what is new is painted each tick
            page.evaluate(f"() => window.mwturtleView.model.set('tick', {tick})")
            page.wait_for_function(f"() => window.mwturtleView.player.lastDrawn.tick === {tick}")
        agrees(40)
        # Small slices (3 stamps), the page drawn again: copies kept on the way; a seek back
        # puts one back and paints on from it.
        page.evaluate("""() => {
          const copies = window.mwturtleView.player.layerCopies;
          copies.firstSliceWork = 300;
          window.mwturtleView.player.invalidate();
          window.mwturtleView.player.draw(40);
        }""")
        agrees(40)
        assert page.evaluate("() => window.mwturtleView.player.layerCopies.copies.length") > 5
        for tick in (23, 11, 30):
            restored = page.evaluate("() => window.mwturtleView.player.layerCopies.restored")
            agrees(tick)
            if tick != 30:  # (30 plays on from 11)
                assert page.evaluate(
                    "() => window.mwturtleView.player.layerCopies.restored") == restored + 1
    finally:
        page.context.close()
