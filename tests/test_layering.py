"""The pipeline's stages import only to their left (docs/architecture.md): each stage imported alone
loads no module of a later stage."""

from __future__ import annotations

import subprocess
import sys

import pytest

STAGES = [
    "mwturtle.language",
    "mwturtle.runtime",
    "mwturtle.world",
    "mwturtle.recording",
    "mwturtle.views",
    "mwturtle.notebook",
]
# Modules of a stage: its package, or for one-module stages the module and its helpers.
MEMBERS = {
    "mwturtle.recording": ("mwturtle.recording", "mwturtle.recording_schema", "mwturtle.columns"),
}


# What to import to load a stage's code (its package files may be nearly empty).
ENTRY_POINTS = {
    "mwturtle.language": ("mwturtle.language.compiler", "mwturtle.language.forms"),
    "mwturtle.runtime": ("mwturtle.runtime.interpreter",),
    "mwturtle.world": ("mwturtle.world.world", "mwturtle.world.vocabulary"),
    "mwturtle.recording": ("mwturtle.recording",),
    "mwturtle.views": ("mwturtle.views.png", "mwturtle.views.svg"),
}


def loaded_after_import(modules: tuple[str, ...]) -> set[str]:
    code = (
        "import importlib, sys\n"
        f"for name in {modules!r}: importlib.import_module(name)\n"
        "print('\\n'.join(m for m in sys.modules if m.startswith('mwturtle')))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    return set(result.stdout.split())


def stage_of(module: str) -> int | None:
    for index, stage in enumerate(STAGES):
        members = MEMBERS.get(stage, (stage,))
        if any(module == member or module.startswith(member + ".") for member in members):
            return index
    return None


@pytest.mark.parametrize("stage", STAGES[:-1])
def test_a_stage_loads_nothing_to_its_right(stage: str) -> None:
    position = STAGES.index(stage)
    later = {
        module
        for module in loaded_after_import(ENTRY_POINTS[stage])
        if (stage_of(module) or 0) > position
    }
    assert later == set()
