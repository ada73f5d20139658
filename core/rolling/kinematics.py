"""Kinematics of the rolling tire: which tread and road rows sit in the patch at each step.

::

        direction of travel  ──►            (x forward, from the patch centre)

                       patch (fixed in the frame of the wheel centre)
                 trailing edge                        leading edge
                 row n-1   …   row 2   row 1   row 0
    tread band ◄── moves backwards through the patch at V, wraps around the circumference
    road       ◄── moves backwards at V too (free rolling: no slip)

    at step k, patch row i holds material row  m = k - i + (n - 1)
        tread row  (m - (n - 1) + start_row) mod N_c     (row 0 of the image enters first)
        road  row   m                                   (road row 0 is under the trailing
                                                         edge at step 0)

A tread row and the road spot under it keep their pairing for the whole passage
(tread row − road row is constant), as in free rolling. One step moves the tread by
one element, so the time step is ``dt = dx / V``.
"""

import warnings
from dataclasses import dataclass

import numpy as np

from .. import _checks
from .._checks import positive_scalar
from ..errors import TreadexError, TreadexWarning
from ..mechanics.dynamics import frequency_resolution, nyquist_frequency
from ..paper import UPPER_FREQUENCY


@dataclass(frozen=True)
class RollingKinematics:
    """Sampling of one rolling run (SI)."""

    speed: float  #: rolling speed V [m/s]
    element_length: float  #: dx along the rolling direction [m]
    circumference: float  #: tread band length [m]
    steps: int  #: number of time steps K [-]
    patch_rows: int  #: rows n of the contact patch [-]

    @property
    def time_step(self):
        """dt = dx / V [s]."""
        return self.element_length / self.speed

    @property
    def duration(self):
        """K·dt [s]."""
        return self.steps * self.time_step

    @property
    def distance(self):
        """Rolled distance K·dx [m]."""
        return self.steps * self.element_length

    @property
    def time(self):
        """Time of every step [s]."""
        return np.arange(self.steps) * self.time_step

    @property
    def nyquist(self):
        """1/(2 dt) [Hz]."""
        return nyquist_frequency(self.time_step)

    @property
    def frequency_resolution(self):
        """1/(K dt) [Hz]."""
        return frequency_resolution(self.time_step, self.steps)

    @property
    def rotation_frequency(self):
        """V / circumference [Hz]."""
        return self.speed / self.circumference

    @property
    def road_rows_needed(self):
        """Road rows the run passes over: K + n − 1 [-]."""
        return self.steps + self.patch_rows - 1


def rolling_kinematics(
    speed,
    element_length,
    circumference,
    patch_rows,
    revolutions=None,
    distance=None,
    duration=None,
    upper_frequency=UPPER_FREQUENCY,
):
    """Time step and step count of a run given in revolutions, distance or duration.

    Parameters
    ----------
    speed : float
        Rolling speed V [m/s].
    element_length : float
        Element size dx along the rolling direction [m].
    circumference : float
        Tread band (circumferential) length [m].
    patch_rows : int
        Rows of the contact-patch grid [-].
    revolutions, distance, duration : float, optional
        Run length in wheel revolutions [-], metres [m] or seconds [s]; give exactly one.
    upper_frequency : float, default 2500
        Upper frequency of interest [Hz]; a :class:`TreadexWarning` is issued when the
        Nyquist frequency lies below it.

    Returns
    -------
    RollingKinematics
    """
    speed = positive_scalar("speed", speed, "m/s")
    dx = positive_scalar("element_length", element_length, "m")
    circumference = positive_scalar("circumference", circumference, "m")
    lengths = (("revolutions", revolutions), ("distance", distance), ("duration", duration))
    given = {k: v for k, v in lengths if v is not None}
    if len(given) != 1:
        raise TreadexError("run length: give exactly one of revolutions, distance, duration, "
                           f"got {sorted(given) or 'none'}")
    (name, value), = given.items()
    value = positive_scalar(name, value)
    run_distance = {"revolutions": value * circumference, "distance": value, "duration": value * speed}[name]
    _checks.grid_size(f"{name} (steps x patch rows)", run_distance / dx, patch_rows)
    steps = int(round(run_distance / dx))
    if steps < patch_rows:
        raise TreadexError(
            f"{name}: a run of {run_distance * 1e3:.6g} mm ({steps} steps) is shorter than one patch "
            f"passage ({patch_rows} rows = {patch_rows * dx * 1e3:.6g} mm)"
        )
    result = RollingKinematics(speed, dx, circumference, steps, int(patch_rows))
    check_nyquist(result, upper_frequency)
    return result


def check_nyquist(kinematics, upper_frequency):
    """Warn (:class:`TreadexWarning`) when the Nyquist frequency lies below the band of interest.

    Parameters
    ----------
    kinematics : RollingKinematics
        Sampling of the run.
    upper_frequency : float
        Upper frequency of interest [Hz].

    Returns
    -------
    bool
        True when the run resolves ``upper_frequency`` [-].
    """
    if kinematics.nyquist >= upper_frequency:
        return True
    warnings.warn(
        f"Nyquist frequency {kinematics.nyquist:.6g} Hz lies below the upper frequency of interest "
        f"{upper_frequency:g} Hz: refine the element size below "
        f"{kinematics.speed / (2 * upper_frequency) * 1e3:.3g} mm (Nyquist is V/(2·dx)) or lower the upper "
        "frequency of interest",
        TreadexWarning,
        stacklevel=3,
    )
    return False


def material_tread_rows(steps, patch_rows, circumference_rows, start_row=0):
    """Tread row of every material row m = 0 … K + n − 2 (see the module sketch).

    Parameters
    ----------
    steps : int
        Time steps K [-].
    patch_rows : int
        Patch rows n [-].
    circumference_rows : int
        Rows of the periodic tread band N_c [-].
    start_row : int, default 0
        Tread row at the leading edge at step 0 [-].

    Returns
    -------
    numpy.ndarray
        Integer tread row indices, length K + n − 1.
    """
    m = np.arange(steps + patch_rows - 1)
    return (m - (patch_rows - 1) + start_row) % circumference_rows
