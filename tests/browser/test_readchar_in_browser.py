"""`readchar` waits for a key in a process on a playing page, in JupyterLab and chromium:
the process sleeps while the page plays (nothing read, the process alive), each key pressed
on the canvas is read at the tick it reaches the kernel and steers the turtle (its recorded
path turns there), and a slider's recomputation reads the same keys at the same ticks: the
same path. A wait for the playhead that fails says what the view and the kernel last did
(js/livelog.js, notebook/live.py): a stall tells whether a request went unanswered, an
answer was not taken, or the view stopped playing."""

from __future__ import annotations

import json
import time
from collections.abc import Iterator
from typing import Any

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import (
    PROJECT,
    WAIT_MS,
    kernel_says,
    open_and_run,
    page_errors,
    view,
)

# No ticks in the cell: there a process's readchar would read the cell's input box (lines
# are typed while a cell runs); the widget's live ticks have only the canvas's keys.
READER = """%%logo
make "got []
newslider "unused [0 10 5]
newturtle "reader pd
forever [fd 1]
launch [repeat 3 [make "key readchar make "got lput list ticks :key :got
  if :key = char 28 [lt 90] if :key = char 29 [rt 90]]]"""
GOT = (
    PROJECT
    + "import json; from mwturtle.runtime.variables import value_of; "
    "print(json.dumps([list(item) for item in value_of(project.interpreter.variables, 'got')]))"
)


PATH = (
    PROJECT
    + "import json; rec = project.page.recording; "
    "frames = [rec.frame_at(t) for t in range(rec.last_tick + 1)]; "
    "print(json.dumps([[round(float(f.x[0]), 3), round(float(f.y[0]), 3)] for f in frames]))"
)
INTERFACE = ".mwturtle-page .mwturtle-controls-interface"
# The kernel's side of the live log (notebook/live.py): what the widget took and sent.
KERNEL_LOG = (
    "import json; from mwturtle.notebook.lifecycle import on_screen; "
    "print(json.dumps([list(w.live_log.entries)[-40:] for _cell, w in on_screen._shown.values()]))"
)
LOG_SECONDS = 30  # how long the diagnosis waits for the kernel's log (a busy kernel: none)


def stalled(page: Any, what: str) -> str:
    """Why a wait for the playhead failed: the view's state, the last messages it sent and
    took (js/livelog.js), and the kernel's log of the same (if it answers)."""
    state = page.evaluate(f"() => {view()}.liveLog.state()")
    browser = page.evaluate(f"() => {view()}.liveLog.since().slice(-40)")
    kernel = page.evaluate(
        """async ([code, seconds]) => {
             const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
             let text = '';
             const future = kernel.requestExecute({code, silent: false, store_history: false});
             future.onIOPub = (m) => {
               if (m.header.msg_type === 'stream') text += m.content.text;
             };
             const late = new Promise((done) => setTimeout(() => done('none'), seconds * 1000));
             return await Promise.race([future.done.then(() => text), late]); }""",
        [KERNEL_LOG, LOG_SECONDS],
    )
    return (
        f"the playhead stalled waiting for {what}\nview: {json.dumps(state)}\n"
        f"view's log: {json.dumps(browser)}\nkernel's log: {kernel}"
    )


def wait_for_tick(page: Any, condition: str, what: str) -> None:
    """Wait for the view's `condition` (JS on `v`, the view); on a stall, say in what state."""
    try:
        page.wait_for_function(
            f"() => {{ const v = {view()}; return {condition}; }}", timeout=WAIT_MS
        )
    except PlaywrightTimeout:
        pytest.fail(stalled(page, what))


def read_keys(page: Any, count: int, key: str) -> list[list[Any]]:
    """What the process has read once it has read `count` keys (the kernel asked again
    while the page plays; a bound of WAIT_MS, then the stall's state)."""
    deadline = time.monotonic() + WAIT_MS / 1000
    while time.monotonic() < deadline:
        read = got(page)
        if len(read) >= count:
            return read
        time.sleep(0.2)
    pytest.fail(stalled(page, f"the process to read {key} (key {count})"))


def path(page: Any) -> list[list[float]]:
    """The reader's page position at every tick the kernel's recording holds."""
    return json.loads(kernel_says(page, PATH))


def got(page: Any) -> list[list[Any]]:
    """What the process has read: [tick, key] for each key."""
    return json.loads(kernel_says(page, GOT))


@pytest.fixture(scope="module")
def reading(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "readchar.ipynb", ["%load_ext mwturtle", READER])
    page.wait_for_function(f"() => {view()} && !{view()}.store().recording.empty", timeout=WAIT_MS)
    yield page
    page.close()


def test_a_process_waits_for_the_keys_pressed_on_the_canvas(reading: Any) -> None:
    page = reading
    figure = page.locator(".mwturtle-page").first
    figure.locator("button[data-action=play]").click()
    figure.locator("canvas.mwturtle-canvas").click(position={"x": 600, "y": 460})  # the focus
    wait_for_tick(page, "v.tick >= 60", "tick 60, before any key")
    assert page.evaluate(f"() => {view()}.store().listens") is True, "readchar ran: it listens"
    assert got(page) == [], "no key yet: the process waits, the page plays on"
    assert "live" in figure.locator(".mwturtle-status").inner_text()
    # Each key once the one before was read: at load the playhead Playwright sees lags the
    # kernel by many ticks, and two keys that reach the kernel in one tick are read in it.
    for count, key in enumerate(("ArrowLeft", "ArrowRight", "ArrowUp"), start=1):
        page.keyboard.press(key)
        tick = read_keys(page, count, key)[-1][0]
        wait_for_tick(page, f"v.tick >= {tick + 10}", f"tick {tick + 10}, after {key}")
    read = got(page)
    assert [key for _tick, key in read] == [chr(28), chr(29), chr(30)]  # the arrows' characters
    ticks = [tick for tick, _key in read]
    assert 60 < ticks[0] < ticks[1] < ticks[2], "each at the tick its key came"
    # The path turned where the keys were read: north, west after the left, north again
    # after the right (the up arrow turns nothing).
    steered = path(page)
    first, second, _third = ticks
    assert steered[first - 1][0] == steered[0][0] == 0, "north until the first key"
    assert steered[second - 1][0] < steered[first][0] <= 0, "west between the two"
    assert steered[-1][0] == steered[second][0] and steered[-1][1] > steered[second][1]
    # A slider's move recomputes from tick 0: the same keys at the same ticks, the same path.
    figure.locator("button[data-action=play]").click()  # pause
    generation = page.evaluate(f"() => {view()}.dataGeneration")
    entry = page.locator(f"{INTERFACE} input[data-entry='slider:unused']").first
    entry.fill("7")
    entry.press("Tab")  # committed: the run is recomputed
    page.wait_for_function(
        f"() => {view()}.dataGeneration > {generation} && !{view()}.store().recording.empty",
        timeout=WAIT_MS,
    )
    assert kernel_says(page, PROJECT + "print(project.run('print unused'))").strip() == "7"
    assert got(page) == read
    assert path(page)[: len(steered)] == steered
    assert page_errors(page) == []
