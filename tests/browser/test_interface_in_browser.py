"""The interface made in Logo, in a real browser (JupyterLab, chromium): a `newslider "g`
made in a cell appears, and moving it reshapes the projectile's parabola (on the recording
and on the picture); a text box shows the velocity of the tick shown, as the playhead is
scrubbed; `announce` is a banner; a button's click runs its list in the kernel. A slider
move on E9 (1 500 ticks) is timed (printed, not asserted: bench/README.md)."""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from typing import Any

import pytest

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

PROJECTILE = """%%logo --ticks 200
newslider "g [0 0.05 0.01]
to field
output list 0 minus g
end
newturtle "ball setpos [-250 -100] pd setvelocity [2 2]
newbutton "launch [setvelocity [0 3]]
newtext "readout
forever [settext "readout velocity]
announce [thrown!]"""

E9 = """%%logo --ticks 1500
newslider "k [0.5 1.5 1]
to gravity :who :whom
  let [vector v-diff ask :who [pos] ask :whom [pos]
       distance v-magnitude :vector
       direction v-unit :vector
       acceleration k * (ask :who [mass]) / (:distance * :distance)]
  output v-mul :acceleration :direction
end
to field
  if who = "earth [output gravity "sun "earth]
  if who = "sun   [output gravity "earth "sun]
end
newturtle "sun setmass 200 setpos [-50 0] setvelocity [0 -0.4714] setc "orange pd
newturtle "earth setmass 100 setpos [100 0] setvelocity [0 0.9428] pd"""

INTERFACE = ".mwturtle-page .mwturtle-controls-interface"


@pytest.fixture(scope="module")
def projectile(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "interface.ipynb", ["%load_ext mwturtle", PROJECTILE])
    page.wait_for_function(f"() => {view()} && !{view()}.store().recording.empty", timeout=WAIT_MS)
    yield page
    page.close()


def ball_height(page: Any, tick: int) -> float:
    """The ball's y at `tick` in the recording the browser holds."""
    return page.evaluate(
        f"""() => {{ const r = {view()}.store().recording;
                    const [start] = r.rowRange(r.frameIndexAt({tick}));
                    return r.column('rows', 'y')[start]; }}"""
    )


def top_of_trail(page: Any) -> int:
    """The topmost drawn pixel row of the first canvas (the parabola's apex, near the ball)."""
    page.wait_for_function(f"() => !{view()}.dirty", timeout=WAIT_MS)
    return min(y for _x, y, *_colour in page.evaluate(PIXELS, 0)["points"])


def readout(page: Any) -> str:
    return page.locator(f"{INTERFACE} output[data-control='text:readout']").first.inner_text()


def seek(page: Any, tick: int) -> None:
    page.evaluate(f"() => {view()}.seek({tick})")
    page.wait_for_function(f"() => {view()}.player.lastDrawn.tick === {tick}", timeout=WAIT_MS)


def test_a_slider_made_in_a_cell_appears_readable_at_900_px(projectile: Any) -> None:
    page = projectile
    page.set_viewport_size({"width": 900, "height": 1000})
    track = page.locator(f"{INTERFACE} input[data-control='slider:g']").first
    assert [track.get_attribute(key) for key in ("min", "max", "step", "type")] == [
        "0",
        "0.05",
        "0.00001",
        "range",
    ]
    assert track.input_value() == "0.01"
    assert page.locator(f"{INTERFACE} input[data-entry='slider:g']").first.input_value() == "0.01"
    assert track.evaluate("input => input.getBoundingClientRect().width") >= 150
    vx = page.locator(".mwturtle-page .mwturtle-controls-initial input[data-control=vx]").first
    assert vx.evaluate("input => input.getBoundingClientRect().width") >= 150, "not a dot"
    page.set_viewport_size({"width": 1280, "height": 1000})


def test_a_text_box_follows_the_playhead(projectile: Any) -> None:
    page = projectile
    shown = {}
    for tick in (50, 150, 10):
        seek(page, tick)
        page.wait_for_function(
            f"() => {view()}.controls.input('text:readout').textContent.startsWith('2 ')",
            timeout=WAIT_MS,
        )
        shown[tick] = readout(page)
    # The process writes the velocity before the tick's dynamics step: after tick - 1 steps.
    for tick, text in shown.items():
        vx, vy = text.split()
        assert vx == "2" and float(vy) == pytest.approx(2 - (tick - 1) * 0.01, abs=1e-9), tick


def test_announce_shows_a_banner(projectile: Any) -> None:
    page = projectile
    banner = page.locator(".mwturtle-page .mwturtle-announce").first
    assert banner.is_visible() and "thrown!" in banner.inner_text()
    banner.locator("button").click()
    assert not banner.is_visible(), "dismissed"
    output = page.locator(".jp-OutputArea-output").filter(has_text="thrown!")
    assert output.count() >= 1, "printed in the cell too"


def test_moving_the_slider_reshapes_the_parabola(projectile: Any) -> None:
    page = projectile
    seek(page, 200)
    assert ball_height(page, 200) == pytest.approx(-100 + 400 - 0.01 * 200 * 201 / 2, abs=1e-3)
    top_before = top_of_trail(page)
    generation = page.evaluate(f"() => {view()}.dataGeneration")
    entry = page.locator(f"{INTERFACE} input[data-entry='slider:g']").first
    entry.fill("0.02")
    entry.press("Tab")
    page.wait_for_function(
        f"() => {view()}.dataGeneration > {generation} && {view()}.player.lastDrawn",
        timeout=WAIT_MS,
    )
    seek(page, 200)
    assert ball_height(page, 200) == pytest.approx(-100 + 400 - 0.02 * 200 * 201 / 2, abs=1e-3)
    # The apex went down from y = 99 to y = -1 (page units, a pixel each here): so does the
    # topmost drawn pixel (the turtle drawn at the old apex stood a few pixels above it).
    drop = top_of_trail(page) - top_before
    assert 70 < drop < 115, drop
    said = kernel_says(page, PROJECT + "print(project.run('print g'))")
    assert said.strip() == "0.02"
    assert page_errors(page) == []


def test_a_button_click_runs_its_list_in_the_kernel(projectile: Any) -> None:
    page = projectile
    sent = page.evaluate(f"() => {view()}.store().recording.version")
    page.locator(f"{INTERFACE} button[data-control='button:launch']").first.click()
    page.wait_for_function(f"() => {view()}.store().recording.version > {sent}", timeout=WAIT_MS)
    said = kernel_says(
        page, PROJECT + "print(project.log[-1].source, project.page.turtles['ball'].velocity)"
    )
    assert said.strip() == "run [setvelocity [0 3]] (0.0, 3.0)"  # logged as a list, run
    assert page_errors(page) == []


SLIDER_TIMES = (
    "from mwturtle.notebook.lifecycle import on_screen; "
    "print([(e['wall'], e['cpu']) for _c, w in on_screen._shown.values() "
    "for e in w.live_log.entries if e.get('type') == 'slider'])"
)


def test_a_slider_move_on_e9_is_timed(browser: Any, lab: Lab) -> None:
    page = open_and_run(browser, lab, "e9_slider.ipynb", ["%load_ext mwturtle", E9])
    page.wait_for_function(f"() => {view()} && {view()}.player.lastDrawn", timeout=WAIT_MS)
    times = []
    for value in ("1.1", "0.9", "1.05"):
        generation = page.evaluate(f"() => {view()}.dataGeneration")
        entry = page.locator(f"{INTERFACE} input[data-entry='slider:k']").first
        entry.fill(value)
        started = time.perf_counter()
        entry.press("Tab")  # the value is sent as the entry loses focus
        page.wait_for_function(
            f"() => {view()}.dataGeneration > {generation} && {view()}.player.lastDrawn"
            f" && {view()}.player.lastDrawn.tick === 1500",
            timeout=WAIT_MS,
        )
        times.append(time.perf_counter() - started)
        assert page.evaluate(f"() => {view()}.store().recording.lastTick") == 1500
    shown = ", ".join(f"{elapsed * 1000:.0f}" for elapsed in times)
    # The kernel's part of each move: its wall and CPU seconds handling the slider message
    # (the widget's live log, notebook/live.py).
    handled = kernel_says(page, PROJECT + SLIDER_TIMES)
    print(
        f"\nE9 (1 500 ticks): a slider move recomputed and redrawn in {shown} ms; "
        f"the kernel's handling (wall s, CPU s): {handled.strip()}; "
        f"load average {os.getloadavg()[0]:.1f}"
    )
    assert page_errors(page) == []
    page.close()
