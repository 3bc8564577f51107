"""Interface Jacobians (docs/coupling.md): the hull's stages take F_k + K (x - x_k) from the lines'
fairlead stiffnesses, instead of the held F_k.

References, independent of the interface-Jacobian code:

* lines that are linear springs, F_j(x_j) = F0_j + K_j (x_j - x0_j): the co-simulated hull is then
  the monolithic system, whose solution is the h -> 0 limit of the explicit (held-force) scheme,
  taken by Richardson extrapolation of that scheme at two small steps (its order is 1: the error
  halves with h, checked here too);
* the power-bond residual of a spring held explicitly, 1/2 k dx^2 per step, summed by hand.
"""
from __future__ import annotations

import numpy as np
import pytest

from moorcosim.fmus.common import reference_case as ref
from moorcosim.fmus.common.validation import InputError
from moorcosim.fmus.hull.hull_model import HullModel
from moorcosim.fmus.hull.interface import reference_members_hull
from moorcosim.orchestrator.analyses.energy import CREATES_ENERGY_FRACTION, PowerBondResidual

#: per-line spring stiffness dF/dx, N/m: horizontal, vertical; with an off-diagonal coupling term
K_H, K_Z, K_XZ = -2.0e5, -2.0e4, 1.5e4
DURATION_S = 60.0


def _springs(n_lines: int) -> np.ndarray:
    """(n, 3, 3) symmetric line stiffnesses dF/dx, N/m (negative definite: restoring)."""
    k = np.zeros((n_lines, 3, 3))
    k[:, 0, 0] = k[:, 1, 1] = K_H
    k[:, 2, 2] = K_Z
    k[:, 0, 2] = k[:, 2, 0] = K_XZ
    return k


def _cosimulate(model, state0, rest_fairleads, stiffness, h_s: float, jacobian: bool, advance_keywords=None):
    """Surge (m) at t = h, 2h, ..., DURATION_S of the hull co-simulated with linear-spring lines at
    macro step h: the forces of the fairlead positions at each step's start, held or with their Jacobian."""
    y = state0.copy()
    surge = []
    pull = np.zeros_like(rest_fairleads)
    pull[:, 2] = -2.0e5           # a steady downward pull at rest, as a catenary's weight
    for _ in range(int(round(DURATION_S / h_s))):
        x = model.outputs(y).fairlead_positions_m
        forces = pull + np.einsum("jab,jb->ja", stiffness, x - rest_fairleads)
        y = model.advance(y, h_s, fairlead_forces_N=forces, fairlead_stiffness_N_m=stiffness if jacobian else None,
                          **(advance_keywords or {}))
        surge.append(y[0] - state0[0])
    return np.array(surge)


def _spring_hull_errors(model, state0, advance_keywords=None) -> dict:
    rest = model.outputs(model.rest_state()).fairlead_positions_m
    stiffness = _springs(model.n_fairleads)
    fine, finer = 0.005, 0.0025
    a = _cosimulate(model, state0, rest, stiffness, fine, False, advance_keywords)
    b = _cosimulate(model, state0, rest, stiffness, finer, False, advance_keywords)[1::2]
    limit = 2.0 * b - a                     # Richardson, order 1
    errors = {}
    for h in (0.2, 0.1):
        stride = int(round(h / fine))
        reference = limit[stride - 1::stride]
        errors[h] = {scheme: float(np.max(np.abs(_cosimulate(model, state0, rest, stiffness, h, scheme == "jacobian",
                                                                advance_keywords) - reference)))
                     for scheme in ("explicit", "jacobian")}
    errors["richardson_correction"] = float(np.max(np.abs(limit - a)))
    errors["amplitude"] = float(np.max(np.abs(limit)))
    return errors


def test_members_hull_on_linear_springs_with_interface_jacobians_is_the_monolithic_solution():
    """The reference spar released 5 m off in surge (and 0.02 rad in pitch) on four linear springs, 60 s."""
    model = HullModel(reference_members_hull(), ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2, ref.WATER_DEPTH_M,
                      max_step_s=0.1)
    errors = _spring_hull_errors(model, model.state_from_motions([5.0, 0, 0, 0, 0.02, 0], [0.0] * 6))
    print(errors)
    assert errors["amplitude"] > 1.0
    # explicit: first order, its error at h = 0.1 s above 0.1 % of the motion
    assert errors[0.2]["explicit"] / errors[0.1]["explicit"] == pytest.approx(2.0, rel=0.05)
    assert errors[0.1]["explicit"] > 1e-3 * errors["amplitude"]
    # interface Jacobians: the monolithic RK4 solution, to the Richardson limit's own accuracy
    for h in (0.2, 0.1):
        assert errors[h]["jacobian"] < 2e-3 * errors[h]["explicit"]
        assert errors[h]["jacobian"] < 0.05 * errors["richardson_correction"]


def test_potential_hull_on_linear_springs_with_interface_jacobians_is_the_monolithic_solution():
    from test_potential_hull import _model

    model = _model()
    errors = _spring_hull_errors(model, model.state_from_motions([5.0, 0, 0, 0, 0.0, 0], [0.0] * 6))
    print(errors)
    assert errors[0.2]["explicit"] / errors[0.1]["explicit"] == pytest.approx(2.0, rel=0.05)
    for h in (0.2, 0.1):
        assert errors[h]["jacobian"] < 2e-3 * errors[h]["explicit"]


def test_zero_stiffness_is_the_held_force_bit_for_bit():
    model = HullModel(reference_members_hull(), ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2, ref.WATER_DEPTH_M)
    y0 = model.state_from_motions([3.0, 1.0, 0.5, 0.01, 0.02, 0.03], [0.1, 0, 0, 0, 0, 0])
    forces = np.tile([1.0e5, -2.0e4, -1.0e6], (model.n_fairleads, 1))
    held = model.advance(y0, 0.1, fairlead_forces_N=forces)
    zero = model.advance(y0, 0.1, fairlead_forces_N=forces, fairlead_stiffness_N_m=np.zeros((model.n_fairleads, 3, 3)))
    assert np.array_equal(held, zero)


def test_bad_stiffness_input_names_the_field():
    model = HullModel(reference_members_hull(), ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2, ref.WATER_DEPTH_M)
    with pytest.raises(InputError, match="fairlead_stiffness_N_m"):
        model.advance(model.rest_state(), 0.1, fairlead_stiffness_N_m=np.zeros((2, 3, 3)))
    bad = np.zeros((model.n_fairleads, 3, 3))
    bad[1, 0, 0] = np.nan
    with pytest.raises(InputError, match="fairlead_stiffness_N_m"):
        model.advance(model.rest_state(), 0.1, fairlead_stiffness_N_m=bad)


# -- the power-bond residual ------------------------------------------------------------------------
def _spring_bond(k_N_m: float, h_s: float, jacobian: bool) -> tuple[PowerBondResidual, float, float]:
    """One fairlead on a spring F = -k x moved on an ellipse for 200 s: (the residual, its hand sum, the
    spring's work -1/2 k (|x_end|^2 - |x_0|^2), which the trapezoidal rule gives exactly for a spring)."""
    t = np.arange(0.0, 200.0 + h_s / 2, h_s)
    x = np.zeros((t.size, 1, 3))
    x[:, 0, 0] = 2.0 * np.sin(0.5 * t)
    x[:, 0, 2] = 0.3 * np.cos(0.5 * t)
    stiffness = -k_N_m * np.eye(3)[None]
    bond = PowerBondResidual(1)
    for xk in x:
        bond.add(xk, -k_N_m * xk, stiffness if jacobian else None)
    hand = 0.5 * k_N_m * float(np.sum(np.diff(x, axis=0) ** 2))
    return bond, hand, -0.5 * k_N_m * float(np.sum(x[-1] ** 2) - np.sum(x[0] ** 2))


def test_explicit_spring_bond_residual_is_half_k_dx_squared_per_step_and_flagged():
    bond, hand, work = _spring_bond(7.0e4, 0.1, jacobian=False)
    assert bond.residual_J == pytest.approx(hand, rel=1e-12)
    assert bond.residual_J > 0.0 and bond.creates_energy
    assert bond.line_work_J == pytest.approx(work, rel=1e-9)
    # first order: half the step, half the residual
    half, hand_half, _ = _spring_bond(7.0e4, 0.05, jacobian=False)
    assert half.residual_J == pytest.approx(hand_half, rel=1e-12)
    assert bond.residual_J / half.residual_J == pytest.approx(2.0, rel=1e-3)


def test_spring_bond_residual_with_the_exact_jacobian_is_zero():
    bond, _, work = _spring_bond(7.0e4, 0.1, jacobian=True)
    assert bond.line_work_J == pytest.approx(work, rel=1e-9)
    assert abs(bond.residual_J) < 1e-12 * bond.exchanged_J
    assert not bond.creates_energy
    summary = bond.summary("interface_jacobian")
    assert summary["scheme"] == "interface_jacobian" and summary["creates_energy_fraction"] == CREATES_ENERGY_FRACTION


# -- Hull.fmu --------------------------------------------------------------------------------------
def test_hull_fmu_with_stiffness_inputs_equals_the_library(fmu_dir):
    """Hull.fmu's ``fairlead{j}_k{r}{c}`` inputs: the exported FMU steps as HullModel.advance with the
    same stiffnesses (the forces of tests/test_hull_fmu.py are springs of -3e5 N/m in x and y: their K)."""
    from test_hull_fmu import (FORCE_INPUTS, OUTPUTS, PARAMETERS, STEP_S, WATER_INPUTS, SurfaceRates, inputs_at,
                               library_outputs)

    from moorcosim.fmus.hull.hull_model import tangent_rates
    from moorcosim.fmus.hull.interface import build_hull, default_parameters
    from moorcosim.orchestrator.cosim.hosts import FmpyHost

    stiffness = np.zeros((4, 3, 3))
    stiffness[:, 0, 0] = stiffness[:, 1, 1] = -3e5
    stiffness[:, 0, 2] = 1e4         # not symmetric, not diagonal: every entry is mapped
    names = [f"fairlead{j}_k{r}{c}" for j in range(1, 5) for r in "xyz" for c in "xyz"]
    model, state = build_hull({**default_parameters(), **PARAMETERS})
    held = state.copy()
    host = FmpyHost(fmu_dir / "Hull.fmu", PARAMETERS)
    vin, vout = host.real_references(FORCE_INPUTS + WATER_INPUTS + names), host.real_references(OUTPUTS)
    try:
        expected, previous, surface = library_outputs(model, state, 0.0), None, SurfaceRates()
        for k in range(30):
            forces, water, vector, _ = inputs_at(k * STEP_S, expected)
            host.set_real_vr(vin, np.concatenate([forces.ravel(), vector, stiffness.ravel()]))
            host.step(STEP_S)
            water = surface.water(water, STEP_S)
            rates = tangent_rates(water, previous, STEP_S)
            state = model.advance(state, STEP_S, water, forces, rates, fairlead_stiffness_N_m=stiffness)
            held = model.advance(held, STEP_S, water, forces, rates)
            previous = (water.acceleration_m_s2, water.dynamic_pressure_Pa)
            expected = library_outputs(model, state, water.elevation_m + STEP_S * water.elevation_rate_m_s)
            np.testing.assert_allclose(host.get_real_vr(vout), expected, rtol=1e-12, atol=1e-9)
        assert abs(state[0] - held[0]) > 1e-5      # the stiffness changed the motion (5e-5 m in 3 s)
    finally:
        host.close()


# -- the analyses ----------------------------------------------------------------------------------
def test_the_interface_jacobian_plan_connects_each_lines_stiffness_and_its_run_conserves_energy(fmu_dir, tmp_path):
    """``analysis.coupling``: the plan's connections, a short quasi-static run's power-bond residual
    (explicit: positive, flagged; interface Jacobian: round-off) and the run's file keeping it."""
    import dataclasses

    from cosim_cases import short

    from moorcosim.orchestrator.analyses.analysis import plan_analysis, run_plan
    from moorcosim.orchestrator.cosim.hosts import FmpyHost
    from moorcosim.orchestrator.results.store import read_results, write_results_file

    energy = {}
    for coupling in ("explicit", "interface_jacobian"):
        system = short()
        system = dataclasses.replace(system, analysis=dataclasses.replace(system.analysis, coupling=coupling))
        plan = plan_analysis(system, "waves", "quasi_static", 60.0, fmu_dir)
        stiffness = [c for c in plan.connections if c.target_variable.startswith("fairlead") and "_k" in c.target_variable]
        assert len(stiffness) == (36 if coupling == "interface_jacobian" else 0)
        if stiffness:
            assert ("line3", "fairlead_kzx", "hull", "fairlead3_kzx") in {
                (c.source, c.source_variable, c.target, c.target_variable) for c in stiffness}
        sims = {i.name: FmpyHost(fmu_dir / i.fmu, i.parameters, instance_name=i.name) for i in plan.instances}
        try:
            results = run_plan(plan, sims)
        finally:
            for sim in sims.values():
                sim.close()
        energy[coupling] = results.coupling_energy
        assert results.coupling_energy["scheme"] == coupling and results.coupling_energy["steps"] == 600
        path = write_results_file(tmp_path / f"{coupling}.h5", results, system_toml="", system_path="x",
                                  ramp_s=system.analysis.ramp_s, duration_s=55.0, macro_step_s=0.1,
                                  started_at="2026-12-22T00:00:00+00:00")
        assert read_results(path).coupling_energy == pytest.approx(results.coupling_energy)
    explicit, jacobian = energy["explicit"], energy["interface_jacobian"]
    print(explicit, jacobian)
    assert explicit["residual_J"] > 0 and explicit["creates_energy"]
    assert abs(jacobian["residual_J"]) < 1e-3 * explicit["residual_J"] and not jacobian["creates_energy"]
