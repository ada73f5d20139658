"""Declared stages: each step of a computation names what it reads, and its cache key is derived from exactly that.

A :class:`Stage` declares the design paths it reads (``"road"``, a section;
``"road.poisson"``, a field; ``"road.contact_settings"``, what a section's method gives;
``"design"``, all of it) and the upstream stages it takes. A section's
``relevant`` view (``"road.relevant"``: the fields its kind reads, as the section
declares them) keys on those fields and gives the build the section itself. Its build sees the design
only through :meth:`Inputs.read`, which refuses a path the stage did not declare,
so nothing the key leaves out can change the value. The key is a digest of the
declared paths' canonical JSON and the upstream stages' keys (:meth:`Evaluation.key`);
nobody writes a key by hand.

A stage whose value is small and cheap (an element grid, a run's extent) is *keyed
by value*: it is computed on every evaluation and its key is a digest of its value
(or of the part of it ``keyed_on`` names), so a downstream stage is rebuilt only when
that value changes, not whenever something it was computed from does. A stage may
*reuse* its last value: the build is given, as :attr:`Inputs.previous`, the last value
built with the same share of its inputs (the tread-side sums of a roll on a new road).

Every cached build counts in :attr:`core.cache.ResultCache.built` under the stage's
name, and the warnings it gives are recorded with its value (given again on every
evaluation, cached or not).
"""

import dataclasses
import warnings
from dataclasses import dataclass

from ._settings import canonical_digest, encode
from ._warnings import captured
from .errors import TreadexError


@dataclass(frozen=True)
class Stage:
    """One named step: what it reads, what it takes and how it is built.

    Attributes
    ----------
    name : str
        The stage's name (and its values' kind in the cache).
    build : callable
        ``build(inputs)`` → the value, from an :class:`Inputs`. A module-level function,
        so that it can be built in another process.
    reads : tuple of str
        Design paths the build reads.
    takes : tuple of str
        Upstream stages whose values the build takes.
    identity : callable, optional
        ``identity(read)`` → plain values naming what a read path refers to beyond its
        JSON (the bytes of a library pattern's image); part of the key.
    by_value : bool
        Small and cheap: built on every evaluation, keyed by its value.
    keyed_on : callable, optional
        For a stage keyed by value: the part of its value that keys it (default all of it).
    record : bool
        Record the warnings the build gives (False: a long build that gives none, or whose
        value carries its own; recording holds the process's warning-filter lock).
    reuse : tuple of str, optional
        The reads and takes whose share keys the last value given to the build as
        :attr:`Inputs.previous`.
    """

    name: str
    build: object
    reads: tuple = ()
    takes: tuple = ()
    identity: object = None
    by_value: bool = False
    keyed_on: object = None
    record: bool = True
    reuse: tuple = None


def read_path(design, path):
    """The value of a design path: a section, a field, a property or what a section's method returns."""
    if path == "design":
        return design
    value = design
    for part in path.split("."):
        value = getattr(value, part)
    return value() if callable(value) and not isinstance(value, type) else value


def _plain(path, value):
    """The JSON of a read value for a key (a whole design: its key)."""
    return value.key if path == "design" else encode(value, False)


@dataclass(frozen=True)
class Inputs:
    """What a stage's build is given: its declared reads, its upstream values, its arguments.

    Attributes
    ----------
    stage : Stage
    values : dict
        Upstream stage name → value (the stages the stage takes).
    arguments : dict
        The arguments of a parametrised stage (part of its key).
    previous : object
        The last value built with the same share of the inputs (:attr:`Stage.reuse`), or None.
    progress : callable or None
        ``progress(fraction, message)`` of the evaluation, for a long build.
    cache : core.cache.ResultCache or None
        The cache of the evaluation (a stage that evaluates another design uses it).
    """

    stage: Stage
    _design: object  #: read through :meth:`read` only
    values: dict
    arguments: dict
    previous: object = None
    progress: object = None
    cache: object = None

    def read(self, path):
        """The design's value at ``path``, which the stage must declare (else a TreadexError)."""
        if path not in self.stage.reads:
            raise TreadexError(f"stage {self.stage.name}: reads {path}, which it does not declare "
                               f"(it declares {', '.join(self.stage.reads) or 'nothing'})")
        if path.endswith(".relevant"):  # the section, which reads only the fields its relevant() names
            return read_path(self._design, path.rsplit(".", 1)[0])
        return read_path(self._design, path)

    def __getitem__(self, name):
        """The value of the upstream stage ``name``."""
        return self.values[name]


class Evaluation:
    """The stages of one design evaluated on demand: each value and key once, from the cache when it holds them.

    Parameters
    ----------
    stages : dict
        Name → :class:`Stage` (every upstream a stage takes among them).
    design : object
        What the stages read.
    cache : core.cache.ResultCache
    progress : callable, optional
        ``progress(fraction, message)``, given to the builds.
    """

    def __init__(self, stages, design, cache, progress=None):
        self.stages, self.design, self.cache, self.progress = stages, design, cache, progress
        self.values, self.keys, self.notes = {}, {}, {}

    def key(self, name, arguments=None):
        """The stage's key: a digest of its declared reads, identity, upstream keys (or its value) and arguments."""
        if arguments:
            return self._cached_key(self.stages[name], arguments)
        if name not in self.keys:
            stage = self.stages[name]
            if stage.by_value:
                value = self.value(name)
                part = value if stage.keyed_on is None else stage.keyed_on(value)
                self.keys[name] = canonical_digest({"stage": name, "value": part})
            else:
                self.keys[name] = self._cached_key(stage, {})
        return self.keys[name]

    def _cached_key(self, stage, arguments):
        body = {"stage": stage.name, "reads": self._reads(stage.reads), "takes": {t: self.key(t) for t in stage.takes}}
        if stage.identity is not None:
            body["identity"] = stage.identity(lambda path: read_path(self.design, path))
        if arguments:
            body["arguments"] = arguments
        return canonical_digest(body)

    def _reads(self, paths):
        return {path: _plain(path, read_path(self.design, path)) for path in paths}

    def value(self, name, progress=None, elsewhere=None, **arguments):
        """The stage's value: computed once an evaluation, from the cache when it holds it.

        ``progress`` replaces the evaluation's for this build; ``elsewhere(build, inputs)``
        runs a build that is not cached (in a child process, say: the inputs then carry no
        progress and no cache); ``arguments`` (plain values) parametrise the stage and its key.
        """
        if not arguments and name in self.values:
            return self.values[name]
        stage = self.stages[name]
        upstream = {t: self.value(t) for t in stage.takes}
        inputs = Inputs(stage, self.design, upstream, arguments, progress=progress or self.progress, cache=self.cache)
        if stage.by_value:
            value = stage.build(inputs)
        else:
            value = self._cached(stage, inputs, self.key(name, arguments), elsewhere)
        if not arguments:
            self.values[name] = value
        return value

    def _cached(self, stage, inputs, key, elsewhere):
        share = None
        if stage.reuse is not None:
            body = {"reads": self._reads([p for p in stage.reuse if p in stage.reads]),
                    "takes": {t: self.key(t) for t in stage.reuse if t in stage.takes}}
            share = f"{stage.name} share:{canonical_digest(body)}"
            inputs = _with(inputs, previous=self.cache.peek(share))

        def build():
            if elsewhere is not None:
                return elsewhere(stage.build, _with(inputs, progress=None, cache=None))
            return stage.build(inputs)

        if stage.record:
            def recorded():
                with captured(record=True) as caught:
                    warnings.simplefilter("always")
                    value = build()
                return value, tuple((w.category, str(w.message)) for w in caught)

            value, given = self.cache.get(f"{stage.name}:{key}", recorded)
            self.notes[stage.name] = given
        else:
            value = self.cache.get(f"{stage.name}:{key}", build)
        if share is not None:
            self.cache.get(share, lambda: value)
        return value


def _with(inputs, **changes):
    return dataclasses.replace(inputs, **changes)
