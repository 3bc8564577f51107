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
force first order in the step). Still water is all-zero water kinematics.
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

__all__ = ["HullModel", "HullOutputs", "WaterKinematics"]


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
        y = np.asarray(state, dtype=float)
        ahead = (lead_steps - 1) * step_s
        if ahead > 0.0:
            y = y.copy()
            y[POSITION] += ahead * y[VELOCITY]
            y[EULER] += ahead * euler_rates(y[EULER], y[OMEGA])
        return self.water_points(y, surface_z_m + lead_steps * step_s * surface_rate_m_s)

    def wetted_length_m(self, state, surface_z_m: float = 0.0) -> float:
        """Wetted length along the axis from the keel to the surface z = surface_z_m, m."""
        return self.hydro.wetted_length(state[POSITION], rotation_matrix(state[EULER]), float(surface_z_m))

    def outputs(self, state, surface_z_m: float = 0.0) -> HullOutputs:
        """Everything the hull reports in the state (12,), the water points laid for the surface at
        z = surface_z_m (m); see :class:`HullOutputs`."""
        x0, x1, x2, v0, v1, v2, phi, theta, psi, p, q, r = np.asarray(state, dtype=float).tolist()
        entries = rotation_entries(phi, theta, psi)
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = entries
        wx, wy, wz = r00 * p + r01 * q + r02 * r, r10 * p + r11 * q + r12 * r, r20 * p + r21 * q + r22 * r
        # positions x + R b and velocities v + omega_e x (R b), both from b @ (stacked matrix)
        transform = np.array([[r00, r10, r20, wy * r20 - wz * r10, wz * r00 - wx * r20, wx * r10 - wy * r00],
                              [r01, r11, r21, wy * r21 - wz * r11, wz * r01 - wx * r21, wx * r11 - wy * r01],
                              [r02, r12, r22, wy * r22 - wz * r12, wz * r02 - wx * r22, wx * r12 - wy * r02]])
        fairleads = self._fairleads_body @ transform + [x0, x1, x2, v0, v1, v2]
        cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
        c = q * sf + r * cf
        motions = np.array([x0 - self._cg_rest[0], x1 - self._cg_rest[1], x2 - self._cg_rest[2], phi, theta, psi,
                            v0, v1, v2, p + c * math.tan(theta), q * cf - r * sf, c / ct])
        surface_z = float(surface_z_m)
        length = self.hydro.checked_length(r22, x2 + self.spar.keel_body_z_m * r22, surface_z)
        return HullOutputs(fairleads[:, :3], fairleads[:, 3:], motions[:6], motions[6:], length,
                           self.hydro.points_along_axis([x0, x1, x2], [r02, r12, r22], length))

    # -- dynamics --------------------------------------------------------------------------------------
    def check_inputs(self, water: WaterKinematics, fairlead_forces_N) -> np.ndarray:
        """Validate held inputs (shapes, finite); return the fairlead forces as a (k, 3) array."""
        forces = np.asarray(fairlead_forces_N, dtype=float)
        if forces.shape != (self.n_fairleads, 3):
            raise InputError("fairlead_forces_N", forces.shape, f"must have shape ({self.n_fairleads}, 3)")
        n = self.n_points
        arrays = (("fairlead_forces_N", forces, (self.n_fairleads, 3), "N"),
                  ("water_velocity_m_s", water.velocity_m_s, (n, 3), "m/s"),
                  ("water_acceleration_m_s2", water.acceleration_m_s2, (n, 3), "m/s2"),
                  ("water_dynamic_pressure_Pa", water.dynamic_pressure_Pa, (n,), "Pa"),
                  ("water_elevation_m", water.elevation_m, (n,), "m"))
        if water.elevation_rate_m_s is not None:
            arrays += (("water_elevation_rate_m_s", water.elevation_rate_m_s, (n,), "m/s"),)
        total = 0.0
        for name, value, shape, _ in arrays:
            if np.shape(value) != shape:
                raise InputError(name, np.shape(value), f"must have shape {shape}")
            total += np.add.reduce(value, axis=None)
        if not math.isfinite(total):           # slow path only when something is not finite: name it
            for name, value, _, unit in arrays:
                check_finite(name, np.asarray(value, dtype=float), unit)
        return forces

    def _held(self, water: WaterKinematics, forces: np.ndarray) -> tuple:
        """The arguments of :func:`.hull_kernels.state_derivative` after the state, for inputs held at
        these values: the water (:meth:`.morison_strips.MorisonHull.hold`), mass, inertia, seabed, the
        sum of the fairlead forces plus the weight (N) and C = sum_j b_j F_j^T (N m)."""
        held = self.hydro.hold(water.velocity_m_s[1:], water.acceleration_m_s2[1:], water.velocity_m_s[0],
                               water.acceleration_m_s2[0], water.dynamic_pressure_Pa[0], water.elevation_m[-1])
        total = forces.sum(axis=0) + self._weight
        return (self.hydro.kernel_parameters, self.hydro._unit, *held, self._mass, self._inertia_body,
                -self.depth_m, total, self._fairleads_body.T @ forces)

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
        water = self.still_water() if water is None else water
        forces = np.zeros((self.n_fairleads, 3)) if fairlead_forces_N is None else fairlead_forces_N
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
                fairlead_forces_N=None) -> np.ndarray:
        """The state (12,) after duration_s (s, > 0) with the inputs held: RK4 in ceil(duration / max_step)
        equal steps. Raises InputError for bad inputs, HullStateError if the hull leaves the model's range."""
        duration_s = float(duration_s)
        if not (math.isfinite(duration_s) and duration_s > 0.0):
            raise InputError("duration_s", duration_s, "must be > 0 s", "s")
        water = self.still_water() if water is None else water
        forces = np.zeros((self.n_fairleads, 3)) if fairlead_forces_N is None else fairlead_forces_N
        forces = self.check_inputs(water, forces)
        n = max(1, int(math.ceil(duration_s / self.max_step_s - 1e-9)))   # equal steps of at most max_step_s
        rate = 0.0 if water.elevation_rate_m_s is None else float(water.elevation_rate_m_s[-1])
        status, y = kernels.advance_rk4(np.asarray(state, dtype=float), duration_s, n, rate,
                                        *self._held(water, forces))
        if status != kernels.OK:
            self._raise_state_error(y, float(water.elevation_m[-1]))
        if not np.all(np.isfinite(y)):
            raise HullStateError("the hull state became non-finite")
        return y
