"""Programs that could crash or exhaust the process, each run in a subprocess of its own.

A crash (a segfault in C recursion, memory running out) would take pytest with it, so each
case runs in a fresh Python under a memory limit and reports, as JSON, what the program
printed or the Logo error it raised, and whether `print 1+1` still worked afterwards.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MEMORY_LIMIT = 1 << 30  # 1 GiB of address space: a 10 MB word took 2.9 GB before

SCRIPT = """
import json, sys
from mwturtle import LogoError, Project
source = sys.stdin.read()
project = Project()
result = {}
try:
    result["output"] = project.run(source, ticks=int(sys.argv[1]))
except LogoError as error:
    result["error"] = {"kind": error.kind, "message": error.message,
                       "line": error.line, "column": error.column}
result["after"] = project.run("print 1+1")
print(json.dumps(result))
"""


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run_isolated(source: str, ticks: int = 0) -> dict:
    completed = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(ticks)],
        input=source,
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        preexec_fn=_limit_memory,  # no threads in this test process: preexec_fn is safe
        check=False,
    )
    assert completed.returncode == 0, completed.stderr[-2000:]
    result = json.loads(completed.stdout.splitlines()[-1])
    assert result["after"] == "2\n"
    return result


@pytest.mark.parametrize("depth", [497, 2_000, 10_000])
def test_deeply_nested_brackets_give_their_value(depth: int) -> None:
    brackets = "[" * depth + "]" * depth
    result = run_isolated(f"print count {brackets}\nmake \"x {brackets}\nprint :x = :x")
    assert result["output"] == "1\ntrue\n"


@pytest.mark.parametrize("depth", [10_001, 50_000])
def test_brackets_nested_past_the_bound_are_a_located_error(depth: int) -> None:
    result = run_isolated("print 1\nshow " + "[" * depth + "]" * depth)
    assert result["error"]["kind"] == "list_too_deep"
    assert result["error"]["message"] == "lists nested more than 10000 deep"
    assert (result["error"]["line"], result["error"]["column"]) == (2, 10_006)


def test_a_ten_megabyte_word_reads_and_runs_within_the_memory_limit() -> None:
    word = "a" * 10_000_000
    result = run_isolated(f'print count "{word}\nprint count {word}x\nprint count [{word} b]')
    # the second is a call of an unknown procedure: an error, after the first printed
    assert result["error"]["kind"] == "dont_know"
    result = run_isolated(f'make "w "{word}\nprint count :w\nprint count [{word} b]')
    assert result["output"] == "10000000\n2\n"


def test_a_huge_power_is_infinite_without_computing_it() -> None:
    result = run_isolated("print power 3 30000000\nprint power -3 30000001\nprint power 2 62")
    assert result["output"] == "inf\n-inf\n4611686018427387904\n"
