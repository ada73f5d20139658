"""``simulation.plot``: a simulation's figures, drawn by a plotting backend found by name at call time.

This is pandas' plotting-backend pattern: core never imports a plotting library. Each
method of :class:`SimulationPlot` imports the backend module (:data:`BACKEND`,
``dashboard.figures``: HoloViews on Bokeh, the app's own figure functions) when it is
called and hands it the simulation's results, so a figure in a notebook or a script is
the figure the app's tab draws. The methods return HoloViews objects::

    hv.save(simulate(design).plot.spectrum("leading"), "s.html")

If the backend is not installed (treadex without its app), a call raises
:class:`~core.errors.TreadexError` saying so; nothing else of core needs it.
"""

import importlib

from .errors import TreadexError

#: The module that draws the figures (the app's figure functions).
BACKEND = "dashboard.figures"


def backend(name=BACKEND):
    """The plotting backend module ``name``, imported now; TreadexError if it (or what it needs) is missing."""
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        raise TreadexError(f"plot: the plotting backend {name!r} cannot be imported ({exc}); install treadex with "
                           "its app (panel, holoviews, bokeh) to draw figures") from None


class SimulationPlot:
    """The figures of a :class:`~core.simulation.Simulation` (``simulation.plot``), as HoloViews objects.

    Every figure is in the design's display units (``design.units``) unless ``units`` is
    given ("SI" or "US"). The backend is imported when a figure is asked for (:func:`backend`).

    Parameters
    ----------
    simulation : Simulation
    backend : str
        Module of the figure functions (default :data:`BACKEND`).
    """

    def __init__(self, simulation, backend=BACKEND):
        self._simulation = simulation
        self._backend = backend

    def _draw(self, name, *arguments, units=None, **options):
        figures = backend(self._backend)
        shown = self._simulation.design.units if units is None else units
        return getattr(figures, name)(*arguments, units=shown, **options)

    def tread(self, backdrop="image", selected=None, units=None):
        """The tread image with its segmentation, groove outlines and strokes (the Tread tab's image)."""
        s = self._simulation
        return self._draw("tread", s.tread, s.design, units=units, backdrop=backdrop, selected=selected)

    def pattern(self, which="T", units=None):
        """T or IT over a square stretch of the band (the Tread tab's maps)."""
        return self._draw("pattern", self._simulation.tread, units=units, which=which)

    def footprint(self, units=None):
        """G on the patch, leading edge up (the Footprint tab's G map)."""
        return self._draw("footprint", self._simulation.footprint, units=units)

    def road(self, step=0, units=None):
        """The road pressure R under the patch at time step ``step`` (the Footprint tab's R map)."""
        return self._draw("road", self._simulation.run, units=units, step=step)

    def pressure(self, step=0, fixed_colours=True, units=None):
        """P on the patch at time step ``step`` (Eq. 7), with the probes (the Footprint tab's P map)."""
        return self._draw("pressure", self._simulation.run, units=units, step=step, fixed_colours=fixed_colours)

    def histories(self, zones=("leading", "trailing"), units=None):
        """Force histories of zones, ribs and probes (``"probe i,j"``) against time (the Histories tab)."""
        return self._draw("histories", self._simulation.run, units=units, zones=list(zones))

    def global_history(self, which="p_avg", units=None):
        """P_avg (Eq. 8), the centre of pressure ("cop") or the moments ("moments") against time (the Histories tab)."""
        return self._draw("global_history", self._simulation.run, units=units, which=which)

    def spectrum(self, zone="leading", kind="amplitude", window="hann", harmonics=5, units=None):
        """A zone force's spectrum: ``kind`` "amplitude", "psd" or "orders", with the pitch and limit markers
        (the Spectra tab)."""
        return self._draw("spectrum", self._simulation.run, units=units, zone=zone, kind=kind, window=window,
                          harmonics=harmonics)

    def third_octave(self, zone="leading", weighting="A", units=None):
        """A zone force's 1/3-octave band levels, ``weighting`` "A" or "Z" (none) (the Spectra tab's bands)."""
        return self._draw("third_octave", self._simulation.run, units=units, zone=zone, weighting=weighting)

    def response(self, which=None):
        """The belt's response (computed on first access): all five figures of the Tire response tab, or ``which``
        of "dispersion", "excitation", "velocity", "levels", "spindle"."""
        return self._draw("response", self._simulation.response, units=None, which=which)

    def campbell(self, sweep, at=None, units=None):
        """The Campbell diagram of ``sweep``, a speed sweep's dataset run with spectra (the Sweep tab's)."""
        return self._draw("campbell", sweep, units=units, at=at)
