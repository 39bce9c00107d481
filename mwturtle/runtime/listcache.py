"""The compiled code of lists run at run time, found without hashing deep lists.

`run :steps`, `ask :who [pos]`, a process body: each list is compiled once and its function
kept. The same list object comes back again and again (a literal in compiled code), so the
first lookup is by identity, which costs no hashing at all. A list rebuilt each time
(`run (list "fd :d)`) is found by value, but only when it is nested at most `KEY_DEPTH`
deep: Python hashes and compares tuples recursively in C, and a list nested 200 000 deep
(`repeat 200000 [make "l (list :l)]`) would exhaust the C stack and kill the process. Such
a list is still run, just compiled again each time.
"""

from __future__ import annotations

from typing import Any

from .caches import RECENT_LISTS, RecentCache

KEY_DEPTH = 100  # deeper than any list one writes; far from what the C stack can take
# The identity table holds its lists alive: it is emptied past this (as many as one half of
# the bounded table by value, so the two together keep at most three halves' functions).
IDENTITY_ENTRIES = RECENT_LISTS


def nested_at_most(value: tuple, depth: int = KEY_DEPTH) -> bool:
    """Gives whether the list holds lists at most `depth` levels deep (itself is level 1),
    looking at each level once, with no recursion."""
    level = [value]
    for _ in range(depth):
        level = [item for items in level for item in items if item.__class__ is tuple]
        if not level:
            return True
    return False


def value_key(value: tuple) -> tuple | None:
    """Gives the list itself when it may be hashed and compared safely, else None."""
    return value if nested_at_most(value) else None


class ListCache:
    """What is known of a list (its function): by identity first, then by value for lists
    shallow enough. None is "not known"."""

    def __init__(self) -> None:
        # id → (the list, kept alive so that its id is not reused, and what is known)
        self.by_identity: dict[int, tuple[tuple, Any]] = {}
        # bounded: a program that runs a new list every tick must not keep them all
        self.by_value: RecentCache[tuple, Any] = RecentCache()

    def get(self, value: tuple) -> Any | None:
        entry = self.by_identity.get(id(value))
        if entry is not None and entry[0] is value:
            return entry[1]
        key = value_key(value)
        known = None if key is None else self.by_value.get(key)
        if known is not None:
            self._remember(value, known)
        return known

    def __len__(self) -> int:
        return len(self.by_value)

    def __contains__(self, value: tuple) -> bool:
        return self.get(value) is not None

    def put(self, value: tuple, known: Any) -> None:
        key = value_key(value)
        if key is not None:
            self.by_value.put(key, known)
        self._remember(value, known)

    def _remember(self, value: tuple, known: Any) -> None:
        if len(self.by_identity) >= IDENTITY_ENTRIES:
            self.by_identity.clear()
        self.by_identity[id(value)] = (value, known)
