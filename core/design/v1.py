"""Version 1 project files: the app's settings per sidebar section, translated to version 2.

Version 1 (written by the app before designs existed) held each section's SI
values as the app's settings named them, the annotations in mm and the input files
under ``files``. :func:`v1_to_v2` maps every setting to its design field and gives
the JSON values of a version 2 file, which :meth:`core.design.Design.from_dict`
then checks as usual. An unknown section, setting or file is refused, so a file is
never applied halfway.
"""

from ..errors import TreadexError, describe
from ..units import MILLIMETRE

#: Version 1 section → setting → version 2 "section.field" (None: read by the rules below).
_FIELDS = {
    "tread": {
        "source": None, "pattern": None, "filename": None, "auto_threshold": None, "band": None,
        "width": "tread.width", "length": "tread.length", "element_size": "tread.element_size",
        "threshold": None, "invert": "tread.invert", "depth_map": "tread.depth_map",
        "tire_size": None, "circumference": None, "pitch_sequence": "tread.pitch_sequence",
        "rib_factor_law": "tread.rib_factor_law", "image_pitches_mm": None, "image_pitch_letters": None,
    },
    "footprint": {
        **{name: f"footprint.{name}" for name in ("kind", "length", "width", "shoulder_ratio", "profile", "exponent",
                                                  "lateral", "lateral_strength", "cop_shift", "shape_exponent",
                                                  "ramp", "map_invert", "map_threshold")},
        "map_filename": None,
    },
    "road": {
        **{name: f"road.{name}" for name in ("kind", "mpd", "seed", "wavelength", "amplitude", "direction",
                                             "stone_size", "coverage", "hurst", "rolloff", "reference_percentile")},
        "auto_stiffness": None, "stiffness": None, "file_spacing": None, "filename": None,
    },
    "operating": {
        "load": "operating.load", "speed": "operating.speed", "revolutions": "operating.revolutions",
        "modulus": "compound.modulus", "density": "compound.density", "tread_depth": "compound.depth",
        "edge_band_fraction": "analysis.edge_band_fraction", "lateral_bands": "analysis.lateral_bands",
        "probes": "analysis.probes",
    },
    "mechanics": {
        **{name: f"mechanics.section.{name}" for name in ("tread_height", "block_width", "groove_spacing",
                                                          "rib_ratio", "undertread_depth", "modulus",
                                                          "poisson_ratio", "density")},
        "element_size": "mechanics.element_size", "steps": "mechanics.steps",
        "upper_frequency": "mechanics.upper_frequency",
    },
    "dynamics": {name: f"calculator.{name}" for name in ("modulus", "density", "upper_frequency", "steps",
                                                         "tread_height", "modes")},
}
_BANDS = {"tire size": "tire_size", "circumference": "circumference", "image only": "image"}
_FILES = ("tread_image", "footprint_map", "road_file")


def v1_to_v2(data, source):
    """The JSON values of a version 2 project equal to a version 1 project's ``data``."""
    unknown = sorted(set(data) - {"format", "version", "units", "settings", "annotations", "files"})
    if unknown:
        raise TreadexError(f"{source}: unknown key {unknown[0]!r} in a version 1 project")
    settings = _object(data.get("settings", {}), f"{source}: settings")
    for section, values in settings.items():
        if section not in _FIELDS:
            raise TreadexError(f"{source}: settings: unknown section {section!r}; valid: {', '.join(_FIELDS)}")
        bad = sorted(set(_object(values, f"{source}: settings.{section}")) - set(_FIELDS[section]))
        if bad:
            raise TreadexError(f"{source}: settings.{section}: unknown setting {bad[0]!r}")
    files = _object(data.get("files", {}), f"{source}: files")
    unknown = sorted(set(files) - set(_FILES))
    if unknown:
        raise TreadexError(f"{source}: files: unknown file {unknown[0]!r}; valid: {', '.join(_FILES)}")

    out = {"format": data["format"], "version": 2, "units": data.get("units", "SI")}
    for section, values in settings.items():
        for name, value in values.items():
            path = _FIELDS[section][name]
            if path is not None:
                node = out
                *parents, leaf = path.split(".")
                for parent in parents:
                    node = node.setdefault(parent, {})
                node[leaf] = value

    tread, road = settings.get("tread", {}), settings.get("road", {})
    t = out.setdefault("tread", {})
    if tread.get("source", "library") == "library":
        t["pattern"] = tread.get("pattern", "summer-4rib")
    else:
        if "tread_image" not in files:
            raise TreadexError(f"{source}: the tread is an upload, but no tread image is embedded")
        t["pattern"], t["image"] = None, files["tread_image"]
    t["threshold"] = None if tread.get("auto_threshold", True) else tread.get("threshold", 0.5)
    band = tread.get("band", "tire size")
    if not isinstance(band, str) or band not in _BANDS:
        raise TreadexError(f"{source}: settings.tread.band: {describe(band)} is not one of {', '.join(_BANDS)}")
    t["band"] = _BANDS[band]
    if band == "image only":
        t["pitch_sequence"] = ""  # the app of version 1 laid out no sequence on the image alone
    if band == "tire size":
        t["tire_size"] = tread.get("tire_size", "205/55R16")
    elif band == "circumference":
        t["circumference"] = tread.get("circumference")
    pitches = tread.get("image_pitches_mm") or None
    if pitches is not None:
        if not isinstance(pitches, list):
            raise TreadexError(f"{source}: settings.tread.image_pitches_mm: expected a list, got {describe(pitches)}")
        t["image_pitches"] = [_number(v, f"{source}: settings.tread.image_pitches_mm") * MILLIMETRE for v in pitches]
        t["image_pitch_letters"] = tread.get("image_pitch_letters") or None
    if "annotations" in data:  # absent: the library pattern's own (the app always wrote them)
        annotations = data["annotations"]
        if not isinstance(annotations, list):
            raise TreadexError(f"{source}: annotations: expected a list, got {describe(annotations)}")
        t["annotations"] = annotations  # records with at_mm: read as such

    r = out.setdefault("road", {})
    if not road.get("auto_stiffness", True):
        r["stiffness"] = road.get("stiffness")
    if road.get("kind") == "file":
        if "road_file" not in files:
            raise TreadexError(f"{source}: the road is a file, but no road file is embedded")
        r["file"] = files["road_file"]
        r["file_spacing"] = _number(road.get("file_spacing", 1.0), f"{source}: settings.road.file_spacing") * MILLIMETRE
    if settings.get("footprint", {}).get("kind") == "measured":
        if "footprint_map" not in files:
            raise TreadexError(f"{source}: the footprint is measured, but no pressure map is embedded")
        out["footprint"]["map"] = files["footprint_map"]
    return out


def _object(value, where):
    if not isinstance(value, dict):
        raise TreadexError(f"{where}: expected an object, got {describe(value)}")
    return value


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TreadexError(f"{where}: expected a number, got {describe(value)}")
    return float(value)
