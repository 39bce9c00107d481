"""Chapters as GitHub and nbconvert show them: committed with outputs, without widget state,
so every page widget's output falls back to its PNG."""

from __future__ import annotations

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
    outputs = widget_outputs(notebook)
    assert len(outputs) == 4
    for output in outputs:
        assert {"image/png", "text/plain"} <= set(output["data"])


def test_nbconvert_html_shows_the_pngs() -> None:
    nbconvert = pytest.importorskip("nbconvert")
    html, _ = nbconvert.HTMLExporter().from_filename(str(TOUR))
    assert html.count('src="data:image/png;base64,') == 4
    assert "unpkg.com" not in html and "embed-amd" not in html
