"""A bounded mapping that forgets the least recently used entry first.

The planner keeps its recent groundings and the optimal plans of long texts' windows in
one, the tagging front ends their labelled texts: each is reused while it is likely to
come again (the same text from another start heading, a text that repeats itself) and
memory stays bounded.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Generic, TypeVar

K = TypeVar("K")
V = TypeVar("V")


class LRU(Generic[K, V]):
    """At most ``size`` entries; :meth:`get` counts as a use, :meth:`put` forgets the
    least recently used beyond ``size``."""

    def __init__(self, size: int):
        self.size = size
        self._items: OrderedDict[K, V] = OrderedDict()

    def get(self, key: K) -> V | None:
        if key not in self._items:
            return None
        self._items.move_to_end(key)
        return self._items[key]

    def put(self, key: K, value: V) -> None:
        self._items[key] = value
        self._items.move_to_end(key)
        while len(self._items) > self.size:
            self._items.popitem(last=False)

    def values(self):
        return self._items.values()

    def clear(self) -> None:
        self._items.clear()

    def __len__(self) -> int:
        return len(self._items)

    def __contains__(self, key) -> bool:
        return key in self._items
