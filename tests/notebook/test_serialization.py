"""How the recording leaves Python: chunk bytes and messages in both transports."""

from __future__ import annotations

import base64

import pytest

from mwturtle import Project
from mwturtle.notebook.serialization import chunk_base64, chunk_bytes, chunk_message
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
