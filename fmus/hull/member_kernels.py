"""Compiled (numba) water loads of a members hull: the equations of :mod:`.member_loads`, evaluated.

numba cannot format messages, so the kernels return a status (``OK``, ``TILTED``, ``DRY``,
``ON_SEABED``, ``FACE_CUT``) and the Python callers name the numbers (:mod:`.member_loads`).

The hull's constants, packed by :class:`.member_loads.MemberLoads`:

* ``hydro`` (3,): ``H_RHO`` water density (kg/m3), ``H_G`` gravity (m/s2), ``H_MIN_COS`` the cosine of
  the largest tilt from the vertical at which a member may cross the surface;
* ``mf`` (M, 7) per member: ``M_A`` end A from the CG, body frame (3, m), ``M_E`` unit axis, body
  frame (3), ``M_LEN`` length (m);
* ``mi`` (M, 5) per member: ``I_ST0`` its first row in ``st``, ``I_NST`` its stations, ``I_NSTRIP`` its
  strips, ``I_PT0`` its first water point, ``I_SURF`` the water point whose surface elevation it uses
  (its strip nearest its upper end);
* ``st`` (sum K, 9) per station: ``S_S`` distance from A (m), ``S_D`` diameter (m), ``S_CA``,
  ``S_CD``, ``S_CAEND``, ``S_CDEND``, and its face: ``S_DA`` the signed jump of the section area
  there along the axis (m2; 0 but at the ends and at the first station of a step), ``S_AM`` its
  axial added mass (kg), ``S_CF`` its drag factor (1/2) rho cd_end |dA| (kg/m).

Water at the points: ``velocity``, ``acceleration`` (N, 3), ``pressure`` (N,) linear dynamic
pressure, and ``surface`` (M,) the surface height z (m) over each member.
"""
from __future__ import annotations

import math

import numpy as np

from moorcosim.fmus.common.kernel_cache import njit

OK, TILTED, DRY, ON_SEABED, FACE_CUT = 0, 1, 2, 3, 6
H_RHO, H_G, H_MIN_COS = range(3)
M_A, M_E, M_LEN = 0, 3, 6
I_ST0, I_NST, I_NSTRIP, I_PT0, I_SURF = range(5)
S_S, S_D, S_CA, S_CD, S_CAEND, S_CDEND, S_DA, S_AM, S_CF = range(9)
N_MF, N_MI, N_ST = 7, 5, 9
#: Gauss-Legendre nodes and weights on [-1, 1], three points: exact for polynomials of degree 5
_GAUSS_X = (-math.sqrt(0.6), 0.0, math.sqrt(0.6))
_GAUSS_W = (5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0)


@njit(cache=True)
def mat3(a, b):
    """a @ b for (3, 3) arrays, as explicit sums (no BLAS call for 3x3)."""
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]
    return out


@njit(cache=True)
def matvec3(a, x):
    """a @ x for a (3, 3) array and a (3,) vector, as explicit sums."""
    return np.array([a[0, 0] * x[0] + a[0, 1] * x[1] + a[0, 2] * x[2], a[1, 0] * x[0] + a[1, 1] * x[1] + a[1, 2] * x[2],
                     a[2, 0] * x[0] + a[2, 1] * x[1] + a[2, 2] * x[2]])


@njit(cache=True)
def member_axis(mf, m, rot, out):
    """out (6,): end A's arm from the CG and the unit axis of member m, earth frame (rot (3, 3) = R)."""
    for r in range(3):
        out[r] = rot[r, 0] * mf[m, M_A] + rot[r, 1] * mf[m, M_A + 1] + rot[r, 2] * mf[m, M_A + 2]
        out[3 + r] = rot[r, 0] * mf[m, M_E] + rot[r, 1] * mf[m, M_E + 1] + rot[r, 2] * mf[m, M_E + 2]


@njit(cache=True)
def wetted_interval(hydro, mf, mi, st, m, z_a, ez, surface_z):
    """(status, s_lo, s_hi, s_cut): the wetted part [s_lo, s_hi] (m from A) of member m, with end A at
    height z_a (m), axis z-component ez, under the surface z = surface_z (m); s_cut the distance from A
    where the axis crosses the surface (-1 if it does not). A member tilted more than the limit must not
    be crossed by the surface (TILTED); the surface must not cut an end face (FACE_CUT)."""
    length = mf[m, M_LEN]
    k0, nk = mi[m, I_ST0], mi[m, I_NST]
    d_max = 0.0
    for k in range(k0, k0 + nk):
        d_max = max(d_max, st[k, S_D])
    z_b = z_a + length * ez
    if abs(ez) < hydro[H_MIN_COS]:
        half = 0.5 * d_max * math.sqrt(max(0.0, 1.0 - ez * ez))
        if min(z_a, z_b) - half < surface_z < max(z_a, z_b) + half:
            return TILTED, 0.0, 0.0, -1.0
        if max(z_a, z_b) + half <= surface_z:
            return OK, 0.0, length, -1.0
        return OK, 0.0, 0.0, -1.0
    s_c = (surface_z - z_a) / ez
    tan_tilt = math.sqrt(max(0.0, 1.0 - ez * ez)) / abs(ez)
    for k, s_end in ((k0, 0.0), (k0 + nk - 1, length)):
        if abs(s_c - s_end) < 0.5 * st[k, S_D] * tan_tilt:
            return FACE_CUT, 0.0, 0.0, -1.0
    cut = s_c if 0.0 < s_c < length else -1.0
    s_c = min(max(s_c, 0.0), length)
    if ez > 0.0:
        return OK, 0.0, s_c, cut
    return OK, s_c, length, cut


@njit(cache=True)
def _section(st, k, s):
    """(D, dD/ds) at s on the segment of stations k, k + 1 (linear diameter)."""
    ds = st[k + 1, S_S] - st[k, S_S]
    slope = (st[k + 1, S_D] - st[k, S_D]) / ds
    return st[k, S_D] + slope * (s - st[k, S_S]), slope


@njit(cache=True)
def interpolate(st, k0, nk, s, col):
    """Column ``col`` of the stations k0 .. k0 + nk - 1 linearly interpolated at s (m from A): on the
    positive-length segment that holds s (at a step, the one towards B)."""
    if s <= st[k0, S_S]:
        return st[k0, col]
    for k in range(k0, k0 + nk - 1):
        if st[k + 1, S_S] > st[k, S_S] and s <= st[k + 1, S_S]:
            f = (s - st[k, S_S]) / (st[k + 1, S_S] - st[k, S_S])
            return st[k, col] + f * (st[k + 1, col] - st[k, col])
    return st[k0 + nk - 1, col]


@njit(cache=True)
def taper_between(st, k0, nk, a, b):
    """(dA m2, d(D^3) m3): the change of section area and of the diameter's cube from a to b (m from
    A) along the member's continuous (tapered) parts only, the steps excluded."""
    d_area, d_cube = 0.0, 0.0
    for k in range(k0, k0 + nk - 1):
        s0, s1 = st[k, S_S], st[k + 1, S_S]
        if s1 <= s0 or st[k, S_D] == st[k + 1, S_D]:
            continue
        lo, hi = max(a, s0), min(b, s1)
        if hi <= lo:
            continue
        d_lo, _ = _section(st, k, lo)
        d_hi, _ = _section(st, k, hi)
        d_area += 0.25 * math.pi * (d_hi * d_hi - d_lo * d_lo)
        d_cube += d_hi ** 3 - d_lo ** 3
    return d_area, d_cube


@njit(cache=True)
def _add_point_axial(added, force, moment, amass, e, r, wx, wy, wz):
    """An axial added mass ``amass`` (kg) along e at arm r: its 6x6 terms into ``added`` and its
    centripetal force -amass e (e . omega x (omega x r)) into force and moment."""
    hx, hy, hz = r[1] * e[2] - r[2] * e[1], r[2] * e[0] - r[0] * e[2], r[0] * e[1] - r[1] * e[0]
    h = (hx, hy, hz)
    for i in range(3):
        for j in range(3):
            added[i, j] += amass * e[i] * e[j]
            added[i, 3 + j] += amass * e[i] * h[j]
            added[3 + i, j] += amass * h[i] * e[j]
            added[3 + i, 3 + j] += amass * h[i] * h[j]
    wr = wx * r[0] + wy * r[1] + wz * r[2]
    w2 = wx * wx + wy * wy + wz * wz
    centripetal = wr * (wx * e[0] + wy * e[1] + wz * e[2]) - w2 * (r[0] * e[0] + r[1] * e[1] + r[2] * e[2])
    f = -amass * centripetal
    for i in range(3):
        force[i] += f * e[i]
        moment[i] += f * h[i]


@njit(cache=True)
def member_loads(hydro, mf, mi, st, m, velocity, acceleration, pressure, surface_z, cg, rot, v, w,
                 force, moment, added):
    """Add member m's water loads (force N, moment N m about the CG, earth frame) and added mass (6, 6)
    into force, moment and added; returns (status, wetted length m, s_cut). cg (3,) CG position,
    rot (3, 3) R, v (3,) CG velocity, w (3,) omega in the earth frame; water as the module docstring."""
    rho, g = hydro[H_RHO], hydro[H_G]
    ae = np.empty(6)
    member_axis(mf, m, rot, ae)
    ax, ay, az, ex, ey, ez = ae[0], ae[1], ae[2], ae[3], ae[4], ae[5]
    e = (ex, ey, ez)
    z_a = cg[2] + az
    status, s_lo, s_hi, s_cut = wetted_interval(hydro, mf, mi, st, m, z_a, ez, surface_z)
    if status != OK or s_hi <= s_lo:
        return status, 0.0, s_cut
    wx, wy, wz = w[0], w[1], w[2]
    k0, nk, n, p0 = mi[m, I_ST0], mi[m, I_NST], mi[m, I_NSTRIP], mi[m, I_PT0]
    # exact integrals over the wetted part of each positive-length segment (3-point Gauss)
    i0 = i1 = j0 = j1 = j2 = t0 = 0.0
    for k in range(k0, k0 + nk - 1):
        lo, hi = max(s_lo, st[k, S_S]), min(s_hi, st[k + 1, S_S])
        if hi <= lo or st[k + 1, S_S] <= st[k, S_S]:
            continue
        half, mid = 0.5 * (hi - lo), 0.5 * (hi + lo)
        seg = st[k + 1, S_S] - st[k, S_S]
        for q in range(3):
            s = mid + half * _GAUSS_X[q]
            wq = half * _GAUSS_W[q]
            d, slope = _section(st, k, s)
            area = 0.25 * math.pi * d * d
            ca = st[k, S_CA] + (st[k + 1, S_CA] - st[k, S_CA]) * (s - st[k, S_S]) / seg
            i0 += wq * area
            i1 += wq * area * s
            mass = wq * rho * ca * area
            j0 += mass
            j1 += mass * s
            j2 += mass * s * s
            t0 += wq * (-rho * g * (z_a + s * ez)) * 0.5 * math.pi * d * slope
    # P ez = ez_vec - ez e; lateral hydrostatic pressure rho g A P ez and the taper's axial pressure
    pzx, pzy, pzz = -ez * ex, -ez * ey, 1.0 - ez * ez
    rg = rho * g
    fx, fy, fz = rg * i0 * pzx + t0 * ex, rg * i0 * pzy + t0 * ey, rg * i0 * pzz + t0 * ez
    # moment rho g (a I0 + e I1) x P ez + (a x e) t0
    lx, ly, lz = ax * i0 + ex * i1, ay * i0 + ey * i1, az * i0 + ez * i1
    mx = rg * (ly * pzz - lz * pzy) + t0 * (ay * ez - az * ey)
    my = rg * (lz * pzx - lx * pzz) + t0 * (az * ex - ax * ez)
    mz = rg * (lx * pzy - ly * pzx) + t0 * (ax * ey - ay * ex)
    # transverse added mass: A_tt = J0 P, A_tr = -(J0 P[a]x + J1 [e]x), A_rr = -(J0 [a]x P [a]x
    # + J1 ([a]x [e]x + [e]x [a]x) - J2 P), A_rt = A_tr^T
    pm = np.empty((3, 3))
    sa = np.array([[0.0, -az, ay], [az, 0.0, -ax], [-ay, ax, 0.0]])
    se = np.array([[0.0, -ez, ey], [ez, 0.0, -ex], [-ey, ex, 0.0]])
    for i in range(3):
        for j in range(3):
            pm[i, j] = (1.0 if i == j else 0.0) - e[i] * e[j]
    pa = mat3(pm, sa)
    apa = mat3(sa, pa)
    ae_ea = mat3(sa, se) + mat3(se, sa)
    for i in range(3):
        for j in range(3):
            added[i, j] += j0 * pm[i, j]
            tr = -(j0 * pa[i, j] + j1 * se[i, j])
            added[i, 3 + j] += tr
            added[3 + j, i] += tr
            added[3 + i, 3 + j] += -(j0 * apa[i, j] + j1 * ae_ea[i, j] - j2 * pm[i, j])
    # centripetal added-mass force -P (J0 c0 + J1 c1) and its moment, c(s) = omega x (omega x (a + s e))
    wa = wx * ax + wy * ay + wz * az
    we = wx * ex + wy * ey + wz * ez
    w2 = wx * wx + wy * wy + wz * wz
    c0 = (wx * wa - ax * w2, wy * wa - ay * w2, wz * wa - az * w2)
    c1 = (wx * we - ex * w2, wy * we - ey * w2, wz * we - ez * w2)
    g0 = np.empty(3)
    g1 = np.empty(3)
    for i in range(3):
        u0 = j0 * c0[i] + j1 * c1[i]
        u1 = j1 * c0[i] + j2 * c1[i]
        g0[i] = u0
        g1[i] = u1
    pg0, pg1 = matvec3(pm, g0), matvec3(pm, g1)
    fx -= pg0[0]
    fy -= pg0[1]
    fz -= pg0[2]
    mx -= ay * pg0[2] - az * pg0[1] + ey * pg1[2] - ez * pg1[1]
    my -= az * pg0[0] - ax * pg0[2] + ez * pg1[0] - ex * pg1[2]
    mz -= ax * pg0[1] - ay * pg0[0] + ex * pg1[1] - ey * pg1[0]
    force[0] += fx
    force[1] += fy
    force[2] += fz
    moment[0] += mx
    moment[1] += my
    moment[2] += mz
    # faces: pressure, diffraction, drag and added mass along the axis
    r = np.empty(3)
    for k in range(k0, k0 + nk):
        d_area = st[k, S_DA]
        s = st[k, S_S]
        if d_area == 0.0 or s < s_lo or s > s_hi:
            continue
        i = p0 + (k - k0)
        r[0], r[1], r[2] = ax + s * ex, ay + s * ey, az + s * ez
        _axial_load(rho, g, cg, r, e, v, w, velocity[i], acceleration[i], pressure[i], d_area, st[k, S_AM],
                    st[k, S_CF], force, moment, added)
    # strips: inertia and drag normal to the axis, and the taper's axial loads
    ds = (s_hi - s_lo) / n
    for j in range(n):
        s = s_lo + (j + 0.5) * ds
        i = p0 + nk + j
        r[0], r[1], r[2] = ax + s * ex, ay + s * ey, az + s * ez
        d = interpolate(st, k0, nk, s, S_D)
        area = 0.25 * math.pi * d * d
        ca = interpolate(st, k0, nk, s, S_CA)
        cd = interpolate(st, k0, nk, s, S_CD)
        vx = v[0] + wy * r[2] - wz * r[1]
        vy = v[1] + wz * r[0] - wx * r[2]
        vz = v[2] + wx * r[1] - wy * r[0]
        ux, uy, uz = velocity[i, 0] - vx, velocity[i, 1] - vy, velocity[i, 2] - vz
        ue = ux * ex + uy * ey + uz * ez
        nx, ny, nz = ux - ue * ex, uy - ue * ey, uz - ue * ez
        speed = math.sqrt(nx * nx + ny * ny + nz * nz)
        qa = acceleration[i, 0] * ex + acceleration[i, 1] * ey + acceleration[i, 2] * ez
        ci = (1.0 + ca) * rho * area * ds
        cdrag = 0.5 * rho * cd * d * ds * speed
        sx = ci * (acceleration[i, 0] - qa * ex) + cdrag * nx
        sy = ci * (acceleration[i, 1] - qa * ey) + cdrag * ny
        sz = ci * (acceleration[i, 2] - qa * ez) + cdrag * nz
        force[0] += sx
        force[1] += sy
        force[2] += sz
        moment[0] += r[1] * sz - r[2] * sy
        moment[1] += r[2] * sx - r[0] * sz
        moment[2] += r[0] * sy - r[1] * sx
        d_area, d_cube = taper_between(st, k0, nk, s - 0.5 * ds, s + 0.5 * ds)
        if d_area != 0.0:
            amass = interpolate(st, k0, nk, s, S_CAEND) * rho * math.pi * abs(d_cube) / 12.0
            cf = 0.5 * rho * interpolate(st, k0, nk, s, S_CDEND) * abs(d_area)
            _axial_load(rho, g, cg, r, e, v, w, velocity[i], acceleration[i], pressure[i], d_area, amass, cf,
                        force, moment, added, False)
    # the waterplane moment of the oblique cut, rho g I (1 + tan^2 / 2) (e_up x ez)
    if s_cut >= 0.0:
        d = interpolate(st, k0, nk, s_cut, S_D)
        up = 1.0 if ez > 0.0 else -1.0
        wp = rg * math.pi * d ** 4 / 64.0 * (1.0 + 0.5 * (1.0 - ez * ez) / (ez * ez))
        moment[0] += wp * up * ey
        moment[1] -= wp * up * ex
    return OK, s_hi - s_lo, s_cut


@njit(cache=True)
def _axial_load(rho, g, cg, r, e, v, w, u, a, p, d_area, amass, cf, force, moment, added, hydrostatic=True):
    """An axial load at arm r (m) from the CG: the total pressure (-rho g z + p) on the area jump d_area
    (m2; the hydrostatic part left out where it is integrated exactly, ``hydrostatic`` False),
    diffraction amass (a . e), drag cf |w| w on the axial relative velocity w, and the added mass amass
    (kg) with its centripetal term (:func:`_add_point_axial`)."""
    wx, wy, wz = w[0], w[1], w[2]
    vx = v[0] + wy * r[2] - wz * r[1]
    vy = v[1] + wz * r[0] - wx * r[2]
    vz = v[2] + wx * r[1] - wy * r[0]
    rel = (u[0] - vx) * e[0] + (u[1] - vy) * e[1] + (u[2] - vz) * e[2]
    total_p = p - (rho * g * (cg[2] + r[2]) if hydrostatic else 0.0)
    f = total_p * d_area + amass * (a[0] * e[0] + a[1] * e[1] + a[2] * e[2]) + cf * abs(rel) * rel
    hx, hy, hz = r[1] * e[2] - r[2] * e[1], r[2] * e[0] - r[0] * e[2], r[0] * e[1] - r[1] * e[0]
    force[0] += f * e[0]
    force[1] += f * e[1]
    force[2] += f * e[2]
    moment[0] += f * hx
    moment[1] += f * hy
    moment[2] += f * hz
    if amass != 0.0:
        _add_point_axial(added, force, moment, amass, e, r, wx, wy, wz)


@njit(cache=True)
def water_loads(hydro, mf, mi, st, velocity, acceleration, pressure, surface, cg, rot, v, w, force, moment,
                added):
    """The water loads of every member (module docstring) into force (3,) N, moment (3,) N m about
    the CG and added (6, 6), all zeroed first; returns (status, member, wetted length m): the member
    that failed (status not OK), else the wetted length of the first member that crosses the
    surface (of the first with strips if none does). DRY when no member is wet at all."""
    for i in range(3):
        force[i] = 0.0
        moment[i] = 0.0
        for j in range(6):
            added[i, j] = 0.0
            added[i + 3, j] = 0.0
    shown, shown_cuts, wet = -1.0, False, False
    for m in range(mf.shape[0]):
        if mi[m, I_NSTRIP] == 0:
            continue
        status, length, s_cut = member_loads(hydro, mf, mi, st, m, velocity, acceleration, pressure, surface[m], cg,
                                             rot, v, w, force, moment, added)
        if status != OK:
            return status, m, 0.0
        wet = wet or length > 0.0
        if shown < 0.0 or (s_cut >= 0.0 and not shown_cuts):
            shown, shown_cuts = length, s_cut >= 0.0
    if not wet:
        return DRY, -1, 0.0
    return OK, -1, shown


@njit(cache=True)
def lay_member_points(hydro, mf, mi, st, surface, x, rot, points):
    """points (N, 3): every member's station points, then its strip centres laid over its wetted part
    (over the whole member when it is dry), earth frame (m), for the CG at x (3,), rotation rot and
    the surfaces (M,) z (m). Returns (status, member, wetted length m) as :func:`water_loads`; nothing
    is written unless the status is OK."""
    ae = np.empty(6)
    shown, shown_cuts, wet = -1.0, False, False
    for m in range(mf.shape[0]):
        if mi[m, I_NSTRIP] == 0:
            continue
        member_axis(mf, m, rot, ae)
        status, s_lo, s_hi, s_cut = wetted_interval(hydro, mf, mi, st, m, x[2] + ae[2], ae[5], surface[m])
        if status != OK:
            return status, m, 0.0
        length = max(0.0, s_hi - s_lo)
        wet = wet or length > 0.0
        if shown < 0.0 or (s_cut >= 0.0 and not shown_cuts):
            shown, shown_cuts = length, s_cut >= 0.0
    if not wet:
        return DRY, -1, 0.0
    for m in range(mf.shape[0]):
        n = mi[m, I_NSTRIP]
        if n == 0:
            continue
        member_axis(mf, m, rot, ae)
        _, s_lo, s_hi, _ = wetted_interval(hydro, mf, mi, st, m, x[2] + ae[2], ae[5], surface[m])
        if s_hi <= s_lo:
            s_lo, s_hi = 0.0, mf[m, M_LEN]
        k0, nk, p0 = mi[m, I_ST0], mi[m, I_NST], mi[m, I_PT0]
        for k in range(nk):
            s = st[k0 + k, S_S]
            for c in range(3):
                points[p0 + k, c] = x[c] + ae[c] + s * ae[3 + c]
        ds = (s_hi - s_lo) / n
        for j in range(n):
            s = s_lo + (j + 0.5) * ds
            for c in range(3):
                points[p0 + nk + j, c] = x[c] + ae[c] + s * ae[3 + c]
    return OK, -1, shown


@njit(cache=True)
def lowest_station_z(mf, mi, st, x2, rot):
    """(z m, member): the deepest station point of the members with strips, for the CG at height x2 (m)."""
    lowest, which = math.inf, -1
    for m in range(mf.shape[0]):
        if mi[m, I_NSTRIP] == 0:
            continue
        ez = rot[2, 0] * mf[m, M_E] + rot[2, 1] * mf[m, M_E + 1] + rot[2, 2] * mf[m, M_E + 2]
        az = rot[2, 0] * mf[m, M_A] + rot[2, 1] * mf[m, M_A + 1] + rot[2, 2] * mf[m, M_A + 2]
        for k in (0, mi[m, I_NST] - 1):
            z = x2 + az + st[mi[m, I_ST0] + k, S_S] * ez
            if z < lowest:
                lowest, which = z, m
    return lowest, which
