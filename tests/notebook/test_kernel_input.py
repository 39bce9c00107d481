"""A `%%logo` cell reads what the notebook types: a real kernel, its input requests answered
as a front end answers them (jupyter_client), the replies' values checked."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

pytest.importorskip("jupyter_client", reason="the test extra is not installed")

from tests.helpers import KERNEL_REPLY_SECONDS as REPLY_SECONDS
from tests.helpers import started_kernel

QUIZ = """%%logo --quiet
question [What is your name?]
make "name answer
question "|What is 6 * 7?|
ifelse answer = 42 [print se [Right,] first :name] [print [Not quite]]
make "pile readlist
print sum first :pile last :pile
print readword
"""


@pytest.fixture(scope="module")
def running() -> Iterator[tuple[Any, Any]]:
    """A kernel's manager and client, the extension loaded."""
    with started_kernel() as (manager, client):
        client.execute_interactive("%load_ext mwturtle", timeout=REPLY_SECONDS)
        yield manager, client


@pytest.fixture
def kernel(running: tuple[Any, Any]) -> Any:
    return running[1]


def run_cell(client: Any, code: str, replies: list[str] | None) -> tuple[str, list[str]]:
    """Runs a cell, answering each input request with the next reply (no stdin at all when
    `replies` is None); gives its printed text and the prompts it was asked with."""
    prompts: list[str] = []
    waiting = iter(replies or [])
    text: list[str] = []

    def typed(message: dict) -> None:
        prompts.append(message["content"]["prompt"])
        client.input(next(waiting))

    def printed(message: dict) -> None:
        if message["msg_type"] == "stream":
            text.append(message["content"]["text"])

    client.execute_interactive(
        code,
        allow_stdin=replies is not None,
        stdin_hook=typed,
        output_hook=printed,
        timeout=REPLY_SECONDS,
    )
    return "".join(text), prompts


def test_a_quiz_in_a_cell_asks_and_reads_the_replies(kernel: Any) -> None:
    text, prompts = run_cell(kernel, QUIZ, ["Ann Lee", "42", "3 [x] 4", "all  done"])
    assert prompts == ["What is your name? ", "What is 6 * 7? ", "", ""]
    assert text == "Right, Ann\n7\nall  done\n"


def test_a_wrong_reply_takes_the_other_branch(kernel: Any) -> None:
    text, _ = run_cell(kernel, QUIZ, ["Bo", "41", "1 2", "x"])
    assert text.startswith("Not quite\n3\nx\n")


def test_without_stdin_a_read_is_a_logo_error_and_the_project_lives(kernel: Any) -> None:
    text, prompts = run_cell(kernel, '%%logo --quiet\nmake "n 5\nprint readword', None)
    assert prompts == []
    assert "Traceback" not in text
    assert text.startswith("readword can't read here: nothing here sends typed input")
    assert "line 2: print readword\n" in text
    assert run_cell(kernel, "%%logo --quiet\nprint :n", None)[0] == "5\n"


def test_an_interrupt_while_the_cell_waits_for_a_reply_stops_it(running: tuple[Any, Any]) -> None:
    manager, client = running
    text: list[str] = []

    def interrupted(message: dict) -> None:
        text.append(message["content"]["prompt"])
        manager.interrupt_kernel()  # the person stops the cell instead of typing

    def printed(message: dict) -> None:
        if message["msg_type"] == "stream":
            text.append(message["content"]["text"])

    client.execute_interactive(
        '%%logo --quiet\nmake "kept 1\nquestion [Stop me?]\nmake "kept 2',
        allow_stdin=True,
        stdin_hook=interrupted,
        output_hook=printed,
        timeout=REPLY_SECONDS,
    )
    assert text[0] == "Stop me? "
    assert "Stopped!" in "".join(text[1:])
    assert "Traceback" not in "".join(text)
    assert run_cell(client, "%%logo --quiet\nprint :kept", None)[0] == "1\n"


def test_a_process_the_widget_runs_after_its_cell_cannot_read(kernel: Any) -> None:
    run_cell(kernel, '%%logo --quiet --reset\nnewturtle "t\nt, forever [fd readword]', [])
    advance = (
        "from mwturtle.notebook import project\n"
        "from mwturtle.notebook.messages import link_for\n"
        "print(link_for(project()).advance(project().page.name, 0, 1), end='')"
    )
    text, prompts = run_cell(kernel, advance, ["never asked"])
    assert prompts == []
    assert "t (tick 1): line 2, column 16: readword can't read here" in text


def test_readchar_in_a_cell_on_a_playing_page_waits_for_the_input_box(kernel: Any) -> None:
    # A live run that listens: no key was pressed on it, so the cell's readchar asks the box
    # (the canvas's keys cannot reach a running cell) instead of the error of a page alone.
    run_cell(kernel, '%%logo --quiet --reset\nnewturtle "t\nt, forever [fd 1 if key? [rt 90]]', [])
    text, prompts = run_cell(kernel, "%%logo --quiet\nprint readchar print readchar", ["xy"])
    assert prompts == [""], "asked once: the second character is the rest of the line"
    assert text == "x\ny\n"
