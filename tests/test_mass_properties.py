"""Mass properties of solids, shells and RAFT members (fmus/hull/mass_properties.py).

Every test checks against something the module does not compute itself: textbook closed forms of the
cylinder and cone (e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, app. B), a frustum built as the
difference of two cones, numerical quadrature over slices, point-mass algebra, symmetry, hand sums,
the published OC3-Hywind platform (Jonkman 2010, NREL/TP-500-47535) and the output of RAFT itself.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from moorcosim.fmus.common.validation import InputError
from moorcosim.fmus.hull.mass_properties import (
    MassProperties,
    frustum_shell,
    member_mass_properties,
    solid_frustum,
    total,
)

RHO = 7850.0


def _rot(theta, psi):
    """Rz(psi) Ry(theta): maps the local z axis to the axis inclined by theta from z at heading psi."""
    ct, st, cp, sp = math.cos(theta), math.sin(theta), math.cos(psi), math.sin(psi)
    ry = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    rz = np.array([[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry


def _assert_body(mp, mass, cg, inertia, rtol=1e-10):
    assert mp.mass_kg == pytest.approx(mass, rel=rtol)
    np.testing.assert_allclose(mp.cg_m, cg, rtol=0, atol=rtol * (1.0 + np.abs(cg).max()))
    np.testing.assert_allclose(mp.inertia_kg_m2, inertia, rtol=0, atol=rtol * np.abs(inertia).max())


# --- solids against closed forms -----------------------------------------------------------------
@pytest.mark.parametrize("theta, psi", [(0.0, 0.0), (0.7, 2.1), (math.pi / 2, -0.4), (math.pi, 0.0)])
def test_solid_cylinder(theta, psi):
    r, h, a = 1.3, 7.0, np.array([2.0, -1.0, -20.0])
    rot = _rot(theta, psi)
    mp = solid_frustum(a, a + h * rot[:, 2], 2 * r, 2 * r, RHO)
    m = RHO * math.pi * r**2 * h
    local = np.diag([m * (3 * r**2 + h**2) / 12, m * (3 * r**2 + h**2) / 12, m * r**2 / 2])
    _assert_body(mp, m, a + h / 2 * rot[:, 2], rot @ local @ rot.T)
    # about end A: m (3 r^2 + 4 h^2) / 12 transversely
    end = rot.T @ mp.inertia_about(a) @ rot
    assert end[0, 0] == pytest.approx(m * (3 * r**2 + 4 * h**2) / 12, rel=1e-12)


@pytest.mark.parametrize("theta, psi", [(0.0, 0.0), (1.1, 0.5)])
@pytest.mark.parametrize("apex_at_b", [True, False])
def test_solid_cone(theta, psi, apex_at_b):
    r, h, a = 2.0, 9.0, np.array([0.5, 3.0, -4.0])
    rot = _rot(theta, psi)
    b = a + h * rot[:, 2]
    base, apex = (a, b) if apex_at_b else (b, a)
    mp = solid_frustum(a, b, 2 * r if apex_at_b else 0.0, 0.0 if apex_at_b else 2 * r, RHO)
    m = RHO * math.pi * r**2 * h / 3
    cg = base + (apex - base) / 4                         # h/4 from the base
    i_t = 3 * m * (4 * r**2 + h**2) / 80                   # about the CG
    local = np.diag([i_t, i_t, 3 * m * r**2 / 10])
    _assert_body(mp, m, cg, rot @ local @ rot.T)
    at_apex = rot.T @ mp.inertia_about(apex) @ rot         # textbook: 3/5 m (r^2/4 + h^2)
    assert at_apex[0, 0] == pytest.approx(0.6 * m * (r**2 / 4 + h**2), rel=1e-12)


def test_frustum_is_big_cone_minus_small_cone():
    ra, rb, h = 3.0, 1.2, 5.0
    hc = h * ra / (ra - rb)                                # height of the full cone with base A
    cones = []                                             # (mass, cg z, I_t about own cg, I_ax)
    for r, z0, height in ((ra, 0.0, hc), (rb, h, hc - h)):
        m = RHO * math.pi * r**2 * height / 3
        cones.append((m, z0 + height / 4, 3 * m * (4 * r**2 + height**2) / 80, 3 * m * r**2 / 10))
    (m1, z1, t1, x1), (m2, z2, t2, x2) = cones
    m = m1 - m2
    zc = (m1 * z1 - m2 * z2) / m
    i_t = t1 + m1 * (z1 - zc) ** 2 - t2 - m2 * (z2 - zc) ** 2
    mp = solid_frustum([0, 0, 0], [0, 0, h], 2 * ra, 2 * rb, RHO)
    _assert_body(mp, m, [0, 0, zc], np.diag([i_t, i_t, x1 - x2]), rtol=1e-9)


def test_tapered_shell_against_quadrature():
    """Shell with tapering diameter and thickness, inclined, against slice integrals by scipy quad."""
    da, db, ta, tb, h = 8.0, 5.0, 0.05, 0.02, 12.0
    rot = _rot(0.3, 1.0)
    a = np.array([10.0, 0.0, -30.0])
    mp = frustum_shell(a, a + h * rot[:, 2], da, db, [ta, tb], RHO)
    ro = lambda s: (da + (db - da) * s / h) / 2
    ri = lambda s: ro(s) - (ta + (tb - ta) * s / h)
    dm = lambda s: RHO * math.pi * (ro(s) ** 2 - ri(s) ** 2)
    m = quad(dm, 0, h)[0]
    sc = quad(lambda s: dm(s) * s, 0, h)[0] / m
    i_ax = quad(lambda s: RHO * math.pi * (ro(s) ** 4 - ri(s) ** 4) / 2, 0, h)[0]
    i_t = quad(lambda s: RHO * math.pi * (ro(s) ** 4 - ri(s) ** 4) / 4 + dm(s) * (s - sc) ** 2, 0, h)[0]
    _assert_body(mp, m, a + sc * rot[:, 2], rot @ np.diag([i_t, i_t, i_ax]) @ rot.T, rtol=1e-9)


def test_thin_shell_limit():
    r, t, h = 4.0, 4e-4, 10.0                              # t / r = 1e-4
    mp = frustum_shell([0, 0, 0], [0, 0, h], 2 * r, 2 * r, t, RHO)
    r_mean = r - t / 2
    m = 2 * math.pi * r_mean * t * h * RHO                 # exact for a cylindrical shell
    assert mp.mass_kg == pytest.approx(m, rel=1e-9)
    assert mp.inertia_kg_m2[2, 2] == pytest.approx(m * r**2, rel=2e-4)          # thin wall: I = m r^2
    assert mp.inertia_kg_m2[0, 0] == pytest.approx(m * (r**2 / 2 + h**2 / 12), rel=2e-4)


# --- combination ----------------------------------------------------------------------------------
def test_two_point_masses():
    m1, m2 = 3.0, 5.0
    p1, p2 = np.array([1.0, 2.0, -3.0]), np.array([-2.0, 0.5, 4.0])
    both = MassProperties.point(m1, p1) + MassProperties.point(m2, p2)
    d = p2 - p1
    e = d / np.linalg.norm(d)
    mu = m1 * m2 / (m1 + m2)                               # reduced mass: I = mu |d|^2 (E - e e^T)
    _assert_body(both, m1 + m2, (m1 * p1 + m2 * p2) / (m1 + m2), mu * d @ d * (np.eye(3) - np.outer(e, e)))
    origin = both.inertia_about([0, 0, 0])                 # direct sum over the points
    direct = sum(m * (p @ p * np.eye(3) - np.outer(p, p)) for m, p in ((m1, p1), (m2, p2)))
    np.testing.assert_allclose(origin, direct, rtol=1e-12)
    assert both.inertia_kg_m2[0, 1] == pytest.approx(-(m1 * m2 / 8) * d[0] * d[1])  # Ixy = -sum m x y


def test_point_with_own_inertia_and_zero_parts():
    p = MassProperties.point(2.0, [1, 0, 0], [1.0, 2.0, 3.0])
    np.testing.assert_array_equal(p.inertia_kg_m2, np.diag([1.0, 2.0, 3.0]))
    for combined in (p + MassProperties.zero(), MassProperties.zero() + p, total([p]),
                     p + MassProperties.point(0.0, [50, 50, 50])):
        _assert_body(combined, 2.0, [1, 0, 0], np.diag([1.0, 2.0, 3.0]))
    assert total([]).mass_kg == 0.0
    with pytest.raises(AttributeError):
        p.mass_kg = 3.0                                    # frozen


def test_halves_add_up_to_the_whole():
    rot = _rot(0.9, -2.0)
    a = np.array([3.0, 4.0, -10.0])
    b, mid = a + 20 * rot[:, 2], a + 11 * rot[:, 2]
    whole = solid_frustum(a, b, 6.0, 2.0, RHO)
    d_mid = 6.0 + (2.0 - 6.0) * 11 / 20
    halves = solid_frustum(a, mid, 6.0, d_mid, RHO) + solid_frustum(mid, b, d_mid, 2.0, RHO)
    _assert_body(halves, whole.mass_kg, whole.cg_m, whole.inertia_kg_m2)
    # the same through member stations (the shell of a member is the sum of its segments)
    member = member_mass_properties(a, b, [0, 11, 20], [6.0, d_mid, 2.0], 0.04, RHO)
    shell = frustum_shell(a, b, 6.0, 2.0, 0.04, RHO)
    _assert_body(member, shell.mass_kg, shell.cg_m, shell.inertia_kg_m2)


def test_rotated_copies_are_axisymmetric():
    leg = solid_frustum([20.0, 3.0, -15.0], [26.0, -2.0, 8.0], 5.0, 3.0, RHO)   # off-axis and inclined
    turned = leg.rotated_about_z(math.pi / 2)
    np.testing.assert_allclose(turned.cg_m, [-leg.cg_m[1], leg.cg_m[0], leg.cg_m[2]], atol=1e-12)
    assert turned.inertia_kg_m2[0, 0] == pytest.approx(leg.inertia_kg_m2[1, 1])  # x and y swap
    three = total(leg.rotated_about_z(k * 2 * math.pi / 3) for k in range(3))
    scale = np.abs(three.inertia_kg_m2).max()
    assert three.mass_kg == pytest.approx(3 * leg.mass_kg)
    np.testing.assert_allclose(three.cg_m[:2], 0.0, atol=1e-12)
    assert three.cg_m[2] == pytest.approx(leg.cg_m[2])
    assert three.inertia_kg_m2[0, 0] == pytest.approx(three.inertia_kg_m2[1, 1], rel=1e-12)
    np.testing.assert_allclose(three.inertia_kg_m2[~np.eye(3, dtype=bool)], 0.0, atol=1e-12 * scale)


# --- members: fill and caps -----------------------------------------------------------------------
def test_half_filled_cylinder():
    d, t, length, rho_fill = 6.0, 0.03, 20.0, 1025.0
    a, b = np.array([0, 0, -30.0]), np.array([0, 0, -10.0])
    mp = member_mass_properties(a, b, [0, length], [d, d], t, RHO, length / 2, rho_fill)
    r_o, r_i = d / 2, d / 2 - t
    m_shell = RHO * math.pi * (r_o**2 - r_i**2) * length
    m_fill = rho_fill * math.pi * r_i**2 * length / 2
    z = (m_shell * -20.0 + m_fill * -25.0) / (m_shell + m_fill)
    assert mp.mass_kg == pytest.approx(m_shell + m_fill, rel=1e-12)
    np.testing.assert_allclose(mp.cg_m, [0, 0, z], atol=1e-12)
    # and the axial moment, both parts about the same axis
    assert mp.inertia_kg_m2[2, 2] == pytest.approx(m_shell * (r_o**2 + r_i**2) / 2 + m_fill * r_i**2 / 2)


def test_caps_placement():
    """End caps inside the ends, a centred bulkhead and the two caps at a step (RAFT's rules)."""
    h = 0.1
    mp = member_mass_properties([0, 0, 0], [0, 0, 30], [0, 10, 10, 30], [8, 8, 4, 4], 0.05, RHO,
                                cap_stations_m=[0, 10, 10, 20, 30], cap_thickness_m=h,
                                cap_inner_diameter_m=[0, 4, 0, 1, 0])
    shell = member_mass_properties([0, 0, 0], [0, 0, 30], [0, 10, 10, 30], [8, 8, 4, 4], 0.05, RHO)
    disc = lambda d_out, d_in: RHO * math.pi * (d_out**2 - d_in**2) / 4 * h
    caps = [(disc(7.9, 0), h / 2), (disc(7.9, 4), 10 - h / 2), (disc(3.9, 0), 10 + h / 2),
            (disc(3.9, 1), 20.0), (disc(3.9, 0), 30 - h / 2)]
    m = shell.mass_kg + sum(c[0] for c in caps)
    z = (shell.mass_kg * shell.cg_m[2] + sum(c[0] * c[1] for c in caps)) / m
    assert mp.mass_kg == pytest.approx(m, rel=1e-12)
    assert mp.cg_m[2] == pytest.approx(z, rel=1e-12)


def test_oc3_hywind_spar():
    """RAFT's designs/OC3spar.yaml (WISDEM/RAFT, Apache-2.0), member center_spar: rA (0,0,-120),
    rB (0,0,10), stations [-120,-12,-4,10] (0, 108, 116, 130 m from A), d [9.4,9.4,6.5,6.5], t 0.027,
    rho_shell 8500, l_fill [52.9,0,0], rho_fill [1800,0,0], cap_stations [-120], cap_t [0.2], cap_d_in [0]."""
    mp = member_mass_properties([0, 0, -120], [0, 0, 10], [0, 108, 116, 130], [9.4, 9.4, 6.5, 6.5], 0.027, 8500.0,
                                [52.9, 0, 0], [1800.0, 0, 0], [0.0], [0.2], [0.0])
    # 1) RAFT itself (WISDEM/RAFT e6cb69e, Member.getInertia on that member, run outside this repo):
    assert mp.mass_kg == pytest.approx(7489867.004329976, rel=1e-12)
    assert mp.cg_m[2] == pytest.approx(-89.912925259, abs=1e-8)
    assert mp.inertia_kg_m2[0, 0] == pytest.approx(3.7565935403e9, rel=1e-9)
    assert mp.inertia_kg_m2[2, 2] == pytest.approx(9.0052342646e7, rel=1e-9)
    # 2) the published platform, Jonkman (2010), NREL/TP-500-47535, table "Floating platform structural
    # properties": mass incl. ballast, CM below SWL, roll and yaw inertia about the CM.
    m_pub, z_pub, roll_pub, yaw_pub = 7466330.0, -89.9155, 4229230000.0, 164230000.0
    dev = {"mass": mp.mass_kg / m_pub - 1, "cg_z_m": mp.cg_m[2] - z_pub,
           "roll": mp.inertia_kg_m2[0, 0] / roll_pub - 1, "yaw": mp.inertia_kg_m2[2, 2] / yaw_pub - 1}
    print("OC3 deviations from Jonkman (2010):", {k: f"{v:+.4g}" for k, v in dev.items()})
    assert abs(dev["mass"]) < 0.01
    # l_fill is given to 0.1 m: +-0.05 m of 1800 kg/m3 ballast moves the CG by +-0.02 m
    assert abs(dev["cg_z_m"]) < 0.02
    assert mp.inertia_kg_m2[0, 0] == pytest.approx(mp.inertia_kg_m2[1, 1])
    # Yaw: every mass lies within r = 4.7 m, so I_zz <= m 4.7^2. The published value is that bound
    # (all mass at the outer wall, 0.4 % off), whereas the YAML's ballast is a solid slug (m r^2 / 2):
    # RAFT's description gives 45 % less by construction, so only the bound is asserted.
    assert yaw_pub == pytest.approx(m_pub * 4.7**2, rel=0.01)
    assert mp.inertia_kg_m2[2, 2] <= mp.mass_kg * 4.7**2
    # Roll: the YAML (a steel tube plus one ballast slug sized for mass and CG) carries no information
    # on how the real ballast and outfitting are distributed, and gives 11 % less than published; the
    # agreement with RAFT above is the check of the formulas. The bound below only guards a gross change.
    assert abs(dev["roll"]) < 0.15


def test_oc4_offset_column_step_caps():
    """RAFT's designs/OC4semi.yaml member offset_column (heading 0): a 24 m base to 12 m column step at
    -14 m, with a ring (d_in 12) below and a disc above the step, ballast in the base and the column."""
    h = 0.06
    mp = member_mass_properties([28.86, 0, -20], [28.86, 0, 12], [0, 6, 6, 32], [24, 24, 12, 12], 0.06, 7850.0,
                                [5.0418, 0, 7.77], [1025.0, 0, 1025.0], [0, 6, 6, 32], [h] * 4, [0, 12, 0, 0])
    # RAFT (e6cb69e, Member.getInertia) gives the mass 4342314.835750721 kg and CG z -13.814011492 m. RAFT
    # puts both step caps' CG at the step itself although their geometry lies h below / h above it; here
    # they sit at their own centroids, h/2 below and above, so the CG differs by (m_disc - m_ring) h/2 / m.
    m_ring = 7850.0 * math.pi * (23.88**2 - 12**2) / 4 * h
    m_disc = 7850.0 * math.pi * 11.88**2 / 4 * h
    assert mp.mass_kg == pytest.approx(4342314.835750721, rel=1e-12)
    assert mp.cg_m[2] == pytest.approx(-13.814011492 + (m_disc - m_ring) * h / 2 / mp.mass_kg, abs=1e-8)
    np.testing.assert_allclose(mp.cg_m[:2], [28.86, 0.0], atol=1e-12)


# --- bad input ------------------------------------------------------------------------------------
SPAR = {"end_a_m": [0, 0, -120], "end_b_m": [0, 0, 10], "stations_m": [0, 108, 116, 130],
        "diameters_m": [9.4, 9.4, 6.5, 6.5], "thickness_m": 0.027, "shell_density_kg_m3": 8500.0,
        "fill_length_m": [52.9, 0, 0], "fill_density_kg_m3": [1800, 0, 0],
        "cap_stations_m": [0.0], "cap_thickness_m": [0.2], "cap_inner_diameter_m": [0.0]}


@pytest.mark.parametrize("change, field", [
    ({"end_b_m": [0, 0, -120]}, "end_b_m"),
    ({"end_a_m": [0, math.nan, -120]}, "end_a_m[1]"),
    ({"stations_m": [1, 108, 116, 130]}, "stations_m[0]"),
    ({"stations_m": [0, 116, 108, 130]}, "stations_m[2]"),
    ({"stations_m": [0, 108, 116, 120]}, "stations_m[3]"),
    ({"diameters_m": [9.4, 9.4, 6.5]}, "diameters_m"),
    ({"diameters_m": [9.4, -9.4, 6.5, 6.5]}, "diameters_m[1]"),
    ({"thickness_m": [0.027, 0.027, 3.3, 0.027]}, "thickness_m[2]"),
    ({"shell_density_kg_m3": -1.0}, "shell_density_kg_m3"),
    ({"fill_length_m": [108.5, 0, 0]}, "fill_length_m[0]"),
    ({"fill_density_kg_m3": None}, "fill_density_kg_m3"),
    ({"cap_stations_m": [0.1]}, "cap_stations_m[0]"),
    ({"cap_stations_m": [131.0]}, "cap_stations_m[0]"),
    ({"cap_inner_diameter_m": [9.4]}, "cap_inner_diameter_m[0]"),
])
def test_bad_member_input_names_the_field(change, field):
    with pytest.raises(InputError) as info:
        member_mass_properties(**{**SPAR, **change})
    assert info.value.field == field
    assert "must" in str(info.value)


def test_bad_solid_and_body_input():
    with pytest.raises(InputError, match="thickness_m"):
        frustum_shell([0, 0, 0], [0, 0, 1], 1.0, 1.0, 0.6, RHO)
    with pytest.raises(InputError, match="diameter_b_m"):
        solid_frustum([0, 0, 0], [0, 0, 1], 1.0, math.inf, RHO)
    with pytest.raises(InputError, match="mass_kg"):
        MassProperties.point(-1.0, [0, 0, 0])
    with pytest.raises(InputError, match="inertia_kg_m2"):
        MassProperties.point(1.0, [0, 0, 0], [[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(InputError, match="position_m"):
        MassProperties.point(1.0, [0, 0])
