"""Tread mechanics: wave speed and FE discretisation (Eq. 1-3), and plane-strain FE of tread sections.

:mod:`~core.mechanics.dynamics` holds Eq. 1-3 and the quarter-wave rod,
:mod:`~core.mechanics.section` the section geometry and meshes,
:mod:`~core.mechanics.fe_static` the carcass-line stress and rib factors,
:mod:`~core.mechanics.fe_dynamic` the transient FRF, :mod:`~core.mechanics.plane_strain`
the scikit-fem assembly, and :mod:`~core.mechanics.rib_table` the FE rib-factor table;
:mod:`~core.mechanics.finite_strain` the finite-strain block and rib cell pressed by a rigid road with Coulomb
friction (rubber in :mod:`~core.mechanics.hyperelastic`, contact in :mod:`~core.mechanics.contact_friction`), and
:mod:`~core.mechanics.figure_tables` the paper's Fig. 8-11 from it.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["contact_friction", "dynamics", "fe_dynamic", "fe_static", "figure_tables", "finite_strain",
                "hyperelastic", "plane_strain", "rib_table", "section"],
    submod_attrs={
        "dynamics": ["TreadDiscretisation", "discretise", "element_size", "frequency_resolution",
                     "nyquist_frequency", "rod_natural_frequencies", "spectral_lines", "time_increment",
                     "wave_speed", "wave_speed_from_density", "wavelength"],
        "section": ["TreadSection"],
        "fe_static": ["rib_analysis", "single_block"],
        "fe_dynamic": ["tread_frf", "tread_modes"],
        "rib_table": ["compute_rib_factor_grid"],
    },
)
