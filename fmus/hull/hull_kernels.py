"""Compiled (numba) cores of the hull: the Newton-Euler solve, dy/dt, RK4 and the outputs.

The equations are those of :mod:`.rigid_body` (Newton-Euler with the added mass on the left) and
:mod:`.hull_model` (loads on the body, state derivative); the water loads are
:mod:`.member_kernels`'. This module only evaluates them, on floats and small arrays, for speed
(a 0.1 s hull step makes 4 Runge-Kutta stages, each a full load evaluation).

numba cannot format exception messages, so the kernels return a status instead of raising:
those of :mod:`.member_kernels` (``OK``, ``TILTED``, ``DRY``, ``ON_SEABED``, ``FACE_CUT``) and,
from the packed entry points, ``BAD_INPUT`` (a held input is not finite) and ``NON_FINITE`` (the
advanced state is not); the Python callers raise :class:`.member_loads.HullStateError` or the
InputError with the numbers.

Packed constants. numba's dispatch costs about 0.4 us per argument of a call from Python, so the
body's constants travel as one vector ``body`` (``HullModel._body``): ``B_MASS`` (kg),
``B_INERTIA`` (9,) the inertia tensor about the CG in the body frame, row-major (kg m2),
``B_SEABED`` seabed z (m), ``B_WEIGHT`` (3,) -m g ez (N), ``B_CG_REST`` (3,) the CG at rest (m),
``B_STIFFNESS`` and ``B_DAMPING`` (36,) each, the additional matrices K and B row-major,
``B_STEADY_FORCE`` (3,) a steady force, earth frame (N), ``B_STEADY_ARM`` (3,) its body-fixed
point from the CG (m), then the body-fixed fairleads b_j (k, 3) row-major (m) from ``B_FAIRLEADS``; k follows from the shapes of
the inputs. The members' constants are the arrays ``hydro, mf, mi, st`` of :mod:`.member_kernels`.

Wind. ``wind`` the packed windage constants (:func:`.wind_loads.pack_wind`), ``wind_velocity`` (n, 3) the
wind at the wind points, held over the step like the fairlead forces; the loads are evaluated at each
stage's pose and velocity. With no wind points (``wind_velocity`` of shape (0, 3)) that code is skipped.

Interface Jacobians (docs/coupling.md). ``coupling`` (k, 12): per fairlead j its position at the start
of the step x_j0 (3,), earth frame (m), then the line's stiffness K_j = dF_j/dx_j (3, 3) row-major
(N/m); each stage then takes the fairlead force F_j + K_j (x_j - x_j0) at the stage's fairlead position
x_j = x + R b_j, instead of the held F_j (Sadjina et al. 2017's first-order interface model). Of shape
(0, 12): the held forces alone (the explicit coupling), that code skipped.
"""
from __future__ import annotations

import math

import numpy as np

from moorcosim.fmus.common.kernel_cache import njit

from .member_kernels import (
    DRY,
    FACE_CUT,
    I_SURF,
    OK,
    ON_SEABED,
    TILTED,
    lay_member_points,
    lowest_station_z,
    mat3,
    matvec3,
    water_loads,
)
from .wind_loads import add_wind_loads

__all__ = ["OK", "TILTED", "DRY", "ON_SEABED", "FACE_CUT", "BAD_INPUT", "NON_FINITE", "rotation_entries",
           "accelerations", "state_derivative", "advance_rk4", "advance_held", "inputs_finite", "hull_outputs",
           "lay_points", "member_surfaces", "add_fairlead_jacobians", "coupling_starts", "NO_COUPLING"]

BAD_INPUT, NON_FINITE = 4, 5
B_MASS, B_INERTIA, B_SEABED, B_WEIGHT, B_CG_REST, B_STIFFNESS, B_DAMPING = 0, 1, 10, 11, 14, 17, 53
B_STEADY_FORCE, B_STEADY_ARM, B_FAIRLEADS = 89, 92, 95
#: ``coupling`` of the explicit scheme: no interface Jacobians (module docstring)
NO_COUPLING = np.zeros((0, 12))


@njit(cache=True)
def rotation_entries(phi, theta, psi):
    """The 9 entries of R = Rz(psi) Ry(theta) Rx(phi), row-major, for Euler angles in rad."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return (cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
            sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
            -st, ct * sf, ct * cf)


@njit(cache=True)
def _rotation(phi, theta, psi):
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(phi, theta, psi)
    return np.array([[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]])


@njit(cache=True)
def accelerations(mass, inertia_earth, added, force, moment, wx, wy, wz):
    """[dv/dt, alpha] (6,) from the Newton-Euler equations of :mod:`.rigid_body`: (M + A) a =
    [F, M - omega_e x (I_e omega_e)]; mass kg, inertia_earth (3, 3) kg m2, added (6, 6), force (3,) N,
    moment (3,) N m, omega_e (rad/s). LAPACK's LU with partial pivoting (numpy.linalg.solve)."""
    lhs = added.copy()
    for r in range(3):
        lhs[r, r] += mass
        for c in range(3):
            lhs[r + 3, c + 3] += inertia_earth[r, c]
    hx = inertia_earth[0, 0] * wx + inertia_earth[0, 1] * wy + inertia_earth[0, 2] * wz
    hy = inertia_earth[1, 0] * wx + inertia_earth[1, 1] * wy + inertia_earth[1, 2] * wz
    hz = inertia_earth[2, 0] * wx + inertia_earth[2, 1] * wy + inertia_earth[2, 2] * wz
    rhs = np.array([force[0], force[1], force[2], moment[0] - (wy * hz - wz * hy), moment[1] - (wz * hx - wx * hz),
                    moment[2] - (wx * hy - wy * hx)])
    return np.linalg.solve(lhs, rhs)


@njit(cache=True)
def _euler_rates(phi, theta, p, q, r):
    """dTheta/dt = B^-1 omega (:mod:`.rigid_body`), rad/s."""
    cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
    c = q * sf + r * cf
    return p + c * math.tan(theta), q * cf - r * sf, c / ct


@njit(cache=True)
def add_fairlead_jacobians(body, y, rot, coupling, force, moment):
    """Adds to force (3,) N and moment (3,) N m about the CG the interface-Jacobian terms of the
    fairlead forces at the state y (12,) with rotation rot (3, 3): dF_j = K_j (x + R b_j - x_j0) at
    each fairlead j, its moment (R b_j) x dF_j (coupling (k, 12): module docstring)."""
    k = coupling.shape[0]
    fairleads = body[B_FAIRLEADS:B_FAIRLEADS + 3 * k].reshape((k, 3))
    for j in range(k):
        arm = matvec3(rot, fairleads[j])
        d0 = y[0] + arm[0] - coupling[j, 0]
        d1 = y[1] + arm[1] - coupling[j, 1]
        d2 = y[2] + arm[2] - coupling[j, 2]
        fx = coupling[j, 3] * d0 + coupling[j, 4] * d1 + coupling[j, 5] * d2
        fy = coupling[j, 6] * d0 + coupling[j, 7] * d1 + coupling[j, 8] * d2
        fz = coupling[j, 9] * d0 + coupling[j, 10] * d1 + coupling[j, 11] * d2
        force[0] += fx
        force[1] += fy
        force[2] += fz
        moment[0] += arm[1] * fz - arm[2] * fy
        moment[1] += arm[2] * fx - arm[0] * fz
        moment[2] += arm[0] * fy - arm[1] * fx


@njit(cache=True)
def coupling_starts(y, body, stiffness):
    """The ``coupling`` (k, 12) of the state y (12,) at the start of a step and the fairlead stiffnesses
    (k, 3, 3) N/m (module docstring); (0, 12) when stiffness is empty (k = 0: the explicit scheme)."""
    k = stiffness.shape[0]
    out = np.empty((k, 12))
    if k == 0:
        return out
    rot = _rotation(y[6], y[7], y[8])
    fairleads = body[B_FAIRLEADS:B_FAIRLEADS + 3 * k].reshape((k, 3))
    for j in range(k):
        arm = matvec3(rot, fairleads[j])
        for c in range(3):
            out[j, c] = y[c] + arm[c]
        for r in range(3):
            for c in range(3):
                out[j, 3 + 3 * r + c] = stiffness[j, r, c]
    return out


@njit(cache=True)
def state_derivative(y, body, hydro, mf, mi, st, velocity, acceleration, pressure, surface, held_force, held_c, wind,
                     wind_velocity, coupling, dy):
    """dy/dt (12,) of the state y (12,) (:mod:`.rigid_body`) into ``dy``; returns (status, member).

    body: packed constants (module docstring); hydro, mf, mi, st: the members (:mod:`.member_kernels`);
    water at the points: velocity, acceleration (N, 3) m/s, m/s2, pressure (N,) Pa; surface (M,) z over
    each member (m); held_force (3,): the sum of the fairlead forces plus the weight (N); held_c (3, 3):
    sum_j b_j F_j^T (body-fixed fairlead b_j, force F_j), so that sum_j (R b_j) x F_j = eps_ikl (R C)_kl;
    wind, wind_velocity: the windage; coupling (k, 12) or (0, 12): the interface Jacobians (module docstring).
    """
    phi, theta, psi, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11]
    rot = _rotation(phi, theta, psi)
    lowest, member = lowest_station_z(mf, mi, st, y[2], rot)
    if lowest <= body[B_SEABED]:
        return ON_SEABED, member
    w = matvec3(rot, y[9:12])
    force, moment, added = np.empty(3), np.empty(3), np.empty((6, 6))
    status, member, _ = water_loads(hydro, mf, mi, st, velocity, acceleration, pressure, surface, y[0:3], rot,
                                    y[3:6], w, force, moment, added)
    if status != OK:
        return status, member
    for k in range(3):
        force[k] += held_force[k]
    # eps_ikl (R C)_kl, and I_e = R I_b R^T
    g = mat3(rot, held_c)
    moment[0] += g[1, 2] - g[2, 1]
    moment[1] += g[2, 0] - g[0, 2]
    moment[2] += g[0, 1] - g[1, 0]
    if coupling.shape[0] > 0:
        add_fairlead_jacobians(body, y, rot, coupling, force, moment)
    if wind_velocity.shape[0] > 0:
        add_wind_loads(wind, rot, y[3:6], w, wind_velocity, force, moment)
    inertia_earth = mat3(mat3(rot, body[B_INERTIA:B_INERTIA + 9].reshape((3, 3))), rot.T.copy())
    # additional linear stiffness and damping on the motions: -K q - B dq/dt
    d_phi, d_theta, d_psi = _euler_rates(phi, theta, p, q, r)
    motions = (y[0] - body[B_CG_REST], y[1] - body[B_CG_REST + 1], y[2] - body[B_CG_REST + 2], phi, theta, psi)
    rates = (y[3], y[4], y[5], d_phi, d_theta, d_psi)
    for i in range(6):
        extra = 0.0
        for j in range(6):
            extra -= body[B_STIFFNESS + 6 * i + j] * motions[j] + body[B_DAMPING + 6 * i + j] * rates[j]
        if i < 3:
            force[i] += extra
        else:
            moment[i - 3] += extra
    acc = accelerations(body[B_MASS], inertia_earth, added, force, moment, w[0], w[1], w[2])
    dy[0], dy[1], dy[2] = y[3], y[4], y[5]
    dy[3], dy[4], dy[5] = acc[0], acc[1], acc[2]
    dy[6], dy[7], dy[8] = d_phi, d_theta, d_psi
    # d omega_body / dt = R^T alpha
    for i in range(3):
        dy[9 + i] = rot[0, i] * acc[3] + rot[1, i] * acc[4] + rot[2, i] * acc[5]
    return OK, -1


@njit(cache=True)
def _move(held, rate, tau, out):
    """out = held + tau rate (1-D arrays of one shape, any strides): a held water input moved on its
    tangent to tau (s)."""
    for i in range(out.shape[0]):
        out[i] = held[i] + tau * rate[i]


@njit(cache=True)
def _move_rows(held, rate, tau, out):
    """As :func:`_move` for (n, 3) arrays of any strides (the FMU's input views are not contiguous)."""
    for i in range(out.shape[0]):
        for j in range(3):
            out[i, j] = held[i, j] + tau * rate[i, j]


@njit(cache=True)
def advance_rk4(y, duration_s, n_steps, body, hydro, mf, mi, st, velocity, acceleration, pressure, surface,
                velocity_rate, acceleration_rate, pressure_rate, surface_rate, held_force, held_c, wind, wind_velocity,
                coupling):
    """The state after duration_s (s) in n_steps classical fourth-order Runge-Kutta steps with the
    forces held (plus their interface-Jacobian terms, ``coupling``) and the water moving on its tangent
    from its values at the start (each input plus tau times its rate, all of the same shapes; rates of 0: held), the wind held. Returns (status, member, state): on a
    failure the status, the member and the stage state where it failed."""
    h = duration_s / n_steps
    k1, k2, k3, k4 = np.empty(12), np.empty(12), np.empty(12), np.empty(12)
    u_t, a_t, p_t, s_t = np.empty_like(velocity), np.empty_like(acceleration), np.empty_like(pressure), \
        np.empty_like(surface)
    y = y.copy()
    for i in range(n_steps):
        for stage in range(4):
            tau = i * h + (0.0 if stage == 0 else h if stage == 3 else 0.5 * h)
            if stage == 0:
                ys = y
            elif stage == 1:
                ys = y + (0.5 * h) * k1
            elif stage == 2:
                ys = y + (0.5 * h) * k2
            else:
                ys = y + h * k3
            k = k1 if stage == 0 else k2 if stage == 1 else k3 if stage == 2 else k4
            _move_rows(velocity, velocity_rate, tau, u_t)
            _move_rows(acceleration, acceleration_rate, tau, a_t)
            _move(pressure, pressure_rate, tau, p_t)
            _move(surface, surface_rate, tau, s_t)
            status, member = state_derivative(ys, body, hydro, mf, mi, st, u_t, a_t, p_t, s_t, held_force, held_c, wind,
                                              wind_velocity, coupling, k)
            if status != OK:
                return status, member, ys
        y = y + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
    return OK, -1, y


# -- packed entry points (one call from Python per step; module docstring) ---------------------------
@njit(cache=True)
def _finite(a):
    """True when every element of the array a (any strides) is finite."""
    return bool(np.all(np.isfinite(a)))


@njit(cache=True)
def inputs_finite(forces, velocity, acceleration, pressure, elevation, elevation_rate):
    """True when every held input (as :func:`advance_held` takes them) is finite."""
    return (_finite(forces) and _finite(velocity) and _finite(acceleration) and _finite(pressure)
            and _finite(elevation) and _finite(elevation_rate))


@njit(cache=True)
def member_surfaces(mi, elevation, elevation_rate, lead_s):
    """(M,) the surface z (m) over each member: the elevation at its surface point (``I_SURF``) plus
    lead_s (s) times its rate (none if elevation_rate is empty)."""
    out = np.empty(mi.shape[0])
    for m in range(mi.shape[0]):
        out[m] = elevation[mi[m, I_SURF]]
        if elevation_rate.shape[0] > 0:
            out[m] += lead_s * elevation_rate[mi[m, I_SURF]]
    return out


@njit(cache=True)
def held_forces(body, forces):
    """(sum_j F_j + weight + steady force (3,) N, C = sum_j b_j F_j^T + b_s F_s^T (3, 3) N m) of the
    fairlead forces (k, 3) and the body's steady force F_s at its arm b_s."""
    k = forces.shape[0]
    fairleads = body[B_FAIRLEADS:B_FAIRLEADS + 3 * k].reshape((k, 3))
    held_force, held_c = np.empty(3), np.zeros((3, 3))
    for c in range(3):
        total = 0.0
        for j in range(k):
            total += forces[j, c]
            for r in range(3):
                held_c[r, c] += fairleads[j, r] * forces[j, c]
        steady = body[B_STEADY_FORCE + c]
        for r in range(3):
            held_c[r, c] += body[B_STEADY_ARM + r] * steady
        held_force[c] = total + body[B_WEIGHT + c] + steady
    return held_force, held_c


@njit(cache=True)
def advance_held(y, duration_s, n_steps, body, hydro, mf, mi, st, forces, velocity, acceleration, pressure, elevation,
                 elevation_rate, velocity_rate, acceleration_rate, pressure_rate, wind, wind_velocity, stiffness):
    """:func:`advance_rk4` from the raw held inputs; returns (status, member, state).

    forces (k, 3) N on the fairleads; velocity, acceleration (N, 3) m/s, m/s2, pressure (N,) Pa and
    elevation (N,) m at the water points. The rates, each empty for none (the input held still over
    the step): elevation_rate (N,) m/s, velocity_rate (N, 3) m/s2, acceleration_rate (N, 3) m/s3,
    pressure_rate (N,) Pa/s; the wind (module docstring); stiffness (k, 3, 3) N/m the fairleads' interface
    Jacobians dF_j/dx_j, or of shape (0, 3, 3) for none (held forces). Every input is checked finite
    first (else BAD_INPUT), and the result (else NON_FINITE).
    """
    if not (inputs_finite(forces, velocity, acceleration, pressure, elevation, elevation_rate)
            and _finite(velocity_rate) and _finite(acceleration_rate) and _finite(pressure_rate)
            and _finite(wind_velocity) and _finite(stiffness)):
        return BAD_INPUT, -1, y.copy()
    held_force, held_c = held_forces(body, forces)
    surface = member_surfaces(mi, elevation, elevation_rate[:0], 0.0)
    surface_rate = member_surfaces(mi, elevation_rate, elevation_rate[:0], 0.0) if elevation_rate.shape[0] > 0 \
        else np.zeros(mi.shape[0])
    u_rate = velocity_rate if velocity_rate.shape[0] > 0 else np.zeros_like(velocity)
    a_rate = acceleration_rate if acceleration_rate.shape[0] > 0 else np.zeros_like(acceleration)
    p_rate = pressure_rate if pressure_rate.shape[0] > 0 else np.zeros_like(pressure)
    status, member, out = advance_rk4(y, duration_s, n_steps, body, hydro, mf, mi, st, velocity, acceleration,
                                      pressure, surface, u_rate, a_rate, p_rate, surface_rate, held_force, held_c,
                                      wind, wind_velocity, coupling_starts(y, body, stiffness))
    if status == OK and not _finite(out):
        return NON_FINITE, -1, out
    return status, member, out


@njit(cache=True)
def hull_outputs(y, body, hydro, mf, mi, st, surface, fairleads_out, motions_out, points_out):
    """The outputs of the state y (12,) for the surfaces (M,) z over each member (m); returns
    (status, member, wetted length m of the first member that crosses the surface).

    Writes, earth frame: fairleads_out (k, 6) [x + R b_j, v + omega_e x (R b_j)] (m, m/s);
    motions_out (12,) offsets (x - x_rest, Euler angles) and rates (v, dTheta/dt = B^-1 omega,
    :mod:`.rigid_body`); points_out (N, 3) the water points (:func:`.member_kernels.lay_member_points`).
    Nothing is written unless the status is OK.
    """
    phi, theta, psi, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11]
    rot = _rotation(phi, theta, psi)
    status, member, length = lay_member_points(hydro, mf, mi, st, surface, y[0:3], rot, points_out)
    if status != OK:
        return status, member, 0.0
    w = matvec3(rot, y[9:12])
    k = fairleads_out.shape[0]
    fairleads = body[B_FAIRLEADS:B_FAIRLEADS + 3 * k].reshape((k, 3))
    for j in range(k):
        arm = matvec3(rot, fairleads[j])
        for c in range(3):
            fairleads_out[j, c] = y[c] + arm[c]
        fairleads_out[j, 3] = y[3] + w[1] * arm[2] - w[2] * arm[1]
        fairleads_out[j, 4] = y[4] + w[2] * arm[0] - w[0] * arm[2]
        fairleads_out[j, 5] = y[5] + w[0] * arm[1] - w[1] * arm[0]
    for c in range(3):
        motions_out[c] = y[c] - body[B_CG_REST + c]
        motions_out[3 + c] = y[6 + c]
        motions_out[6 + c] = y[3 + c]
    motions_out[9], motions_out[10], motions_out[11] = _euler_rates(phi, theta, p, q, r)
    return OK, -1, length


@njit(cache=True)
def lay_points(y, body, hydro, mf, mi, st, ahead_s, surface, points_out):
    """points_out (N, 3): the water points for the surfaces (M,) z (m) on the hull moved on its
    velocity and Euler-angle rates by ahead_s (s; not moved unless > 0), first order:
    x + t v, Theta + t B^-1 omega. Returns (status, member) (nothing written unless OK)."""
    x = y[0:3].copy()
    phi, theta, psi = y[6], y[7], y[8]
    if ahead_s > 0.0:
        d_phi, d_theta, d_psi = _euler_rates(phi, theta, y[9], y[10], y[11])
        for c in range(3):
            x[c] += ahead_s * y[3 + c]
        phi, theta, psi = phi + ahead_s * d_phi, theta + ahead_s * d_theta, psi + ahead_s * d_psi
    status, member, _ = lay_member_points(hydro, mf, mi, st, surface, x, _rotation(phi, theta, psi), points_out)
    return status, member
