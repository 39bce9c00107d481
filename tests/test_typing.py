"""The package's type hints hold: `python -m mypy mwturtle` (settings in pyproject.toml) runs
under pytest, so the README's one test command covers it. mypy keeps its
cache in .mypy_cache, so a second run takes a fraction of a second."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_mypy_finds_no_errors() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "mypy", "mwturtle"],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,  # where pyproject.toml's [tool.mypy] is read
    )
    assert result.returncode == 0, result.stdout[-8000:] + result.stderr[-2000:]
