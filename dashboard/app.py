"""The treadex designer's app: ``panel serve dashboard/app.py`` (or ``treadex serve``).

Each browser session runs this module anew and builds its own state and views in
:func:`create_app`; nothing mutable lives at module level, and the process-wide
settings (Panel's extensions, HoloViews' backend, Bokeh's silenced check) are made
there, when a session starts, not on import.

A served session starts as a light page (the template and a loading note); its
state and views are built once the page has loaded in a browser
(``pn.state.onload``), so a page load that is abandoned before that builds and
computes nothing. A tab's view is built when the tab is first shown, and the FE
section is solved when the *Tread mechanics* tab is first shown. When the session
ends (``pn.state.on_session_destroyed``) its FE solve is stopped and what would keep
its objects alive is released. The measurements behind these choices are in
docs/performance.md; the serving options are :data:`core.cli.serve.SERVE_OPTIONS`.
"""

import asyncio
import logging

import panel as pn
from panel.viewable import Viewer

from core.errors import TreadexError
from dashboard import plots
from dashboard.literal import html_text
from dashboard.sidebar import (
    AnnotationPanel,
    FootprintPanel,
    OperatingPanel,
    ProjectPanel,
    RoadPanel,
    TreadPanel,
    collapsed_card,
)
from dashboard.state import AppState
from dashboard.views import (
    DynamicsView,
    FootprintView,
    HistoryView,
    MechanicsView,
    PitchView,
    ReportView,
    ResponseView,
    SolvingBar,
    SpectraView,
    SweepView,
    TreadView,
    status_html,
)

TITLE = "treadex — tread-pattern excitation"
#: The tabs in order and the view class of each (a view is built when its tab is first shown).
TABS = {"Tread": TreadView, "Footprint": FootprintView, "Histories": HistoryView, "Spectra": SpectraView,
        "Pitches": PitchView, "Sweep": SweepView, "Tread dynamics": DynamicsView,
        "Tread mechanics": MechanicsView, "Tire response": ResponseView, "Report": ReportView}
#: Key in ``pn.state.cache`` (Panel's process-wide store) of the lock that builds one session at a time.
BUILD_LOCK = "treadex.app.build-lock"
#: How long a built session's page is given to be sent before the next session is built [s].
PAGE_WRITE_S = 0.05
#: Logger of the session events that tests and the benchmark read (`panel serve` logs at INFO).
log = logging.getLogger("treadex.app")


def notifier(kind):
    """A function showing a message as a Panel notification of ``kind`` ("error", "warning").

    The notification shows its message as HTML: the text (which names files the
    user chose) is escaped first, so a name like ``<img src=x onerror=…>.png`` is
    shown, not run.
    """

    # bound now: a served session's module globals are cleared when the session ends (Bokeh), and a
    # message may still come from a worker thread then
    panel_state, escape = pn.state, html_text

    def notify(message):
        notifications = panel_state.notifications
        if notifications is not None:
            getattr(notifications, kind)(escape(str(message)), duration=6000)

    return notify


def configure_plots():
    """:func:`dashboard.plots.configure` unless this process has it already (it costs a session 25-65 ms)."""
    import bokeh.core.validation.check as check
    import holoviews as hv
    from bokeh.core.validation.warnings import FIXED_SIZING_MODE

    if hv.Store.current_backend != "bokeh" or FIXED_SIZING_MODE not in check.__silencers__:
        plots.configure()


class Session:
    """One session's state, views (built as their tabs are first shown), tabs, status line and sidebar.

    Parameters
    ----------
    pattern : str, optional
        Library pattern of the first design.
    served : bool
        A served page: the FE section is solved when its tab is first shown.
    design : core.design.Design, optional
        The first design (default ``Design()``).
    """

    def __init__(self, pattern=None, served=False, design=None):
        from core.cache import RESULTS

        before = RESULTS.stats()
        self.served = served
        self.views = {}
        self.state = AppState(notify=notifier("error"), warn=notifier("warning"), pattern=pattern, design=design,
                              batch=self._batch)
        after = RESULTS.stats()
        self.cache_use = {"hits": after["hits"] - before["hits"], "misses": after["misses"] - before["misses"]}
        self._slots = {name: pn.Column(sizing_mode="stretch_width") for name in TABS}
        self.tabs = pn.Tabs(*self._slots.items(), dynamic=True, sizing_mode="stretch_width")
        self.tabs.param.watch(self._show_active, "active")  # after the Tabs' own watcher: the shown tab first
        self._show_active()
        # a fixed height (two lines: a long reason wraps) causes no re-layout
        state = self.state
        self.status = pn.pane.HTML(pn.bind(lambda revision, error: status_html(state), state.param.revision,
                                           state.param.last_error), sizing_mode="stretch_width", height=44)
        self.solving = SolvingBar(state)  # a half-space design's background solve
        self.main = [self.status, self.solving, self.tabs]
        self.sidebar = [
            pn.Card(TreadPanel(state), title="Tread", sizing_mode="stretch_width"),
            pn.Card(AnnotationPanel(state), title="Annotations", sizing_mode="stretch_width"),
            collapsed_card(lambda: FootprintPanel(state), "Footprint"),
            collapsed_card(lambda: RoadPanel(state), "Road"),
            pn.Card(OperatingPanel(state), title="Operating point", sizing_mode="stretch_width"),
            pn.Card(ProjectPanel(state), title="Project", sizing_mode="stretch_width"),
        ]

    def _batch(self):
        # Each HoloViews redraw ends a document freeze with a walk of the page's model graph; one
        # outer freeze makes them one walk. A tab whose figures update in place walks nothing,
        # and a freeze would cost it one walk.
        return pn.io.hold(freeze=not all(view.updates_in_place for view in self.views.values() if view.shown))

    def _show_active(self, event=None):
        active = list(TABS)[self.tabs.active]
        for name, view in self.views.items():
            view.shown = name == active
        if active not in self.views:
            view = self.views[active] = TABS[active](self.state)
            self._slots[active].objects = [view]
            if self.served and isinstance(view, MechanicsView):
                pn.state.execute(view.solve)

    def release(self):
        """End the session's work and drop what keeps it alive after its page has gone.

        Panel's ``jscallback`` registry (``panel.links.Callback.registry``) is keyed
        weakly by widget, but each entry's callback refers back to its widget (an
        editable slider's box and slider), so the entry, and through the widgets' watchers
        the whole session, would never be freed: about 50 entries and 10-20 MB a session
        (docs/performance.md). Every widget of the session is in its layouts (a
        collapsed card's content and a tab's view are built when first shown).
        """
        from panel.links import Callback

        for name in ("Footprint", "Tread mechanics", "Pitches", "Sweep", "Tire response"):  # their work stops too
            view = self.views.get(name)
            if view is not None:
                view.cancel()
        self.state.stop_background()
        released = 0
        for root in (*self.sidebar, self.status, self.solving.__panel__(), self.tabs):
            for obj in root.select():
                released += Callback.registry.pop(obj, None) is not None
        self.views.clear()
        return released


def stylesheets_from_this_server(doc):
    """Link Panel's stylesheets on this server for every session, also one that its WebSocket opened.

    Panel sets a document's ``dist_url`` when it writes the session's page (the GET). A page whose
    WebSocket connects after :data:`~core.cli.serve.SERVE_OPTIONS`' unused-session lifetime (2 s; a loaded
    machine takes longer) gets a new session that no page was written for, and Panel would then link
    every stylesheet of it on cdn.holoviz.org, which a machine offline cannot reach. This is Panel's own
    choice for a written page (``panel.io.server.server_html_page_for_session``).
    """
    from panel.io.resources import LOCAL_DIST

    rel_path = pn.state.rel_path
    doc._template_variables.setdefault("dist_url", f"{rel_path}/{LOCAL_DIST}" if rel_path else LOCAL_DIST)


class Designer(Viewer):
    """The designer's app as one Panel object: the sidebar beside the status line and the tabs.

    A notebook cell that ends with it shows the app inline; :meth:`template` is the page
    ``treadex serve`` serves (:func:`create_app`). :attr:`design` is the design in force,
    after the edits made in its widgets, so the next cell continues from it.

    Parameters
    ----------
    design : core.design.Design, optional
        The first design (default ``Design()``).
    pattern : str, optional
        Library pattern of the first design.
    served : bool
        A served page (see :class:`Session`).
    """

    def __init__(self, design=None, pattern=None, served=False, **params):
        super().__init__(**params)
        self.session = Session(pattern, served=served, design=design)

    @property
    def state(self):
        """The session's :class:`~dashboard.state.AppState`."""
        return self.session.state

    @property
    def design(self):
        """The design in force (SI), with the edits made in the app."""
        return self.session.state.design

    @property
    def simulation(self):
        """The :class:`~core.simulation.Simulation` of :attr:`design`."""
        return self.session.state.simulation

    def edit(self, changes, value=None):
        """Change the design as its widgets would (``edit("operating.speed", 25.0)`` or a dict of dotted paths);
        a refused change raises TreadexError with its one-line message, and the design in force stays."""
        changes = changes if isinstance(changes, dict) else {changes: value}
        if not self.session.state.edit(changes):
            raise TreadexError(self.session.state.last_error)
        return self.design

    def template(self):
        """The served page: a BootstrapTemplate with this app's sidebar and main area (no CDN fonts)."""
        session = self.session
        template = pn.template.BootstrapTemplate(title=TITLE, sidebar=session.sidebar, main=session.main,
                                                 sidebar_width=380)
        template.session, template.state, template.views = session, session.state, session.views
        return template

    def __panel__(self):
        if not hasattr(self, "_layout"):
            self._layout = pn.Row(pn.Column(*self.session.sidebar, width=380),
                                  pn.Column(*self.session.main, sizing_mode="stretch_width"),
                                  sizing_mode="stretch_width")
        return self._layout


def designer(design=None, pattern=None):
    """The designer's app as a Panel object (:class:`Designer`): shown inline where a notebook cell ends with it.

    Loads Panel's notebook extensions and HoloViews' Bokeh backend (once per process).
    ``designer(d).design`` is the design in force after the user's edits.

    Raises
    ------
    TreadexError
        ``design`` is not a Design, or it cannot be simulated (the one-line message the CLI prints).
    """
    from core.design import Design
    from core.errors import describe
    from core.simulation import simulate

    if design is not None and not isinstance(design, Design):
        raise TreadexError(f"design: expected a Design, got {describe(design)}")
    if design is not None:
        simulate(design, warn=False)  # a bad design raises here, not in a widget (the result is cached)
    pn.extension("tabulator", notifications=True, throttled=True, inline=True)  # no CDN: the notebook works offline
    configure_plots()
    return Designer(design=design, pattern=pattern)


def create_app(pattern=None):
    """One session's page in a BootstrapTemplate (no CDN fonts).

    Unserved (tests, scripts) the state and views are built at once and the template's
    main area holds the status line and the tabs. Served, the page starts with a
    loading note, and the session is built when the page has loaded in a browser.
    The template carries ``state`` and ``views`` (None until built) and ``session``.
    """
    doc = pn.state.curdoc
    if doc is None or doc.session_context is None:
        return designer(pattern=pattern).template()
    pn.extension("tabulator", notifications=True, throttled=True)
    configure_plots()
    if log.level == logging.NOTSET:  # `panel serve` sets the level of Bokeh's logger only
        log.setLevel(logging.INFO)
    stylesheets_from_this_server(doc)
    sidebar = pn.Column(sizing_mode="stretch_width")
    # a note, not a spinner: ten spinning pages cost a browser on two cores more than the pages themselves
    # (docs/performance.md)
    main = pn.Column(pn.pane.Markdown("Loading the design…"), sizing_mode="stretch_width", min_height=400)
    template = pn.template.BootstrapTemplate(title=TITLE, sidebar=[sidebar], main=[main], sidebar_width=380)
    template.session = template.state = template.views = None

    async def load():
        log.info("session %s loaded in its browser", id(doc))
        # One session is built at a time, and its page is sent before the next is built: pages that load
        # together get their content one after another, not all of it after the last one is built.
        async with pn.state.cache.setdefault(BUILD_LOCK, asyncio.Lock()):
            if ended:  # the page went away while it waited
                return
            session = Designer(pattern=pattern, served=True).session
            with pn.io.hold(freeze=True):  # one message and one walk of the model graph for the whole page
                sidebar.objects = session.sidebar
                main.objects = session.main
            template.session, template.state, template.views = session, session.state, session.views
            log.info("session %s built: cache hits %d, misses %d", id(doc), session.cache_use["hits"],
                     session.cache_use["misses"])
            await asyncio.sleep(PAGE_WRITE_S)  # the page is written before the next session is built

    logger = log  # bound now: Bokeh clears a served session's module globals when the session ends
    ended = []

    def destroyed(session_context):
        ended.append(True)
        session = template.session
        if session is None:
            logger.info("session %s ended before it was built", id(doc))
            return
        logger.info("session %s ended: %d page callbacks released", id(doc), session.release())
        template.session = template.state = template.views = None

    pn.state.onload(load)
    pn.state.on_session_destroyed(destroyed)
    return template


if pn.state.served:
    create_app().servable()
