"""From a design to its result: :func:`simulate`, the one path every face of treadex takes.

The stages run in the pipeline's order, each cached in the process's shared
:data:`core.cache.RESULTS` on a digest of exactly what it depends on:

1. tread: the image (or library pattern) → T, IT and the groove regions;
2. footprint: G on the tread's element grid;
3. road: the heights over :func:`~core.rolling.run.road_extent`, the one rule for
   how much road a run needs (with the half-space on a finer contact grid: built on
   that grid, and the elements hold its averages);
3b. contact, with ``road.contact == "halfspace"`` only: the half-space R of the whole
   road strip, solved once (:func:`core.road.halfspace.halfspace_road_pressure`) and
   windowed per step by the roll, keyed on the road, the contact settings, the
   compound's modulus and the nominal pressure F_t / A_c;
4. roll: Eq. 7-8 at every step. The method is quasi-static, so the roll does not
   depend on the speed (for a run given in revolutions or metres): another speed
   re-times the cached roll (:meth:`~core.rolling.run.RollingRun.at_speed`), and a
   new road reuses the tread-side sums of the last roll of the same tread and patch.

:func:`respond` adds the belt's response to a design's roll (:mod:`core.response`), cached
on the design's key.

Every stage records the warnings it gave; :func:`simulate` gives them again on
every call (cached or not) and lists them in :attr:`Simulation.notes`, so the same
design always says the same things.
"""

import dataclasses
import warnings
from dataclasses import dataclass

from ._warnings import captured
from .cache import RESULTS
from .design import Design, canonical_digest, library_image_digest
from .errors import TreadexError
from .rolling.kinematics import rolling_kinematics
from .rolling.run import RollingOptions, road_extent, simulate_rolling
from .units import MILLIMETRE


@dataclass(frozen=True, eq=False)
class Simulation:
    """The result of a design: every stage's value and what the run warned about.

    Attributes
    ----------
    design : Design
        What was simulated.
    tread : core.tread.pipeline.TreadImageResult
        The tread image's analysis (``tread.pattern`` is the T/IT band).
    footprint : core.contact.footprint.Footprint
        G on the patch.
    road : core.road.surface.RoadSurface
        The road the run passed over.
    run : core.rolling.run.RollingRun
        The histories and what a designer reads next to them.
    notes : tuple of str
        The warnings of every stage, first lines, sorted.
    contact_road : core.road.surface.RoadSurface
        The road on the half-space's contact grid (``road`` itself unless the design
        rolls with the half-space on a finer ``road.contact_element_size``).
    """

    design: Design
    tread: object
    footprint: object
    road: object
    run: object
    notes: tuple = ()
    contact_road: object = None

    @property
    def pattern(self):
        """The tread band's :class:`~core.tread.pattern.TreadPattern`."""
        return self.tread.pattern

    @property
    def result(self):
        """The :class:`~core.rolling.result.RollingResult` of the run."""
        return self.run.result

    @property
    def kinematics(self):
        return self.run.kinematics

    def dominant_peak(self, zone="leading"):
        """See :meth:`core.rolling.run.RollingRun.dominant_peak`."""
        return self.run.dominant_peak(zone)

    def pitch_tone(self, zone="leading"):
        """See :meth:`core.rolling.run.RollingRun.pitch_tone`."""
        return self.run.pitch_tone(zone)


def simulate(design, cache=None, progress=None, warn=True):
    """Run a design: tread → footprint and road → rolling (Eq. 7-8 at every step).

    Parameters
    ----------
    design : Design
        Everything that determines the result.
    cache : core.cache.ResultCache, optional
        Where stage results are kept (default: the process's shared cache).
    progress : callable, optional
        ``progress(fraction, message)`` during the long stages (the half-space
        solve: ``fraction`` in [0, 1] of its segments); informational only.
    warn : bool, default True
        Give the run's warnings again as Python warnings. False keeps them in
        :attr:`Simulation.notes` only, without touching the warning filters (what a
        caller in a thread of a server wants: see :mod:`core._warnings`).

    Returns
    -------
    Simulation

    Raises
    ------
    TreadexError
        A one-line message naming the bad input.

    Examples
    --------
    >>> s = simulate(Design().replace({"road.kind": "smooth", "tread.element_size": 2e-3,
    ...                                "analysis.upper_frequency": 1500.0}))  # below C/(4h): no warning
    >>> s.kinematics.steps, round(float(s.result.total_force.mean()), 6)
    (993, 4000.0)
    """
    if not isinstance(design, Design):
        raise TreadexError(f"simulate: expected a Design, got {type(design).__name__}")
    cache = RESULTS if cache is None else cache
    notes = []

    tread_key = _tread_key(design)
    tread = _staged(cache, "tread", tread_key, lambda: build_tread(design.tread), notes)
    pattern = tread.pattern

    footprint_key = canonical_digest({"footprint": design.footprint.to_dict(embed=False), "dx": pattern.dx, "dy": pattern.dy})
    _check_width(design.footprint, pattern)
    footprint = _staged(cache, "footprint", footprint_key,
                        lambda: build_footprint(design.footprint, pattern.dx, pattern.dy), notes)

    operating = design.operating
    with captured():
        warnings.simplefilter("ignore")  # sizes only: the run checks the sampling and warns
        kinematics = rolling_kinematics(operating.speed, pattern.dx, pattern.circumferential_length,
                                        footprint.shape[0], upper_frequency=0.0, **operating.run_length)
    length, width = road_extent(kinematics, footprint.shape[1], pattern.dy)
    halfspace = design.road.contact == "halfspace"
    sx, sy = _contact_subdivision(design.road, pattern) if halfspace else (1, 1)
    road_key = canonical_digest({"road": design.road.relevant(), "extent": [length, width],
                                 "grid": [pattern.dx / sx, pattern.dy / sy]})
    road = _staged(cache, "road", road_key,
                   lambda: build_road(design.road, length, width, pattern.dx / sx, pattern.dy / sy), notes)
    contact_road, contact_road_key = road, road_key
    if (sx, sy) != (1, 1):  # built on the contact grid: the elements hold its averages
        from .road.surface import coarsen_road

        road_key = canonical_digest({"coarsened": contact_road_key, "subdivision": [sx, sy]})
        road = _staged(cache, "road", road_key, lambda: coarsen_road(contact_road, sx, sy), notes)
    texture, contact_key = None, None
    if halfspace:
        from .road.halfspace import halfspace_road_pressure, nominal_pressure

        p0 = nominal_pressure(operating.load, footprint)
        contact_key = canonical_digest({"road": contact_road_key, "subdivision": [sx, sy],
                                        "poisson": design.road.poisson, "modulus": design.compound.modulus,
                                        "pressure": p0})
        report = None if progress is None else (
            lambda k, total, iterations: progress(k / total, f"half-space contact: segment {k + 1} of {total}, "
                                                             f"{iterations} iterations"))
        texture = _staged(cache, "contact", contact_key, lambda: halfspace_road_pressure(
            contact_road.heights, contact_road.dx, contact_road.dy, p0, design.compound.modulus, design.road.poisson,
            (sx, sy), progress=report), notes, record=False)  # it warns of nothing: errors only

    options = rolling_options(design)
    speed_free = operating.duration is None  # a duration sets the steps through the speed
    tread_side_key = canonical_digest({"tread": tread_key, "footprint": footprint_key, "steps": kinematics.steps,
                                       "analysis": design.analysis.to_dict(embed=False), "start_row": operating.start_row})
    # R from the bedding's settings, or from the half-space solve (keyed with its own settings)
    texture_part = {"contact": contact_key} if halfspace else {
        "bedding": [design.road.stiffness, design.road.reference_percentile]}
    roll_key = canonical_digest({
        "tread_side": tread_side_key, "road": road_key, "load": operating.load, "compound": _plain(design.compound),
        **texture_part, "run_length": operating.run_length, "speed": None if speed_free else operating.speed,
    })

    def roll():
        previous = cache.peek("tread-side:" + tread_side_key)
        run = simulate_rolling(pattern, footprint, road, operating.load, operating.speed, compound=design.compound,
                               options=options, previous=previous, texture=texture, **operating.run_length)
        cache.get("tread-side:" + tread_side_key, lambda: run)
        return run

    rolled_notes = []
    rolled = _staged(cache, "roll", roll_key, roll, rolled_notes)
    notes += [n for n in rolled_notes if n[1] not in rolled.warnings]  # sampling: checked at this speed below
    if rolled.kinematics.speed == operating.speed:
        run = rolled
        timing = [n for n in rolled_notes if n[1] in rolled.warnings]
    else:
        timing = []
        run = _staged(cache, "timing", canonical_digest([roll_key, operating.speed]),
                      lambda: rolled.at_speed(operating.speed), timing)
    notes += timing
    unique = {}
    for category, message in notes:
        unique.setdefault(message, category)
    for message, category in unique.items() if warn else ():
        warnings.warn(message, category, stacklevel=2)
    return Simulation(design=design, tread=tread, footprint=footprint, road=road, run=run,
                      notes=tuple(sorted(m.splitlines()[0] for m in unique)), contact_road=contact_road)


def respond(design, cache=None, warn=True):
    """The belt's response to a design's roll: the one path from a design to its tire response.

    The design is simulated (:func:`simulate`, cached), and its roll drives the belt of
    ``design.belt`` (:func:`core.response.response.belt_response`); the response is
    cached in the shared :data:`core.cache.RESULTS` on the design's key (which holds the belt).

    Parameters
    ----------
    design : Design
    cache : core.cache.ResultCache, optional
        Where the results are kept (default: the process's shared cache).
    warn : bool, default True
        As in :func:`simulate`.

    Returns
    -------
    tuple
        ``(simulation, response)``: the :class:`Simulation` and its
        :class:`~core.response.response.BeltResponse`.

    Examples
    --------
    >>> design = Design().replace({"road.kind": "smooth", "tread.element_size": 4e-3, "belt.model": "ring",
    ...                            "analysis.upper_frequency": 1500.0})
    >>> simulation, response = respond(design)
    >>> response.belt.model, response.modes.lateral_orders.tolist()
    ('ring', [0])
    """
    from .response.response import Radiation, belt_response

    cache = RESULTS if cache is None else cache
    simulation = simulate(design, cache=cache, warn=warn)
    belt = design.belt
    pattern = simulation.pattern

    def build():
        try:
            return belt_response(simulation.result, belt.parameters(pattern.circumferential_length, pattern.width),
                                 belt.mode_cutoff, belt.upper_frequency, lateral=belt.point_lateral,
                                 radiation=Radiation(belt.radiation_length, belt.radiation_efficiency,
                                                     belt.horn_gain_db),
                                 max_circumferential_order=belt.max_circumferential_order,
                                 max_lateral_order=belt.max_lateral_order, rotation=belt.rotation)
        except TreadexError as exc:
            message = str(exc)
            raise TreadexError(message if message.startswith(("belt.", "footprint")) else f"belt: {message}") from None

    return simulation, cache.get("response:" + canonical_digest({"design": design.key}), build)


def _staged(cache, stage, key, build, notes, record=True):
    """A stage's value from the cache (or built), adding the warnings it gave to ``notes``.

    Recording holds the process's warning-filter lock (:mod:`core._warnings`) for the
    whole build, so ``record=False`` builds a long stage that gives no warnings (the
    half-space solve, tens of seconds) without it: other threads' stages (another
    session of the app) would wait on that lock.
    """
    if not record:
        return cache.get(f"{stage}:{key}", build)

    def recorded():
        with captured(record=True) as caught:
            warnings.simplefilter("always")
            value = build()
        return value, tuple((w.category, str(w.message)) for w in caught)

    value, given = cache.get(f"{stage}:{key}", recorded)
    notes.extend(given)
    return value


def _tread_key(design):
    body = {"tread": design.tread.to_dict(embed=False)}
    if design.tread.pattern is not None:
        body["library_image_sha256"] = library_image_digest(design.tread.pattern)
    return canonical_digest(body)


def _contact_subdivision(road, pattern):
    """Contact cells per element of the half-space grid; the design's field named in an error."""
    from .road.halfspace import contact_subdivision

    try:
        return contact_subdivision(pattern.dx, pattern.dy, road.contact_element_size)
    except TreadexError as exc:
        raise TreadexError(f"road.{exc}") from None


def _plain(value):
    return {f.name: getattr(value, f.name) for f in dataclasses.fields(value)}


def _check_width(footprint, pattern):
    if footprint.width > pattern.width * (1 + 1e-9):
        raise TreadexError(
            f"footprint.width: {footprint.width / MILLIMETRE:g} mm is wider than the tread "
            f"({pattern.width / MILLIMETRE:g} mm)"
        )


def rolling_options(design):
    """The :class:`~core.rolling.run.RollingOptions` of a design's analysis, road bedding and contact model."""
    a = design.analysis
    return RollingOptions(
        edge_band_fraction=a.edge_band_fraction, lateral_bands=a.lateral_bands, ribs=a.ribs, probes=a.probes,
        start_row=design.operating.start_row, upper_frequency=a.upper_frequency, stiffness=design.road.stiffness,
        reference_percentile=design.road.reference_percentile, contact=design.road.contact, poisson=design.road.poisson,
    )


# --------------------------------------------------------------------------- the stages, uncached
def build_tread(tread):
    """The :class:`~core.tread.pipeline.TreadImageResult` of a :class:`~core.design.TreadDesign`."""
    from .tread.library import pattern_metadata
    from .tread.pipeline import analyse_tread_file

    if tread.saved is not None:
        return saved_tread(tread.saved)
    options = tread.pipeline_options()
    if tread.image is None:
        return analyse_tread_file(pattern_metadata(tread.pattern)["image_path"], **options)
    with tread.image.materialised() as path:
        return analyse_tread_file(path, **options)


def saved_tread(file):
    """A saved :class:`~core.tread.pattern.TreadPattern` as a tread analysis: its own image at element resolution.

    The pixels are the elements (T and IT as saved); there are no groove regions.
    """
    import numpy as np

    from .tread.pattern import TreadPattern
    from .tread.pipeline import TreadImageResult
    from .tread.pitch import PitchLayout

    if file.suffix != ".npz":
        raise TreadexError(f"tread: {file.filename} is not a saved tread pattern (.npz)")
    with file.materialised() as path:
        pattern = TreadPattern.from_npz(path)
    lengths = tuple(pattern.pitch_lengths) or (pattern.circumferential_length,)
    layout = PitchLayout(sequence=pattern.pitch_sequence or "M" * len(lengths), lengths_m=lengths,
                         circumference_m=pattern.circumferential_length)
    return TreadImageResult(pattern=pattern, contact=pattern.IT.astype(bool), pixel_t=pattern.T.astype(np.float32),
                            pixel_size=(pattern.dx, pattern.dy), regions=None, threshold=float("nan"), layout=layout,
                            method="saved")


def build_footprint(footprint, element_size, element_width):
    """G of a :class:`~core.design.FootprintDesign` on an element grid dx × dy [m]."""
    if footprint.kind == "measured":
        from .contact.measured import load_measured_footprint

        with footprint.map.materialised() as path:
            return load_measured_footprint(path, footprint.length, footprint.width, element_size=element_size,
                                           element_width=element_width, invert=footprint.map_invert,
                                           threshold=footprint.map_threshold)
    from .contact.footprint import parametric_footprint

    return parametric_footprint(
        footprint.length, footprint.width, element_size=element_size, element_width=element_width,
        shoulder_ratio=footprint.shoulder_ratio, shape_exponent=footprint.shape_exponent, profile=footprint.profile,
        exponent=footprint.exponent, ramp=footprint.ramp, lateral=footprint.lateral,
        lateral_strength=footprint.lateral_strength, cop_shift=footprint.cop_shift,
    )


def build_road(road, length, width, element_size, element_width, profile_width=None):
    """The :class:`~core.road.surface.RoadSurface` of a :class:`~core.design.RoadDesign`, length × width [m].

    ``profile_width`` [m] is the width a 1-D profile file is extruded to when
    ``width`` is None (``treadex road`` reads a whole file).
    """
    from .road import files, generators

    dx, dy = element_size, element_width
    if road.kind == "smooth":
        return generators.smooth_road(length, width, dx, element_width=dy)
    if road.kind == "sine":
        return generators.sinusoidal_road(length, width, dx, road.wavelength, road.amplitude,
                                          direction=road.direction, element_width=dy)
    if road.kind == "random":
        return generators.random_road(length, width, dx, mpd=road.mpd, seed=road.seed,
                                      rolloff_wavelength=road.rolloff, hurst=road.hurst, element_width=dy)
    if road.kind == "aggregate":
        return generators.aggregate_road(length, width, dx, stone_size=road.stone_size, coverage=road.coverage,
                                         mpd=road.mpd, seed=road.seed, element_width=dy)
    lateral = road.file_lateral_spacing if road.file_lateral_spacing is not None else road.file_spacing
    with road.file.materialised() as path:
        return files.load_road(path, dx, element_width=dy, length=length, width=width, unit=road.file_unit,
                               dx=road.file_spacing, dy=lateral, profile_width=profile_width)


# --------------------------------------------------------------------------- tread mechanics
@dataclass(frozen=True, eq=False)
class MechanicsSolution:
    """The FE analyses of a design's tread section (Fig. 4-11 of the paper).

    Attributes
    ----------
    section : core.mechanics.section.TreadSection
    single : core.mechanics.fe_static.SingleBlockResult
        The single block on its base (Fig. 8).
    rib : core.mechanics.fe_static.RibResult
        The rib cell and its rib factor (Fig. 9-11).
    frf : core.mechanics.fe_dynamic.TreadFRF
        The transient FRF at the carcass line (Fig. 4-6).
    notes : tuple of str
        The solver's warnings.
    """

    section: object
    single: object
    rib: object
    frf: object
    notes: tuple = ()


def solve_mechanics(mechanics, cache=None):
    """Solve a :class:`~core.design.MechanicsDesign`: static block, rib analysis and dynamic FRF (cached).

    Pure and thread-safe: the app runs it in a worker thread.
    """
    from .mechanics.fe_dynamic import tread_frf
    from .mechanics.fe_static import rib_analysis, single_block

    cache = RESULTS if cache is None else cache

    def solve():
        with captured(record=True) as caught:
            warnings.simplefilter("always")
            section = mechanics.section
            single = single_block(section, element_size=mechanics.element_size, field=True)
            rib = rib_analysis(section, element_size=mechanics.element_size, field=True)
            frf = tread_frf(section, steps=mechanics.steps, upper_frequency=mechanics.upper_frequency)
        notes = tuple(sorted({str(w.message).splitlines()[0] for w in caught}))
        return MechanicsSolution(section=section, single=single, rib=rib, frf=frf, notes=notes)

    return cache.get("mechanics:" + canonical_digest(mechanics.to_dict(embed=False)), solve)
