"""Shapes and stamps in a real browser: JupyterLab's page widget shows a shaped turtle and a
stamp on its canvas, at the pixels the kernel's PNG of the same tick has them."""

from __future__ import annotations

import base64
import io
from typing import Any

import numpy as np
from PIL import Image

from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import (
    PIXELS,
    PROJECT,
    WAIT_MS,
    kernel_says,
    open_and_run,
    page_errors,
    view,
)

DRESSED = """%%logo
newturtle "ball setsh "ball setc "red setsize 80 pu setpos [-100 0] stamp
setsh "rocket setc "blue setpos [100 0] rt 90
"""
PNG = (
    PROJECT + "import base64; from mwturtle.views.png import render_png; "
    "print(base64.b64encode(render_png(project.page.recording, width=640, height=480)).decode())"
)


def shown(page: Any) -> np.ndarray:
    """The player's canvas as an RGB array (the page's white where nothing is drawn)."""
    seen = page.evaluate(PIXELS, 0)
    assert (seen["width"], seen["height"]) == (640, 480)  # (a device pixel ratio of 1)
    canvas = np.full((480, 640, 3), 255, np.uint8)
    for x, y, red, green, blue in seen["points"]:
        canvas[y, x] = (red, green, blue)
    return canvas


def ink_shared(page: Any, canvas: np.ndarray) -> tuple[int, float]:
    """How many pixels the player or the kernel's PNG of the same tick ink, and which share
    of them both ink (bar the anti-aliased edges, PIXELS' own rule)."""
    png = base64.b64decode(kernel_says(page, PNG).strip())
    picture = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
    canvas_ink, picture_ink = (canvas < 235).any(axis=2), (picture < 235).any(axis=2)
    either = int((canvas_ink | picture_ink).sum())
    return either, float((canvas_ink & picture_ink).sum()) / max(either, 1)


def test_a_shaped_turtle_and_a_stamp_show_on_the_canvas(browser: Any, lab: Lab) -> None:
    page = open_and_run(browser, lab, "dressed.ipynb", ["%load_ext mwturtle", DRESSED])
    try:
        page.wait_for_function(
            f"() => {view()} && !{view()}.store().recording.empty && {view()}.player.lastDrawn"
            f" && {view()}.player.lastDrawn.turtles === 1 && !{view()}.dirty",
            timeout=WAIT_MS,
        )
        assert page.evaluate(f"() => {view()}.player.marksDrawn") == 1
        canvas = shown(page)
        # The stamp: a red disc of radius 20 at page [-100 0], pixel (220, 240).
        assert tuple(canvas[240, 220]) == (220, 40, 35)
        assert tuple(canvas[240, 236]) == (220, 40, 35)
        assert tuple(canvas[240, 246]) == (255, 255, 255)
        # The turtle: a blue rocket at page [100 0] pointing east, its orange flame west.
        assert tuple(canvas[240, 420]) == (40, 70, 200)
        assert tuple(canvas[240, 392]) == (245, 130, 30)
        # The player and the kernel's PNG ink the same pixels.
        either, shared = ink_shared(page, canvas)
        assert either > 1500
        assert shared > 0.9
        assert page_errors(page) == []
    finally:
        page.close()


CROWD = """%%logo
repeat 300 [
  newturtle word "t repcount pu
  setpos list (30 * remainder repcount 20) - 285 (30 * int (repcount / 20)) - 210
  if 0 = remainder repcount 3 [setc "blue]
]
"""


def test_a_crowd_is_drawn_as_the_kernel_draws_it(browser: Any, lab: Lab) -> None:
    # From 200 turtles the player draws each look as one path (js/crowd.js).
    page = open_and_run(browser, lab, "crowd.ipynb", ["%load_ext mwturtle", CROWD])
    try:
        page.wait_for_function(
            f"() => {view()} && !{view()}.store().recording.empty && {view()}.player.lastDrawn"
            f" && {view()}.player.lastDrawn.turtles === 300 && !{view()}.dirty",
            timeout=WAIT_MS,
        )
        canvas = shown(page)
        either, shared = ink_shared(page, canvas)
        assert either > 300 * 40  # every turtle inks tens of pixels
        assert shared > 0.9
        # Both looks are there: a third of the turtles blue.
        blue = (canvas[:, :, 2] > 150) & (canvas[:, :, 0] < 100)
        assert blue.sum() > 100 * 20
        assert page_errors(page) == []
    finally:
        page.close()
