"""The line under the status while a design is simulated in the background: its progress and a Cancel button.

A half-space design (:func:`dashboard.state.runs_in_background`) is solved in a
thread; the tabs keep showing the design in force until it is done.
"""

import panel as pn
import param
from panel.viewable import Viewer

from ..literal import html_text


class SolvingBar(Viewer):
    """Progress and Cancel of the state's background simulation; hidden when none runs."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self.bar = pn.indicators.Progress(value=0, max=1000, width=220, bar_color="primary", margin=(12, 10))
        self.message = pn.pane.HTML("", sizing_mode="stretch_width", css_classes=["w-solving-message"])
        self.cancel_button = pn.widgets.Button(label="Cancel", css_classes=["w-solving-cancel"], width=90)
        self.cancel_button.on_click(lambda event: state.cancel_solve())
        self._layout = pn.Row(self.bar, self.message, self.cancel_button, visible=False, sizing_mode="stretch_width")
        state.param.watch(self._update, ["pending", "progress", "progress_message"])
        self._update()

    def _update(self, *events):
        state = self.state
        with param.parameterized.batch_call_watchers(self.bar):
            self.bar.value = int(round(1000 * state.progress))
        self.message.object = (f'<span class="treadex-solving">{html_text(state.progress_message)} — the tabs show '
                               'the design in force until it is done</span>')
        self._layout.visible = state.pending is not None

    def __panel__(self):
        return self._layout
