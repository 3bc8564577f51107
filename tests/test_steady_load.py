"""A case's steady load (a rotor's mean thrust: ``steady_load`` in the system file, Hull.fmu's
``steady_force_*`` at ``steady_point_*``).

- In the hull's equations of motion: the change it makes to the accelerations of a tilted hull is
  the Newton-Euler solve of its force and its moment about the CG, (M + A) [dv/dt, alpha] = [F,
  (R r) x F], with the rigid-body mass and the members' added mass A.
- At rest: OC3-Hywind under an 800 kN thrust at the 90 m hub (RAFT's Fthrust) is in equilibrium
  where the restoring of the system without it, integrated along the path, balances the thrust.
- Bad input names the key.
"""
import numpy as np
import pytest

from moorcosim.fmus.hull.interface import build_hull, default_parameters, reference_members_hull
from moorcosim.fmus.hull.rigid_body import rotation_matrix
from moorcosim.orchestrator.analyses.equilibrium import solve_equilibrium
from moorcosim.orchestrator.analyses.periods import stiffness_matrix
from moorcosim.orchestrator.system.examples import system_path
from moorcosim.orchestrator.system.file import SystemFileError, loads_system

THRUST = """[cases.hs6_tp10]
steady_load.force_N = [800000.0, 0.0, 0.0]
steady_load.point_m = [0.0, 0.0, 90.0]
"""


def _oc3(case_text: str = THRUST) -> str:
    return system_path("oc3_hywind").read_text().replace("[cases.hs6_tp10]\n", case_text, 1)


def test_the_steady_load_enters_the_newton_euler_solve():
    force, point = np.array([3.0e6, -1.0e6, 2.0e5]), np.array([5.0, -2.0, 40.0])
    plain = default_parameters()
    loaded = dict(plain, **{f"steady_force_{a}": f for a, f in zip("xyz", force)},
                  **{f"steady_point_{a}": p for a, p in zip("xyz", point)})
    layout = reference_members_hull()
    model, rest = build_hull(plain, layout)
    with_load, _ = build_hull(loaded, layout)
    state = rest.copy()
    state[6:9] = (0.05, 0.1, 0.2)       # tilted, at rest (no gyroscopic term)
    dy, dy_loaded = model.derivative(state), with_load.derivative(state)
    rot = rotation_matrix(state[6:9])
    hull = model.hull
    mass6 = model.loads(state).added_mass.copy()
    mass6[:3, :3] += hull.mass_kg * np.eye(3)
    mass6[3:, 3:] += rot @ hull.inertia_kg_m2 @ rot.T
    arm = rot @ (point - hull.cg_m)
    expected = np.linalg.solve(mass6, np.r_[force, np.cross(arm, force)])
    change = np.r_[dy_loaded[3:6] - dy[3:6], rot @ (dy_loaded[9:12] - dy[9:12])]
    np.testing.assert_allclose(change, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())
    np.testing.assert_array_equal(dy_loaded[:3], dy[:3])   # positions' rates are the velocities


def test_oc3_under_its_rated_thrust_is_held_by_the_stiffness_along_its_path():
    """The thrust and its moment about the CG equal the restoring of the system without it,
    integrated along the straight path from rest to the equilibrium (Simpson's rule on the tangent
    stiffness at 0, q/2 and q: OC3's catenary spread softens then stiffens, 41.2, 36.0 and 39.6 kN/m
    in surge); the linearised answer K(0)^-1 f is within 10 % in pitch."""
    system = loads_system(_oc3(), "oc3_thrust.toml")
    q = solve_equilibrium(system, "hs6_tp10").offsets
    without = "hs6_tp10_h60"                                      # the same system without the thrust
    k0, k_half, k1 = (stiffness_matrix(system, without, s * q) for s in (0.0, 0.5, 1.0))
    f = np.zeros(6)
    f[0], f[4] = 8.0e5, 8.0e5 * (90.0 - system.hull.mass.cg_m[2])   # the force and its moment about the CG
    restoring = (k0 + 4.0 * k_half + k1) / 6.0 @ q
    assert restoring[0] == pytest.approx(f[0], rel=0.02)
    assert restoring[4] == pytest.approx(f[4], rel=0.02)
    assert q[4] == pytest.approx(np.linalg.solve(k0, f)[4], rel=0.10)
    assert q[0] > 15.0 and np.degrees(q[4]) > 4.0               # about 20.6 m and 5.6 deg


@pytest.mark.parametrize("case_text, message", [
    ("[cases.hs6_tp10]\nsteady_load.force_N = [8.0e5, 0.0]\n",
     "cases.hs6_tp10.steady_load.force_N = a list: must be a list of 3 numbers [x, y, z] in N"),
    ("[cases.hs6_tp10]\nsteady_load.point_m = [0.0, 0.0, 90.0]\n",
     "cases.hs6_tp10.steady_load.force_N: missing (the steady force, [Fx, Fy, Fz] in N, earth frame)"),
    ("[cases.hs6_tp10]\nsteady_load.thrust = 1.0\n", "cases.hs6_tp10.steady_load.thrust: unknown key"),
])
def test_a_bad_steady_load_is_named(case_text, message):
    with pytest.raises(SystemFileError) as error:
        loads_system(_oc3(case_text), "oc3.toml")
    assert any(p.startswith(message) for p in error.value.problems), error.value.problems
