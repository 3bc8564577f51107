"""The packed per-step path of the hull (one compiled call per advance / outputs) gives what the
plain path gives: classical RK4 written out here on HullModel.derivative, and the outputs from
rotation_matrix."""

import math

import numpy as np
import pytest

from moorcosim.fmus.common.validation import InputError
from moorcosim.fmus.hull import WaterKinematics
from moorcosim.fmus.hull.hull_model import tangent_rates
from moorcosim.fmus.hull.hull_slave import Hull
from moorcosim.fmus.hull.interface import DEFAULT_STRIPS, reference_hull
from moorcosim.fmus.hull.member_loads import HullStateError
from moorcosim.fmus.hull.rigid_body import euler_rates, rotation_matrix

N = DEFAULT_STRIPS + 2   # the reference spar's water points: keel and top stations, then the strips
STATE = np.array([2.0, -1.0, -104.0, 0.3, -0.2, 0.1, 0.04, -0.03, 0.2, 0.01, -0.02, 0.003])


def water(seed, rate=True):
    rng = np.random.default_rng(seed)
    return WaterKinematics(rng.normal(0.5, 0.5, (N, 3)), rng.normal(0.0, 0.3, (N, 3)), rng.normal(0.0, 1e4, N),
                           np.full(N, rng.normal(0.0, 1.0)), np.full(N, rng.normal(0.0, 0.5)) if rate else None)


def forces(seed):
    return np.random.default_rng(seed).normal(0.0, 1e6, (4, 3)) + [0.0, 0.0, -1e7]


def plain_advance(model, state, duration, w, f):
    """The state after duration by classical RK4 on HullModel.derivative, in the equal steps of at most
    max_step_s that advance takes: the water held, its surface moving on the elevation rate if given."""
    n = max(1, int(math.ceil(duration / model.max_step_s - 1e-9)))
    h = duration / n
    rate = np.zeros(N) if w.elevation_rate_m_s is None else np.asarray(w.elevation_rate_m_s)

    def dy(y, tau):
        return model.derivative(y, w._replace(elevation_m=w.elevation_m + tau * rate), f)

    y = np.array(state, dtype=float)
    for i in range(n):
        t = i * h
        k1 = dy(y, t)
        k2 = dy(y + 0.5 * h * k1, t + 0.5 * h)
        k3 = dy(y + 0.5 * h * k2, t + 0.5 * h)
        k4 = dy(y + h * k3, t + h)
        y = y + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
    return y


@pytest.mark.parametrize("seed, rate, duration", [(1, True, 0.1), (2, False, 0.1), (3, True, 0.25)])
def test_advance_equals_the_unpacked_kernel(seed, rate, duration):
    model, _ = reference_hull()
    w, f = water(seed, rate), forces(seed)
    # (the water held, no water_rates: advance_rk4's rates all zero)
    np.testing.assert_allclose(model.advance(STATE, duration, w, f), plain_advance(model, STATE, duration, w, f),
                               rtol=1e-13, atol=1e-15)
    # F-ordered (transposed) views and lists, as the slave and a user may pass them
    views = WaterKinematics(np.asfortranarray(w.velocity_m_s), np.asfortranarray(w.acceleration_m_s2),
                            w.dynamic_pressure_Pa.tolist(), w.elevation_m, w.elevation_rate_m_s)
    np.testing.assert_allclose(model.advance(STATE, duration, views, f.tolist()), model.advance(STATE, duration, w, f),
                               rtol=1e-15, atol=0)
    np.testing.assert_array_equal(model.advance(STATE, duration), model.advance(STATE, duration,
                                                                                 model.still_water(), np.zeros((4, 3))))


def test_outputs_equal_the_plain_formulas():
    model, _ = reference_hull()
    out = model.outputs(STATE, 0.7)
    x, v, euler, omega = STATE[:3], STATE[3:6], STATE[6:9], STATE[9:]
    rot = rotation_matrix(euler)
    arms = model.spar.fairleads_body_m @ rot.T
    np.testing.assert_allclose(out.fairlead_positions_m, x + arms, rtol=1e-14)
    np.testing.assert_allclose(out.fairlead_velocities_m_s, v + np.cross(rot @ omega, arms), rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(out.offsets, np.concatenate([x - [0, 0, model.spar.cg_z_m], euler]), rtol=1e-15)
    np.testing.assert_allclose(out.rates, np.concatenate([v, euler_rates(euler, omega)]), rtol=1e-15)
    assert out.wetted_length_m == pytest.approx(model.wetted_length_m(STATE, 0.7), rel=1e-15)
    np.testing.assert_allclose(out.water_points_m, model.water_points(STATE, 0.7), rtol=1e-15)
    # into strided views, as the slave writes them
    fairleads, motions, points = np.empty((4, 7))[:, :6], np.empty(24)[::2], np.empty((3, N)).T
    assert model.outputs_into(STATE, model.surfaces(0.7), fairleads, motions, points) == out.wetted_length_m
    np.testing.assert_array_equal(fairleads, np.hstack([out.fairlead_positions_m, out.fairlead_velocities_m_s]))
    np.testing.assert_array_equal(motions, np.concatenate([out.offsets, out.rates]))
    np.testing.assert_array_equal(points, out.water_points_m)


@pytest.mark.parametrize("lead", [0, 1, 2, 3])
def test_water_points_ahead_equal_the_moved_hull(lead):
    model, _ = reference_hull()
    y = STATE.copy()
    ahead = (lead - 1) * 0.1
    if ahead > 0:
        y[:3] += ahead * y[3:6]
        y[6:9] += ahead * euler_rates(y[6:9], y[9:])
    np.testing.assert_allclose(model.water_points_ahead(STATE, 0.4, -0.3, 0.1, lead),
                               model.water_points(y, 0.4 + lead * 0.1 * -0.3), rtol=1e-15)


def test_bad_inputs_are_named_as_before():
    model, _ = reference_hull()
    w, f = water(4), forces(4)
    with pytest.raises(InputError, match=r"fairlead_forces_N = \(3, 3\) is out of range: must have shape \(4, 3\)"):
        model.advance(STATE, 0.1, w, f[:3])
    with pytest.raises(InputError, match=r"water_elevation_m = \(40,\) is out of range: must have shape \(41,\)"):
        model.advance(STATE, 0.1, w._replace(elevation_m=w.elevation_m[1:]), f)
    with pytest.raises(InputError, match=r"water_elevation_rate_m_s = \(2,\)"):
        model.check_inputs(w._replace(elevation_rate_m_s=[1.0, 2.0]), f)
    for field, index, name in (("velocity_m_s", (5, 1), r"water_velocity_m_s\[5,1\] = nan m/s"),
                               ("dynamic_pressure_Pa", (0,), r"water_dynamic_pressure_Pa\[0\] = nan Pa"),
                               ("elevation_rate_m_s", (39,), r"water_elevation_rate_m_s\[39\] = nan m/s")):
        bad = getattr(w, field).copy()
        bad[index] = np.nan
        for call in (model.advance, lambda s, h, w, f: model.derivative(s, w, f), lambda s, h, w, f:
                     model.check_inputs(w, f)):
            with pytest.raises(InputError, match=name + " is out of range: must be a finite number"):
                call(STATE, 0.1, w._replace(**{field: bad}), f)
    bad = f.copy()
    bad[2, 0] = np.inf
    with pytest.raises(InputError, match=r"fairlead_forces_N\[2,0\] = inf N"):
        model.advance(STATE, 0.1, w, bad)
    assert model.check_inputs(w, f.tolist()).shape == (4, 3)


def test_state_errors_are_named_as_before():
    model, _ = reference_hull()
    tilted = STATE.copy()
    tilted[7] = 1.2
    for call in (lambda: model.outputs(tilted), lambda: model.water_points_ahead(tilted, 0.0, 0.0, 0.1, 2),
                 lambda: model.advance(tilted, 0.1)):
        with pytest.raises(HullStateError, match=r"tilt 6\d\.\d deg from the vertical exceeds the model's 60 deg"):
            call()
    # upright now, tilted beyond 60 deg a second on: only the hull moved ahead is out of range
    tipping = STATE.copy()
    tipping[7], tipping[10] = 0.9, 0.3
    model.outputs(tipping)
    with pytest.raises(HullStateError, match="tilt"):
        model.water_points_ahead(tipping, 0.0, 0.0, 1.0, 2)
    dry = STATE.copy()
    dry[2] = 200.0
    with pytest.raises(HullStateError, match="out of the water"):
        model.outputs(dry)


@pytest.mark.parametrize("lead", [1, 2])
def test_slave_views_follow_the_values_and_the_saved_state(lead):
    slave = Hull(instance_name="hull")
    slave.other[slave.table.index("surface_lead_steps")] = lead
    slave.setup_experiment(0.0)
    slave.exit_initialization_mode()
    model, state = reference_hull()
    w, f = water(5), forces(5)
    index = slave.table.index
    for j in range(4):
        for a, axis in enumerate("xyz"):
            slave.real[index(f"fairlead{j + 1}_f{axis}")] = f[j, a]
    for stem, values in (("water_vx", w.velocity_m_s[:, 0]), ("water_vy", w.velocity_m_s[:, 1]),
                         ("water_vz", w.velocity_m_s[:, 2]), ("water_ax", w.acceleration_m_s2[:, 0]),
                         ("water_ay", w.acceleration_m_s2[:, 1]), ("water_az", w.acceleration_m_s2[:, 2]),
                         ("water_pressure", w.dynamic_pressure_Pa), ("water_elevation", w.elevation_m),
                         ("water_elevation_rate", w.elevation_rate_m_s)):
        slave.real[slave.family(stem)] = values
    saved = slave._get_fmu_state()
    for _ in range(2):
        assert slave.do_step(0.0, 0.1)
        expected_state = model.advance(state, 0.1, w, f, tangent_rates(w, None, 0.0))  # the first step's rates
        np.testing.assert_array_equal(slave.state, expected_state)
        surface = w.elevation_m[-1] + 0.1 * w.elevation_rate_m_s[-1]
        out = model.outputs(expected_state, surface)
        points = out.water_points_m if lead == 1 else model.water_points_ahead(
            expected_state, w.elevation_m[-1], w.elevation_rate_m_s[-1], 0.1, lead)
        np.testing.assert_array_equal(slave.real[index("fairlead2_x"):index("fairlead2_vz") + 1],
                                      np.concatenate([out.fairlead_positions_m[1], out.fairlead_velocities_m_s[1]]))
        np.testing.assert_array_equal(slave.real[[index("surge"), index("yaw_rate")]], [out.offsets[0], out.rates[5]])
        assert slave.real[index("wetted_length")] == out.wetted_length_m
        np.testing.assert_array_equal(slave.real[slave.family("water_point_z")], points[:, 2])
        slave._set_fmu_state(saved)      # in place: the views made in __init__ see the restored values


def test_the_hull_uses_only_the_water_inputs_that_water_points_used_names():
    # the master connects only these (orchestrator.analyses): the others must have no effect
    from moorcosim.fmus.hull.interface import water_points_used

    model, _ = reference_hull()
    w, f = water(5), forces(5)
    rng = np.random.default_rng(9)
    noisy = {}
    # the pressure at the two end faces (keel and top stations: points 1 and 2), the surface at the
    # uppermost strip (the last point)
    for stem, field, used in (("water_pressure", "dynamic_pressure_Pa", [1, 2]), ("water_elevation", "elevation_m", [N]),
                              ("water_elevation_rate", "elevation_rate_m_s", [N])):
        values = getattr(w, field).copy()
        assert list(water_points_used(stem, model.hull)) == used
        unused = [i - 1 for i in range(1, N + 1) if i not in used]
        values[unused] = rng.normal(0.0, 5.0, len(unused)) * (1e4 if stem == "water_pressure" else 1.0)
        noisy[field] = values
    changed = w._replace(**noisy)
    np.testing.assert_array_equal(model.advance(STATE, 0.1, changed, f), model.advance(STATE, 0.1, w, f))
    assert list(water_points_used("water_vx", model.hull)) == list(range(1, N + 1))


def test_tangent_rates_are_the_acceleration_and_the_backward_differences():
    w, previous = water(3), water(4)
    held = tangent_rates(w, None, 0.1)
    np.testing.assert_array_equal(held.velocity_m_s2, w.acceleration_m_s2)   # d(u)/dt: the local acceleration
    assert held.acceleration_m_s3.size == 0 and held.dynamic_pressure_Pa_s.size == 0
    rates = tangent_rates(w, (previous.acceleration_m_s2, previous.dynamic_pressure_Pa), 0.1)
    np.testing.assert_allclose(rates.acceleration_m_s3, (w.acceleration_m_s2 - previous.acceleration_m_s2) / 0.1)
    np.testing.assert_allclose(rates.dynamic_pressure_Pa_s, (w.dynamic_pressure_Pa - previous.dynamic_pressure_Pa) / 0.1)
    # water that changes linearly in time: on its tangent the step sees it exactly as if given continuously;
    # held, the step differs (the difference is what tests/test_wave_drift.py measures as a mean force)
    model, _ = reference_hull()
    moving = model.advance(STATE, 0.1, w, forces(3), rates)
    assert not np.array_equal(moving, model.advance(STATE, 0.1, w, forces(3)))
    with pytest.raises(InputError, match="water_rates.acceleration_m_s3"):
        bad = rates._replace(acceleration_m_s3=np.full_like(rates.acceleration_m_s3, np.nan))
        model.advance(STATE, 0.1, w, forces(3), bad)
    with pytest.raises(InputError, match=r"water_rates.velocity_m_s2.*must have shape"):
        model.advance(STATE, 0.1, w, forces(3), rates._replace(velocity_m_s2=np.zeros((3, 3))))
