"""A bounded cache for compiled lists: a program that runs a new list every tick
(`forever [run (list "fd random 10)]`) must not keep every function it ever compiled."""

from __future__ import annotations

from collections.abc import Hashable
from typing import Generic, TypeVar

Key = TypeVar("Key", bound=Hashable)
Item = TypeVar("Item")

# Compiled lists kept per cache, in each of its two halves: a program runs far fewer distinct
# lists than this again and again, and a compiled list with its source map is a few KB.
RECENT_LISTS = 512


class RecentCache(Generic[Key, Item]):
    """At most twice `size` entries, keeping what is used (an approximate LRU).

    New entries go into the young half. When it is full, the old half is forgotten and the
    young one becomes old; a hit in the old half moves the entry back to the young one. So an
    entry used at least once every `size` new entries stays, and a hit in the young half (the
    hot path) is one dict lookup: `young.get(key)`.
    """

    def __init__(self, size: int = RECENT_LISTS) -> None:
        if size < 1:
            raise ValueError("a cache holds at least one entry")
        self.size = size
        self.young: dict[Key, Item] = {}
        self.old: dict[Key, Item] = {}
        self.forgotten = 0  # entries dropped so far

    def __len__(self) -> int:
        return len(self.young) + len(self.old)

    def __contains__(self, key: object) -> bool:
        return key in self.young or key in self.old

    def get(self, key: Key) -> Item | None:
        """Give the entry for `key`, or None."""
        item = self.young.get(key)
        if item is None:
            item = self.old.pop(key, None)
            if item is not None:
                self.put(key, item)
        return item

    def put(self, key: Key, item: Item) -> None:
        """Store an entry (the oldest half goes when the young one is full)."""
        if len(self.young) >= self.size:
            self.forgotten += len(self.old)
            self.old = self.young
            self.young = {}
        self.young[key] = item
