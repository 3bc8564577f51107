"""Geometry, mass properties and Morison coefficients of a spar (a uniform vertical circular cylinder).

Frames (``docs/conventions.md``). Earth frame: z up from still water, origin above the undisplaced
centreline. Body frame: origin at the centre of gravity (CG), which lies on the hull's axis; body z
along the axis towards the deck; at rest (zero Euler angles) the body axes are parallel to the
earth axes and the CG is at (0, 0, ``cg_z_m``) with the keel at z = -``draft_m`` (the design draft).

The hull is modelled from the keel up; its freeboard is not needed (nothing is applied above the
water) and the hull is taken to stand out of the water at every instant.

Added mass in heave. The strips of :mod:`.member_loads` carry added mass normal to the axis only;
along the axis the keel disc carries ``a33 = ca_heave rho D^3 / 6``. rho D^3 / 6 = (4/3) rho R^3 is
half the added mass (8/3) rho R^3 of a thin disc moving broadside in unbounded fluid (Newman,
Marine Hydrodynamics, 1977, sec. 4.13; DNV-RP-C205 (2021) table A-2): only the keel face of the
disc is in contact with the water, the hull above it blocking the flow on its other side. The full
disc value rho D^3 / 3 counts both faces and is an upper bound; a panel (potential-flow) result for
the actual hull would replace ``ca_heave``. For the reference spar a33 = 1.14e7 kg, 4.4 % of the
spar's mass: it lengthens the heave period by 2.2 % (4.3 % with rho D^3 / 3).

Yaw inertia. Not published; the default ``gyration_yaw_m = D / (2 sqrt 2) = 14.33 m`` is that of a
uniform solid cylinder (reasons in :mod:`.interface`). Yaw is not excited by collinear long-crested
waves and current on this axisymmetric hull; it enters through the gyroscopic terms only.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite, check_integer, check_positive, check_range

from .members import Member, MembersHull

__all__ = ["Spar", "FAIRLEAD_RADIUS_TOLERANCE_M", "free_floating_draft_m"]

#: A fairlead counts as on the hull's surface when its distance from the centreline is D/2 within this.
FAIRLEAD_RADIUS_TOLERANCE_M = 1e-3


@dataclass(frozen=True, eq=False)
class Spar:
    """A spar hull: uniform circular cylinder, CG on its axis; SI units (see the module docstring).

    Attributes
    ----------
    diameter_m : float, hull diameter D, m, > 0.
    draft_m : float, design draft (keel depth at rest), m, > 0.
    mass_kg : float, mass including entrapped water and ballast, kg, > 0.
    cg_z_m : float, z of the CG at rest (earth frame), m, above the keel (> -draft_m).
    gyration_pitch_m : float, radius of gyration about the CG in roll and pitch, m, > 0.
    gyration_yaw_m : float, radius of gyration about the axis (yaw), m, > 0.
    fairleads_m : (k, 3) fairlead positions at rest (earth frame), m: on the hull surface,
        sqrt(x^2 + y^2) = D/2 within 1 mm, -draft_m <= z <= 0.
    ca : float, transverse added-mass coefficient of the strips, >= 0.
    cd : float, transverse drag coefficient of the strips (on D), >= 0.
    cd_heave : float, drag coefficient of the keel disc along the axis (on the section area), >= 0.
    ca_heave : float, heave added mass of the keel disc as a multiple of rho D^3 / 6, >= 0.
    """

    diameter_m: float
    draft_m: float
    mass_kg: float
    cg_z_m: float
    gyration_pitch_m: float
    gyration_yaw_m: float
    fairleads_m: np.ndarray
    ca: float = 1.0
    cd: float = 0.6
    cd_heave: float = 3.0
    ca_heave: float = 1.0

    def __post_init__(self):
        check_positive("diameter_m", self.diameter_m, "m")
        check_positive("draft_m", self.draft_m, "m")
        check_positive("mass_kg", self.mass_kg, "kg")
        check_range("cg_z_m", self.cg_z_m, -float(self.draft_m), None, low_inclusive=False, unit="m")
        check_positive("gyration_pitch_m", self.gyration_pitch_m, "m")
        check_positive("gyration_yaw_m", self.gyration_yaw_m, "m")
        for name in ("ca", "cd", "cd_heave", "ca_heave"):
            check_range(name, getattr(self, name), 0.0, None, unit="1")
        fairleads = np.array(self.fairleads_m, dtype=float)
        if fairleads.ndim != 2 or fairleads.shape[1] != 3:
            raise InputError("fairleads_m", fairleads.shape, "must be an array of shape (k, 3)")
        check_finite("fairleads_m", fairleads, "m")
        radius = np.hypot(fairleads[:, 0], fairleads[:, 1])
        for i, r in enumerate(radius):
            if abs(r - 0.5 * self.diameter_m) > FAIRLEAD_RADIUS_TOLERANCE_M:
                raise InputError(f"fairlead_radius_m[{i}]", float(r),
                                 f"must be D/2 = {0.5 * self.diameter_m:.6g} m within {FAIRLEAD_RADIUS_TOLERANCE_M:g} "
                                 "m (on the hull surface)", "m", (i,))
        for i, z in enumerate(fairleads[:, 2]):
            if not -self.draft_m <= z <= 0.0:
                raise InputError(f"fairleads_m[{i},2]", float(z),
                                 f"must be in [{-self.draft_m:.6g}, 0] m (on the submerged hull)", "m", (i, 2))
        fairleads.setflags(write=False)
        object.__setattr__(self, "fairleads_m", fairleads)
        for name in ("diameter_m", "draft_m", "mass_kg", "cg_z_m", "gyration_pitch_m", "gyration_yaw_m",
                     "ca", "cd", "cd_heave", "ca_heave"):
            object.__setattr__(self, name, float(getattr(self, name)))

    # -- derived geometry ------------------------------------------------------------------------
    @property
    def radius_m(self) -> float:
        """R = D / 2, m."""
        return 0.5 * self.diameter_m

    @property
    def section_area_m2(self) -> float:
        """Cross-section area A_c = pi D^2 / 4, m2."""
        return 0.25 * math.pi * self.diameter_m ** 2

    @property
    def section_inertia_m4(self) -> float:
        """Second moment of area of the section about a diameter, I = pi R^4 / 4, m4 (waterplane, upright)."""
        return 0.25 * math.pi * self.radius_m ** 4

    @property
    def keel_body_z_m(self) -> float:
        """Body-frame z of the keel centre (on the axis, below the CG), m, < 0."""
        return -self.draft_m - self.cg_z_m

    @property
    def fairleads_body_m(self) -> np.ndarray:
        """(k, 3) fairlead positions in the body frame (origin at the CG), m."""
        return self.fairleads_m - np.array([0.0, 0.0, self.cg_z_m])

    @property
    def inertia_body_kg_m2(self) -> np.ndarray:
        """(3,) principal moments of inertia about the CG in the body frame, m k^2, kg m2."""
        kp, ky = self.gyration_pitch_m, self.gyration_yaw_m
        return self.mass_kg * np.array([kp * kp, kp * kp, ky * ky])

    def keel_added_mass_kg(self, rho_kg_m3: float) -> float:
        """Heave added mass of the keel disc, a33 = ca_heave rho D^3 / 6, kg (module docstring)."""
        return self.ca_heave * rho_kg_m3 * self.diameter_m ** 3 / 6.0

    def as_members(self, n_strips: int) -> MembersHull:
        """The spar as a members hull of one member with ``n_strips`` strips (module docstring).

        The member runs from the keel (0, 0, -draft) up to (0, 0, +draft): the spar is taken to stand
        out of the water at every instant, so its top never wets. Its end coefficients are the keel
        disc's: cd_end = cd_heave, and ca_end = ca_heave (2 / pi), since a member's end added mass is
        ca_end rho pi D^3 / 12 (:mod:`.members`) and the keel's ca_heave rho D^3 / 6.
        """
        member = Member("spar", (0.0, 0.0, -self.draft_m), (0.0, 0.0, self.draft_m), (0.0, 2.0 * self.draft_m),
                        (self.diameter_m, self.diameter_m), ca=self.ca, cd=self.cd,
                        ca_end=self.ca_heave * 2.0 / math.pi, cd_end=self.cd_heave,
                        n_strips=check_integer("n_strips", n_strips, low=1))
        return MembersHull((member,), self.mass_kg, (0.0, 0.0, self.cg_z_m), np.diag(self.inertia_body_kg_m2),
                           self.fairleads_m)


def free_floating_draft_m(spar: Spar, rho_kg_m3: float) -> float:
    """Draft of the upright spar floating freely in still water: m = rho A_c T, T = m / (rho A_c), m."""
    check_positive("rho_kg_m3", rho_kg_m3, "kg/m3")
    return spar.mass_kg / (rho_kg_m3 * spar.section_area_m2)
