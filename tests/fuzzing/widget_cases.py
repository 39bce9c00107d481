"""The widget's messages from the browser, fuzzed: what `PagePlayer._on_message` accepts
(`{type: "request", page, from_tick, generation, advance}`), malformed JSON shapes, unknown
types, out-of-range ticks, pages that do not exist, and the sliders' recomputation with
initial values at the edges of floats.

A case's `source` is a JSON list of actions, played on a widget of a fresh project:
`["cell", source, ticks]` runs a cell, `["message", content]` hands the browser's message to
the widget's handler (no browser, no kernel: `send` is collected), `["initial", turtle,
{velocity|mass: ...}]` moves a slider.
"""

from __future__ import annotations

import json
import math
import random
from typing import Any

from .generators import Case

SETUPS = [
    'newturtle "black\nnewturtle "gray setpos [100 0]\ngray, pd stick_to "black\n'
    "black, forever [right 1]",
    'newturtle "t pd forever [fd 1 rt 1]',
    'newturtle "t setvelocity [1 0] pd',
    'newpage "second newturtle "s forever [fd 2]',
    "",
]
# What JSON can bring, the browser's edge cases among them (json reads 1e400 as infinity).
VALUES: list[Any] = [0, 1, 5, -1, 600, 601, 10**9, 10**30, -(10**30), 2.5, math.inf, -math.inf,
                     "x", "5", "", None, True, False, [], {}, [1], {"a": 1}, "page1", "second"]
KEYS = ["type", "page", "from_tick", "generation", "advance"]
TYPES: list[Any] = ["request", "request", "request", "nonsense", "", None, 1, "REQUEST",
                    ["request"]]
PAGES: list[Any] = ["page1", "page1", "second", "nowhere", "", None, 1, [], "x" * 10_000]


def message(rng: random.Random) -> Any:
    roll = rng.random()
    if roll < 0.05:
        return rng.choice([[], "request", None, 3, [{"type": "request"}]])  # not an object
    content: dict[str, Any] = {
        "type": rng.choice(TYPES),
        "page": rng.choice(PAGES),
        "from_tick": rng.choice([0, 0, 10, *VALUES]),
        "generation": rng.choice([0, 0, 1, *VALUES]),
        "advance": rng.choice([0, 1, 1, 5, 60]) if rng.random() < 0.7 else rng.choice(VALUES),
    }
    for key in KEYS:
        if rng.random() < 0.1:
            del content[key]
    if rng.random() < 0.1:
        content[rng.choice(["extra", "__class__", "type2"])] = rng.choice(VALUES)
    return content


def action(rng: random.Random) -> list[Any]:
    roll = rng.random()
    if roll < 0.75:
        return ["message", message(rng)]
    if roll < 0.85:
        cell = rng.choice(["fd 10", "stopall", 'newturtle "u forever [fd 1e308]', "clean",
                           'newpage "third', 'getpage "page1', "print 1 / 0", "cg"])
        return ["cell", cell, rng.choice([0, 1, 3])]
    values = rng.choice([[1.0, 0.0], [1e308, 0.0], [-1e308, 1e308], [0.0, 0.0], [5e307, 5e307]])
    initial: dict[str, Any] = (
        {"velocity": values} if rng.random() < 0.7
        else {"mass": rng.choice([0.1, 1e308, 1e-320, 10.0])}
    )
    return ["initial", rng.choice(["black", "gray", "t", "s", "nobody"]), initial]


def widget_case(rng: random.Random) -> Case:
    actions = [["cell", rng.choice(SETUPS), rng.choice([0, 5])]]
    actions += [action(rng) for _ in range(rng.randrange(1, 5))]
    return Case("widget", dumps(actions))


def dumps(actions: list[Any]) -> str:
    """JSON as the browser would send it, infinity included (Python's JSON extension)."""
    return json.dumps(actions, ensure_ascii=False)


def loads(source: str) -> list[Any]:
    return json.loads(source)
