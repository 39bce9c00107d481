"""The magic's view options: --fit, --size WxH, --observer, --tick N, --no-widget, and
`%%logo --help` listing every option."""

from __future__ import annotations

import base64
import io

import numpy as np
import pytest
from IPython.core.error import UsageError
from IPython.core.interactiveshell import InteractiveShell
from IPython.utils.capture import capture_output
from ipywidgets.widgets.widget import _instances
from PIL import Image

from mwturtle.notebook.magic import HELP, _parser
from mwturtle.notebook.widget import WIDGET_VIEW, PageWidget
from mwturtle.views.png import render_png

# A turtle drawing a small square off the centre: fitted, it fills the picture.
SQUARE = 'newturtle "t setpos [100 100] pd forever [fd 1 if 0 = remainder ticks 20 [rt 90]]'


def run(shell: InteractiveShell, line: str, cell: str) -> tuple[object, PageWidget | None]:
    with capture_output() as captured:
        shell.run_cell_magic("logo", line, cell)
    views = [output for output in captured.outputs if WIDGET_VIEW in output.data]
    widget = _instances[views[0].data[WIDGET_VIEW]["model_id"]] if views else None
    return captured, widget  # type: ignore[return-value]


def image(png_base64: str) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(base64.b64decode(png_base64))).convert("L"))


def test_help_lists_every_option_and_runs_nothing(shell: InteractiveShell) -> None:
    with capture_output() as captured:
        shell.run_cell_magic("logo", "--help", 'print "ran')
    assert captured.stdout == HELP
    assert "ran" not in captured.stdout and captured.outputs == []
    for action in _parser()._actions:
        for option in action.option_strings:
            assert option in HELP
    for option in ("--fit", "--size WxH", "--tick N", "--no-widget", "--observer NAME"):
        assert option in HELP
    assert "%logo stop" in HELP, "the line magic's commands too"
    with capture_output() as line:
        shell.run_line_magic("logo", "--help")
    assert line.stdout == HELP


def test_size_sets_the_view_and_the_picture(shell: InteractiveShell) -> None:
    captured, widget = run(shell, "--reset --ticks 30 --size 320x200", SQUARE)
    assert widget is not None and (widget.width, widget.height) == (320, 200)
    static = captured.outputs[0].data
    assert image(static["image/png"]).shape == (200, 320)
    assert 'width="320" height="200"' in static["text/html"]


@pytest.mark.parametrize("size", ["big", "0x10", "10x", "9000x10"])
def test_a_size_it_cannot_draw_is_a_usage_error_before_the_cell_runs(
    shell: InteractiveShell, size: str
) -> None:
    with capture_output() as captured, pytest.raises(UsageError, match="--size wants WxH"):
        shell.run_cell_magic("logo", f"--size {size}", 'print "ran')
    assert "ran" not in captured.stdout


def test_fit_scales_the_view_to_what_was_drawn(shell: InteractiveShell) -> None:
    plain, _ = run(shell, "--reset --ticks 80", SQUARE)
    fitted, widget = run(shell, "--reset --ticks 80 --fit", SQUARE)
    assert widget is not None and widget.fit is True
    dark = [np.argwhere(image(out.outputs[0].data["image/png"]) < 200) for out in (plain, fitted)]
    span = [points.max(axis=0) - points.min(axis=0) for points in dark]
    assert span[0].max() < 60, "the square is small on the page"
    assert span[1].max() > 300, "fitted, it fills the picture"
    assert widget.png() == base64.b64decode(fitted.outputs[0].data["image/png"])


def test_tick_shows_that_tick_and_play_goes_on_from_it(shell: InteractiveShell) -> None:
    captured, widget = run(shell, "--reset --ticks 60 --tick 25", SQUARE)
    assert widget is not None
    assert (widget.shown_tick, widget.tick) == (25, 25)
    assert widget.recording.last_tick == 60, "the snapshot holds the whole run"
    expected = render_png(widget.recording, 25, None)
    assert base64.b64decode(captured.outputs[0].data["image/png"]) == expected
    assert render_png(widget.recording, 60, None) != expected
    text = captured.outputs[0].data["text/plain"]
    assert text.splitlines()[0] == "page page1, tick 60 (the picture: tick 25)"
    with pytest.raises(UsageError, match=r"no tick 61 to show: .* ticks 0 to 60"):
        run(shell, "--tick 61", "print 1")


def test_no_widget_shows_the_png_only(shell: InteractiveShell) -> None:
    before = set(_instances)
    captured, widget = run(shell, "--reset --ticks 20 --no-widget --size 200x100 --tick 10", SQUARE)
    assert widget is None and set(_instances) == before, "no widget model is made"
    (output,) = captured.outputs
    assert set(output.data) == {"image/png", "text/plain"}
    assert image(output.data["image/png"]).shape == (100, 200)
    assert output.data["text/plain"].startswith("page page1, tick 20 (the picture: tick 10)\n")
    assert "pip install" not in output.data["text/plain"], "no hint: the widget is not missing"
    with pytest.raises(UsageError, match="no turtle named nobody"):
        run(shell, "--no-widget --observer nobody", "print 1")


def test_observer_draws_the_picture_from_that_turtle(shell: InteractiveShell) -> None:
    """The static picture is the page seen from the turtle, with the widget and without;
    the widget's selector opens on it."""
    black = SQUARE.replace('"t', '"black').replace("forever", "launch [forever") + "]"
    cell = black + '\nnewturtle "gray setpos [0 0] pd stick_to "black'

    captured, widget = run(shell, "--reset --ticks 40 --observer gray", cell)
    assert widget is not None
    recording = widget.recording
    gray = recording.index_of("gray")
    seen = render_png(recording, 40, gray)
    assert seen != render_png(recording, 40, None), "the two views differ"
    assert base64.b64decode(captured.outputs[0].data["image/png"]) == seen
    assert widget.observer_labels[widget.observer_choice] == "gray"
    (static,) = run(shell, "--reset --ticks 40 --observer gray --no-widget", cell)[0].outputs
    assert base64.b64decode(static.data["image/png"]) == seen
    assert static.data["text/plain"].splitlines()[0] == "page page1, tick 40, seen from gray"


def test_the_line_magic_view_takes_the_view_options(shell: InteractiveShell) -> None:
    run(shell, "--reset --ticks 30 --quiet", SQUARE)
    with capture_output() as captured:
        shell.run_line_magic("logo", "--size 160x120 --tick 5 view")
    static, _live = captured.outputs
    assert image(static.data["image/png"]).shape == (120, 160)
    assert static.data["text/plain"].startswith("page page1, tick 30 (the picture: tick 5)")


def test_without_tick_the_summary_names_one_tick_even_when_nothing_moved(
    shell: InteractiveShell,
) -> None:
    # Nothing moves in the ticks: the last change is at tick 0, and the recording holds the
    # clock's 20 ticks all the same (the figure shows tick 20, not fewer ticks than asked).
    captured, widget = run(shell, "--reset --ticks 20", 'newturtle "t pd fd 10')
    assert widget is not None and widget.shown_tick == 20
    assert widget.recording.frame_at().tick == 0
    head = "page page1, tick 20; nothing moves after tick 0"  # why the run ended, said
    assert captured.outputs[0].data["text/plain"].splitlines()[0] == head
    (static,) = run(shell, "--no-widget", 'print "again')[0].outputs
    assert static.data["text/plain"].splitlines()[0] == head
