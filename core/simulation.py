"""From a design to its result: :func:`simulate`, the one path every face of treadex takes, as declared stages.

Each stage (:class:`core.stages.Stage`, in :data:`STAGES`) names the design paths it
reads and the stages it takes; its cache key in the process's shared
:data:`core.cache.RESULTS` is derived from exactly those. In the pipeline's order:

1. ``tread``: the image (or library pattern, keyed with its image's digest) → T, IT
   and the groove regions; ``grid``: its element size dx × dy (keyed by value, so a
   new tread on the same grid keeps the footprint), where the footprint must fit;
2. ``footprint``: G on that grid;
3. ``extent``: the steps and the road a run needs (:func:`~core.rolling.run.road_extent`),
   keyed by value; ``contact grid``: the half-space's finer cells (the element grid
   otherwise); ``contact road``: the heights on it; ``road``: their averages on the
   elements (the contact road itself on the element grid);
4. ``pressure``: the nominal pressure F_t / A_c; ``contact``: with ``road.contact ==
   "halfspace"`` the half-space R of the whole road strip, solved once
   (:func:`core.road.halfspace.halfspace_road_pressure`) and windowed per step by the
   roll (None with the bedding, whose R the roll computes); ``bedding``: the Winkler
   bedding's k and h_ref percentile (none with the half-space), keyed by value;
5. ``roll``: Eq. 7-8 at every step. The method is quasi-static, so the roll does not
   depend on the speed for a run given in revolutions or metres (``speed`` keys it only
   for a duration); ``run`` re-times it to the design's speed
   (:meth:`~core.rolling.run.RollingRun.at_speed`). A new road reuses the tread-side
   sums of the last roll of the same tread, patch, steps and analysis.

Stages not every caller needs are computed on first access, through the same cache:
:attr:`Simulation.response` (the belt's response, ``response``),
:attr:`Simulation.mechanics` (the FE section, ``mechanics``),
:attr:`Simulation.contact_comparison` (R under both contact models, ``contact
comparison``) and :meth:`Simulation.pitch_comparison` (another pitch sequence rolled,
``pitch comparison``). :func:`respond`, :func:`solve_mechanics` and
:func:`compare_sequences` are the same stages for the callers that start from a design.

Every stage records the warnings it gave; :func:`simulate` gives them again on
every call (cached or not) and lists them in :attr:`Simulation.notes`, so the same
design always says the same things.
"""

import warnings
from dataclasses import dataclass, field

from ._warnings import captured
from .cache import RESULTS
from .design import Design, library_image_digest
from .errors import TreadexError
from .rich import html_of, text_of
from .rolling.kinematics import rolling_kinematics
from .rolling.run import RollingOptions, road_extent, simulate_rolling
from .stages import Evaluation, Stage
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
    stages : core.stages.Evaluation
        The design's stages, for the ones computed on first access (:meth:`stage`).
    """

    design: Design
    tread: object
    footprint: object
    road: object
    run: object
    notes: tuple = ()
    contact_road: object = None
    stages: object = field(default=None, repr=False)

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    @property
    def plot(self):
        """The simulation's figures, as HoloViews objects (:class:`core.plotting.SimulationPlot`): drawn by the
        app's figure functions, ``dashboard.figures``, imported when a figure is asked for (core imports no
        plotting library)."""
        from .plotting import SimulationPlot

        return SimulationPlot(self)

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

    # ------------------------------------------------------------------ the stages on first access
    def stage(self, name, progress=None, elsewhere=None, **arguments):
        """The value of the design's stage ``name`` (:data:`STAGES`), built on first access and cached.

        Parameters
        ----------
        name : str
            A stage of :data:`STAGES`.
        progress : callable, optional
            ``progress(fraction, message)`` during a long build; it may raise to stop it.
        elsewhere : callable, optional
            ``elsewhere(build, inputs)`` runs a build that is not cached (in a child
            process: :meth:`core.jobs.Job.in_child`).
        **arguments
            The arguments of a parametrised stage (``pitch comparison``: ``sequence``, ``orders``).
        """
        if name not in STAGES:
            raise TreadexError(f"stage: {name!r} is not a stage; valid: {', '.join(STAGES)}")
        return self._stages().value(name, progress=progress, elsewhere=elsewhere, **arguments)

    def key(self, name, **arguments):
        """The cache key of the design's stage ``name``: what it reads, digested (equal keys, equal values)."""
        return self._stages().key(name, arguments)

    def _stages(self):
        if self.stages is None:  # built by hand: the shared cache
            object.__setattr__(self, "stages", Evaluation(STAGES, self.design, RESULTS))
        return self.stages

    @property
    def response(self):
        """The belt's :class:`~core.response.response.BeltResponse` to this run (``design.belt``)."""
        return self.stage("response")

    @property
    def mechanics(self):
        """The :class:`MechanicsSolution` of the design's FE tread section (``design.mechanics``)."""
        return self.stage("mechanics")

    @property
    def contact_comparison(self):
        """R under the Winkler bedding and the half-space where the patch first stands on the road
        (:class:`~core.road.comparison.ContactComparison`)."""
        return self.stage("contact comparison")

    def pitch_comparison(self, sequence, orders=None):
        """This design and the same with ``sequence`` as its pitch sequence, both rolled
        (:class:`~core.pitch.PitchComparison`); ``orders`` (low, high) bounds the tonal band."""
        return self.stage("pitch comparison", sequence=str(sequence).strip().upper(),
                          orders=None if orders is None else [int(orders[0]), int(orders[1])])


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
        solve: ``fraction`` in [0, 1] of its segments); it may raise to stop the run.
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
    stages = Evaluation(STAGES, design, RESULTS if cache is None else cache, progress)
    values = {name: stages.value(name) for name in ("tread", "footprint", "contact road", "road", "run")}
    stages.progress = None  # the stages built later (on first access) report to their own callers
    roll, run = stages.value("roll"), values["run"]
    notes = []
    for name in stages.notes:
        given = stages.notes[name]
        if name == "roll" and run is not roll:  # its sampling warnings were given again at this speed
            given = [n for n in given if n[1] not in roll.warnings]
        notes += given
    unique = {}
    for category, message in notes:
        unique.setdefault(message, category)
    for message, category in unique.items() if warn else ():
        warnings.warn(message, category, stacklevel=2)
    return Simulation(design=design, tread=values["tread"], footprint=values["footprint"], road=values["road"],
                      run=run, notes=tuple(sorted(m.splitlines()[0] for m in unique)),
                      contact_road=values["contact road"], stages=stages)


def respond(design, cache=None, warn=True):
    """The belt's response to a design's roll: the one path from a design to its tire response.

    The design is simulated (:func:`simulate`, cached), and its roll drives the belt of
    ``design.belt`` (:func:`core.response.response.belt_response`): the ``response``
    stage, keyed on the belt, the run and the tread.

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
    simulation = simulate(design, cache=cache, warn=warn)
    return simulation, simulation.response


def evaluate(design, name, cache=None, progress=None, elsewhere=None, **arguments):
    """One stage of a design (and the stages it takes), without simulating the rest.

    Parameters are those of :meth:`Simulation.stage`; ``cache`` as in :func:`simulate`.
    """
    if name not in STAGES:
        raise TreadexError(f"stage: {name!r} is not a stage; valid: {', '.join(STAGES)}")
    stages = Evaluation(STAGES, design, RESULTS if cache is None else cache, progress)
    return stages.value(name, elsewhere=elsewhere, **arguments)


def solve_mechanics(mechanics, cache=None, elsewhere=None):
    """Solve a :class:`~core.design.MechanicsDesign`: static block, rib analysis and dynamic FRF (cached).

    The ``mechanics`` stage of a design with this section. Pure and thread-safe;
    ``elsewhere`` as in :meth:`Simulation.stage` (the app builds it in a child process).
    """
    return evaluate(Design().replace("mechanics", mechanics), "mechanics", cache=cache, elsewhere=elsewhere)


def compare_sequences(design, sequence, orders=None, cache=None, warn=True):
    """Roll ``design`` and the design with ``sequence``; the excitation of both (:class:`~core.pitch.PitchComparison`).

    The ``pitch comparison`` stage; the runs' notes are issued as warnings, as
    :func:`simulate` issues them (``warn``).
    """
    comparison = simulate(design, cache=cache, warn=warn).pitch_comparison(sequence, orders)
    if warn:
        simulate(comparison.after.design, cache=cache, warn=True)  # cached: its warnings given again
    return comparison


# --------------------------------------------------------------------------- the stages' builds
def _tread(inputs):
    return build_tread(inputs.read("tread"))


def _library_image(read):
    """A library pattern is named by its image's bytes too (a regenerated library is another input)."""
    pattern = read("tread").pattern
    return {} if pattern is None else {"library_image_sha256": library_image_digest(pattern)}


def _grid(inputs):
    pattern = inputs["tread"].pattern
    width = inputs.read("footprint.width")
    if width > pattern.width * (1 + 1e-9):
        raise TreadexError(f"footprint.width: {width / MILLIMETRE:g} mm is wider than the tread "
                           f"({pattern.width / MILLIMETRE:g} mm)")
    return {"dx": pattern.dx, "dy": pattern.dy}


def _footprint(inputs):
    grid = inputs["grid"]
    return build_footprint(inputs.read("footprint"), grid["dx"], grid["dy"])


def _speed(inputs):
    return {"speed": inputs.read("operating.speed"), "timed": "duration" in inputs.read("operating.run_length")}


def _speed_key(value):
    """A run given in revolutions or metres rolls at any speed the same way: the speed keys only a duration."""
    return value if value["timed"] else {"speed": None}


def _extent(inputs):
    pattern, footprint = inputs["tread"].pattern, inputs["footprint"]
    with captured():
        warnings.simplefilter("ignore")  # sizes only: the run checks the sampling and warns
        kinematics = rolling_kinematics(inputs["speed"]["speed"], pattern.dx, pattern.circumferential_length,
                                        footprint.shape[0], upper_frequency=0.0,
                                        **inputs.read("operating.run_length"))
    length, width = road_extent(kinematics, footprint.shape[1], pattern.dy)
    return {"steps": kinematics.steps, "length": length, "width": width}


def _contact_grid(inputs):
    """The half-space's contact cells: ``subdivision`` per element; the element grid with the bedding."""
    from .road.halfspace import contact_subdivision

    grid = inputs["grid"]
    sx, sy = 1, 1
    if inputs.read("road.contact") == "halfspace":
        try:
            sx, sy = contact_subdivision(grid["dx"], grid["dy"], inputs.read("road.contact_element_size"))
        except TreadexError as exc:
            raise TreadexError(f"road.{exc}") from None
    return {"dx": grid["dx"] / sx, "dy": grid["dy"] / sy, "subdivision": [sx, sy]}


def _contact_road(inputs):
    extent, grid = inputs["extent"], inputs["contact grid"]
    return build_road(inputs.read("road.relevant"), extent["length"], extent["width"], grid["dx"], grid["dy"])


def _road(inputs):
    """The road on the elements: the contact road itself, or its averages over each element's cells."""
    road = inputs["contact road"]
    sx, sy = inputs["contact grid"]["subdivision"]
    if (sx, sy) == (1, 1):
        return road
    from .road.surface import coarsen_road

    return coarsen_road(road, sx, sy)


def _pressure(inputs):
    from .road.halfspace import nominal_pressure

    return {"p0": nominal_pressure(inputs.read("operating.load"), inputs["footprint"])}


def _contact(inputs):
    settings = inputs.read("road.contact_settings")
    if settings["contact"] != "halfspace":
        return None  # the bedding's R is the roll's
    from .road.halfspace import halfspace_road_pressure

    road, grid, progress = inputs["contact road"], inputs["contact grid"], inputs.progress
    report = None if progress is None else (
        lambda k, total, iterations: progress(k / total, f"half-space contact: segment {k + 1} of {total}, "
                                                         f"{iterations} iterations"))
    return halfspace_road_pressure(road.heights, road.dx, road.dy, inputs["pressure"]["p0"],
                                   inputs.read("compound.modulus"), settings["poisson"],
                                   tuple(grid["subdivision"]), progress=report)


def _roll(inputs):
    from .road.halfspace import DEFAULT_POISSON

    contact, bedding = inputs.read("road.contact_settings"), inputs["bedding"]  # Poisson's ratio: the half-space's
    options = options_of(inputs.read("analysis"), inputs.read("operating.start_row"), bedding["stiffness"],
                         bedding["reference_percentile"], contact["contact"], contact.get("poisson", DEFAULT_POISSON))
    return simulate_rolling(inputs["tread"].pattern, inputs["footprint"], inputs["road"], inputs.read("operating.load"),
                            inputs["speed"]["speed"], compound=inputs.read("compound"), options=options,
                            previous=inputs.previous, texture=inputs["contact"],
                            **inputs.read("operating.run_length"))


def _bedding(inputs):
    """The Winkler bedding's settings; with the half-space the roll reads none (its R is the solve's)."""
    from .road.pressure import DEFAULT_PERCENTILE

    if inputs.read("road.contact") == "halfspace":
        return {"stiffness": None, "reference_percentile": DEFAULT_PERCENTILE}
    return {"stiffness": inputs.read("road.stiffness"),
            "reference_percentile": inputs.read("road.reference_percentile")}


def _run(inputs):
    roll, speed = inputs["roll"], inputs.read("operating.speed")
    return roll if roll.kinematics.speed == speed else roll.at_speed(speed)


def _response(inputs):
    from .response.response import Radiation, belt_response

    belt, pattern = inputs.read("belt"), inputs["tread"].pattern
    try:
        return belt_response(inputs["run"].result, belt.parameters(pattern.circumferential_length, pattern.width),
                             belt.mode_cutoff, belt.upper_frequency, lateral=belt.point_lateral,
                             radiation=Radiation(belt.radiation_length, belt.radiation_efficiency, belt.horn_gain_db),
                             max_circumferential_order=belt.max_circumferential_order,
                             max_lateral_order=belt.max_lateral_order, rotation=belt.rotation)
    except TreadexError as exc:
        message = str(exc)
        raise TreadexError(message if message.startswith(("belt.", "footprint")) else f"belt: {message}") from None


def _mechanics(inputs):
    from .mechanics.fe_dynamic import tread_frf
    from .mechanics.fe_static import rib_analysis, single_block

    mechanics = inputs.read("mechanics")
    with captured(record=True) as caught:
        warnings.simplefilter("always")
        section = mechanics.section
        if mechanics.model == "finite-strain":
            from .mechanics import finite_strain

            road = mechanics.finite_strain_options()
            single = finite_strain.single_block(section, mechanics.element_size, field=True, **road).result
            rib = finite_strain.rib_analysis(section, mechanics.element_size, field=True, **road).result
            static_model = f"finite strain, μ = {road['friction']:g}, {100 * mechanics.compression:g} % compression"
            if mechanics.material == "mooney-rivlin":
                static_model += f", Mooney-Rivlin share {mechanics.mooney_rivlin_share:g}"
        else:
            single = single_block(section, element_size=mechanics.element_size, field=True)
            rib = rib_analysis(section, element_size=mechanics.element_size, field=True)
            static_model = "linear"
        frf = tread_frf(section, steps=mechanics.steps, upper_frequency=mechanics.upper_frequency)
    notes = tuple(sorted({str(w.message).splitlines()[0] for w in caught}))
    return MechanicsSolution(section=section, single=single, rib=rib, frf=frf, notes=notes, static_model=static_model)


def _contact_comparison(inputs):
    """Both models' R where the patch first stands on the road (start row 0), at p0 = F_t / A_c.

    The bedding's h_ref is the percentile of the heights under this patch (a Winkler
    run takes it over its whole road strip).
    """
    from .road.comparison import compare_contact_models

    progress = inputs.progress
    report = None if progress is None else (
        lambda iterations: progress(None, f"half-space under the patch: {iterations} iterations"))
    return compare_contact_models(inputs["footprint"], inputs["road"], inputs["pressure"]["p0"],
                                  inputs.read("compound.modulus"), inputs.read("compound.depth"),
                                  inputs.read("road.stiffness"),
                                  inputs.read("road.reference_percentile"), inputs.read("road.poisson"),
                                  contact_road=inputs["contact road"], progress=report)


def _pitch_comparison(inputs):
    from .pitch import PitchComparison, apply_sequence, design_sequence, rules_of
    from .tread.pitch_design import analyse

    design, sequence = inputs.read("design"), inputs.arguments["sequence"]
    orders = inputs.arguments.get("orders")
    orders = None if orders is None else tuple(orders)
    after = apply_sequence(design, sequence)
    ratios = rules_of(design).ratios
    return PitchComparison(before=simulate(design, cache=inputs.cache, warn=False),
                           after=simulate(after, cache=inputs.cache, warn=False),
                           analysis_before=analyse(design_sequence(design), ratios, orders),
                           analysis_after=analyse(after.tread.pitch_sequence, ratios, orders))


def _declare(*stages):
    declared = {}
    for stage in stages:
        missing = [t for t in stage.takes if t not in declared]
        if missing:  # the declarations run in the pipeline's order: a stage takes only what comes before it
            raise TypeError(f"stage {stage.name} takes {missing}, declared after it")
        declared[stage.name] = stage
    return declared


#: The stages of a design, in the pipeline's order: what each reads and takes (see the module's docstring).
STAGES = _declare(
    Stage("tread", _tread, reads=("tread",), identity=_library_image),
    Stage("grid", _grid, reads=("footprint.width",), takes=("tread",), by_value=True),
    Stage("footprint", _footprint, reads=("footprint",), takes=("grid",)),
    Stage("speed", _speed, reads=("operating.speed", "operating.run_length"), by_value=True, keyed_on=_speed_key),
    Stage("extent", _extent, reads=("operating.run_length",), takes=("tread", "footprint", "speed"), by_value=True),
    Stage("contact grid", _contact_grid, reads=("road.contact", "road.contact_element_size"), takes=("grid",),
          by_value=True),
    Stage("contact road", _contact_road, reads=("road.relevant",), takes=("extent", "contact grid")),
    Stage("road", _road, takes=("contact road", "contact grid")),
    Stage("pressure", _pressure, reads=("operating.load",), takes=("footprint",), by_value=True),
    Stage("contact", _contact, reads=("road.contact_settings", "compound.modulus"),
          takes=("contact road", "contact grid", "pressure"), record=False),  # it warns of nothing: errors only
    Stage("bedding", _bedding, reads=("road.contact", "road.stiffness", "road.reference_percentile"), by_value=True),
    Stage("roll", _roll, reads=("analysis", "operating.start_row", "operating.load", "operating.run_length", "compound",
                                "road.contact_settings"),
          takes=("tread", "footprint", "road", "extent", "contact", "bedding", "speed"),
          reuse=("tread", "footprint", "extent", "analysis", "operating.start_row")),
    Stage("run", _run, reads=("operating.speed",), takes=("roll",)),
    Stage("response", _response, reads=("belt",), takes=("tread", "run"), record=False),
    Stage("mechanics", _mechanics, reads=("mechanics",), record=False),  # its solution carries its notes
    Stage("contact comparison", _contact_comparison,
          reads=("compound.modulus", "compound.depth", "road.stiffness", "road.reference_percentile", "road.poisson"),
          takes=("footprint", "road", "contact road", "pressure"), record=False),
    Stage("pitch comparison", _pitch_comparison, reads=("design",), record=False),
)


def rolling_options(design):
    """The :class:`~core.rolling.run.RollingOptions` of a design's analysis, road bedding and contact model."""
    road = design.road
    return options_of(design.analysis, design.operating.start_row, road.stiffness, road.reference_percentile,
                      road.contact, road.poisson)


def options_of(analysis, start_row, stiffness, reference_percentile, contact, poisson):
    """The :class:`~core.rolling.run.RollingOptions` of an analysis section, the start row [-], the bedding
    (k [Pa/m] or None, h_ref percentile [%]) and the contact model with its Poisson's ratio [-]."""
    a = analysis
    return RollingOptions(
        edge_band_fraction=a.edge_band_fraction, lateral_bands=a.lateral_bands, ribs=a.ribs, probes=a.probes,
        start_row=start_row, upper_frequency=a.upper_frequency, stiffness=stiffness,
        reference_percentile=reference_percentile, contact=contact, poisson=poisson,
    )


# --------------------------------------------------------------------------- the builds, uncached
def build_tread(tread):
    """The :class:`~core.tread.pipeline.TreadImageResult` of a :class:`~core.design.TreadDesign`."""
    from .tread.library import pattern_metadata
    from .tread.pipeline import analyse_tread_file

    if tread.saved is not None:
        return saved_tread(tread.saved)
    if tread.drawing is not None:
        from .tread.cad.drawing import analyse_tread_drawing

        with tread.drawing.materialised() as path:
            return analyse_tread_drawing(path, **tread.drawing_options())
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
    static_model : str
        How the static analyses were made: "linear", or "finite strain, μ = …, … % compression".
    """

    section: object
    single: object
    rib: object
    frf: object
    notes: tuple = ()
    static_model: str = "linear"
