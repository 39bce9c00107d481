"""The page widget from Python: the output bundle, the chunk protocol, live ticks, the
observer dropdown, and the sliders' recomputation."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest
from PIL import Image

from mwturtle import Project
from mwturtle.notebook import frontends
from mwturtle.notebook.widget import PagePlayer, PageWidget, link_for
from mwturtle.recording import Recording

E1 = """newturtle "black
newturtle "gray setpos [100 0]
gray, pd stick_to "black
black, forever [right 1]
"""


def e1(ticks: int = 0) -> Project:
    project = Project()
    project.run(E1, ticks=ticks)
    return project


@pytest.fixture(autouse=True)
def png_everywhere(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests run outside any front end; say "Jupyter" whatever the environment."""
    monkeypatch.delenv("VSCODE_PID", raising=False)
    monkeypatch.delenv("MWTURTLE_STATIC_PNG", raising=False)
    monkeypatch.delenv("MWTURTLE_TRANSPORT", raising=False)


def request(widget: PageWidget, sent, **content) -> tuple[dict, list[bytes]]:
    widget.player.send = sent  # type: ignore[method-assign]
    message = {"type": "request", "page": "page1", "from_tick": 0, "generation": 0, "advance": 0}
    widget.player._on_message(widget.player, {**message, **content}, [])
    return sent.last


def test_the_bundle_has_the_widget_a_png_with_a_drawing_and_a_stable_text() -> None:
    widget = PageWidget(e1(ticks=180))
    data = widget._repr_mimebundle_()
    assert data["application/vnd.jupyter.widget-view+json"]["model_id"] == widget.model_id
    image = np.asarray(Image.open(io.BytesIO(base64.b64decode(data["image/png"]))).convert("RGB"))
    assert image.shape == (480, 640, 3)
    drawn = np.argwhere(image.min(axis=2) < 200)
    assert len(drawn) > 200, "a half circle of trail and two turtles"
    # The half circle of radius 100 lies left of... its leftmost point is the page centre - 100.
    assert abs(drawn[:, 1].min() - (320 - 100)) <= 12
    text = data["text/plain"]
    assert text == PageWidget(e1(ticks=180))._repr_mimebundle_()["text/plain"]
    assert "0x" not in text and "object at" not in text
    assert text.splitlines() == [
        "page page1, tick 180",
        "  black  pos [0 0]  heading 180  velocity [0 0]  mass 1",
        "  gray   pos [-100 0]  heading 180  velocity [0 0]  mass 1",
    ]
    assert repr(widget) == "PageWidget(page='page1', tick=180, turtles=2)"


def test_vscode_and_colab_get_no_png(monkeypatch: pytest.MonkeyPatch) -> None:
    widget = PageWidget(e1(ticks=1))
    monkeypatch.setenv("VSCODE_PID", "1234")
    assert "image/png" not in widget._repr_mimebundle_()
    monkeypatch.setenv("MWTURTLE_STATIC_PNG", "1")
    assert "image/png" in widget._repr_mimebundle_()


def test_unknown_arguments_raise() -> None:
    project = e1()
    with pytest.raises(TypeError):
        PageWidget(project, colour="red")  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="unknown arguments: colour"):
        PagePlayer(link_for(project), colour="red")
    with pytest.raises(ValueError, match="no page named moon"):
        PageWidget(project, page="moon")


def test_a_request_from_0_gets_the_whole_recording(sent) -> None:
    project = e1(ticks=30)
    content, buffers = request(PageWidget(project), sent)
    assert content["type"] == "chunk"
    assert content["tick_from"] == 0 and content["live"] is True and content["generation"] == 0
    (data,) = buffers
    assert data == project.page.recording.to_bytes(0)
    copy = Recording.from_bytes(data)
    assert copy.last_tick == 30 and copy.segment_count == 30


def test_a_live_request_computes_the_next_ticks_once(sent) -> None:
    project = e1(ticks=30)
    widget = PageWidget(project)
    content, buffers = request(widget, sent, from_tick=30, advance=60)
    assert project.page.tick == 90
    assert content["tick_from"] == 30
    chunk = Recording.from_bytes(buffers[0])
    assert chunk.last_tick == 90
    # Another view at tick 30 asking the same gets those ticks without more computing.
    request(widget, sent, from_tick=30, advance=60)
    assert project.page.tick == 90
    # No processes, no computing.
    project.run("stopall")
    request(widget, sent, from_tick=90, advance=60)
    assert project.page.tick == 90
    assert sent.last[0]["live"] is False


def test_requests_are_bounded_and_old_generations_restart_from_0(sent) -> None:
    project = e1(ticks=10)
    widget = PageWidget(project)
    request(widget, sent, from_tick=10, advance=10**6)
    assert project.page.tick == 10 + 600
    content, _ = request(widget, sent, from_tick=500, generation=-3)
    assert content["tick_from"] == 0
    sent.messages.clear()
    widget.player._on_message(widget.player, {"type": "nonsense"}, [])
    widget.player._on_message(widget.player, {"type": "request", "page": "nowhere"}, [])
    assert sent.messages == []


def test_base64_transport(monkeypatch: pytest.MonkeyPatch, sent) -> None:
    monkeypatch.setattr(frontends.options, "transport", "base64")
    project = e1(ticks=5)
    content, buffers = request(PageWidget(project), sent)
    assert buffers == []
    assert base64.b64decode(content["data_b64"]) == project.page.recording.to_bytes(0)


def test_process_errors_and_printing_travel_with_the_chunk(sent) -> None:
    project = Project()
    project.run('newturtle "t forever [print "tick fd :nowhere]')
    widget = PageWidget(project)
    content, _ = request(widget, sent, from_tick=0, advance=3)
    assert content["errors"] and "nowhere has no value" in content["errors"][0]
    assert content["output"].startswith("tick\n")


def test_the_observer_dropdown_offers_page_and_every_turtle_and_follows_transfix() -> None:
    project = e1(ticks=3)
    widget = PageWidget(project)
    assert widget.observer_dropdown.options == ("page", "black", "gray")
    assert widget.player.observer_turtles == [-1, 0, 1]
    assert widget.observer is None
    project.run("gray, transfix")
    link_for(project).changed()
    assert widget.observer_dropdown.index == 2
    assert widget.player.observer_choice == 2
    assert widget.observer == 1
    assert widget.summary().splitlines()[0].endswith("seen from gray")
    project.run('newturtle "blue')
    link_for(project).changed()
    assert widget.observer_dropdown.options[-1] == "blue"
    assert widget.observer_dropdown.index == 2, "a new turtle does not move the choice"


def test_a_cell_bumps_the_revision_of_open_views() -> None:
    project = e1(ticks=3)
    first, second = PageWidget(project), PageWidget(project)
    before = first.player.revision, second.player.revision
    project.run("", ticks=2)
    link_for(project).changed()
    assert (first.player.revision, second.player.revision) == (before[0] + 1, before[1] + 1)


def test_the_png_is_seen_from_the_chosen_observer() -> None:
    widget = PageWidget(e1(ticks=90))
    from_page = widget.png()
    widget.player.observer_choice = 2
    assert widget.png() != from_page


def test_save_writes_each_format(tmp_path) -> None:
    widget = PageWidget(e1(ticks=20))
    for suffix in ("png", "svg", "gif", "html"):
        path = widget.save(tmp_path / f"page.{suffix}")
        assert path.stat().st_size > 100
    with pytest.raises(ValueError, match="cannot export"):
        widget.save(tmp_path / "page.doc")


E7 = """to field
output [0 -0.01]
end
newturtle "a setpos [-200 0] pd setvelocity [1 1]
newturtle "b setpos [-200 0] pd setvelocity [1 0.5]
"""


def _has_dynamics() -> bool:
    project = Project()
    return hasattr(project, "set_initial") and "setvelocity" in project.interpreter.primitives


needs_dynamics = pytest.mark.xfail(
    not _has_dynamics(),
    reason="needs the dynamics: Project.set_initial/initial_state and setvelocity",
    strict=True,
)


@needs_dynamics
def test_a_slider_recomputes_the_run_from_tick_0(sent) -> None:
    project = Project()
    project.run(E7, ticks=100)
    widget = PageWidget(project)
    assert widget.turtle_dropdown.options == ("a", "b")
    assert widget.vx_slider.value == 1.0 and widget.vy_slider.value == 1.0
    assert not widget.vx_slider.continuous_update
    before = project.page.turtles["a"].page_pose()
    generation = widget.player.generation
    widget.vy_slider.value = 2.0
    assert widget.player.generation == generation + 1
    after = project.page.turtles["a"].page_pose()
    assert project.page.tick == 100
    assert after.y > before.y, "a faster start upwards ends higher"
    content, buffers = request(widget, sent, generation=widget.player.generation)
    assert content["generation"] == generation + 1
    assert Recording.from_bytes(buffers[0]).last_tick == 100
    widget.turtle_dropdown.value = "b"
    assert widget.vy_slider.value == 0.5
    widget.mass_slider.value = 3.0
    assert project.initial_state()["b"]["mass"] == 3.0


@needs_dynamics
def test_velocity_and_mass_are_in_the_summary() -> None:
    project = Project()
    project.run(E7, ticks=10)
    text = PageWidget(project).summary()
    assert "velocity [1 0.9]" in text


def test_project_view_gives_the_widget() -> None:
    widget = e1(ticks=2).view(observer="gray")
    assert isinstance(widget, PageWidget)
    assert widget.observer == 1
