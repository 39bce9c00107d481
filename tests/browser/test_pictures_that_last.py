"""Pictures that last, in a real browser, in JupyterLab and in Notebook 7: a figure keeps the
page as its cell left it whatever later cells do, and a notebook run, saved, its kernel
shut down and reopened shows every figure (the PNG) and no "Error displaying widget"."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import (
    PIXELS,
    WAIT_MS,
    open_and_run,
    page_errors,
    view,
)

E5 = "%%logo --ticks 90\n" + (
    Path(__file__).resolve().parents[2] / "examples" / "e5_transfix.logo"
).read_text(encoding="utf-8")
TRANSFIX = "%%logo\ngray, transfix"
CELLS = ["%load_ext mwturtle", E5, TRANSFIX]
FIGURES = 2

NOTEBOOK = "window.jupyterapp.shell.currentWidget"
SHOWN = """() => [...document.querySelectorAll('img.mwturtle-static')]
              .filter((image) => image.offsetParent !== null && image.naturalWidth > 0).length"""


@pytest.fixture(params=["lab", "notebook7"])
def server(request: pytest.FixtureRequest) -> Lab:
    return request.getfixturevalue(request.param)


def wait_for_views(page: Any, count: int) -> None:
    page.wait_for_function(
        f"() => {NOTEBOOK}.node.querySelectorAll('.mwturtle-page').length === {count} && "
        + " && ".join(f"{view(index)}.player.lastDrawn" for index in range(count)),
        timeout=WAIT_MS,
    )
    page.wait_for_function(
        " && ".join(f"!{view(index)}.dirty" for index in range(count)).join(["() => ", ""]),
        timeout=WAIT_MS,
    )


def test_an_earlier_figure_keeps_its_own_view_after_a_transfix(browser: Any, server: Lab) -> None:
    page = open_and_run(browser, server, "e5_transfix.ipynb", CELLS)
    try:
        wait_for_views(page, FIGURES)
        chosen = "(index) => {VIEW}.observerSelect.selectedOptions[0].textContent"
        first = page.evaluate(chosen.replace("{VIEW}", view(0)), 0)
        second = page.evaluate(chosen.replace("{VIEW}", view(1)), 1)
        assert (first, second) == ("page", "gray")
        assert page.evaluate(f"() => {view(0)}.tick") == 90
        assert page.evaluate(PIXELS, 0)["points"] != page.evaluate(PIXELS, 1)["points"]
        # While the widgets run, their static PNGs are hidden (one picture per cell).
        assert page.locator("img.mwturtle-static").count() == FIGURES
        assert page.evaluate(SHOWN) == 0
        assert page_errors(page) == []
    finally:
        page.close()


def test_saved_and_reopened_without_the_kernel_every_figure_shows(
    browser: Any, server: Lab
) -> None:
    name = "saved.ipynb"
    page = open_and_run(browser, server, name, CELLS)
    try:
        wait_for_views(page, FIGURES)
        page.evaluate("() => window.jupyterapp.commands.execute('docmanager:save')")
        page.wait_for_function(f"() => !{NOTEBOOK}.context.model.dirty", timeout=WAIT_MS)
        page.evaluate(f"() => {NOTEBOOK}.sessionContext.shutdown()")
        page.wait_for_function(f"() => !{NOTEBOOK}.sessionContext.session", timeout=WAIT_MS)
    finally:
        page.close()
    saved = json.loads((server.root / name).read_text())
    for cell in saved["cells"][1:]:
        static, live = cell["outputs"]
        assert {"image/png", "text/html"} <= set(static["data"])
        assert "application/vnd.jupyter.widget-view+json" in live["data"]

    reopened = browser.new_page(viewport={"width": 1280, "height": 1000})
    try:
        reopened.goto(server.url(name), wait_until="domcontentloaded")
        reopened.wait_for_function("() => window.jupyterapp !== undefined", timeout=WAIT_MS)
        # The widget manager gave up on the models (a new kernel has none of them) ...
        reopened.wait_for_function(
            "() => document.body.textContent.includes('model not found')", timeout=WAIT_MS
        )
        # ... and every figure shows as its PNG, with no error in sight.
        reopened.wait_for_function(f"() => ({SHOWN})() === {FIGURES}", timeout=WAIT_MS)
        visible = reopened.evaluate("() => document.body.innerText")
        assert "Error displaying widget" not in visible
        assert "Loading widget" not in visible
    finally:
        reopened.close()


def test_an_untrusted_notebook_from_disk_shows_every_figure(browser: Any, server: Lab) -> None:
    # The tour as committed: outputs, no widget state, signed by no one (so untrusted).
    tour = Path(__file__).resolve().parents[2] / "notebooks" / "00-tour.ipynb"
    name = "tour-from-disk.ipynb"
    (server.root / name).write_text(tour.read_text(encoding="utf-8"), encoding="utf-8")
    figures = sum(
        "application/vnd.jupyter.widget-view+json" in output.get("data", {})
        for cell in json.loads(tour.read_text(encoding="utf-8"))["cells"]
        for output in cell.get("outputs", [])
    )
    page = browser.new_page(viewport={"width": 1280, "height": 1000})
    try:
        page.goto(server.url(name), wait_until="domcontentloaded")
        page.wait_for_function("() => window.jupyterapp !== undefined", timeout=WAIT_MS)
        page.wait_for_function(f"() => ({SHOWN})() === {figures}", timeout=WAIT_MS)
        trusted = f"() => [...{NOTEBOOK}.content.widgets].some((cell) => cell.model.trusted)"
        assert page.evaluate(trusted) is False
        visible = page.evaluate("() => document.body.innerText")
        assert "Error displaying widget" not in visible
    finally:
        page.close()
