"""The HTML report of a simulation: self-contained, every user string escaped, the design's parameters and notes."""

import numpy as np
import pytest

from core.design import Design, TreadDesign
from core.errors import TreadexWarning
from core.simulation import simulate
from dashboard.offline import external_tags, remaining_cdn_links
from dashboard.report import build_report, design_parameters, report_html, validation_notes, write_report

EVIL = "<script>alert(1)</script>"


def _simulate(design):
    """The simulation of a design with the paper's 2,500 Hz band set, which lies above the compound's 1,833 Hz."""
    with pytest.warns(TreadexWarning, match="upper frequency 2500 Hz lies above the tread natural frequency"):
        return simulate(design.replace("analysis.upper_frequency", 2500.0))


def _html_of(layout):
    import panel as pn

    return " ".join(str(p.object) for p in layout.select(pn.pane.HTML))


@pytest.fixture(scope="module")
def simulation():
    return _simulate(Design().replace({"tread.element_size": 2e-3, "analysis.probes": ((10, 20),)}))


@pytest.fixture(scope="module")
def text(simulation):
    return report_html(simulation)


@pytest.fixture(scope="module")
def evil(tmp_path_factory):
    """A run of a saved tread pattern whose name, source and file name hold a script tag."""
    from core.tread.pattern import TreadPattern

    T = np.ones((1000, 80))
    T[:, 25:29] = T[:, 51:55] = 0.0  # two grooves: three ribs, 2 m around at 2 mm elements
    path = tmp_path_factory.mktemp("evil") / "evil.npz"
    TreadPattern(T, T, 2e-3, 2e-3, name=EVIL, source=f"{EVIL}.png").to_npz(path)
    tread = TreadDesign.from_saved(f"{EVIL}.npz", path.read_bytes())
    return _simulate(Design(tread=tread).replace("road.kind", "smooth"))


def test_report_is_self_contained_and_has_every_section(simulation, text):
    assert remaining_cdn_links(text) == []
    assert external_tags(text) == []  # nothing loads from the network when it opens
    assert text.count("application/json") >= 1  # the Bokeh document is embedded
    panes = _html_of(build_report(simulation))
    for heading in ("Design", "Validation notes", "Tread", "Footprint (row 0 = leading edge, top)", "Histories",
                    "Spectra", "Tire response"):
        assert f"<h2>{heading}</h2>" in panes, heading
        assert heading in text
    for section in ("tread", "footprint", "road", "operating", "compound", "analysis"):
        assert f"<h3>{section}</h3><table class='params'>" in panes


def test_the_parameters_come_from_the_design(simulation):
    tables = design_parameters(simulation.design)
    assert list(tables) == ["tread", "footprint", "road", "operating", "compound", "analysis"]
    rows = {section: {name: (value, unit) for name, value, unit in r} for section, r in tables.items()}
    assert rows["footprint"]["length"] == ("140", "mm")  # the design's 0.14 m in its display unit
    assert rows["operating"]["speed"] == ("80", "km/h")
    assert rows["operating"]["load"] == ("4000", "N")
    assert rows["tread"]["pattern"] == ("summer-4rib", "")
    assert rows["tread"]["tire_size"] == ("205/55R16", "")  # the library pattern's, as the run uses it
    assert rows["analysis"]["probes"] == ("(10, 20)", "(row, column)")
    assert set(rows["road"]) == {"kind", "mpd", "seed", "rolloff", "hurst", "contact", "stiffness",
                                 "reference_percentile"}
    us = design_parameters(simulation.design.replace("units", "US"))
    us_rows = {name: (value, unit) for name, value, unit in us["footprint"]}
    assert us_rows["length"] == (f"{0.14 / 0.0254:.6g}", "in")
    speed = {name: (value, unit) for name, value, unit in us["operating"]}["speed"]
    assert speed == (f"{80 / 3.6 / (1609.344 / 3600):.6g}", "mph")


def test_the_report_names_the_design_key_notes_and_spectral_lines(simulation, text):
    assert simulation.design.key in text
    assert simulation.notes and all(note.split(":")[0] in text for note in simulation.notes)
    tone = simulation.run.pitch_tone("leading")
    assert f"Pitch tone (leading zone): {tone.frequency:.6g} Hz" in text
    peak = simulation.run.dominant_peak("leading")
    assert f"Dominant line (leading zone): {peak.frequency:.6g} Hz" in text


def test_user_text_is_escaped(evil):
    assert evil.run.tread.name == EVIL and evil.design.tread.saved.filename == f"{EVIL}.npz"
    title = f"report of {EVIL}"
    panes = _html_of(build_report(evil, title=title))
    assert EVIL not in panes and "<script" not in panes
    # the title, the tread's name and source, and the saved file's name in the tread table
    assert panes.count("&lt;script&gt;alert(1)&lt;/script&gt;") == 4
    page = report_html(evil, title=title)
    assert EVIL not in page and "<script>alert" not in page
    assert "<title>report of &lt;script&gt;alert(1)&lt;/script&gt;</title>" in page


def test_a_flat_spectrum_says_why_there_is_no_dominant_line(tmp_path):
    slick = _simulate(Design(tread=TreadDesign(pattern="slick", element_size=2e-3)).replace(
        {"road.kind": "smooth", "units": "US"}))
    peak = slick.run.dominant_peak("leading")
    assert peak.frequency is None
    panes = _html_of(build_report(slick, title="slick"))
    assert f"No dominant line: {peak.reason}.".replace("'", "&#x27;") in panes
    assert "Dominant line (leading zone)" not in panes
    assert "[lbf]" in panes or "lbf" in panes
    rows = {name: (value, unit) for name, value, unit in design_parameters(slick.design)["operating"]}
    assert rows["load"] == (f"{4000 / 4.4482216152605:.6g}", "lbf")  # the design's US units
    path = tmp_path / "slick.html"
    assert write_report(path, slick, title="slick") == []
    page = path.read_text(encoding="utf-8")
    assert remaining_cdn_links(page) == [] and external_tags(page) == [] and "No dominant line" in page


def test_validation_notes_state_the_equilibrium_the_quasi_static_limit_and_the_warnings(simulation):
    notes = validation_notes(simulation)
    assert f"{simulation.run.tread_natural_frequency:.4g} Hz" in notes
    assert "Equilibrium: max |ΣP·A − F| / F" in notes
    assert "Warning: upper frequency 2500 Hz lies above the tread natural frequency" in notes
    import dataclasses

    noted = validation_notes(dataclasses.replace(simulation, notes=("a <b> warning",)))
    assert "Warning: a &lt;b&gt; warning" in noted and "<b>" not in noted


def test_the_offline_checks_find_what_they_look_for():
    page = ('<link rel="stylesheet" href="https://cdn.holoviz.org/panel/1.9.0/dist/css/nothing.css">'
            '<script src="//cdn.example/a.js"></script><img src=data:image/png;base64,AA>')
    assert remaining_cdn_links(page) == ["https://cdn.holoviz.org/panel/1.9.0/dist/css/nothing.css"]
    assert len(external_tags(page)) == 2


# ---------------------------------------------------------------------- compared with a baseline (issue 16)
def _bars_of(layout):
    import holoviews as hv
    import panel as pn

    return [p.object for p in layout.select(pn.pane.HoloViews) if isinstance(p.object, hv.Bars)
            and p.object.opts.get().kwargs["title"].startswith("1/3-octave level change B − A")]


@pytest.fixture(scope="module")
def baseline(simulation):
    """The report's design at another load and road seed: A of the comparison, the report's design B."""
    return simulation.design.replace({"operating.load": 3000.0, "road.seed": 2})


def test_a_report_without_a_baseline_compares_with_nothing(simulation, text):
    assert "Compared with" not in text
    assert _bars_of(build_report(simulation)) == []


def test_a_baseline_gives_the_compared_with_section_of_core_compare(simulation, baseline):
    from core.sweep import compare

    layout = build_report(simulation, baseline=baseline)
    panes = _html_of(layout)
    assert "<h2>Compared with</h2>" in panes and baseline.key in panes and simulation.design.key in panes
    assert panes.index("<h2>Validation notes</h2>") < panes.index("<h2>Compared with</h2>")
    # the changed fields, A then B, in the design's display units
    assert "<tr><th>road.seed</th><td>2</td><td>1</td></tr>" in panes
    assert "<tr><th>operating.load</th><td>3000 N</td><td>4000 N</td></tr>" in panes
    expected = compare(baseline, simulation.design)
    a, b = expected["pitch_tone_level"].values
    change = float(expected["pitch_tone_level_change"])
    assert change == pytest.approx(b - a) and abs(change) > 0.01  # another road: another pitch tone
    assert (f"<tr><th>pitch_tone_level</th><td>dB re 1 N</td><td>{a:.6g}</td><td>{b:.6g}</td>"
            f"<td>{change:+.4g}</td></tr>") in panes
    [bars] = _bars_of(layout)
    difference = expected["band_difference"].sel(zone="leading").values
    assert bars.dimension_values(1) == pytest.approx(difference, rel=1e-12, nan_ok=True)  # NaN: an empty band
    assert bars.dimension_values(0).tolist() == [f"{c:g}" for c in expected["band"].values]
    assert np.nanmax(np.abs(difference)) > 0.1  # the seed changes the levels: the bars are not all zero


def test_the_compared_report_file_is_self_contained_and_escapes_the_file_names(evil, tmp_path):
    baseline = Design().replace({"tread.element_size": 2e-3, "road.kind": "smooth"})  # four ribs, the evil tread three
    path = tmp_path / "compared.html"
    assert write_report(path, evil, title="compared", baseline=baseline) == []
    page = path.read_text(encoding="utf-8")
    assert remaining_cdn_links(page) == [] and external_tags(page) == []
    assert "Compared with" in page and "Changed fields" in page
    assert EVIL not in page and "<script>alert" not in page
    panes = _html_of(build_report(evil, baseline=baseline))
    assert "<tr><th>tread.saved</th><td>—</td><td>&lt;script&gt;alert(1)&lt;/script&gt;.npz</td></tr>" in panes


def test_the_apps_report_download_compares_with_the_pinned_baseline():
    from dashboard.sidebar import ProjectPanel
    from dashboard.state import AppState

    state = AppState(design=Design().replace({"tread.element_size": 2e-3, "road.kind": "smooth"}))
    panel = ProjectPanel(state)
    assert "Compared with" not in panel._report_bytes().getvalue().decode("utf-8")
    state.pin_baseline()
    state.operating.load = 5000.0
    page = panel._report_bytes().getvalue().decode("utf-8")
    assert "Compared with" in page and "operating.load" in page


def test_a_half_space_run_reports_its_contact_model_not_a_bedding():
    from core.design import Design
    from core.simulation import simulate
    from dashboard.report import design_parameters, validation_notes

    design = Design().replace({"tread.element_size": 2e-3, "operating.revolutions": 0.2, "road.kind": "sine",
                               "road.wavelength": 8e-3, "road.amplitude": 0.05e-3, "road.contact": "halfspace",
                               "analysis.upper_frequency": 1500.0})
    simulation = simulate(design)
    rows = dict((name, value) for name, value, _ in design_parameters(design)["road"])
    assert rows["contact"] == "halfspace" and rows["poisson"] == "0.49" and "stiffness" not in rows
    assert rows["contact_element_size"] == "the element size"
    notes = validation_notes(simulation)
    texture = simulation.run.texture
    assert "Texture pressure R from an elastic half-space" in notes and "Bedding stiffness" not in notes
    assert f"{texture.iterations} iterations in {texture.segments} solve(s)" in notes


def test_the_tire_response_section_is_cores_summary(simulation):
    from core.response.summary import response_summary
    from core.simulation import respond

    _, response = respond(simulation.design, warn=False)
    summary = response_summary(simulation, response)
    panes = _html_of(build_report(simulation))
    section = panes[panes.index("<h2>Tire response</h2>"):]
    assert f"<tr><th>overall radial velocity level</th><td>{summary['overall_velocity_level_db']:.1f}</td>" in section
    assert f"<tr><th>radiated-power proxy</th><td>{summary['radiated_power_proxy_db']:.1f}</td>" in section
    assert f"<td>{summary['modes_used']} (natural frequency up to 4000 Hz)</td>" in section
    assert f"<tr><th>tension_x_n_m</th><td>{summary['parameters']['tension_x_n_m']:.6g}</td>" in section
