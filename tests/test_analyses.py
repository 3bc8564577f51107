"""The system analyses: static equilibrium against the spec's figures, and the three analyses on the master.

Runs are 20 s of the reference sea with a 5 s ramp (so the waves act) instead of 400 s.
"""
import dataclasses

import numpy as np
import pytest

from moorcosim.orchestrator.analyses.analysis import run_analysis
from moorcosim.orchestrator.analyses.equilibrium import DOFS, EquilibriumError, solve_equilibrium
from moorcosim.orchestrator.analyses.line_driver import drive_line, reference_dynamic_line
from moorcosim.orchestrator.system.file import load_system

DURATION_S = 20.0
SYSTEM = load_system("examples/jip_spar.toml")
SHORT = dataclasses.replace(SYSTEM, analysis=dataclasses.replace(SYSTEM.analysis, ramp_s=5.0))


def with_macro_step(system, h_s):
    return dataclasses.replace(system, analysis=dataclasses.replace(system.analysis, macro_step_s=h_s))


def with_current(case, speed_m_s):
    return dataclasses.replace(case, current=dataclasses.replace(case.current, speed_m_s=speed_m_s))


@pytest.fixture(scope="module")
def quasi_static(fmu_dir):
    return run_analysis(SHORT, "waves", "quasi_static", DURATION_S, fmu_dir)


# ------------------------------------------------------------------------------ equilibrium
def test_without_current_the_spar_sits_about_1_7_m_deeper_than_design_draft():
    eq = solve_equilibrium(SYSTEM, "waves")
    assert eq.heave_m == pytest.approx(-1.7, abs=0.2)           # spec: ~1.7 m deeper (CG moves down)
    assert abs(eq.surge_m) < 1e-6 and abs(eq.pitch_rad) < 1e-9
    np.testing.assert_allclose(eq.fairlead_tensions_N, eq.fairlead_tensions_N[0], rtol=1e-9)
    # the lowered fairleads hang the lines a little slacker than the 1.37e7 N pretension
    assert 0.99 * 1.37e7 < eq.fairlead_tensions_N[0] < 1.37e7
    # heave balance: buoyancy of the deeper draft - weight = the lines' downward pull
    h, env = SYSTEM.hull, SYSTEM.environment
    buoyancy_N = env.rho_kg_m3 * env.g_m_s2 * np.pi * h.diameter_m ** 2 / 4 * (h.draft_m - eq.heave_m)
    assert buoyancy_N - h.mass_kg * env.g_m_s2 == pytest.approx(-eq.fairlead_forces_N[:, 2].sum(), rel=1e-9)


def test_the_current_pushes_the_spar_about_58_m_downstream():
    eq = solve_equilibrium(SYSTEM, "waves_current")
    assert eq.surge_m == pytest.approx(58.0, abs=3.0)          # docs/hull-members.md: hull drag against the lines
    assert abs(eq.pitch_rad) < 0.01
    f1 = eq.fairlead_forces_N[0]
    assert f1[0] < 0 and f1[2] < 0                              # line 1 pulls upstream (-x) and down
    still = solve_equilibrium(SYSTEM, "waves")
    assert eq.fairlead_tensions_N[0] > still.fairlead_tensions_N[0] > eq.fairlead_tensions_N[2]
    # the six-unknown solve gives the same in-plane pose, out-of-plane offsets zero
    full = solve_equilibrium(SYSTEM, "waves_current", dofs=DOFS)
    np.testing.assert_allclose(full.offsets[[0, 2, 4]], eq.offsets[[0, 2, 4]], rtol=1e-7, atol=1e-9)
    assert np.all(np.abs(full.offsets[[1, 3, 5]]) < 1e-9)


def test_the_dynamic_lines_own_current_drag_moves_the_equilibrium_downstream():
    # the finite-element lines carry the current's drag, the catenaries none: the spar of a
    # dynamic analysis rests further downstream, line 1 tauter and line 3 slacker
    catenary = solve_equilibrium(SYSTEM, "waves_current")
    fe = solve_equilibrium(SYSTEM, "waves_current", line_model="finite_elements")
    assert fe.surge_m > catenary.surge_m + 5.0
    assert fe.fairlead_tensions_N[0] > catenary.fairlead_tensions_N[0]
    assert fe.fairlead_tensions_N[2] < catenary.fairlead_tensions_N[2]
    still = solve_equilibrium(SYSTEM, "waves", line_model="finite_elements")  # no current: the same pose
    np.testing.assert_allclose(still.offsets, solve_equilibrium(SYSTEM, "waves").offsets, atol=2e-3)


def test_the_coupled_run_in_current_starts_at_rest(fmu_dir):
    # still water (Hs 1e-9 m) and the 1.3 m/s current: from the finite-element equilibrium the
    # coupled system stays put (from the catenary one it would start to drift by ~0.4 m in 20 s)
    case = SHORT.case("waves_current")
    still = dataclasses.replace(case, sea=dataclasses.replace(case.sea, hs_m=1e-9))
    r = run_analysis(SHORT, still, "coupled", DURATION_S, fmu_dir)
    assert np.max(np.abs(r.surge_m - r.surge_m[0])) < 0.02
    assert np.max(np.abs(r.fairlead_tension_N[:, 0] - r.fairlead_tension_N[0, 0])) < 2e4


def test_an_equilibrium_out_of_reach_is_a_clear_error():
    with pytest.raises(EquilibriumError, match="waves_current"):
        solve_equilibrium(SYSTEM, with_current(SYSTEM.case("waves_current"), 12.0))


# ------------------------------------------------------------------------------ the analyses
@pytest.mark.parametrize("analysis", ["quasi_static", "decoupled", "coupled"])
def test_each_analysis_runs_from_the_equilibrium_with_finite_results(fmu_dir, quasi_static, analysis):
    r = quasi_static if analysis == "quasi_static" else run_analysis(SHORT, "waves", analysis, DURATION_S, fmu_dir,
                                                                     motion=quasi_static)
    n = int(round(DURATION_S / SHORT.analysis.macro_step_s)) + 1
    assert r.time_s.shape == r.surge_m.shape == (n,) and r.fairlead_tension_N.shape == (n, 4)
    assert r.fairlead_m.shape == (n, 4, 3)
    for a in (r.surge_m, r.heave_m, r.pitch_rad, r.fairlead_tension_N, r.fairlead_m):
        assert np.all(np.isfinite(a))
    eq = r.equilibrium
    assert r.surge_m[0] == pytest.approx(eq.surge_m, abs=1e-9) and r.heave_m[0] == pytest.approx(eq.heave_m)
    np.testing.assert_allclose(r.fairlead_m[0], eq.fairleads_m, atol=1e-9)
    # the finite-element line's static tension is within 0.1 % of the catenary's
    np.testing.assert_allclose(r.fairlead_tension_N[0], eq.fairlead_tensions_N, rtol=1e-3)
    assert 0.5 < np.ptp(r.surge_m) < 10.0                       # the waves act
    assert np.all(r.fairlead_tension_N > 5e6)


def test_coupled_with_quasi_static_lines_is_the_quasi_static_analysis(fmu_dir, quasi_static):
    r = run_analysis(SHORT, "waves", "coupled", DURATION_S, fmu_dir, line_mode="quasi_static")
    for name in ("surge_m", "heave_m", "pitch_rad", "fairlead_tension_N", "fairlead_m"):
        np.testing.assert_allclose(getattr(r, name), getattr(quasi_static, name), rtol=1e-9, atol=1e-12)


def test_decoupled_tensions_equal_the_standalone_driver_for_the_same_motion(fmu_dir, quasi_static):
    """The de-coupled lines get waves at their top nodes, the driver none: compare in still water
    (Hs = 1e-9 m), the motion being the quasi-static run's in waves."""
    case = SHORT.case("waves")
    still = dataclasses.replace(case, sea=dataclasses.replace(case.sea, hs_m=1e-9))
    r = run_analysis(SHORT, still, "decoupled", DURATION_S, fmu_dir, motion=quasi_static)
    a = SHORT.analysis
    for j in (1, 3):
        motion = quasi_static.fairlead_m[:, j - 1]
        line = reference_dynamic_line(j, a.elements, a.line_step_s, 0.0, fairlead_m=motion[0])
        record = drive_line(line, quasi_static.time_s, motion)
        np.testing.assert_allclose(r.fairlead_tension_N[1:, j - 1], record.fairlead_tension_N, rtol=1e-9)
    assert np.ptp(r.fairlead_tension_N[:, 0]) > 1e5             # the imposed motion loads the line


def test_halving_the_macro_step_changes_the_coupled_run_little_and_at_least_at_first_order(fmu_dir):
    """Gauss-Seidel with the lines' forces held over the step is first order in h (the water at the
    hull moves on its tangent, which removed the largest first-order term: the surge difference
    between 0.1 and 0.05 s fell from 0.045 m to 0.0008 m). So the 0.1 s - 0.05 s difference
    bounds the error at 0.1 s, and falls at least by half from 0.05 s to 0.025 s (by 3.2 found).
    Tolerances: surge 0.01 m (0.5 % of its ~1.9 m range in 20 s), line-1 tension 10 kN (2 % of its
    ~550 kN range; 3.1 kN found)."""
    runs = [run_analysis(with_macro_step(SHORT, h), "waves", "coupled", DURATION_S, fmu_dir) for h in (0.1, 0.05, 0.025)]
    surge = [r.surge_m[::2 ** i] for i, r in enumerate(runs)]
    tension = [r.fairlead_tension_N[::2 ** i, 0] for i, r in enumerate(runs)]
    coarse, fine = np.max(np.abs(surge[0] - surge[1])), np.max(np.abs(surge[1] - surge[2]))
    assert coarse < 0.01
    assert np.max(np.abs(tension[0] - tension[1])) < 10e3
    assert coarse / fine > 1.6
