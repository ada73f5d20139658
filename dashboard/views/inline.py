"""One tab of the app for one simulation, inline in a notebook: ``dashboard.views.spectra(simulation)``.

Each function builds an app state of the simulation's design (its stages come from the
shared cache, so nothing is computed again) and the tab's view on it; the view's widgets
work as in the app. These names are the tabs' names, so in ``dashboard.views`` they stand
for these functions rather than for the modules of the same names (import a module's
contents with ``from dashboard.views.sweep import …``).
"""

from core.errors import TreadexError, describe

from .dynamics import DynamicsView
from .footprint import FootprintView
from .histories import HistoryView
from .mechanics import MechanicsView
from .pitch import PitchView
from .report import ReportView
from .response import ResponseView
from .spectra import SpectraView
from .sweep import SweepView
from .tread import TreadView


def _view(cls, simulation, **params):
    from core.simulation import Simulation

    from ..app import configure_plots
    from ..state import AppState

    if not isinstance(simulation, Simulation):
        raise TreadexError(f"simulation: expected a Simulation (core.simulate(design)), got {describe(simulation)}")
    import panel as pn

    pn.extension("tabulator", throttled=True, inline=True)  # no CDN: the notebook works offline
    configure_plots()
    return cls(AppState(design=simulation.design), **params)


def tread(simulation, **params):
    """The Tread tab of ``simulation``: its image and segmentation, T and IT, land/sea and pitches."""
    return _view(TreadView, simulation, **params)


def footprint(simulation, **params):
    """The Footprint tab: G, R and P on the patch at a time step (a Player), R under both contact models."""
    return _view(FootprintView, simulation, **params)


def histories(simulation, **params):
    """The Histories tab: zone, rib and probe forces, P_avg, the centre of pressure and the moments."""
    return _view(HistoryView, simulation, **params)


def spectra(simulation, **params):
    """The Spectra tab: amplitude, PSD, order and 1/3-octave spectra of a zone with their markers."""
    return _view(SpectraView, simulation, **params)


def pitches(simulation, **params):
    """The Pitches tab: the pitch sequence's analysis and its optimisation under rules."""
    return _view(PitchView, simulation, **params)


def sweep(simulation, **params):
    """The Sweep tab, starting from the simulation's design."""
    return _view(SweepView, simulation, **params)


def dynamics(simulation, **params):
    """The Tread dynamics tab (Eq. 1-3)."""
    return _view(DynamicsView, simulation, **params)


def mechanics(simulation, **params):
    """The Tread mechanics tab: the FE section of the design (solved on request)."""
    return _view(MechanicsView, simulation, **params)


def response(simulation, **params):
    """The Tire response tab: the belt driven by the simulation's roll."""
    return _view(ResponseView, simulation, **params)


def report(simulation, **params):
    """The Report tab: the design's HTML report."""
    return _view(ReportView, simulation, **params)
