"""The page widget's download buttons in a real browser (JupyterLab, chromium): with the
playhead at tick 40 and the view zoomed in, each button downloads a file that opens: the PNG
decodes and shows the zoomed picture of tick 40, the SVG parses, the GIF has frames, and the
HTML player plays offline (no network request), opening at tick 40 and zoomed as the view
was, and says why the run ended; "seen from" a turtle, the PNG is the page from that turtle."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from mwturtle import Project
from mwturtle.views.layout import Viewport
from mwturtle.views.png import render_png
from mwturtle.views.svg import render_svg
from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import WAIT_MS, open_and_run, page_errors, view

SPIRAL = """newturtle "pen pd
launch [repeat 60 [fd repcount / 4 rt 12 wait 1 / 6]]"""
CELL = "%%logo --ticks 120\n" + SPIRAL
TICK, ZOOM = 40, 2.0


@pytest.fixture(scope="module")
def zoomed(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "exports.ipynb", ["%load_ext mwturtle", CELL])
    page.wait_for_function(f"() => {view()} && !{view()}.store().recording.empty", timeout=WAIT_MS)
    page.evaluate(f"() => {{ const v = {view()}; v.seek({TICK}); v.zoom({ZOOM}, 320, 240); }}")
    page.wait_for_function(f"() => {view()}.player.lastDrawn.tick === {TICK}", timeout=WAIT_MS)
    yield page
    page.close()


def download(page: Any, format: str, tmp_path: Path) -> tuple[str, bytes]:
    """Click a download button; give the file's suggested name and its bytes."""
    with page.expect_download(timeout=WAIT_MS) as info:
        page.locator(f".mwturtle-page button[data-export={format}]").first.click()
    saved = tmp_path / info.value.suggested_filename
    info.value.save_as(saved)
    return info.value.suggested_filename, saved.read_bytes()


def drawn_box(image: Image.Image) -> tuple[int, int, int, int]:
    """The box of the pixels that are not the page's white."""
    pixels = np.asarray(image.convert("RGB")).astype(int)
    ys, xs = np.nonzero((pixels < 235).any(axis=2))
    return int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())


def max_reach(svg: ET.Element) -> float:
    """How far the trails' points go from the picture's centre, in pixels."""
    far = 0.0
    for trail in svg.findall(".//{http://www.w3.org/2000/svg}path"):
        numbers = [float(n) for n in trail.get("d", "").replace("M", " ").replace("L", " ").split()]
        xs, ys = np.array(numbers[0::2]), np.array(numbers[1::2])
        far = max(far, float(np.hypot(xs - 320, ys - 240).max()))
    return far


def test_the_buttons_have_names(zoomed: Any) -> None:
    buttons = zoomed.locator(".mwturtle-page button[data-export]")
    assert buttons.count() == 4
    labels = [buttons.nth(index).get_attribute("aria-label") for index in range(4)]
    assert all(label and label.startswith("download") for label in labels)


def test_the_png_is_what_is_on_screen(zoomed: Any, tmp_path: Path) -> None:
    name, data = download(zoomed, "png", tmp_path)
    assert name == f"page1-tick{TICK}.png"
    image = Image.open(io.BytesIO(data))
    image.load()  # it decodes
    assert image.size == (640, 480)
    # The same run drawn by Python at tick 40 without the zoom: the download's drawing is
    # twice as large about the centre (the turtle's start, at the page's centre).
    project = Project()
    project.run(SPIRAL, ticks=120)
    plain = Image.open(io.BytesIO(render_png(project.page.recording, TICK, None)))
    x0, y0, x1, y1 = drawn_box(plain)
    zx0, zy0, zx1, zy1 = drawn_box(image)
    assert (zx1 - zx0) == pytest.approx(ZOOM * (x1 - x0), abs=6)
    assert (zy1 - zy0) == pytest.approx(ZOOM * (y1 - y0), abs=6)
    whole = Image.open(io.BytesIO(render_png(project.page.recording, None, None)))
    assert drawn_box(whole) != (x0, y0, x1, y1), "tick 40, not the last"


def test_the_svg_parses(zoomed: Any, tmp_path: Path) -> None:
    name, data = download(zoomed, "svg", tmp_path)
    assert name.endswith(".svg")
    root = ET.fromstring(data)
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert root.get("width") == "640"
    trails = root.findall(".//{http://www.w3.org/2000/svg}path")
    assert trails, "the trail is drawn"
    # Zoomed twice about the centre: the trail reaches twice as far from (320, 240) as the
    # same tick drawn by Python without the zoom.
    project = Project()
    project.run(SPIRAL, ticks=120)
    plain = ET.fromstring(render_svg(project.page.recording, TICK, None))
    reach = [max_reach(tree) for tree in (root, plain)]
    assert reach[0] == pytest.approx(ZOOM * reach[1], rel=0.02)


def test_the_gif_has_frames(zoomed: Any, tmp_path: Path) -> None:
    name, data = download(zoomed, "gif", tmp_path)
    assert name.endswith(".gif")
    image = Image.open(io.BytesIO(data))
    assert image.format == "GIF" and image.n_frames > 10
    image.seek(image.n_frames - 1)
    image.load()


def test_the_html_player_plays_offline(zoomed: Any, browser: Any, tmp_path: Path) -> None:
    name, _data = download(zoomed, "html", tmp_path)
    path = tmp_path / name
    offline = browser.new_page(viewport={"width": 900, "height": 800})
    requests: list[str] = []
    offline.on("request", lambda request: requests.append(request.url))
    errors: list[str] = []
    offline.on("pageerror", lambda error: errors.append(str(error)))
    try:
        offline.goto(path.as_uri())
        offline.wait_for_function(
            "() => window.mwturtleView && !window.mwturtleView.store().recording.empty",
            timeout=WAIT_MS,
        )
        offline.wait_for_function(
            f"() => window.mwturtleView.player.lastDrawn?.tick === {TICK}", timeout=WAIT_MS
        )
        scale = offline.evaluate("() => window.mwturtleView.player.viewport().scale")
        assert scale == pytest.approx(ZOOM), "zoomed as the view was"
        assert offline.locator("button[data-export]").count() == 0, "no kernel: no downloads"
        offline.evaluate("() => window.mwturtleView.act('play')")
        offline.wait_for_function(
            "() => window.mwturtleView.player.lastDrawn?.tick === 120", timeout=WAIT_MS
        )
        status = offline.locator(".mwturtle-status").inner_text()
        assert "ended: nothing moves after tick" in status
        assert requests == [path.as_uri()], "nothing but the file itself was asked for"
        assert errors == []
    finally:
        offline.close()
    assert page_errors(zoomed) == []


def test_the_png_is_seen_from_the_observer_chosen(zoomed: Any, tmp_path: Path) -> None:
    """"seen from pen": the download is the page from the turtle, still zoomed and at tick
    40, as Python draws it; the page again afterwards."""
    figure = zoomed.locator(".mwturtle-page").first
    seen_from = figure.locator("select[data-control=observer]")
    seen_from.select_option(label="pen")
    try:
        zoomed.wait_for_function(f"() => {view()}.player.observer === 0", timeout=WAIT_MS)
        assert zoomed.evaluate(f"() => {view()}.player.viewport().scale") == pytest.approx(ZOOM)
        _name, data = download(zoomed, "png", tmp_path)
    finally:
        seen_from.select_option(label="page")
    project = Project()
    project.run(SPIRAL, ticks=120)
    recording = project.page.recording
    zoom = Viewport(640, 480, ZOOM, 0.0, 0.0)  # zoomed about the canvas's centre
    image = np.asarray(Image.open(io.BytesIO(data)).convert("L"), dtype=float)

    def unlike(observer: int | None) -> int:
        """How many pixels differ from Python's picture seen from `observer`."""
        drawn = Image.open(io.BytesIO(render_png(recording, TICK, observer, viewport=zoom)))
        return int((np.abs(np.asarray(drawn.convert("L"), dtype=float) - image) > 40).sum())

    print(f"seen from pen: {unlike(0)} pixels unlike Python's, {unlike(None)} the page's")
    assert unlike(0) == 0 and unlike(None) > 500, (unlike(0), unlike(None))
    assert page_errors(zoomed) == []
