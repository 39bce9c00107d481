"""The oracle of the widget's messages: plays a case's actions (see `widget_cases`) on a
`PageWidget` with no browser and no kernel.

The handler must let nothing escape and must answer every message (a chunk or an error
reply: a browser left without one waits for its timeout), and the project stays healthy.
"""

from __future__ import annotations

from typing import Any

from mwturtle import Project
from mwturtle.notebook.widget import PageWidget

from .generators import Case
from .oracle import (
    Finding,
    Stage,
    Verdict,
    check_health,
    escaped,
    interrupt_after,
    normalized,
    run_cell,
)
from .widget_cases import loads


def shape(content: Any, pages: Any) -> str:
    """What kind of message it was, for a signature."""
    if not isinstance(content, dict):
        return "a message that is not an object"
    if content.get("type") != "request":
        return "a message of an unknown type"
    page = content.get("page")
    if page in (None, "") or (isinstance(page, str) and page in pages):
        return "a request"
    return "a request for a page that does not exist"


def judge_widget(case: Case, stage: Stage, seconds: float) -> Verdict:
    actions = loads(case.source)
    project = Project()
    stage("setup")
    _, setup, ticks = actions[0]
    run_cell(project, "widget setup", setup, ticks, seconds)
    widget = PageWidget(project)
    sent: list[tuple[Any, Any]] = []
    widget.send = lambda content, buffers=None: sent.append((content, buffers))  # type: ignore[method-assign]
    stopped = False
    for action in actions[1:]:
        stage(action[0])
        if action[0] == "cell":
            status, _ = run_cell(project, "widget cell", action[1], action[2], seconds)
            stopped = stopped or status == "stopped"
        elif action[0] == "initial":
            stopped = slider(widget, action[1], action[2], sent, seconds) or stopped
        else:
            stopped = message(widget, action[1], sent, seconds) or stopped
    check_health(project, stage, seconds, recompute=not stopped)
    return Verdict("stopped" if stopped else "ok")


def message(widget: PageWidget, content: Any, sent: list[Any], seconds: float) -> bool:
    """Hands one message to the handler; gives whether the interrupt stopped it."""
    before = len(sent)
    try:
        with interrupt_after(seconds):
            widget._on_message(widget, content, [])
    except BaseException as failure:
        if isinstance(failure, KeyboardInterrupt) or getattr(failure, "kind", "") == "stopped":
            return True
        finding = escaped(f"widget message ({shape(content, widget.project.world.pages)})", failure)
        raise Finding(finding.signature, f"{finding.detail} on {content!r}") from None
    if len(sent) == before:
        kind = shape(content, widget.project.world.pages)
        raise Finding(f"widget message: no reply to {kind}", repr(content)[:300])
    check_replies(sent[before:])
    return False


def check_replies(replies: list[Any]) -> None:
    """Every reply has a type; none reports a failure of ours (the handler answers an
    exception of ours as an error reply, so it must be looked for there)."""
    for reply, _buffers in replies:
        if not isinstance(reply, dict) or "type" not in reply:
            raise Finding("widget message: a reply with no type", repr(reply)[:300])
        text = str(reply.get("message", ""))
        if reply["type"] == "error" and "internal error" in text:
            raise Finding(f"widget message: {normalized(text)}", text[:300])


def slider(
    widget: PageWidget, turtle: str, initial: dict[str, Any], sent: list[Any], seconds: float
) -> bool:
    """Moves a slider the way the browser does (an "initial" message)."""
    if turtle not in widget.project.world.page.turtles:
        return False
    content = {"type": "initial", "turtle": turtle, **initial}
    before = len(sent)
    try:
        with interrupt_after(2 * seconds):
            widget._on_message(widget, content, [])
    except BaseException as failure:
        if isinstance(failure, KeyboardInterrupt):
            return True
        raise escaped("widget slider", failure) from None
    check_replies(sent[before:])
    return False
