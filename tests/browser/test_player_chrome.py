"""The player as part of Jupyter, in a real JupyterLab: the status line reads in the dark
theme (contrast from the computed styles), the canvas follows a 700 px panel (no horizontal
scroll), space plays and pauses, a zoomed trail keeps its width in canvas pixels, every
control has an accessible name (by the DOM's rules, and in Chromium's own accessibility tree);
and the offline HTML player and Notebook 7 have the same chrome."""

from __future__ import annotations

import io
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from PIL import Image

from mwturtle import Project
from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import WAIT_MS, open_and_run, page_errors, view

LINE = """%%logo
newturtle "t setpensize 3 pd right 90 forward 200 ht"""
E7 = """%%logo --ticks 300
to field
output [0 -0.01]
end
newturtle "a setpos [-250 -100] pd setvelocity [2 1]
newturtle "b setpos [-250 -100] pd setvelocity [2 0.5]"""

# WCAG's contrast ratio of an element's text on what lies under it: the computed colours,
# each background composed over those of its ancestors (alpha included), from the page's.
CONTRAST = """(element) => {
  const parse = (text) => {
    const parts = text.match(/[\\d.]+/g).map(Number);
    return [parts[0], parts[1], parts[2], parts.length > 3 ? parts[3] : 1];
  };
  const over = ([r, g, b, a], under) => [r, g, b].map((c, i) => c * a + under[i] * (1 - a));
  const chain = [];
  for (let node = element; node; node = node.parentElement) {
    chain.push(parse(getComputedStyle(node).backgroundColor));
  }
  let under = [255, 255, 255];
  for (const layer of chain.reverse()) under = over(layer, under);
  const ink = over(parse(getComputedStyle(element).color), under);
  const luminance = (rgb) => {
    const [r, g, b] = rgb.map((v) => {
      const c = v / 255;
      return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
    });
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  };
  const [high, low] = [luminance(ink), luminance(under)].sort((a, b) => b - a);
  return {ratio: (high + 0.05) / (low + 0.05), ink, under};
}"""

# The n-th figure of the notebook in front.
FIGURE = "window.jupyterapp.shell.currentWidget.node.querySelectorAll('.mwturtle-page')[INDEX]"

# The accessible name of each control in the figure, as the DOM gives it (aria-label,
# aria-labelledby, a <label>, the text, the title): [tag, name] for each.
NAMES = """(root) => [
  ...root.querySelectorAll('button, select, input, textarea, output, canvas, [tabindex]')
].map((node) => {
  const labelled = (node.getAttribute('aria-labelledby') || '').split(/\\s+/).filter(Boolean)
    .map((id) => document.getElementById(id)?.textContent || '').join(' ');
  const label = node.labels && node.labels.length ? node.labels[0].textContent : '';
  const name = node.getAttribute('aria-label') || labelled || label || node.textContent
    || node.title || '';
  const action = node.dataset.action ? `[${node.dataset.action}]` : '';
  return [node.tagName.toLowerCase() + action, name.trim()];
})"""

# The roles a user operates or reads as one thing: each needs a name of its own.
NAMED_ROLES = {
    *("button", "checkbox", "combobox", "group", "image", "img", "link", "list", "listbox"),
    *("radio", "slider", "spinbutton", "switch", "textbox"),
}


def accessibility_tree(page: Any, element: str) -> list[tuple[str, str]]:
    """Chromium's own accessibility tree under the element `element` (a JS expression):
    (role, computed name) of each node it does not ignore."""
    session = page.context.new_cdp_session(page)
    try:
        session.send("Accessibility.enable")
        found = session.send("Runtime.evaluate", {"expression": element})
        tree = session.send("Accessibility.queryAXTree", {"objectId": found["result"]["objectId"]})
    finally:
        session.detach()
    return [
        (node["role"]["value"], str(node.get("name", {}).get("value", "")).strip())
        for node in tree["nodes"]
        if not node.get("ignored")
    ]


def assert_every_control_named(page: Any, element: str) -> list[tuple[str, str]]:
    """Every node of a role that needs a name has one, in Chromium's tree; the icons are
    not in it (the button carries the name)."""
    tree = accessibility_tree(page, element)
    unnamed = [role for role, name in tree if role in NAMED_ROLES and not name]
    assert unnamed == [], tree
    assert not any(role in {"graphics-document", "svg", "SVGRoot"} for role, _ in tree), tree
    # each button on screen is in the tree under its name (a hidden one is in neither)
    buttons = page.evaluate(
        f"""() => [...({element}).querySelectorAll('button')]
                 .filter((button) => button.checkVisibility())
                 .map((button) => button.getAttribute('aria-label'))"""
    )
    assert sorted(name for role, name in tree if role == "button") == sorted(buttons), tree
    return tree


# The ink across canvas column `x` between rows y0 and y1: the sum of darkness (0 white, 1
# black) of each pixel, so an anti-aliased edge counts for what it covers.
INK_ACROSS = """([index, x, y0, y1]) => {
  const panel = window.jupyterapp.shell.currentWidget.node;
  const canvas = panel.querySelectorAll('.mwturtle-canvas')[index];
  const data = canvas.getContext('2d').getImageData(x, y0, 1, y1 - y0).data;
  let ink = 0;
  for (let i = 0; i < data.length; i += 4) {
    ink += 1 - Math.min(data[i], data[i + 1], data[i + 2]) / 255;
  }
  return ink;
}"""


# Keep the pixels of canvas `index` (window.__kept), then give the pixels that differ from
# them by more than a faint blend: [x, y] in canvas pixels.
KEEP = """(index) => { const canvas = window.jupyterapp.shell.currentWidget.node
    .querySelectorAll('.mwturtle-canvas')[index];
  window.__kept = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data; }"""
CHANGED = """(index) => { const canvas = window.jupyterapp.shell.currentWidget.node
    .querySelectorAll('.mwturtle-canvas')[index];
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  const changed = [];
  for (let i = 0; i < data.length; i += 4) {
    const differs = [0, 1, 2].some((c) => Math.abs(data[i + c] - window.__kept[i + c]) > 40);
    if (differs) changed.push([(i / 4) % canvas.width, Math.floor(i / 4 / canvas.width)]);
  }
  return changed; }"""


@pytest.fixture(scope="module")
def chrome_page(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_and_run(browser, lab, "chrome.ipynb", ["%load_ext mwturtle", LINE, E7])
    for index in (0, 1):
        page.wait_for_function(
            f"() => {view(index)} && {view(index)}.player.lastDrawn", timeout=WAIT_MS
        )
    yield page
    page.close()


def set_theme(page: Any, theme: str, light: bool) -> None:
    page.evaluate(
        f"() => window.jupyterapp.commands.execute('apputils:change-theme', {{theme: '{theme}'}})"
    )
    page.wait_for_function(
        f"() => document.body.dataset.jpThemeLight === '{str(light).lower()}'", timeout=WAIT_MS
    )
    page.wait_for_timeout(500)  # the theme's style sheet applies after the attribute


@pytest.mark.parametrize(
    ("theme", "light"),
    [
        ("JupyterLab Light", True),
        ("JupyterLab Dark", False),
        ("JupyterLab Dark High Contrast", False),
    ],
)
def test_the_chrome_reads_in_each_theme(chrome_page: Any, theme: str, light: bool) -> None:
    page = chrome_page
    figure = page.locator(".mwturtle-page").nth(1)
    names = figure.locator("button[data-action=names]")
    try:
        set_theme(page, theme, light=light)
        names.click()  # a pressed toggle: the accent colour
        ratios = {
            "status": figure.locator(".mwturtle-status").evaluate(CONTRAST),
            "play": figure.locator("button[data-action=play]").evaluate(CONTRAST),
            "pressed": names.evaluate(CONTRAST),
            "scale": figure.locator(".mwturtle-scale").evaluate(CONTRAST),
            "legend": figure.locator(".mwturtle-legend li").first.evaluate(CONTRAST),
        }
        print(theme, {name: round(found["ratio"], 1) for name, found in ratios.items()})
        assert all(found["ratio"] >= 4.5 for found in ratios.values()), ratios
        if not light:
            assert max(ratios["status"]["under"]) < 80, "the theme's background: the chrome's"
    finally:
        names.click()
        set_theme(page, "JupyterLab Light", light=True)
    assert page_errors(page) == []


def test_a_700_px_notebook_panel_narrows_the_canvas_with_no_side_scroll(chrome_page: Any) -> None:
    page = chrome_page
    canvas = f"{view(1)}.canvas"
    assert page.evaluate(f"() => [{canvas}.clientWidth, {canvas}.clientHeight]") == [640, 480]
    panel = "window.jupyterapp.shell.currentWidget.node.getBoundingClientRect().width"
    wide = page.evaluate(f"() => {panel}")
    try:
        # The window narrowed until the notebook panel is 700 px wide (the side bars stay).
        page.set_viewport_size({"width": round(1280 - (wide - 700)), "height": 1000})
        page.wait_for_function(f"() => Math.abs({panel} - 700) <= 1", timeout=WAIT_MS)
        page.wait_for_function(f"() => {canvas}.clientWidth < 640", timeout=WAIT_MS)
        page.wait_for_timeout(300)
        width, height, pixels = page.evaluate(
            f"() => [{canvas}.clientWidth, {canvas}.clientHeight, {canvas}.width]"
        )
        print(f"a 700 px panel (from {wide:.0f}): the canvas is {width}x{height}")
        assert 300 < width < 640 and abs(height - width * 0.75) <= 1, (width, height)
        assert pixels == round(width * page.evaluate("devicePixelRatio")), "pixels, not a stretch"
        overflowing = page.evaluate(
            """() => { const panel = window.jupyterapp.shell.currentWidget.node;
                 const figure = panel.querySelectorAll('.mwturtle-page')[1];
                 const out = [];
                 for (let node = figure; node !== panel.parentElement; node = node.parentElement)
                   if (node.scrollWidth > node.clientWidth + 1)
                     out.push([node.className, node.scrollWidth, node.clientWidth]);
                 return out; }"""
        )
        assert overflowing == [], overflowing
        right = page.evaluate(f"() => {canvas}.getBoundingClientRect().right")
        assert right <= page.viewport_size["width"], "the whole canvas on screen"
    finally:
        page.set_viewport_size({"width": 1280, "height": 1000})
    page.wait_for_function(f"() => {canvas}.clientWidth === 640", timeout=WAIT_MS)


def test_space_plays_and_pauses_when_the_canvas_has_the_focus(chrome_page: Any) -> None:
    page = chrome_page
    figure = page.locator(".mwturtle-page").nth(1)
    figure.locator("select[data-control=speed]").select_option("30")
    canvas = figure.locator("canvas")
    canvas.focus()
    page.keyboard.press("Home")
    page.wait_for_function(f"() => {view(1)}.tick === 0", timeout=WAIT_MS)
    page.keyboard.press("Space")
    assert page.evaluate(f"() => {view(1)}.playing") is True
    page.wait_for_function(f"() => {view(1)}.tick >= 5", timeout=WAIT_MS)
    page.keyboard.press("Space")
    assert page.evaluate(f"() => {view(1)}.playing") is False
    stopped = page.evaluate(f"() => Math.floor({view(1)}.tick)")
    assert figure.locator("button[data-action=play]").get_attribute("aria-label") == "play"
    page.keyboard.press("ArrowRight")
    assert page.evaluate(f"() => {view(1)}.tick") == stopped + 1
    scroll = page.evaluate("() => window.jupyterapp.shell.currentWidget.content.node.scrollTop")
    page.keyboard.press("Space")
    page.keyboard.press("Space")
    assert (
        page.evaluate("() => window.jupyterapp.shell.currentWidget.content.node.scrollTop")
        == scroll
    )
    assert page_errors(page) == []


def test_a_zoomed_trail_keeps_its_width_in_canvas_pixels(chrome_page: Any) -> None:
    page = chrome_page
    # The line runs from (0, 0) to (200, 0): canvas row 240, columns 320 to 520.
    at_page_view = page.evaluate(INK_ACROSS, [0, 420, 200, 280])
    assert 2.5 <= at_page_view <= 3.5, at_page_view
    page.evaluate(f"() => {{ {view(0)}.zoom(4, 420, 240); }}")
    page.wait_for_function(f"() => {view(0)}.player.viewport().scale === 4", timeout=WAIT_MS)
    page.wait_for_timeout(200)
    zoomed = page.evaluate(INK_ACROSS, [0, 420, 200, 280])
    print(f"a pen-3 line: {at_page_view:.2f} pixels of ink across, {zoomed:.2f} at 4x")
    assert abs(zoomed - at_page_view) < 0.5, (at_page_view, zoomed)
    page.evaluate(f"() => {view(0)}.act('page-view')")


def test_names_beside_the_turtles_and_axes_through_the_origin(chrome_page: Any) -> None:
    """On the real canvas: the names toggle writes ink right of each turtle and nowhere
    else; the axes toggle draws the two lines through the origin, across the canvas."""
    page = chrome_page
    figure = page.locator(".mwturtle-page").nth(1)
    page.evaluate(f"() => {view(1)}.seek(100)")
    page.wait_for_function(f"() => {view(1)}.player.lastDrawn.tick === 100", timeout=WAIT_MS)
    assert page.evaluate("devicePixelRatio") == 1
    # E7 at tick 100 (the Python recording): a at (-50, -50.5), b at (-50, -100.5).
    project = Project()
    project.run(E7.split("\n", 1)[1], ticks=300)
    recording = project.page.recording
    turtles = [recording.page_pose_of(recording.index_of(name), 100) for name in "ab"]
    places = [(320 + pose.x, 240 - pose.y) for pose in turtles if pose is not None]
    toggles = {name: figure.locator(f"button[data-action={name}]") for name in ("names", "axes")}
    try:
        page.evaluate(KEEP, 1)
        toggles["names"].click()
        page.wait_for_timeout(300)
        names = page.evaluate(CHANGED, 1)

        def beside(x: int, y: int, place: tuple[float, float]) -> bool:
            return place[0] < x < place[0] + 40 and abs(y - place[1]) < 16

        near = [[x, y] for x, y in names if any(beside(x, y, place) for place in places)]
        print(f"names: {len(names)} pixels changed, {len(near)} right of a turtle")
        assert len(names) > 20 and len(near) == len(names), names
        for place in places:
            assert any(beside(x, y, place) for x, y in names), place
        toggles["names"].click()
        page.wait_for_timeout(300)
        assert page.evaluate(CHANGED, 1) == [], "names off: the picture as it was"
        toggles["axes"].click()
        page.wait_for_timeout(300)
        axes = page.evaluate(CHANGED, 1)
        on_row = sorted(x for x, y in axes if abs(y - 240) <= 1)
        on_column = sorted(y for x, y in axes if abs(x - 320) <= 1)
        # the lines, their ticks, and the numbers under the x axis and right of the y axis
        on_axes = [[x, y] for x, y in axes if 237 <= y <= 256 or 317 <= x <= 350]
        print(f"axes: {len(axes)} pixels changed, {len(on_axes)} on the axes or their numbers")
        assert on_row[0] < 10 and on_row[-1] > 630 and on_column[0] < 10 and on_column[-1] > 470
        assert len(on_axes) == len(axes), [point for point in axes if point not in on_axes]
    finally:
        for name, toggle in toggles.items():
            if toggle.get_attribute("aria-pressed") == "true":
                toggle.click()
            assert toggle.get_attribute("aria-pressed") == "false", name


def test_every_control_has_an_accessible_name(chrome_page: Any) -> None:
    page = chrome_page
    figure = page.locator(".mwturtle-page").nth(1)
    figure.locator("button[data-action=names]").click()
    names = figure.evaluate(NAMES)
    assert len(names) >= 20, names
    assert [tag for tag, name in names if not name] == []
    # Chromium's own name computation agrees (Playwright's role queries use it).
    for label in ("play", "restart playback (Home)", "show the whole page (0)", "zoom in (+)"):
        assert figure.get_by_role("button", name=label, exact=True).count() == 1, label
    assert figure.get_by_role("combobox", name="seen from").count() == 1
    assert figure.get_by_role("slider", name="timeline (tick)").count() == 1
    legend = figure.locator(".mwturtle-legend li").all_text_contents()
    assert legend == ["t (hidden)", "a", "b"], "the page's turtles, the line's too"
    tree = assert_every_control_named(page, FIGURE.replace("INDEX", "1"))
    assert ("list", "turtles") in tree and ("combobox", "seen from") in tree
    assert ("button", "restart playback (Home)") in tree
    assert ("button", "download a PNG picture of what is on screen") in tree
    assert ("image", "scale: the bar is 100 steps") in tree
    assert [role for role, _ in tree].count("button") == 13, "9 of the player, 4 downloads"
    assert figure.locator("button[data-action=names]").get_attribute("aria-pressed") == "true"
    figure.locator("button[data-action=names]").click()


def test_the_offline_html_player_has_the_same_chrome(tmp_path: Path, browser: Any) -> None:
    program = tmp_path / "line.logo"
    program.write_text(LINE.split("\n", 1)[1], encoding="utf-8")
    html = tmp_path / "line.html"
    result = subprocess.run(
        [sys.executable, "-m", "mwturtle.cli", "run", str(program), "--html", str(html)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, result.stderr
    context = browser.new_context(color_scheme="dark")
    page = context.new_page()
    requests: list[str] = []
    page.on("request", lambda request: requests.append(request.url))
    page.goto(html.as_uri())
    page.wait_for_function(
        "document.querySelector('.mwturtle-status')?.textContent.includes('tick')"
    )
    ratio = page.locator(".mwturtle-status").evaluate(CONTRAST)
    print(f"the offline file, dark system theme: status contrast {ratio['ratio']:.1f}")
    assert ratio["ratio"] >= 4.5 and max(ratio["under"]) < 80, ratio
    # The page around the player is dark too, not a dark box on white (a corner's pixels).
    corner = Image.open(
        io.BytesIO(page.screenshot(clip={"x": 1200, "y": 680, "width": 20, "height": 20}))
    )
    assert corner.convert("L").getextrema()[1] < 80
    names = page.locator(".mwturtle-page").evaluate(NAMES)
    assert [tag for tag, name in names if not name] == [] and len(names) >= 12
    assert_every_control_named(page, "document.querySelector('.mwturtle-page')")
    assert page.locator("svg.mwturtle-icon").count() == 9, (
        "play, restart, step, zoom out, zoom in, fit, whole page, names, axes"
    )
    assert [url for url in requests if not url.startswith("file:")] == []
    context.close()


def test_notebook_7_gives_the_same_chrome_in_its_dark_theme(browser: Any, notebook7: Lab) -> None:
    page = open_and_run(browser, notebook7, "chrome7.ipynb", ["%load_ext mwturtle", E7])
    try:
        page.wait_for_function(f"() => {view()} && {view()}.player.lastDrawn", timeout=WAIT_MS)
        set_theme(page, "JupyterLab Dark", light=False)
        figure = page.locator(".mwturtle-page").first
        ratio = figure.locator(".mwturtle-status").evaluate(CONTRAST)
        print(f"Notebook 7, dark theme: status contrast {ratio['ratio']:.1f}")
        assert ratio["ratio"] >= 4.5 and max(ratio["under"]) < 80, ratio
        assert [tag for tag, name in figure.evaluate(NAMES) if not name] == []
        assert_every_control_named(page, FIGURE.replace("INDEX", "0"))
        figure.locator("canvas").focus()
        page.keyboard.press("Home")
        page.keyboard.press("Space")
        assert page.evaluate(f"() => {view()}.playing") is True
        page.keyboard.press("Space")
        assert page.evaluate(f"() => {view()}.playing") is False
        assert page_errors(page) == []
    finally:
        set_theme(page, "JupyterLab Light", light=True)
        page.close()
