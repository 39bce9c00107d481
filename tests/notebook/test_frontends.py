"""Which front end runs the kernel, and what the output holds for it."""

from __future__ import annotations

import sys

import pytest

from mwturtle.notebook import frontends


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
