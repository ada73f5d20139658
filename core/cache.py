"""The process-wide result cache: one memory-bounded LRU that every session, command and script shares.

Results are keyed on SHA-256 digests of what determines them (a design's
:attr:`~core.design.Design.key`, or a stage's share of it). A value is measured
when it is stored (the bytes of every numpy array it reaches, each buffer once)
and its arrays are made read-only, so no user of a shared result can change it
under another. A buffer that several values hold (a stage whose value is another's,
a run re-timed from a roll) is counted once, while any of them is kept. The least
recently used values are dropped when the total would pass the bound (default 1 GB;
``TREADEX_CACHE_MB`` in the environment, or :func:`configure`). Concurrent requests
for one key wait for one computation, and :attr:`ResultCache.built` counts the builds
of each kind of value (the part of a key before its first ``:``, a stage's name).
"""

import dataclasses
import os
import threading
import types
from collections import Counter, OrderedDict

import numpy as np

from .errors import TreadexError

#: Default memory bound [bytes].
DEFAULT_MAX_BYTES = 1024**3


def _environment_bound():
    text = os.environ.get("TREADEX_CACHE_MB")
    if text is None:
        return DEFAULT_MAX_BYTES
    try:
        value = float(text)
    except ValueError:
        raise TreadexError(f"TREADEX_CACHE_MB: expected a number of megabytes, got {text!r}") from None
    if not value >= 0:
        raise TreadexError(f"TREADEX_CACHE_MB: must be >= 0, got {text!r}")
    return int(value * 2**20)


class ResultCache:
    """A thread-safe LRU of computed values, bounded by the bytes of the arrays they hold.

    Parameters
    ----------
    max_bytes : int
        Memory bound [bytes]; 0 stores nothing.

    Examples
    --------
    >>> cache = ResultCache(max_bytes=10_000)
    >>> a = cache.get("k", lambda: np.zeros(100))
    >>> cache.get("k", lambda: None) is a, a.flags.writeable, cache.stats()["bytes"]
    (True, False, 800)
    >>> b = cache.get("view:k", lambda: a[:50])  # the same buffer: counted once
    >>> cache.stats()["bytes"], cache.built["view"]
    (800, 1)
    """

    def __init__(self, max_bytes=DEFAULT_MAX_BYTES):
        self.max_bytes = int(max_bytes)
        self.hits = 0
        self.misses = 0
        #: Builds of each kind of value (a key's part before its first ":").
        self.built = Counter()
        self._lock = threading.Lock()
        self._items = OrderedDict()  # key → (value, {buffer id: bytes})
        self._held = {}  # buffer id → [bytes, values holding it]
        self._building = {}  # key → Event, set when its build ends
        self._bytes = 0

    def get(self, key, build):
        """The cached value of ``key``, or ``build()`` stored under it (and returned).

        A second caller asking for a key that is being built waits for that build.
        If the build raises, the error reaches its caller and nothing is stored.
        """
        while True:
            with self._lock:
                if key in self._items:
                    self.hits += 1
                    self._items.move_to_end(key)
                    return self._items[key][0]
                event = self._building.get(key)
                owner = event is None
                if owner:
                    event = self._building[key] = threading.Event()
            if owner:
                break
            event.wait()
        try:
            value = build()
            buffers = _frozen_buffers(value)
        except BaseException:
            with self._lock:
                del self._building[key]
            event.set()
            raise
        with self._lock:
            self.misses += 1
            self.built[str(key).split(":", 1)[0]] += 1
            self._store(key, value, buffers)
            del self._building[key]
        event.set()
        return value

    def peek(self, key, default=None):
        """The cached value of ``key`` without building it (and without counting a hit)."""
        with self._lock:
            item = self._items.get(key)
            return default if item is None else item[0]

    def _store(self, key, value, buffers):
        if sum(buffers.values()) > self.max_bytes:
            return  # larger than the whole bound: returned, not kept
        self._items[key] = (value, buffers)
        for buffer, size in buffers.items():
            held = self._held.setdefault(buffer, [size, 0])
            self._bytes += size if held[1] == 0 else 0
            held[1] += 1
        self._drop_to(self.max_bytes)

    def _drop_to(self, bound):
        """Drop the least recently used values until the bytes held are within ``bound``."""
        while self._items and self._bytes > bound:
            _, (_, buffers) = self._items.popitem(last=False)
            for buffer in buffers:
                held = self._held[buffer]
                held[1] -= 1
                if held[1] == 0:
                    self._bytes -= held[0]
                    del self._held[buffer]

    def clear(self):
        """Drop every value."""
        with self._lock:
            self._items.clear()
            self._held.clear()
            self._bytes = 0

    def resize(self, max_bytes):
        """Change the bound [bytes], dropping the oldest values that no longer fit."""
        with self._lock:
            self.max_bytes = int(max_bytes)
            self._drop_to(self.max_bytes)

    def stats(self):
        """Hits, misses, entries, bytes held and the bound."""
        with self._lock:
            return {"hits": self.hits, "misses": self.misses, "entries": len(self._items), "bytes": self._bytes,
                    "max_bytes": self.max_bytes}


def freeze(value):
    """Make every numpy array ``value`` reaches read-only; return their bytes (each buffer counted once)."""
    return sum(_frozen_buffers(value).values())


def _frozen_buffers(value):
    """Make every numpy array ``value`` reaches read-only; ``{id: bytes}`` of the buffers (and bytes) it holds.

    Another cache is not walked into (a result may name the cache it came from).
    """
    seen, buffers = set(), {}
    stack = [value]
    while stack:
        item = stack.pop()
        if item is None or isinstance(item, (bool, int, float, complex, str, bytes, type, types.ModuleType,
                                             types.FunctionType, types.BuiltinFunctionType, types.MethodType,
                                             ResultCache)):
            if isinstance(item, bytes):
                buffers[id(item)] = len(item)
            continue
        if id(item) in seen:
            continue
        seen.add(id(item))
        if isinstance(item, np.ndarray):
            base = item
            while isinstance(base.base, np.ndarray):
                base = base.base
            buffers[id(base)] = base.nbytes
            item.flags.writeable = False
            continue
        if isinstance(item, np.generic):
            continue
        if isinstance(item, dict) or isinstance(item, types.MappingProxyType):
            stack.extend(item.values())
        elif isinstance(item, (list, tuple, set, frozenset)):
            stack.extend(item)
        elif dataclasses.is_dataclass(item) or hasattr(item, "__dict__"):
            stack.extend(vars(item).values())
        elif hasattr(item, "__slots__"):
            stack.extend(getattr(item, name) for name in item.__slots__ if hasattr(item, name))
    return buffers


#: The cache of this process.
RESULTS = ResultCache(_environment_bound())


def configure(max_bytes=None):
    """Set the bound of the process's cache [bytes] (None: the default or ``TREADEX_CACHE_MB``)."""
    RESULTS.resize(_environment_bound() if max_bytes is None else max_bytes)
    return RESULTS
