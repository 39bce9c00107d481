"""Where the dynamics meet the field's vector path: the plan, the turtles as arrays, and
the fall back to turtle-by-turtle evaluation.

`VectorField.accelerations` gives the field's value for the bodies of a step as two arrays,
or None when the vector path cannot give it: no plan (the field is not provably pure), or
this evaluation raised (a Logo error, or something lanes cannot express). The caller then
calls `field` turtle by turtle, which gives the same values, or the error naming the same
turtle and tick, as it always did.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools
from dataclasses import replace
from itertools import chain
from typing import TYPE_CHECKING, Any

import numpy as np

from ..language.values import as_number
from ..runtime.ports import Runtime
from . import fieldkernel
from .fieldplan import FieldPlan, plan_field
from .fieldscalar import ScalarField, scalar_field
from .laneops import Bodies, Lanes, all_lowercase, page_places
from .lanes import VectorPathError, components

if TYPE_CHECKING:
    from .page import Page
    from .turtle import Turtle

# After this many evaluations in a row that had to be made turtle by turtle, the vector
# path is not tried again until `field` (or a procedure) is defined anew.
MOST_FALLBACKS = 3
# With fewer lanes than this the per-turtle path is kept: numpy's cost per operation is
# more than the Python it saves (measured: 2 and 3 bodies 3x slower in the vector path, 4
# about even, 8 twice as fast; E9's two planets even).
FEW_LANES = 4
# Fewer bodies than this take the field written as plain Python when it can be written
# (`fieldscalar.py`); measured in processor time, N-body ticks a second, scalar / vector:
# 4 bodies 2672 / 914, 6 bodies 1495 / 1066, 10 bodies 662 / 836, 16 bodies 240 / 694.
SCALAR_BELOW = 8
# Lanes evaluated together: as many as make a loop run as pairs (turtles x lanes) about
# 64 000 numbers, 512 kB an array, at least 64 (measured: for 1 000 turtles 64 lanes ran 2.5
# times faster than all at once; for 100, one chunk of 100 lanes 1.3 times two of 64 and 36).
CHUNK_PAIRS = 64_000
CHUNK_LANES = 64
# From this many pairs (lanes x turtles) an evaluation takes the compiled kernel
# (`fieldkernel.py`) when numba is installed and the field can be written for it: about
# 320 bodies. Measured at 1 000 bodies (processor time): the kernel 11-19 ms an evaluation
# against the vector path's 51-70; its compilation 2.3-3.2 s once a process (a new
# definition of the field compiles again), worth it from about 60 ticks of 1 000 bodies.
KERNEL_PAIRS = 100_000


def _keep_temporaries_on_the_heap() -> None:
    """Asks glibc's malloc to take blocks of up to 32 MB from its heap: by default each
    temporary of more than 128 kB (a chunk of pairs is 512 kB) is mapped afresh and its
    pages faulted in one by one, which measured half of a 1 000-body tick. Elsewhere than
    glibc this does nothing."""
    global _HEAP_SET
    if _HEAP_SET:
        return
    _HEAP_SET = True
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024)
    mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024)


_HEAP_SET = False
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3  # glibc's malloc.h


class VectorField:
    """The vector path of one page's dynamics: its plan, kept per generation of the
    definitions."""

    def __init__(self) -> None:
        self._generation: int | None = None
        self._plan: FieldPlan | None = None
        self._fallbacks = 0
        self._scalar: ScalarField | None = None
        self.evaluations = 0  # made in the vector path (for the tests and the bench)
        self.scalar_evaluations = 0  # made in the scalar path (`fieldscalar.py`)
        self.few_lanes = FEW_LANES  # the tests set 1 to take the vector path with any
        self.scalar_below = SCALAR_BELOW  # and 0 to leave the scalar path
        self.kernel_pairs: float = KERNEL_PAIRS  # the tests set 0 to take the kernel
        self._kernel: fieldkernel.Kernel | None = None
        self._kernel_written = False  # for this generation (written or found unwritable)
        self.kernel_evaluations = 0  # made by the kernel (for the tests and the bench)

    def plan(self, runtime: Runtime) -> FieldPlan | None:
        if runtime.generation != self._generation:
            self._generation = runtime.generation
            self._plan = plan_field(runtime)
            self._scalar = None
            self._kernel, self._kernel_written = None, False
            if self._plan is not None:
                self._scalar = scalar_field(runtime, self._plan.procedures)
            self._fallbacks = 0
        if self._fallbacks >= MOST_FALLBACKS:
            return None
        return self._plan

    def scalar_for(self, runtime: Runtime, bodies: list[Turtle]) -> ScalarField | None:
        """The field written as Python, when `scalar_accelerations` would take it for
        these bodies (for `freeticks.py`, which calls it itself), or None."""
        if self.plan(runtime) is None or self._scalar is None:
            return None
        if len(bodies) >= self.scalar_below and (
            sum(1 for turtle in bodies if not turtle.fixed) >= self.scalar_below
        ):
            return None
        return self._scalar

    def note_scalar(self, count: int) -> None:
        """Counts evaluations `freeticks.py` made through `scalar_for`'s field, as
        `scalar_accelerations` counts its own."""
        if count:
            self._fallbacks = 0
            self.scalar_evaluations += count

    def scalar_accelerations(
        self, runtime: Runtime, page: Page, bodies: list[Turtle]
    ) -> list[tuple[float, float]] | None:
        """Gives (ax, ay) for every body through the field written as Python, when there
        are fewer bodies than `scalar_below` (for more the vector path is faster), or None."""
        if self.plan(runtime) is None or self._scalar is None:
            return None
        if len(bodies) >= self.scalar_below and (
            sum(1 for turtle in bodies if not turtle.fixed) >= self.scalar_below
        ):
            return None
        try:
            found = self._scalar.accelerations(page, bodies)
        except Exception:
            self._fallbacks += 1
            return None
        self._fallbacks = 0
        self.scalar_evaluations += 1
        return found

    def accelerations(
        self, runtime: Runtime, page: Page, bodies: list[Turtle]
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """Gives (ax, ay) for every body (0 for a fixed one), or None: do it per turtle."""
        plan = self.plan(runtime)
        moving = [not turtle.fixed for turtle in bodies]
        count = sum(moving)
        if plan is None or count < self.few_lanes:
            return None
        state = bodies_of(page, bodies)
        found = self._kernel_accelerations(runtime, plan, state, count)
        try:
            if found is not None:
                ax, ay = found
            else:
                with np.errstate(all="ignore"):
                    _keep_temporaries_on_the_heap()
                    ax, ay = _in_chunks(plan, state, runtime, count)
        except Exception:
            self._fallbacks += 1
            return None
        self._fallbacks = 0
        self.evaluations += 1
        if count == len(bodies):
            return ax, ay
        full_x, full_y = np.zeros(len(bodies)), np.zeros(len(bodies))
        chosen = np.array(moving, dtype=bool)
        full_x[chosen], full_y[chosen] = ax, ay
        return full_x, full_y


    def _kernel_accelerations(
        self, runtime: Runtime, plan: FieldPlan, state: Bodies, count: int
    ) -> tuple[np.ndarray, np.ndarray] | None:
        """(ax, ay) per lane from the compiled kernel, or None: the vector path decides
        (too few pairs, no kernel, names the kernel cannot tell apart, or the kernel
        stopped where Logo would stop or gave a value that is not finite)."""
        if count * len(state.names) < self.kernel_pairs:
            return None
        if not (state.plain_names and all_lowercase(state.names)):
            return None  # names compared by their turtle must be equal only to themselves
        if not self._kernel_written:
            self._kernel_written = True
            self._kernel = fieldkernel.kernel_of(runtime, plan.procedures)
        if self._kernel is None:
            return None
        try:
            ax, ay = self._kernel.accelerations(state)
        except fieldkernel.KernelFallbackError:
            return None
        except Exception:  # numba could not compile it: the vector path from now on
            self._kernel = None
            return None
        if not (np.isfinite(ax).all() and np.isfinite(ay).all()):
            return None
        self.kernel_evaluations += 1
        return ax, ay


def bodies_of(page: Page, bodies: list[Turtle]) -> Bodies:
    """The page's turtles as arrays; the lanes are the bodies that are not fixed."""
    turtles = list(page.turtles.values())
    names, index = _names_of(tuple(page.turtles))
    fixed = tuple(turtle.fixed for turtle in turtles)
    if len(bodies) == len(turtles) and not any(fixed):
        lanes = page_places(len(turtles))  # every turtle, in page order (the step's bodies are)
    else:
        lanes = np.array([index[turtle.name] for turtle in bodies if not turtle.fixed], np.int64)
    # One conversion of every turtle's state; + 0.0: the state read as Logo numbers (-0.0
    # is 0), as `pos` and `velocity` give it.
    rows = np.fromiter(
        chain.from_iterable(
            (p.x, p.y, p.heading, *t.velocity, t.mass) for t in turtles for p in (t.pose,)
        ),
        np.float64,
        6 * len(turtles),
    ).reshape(len(turtles), 6)
    table = np.add(rows.T, 0.0, order="C")
    x, y, heading, vx, vy, mass = table
    return Bodies(
        names=names,
        index=index,
        x=x,
        y=y,
        heading=heading,
        vx=vx,
        vy=vy,
        mass=mass,
        fixed=fixed,
        lanes=lanes,
        plain_names=_plain(names),
    )


@functools.lru_cache(maxsize=8)
def _names_of(names: tuple[str, ...]) -> tuple[tuple[str, ...], dict[str, int]]:
    """The page's names and their page indices, made once for a page's set of names (the
    dict is only read)."""
    return names, {name: place for place, name in enumerate(names)}


@functools.lru_cache(maxsize=8)
def _plain(names: tuple[str, ...]) -> bool:
    """Whether no turtle's name reads as a number (then names are equal only to
    themselves); known once for a page's set of names."""
    return all(as_number(name) is None for name in names)


def _in_chunks(
    plan: FieldPlan, state: Bodies, runtime: Runtime, count: int
) -> tuple[np.ndarray, np.ndarray]:
    """Many lanes: a chunk of them at a time, so that a loop run as pairs (iterations by
    lanes) keeps its arrays in the processor's cache."""
    ax, ay = np.empty(count), np.empty(count)
    width = max(CHUNK_LANES, CHUNK_PAIRS // max(1, len(state.names)))
    for start in range(0, count, width):
        chunk = replace(state, lanes=state.lanes[start : start + width], cache={})
        size = len(chunk.lanes)
        ax[start : start + size], ay[start : start + size] = _as_accelerations(
            plan.evaluate(Lanes(chunk, runtime)), size
        )
    return ax, ay


def _as_accelerations(value: Any, count: int) -> tuple[np.ndarray, np.ndarray]:
    """field's output as two arrays of finite numbers, one per lane."""
    items = components(value)
    if len(items) != 2:
        raise VectorPathError("field's output is not two numbers")
    arrays = []
    for item in items:
        array = np.asarray(item)
        if array.dtype == np.bool_ or array.ndim > 1:
            raise VectorPathError("field's output is not a number per lane")
        array = np.broadcast_to(array.astype(np.float64), (count,))
        if not np.isfinite(array).all():
            raise VectorPathError("field's output is not finite")
        arrays.append(array)
    return arrays[0], arrays[1]
