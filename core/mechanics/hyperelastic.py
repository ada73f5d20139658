"""Near-incompressible hyperelastic rubber in plane strain: mixed u-p stress and tangent.

The stored energy per unit reference volume [J/m³], in the perturbed-Lagrangian (mixed) form of
Simo & Taylor (1991) and of scikit-fem's example 36, with the pressure-like field p [Pa] as an
independent unknown:

.. math::

    \\Psi(F, p) = C_{10}(I_1 - 3) + C_{01}(I_2 - 3) - 2(C_{10} + 2C_{01})\\ln J
                  + p\\,(J - 1) - \\frac{p^2}{2\\lambda}

with F = I + ∇u the deformation gradient (plane strain: F₃₃ = 1), C = FᵀF, I₁ = tr C,
I₂ = ½(I₁² − tr C²) of the 3-D tensors, J = det F. The ln J term makes the reference state stress
free. Eliminating p (∂Ψ/∂p = 0 gives p = λ(J − 1)) recovers the compressible energy
C₁₀(I₁ − 3) + C₀₁(I₂ − 3) − 2(C₁₀ + 2C₀₁) ln J + λ/2 (J − 1)², which is scikit-fem's compressible
neo-Hookean for C₀₁ = 0. Linearised about F = I it is Hooke's law with shear modulus
μ = 2(C₁₀ + C₀₁) [Pa] and Lamé constant λ [Pa]: σ = λ tr ε I + 2μ ε. treadex takes μ and λ from the
compound's E and ν, so the small-strain limit is the linear model's material, and splits μ into
C₁₀ = (1 − β) μ/2 and C₀₁ = β μ/2 by the Mooney-Rivlin share β ∈ [0, 1) (β = 0: neo-Hookean). The
C₀₁ term is not purely deviatoric: linearised it adds 4C₀₁ to λ, so the penalty constant is
λ − 4C₀₁ (the ``bulk_lame`` of :class:`Rubber`) and the small-strain Lamé constant stays λ.

The first Piola-Kirchhoff stress [Pa] is

.. math::

    P = \\partial\\Psi/\\partial F = 2C_{10} F + 2C_{01}(I_1 F - F C) + (pJ - c)\\,F^{-T},
    \\qquad c = 2(C_{10} + 2C_{01}),

and the mixed weak form is ∫ P : ∇v dX + contact = 0 and ∫ (J − 1 − p/λ) q dX = 0. With λ → ∞ the
second equation becomes the incompressibility constraint J = 1, held by an inf-sup stable pair
(Taylor-Hood: quadratic u, continuous linear p), which is why this formulation does not lock.

References
----------
.. [1] J. C. Simo, R. L. Taylor, "Quasi-incompressible finite elasticity in principal stretches",
   Comput. Methods Appl. Mech. Engrg. 85 (1991) 273-310.
.. [2] scikit-fem, docs/examples/ex36.py, "Incompressible hyperelasticity" (mixed u-p, P2/P1).
.. [3] G. A. Holzapfel, *Nonlinear Solid Mechanics*, Wiley 2000, §6.4-6.5 (neo-Hookean and
   Mooney-Rivlin, their elasticity tensors).
"""

from dataclasses import dataclass

import numpy as np

from ..errors import TreadexError

#: The material models offered.
MODELS = ("neo-hookean", "mooney-rivlin")


@dataclass(frozen=True)
class Rubber:
    """Constants of the mixed u-p energy (SI)."""

    c10: float  #: first Mooney-Rivlin constant C₁₀ [Pa]
    c01: float  #: second Mooney-Rivlin constant C₀₁ [Pa] (0: neo-Hookean)
    bulk_lame: float  #: constant of the volumetric penalty p²/(2·bulk_lame): λ − 4C₀₁ [Pa]

    @property
    def shear_modulus(self):
        """Initial shear modulus μ = 2(C₁₀ + C₀₁) [Pa]."""
        return 2.0 * (self.c10 + self.c01)


def rubber(modulus, poisson_ratio, model="neo-hookean", mooney_rivlin_share=0.0):
    """Constants of a rubber with the small-strain E and ν of a compound.

    Parameters
    ----------
    modulus : float
        Young's modulus E at small strain [Pa].
    poisson_ratio : float
        Poisson ratio ν in (0, 0.5) at small strain [-].
    model : {"neo-hookean", "mooney-rivlin"}
        Energy; neo-Hookean has C₀₁ = 0.
    mooney_rivlin_share : float, default 0
        β = C₀₁/(C₁₀ + C₀₁) in [0, 1) of the Mooney-Rivlin model [-] (ignored for neo-Hookean).

    Returns
    -------
    Rubber

    Examples
    --------
    >>> r = rubber(3.0e6, 0.25)
    >>> round(r.shear_modulus / 1e6, 6), round(r.bulk_lame / 1e6, 6)
    (1.2, 1.2)
    """
    if model not in MODELS:
        raise TreadexError(f"material model: must be one of {', '.join(MODELS)}, got {model!r}")
    share = float(mooney_rivlin_share) if model == "mooney-rivlin" else 0.0
    if not 0.0 <= share < 1.0:
        raise TreadexError(f"mooney_rivlin_share: must lie in [0, 1), got {mooney_rivlin_share!r}")
    mu = modulus / (2 * (1 + poisson_ratio))
    lam = modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio))
    # I₂ has a volumetric part: linearised, C₀₁(I₂ − 3) adds 4C₀₁ to λ, which the penalty gives back
    return Rubber(c10=(1 - share) * mu / 2, c01=share * mu / 2, bulk_lame=lam - 2 * share * mu)


def _inv_det(F):
    J = F[0, 0] * F[1, 1] - F[0, 1] * F[1, 0]
    inverse = np.array([[F[1, 1], -F[0, 1]], [-F[1, 0], F[0, 0]]]) / J
    return inverse, J


def stress_and_tangent(material, F, p):
    """First Piola-Kirchhoff stress and the consistent tangents of the mixed energy.

    Parameters
    ----------
    material : Rubber
        Energy constants [Pa].
    F : numpy.ndarray
        (2, 2, ...) in-plane deformation gradient [-].
    p : numpy.ndarray
        (...) pressure-like field [Pa].

    Returns
    -------
    P : numpy.ndarray
        (2, 2, ...) stress ∂Ψ/∂F [Pa].
    A : numpy.ndarray
        (2, 2, 2, 2, ...) tangent ∂P_iJ/∂F_kL [Pa].
    G : numpy.ndarray
        (2, 2, ...) coupling ∂P/∂p = J F⁻ᵀ [-].
    J : numpy.ndarray
        (...) det F [-].
    """
    c10, c01 = material.c10, material.c01
    Finv, J = _inv_det(F)
    FinvT = np.swapaxes(Finv, 0, 1)
    eye = np.eye(2).reshape((2, 2) + (1,) * (F.ndim - 2))
    C = np.einsum("ai...,aj...->ij...", F, F)
    I1 = C[0, 0] + C[1, 1] + 1.0  # + C33 = 1 (plane strain)
    FC = np.einsum("ia...,aj...->ij...", F, C)
    c = 2 * (c10 + 2 * c01)
    P = 2 * c10 * F + 2 * c01 * (I1 * F - FC) + (p * J - c) * FinvT
    # ∂(F⁻ᵀ)_iJ/∂F_kL = −F⁻¹_Jk F⁻¹_Li and ∂J/∂F_kL = J F⁻¹_Lk
    A = (2 * c10 * np.einsum("ik...,jl...->ijkl...", eye, eye)
         + (c - p * J) * np.einsum("jk...,li...->ijkl...", Finv, Finv)
         + p * J * np.einsum("ji...,lk...->ijkl...", Finv, Finv))
    if c01:
        B = np.einsum("ia...,ja...->ij...", F, F)
        A = A + 2 * c01 * (2 * np.einsum("kl...,ij...->ijkl...", F, F)
                           + I1 * np.einsum("ik...,jl...->ijkl...", eye, eye)
                           - np.einsum("ik...,lj...->ijkl...", eye, C)
                           - np.einsum("il...,kj...->ijkl...", F, F)
                           - np.einsum("ik...,jl...->ijkl...", B, eye))
    return P, A, J * FinvT, J


def energy_density(material, F, p):
    """Ψ(F, p) of the mixed energy [J/m³] (for checks of the stress and tangent)."""
    _, J = _inv_det(F)
    C = np.einsum("ai...,aj...->ij...", F, F)
    I1 = C[0, 0] + C[1, 1] + 1.0
    I2 = 0.5 * (I1 ** 2 - (np.einsum("ij...,ji...->...", C, C) + 1.0))
    c10, c01 = material.c10, material.c01
    return (c10 * (I1 - 3) + c01 * (I2 - 3) - 2 * (c10 + 2 * c01) * np.log(J)
            + p * (J - 1) - p ** 2 / (2 * material.bulk_lame))
