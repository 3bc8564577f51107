"""Compiled (numba) cores of the hull: the water loads, the Newton-Euler solve, dy/dt and RK4.

The equations are those of :mod:`.morison_strips` (water loads over the wetted length),
:mod:`.rigid_body` (Newton-Euler with the added mass on the left) and :mod:`.hull_model` (loads
on the body, state derivative); this module only evaluates them, on floats and small arrays, for
speed (a 0.1 s hull step makes 4 Runge-Kutta stages, each a full load evaluation).

numba cannot format exception messages, so the kernels return a status instead of raising:
``OK``, ``TILTED`` (the axis tilts beyond the model's limit), ``DRY`` (the waterline reaches the
keel) or ``ON_SEABED`` (the keel touches the seabed); the packed entry points also ``BAD_INPUT``
(a held input is not finite) and ``NON_FINITE`` (the advanced state is not); the Python callers
raise :class:`.morison_strips.HullStateError` or the InputError with the numbers.

Packed entry points. numba's dispatch costs about 0.4 us per argument of a call from Python, so
the per-step calls of :class:`.hull_model.HullModel` (:func:`advance_held`, :func:`hull_outputs`,
:func:`lay_points`) take the hull's constants as one vector ``body`` (``HullModel._body``):
the 12 ``hydro`` parameters below at their indices, then ``B_MASS`` (kg), ``B_INERTIA`` (3,)
principal body inertia (kg m2), ``B_SEABED`` seabed z (m), ``B_WEIGHT`` (3,) weight -m g ez (N),
``B_CG_REST`` (3,) CG at rest (m), ``B_UNIT`` (n,) strip centres / L, then the body-fixed
fairleads b_j (k, 3) row-major (m); n and k follow from the shapes of the inputs.

Parameter vector of the water loads (``hydro``, built by ``MorisonHull.kernel_parameters``), by
index: ``KEEL_S`` sigma of the keel from the CG along the axis (m, < 0), ``RADIUS`` (m),
``MIN_COS_TILT``, ``C_DRAG`` 0.5 rho Cd D (kg/m2), ``C_INERTIA`` (1 + Ca) rho A (kg/m),
``RHO_G_AREA`` rho g A (N/m), ``MA`` Ca rho A (kg/m), ``RHO_G_INERTIA`` rho g pi R^4/4 (N m),
``RHO_G`` (N/m3), ``AREA`` (m2), ``A33`` keel-disc added mass (kg), ``C_KEEL_DRAG``
0.5 rho Cd_heave A (kg/m).
"""
from __future__ import annotations

import math

import numpy as np

from moorcosim.fmus.common.kernel_cache import njit

OK, TILTED, DRY, ON_SEABED, BAD_INPUT, NON_FINITE = 0, 1, 2, 3, 4, 5
(KEEL_S, RADIUS, MIN_COS_TILT, C_DRAG, C_INERTIA, RHO_G_AREA, MA, RHO_G_INERTIA, RHO_G, AREA, A33,
 C_KEEL_DRAG) = range(12)
N_HYDRO_PARAMETERS = 12
# offsets in the packed ``body`` vector (module docstring); the hydro parameters are its first 12
B_MASS, B_INERTIA, B_SEABED, B_WEIGHT, B_CG_REST, B_UNIT = 12, 13, 16, 17, 20, 23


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
def wetted_length(hydro, cz, keel_z, surface_z):
    """(status, L): L = (surface_z - keel_z) / cz (m) for e_z = cz and keel and surface heights in m;
    TILTED below the model's cos(tilt), DRY when the plane cut reaches the keel disc."""
    if cz < hydro[MIN_COS_TILT]:
        return TILTED, 0.0
    length = (surface_z - keel_z) / cz
    tan_tilt = math.sqrt(max(0.0, 1.0 - cz * cz)) / cz
    if length <= hydro[RADIUS] * tan_tilt:
        return DRY, 0.0
    return OK, length


@njit(cache=True)
def water_loads(hydro, unit, strip_u, a_sum, a_unit_sum, keel_u, keel_a, keel_p, surface_z, cg_z,
                ex, ey, ez, vx, vy, vz, wx, wy, wz, force, moment, added):
    """The water loads of :mod:`.morison_strips` into ``force`` (3,) N and ``moment`` (3,) N m about the
    CG and the added mass ``added`` (6, 6); returns (status, wetted length m).

    unit (n,): strip centres / L; strip_u (n, 3) water velocity at the strips (m/s); a_sum, a_unit_sum
    (3,): sum_i a_i and sum_i unit_i a_i of the strip accelerations (m/s2); keel_u, keel_a (3,), keel_p
    (Pa): water at the keel; surface_z (m); cg_z (m); e = (ex, ey, ez) the axis, v the CG velocity
    (m/s), w = omega in the earth frame (rad/s).
    """
    keel_s = hydro[KEEL_S]
    keel_z = cg_z + keel_s * ez
    status, length = wetted_length(hydro, ez, keel_z, surface_z)
    if status != OK:
        return status, 0.0
    n = unit.shape[0]
    ds = length / n
    # P = I - e e^T
    pxx, pyy, pzz = 1.0 - ex * ex, 1.0 - ey * ey, 1.0 - ez * ez
    pxy, pxz, pyz = -ex * ey, -ex * ez, -ey * ez
    # b = omega x e (normal to e) and the normal part of v
    bx, by, bz = wy * ez - wz * ey, wz * ex - wx * ez, wx * ey - wy * ex
    ve = vx * ex + vy * ey + vz * ez
    nx, ny, nz = vx - ve * ex, vy - ve * ey, vz - ve * ez
    # drag sums: d0 = sum |u_n| u_n, d1 = sum unit_i |u_n| u_n, u_n = P u_i - P v - sigma_i b
    d0x = d0y = d0z = d1x = d1y = d1z = 0.0
    for i in range(n):
        ux, uy, uz = strip_u[i, 0], strip_u[i, 1], strip_u[i, 2]
        sigma = keel_s + length * unit[i]
        rx = pxx * ux + pxy * uy + pxz * uz - nx - sigma * bx
        ry = pxy * ux + pyy * uy + pyz * uz - ny - sigma * by
        rz = pxz * ux + pyz * uy + pzz * uz - nz - sigma * bz
        speed = math.sqrt(rx * rx + ry * ry + rz * rz)
        d0x += speed * rx
        d0y += speed * ry
        d0z += speed * rz
        d1x += unit[i] * speed * rx
        d1y += unit[i] * speed * ry
        d1z += unit[i] * speed * rz
    # sums over the strips: force = sum dF_i, first = sum sigma_i dF_i (drag and water inertia)
    cd = hydro[C_DRAG] * ds
    ci = hydro[C_INERTIA] * ds
    a0x, a0y, a0z = a_sum[0], a_sum[1], a_sum[2]
    a1x, a1y, a1z = a_unit_sum[0], a_unit_sum[1], a_unit_sum[2]
    a0e = a0x * ex + a0y * ey + a0z * ez
    a1e = a1x * ex + a1y * ey + a1z * ez
    f0x, f0y, f0z = (cd * d0x + ci * (a0x - a0e * ex), cd * d0y + ci * (a0y - a0e * ey),
                     cd * d0z + ci * (a0z - a0e * ez))
    f1x, f1y, f1z = (cd * d1x + ci * (a1x - a1e * ex), cd * d1y + ci * (a1y - a1e * ey),
                     cd * d1z + ci * (a1z - a1e * ez))
    fx, fy, fz = f0x, f0y, f0z
    gx, gy, gz = keel_s * f0x + length * f1x, keel_s * f0y + length * f1y, keel_s * f0z + length * f1z
    # exact integrals over the wetted length: lateral hydrostatic pressure and centripetal added mass
    s_top = keel_s + length
    s1 = 0.5 * (s_top * s_top - keel_s * keel_s)
    s2 = (s_top ** 3 - keel_s ** 3) / 3.0
    hl, hs = hydro[RHO_G_AREA] * length, hydro[RHO_G_AREA] * s1          # times P ez = (pxz, pyz, pzz)
    we = wx * ex + wy * ey + wz * ez
    cx, cy, cz = (wx - we * ex) * we, (wy - we * ey) * we, (wz - we * ez) * we   # P (omega x (omega x e))
    ma = hydro[MA]
    m1, m2 = ma * s1, ma * s2
    fx += hl * pxz - m1 * cx
    fy += hl * pyz - m1 * cy
    fz += hl * pzz - m1 * cz
    gx += hs * pxz - m2 * cx
    gy += hs * pyz - m2 * cy
    gz += hs * pzz - m2 * cz
    # moment e x g, plus the waterplane moment rho g I (1 + tan^2 / 2) (e x ez)
    wp = hydro[RHO_G_INERTIA] * (1.0 + 0.5 * pzz / (ez * ez))
    moment[0] = ey * gz - ez * gy + wp * ey
    moment[1] = ez * gx - ex * gz - wp * ex
    moment[2] = ex * gy - ey * gx
    # keel disc along the axis
    w_rel = ((keel_u[0] - vx - keel_s * bx) * ex + (keel_u[1] - vy - keel_s * by) * ey
             + (keel_u[2] - vz - keel_s * bz) * ez)
    a33 = hydro[A33]
    f_keel = ((-hydro[RHO_G] * keel_z + keel_p) * hydro[AREA]
              + a33 * (keel_a[0] * ex + keel_a[1] * ey + keel_a[2] * ez)
              + hydro[C_KEEL_DRAG] * abs(w_rel) * w_rel
              - a33 * keel_s * (we * we - (wx * wx + wy * wy + wz * wz)))
    force[0] = fx + f_keel * ex
    force[1] = fy + f_keel * ey
    force[2] = fz + f_keel * ez
    # added mass [[A_tt, A_tr], [A_rt, A_rr]], exact integrals over the wetted length
    ml, k = ma * length, a33 - ma * length
    e = (ex, ey, ez)
    p = ((pxx, pxy, pxz), (pxy, pyy, pyz), (pxz, pyz, pzz))
    for r in range(3):
        for c in range(3):
            added[r, c] = (ml if r == c else 0.0) + k * e[r] * e[c]
            added[r + 3, c + 3] = m2 * p[r][c]
    ux, uy, uz = m1 * ex, m1 * ey, m1 * ez                               # m1 [e]x entries
    added[0, 3], added[0, 4], added[0, 5] = 0.0, uz, -uy
    added[1, 3], added[1, 4], added[1, 5] = -uz, 0.0, ux
    added[2, 3], added[2, 4], added[2, 5] = uy, -ux, 0.0
    added[3, 0], added[3, 1], added[3, 2] = 0.0, -uz, uy
    added[4, 0], added[4, 1], added[4, 2] = uz, 0.0, -ux
    added[5, 0], added[5, 1], added[5, 2] = -uy, ux, 0.0
    return OK, length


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
def state_derivative(y, hydro, unit, strip_u, a_sum, a_unit_sum, keel_u, keel_a, keel_p, surface_z,
                     mass, inertia_body, seabed_z, held_force, held_c, dy):
    """dy/dt (12,) of the state y (12,) (:mod:`.rigid_body`) into ``dy``; returns the status.

    Water as in :func:`water_loads`; mass (kg), inertia_body (3,) principal (kg m2); seabed_z (m);
    held_force (3,): the sum of the fairlead forces plus the weight (N); held_c (3, 3): sum_j b_j F_j^T
    (body-fixed fairlead b_j, force F_j), so that sum_j (R b_j) x F_j = eps_ikl (R C)_kl.
    """
    x2, v0, v1, v2 = y[2], y[3], y[4], y[5]
    phi, theta, psi, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(phi, theta, psi)
    if x2 + hydro[KEEL_S] * r22 <= seabed_z:
        return ON_SEABED
    wx, wy, wz = r00 * p + r01 * q + r02 * r, r10 * p + r11 * q + r12 * r, r20 * p + r21 * q + r22 * r
    force, moment, added = np.empty(3), np.empty(3), np.empty((6, 6))
    status, _ = water_loads(hydro, unit, strip_u, a_sum, a_unit_sum, keel_u, keel_a, keel_p, surface_z, x2,
                            r02, r12, r22, v0, v1, v2, wx, wy, wz, force, moment, added)
    if status != OK:
        return status
    rot = np.array([[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]])
    for k in range(3):
        force[k] += held_force[k]
    # eps_ikl (R C)_kl, and I_e = R diag(I_b) R^T, as explicit sums (no BLAS call for 3x3)
    g = np.empty((3, 3))
    inertia_earth = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            g[i, j] = rot[i, 0] * held_c[0, j] + rot[i, 1] * held_c[1, j] + rot[i, 2] * held_c[2, j]
            inertia_earth[i, j] = (rot[i, 0] * inertia_body[0] * rot[j, 0] + rot[i, 1] * inertia_body[1] * rot[j, 1]
                                   + rot[i, 2] * inertia_body[2] * rot[j, 2])
    moment[0] += g[1, 2] - g[2, 1]
    moment[1] += g[2, 0] - g[0, 2]
    moment[2] += g[0, 1] - g[1, 0]
    acc = accelerations(mass, inertia_earth, added, force, moment, wx, wy, wz)
    cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
    c = q * sf + r * cf
    dy[0], dy[1], dy[2] = v0, v1, v2
    dy[3], dy[4], dy[5] = acc[0], acc[1], acc[2]
    dy[6], dy[7], dy[8] = p + c * math.tan(theta), q * cf - r * sf, c / ct
    # d omega_body / dt = R^T alpha
    dy[9] = r00 * acc[3] + r10 * acc[4] + r20 * acc[5]
    dy[10] = r01 * acc[3] + r11 * acc[4] + r21 * acc[5]
    dy[11] = r02 * acc[3] + r12 * acc[4] + r22 * acc[5]
    return OK


@njit(cache=True)
def _move(held, rate, tau, out):
    """out = held + tau rate (arrays of one shape): a held water input moved on its tangent to tau (s)."""
    flat_out, flat_held, flat_rate = out.reshape(-1), held.reshape(-1), rate.reshape(-1)
    for i in range(flat_out.shape[0]):
        flat_out[i] = flat_held[i] + tau * flat_rate[i]


@njit(cache=True)
def advance_rk4(y, duration_s, n_steps, surface_rate, hydro, unit, strip_u, a_sum, a_unit_sum, keel_u, keel_a,
                keel_p, surface_z, mass, inertia_body, seabed_z, held_force, held_c, strip_u_rate, a_sum_rate,
                a_unit_sum_rate, keel_u_rate, keel_a_rate, keel_p_rate):
    """The state after duration_s (s) in n_steps classical fourth-order Runge-Kutta steps with the
    forces held and the water moving on its tangent from its values at the start: the surface
    surface_z + surface_rate t (m, m/s), so the wetted length follows eta within the step, and
    likewise the strip velocities (rates strip_u_rate (n, 3), m/s2), the sums of the strip
    accelerations (a_sum_rate, a_unit_sum_rate (3,), m/s3) and the keel's velocity, acceleration
    and pressure (all rates 0: the water held). Returns (status, state): on a failure the status
    and the stage state where it failed."""
    h = duration_s / n_steps
    body = (mass, inertia_body, seabed_z, held_force, held_c)
    k1, k2, k3, k4 = np.empty(12), np.empty(12), np.empty(12), np.empty(12)
    # the water at a stage's time tau (strip velocities, the two acceleration sums, keel velocity and
    # acceleration), moved on its tangent into these arrays
    u_t, a_t, au_t = np.empty_like(strip_u), np.empty(3), np.empty(3)
    ku_t, ka_t = np.empty(3), np.empty(3)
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
            _move(strip_u, strip_u_rate, tau, u_t)
            _move(a_sum, a_sum_rate, tau, a_t)
            _move(a_unit_sum, a_unit_sum_rate, tau, au_t)
            _move(keel_u, keel_u_rate, tau, ku_t)
            _move(keel_a, keel_a_rate, tau, ka_t)
            status = state_derivative(ys, hydro, unit, u_t, a_t, au_t, ku_t, ka_t, keel_p + tau * keel_p_rate,
                                      surface_z + tau * surface_rate, *body, k)
            if status != OK:
                return status, ys
        y = y + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
    return OK, y


# -- packed entry points (one call from Python per step; module docstring) ---------------------------
@njit(cache=True)
def _finite_2d(a):
    """True when every element of the 2-D array a is finite."""
    for i in range(a.shape[0]):
        for j in range(a.shape[1]):
            if not math.isfinite(a[i, j]):
                return False
    return True


@njit(cache=True)
def _finite_1d(a):
    """True when every element of the 1-D array a is finite."""
    for i in range(a.shape[0]):
        if not math.isfinite(a[i]):
            return False
    return True


@njit(cache=True)
def inputs_finite(forces, velocity, acceleration, pressure, elevation, elevation_rate):
    """True when every held input (as :func:`advance_held` takes them) is finite."""
    return (_finite_2d(forces) and _finite_2d(velocity) and _finite_2d(acceleration) and _finite_1d(pressure)
            and _finite_1d(elevation) and _finite_1d(elevation_rate))


@njit(cache=True)
def strip_sums(unit, strip_acceleration):
    """(sum_i a_i, sum_i unit_i a_i), (3,) each, m/s2, of the strip accelerations (n, 3) with unit (n,) the
    strip centres / L: the strip inertia force is linear in the held a_i, so these two sums carry it."""
    a_sum, a_unit_sum = np.zeros(3), np.zeros(3)
    for c in range(3):
        for i in range(unit.shape[0]):
            a_sum[c] += strip_acceleration[i, c]
            a_unit_sum[c] += unit[i] * strip_acceleration[i, c]
    return a_sum, a_unit_sum


@njit(cache=True)
def hold_inputs(body, forces, velocity, acceleration):
    """The held arguments of :func:`state_derivative` from the raw inputs: (strip velocities (n, 3),
    sum_i a_i, sum_i unit_i a_i (the inertia term is linear in the held strip accelerations a_i),
    keel velocity, keel acceleration, sum_j F_j + weight (N), C = sum_j b_j F_j^T (N m)).

    body: packed constants (module docstring); forces (k, 3) N on the fairleads; velocity,
    acceleration (n + 1, 3) m/s, m/s2 at the water points (0 the keel centre, then the strips).
    """
    n, k = velocity.shape[0] - 1, forces.shape[0]
    unit = body[B_UNIT:B_UNIT + n]
    fairleads = body[B_UNIT + n:B_UNIT + n + 3 * k].reshape((k, 3))
    strip_u = np.empty((n, 3))
    a_sum, a_unit_sum = strip_sums(unit, acceleration[1:])
    keel_u, keel_a = np.empty(3), np.empty(3)
    held_force, held_c = np.empty(3), np.zeros((3, 3))
    for c in range(3):
        keel_u[c], keel_a[c] = velocity[0, c], acceleration[0, c]
        for i in range(n):
            strip_u[i, c] = velocity[i + 1, c]
        total = 0.0
        for j in range(k):
            total += forces[j, c]
            for r in range(3):
                held_c[r, c] += fairleads[j, r] * forces[j, c]
        held_force[c] = total + body[B_WEIGHT + c]
    return strip_u, a_sum, a_unit_sum, keel_u, keel_a, held_force, held_c


@njit(cache=True)
def advance_held(y, duration_s, n_steps, body, forces, velocity, acceleration, pressure, elevation, elevation_rate,
                 velocity_rate, acceleration_rate, pressure_rate):
    """:func:`advance_rk4` from the raw held inputs (:func:`hold_inputs`); returns (status, state).

    body, forces, velocity, acceleration: as :func:`hold_inputs` takes them; pressure (n + 1,) Pa at
    the water points (the keel centre's is used); elevation (n + 1,) m, its last the surface at the
    hull. The rates, each empty for none (the input held still over the step): elevation_rate
    (n + 1,) m/s (its last, the surface's), velocity_rate (n + 1, 3) m/s2, acceleration_rate
    (n + 1, 3) m/s3, pressure_rate (n + 1,) Pa/s. Every input is checked finite first (else
    BAD_INPUT), and the result (else NON_FINITE).
    """
    if not (inputs_finite(forces, velocity, acceleration, pressure, elevation, elevation_rate)
            and _finite_2d(velocity_rate) and _finite_2d(acceleration_rate) and _finite_1d(pressure_rate)):
        return BAD_INPUT, y.copy()
    n = velocity.shape[0] - 1
    strip_u, a_sum, a_unit_sum, keel_u, keel_a, held_force, held_c = hold_inputs(body, forces, velocity, acceleration)
    zero3 = np.zeros((n + 1, 3))
    u_rate = velocity_rate if velocity_rate.shape[0] > 0 else zero3
    a_rate = acceleration_rate if acceleration_rate.shape[0] > 0 else zero3
    strip_u_rate, a_sum_rate, a_unit_sum_rate, keel_u_rate, keel_a_rate, _, _ = hold_inputs(body, forces[:0], u_rate,
                                                                                            a_rate)
    rate = elevation_rate[n] if elevation_rate.shape[0] > 0 else 0.0
    p_rate = pressure_rate[0] if pressure_rate.shape[0] > 0 else 0.0
    status, out = advance_rk4(y, duration_s, n_steps, rate, body[:N_HYDRO_PARAMETERS], body[B_UNIT:B_UNIT + n],
                              strip_u, a_sum, a_unit_sum, keel_u, keel_a, pressure[0], elevation[n], body[B_MASS],
                              body[B_INERTIA:B_INERTIA + 3], body[B_SEABED], held_force, held_c, strip_u_rate,
                              a_sum_rate, a_unit_sum_rate, keel_u_rate, keel_a_rate, p_rate)
    if status == OK and not _finite_1d(out):
        return NON_FINITE, out
    return status, out


@njit(cache=True)
def points_along_axis(x0, x1, x2, ex, ey, ez, keel_s, length, unit, points):
    """points (n + 1, 3): the keel centre x + sigma_k e, then the strip centres x + (sigma_k + L unit_i) e (m)."""
    for c, (xc, ec) in enumerate(((x0, ex), (x1, ey), (x2, ez))):
        points[0, c] = xc + keel_s * ec
        for i in range(unit.shape[0]):
            points[i + 1, c] = xc + (keel_s + length * unit[i]) * ec


@njit(cache=True)
def hull_outputs(y, body, surface_z, fairleads_out, motions_out, points_out):
    """The outputs of the state y (12,) for the surface at z = surface_z (m); returns (status, L).

    Writes, earth frame: fairleads_out (k, 6) [x + R b_j, v + omega_e x (R b_j)] (m, m/s);
    motions_out (12,) offsets (x - x_rest, Euler angles) and rates (v, dTheta/dt = B^-1 omega,
    :mod:`.rigid_body`); points_out (n + 1, 3) the water points laid over the wetted length
    L = (surface_z - k_z) / e_z. Nothing is written unless the status is OK.
    """
    x0, x1, x2, v0, v1, v2 = y[0], y[1], y[2], y[3], y[4], y[5]
    phi, theta, psi, p, q, r = y[6], y[7], y[8], y[9], y[10], y[11]
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_entries(phi, theta, psi)
    status, length = wetted_length(body, r22, x2 + body[KEEL_S] * r22, surface_z)
    if status != OK:
        return status, 0.0
    wx, wy, wz = r00 * p + r01 * q + r02 * r, r10 * p + r11 * q + r12 * r, r20 * p + r21 * q + r22 * r
    n, k = points_out.shape[0] - 1, fairleads_out.shape[0]
    fairleads = body[B_UNIT + n:B_UNIT + n + 3 * k].reshape((k, 3))
    for j in range(k):
        b0, b1, b2 = fairleads[j, 0], fairleads[j, 1], fairleads[j, 2]
        fairleads_out[j, 0] = b0 * r00 + b1 * r01 + b2 * r02 + x0
        fairleads_out[j, 1] = b0 * r10 + b1 * r11 + b2 * r12 + x1
        fairleads_out[j, 2] = b0 * r20 + b1 * r21 + b2 * r22 + x2
        fairleads_out[j, 3] = (b0 * (wy * r20 - wz * r10) + b1 * (wy * r21 - wz * r11) + b2 * (wy * r22 - wz * r12)
                               + v0)
        fairleads_out[j, 4] = (b0 * (wz * r00 - wx * r20) + b1 * (wz * r01 - wx * r21) + b2 * (wz * r02 - wx * r22)
                               + v1)
        fairleads_out[j, 5] = (b0 * (wx * r10 - wy * r00) + b1 * (wx * r11 - wy * r01) + b2 * (wx * r12 - wy * r02)
                               + v2)
    cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
    c = q * sf + r * cf
    motions_out[0] = x0 - body[B_CG_REST]
    motions_out[1] = x1 - body[B_CG_REST + 1]
    motions_out[2] = x2 - body[B_CG_REST + 2]
    motions_out[3], motions_out[4], motions_out[5] = phi, theta, psi
    motions_out[6], motions_out[7], motions_out[8] = v0, v1, v2
    motions_out[9], motions_out[10], motions_out[11] = p + c * math.tan(theta), q * cf - r * sf, c / ct
    points_along_axis(x0, x1, x2, r02, r12, r22, body[KEEL_S], length, body[B_UNIT:B_UNIT + n], points_out)
    return OK, length


@njit(cache=True)
def lay_points(y, body, ahead_s, surface_z, points_out):
    """points_out (n + 1, 3): the water points for the surface z = surface_z (m) on the hull moved on
    its velocity and Euler-angle rates by ahead_s (s; not moved unless > 0), first order:
    x + t v, Theta + t B^-1 omega. Returns the status (nothing written unless OK)."""
    x0, x1, x2, phi, theta, psi = y[0], y[1], y[2], y[6], y[7], y[8]
    if ahead_s > 0.0:
        p, q, r = y[9], y[10], y[11]
        cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
        c = q * sf + r * cf
        d_phi, d_theta, d_psi = p + c * math.tan(theta), q * cf - r * sf, c / ct
        x0, x1, x2 = x0 + ahead_s * y[3], x1 + ahead_s * y[4], x2 + ahead_s * y[5]
        phi, theta, psi = phi + ahead_s * d_phi, theta + ahead_s * d_theta, psi + ahead_s * d_psi
    _, _, r02, _, _, r12, _, _, r22 = rotation_entries(phi, theta, psi)
    status, length = wetted_length(body, r22, x2 + body[KEEL_S] * r22, surface_z)
    if status != OK:
        return status
    n = points_out.shape[0] - 1
    points_along_axis(x0, x1, x2, r02, r12, r22, body[KEEL_S], length, body[B_UNIT:B_UNIT + n], points_out)
    return OK
