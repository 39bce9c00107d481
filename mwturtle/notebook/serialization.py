"""How a recording leaves Python for the browser: the one module that turns it into bytes.

A chunk is `Recording.to_bytes(tick_from)` (layout in docs/recording.md); it travels with a
small JSON header (`ChunkMessage`) either as a binary buffer of a comm message, or, where
buffers are lost on the way (Colab's widget manager), base64 inside the JSON.
"""

from __future__ import annotations

import base64
from dataclasses import dataclass, field
from typing import Any

from ..recording import Recording

BUFFERS, BASE64 = "buffers", "base64"
TRANSPORTS = (BUFFERS, BASE64)


def chunk_bytes(recording: Recording, tick_from: int = 0) -> bytes:
    """Give the records of ticks from `tick_from` on, as the player decodes them."""
    return recording.to_bytes(max(0, int(tick_from)))


def chunk_base64(recording: Recording, tick_from: int = 0) -> str:
    """Give `chunk_bytes` as base64 text (the offline HTML player embeds it)."""
    return base64.b64encode(chunk_bytes(recording, tick_from)).decode("ascii")


@dataclass(frozen=True)
class ChunkMessage:
    """A chunk with what the player needs to know beside it."""

    page: str
    generation: int
    tick_from: int
    live: bool
    data: bytes
    errors: list[str] = field(default_factory=list)

    def content(self, transport: str = BUFFERS) -> tuple[dict[str, Any], list[bytes]]:
        """Give the message as (JSON content, buffers) for `transport`."""
        if transport not in TRANSPORTS:
            raise ValueError(f"transport must be one of {TRANSPORTS}, not {transport!r}")
        content: dict[str, Any] = {
            "type": "chunk",
            "page": self.page,
            "generation": self.generation,
            "tick_from": self.tick_from,
            "live": self.live,
            "errors": list(self.errors),
            "bytes": len(self.data),
        }
        if transport == BASE64:
            content["data_b64"] = base64.b64encode(self.data).decode("ascii")
            return content, []
        return content, [self.data]


def chunk_message(
    recording: Recording,
    *,
    page: str,
    generation: int,
    tick_from: int,
    live: bool,
    errors: list[str] | None = None,
) -> ChunkMessage:
    """Give the message carrying the records of ticks from `tick_from` on."""
    tick_from = max(0, min(int(tick_from), recording.last_tick))
    return ChunkMessage(
        page=page,
        generation=generation,
        tick_from=tick_from,
        live=live,
        data=chunk_bytes(recording, tick_from),
        errors=list(errors or []),
    )
