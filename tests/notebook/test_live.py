"""The widget's live side from Python: input messages reach Logo at the page's next tick
(and are replayed by a slider's recomputation), a run with only a field goes on, and a run
that ended says why in its chunks, its traits and its summary."""

from __future__ import annotations

import pytest

from mwturtle import Project
from mwturtle.notebook.live import ending
from mwturtle.notebook.messages import MAX_INPUT_EVENTS, InputBatch, MessageError, parse
from mwturtle.notebook.widget import PageWidget

STEER = """newturtle "car pd
forever [fd 2 if key? [if readchar = char 28 [lt 90]]]
"""
FALLING = """to field
output [0 -0.1]
end
newturtle "ball pd setvelocity [1 2]
"""


def tell(widget: PageWidget, sent, content: dict) -> tuple[dict, list[bytes]]:
    widget.send = sent  # type: ignore[method-assign]
    count = len(sent.messages)
    widget._on_message(widget, content, [])
    return sent.last if len(sent.messages) > count else ({}, [])


def advance(widget: PageWidget, sent, from_tick: int, ticks: int) -> dict:
    message = {"type": "request", "page": "page1", "from_tick": from_tick, "generation": 0}
    return tell(widget, sent, {**message, "advance": ticks})[0]


def key(name: str, tick: int = 0) -> dict:
    events = [{"kind": "key", "key": name}]
    return {"type": "input", "page": "page1", "tick": tick, "events": events}


def test_an_input_message_is_read_as_its_events() -> None:
    message = {
        "type": "input",
        "page": "page1",
        "tick": 7,
        "events": [{"kind": "key", "key": "a"}, {"kind": "click", "x": 1, "y": -2.5}],
    }
    assert parse(message, "page1") == InputBatch(
        "page1", 7, (("key", "a", 0.0, 0.0), ("click", "", 1.0, -2.5))
    )


@pytest.mark.parametrize(
    ("events", "problem"),
    [
        ([], "events must be a list of 1 to"),
        ([{"kind": "key", "key": "a"}] * (MAX_INPUT_EVENTS + 1), "events must be a list of 1 to"),
        ([{"kind": "key", "key": "ab"}], "a key is one character"),
        ([{"kind": "pointer", "x": "1", "y": 0}], "x must be a finite number"),
        ([{"kind": "click", "x": 1, "y": float("inf")}], "y must be a finite number"),
        (["key"], "an input event is a key, pointer or click"),
    ],
)
def test_a_malformed_input_message_is_refused(events: list, problem: str) -> None:
    with pytest.raises(MessageError, match=problem):
        parse({"type": "input", "page": "page1", "events": events}, "page1")


def test_keys_sent_by_the_browser_act_at_the_next_tick_and_survive_a_recomputation(sent) -> None:
    project = Project()
    project.run(STEER, ticks=10)
    widget = PageWidget(project)
    assert widget.live and widget.listens  # key? ran: the view keeps the kernel in step
    assert tell(widget, sent, key(chr(28), tick=9)) == ({}, [])  # queued, no answer
    content = advance(widget, sent, 10, 6)
    assert content["listens"] is True and content["live"] is True and content["ending"] == ""
    car = project.page.turtles["car"]
    assert car.pose.heading == 270  # turned at tick 11
    before = project.page.recording.frame_at(16)
    project.set_initial("car", mass=2)  # a what-if: the logged key is replayed at tick 11
    after = project.page.recording.frame_at(16)
    assert project.page.turtles["car"].pose.heading == 270
    assert (after.x[0], after.y[0]) == (before.x[0], before.y[0])


def test_input_for_a_page_that_is_gone_or_a_stale_figure_is_an_error_answer(sent) -> None:
    project = Project()
    project.run(STEER, ticks=2)
    widget = PageWidget(project)
    reply, _ = tell(widget, sent, {**key("a"), "page": "nowhere"})
    assert reply["type"] == "error" and "there is no page named nowhere" in reply["message"]
    project.reset()
    reply, _ = tell(widget, sent, key("a"))
    assert reply["type"] == "error" and "reset or recomputed" in reply["message"]


def test_the_widget_logs_what_it_took_and_sent_with_the_time_each_took(sent) -> None:
    project = Project()
    project.run(STEER, ticks=2)
    widget = PageWidget(project)
    tell(widget, sent, key("a"))
    advance(widget, sent, 2, 6)
    tell(widget, sent, {**key("b"), "page": "nowhere"})
    taken, request, chunk, refused = list(widget.live_log.entries)
    assert taken["type"] == "input" and taken["events"] == 1 and "raised" not in taken
    assert {key: request[key] for key in ("type", "from_tick", "advance")} == {
        "type": "request",
        "from_tick": 2,
        "advance": 6,
    }
    assert request["wall"] > 0 and request["cpu"] > 0, "six ticks ran: they took some time"
    assert chunk == {"at": chunk["at"], "sent": "chunk", "tick_from": 2, "last_tick": 8}
    assert refused["raised"] == "MessageError: there is no page named nowhere"
    assert request["at"] <= chunk["at"] <= refused["at"]


def test_a_run_with_only_a_field_goes_on_when_played_past_its_end(sent) -> None:
    project = Project()
    project.run(FALLING, ticks=30)
    widget = PageWidget(project)
    assert widget.live is True and widget.ending == ""  # no process, but the ball falls
    content = advance(widget, sent, 30, 30)
    assert content["type"] == "chunk" and content["live"] is True
    assert project.page.tick == 60  # the kernel ran the field on


def test_a_finished_run_says_why_it_ended(sent) -> None:
    project = Project()
    project.run('newturtle "t pd launch [repeat 5 [fd 1 wait 1]]', ticks=100)  # 1, 7 ... 25
    widget = PageWidget(project)
    assert widget.live is False
    assert widget.shown_tick == 100  # the clock's ticks, not the 25 that moved
    assert widget.ending == "nothing moves after tick 25"
    assert widget.summary().splitlines()[0] == "page page1, tick 100; nothing moves after tick 25"
    content = advance(widget, sent, 100, 30)
    assert content["ending"] == "nothing moves after tick 25" and project.page.tick == 100


def test_an_error_that_stops_the_clock_is_the_ending() -> None:
    project = Project()
    with pytest.raises(Exception, match="field output"):
        project.run('to field\noutput "x\nend\nnewturtle "t', ticks=50)
    assert ending(project, project.page) == "an error stopped the clock at tick 1"


def test_a_page_where_no_tick_ran_has_no_ending() -> None:
    project = Project()
    project.run("fd 10")
    assert ending(project, project.page) == ""
    assert PageWidget(project).summary().splitlines()[0] == "page page1, tick 0"
