"""The belt's forced response to a rolled excitation, by modal superposition in the frequency domain.

:func:`belt_response` is the path from a roll to the belt's vibration: the patch
forces of every step are projected on the modes (:mod:`core.response.forcing`),
the modal force histories are taken to the frequency domain (one FFT over the run:
the run is treated as one period of a periodic excitation, as its spectra are), each
line is multiplied by the modal receptance (:mod:`core.response.receptance`) and
the modes are summed at the output points. :func:`field_response` does the same for
any force field given frame by frame.

Only the lines up to the upper edge of the 1/3-octave band centred at or below the
upper frequency are kept: the histories built from them (velocity, spindle force)
are band-limited to it. Amplitudes are one-sided peak amplitudes, as in
:func:`core.spectra.amplitude_spectrum`: a line of amplitude a is a·cos(ωt + φ).

Neglected (docs/response.md): the belt's rotation unless asked for (then only its
kinematics, the Doppler shift of the waves: no Coriolis or centrifugal terms), the tread's mass and stiffness
on the belt, the air cavity's acoustic mode, the rim's motion, and any non-linearity
of the contact (the patch forces are those of the quasi-static roll).
"""

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.fft

from ..budget import RESPONSE_BYTES_PER_MODAL_SAMPLE, RESPONSE_BYTES_PER_PATCH_SAMPLE, check_memory
from ..errors import TreadexError
from ..grid import patch_coordinates
from ..rich import html_of, text_of
from ..spectra import NOMINAL_THIRD_OCTAVE_CENTRES, amplitude_spectrum, third_octave_edges, third_octave_levels
from .forcing import field_modal_forces, rolled_modal_forces
from .modes import belt_modes
from .radiation import near_patch_velocity_integral, power_level_db, radiated_power
from .receptance import modal_receptance
from .spindle import spindle_forces

#: Reference of the velocity levels [m/s] (ISO 1683).
REFERENCE_VELOCITY = 1e-9


@dataclass(frozen=True)
class Radiation:
    """Settings of the radiated-power proxy (:mod:`core.response.radiation`)."""

    length: float = 0.3  #: arc of the belt counted, centred on the patch [m]
    efficiency: float = 1.0  #: radiation efficiency σ [-]
    horn_gain_db: float = 0.0  #: horn-effect gain G_h [dB]


@dataclass(frozen=True, eq=False)
class BeltResponse:
    """The belt's response to one run: modal amplitudes, point velocities, spindle force and radiation (SI)."""

    modes: object  #: the :class:`~core.response.modes.BeltModes` summed
    time_step: float  #: sampling step of the run [s]
    steps: int  #: steps of the run [-]
    upper_frequency: float  #: the outputs' upper frequency [Hz]
    frequency: np.ndarray  #: the lines kept [Hz], (F,)
    modal_force: np.ndarray  #: modal force amplitudes [N], (F, L, C)
    modal_displacement: np.ndarray  #: modal displacement amplitudes [m], (F, L, C)
    points: dict  #: output point name → (x, y) [m]
    point_velocity: dict  #: output point name → radial velocity amplitudes [m/s], (F,)
    spindle_force: np.ndarray  #: vertical spindle force amplitudes [N], (F,)
    spindle_force_longitudinal: np.ndarray  #: forward spindle force amplitudes [N], (F,)
    radiation: Radiation = field(default_factory=Radiation)
    radiated_power: np.ndarray = None  #: radiated-power proxy of each line [W], (F,)
    input_power: np.ndarray = None  #: power the patch forces put into the belt at each line [W], (F,)
    dissipated_power: np.ndarray = None  #: power the loss factor dissipates at each line [W], (F,)
    rotation_speed: float = 0.0  #: Ω = V/R of the belt's rotation seen from the patch [rad/s]; 0: not rotating

    __repr__ = text_of  # a compact summary (core.rich), in a notebook a table
    _repr_html_ = html_of

    @property
    def belt(self):
        return self.modes.belt

    @property
    def centres(self):
        """The 1/3-octave centres of the outputs: IEC 61260-1 nominal centres up to the upper frequency [Hz]."""
        return _centres(self.upper_frequency)

    @cached_property
    def modal_velocity(self):
        """iω·q: modal velocity amplitudes [m/s], (F, L, C)."""
        return 2j * np.pi * self.frequency[:, None, None] * self.modal_displacement

    def history(self, amplitudes):
        """The real history [unit] of one-sided amplitudes at :attr:`frequency` (band-limited), (steps,)."""
        half = self.steps // 2 + 1
        spectrum = np.zeros(half, complex)
        count = self.frequency.size
        scale = np.full(count, self.steps / 2.0)
        scale[0] = self.steps  # the DC line is not doubled
        if self.steps % 2 == 0 and count == half:
            scale[-1] = self.steps  # nor is the Nyquist line
        spectrum[:count] = np.asarray(amplitudes) * scale
        return scipy.fft.irfft(spectrum, n=self.steps)

    def velocity_history(self, point):
        """Radial velocity at an output point over the run [m/s], (steps,)."""
        return self.history(self._point(point))

    def velocity_levels(self, point):
        """1/3-octave levels of the radial velocity at a point [dB re 1e-9 m/s] (:class:`~core.spectra.BandLevels`)."""
        return third_octave_levels(self.velocity_history(point), self.time_step, reference=REFERENCE_VELOCITY,
                                   unit="m/s", centres=self.centres)

    def velocity_spectrum(self, point):
        """Amplitude spectrum of the radial velocity at a point [m/s] (:class:`~core.spectra.Spectrum`)."""
        return amplitude_spectrum(self.velocity_history(point), self.time_step, window="boxcar", unit="m/s")

    @cached_property
    def overall_velocity_level(self):
        """Energy sum of the 1/3-octave bands, averaged over the output points [dB re 1e-9 m/s]."""
        total = np.mean([self.velocity_levels(p).mean_square.sum() for p in self.points])
        return 10 * math.log10(total / REFERENCE_VELOCITY**2) if total > 0 else -math.inf

    def spindle_force_spectrum(self, direction="vertical"):
        """Amplitude spectrum of the spindle force [N], "vertical" (towards the road) or "longitudinal"."""
        amplitudes = {"vertical": self.spindle_force, "longitudinal": self.spindle_force_longitudinal}
        if direction not in amplitudes:
            raise TreadexError(f"direction: {direction!r} is not one of vertical, longitudinal")
        return amplitude_spectrum(self.history(amplitudes[direction]), self.time_step, window="boxcar", unit="N")

    @cached_property
    def spindle_force_peak(self):
        """Frequency of the largest line of the vertical spindle force [Hz] (None when it is 0)."""
        magnitude = np.abs(self.spindle_force)
        magnitude[0] = 0.0
        return float(self.frequency[np.argmax(magnitude)]) if magnitude.max() > 0 else None

    @cached_property
    def radiated_power_level(self):
        """Level of the radiated-power proxy summed over the lines [dB re 1 pW]."""
        return power_level_db(float(self.radiated_power.sum()))

    def _point(self, point):
        if point not in self.point_velocity:
            raise TreadexError(f"point: {point!r} is not one of {', '.join(self.point_velocity)}")
        return self.point_velocity[point]


def _centres(upper_frequency):
    centres = [c for c in NOMINAL_THIRD_OCTAVE_CENTRES if c <= upper_frequency * (1 + 1e-9)]
    if not centres:
        raise TreadexError(f"belt.upper_frequency: {upper_frequency:g} Hz lies below the lowest 1/3-octave "
                           f"band ({NOMINAL_THIRD_OCTAVE_CENTRES[0]} Hz)")
    return np.array(centres, float)


def modal_response(modal_forces, time_step, modes, points, upper_frequency, radiation=Radiation(),
                   rotation_speed=0.0):
    """The belt's response to modal force histories (the step :func:`belt_response` and :func:`field_response` share).

    Parameters
    ----------
    modal_forces : numpy.ndarray
        Q_r(k) [N], (steps, L, C).
    time_step : float
        Sampling step [s].
    modes : core.response.modes.BeltModes
    points : dict
        Output point name → (x, y) [m].
    upper_frequency : float
        Upper frequency of the outputs [Hz].
    radiation : Radiation
    rotation_speed : float
        Ω = V/R [rad/s]: with Ω > 0 the belt's material moves through the patch and its
        waves are Doppler-shifted (:mod:`core.response.rotation`); 0: the belt stands still.

    Returns
    -------
    BeltResponse
    """
    steps = modal_forces.shape[0]
    if steps < 2:
        raise TreadexError(f"steps: a response needs at least 2 steps, got {steps}")
    top = third_octave_edges(_centres(upper_frequency)[-1:])[2][0]  # the top band's upper edge
    frequency = scipy.fft.rfftfreq(steps, time_step)
    keep = int(np.searchsorted(frequency, top, side="right"))
    frequency = frequency[:keep]
    spectrum = scipy.fft.rfft(modal_forces, axis=0)[:keep]
    scale = np.full(keep, 2.0 / steps)
    scale[0] = 0.0  # the mean load deflects the belt statically: no vibration
    if steps % 2 == 0 and keep == steps // 2 + 1:
        scale[-1] = 1.0 / steps
    force = spectrum * scale[:, None, None]
    omega = 2 * np.pi * frequency
    if rotation_speed:
        from .rotation import rotating_response

        displacement, input_power, dissipated = rotating_response(modal_forces, time_step, modes, rotation_speed, keep)
    else:
        displacement = modal_receptance(modes, frequency) * force
        input_power, dissipated = _power_balance(modes, frequency, force, displacement)
    velocity = {name: 1j * omega * np.einsum("flc,lc->f", displacement, modes.shapes(*xy)[0])
                for name, xy in points.items()}
    vertical, longitudinal = spindle_forces(modes, displacement, frequency)
    near = near_patch_velocity_integral(modes, 1j * omega[:, None, None] * displacement, radiation.length)
    return BeltResponse(modes=modes, time_step=float(time_step), steps=steps, upper_frequency=float(upper_frequency),
                        frequency=frequency, modal_force=force, modal_displacement=displacement, points=dict(points),
                        point_velocity=velocity, spindle_force=vertical, spindle_force_longitudinal=longitudinal,
                        radiation=radiation,
                        radiated_power=radiated_power(near, radiation.efficiency, radiation.horn_gain_db),
                        input_power=input_power, dissipated_power=dissipated, rotation_speed=float(rotation_speed))


def _power_balance(modes, frequency, force, displacement):
    """Per line: the input power ½·Re Σ conj(Q_r)·iω·q_r and the dissipated ½·ω·η·Σ M_r·ω_r²·|q_r|² [W], (F,) each."""
    omega = 2 * np.pi * frequency
    velocity = 1j * omega[:, None, None] * displacement
    input_power = 0.5 * np.real(np.conj(force) * velocity).sum(axis=(1, 2))
    stiffness = modes.modal_mass * (2 * np.pi * modes.frequency) ** 2
    eta = np.asarray(modes.belt.loss(frequency), float)
    dissipated = 0.5 * omega * eta * (np.abs(displacement) ** 2 * stiffness[None]).sum(axis=(1, 2))
    return input_power, dissipated


def patch_points(result, lateral=0.0):
    """The output points of a roll: the leading edge, the patch centre and the trailing edge, at ``lateral`` [m].

    The edges are the front and back of the foremost and rearmost loaded rows of the patch.
    """
    s = result.setup
    x, _ = patch_coordinates(s.G.shape, s.dx, s.dy)
    rows = np.nonzero(((s.G > 0) | (s.contact > 0)).any(axis=1))[0]
    if rows.size == 0:
        raise TreadexError("footprint: no element of the patch is loaded")
    return {"leading": (float(x[rows[0]] + s.dx / 2), float(lateral)), "centre": (0.0, float(lateral)),
            "trailing": (float(x[rows[-1]] - s.dx / 2), float(lateral))}


def belt_response(result, belt, mode_cutoff, upper_frequency, lateral=0.0, radiation=Radiation(),
                  max_circumferential_order=None, max_lateral_order=None, rotation=False):
    """The belt's response to a roll: the one function every face calls (through :func:`core.simulation.respond`).

    Parameters
    ----------
    result : core.rolling.result.RollingResult
        The roll (its element forces P·A at every step drive the belt).
    belt : core.response.belt.Belt
    mode_cutoff : float
        Modes with a natural frequency at most this are summed [Hz].
    upper_frequency : float
        Upper frequency of the outputs [Hz].
    lateral : float
        Lateral position of the output points from the centre line [m].
    radiation : Radiation
    max_circumferential_order, max_lateral_order : int, optional
        Caps on the mode orders (default those of :func:`~core.response.modes.belt_modes`).
    rotation : bool
        Let the belt's material move through the patch at the rolling speed (the Doppler
        shift of its waves, :mod:`core.response.rotation`); False: the belt stands still.

    Returns
    -------
    BeltResponse
    """
    if abs(lateral) > belt.width / 2:
        raise TreadexError(f"belt.point_lateral: {lateral * 1e3:g} mm lies outside the belt "
                           f"(half width {belt.width * 500:g} mm)")
    caps = {k: v for k, v in (("max_circumferential_order", max_circumferential_order),
                              ("max_lateral_order", max_lateral_order)) if v is not None}
    modes = belt_modes(belt, mode_cutoff, **caps)
    steps, patch_rows = result.kinematics.steps, result.setup.G.shape[0]
    _check_modal_memory(mode_cutoff, modes, steps, (steps + patch_rows) * patch_rows * RESPONSE_BYTES_PER_PATCH_SAMPLE)
    forces = rolled_modal_forces(result, modes)
    spin = result.kinematics.speed / belt.radius if rotation else 0.0
    return modal_response(forces, result.kinematics.time_step, modes, patch_points(result, lateral),
                          upper_frequency, radiation, spin)


def field_response(forces, time_step, x, y, belt, points, mode_cutoff, upper_frequency, radiation=Radiation(),
                   rotation_speed=0.0):
    """The belt's response to a force field given frame by frame (a synthetic load, or a run's frames).

    Parameters
    ----------
    forces : array_like
        Element forces pressing on the belt, (steps, n, m) [N].
    time_step : float
        Sampling step [s].
    x, y : array_like
        Arc positions of the rows (forward of the patch centre) and lateral positions of the columns [m].
    belt : core.response.belt.Belt
    points : dict
        Output point name → (x, y) [m].
    mode_cutoff, upper_frequency : float
        As in :func:`belt_response` [Hz].
    radiation : Radiation
    rotation_speed : float
        Ω [rad/s] of the belt's material through the patch (0: standing still).

    Returns
    -------
    BeltResponse
    """
    modes = belt_modes(belt, mode_cutoff)
    _check_modal_memory(mode_cutoff, modes, np.shape(forces)[0])
    return modal_response(field_modal_forces(forces, x, y, modes), time_step, modes, points, upper_frequency,
                          radiation, rotation_speed)


def _check_modal_memory(mode_cutoff, modes, steps, patch_bytes_per_lateral_mode=0.0):
    """Refuse a response whose steps × modes exceed the memory budget before its modal forces are built."""
    lateral, circumferential = len(modes.lateral_orders), len(modes.circumferential_orders)
    samples = float(steps) * lateral * circumferential
    extra = float(patch_bytes_per_lateral_mode) * lateral  # the roll's patch rows before their projection
    check_memory(f"belt.mode_cutoff: {mode_cutoff:g} Hz keeps {lateral:,} lateral × {circumferential:,} "
                 f"circumferential modes over {steps:,} steps", samples + extra / RESPONSE_BYTES_PER_MODAL_SAMPLE,
                 "modal samples", RESPONSE_BYTES_PER_MODAL_SAMPLE)
