"""Logo in the cell, as a user meets it in a real JupyterLab and Notebook 7: Tab after `setp`
in a `%%logo` cell opens the completer with `setpos` (the kernel's matcher, through the
front end's own Tab), Tab after `"gr` offers the page's turtle, and a cell's `help "fd`,
`%logo help fd` and `%%logo --help` print under the cell: the reference entry of forward,
and every option of the magic."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from mwturtle.notebook.magic import HELP, _parser
from mwturtle.runtime.reference import help_text, reference_entries
from tests.browser.conftest import Lab
from tests.browser.test_notebook_in_browser import WAIT_MS, open_and_run, page_errors

SETUP = '%%logo --quiet\nnewturtle "gray\nto hop :height\nfd :height\nend'
CELLS = [
    "%load_ext mwturtle",
    SETUP,
    '%%logo --quiet\nhelp "fd',
    "%logo help fd",
    "%%logo --help\nprint 1",
    "%%logo\nsetp",  # the cell Tab is pressed in (not run: it would be an error)
]
TYPED = len(CELLS) - 1

# The text of each code cell's outputs, in order (stdout and stderr joined as shown).
OUTPUT_TEXT = """() => [...window.jupyterapp.shell.currentWidget.node
    .querySelectorAll('.jp-CodeCell')].map(cell =>
      [...cell.querySelectorAll('.jp-OutputArea-output')].map(o => o.innerText).join(''))"""
# The completer's items on screen: the offered words (JupyterLab 4's and Notebook 7's).
OFFERED = """() => [...document.querySelectorAll(
    '.jp-Completer:not(.lm-mod-hidden) .jp-Completer-item .jp-Completer-match'
  )].map(item => item.textContent)"""


# The shared model of the notebook's last cell (the one keys are typed in).
LAST_CELL = "window.jupyterapp.shell.currentWidget.content.widgets.at(-1).model.sharedModel"


def open_cells(browser: Any, lab: Lab, name: str) -> Any:
    """The notebook with every cell but the last run (the last is where keys are typed)."""
    page = open_and_run(browser, lab, name, CELLS[:TYPED])
    page.evaluate(
        """(source) => { const notebook = window.jupyterapp.shell.currentWidget.content;
             notebook.model.sharedModel.insertCell(notebook.widgets.length,
                                                   {cell_type: 'code', source}); }""",
        CELLS[TYPED],
    )
    page.wait_for_function(
        f"() => window.jupyterapp.shell.currentWidget.content.widgets.length === {len(CELLS)}",
        timeout=WAIT_MS,
    )
    return page


def press_tab_after(page: Any, source: str, then: str = "Escape") -> list[str]:
    """Put `source` in the last cell, the cursor at its end, press Tab; give what the
    completer offers, then press `then` (Escape closes it, Enter takes the first)."""
    page.evaluate(f"(source) => {LAST_CELL}.setSource(source)", source)
    editor = page.locator(".jp-CodeCell .cm-content").nth(TYPED)
    editor.click()
    page.keyboard.press("Control+End")
    page.keyboard.press("Tab")
    page.wait_for_function(f"() => ({OFFERED})().length > 0", timeout=WAIT_MS)
    offered = page.evaluate(OFFERED)
    page.keyboard.press(then)
    page.wait_for_function(f"() => ({OFFERED})().length === 0", timeout=WAIT_MS)
    return offered


def typed_source(page: Any) -> str:
    return page.evaluate(f"() => {LAST_CELL}.getSource()")


def assert_help_printed(page: Any) -> None:
    outputs = page.evaluate(OUTPUT_TEXT)
    entry = help_text(reference_entries()["fd"])
    assert entry.startswith("forward, fd\nforward n — command.")
    # the cell's `help "fd` and the line magic's `help fd`: the reference entry, as printed
    assert outputs[2].strip() == entry.strip(), outputs[2]
    assert outputs[3].strip() == entry.strip(), outputs[3]
    # `%%logo --help`: every option, and the cell did not run (no 1 printed)
    shown = outputs[4]
    assert shown.strip() == HELP.strip()
    options = [option for action in _parser()._actions for option in action.option_strings]
    assert len(options) > 15 and all(option in shown for option in options)


@pytest.fixture(scope="module")
def lab_page(browser: Any, lab: Lab) -> Iterator[Any]:
    page = open_cells(browser, lab, "cell.ipynb")
    yield page
    page.close()


def test_tab_after_setp_offers_setpos(lab_page: Any) -> None:
    offered = press_tab_after(lab_page, "%%logo\nsetp")
    assert offered == ["setpensize", "setpos"], offered
    # the magic's line completes options; a quote the page's turtles; the project's procedures
    assert press_tab_after(lab_page, "%%logo --ti") == ["--tick", "--ticks"]
    assert press_tab_after(lab_page, "%%logo\nho") == ["home", "hop"]
    assert page_errors(lab_page) == []


def test_a_quote_offers_the_turtles_and_enter_writes_one_in(lab_page: Any) -> None:
    assert press_tab_after(lab_page, '%%logo\ntalkto "gr', then="Enter") == ["gray"]
    assert typed_source(lab_page) == '%%logo\ntalkto "gray'


def test_help_prints_the_reference_entry_and_every_option(lab_page: Any) -> None:
    assert_help_printed(lab_page)


def test_notebook_7_completes_and_prints_help(browser: Any, notebook7: Lab) -> None:
    page = open_cells(browser, notebook7, "cell7.ipynb")
    try:
        assert press_tab_after(page, "%%logo\nsetp") == ["setpensize", "setpos"]
        assert_help_printed(page)
        assert page_errors(page) == []
    finally:
        page.close()
