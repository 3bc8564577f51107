"""The potential-flow hull: a rigid body under linear potential flow (Cummins' equation) and strip drag.

About the CG (q: the CG's offsets and Euler angles, u = (v, omega_e), :mod:`.rigid_body`), with the
coefficients of :class:`.potential_flow.PotentialCoefficients` moved from their reference point P to
the CG by T = [[I, -[r]x], [0, I]], r = P - CG at rest (xi_P = T q, f_CG = T^T f_P)::

    (M + A_inf) u' = W + rho g V0 ez (at P) + M0 - C q - c z + F_exc + F_drift + F_drag + F_moor
                     + F_steady + F_wind - K_add q - B_add q' - omega_e x (I_e omega_e)
    z' = a z + b u                 (radiation memory: c z ~ int K(t - tau) u(tau) dtau)

* A_inf, C = T^T A_inf,P T, T^T C_P T; C_P the buoyancy and waterplane restoring about P (WAMIT's .hst,
  no gravity term). The weight W at the CG and the buoyancy rho g V0 at P, whose lever arm about the CG
  turns with the body, give the rest of the restoring (-m g z_G in roll and pitch), as in HydroDyn.
  M0: the buoyancy's moment about P at rest when the centre of buoyancy is not below P.
* (a, b, c): the state-space fit of the radiation kernel (:mod:`.radiation`), b and c moved to the CG.
* F_exc = Re sum_i X(omega_i, beta_i) zeta_i(t), F_drift = Re[sum_i D_i zeta_i(t) conj(sum_j zeta_j(t))]
  (Newman's approximation of the difference-frequency QTF, T_ij = (T_ii + T_jj) / 2), zeta_i the wave
  components' complex elevations at P (Waves.fmu's component outputs), each turning as e^{i omega_i t}
  within a step; X and D interpolated at the components (:func:`.potential_flow.wave_coefficients`).
* F_drag: Morison drag on the members' wetted strips and faces (:func:`.potential_kernels.drag_loads`).
* F_wind: the body's windage areas and rotor (:mod:`.wind_loads`), the wind held over a step, at each
  Runge-Kutta stage's pose and velocity (as for a members hull).

Linear potential flow is about the mean position: X, C and the radiation act on the offsets from rest,
the excitation is that of the waves at P at rest. :class:`PotentialHullModel` keeps
:class:`.hull_model.HullModel`'s interface (states, outputs, water points of the drag members), its
state (12 + n_s,) the rigid body's followed by the radiation states.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite

from . import hull_kernels
from . import potential_kernels as kernels
from .hull_model import AIR_DENSITY_KG_M3, HullModel, WaterKinematics
from .member_loads import HullStateError, HydroLoads
from .members import MembersHull
from .potential_flow import PotentialCoefficients, wave_coefficients
from .rigid_body import STATE_SIZE, rotation_matrix, skew

_NO_WAVES, _NO_TABLE = np.zeros(0), np.zeros((0, 6))     # no wave components

__all__ = ["PotentialHull", "PotentialHullModel", "WavePhasors", "member_hydrostatics", "potential_arrays",
           "potential_hull_from_arrays", "transfer_matrix"]


class WavePhasors(NamedTuple):
    """The wave components at the reference point (Waves.fmu's component outputs), all (n,):
    omega_rad_s (0: an unused output), heading_rad, and the complex elevation zeta = real_m + i imag_m
    (m, e^{+i omega t}) at the time the step starts."""

    omega_rad_s: np.ndarray
    heading_rad: np.ndarray
    real_m: np.ndarray
    imag_m: np.ndarray


@dataclass(frozen=True)
class PotentialHull:
    """A rigid body of linear potential flow.

    body : MembersHull, the mass (mass, CG, inertia), fairleads, added matrices and steady load; its
        members are the drag members (their Cd and CdEnd are used; Ca, CaEnd and their hydrostatics are not).
    coefficients : PotentialCoefficients (about their reference point).
    radiation : the radiation state space about the reference point (a (n_s, n_s), b (n_s, 6), c (6, n_s):
        :class:`.radiation.RadiationStateSpace`).
    hydrostatic_stiffness : (6, 6) about the reference point (N/m .. N m/rad), no gravity term.
    displaced_volume_m3 : V0 at rest, m3.
    buoyancy_centre_m : (3,) the centre of buoyancy at rest, earth frame, m (its x, y give M0).
    """

    body: MembersHull
    coefficients: PotentialCoefficients
    radiation: object
    hydrostatic_stiffness: np.ndarray
    displaced_volume_m3: float
    buoyancy_centre_m: np.ndarray

    def __post_init__(self):
        if not isinstance(self.body, MembersHull):
            raise InputError("body", type(self.body).__name__, "must be a MembersHull")
        if not isinstance(self.coefficients, PotentialCoefficients):
            raise InputError("coefficients", type(self.coefficients).__name__, "must be PotentialCoefficients")
        stiffness = np.asarray(check_finite("hydrostatic_stiffness", np.asarray(self.hydrostatic_stiffness, float)),
                               dtype=float)
        if stiffness.shape != (6, 6):
            raise InputError("hydrostatic_stiffness", stiffness.shape, "must have shape (6, 6)")
        object.__setattr__(self, "hydrostatic_stiffness", stiffness)
        volume = float(self.displaced_volume_m3)
        if not (math.isfinite(volume) and volume > 0.0):
            raise InputError("displaced_volume_m3", volume, "must be > 0", "m3")
        object.__setattr__(self, "displaced_volume_m3", volume)
        centre = np.asarray(check_finite("buoyancy_centre_m", np.asarray(self.buoyancy_centre_m, float), "m"), float)
        if centre.shape != (3,):
            raise InputError("buoyancy_centre_m", centre.shape, "must have shape (3,)")
        object.__setattr__(self, "buoyancy_centre_m", centre)
        a, b, c = (np.asarray(getattr(self.radiation, name), dtype=float) for name in "abc")
        n = a.shape[0]
        if a.shape != (n, n) or b.shape != (n, 6) or c.shape != (6, n):
            raise InputError("radiation", f"a {a.shape}, b {b.shape}, c {c.shape}",
                             "must be a (n, n), b (n, 6), c (6, n)")

    # the body's numbers, for what takes a hull (outputs, water points, equilibrium)
    @property
    def mass_kg(self) -> float:
        return self.body.mass_kg

    @property
    def cg_m(self) -> np.ndarray:
        return self.body.cg_m

    @property
    def n_points(self) -> int:
        return self.body.n_points


def transfer_matrix(arm_m) -> np.ndarray:
    """T (6, 6) with xi_P = T q: motions of the point P at ``arm_m`` = P - CG (3,), m, from the CG's."""
    t = np.eye(6)
    t[:3, 3:] = -skew(np.asarray(arm_m, dtype=float))
    return t


class PotentialHullModel(HullModel):
    """:class:`PotentialHull` in water of density rho, gravity g, depth h (SI; module docstring).

    Parameters as :class:`.hull_model.HullModel`'s; ``max_step_s`` the largest RK4 step, s;
    ``air_density_kg_m3`` for the body's wind loads.
    """

    def __init__(self, hull: PotentialHull, rho_kg_m3, g_m_s2, depth_m, max_step_s=0.1,
                 air_density_kg_m3=AIR_DENSITY_KG_M3):
        if not isinstance(hull, PotentialHull):
            raise InputError("hull", type(hull).__name__, "must be a PotentialHull")
        super().__init__(hull.body, rho_kg_m3, g_m_s2, depth_m, max_step_s=max_step_s,
                         air_density_kg_m3=air_density_kg_m3)
        self.potential = hull
        c = hull.coefficients
        arm = c.reference_point_m - hull.body.cg_m               # P - CG at rest, earth = body frame at rest
        t = transfer_matrix(arm)
        self._t = t
        # coefficients computed with another rho, g: scaled as their dimensional forms (rho; rho g)
        self._scale_rho = self.rho_kg_m3 / c.rho_kg_m3
        self._scale_rho_g = self.rho_kg_m3 * self.g_m_s2 / (c.rho_kg_m3 * c.g_m_s2)
        self.added_mass_inf = self._scale_rho * (t.T @ c.added_mass_inf @ t)
        self.stiffness = self._scale_rho_g * (t.T @ hull.hydrostatic_stiffness @ t)
        self.buoyancy_N = self.rho_kg_m3 * self.g_m_s2 * hull.displaced_volume_m3
        moment0 = np.cross(hull.buoyancy_centre_m - c.reference_point_m, [0.0, 0.0, self.buoyancy_N])
        self._pot = np.concatenate([[self.buoyancy_N], arm, self.stiffness.ravel(), self.added_mass_inf.ravel(),
                                    moment0])
        rad = hull.radiation
        a = np.ascontiguousarray(rad.a, dtype=float)
        band = np.zeros((a.shape[0], 2), dtype=np.int64)       # each row's nonzero columns [lo, hi)
        for row in range(a.shape[0]):
            nonzero = np.flatnonzero(a[row])
            if nonzero.size:
                band[row] = nonzero[0], nonzero[-1] + 1
        self._rad = (a, band, np.ascontiguousarray(np.asarray(rad.b) @ t),
                     np.ascontiguousarray(self._scale_rho * (t.T @ np.asarray(rad.c))))
        self.n_radiation_states = self._rad[0].shape[0]
        self._cache_key = None
        self._wave = (_NO_TABLE, _NO_TABLE, _NO_TABLE)
        self._omega = _NO_WAVES

    # -- states ------------------------------------------------------------------------------------
    def state_from_motions(self, offsets=(0.0,) * 6, rates=(0.0,) * 6) -> np.ndarray:
        """State (12 + n_s,): the rigid body's (:meth:`.hull_model.HullModel.state_from_motions`), the
        radiation states 0 (no memory of earlier motion)."""
        return np.concatenate([super().state_from_motions(offsets, rates), np.zeros(self.n_radiation_states)])

    # -- coefficients --------------------------------------------------------------------------------
    def added_mass_at(self, omega_rad_s: float) -> np.ndarray:
        """A(omega) (6, 6) about the CG, linear in omega on the coefficients' grid (the end values beyond)."""
        c = self.potential.coefficients
        a = np.array([[np.interp(omega_rad_s, c.omega_rad_s, c.added_mass[:, i, j]) for j in range(6)]
                      for i in range(6)])
        return self._scale_rho * (self._t.T @ a @ self._t)

    def damping_at(self, omega_rad_s: float) -> np.ndarray:
        """B(omega) (6, 6) about the CG, linear in omega on the coefficients' grid (the end values beyond)."""
        c = self.potential.coefficients
        b = np.array([[np.interp(omega_rad_s, c.omega_rad_s, c.damping[:, i, j]) for j in range(6)]
                      for i in range(6)])
        return self._scale_rho * (self._t.T @ b @ self._t)

    def restoring(self) -> np.ndarray:
        """The body's linear restoring about the CG (6, 6): T^T C_P T, the buoyancy's lever arm F0 (z_P - z_G)
        in roll and pitch, and the added stiffness (no mooring)."""
        lever = np.zeros((6, 6))
        lever[3, 3] = lever[4, 4] = self.buoyancy_N * self._pot[kernels.P_ARM + 2]
        return self.stiffness + lever + self.hull.added_stiffness

    def response(self, omega_rad_s: float, heading_rad: float = 0.0, stiffness=None) -> np.ndarray:
        """The frequency-domain response (6,) complex of the CG's motions (m, rad) per metre of wave
        amplitude at the reference point, e^{+i omega t}: [-omega^2 (M + A(omega)) + i omega (B(omega) +
        B_add) + C] xi = X(omega, beta), C = :meth:`restoring` plus ``stiffness`` (6, 6; e.g. a mooring's).
        No drag (linear); the check of the time-domain model against potential-flow RAOs."""
        omega = float(omega_rad_s)
        mass = np.zeros((6, 6))
        mass[:3, :3] = self.hull.mass_kg * np.eye(3)
        mass[3:, 3:] = self.hull.inertia_kg_m2
        restoring = self.restoring() + (0.0 if stiffness is None else np.asarray(stiffness, dtype=float))
        x, _ = wave_coefficients(self.potential.coefficients, [omega], [heading_rad])
        force = self._scale_rho_g * (x[0] @ self._t)
        impedance = (-omega ** 2 * (mass + self.added_mass_at(omega))
                     + 1j * omega * (self.damping_at(omega) + self.hull.added_damping) + restoring)
        return np.linalg.solve(impedance, force)

    def wave_tables(self, waves: WavePhasors) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(X re (n, 6), X im (n, 6), D (n, 6)) about the CG at the components' frequencies and headings,
        kept while they stay the same (they are fixed in a run)."""
        omega = np.asarray(waves.omega_rad_s, dtype=float)
        heading = np.asarray(waves.heading_rad, dtype=float)
        key = (omega.tobytes(), heading.tobytes())
        if key != self._cache_key:
            check_finite("component_omega", omega, "rad/s")
            check_finite("component_heading", heading, "rad")
            if np.any(omega < 0.0):
                i = int(np.argmax(omega < 0.0))
                raise InputError(f"component_omega[{i + 1}]", float(omega[i]), "must be >= 0 rad/s", "rad/s", (i,))
            x, d = wave_coefficients(self.potential.coefficients, omega, heading)
            self._omega = np.ascontiguousarray(omega)
            x, d = self._scale_rho_g * (x @ self._t), self._scale_rho_g * (d @ self._t)   # f_CG = T^T f_P
            self._wave = (np.ascontiguousarray(x.real), np.ascontiguousarray(x.imag), np.ascontiguousarray(d))
            self._cache_key = key
        return self._wave

    def wave_loads(self, waves: WavePhasors, tau_s: float = 0.0) -> np.ndarray:
        """F_exc + F_drift (6,) about the CG (N, N m), tau_s (s) after the time of the phasors."""
        x_re, x_im, drift = self.wave_tables(waves)
        zeta = (np.asarray(waves.real_m, dtype=float) + 1j * np.asarray(waves.imag_m, dtype=float)) * np.exp(
            1j * np.asarray(waves.omega_rad_s, dtype=float) * float(tau_s))
        out = np.empty(6)
        kernels.wave_loads(np.ascontiguousarray(zeta.real), np.ascontiguousarray(zeta.imag), x_re, x_im, drift, out)
        return out

    # -- loads at rest (equilibrium, periods) --------------------------------------------------------
    def loads(self, state, water: WaterKinematics | None = None) -> HydroLoads:
        """The water loads (:class:`.member_loads.HydroLoads`) in the state at rest in still water or a
        current: buoyancy at P, -C q and the drag members' drag; the added mass A_inf (about the CG)."""
        water = self.still_water() if water is None else water
        y = np.asarray(state, dtype=float)
        if y.shape[0] == STATE_SIZE:
            y = np.concatenate([y, np.zeros(self.n_radiation_states)])
        force, moment = self._static_force(y, water)
        return HydroLoads(force, moment, self.added_mass_inf.copy(), self.outputs(y[:STATE_SIZE]).wetted_length_m)

    def _static_force(self, y, water):
        """(force (3,), moment (3,)) of the potential-flow hydrostatics and the drag at the pose y."""
        rot = rotation_matrix(y[6:9])
        arm = rot @ self._pot[kernels.P_ARM:kernels.P_ARM + 3]
        lift = np.array([0.0, 0.0, self.buoyancy_N])
        q = np.concatenate([y[:3] - self.hull.cg_m, y[6:9]])
        linear = -self.stiffness @ q - self._rad[3] @ y[STATE_SIZE:]
        force, moment = lift + linear[:3], np.cross(arm, lift) + self._pot[kernels.P_MOMENT:] + linear[3:]
        drag_f, drag_m = np.zeros(3), np.zeros(3)
        w = rot @ y[9:12]
        status, member = kernels.drag_loads(self.hydro.hydro, *self._members[1:],
                                            np.ascontiguousarray(water.velocity_m_s, dtype=float),
                                            self.surfaces(water.elevation_m), y[:3].copy(), rot, y[3:6].copy(), w,
                                            drag_f, drag_m)
        if status != kernels.OK:
            self._raise_state_error(status, member, y, self.surfaces(water.elevation_m))
        return force + drag_f, moment + drag_m

    # -- dynamics --------------------------------------------------------------------------------------
    def advance(self, state, duration_s: float, water: WaterKinematics | None = None, fairlead_forces_N=None,
                water_rates=None, waves: WavePhasors | None = None, wind_velocity_m_s=None,
                fairlead_stiffness_N_m=None) -> np.ndarray:
        """The state (12 + n_s,) after duration_s (s, > 0): RK4 in ceil(duration / max_step) equal steps,
        the fairlead forces (k, 3) N held (with the interface Jacobians ``fairlead_stiffness_N_m``
        (k, 3, 3) N/m, as :meth:`.hull_model.HullModel.advance`), the drag members' water on its tangent
        (velocity by the acceleration input, the surface by the elevation rate), the wave components
        ``waves`` turning at their frequencies (None: no waves), the wind (n_w, 3) m/s at the wind points
        held (None: still air). InputError for bad inputs, HullStateError out of range."""
        duration_s, arrays, n = self._held(duration_s, water, fairlead_forces_N)
        stiffness = self.stiffness_input(fairlead_stiffness_N_m)
        wind = self.wind_input(wind_velocity_m_s)
        y = np.asarray(state, dtype=float)
        if y.shape != (STATE_SIZE + self.n_radiation_states,):
            raise InputError("state", y.shape, f"must have shape ({STATE_SIZE + self.n_radiation_states},)")
        if waves is None:
            re = im = _NO_WAVES
            x_re = x_im = drift = _NO_TABLE
        else:
            re, im = waves.real_m, waves.imag_m
            x_re, x_im, drift = self.wave_tables(waves)
        # one compiled call: the inputs' finiteness, the held values, the surfaces, RK4, the result's finiteness
        status, member, out = kernels.advance_held(
            y, duration_s, n, self._body, self._pot, *self._rad, *self._members, *arrays,
            self._omega, re, im, x_re, x_im, drift, self._wind, wind, stiffness)
        if status != kernels.OK:
            if status == kernels.BAD_INPUT:
                self._name_non_finite(arrays)
                check_finite("fairlead_stiffness_N_m", stiffness, "N/m")
                check_finite("component_re", np.asarray(re, dtype=float), "m")
                check_finite("component_im", np.asarray(im, dtype=float), "m")
                check_finite("wind_velocity_m_s", wind, "m/s")
            if status == kernels.NON_FINITE:
                raise HullStateError("the hull state became non-finite")
            self._raise_state_error(status, member, out, self.surfaces(arrays[4]))
        return out

    def derivative(self, state, water: WaterKinematics | None = None, fairlead_forces_N=None,
                   waves: WavePhasors | None = None, wind_velocity_m_s=None) -> np.ndarray:
        """dy/dt (12 + n_s,) of the state for held inputs (defaults: still water, no forces, no waves,
        still air)."""
        water = self._still if water is None else water
        forces = self.check_inputs(water, self._no_forces if fairlead_forces_N is None else fairlead_forces_N)
        wind = self.wind_input(wind_velocity_m_s)
        check_finite("wind_velocity_m_s", wind, "m/s")
        y = np.asarray(state, dtype=float)
        if waves is None:
            re = im = np.zeros(0)
            x_re = x_im = drift = np.zeros((0, 6))
        else:
            re, im = (np.ascontiguousarray(v, dtype=float) for v in (waves.real_m, waves.imag_m))
            x_re, x_im, drift = self.wave_tables(waves)
        held_force, held_c = hull_kernels.held_forces(self._body, np.ascontiguousarray(forces, dtype=float))
        dy = np.empty(y.shape[0])
        surface = self.surfaces(water.elevation_m)
        loads = np.zeros(6)
        kernels.wave_loads(re, im, x_re, x_im, drift, loads)
        status, member = kernels.potential_derivative(
            y, self._body, self._pot, *self._rad, *self._members, np.ascontiguousarray(water.velocity_m_s, dtype=float),
            surface, loads, held_force, held_c, self._wind, wind, hull_kernels.NO_COUPLING, dy)
        if status != kernels.OK:
            self._raise_state_error(status, member, y, surface)
        return dy


#: the arrays of a potential-flow part (:func:`potential_arrays`): name -> PotentialCoefficients field
_COEFFICIENT_ARRAYS = ("omega_rad_s", "added_mass", "damping", "added_mass_inf", "headings_rad", "excitation",
                       "reference_point_m", "hydrostatic_stiffness", "added_mass_zero", "mean_drift")


class _StateSpace(NamedTuple):
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray


def potential_arrays(hull: PotentialHull) -> dict:
    """The potential-flow part of ``hull`` (all but its body) as named numpy arrays, for an .npz file
    (Hull.fmu's resources): the coefficients, the radiation state space, the stiffness, V0 and the CB."""
    c = hull.coefficients
    out = {name: np.asarray(getattr(c, name)) for name in _COEFFICIENT_ARRAYS if getattr(c, name) is not None}
    out.update(rho_kg_m3=np.array(c.rho_kg_m3), g_m_s2=np.array(c.g_m_s2), source=np.array(c.source),
               radiation_a=np.asarray(hull.radiation.a, dtype=float),
               radiation_b=np.asarray(hull.radiation.b, dtype=float),
               radiation_c=np.asarray(hull.radiation.c, dtype=float), stiffness=hull.hydrostatic_stiffness,
               displaced_volume_m3=np.array(hull.displaced_volume_m3), buoyancy_centre_m=hull.buoyancy_centre_m)
    if c.displaced_volume_m3 is not None:
        out["coefficients_volume_m3"] = np.array(c.displaced_volume_m3)
    return out


def potential_hull_from_arrays(arrays, body: MembersHull, displaced_volume_m3: float | None = None) -> PotentialHull:
    """The :class:`PotentialHull` of ``body`` and the arrays of :func:`potential_arrays` (a dict, or an
    opened .npz); V0 ``displaced_volume_m3`` (m3) if given, else the arrays'."""
    fields = {name: np.asarray(arrays[name]) for name in _COEFFICIENT_ARRAYS if name in arrays}
    volume = arrays.get("coefficients_volume_m3") if hasattr(arrays, "get") else None
    coefficients = PotentialCoefficients(
        **fields, rho_kg_m3=float(arrays["rho_kg_m3"]), g_m_s2=float(arrays["g_m_s2"]), source=str(arrays["source"]),
        displaced_volume_m3=None if volume is None else float(volume))
    radiation = _StateSpace(*(np.asarray(arrays[f"radiation_{k}"], dtype=float) for k in "abc"))
    volume = float(arrays["displaced_volume_m3"]) if displaced_volume_m3 is None else displaced_volume_m3
    return PotentialHull(body, coefficients, radiation, np.asarray(arrays["stiffness"], dtype=float), volume,
                         np.asarray(arrays["buoyancy_centre_m"], dtype=float))


#: finite-difference steps of :func:`member_hydrostatics`: m for the translations, rad for the rotations
_STEPS = (0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3)


def member_hydrostatics(body: MembersHull, rho_kg_m3: float, g_m_s2: float, reference_point_m):
    """(C (6, 6), V0 m3, centre of buoyancy (x, y) m) of the members' displaced geometry at rest in still
    water, about the reference point P (3,) m: C = -d f / d xi by central differences (0.1 m, 1 mrad)
    of the buoyancy force and its moment about P (moving with the body) under the motions xi of P;
    WAMIT's .hst convention (no gravity term). For a hull whose BEM run gave no hydrostatics."""
    from .member_loads import MemberLoads

    loads = MemberLoads(body, rho_kg_m3, g_m_s2)
    ref = np.asarray(reference_point_m, dtype=float)
    arm = body.cg_m - ref                                     # CG - P at rest
    n = body.n_points
    still = (np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n))

    def f(xi):
        rot = rotation_matrix(xi[3:])
        p = ref + xi[:3]
        cg = p + rot @ arm
        hydro = loads.loads(cg, rot, np.zeros(3), np.zeros(3), *still, 0.0)
        return np.concatenate([hydro.force_N, hydro.moment_Nm + np.cross(cg - p, hydro.force_N)])

    f0 = f(np.zeros(6))
    stiffness = np.zeros((6, 6))
    for j, step in enumerate(_STEPS):
        dxi = np.zeros(6)
        dxi[j] = step
        stiffness[:, j] = -(f(dxi) - f(-dxi)) / (2.0 * step)
    buoyancy = f0[2]
    if not buoyancy > 0.0:
        raise InputError("members", f"buoyancy {buoyancy:.4g} N", "must be > 0 at rest (some member under water)")
    centre = ref[:2] + np.array([-f0[4], f0[3]]) / buoyancy
    return stiffness, buoyancy / (rho_kg_m3 * g_m_s2), centre
