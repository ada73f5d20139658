"""Synthetic belt data with a known truth: modal frequencies and drive-point mobilities generated from given
parameters, with seeded noise, for the tests and the docs. They are *not* measurements.

The frequencies come from :func:`core.response.belt.natural_frequency`, the mobility from the modal sum
:func:`core.response.receptance.point_receptance` over the modes up to a cutoff
(:func:`~core.response.calibration.model.drive_point_mobility`); both are written in the CSV formats
:mod:`core.response.calibration.data` reads.
"""

import io

import numpy as np

from ..belt import natural_frequency
from .data import MobilityData, ModalData
from .model import default_mobility_cutoff, drive_point_mobility, mobility_modes


def synthetic_modes(belt, max_n=40, max_m=4, noise=0.0, seed=0, loss_noise=None, labelled=True, below=None):
    """Natural frequencies of ``belt`` for n = 0 … ``max_n`` and m = 1 … ``max_m`` (the ring: m = 0), with noise.

    Parameters
    ----------
    belt : core.response.belt.Belt
        The truth.
    max_n, max_m : int
        Highest circumferential and lateral orders.
    noise : float
        Standard deviation of the relative frequency noise [-]: f·(1 + noise·N(0, 1)).
    seed : int
        Seed of ``numpy.random.default_rng``.
    loss_noise : float, optional
        When given, each mode carries the loss factor η(f) of ``belt`` times exp(loss_noise·N(0, 1)).
    labelled : bool
        False leaves n and m out (unlabelled modes).
    below : float, optional
        Keep only the modes below this frequency [Hz].

    Returns
    -------
    ModalData
        Sorted by frequency; ``source`` says it is synthetic.

    Examples
    --------
    >>> from core.response.belt import Belt
    >>> data = synthetic_modes(Belt(), max_n=2, max_m=1)
    >>> data.n.tolist(), [round(float(f), 1) for f in data.frequency]
    ([0.0, 1.0, 2.0], [91.5, 95.0, 104.8])
    """
    rng = np.random.default_rng(seed)
    lateral = np.array([0]) if belt.model == "ring" else np.arange(1, max_m + 1)
    n, m = (a.ravel().astype(float) for a in np.meshgrid(np.arange(max_n + 1), lateral, indexing="xy"))
    f = natural_frequency(belt, n, m)
    if below is not None:
        keep = f < below
        n, m, f = n[keep], m[keep], f[keep]
    order = np.argsort(f, kind="stable")
    n, m, f = n[order], m[order], f[order]
    measured = f * (1 + noise * rng.standard_normal(f.size))
    loss = None
    if loss_noise is not None:
        loss = belt.loss(f) * np.exp(loss_noise * rng.standard_normal(f.size))
    if not labelled:
        n, m = np.full(f.size, np.nan), np.full(f.size, np.nan)
    return ModalData(n=n, m=m, frequency=measured, loss_factor=loss, source="synthetic modes")


def synthetic_mobility(belt, frequency, lateral=0.0, cutoff=None, noise=0.0, seed=0):
    """The drive-point mobility of ``belt`` at (x = 0, y = ``lateral``) [m s⁻¹ N⁻¹], with complex noise.

    Parameters
    ----------
    belt : core.response.belt.Belt
        The truth (its loss law included).
    frequency : array_like
        Increasing frequencies [Hz].
    lateral : float
        Drive position from the centre line [m].
    cutoff : float, optional
        Modes summed: the orders of :func:`~.model.mobility_modes` at this natural frequency [Hz] (default:
        :func:`~.model.default_mobility_cutoff`, as the fit).
    noise : float
        Relative noise: Y·exp(noise·(N(0, 1) + i·N(0, 1))) [-].
    seed : int

    Returns
    -------
    MobilityData
    """
    rng = np.random.default_rng(seed)
    f = np.asarray(frequency, float)
    orders = mobility_modes(belt, cutoff or default_mobility_cutoff(f))
    mobility = drive_point_mobility(belt, f, lateral, orders)
    mobility = mobility * np.exp(noise * (rng.standard_normal(f.size) + 1j * rng.standard_normal(f.size)))
    return MobilityData(frequency=f, mobility=mobility, source="synthetic mobility")


def modes_csv(data):
    """``data`` as the text of a modal CSV (``n,m,frequency_hz[,loss_factor]``; unlabelled orders left empty)."""
    out = io.StringIO()
    header = "n,m,frequency_hz" + (",loss_factor" if data.loss_factor is not None else "")
    out.write(f"# {data.source}: generated from known parameters, not measured\n{header}\n")
    for i in range(data.count):
        orders = ("", "") if np.isnan(data.n[i]) else (f"{int(data.n[i])}", f"{int(data.m[i])}")
        row = [*orders, f"{data.frequency[i]:.6f}"]
        if data.loss_factor is not None:
            row.append(f"{data.loss_factor[i]:.6f}")
        out.write(",".join(row) + "\n")
    return out.getvalue()


def mobility_csv(data):
    """``data`` as the text of a mobility CSV (``frequency_hz,mobility_real_m_s_n,mobility_imag_m_s_n``)."""
    out = io.StringIO()
    out.write(f"# {data.source}: generated from known parameters, not measured\n"
              "frequency_hz,mobility_real_m_s_n,mobility_imag_m_s_n\n")
    for f, y in zip(data.frequency, data.mobility):
        out.write(f"{f:.6f},{y.real:.9e},{y.imag:.9e}\n")
    return out.getvalue()
