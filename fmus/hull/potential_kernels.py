"""Compiled (numba) cores of the potential-flow hull: Cummins' equation as a first-order system, RK4.

The equations are those of :mod:`.potential_model`; this module only evaluates them. The state is the
rigid body's (12,) of :mod:`.rigid_body` followed by the radiation states z (n_s,).

Packed constants. ``body`` is :class:`.hull_model.HullModel`'s vector (``B_*`` of :mod:`.hull_kernels`);
``pot`` (79,): ``P_BUOYANCY`` rho g V0 (N), ``P_ARM`` (3,) the reference point from the CG, body
frame (m), ``P_STIFFNESS`` (36,) the linear hydrostatic stiffness about the CG, row-major, ``P_ADDED``
(36,) A_inf about the CG, row-major, ``P_MOMENT`` (3,) the buoyancy's moment at rest about the
reference point, earth frame (N m; 0 when the centre of buoyancy is below it). The radiation state
space (a, b, c) is about the CG: dz/dt = a z + b u, memory force c z, u = (v, omega_e) the CG's
velocity and the earth-frame angular velocity; a is block diagonal, ``rad_band`` (n_s, 2) the columns
[lo, hi) of each row's block.

Waves. The components i = 1..n: ``omega`` (n,) rad/s, their complex elevations at the reference
point at the start of the step (``zeta_re``, ``zeta_im``, m), moved within it as zeta e^{i omega tau};
``x_re``, ``x_im`` (n, 6) the excitation X(omega_i, beta_i) about the CG (N/m, N m/m); ``drift`` (n, 6)
the mean drift D(omega_i, beta_i) about the CG (N/m2, N m/m2), for Newman's approximation.

Drag members. Morison drag only (transverse on the strips, axial on the faces and tapers) on the
wetted part of the members of :mod:`.member_kernels`, with the water velocity at their points moved
on its tangent by the acceleration input; inertia, Froude-Krylov and hydrostatics come from the
potential-flow part instead.

Wind. ``wind``, ``wind_velocity``: the windage of :mod:`.hull_kernels` (held over the step, evaluated at
each stage's pose and velocity; skipped without wind points).
"""
from __future__ import annotations

import math

import numpy as np

from moorcosim.fmus.common.kernel_cache import njit

from .hull_kernels import (
    B_CG_REST,
    B_DAMPING,
    B_INERTIA,
    B_MASS,
    B_SEABED,
    B_STIFFNESS,
    BAD_INPUT,
    accelerations,
    add_fairlead_jacobians,
    coupling_starts,
    held_forces,
    inputs_finite,
    member_surfaces,
    rotation_entries,
)
from .member_kernels import (
    H_RHO,
    I_NST,
    I_NSTRIP,
    I_PT0,
    I_ST0,
    OK,
    ON_SEABED,
    S_CD,
    S_CDEND,
    S_CF,
    S_D,
    S_DA,
    S_S,
    interpolate,
    lowest_station_z,
    matvec3,
    member_axis,
    taper_between,
    wetted_interval,
)
from .wind_loads import add_wind_loads

__all__ = ["P_BUOYANCY", "P_ARM", "P_STIFFNESS", "P_ADDED", "P_MOMENT", "N_POT", "BAD_INPUT", "NON_FINITE",
           "wave_loads", "drag_loads", "potential_derivative", "advance_potential", "advance_held"]

P_BUOYANCY, P_ARM, P_STIFFNESS, P_ADDED, P_MOMENT, N_POT = 0, 1, 4, 40, 76, 79
NON_FINITE = 5


@njit(cache=True)
def wave_loads(zeta_re, zeta_im, x_re, x_im, drift, out):
    """out (6,) = first-order excitation Re sum_i X_i zeta_i plus Newman's slow drift
    Re[(sum_i D_i zeta_i) conj(sum_j zeta_j)] (N, N m about the CG) of the complex elevations zeta (n,)."""
    for k in range(6):
        out[k] = 0.0
    eta_re = eta_im = 0.0
    b_re, b_im = np.zeros(6), np.zeros(6)
    for i in range(zeta_re.shape[0]):
        zr, zi = zeta_re[i], zeta_im[i]
        eta_re += zr
        eta_im += zi
        for k in range(6):
            out[k] += x_re[i, k] * zr - x_im[i, k] * zi
            b_re[k] += drift[i, k] * zr
            b_im[k] += drift[i, k] * zi
    for k in range(6):
        out[k] += b_re[k] * eta_re + b_im[k] * eta_im


@njit(cache=True)
def _turn(zeta_re, zeta_im, turn_re, turn_im):
    """zeta <- zeta e^{i omega dt} in place, the factors e^{i omega dt} given (turn_re, turn_im)."""
    for i in range(zeta_re.shape[0]):
        zr = zeta_re[i] * turn_re[i] - zeta_im[i] * turn_im[i]
        zeta_im[i] = zeta_re[i] * turn_im[i] + zeta_im[i] * turn_re[i]
        zeta_re[i] = zr


@njit(cache=True)
def drag_loads(hydro, mf, mi, st, velocity, surface, cg, rot, v, w, force, moment):
    """Add the members' Morison drag (module docstring; force N, moment N m about the CG, earth frame)
    into force and moment; returns (status, member). Water velocity (N, 3) at the points, surfaces (M,) z."""
    rho = hydro[H_RHO]
    ae, r = np.empty(6), np.empty(3)
    for m in range(mf.shape[0]):
        n = mi[m, I_NSTRIP]
        if n == 0:
            continue
        member_axis(mf, m, rot, ae)
        ex, ey, ez = ae[3], ae[4], ae[5]
        status, s_lo, s_hi, _ = wetted_interval(hydro, mf, mi, st, m, cg[2] + ae[2], ez, surface[m])
        if status != OK:
            return status, m
        if s_hi <= s_lo:
            continue
        k0, nk, p0 = mi[m, I_ST0], mi[m, I_NST], mi[m, I_PT0]
        for k in range(k0, k0 + nk):            # faces: axial drag
            s = st[k, S_S]
            if st[k, S_DA] == 0.0 or s < s_lo or s > s_hi or st[k, S_CF] == 0.0:
                continue
            _axial_drag(st[k, S_CF], ae, s, v, w, velocity[p0 + k - k0], force, moment, r)
        ds = (s_hi - s_lo) / n
        for j in range(n):                      # strips: transverse drag, and the tapers' axial drag
            s = s_lo + (j + 0.5) * ds
            i = p0 + nk + j
            for c in range(3):
                r[c] = ae[c] + s * ae[3 + c]
            d = interpolate(st, k0, nk, s, S_D)
            cd = interpolate(st, k0, nk, s, S_CD)
            ux = velocity[i, 0] - (v[0] + w[1] * r[2] - w[2] * r[1])
            uy = velocity[i, 1] - (v[1] + w[2] * r[0] - w[0] * r[2])
            uz = velocity[i, 2] - (v[2] + w[0] * r[1] - w[1] * r[0])
            ue = ux * ex + uy * ey + uz * ez
            nx, ny, nz = ux - ue * ex, uy - ue * ey, uz - ue * ez
            q = 0.5 * rho * cd * d * ds * math.sqrt(nx * nx + ny * ny + nz * nz)
            force[0] += q * nx
            force[1] += q * ny
            force[2] += q * nz
            moment[0] += q * (r[1] * nz - r[2] * ny)
            moment[1] += q * (r[2] * nx - r[0] * nz)
            moment[2] += q * (r[0] * ny - r[1] * nx)
            d_area, _ = taper_between(st, k0, nk, s - 0.5 * ds, s + 0.5 * ds)
            if d_area != 0.0:
                cf = 0.5 * rho * interpolate(st, k0, nk, s, S_CDEND) * abs(d_area)
                _axial_drag(cf, ae, s, v, w, velocity[i], force, moment, r)
    return OK, -1


@njit(cache=True)
def _axial_drag(cf, ae, s, v, w, u, force, moment, r):
    """Add the axial drag cf |u_e| u_e e (cf in kg/m) at the arm a + s e (m) from the CG."""
    for c in range(3):
        r[c] = ae[c] + s * ae[3 + c]
    rel = ((u[0] - (v[0] + w[1] * r[2] - w[2] * r[1])) * ae[3] + (u[1] - (v[1] + w[2] * r[0] - w[0] * r[2])) * ae[4]
           + (u[2] - (v[2] + w[0] * r[1] - w[1] * r[0])) * ae[5])
    f = cf * abs(rel) * rel
    force[0] += f * ae[3]
    force[1] += f * ae[4]
    force[2] += f * ae[5]
    moment[0] += f * (r[1] * ae[5] - r[2] * ae[4])
    moment[1] += f * (r[2] * ae[3] - r[0] * ae[5])
    moment[2] += f * (r[0] * ae[4] - r[1] * ae[3])


@njit(cache=True)
def potential_derivative(y, body, pot, rad_a, rad_band, rad_b, rad_c, hydro, mf, mi, st, velocity, surface, waves, held_force,
                         held_c, wind, wind_velocity, coupling, dy):
    """dy/dt (12 + n_s,) of the state y into dy; returns (status, member). ``waves`` (6,): F_exc + F_drift
    about the CG (:func:`wave_loads`), N and N m; coupling (k, 12) or (0, 12): the fairleads' interface
    Jacobians (:mod:`.hull_kernels`).

    (M + A_inf) [dv/dt, alpha] = held (fairleads, weight, steady load) + rho g V0 ez at the reference
    point + drag + wind - C q - c z + F_exc + F_drift - K_add q - B_add dq/dt - gyroscopic; dz/dt = a z + b u.
    """
    phi, theta, psi, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11]
    e = rotation_entries(phi, theta, psi)
    rot = np.array([[e[0], e[1], e[2]], [e[3], e[4], e[5]], [e[6], e[7], e[8]]])
    if mf.shape[0] > 0:
        lowest, member = lowest_station_z(mf, mi, st, y[2], rot)
        if lowest <= body[B_SEABED]:
            return ON_SEABED, member
    w = matvec3(rot, y[9:12])
    force, moment = np.zeros(3), np.zeros(3)
    status, member = drag_loads(hydro, mf, mi, st, velocity, surface, y[0:3], rot, y[3:6], w, force, moment)
    if status != OK:
        return status, member
    # the fairleads' moment eps_ikl (R C)_kl and the held force
    for k in range(3):
        force[k] += held_force[k]
    g = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            g[i, j] = rot[i, 0] * held_c[0, j] + rot[i, 1] * held_c[1, j] + rot[i, 2] * held_c[2, j]
    moment[0] += g[1, 2] - g[2, 1]
    moment[1] += g[2, 0] - g[0, 2]
    moment[2] += g[0, 1] - g[1, 0]
    if coupling.shape[0] > 0:
        add_fairlead_jacobians(body, y, rot, coupling, force, moment)
    if wind_velocity.shape[0] > 0:
        add_wind_loads(wind, rot, y[3:6], w, wind_velocity, force, moment)
    # the buoyancy at rest, at the reference point: its moment about the CG turns with the body
    arm = matvec3(rot, pot[P_ARM:P_ARM + 3])
    buoyancy = pot[P_BUOYANCY]
    force[2] += buoyancy
    moment[0] += arm[1] * buoyancy + pot[P_MOMENT]
    moment[1] -= arm[0] * buoyancy - pot[P_MOMENT + 1]
    moment[2] += pot[P_MOMENT + 2]
    # linear terms: hydrostatics, radiation memory, the added matrices; waves
    c_phi, c_theta = math.cos(phi), math.cos(theta)
    s_phi = math.sin(phi)
    k_rate = q * s_phi + r * c_phi
    rates = (y[3], y[4], y[5], p + k_rate * math.tan(theta), q * c_phi - r * s_phi, k_rate / c_theta)
    motions = (y[0] - body[B_CG_REST], y[1] - body[B_CG_REST + 1], y[2] - body[B_CG_REST + 2], phi, theta, psi)
    u = (y[3], y[4], y[5], w[0], w[1], w[2])
    n_s = rad_a.shape[0]
    for i in range(6):
        extra = waves[i]
        for j in range(6):
            extra -= ((pot[P_STIFFNESS + 6 * i + j] + body[B_STIFFNESS + 6 * i + j]) * motions[j]
                      + body[B_DAMPING + 6 * i + j] * rates[j])
        for s in range(n_s):
            extra -= rad_c[i, s] * y[12 + s]
        if i < 3:
            force[i] += extra
        else:
            moment[i - 3] += extra
    inertia_b = body[B_INERTIA:B_INERTIA + 9].reshape((3, 3))
    inertia_e = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            total = 0.0
            for k in range(3):
                for m in range(3):
                    total += rot[i, k] * inertia_b[k, m] * rot[j, m]
            inertia_e[i, j] = total
    acc = accelerations(body[B_MASS], inertia_e, pot[P_ADDED:P_ADDED + 36].reshape((6, 6)), force, moment,
                        w[0], w[1], w[2])
    dy[0], dy[1], dy[2] = y[3], y[4], y[5]
    dy[3], dy[4], dy[5] = acc[0], acc[1], acc[2]
    dy[6], dy[7], dy[8] = rates[3], rates[4], rates[5]
    for i in range(3):
        dy[9 + i] = rot[0, i] * acc[3] + rot[1, i] * acc[4] + rot[2, i] * acc[5]
    for s in range(n_s):
        total = 0.0
        for k in range(rad_band[s, 0], rad_band[s, 1]):     # a is block diagonal: its row's band only
            total += rad_a[s, k] * y[12 + k]
        for j in range(6):
            total += rad_b[s, j] * u[j]
        dy[12 + s] = total
    return OK, -1


@njit(cache=True)
def advance_potential(y, duration_s, n_steps, body, pot, rad_a, rad_band, rad_b, rad_c, hydro, mf, mi, st, velocity,
                      acceleration, surface, surface_rate, omega, zeta_re, zeta_im, x_re, x_im, drift, held_force,
                      held_c, wind, wind_velocity, coupling):
    """The state after duration_s (s) in n_steps classical RK4 steps, the fairlead forces held (plus their
    interface-Jacobian terms, ``coupling``), the
    water velocity and the surfaces on their tangents (rates: the acceleration input, surface_rate),
    the wave components turning at their frequencies, the wind held. Returns (status, member, state)."""
    h = duration_s / n_steps
    size = y.shape[0]
    k1, k2, k3, k4 = np.empty(size), np.empty(size), np.empty(size), np.empty(size)
    u_t, s_t = np.empty_like(velocity), np.empty_like(surface)
    # the components turned by half steps: their loads at the start, middle and end of each step
    n_c = omega.shape[0]
    turn_re, turn_im = np.empty(n_c), np.empty(n_c)
    for i in range(n_c):
        turn_re[i], turn_im[i] = math.cos(0.5 * h * omega[i]), math.sin(0.5 * h * omega[i])
    z_re, z_im = zeta_re.copy(), zeta_im.copy()
    start, middle, end = np.empty(6), np.empty(6), np.empty(6)
    wave_loads(z_re, z_im, x_re, x_im, drift, start)
    y = y.copy()
    for i in range(n_steps):
        _turn(z_re, z_im, turn_re, turn_im)
        wave_loads(z_re, z_im, x_re, x_im, drift, middle)
        _turn(z_re, z_im, turn_re, turn_im)
        wave_loads(z_re, z_im, x_re, x_im, drift, end)
        for stage in range(4):
            tau = i * h + (0.0 if stage == 0 else h if stage == 3 else 0.5 * h)
            if stage == 0:
                ys, waves = y, start
            elif stage == 1:
                ys, waves = y + (0.5 * h) * k1, middle
            elif stage == 2:
                ys, waves = y + (0.5 * h) * k2, middle
            else:
                ys, waves = y + h * k3, end
            k = k1 if stage == 0 else k2 if stage == 1 else k3 if stage == 2 else k4
            for p in range(velocity.shape[0]):
                for c in range(3):
                    u_t[p, c] = velocity[p, c] + tau * acceleration[p, c]
            for m in range(surface.shape[0]):
                s_t[m] = surface[m] + tau * surface_rate[m]
            status, member = potential_derivative(ys, body, pot, rad_a, rad_band, rad_b, rad_c, hydro, mf, mi, st, u_t, s_t,
                                                  waves, held_force, held_c, wind, wind_velocity, coupling, k)
            if status != OK:
                return status, member, ys
        y = y + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
        start[:] = end
    if not np.all(np.isfinite(y)):
        return NON_FINITE, -1, y
    return OK, -1, y


@njit(cache=True)
def advance_held(y, duration_s, n_steps, body, pot, rad_a, rad_band, rad_b, rad_c, hydro, mf, mi, st, forces, velocity,
                 acceleration, pressure, elevation, elevation_rate, omega, zeta_re, zeta_im, x_re, x_im, drift, wind,
                 wind_velocity, stiffness):
    """:func:`advance_potential` from the raw held inputs (those of :func:`.hull_kernels.advance_held`:
    forces (k, 3) N, velocity, acceleration (N, 3), pressure (N,), elevation (N,), its rate (N,) or
    empty), the wave components, the wind (module docstring) and the fairlead stiffnesses (k, 3, 3) N/m
    or (0, 3, 3) (:func:`.hull_kernels.advance_held`); returns (status, member, state). Every input is
    checked finite first (else BAD_INPUT), and the result (else NON_FINITE)."""
    if not (inputs_finite(forces, velocity, acceleration, pressure, elevation, elevation_rate)
            and np.all(np.isfinite(zeta_re)) and np.all(np.isfinite(zeta_im)) and np.all(np.isfinite(wind_velocity))
            and np.all(np.isfinite(stiffness))):
        return BAD_INPUT, -1, y.copy()
    held_force, held_c = held_forces(body, forces)
    surface = member_surfaces(mi, elevation, elevation_rate[:0], 0.0)
    surface_rate = member_surfaces(mi, elevation_rate, elevation_rate[:0], 0.0) if elevation_rate.shape[0] > 0 \
        else np.zeros(mi.shape[0])
    return advance_potential(y, duration_s, n_steps, body, pot, rad_a, rad_band, rad_b, rad_c, hydro, mf, mi, st, velocity,
                             acceleration, surface, surface_rate, omega, zeta_re, zeta_im, x_re, x_im, drift,
                             held_force, held_c, wind, wind_velocity, coupling_starts(y, body, stiffness))
