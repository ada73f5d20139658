"""The result of a rolling run: histories, frames on demand, tables and exports."""

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from .. import _checks
from ..errors import TreadexError
from ..grid import material_rows, patch_coordinates
from .kinematics import RollingKinematics, material_tread_rows


@dataclass(frozen=True, eq=False)
class RollingResult:
    """Histories of one run (SI). Frames are recomputed from the inputs on demand."""

    setup: object  #: the :class:`~core.rolling.RollingInput`
    kinematics: RollingKinematics
    p_avg: np.ndarray  #: P_avg(t) [Pa]
    total_force: np.ndarray  #: Σ P·A (t) [N]; constant = load (Eq. 5)
    pitching_moment: np.ndarray  #: Σ x·F about the patch centre (t) [N·m]
    rolling_moment: np.ndarray  #: Σ y·F about the patch centre (t) [N·m]
    zone_force: dict  #: zone name → force history [N]
    probe_force: np.ndarray  #: (probes, K) element force histories [N]
    #: Σ w·G·T per step for the weights [1, x, y, zones...]; reused when only the road changes
    tread_sums: np.ndarray = None

    @property
    def time(self):
        """Time of each step [s]."""
        return self.kinematics.time

    @property
    def cop_x(self):
        """Centre of pressure, forward of the patch centre (t) [m]."""
        return self.pitching_moment / self.total_force

    @property
    def cop_y(self):
        """Centre of pressure, lateral (t) [m]."""
        return self.rolling_moment / self.total_force

    @cached_property
    def equilibrium_error(self):
        """max |Σ P·A − F_t| / F_t over 65 frames spread over the run [-] (see :meth:`equilibrium_errors`)."""
        steps = np.unique(np.linspace(0, self.kinematics.steps - 1, 65).round().astype(int))
        return float(np.max(self.equilibrium_errors(steps)))

    def equilibrium_errors(self, steps):
        """|Σ P·A − F_t| / F_t of the frames at the given steps, Eq. 5 [-].

        The frames are rebuilt by direct slicing (:meth:`frames`), independently of
        the FFT sums that gave P_avg, so this checks Eq. 5 rather than restating it.

        Parameters
        ----------
        steps : int or sequence of int
            Time steps, each in [0, steps − 1].

        Returns
        -------
        numpy.ndarray
            Relative error of the total force at each step [-].
        """
        steps = np.array([self._check_step(k) for k in np.atleast_1d(steps)], dtype=int)
        totals = self._frames_at(steps).sum(axis=(1, 2)) * self.setup.area
        return np.abs(totals - self.setup.load) / self.setup.load

    def _check_step(self, step):
        if isinstance(step, bool) or int(step) != step or not 0 <= step < self.kinematics.steps:
            raise TreadexError(f"step: must be an integer in [0, {self.kinematics.steps - 1}], got {step!r}")
        return int(step)

    def frame(self, step):
        """Pressure P of every patch element at one step, Eq. 7 [Pa], shape (n, m)."""
        k = self._check_step(step)
        return self.frames(k, k + 1)[0]

    def frames(self, start, stop):
        """Pressure frames of steps start … stop−1 [Pa], shape (stop−start, n, m)."""
        start = self._check_step(start)
        stop = self._check_step(stop - 1) + 1
        _checks.grid_size(f"frames {start}-{stop}", stop - start, self.setup.G.size, bytes_each=3 * 8)
        return self._frames_at(np.arange(start, stop))

    def road_under_patch(self, step):
        """Road texture pressure R of the road element under each patch element at one step [Pa], shape (n, m).

        Row 0 is the leading edge; one step later each road row is one patch row further back.
        """
        return self.setup.R_road[material_rows([self._check_step(step)], self.setup.G.shape[0])[0]]

    def _frames_at(self, steps):
        """Frames of the given (checked) steps by direct slicing of the moving fields [Pa]."""
        s = self.setup
        n = s.G.shape[0]
        tread_rows = material_tread_rows(self.kinematics.steps, n, s.T_band.shape[0], s.start_row)
        material = material_rows(steps, n)
        rows = tread_rows[material]
        return s.G * s.T_band[rows] * self.p_avg[steps, None, None] + s.contact * s.R_road[material] * s.IT_band[rows]

    def to_dataframe(self):
        """One row per step: time, P_avg, total force, CoP, moments, zones and probes (SI)."""
        columns = {
            "time_s": self.time,
            "p_avg_pa": self.p_avg,
            "total_force_n": self.total_force,
            "cop_x_m": self.cop_x,
            "cop_y_m": self.cop_y,
            "pitching_moment_nm": self.pitching_moment,
            "rolling_moment_nm": self.rolling_moment,
        }
        columns.update({f"zone_{name}_n": force for name, force in self.zone_force.items()})
        columns.update({f"probe_{i}_{j}_n": self.probe_force[p] for p, (i, j) in enumerate(self.setup.probes)})
        import pandas as pd

        return pd.DataFrame(columns).set_index("time_s")

    def to_xarray(self):
        """The histories as an :class:`xarray.Dataset` with dims time, zone and probe."""
        import xarray as xr

        data = {
            "p_avg": ("time", self.p_avg, {"units": "Pa", "long_name": "average pressure (Eq. 8)"}),
            "total_force": ("time", self.total_force, {"units": "N", "long_name": "sum of P·A (Eq. 5)"}),
            "cop_x": ("time", self.cop_x, {"units": "m", "long_name": "centre of pressure, forward"}),
            "cop_y": ("time", self.cop_y, {"units": "m", "long_name": "centre of pressure, lateral"}),
            "pitching_moment": ("time", self.pitching_moment, {"units": "N m"}),
            "rolling_moment": ("time", self.rolling_moment, {"units": "N m"}),
        }
        coords = {"time": ("time", self.time, {"units": "s"})}
        if self.zone_force:
            data["zone_force"] = (("zone", "time"), np.array(list(self.zone_force.values())), {"units": "N"})
            coords["zone"] = list(self.zone_force)
        if len(self.setup.probes):
            data["probe_force"] = (("probe", "time"), self.probe_force, {"units": "N"})
            coords["probe_row"] = ("probe", [p[0] for p in self.setup.probes])
            coords["probe_column"] = ("probe", [p[1] for p in self.setup.probes])
        attrs = {
            "speed_m_s": self.kinematics.speed,
            "dx_m": self.setup.dx,
            "dy_m": self.setup.dy,
            "load_n": self.setup.load,
            "note": "total force is constant by construction; the excitation lives in its distribution",
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def force_field(self, start=0, stop=None):
        """Element forces (t, x, y) over steps start … stop−1 as an :class:`xarray.DataArray` [N]."""
        import xarray as xr

        stop = self.kinematics.steps if stop is None else stop
        forces = self.frames(start, stop) * self.setup.area
        x, y = patch_coordinates(self.setup.G.shape, self.setup.dx, self.setup.dy)
        return xr.DataArray(
            forces,
            dims=("time", "x", "y"),
            coords={"time": self.time[start:stop], "x": x, "y": y},
            name="force",
            attrs={"units": "N", "x": "forward from the patch centre [m]", "y": "lateral [m]"},
        )

    def export_force_field(self, path, start=0, stop=None):
        """Write the force field (t, x, y) of a window as .nc (NetCDF), .csv (long) or .npz."""
        path = Path(path)
        field = self.force_field(start, stop)
        suffix = path.suffix.lower()
        if suffix == ".nc":
            field.to_dataset().to_netcdf(path, engine="h5netcdf")
        elif suffix == ".csv":
            table = field.to_dataframe().reset_index()
            table.columns = ["time_s", "x_m", "y_m", "force_n"]
            table.to_csv(path, index=False)
        elif suffix == ".npz":
            np.savez(path, force_n=field.values, time_s=field["time"].values, x_m=field["x"].values,
                     y_m=field["y"].values)
        else:
            raise TreadexError(f"export path: unknown format {suffix!r} of {path} (use .nc, .csv or .npz)")
        return path
