"""The values of a function at its most recently used arguments: the optimizers evaluate constraints,
their Jacobians and the cost at the same parameter vectors, several times each."""

from __future__ import annotations

from collections import OrderedDict
from typing import Callable, TypeVar

T = TypeVar("T")


def recent_value(cache: OrderedDict, key: bytes, compute: Callable[[], T], size: int) -> T:
    """``cache[key]``, computed by ``compute()`` on a miss; the ``size`` most recently used keys are kept."""
    if key in cache:
        cache.move_to_end(key)
        return cache[key]
    value = cache[key] = compute()
    if len(cache) > size:
        cache.popitem(last=False)
    return value
