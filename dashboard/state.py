"""The app state: one :class:`core.design.Design`, its :func:`core.simulation.simulate` result, and the actions on them.

:class:`AppState` holds the session's design and the :class:`~core.simulation.Simulation`
of it; the sidebar's settings objects (:mod:`dashboard.settings`) are the
widget-facing form of the design's sections. An edit becomes a dotted design
change (``design.replace``), and the new design is simulated; the stages come
from the process's shared cache (:data:`core.cache.RESULTS`), so a speed change
re-times the last roll and a second session of the default design costs nothing.
A change that raises :class:`~core.errors.TreadexError` leaves the previous design
in place: results stay, the widgets show the previous values again, and the
one-line message goes to ``notify``.

Nothing here draws; the views read the results.
"""

import contextlib

import param

from core.design import UNIT_SYSTEMS, Design, EmbeddedFile, TreadDesign
from core.errors import TreadexError, describe
from core.simulation import simulate
from core.simulation import solve_mechanics as solve_section

from .background import SessionRunner
from .settings import (
    HIDDEN,
    BeltSettings,
    DynamicsSettings,
    FootprintSettings,
    MechanicsSettings,
    OperatingSettings,
    RoadSettings,
    TreadSettings,
)

#: Largest accepted upload (tread image, pressure map, road file, project) [bytes].
MAX_UPLOAD_BYTES = 15 * 1024 * 1024
#: Tread settings that are choices of the computation, not of the source: kept when the pattern changes.
KEPT_ON_NEW_PATTERN = ("element_size", "rib_factor_law", "it_threshold", "cleanup_area")


def first_line(error):
    """The one-line message of an error."""
    return str(error).splitlines()[0] if str(error) else type(error).__name__


def runs_in_background(design):
    """Whether a design is simulated in a thread: the half-space solve takes tens of seconds a revolution."""
    return design.road.contact == "halfspace"


class AppState(param.Parameterized):
    """One session's design, its simulation and the actions on them.

    Parameters
    ----------
    notify : callable, optional
        Called with the one-line message of a refused change.
    warn : callable, optional
        Called once per session with each distinct warning of a run.
    pattern : str, optional
        Library pattern of the first design (default the design's own).
    design : core.design.Design, optional
        The first design (default ``Design()``).
    compute : bool, default True
        Simulate the first design now.
    batch : callable, optional
        Context manager that batches the page updates of one change (the app's).
    """

    design = param.ClassSelector(class_=Design, precedence=HIDDEN, doc="The design in force (SI).")
    simulation = param.Parameter(default=None, precedence=HIDDEN, doc="core Simulation of the design.")
    units = param.Selector(default="SI", objects=list(UNIT_SYSTEMS), precedence=HIDDEN,
                           doc="Unit system of every label, axis and widget (the design's units).")

    tread = param.ClassSelector(class_=TreadSettings, precedence=HIDDEN, doc="Tread image settings.")
    footprint = param.ClassSelector(class_=FootprintSettings, precedence=HIDDEN, doc="Footprint settings.")
    road = param.ClassSelector(class_=RoadSettings, precedence=HIDDEN, doc="Road settings.")
    operating = param.ClassSelector(class_=OperatingSettings, precedence=HIDDEN, doc="Operating point.")
    mechanics = param.ClassSelector(class_=MechanicsSettings, precedence=HIDDEN, doc="FE tread section.")
    dynamics = param.ClassSelector(class_=DynamicsSettings, precedence=HIDDEN, doc="Eq. 1-3 calculator inputs.")
    belt = param.ClassSelector(class_=BeltSettings, precedence=HIDDEN, doc="The belt of the tire response.")
    selected_region = param.Integer(default=None, allow_None=True, precedence=HIDDEN,
                                    doc="Id of the groove region picked on the tread image.")
    uploads = param.Dict(default={}, precedence=HIDDEN,
                         doc="The last uploaded tread of each source kind ('image', 'saved'), to switch back to.")

    tread_result = param.Parameter(default=None, precedence=HIDDEN, doc="core TreadImageResult (simulation.tread).")
    footprint_result = param.Parameter(default=None, precedence=HIDDEN, doc="core Footprint (simulation.footprint).")
    road_result = param.Parameter(default=None, precedence=HIDDEN, doc="core RoadSurface (simulation.road).")
    run = param.Parameter(default=None, precedence=HIDDEN, doc="core RollingRun (simulation.run).")
    mechanics_result = param.Parameter(default=None, precedence=HIDDEN, doc="core MechanicsSolution of the FE section.")
    revision = param.Integer(default=0, precedence=HIDDEN, doc="Counts successful updates of the results.")
    notes = param.List(default=[], precedence=HIDDEN, doc="Warnings of the last successful run (validation notes).")
    last_error = param.String(default="", precedence=HIDDEN, doc="Message of the last refused change.")
    busy = param.Boolean(default=False, precedence=HIDDEN, doc="True while the core computes.")
    baseline = param.ClassSelector(class_=Design, default=None, allow_None=True, precedence=HIDDEN,
                                   doc="The design pinned as baseline (A) of the comparison and the report.")
    pending = param.ClassSelector(class_=Design, default=None, allow_None=True, precedence=HIDDEN,
                                  doc="A design being simulated in the background (a half-space solve); the "
                                      "results shown stay those of `design` until it is done.")
    progress = param.Number(default=0.0, bounds=(0.0, 1.0), precedence=HIDDEN,
                            doc="Share of the background solve done.")
    progress_message = param.String(default="", precedence=HIDDEN, doc="What the background solve is doing.")

    def __init__(self, notify=None, warn=None, pattern=None, design=None, compute=True, batch=None, **params):
        design = Design() if design is None else design
        if pattern is not None:
            design = design.replace("tread", TreadDesign(pattern=pattern))
        super().__init__(design=design, units=design.units, tread=TreadSettings(), footprint=FootprintSettings(),
                         road=RoadSettings(), operating=OperatingSettings(), mechanics=MechanicsSettings(),
                         dynamics=DynamicsSettings(), belt=BeltSettings(), **params)
        self._notify = notify or (lambda message: None)
        self._warn = warn or (lambda message: None)
        self._batch = batch or contextlib.nullcontext  # the app batches the page updates of one change
        self._holding = 0
        self._pending = []
        self._showing = False
        self._warned = set()
        self.jobs = SessionRunner()  # every long computation of the session (its tabs' too)
        self._job = None  # the background simulation of `pending`
        self._show(design)
        for settings in self.sections():
            names = [n for n in settings.param if n not in ("name", "units")]
            settings.param.watch(self._edited, names)
        self.param.watch(self._units_switched, "units")
        if compute:
            self.apply(design)

    def sections(self):
        """The settings objects of the sidebar and the tabs."""
        return (self.tread, self.footprint, self.road, self.operating, self.mechanics, self.dynamics, self.belt)

    # ------------------------------------------------------------------ changes
    @contextlib.contextmanager
    def hold(self):
        """Gather the edits made inside into one change (one simulation)."""
        self._holding += 1
        try:
            yield
        finally:
            self._holding -= 1
        if not self._holding and self._pending:
            pending, self._pending = self._pending, []
            self.edit(*pending)

    @property
    def target(self):
        """The design the next edit changes: the one being simulated in the background, else the one in force."""
        return self.design if self.pending is None else self.pending

    def edit(self, *changes):
        """Apply design changes ({dotted path: SI value}, in order); False (nothing changed) on bad input."""
        if self._holding:
            self._pending.extend(changes)
            return True
        try:
            design = self.target
            for change in changes:
                design = design.replace(change)
        except TreadexError as exc:
            return self._refuse(exc)
        return self.apply(design)

    def apply(self, design, source=""):
        """Make ``design`` the session's design and publish its simulation; False (previous kept) on bad input.

        ``source`` (a file name) starts the message of a refusal. A half-space design
        is simulated in a thread (:meth:`_simulate_in_background`); a new design
        supersedes one still being simulated.
        """
        self.stop_background()
        if runs_in_background(design):
            return self._simulate_in_background(design, source)
        self.busy = True
        try:
            simulation = simulate(design, warn=False)  # its notes hold the warnings (shown once a session)
        except TreadexError as exc:
            return self._refuse(exc, prefix=f"{source}: " if source else "")
        finally:
            self.busy = False
        self._publish(simulation)
        return True

    def _simulate_in_background(self, design, source):
        """Simulate ``design`` as a job of the session's runner; its result is published on the session's thread.

        Meanwhile ``pending`` holds it, the widgets show it and the results stay those of
        the design in force. Served, this returns True at once; unserved (scripts,
        tests) the job runs to its end first and this returns whether it was applied.
        """
        applied = []

        def progress(job):
            self.param.update(progress=job.progress, progress_message=job.message or "half-space contact: starting")

        def done(job):
            if job is not self._job:  # cancelled or superseded
                return
            progress(job)
            self.stop_background()
            if job.status == "done":
                self._publish(job.result)
                applied.append(True)
            elif job.status == "failed":
                error = job.exception
                if not isinstance(error, TreadexError):
                    error = f"half-space contact: the solve failed ({type(error).__name__}: {first_line(error)})"
                self._refuse(error, prefix=f"{source}: " if source else "")

        self.param.update(pending=design, busy=True, progress=0.0, progress_message="half-space contact: starting")
        self._show(design)
        job = self._job = self.jobs.job("half-space contact",
                                        lambda job: simulate(design, warn=False, progress=job.report))
        self.jobs.start(job, progress=progress, done=done)
        return bool(applied) or self._job is job

    def stop_background(self):
        """End the background simulation, if any (its thread stops at its next progress report)."""
        job, self._job = self._job, None
        if job is not None:
            self.jobs.drop(job)
            self.param.update(pending=None, busy=False, progress=0.0, progress_message="")

    def cancel_solve(self):
        """Cancel the background simulation: the widgets show the design in force again. False if none ran."""
        if self._job is None:
            return False
        self.stop_background()
        self._show(self.design, self.simulation)
        self.units = self.design.units
        self._notify("half-space contact: cancelled; the design in force is unchanged")
        return True

    def reject(self, message):
        """Refuse a change: record and show its one-line message; returns False."""
        message = str(message).splitlines()[0] if message else "refused"
        self.last_error = message
        self._notify(message)
        return False

    def _refuse(self, error, prefix=""):
        target = self.target  # the widgets show the design in force (or being simulated) again
        self._show(target, self.simulation)
        self.units = target.units
        return self.reject(prefix + first_line(error))

    def _publish(self, simulation):
        for note in simulation.notes:
            if note not in self._warned:  # each distinct warning is shown once per session
                self._warned.add(note)
                self._warn(note)
        design = simulation.design
        self._show(design, simulation)
        if design.tread.pattern is None:
            kind = ("image" if design.tread.image is not None else "drawing" if design.tread.drawing is not None
                    else "saved")
            if self.uploads.get(kind) != design.tread:
                self.uploads = {**self.uploads, kind: design.tread}
        tread = simulation.tread
        if self.selected_region is not None and (tread.regions is None or self.selected_region > len(tread.regions)):
            self.selected_region = None
        results = dict(tread_result=tread, footprint_result=simulation.footprint, road_result=simulation.road,
                       run=simulation.run)
        changed = {name: value for name, value in results.items() if getattr(self, name) is not value}
        with self._batch(), param.parameterized.batch_call_watchers(self):
            # views of unchanged stages are left alone
            self.param.update(design=design, simulation=simulation, units=design.units, notes=list(simulation.notes),
                              last_error="", **changed)
            self.revision += 1

    def _show(self, design, simulation=None):
        """Put a design on the settings (no edit results from it)."""
        self._showing = True
        try:
            for settings in self.sections():
                settings.units = design.units
            for settings in (self.footprint, self.road, self.mechanics, self.dynamics, self.belt, self.tread):
                settings.show(design)
            revolutions = None
            if simulation is not None and simulation.design is design:
                k = simulation.kinematics
                revolutions = k.distance / k.circumference
            self.operating.show(design, revolutions)
        finally:
            self._showing = False

    def _edited(self, *events):
        if self._showing or any(getattr(e.obj, "converting", False) for e in events):
            return
        settings = events[0].obj
        names = [e.name for e in events]
        if settings is self.tread and {"source", "pattern"} & set(names):
            self._new_tread_source("pattern" in names)
            return
        self.edit(settings.design_changes(names))

    def _units_switched(self, event):
        if event.new == self.target.units:  # the design's own units, published with it
            return
        self._showing = True
        try:
            for settings in self.sections():
                settings.units = event.new
        finally:
            self._showing = False
        self.edit({"units": event.new})

    def _new_tread_source(self, pattern_chosen):
        """A library pattern (its own settings, the computation's kept) or the last uploaded tread."""
        source = "library" if pattern_chosen else self.tread.source
        if source == "library":
            kept = {name: getattr(self.target.tread, name) for name in KEPT_ON_NEW_PATTERN}
            tread = TreadDesign(pattern=self.tread.pattern, **kept)
        else:
            tread = self.uploads.get(source)
            if tread is None:
                what = {"image": "an image", "drawing": "a drawing (.dxf, .svg)"}.get(source, "a saved pattern (.npz)")
                return self._refuse(f"tread: upload {what} first")
        self.selected_region = None
        return self.edit({"tread": tread, "analysis.probes": ()})

    # ------------------------------------------------------------------ the baseline (issue 16)
    def pin_baseline(self):
        """Pin the design in force as the baseline (A) that the Sweep tab's Compare part and the report compare with."""
        self.baseline = self.design
        return True

    def clear_baseline(self):
        """Remove the baseline."""
        self.baseline = None
        return True

    # ------------------------------------------------------------------ uploads and projects
    def refuse_large_upload(self, filename, size):
        """Refuse a file of ``size`` bytes above the upload limit (the page checks before it sends); returns False."""
        return self.reject(f"upload: {filename} is {size / 2**20:.1f} MB, above the "
                           f"{MAX_UPLOAD_BYTES / 2**20:.0f} MB limit")

    def _acceptable(self, filename, data):
        if data is None or len(data) == 0:
            return self.reject(f"upload: {filename or 'file'} is empty")
        if len(data) > MAX_UPLOAD_BYTES:
            return self.refuse_large_upload(filename, len(data))
        return True

    def upload_tread_image(self, filename, data):
        """Use an uploaded tread image (a saved ``.npz`` pattern, a ``.dxf`` or ``.svg`` drawing); on bad bytes the
        previous tread stays."""
        from core.tread.cad.drawing import is_drawing

        if not self._acceptable(filename, data):
            return False
        try:
            if str(filename).lower().endswith(".npz"):
                tread = TreadDesign.from_saved(filename, data)
            elif is_drawing(filename):
                tread = TreadDesign.from_drawing(filename, data, **self.tread.drawing_settings())
            else:
                # the method a user chose carries over; a library pattern's own does not (an upload's default: auto)
                settings = {**self.tread.image_settings(), "method": self.design.tread.method}
                tread = TreadDesign.from_image(filename, data, **settings)
        except TreadexError as exc:
            return self._refuse(exc)
        previous = self.selected_region
        self.selected_region = None
        if self.edit({"tread": tread, "analysis.probes": ()}):
            return True
        self.selected_region = previous
        return False

    def upload_footprint_map(self, filename, data):
        """Use a measured pressure map (CSV grid or image) as the footprint."""
        if not self._acceptable(filename, data):
            return False
        try:
            file = EmbeddedFile(filename, data)
        except TreadexError as exc:
            return self._refuse(exc)
        return self.edit({"footprint.kind": "measured", "footprint.map": file})

    def upload_road_file(self, filename, data):
        """Use a road height file (.csv, .npy or .crg); the form's file spacing unless the design has one."""
        if not self._acceptable(filename, data):
            return False
        try:
            file = EmbeddedFile(filename, data)
        except TreadexError as exc:
            return self._refuse(exc)
        spacing = self.target.road.file_spacing
        if spacing is None:
            spacing = self.road.si()["file_spacing"]
        return self.edit({"road.kind": "file", "road.file": file, "road.file_spacing": spacing})

    def project_json(self):
        """The ``.treadex.json`` project of the design in force."""
        return self.design.to_json()

    def open_project(self, filename, data):
        """Apply a project file's design; on any error nothing is applied. Returns True on success."""
        if len(data or b"") > MAX_UPLOAD_BYTES:
            return self.refuse_large_upload(filename, len(data))
        try:
            design = Design.from_json(data, source=filename)
        except TreadexError as exc:
            return self.reject(first_line(exc))
        previous = self.selected_region
        self.selected_region = None
        if self.apply(design, source=filename):
            return True
        self.selected_region = previous
        return False

    # ------------------------------------------------------------------ the tread image and the patch
    def set_region_ratio(self, region_id, ratio):
        """Annotate groove region ``region_id`` with a rib-height ratio in [0, 1]; T updates at once."""
        from core.tread.regions import annotate_region

        result = self.tread_result
        if result is None or result.regions is None:
            return self.reject(f"region {describe(region_id)}: this tread has no groove regions")
        try:
            annotations = annotate_region(result.regions, self.target.tread.resolved().annotations, region_id,
                                          ratio, source=f"region {region_id} ratio")
        except TreadexError as exc:
            return self.reject(first_line(exc))
        return self.edit({"tread.annotations": annotations})

    def select_point(self, along, across):
        """Select the groove region under a tapped point of the tread image ([m] from its top-left corner)."""
        from core.tread.regions import locate

        result = self.tread_result
        if result is None or result.regions is None:
            return None
        try:
            self.selected_region = locate(result.regions, (along, across), name="tap")
        except TreadexError:
            self.selected_region = None
        return self.selected_region

    def add_probe(self, row, column):
        """Follow the force of patch element (row, column)."""
        probe = (int(row), int(column))
        probes = self.target.analysis.probes
        if probe not in probes:
            self.edit({"analysis.probes": probes + (probe,)})

    # ------------------------------------------------------------------ tread mechanics (issue 7)
    def solve_mechanics(self):
        """Solve the design's FE section now (shared cache); False (previous result kept) on bad input."""
        self.busy = True
        try:
            result = solve_section(self.design.mechanics)
        except TreadexError as exc:
            return self.reject(first_line(exc))
        finally:
            self.busy = False
        self.apply_mechanics(result)
        return True

    def apply_mechanics(self, result):
        """Publish a :class:`core.simulation.MechanicsSolution` (its warnings go to ``warn``)."""
        for note in result.notes:
            self._warn(note)
        self.mechanics_result = result
