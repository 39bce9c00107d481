"""Runs the player's JavaScript tests (`node --test`, no npm packages) under pytest, so the
README's one test command covers them. Without node the test fails in CI and is skipped
elsewhere."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

HERE = Path(__file__).parent


def test_node_runs_the_js_tests() -> None:
    node = shutil.which("node")
    if node is None:
        if os.environ.get("CI"):
            pytest.fail("node is not installed (apt-get install -y nodejs)")
        pytest.skip("node is not installed")
    # Files named one by one: node 18 and 22 read a directory argument differently.
    files = sorted(str(path) for path in HERE.glob("*.test.mjs"))
    assert files
    result = subprocess.run(
        [node, "--test", *files], capture_output=True, text=True, check=False, cwd=HERE
    )
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-2000:]
    assert "# fail 0" in result.stdout
