"""The tread pattern value: the paper's T and IT matrices on the element grid.

T (values 0..1; 1 is contact, fractions are non-contacting ribs, 0 a groove)
and IT (0 or 1, contact only) are the tread pattern matrices of Eq. 4-8 of the
paper. Arrays are indexed [row, column] = [x, y]: axis 0 is the rolling
(circumferential) direction and row 0 enters the contact patch first when
rolling forward; axis 1 is lateral, column 0 at the image left. The band is
periodic along the rows with period ``circumferential_length``.

References
----------
.. [1] "Incorporating the Effects of Tread Pattern in a Dynamic Tire Excitation
   Mechanism", Transportation Research Record (:mod:`core.paper`), Eq. 4, 7 and
   the section "Development of tread-induced contact forces".
"""

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import _checks
from ..errors import TreadexError
from ..grid import GridCoordinates

#: Format tag stored in ``.npz`` files.
NPZ_FORMAT = "treadex-tread-pattern-1"


@dataclass(frozen=True)
class TreadPattern(GridCoordinates):
    """T and IT on the element grid, with element sizes and metadata.

    Its coordinates (``shape``, ``x`` from the band start, ``y`` from the band
    centre, ``length``, ``width``, ``element_area``) are those of
    :class:`~core.grid.GridCoordinates`.

    Attributes
    ----------
    T : numpy.ndarray
        Tread pattern matrix [-], in [0, 1], shape (rows, cols), read-only.
    IT : numpy.ndarray
        Integer tread pattern, 0 or 1 (int8), same shape, read-only.
    dx : float
        Element size along the rolling direction (axis 0) [m].
    dy : float
        Element size across (axis 1) [m].
    name : str
        Pattern name.
    source : str
        Where it comes from (image path or library name).
    annotations : tuple of dict
        Groove regions with their rib-height ratios (records of
        :meth:`core.tread.regions.GrooveRegion.to_dict`, lengths in mm).
    pitch_lengths : tuple of float
        Pitch lengths around the band [m] (sum = circumferential length).
    pitch_sequence : str
        One letter per pitch.
    """

    T: np.ndarray
    IT: np.ndarray
    dx: float
    dy: float
    name: str = ""
    source: str = ""
    annotations: tuple = ()
    pitch_lengths: tuple = ()
    pitch_sequence: str = ""

    grid_array = "T"
    rows_from = "band"

    def __post_init__(self):
        T = _checks.as_finite_array("T", self.T)
        if T.ndim != 2 or T.size == 0:
            raise TreadexError(f"T: must be a non-empty 2-D array, got shape {T.shape}")
        _checks.in_range("T", T, 0.0, 1.0)
        IT = _checks.as_finite_array("IT", self.IT)
        _checks.same_shape(T=T, IT=IT)
        _checks.binary("IT", IT)
        IT = IT.astype(np.int8)
        for array in (T, IT):
            array.setflags(write=False)
        object.__setattr__(self, "T", T)
        object.__setattr__(self, "IT", IT)
        object.__setattr__(self, "dx", _checks.positive_scalar("dx", self.dx, "m"))
        object.__setattr__(self, "dy", _checks.positive_scalar("dy", self.dy, "m"))
        object.__setattr__(self, "annotations", tuple(dict(a) for a in self.annotations))
        lengths = tuple(float(v) for v in self.pitch_lengths)
        if lengths and abs(sum(lengths) - self.circumferential_length) > 1e-9 + 1e-6 * self.circumferential_length:
            raise TreadexError(
                f"pitch_lengths: sum {sum(lengths):.6g} m differs from the band length "
                f"{self.circumferential_length:.6g} m"
            )
        object.__setattr__(self, "pitch_lengths", lengths)

    @property
    def circumferential_length(self):
        """Period of the band along the rows, rows·dx [m] (its ``length``)."""
        return self.length

    @property
    def contact_ratio(self):
        """Land fraction: mean of IT [-] (the land/sea ratio is this : 1 − this)."""
        return float(self.IT.mean())

    @property
    def t_mean(self):
        """Mean of T [-]."""
        return float(self.T.mean())

    @property
    def pitch_count(self):
        """Number of pitches around the band (1 when none were laid out)."""
        return max(len(self.pitch_lengths), 1)

    def to_npz(self, path):
        """Write to a ``.npz`` file (no pickles; metadata as a JSON string)."""
        meta = {
            "format": NPZ_FORMAT,
            "dx": self.dx,
            "dy": self.dy,
            "name": self.name,
            "source": self.source,
            "annotations": list(self.annotations),
            "pitch_lengths": list(self.pitch_lengths),
            "pitch_sequence": self.pitch_sequence,
        }
        with open(path, "wb") as handle:
            np.savez_compressed(handle, T=self.T, IT=self.IT, meta=np.array(json.dumps(meta)))

    @classmethod
    def from_npz(cls, path):
        """Read a file written by :meth:`to_npz` (``allow_pickle=False``)."""
        from .grid import check_saved_grid

        path = Path(path)
        check_saved_grid(path)  # from the headers, before anything is decompressed
        try:
            with np.load(path, allow_pickle=False) as data:
                T, IT, meta = data["T"], data["IT"], json.loads(str(data["meta"]))
        except FileNotFoundError:
            raise TreadexError(f"tread pattern: file not found: {path}") from None
        except (OSError, ValueError, KeyError) as exc:
            raise TreadexError(f"tread pattern: {path} is not a treadex .npz: {exc}") from None
        if not isinstance(meta, dict) or meta.get("format") != NPZ_FORMAT:
            found = meta.get("format") if isinstance(meta, dict) else type(meta).__name__
            raise TreadexError(f"tread pattern: {path} has format {found!r}, expected {NPZ_FORMAT!r}")
        try:
            return cls(
                T=T,
                IT=IT,
                dx=meta["dx"],
                dy=meta["dy"],
                name=str(meta.get("name", "")),
                source=str(meta.get("source", "")),
                annotations=tuple(meta.get("annotations", ())),
                pitch_lengths=tuple(float(v) for v in meta.get("pitch_lengths", ())),
                pitch_sequence=str(meta.get("pitch_sequence", "")),
            )
        except KeyError as exc:
            raise TreadexError(f"tread pattern: {path} lacks the metadata field {exc}") from None
        except (TypeError, ValueError) as exc:
            if isinstance(exc, TreadexError):
                raise
            raise TreadexError(f"tread pattern: {path} has malformed metadata ({exc})") from None

    def to_frame(self):
        """Long table: one row per element with row, col, x [m], y [m], T, IT.

        Examples
        --------
        >>> p = TreadPattern(T=[[1.0, 0.5]], IT=[[1, 0]], dx=1e-3, dy=1e-3)
        >>> p.to_frame()[["row", "col", "T", "IT"]].values.tolist()
        [[0.0, 0.0, 1.0, 1.0], [0.0, 1.0, 0.5, 0.0]]
        """
        import pandas as pd

        rows, cols = np.indices(self.shape)
        return pd.DataFrame(
            {
                "row": rows.ravel(),
                "col": cols.ravel(),
                "x": self.x[rows.ravel()],
                "y": self.y[cols.ravel()],
                "T": self.T.ravel(),
                "IT": self.IT.ravel(),
            }
        )

    def regions_frame(self):
        """The annotated groove regions as a table (lengths in mm)."""
        import pandas as pd

        return pd.DataFrame(list(self.annotations))

    def summary(self):
        """JSON-ready summary (mm) of the pattern."""
        return {
            "name": self.name,
            "source": self.source,
            "shape": list(self.shape),
            "element_size_mm": [self.dx * 1e3, self.dy * 1e3],
            "contact_ratio": self.contact_ratio,
            "void_ratio": 1.0 - self.contact_ratio,
            "t_mean": self.t_mean,
            "pitch_count": self.pitch_count,
            "pitch_sequence": self.pitch_sequence,
            "pitch_lengths_mm": [v * 1e3 for v in self.pitch_lengths],
            "circumference_mm": self.circumferential_length * 1e3,
            "width_mm": self.width * 1e3,
            "regions": [
                {k: r.get(k) for k in ("id", "area_mm2", "width_mm", "rib_height_ratio", "t", "at_mm")}
                for r in self.annotations
            ],
        }
