"""Which front end runs the kernel, and what the widget's output should hold for it.

JupyterLab, Notebook 7 and nbconvert pick the richest output they can show: the live widget
in a session, the PNG beside it everywhere else (a notebook opened from disk, GitHub, HTML).
VS Code and Colab do not: given a widget view and a PNG they show only the PNG, so the
widget never appears (jupyter_rfb removed its snapshot for this reason). Colab's widget
manager also drops the binary buffers of comm messages. So:

* `static_png` — "auto" (default): a PNG beside the widget, except under VS Code and Colab;
  True or False force it (also `MWTURTLE_STATIC_PNG=1` or `0`).
* `transport` — "auto" (default): chunks as binary buffers, except under Colab, where they
  go as base64 text; or "buffers", "base64" (also `MWTURTLE_TRANSPORT`).

Detection: VS Code starts kernels with `VSCODE_PID` in their environment; in Colab the
module `google.colab` is imported before any cell runs.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

from .serialization import BASE64, BUFFERS

JUPYTER, VSCODE, COLAB = "jupyter", "vscode", "colab"


def detect_frontend() -> str:
    """Give "colab", "vscode" or "jupyter" (anything else) for the running kernel."""
    if "google.colab" in sys.modules:
        return COLAB
    if "VSCODE_PID" in os.environ:
        return VSCODE
    return JUPYTER


@dataclass
class DisplayOptions:
    """How the widget's output is made; `options` below is the one in use."""

    static_png: bool | str = "auto"
    transport: str = "auto"

    def wants_png(self) -> bool:
        """Give whether the widget's output carries a PNG beside the widget view."""
        setting: bool | str = self.static_png
        environment = os.environ.get("MWTURTLE_STATIC_PNG")
        if environment in ("0", "1"):
            setting = environment == "1"
        if setting == "auto":
            return detect_frontend() == JUPYTER
        return bool(setting)

    def chunk_transport(self) -> str:
        """Give how chunks travel: "buffers" or "base64"."""
        setting = os.environ.get("MWTURTLE_TRANSPORT", self.transport)
        if setting == "auto":
            return BASE64 if detect_frontend() == COLAB else BUFFERS
        if setting not in (BUFFERS, BASE64):
            raise ValueError(f"transport must be auto, buffers or base64, not {setting!r}")
        return setting


options = DisplayOptions()
