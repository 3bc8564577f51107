"""Water loads on a members hull over each member's instantaneous wetted length (strip theory).

A member (:mod:`.members`) has its end A at arm a from the CG and unit axis e (earth frame, in the
displaced pose); a point on its axis is r(s) = a + s e, s from A. The free surface over the member
is the horizontal plane z = eta_m, eta_m the elevation at its strip nearest its upper end (held over
a step, :mod:`.hull_model`). The wetted part [s_lo, s_hi] is where the axis is below it; it is cut
into the member's n equal strips, laid afresh at every evaluation, so no strip is ever partly wet.
The water kinematics (velocity u, local acceleration a, dynamic pressure p, from the waves FMU,
Wheeler-stretched) are taken at the strip centres and at the stations. With P = I - e e^T, A(s) the
section area and D(s) the diameter, per unit length of the strips:

    dF = [ (1 + Ca) rho A P a + 0.5 rho Cd D |P(u - v_r)| P(u - v_r) ] ds         inertia and drag
         - Ca rho A P (dv/dt + alpha x r + omega x (omega x r)) ds                  added mass

with v_r = v + omega x r (Morison et al. 1950; long-wave Froude-Krylov force rho A a_n, Faltinsen,
Sea Loads on Ships and Offshore Structures, 1990, ch. 5). Along the axis, on every face (the ends
and the steps, area jump dA, signed towards B) and on every tapered strip (dA its change of area):

    F_ax = [ (-rho g z + p) dA + m_e (a . e) + 0.5 rho Cd_end |dA| |w| w ] e
           - m_e e e^T (dv/dt + alpha x r + omega x (omega x r))
    m_e = Ca_end rho pi |D_out^3 - D_in^3| / 12,   w = (u - v_r) . e

(HydroDyn's and RAFT's end loads; on a tapered strip the hydrostatic part is in the exact integrals
below). Hydrostatics. The pressure -rho g z on the lateral surface of a slice gives rho g A P ez ds
plus (-rho g z) dA/ds e ds; with the faces' pressure they sum to the buoyancy rho g V ez of the
submerged volume, for a fully submerged member exactly. These and every term that does not depend
on the water kinematics (the added-mass matrix, its centripetal force) are integrated exactly over
the wetted part of each station segment (3-point Gauss-Legendre: the integrands are polynomials of
degree <= 5 in s). Where a member crosses the surface, the oblique cut moves the centre of buoyancy
off the axis, which adds the waterplane moment

    M_wp = rho g I (1 + tan^2(alpha) / 2) (e_up x ez),   I = pi D_c^4 / 64,  cos(alpha) = |e_z|

with D_c the diameter at the crossing (exact for a cylinder whose plane cut does not reach an end;
for a taper at the waterline, first order in the taper). In waves, the total pressure -rho g z + p
vanishes at the Wheeler-stretched surface, so everything is integrated up to z = eta_m.

The added mass matrix A (6x6, [dv/dt, alpha] ordering, about the CG) that the rigid-body solve keeps
on the left-hand side is, per member, with J_k = int Ca rho A s^k ds over the wetted part::

    A_tt = J0 P                      A_tr = -(J0 P[a]x + J1 [e]x) = A_rt^T
    A_rr = -(J0 [a]x P [a]x + J1 ([a]x [e]x + [e]x [a]x) - J2 P)

plus m_e (e, h)(e, h)^T, h = r x e, for each face and tapered strip.

Validity (:class:`HullStateError`): a member may cross the surface only within 60 deg of the vertical
(a steeper member must be wholly wet or wholly dry); the surface must not cut an end face; no
station may reach the seabed; some member must be wet.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import member_kernels as mk
from .members import MembersHull, end_added_mass_volume_m3

__all__ = ["MemberLoads", "HydroLoads", "HullStateError", "submerged_cylinder", "MAX_TILT_RAD"]

#: Largest tilt from the vertical at which a member may cross the surface, rad (60 deg).
MAX_TILT_RAD = math.radians(60.0)
_EZ = np.array([0.0, 0.0, 1.0])


class HullStateError(ValueError):
    """The hull reached a state outside the model's validity (out of the water, capsized, on the seabed)."""


class HydroLoads(NamedTuple):
    """Water loads on the hull (earth frame, about the CG).

    force_N : (3,) every water load except the added-mass acceleration terms, N.
    moment_Nm : (3,) their moment about the CG, N m.
    added_mass : (6, 6) A in [dv/dt, alpha] ordering: kg, kg m and kg m2 blocks.
    wetted_length_m : float, along the axis of the first member that crosses the surface, m.
    """

    force_N: np.ndarray
    moment_Nm: np.ndarray
    added_mass: np.ndarray
    wetted_length_m: float


def submerged_cylinder(radius_m: float, keel_m, axis, surface_z_m: float):
    """Exact volume (m3) and centroid (3,) m of a cylinder below the horizontal plane z = surface_z_m.

    keel_m: (3,) centre of its lower end; axis: (3,) unit axis (e_z > 0). Valid while the plane cuts
    the axis above the end and does not reach the end disc (L > R tan(alpha)). With L the axis length
    to the plane, P = k + L e its crossing and ez_perp = ez - e_z e::

        V = pi R^2 L,   c = P - R^2 / (4 L e_z) ez_perp + (R^2 tan^2(alpha) / (8 L) - L / 2) e
    """
    keel = np.asarray(keel_m, dtype=float)
    e = np.asarray(axis, dtype=float)
    cz = e[2]
    length = (surface_z_m - keel[2]) / cz
    tan2 = (1.0 - cz * cz) / (cz * cz)
    r2 = radius_m * radius_m
    crossing = keel + length * e
    centroid = crossing - r2 / (4.0 * length * cz) * (_EZ - cz * e) + (r2 * tan2 / (8.0 * length) - 0.5 * length) * e
    return math.pi * r2 * length, centroid


def _faces(member, rho: float) -> np.ndarray:
    """(K, 3) per station: the face's signed area jump dA (m2), added mass m_e (kg) and drag factor
    0.5 rho Cd_end |dA| (kg/m), on the first station of each group of equal stations (else 0)."""
    s, d = member.stations_m, member.diameters_m
    k_count = s.size
    out = np.zeros((k_count, 3))
    k = 0
    while k < k_count:
        last = k
        while last + 1 < k_count and s[last + 1] == s[k]:
            last += 1
        d_left = d[k] if k > 0 else 0.0
        d_right = d[last] if last < k_count - 1 else 0.0
        d_area = 0.25 * math.pi * (d_right ** 2 - d_left ** 2)
        if d_area != 0.0:
            out[k] = (d_area, member.ca_end[k] * rho * end_added_mass_volume_m3(d_right, d_left),
                      0.5 * rho * member.cd_end[k] * abs(d_area))
        k = last + 1
    return out


class MemberLoads:
    """The loads of the module docstring for a members hull, water density and gravity (SI).

    Water kinematics are given at the hull's N water points (:attr:`MembersHull.layout`): member by
    member its stations, then its strip centres (A to B); ``surfaces`` (M,) is the surface z over
    each member (:meth:`surfaces`).
    """

    def __init__(self, hull: MembersHull, rho_kg_m3: float, g_m_s2: float):
        self.hull = hull
        rho, g = float(rho_kg_m3), float(g_m_s2)
        self.hydro = np.array([rho, g, math.cos(MAX_TILT_RAD)])
        members, layout = hull.members, hull.layout
        self.mf = np.zeros((len(members), mk.N_MF))
        self.mi = np.zeros((len(members), mk.N_MI), dtype=np.int64)
        rows = []
        for m, member in enumerate(members):
            self.mf[m, mk.M_A:mk.M_A + 3] = member.end_a_m - hull.cg_m
            self.mf[m, mk.M_E:mk.M_E + 3] = member.axis
            self.mf[m, mk.M_LEN] = member.length_m
            k, n = member.n_stations, member.n_strips
            top = n - 1 if member.axis[2] >= 0.0 else 0
            self.mi[m] = (len(rows), k, n, layout.first[m], layout.first[m] + k + top if n else 0)
            faces = _faces(member, rho)
            for i in range(k):
                rows.append((member.stations_m[i], member.diameters_m[i], member.ca[i], member.cd[i],
                             member.ca_end[i], member.cd_end[i], *faces[i]))
        self.st = np.array(rows, dtype=float).reshape(-1, mk.N_ST)

    @property
    def n_members(self) -> int:
        return self.mf.shape[0]

    def surfaces(self, elevation_m, elevation_rate_m_s=None, lead_s: float = 0.0) -> np.ndarray:
        """(M,) the surface z (m) over each member from the elevations (N,) at the water points (its
        strip nearest its upper end), moved by lead_s (s) on the rates (N,) if given; a number: that
        elevation everywhere."""
        if np.ndim(elevation_m) == 0:
            return np.full(self.n_members, float(elevation_m))
        index = self.mi[:, mk.I_SURF]
        out = np.asarray(elevation_m, dtype=float)[index]
        if elevation_rate_m_s is not None and lead_s:
            out = out + lead_s * np.asarray(elevation_rate_m_s, dtype=float)[index]
        return out

    def loads(self, position_m, rotation, velocity_m_s, omega_earth_rad_s, water_velocity_m_s,
              water_acceleration_m_s2, water_pressure_Pa, surfaces_m) -> HydroLoads:
        """The water loads (module docstring) on the hull in its displaced position: position_m (3,)
        CG; rotation R (3, 3); velocity_m_s (3,) CG velocity; omega_earth_rad_s (3,); water at the N
        points: velocity, acceleration (N, 3), dynamic pressure (N,); surfaces_m (M,) or one number.
        All earth frame, SI. HullStateError outside the model's range."""
        rotation = np.ascontiguousarray(rotation, dtype=float)
        x = np.asarray(position_m, dtype=float)
        surfaces = self.surfaces(surfaces_m) if np.ndim(surfaces_m) == 0 else np.asarray(surfaces_m, dtype=float)
        force, moment, added = np.empty(3), np.empty(3), np.empty((6, 6))
        status, member, length = mk.water_loads(
            self.hydro, self.mf, self.mi, self.st, np.ascontiguousarray(water_velocity_m_s, dtype=float),
            np.ascontiguousarray(water_acceleration_m_s2, dtype=float), np.asarray(water_pressure_Pa, dtype=float),
            surfaces, x, rotation, np.asarray(velocity_m_s, dtype=float), np.asarray(omega_earth_rad_s, dtype=float),
            force, moment, added)
        if status != mk.OK:
            self.raise_state_error(status, member, x, rotation, surfaces)
        return HydroLoads(force, moment, added, length)

    def water_points(self, position_m, rotation, surfaces_m) -> np.ndarray:
        """(N, 3) earth-frame water points (stations, then strip centres, member by member) for the CG
        at position_m (3,), rotation R (3, 3) and the surfaces (M,) or one number (m)."""
        rotation = np.ascontiguousarray(rotation, dtype=float)
        x = np.asarray(position_m, dtype=float)
        surfaces = self.surfaces(surfaces_m) if np.ndim(surfaces_m) == 0 else np.asarray(surfaces_m, dtype=float)
        points = np.empty((self.hull.n_points, 3))
        status, member, _ = mk.lay_member_points(self.hydro, self.mf, self.mi, self.st, surfaces, x, rotation, points)
        if status != mk.OK:
            self.raise_state_error(status, member, x, rotation, surfaces)
        return points

    def raise_state_error(self, status: int, member: int, position_m, rotation, surfaces_m, seabed_z_m=None):
        """Raise the HullStateError that a kernel's status (and the member it names) stands for."""
        if status == mk.DRY:
            raise HullStateError("the hull is out of the water: no member is wet")
        m = self.hull.members[member]
        e = np.asarray(rotation) @ m.axis
        a = np.asarray(position_m) + np.asarray(rotation) @ (m.end_a_m - self.hull.cg_m)
        b = a + m.length_m * e
        which = f"member {m.name!r}" if self.n_members > 1 else "hull"
        if status == mk.ON_SEABED:
            raise HullStateError(f"{which}: its lowest point z = {min(a[2], b[2]):.6g} m is on or below the seabed "
                                 f"z = {seabed_z_m:.6g} m")
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, abs(float(e[2]))))))
        surface = float(surfaces_m[member])
        if status == mk.TILTED:
            raise HullStateError(f"{which} tilt {tilt:.3g} deg from the vertical exceeds the model's "
                                 f"{math.degrees(MAX_TILT_RAD):.0f} deg where the surface (z = {surface:.6g} m) "
                                 "crosses it")
        if status == mk.FACE_CUT:
            lower = "A" if a[2] <= b[2] else "B"
            end = a if lower == "A" else b
            other = b if lower == "A" else a
            cut = "A" if abs(surface - a[2]) <= abs(surface - b[2]) else "B"
            if cut == lower:
                raise HullStateError(f"{which}: end {cut} at z = {end[2]:.6g} m with the surface at z = {surface:.6g} "
                                     "m: the hull is (partly) out of the water, the waterline reaches its end face")
            raise HullStateError(f"{which}: end {cut} at z = {other[2]:.6g} m with the surface at z = {surface:.6g} "
                                 "m: the surface cuts its top face (green water is outside the model)")
        raise HullStateError("the hull left the model's range")  # pragma: no cover - the statuses are the above
