"""The widget's parts that need no widget: serialization, the summary text, front-end
detection, and the JavaScript bundle (with the traits it reads)."""

from __future__ import annotations

import base64
import re
import shutil
import subprocess
import sys

import pytest

from mwturtle import Project
from mwturtle.notebook import frontends
from mwturtle.notebook.assets import MODULES, js_bundle, js_directory
from mwturtle.notebook.magic import split_options
from mwturtle.notebook.serialization import chunk_base64, chunk_bytes, chunk_message
from mwturtle.notebook.summary import number_text, page_summary, vector_text
from mwturtle.notebook.widget import PagePlayer
from mwturtle.recording import Recording


def project_with(source: str, ticks: int = 0) -> Project:
    project = Project()
    project.run(source, ticks=ticks)
    return project


def test_chunks_are_the_recordings_bytes() -> None:
    project = project_with('newturtle "t pd forever [fd 1]', ticks=20)
    recording = project.page.recording
    assert chunk_bytes(recording) == recording.to_bytes(0)
    assert chunk_bytes(recording, 12) == recording.to_bytes(12)
    assert chunk_bytes(recording, -5) == recording.to_bytes(0)
    assert base64.b64decode(chunk_base64(recording, 3)) == recording.to_bytes(3)


def test_a_chunk_message_in_both_transports() -> None:
    recording = project_with('newturtle "t pd fd 10').page.recording
    message = chunk_message(recording, page="page1", generation=2, tick_from=99, live=False)
    assert message.tick_from == recording.last_tick, "clamped to what is recorded"
    content, buffers = message.content("buffers")
    assert content == {
        "type": "chunk",
        "page": "page1",
        "generation": 2,
        "tick_from": 0,
        "live": False,
        "errors": [],
        "bytes": len(buffers[0]),
    }
    assert Recording.from_bytes(buffers[0]).segment_count == 1
    text_content, no_buffers = message.content("base64")
    assert no_buffers == [] and base64.b64decode(text_content["data_b64"]) == buffers[0]
    with pytest.raises(ValueError, match="transport"):
        message.content("pigeon")


def test_numbers_in_the_summary() -> None:
    assert [number_text(v) for v in (3.0, 0.5, -1.254, -0.001, 1e-9, 100)] == [
        "3",
        "0.5",
        "-1.25",
        "0",
        "0",
        "100",
    ]
    assert vector_text((0.0, -0.5)) == "[0 -0.5]"


def test_the_summary_lists_every_turtle_and_says_hidden() -> None:
    project = project_with('newturtle "long-name setpos [10.126 -3] seth 45 ht newturtle "b')
    assert page_summary(project.page).splitlines() == [
        "page page1, tick 0",
        "  long-name  pos [10.13 -3]  heading 45  velocity [0 0]  mass 1  hidden",
        "  b          pos [0 0]  heading 0  velocity [0 0]  mass 1",
    ]
    assert page_summary(Project().page).splitlines() == ["page page1, tick 0", "  (no turtles)"]


def test_front_end_detection(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("VSCODE_PID", raising=False)
    monkeypatch.delenv("MWTURTLE_STATIC_PNG", raising=False)
    monkeypatch.delenv("MWTURTLE_TRANSPORT", raising=False)
    options = frontends.DisplayOptions()
    assert frontends.detect_frontend() == "jupyter"
    assert options.wants_png() and options.chunk_transport() == "buffers"
    monkeypatch.setenv("VSCODE_PID", "42")
    assert frontends.detect_frontend() == "vscode"
    assert not options.wants_png()
    monkeypatch.delenv("VSCODE_PID")
    monkeypatch.setitem(sys.modules, "google.colab", object())
    assert frontends.detect_frontend() == "colab"
    assert not options.wants_png() and options.chunk_transport() == "base64"
    assert frontends.DisplayOptions(static_png=True).wants_png()
    monkeypatch.setenv("MWTURTLE_TRANSPORT", "buffers")
    assert options.chunk_transport() == "buffers"
    monkeypatch.setenv("MWTURTLE_TRANSPORT", "smoke")
    with pytest.raises(ValueError, match="transport"):
        options.chunk_transport()


def test_magic_options_leave_the_logo_as_written() -> None:
    assert split_options('--ticks 5 --quiet print "a') == (["--ticks", "5", "--quiet"], 'print "a')
    assert split_options("--ticks=5") == (["--ticks=5"], "")
    assert split_options("stop") == ([], "stop")


def test_the_js_modules_are_found_and_bundled() -> None:
    folder = js_directory()
    assert all((folder / name).is_file() for name in MODULES)
    bundle = js_bundle()
    assert "import " not in re.sub(r"//.*", "", bundle).replace("imported", "")
    assert bundle.count("export default") == 1
    assert "https://" not in bundle and "http://" not in bundle, "nothing loads from a CDN"


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
@pytest.mark.parametrize("entry", ["widget.js", "standalone.js"])
def test_the_bundle_is_one_valid_es_module(tmp_path, entry: str) -> None:
    path = tmp_path / "bundle.mjs"
    path.write_text(js_bundle(entry), encoding="utf-8")
    subprocess.run(["node", "--check", str(path)], check=True, capture_output=True)
    listing = subprocess.run(
        [
            "node",
            "--input-type=module",
            "-e",
            f"import * as m from {str(path)!r}; console.log(Object.keys(m).sort().join(' '))",
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    expected = (
        "PageView TRAITS default statusText"
        if entry == "widget.js"
        else "StandaloneModel mountStandalone"
    )
    assert listing.stdout.split() == expected.split()


def test_the_traits_python_declares_are_the_ones_js_reads() -> None:
    declared = {
        name
        for name in PagePlayer.class_trait_names(sync=True)
        if not name.startswith("_")
        and name not in {"layout", "tabbable", "tooltip", "comm", "keys", "log"}
    }
    source = (js_directory() / "widget.js").read_text(encoding="utf-8")
    listed = set(
        re.findall(r'"(\w+)"', source[source.index("export const TRAITS") : source.index("];")])
    )
    read = set(re.findall(r'model\.get\("(\w+)"\)', source))
    written = set(re.findall(r'model\.set\("(\w+)"', source))
    watched = set(re.findall(r'"change:(\w+)"', source))
    assert declared == listed
    assert read | written | watched <= declared
    assert read | watched == declared, "every declared trait is read or watched by the browser"
