"""The notebook summaries (core.rich): every object's HTML table and text repr carry its own figures."""

import base64
import io
from html.parser import HTMLParser

import imageio.v3 as iio
import numpy as np
import pytest

from core.design import Design
from core.simulation import simulate
from core.units import KMH, MILLIMETRE


class Table(HTMLParser):
    """The rows {name: (value, unit)} of a summary table and the src of its image."""

    def __init__(self, text):
        super().__init__()
        self.rows, self.images, self._cells, self._cell = {}, [], None, None
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self._cells = []
        elif tag in ("th", "td"):
            self._cell = ""
        elif tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data

    def handle_endtag(self, tag):
        if tag in ("th", "td"):
            self._cells.append(self._cell)
            self._cell = None
        elif tag == "tr":
            name, value, unit = self._cells
            self.rows[name] = (value, unit)


@pytest.fixture(scope="module")
def simulation():
    design = Design().replace({"tread.element_size": 4e-3, "analysis.upper_frequency": 1500.0,
                               "operating.speed": 60 * KMH, "road.seed": 7})
    return simulate(design, warn=False)


def number(cell):
    return float(cell[0])


def test_design_table_shows_its_key_and_settings_in_display_units(simulation):
    design = simulation.design
    table = Table(design._repr_html_())
    assert design.key.startswith(table.rows["design key"][0])
    assert number(table.rows["speed"]) == pytest.approx(60.0, rel=1e-3) and table.rows["speed"][1] == "km/h"
    assert number(table.rows["element size"]) == pytest.approx(4.0, rel=1e-3)
    assert number(table.rows["load"]) == pytest.approx(design.operating.load, rel=1e-3)
    assert table.rows["road"][0] == "random, seed 7"
    text = repr(design)
    assert text.splitlines()[0] == "Design" and design.key[:12] in text and "60 km/h" in text


def test_simulation_table_carries_the_runs_figures(simulation):
    table = Table(simulation._repr_html_())
    k = simulation.kinematics
    assert simulation.design.key.startswith(table.rows["design key"][0])
    assert number(table.rows["steps"]) == k.steps
    assert number(table.rows["time step"]) == pytest.approx(k.time_step * 1e6, rel=1e-3)
    assert number(table.rows["pitch frequency"]) == pytest.approx(simulation.run.pitch_frequency, rel=1e-3)
    assert number(table.rows["leading-zone peak"]) == pytest.approx(simulation.dominant_peak().frequency, rel=1e-3)
    assert number(table.rows["mean total force"]) == pytest.approx(simulation.design.operating.load, rel=1e-3)
    assert set(table.rows["zones"][0].split(", ")) == set(simulation.result.zone_force)
    assert repr(simulation).splitlines()[0] == "Simulation"


def test_tread_table_has_its_grid_and_an_image_of_T(simulation):
    tread = simulation.tread
    pattern = tread.pattern
    table = Table(tread._repr_html_())
    assert table.rows["grid"][0] == f"{pattern.shape[0]} × {pattern.shape[1]}"
    assert number(table.rows["land/sea (contact ratio)"]) == pytest.approx(pattern.contact_ratio, rel=1e-3)
    assert number(table.rows["pitches"]) == pattern.pitch_count
    (src,) = table.images
    assert src.startswith("data:image/png;base64,")
    image = iio.imread(io.BytesIO(base64.b64decode(src.split(",", 1)[1])), extension=".png")
    # the first square stretch of T, grey (255 = T 1), strided to at most 160 px a side
    rows = int(np.ceil(pattern.width / pattern.dx))
    step = int(np.ceil(max(rows, pattern.shape[1]) / 160))
    expected = np.round(np.clip(pattern.T[:rows:step, ::step], 0, 1) * 255)
    assert image.shape == expected.shape
    assert np.abs(image.astype(float) - expected).max() <= 1
    assert repr(tread).startswith("Tread") and "data:" not in repr(tread)  # the text has no image


def test_footprint_road_and_run_tables(simulation):
    fp = Table(simulation.footprint._repr_html_()).rows
    assert number(fp["contact area"]) == pytest.approx(simulation.footprint.contact_area / MILLIMETRE**2, rel=1e-3)
    assert number(fp["G max"]) == pytest.approx(simulation.footprint.g_max, rel=1e-3)
    road = Table(simulation.road._repr_html_()).rows
    assert number(road["MPD"]) == pytest.approx(simulation.road.statistics().mpd / MILLIMETRE, rel=1e-3)
    assert road["grid"][0] == f"{simulation.road.shape[0]} × {simulation.road.shape[1]}"
    run = Table(simulation.run._repr_html_()).rows
    assert number(run["Nyquist"]) == pytest.approx(simulation.kinematics.nyquist, rel=1e-3)
    assert number(run["quasi-static limit C/(4h)"]) == pytest.approx(simulation.run.tread_natural_frequency,
                                                                     rel=1e-3)


def test_response_table(simulation):
    response = simulation.response
    rows = Table(response._repr_html_()).rows
    assert rows["belt model"][0] == response.belt.model
    assert number(rows["lines"]) == response.frequency.size
    peak = response.frequency[np.argmax(np.abs(response.spindle_force))]
    assert number(rows["spindle force peak"]) == pytest.approx(peak, rel=1e-3)
    assert repr(response).startswith("Belt response")


def test_text_is_escaped_in_html():
    from core.rich import html_table

    page = html_table("<b>", [("a<", "<script>", "&")])
    assert "<script>" not in page and "&lt;script&gt;" in page and "&lt;b&gt;" in page


def test_sweep_accessor_summarises_the_dataset(simulation):
    from core.sweep import run_sweep

    design = simulation.design
    dataset = run_sweep(design, {"road.seed": [1, 2]}, workers=1)
    rows = Table(dataset.treadex._repr_html_()).rows
    assert rows["axes"][0] == "road.seed (2)"
    assert rows["points ok"][0] == "2 of 2"
    assert design.key.startswith(rows["base design key"][0])
    assert repr(dataset.treadex).startswith("Sweep")


def test_summary_refuses_an_unknown_object():
    from core.rich import summary

    with pytest.raises(TypeError, match="no summary of a int"):
        summary(3)
