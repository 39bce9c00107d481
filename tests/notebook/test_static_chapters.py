"""Chapters as GitHub and nbconvert show them: committed with outputs, without widget state;
every figure is its static output (PNG, <img>, summary) followed by the widget view."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).parents[2] / "notebooks"
TOUR = NOTEBOOKS / "00-tour.ipynb"
WIDGET = "application/vnd.jupyter.widget-view+json"


def widget_outputs(notebook: dict) -> list[dict]:
    return [
        output
        for cell in notebook["cells"]
        if cell["cell_type"] == "code"
        for output in cell["outputs"]
        if WIDGET in output.get("data", {})
    ]


def test_the_tour_has_outputs_and_no_widget_state() -> None:
    notebook = json.loads(TOUR.read_text(encoding="utf-8"))
    assert "widgets" not in notebook["metadata"]
    assert len(widget_outputs(notebook)) == 4
    for cell in notebook["cells"]:
        outputs = cell.get("outputs", [])
        for before, output in itertools.pairwise(outputs):
            if WIDGET in output.get("data", {}):
                assert set(output["data"]) == {WIDGET, "text/plain"}
                assert {"image/png", "text/html", "text/plain"} <= set(before["data"])
                assert 'class="mwturtle-static"' in "".join(before["data"]["text/html"])


def test_nbconvert_html_shows_the_pngs() -> None:
    nbconvert = pytest.importorskip("nbconvert")
    html, _ = nbconvert.HTMLExporter().from_filename(str(TOUR))
    assert html.count('src="data:image/png;base64,') == 4
    assert "unpkg.com" not in html and "embed-amd" not in html
