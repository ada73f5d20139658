"""The belt's rotation seen from the patch: the Doppler shift of its forward and backward waves (kinematics only).

The belt's material moves backwards through the patch at the rolling speed V, so a
material point sits at ξ = x + V·t (x forward of the patch centre, fixed). The
modes keep their shapes and frequencies in the material frame. For the pair of
order n, the complex modal coordinate p = q_cos + i·q_sin of the fixed frame and the
modal force P = Q_cos + i·Q_sin there are those of the material frame turned by
e^{−inΩt} (Ω = V/R), so at a fixed-frame frequency ω

    p(ω) = H_n(ω + n·Ω)·P(ω),   H_n(ω) = 1 / (M·(ω_n²·(1 + iη·sgn ω) − ω²)),

over the two-sided spectrum of the complex P: the waves travelling with the material
and against it meet the mode at fixed-frame frequencies shifted by ∓nΩ, the
splitting a fixed observer sees on a rolling tire. A load fixed on the material
(a static deflection that rolls) is seen at a fixed point at the frequency nΩ.
Coriolis and centrifugal terms of the rotating plate are not included (Le Bot et
al. 2018 [1]_ give them); n = 0 is not shifted.

References
----------
.. [1] A. Le Bot, G. Duval, P. Klein, J. Lelong, "Analytical solution for bending vibration
   of a thin-walled cylinder rolling on a time-varying force", R. Soc. open sci. 5 (2018) 180639.
"""

import numpy as np
import scipy.fft


def shifted_receptance(modes, angular_frequency, order):
    """H_n(ω + nΩ) of the modes of circumferential ``order`` columns [m/N]: the material-frame receptance.

    Parameters
    ----------
    modes : core.response.modes.BeltModes
    angular_frequency : numpy.ndarray
        Material-frame ω' = ω + nΩ [rad/s], (K, N) for the N orders of ``order``.
    order : numpy.ndarray
        Column index (of the cos shape) of each order, (N,).

    Returns
    -------
    numpy.ndarray
        (K, L, N) complex receptances; 0 for the modes above the cutoff.
    """
    natural2 = (2 * np.pi * modes.frequency[:, order]) ** 2  # (L, N)
    eta = np.asarray(modes.belt.loss(np.abs(angular_frequency) / (2 * np.pi)), float) * np.sign(angular_frequency)
    stiffness = natural2[None] * (1 + 1j * eta[:, None, :]) - angular_frequency[:, None, :] ** 2
    mass = modes.modal_mass[:, order]
    with np.errstate(divide="ignore", invalid="ignore"):
        h = 1.0 / (mass[None] * stiffness)
    return np.where(modes.kept[None, :, order], h, 0.0)


def rotating_response(modal_forces, time_step, modes, rotation_speed, lines):
    """Modal displacement amplitudes and the power balance of a belt rotating at Ω (one-sided lines 0 … lines−1).

    Parameters
    ----------
    modal_forces : numpy.ndarray
        Fixed-frame modal force histories Q [N], (K, L, C).
    time_step : float
        Sampling step [s].
    modes : core.response.modes.BeltModes
    rotation_speed : float
        Ω = V / R [rad/s].
    lines : int
        One-sided lines kept.

    Returns
    -------
    tuple
        ``(displacement, input_power, dissipated_power)``: fixed-frame one-sided displacement
        amplitudes (lines, L, C) [m], and the power the forces put in and the loss factor
        dissipates in the material frame, folded onto the fixed-frame lines (lines,) [W].
    """
    steps, n_lat, _ = modal_forces.shape
    omega = 2 * np.pi * scipy.fft.fftfreq(steps, time_step)  # two-sided, fixed frame
    lines_index = np.arange(lines)
    negative = (-lines_index) % steps
    displacement = np.zeros((lines, n_lat, modal_forces.shape[2]), complex)
    power_in = np.zeros(lines)
    power_out = np.zeros(lines)

    def fold(per_line):  # two-sided power (K,) onto the one-sided lines: k and −k together
        folded = per_line[lines_index] + per_line[negative]
        folded[0] = per_line[0]
        if steps % 2 == 0 and lines == steps // 2 + 1:
            folded[-1] = per_line[steps // 2]
        return folded

    # n = 0: a standing shape, not shifted
    b0 = scipy.fft.fft(modal_forces[:, :, 0], axis=0) / steps
    b0[0] = 0.0  # the mean load deflects the belt statically: no vibration
    natural2 = (2 * np.pi * modes.frequency[:, 0]) ** 2
    eta0 = np.asarray(modes.belt.loss(np.abs(omega) / (2 * np.pi)), float) * np.sign(omega)
    dynamic0 = natural2[None] * (1 + 1j * eta0[:, None]) - omega[:, None] ** 2
    h0 = np.where(modes.kept[None, :, 0], 1.0 / (modes.modal_mass[None, :, 0] * dynamic0), 0.0)
    a0 = h0 * b0
    displacement[:, :, 0] = a0[lines_index] + np.conj(a0[negative])
    displacement[0, :, 0] = 0.0
    power_in += fold(np.real(np.conj(b0) * 1j * omega[:, None] * a0).sum(axis=1))
    stiffness0 = modes.modal_mass[:, 0] * natural2
    power_out += fold((np.abs(omega) * np.abs(eta0) * (np.abs(a0) ** 2 * stiffness0[None]).sum(axis=1)))

    cosine = np.nonzero((modes.circumferential_orders > 0) & ~modes.sine)[0]
    if cosine.size:
        order = modes.circumferential_orders[cosine].astype(float)
        complex_force = modal_forces[:, :, cosine] + 1j * modal_forces[:, :, cosine + 1]  # P = Q_cos + i·Q_sin
        b = scipy.fft.fft(complex_force, axis=0) / steps
        b[0] = 0.0  # a load fixed in space: a standing deflection, no vibration
        material = omega[:, None] + order[None, :] * rotation_speed  # ω' = ω + nΩ, (K, N)
        a = shifted_receptance(modes, material, cosine) * b
        # q_cos = Re p and q_sin = Im p, as one-sided amplitudes
        displacement[:, :, cosine] = a[lines_index] + np.conj(a[negative])
        displacement[:, :, cosine + 1] = -1j * (a[lines_index] - np.conj(a[negative]))
        displacement[0, :, cosine] = displacement[0, :, cosine + 1] = 0.0
        power_in += fold(np.real(np.conj(b) * 1j * material[:, None, :] * a).sum(axis=(1, 2)))
        eta = np.asarray(modes.belt.loss(np.abs(material) / (2 * np.pi)), float)
        stiffness = modes.modal_mass[:, cosine] * (2 * np.pi * modes.frequency[:, cosine]) ** 2
        power_out += fold(((np.abs(material) * eta)[:, None, :] * np.abs(a) ** 2 * stiffness[None]).sum(axis=(1, 2)))
    if steps % 2 == 0 and lines == steps // 2 + 1:
        displacement[-1] = displacement[-1] / 2  # the Nyquist line is its own negative: counted once
    return displacement, power_in, power_out
