"""Compose a rolling run from a tread pattern, a footprint, a road and an operating point.

Like pvlib's ModelChain this module only wires the stages together: it checks that
the grids agree, centres the tread band and the road under the patch, turns the
road heights into the texture pressure R (a Winkler bedding with one reference level
h_ref for the whole run, or an elastic half-space solved once over the road strip),
builds the standard zones, and calls :func:`core.rolling.roll`.
"""

import dataclasses
import warnings
from dataclasses import dataclass, field

import numpy as np

from .. import _checks, paper
from .._settings import Section, setting
from .._warnings import captured
from ..contact.zones import edge_bands, lateral_bands, rib_columns
from ..errors import TextureOverloadError, TreadexError, TreadexWarning
from ..mechanics.dynamics import rod_natural_frequencies, wave_speed_from_density
from ..mechanics.section import PLAUSIBLE
from ..rich import html_of, text_of
from ..road.halfspace import DEFAULT_POISSON
from ..road.pressure import DEFAULT_PERCENTILE, bedding_stiffness, reference_height, texture_pressure
from ..spectra import (
    NOMINAL_THIRD_OCTAVE_CENTRES,
    amplitude_spectrum,
    check_quasi_static,
    pitch_frequency,
    third_octave_edges,
    third_octave_levels,
)
from .engine import RollingInput, roll
from .kinematics import RollingKinematics, check_nyquist, rolling_kinematics


@dataclass(frozen=True)
class TreadCompound(Section):
    """Tread compound and depth: the rod natural frequency and the default bedding (SI)."""

    _name = "compound"

    modulus: float = setting(paper.MODULUS, "Pa", low=PLAUSIBLE["modulus"][0], high=PLAUSIBLE["modulus"][1],
                             soft=(0.5e6, 20e6), step=0.1e6, label="Tread modulus", cli="tread-modulus-mpa",
                             app="advanced", form="operating", doc="Young's modulus E of the tread compound.")
    density: float = setting(paper.DENSITY, "kg/m^3", low=PLAUSIBLE["density"][0], high=PLAUSIBLE["density"][1],
                             soft=(800.0, 2000.0), label="Tread density", cli="tread-density", app="advanced",
                             form="operating", doc="Mass density ρ of the tread compound.")
    depth: float = setting(paper.TREAD_DEPTH, "m", low=PLAUSIBLE["depth"][0], high=PLAUSIBLE["depth"][1],
                           soft=(2e-3, 20e-3), step=0.1e-3, label="Tread depth", cli="tread-depth-mm",
                           app="advanced", form="operating", widget="tread_depth",
                           doc="Tread depth h (quarter-wave limit C/(4h), default bedding E/h).")

    @property
    def natural_frequency(self):
        """Quarter-wave rod fundamental C/(4h) [Hz]: the quasi-static limit of the method."""
        return float(rod_natural_frequencies(wave_speed_from_density(self.modulus, self.density), self.depth, 1)[0])


@dataclass(frozen=True)
class RollingOptions:
    """What to follow and how to sample (SI)."""

    edge_band_fraction: float = 0.1  #: edge-band depth as a share of the centre contact length [-]
    lateral_bands: int = 6  #: number of lateral bands that partition the width [-]
    ribs: bool = True  #: add one zone per rib found between circumferential grooves
    masks: dict = field(default_factory=dict)  #: user zones: name → (n, m) bool mask
    probes: tuple = ()  #: (row, column) patch elements to follow
    start_row: int = 0  #: tread row at the leading edge at t = 0
    upper_frequency: float = None  #: upper frequency of interest [Hz]; None: the paper's 2.5 kHz, not checked
    stiffness: float = None  #: bedding stiffness k [Pa/m]; default E/h of the compound
    reference_percentile: float = DEFAULT_PERCENTILE  #: h_ref percentile of the heights under the patch [%]
    contact: str = "winkler"  #: how the heights become R: "winkler" or "halfspace"
    poisson: float = DEFAULT_POISSON  #: half-space: Poisson's ratio ν of the tread rubber [-]


@dataclass(frozen=True, eq=False)
class RollingRun:
    """A finished run: the histories and what a designer reads next to them."""

    result: object  #: :class:`core.rolling.result.RollingResult`
    tread: object
    footprint: object
    road: object
    compound: TreadCompound
    stiffness: float  #: bedding stiffness used [Pa/m]; None with the half-space
    reference_height: float  #: h_ref used [m]; None with the half-space
    lateral_offset: int  #: tread columns left of the patch (centring) [-]
    warnings: tuple = ()  #: what the run warned about (Nyquist, quasi-static limit)
    upper_frequency: float = paper.UPPER_FREQUENCY  #: upper frequency of interest the run was checked against [Hz]
    upper_frequency_set: bool = False  #: the upper frequency was given: checked against the quasi-static limit too
    contact: str = "winkler"  #: the contact model that gave R: "winkler" or "halfspace"
    texture: object = None  #: the half-space R of the road strip (:class:`~core.road.halfspace.HalfspacePressure`)

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    @property
    def kinematics(self):
        return self.result.kinematics

    @property
    def pitch_frequency(self):
        """Pitch passing frequency of the mean pitch [Hz]."""
        return pitch_frequency(self.tread.pitch_count, self.kinematics.rotation_frequency)

    @property
    def tread_natural_frequency(self):
        """Quasi-static limit C/(4h) [Hz]."""
        return self.compound.natural_frequency

    @property
    def periodic(self):
        """Whether the run is whole revolutions: the steps a multiple of the tread band's rows.

        Such a run is whole periods of the tread's excitation (the road's part is random and
        has no lines), so its spectra are analysed with the rectangular window and their
        lines are the histories' Fourier amplitudes 2|X_k|/N.
        """
        return self.kinematics.steps % self.tread.shape[0] == 0

    @property
    def revolutions(self):
        """Wheel revolutions of the run: steps / tread band rows [-]."""
        return self.kinematics.steps / self.tread.shape[0]

    @property
    def spectrum_window(self):
        """The window of the run's spectra: "boxcar" (rectangular) when :attr:`periodic`, else "hann"."""
        return "boxcar" if self.periodic else "hann"

    @property
    def spectrum_note(self):
        """Which window the run's spectra take and why, in words (what the CLI, the report and the app say)."""
        if self.periodic:
            plural = "" if self.revolutions == 1 else "s"
            return (f"{self.revolutions:g} whole revolution{plural}, rectangular window: "
                    "the lines are the histories' Fourier amplitudes")
        return f"{self.spectrum_window} window ({self.revolutions:.4g} revolutions, not a whole number)"

    def spectrum(self, zone="leading", window=None, max_frequency=None):
        """Amplitude spectrum of a zone force history [N] (:func:`core.spectra.amplitude_spectrum`).

        A run of whole revolutions (:attr:`periodic`) is analysed with the rectangular
        window, its exact lines; another with ``window`` (default Hann). A window other
        than the rectangular one on a periodic run is a TreadexError.
        A :class:`~core.errors.TreadexWarning` is issued when ``max_frequency`` [Hz],
        the top of the band asked for, lies above the quasi-static limit.
        """
        if max_frequency is not None:
            check_quasi_static(max_frequency, self.tread_natural_frequency)
        if zone not in self.result.zone_force:
            raise TreadexError(f"zone: {zone!r} is not one of {sorted(self.result.zone_force)}")
        return amplitude_spectrum(self.result.zone_force[zone], self.kinematics.time_step,
                                  window=window or self.spectrum_window, unit="N", periodic=self.periodic)

    def at_speed(self, speed):
        """The same run at another rolling speed: same steps and forces, a new time axis.

        The method is quasi-static (below :attr:`tread_natural_frequency`): the force
        field at each tread position does not depend on the speed, which only sets the
        time step dt = dx / V. So the histories of a run of the same rolled distance at
        ``speed`` are these ones, resampled in time; nothing is rolled again, and an
        equilibrium check already made is shared. The Nyquist and quasi-static checks are made
        again (warnings as in :func:`simulate_rolling`).

        Parameters
        ----------
        speed : float
            Rolling speed V [m/s].

        Returns
        -------
        RollingRun
        """
        old = self.kinematics
        kinematics = RollingKinematics(_checks.positive_scalar("speed", speed, "m/s"), old.element_length,
                                       old.circumference, old.steps, old.patch_rows)
        caught = _sampling_warnings(kinematics, self.upper_frequency, self.compound, self.upper_frequency_set)
        result = dataclasses.replace(self.result, kinematics=kinematics)
        if "equilibrium_error" in vars(self.result):  # already checked: the frames do not depend on the speed
            vars(result)["equilibrium_error"] = self.result.equilibrium_error
        return dataclasses.replace(self, result=result, warnings=caught)

    def dominant_peak(self, zone="leading", max_frequency=None):
        """The largest non-DC line of a zone's amplitude spectrum, or none if the force is constant.

        A force that does not change over the run (a slick on a smooth road) has a
        flat, all-zero spectrum: its argmax means nothing, so no frequency is
        reported and :attr:`SpectralPeak.reason` says why.

        Parameters
        ----------
        zone : str
            A zone of the run.
        max_frequency : float, optional
            Search the lines up to this frequency [Hz] only (default: up to Nyquist). A
            :class:`~core.errors.TreadexWarning` when it lies above the quasi-static limit.

        Returns
        -------
        SpectralPeak
        """
        s = self.spectrum(zone, max_frequency=max_frequency)
        top = s.frequency.size if max_frequency is None else int(np.searchsorted(s.frequency, max_frequency, "right"))
        values = s.values[1:max(top, 2)]
        k = int(np.argmax(values))
        if values[k] <= FLAT_SPECTRUM * self.result.setup.load:
            return SpectralPeak(None, float(values[k]),
                                f"the {zone} zone's force is constant over the run: its spectrum is flat")
        return SpectralPeak(float(s.frequency[1 + k]), float(values[k]))

    def band_levels(self, zone="leading", centres=None, a_weighted=False):
        """1/3-octave levels of a zone force [dB re 1 N] (:func:`core.spectra.third_octave_levels`).

        Parameters
        ----------
        zone : str
            A zone of the run.
        centres : sequence of float, optional
            IEC 61260-1 nominal centres asked for [Hz]; a :class:`~core.errors.TreadexWarning`
            when a band reaches above the quasi-static limit. Default: the bands centred up to the
            run's upper frequency of interest (checked against the limit with the run, when set).
        a_weighted : bool, default False
            Apply IEC 61672-1 A-weighting.

        Returns
        -------
        core.spectra.BandLevels
        """
        if zone not in self.result.zone_force:
            raise TreadexError(f"zone: {zone!r} is not one of {sorted(self.result.zone_force)}")
        if centres is None:
            centres = [c for c in NOMINAL_THIRD_OCTAVE_CENTRES if c <= self.upper_frequency * (1 + 1e-9)]
        elif len(centres):
            check_quasi_static(float(third_octave_edges([max(centres)])[2][0]), self.tread_natural_frequency)
        return third_octave_levels(self.result.zone_force[zone], self.kinematics.time_step, a_weighted=a_weighted,
                                   unit="N", centres=centres)

    def dominant_frequency(self, zone="leading"):
        """Frequency of the largest non-DC peak of a zone's amplitude spectrum [Hz], or None (:meth:`dominant_peak`)."""
        return self.dominant_peak(zone).frequency

    def pitch_tone(self, zone="leading"):
        """The zone's spectrum at the pitch-passing frequency: its own line and amplitude.

        In a run of whole revolutions (:attr:`periodic`) the pitch frequency (pitch
        count × revolutions lines up) is a line of the spectrum, and its amplitude is
        that line's Fourier amplitude. Otherwise the amplitude is the largest of the
        line nearest the pitch frequency and its two neighbours (the Hann window
        spreads a tone over three lines).

        Returns
        -------
        SpectralPeak
            ``frequency`` is the line's [Hz], ``amplitude`` its value [N]; no
            frequency when the pitch frequency lies above Nyquist or below the
            resolution of the run, or when the spectrum is flat (as for
            :meth:`dominant_peak`).
        """
        k = self.kinematics
        pitch = self.pitch_frequency
        if pitch > k.nyquist:
            return SpectralPeak(None, 0.0,
                                f"the pitch frequency {pitch:.4g} Hz lies above Nyquist ({k.nyquist:.4g} Hz)")
        if pitch < k.frequency_resolution:
            return SpectralPeak(None, 0.0, f"the pitch frequency {pitch:.4g} Hz lies below the resolution "
                                           f"{k.frequency_resolution:.4g} Hz of the run")
        s = self.spectrum(zone)
        line = int(round(pitch / s.resolution))
        spread = 0 if s.periodic else 1
        window = slice(max(1, line - spread), min(s.values.size, line + spread + 1))
        best = window.start + int(np.argmax(s.values[window]))
        if s.values[1:].max() <= FLAT_SPECTRUM * self.result.setup.load:
            return SpectralPeak(None, float(s.values[best]),
                                f"the {zone} zone's force is constant over the run: its spectrum is flat")
        return SpectralPeak(float(s.frequency[best]), float(s.values[best]))


#: A spectrum whose lines all lie below this share of the wheel load is flat (no peak) [-].
FLAT_SPECTRUM = 1e-9


@dataclass(frozen=True)
class SpectralPeak:
    """A line of a spectrum: its frequency [Hz] and amplitude [N], or why there is none."""

    frequency: float  #: [Hz]; None when there is no such line
    amplitude: float  #: [N]
    reason: str = ""  #: why ``frequency`` is None


def road_extent(kinematics, patch_columns, element_width):
    """Length and width [m] of the road a run passes over: the one rule every face of treadex uses.

    The run passes over the K + n − 1 road rows under the patch (see
    :mod:`core.rolling.kinematics`), each one element long, and the patch's columns.

    Parameters
    ----------
    kinematics : RollingKinematics
        Steps K, patch rows n and element length dx.
    patch_columns : int
        Columns m of the patch [-].
    element_width : float
        Element width dy [m].

    Returns
    -------
    tuple of float
        (length, width) [m].
    """
    return kinematics.road_rows_needed * kinematics.element_length, patch_columns * element_width


def _sampling_warnings(kinematics, upper_frequency, compound, given):
    """Warn about the Nyquist frequency and, for an upper frequency ``given``, the quasi-static limit; the messages."""
    with captured(record=True) as caught:
        warnings.simplefilter("always", TreadexWarning)
        check_nyquist(kinematics, upper_frequency)
        if given:
            check_quasi_static(upper_frequency, compound.natural_frequency)
    for warning in caught:
        warnings.warn(warning.message, TreadexWarning, stacklevel=3)
    return tuple(str(w.message) for w in caught)


def _same_grid(tread, footprint, road):
    """Raise unless tread, footprint and road share dx and dy, naming every value."""
    for axis in ("dx", "dy"):
        values = {"tread": getattr(tread, axis), "footprint": getattr(footprint, axis), "road": getattr(road, axis)}
        if max(values.values()) - min(values.values()) > 1e-9 * max(values.values()):
            listed = ", ".join(f"{k} {v * 1e3:.6g} mm" for k, v in values.items())
            raise TreadexError(
                f"element size: {axis} differs ({listed}); build all three at one element size"
            )


def _centred_columns(total, needed, what, dy):
    if total < needed:
        raise TreadexError(
            f"{what}: {total} columns ({total * dy * 1e3:.6g} mm) is narrower than the patch "
            f"({needed} columns, {needed * dy * 1e3:.6g} mm)"
        )
    start = (total - needed) // 2
    return start, slice(start, start + needed)


def standard_zones(footprint, IT_band, options):
    """Leading and trailing bands, lateral bands, ribs and user masks on the patch."""
    contact = footprint.mask
    n, m = contact.shape
    centre_rows = int(contact[:, m // 2].sum())
    band_rows = max(1, int(round(options.edge_band_fraction * centre_rows)))
    leading, trailing = edge_bands(contact, band_rows)
    zones = {"leading": leading, "trailing": trailing}
    for b, mask in enumerate(lateral_bands((n, m), options.lateral_bands), start=1):
        zones[f"band_{b}"] = mask
    if options.ribs:
        ribs = rib_columns(IT_band)
        if len(ribs) > 1:
            columns = np.arange(m)
            for r, (a, b) in enumerate(ribs, start=1):
                zones[f"rib_{r}"] = np.broadcast_to((columns >= a) & (columns < b), (n, m)) & contact
    for name, mask in options.masks.items():
        if name in zones:
            raise TreadexError(f"masks: zone name {name!r} is taken by a standard zone")
        zones[name] = np.asarray(mask, bool)
    return zones


def simulate_rolling(
    tread, footprint, road, load, speed, revolutions=None, distance=None, duration=None,
    compound=None, options=None, previous=None, texture=None,
):
    """Roll a tread over a road through a footprint: Eq. 7-8 at every step.

    Parameters
    ----------
    tread : core.tread.pattern.TreadPattern
        The periodic tread band (rows along the circumference).
    footprint : core.contact.footprint.Footprint
        G on the patch grid (row 0 = leading edge).
    road : core.road.RoadSurface
        Road heights; at least as long as the rolled distance plus one patch.
    load : float
        Wheel load F_t [N].
    speed : float
        Rolling speed V [m/s].
    revolutions, distance, duration : float, optional
        Run length in revolutions [-], metres [m] or seconds [s]; give one (default one revolution).
    compound : TreadCompound, optional
        Compound and tread depth (the paper's by default).
    options : RollingOptions, optional
        Zones, probes, bedding and frequency range.
    previous : RollingRun, optional
        An earlier run of the same tread, footprint and zones (on another road, load
        or bedding): its tread-side sums are reused (see :func:`core.rolling.roll`).
    texture : core.road.halfspace.HalfspacePressure, optional
        With ``options.contact == "halfspace"``: the half-space R of this road
        (:func:`~core.road.halfspace.halfspace_road_pressure`, shaped like the road's
        elements), e.g. solved on a finer contact grid. Default: solved here on the
        road's own grid at the nominal pressure F_t / A_c.

    Returns
    -------
    RollingRun

    Notes
    -----
    With the half-space the road strip the run passes over is solved once
    (:func:`~core.road.halfspace.halfspace_road_pressure`) and its R is windowed per
    step like the Winkler R: Eq. 7-8 and the engine are the same for both models.
    """
    compound = compound or TreadCompound()
    options = options or RollingOptions()
    if revolutions is None and distance is None and duration is None:
        revolutions = 1.0
    _same_grid(tread, footprint, road)
    n, m = footprint.shape
    kinematics = rolling_kinematics(
        speed, footprint.dx, tread.circumferential_length, n, revolutions, distance, duration,
        upper_frequency=0.0,  # the Nyquist check comes below, with the quasi-static one
    )
    given = options.upper_frequency is not None
    upper = options.upper_frequency if given else paper.UPPER_FREQUENCY
    caught = _sampling_warnings(kinematics, upper, compound, given)
    offset, tread_cols = _centred_columns(tread.shape[1], m, "tread band", tread.dy)
    _, road_cols = _centred_columns(road.shape[1], m, "road", road.dy)
    rows = kinematics.road_rows_needed
    if road.shape[0] < rows:
        raise TreadexError(
            f"road: {road.length:.6g} m long, shorter than the {rows * road.dx:.6g} m the run needs "
            f"(rolled distance {kinematics.distance:.6g} m + one patch {n * road.dx:.6g} m)"
        )
    heights = road.heights[:rows, road_cols]
    if options.contact == "halfspace":
        texture = _halfspace_texture(texture, road, rows, load, footprint, compound, options)
        k = h_ref = None
        R_road = texture.R[:rows, road_cols]
    elif options.contact == "winkler":
        if texture is not None:
            raise TreadexError("texture: a half-space R is used only with contact 'halfspace' (got 'winkler')")
        k = bedding_stiffness(compound.modulus, compound.depth) if options.stiffness is None else options.stiffness
        h_ref = reference_height(heights, options.reference_percentile)
        R_road = texture_pressure(heights, k, h_ref)
    else:
        raise TreadexError(f"contact: {options.contact!r} is not one of winkler, halfspace")
    T_band = np.asarray(tread.T[:, tread_cols], float)
    IT_band = np.asarray(tread.IT[:, tread_cols], float)
    setup = RollingInput(
        G=footprint.G, T_band=T_band, IT_band=IT_band, R_road=R_road, load=load, dx=footprint.dx, dy=footprint.dy,
        zones=standard_zones(footprint, IT_band, options), probes=tuple(tuple(p) for p in options.probes),
        start_row=options.start_row, contact=footprint.fraction,
    )
    try:
        result = roll(setup, kinematics, previous=None if previous is None else previous.result)
    except TextureOverloadError as exc:
        if k is None:
            message = str(exc).split("; lower the bedding", 1)[0]
            raise TextureOverloadError(
                f"{message}; the half-space R (its excess over {texture.nominal_pressure / 1e3:.4g} kPa) carries more "
                "than the load there: use a smoother road or a larger load") from None
        raise TextureOverloadError(f"{exc} (k = {k / 1e9:.4g} N/mm³, "
                                   f"h_ref percentile {options.reference_percentile:g})") from None
    return RollingRun(
        result=result, tread=tread, footprint=footprint, road=road, compound=compound, stiffness=k,
        reference_height=h_ref, lateral_offset=offset, warnings=caught, upper_frequency=upper,
        upper_frequency_set=given,
        contact=options.contact, texture=texture if options.contact == "halfspace" else None,
    )


def _halfspace_texture(texture, road, rows, load, footprint, compound, options):
    """The half-space R of the run: the one given (checked against the road), or solved on the road's grid."""
    from ..road.halfspace import HalfspacePressure, halfspace_road_pressure, nominal_pressure

    if texture is None:
        heights = np.asarray(road.heights[:rows])
        return halfspace_road_pressure(heights, road.dx, road.dy, nominal_pressure(load, footprint),
                                       compound.modulus, options.poisson)
    if not isinstance(texture, HalfspacePressure):
        raise TreadexError(f"texture: expected a HalfspacePressure, got {type(texture).__name__}")
    if texture.R.shape[0] < rows or texture.R.shape[1] != road.shape[1]:
        raise TreadexError(f"texture: R of {texture.R.shape[0]} x {texture.R.shape[1]} elements does not cover the "
                           f"road of the run ({rows} x {road.shape[1]} elements)")
    return texture
