"""Road texture statistics: MPD, ETD and RMS (ISO 13473-1) and the 1/3-octave spectrum (ISO 13473-4).

A profile is a height record h[n] [m] sampled every dx [m] along the road; a 2-D
height field h[row, col] is read as one longitudinal profile per column (rows
run along the road), and the statistics average over all profiles.

**Mean profile depth (MPD)**, ISO 13473-1: the profile is cut into baselines of
100 mm; in each, the least-squares line is subtracted (slope suppression), the
peak level of each 50 mm half is found, and the mean segment depth is
``MSD = (peak₁ + peak₂)/2 − mean level``. MPD is the mean of the MSDs.

A cosine of amplitude a whose wavelength divides 50 mm and that is symmetric
about the baseline centre has no regression slope and a peak a in each half, so
its MPD is a (to the sampling: a·cos(π·dx/λ) when the crests fall midway
between samples). A sine of the same wavelength is *not* symmetric: the ISO
regression removes part of it as slope and its MPD is off by −12 % (λ = 50 mm),
+3 % (10 mm) and +0.9 % (2 mm) — that is the standard's own behaviour, kept here.

**Estimated texture depth**, ISO 13473-1: ``ETD = 0.2 mm + 0.8·MPD``.

**Texture spectrum**, ISO 13473-4 style: Welch power spectral density along
each profile (Hann window, linear detrending), integrated over base-10
1/3-octave wavelength bands (centres 10^(k/10) mm, edges ×10^(±1/20)); the band
level is ``L = 20·log10(a_rms / 1 µm)`` dB.

Limits: no dropout handling and no anti-alias or 2.5 mm low-pass filter (ISO
13473-1 asks for them on raw laser data); give filtered, gap-free profiles.
A baseline holds round(100 mm / dx) samples.

References
----------
.. [1] ISO 13473-1:2019, Characterization of pavement texture by use of surface
   profiles — Part 1: Determination of mean profile depth.
.. [2] ISO 13473-4:2008, Part 4: Spectral analysis of surface profiles.
"""

from dataclasses import dataclass

import numpy as np

from .. import _checks
from ..errors import TreadexError

#: MPD baseline length [m] (ISO 13473-1).
BASELINE = 0.100
#: Reference amplitude of texture levels [m] (ISO 13473-4: 1 µm).
TEXTURE_REFERENCE = 1e-6
_PREFERRED = np.array([1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0])


def _profiles(heights):
    heights = _checks.as_finite_array("heights", heights)
    if heights.ndim == 1:
        heights = heights[:, None]
    if heights.ndim != 2:
        raise TreadexError(f"heights: must be a 1-D profile or a 2-D field, got shape {heights.shape}")
    return heights


def baseline_segments(heights, dx, baseline=BASELINE):
    """Cut profiles into whole baselines: array [segment, sample, profile] [m].

    Parameters
    ----------
    heights : array_like
        Profile h[n] or field h[row, col] with rows along the road [m].
    dx : float
        Sample spacing along the road [m].
    baseline : float, default 0.1
        Baseline length [m].

    Returns
    -------
    numpy.ndarray
        Segments; a tail shorter than one baseline is left out.
    """
    heights = _profiles(heights)
    dx = _checks.positive_scalar("dx", dx, "m")
    baseline = _checks.positive_scalar("baseline", baseline, "m")
    samples = int(round(baseline / dx))
    if samples < 4:
        raise TreadexError(f"dx: {dx * 1e3:g} mm is too coarse for a {baseline * 1e3:g} mm baseline "
                           "(need >= 4 samples)")
    count = heights.shape[0] // samples
    if count == 0:
        raise TreadexError(
            f"heights: profile is {heights.shape[0] * dx * 1e3:g} mm long, shorter than one "
            f"{baseline * 1e3:g} mm MPD baseline"
        )
    return heights[: count * samples].reshape(count, samples, heights.shape[1])


def remove_slope(segments):
    """Subtract the least-squares line from each segment along axis 1 (ISO 13473-1 slope suppression)."""
    n = segments.shape[1]
    t = np.arange(n) - (n - 1) / 2
    t = t.reshape((1, n) + (1,) * (segments.ndim - 2))
    mean = segments.mean(axis=1, keepdims=True)
    slope = (t * (segments - mean)).sum(axis=1, keepdims=True) / (t**2).sum()
    return segments - mean - slope * t


def mean_segment_depths(heights, dx, baseline=BASELINE):
    """Mean segment depth MSD of every baseline, ISO 13473-1 [m], array [segment, profile].

    ``MSD = (peak of first half + peak of second half)/2 − mean level`` after slope suppression.
    """
    segments = remove_slope(baseline_segments(heights, dx, baseline))
    half = segments.shape[1] // 2
    peaks = 0.5 * (segments[:, :half].max(axis=1) + segments[:, half:].max(axis=1))
    return peaks - segments.mean(axis=1)


def mean_profile_depth(heights, dx, baseline=BASELINE):
    """Mean profile depth MPD, ISO 13473-1 [m]: the mean of all mean segment depths.

    Parameters
    ----------
    heights : array_like
        Profile h[n] or field h[row, col], rows along the road [m].
    dx : float
        Sample spacing along the road [m].
    baseline : float, default 0.1
        Baseline length [m].

    Returns
    -------
    float
        MPD [m].

    Examples
    --------
    A 10 mm cosine of amplitude 1 mm, centred on each baseline, sampled at 0.1 mm
    (crests midway between samples, so MPD = a·cos(π·dx/λ)):

    >>> import numpy as np
    >>> x = (np.arange(10000) + 0.5) * 1e-4
    >>> h = 1e-3 * np.cos(2 * np.pi * (x - 0.05) / 0.01)
    >>> round(mean_profile_depth(h, 1e-4) / (1e-3 * float(np.cos(np.pi * 0.01))), 12)
    1.0
    """
    return float(mean_segment_depths(heights, dx, baseline).mean())


def estimated_texture_depth(mpd):
    """Estimated texture depth from MPD, ISO 13473-1: ``ETD = 0.2 mm + 0.8·MPD``.

    Parameters
    ----------
    mpd : float or array_like
        Mean profile depth [m].

    Returns
    -------
    float or numpy.ndarray
        ETD [m].

    Examples
    --------
    >>> round(estimated_texture_depth(0.8e-3) * 1e3, 12)
    0.84
    """
    return 0.2e-3 + 0.8 * np.asarray(mpd, dtype=float) if np.ndim(mpd) else 0.2e-3 + 0.8 * float(mpd)


def rms_texture(heights, dx, baseline=BASELINE):
    """Root mean square of the profile about its baseline regression lines [m].

    Same 100 mm baselines and slope suppression as MPD; a sinusoid of amplitude a
    spanning whole periods gives a/√2.
    """
    segments = remove_slope(baseline_segments(heights, dx, baseline))
    return float(np.sqrt(np.mean(segments**2)))


def third_octave_bands(shortest, longest):
    """Base-10 1/3-octave wavelength bands from the one nearest ``shortest`` to the one nearest ``longest``.

    Parameters
    ----------
    shortest, longest : float
        Range of centre wavelengths [m].

    Returns
    -------
    centre, nominal, lower, upper : numpy.ndarray
        Exact centres 10^(k/10) mm, ISO 266 nominal centres, and band edge
        wavelengths centre·10^(−1/20), centre·10^(1/20) [m].

    Examples
    --------
    >>> centre, nominal, lower, upper = third_octave_bands(0.002, 0.0032)
    >>> (nominal * 1e3).round(2).tolist()
    [2.0, 2.5, 3.15]
    """
    # band indices by the nearest centre, so nominal limits such as 500 mm (exact 501.2 mm) are kept
    k = np.arange(np.round(10 * np.log10(shortest * 1e3)), np.round(10 * np.log10(longest * 1e3)) + 1)
    centre = 10.0 ** (k / 10) * 1e-3
    nominal = _PREFERRED[(k % 10).astype(int)] * 10.0 ** (k // 10) * 1e-3
    return centre, nominal, centre * 10 ** (-1 / 20), centre * 10 ** (1 / 20)


@dataclass(frozen=True, eq=False)  # holds arrays: compare fields explicitly
class TextureSpectrum:
    """Texture spectrum in 1/3-octave wavelength bands (ISO 13473-4)."""

    wavelength: np.ndarray  #: exact band centre wavelengths [m]
    nominal_wavelength: np.ndarray  #: ISO 266 nominal centres [m]
    rms: np.ndarray  #: band rms amplitude [m]

    @property
    def level(self):
        """Texture level 20·log10(rms / 1 µm) [dB]."""
        with np.errstate(divide="ignore"):
            return 20 * np.log10(self.rms / TEXTURE_REFERENCE)


def texture_spectrum(heights, dx, shortest=0.5e-3, longest=0.5, segment=None):
    """1/3-octave texture spectrum of profiles, ISO 13473-4 style.

    Parameters
    ----------
    heights : array_like
        Profile h[n] or field h[row, col], rows along the road [m].
    dx : float
        Sample spacing [m].
    shortest, longest : float
        Requested range of band centres [m]; bands are kept only where the
        sampling resolves them: shortest edge ≥ 2·dx (Nyquist) and longest edge
        ≤ a quarter of the Welch segment.
    segment : float, optional
        Welch segment length [m]; default the largest power-of-two sample count
        that fits the profile, at most 2¹⁴ samples.

    Returns
    -------
    TextureSpectrum
        Band centres, nominal centres and band rms (averaged over profiles in power).
    """
    from scipy.signal import welch

    heights = _profiles(heights)
    dx = _checks.positive_scalar("dx", dx, "m")
    n = heights.shape[0]
    if segment is None:
        samples = int(min(2 ** int(np.floor(np.log2(n))), 2**14))
    else:
        samples = int(round(_checks.positive_scalar("segment", segment, "m") / dx))
    if samples < 16 or samples > n:
        raise TreadexError(f"heights: profile of {n} samples is too short for a spectrum (need >= 16 per segment)")
    centre, nominal, lower, upper = third_octave_bands(max(shortest, 2 * dx * 10 ** (1 / 20)), longest)
    keep = (lower >= 2 * dx * (1 - 1e-9)) & (upper <= samples * dx / 4)
    centre, nominal, lower, upper = centre[keep], nominal[keep], lower[keep], upper[keep]
    if centre.size == 0:
        raise TreadexError(f"heights: no 1/3-octave band fits {samples} samples at dx = {dx * 1e3:g} mm")
    freq, psd = welch(heights, fs=1 / dx, window="hann", nperseg=samples, detrend="linear", axis=0)
    psd = psd.mean(axis=1)
    df = freq[1] - freq[0]
    inside = (freq[None, :] > 1 / upper[:, None]) & (freq[None, :] <= 1 / lower[:, None])
    power = (inside * psd[None, :]).sum(axis=1) * df
    return TextureSpectrum(wavelength=centre, nominal_wavelength=nominal, rms=np.sqrt(power))


@dataclass(frozen=True)
class TextureStatistics:
    """ISO 13473-1 texture statistics of a surface (all in m)."""

    mpd: float  #: mean profile depth [m]
    etd: float  #: estimated texture depth 0.2 mm + 0.8·MPD [m]
    rms: float  #: rms height about baseline regression lines [m]
    segments: int  #: number of 100 mm baselines averaged


def texture_statistics(heights, dx, baseline=BASELINE):
    """MPD, ETD and RMS of a profile or field (see :func:`mean_profile_depth`).

    Parameters
    ----------
    heights : array_like
        Profile h[n] or field h[row, col], rows along the road [m].
    dx : float
        Sample spacing along the road [m].
    baseline : float, default 0.1
        Baseline length [m].

    Returns
    -------
    TextureStatistics
    """
    depths = mean_segment_depths(heights, dx, baseline)
    mpd = float(depths.mean())
    return TextureStatistics(
        mpd=mpd, etd=estimated_texture_depth(mpd), rms=rms_texture(heights, dx, baseline), segments=int(depths.size)
    )
