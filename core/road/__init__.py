"""Road: texture height fields h(x, y), their ISO statistics and the texture pressure R.

:mod:`~core.road.surface` holds the :class:`RoadSurface` value,
:mod:`~core.road.generators` and :mod:`~core.road.files` make one,
:mod:`~core.road.texture` measures it (ISO 13473) and :mod:`~core.road.pressure`
turns it into the texture pressure R of Eq. 7-8 with a Winkler bedding, and
:mod:`~core.road.halfspace` with an elastic half-space (Tamaas); :mod:`~core.road.comparison` sets
the two side by side on one patch.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["comparison", "files", "generators", "halfspace", "pressure", "surface", "texture"],
    submod_attrs={
        "surface": ["ExtrudedProfileWarning", "RoadSurface", "RoadWarning", "coarsen_road", "patch_heights"],
        "generators": ["aggregate_road", "macrotexture_spectrum", "random_road", "sinusoidal_road", "smooth_road"],
        "files": ["load_road", "read_height_file", "road_from_grid", "road_from_profile", "save_road_npy"],
        "texture": ["TextureSpectrum", "TextureStatistics", "mean_profile_depth", "texture_spectrum",
                    "texture_statistics"],
        "pressure": ["RoadPressure", "bedding_stiffness", "patch_road_pressure", "road_pressure",
                     "texture_excitation", "texture_pressure"],
        "comparison": ["ContactComparison", "compare_contact_models"],
        "halfspace": ["HalfspaceContact", "HalfspacePressure", "effective_modulus", "halfspace_road_pressure",
                      "nominal_pressure", "patch_halfspace_pressure", "solve_halfspace"],
    },
)
