"""Hydrostatic and hydrodynamic loads on a spar over its instantaneous wetted length.

The hull is a circular cylinder of radius R, section area A_c = pi R^2, axis e (unit, earth frame,
pointing from the keel to the deck), keel centre k. The free surface at the hull is the horizontal
plane z = eta (eta held over a step, see :mod:`.hull_model`). The wetted length along the axis is

    L = (eta - k_z) / e_z                                     (axis from the keel to the surface)

and it is cut into n equal strips of length ds = L / n, laid afresh at every evaluation, with centres
at sigma_i = sigma_k + (i - 1/2) ds (i = 1..n) along the axis from the CG (sigma_k < 0 is the keel);
so the surface crossing is exact: there is never a partly wetted strip. The water kinematics of
strip i (velocity u, local acceleration a, from the waves FMU, Wheeler-stretched) are taken at its
centre. With P = I - e e^T (the part normal to the axis), per strip, earth frame:

    dF_i = [ (1 + Ca) rho A_c P a_i                           Froude-Krylov + diffraction (long wave)
           + 0.5 rho Cd D |P(u_i - v_i)| P(u_i - v_i)          drag on the relative normal velocity
           + rho g A_c P e_z                                    lateral hydrostatic pressure ] ds
           - Ca rho A_c P (dv/dt + alpha x r_i + omega x (omega x r_i)) ds         added mass

with v_i = v + omega x r_i and r_i = sigma_i e the arm from the CG (Morison et al. 1950; long-wave
Froude-Krylov force per unit length rho A_c a_n, e.g. Faltinsen, Sea Loads on Ships and Offshore
Structures, 1990, ch. 5). The acceleration terms of the added mass form the 6x6 matrix A that the
rigid-body solve keeps on the left-hand side; since the section is uniform, its blocks are the
exact integrals over the wetted length (S1 = int sigma, S2 = int sigma^2)::

    A_tt = Ca rho A_c L P + a33 e e^T     A_tr = -Ca rho A_c S1 [e]x
    A_rt = Ca rho A_c S1 [e]x             A_rr =  Ca rho A_c S2 P

The keel disc (centre k, velocity v_k, water u_k, a_k, dynamic pressure p_k) gets, along e,

    F_k = [ (-rho g k_z + p_k) A_c                              hydrostatic + Froude-Krylov pressure
          + a33 (a_k . e) + 0.5 rho Cd_heave A_c |w| w ] e      diffraction, heave drag, w = (u_k - v_k) . e
          - a33 e e^T (dv/dt + omega x (omega x r_k))           heave added mass (a33: :mod:`.spar`)

Hydrostatics. The lateral pressure term and the keel pressure together give, in still water, the
buoyancy rho g A_c L ez of the obliquely cut cylinder (its volume is exactly A_c L) acting on the
axis at mid-length. The pressure on the sloping cut at the waterline moves the centre of buoyancy
off the axis; that adds the waterplane moment

    M_wp = rho g I (1 + tan^2(alpha) / 2) (e x ez),   I = pi R^4 / 4,  cos(alpha) = e_z

(the rho g I_wp of linear hydrostatics, exact at every tilt for a plane cut that does not reach the
keel), so the total is the buoyancy of the exact submerged volume at its exact centroid
(:func:`submerged_cylinder`), not a linearised GM. In waves, the total pressure -rho g z + p_d
vanishes at the Wheeler-stretched surface, so these terms are integrated up to z = eta.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import hull_kernels as kernels
from .spar import Spar

__all__ = ["MorisonHull", "HydroLoads", "HeldWater", "HullStateError", "submerged_cylinder", "MAX_TILT_RAD"]

#: Largest tilt of the axis from the vertical that the model accepts, rad (60 deg).
MAX_TILT_RAD = math.radians(60.0)
_EZ = np.array([0.0, 0.0, 1.0])


class HullStateError(ValueError):
    """The hull reached a state outside the model's validity (out of the water, capsized, on the seabed)."""


class HydroLoads(NamedTuple):
    """Water loads on the hull (earth frame, about the CG).

    force_N : (3,) every water load except the added-mass acceleration terms, N.
    moment_Nm : (3,) their moment about the CG, N m.
    added_mass : (6, 6) A in [dv/dt, alpha] ordering: kg, kg m and kg m2 blocks.
    wetted_length_m : float, L along the axis from the keel to the surface, m.
    """

    force_N: np.ndarray
    moment_Nm: np.ndarray
    added_mass: np.ndarray
    wetted_length_m: float


def submerged_cylinder(radius_m: float, keel_m, axis, surface_z_m: float):
    """Exact volume (m3) and centroid (3,) m of a cylinder below the horizontal plane z = surface_z_m.

    keel_m: (3,) keel centre; axis: (3,) unit axis (e_z > 0). Valid while the plane cuts the axis
    above the keel and does not reach the keel disc (L > R tan(alpha)). With L the axis length to the
    plane, P = k + L e its crossing and ez_perp = ez - e_z e::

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


class MorisonHull:
    """The loads of the module docstring for one spar, water density and gravity, with n strips.

    rho_kg_m3, g_m_s2: water density and gravity (explicit, no defaults); n_strips >= 1.
    Water kinematics are given at n + 1 points: point 0 the keel centre, points 1..n the strip
    centres from the keel up (:meth:`water_points`).
    """

    def __init__(self, spar: Spar, rho_kg_m3: float, g_m_s2: float, n_strips: int):
        self.spar = spar
        self.n_strips = int(n_strips)
        rho, g = float(rho_kg_m3), float(g_m_s2)
        area = spar.section_area_m2
        self._rho_g = rho * g
        self._unit = (np.arange(self.n_strips) + 0.5) / self.n_strips    # strip centres / L
        self._keel_z = spar.keel_body_z_m                              # sigma of the keel, m (< 0)
        self._radius = spar.radius_m
        self._area = area
        self._ma = spar.ca * rho * area                                 # added mass per length, kg/m
        self._c_inertia = (1.0 + spar.ca) * rho * area                  # kg/m
        self._c_drag = 0.5 * rho * spar.cd * spar.diameter_m            # kg/m2
        self._c_keel_drag = 0.5 * rho * spar.cd_heave * area            # kg/m
        self._a33 = spar.keel_added_mass_kg(rho)                        # kg
        self._rho_g_area = rho * g * area                               # N/m
        self._rho_g_inertia = rho * g * spar.section_inertia_m4         # N m
        self._min_cos_tilt = math.cos(MAX_TILT_RAD)
        #: the same numbers as the compiled loads take them (order: hull_kernels' parameter indices)
        self.kernel_parameters = np.zeros(kernels.N_HYDRO_PARAMETERS)
        for index, value in ((kernels.KEEL_S, self._keel_z), (kernels.RADIUS, self._radius),
                             (kernels.MIN_COS_TILT, self._min_cos_tilt), (kernels.C_DRAG, self._c_drag),
                             (kernels.C_INERTIA, self._c_inertia), (kernels.RHO_G_AREA, self._rho_g_area),
                             (kernels.MA, self._ma), (kernels.RHO_G_INERTIA, self._rho_g_inertia),
                             (kernels.RHO_G, self._rho_g), (kernels.AREA, self._area), (kernels.A33, self._a33),
                             (kernels.C_KEEL_DRAG, self._c_keel_drag)):
            self.kernel_parameters[index] = value

    @property
    def keel_added_mass_kg(self) -> float:
        """a33 of the keel disc, kg."""
        return self._a33

    def wetted_length(self, position_m, rotation, surface_z_m: float) -> float:
        """L = (eta - k_z) / e_z, m, for CG position (3,), rotation R (3, 3) and surface z (m)."""
        cz = rotation[2, 2]
        keel_z = position_m[2] + self._keel_z * cz
        return self.checked_length(cz, keel_z, surface_z_m)

    def checked_length(self, cz: float, keel_z: float, surface_z: float) -> float:
        """Wetted length (m) for e_z = cz, keel z and surface z (m); HullStateError when the hull tilts more
        than MAX_TILT_RAD or the waterline reaches the keel (out of the water)."""
        if cz < self._min_cos_tilt:
            tilt = math.degrees(math.acos(max(-1.0, min(1.0, cz))))
            raise HullStateError(f"hull tilt {tilt:.3g} deg from the vertical exceeds the model's "
                                 f"{math.degrees(MAX_TILT_RAD):.0f} deg")
        length = (surface_z - keel_z) / cz
        tan_tilt = math.sqrt(max(0.0, 1.0 - cz * cz)) / cz
        if length <= self._radius * tan_tilt:
            raise HullStateError(f"keel at z = {keel_z:.6g} m with the surface at z = {surface_z:.6g} m: the "
                                 "hull is (partly) out of the water, the waterline reaches the keel")
        return length

    def water_points(self, position_m, rotation, surface_z_m: float) -> np.ndarray:
        """(n + 1, 3) earth-frame points where the water kinematics are needed: keel, then strip centres."""
        length = self.wetted_length(position_m, rotation, surface_z_m)
        return self.points_along_axis(position_m, rotation[:, 2], length)

    def points_along_axis(self, position_m, axis, wetted_length_m: float) -> np.ndarray:
        """(n + 1, 3) keel centre and strip centres for CG position (3,), axis (3,) and wetted length (m)."""
        points = np.empty((self.n_strips + 1, 3))
        x, e = np.asarray(position_m, dtype=float), np.asarray(axis, dtype=float)
        kernels.points_along_axis(x[0], x[1], x[2], e[0], e[1], e[2], self._keel_z, float(wetted_length_m), self._unit,
                                  points)
        return points

    def hold(self, strip_velocity_m_s, strip_acceleration_m_s2, keel_velocity_m_s, keel_acceleration_m_s2,
             keel_dynamic_pressure_Pa, surface_z_m: float) -> "HeldWater":
        """The water inputs, held over a step, in the form the compiled loads use.

        strip_velocity_m_s, strip_acceleration_m_s2: (n, 3) water at the strip centres (keel up);
        keel_velocity_m_s, keel_acceleration_m_s2: (3,), keel_dynamic_pressure_Pa: water at the keel
        centre; surface_z_m: eta at the hull. Earth frame, SI.
        """
        a_sum, a_unit_sum = kernels.strip_sums(self._unit, np.asarray(strip_acceleration_m_s2, dtype=float))
        return HeldWater(np.ascontiguousarray(strip_velocity_m_s, dtype=float), a_sum, a_unit_sum,
                         np.array(keel_velocity_m_s, dtype=float), np.array(keel_acceleration_m_s2, dtype=float),
                         float(keel_dynamic_pressure_Pa), float(surface_z_m))

    def loads(self, position_m, rotation, velocity_m_s, omega_earth_rad_s, strip_velocity_m_s,
              strip_acceleration_m_s2, keel_velocity_m_s, keel_acceleration_m_s2, keel_dynamic_pressure_Pa,
              surface_z_m: float) -> HydroLoads:
        """The water loads (module docstring) on the hull in its displaced position.

        position_m (3,) CG; rotation R (3, 3); velocity_m_s (3,) CG velocity; omega_earth_rad_s (3,);
        water as in :meth:`hold`. All earth frame, SI.
        """
        held = self.hold(strip_velocity_m_s, strip_acceleration_m_s2, keel_velocity_m_s, keel_acceleration_m_s2,
                         keel_dynamic_pressure_Pa, surface_z_m)
        force, moment, added = np.empty(3), np.empty(3), np.empty((6, 6))
        status, length = kernels.water_loads(self.kernel_parameters, self._unit, *held, float(position_m[2]),
                                             *(float(rotation[k][2]) for k in range(3)),
                                             *(float(c) for c in velocity_m_s), *(float(c) for c in omega_earth_rad_s),
                                             force, moment, added)
        if status != kernels.OK:  # raises HullStateError, naming the numbers
            self.checked_length(float(rotation[2][2]), float(position_m[2]) + self._keel_z * float(rotation[2][2]),
                                held.surface_z)
        return HydroLoads(force, moment, added, length)


class HeldWater(NamedTuple):
    """Water inputs held over a step (:meth:`MorisonHull.hold`), in the argument order of
    :func:`.hull_kernels.water_loads`."""

    strip_velocity: np.ndarray      # (n, 3): water velocity u_i at the strip centres, m/s
    a_sum: np.ndarray               # (3,) sum_i a_i, m/s2
    a_unit_sum: np.ndarray          # (3,) sum_i (i - 1/2)/n a_i, m/s2
    keel_velocity: np.ndarray       # (3,) m/s
    keel_acceleration: np.ndarray   # (3,) m/s2
    keel_pressure: float            # Pa
    surface_z: float                # m
