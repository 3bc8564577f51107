"""The hull as a 6-DOF rigid body under gravity, water loads, fairlead forces and added matrices.

:class:`HullModel` gives the state derivative dy/dt (12,) of :mod:`.rigid_body` for held inputs and
advances the state with fourth-order Runge-Kutta (equal steps of at most ``max_step_s``, 0.1 s in
the reference case); both are evaluated by the compiled kernels of :mod:`.hull_kernels`. Loads, earth frame, about the CG:

* gravity -m g ez at the CG;
* water loads of :class:`.member_loads.MemberLoads` (hydrostatics of the displaced geometry,
  Froude-Krylov, Morison inertia and drag on the strips, the faces' pressure, drag and added mass),
  their added-mass matrix solved on the left-hand side;
* fairlead forces F_j (inputs, earth frame) at the body-fixed fairleads: moment (R b_j) x F_j
  with the current lever arm R b_j;
* the additional linear stiffness and damping of :class:`.members.MembersHull`, -K q - B dq/dt;
* the wind on the hull's windage areas and rotor (:mod:`.wind_loads`), if it has any: the wind
  velocity at the wind points held over a step (as the fairlead forces), the relative velocity and
  the lever arms those of each Runge-Kutta stage's pose and velocity.

Inputs are held over :meth:`HullModel.advance`: the fairlead forces, and the water kinematics of
each strip by strip index, the strips being re-laid over the wetted length at every Runge-Kutta
stage. The surface elevation over a member, eta, is that of its strip nearest its upper end (for a
spar its (x, y) is within L tan(alpha) / (2n) of the axis' crossing of the surface: 0.2 m for 39
strips at 5 deg); given its rate d(eta)/dt, the surface moves on its tangent eta + t d(eta)/dt over
the step, so the wetted length follows it (held still, it lags half a step behind the sea, which shows as a mean
force first order in the step). Given their rates (:class:`WaterRates`, :func:`tangent_rates`), the
water velocity, acceleration and pressure move on their tangents too: held still while the wetted
length follows eta, the strip inertia force at the surface, in phase with d(a)/dt, leaves another
mean force first order in the step. Still water is all-zero water kinematics.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite, check_integer, check_positive

from . import hull_kernels as kernels
from .member_loads import HullStateError, HydroLoads, MemberLoads
from .members import MembersHull
from .rigid_body import EULER, OMEGA, POSITION, STATE_SIZE, VELOCITY, euler_rate_matrix, euler_rates, rotation_matrix
from .spar import Spar
from .wind_loads import NO_WIND, add_wind_loads, pack_wind, wind_points

#: no interface Jacobians: the fairlead forces held over a step
_NO_STIFFNESS = np.zeros((0, 3, 3))

#: air density of the ISO standard atmosphere at sea level, 15 deg C, kg/m3 (the default of ``air_density_kg_m3``)
AIR_DENSITY_KG_M3 = 1.225

__all__ = ["HullModel", "HullOutputs", "WaterKinematics", "WaterRates", "surface_rate_along_path", "tangent_rates"]

#: the held inputs as check_inputs names them, with their units
_FIELDS = (("fairlead_forces_N", "N"), ("water_velocity_m_s", "m/s"), ("water_acceleration_m_s2", "m/s2"),
           ("water_dynamic_pressure_Pa", "Pa"), ("water_elevation_m", "m"), ("water_elevation_rate_m_s", "m/s"))
_NO_RATE = np.zeros(0)      # elevation rate not given: the surface held still over the step


class WaterRates(NamedTuple):
    """Time derivatives of the held water inputs at the N water points, for moving them on their
    tangent within a step: velocity_m_s2 (N, 3) d(u)/dt, acceleration_m_s3 (N, 3) d(a)/dt,
    dynamic_pressure_Pa_s (N,) d(p)/dt (earth frame). An empty array: that input held still."""

    velocity_m_s2: np.ndarray
    acceleration_m_s3: np.ndarray
    dynamic_pressure_Pa_s: np.ndarray


_NO_RATES = (np.zeros((0, 3)), np.zeros((0, 3)), _NO_RATE)  # no water rates: the water held still


def tangent_rates(water: WaterKinematics, previous: tuple | None, step_s: float,
                  out: WaterRates | None = None) -> WaterRates:
    """The rates that move the held water on its tangent within the next step (co-simulation, the
    water sampled once per step of ``step_s``, s): d(u)/dt is the acceleration input (the waves' local
    acceleration, exact); d(a)/dt and d(p)/dt the backward differences from ``previous`` = (acceleration
    (N, 3), pressure (N,)), the inputs one step before (None, or step_s = 0: held still).

    Why: held over a step, the water lags within it by h/2 on average while the wetted length follows
    eta; the strip inertia force at the surface, in phase with d(a)/dt, then has a spurious mean
    h/2 <eta d(f)/dt>, first order in h (0.10 MN on the reference spar in the reference sea at
    h = 0.1 s: tests/test_wave_drift.py). On its tangent the error is second order.
    """
    if previous is None or not step_s > 0.0:
        return WaterRates(water.acceleration_m_s2, _NO_RATES[1], _NO_RATES[2])
    if out is None:  # else into out's arrays (a caller that steps every 0.1 s), returning out
        out = WaterRates(water.acceleration_m_s2, np.empty(np.shape(water.acceleration_m_s2)),
                         np.empty(np.shape(water.dynamic_pressure_Pa)))
    np.subtract(water.acceleration_m_s2, previous[0], out=out.acceleration_m_s3)
    np.subtract(water.dynamic_pressure_Pa, previous[1], out=out.dynamic_pressure_Pa_s)
    np.divide(out.acceleration_m_s3, step_s, out=out.acceleration_m_s3)
    np.divide(out.dynamic_pressure_Pa_s, step_s, out=out.dynamic_pressure_Pa_s)
    return out


def surface_rate_along_path(elevations_m, steps_s, out=None) -> np.ndarray | None:
    """d(eta)/dt along the water points' own paths (N,), m/s, from the elevation inputs of the last
    steps: ``elevations_m`` the inputs (N,) at t_k, t_k-1, t_k-2 (newest first; two or three of them),
    ``steps_s`` the steps between them (t_k - t_k-1, t_k-1 - t_k-2), s. Three: the derivative at t_k of
    the parabola through them (second order; for equal steps h, (3 eta_k - 4 eta_k-1 + eta_k-2) / (2 h));
    two: the backward difference (first order). None with fewer, or a step that is not > 0.

    Why (docs/coupling.md, The surface): the point whose elevation lays a member's strips moves with
    the hull (surge, pitch, and along the axis as the wetted length changes), so the surface it meets
    changes at d(eta)/dt + v . grad(eta), not at the waves' local d(eta)/dt at a fixed (x, y). Moved on
    the local rate, the surface over a step is off by a term first order in h and correlated with the
    motion, which biases the drift: on the reference case at h = 0.1 s the quasi-static LF surge std
    was 6.8 % above the monolithic solution, 0.2 % with this rate.
    """
    n = len(elevations_m)
    if n < 2 or not all(step > 0.0 for step in steps_s[:n - 1]):
        return None
    e0, e1 = elevations_m[0], elevations_m[1]
    if out is None:
        out = np.empty(np.shape(e0))
    h2 = steps_s[0]
    if n == 2:
        np.subtract(e0, e1, out=out)
        np.divide(out, h2, out=out)
        return out
    h1, e2 = steps_s[1], elevations_m[2]
    c0, c1, c2 = (2.0 * h2 + h1) / (h2 * (h1 + h2)), (h1 + h2) / (h1 * h2), h2 / (h1 * (h1 + h2))
    np.multiply(e0, c0, out=out)
    out -= c1 * np.asarray(e1)
    out += c2 * np.asarray(e2)
    return out


class WaterKinematics(NamedTuple):
    """Water at the hull's N water points (member by member: its stations, then its strip centres;
    :class:`.members.MemberLayout`).

    velocity_m_s : (N, 3) water velocity (waves plus current), earth frame, m/s.
    acceleration_m_s2 : (N, 3) local water acceleration, earth frame, m/s2.
    dynamic_pressure_Pa : (N,) linear dynamic wave pressure, Pa.
    elevation_m : (N,) surface elevation above still water at each point's (x, y), m.
    elevation_rate_m_s : (N,) its time derivative, m/s, or None (a surface held still over a step).
    """

    velocity_m_s: np.ndarray
    acceleration_m_s2: np.ndarray
    dynamic_pressure_Pa: np.ndarray
    elevation_m: np.ndarray
    elevation_rate_m_s: np.ndarray | None = None


class HullOutputs(NamedTuple):
    """What the hull reports in a state (earth frame, SI).

    fairlead_positions_m, fairlead_velocities_m_s : (k, 3) fairlead positions and velocities.
    offsets : (6,) surge, sway, heave (m) of the CG from its rest position; roll, pitch, yaw (rad).
    rates : (6,) their time derivatives (m/s, rad/s).
    wetted_length_m : float, along the axis of the first member that crosses the surface (a spar's:
        from the keel to the surface).
    water_points_m : (N, 3) where the water kinematics are needed (:class:`WaterKinematics`).
    """

    fairlead_positions_m: np.ndarray
    fairlead_velocities_m_s: np.ndarray
    offsets: np.ndarray
    rates: np.ndarray
    wetted_length_m: float
    water_points_m: np.ndarray


class HullModel:
    """A hull in water of density rho, gravity g, depth h (SI units).

    Parameters
    ----------
    hull : MembersHull, or a Spar (then with ``n_strips``: :meth:`.spar.Spar.as_members`).
    rho_kg_m3 : float, water density, > 0.
    g_m_s2 : float, acceleration of gravity, > 0.
    depth_m : float, water depth (seabed at z = -depth_m), > 0; every member's stations above it at rest.
    n_strips : int >= 1, the Morison strips of a Spar; None for a MembersHull (its members have theirs).
    max_step_s : float, largest Runge-Kutta step, s, > 0.
    air_density_kg_m3 : float, > 0, for the wind loads of a hull with windage areas or a rotor.
    """

    def __init__(self, hull: MembersHull | Spar, rho_kg_m3, g_m_s2, depth_m, n_strips: int | None = None,
                 max_step_s=0.1, air_density_kg_m3=AIR_DENSITY_KG_M3):
        self.spar = hull if isinstance(hull, Spar) else None
        if isinstance(hull, Spar):
            self.n_strips = check_integer("n_strips", n_strips, low=1)
            hull = hull.as_members(self.n_strips)
        elif isinstance(hull, MembersHull):
            if n_strips is not None:
                raise InputError("n_strips", n_strips, "must be None for a MembersHull (each member has its own)")
            self.n_strips = None
        else:
            raise InputError("hull", type(hull).__name__, "must be a MembersHull or a Spar")
        self.rho_kg_m3 = float(check_positive("rho_kg_m3", rho_kg_m3, "kg/m3"))
        self.g_m_s2 = float(check_positive("g_m_s2", g_m_s2, "m/s2"))
        self.depth_m = float(check_positive("depth_m", depth_m, "m"))
        self.max_step_s = float(check_positive("max_step_s", max_step_s, "s"))
        if hull.lowest_point_m() <= -self.depth_m:
            if self.spar is not None:
                raise InputError("draft_m", self.spar.draft_m, f"must be < the water depth {self.depth_m:.6g} m (keel "
                                 "above the seabed)", "m")
            for m, member in enumerate(hull.members):
                for end, point in (("a", member.end_a_m), ("b", member.end_b_m)):
                    if member.n_strips and point[2] <= -self.depth_m:
                        raise InputError(f"member {m + 1} end_{end}_m", float(point[2]), f"must be above the seabed "
                                         f"z = {-self.depth_m:.6g} m (the water depth {self.depth_m:.6g} m)", "m", (2,))
        self.hull = hull
        self.hydro = MemberLoads(hull, self.rho_kg_m3, self.g_m_s2)
        self._mass = hull.mass_kg
        self._fairleads_body = np.array(hull.fairleads_body_m)          # (k, 3)
        self._weight = np.array([0.0, 0.0, -hull.mass_kg * self.g_m_s2])
        self._cg_rest = np.array(hull.cg_m)
        #: the body's constants of the per-step kernels in one vector (layout: :mod:`.hull_kernels`, ``B_*``)
        self._body = np.concatenate([[self._mass], hull.inertia_kg_m2.ravel(), [-self.depth_m], self._weight,
                                     self._cg_rest, hull.added_stiffness.ravel(), hull.added_damping.ravel(),
                                     hull.steady_force_N, hull.steady_point_m - hull.cg_m,
                                     self._fairleads_body.ravel()])
        self._members = (self.hydro.hydro, self.hydro.mf, self.hydro.mi, self.hydro.st)
        n, k = self.n_points, self.n_fairleads
        self._shapes = ((k, 3), (n, 3), (n, 3), (n,), (n,), (n,))      # held inputs, in the order of _FIELDS
        self._still = self.still_water()                                # defaults of advance (never written)
        self._no_forces = np.zeros((k, 3))
        self.air_density_kg_m3 = float(check_positive("air_density_kg_m3", air_density_kg_m3, "kg/m3"))
        self.n_wind_points = hull.n_wind_points
        self._wind = (pack_wind(hull.wind_areas, hull.rotor, hull.cg_m, self.air_density_kg_m3)
                      if self.n_wind_points else NO_WIND)
        self._still_air = np.zeros((self.n_wind_points, 3))             # default wind (never written)

    # -- sizes and states --------------------------------------------------------------------------
    @property
    def n_points(self) -> int:
        """Number of water points N (:class:`.members.MemberLayout`)."""
        return self.hull.n_points

    @property
    def n_fairleads(self) -> int:
        return self._fairleads_body.shape[0]

    def still_water(self) -> WaterKinematics:
        """All-zero water kinematics at the N water points (still water, surface at z = 0)."""
        n = self.n_points
        return WaterKinematics(np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n))

    def state_from_motions(self, offsets=(0.0,) * 6, rates=(0.0,) * 6) -> np.ndarray:
        """State (12,) from the motions: offsets (surge, sway, heave m, roll, pitch, yaw rad) of the CG
        from its rest position, and their time derivatives (m/s, rad/s)."""
        offsets = np.asarray(check_finite("offsets", np.asarray(offsets, dtype=float), ""), dtype=float)
        rates = np.asarray(check_finite("rates", np.asarray(rates, dtype=float), ""), dtype=float)
        for name, value in (("offsets", offsets), ("rates", rates)):
            if value.shape != (6,):
                raise InputError(name, value.shape, "must have shape (6,)")
        y = np.zeros(STATE_SIZE)
        y[POSITION] = self._cg_rest + offsets[:3]
        y[VELOCITY] = rates[:3]
        y[EULER] = offsets[3:]
        y[OMEGA] = euler_rate_matrix(offsets[3:]) @ rates[3:]
        return y

    def rest_state(self) -> np.ndarray:
        """State (12,) at rest (not in equilibrium unless weight + mooring = buoyancy)."""
        return self.state_from_motions()

    def motions(self, state) -> tuple[np.ndarray, np.ndarray]:
        """Offsets (6,) (surge, sway, heave m, roll, pitch, yaw rad) from the rest position, and their rates (6,)."""
        offsets = np.concatenate([state[POSITION] - self._cg_rest, state[EULER]])
        rates = np.concatenate([state[VELOCITY], euler_rates(state[EULER], state[OMEGA])])
        return offsets, rates

    # -- points and outputs ------------------------------------------------------------------------
    def surfaces(self, elevation_m=0.0, elevation_rate_m_s=None, lead_s: float = 0.0) -> np.ndarray:
        """(M,) the surface z (m) over each member, from the elevations (N,) at the water points (or
        one number) moved by lead_s (s) on their rates (N,) (:meth:`.member_loads.MemberLoads.surfaces`)."""
        return self.hydro.surfaces(elevation_m, elevation_rate_m_s, lead_s)

    def water_points(self, state, surface_z_m=0.0) -> np.ndarray:
        """(N, 3) earth-frame water points for the surface at z = surface_z_m (m; a number, or the
        elevations (N,) at the points)."""
        return self.hydro.water_points(state[POSITION], rotation_matrix(state[EULER]), self.surfaces(surface_z_m))

    def water_points_ahead(self, state, surface_z_m, surface_rate_m_s, step_s: float, lead_steps: int) -> np.ndarray:
        """(N, 3) water points for a master that evaluates the waves at them ``lead_steps`` steps
        of ``step_s`` (s) after the surface elevation ``surface_z_m`` (m, rate ``surface_rate_m_s``,
        m/s; numbers, or (N,) at the points) was computed and (lead_steps - 1) steps after this state:
        laid for the surface eta + lead h d(eta)/dt on the hull moved on its velocity and Euler-angle
        rates by (lead - 1) h (first order; lead = 1: the hull as it is)."""
        points = np.empty((self.n_points, 3))
        self.water_points_ahead_into(state, surface_z_m, surface_rate_m_s, step_s, lead_steps, points)
        return points

    def water_points_ahead_into(self, state, surface_z_m, surface_rate_m_s, step_s: float, lead_steps: int,
                                points_out: np.ndarray) -> None:
        """:meth:`water_points_ahead` written into ``points_out`` (N, 3), any memory layout
        (:func:`.hull_kernels.lay_points`)."""
        y = np.asarray(state, dtype=float)
        ahead = (lead_steps - 1) * step_s
        surfaces = self.surfaces(surface_z_m) + lead_steps * step_s * self.surfaces(surface_rate_m_s)
        status, member = kernels.lay_points(y, self._body, *self._members, float(ahead), surfaces, points_out)
        if status != kernels.OK:
            if ahead > 0.0:                     # the moved hull, as laid, to name the numbers
                y = y.copy()
                y[POSITION] += ahead * y[VELOCITY]
                y[EULER] += ahead * euler_rates(y[EULER], y[OMEGA])
            self._raise_state_error(status, member, y, surfaces)

    def wetted_length_m(self, state, surface_z_m=0.0) -> float:
        """Wetted length (m) along the axis of the first member that crosses the surface z = surface_z_m
        (a number, or the elevations (N,) at the points)."""
        return self.outputs(state, surface_z_m).wetted_length_m

    def outputs(self, state, surface_z_m=0.0) -> HullOutputs:
        """Everything the hull reports in the state (12,), the water points laid for the surface at
        z = surface_z_m (m; a number, or the elevations (N,)); see :class:`HullOutputs`."""
        fairleads, motions = np.empty((self.n_fairleads, 6)), np.empty(12)
        points = np.empty((self.n_points, 3))
        length = self.outputs_into(state, self.surfaces(surface_z_m), fairleads, motions, points)
        return HullOutputs(fairleads[:, :3], fairleads[:, 3:], motions[:6], motions[6:], length, points)

    def outputs_into(self, state, surfaces_m, fairleads_out: np.ndarray, motions_out: np.ndarray,
                     points_out: np.ndarray) -> float:
        """:meth:`outputs` written into arrays of any memory layout (e.g. views of an FMU's values), for
        the surfaces (M,) over the members (:meth:`surfaces`): fairleads_out (k, 6) positions (m) then
        velocities (m/s), motions_out (12,) offsets then rates, points_out (N, 3); returns the wetted
        length (m). Nothing is written if the state is out of the model's range (HullStateError).
        Positions x + R b_j, velocities v + omega_e x (R b_j); :func:`.hull_kernels.hull_outputs`."""
        y = np.asarray(state, dtype=float)
        surfaces = np.asarray(surfaces_m, dtype=float)
        status, member, length = kernels.hull_outputs(y, self._body, *self._members, surfaces, fairleads_out,
                                                      motions_out, points_out)
        if status != kernels.OK:
            self._raise_state_error(status, member, y, surfaces)
        return length

    # -- dynamics --------------------------------------------------------------------------------------
    def check_inputs(self, water: WaterKinematics, fairlead_forces_N) -> np.ndarray:
        """Validate held inputs (shapes, finite); return the fairlead forces as a (k, 3) array."""
        arrays = self._shaped_inputs(water, fairlead_forces_N)
        if not kernels.inputs_finite(*arrays):
            self._name_non_finite(arrays)
        return arrays[0]

    def _held(self, duration_s, water: WaterKinematics | None, fairlead_forces_N) -> tuple:
        """(duration s, the held inputs of :meth:`_shaped_inputs`, the number of equal RK4 steps of at most
        ``max_step_s``) of an advance's arguments (defaults: still water, no forces); InputError for a
        duration that is not > 0 s."""
        duration_s = float(duration_s)
        if not (math.isfinite(duration_s) and duration_s > 0.0):
            raise InputError("duration_s", duration_s, "must be > 0 s", "s")
        water = self._still if water is None else water
        forces = self._no_forces if fairlead_forces_N is None else fairlead_forces_N
        n = max(1, int(math.ceil(duration_s / self.max_step_s - 1e-9)))
        return duration_s, self._shaped_inputs(water, forces), n

    def _shaped_inputs(self, water: WaterKinematics, fairlead_forces_N) -> tuple:
        """The held inputs as float arrays (forces, velocity, acceleration, pressure, elevation,
        elevation rate or an empty array), their shapes checked: InputError naming the first misshapen
        field. Finiteness is the caller's (:func:`.hull_kernels.inputs_finite`, :meth:`_name_non_finite`)."""
        rate = water.elevation_rate_m_s
        try:
            arrays = (np.asarray(fairlead_forces_N, dtype=float), np.asarray(water.velocity_m_s, dtype=float),
                      np.asarray(water.acceleration_m_s2, dtype=float),
                      np.asarray(water.dynamic_pressure_Pa, dtype=float), np.asarray(water.elevation_m, dtype=float),
                      _NO_RATE if rate is None else np.asarray(rate, dtype=float))
        except (TypeError, ValueError):
            arrays = None
        if arrays is not None and ((arrays[0].shape, arrays[1].shape, arrays[2].shape, arrays[3].shape,
                                    arrays[4].shape) == self._shapes[:5]
                                   and (rate is None or arrays[5].shape == self._shapes[5])):
            return arrays
        return self._shaped_inputs_in_turn(water, fairlead_forces_N)    # raises, naming the field

    def _shaped_inputs_in_turn(self, water: WaterKinematics, fairlead_forces_N) -> tuple:
        """:meth:`_shaped_inputs` one field after the other (the path that names a misshapen field)."""
        forces = np.asarray(fairlead_forces_N, dtype=float)
        if forces.shape != self._shapes[0]:
            raise InputError("fairlead_forces_N", forces.shape, f"must have shape {self._shapes[0]}")
        arrays = [forces]
        rate = water.elevation_rate_m_s
        values = (water.velocity_m_s, water.acceleration_m_s2, water.dynamic_pressure_Pa, water.elevation_m)
        for k, value in enumerate(values if rate is None else values + (rate,), 1):
            if np.shape(value) != self._shapes[k]:
                raise InputError(_FIELDS[k][0], np.shape(value), f"must have shape {self._shapes[k]}")
            arrays.append(np.asarray(value, dtype=float))
        if rate is None:
            arrays.append(_NO_RATE)
        return tuple(arrays)

    def _shaped_rates(self, water_rates: WaterRates) -> tuple:
        """The :class:`WaterRates` as float arrays, each empty or of its input's shape (InputError naming
        the rate otherwise)."""
        rates = water_rates
        if not (isinstance(rates[0], np.ndarray) and isinstance(rates[1], np.ndarray) and isinstance(rates[2], np.ndarray)
                and rates[0].dtype == rates[1].dtype == rates[2].dtype == np.float64):
            rates = tuple(np.asarray(r, dtype=float) for r in rates)
        shapes = (self._shapes[1], self._shapes[2], self._shapes[3])
        for name, rate, shape in zip(WaterRates._fields, rates, shapes):
            if rate.size and rate.shape != shape:
                raise InputError(f"water_rates.{name}", rate.shape, f"must have shape {shape} (or be empty: held)")
        return rates

    @staticmethod
    def _name_non_finite(arrays: tuple) -> None:
        """Raise the InputError naming the first non-finite element of the held inputs (the slow path)."""
        for (name, unit), value in zip(_FIELDS, arrays):
            check_finite(name, value, unit)

    def _raise_state_error(self, status: int, member: int, state, surfaces) -> None:
        """The HullStateError of a state the kernels refused (their status names no numbers)."""
        y = np.asarray(state, dtype=float)
        self.hydro.raise_state_error(status, member, y[POSITION], rotation_matrix(y[EULER]), surfaces, -self.depth_m)

    def _water_arrays(self, water: WaterKinematics) -> tuple:
        return (np.ascontiguousarray(water.velocity_m_s, dtype=float),
                np.ascontiguousarray(water.acceleration_m_s2, dtype=float),
                np.ascontiguousarray(water.dynamic_pressure_Pa, dtype=float))

    def derivative(self, state, water: WaterKinematics | None = None, fairlead_forces_N=None,
                   wind_velocity_m_s=None) -> np.ndarray:
        """dy/dt (12,) of the state (12,) for water kinematics, fairlead forces (k, 3), N, and the wind
        (n_w, 3), m/s, at the wind points, earth frame (defaults: still water, no forces, still air)."""
        water = self._still if water is None else water
        forces = self._no_forces if fairlead_forces_N is None else fairlead_forces_N
        forces = self.check_inputs(water, forces)
        wind = self.wind_input(wind_velocity_m_s)
        check_finite("wind_velocity_m_s", wind, "m/s")
        y = np.asarray(state, dtype=float)
        dy = np.empty(STATE_SIZE)
        surfaces = self.surfaces(water.elevation_m)
        held_force, held_c = kernels.held_forces(self._body, np.ascontiguousarray(forces))
        status, member = kernels.state_derivative(y, self._body, *self._members, *self._water_arrays(water), surfaces,
                                                  held_force, held_c, self._wind, wind, kernels.NO_COUPLING, dy)
        if status != kernels.OK:
            self._raise_state_error(status, member, y, surfaces)
        return dy

    def loads(self, state, water: WaterKinematics | None = None) -> HydroLoads:
        """The water loads (:class:`.member_loads.HydroLoads`) in the state (12,) (default still water)."""
        water = self.still_water() if water is None else water
        state = np.asarray(state, dtype=float)
        rotation = rotation_matrix(state[EULER])
        return self.hydro.loads(state[POSITION], rotation, state[VELOCITY], rotation @ state[OMEGA],
                                *self._water_arrays(water), self.surfaces(water.elevation_m))

    def advance(self, state, duration_s: float, water: WaterKinematics | None = None,
                fairlead_forces_N=None, water_rates: WaterRates | None = None, wind_velocity_m_s=None,
                fairlead_stiffness_N_m=None) -> np.ndarray:
        """The state (12,) after duration_s (s, > 0) with the inputs held, the water on its tangent where
        rates are given (the elevation's in ``water``, the others in ``water_rates``), the wind (n_w, 3)
        m/s at the wind points held (default still air): RK4 in ceil(duration / max_step) equal steps.
        ``fairlead_stiffness_N_m`` (k, 3, 3), N/m: the lines' interface Jacobians dF_j/dx_j; given, each
        stage takes F_j + K_j (x_j - x_j0) at its fairlead position x_j, x_j0 that at the start
        (docs/coupling.md); None: the forces held. Raises InputError for bad inputs, HullStateError if
        the hull leaves the model's range."""
        duration_s, arrays, n = self._held(duration_s, water, fairlead_forces_N)
        stiffness = self.stiffness_input(fairlead_stiffness_N_m)
        wind = self.wind_input(wind_velocity_m_s)
        # one compiled call: finiteness of the inputs, the held values, RK4, finiteness of the result
        rates = _NO_RATES if water_rates is None else self._shaped_rates(water_rates)
        status, member, y = kernels.advance_held(np.asarray(state, dtype=float), duration_s, n, self._body,
                                                 *self._members, *arrays, *rates, self._wind, wind, stiffness)
        if status != kernels.OK:
            if status == kernels.BAD_INPUT:
                self._name_non_finite(arrays)
                check_finite("fairlead_stiffness_N_m", stiffness, "N/m")
                for name, unit, value in zip(WaterRates._fields, ("m/s2", "m/s3", "Pa/s"), rates):
                    check_finite(f"water_rates.{name}", value, unit)
                check_finite("wind_velocity_m_s", wind, "m/s")
            if status == kernels.NON_FINITE:
                raise HullStateError("the hull state became non-finite")
            self._raise_state_error(status, member, y, self.surfaces(arrays[4]))
        return y

    def stiffness_input(self, fairlead_stiffness_N_m=None) -> np.ndarray:
        """The fairlead stiffnesses as a C-contiguous (k, 3, 3) float array, N/m (None: (0, 3, 3), the
        forces held); InputError for another shape (finiteness: the caller's)."""
        if fairlead_stiffness_N_m is None:
            return _NO_STIFFNESS
        stiffness = np.ascontiguousarray(fairlead_stiffness_N_m, dtype=float)
        if stiffness.shape != (self.n_fairleads, 3, 3):
            raise InputError("fairlead_stiffness_N_m", list(stiffness.shape),
                             f"must have shape [{self.n_fairleads}, 3, 3]", "N/m")
        return stiffness

    # -- wind ------------------------------------------------------------------------------------------
    def wind_input(self, wind_velocity_m_s=None) -> np.ndarray:
        """The wind at the wind points as a C-contiguous (n_w, 3) float array (None: still air); InputError
        for another shape (finiteness: the caller's)."""
        if wind_velocity_m_s is None:
            return self._still_air
        wind = np.ascontiguousarray(wind_velocity_m_s, dtype=float)
        if wind.shape != self._still_air.shape:
            raise InputError("wind_velocity_m_s", list(wind.shape), f"must have shape {list(self._still_air.shape)}",
                             "m/s")
        return wind

    def wind_points(self, state) -> np.ndarray:
        """(n_w, 3) the wind points in the state, earth frame, m: the windage areas' centres, then the
        rotor's hub (:func:`.wind_loads.wind_points`)."""
        y = np.asarray(state, dtype=float)
        return wind_points(self.hull.wind_areas, self.hull.rotor, self._cg_rest, y[POSITION], rotation_matrix(y[EULER]))

    def wind_loads(self, state, wind_velocity_m_s=None) -> tuple[np.ndarray, np.ndarray]:
        """(force (3,) N, moment (3,) N m about the CG), earth frame, of the wind (n_w, 3) m/s at the wind
        points on the hull in the state (:mod:`.wind_loads`; zero without wind points)."""
        wind = self.wind_input(wind_velocity_m_s)
        check_finite("wind_velocity_m_s", wind, "m/s")
        y = np.asarray(state, dtype=float)
        force, moment = np.zeros(3), np.zeros(3)
        if self.n_wind_points:
            rot = rotation_matrix(y[EULER])
            add_wind_loads(self._wind, rot, y[VELOCITY].copy(), rot @ y[OMEGA], wind, force, moment)
        return force, moment
