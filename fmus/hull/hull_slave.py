"""Hull.fmu: the thin pythonfmu slave over :mod:`moorcosim.fmus.hull` (no physics here).

Each FMU step advances the rigid body with fourth-order Runge-Kutta (steps of at most
``hull_dt``) with every input held at the value set before the step: the fairlead forces and
the water kinematics at the water points. Outputs are those at the end of the step; the water
points for the next step are laid for the latest surface elevation input. Supports
fmi2GetFMUstate/fmi2SetFMUstate. No ``from __future__`` import here: pythonfmu prepends a line
to this file when it bakes in the build-time arguments.
"""

import numpy as np

from moorcosim.fmus.common.slave import TableSlave
from moorcosim.fmus.common.validation import InputError, check_integer
from moorcosim.fmus.hull.hull_model import WaterKinematics
from moorcosim.fmus.hull.interface import (RATE_NAMES, DEFAULT_STRIPS, MOTIONS, N_LINES, WATER_FAMILIES, build_hull,
                                           fmu_error, hull_table)


class Hull(TableSlave):
    """The spar hull with ``n_strips`` Morison strips (fixed when the FMU is built)."""

    def __init__(self, n_strips: int = DEFAULT_STRIPS, **kwargs):
        super().__init__(hull_table(n_strips), **kwargs)
        index = self.table.index
        self.n_strips = n_strips
        self._forces = np.array([index(f"fairlead{j}_f{a}") for j in range(1, N_LINES + 1) for a in "xyz"])
        self._water = {stem: self.family(stem) for stem, _, _ in WATER_FAMILIES}
        for first, last in (("water_vx", "water_vz"), ("water_ax", "water_az")):
            if self._water[last].stop - self._water[first].start != 3 * (n_strips + 1):
                raise ValueError(f"Hull: the families {first} .. {last} must be contiguous")
        self._fairlead_out = np.array([index(f"fairlead{j}_{q}{a}") for j in range(1, N_LINES + 1)
                                       for q in ("", "v") for a in "xyz"])
        self._motions = np.array([index(name) for name, _, _ in MOTIONS] + [index(name) for name in RATE_NAMES])
        self._wetted = index("wetted_length")
        self._surface = index(f"water_elevation[{n_strips + 1}]")  # eta at the hull: the top strip's
        self._surface_rate = index(f"water_elevation_rate[{n_strips + 1}]")
        self._last_step_s = 0.0
        self._points = [self.family(f"water_point_{a}") for a in "xyz"]
        self.model = None
        self.state = None

    def setup(self, parameters):
        self.model, self.state = build_hull(parameters, self.n_strips)
        self._lead_steps = check_integer("surface_lead_steps", parameters["surface_lead_steps"], 0, 10)

    def _water_inputs(self) -> WaterKinematics:
        # the families are contiguous, x, y, z in turn: (3, n) blocks viewed as (n, 3)
        real, w, n = self.real, self._water, self.n_strips + 1
        velocity = real[w["water_vx"].start:w["water_vz"].stop].reshape(3, n).T
        acceleration = real[w["water_ax"].start:w["water_az"].stop].reshape(3, n).T
        return WaterKinematics(velocity, acceleration, real[w["water_pressure"]], real[w["water_elevation"]],
                               real[w["water_elevation_rate"]])

    def advance(self, time_s, step_s):
        self._last_step_s = float(step_s)
        try:
            self.state = self.model.advance(self.state, step_s, self._water_inputs(),
                                            self.real[self._forces].reshape(N_LINES, 3))
        except InputError as error:
            raise fmu_error(error) from None

    def update_outputs(self, time_s):
        real = self.real
        surface_z, surface_rate = float(real[self._surface]), float(real[self._surface_rate])
        for name, value, unit in (("water_elevation_m", surface_z, "m"), ("water_elevation_rate_m_s", surface_rate,
                                                                          "m/s")):
            if not np.isfinite(value):
                raise fmu_error(InputError(name, value, "must be a finite number", unit, (self.n_strips,)))
        # outputs at the end of the step: the surface then, eta one step on (the inputs are of its start)
        out = self.model.outputs(self.state, surface_z + self._last_step_s * surface_rate)
        real[self._fairlead_out] = np.hstack([out.fairlead_positions_m, out.fairlead_velocities_m_s]).ravel()
        real[self._motions] = np.concatenate([out.offsets, out.rates])
        real[self._wetted] = out.wetted_length_m
        # the points are for the master's next evaluation of the waves: lay them for then (interface docs);
        # one step after the elevation input (lead 1) is the end of this step, as laid in ``out``
        points = out.water_points_m if self._lead_steps == 1 else self.model.water_points_ahead(
            self.state, surface_z, surface_rate, self._last_step_s, self._lead_steps)
        for k, s in enumerate(self._points):
            real[s] = points[:, k]

    def get_physics_state(self):
        return None if self.state is None else (self.state.copy(), self._last_step_s)

    def set_physics_state(self, state):
        if state is not None:
            self.state, self._last_step_s = state[0].copy(), state[1]
