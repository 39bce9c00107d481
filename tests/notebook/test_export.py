"""Exports: animated GIF, offline HTML (the same JS player), and the command line's flags."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest
from PIL import Image

from mwturtle import Project
from mwturtle.cli import main
from mwturtle.notebook.export import gif_ticks, render_gif, render_html, save
from mwturtle.notebook.serialization import chunk_base64

EXAMPLES = Path(__file__).parents[2] / "examples"


@pytest.fixture(scope="module")
def e1_recording():
    project = Project()
    project.run((EXAMPLES / "e1_circle.logo").read_text(), ticks=120)
    return project.page.recording


def test_gif_ticks_spread_evenly_and_end_at_the_last(e1_recording) -> None:
    ticks = gif_ticks(e1_recording, 7)
    assert ticks == [0, 20, 40, 60, 80, 100, 120]
    assert gif_ticks(e1_recording, 1000)[-1] == 120
    assert len(gif_ticks(e1_recording, 1000)) == 121
    with pytest.raises(ValueError):
        gif_ticks(e1_recording, 0)


def test_a_gif_is_animated_and_its_frames_differ(e1_recording) -> None:
    data = render_gif(e1_recording, width=160, height=120, frames=5, fps=10)
    image = Image.open(io.BytesIO(data))
    assert image.format == "GIF" and image.n_frames == 5
    assert image.info["duration"] == 100 and image.info.get("loop") == 0
    image.seek(0)
    first = image.convert("RGB").tobytes()
    image.seek(4)
    assert image.convert("RGB").tobytes() != first


def test_the_html_player_is_self_contained(e1_recording) -> None:
    page = render_html(e1_recording, 1, title="E1 <circle>")
    assert page.startswith("<!DOCTYPE html>")
    assert "<title>E1 &lt;circle&gt;</title>" in page
    assert chunk_base64(e1_recording) in page
    assert "mountStandalone" in page
    assert not re.search(r"""(src|href)=["']?https?:""", page), "nothing from the network"
    assert '"observer_choice": 2' in page, "turtle 1 is the third choice (after page)"


def test_save_and_the_command_line(tmp_path: Path, e1_recording, capsys) -> None:
    assert save(e1_recording, tmp_path / "x.HTML").read_text().startswith("<!DOCTYPE")
    status = main(
        [
            "run",
            str(EXAMPLES / "e1_circle.logo"),
            "--ticks",
            "30",
            "--gif",
            str(tmp_path / "e1.gif"),
            "--html",
            str(tmp_path / "e1.html"),
            "--size",
            "200x150",
        ]
    )
    assert status == 0
    assert Image.open(tmp_path / "e1.gif").size == (200, 150)
    html = (tmp_path / "e1.html").read_text()
    assert '"width": 200' in html and "<title>e1_circle</title>" in html


def test_the_player_setup_is_inert_inside_its_script_element() -> None:
    """Names that close the script, open a comment or end a JavaScript line stay in a string."""
    project = Project()
    hostile = ["</script><script>x()</script>", "<!--<script>", "a\u2028b\u2029c", "&lt;"]
    for name in hostile:
        project.run(f'newturtle "|{name}|')
    document = render_html(project.page.recording)
    script = document.split('<script type="module">', 1)[1]
    setup = script[script.index("const setup = ") :]
    body = setup[: setup.index("\n")]
    assert not any(mark in body for mark in ("<", ">", "&", "\u2028", "\u2029"))
    assert document.lower().count("</script") == 1
    parsed = json.loads(body.removeprefix("const setup = ").removesuffix(";"))
    assert parsed["traits"]["observer_labels"] == ["page", *hostile]


def test_a_name_with_a_lone_surrogate_survives_the_wire() -> None:
    from mwturtle.recording import Recording  # noqa: PLC0415

    project = Project()
    project.run('newturtle "|a\ud800b| pd fd 10')
    recording = project.page.recording
    assert Recording.from_bytes(recording.to_bytes()).turtle_names == ("a\ud800b",)
    render_html(recording).encode("utf-8")
