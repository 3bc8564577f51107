"""Hull.fmu as exported: FMPy gives exactly what the library gives, rollback works, faults are clean."""

import numpy as np
import pytest
from fmu_checks import bad_parameters_are_discarded

from moorcosim.fmus.hull import WaterKinematics, free_floating_draft_m
from moorcosim.fmus.hull.hull_model import surface_rate_along_path, tangent_rates
from moorcosim.fmus.hull.interface import (
    DEFAULT_STRIPS,
    MOTIONS,
    RATE_NAMES,
    WATER_FAMILIES,
    build_hull,
    default_parameters,
    reference_hull,
)
from moorcosim.orchestrator.cosim.hosts import FmpyHost, FmuStepError

N = DEFAULT_STRIPS + 2      # water points of the default build: the spar's keel and top stations, its strips
STEP_S = 0.1

# deliberately not the defaults, so that the parameter map is exercised
PARAMETERS = {"member1_cd[1]": 0.7, "member1_cd[2]": 0.7, "member1_cd_end[1]": 2.5, "member1_ca[1]": 0.9,
              "member1_ca[2]": 0.9, "member1_ca_end[1]": 0.75, "inertia_zz": 2.592e8 * 18.0 ** 2,
              "inertia_xz": 1.0e9, "rho": 1020.0, "g": 9.80665, "added_stiffness[6,6]": 9.8e7,
              "added_damping[1,1]": 2.0e5, "initial_surge": 2.0, "initial_heave": 1.0, "initial_pitch": 0.01,
              "initial_yaw": 0.05, "initial_sway_velocity": 0.1, "initial_roll_rate": 0.001, "fairlead2_z0": -90.0}
FORCE_INPUTS = [f"fairlead{j}_f{a}" for j in range(1, 5) for a in "xyz"]
WATER_INPUTS = [f"{stem}[{i}]" for stem, _, _ in WATER_FAMILIES for i in range(1, N + 1)]
OUTPUTS = ([f"fairlead{j}_{q}{a}" for j in range(1, 5) for q in ("", "v") for a in "xyz"]
           + [name for name, _, _ in MOTIONS] + list(RATE_NAMES) + ["wetted_length"]
           + [f"water_point_{a}[{i}]" for a in "xyz" for i in range(1, N + 1)])


class SurfaceRates:
    """The surface rate Hull.fmu moves its surface on over a step (hull_slave.py): along the water points'
    paths from the elevation inputs of the last three steps (surface_rate_along_path), the elevation-rate
    input in the first two steps."""

    def __init__(self):
        self.elevations, self.steps, self.last_s = [], [], 0.0

    def copy(self):
        other = SurfaceRates()
        other.elevations, other.steps, other.last_s = [e.copy() for e in self.elevations], list(self.steps), self.last_s
        return other

    def water(self, water, step_s):
        """``water`` with the rate the FMU uses over its next step of ``step_s``."""
        elevations = [np.array(water.elevation_m, dtype=float)] + self.elevations
        steps = [self.last_s] + self.steps
        rate = surface_rate_along_path(elevations, steps)
        self.elevations, self.steps, self.last_s = elevations[:2], steps[:1], step_s
        return water if rate is None else water._replace(elevation_rate_m_s=rate)


def library_outputs(model, state, surface_z):
    out = model.outputs(state, surface_z)
    return np.concatenate([np.hstack([out.fairlead_positions_m, out.fairlead_velocities_m_s]).ravel(), out.offsets,
                           out.rates, [out.wetted_length_m], out.water_points_m.T.ravel()])


def inputs_at(t, outputs):
    """Fairlead forces (springs and a vertical pull) and synthetic water kinematics at the water points."""
    fairleads = outputs[:24].reshape(4, 6)[:, :3]
    points = outputs[-3 * N:].reshape(3, N).T
    forces = np.column_stack([-3e5 * fairleads[:, 0], -3e5 * fairleads[:, 1], np.full(4, -1.0e7)])
    w = 2 * np.pi / 12.0
    decay = np.exp(points[:, 2] / 60.0)
    velocity = np.column_stack([0.8 + 1.5 * decay * np.cos(w * t), 0.1 * decay, 1.5 * decay * np.sin(w * t)])
    acceleration = np.column_stack([1.5 * w * decay * np.sin(w * t), np.zeros(N), -1.5 * w * decay * np.cos(w * t)])
    pressure = 1025 * 9.81 * 1.2 * decay * np.cos(w * t)
    elevation = np.full(N, 1.2 * np.cos(w * t))
    elevation_rate = np.full(N, -1.2 * w * np.sin(w * t))
    water = WaterKinematics(velocity, acceleration, pressure, elevation, elevation_rate)
    vector = np.concatenate([velocity.T.ravel(), acceleration.T.ravel(), pressure, elevation, elevation_rate])
    return forces, water, vector, elevation_rate[-1]


def test_fmpy_equals_library_and_rolls_back(fmu_dir):
    model, state = build_hull({**default_parameters(), **PARAMETERS})
    host = FmpyHost(fmu_dir / "Hull.fmu", PARAMETERS)
    vin, vout = host.real_references(FORCE_INPUTS + WATER_INPUTS), host.real_references(OUTPUTS)
    try:
        expected = library_outputs(model, state, 0.0)
        np.testing.assert_allclose(host.get_real_vr(vout), expected, rtol=1e-13, atol=1e-12)
        saved, previous = None, None  # previous: the water inputs of the step before (tangent_rates)
        surface = SurfaceRates()
        for k in range(60):
            forces, water, vector, rate = inputs_at(k * STEP_S, expected)
            host.set_real_vr(vin, np.concatenate([forces.ravel(), vector]))
            if k == 40:
                saved, saved_state, saved_outputs, saved_previous = host.fmu.getFMUstate(), state.copy(), expected, previous
                saved_surface = surface.copy()
            host.step(STEP_S)
            water = surface.water(water, STEP_S)
            state = model.advance(state, STEP_S, water, forces, tangent_rates(water, previous, STEP_S))
            previous = (water.acceleration_m_s2, water.dynamic_pressure_Pa)
            # the water points are laid for the surface one step on: eta + h d(eta)/dt
            expected = library_outputs(model, state, water.elevation_m + STEP_S * water.elevation_rate_m_s)
            np.testing.assert_allclose(host.get_real_vr(vout), expected, rtol=1e-12, atol=1e-9)
        assert abs(expected[24]) > 1.0          # it moved (surge, m)
        # roll back to step 40 and redo one step: the same outputs
        host.fmu.setFMUstate(saved)
        host.steps = 40
        forces, water, vector, rate = inputs_at(40 * STEP_S, saved_outputs)
        host.set_real_vr(vin, np.concatenate([forces.ravel(), vector]))
        host.step(STEP_S)
        water = saved_surface.water(water, STEP_S)
        again = library_outputs(model, model.advance(saved_state, STEP_S, water, forces,
                                                     tangent_rates(water, saved_previous, STEP_S)),
                                water.elevation_m + STEP_S * water.elevation_rate_m_s)
        np.testing.assert_allclose(host.get_real_vr(vout), again, rtol=1e-12, atol=1e-9)
        host.fmu.freeFMUstate(saved)
    finally:
        host.close()


def test_defaults_run_standalone_and_float_up(fmu_dir):
    model, _ = reference_hull()
    rise = model.spar.draft_m - free_floating_draft_m(model.spar, model.rho_kg_m3)
    host = FmpyHost(fmu_dir / "Hull.fmu")
    try:
        refs = host.real_references(["heave", "surge", "pitch", "wetted_length", "fairlead1_x", "fairlead1_z"])
        np.testing.assert_allclose(host.get_real_vr(refs), [0, 0, 0, 198.12, -20.27, -106.62], atol=1e-12)
        heave = []
        for _ in range(300):
            host.step(STEP_S)
            heave.append(host.get_real_vr(refs)[0])
        # up to twice the rise after half a heave period (14.3 s), less what the heave drag takes
        assert 0.97 * 2 * rise < max(heave) < 2 * rise
        assert min(heave) >= 0.0
    finally:
        host.close()


@pytest.mark.parametrize("parameters, message", [
    ({"mass": -1.0}, "mass = -1 kg is out of range: must be > 0 kg"),
    ({"mass": 0.0}, "mass = 0 kg is out of range: must be > 0 kg"),
    ({"member1_a_z": -1100.0, "member1_station[2]": 1298.12},   # the keel through the seabed, stations consistent
     "member1_a_z = -1100 m is out of range: must be above the seabed z = -1018 m"),
    ({"member1_a_z": -1100.0}, "member1_station[2] = 396.24 m is out of range: must be the member length"),
    ({"member1_station[2]": 300.0}, "member1_station[2] = 300 m is out of range: must be the member length"),
    ({"member1_diameter[1]": float("nan")}, "member1_diameter[1] = nan m is out of range: must be a finite number"),
    ({"member1_cd[2]": -0.1}, "member1_cd[2] = -0.1 is out of range: must be >= 0"),
    ({"fairlead3_x0": float("inf")}, "fairlead3_x0 = inf m is out of range: must be a finite number"),
    ({"inertia_xy": 2e12}, "inertia_xx, inertia_yy, inertia_zz, inertia_xy, inertia_xz, inertia_yz"),
    ({"added_damping[2,3]": float("nan")}, "added_damping[2,3] = nan is out of range: must be a finite number"),
    ({"hull_dt": 0.0}, "hull_dt = 0 s is out of range: must be > 0 s"),
    ({"initial_heave": 250.0}, "initial_heave, initial_roll, initial_pitch"),
])
def test_bad_parameter_is_logged_and_the_step_discarded(fmu_dir, capfd, parameters, message):
    log = bad_parameters_are_discarded(fmu_dir / "Hull.fmu", parameters, OUTPUTS, capfd, STEP_S)
    assert message in log
    assert "Hull" in log and "t = 0 s" in log


@pytest.mark.parametrize("name, value, message", [
    ("fairlead3_fz", float("nan"), "fairlead3_fz = nan N is out of range: must be a finite number"),
    ("fairlead1_fx", float("inf"), "fairlead1_fx = inf N is out of range: must be a finite number"),
    ("water_vx[5]", float("nan"), "water_vx[5] = nan m/s is out of range: must be a finite number"),
    ("water_pressure[1]", float("inf"), "water_pressure[1] = inf Pa is out of range: must be a finite number"),
    ("water_elevation_rate[41]", float("nan"),
     "water_elevation_rate[41] = nan m/s is out of range: must be a finite number"),
])
def test_bad_input_is_logged_outputs_stay_finite(fmu_dir, capfd, name, value, message):
    host = FmpyHost(fmu_dir / "Hull.fmu")
    try:
        host.step(STEP_S)
        before = host.get_real(OUTPUTS)
        host.set_real([name], [value])
        with pytest.raises(FmuStepError, match="status 2"):
            host.step(STEP_S)
        np.testing.assert_array_equal(host.get_real(OUTPUTS), before)   # last finite values
        with pytest.raises(FmuStepError, match="status 2"):             # and it stays faulted
            host.step(STEP_S)
    finally:
        host.close()
    log = capfd.readouterr().out
    assert message in log and "t = 0.1 s" in log


def test_outputs_read_in_initialization_mode_are_those_of_the_values_set(fmu_dir):
    from fmu_checks import outputs_in_initialization_mode

    during, after = outputs_in_initialization_mode(fmu_dir / "Hull.fmu", PARAMETERS, OUTPUTS)
    np.testing.assert_allclose(during, after, rtol=1e-13, atol=1e-12)
    assert during[OUTPUTS.index("surge")] == pytest.approx(2.0)   # initial_surge, not the default 0
