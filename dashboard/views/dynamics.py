"""The Tread dynamics tab: the paper's Eq. 1-3 calculator and the quarter-wave rod natural frequencies."""


import panel as pn

from core.mechanics.dynamics import discretise, wave_speed_from_density

from .. import units as du
from ..forms import SettingsForm
from ..literal import markdown_text
from .base import TabView


class DynamicsView(TabView):
    """The Eq. 1-3 calculator of the design's ``calculator`` section and the quarter-wave rod."""

    def __init__(self, state, **params):
        super().__init__(**params)
        self.state = state
        self._follow(state)
        d = state.dynamics
        inputs = SettingsForm(d, d.basic_names(), inputs=("modulus", "density", "tread_height", "upper_frequency"),
                              notify=state.reject)
        self._layout = pn.Row(pn.Column("### Inputs (Eq. 1-3)", inputs, width=320),
                              pn.Column(self._text(pn.pane.Markdown, self._table, self.param.design, self.param.units,
                                                   sizing_mode="stretch_width"),
                                        sizing_mode="stretch_width"),
                              sizing_mode="stretch_width")

    def _table(self, design=None, units=None):
        design = self.design if design is None else design
        units = self.units if units is None else units
        c = design.calculator
        try:
            speed = wave_speed_from_density(c.modulus, c.density)
            result = discretise(speed, c.upper_frequency, c.steps, c.tread_height, c.modes)
        except (ValueError, ArithmeticError) as exc:  # TreadexError is a ValueError
            return f"**Cannot compute:** {markdown_text(str(exc).splitlines()[0])}"
        mm = du.label(units, "small_length")
        ws = du.label(units, "wave_speed")
        rows = [
            ("Wave speed C (Eq. 1)", f"{du.from_si(units, 'wave_speed', result.wave_speed):.5g} {ws}"),
            ("Wavelength L = C/f (Eq. 2)", f"{du.from_si(units, 'small_length', result.wavelength):.5g} {mm}"),
            ("Element size L/16", f"{du.from_si(units, 'small_length', result.element_size):.5g} {mm}"),
            ("Time step t = (L/C)/32 (Eq. 3)", f"{result.time_step * 1e3:.5g} ms"),
            ("Steps N", f"{result.steps}"),
            ("Frequency resolution 1/(N t)", f"{result.frequency_resolution:.5g} Hz"),
            ("Nyquist 1/(2t)", f"{result.nyquist:.5g} Hz"),
            ("Spectral lines N/2", f"{result.spectral_lines}"),
        ]
        rows += [(f"Rod mode {i + 1}: (2n−1)·C/(4h)", f"{f:.5g} Hz") for i, f in enumerate(result.natural_frequencies)]
        body = "\n".join(f"| {a} | {b} |" for a, b in rows)
        return ("| Quantity | Value |\n|---|---|\n" + body +
                "\n\nThe paper's example: 520 psi, 0.0415 lb/in³ → 2,200 in/s; 2,500 Hz → 0.0125 ms, "
                "128 steps, 40 kHz Nyquist; 0.3 in tread → 1,833 Hz.")

    def __panel__(self):
        return self._layout
