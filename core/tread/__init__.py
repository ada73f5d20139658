"""Tread: a tread image → the paper's tread pattern matrix T and its contact mask IT.

The stages, each a module: :mod:`~core.tread.image` (decode, scale), :mod:`~core.tread.geometry`
(deskew, crop), :mod:`~core.tread.segmentation` (otsu, local, ridge, auto; the quality),
:mod:`~core.tread.print_cleanup` (dotted sipes), :mod:`~core.tread.corrections` (brush strokes),
:mod:`~core.tread.regions` (groove regions and rib-height annotations),
:mod:`~core.tread.rib_factor` (T of a non-contacting rib), :mod:`~core.tread.pitch`
(the pitch sequence around the circumference; its design in :mod:`~core.tread.pitch_design`,
:mod:`~core.tread.pitch_constraints` and :mod:`~core.tread.pitch_search`), :mod:`~core.tread.grid` (area
averaging onto the element grid) and :mod:`~core.tread.pattern` (the
:class:`TreadPattern` value); :mod:`~core.tread.pipeline` runs them in order and
:mod:`~core.tread.library` names the shipped patterns.
"""

import lazy_loader as _lazy

__getattr__, __dir__, __all__ = _lazy.attach(
    __name__,
    submodules=["corrections", "geometry", "grid", "image", "library", "pattern", "pipeline", "pitch",
                "pitch_constraints", "pitch_design", "pitch_search", "print_cleanup", "regions", "rib_factor", "cad",
                "segmentation"],
    submod_attrs={
        "image": ["DecodedImage", "decode_tread_image"],
        "regions": ["Annotation", "GrooveRegion", "GrooveRegions", "label_grooves", "load_annotations",
                    "parse_annotations", "save_annotations"],
        "grid": ["resample_to_elements"],
        "pattern": ["TreadPattern"],
        "pipeline": ["PreparedImage", "TreadImageResult", "analyse_tread_file", "analyse_tread_image", "prepare_image",
                     "tread_pattern_from_image"],
        "segmentation": ["METHODS", "Segmentation", "contact_mask", "otsu_threshold", "segment",
                         "segmentation_outline", "segmentation_quality"],
        "geometry": ["auto_crop_box", "deskew", "estimate_rotation"],
        "corrections": ["Stroke", "apply_strokes", "parse_strokes"],
        "pitch": ["PitchLayout", "parse_pitch_sequence", "pitch_lengths", "tire_circumference",
                  "tire_outer_diameter"],
        "rib_factor": ["RibFactorLaw", "TableRibFactorLaw", "rib_factor_law"],
        "library": ["analyse_pattern", "list_patterns", "load_pattern", "pattern_metadata"],
    },
)
