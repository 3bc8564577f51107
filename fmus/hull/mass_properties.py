"""Rigid-body mass properties (mass, CG, inertia tensor) of a platform built from circular members.

SI units (m, kg, kg m2), earth frame right-handed with z up from still water. An inertia tensor is
about the body's own CG in earth-parallel axes, I = integral of ((r.r) E - r r^T) dm (so Ixy = -int x y dm).

Solid circular frustum of length H and density rho, radius r(s) = r_a + (r_b - r_a) s / H at the
distance s from end A, integrated as a stack of discs dm = rho pi r^2 ds, each carrying r^2/2 dm about
the axis and (r^2/4 + s^2) dm about a transverse axis through end A (e.g. Meriam & Kraige, Engineering
Mechanics: Dynamics, app. B, which gives the cylinder and cone as special cases)::

    V    = pi H (r_a^2 + r_a r_b + r_b^2) / 3
    S    = pi H^2 (r_a^2 + 2 r_a r_b + 3 r_b^2) / 12              first moment about A; s_c = S / V
    J_ax = pi H P4 / 10,   P4 = r_a^4 + r_a^3 r_b + r_a^2 r_b^2 + r_a r_b^3 + r_b^4
    J_A  = pi H P4 / 20 + pi H^3 (r_a^2 + 3 r_a r_b + 6 r_b^2) / 30    transverse, about A
    m = rho V,  I_ax = rho J_ax,  I_t = rho J_A - m s_c^2               (parallel axis to the CG)

In earth axes, with q the unit axis from A to B: I = I_t (E - q q^T) + I_ax q q^T.
A shell or ring is the outer minus the inner solid (superposition of V, S, J_ax, J_A).
Parts combine by the parallel-axis (Steiner) theorem: I_P = I_G + m ((d.d) E - d d^T), d = G - P.

:func:`member_mass_properties` follows the circular members of RAFT (WISDEM/RAFT,
``raft/raft_member.py``, ``Member.getInertia``, Apache-2.0); its rules are in its docstring.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..common.validation import InputError, check_range

__all__ = ["MassProperties", "frustum_shell", "member_mass_properties", "solid_frustum", "total"]


def _vec3(name: str, value) -> np.ndarray:
    v = np.asarray(value, dtype=float)
    if v.shape != (3,):
        raise InputError(name, value, "must be a vector of 3 coordinates (x, y, z)", "m")
    check_range(name, v, unit="m")
    return v


def _steiner(mass: float, d: np.ndarray) -> np.ndarray:
    """m ((d.d) E - d d^T) (3, 3): inertia of a point mass at offset d, kg m2."""
    return mass * (np.dot(d, d) * np.eye(3) - np.outer(d, d))


@dataclass(frozen=True, eq=False)
class MassProperties:
    """Mass (kg, >= 0), CG (3,) m in the earth frame, inertia (3, 3) kg m2 about the CG in earth axes."""

    mass_kg: float
    cg_m: np.ndarray
    inertia_kg_m2: np.ndarray

    def __post_init__(self):
        object.__setattr__(self, "mass_kg", float(check_range("mass_kg", float(self.mass_kg), 0.0, unit="kg")))
        object.__setattr__(self, "cg_m", _vec3("cg_m", self.cg_m).copy())
        inertia = np.array(self.inertia_kg_m2, dtype=float)
        if inertia.shape != (3, 3):
            raise InputError("inertia_kg_m2", inertia.shape, "must be a (3, 3) tensor", "kg m2")
        check_range("inertia_kg_m2", inertia, unit="kg m2")
        scale = max(float(np.abs(inertia).max()), 1e-300)
        if np.abs(inertia - inertia.T).max() > 1e-9 * scale:
            raise InputError("inertia_kg_m2", inertia.tolist(), "must be symmetric", "kg m2")
        object.__setattr__(self, "inertia_kg_m2", 0.5 * (inertia + inertia.T))
        self.cg_m.setflags(write=False)
        self.inertia_kg_m2.setflags(write=False)

    def __add__(self, other: MassProperties) -> MassProperties:
        """The two bodies as one rigid body (parallel axis); a zero-mass part adds only its own tensor."""
        if not isinstance(other, MassProperties):
            return NotImplemented
        mass = self.mass_kg + other.mass_kg
        cg = (self.mass_kg * self.cg_m + other.mass_kg * other.cg_m) / mass if mass > 0 else np.zeros(3)
        inertia = (self.inertia_kg_m2 + _steiner(self.mass_kg, self.cg_m - cg)
                   + other.inertia_kg_m2 + _steiner(other.mass_kg, other.cg_m - cg))
        return MassProperties(mass, cg, inertia)

    def inertia_about(self, point_m) -> np.ndarray:
        """Inertia tensor (3, 3) kg m2 about ``point_m`` (3,) m, earth axes: I_G + m ((d.d) E - d d^T)."""
        return self.inertia_kg_m2 + _steiner(self.mass_kg, self.cg_m - _vec3("point_m", point_m))

    def rotated_about_z(self, angle_rad) -> MassProperties:
        """The body turned by ``angle_rad`` (counter-clockwise seen from above) about the earth z axis
        through the origin: cg -> Rz cg, I -> Rz I Rz^T (RAFT's ``heading``, there in degrees)."""
        a = float(check_range("angle_rad", float(angle_rad), unit="rad"))
        c, s = np.cos(a), np.sin(a)
        rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return MassProperties(self.mass_kg, rz @ self.cg_m, rz @ self.inertia_kg_m2 @ rz.T)

    @classmethod
    def point(cls, mass_kg, position_m, inertia_kg_m2=None) -> MassProperties:
        """A mass (kg) at ``position_m`` (3,) m, optionally with its own inertia about its CG:
        (3,) principal moments in earth axes or a (3, 3) tensor, kg m2."""
        if inertia_kg_m2 is None:
            inertia = np.zeros((3, 3))
        else:
            inertia = np.asarray(inertia_kg_m2, dtype=float)
            if inertia.shape == (3,):
                inertia = np.diag(check_range("inertia_kg_m2", inertia, 0.0, unit="kg m2"))
            elif inertia.shape != (3, 3):
                raise InputError("inertia_kg_m2", inertia.shape, "must be (3,) principal moments or a (3, 3) "
                                 "tensor", "kg m2")
        return cls(mass_kg, _vec3("position_m", position_m), inertia)

    @classmethod
    def zero(cls) -> MassProperties:
        """No mass: the neutral element of ``+``."""
        return cls(0.0, np.zeros(3), np.zeros((3, 3)))


def total(parts) -> MassProperties:
    """Sum of an iterable of :class:`MassProperties` (parallel axis); zero for none."""
    result = MassProperties.zero()
    for part in parts:
        result = result + part
    return result


def _frustum_integrals(r_a: float, r_b: float, length: float) -> np.ndarray:
    """[V, S, J_ax, J_A] of a solid frustum per unit density (module docstring), m3, m4, m5, m5."""
    h = length
    p4 = r_a**4 + r_a**3 * r_b + r_a**2 * r_b**2 + r_a * r_b**3 + r_b**4
    return np.array([np.pi * h * (r_a**2 + r_a * r_b + r_b**2) / 3.0,
                     np.pi * h**2 * (r_a**2 + 2.0 * r_a * r_b + 3.0 * r_b**2) / 12.0,
                     np.pi * h * p4 / 10.0,
                     np.pi * h * p4 / 20.0 + np.pi * h**3 * (r_a**2 + 3.0 * r_a * r_b + 6.0 * r_b**2) / 30.0])


def _hollow(start: np.ndarray, axis: np.ndarray, length: float, d_out, d_in, rho: float) -> MassProperties:
    """Frustum of outer diameters d_out = (d_a, d_b) minus the coaxial frustum of diameters d_in, from
    ``start`` along the unit ``axis`` for ``length`` m, density rho kg/m3 (module docstring)."""
    if length <= 0.0 or rho == 0.0:
        return MassProperties.zero()
    vol, first, j_ax, j_a = rho * (_frustum_integrals(d_out[0] / 2, d_out[1] / 2, length)
                                   - _frustum_integrals(d_in[0] / 2, d_in[1] / 2, length))
    if vol <= 0.0:
        return MassProperties.zero()
    s_c = first / vol
    i_t = j_a - vol * s_c**2
    qq = np.outer(axis, axis)
    return MassProperties(vol, start + s_c * axis, i_t * (np.eye(3) - qq) + j_ax * qq)


def _axis(end_a_m, end_b_m) -> tuple[np.ndarray, np.ndarray, float]:
    a, b = _vec3("end_a_m", end_a_m), _vec3("end_b_m", end_b_m)
    length = float(np.linalg.norm(b - a))
    if length == 0.0:
        raise InputError("end_b_m", b.tolist(), "must differ from end_a_m (length > 0)", "m")
    return a, (b - a) / length, length


def solid_frustum(end_a_m, end_b_m, diameter_a_m, diameter_b_m, density_kg_m3) -> MassProperties:
    """Solid circular frustum (cylinder, cone) from end A to end B (3,) m, end diameters m, density kg/m3."""
    a, q, length = _axis(end_a_m, end_b_m)
    d = (check_range("diameter_a_m", float(diameter_a_m), 0.0, unit="m"),
         check_range("diameter_b_m", float(diameter_b_m), 0.0, unit="m"))
    rho = check_range("density_kg_m3", float(density_kg_m3), 0.0, unit="kg/m3")
    return _hollow(a, q, length, d, (0.0, 0.0), rho)


def frustum_shell(end_a_m, end_b_m, diameter_a_m, diameter_b_m, thickness_m, density_kg_m3) -> MassProperties:
    """Frustum shell: outer diameters d (m) minus the inner frustum of diameters d - 2t; ``thickness_m``
    radial wall thickness, scalar or (2,) at (A, B), m; density kg/m3."""
    a, q, length = _axis(end_a_m, end_b_m)
    d = np.array([check_range("diameter_a_m", float(diameter_a_m), 0.0, unit="m"),
                  check_range("diameter_b_m", float(diameter_b_m), 0.0, unit="m")])
    t = _per("thickness_m", thickness_m, 2, 0.0, "m")
    _check_thickness(t, d, "thickness_m", "diameter")
    rho = check_range("density_kg_m3", float(density_kg_m3), 0.0, unit="kg/m3")
    return _hollow(a, q, length, d, d - 2.0 * t, rho)


def _per(name: str, value, n: int, low, unit: str) -> np.ndarray:
    """A scalar or (n,) input as (n,) floats, each >= low (InputError naming ``name[i]``)."""
    v = np.asarray(value, dtype=float)
    if v.ndim == 0:
        check_range(name, float(v), low, unit=unit)
        return np.full(n, float(v))
    if v.shape != (n,):
        raise InputError(name, f"shape {v.shape}", f"must be a scalar or {n} values", unit)
    check_range(name, v, low, unit=unit)
    return v


def _check_thickness(t: np.ndarray, d: np.ndarray, name: str, d_name: str) -> None:
    for k in np.flatnonzero(t > d / 2.0):
        raise InputError(f"{name}[{k}]", float(t[k]), f"must be in [0, {d_name}/2 = {d[k] / 2:.6g}] m", "m", (int(k),))


def _inner_at(s: float, st: np.ndarray, d_in: np.ndarray, side: str) -> float:
    """Inner diameter at s along the axis, on the A side ('below') or the B side ('above') of a step."""
    j = int(np.searchsorted(st, s, side="left" if side == "below" else "right"))
    if j == 0 or j == len(st):
        return float(d_in[0] if j == 0 else d_in[-1])
    f = (s - st[j - 1]) / (st[j] - st[j - 1])
    return float(d_in[j - 1] + f * (d_in[j] - d_in[j - 1]))


def member_mass_properties(end_a_m, end_b_m, stations_m, diameters_m, thickness_m, shell_density_kg_m3,
                           fill_length_m=None, fill_density_kg_m3=None,
                           cap_stations_m=None, cap_thickness_m=None, cap_inner_diameter_m=None) -> MassProperties:
    """Shell, ballast and caps of a circular RAFT member from end A to end B (3,) m.

    ``stations_m`` (K,) m from A (0 ... length, non-decreasing; a repeated station is a step),
    ``diameters_m`` (K,) outer, ``thickness_m`` scalar or (K,) radial wall, linear between stations.
    Shell: a frustum shell per positive-length segment (none across a step), ``shell_density_kg_m3``.
    Fill: ``fill_length_m``, ``fill_density_kg_m3`` scalar or (K-1,) per segment: segment i holds a solid
    frustum from its A-side station for ``fill_length_m[i]`` m inside the shell's inner diameter (along the
    axis whatever the member's inclination, as RAFT: not a level free surface).
    Caps: ``cap_stations_m`` (C,) m from A, ``cap_thickness_m`` h and ``cap_inner_diameter_m`` (hole, 0 for a
    full disc) scalar or (C,); a ring of shell density filling the inner diameter of the shell, with the
    hole diameter given at the station and scaled in proportion to the shell's inner diameter elsewhere.
    As RAFT, a cap at the first station spans [s, s + h], at the last [s - h, s]; of two consecutive caps at
    one station (a step) the first spans [s - h, s], the second [s, s + h]; any other is centred,
    [s - h/2, s + h/2]. As RAFT, ballast and caps overlap (the fill is not shortened by a cap).
    Mass as RAFT (e6cb69e); where RAFT slips, this follows the geometry: a step adds no inertia (RAFT
    re-adds the previous segment's), step caps sit at their own centroid (RAFT: at the station) and take
    the inner diameter of their side of the step (RAFT indexes the stations by the cap's index).
    """
    a, q, length = _axis(end_a_m, end_b_m)
    st = np.asarray(stations_m, dtype=float)
    if st.ndim != 1 or len(st) < 2:
        raise InputError("stations_m", f"shape {st.shape}", "must be at least 2 stations", "m")
    n = len(st)
    check_range("stations_m", st, unit="m")
    tol = 1e-9 * length
    if abs(st[0]) > tol:
        raise InputError("stations_m[0]", float(st[0]), "must be 0 (end A)", "m", (0,))
    for k in np.flatnonzero(np.diff(st) < 0):
        raise InputError(f"stations_m[{k + 1}]", float(st[k + 1]), f"must be >= stations_m[{k}] = {st[k]:.6g}",
                         "m", (int(k) + 1,))
    if abs(st[-1] - length) > 1e-6 * length:
        raise InputError(f"stations_m[{n - 1}]", float(st[-1]), f"must be the member length {length:.6g}",
                         "m", (n - 1,))
    if np.ndim(diameters_m) == 0:
        raise InputError("diameters_m", diameters_m, f"must be {n} values, one per station", "m")
    d = _per("diameters_m", diameters_m, n, 0.0, "m")
    t = _per("thickness_m", thickness_m, n, 0.0, "m")
    _check_thickness(t, d, "thickness_m", "diameters_m")
    rho = check_range("shell_density_kg_m3", float(shell_density_kg_m3), 0.0, unit="kg/m3")
    d_in = d - 2.0 * t
    seg = np.diff(st)

    fill = _per("fill_length_m", 0.0 if fill_length_m is None else fill_length_m, n - 1, 0.0, "m")
    for i in np.flatnonzero(fill > seg + tol):
        raise InputError(f"fill_length_m[{i}]", float(fill[i]), f"must be in [0, {seg[i]:.6g}] m (segment length)",
                         "m", (int(i),))
    if fill_density_kg_m3 is None and np.any(fill > 0):
        raise InputError("fill_density_kg_m3", None, "must be given (kg/m3) when fill_length_m > 0", "kg/m3")
    rho_fill = _per("fill_density_kg_m3", 0.0 if fill_density_kg_m3 is None else fill_density_kg_m3, n - 1, 0.0,
                    "kg/m3")

    parts = []
    for i in range(n - 1):
        if seg[i] <= 0.0:
            continue
        start = a + st[i] * q
        parts.append(_hollow(start, q, seg[i], d[i:i + 2], d_in[i:i + 2], rho))
        lf = min(fill[i], seg[i])
        top = d_in[i] + (d_in[i + 1] - d_in[i]) * lf / seg[i]
        parts.append(_hollow(start, q, lf, (d_in[i], top), (0.0, 0.0), rho_fill[i]))

    if cap_stations_m is not None and np.size(cap_stations_m) > 0:
        cs = np.atleast_1d(np.asarray(cap_stations_m, dtype=float))
        if cs.ndim != 1:
            raise InputError("cap_stations_m", f"shape {cs.shape}", "must be a list of stations", "m")
        check_range("cap_stations_m", cs, 0.0, length + tol, unit="m")
        if cap_thickness_m is None:
            raise InputError("cap_thickness_m", None, "must be given (m) with cap_stations_m", "m")
        h = _per("cap_thickness_m", cap_thickness_m, len(cs), 0.0, "m")
        hole = _per("cap_inner_diameter_m", 0.0 if cap_inner_diameter_m is None else cap_inner_diameter_m,
                    len(cs), 0.0, "m")
        for i, s in enumerate(cs):
            parts.append(_cap(i, s, h[i], hole[i], cs, st, d_in, length, tol, a, q, rho))
    return total(parts)


def _cap(i, s, h, hole, cs, st, d_in, length, tol, a, q, rho) -> MassProperties:
    """Cap or bulkhead i of :func:`member_mass_properties` (the placement rules are in its docstring)."""
    if abs(s) <= tol:
        lo, hi = 0.0, h
    elif abs(s - length) <= tol:
        lo, hi = length - h, length
    elif s < h or s > length - h:
        raise InputError(f"cap_stations_m[{i}]", float(s), f"must be 0, {length:.6g} or in [{h:.6g}, "
                         f"{length - h:.6g}] m (cap_thickness_m[{i}] from the ends)", "m", (i,))
    elif i + 1 < len(cs) and abs(cs[i + 1] - s) <= tol:
        lo, hi = s - h, s
    elif i > 0 and abs(cs[i - 1] - s) <= tol:
        lo, hi = s, s + h
    else:
        lo, hi = s - h / 2.0, s + h / 2.0
    if hi - lo > length:
        raise InputError(f"cap_thickness_m[{i}]", float(h), f"must be <= the member length {length:.6g} m", "m", (i,))
    # the cap's faces: the shell's inner diameter on the cap's side of each face, the hole scaled with it
    d_lo, d_hi = _inner_at(lo, st, d_in, "above"), _inner_at(hi, st, d_in, "below")
    ref_lo = _inner_at(s, st, d_in, "above" if s <= lo else "below")
    ref_hi = _inner_at(s, st, d_in, "below" if s >= hi else "above")
    ref = min(ref_lo, ref_hi)
    if hole > ref + 1e-12 * max(ref, 1.0):
        raise InputError(f"cap_inner_diameter_m[{i}]", float(hole), f"must be in [0, {ref:.6g}] m (the shell's "
                         "inner diameter there)", "m", (i,))
    holes = (d_lo * hole / ref_lo if ref_lo > 0 else 0.0, d_hi * hole / ref_hi if ref_hi > 0 else 0.0)
    return _hollow(a + lo * q, q, hi - lo, (d_lo, d_hi), holes, rho)
