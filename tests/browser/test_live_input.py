"""Input while a page plays, in JupyterLab and chromium: arrow keys pressed on the canvas
steer a turtle (its path on the kernel's recording turns where they were pressed), a click
on a turtle runs its click instruction, a slider's recomputation replays the logged keys at
their ticks (the same path), and Play at the end of a run with only a field goes on."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from typing import Any

import pytest

from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import (
    PROJECT,
    WAIT_MS,
    kernel_says,
    open_and_run,
    page_errors,
    view,
)
from tests.browser.test_readchar_in_browser import stalled, wait_for_tick

STEER = """%%logo --ticks 1
to steer :key
if :key = char 28 [lt 90]
if :key = char 29 [rt 90]
end
make "clicks 0
newturtle "knob setpos [150 100] setclick "knob [make "clicks :clicks + 1]
newturtle "car pd
forever [fd 1 if key? [steer readchar]]"""
FALLING = """%%logo --project falling --ticks 30
to field
output [0 -0.02]
end
newturtle "ball pd setvelocity [2 1]"""
PATH = (
    PROJECT
    + "import json; rec = project.page.recording; car = rec.index_of('car'); frames = "
    "[rec.frame_at(t) for t in range(rec.last_tick + 1)]; "
    "print(json.dumps([[round(float(f.x[list(f.turtle).index(car)]), 3), "
    "round(float(f.y[list(f.turtle).index(car)]), 3)] for f in frames]))"
)


def path(page: Any) -> list[list[float]]:
    """The car's page position at every tick the kernel's recording holds."""
    return json.loads(kernel_says(page, PATH))


def wait_tick(page: Any, at_least: int) -> None:
    wait_for_tick(page, f"v.tick >= {at_least}", f"tick {at_least}")


def wait_heading(page: Any, heading: float) -> None:
    """Wait until the kernel's car heads `heading` (a key was read), as the page plays."""
    deadline = time.monotonic() + WAIT_MS / 1000
    code = PROJECT + "print(project.page.turtles['car'].pose.heading)"
    while time.monotonic() < deadline:
        if float(kernel_says(page, code)) == heading:
            return
        time.sleep(0.2)
    pytest.fail(stalled(page, f"the car to head {heading}"))


@pytest.fixture(scope="module")
def live_page(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "live.ipynb", ["%load_ext mwturtle", STEER, FALLING])
    page.wait_for_function(
        f"() => {view()} && !{view()}.store().recording.empty && {view(1)}", timeout=WAIT_MS
    )
    yield page
    page.close()


def test_arrow_keys_steer_a_turtle_and_a_click_runs_a_turtle_s_instruction(live_page: Any) -> None:
    page = live_page
    figure = page.locator(".mwturtle-page").first
    assert page.evaluate(f"() => {view()}.store().listens") is True, "key? ran: it listens"
    figure.locator("button[data-action=play]").click()
    canvas = figure.locator("canvas.mwturtle-canvas")
    canvas.click(position={"x": 600, "y": 460})  # the keyboard focus; nobody there
    assert page.evaluate("() => document.activeElement?.classList.contains('mwturtle-canvas')")
    wait_tick(page, 30)
    pressed_at = page.evaluate(f"() => Math.floor({view()}.tick)")  # the tick on screen
    page.keyboard.press("ArrowLeft")
    wait_tick(page, 80)
    # The second once the first was read: at load the playhead Playwright sees lags the
    # kernel, and two keys reaching it in one tick are read in one tick.
    wait_heading(page, 270)
    page.keyboard.press("ArrowLeft")
    wait_heading(page, 180)
    wait_tick(page, 130)
    # The knob at page (150, 100): on the 640x480 canvas at scale 1, pixel (470, 140).
    canvas.click(position={"x": 470, "y": 140})
    wait_tick(page, 160)
    figure.locator("button[data-action=play]").click()  # pause
    assert kernel_says(page, PROJECT + "print(project.run('print :clicks'))").strip() == "1"
    heading = kernel_says(page, PROJECT + "print(project.page.turtles['car'].pose.heading)")
    assert float(heading) == 180, "two lefts: west, then south"
    steered = path(page)
    turns = [tick for tick in range(2, len(steered)) if steered[tick][0] != steered[tick - 1][0]]
    assert turns, "the car left the y axis"
    first_turn = turns[0] - 1  # it went west from the tick after the key was read
    assert pressed_at < first_turn <= 80 + 20, f"the left came after it was pressed: {first_turn}"
    print(f"a key pressed at tick {pressed_at} on screen acted at tick {first_turn}")
    west = steered[first_turn + 5]
    assert west[0] < 0 and west[1] == steered[first_turn][1], "then it went west"
    assert steered[-1][1] < steered[-30][1], "and after the second left, south"
    assert page_errors(page) == []


def test_a_recomputation_replays_the_keys_at_their_ticks(live_page: Any) -> None:
    page = live_page
    before = path(page)
    assert any(x < 0 for x, _y in before), "the keys of the test before steered it"
    generation = page.evaluate(f"() => {view()}.dataGeneration")
    figure = page.locator(".mwturtle-page").first
    figure.locator("select[data-control=turtle]").select_option(label="knob")
    mass = figure.locator(".mwturtle-controls-initial input[data-control=mass]")
    mass.fill("3")
    mass.press("Tab")  # committed: the run is recomputed from tick 0
    page.wait_for_function(
        f"() => {view()}.dataGeneration > {generation} && !{view()}.store().recording.empty",
        timeout=WAIT_MS,
    )
    mass_now = kernel_says(page, PROJECT + "print(project.initial_state()['knob']['mass'])")
    assert mass_now.strip() in ("3", "3.0")
    after = path(page)
    assert after[: len(before)] == before, "the same path: the keys acted at the same ticks"


def test_play_at_the_end_of_a_field_only_run_goes_on(live_page: Any) -> None:
    page = live_page
    falling = view(1)
    assert page.evaluate(f"() => [{falling}.tick, {falling}.store().live]") == [30, True]
    page.locator(".mwturtle-page").nth(1).locator("button[data-action=play]").click()
    page.wait_for_function(f"() => {falling}.store().recording.lastTick > 60", timeout=WAIT_MS)
    tick = page.evaluate(f"() => {falling}.tick")
    assert tick >= 30, "it went on from tick 30, not from the start"
    page.locator(".mwturtle-page").nth(1).locator("button[data-action=play]").click()
    said = kernel_says(
        page, "ip = get_ipython(); m = ip.magics_manager.registry['LogoMagics']; "
        "print(m.project('falling').page.tick)"
    )
    assert int(said) > 60, "the kernel ran the field on"
    assert page_errors(page) == []
