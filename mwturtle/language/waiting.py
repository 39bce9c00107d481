"""Which code can reach `wait`: the names a block calls in its own process.

A process runs code that can wait in generator mode (`compiler.py`), so the runtime must
know, before it runs, which procedures and lists can get to `wait`. It reads the instruction
trees, not the words: `print [please wait]` holds the word as data and `forever [wait 1]`
waits in a new process, so neither makes its block wait; `repeat 3 [wait 1]` and
`ask "t [wait 1]` run their lists in place, so they do. A list built at run time that a
primitive runs in place (`run :steps`) may hold anything: the block counts as calling
`RUNS_A_BUILT_LIST`, and the runtime takes that as "can wait".
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from . import nodes as n
from .treeify import ArityLookup, treeify

RUNS_A_BUILT_LIST = "<a list built at run time>"
EVERY_INPUT = -1  # in a primitive's `runs`: every input that is a list runs in place


def calls_in_place(
    tokens: Iterable[n.Token],
    arity_of: ArityLookup,
    runs_of: Callable[[str], tuple[int, ...] | None],
    local_names: frozenset[str] = frozenset(),
) -> frozenset[str]:
    """Gives the names a block calls as it runs, in the lists it runs in place too.

    `runs_of(name)` gives the inputs of a primitive that are lists it runs in place (None
    for a procedure, or a primitive that runs none)."""
    called: set[str] = set()
    pending: list[n.Token] = list(treeify(list(tokens), arity_of, local_names))
    while pending:
        tree = pending.pop()
        if isinstance(tree, n.Operator):
            pending.append(tree.right)
            if tree.left is not None:
                pending.append(tree.left)
            continue
        if not isinstance(tree, n.Call):
            continue
        called.add(tree.name)
        runs = runs_of(tree.name) or ()
        for index, argument in enumerate(tree.args):
            if index not in runs and EVERY_INPUT not in runs:
                pending.append(argument)
            elif isinstance(argument, n.Literal):
                if argument.list_source is not None:
                    items = list(argument.list_source.items)
                    pending.extend(treeify(items, arity_of, local_names))
            elif EVERY_INPUT in runs:
                pending.append(argument)  # `and :a :b`: most likely values, not lists
            else:
                pending.append(argument)
                called.add(RUNS_A_BUILT_LIST)
    return frozenset(called)
