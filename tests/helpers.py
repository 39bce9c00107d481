"""Shared test helpers: golden-file loaders and a fresh project."""

from __future__ import annotations

from pathlib import Path

FIXTURES = Path(__file__).parent / "fixtures"


def golden_cases(name: str) -> list[tuple[str, list[str]]]:
    """Gives (source line, expected lines) pairs from a fixture file: a source line, its
    expected lines, a blank line; lines starting with # are comments."""
    cases: list[tuple[str, list[str]]] = []
    block: list[str] = []
    for raw in [*(FIXTURES / name).read_text(encoding="utf-8").splitlines(), ""]:
        if raw.startswith("#"):
            continue
        if raw.strip():
            block.append(raw)
        elif block:
            cases.append((block[0], block[1:]))
            block = []
    return cases
