"""The primitives of the field's vector path, on values of every lane at once (`lanes.py`).

Each takes the evaluation (`Lanes`, for the mask of the lanes that run and the turtles'
state) and its inputs. Uniform inputs go to the language's own primitive, so a uniform
value is exactly what the per-turtle path computes; varying ones are numpy operations,
IEEE double like Python's floats. Where the language would stop with an error (a division
by zero, the square root of a negative number, `v-unit [0 0]`) in a lane that runs, the
evaluation is `VectorPathError`: made again turtle by turtle, it stops with that error.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..runtime.operators import OPERATOR_FUNCTIONS
from ..runtime.ports import Runtime
from .lanes import (
    Array,
    Names,
    Vec,
    VectorPathError,
    active_any,
    as_numbers,
    components,
    equal_lanes,
    is_varying,
    truth,
    truth_value,
    vector_value,
)


@dataclass
class Bodies:
    """The page's turtles as arrays, in page order, read once per evaluation."""

    names: tuple[str, ...]
    index: dict[str, int]
    x: Array  # the state, by page index
    y: Array
    heading: Array
    vx: Array
    vy: Array
    mass: Array
    fixed: tuple[bool, ...]
    lanes: Array  # the page indices of the turtles the field is evaluated for
    plain_names: bool  # no name reads as a number (so names are equal only to themselves)
    cache: dict[str, Any] = field(default_factory=dict)  # of these lanes
    tables: dict[str, Any] = field(default_factory=dict)  # of every chunk of lanes


@dataclass
class Lanes:
    """One evaluation of the vector path: the turtles' state and where it is."""

    bodies: Bodies
    runtime: Runtime
    frames: list[dict[str, Any]] = field(default_factory=list)  # innermost last
    current: Any = None  # None: each lane's own turtle; an int: that turtle; or Names
    mask: Any = None  # the lanes that run here (None: all of them)
    repcount: Any = -1
    in_pairs: bool = False  # in a loop run as pairs (`fieldloops.py`): loops inside go on
    pair_terms: dict[str, list[Any]] | None = None  # the sums of that loop, term by term


# --- the infix operators --------------------------------------------------------------------

UNIFORM: dict[str, Callable[..., Any]] = {
    name[1:]: function  # type: ignore[misc]  # the operators are plain functions
    for name, function in OPERATOR_FUNCTIONS.items()
}


def _numbers(a: Any, b: Any) -> tuple[Any, Any]:
    if isinstance(a, (Vec, Names)) or isinstance(b, (Vec, Names)):
        raise VectorPathError("a list or a name in arithmetic")
    return as_numbers(a), as_numbers(b)


def add(lanes: Lanes, a: Any, b: Any) -> Any:
    if not is_varying(a) and not is_varying(b):
        return UNIFORM["add"](a, b)
    x, y = _numbers(a, b)
    return np.add(x, y)


def sub(lanes: Lanes, a: Any, b: Any) -> Any:
    if not is_varying(a) and not is_varying(b):
        return UNIFORM["sub"](a, b)
    x, y = _numbers(a, b)
    return np.subtract(x, y)


def mul(lanes: Lanes, a: Any, b: Any) -> Any:
    if not is_varying(a) and not is_varying(b):
        return UNIFORM["mul"](a, b)
    x, y = _numbers(a, b)
    return np.multiply(x, y)


def div(lanes: Lanes, a: Any, b: Any) -> Any:
    if not is_varying(a) and not is_varying(b):
        return UNIFORM["div"](a, b)
    x, y = _numbers(a, b)
    if isinstance(y, np.ndarray):
        # np.all: no zero at all (one pass, no temporary); only then look at the lanes.
        if not np.all(y) and active_any(lanes.mask, np.equal(y, 0)):
            raise VectorPathError("a division by zero")
    elif y == 0:
        raise VectorPathError("a division by zero")
    return np.divide(x, y)


def neg(lanes: Lanes, a: Any) -> Any:
    if not is_varying(a):
        return UNIFORM["neg"](a)
    return np.negative(as_numbers(a))


def _ordering(name: str, compare: Callable[[Any, Any], Any]) -> Callable[..., Any]:
    uniform = UNIFORM[name]

    def ordering(lanes: Lanes, a: Any, b: Any) -> Any:
        if not is_varying(a) and not is_varying(b):
            return uniform(a, b)
        x, y = _numbers(a, b)
        return compare(x, y)

    return ordering


def eq(lanes: Lanes, a: Any, b: Any) -> Any:
    bodies = lanes.bodies
    return truth_value(equal_lanes(a, b, bodies.names, bodies.plain_names))


def ne(lanes: Lanes, a: Any, b: Any) -> Any:
    bodies = lanes.bodies
    same = equal_lanes(a, b, bodies.names, bodies.plain_names)
    return truth_value(np.logical_not(same) if isinstance(same, np.ndarray) else not same)


INFIX: dict[str, Callable[..., Any]] = {
    "+": add,
    "-": sub,
    "*": mul,
    "/": div,
    "=": eq,
    "<>": ne,
    "<": _ordering("lt", np.less),
    ">": _ordering("gt", np.greater),
    "<=": _ordering("le", np.less_equal),
    ">=": _ordering("ge", np.greater_equal),
}


# --- numbers and truth ----------------------------------------------------------------------


def sqrt(lanes: Lanes, a: Any) -> Any:
    x = as_numbers(a)
    if np.min(x) < 0 and active_any(lanes.mask, np.less(x, 0)):
        raise VectorPathError("the square root of a negative number")
    return np.sqrt(x)


def not_(lanes: Lanes, a: Any) -> Any:
    return truth_value(np.logical_not(truth(a)))


def _joined(combine: Callable[[Any, Any], Any]) -> Callable[..., Any]:
    def joined(lanes: Lanes, *values: Any) -> Any:
        result = truth(values[0])
        for value in values[1:]:
            result = combine(result, truth(value))
        return truth_value(result)

    return joined


def sum_(lanes: Lanes, *values: Any) -> Any:
    total: Any = 0
    for value in values:
        total = add(lanes, total, value)
    return total


def product(lanes: Lanes, *values: Any) -> Any:
    total: Any = 1
    for value in values:
        total = mul(lanes, total, value)
    return total


# --- vectors --------------------------------------------------------------------------------


def _pair(name: str, a: Any, b: Any) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
    first, second = components(a), components(b)
    if len(first) != len(second):
        raise VectorPathError(f"{name} of lists of different lengths")
    return first, second


def v_sum(lanes: Lanes, *values: Any) -> Any:
    total = components(values[0])
    for value in values[1:]:
        total, addend = _pair("v-sum", total, value)
        total = tuple(np.add(p, q) for p, q in zip(total, addend, strict=True))
    return vector_value(total)


def v_diff(lanes: Lanes, a: Any, b: Any) -> Any:
    first, second = _pair("v-diff", a, b)
    return vector_value(tuple(np.subtract(p, q) for p, q in zip(first, second, strict=True)))


def v_mul(lanes: Lanes, a: Any, b: Any) -> Any:
    if isinstance(a, Vec) or type(a) is tuple:
        a, b = b, a
    factor = as_numbers(a)
    return vector_value(tuple(np.multiply(factor, item) for item in components(b)))


def v_dot(lanes: Lanes, a: Any, b: Any) -> Any:
    first, second = _pair("v-dot", a, b)
    # sum(...) in the language starts from 0: 0 + p·q is p·q exactly, so start there.
    total: Any = np.multiply(first[0], second[0])
    for p, q in zip(first[1:], second[1:], strict=True):
        total = np.add(total, np.multiply(p, q))
    return total


def _length(items: tuple[Any, ...]) -> Any:
    if len(items) == 2:
        return np.hypot(items[0], items[1])
    return np.sqrt(sum(np.multiply(item, item) for item in items))


def v_magnitude(lanes: Lanes, a: Any) -> Any:
    return _length(components(a))


def v_unit(lanes: Lanes, a: Any) -> Any:
    items = components(a)
    length = _length(items)
    if active_any(lanes.mask, np.equal(length, 0)):
        raise VectorPathError("v-unit of a zero vector")
    return vector_value(tuple(np.divide(item, length) for item in items))


def list_(lanes: Lanes, *values: Any) -> Any:
    return vector_value(tuple(as_numbers(value) for value in values))


def first(lanes: Lanes, a: Any) -> Any:
    return _item_of(a, 0)


def last(lanes: Lanes, a: Any) -> Any:
    return _item_of(a, -1)


def _item_of(a: Any, place: int) -> Any:
    if not isinstance(a, Vec):
        raise VectorPathError("first or last of a name per lane")
    return a.items[place]


def item(lanes: Lanes, place: Any, a: Any) -> Any:
    """`item n list`: a varying list at one place, or a uniform list at a place per lane
    (the turtles' names: `item repcount turtles`)."""
    if isinstance(a, Vec):
        if is_varying(place):
            raise VectorPathError("item at a place per lane of a list per lane")
        number = as_numbers(place)
        if number != int(number) or not 1 <= number <= len(a.items):
            raise VectorPathError("item out of the list")
        return a.items[int(number) - 1]
    if type(a) is not tuple or not isinstance(place, np.ndarray):
        raise VectorPathError("item of this kind")
    places = place.astype(np.int64)
    running = np.ones(places.shape, dtype=bool) if lanes.mask is None else lanes.mask
    bad = np.logical_or(np.not_equal(places, place), (places < 1) | (places > len(a)))
    if active_any(running, bad):
        raise VectorPathError("item out of the list")
    places = np.clip(places, 1, len(a)) - 1
    kind, values = item_table(a, lanes.bodies)
    if kind == "names":
        return Names(values[places])
    return values[places]


def item_table(items: tuple, bodies: Bodies) -> tuple[str, Array]:
    """A uniform list as an array: ("names", page indices) when every item names a turtle,
    else ("numbers", the numbers); kept for the evaluation (every chunk of lanes)."""
    key = f"item {id(items)}"
    table = bodies.tables.get(key)
    if table is None or table[0] is not items:
        table = (items, _table_of(items, bodies))
        bodies.tables[key] = table
    return table[1]


def _table_of(items: tuple, bodies: Bodies) -> tuple[str, Array]:
    if (items is bodies.names or items == bodies.names) and all_lowercase(items):
        return "names", page_places(len(items))  # `turtles`: each name is its own place
    index = bodies.index
    if items and all(type(word) is str and word.lower() in index for word in items):
        return "names", np.array([index[word.lower()] for word in items], dtype=np.int64)
    numbers = [as_numbers(word) for word in items]
    if any(isinstance(number, np.ndarray) for number in numbers):
        raise VectorPathError("item of a list of arrays")
    return "numbers", np.array(numbers, dtype=np.float64)


@functools.lru_cache(maxsize=8)
def all_lowercase(names: tuple[str, ...]) -> bool:
    return all(name == name.lower() for name in names)


@functools.lru_cache(maxsize=8)
def page_places(count: int) -> Array:
    places = np.arange(count, dtype=np.int64)
    places.flags.writeable = False  # shared by every evaluation
    return places


def count(lanes: Lanes, a: Any) -> Any:
    if isinstance(a, Vec):
        return len(a.items)
    raise VectorPathError("count of a value per lane")


# --- the turtles' state -----------------------------------------------------------------------


def _state(lanes: Lanes, column: str) -> Any:
    bodies, current = lanes.bodies, lanes.current
    values = getattr(bodies, column)
    if current is None:
        key = f"lanes {column}"
        found = bodies.cache.get(key)
        if found is None:
            found = bodies.cache[key] = values[bodies.lanes]
        return found
    if isinstance(current, Names):
        return values[current.index]
    return float(values[current])


def who(lanes: Lanes) -> Any:
    current = lanes.current
    if current is None:
        return Names(lanes.bodies.lanes)
    if isinstance(current, Names):
        return current
    return lanes.bodies.names[current]


def pos(lanes: Lanes) -> Any:
    return vector_value((_state(lanes, "x"), _state(lanes, "y")))


def velocity(lanes: Lanes) -> Any:
    return vector_value((_state(lanes, "vx"), _state(lanes, "vy")))


WORLD = {
    "who": who,
    "pos": pos,
    "velocity": velocity,
    "xcor": lambda lanes: _state(lanes, "x"),
    "ycor": lambda lanes: _state(lanes, "y"),
    "heading": lambda lanes: _state(lanes, "heading"),
    "mass": lambda lanes: _state(lanes, "mass"),
    "turtles": lambda lanes: lanes.bodies.names,
}

# The primitives the vector path computes for varying inputs, by name.
VARYING: dict[str, Callable[..., Any]] = {
    "sqrt": sqrt,
    "not": not_,
    "and": _joined(np.logical_and),
    "or": _joined(np.logical_or),
    "sum": sum_,
    "product": product,
    "difference": sub,
    "quotient": div,
    "minus": neg,
    "abs": lambda lanes, a: np.abs(as_numbers(a)),
    "v-sum": v_sum,
    "v-diff": v_diff,
    "v-mul": v_mul,
    "v-dot": v_dot,
    "v-magnitude": v_magnitude,
    "v-unit": v_unit,
    "list": list_,
    "first": first,
    "last": last,
    "item": item,
    "count": count,
    "equal?": eq,
    "equalp": eq,
}

# Pure primitives of the language, run as they are on uniform inputs: no side effect, no
# randomness. With a varying number among the inputs they are applied lane by lane.
PURE_FAMILIES = ("math", "numbers", "logic", "lists", "words", "vectors")
IMPURE = frozenset({"random", "rerandom", "pick", "gensym", "and", "or"})


# Primitives of the world that only read what no field can change within a step: a
# slider's value (`newslider "k` makes `k`, a procedure that outputs `slidervalue "k`).
READERS = frozenset({"slidervalue"})


def pure_primitives(primitives: dict[str, Any], runtime: Runtime | None = None) -> dict[str, Any]:
    """The primitives of the pure families that the vector path may run (uniform), and
    with the runtime the world's readers, bound to it."""
    pure: dict[str, Any] = {}
    if runtime is not None:
        for name in READERS & primitives.keys():
            pure[name] = functools.partial(primitives[name].function, runtime)
    for name, entry in primitives.items():
        module = getattr(entry.function, "__module__", "")
        family = module.rpartition(".")[2]
        if (
            module.startswith("mwturtle.runtime.primitives.")
            and family in PURE_FAMILIES
            and name not in IMPURE
            and entry.runs is None
            and not entry.needs_runtime
        ):
            pure[name] = entry.function
    return pure


def lane_by_lane(function: Callable[..., Any], values: list[Any], lanes: Lanes) -> Any:
    """Applies a pure numeric primitive to each lane's numbers (a varying input that is
    not a number, or a result that is not one, cannot be done so)."""
    if any(isinstance(value, (Vec, Names)) for value in values):
        raise VectorPathError("a list or name per lane into a primitive")
    arrays = np.broadcast_arrays(*[np.asarray(as_numbers(value)) for value in values])
    running = (
        np.ones(arrays[0].shape, dtype=bool)
        if lanes.mask is None
        else np.broadcast_to(lanes.mask, arrays[0].shape)
    )
    out = np.zeros(arrays[0].shape, dtype=np.float64)
    for place in np.ndindex(*arrays[0].shape):
        if not running[place]:
            continue
        result = function(*(array[place].item() for array in arrays))
        if type(result) is not int and type(result) is not float:
            raise VectorPathError("a primitive giving something else than a number")
        out[place] = result
    return out
