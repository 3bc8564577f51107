"""Hull.fmu: the thin pythonfmu slave over :mod:`moorcosim.fmus.hull` (no physics here).

Each FMU step advances the rigid body with fourth-order Runge-Kutta (steps of at most
``hull_dt``) from the inputs set before the step: the fairlead forces held, the water at the water
points on its tangent (:func:`~moorcosim.fmus.hull.hull_model.tangent_rates`: the velocity by the
acceleration input, the acceleration and pressure by their change since the step before; the
surface by its rate along the points' paths from the last three elevation inputs,
:func:`~moorcosim.fmus.hull.hull_model.surface_rate_along_path`, the elevation-rate input for the
first two steps). Outputs are those at the end of the step; the water
points for the next step are laid for the latest surface elevation input. Supports
fmi2GetFMUstate/fmi2SetFMUstate. No ``from __future__`` import here: pythonfmu prepends a line
to this file when it bakes in the build-time arguments.

A potential-flow hull (docs/hull-potential.md) is built with ``potential``, the name of the .npz file
of its potential-flow part in the FMU's resources, and ``components`` wave-component inputs; its
body (mass, fairleads, drag members) is ``hull`` as for a members hull.

Interface Jacobians (docs/coupling.md): the inputs ``fairlead{j}_k{r}{c}`` (N/m), the lines' fairlead
stiffnesses, make every Runge-Kutta stage take F_j + K_j (x_j - x_j0) instead of the held F_j, x_j0 the
fairlead at the step's start; all 0 (unconnected), the forces are held, as before.

A hull with windage areas or a rotor (in ``hull``) takes the wind at its wind points as inputs, held over
the step like the fairlead forces, and outputs the points and the wind load at the end of the step.
"""

from pathlib import Path

import numpy as np

from moorcosim.fmus.common.slave import TableSlave
from moorcosim.fmus.common.validation import InputError, check_integer
from moorcosim.fmus.hull.hull_model import WaterKinematics, WaterRates, surface_rate_along_path, tangent_rates
from moorcosim.fmus.hull.interface import (
    COMPONENT_INPUTS,
    DEFAULT_LINES,
    DEFAULT_STRIPS,
    MOTIONS,
    RATE_NAMES,
    WATER_FAMILIES,
    build_hull,
    build_time_hull,
    fmu_error,
    hull_table,
)
from moorcosim.fmus.hull.member_kernels import I_SURF


class Hull(TableSlave):
    """The members hull ``hull`` (a ``MembersHull.to_dict()`` as JSON; "": the reference spar with
    ``n_strips`` strips and ``n_lines`` mooring lines), fixed when the FMU is built
    (``build_fmus(hull=..., hull_strips=..., hull_lines=...)``): its layout, and its numbers as the
    parameters' defaults."""

    def __init__(self, hull: str = "", n_strips: int = DEFAULT_STRIPS, n_lines: int = DEFAULT_LINES,
                 potential: str = "", components: int = 0, **kwargs):
        self.layout = build_time_hull(hull, n_strips, n_lines)
        self.potential = None
        volume = 0.0
        if potential:      # the potential-flow part, from the FMU's resources (read once, kept in memory)
            with np.load(Path(kwargs["resources"]) / potential, allow_pickle=False) as data:
                self.potential = {name: data[name] for name in data.files}
            volume = float(self.potential["displaced_volume_m3"])
        super().__init__(hull_table(self.layout, components if potential else 0, volume), **kwargs)
        index = self.table.index
        n_lines = self.layout.n_fairleads
        self.n_lines = n_lines
        real, n = self.real, self.layout.n_points
        # Inputs and outputs are read and written through views of self.real made once here (the
        # wrapper only ever assigns into self.real, never rebinds it): no copies, no rebuilding per step.
        forces = self._block([index(f"fairlead{j}_f{a}") for j in range(1, n_lines + 1) for a in "xyz"], "forces")
        w = {stem: self.family(stem) for stem, _, _ in WATER_FAMILIES}
        for first, last in (("water_vx", "water_vz"), ("water_ax", "water_az")):
            if w[last].stop - w[first].start != 3 * n:
                raise ValueError(f"Hull: the families {first} .. {last} must be contiguous")
        self._forces_in = real[forces].reshape(n_lines, 3)
        stiffness = self._block([index(f"fairlead{j}_k{r}{c}") for j in range(1, n_lines + 1) for r in "xyz"
                                 for c in "xyz"], "fairlead stiffness inputs")
        self._stiffness_in = real[stiffness].reshape(n_lines, 3, 3)
        # the families are contiguous, x, y, z in turn: (3, n) blocks viewed as (n, 3)
        self._water_in = WaterKinematics(real[w["water_vx"].start:w["water_vz"].stop].reshape(3, n).T,
                                         real[w["water_ax"].start:w["water_az"].stop].reshape(3, n).T,
                                         real[w["water_pressure"]], real[w["water_elevation"]],
                                         real[w["water_elevation_rate"]])
        fairleads = self._block([index(f"fairlead{j}_{q}{a}") for j in range(1, n_lines + 1) for q in ("", "v")
                                 for a in "xyz"], "fairlead outputs")
        motions = self._block([index(name) for name, _, _ in MOTIONS] + [index(name) for name in RATE_NAMES],
                              "motions and rates")
        points = self._block([index(f"water_point_{a}[{i}]") for a in "xyz" for i in range(1, n + 1)], "water points")
        self._fairleads_out = real[fairleads].reshape(n_lines, 6)   # positions then velocities, per line
        self._motions_out = real[motions]                           # offsets then rates
        self._points_out = real[points].reshape(3, n).T             # (n, 3) view of the x, y, z families
        self._wetted = index("wetted_length")
        self._last_step_s = 0.0
        # the acceleration and pressure inputs of the last step (for tangent_rates) and the rates' arrays
        self._previous_water = (np.zeros((n, 3)), np.zeros(n))
        self._has_previous = False
        self._rates = WaterRates(self._water_in.acceleration_m_s2, np.zeros((n, 3)), np.zeros(n))
        # the surface rate along the water points' paths (surface_rate_along_path): the elevation inputs
        # of the two steps before, newest first, the steps between them, and the rate of the last step
        self._elevations, self._steps = [], []
        self._surface_rate = np.zeros(n)
        self._rate_in_use = self._water_in.elevation_rate_m_s
        self._wind_in = self._wind_out = None
        n_wind = self.layout.n_wind_points
        if n_wind:
            wind = self._block([index(f"wind_velocity_{a}[{i}]") for a in "xyz" for i in range(1, n_wind + 1)],
                               "wind inputs")
            wind_points = self._block([index(f"wind_point_{a}[{i}]") for a in "xyz" for i in range(1, n_wind + 1)] +
                                      [index(f"wind_{q}_{a}") for q in ("force", "moment") for a in "xyz"],
                                      "wind outputs")
            self._wind_in = real[wind].reshape(3, n_wind).T             # (n_w, 3) view of the x, y, z families
            self._wind_out = real[wind_points]                          # points (x, y, z families), force, moment
        self._waves_in = None
        if self.potential is not None and components:
            from moorcosim.fmus.hull.potential_model import WavePhasors

            self._waves_in = WavePhasors(*(real[self.family(stem)] for stem, _, _ in COMPONENT_INPUTS))
        self.model = None
        self.state = None

    @staticmethod
    def _block(vrs, what: str) -> slice:
        """The slice of the consecutive value references ``vrs`` (ValueError if they are not)."""
        if vrs != list(range(vrs[0], vrs[0] + len(vrs))):
            raise ValueError(f"Hull: the {what} must have consecutive value references")
        return slice(vrs[0], vrs[0] + len(vrs))

    def kernel_set(self, parameters):
        return "Hull" if self.potential is None else "Hull potential"

    def setup(self, parameters):
        self.model, self.state = build_hull(parameters, self.layout, self.potential)
        self._has_previous, self._last_step_s = False, 0.0
        self._elevations, self._steps = [], []
        self._rate_in_use = self._water_in.elevation_rate_m_s
        self._lead_steps = check_integer("surface_lead_steps", parameters["surface_lead_steps"], 0, 10)

    def advance(self, time_s, step_s):
        w = self._water_in
        previous = self._previous_water
        rates = tangent_rates(w, previous if self._has_previous else None, self._last_step_s, self._rates)
        # the surface moves at its rate along the points' paths once two earlier elevations are known,
        # else at the elevation-rate input (the waves' local rate: the first steps)
        elevations = [w.elevation_m.copy()] + self._elevations
        steps = [self._last_step_s] + self._steps
        along = surface_rate_along_path(elevations, steps, self._surface_rate)
        self._rate_in_use = w.elevation_rate_m_s if along is None else along
        w = w._replace(elevation_rate_m_s=self._rate_in_use)
        try:
            keywords = {} if self._wind_in is None else {"wind_velocity_m_s": self._wind_in}
            if self._stiffness_in.any():     # interface Jacobians connected (docs/coupling.md); else held forces
                keywords["fairlead_stiffness_N_m"] = self._stiffness_in
            if self.potential is None:
                self.state = self.model.advance(self.state, step_s, w, self._forces_in, rates, **keywords)
            else:
                self.state = self.model.advance(self.state, step_s, w, self._forces_in, rates, self._waves_in,
                                                **keywords)
        except InputError as error:
            raise fmu_error(error) from None
        np.copyto(previous[0], w.acceleration_m_s2)
        np.copyto(previous[1], w.dynamic_pressure_Pa)
        self._has_previous = True
        self._elevations, self._steps = elevations[:2], steps[:1]
        self._last_step_s = float(step_s)

    def update_outputs(self, time_s):
        real = self.real
        w, h = self._water_in, self._last_step_s
        rate = self._rate_in_use if self._has_previous else w.elevation_rate_m_s   # the last step's surface rate
        surfaces = self.model.surfaces(w.elevation_m, rate, h)
        if not np.all(np.isfinite(surfaces)):
            for name, values, unit in (("water_elevation_m", w.elevation_m, "m"),
                                       ("water_elevation_rate_m_s", w.elevation_rate_m_s, "m/s")):
                used = self.model.surfaces(values)
                if not np.all(np.isfinite(used)):
                    point = int(self.model.hydro.mi[int(np.argmin(np.isfinite(used))), I_SURF])
                    raise fmu_error(InputError(name, float(values[point]), "must be a finite number", unit, (point,)))
        # outputs at the end of the step: the surface then, eta one step on (the inputs are of its start),
        # written straight into the output views
        real[self._wetted] = self.model.outputs_into(self.state, surfaces, self._fairleads_out, self._motions_out,
                                                     self._points_out)
        # the points are for the master's next evaluation of the waves: lay them for then (interface docs);
        # one step after the elevation input (lead 1) is the end of this step, as laid by outputs_into
        if self._lead_steps != 1:
            self.model.water_points_ahead_into(self.state, w.elevation_m, rate, h, self._lead_steps, self._points_out)
        if self._wind_out is not None:       # the wind points where the hull is, and the load of the held wind
            try:
                force, moment = self.model.wind_loads(self.state, self._wind_in)
            except InputError as error:
                raise fmu_error(error) from None
            n = self.layout.n_wind_points
            self._wind_out[:3 * n] = self.model.wind_points(self.state).T.ravel()
            self._wind_out[3 * n:] = np.concatenate([force, moment])

    def get_physics_state(self):
        if self.state is None:
            return None
        rate = None if self._rate_in_use is self._water_in.elevation_rate_m_s else self._rate_in_use.copy()
        return (self.state.copy(), self._last_step_s, self._has_previous, tuple(p.copy() for p in self._previous_water),
                [e.copy() for e in self._elevations], list(self._steps), rate)

    def set_physics_state(self, state):
        if state is not None:
            self.state, self._last_step_s, self._has_previous = state[0].copy(), state[1], state[2]
            for target, saved in zip(self._previous_water, state[3]):
                target[:] = saved
            self._elevations, self._steps = [e.copy() for e in state[4]], list(state[5])
            if state[6] is None:
                self._rate_in_use = self._water_in.elevation_rate_m_s
            else:
                self._surface_rate[:] = state[6]
                self._rate_in_use = self._surface_rate
