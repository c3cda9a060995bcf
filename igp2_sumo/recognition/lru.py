"""A dict that keeps its most recently used entries (the recogniser's per-vehicle caches and
the piecewise smoother's solved pieces)."""

from __future__ import annotations

from collections import OrderedDict


class LRU(OrderedDict):
    """At most `size` entries; `put` and `get_or_create` drop the least recently used beyond it."""

    def __init__(self, size: int):
        super().__init__()
        self.size = size

    def touch(self, key):
        if key in self:
            self.move_to_end(key)

    def put(self, key, value):
        self[key] = value
        self.move_to_end(key)
        while len(self) > self.size:
            self.popitem(last=False)

    def get_or_create(self, key, factory):
        found = self.get(key)
        if found is None:
            found = factory()
            self.put(key, found)
        else:
            self.move_to_end(key)
        return found
