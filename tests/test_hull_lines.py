"""Hull.fmu built with 3 and with 9 mooring lines (``build_fmus(hull_lines=...)``).

Checked against things outside the code: the published fairleads of the reference case for the
default build, the rule of the documented defaults for other counts (radius D/2, evenly spread
azimuths from 180 deg, the reference fairlead depth), and, through FMPy, the first-step response
of the hull at rest in still water to a constant force on one fairlead, from Newton-Euler with the
slender-body (strip theory) added mass of a vertical cylinder, written out here: the hull's
velocity after a short step h is h times its initial acceleration.
"""
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from fmu_checks import bad_parameters_are_discarded, outputs_in_initialization_mode

from moorcosim.fmus.common import kernel_cache
from moorcosim.fmus.hull.interface import hull_table, reference_members_hull
from moorcosim.orchestrator.cosim.build import build_fmus, load_in_new_process
from moorcosim.orchestrator.cosim.hosts import FmpyHost, FmuStepError

# the reference spar (docs/reference-case.md) and the Hull.fmu defaults of its coefficients
D_M, T_M, MASS_KG, CG_Z_M, K_PITCH_M = 40.54, 198.12, 2.592e8, -105.98, 62.33
K_YAW_M = D_M / (2.0 * np.sqrt(2.0))
RHO, G = 1025.0, 9.81
CA, CA_HEAVE = 1.0, 1.0
FAIRLEAD_Z_M = -106.62

H_S = 0.01          # one short step: velocities are h times the initial accelerations (see _analytic)
RATES = ["surge_velocity", "sway_velocity", "heave_velocity", "roll_rate", "pitch_rate", "yaw_rate"]


def fairlead_names(n: int, kind: str) -> list:
    """Names of the n lines' parameters ("param"), inputs ("input") or outputs ("output"), in line order."""
    if kind == "param":
        return [f"fairlead{j}_{a}0" for j in range(1, n + 1) for a in "xyz"]
    if kind == "input":
        return [f"fairlead{j}_f{a}" for j in range(1, n + 1) for a in "xyz"]
    if kind == "every input":   # the forces, then (last in the table) the interface-Jacobian stiffnesses
        return fairlead_names(n, "input") + [f"fairlead{j}_k{r}{c}" for j in range(1, n + 1) for r in "xyz" for c in "xyz"]
    return [f"fairlead{j}_{q}{a}" for j in range(1, n + 1) for q in ("", "v") for a in "xyz"]


def documented_fairleads(n: int) -> np.ndarray:
    """(n, 3) default fairleads as the docs state them: azimuth 180 + 360 (j - 1) / n deg, radius D/2,
    z = -106.62 m."""
    azimuth = np.radians(180.0 + 360.0 * np.arange(n) / n)
    return np.column_stack([D_M / 2 * np.cos(azimuth), D_M / 2 * np.sin(azimuth), np.full(n, FAIRLEAD_Z_M)])


def _analytic(fairlead_m, force_N):
    """Initial accelerations [dv/dt (3,), d(omega)/dt (3,)] of the upright hull at rest at its design
    draft in still water with ``force_N`` (3,) at ``fairlead_m`` (3,) (earth frame, SI).

    Newton-Euler about the CG, (M + A) acc = [F + (B - W) ez, r x F]. Rigid body: diag(m, m, m,
    m k_p^2, m k_p^2, m k_y^2). Added mass, strip theory: c = Ca rho pi D^2 / 4 per unit length on the
    wetted axis, s = z - z_G from the keel to the surface; a point of the axis accelerates by
    (xdd + s alpha_y, ydd - s alpha_x), so A_11 = A_22 = c L, A_15 = A_51 = c S1, A_24 = A_42 = -c S1,
    A_44 = A_55 = c S2 with S1 = int s ds, S2 = int s^2 ds; the keel disc adds a33 = Ca_h rho D^3 / 6
    in heave. Buoyancy B = rho g pi D^2 / 4 T at the centre of buoyancy on the axis (no moment upright).
    """
    area = np.pi * D_M ** 2 / 4
    c = CA * RHO * area
    s0, s1 = -T_M - CG_Z_M, -CG_Z_M
    length, first, second = s1 - s0, (s1 ** 2 - s0 ** 2) / 2, (s1 ** 3 - s0 ** 3) / 3
    mass = np.diag([MASS_KG] * 3 + [MASS_KG * K_PITCH_M ** 2] * 2 + [MASS_KG * K_YAW_M ** 2])
    added = np.zeros((6, 6))
    added[0, 0] = added[1, 1] = c * length
    added[0, 4] = added[4, 0] = c * first
    added[1, 3] = added[3, 1] = -c * first
    added[3, 3] = added[4, 4] = c * second
    added[2, 2] = CA_HEAVE * RHO * D_M ** 3 / 6
    lever = np.asarray(fairlead_m) - [0.0, 0.0, CG_Z_M]
    load = np.concatenate([np.asarray(force_N) + [0.0, 0.0, (RHO * area * T_M - MASS_KG) * G],
                           np.cross(lever, force_N)])
    return np.linalg.solve(mass + added, load)


def _expected_after_step(fairlead_m, force_N, h=H_S):
    """(the six rates, the velocity (3,) of ``fairlead_m``) after a step h from rest: h acc, and
    h (dv/dt + alpha x r) at the fairlead (Euler-angle rates = omega at zero angles)."""
    acc = _analytic(fairlead_m, force_N)
    lever = np.asarray(fairlead_m) - [0.0, 0.0, CG_Z_M]
    return h * acc, h * (acc[:3] + np.cross(acc[3:], lever))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """n -> folder with the FMUs built with Hull.fmu of n lines (n = 3, 4, 9), in one child process
    (a process that ran an FMU has the FMU's pythonfmu, without binaries, first on sys.path)."""
    root = tmp_path_factory.mktemp("hull_lines")
    code = ("import sys; from moorcosim.orchestrator.cosim.build import build_fmus\n"
            "for n in (3, 4, 9): build_fmus(sys.argv[1] + f'/{n}', hull_lines=n)")
    subprocess.run([sys.executable, "-c", code, str(root)], check=True, capture_output=True)
    return {n: root / str(n) for n in (3, 4, 9)}


def _host(folder, parameters=None):
    return FmpyHost(folder / "Hull.fmu", parameters)


# -- the interface ----------------------------------------------------------------------------

def test_default_build_has_the_reference_fairleads_in_todays_order():
    table = hull_table()
    for kind, causality in (("param", "parameter"), ("every input", "input"), ("output", "output")):
        names = [v.name for v in table.select(causality) if v.name.startswith("fairlead")]
        assert names == fairlead_names(4, kind)
    defaults = {v.name: v.default for v in table.variables}
    published = [(-20.27, 0.0, -106.62), (0.0, -20.27, -106.62), (20.27, 0.0, -106.62), (0.0, 20.27, -106.62)]
    for j, position in enumerate(published, 1):
        np.testing.assert_allclose([defaults[f"fairlead{j}_{a}0"] for a in "xyz"], position, atol=1e-12)
        np.testing.assert_allclose([defaults[f"fairlead{j}_{a}"] for a in "xyz"], position, atol=1e-12)
    # the documented rule for other counts gives the published four too
    np.testing.assert_allclose(documented_fairleads(4), published, atol=1e-12)


@pytest.mark.parametrize("n", [1, 3, 6, 9, 16])
def test_n_line_table_and_its_default_fairleads(n):
    table = hull_table(reference_members_hull(n_lines=n))
    defaults = {v.name: v.default for v in table.variables}
    for kind, causality in (("param", "parameter"), ("every input", "input"), ("output", "output")):
        assert [v.name for v in table.select(causality) if v.name.startswith("fairlead")] == fairlead_names(n, kind)
    rest = np.array([[defaults[f"fairlead{j}_{a}0"] for a in "xyz"] for j in range(1, n + 1)])
    np.testing.assert_allclose(rest, documented_fairleads(n), atol=1e-12)
    np.testing.assert_allclose(np.hypot(rest[:, 0], rest[:, 1]), D_M / 2, rtol=1e-14)   # on the hull surface
    assert np.all((-T_M <= rest[:, 2]) & (rest[:, 2] <= 0.0))


@pytest.mark.parametrize("bad", [0, -3, 2.0, True, "4"])
def test_bad_line_count_is_refused_naming_it(bad, tmp_path):
    with pytest.raises(ValueError, match="n_lines = .* is out of range: must be a whole number >= 1"):
        reference_members_hull(n_lines=bad)
    with pytest.raises(ValueError, match="hull_lines = .* is out of range: must be a whole number >= 1"):
        build_fmus(tmp_path, hull_lines=bad)


# -- the FMUs through FMPy --------------------------------------------------------------------

@pytest.mark.parametrize("n", [3, 9])
def test_model_description_has_n_lines_in_consecutive_references(built, n):
    from fmpy import read_model_description

    md = read_model_description(str(built[n] / "Hull.fmu"))
    refs = {v.name: v.valueReference for v in md.modelVariables}
    for kind in ("param", "input", "output"):
        vrs = [refs[name] for name in fairlead_names(n, kind)]
        assert vrs == list(range(vrs[0], vrs[0] + len(vrs)))
    assert f"fairlead{n + 1}_x0" not in refs and f"fairlead{n + 1}_fx" not in refs
    # the slave's module is named for its size (one process can hold Hull.fmu of several sizes); the default's is not
    with zipfile.ZipFile(built[n] / "Hull.fmu") as z, zipfile.ZipFile(built[4] / "Hull.fmu") as default:
        assert z.read("resources/slavemodule.txt").decode().strip() == f"hull_slave_n_lines{n}"
        assert default.read("resources/slavemodule.txt").decode().strip() == "hull_slave"
    starts = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("fairlead") and v.start}
    np.testing.assert_allclose([[starts[f"fairlead{j}_{a}0"] for a in "xyz"] for j in range(1, n + 1)],
                               documented_fairleads(n), atol=1e-12)


@pytest.mark.parametrize("n, parameters, message", [
    # (a members hull's fairlead may be any point of the rigid body, e.g. OC3's 5.2 m radius on a 6.5 m
    # column: the system file checks where it is, the FMU that it is a number)
    (9, {"fairlead9_z0": float("inf")}, "fairlead9_z0 = inf m is out of range: must be a finite number"),
    (3, {"fairlead3_y0": float("nan")}, "fairlead3_y0 = nan m is out of range: must be a finite number"),
])
def test_bad_fairlead_parameter_is_logged_and_the_step_discarded(built, capfd, n, parameters, message):
    log = bad_parameters_are_discarded(built[n] / "Hull.fmu", parameters, fairlead_names(n, "output") + RATES,
                                       capfd, 0.1)
    assert message in log


def test_bad_force_on_the_last_line_is_logged(built, capfd):
    host = _host(built[9])
    try:
        host.set_real(["fairlead9_fy"], [float("inf")])
        with pytest.raises(FmuStepError, match="status 2"):
            host.step(0.1)
    finally:
        host.close()
    assert "fairlead9_fy = inf N is out of range: must be a finite number" in capfd.readouterr().out


def test_outputs_in_initialization_mode_follow_the_last_fairlead(built):
    parameters = {"initial_surge": 2.0, "fairlead9_x0": 0.0, "fairlead9_y0": -D_M / 2, "fairlead9_z0": -50.0}
    during, after = outputs_in_initialization_mode(built[9] / "Hull.fmu", parameters,
                                                   ["fairlead9_x", "fairlead9_y", "fairlead9_z"])
    np.testing.assert_allclose(during, [2.0, -D_M / 2, -50.0], atol=1e-12)
    np.testing.assert_allclose(after, during, atol=1e-12)


def test_a_force_on_each_of_nine_fairleads_gives_the_analytic_first_step(built):
    """One 9-line instance, rolled back to t = 0 for each line: a force of 10 MN (outward, along the
    line and down, with a tangential part that twists the hull) on fairlead j alone. Rates and every
    fairlead velocity after one step of 0.01 s against h times Newton-Euler's accelerations."""
    n = 9
    rest = documented_fairleads(n)
    host = _host(built[n])
    try:
        forces_in, rates_out = host.real_references(fairlead_names(n, "input")), host.real_references(RATES)
        velocity_out = host.real_references([f"fairlead{j}_v{a}" for j in range(1, n + 1) for a in "xyz"])
        position_out = host.real_references([f"fairlead{j}_{a}" for j in range(1, n + 1) for a in "xyz"])
        np.testing.assert_allclose(host.get_real_vr(position_out).reshape(n, 3), rest, atol=1e-12)
        start = host.fmu.getFMUstate()
        for j in range(n):
            radial = rest[j, :2] / np.hypot(*rest[j, :2])
            force = 1.0e7 * np.array([0.8 * radial[0] - 0.3 * radial[1], 0.8 * radial[1] + 0.3 * radial[0], -0.5])
            applied = np.zeros((n, 3))
            applied[j] = force
            host.fmu.setFMUstate(start)
            host.steps = 0
            host.set_real_vr(forces_in, applied.ravel())
            host.step(H_S)
            rates, _ = _expected_after_step(rest[j], force)
            got = host.get_real_vr(rates_out)
            scale = np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]) * np.abs(rates[:3]).max() + (
                np.array([0.0, 0.0, 0.0, 1.0, 1.0, 1.0]) * np.abs(rates[3:]).max())
            np.testing.assert_array_less(np.abs(got - rates), 1e-5 * scale, err_msg=f"force on fairlead {j + 1}")
            velocities = host.get_real_vr(velocity_out).reshape(n, 3)
            expected = np.array([rates[:3] + np.cross(rates[3:], rest[k] - [0.0, 0.0, CG_Z_M]) for k in range(n)])
            np.testing.assert_allclose(velocities, expected, rtol=0, atol=1e-5 * np.abs(expected).max())
        host.fmu.freeFMUstate(start)
    finally:
        host.close()


def test_nine_line_hull_responds_as_the_four_line_hull_with_fairlead_1_there(built):
    """The same force at the same point: on fairlead 6 of the 9-line hull, or on fairlead 1 of the
    default hull moved there; 20 steps of 0.1 s give the same motions."""
    rest = documented_fairleads(9)[5]
    force = [4.0e6, -7.0e6, -1.2e7]
    moved = {f"fairlead1_{a}0": value for a, value in zip("xyz", rest)}
    nine, four = _host(built[9]), _host(built[4], moved)
    try:
        nine.set_real([f"fairlead6_f{a}" for a in "xyz"], force)
        four.set_real([f"fairlead1_f{a}" for a in "xyz"], force)
        outputs = RATES + ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        for _ in range(20):
            nine.step(0.1)
            four.step(0.1)
            np.testing.assert_allclose(nine.get_real(outputs), four.get_real(outputs), rtol=1e-12, atol=1e-15)
            np.testing.assert_allclose(nine.get_real([f"fairlead6_{a}" for a in "xyz"]),
                                       four.get_real([f"fairlead1_{a}" for a in "xyz"]), rtol=1e-12, atol=1e-12)
        assert abs(four.get_real(["pitch"])[0]) > 1e-4     # it moved (rad)
    finally:
        nine.close()
        four.close()


def test_three_symmetric_lines_leave_only_heave(built):
    """3 lines at 120 deg, each pulling 8 MN out and 5 MN down: no net horizontal force or moment,
    so only heave, (B - W - 3 x 5 MN) / (m + a33), as Newton-Euler has it."""
    rest = documented_fairleads(3)
    radial = rest[:, :2] / D_M * 2
    forces = np.column_stack([8e6 * radial, np.full(3, -5e6)])
    host = _host(built[3])
    try:
        host.set_real(fairlead_names(3, "input"), forces.ravel())
        host.step(H_S)
        got = host.get_real(RATES)
    finally:
        host.close()
    expected = sum(_expected_after_step(rest[j], forces[j])[0] for j in range(3)) - 2 * _expected_after_step(
        rest[0], np.zeros(3))[0]    # each term carries B - W once
    single = np.abs(_expected_after_step(rest[0], forces[0])[0])     # what one line alone would give
    np.testing.assert_allclose(got[2], expected[2], rtol=1e-5)
    assert np.abs(got[[0, 1]]).max() < 1e-9 * single[:2].max()          # m/s
    assert np.abs(got[[3, 4, 5]]).max() < 1e-9 * single[3:].max()       # rad/s
    area = np.pi * D_M ** 2 / 4
    assert expected[2] == pytest.approx(H_S * ((RHO * area * T_M - MASS_KG) * G - 1.5e7)
                                        / (MASS_KG + CA_HEAVE * RHO * D_M ** 3 / 6), rel=1e-12)


def _bundled_sources(fmu) -> dict:
    """The FMU's bundled physics sources but the slaves (what the kernel cache's version hashes),
    path within the package -> bytes."""
    prefix = "resources/moorcosim/fmus/"
    with zipfile.ZipFile(fmu) as z:
        return {name[len(prefix):]: z.read(name) for name in z.namelist()
                if name.startswith(prefix) and name.endswith(".py") and not name.endswith("_slave.py")}


def _installed_sources() -> dict:
    root = kernel_cache.PACKAGE_DIR
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in root.rglob("*.py")
            if "__pycache__" not in p.parts and not p.name.endswith("_slave.py")}


def test_other_line_counts_add_no_kernel_signature():
    """Slaves of 4, then 1, 3 and 9 lines in this process, each stepped with water rates and forces:
    after the 4-line one, no compiled kernel of the hull gains a type signature (numba compiles per
    signature; the kernels take the line count from their arrays' shapes)."""
    from numba.core.registry import CPUDispatcher

    from moorcosim.fmus.hull import hull_kernels
    from moorcosim.fmus.hull.hull_slave import Hull

    def run(n):
        slave = Hull(n_lines=n, instance_name=f"hull{n}")
        slave.setup_experiment(0.0)
        slave.enter_initialization_mode()
        slave.exit_initialization_mode()
        for k in range(3):
            slave.set_real([slave.table.index("fairlead1_fx")], [-1.0e6])
            slave.do_step(0.1 * k, 0.1)
        assert slave.fault is None and slave.model.n_fairleads == n

    kernels = {name: f for name, f in vars(hull_kernels).items() if isinstance(f, CPUDispatcher)}
    run(4)
    signatures = {name: list(f.signatures) for name, f in kernels.items()}
    assert signatures["advance_held"] and signatures["hull_outputs"]
    for n in (1, 3, 9):
        run(n)
        assert {name: list(f.signatures) for name, f in kernels.items()} == signatures


def _cache_files(root):
    return {p: (p.stat().st_size, p.stat().st_mtime_ns) for p in root.rglob("*") if p.is_file()}


@pytest.mark.slow
def test_other_line_counts_load_from_the_kernel_cache(built, tmp_path, monkeypatch):
    """In an empty kernel cache of its own: the 4-line Hull.fmu's first load (a new process, a fresh
    unzip) compiles; the 3- and 9-line ones, each in a new process, then write nothing to it.
    Slow: the first compile takes 25 s or more."""
    installed = _installed_sources()
    if any(_bundled_sources(built[n] / "Hull.fmu") != installed for n in (3, 4, 9)):
        pytest.skip("the physics sources were edited since the builds: the FMUs' cache version is not this one")
    monkeypatch.setenv(kernel_cache.ROOT_ENV, str(tmp_path / "cache"))
    load_in_new_process(built[4] / "Hull.fmu", steps=3)
    root = kernel_cache.version_dir()
    before = _cache_files(root)
    assert any(p.suffix == ".nbc" for p in before)
    for n in (3, 9):
        load_in_new_process(built[n] / "Hull.fmu", steps=3)
        assert _cache_files(root) == before, f"the {n}-line load compiled"
