"""Main views (tabs): one :class:`panel.viewable.Viewer` per module, reading :class:`~dashboard.state.AppState`.

Every plot is a ``hv.DynamicMap`` bound to the state result it draws (``tread_result``,
``run`` ...), the units and the view's own parameters, held by one pane for the
session: updates stream into the existing Bokeh figure, so zoom and pan survive a
re-run, and a speed change leaves the tread plots alone. The Footprint maps, which
change with every Player step and every new road, are :class:`~dashboard.live_plot.LivePlot`
figures instead: drawn by HoloViews once, then updated in place. A tab that is not
shown does no work (:class:`~dashboard.views.base.TabView`).
"""

from .base import TabView
from .compare import CompareView
from .dynamics import DynamicsView
from .footprint import FootprintView
from .histories import HistoryView

# the tabs of one simulation, inline (these names shadow the modules of the same names: dashboard.views.inline)
from .inline import dynamics, footprint, histories, mechanics, pitches, report, response, spectra, sweep, tread
from .mechanics import MechanicsView
from .pitch import PitchView
from .regions import RegionTable
from .report import ReportView
from .response import ResponseView
from .solving import SolvingBar
from .spectra import SpectraView
from .status import status_html
from .sweep import SweepView
from .tread import TreadView

__all__ = ["CompareView", "DynamicsView", "FootprintView", "HistoryView", "MechanicsView", "PitchView", "RegionTable",
           "ReportView", "ResponseView", "SolvingBar", "SpectraView", "SweepView", "TabView", "TreadView",
           "status_html", "dynamics", "footprint", "histories", "mechanics", "pitches", "report", "response", "spectra",
           "sweep", "tread"]
