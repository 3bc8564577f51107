"""Finite-element line in time: analytic natural period, energy conservation, convergence."""
import dataclasses

import numpy as np
import pytest

from moorcosim.fmus.common import reference_case as ref
from moorcosim.fmus.mooring_line.interface import reference_anchor
from moorcosim.fmus.mooring_line.line_type import reference_line_type
from moorcosim.fmus.mooring_line.rod_line import RodLine, Seabed
from moorcosim.fmus.mooring_line.time_integration import TrapezoidalIntegrator

RHO, G = ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2
ANCHOR = np.array(reference_anchor(1))
FAIRLEAD = np.array(ref.fairlead_at_rest(1))
STEP_S = 0.1


def still_line(line_type=None, n_elements=20, damping=ref.SEABED_DAMPING_N_S_M2):
    lt = line_type or reference_line_type()
    return RodLine(lt, n_elements, ANCHOR, RHO, G, Seabed(-ref.WATER_DEPTH_M, ref.SEABED_STIFFNESS_N_M2, damping))


def surge_path(t_s, amplitude_m=2.0, period_s=14.0, ramp_s=28.0):
    """Fairlead position (3,), m: a sinusoidal surge about line 1's fairlead, cosine-ramped in."""
    ramp = 0.5 * (1 - np.cos(np.pi * t_s / ramp_s)) if t_s < ramp_s else 1.0
    return FAIRLEAD + [ramp * amplitude_m * np.sin(2 * np.pi * t_s / period_s), 0.0, 0.0]


def surge_tension(line, line_dt_s=0.025, duration_s=250.0, coupling_s=STEP_S, **integrator_options):
    """Fairlead tension (N) every 0.1 s under :func:`surge_path`, the fairlead driven in coupling
    steps with the secant velocity (a continuous path, as a master with the whole motion passes)."""
    static = line.solve_static(FAIRLEAD)
    integrator = TrapezoidalIntegrator(line, static.x, line_dt_s, **integrator_options)
    water = line.water_at_gauss(static.x)
    tension, times = [], []
    per_sample = int(round(STEP_S / coupling_s))
    for k in range(int(round(duration_s / coupling_s))):
        t = k * coupling_s
        position = surge_path(t)
        integrator.advance(coupling_s, position, (surge_path(t + coupling_s) - position) / coupling_s, water)
        if (k + 1) % per_sample == 0:
            tension.append(np.linalg.norm(integrator.fairlead_and_anchor_forces()[0]))
            times.append((k + 1) * coupling_s)
    return np.array(times), np.array(tension)


def wave_frequency_std(n_elements=20, **kw):
    t, tension = surge_tension(still_line(n_elements=n_elements), **kw)
    return np.std(tension[t > 100.0])


@pytest.mark.parametrize("n_elements", [10, 20])
def test_axial_natural_period_of_a_vertical_line(n_elements):
    # fixed-fixed axial vibration of a straight line under Hooke's law: omega_1 = (pi / L) sqrt(EA / m)
    # (no added mass along the axis); released from the mode-1 shape u = a sin(pi s / L)
    length, dt = 1000.0, 0.0125
    lt = dataclasses.replace(reference_line_type(), length_m=length, cd_normal=0.0, cd_tangential=0.0)
    anchor, fairlead = np.array([0.0, 0.0, -1018.0]), np.array([0.0, 0.0, -8.0])  # 1 % strain
    line = RodLine(lt, n_elements, anchor, RHO, G, Seabed(-1018.0, ref.SEABED_STIFFNESS_N_M2, 0.0))
    x0 = line.solve_static(fairlead).x.copy()
    s = np.linspace(0.0, length, n_elements + 1)
    x0[line.node_r[:, 2]] += 0.05 * np.sin(np.pi * s / length)
    x0[line.node_tangent[:, 2]] += 0.05 * np.pi / length * np.cos(np.pi * s / length)
    integrator = TrapezoidalIntegrator(line, x0, dt, gamma=0.5, position_tol_m=1e-6, lambda_tol_N=1.0)
    water = line.water_at_gauss(x0)
    tension = []
    for _ in range(1200):
        integrator.advance(0.025, fairlead, np.zeros(3), water)
        tension.append(np.linalg.norm(integrator.fairlead_and_anchor_forces()[0]))
    t = 0.025 * np.arange(1, 1201)
    y = np.array(tension) - np.mean(tension)
    up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    crossings = t[up] - y[up] * 0.025 / (y[up + 1] - y[up])
    period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    exact = 2 * length / np.sqrt(lt.ea_N / lt.mass_per_length_kg_m)
    # the trapezoidal rule lengthens a period by (omega dt)^2 / 12 = 1.75e-4 here
    assert period == pytest.approx(exact * (1 + (2 * np.pi / exact * dt) ** 2 / 12), rel=5e-5)


def test_energy_is_conserved_without_damping_or_drag():
    # no drag, added mass or seabed damping; the fairlead moves for half a period, then holds:
    # from then on the line's mechanical energy must stay constant (the trapezoidal rule
    # conserves a linear system's energy exactly; here the error is second order in dt)
    lt = dataclasses.replace(reference_line_type(), cd_normal=0.0, cd_tangential=0.0, ca_normal=0.0)
    variations = []
    for dt in (0.025, 0.0125):
        line = still_line(lt, damping=0.0)
        static = line.solve_static(FAIRLEAD)
        integrator = TrapezoidalIntegrator(line, static.x, dt, gamma=0.5, position_tol_m=1e-6, lambda_tol_N=1.0)
        water = line.water_at_gauss(static.x)
        energy, kinetic = [], []
        omega = 2 * np.pi / 14.0
        for k in range(1000):
            t = k * STEP_S
            moving = t < 7.0
            position = FAIRLEAD + [2.0 * np.sin(omega * min(t, 7.0)), 0.0, 0.0]
            velocity = [2.0 * omega * np.cos(omega * t) if moving else 0.0, 0.0, 0.0]
            integrator.advance(STEP_S, position, velocity, water)
            if t >= 10.0:
                parts = line.energy(integrator.x, integrator.v)
                energy.append(sum(parts.values()))
                kinetic.append(parts["kinetic"])
        variations.append((max(energy) - min(energy)) / max(kinetic))
    assert variations[0] < 1e-3
    assert variations[1] < 0.35 * variations[0]  # second order: about a quarter


def test_off_centring_leaves_the_wave_frequency_tension_unchanged():
    # smooth fairlead motion (coupling step = line step): the plain trapezoidal rule and the
    # default gamma = 0.55 give the same wave-frequency tension
    plain = wave_frequency_std(coupling_s=0.025, gamma=0.5)
    assert wave_frequency_std(coupling_s=0.025) == pytest.approx(plain, rel=2e-3)


def test_convergence_in_line_step_and_element_count():
    # the 2 m / 14 s surge: the tension's std settles as dt and the element size shrink
    base = wave_frequency_std(20)
    assert wave_frequency_std(20, line_dt_s=0.0125) == pytest.approx(base, rel=0.02)
    assert wave_frequency_std(40) == pytest.approx(base, rel=0.02)
    assert wave_frequency_std(40, line_dt_s=0.0125) == pytest.approx(base, rel=0.02)
    assert wave_frequency_std(10) == pytest.approx(base, rel=0.1)  # 200 m elements: coarse


@pytest.mark.parametrize("sheared", [False, True])
def test_water_at_the_top_nodes_is_interpolated_linearly_along_the_elements(sheared):
    # DynamicLine updates the Gauss-point water of the top elements in place; the reference is
    # RodLine.water_at_gauss with the whole node arrays (the own current below the top nodes: 1.3 m/s,
    # or sheared from 0.2 m/s at the seabed; the given values at them): (1 - xi) v_e + xi v_{e+1}
    from moorcosim.fmus.common.validation import InputError
    from moorcosim.fmus.mooring_line.dynamic_line import DynamicLine
    from moorcosim.fmus.waves.current import CurrentProfile

    lt = reference_line_type()
    current = (CurrentProfile(np.array([-ref.WATER_DEPTH_M, 0.0]), np.array([0.2, 1.3]), 0.0) if sheared
               else CurrentProfile.uniform(1.3, 0.0))
    line = RodLine(lt, 20, ANCHOR, RHO, G, Seabed(-ref.WATER_DEPTH_M, ref.SEABED_STIFFNESS_N_M2, 0.0),
                   current=current)
    dynamic = DynamicLine(line, FAIRLEAD, 0.025, water_nodes=4)
    rng = np.random.default_rng(7)
    for _ in range(3):  # in place: each call must overwrite what the previous one wrote
        u, a = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
        got_u, got_a = (w.copy() for w in dynamic._water_from_top_nodes(u, a))
        node_u = line.current_at_nodes(dynamic.integrator.x)
        node_a = np.zeros_like(node_u)
        node_u[::-1][:4], node_a[::-1][:4] = u, a
        want_u, want_a = line.water_at_gauss(dynamic.integrator.x, node_u, node_a)
        np.testing.assert_allclose(got_u, want_u, rtol=0, atol=1e-15)
        np.testing.assert_allclose(got_a, want_a, rtol=0, atol=1e-15)
    if not sheared:
        assert np.allclose(got_u[:15], [1.3, 0.0, 0.0])  # elements below the top nodes: the current only
    # the same through advance, with a transposed view as the FMU passes, and the bad entry named
    dynamic.advance(0.1, FAIRLEAD, np.zeros(3), np.ascontiguousarray(u.T).T, a)
    u[2, 1] = np.nan
    with pytest.raises(InputError, match=r"water_velocity\[2, ?1\]|water_velocity\[2\]\[1\]"):
        dynamic.advance(0.1, FAIRLEAD, np.zeros(3), u, a)
    with pytest.raises(InputError, match=r"water_acceleration.*\(4, 3\)"):
        dynamic.advance(0.1, FAIRLEAD, np.zeros(3), None, np.zeros((3, 3)))
