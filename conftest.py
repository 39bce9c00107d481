"""Test-suite-wide settings: the notebook chapters in notebooks/ run under nbval.

`python -m pytest` alone then checks them too (their stored outputs against a fresh run in
this environment's kernel), as if `--nbval --nbval-current-env` had been given. Without
nbval installed the notebooks are simply not collected.
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

# The figures' PNGs inside their HTML are not compared (see the file).
SANITIZE = Path(__file__).with_name("notebooks") / "nbval-sanitize.cfg"

try:
    from hypothesis import settings
except ImportError:  # the test extra is not installed: no property test is collected
    pass
else:
    # No wall-clock limit on an example: Hypothesis's default 200 ms failed a property test
    # at load 16 (324 ms) in code that is right; the machine is shared and noisy.
    settings.register_profile("shared-machine", deadline=None)
    settings.load_profile("shared-machine")


def pytest_configure(config: pytest.Config) -> None:
    if not config.pluginmanager.hasplugin("nbval"):
        return
    option = config.option
    if not (option.nbval or option.nbval_lax):
        option.nbval = True
    option.nbval_current_env = True
    if option.nbval_sanitize_with is None:
        option.nbval_sanitize_with = str(SANITIZE)


def pytest_ignore_collect(collection_path: Path, config: pytest.Config) -> bool | None:
    """Jupyter's checkpoint copies are not chapters."""
    return True if ".ipynb_checkpoints" in collection_path.parts else None


@pytest.fixture(autouse=True)
def _interrupt_handling_restored() -> Iterator[None]:
    """Each test leaves SIGINT's handler and the unraisable hook as it found them. A safety
    net: a dead interpreter's handler left in place would take every later Ctrl-C for a run
    that is not there (it happened once, and a later sweep's interrupt test waited for
    ever; tests/runtime/test_interrupts.py now checks the handler is put back)."""
    handler, hook = signal.getsignal(signal.SIGINT), sys.unraisablehook
    yield
    if threading.current_thread() is threading.main_thread() and handler is not None:
        signal.signal(signal.SIGINT, handler)
    sys.unraisablehook = hook
