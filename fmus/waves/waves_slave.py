"""Waves.fmu: the thin pythonfmu slave over :mod:`moorcosim.fmus.waves` (no physics here).

No ``from __future__`` import here: pythonfmu prepends a line to this file when it bakes in
the build-time arguments, and a future import must be the first statement.
"""

import numpy as np

from moorcosim.fmus.common.slave import TableSlave
from moorcosim.fmus.common.validation import InputError, check_integer
from moorcosim.fmus.waves.interface import DEFAULT_POINTS, OUTPUT_FAMILIES, build_wave_field, fmu_error, waves_table


class Waves(TableSlave):
    """Wave field at ``n_points`` query points (fixed when the FMU is built)."""

    feedthrough = True

    def __init__(self, n_points: int = DEFAULT_POINTS, **kwargs):
        super().__init__(waves_table(n_points), **kwargs)
        self.n_points = n_points
        self._query = [self.family(f"query_{axis}") for axis in "xyz"]
        self._out = {stem: self.family(stem) for stem, _, _ in OUTPUT_FAMILIES}
        self._origin = self.table.index("elevation_origin")
        self.field = None

    def setup(self, parameters):
        self.field = build_wave_field(parameters)
        self.active = check_integer("active_points", parameters["active_points"], 0, self.n_points)
        self._query = [slice(s.start, s.start + self.active) for s in self._query]
        self._out = {stem: slice(s.start, s.start + self.active) for stem, s in self._out.items()}

    def update_outputs(self, time_s):
        real = self.real
        real[self._origin] = self.field.elevation_at_origin(time_s)
        if not self.active:
            return
        points = np.column_stack([real[s] for s in self._query])
        try:
            kin = self.field.kinematics(time_s, points)
        except InputError as error:
            raise fmu_error(error) from None
        out = self._out
        real[out["elevation"]] = kin.elevation_m
        real[out["velocity_x"]], real[out["velocity_y"]], real[out["velocity_z"]] = kin.velocity_m_s.T
        real[out["acceleration_x"]], real[out["acceleration_y"]], real[out["acceleration_z"]] = \
            kin.acceleration_m_s2.T
        real[out["dynamic_pressure"]] = kin.dynamic_pressure_Pa
        real[out["elevation_rate"]] = kin.elevation_rate_m_s
