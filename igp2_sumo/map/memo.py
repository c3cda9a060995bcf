"""Values derived from a map object, kept on the object they derive from.

Polylines, lanes, connections and road maps are not changed once a map is loaded, so a value
computed from one of them (a smoothed centre line, a conflict zone, a lane's bounding circle)
can be kept with it: it lives exactly as long as the object and can never be handed to another
object, as a process-wide cache keyed by `id()` could once the object is freed and its id reused.
"""

from __future__ import annotations

#: values kept per object by `DerivedValueMemo.cached` before they are all dropped
MEMO_LIMIT = 256

_MISSING = object()


class DerivedValueMemo:
    """Mixin giving an immutable-once-built object a small memo of values derived from it.

    A class with `__slots__` must declare a `_memo` slot and set it to None in `__init__`;
    other classes get None from the class attribute until the first value is kept.
    """

    __slots__ = ()
    _memo = None

    def cached(self, key, build):
        """The value for `key`, built by `build()` on the first request and kept with this object.

        `key` must hold everything besides this object that the value depends on (parameters,
        other map objects: those compare by identity). At most MEMO_LIMIT values are kept, so keys
        taken from continuous inputs (end points, tolerances) cannot pile up: a full memo is
        emptied and its values are rebuilt on demand (the same values)."""
        memo = self._memo
        if memo is None:
            memo = self._memo = {}
        hit = memo.get(key, _MISSING)
        if hit is _MISSING:
            if len(memo) >= MEMO_LIMIT:
                memo.clear()
            hit = memo[key] = build()
        return hit
