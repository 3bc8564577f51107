"""The spar as a 6-DOF rigid body under gravity, water loads and fairlead forces.

:class:`HullModel` gives the state derivative dy/dt (12,) of :mod:`.rigid_body` for held inputs and
advances the state with fourth-order Runge-Kutta (equal steps of at most ``max_step_s``, 0.1 s in
the reference case); both are evaluated by the compiled kernels of :mod:`.hull_kernels`. Loads, earth frame, about the CG:

* gravity -m g ez at the CG;
* water loads of :class:`.morison_strips.MorisonHull` (hydrostatics of the displaced geometry,
  Froude-Krylov, Morison inertia and drag on the strips, keel pressure, heave drag and added mass),
  their added-mass matrix solved on the left-hand side;
* fairlead forces F_j (inputs, earth frame) at the body-fixed fairleads: moment (R b_j) x F_j
  with the current lever arm R b_j.

Inputs are held over :meth:`HullModel.advance`: the fairlead forces, and the water kinematics of
each strip by strip index, the strips being re-laid over the wetted length at every Runge-Kutta
stage. The surface elevation at the hull, eta, is that of the top strip's water point (its (x, y)
is within L tan(alpha) / (2n) of the axis' crossing of the surface: 0.2 m for 39 strips at 5 deg);
given its rate d(eta)/dt, the surface moves on its tangent eta + t d(eta)/dt over the step, so the
wetted length follows it (held still, it lags half a step behind the sea, which shows as a mean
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
from .morison_strips import HullStateError, HydroLoads, MorisonHull
from .rigid_body import (EULER, OMEGA, POSITION, STATE_SIZE, VELOCITY, euler_rate_matrix, euler_rates,
                         rotation_entries, rotation_matrix)
from .spar import Spar

__all__ = ["HullModel", "HullOutputs", "WaterKinematics", "WaterRates", "tangent_rates"]

#: the held inputs as check_inputs names them, with their units
_FIELDS = (("fairlead_forces_N", "N"), ("water_velocity_m_s", "m/s"), ("water_acceleration_m_s2", "m/s2"),
           ("water_dynamic_pressure_Pa", "Pa"), ("water_elevation_m", "m"), ("water_elevation_rate_m_s", "m/s"))
_NO_RATE = np.zeros(0)      # elevation rate not given: the surface held still over the step


class WaterRates(NamedTuple):
    """Time derivatives of the held water inputs at the n + 1 water points, for moving them on their
    tangent within a step: velocity_m_s2 (n + 1, 3) d(u)/dt, acceleration_m_s3 (n + 1, 3) d(a)/dt,
    dynamic_pressure_Pa_s (n + 1,) d(p)/dt (earth frame). An empty array: that input held still."""

    velocity_m_s2: np.ndarray
    acceleration_m_s3: np.ndarray
    dynamic_pressure_Pa_s: np.ndarray


_NO_RATES = (np.zeros((0, 3)), np.zeros((0, 3)), _NO_RATE)  # no water rates: the water held still


def tangent_rates(water: WaterKinematics, previous: tuple | None, step_s: float,
                  out: WaterRates | None = None) -> WaterRates:
    """The rates that move the held water on its tangent within the next step (co-simulation, the
    water sampled once per step of ``step_s``, s): d(u)/dt is the acceleration input (the waves' local
    acceleration, exact); d(a)/dt and d(p)/dt the backward differences from ``previous`` = (acceleration
    (n + 1, 3), pressure (n + 1,)), the inputs one step before (None, or step_s = 0: held still).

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


class WaterKinematics(NamedTuple):
    """Water at the hull's n + 1 water points (point 0 the keel centre, 1..n the strip centres, keel up).

    velocity_m_s : (n + 1, 3) water velocity (waves plus current), earth frame, m/s.
    acceleration_m_s2 : (n + 1, 3) local water acceleration, earth frame, m/s2.
    dynamic_pressure_Pa : (n + 1,) linear dynamic wave pressure, Pa.
    elevation_m : (n + 1,) surface elevation above still water at each point's (x, y), m.
    elevation_rate_m_s : (n + 1,) its time derivative, m/s, or None (a surface held still over a step).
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
    wetted_length_m : float, along the axis from the keel to the surface.
    water_points_m : (n + 1, 3) keel centre and strip centres (where the water kinematics are needed).
    """

    fairlead_positions_m: np.ndarray
    fairlead_velocities_m_s: np.ndarray
    offsets: np.ndarray
    rates: np.ndarray
    wetted_length_m: float
    water_points_m: np.ndarray


class HullModel:
    """A spar in water of density rho, gravity g, depth h, with n Morison strips (SI units).

    Parameters
    ----------
    spar : Spar, the hull (its design draft must be < depth_m).
    rho_kg_m3 : float, water density, > 0.
    g_m_s2 : float, acceleration of gravity, > 0.
    depth_m : float, water depth (seabed at z = -depth_m), > 0.
    n_strips : int, number of Morison strips over the wetted length, >= 1.
    max_step_s : float, largest Runge-Kutta step, s, > 0.
    """

    def __init__(self, spar: Spar, rho_kg_m3, g_m_s2, depth_m, n_strips: int, max_step_s=0.1):
        if not isinstance(spar, Spar):
            raise InputError("spar", type(spar).__name__, "must be a Spar")
        self.rho_kg_m3 = float(check_positive("rho_kg_m3", rho_kg_m3, "kg/m3"))
        self.g_m_s2 = float(check_positive("g_m_s2", g_m_s2, "m/s2"))
        self.depth_m = float(check_positive("depth_m", depth_m, "m"))
        self.n_strips = check_integer("n_strips", n_strips, low=1)
        self.max_step_s = float(check_positive("max_step_s", max_step_s, "s"))
        if spar.draft_m >= self.depth_m:
            raise InputError("draft_m", spar.draft_m, f"must be < the water depth {self.depth_m:.6g} m (keel above "
                             "the seabed)", "m")
        self.spar = spar
        self.hydro = MorisonHull(spar, self.rho_kg_m3, self.g_m_s2, self.n_strips)
        self._mass = spar.mass_kg
        self._inertia_body = spar.inertia_body_kg_m2                      # (3,) principal, body frame
        self._fairleads_body = np.array(spar.fairleads_body_m)           # (k, 3)
        self._weight = np.array([0.0, 0.0, -spar.mass_kg * self.g_m_s2])
        self._cg_rest = np.array([0.0, 0.0, spar.cg_z_m])
        #: every constant of the per-step kernels in one vector (layout: :mod:`.hull_kernels`, ``B_*``)
        self._body = np.concatenate([self.hydro.kernel_parameters, [self._mass], self._inertia_body, [-self.depth_m],
                                     self._weight, self._cg_rest, self.hydro._unit, self._fairleads_body.ravel()])
        n, k = self.n_points, self.n_fairleads
        self._shapes = ((k, 3), (n, 3), (n, 3), (n,), (n,), (n,))      # held inputs, in the order of _FIELDS
        self._still = self.still_water()                                # defaults of advance (never written)
        self._no_forces = np.zeros((k, 3))

    # -- sizes and states --------------------------------------------------------------------------
    @property
    def n_points(self) -> int:
        """Number of water points, n_strips + 1 (keel centre and strip centres)."""
        return self.n_strips + 1

    @property
    def n_fairleads(self) -> int:
        return self._fairleads_body.shape[0]

    def still_water(self) -> WaterKinematics:
        """All-zero water kinematics at the n + 1 water points (still water, surface at z = 0)."""
        n = self.n_points
        return WaterKinematics(np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n))

    def state_from_motions(self, offsets=(0.0,) * 6, rates=(0.0,) * 6) -> np.ndarray:
        """State (12,) from the motions: offsets (surge, sway, heave m, roll, pitch, yaw rad) of the CG
        from its rest position at the design draft, and their time derivatives (m/s, rad/s)."""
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
        """State (12,) at rest at the design draft (not in equilibrium unless weight + mooring = buoyancy)."""
        return self.state_from_motions()

    def motions(self, state) -> tuple[np.ndarray, np.ndarray]:
        """Offsets (6,) (surge, sway, heave m, roll, pitch, yaw rad) from the rest position, and their rates (6,)."""
        offsets = np.concatenate([state[POSITION] - self._cg_rest, state[EULER]])
        rates = np.concatenate([state[VELOCITY], euler_rates(state[EULER], state[OMEGA])])
        return offsets, rates

    # -- points and outputs ------------------------------------------------------------------------
    def water_points(self, state, surface_z_m: float = 0.0) -> np.ndarray:
        """(n + 1, 3) earth-frame water points (keel centre, strip centres) for the surface at z = surface_z_m."""
        return self.hydro.water_points(state[POSITION], rotation_matrix(state[EULER]), float(surface_z_m))

    def water_points_ahead(self, state, surface_z_m: float, surface_rate_m_s: float, step_s: float,
                           lead_steps: int) -> np.ndarray:
        """(n + 1, 3) water points for a master that evaluates the waves at them ``lead_steps`` steps
        of ``step_s`` (s) after the surface elevation ``surface_z_m`` (m, rate ``surface_rate_m_s``,
        m/s) was computed and (lead_steps - 1) steps after this state: laid for the surface
        eta + lead h d(eta)/dt on the hull moved on its velocity and Euler-angle rates by
        (lead - 1) h (first order; lead = 1: the hull as it is)."""
        points = np.empty((self.n_points, 3))
        self.water_points_ahead_into(state, surface_z_m, surface_rate_m_s, step_s, lead_steps, points)
        return points

    def water_points_ahead_into(self, state, surface_z_m: float, surface_rate_m_s: float, step_s: float,
                                lead_steps: int, points_out: np.ndarray) -> None:
        """:meth:`water_points_ahead` written into ``points_out`` (n + 1, 3), any memory layout
        (:func:`.hull_kernels.lay_points`)."""
        y = np.asarray(state, dtype=float)
        ahead = (lead_steps - 1) * step_s
        surface_z = float(surface_z_m + lead_steps * step_s * surface_rate_m_s)
        if kernels.lay_points(y, self._body, float(ahead), surface_z, points_out) != kernels.OK:
            if ahead > 0.0:                     # the moved hull, as laid, to name the numbers
                y = y.copy()
                y[POSITION] += ahead * y[VELOCITY]
                y[EULER] += ahead * euler_rates(y[EULER], y[OMEGA])
            self.water_points(y, surface_z)     # raises HullStateError
            raise HullStateError("the hull left the model's range")  # pragma: no cover - the above raises

    def wetted_length_m(self, state, surface_z_m: float = 0.0) -> float:
        """Wetted length along the axis from the keel to the surface z = surface_z_m, m."""
        return self.hydro.wetted_length(state[POSITION], rotation_matrix(state[EULER]), float(surface_z_m))

    def outputs(self, state, surface_z_m: float = 0.0) -> HullOutputs:
        """Everything the hull reports in the state (12,), the water points laid for the surface at
        z = surface_z_m (m); see :class:`HullOutputs`."""
        fairleads, motions = np.empty((self.n_fairleads, 6)), np.empty(12)
        points = np.empty((self.n_points, 3))
        length = self.outputs_into(state, surface_z_m, fairleads, motions, points)
        return HullOutputs(fairleads[:, :3], fairleads[:, 3:], motions[:6], motions[6:], length, points)

    def outputs_into(self, state, surface_z_m: float, fairleads_out: np.ndarray, motions_out: np.ndarray,
                     points_out: np.ndarray) -> float:
        """:meth:`outputs` written into arrays of any memory layout (e.g. views of an FMU's values):
        fairleads_out (k, 6) positions (m) then velocities (m/s), motions_out (12,) offsets then rates,
        points_out (n + 1, 3); returns the wetted length (m). Nothing is written if the state is out
        of the model's range (HullStateError). Positions x + R b_j, velocities v + omega_e x (R b_j);
        :func:`.hull_kernels.hull_outputs`."""
        y = np.asarray(state, dtype=float)
        surface_z = float(surface_z_m)
        status, length = kernels.hull_outputs(y, self._body, surface_z, fairleads_out, motions_out, points_out)
        if status != kernels.OK:                # raises HullStateError: tilted or out of the water
            r22 = rotation_entries(float(y[6]), float(y[7]), float(y[8]))[8]
            self.hydro.checked_length(r22, float(y[2]) + self.spar.keel_body_z_m * r22, surface_z)
            raise HullStateError("the hull left the model's range")  # pragma: no cover - the above raises
        return length

    # -- dynamics --------------------------------------------------------------------------------------
    def check_inputs(self, water: WaterKinematics, fairlead_forces_N) -> np.ndarray:
        """Validate held inputs (shapes, finite); return the fairlead forces as a (k, 3) array."""
        arrays = self._shaped_inputs(water, fairlead_forces_N)
        if not kernels.inputs_finite(*arrays):
            self._name_non_finite(arrays)
        return arrays[0]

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

    def _held(self, water: WaterKinematics, forces: np.ndarray) -> tuple:
        """The arguments of :func:`.hull_kernels.state_derivative` after the state, for inputs held at
        these values (:func:`.hull_kernels.hold_inputs`), with the keel pressure, the surface at the
        hull, mass, inertia and seabed."""
        strip_u, a_sum, a_unit_sum, keel_u, keel_a, total, c = kernels.hold_inputs(
            self._body, forces, np.asarray(water.velocity_m_s, dtype=float), np.asarray(water.acceleration_m_s2,
                                                                                        dtype=float))
        return (self.hydro.kernel_parameters, self.hydro._unit, strip_u, a_sum, a_unit_sum, keel_u, keel_a,
                float(water.dynamic_pressure_Pa[0]), float(water.elevation_m[-1]), self._mass, self._inertia_body,
                -self.depth_m, total, c)

    def _raise_state_error(self, state, surface_z: float) -> None:
        """The HullStateError of a state the kernels refused (their status names no numbers)."""
        x2, phi, theta, psi = float(state[2]), float(state[6]), float(state[7]), float(state[8])
        r22 = rotation_entries(phi, theta, psi)[8]
        keel_z = x2 + self.spar.keel_body_z_m * r22
        if keel_z <= -self.depth_m:
            raise HullStateError(f"keel at z = {keel_z:.6g} m is on or below the seabed z = {-self.depth_m:.6g} m")
        self.hydro.checked_length(r22, keel_z, surface_z)  # raises: tilted or out of the water
        raise HullStateError("the hull left the model's range")  # pragma: no cover - statuses are the above

    def derivative(self, state, water: WaterKinematics | None = None, fairlead_forces_N=None) -> np.ndarray:
        """dy/dt (12,) of the state (12,) for water kinematics and fairlead forces (k, 3), N, earth frame
        (defaults: still water, no forces)."""
        water = self._still if water is None else water
        forces = self._no_forces if fairlead_forces_N is None else fairlead_forces_N
        forces = self.check_inputs(water, forces)
        y = np.asarray(state, dtype=float)
        dy = np.empty(STATE_SIZE)
        if kernels.state_derivative(y, *self._held(water, forces), dy) != kernels.OK:
            self._raise_state_error(y, float(water.elevation_m[-1]))
        return dy

    def loads(self, state, water: WaterKinematics | None = None) -> HydroLoads:
        """The water loads (:class:`.morison_strips.HydroLoads`) in the state (12,) (default still water)."""
        water = self.still_water() if water is None else water
        state = np.asarray(state, dtype=float)
        rotation = rotation_matrix(state[EULER])
        return self.hydro.loads(state[POSITION], rotation, state[VELOCITY], rotation @ state[OMEGA],
                                water.velocity_m_s[1:], water.acceleration_m_s2[1:], water.velocity_m_s[0],
                                water.acceleration_m_s2[0], float(water.dynamic_pressure_Pa[0]),
                                float(water.elevation_m[-1]))

    def advance(self, state, duration_s: float, water: WaterKinematics | None = None,
                fairlead_forces_N=None, water_rates: WaterRates | None = None) -> np.ndarray:
        """The state (12,) after duration_s (s, > 0) with the inputs held, the water on its tangent where
        rates are given (the elevation's in ``water``, the others in ``water_rates``): RK4 in
        ceil(duration / max_step) equal steps. Raises InputError for bad inputs, HullStateError if the
        hull leaves the model's range."""
        duration_s = float(duration_s)
        if not (math.isfinite(duration_s) and duration_s > 0.0):
            raise InputError("duration_s", duration_s, "must be > 0 s", "s")
        water = self._still if water is None else water
        forces = self._no_forces if fairlead_forces_N is None else fairlead_forces_N
        arrays = self._shaped_inputs(water, forces)
        n = max(1, int(math.ceil(duration_s / self.max_step_s - 1e-9)))   # equal steps of at most max_step_s
        # one compiled call: finiteness of the inputs, the held values of _held, RK4, finiteness of the result
        rates = _NO_RATES if water_rates is None else self._shaped_rates(water_rates)
        status, y = kernels.advance_held(np.asarray(state, dtype=float), duration_s, n, self._body, *arrays, *rates)
        if status != kernels.OK:
            if status == kernels.BAD_INPUT:
                self._name_non_finite(arrays)
                for name, unit, value in zip(WaterRates._fields, ("m/s2", "m/s3", "Pa/s"), rates):
                    check_finite(f"water_rates.{name}", value, unit)
            if status == kernels.NON_FINITE:
                raise HullStateError("the hull state became non-finite")
            self._raise_state_error(y, float(water.elevation_m[-1]))
        return y
