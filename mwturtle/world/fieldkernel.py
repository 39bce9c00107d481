"""The field of many bodies as a compiled kernel: the plan's procedures written again as
Python for numba (`fieldpath.py` takes it for large evaluations when numba is installed).

With 1 000 bodies the vector path's numpy arithmetic is most of a tick: each operation of
the pair loop is a pass over a 1 000 x 64 array, some twenty of them a chunk of lanes. Here
the same procedures are one loop per lane, in the per-turtle order: a local is a variable,
a number a float64, a plane vector a pair of floats, a turtle's name its index on the page,
`turtles` the array of those indices, the current turtle an argument. Every arithmetic
operation is the one the language does (IEEE double, no fused multiply-add, no reordering:
numba's defaults), and a sum over the turtles is taken term after term as the per-turtle
path takes it, so the results agree with it as the vector path's do (bit for bit where the
language's function is one operation; `v-dot` and `v-magnitude` within rounding).

The writer knows fewer forms than the analysis: `output`, `if`, `ifelse`, `let`, `make` of
a local bound before, `repeat` with `repcount`, `ask` of a turtle's name, the turtles'
state, arithmetic, comparisons, `not`, `sqrt`, `abs`, the plane-vector primitives, `list`
of two numbers, and on the list of the turtles `item`, `count`, `first`, `butfirst`,
`empty?`. A global, a word, a callee reading its caller's local, a recursion: not written,
and the field keeps the vector path. Anything that would stop Logo (a division by zero, the
square root of a negative number, an item out of the list, a procedure that does not
output) raises in the kernel, and the vector path makes that evaluation again.
"""

from __future__ import annotations

import importlib.util
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..runtime.ports import Runtime
from .fieldkernelwriter import KernelWriter, NotWrittenError
from .fieldrun import Procedure
from .laneops import Bodies

FIELD = "field"
# IEEE arithmetic with no fused multiply-add (numba's default); a division by zero gives
# inf, not an exception (the writer tests every divisor itself).
OPTIONS: dict[str, Any] = {"error_model": "numpy"}
# The state arrays, in the order of the kernel's tuple `_S`.
COLUMNS = ("x", "y", "heading", "vx", "vy", "mass")


class KernelFallbackError(Exception):
    """Raised in the kernel where Logo would stop (or the path cannot decide)."""


def available() -> bool:
    """Whether numba can be imported (it is optional: without it the vector path runs)."""
    return importlib.util.find_spec("numba") is not None


# --- the kernel -------------------------------------------------------------------------------


@dataclass
class Kernel:
    """`field` compiled for every lane: `accelerations(bodies)` gives (ax, ay) per lane."""

    source: str
    driver: Any  # numba dispatcher: (lanes, state tuple, ax, ay) -> None

    def accelerations(self, bodies: Bodies) -> tuple[np.ndarray, np.ndarray]:
        count = len(bodies.lanes)
        ax, ay = np.empty(count), np.empty(count)
        stopped = np.zeros(1, dtype=np.int64)
        state = (
            *(getattr(bodies, column) for column in COLUMNS), _places(len(bodies.names)), stopped
        )
        lanes = bodies.lanes  # writable, as every array here: numba compiles once for them
        self.driver(lanes if lanes.flags.writeable else lanes.copy(), state, ax, ay)
        if stopped[0]:
            raise KernelFallbackError("Logo would stop in this evaluation")
        return ax, ay


def _places(count: int) -> np.ndarray:
    return np.arange(count, dtype=np.int64)


# Compiled kernels by their source, for the process: a new project with the same field (a
# rerun, the bench's repeats) does not compile again.
_COMPILED: dict[str, Any] = {}


def clear_compiled() -> None:
    """Forgets the kernels compiled so far (the bench times a compilation so)."""
    _COMPILED.clear()


def kernel_of(runtime: Runtime, procedures: dict[str, Procedure]) -> Kernel | None:
    """Writes the plan's procedures for numba, or gives None (a form it does not know, or
    no numba)."""
    if not available():
        return None
    try:
        writer = KernelWriter(runtime, procedures)
        entry = writer.function(FIELD, ())
    except (NotWrittenError, RecursionError):
        return None
    if writer.outputs[entry] != "vec2":
        return None
    lines = [
        *writer.definitions,
        "def _drive(_lanes, _S, _ax, _ay):",
        "    for _i in range(_lanes.shape[0]):",
        f"        _v = {entry}(_lanes[_i], _S)",
        "        _ax[_i] = _v[0]",
        "        _ay[_i] = _v[1]",
    ]
    source = "\n".join(lines) + "\n"
    driver = _COMPILED.get(source)
    if driver is None:
        driver = _COMPILED[source] = _compile(source, [*writer.outputs, "_drive"])
    return Kernel(source, driver)


def _compile(source: str, names: list[str]) -> Any:
    import numba  # noqa: PLC0415  # optional: imported only when a kernel is written

    namespace: dict[str, Any] = {"math": math}
    exec(compile(source, "<field, kernel>", "exec"), namespace)
    for name in names:  # the callees first: each is resolved when its caller compiles
        namespace[name] = numba.njit(namespace[name], **OPTIONS)
    return namespace["_drive"]
