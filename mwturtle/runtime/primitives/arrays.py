"""Arrays: array, mdarray, listtoarray, arraytolist, array?, setitem, mditem, mdsetitem
(`item` and `count` take arrays too).

An array is mutable and equal only to itself (`language/values.Array`); its items are
counted from its origin, 1 unless given (`(array 3 0)`, `{a b}@0`).
"""

from __future__ import annotations

from ...language.values import Array, Value, logo_bool
from . import doesnt_like, primitive
from .math import integer


def _array(name: str, value: Value) -> Array:
    if type(value) is not Array:
        raise doesnt_like(name, value)
    return value


def _size(name: str, value: Value) -> int:
    size = integer(name, value)
    if size < 0:
        raise doesnt_like(name, value)
    return size


def array_item(name: str, index: Value, array: Array) -> Value:
    """The item at `index` of an array, counted from its origin."""
    position = integer(name, index) - array.origin
    if not 0 <= position < len(array.items):
        raise doesnt_like(name, index)
    return array.items[position]


@primitive("array", arity=(1, 1, 2))
def array(size: Value, origin: Value = 1) -> Array:
    """array size, (array size origin): a new array of empty lists, counted from origin
    (1 unless given)."""
    return Array([() for _ in range(_size("array", size))], integer("array", origin))


@primitive("mdarray", arity=(1, 1, 2))
def mdarray(sizes: Value, origin: Value = 1) -> Array:
    """mdarray [rows columns ...], (mdarray sizes origin): an array of arrays, one level per
    size."""
    if type(sizes) is not tuple or not sizes:
        raise doesnt_like("mdarray", sizes)
    counts = [_size("mdarray", size) for size in sizes]
    start = integer("mdarray", origin)

    def level(depth: int) -> Array:
        if depth == len(counts) - 1:
            return Array([() for _ in range(counts[depth])], start)
        return Array([level(depth + 1) for _ in range(counts[depth])], start)

    return level(0)


@primitive("listtoarray", arity=(1, 1, 2))
def listtoarray(items: Value, origin: Value = 1) -> Array:
    """listtoarray list, (listtoarray list origin): an array of the list's items."""
    if type(items) is not tuple:
        raise doesnt_like("listtoarray", items)
    return Array(list(items), integer("listtoarray", origin))


@primitive("arraytolist", arity=(1, 1, 1))
def arraytolist(value: Value) -> tuple:
    """arraytolist array: a list of the array's items (a copy: later setitems don't show)."""
    return tuple(_array("arraytolist", value).items)


@primitive("array?", "arrayp", arity=(1, 1, 1))
def array_p(value: Value) -> str:
    """array? thing: true for arrays."""
    return logo_bool(type(value) is Array)


def _holds(container: Value, array: Array) -> bool:
    """Whether `container` is `array` or holds it at any depth (no recursion)."""
    pending = [container]
    while pending:
        item = pending.pop()
        if item is array:
            return True
        if type(item) is tuple:
            pending.extend(item)
        elif type(item) is Array:
            pending.extend(item.items)
    return False


def _store(name: str, index: Value, array: Array, value: Value) -> None:
    position = integer(name, index) - array.origin
    if not 0 <= position < len(array.items):
        raise doesnt_like(name, index)
    if _holds(value, array):
        raise doesnt_like(name, value)  # an array inside itself could never be printed
    array.items[position] = value


@primitive("setitem", arity=(3, 3, 3), outputs=False)
def setitem(index: Value, array: Value, value: Value) -> None:
    """setitem n array thing: put thing at place n of the array."""
    _store("setitem", index, _array("setitem", array), value)


def _walk(name: str, indices: Value, value: Value) -> tuple[Array, Value]:
    """The innermost array an index list leads to, and the last index."""
    if type(indices) is not tuple or not indices:
        raise doesnt_like(name, indices)
    array = _array(name, value)
    for index in indices[:-1]:
        array = _array(name, array_item(name, index, array))
    return array, indices[-1]


@primitive("mditem", arity=(2, 2, 2))
def mditem(indices: Value, array: Value) -> Value:
    """mditem [i j ...] array: the item of a multi-dimensional array."""
    inner, last = _walk("mditem", indices, array)
    return array_item("mditem", last, inner)


@primitive("mdsetitem", arity=(3, 3, 3), outputs=False)
def mdsetitem(indices: Value, array: Value, value: Value) -> None:
    """mdsetitem [i j ...] array thing: put thing at that place of a multi-dimensional
    array."""
    inner, last = _walk("mdsetitem", indices, array)
    if _holds(value, _array("mdsetitem", array)):
        raise doesnt_like("mdsetitem", value)
    _store("mdsetitem", last, inner, value)
