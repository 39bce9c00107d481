"""The widget's seams in a real browser: the controls the kernel declares are what the page
shows (and what the slider test of test_notebook_in_browser.py uses), and the playhead is
the `tick` trait: the kernel's widget follows play, pause and the timeline, and setting it
from Python moves the view."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import (
    WAIT_MS,
    kernel_says,
    open_and_run,
    page_errors,
    view,
)

E7 = """%%logo --ticks 300
to field
output [0 -0.01]
end
newturtle "a setpos [-250 -100] pd setvelocity [2 1]
newturtle "b setpos [-250 -100] pd setvelocity [2 0.5]"""

WIDGET = (
    "import gc\nfrom mwturtle.notebook.widget import PageWidget\n"
    "(widget,) = [w for w in gc.get_objects() if isinstance(w, PageWidget) and w.comm]\n"
)


def kernel_tick(page: Any) -> int:
    return int(kernel_says(page, WIDGET + "print(widget.tick)"))


@pytest.fixture(scope="module")
def e7_page(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "seams.ipynb", ["%load_ext mwturtle", E7])
    page.wait_for_function(f"() => {view()} && !{view()}.store().recording.empty", timeout=WAIT_MS)
    yield page
    page.close()


def test_the_page_shows_the_controls_the_kernel_declares(e7_page: Any) -> None:
    page = e7_page
    declared = kernel_says(page, WIDGET + "print([spec['name'] for spec in widget.controls])")
    assert declared.strip() == "['observer', 'turtle', 'vx', 'vy', 'mass']"
    shown = page.eval_on_selector_all(
        ".mwturtle-page [data-group] [data-control]",
        "nodes => nodes.map(n => [n.closest('[data-group]').dataset.group, n.dataset.control])",
    )
    assert shown == [
        ["view", "observer"],
        ["initial", "turtle"],
        ["initial", "vx"],
        ["initial", "vy"],
        ["initial", "mass"],
    ]
    vy = page.locator(".mwturtle-page .mwturtle-controls-initial input[data-control=vy]")
    assert vy.get_attribute("step") == "0.01" and vy.get_attribute("aria-label") == "vy"
    assert vy.input_value() == "1"
    page.select_option(".mwturtle-page select[data-control=turtle]", label="b")
    assert vy.input_value() == "0.5", "the value of the turtle chosen, without the kernel"
    observer = page.locator(".mwturtle-page .mwturtle-controls select[data-control=observer]")
    assert observer.evaluate("select => [...select.options].map(o => o.textContent)") == [
        "page",
        "a",
        "b",
    ]


def test_the_kernel_follows_the_playhead_and_can_seek(e7_page: Any) -> None:
    page = e7_page
    assert kernel_tick(page) == 300, "a new figure is at its cell's tick"
    page.click(".mwturtle-page button[data-action=reset]")
    page.wait_for_function(f"() => {view()}.tick === 0", timeout=WAIT_MS)
    page.wait_for_function(
        f"() => {view()}.model.get('tick') === 0", timeout=WAIT_MS
    )
    assert kernel_tick(page) == 0, "reset: exactly"
    page.select_option(".mwturtle-page select[data-control=speed]", "30")
    page.click(".mwturtle-page button[data-action=play]")
    page.wait_for_function(f"() => {view()}.tick >= 20", timeout=WAIT_MS)
    while_playing = kernel_tick(page)
    assert 0 < while_playing < 300, "the kernel's widget follows while playing"
    page.click(".mwturtle-page button[data-action=play]")  # pause
    stopped = page.evaluate(f"() => Math.floor({view()}.tick)")
    assert page.evaluate(f"() => {view()}.playing") is False
    assert kernel_tick(page) == stopped >= while_playing, "paused: exactly where it stopped"
    page.evaluate(
        f"""() => {{ const timeline = {view()}.timeline;
                    timeline.value = '17'; timeline.dispatchEvent(new Event('input')); }}"""
    )
    assert kernel_tick(page) == 17, "the timeline: exactly"
    kernel_says(page, WIDGET + "widget.tick = 250")  # Python seeks
    page.wait_for_function(
        f"() => {view()}.tick === 250 && {view()}.player.lastDrawn.tick === 250",
        timeout=WAIT_MS,
    )
    assert kernel_tick(page) == 250
    assert page_errors(page) == []
