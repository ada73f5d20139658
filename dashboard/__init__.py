"""The treadex Panel app: layout and binding of one :class:`core.design.Design` and its simulation; no physics.

``dashboard.designer(design)`` is the whole app as one Panel object (inline in a notebook,
served by ``treadex serve``); ``dashboard.views.spectra(simulation)`` and its siblings are
single tabs. Both load on first use: importing the package imports no Panel.
"""


def __getattr__(name):
    if name in ("designer", "Designer"):
        from . import app

        return getattr(app, name)
    raise AttributeError(f"module 'dashboard' has no attribute {name!r}")
