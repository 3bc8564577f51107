"""The fairlead stiffness (interface Jacobian) of the quasi-static lines and MooringLine.fmu's
``fairlead_k{r}{c}`` outputs.

``K[i, j] = d(fairlead force)_i / d(fairlead position)_j`` (N/m, earth frame) of the force of the line
on the fairlead. Checked against what the code under test does not compute itself:

1. :meth:`QuasiStaticLine.stiffness_N_m` and :meth:`MultiSegmentQuasiStaticLine.stiffness_N_m` against
   central differences (1e-3 m) of the fairlead force the same lines solve, at fairleads off the
   line's azimuth too;
2. the reference line's stiffness against MoorPy's (a moorpy.System of the one line between two fixed
   points, its end-B stiffness ``Line.KB`` and ``Point.getStiffnessA``; MoorPy's sign is K = -dF/dx);
3. the exported FMU: quasi-static mode against central differences of its own ``fairlead_f*`` outputs,
   dynamic mode against the library's catenary stiffness at the fairlead node at the end of a step (the
   position input plus the step times the velocity input), zeros once broken, the warning when the
   catenary has no solution.
"""
import math

import numpy as np
import pytest
from test_multi_catenary import _chain, _polyester   # MoorPy 1.3's chain and polyester, as there

from moorcosim.fmus.common import reference_case as ref
from moorcosim.fmus.mooring_line.composition import Joint, LineComposition, Segment
from moorcosim.fmus.mooring_line.interface import mooring_line_table, reference_anchor
from moorcosim.fmus.mooring_line.line_type import LineType, reference_line_type
from moorcosim.fmus.mooring_line.quasi_static import (
    MultiSegmentQuasiStaticLine,
    QuasiStaticLine,
    quasi_static_line,
)
from moorcosim.orchestrator.cosim.hosts import FmpyHost

RHO, G, DEPTH = ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2, ref.WATER_DEPTH_M
SEABED_Z = -DEPTH
FAIRLEAD_1 = np.array(ref.fairlead_at_rest(1))
ANCHOR_1 = np.array(reference_anchor(1))
STIFFNESS = [f"fairlead_k{r}{c}" for r in "xyz" for c in "xyz"]
FORCE = ["fairlead_fx", "fairlead_fy", "fairlead_fz"]
POSITION = ["fairlead_x", "fairlead_y", "fairlead_z"]
STEP_S = 0.1

# the reference line at rest, surged 40 m away from its anchor (taut), 60 m towards it, and swayed
# 35 m (with heave), so that the anchor-fairlead azimuth is no longer along x
REFERENCE_FAIRLEADS = [FAIRLEAD_1, FAIRLEAD_1 + [40.0, 0.0, 0.0], FAIRLEAD_1 + [-60.0, 0.0, 0.0],
                       FAIRLEAD_1 + [10.0, 35.0, -3.0]]


# tests/test_multi_catenary.py's two cases: semi-taut chain-polyester-chain with a 100 kN buoy at the
# upper joint, and chain-clump-chain on an azimuth of 120 deg
BUOY = Joint(mass_kg=5000.0, volume_m3=(100e3 / G + 5000.0) / RHO)
CLUMP = Joint(mass_kg=20000.0, volume_m3=20000.0 / 7850.0)
MULTI_CASES = {
    "buoy": (LineComposition((Segment(_chain(400.0)), Segment(_polyester(1800.0)), Segment(_chain(100.0))),
                             (Joint(), BUOY)), np.array([-2130.0, 0.0, SEABED_Z])),
    "clump": (LineComposition((Segment(_chain(800.0)), Segment(_chain(1200.0))), (CLUMP,)),
              FAIRLEAD_1 + [1600.0 * math.cos(math.radians(120.0)), 1600.0 * math.sin(math.radians(120.0)),
                            SEABED_Z - FAIRLEAD_1[2]]),
}
MULTI_OFFSETS = [np.zeros(3), np.array([25.0, -30.0, 2.0]), np.array([-40.0, 15.0, -2.0])]


def _reference_line(friction=0.0):
    return QuasiStaticLine(reference_line_type(), ANCHOR_1, RHO, G, SEABED_Z, friction)


def _central_difference(force, fairlead, step=1e-3):
    """d force / d fairlead (3, 3) by central differences of ``force(fairlead) -> (3,)``."""
    k = np.zeros((3, 3))
    for j in range(3):
        d = np.zeros(3)
        d[j] = step
        k[:, j] = (np.asarray(force(fairlead + d)) - np.asarray(force(fairlead - d))) / (2.0 * step)
    return k


def _relative(a, b):
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(b))


# ============================================================================================
# 1. the quasi-static lines against central differences of their own forces
# ============================================================================================
@pytest.mark.parametrize("friction", [0.0, 0.5])
@pytest.mark.parametrize("k", range(len(REFERENCE_FAIRLEADS)))
def test_single_segment_stiffness_is_the_central_difference_of_the_force(k, friction):
    fairlead = REFERENCE_FAIRLEADS[k]
    line, probe = _reference_line(friction), _reference_line(friction)
    stiffness = line.stiffness_N_m(line.solve_forces(fairlead)[1])
    fd = _central_difference(lambda x: probe.solve_forces(x)[0][:3], fairlead)
    assert stiffness.shape == (3, 3)
    assert _relative(stiffness, fd) < 1e-5
    if friction == 0.0:  # a conservative spring: symmetric and negative semi-definite
        scale = np.linalg.norm(stiffness)
        np.testing.assert_allclose(stiffness, stiffness.T, atol=1e-12 * scale)
        assert np.linalg.eigvalsh(stiffness).max() <= 1e-12 * scale


@pytest.mark.parametrize("offset", range(len(MULTI_OFFSETS)))
@pytest.mark.parametrize("case", sorted(MULTI_CASES))
def test_multi_segment_stiffness_is_the_central_difference_of_the_force(case, offset):
    composition, anchor = MULTI_CASES[case]
    fairlead = FAIRLEAD_1 + MULTI_OFFSETS[offset]
    line = quasi_static_line(composition, anchor, RHO, G, SEABED_Z)
    probe = quasi_static_line(composition, anchor, RHO, G, SEABED_Z)
    assert isinstance(line, MultiSegmentQuasiStaticLine)
    stiffness = line.stiffness_N_m(line.solve_forces(fairlead)[1])
    fd = _central_difference(lambda x: probe.solve_forces(x)[0][:3], fairlead)
    assert _relative(stiffness, fd) < 1e-5
    scale = np.linalg.norm(stiffness)
    np.testing.assert_allclose(stiffness, stiffness.T, atol=1e-9 * scale)
    assert np.linalg.eigvalsh(stiffness).max() <= 1e-9 * scale


# ============================================================================================
# 2. the reference line against MoorPy
# ============================================================================================
def _moorpy_stiffness(fairlead):
    """(MoorPy's end-B stiffness Line.KB, the fairlead Point's getStiffnessA) of the reference line
    between its anchor and ``fairlead``, both fixed points (MoorPy's sign: K = -dF/dx)."""
    import moorpy

    lt = reference_line_type()
    ms = moorpy.System(depth=DEPTH, rho=RHO, g=G)
    ms.setLineType(name="reference", lineType=dict(m=lt.mass_per_length_kg_m, d_vol=lt.diameter_m, EA=lt.ea_N))
    ms.addPoint(1, ANCHOR_1.copy())
    ms.addPoint(1, np.asarray(fairlead, dtype=float).copy())
    ms.addLine(lt.length_m, "reference", nSegs=40, pointA=1, pointB=2)
    ms.initialize()
    line = ms.lineList[0]
    line.staticSolve(tol=1e-9)
    # the same line: MoorPy's wet weight is ours
    assert line.type["w"] == pytest.approx(lt.wet_weight_N_m(RHO, G), rel=1e-12)
    return line.KB.copy(), ms.pointList[1].getStiffnessA(lines_only=True), line.fB.copy()


@pytest.mark.parametrize("k", range(len(REFERENCE_FAIRLEADS)))
def test_reference_line_stiffness_agrees_with_moorpy(k):
    fairlead = REFERENCE_FAIRLEADS[k]
    line = _reference_line()
    forces, state = line.solve_forces(fairlead)
    ours = line.stiffness_N_m(state)
    kb, k_point, f_b = _moorpy_stiffness(fairlead)
    np.testing.assert_allclose(forces[:3], f_b, rtol=1e-6, atol=1e-6 * forces.fairlead_tension_N)
    for theirs in (kb, k_point):
        assert _relative(-ours, theirs) < 1e-3


# ============================================================================================
# 3. the exported FMU
# ============================================================================================
def test_stiffness_outputs_are_the_last_nine_contiguous_variables():
    names = [v.name for v in mooring_line_table()]
    assert names[-9:] == STIFFNESS
    assert all(v.unit == "N/m" and v.causality == "output" for v in mooring_line_table().variables[-9:])


def test_quasi_static_fmu_stiffness_is_the_central_difference_of_its_forces(fmu_dir):
    host = FmpyHost(fmu_dir / "MooringLine.fmu")
    vin, vk, vf = host.real_references(POSITION), host.real_references(STIFFNESS), host.real_references(FORCE)
    try:
        for fairlead in (FAIRLEAD_1, FAIRLEAD_1 + [10.0, 35.0, -3.0]):
            host.set_real_vr(vin, fairlead)
            stiffness = host.get_real_vr(vk).reshape(3, 3)

            def force(x):
                host.set_real_vr(vin, x)
                return host.get_real_vr(vf)

            fd = _central_difference(force, fairlead)
            assert _relative(stiffness, fd) < 1e-5
            host.set_real_vr(vin, fairlead)  # back: the same (to the warm-started solve's last bits)
            np.testing.assert_allclose(host.get_real_vr(vk).reshape(3, 3), stiffness, rtol=1e-9,
                                       atol=1e-9 * np.linalg.norm(stiffness))
            host.step(STEP_S)
    finally:
        host.close()


def test_quasi_static_fmu_stiffness_is_zero_once_broken(fmu_dir):
    host = FmpyHost(fmu_dir / "MooringLine.fmu", {"break_time": 0.15})
    try:
        host.step(STEP_S)
        assert np.linalg.norm(host.get_real(STIFFNESS)) > 1e4  # intact: the catenary's, ~4e4 N/m
        host.step(STEP_S)
        np.testing.assert_array_equal(host.get_real(STIFFNESS), 0.0)
    finally:
        host.close()


def test_dynamic_fmu_stiffness_is_the_catenarys_at_the_end_of_step_fairlead(fmu_dir, capfd):
    """The finite-element line's stiffness outputs: the catenary's at its fairlead node after the step
    (the position input plus the step times the velocity input), not at the position input."""
    library = _reference_line()

    def catenary(x):
        return library.stiffness_N_m(library.solve_forces(x)[1]).ravel()

    host = FmpyHost(fmu_dir / "MooringLine.fmu", {"mode": "dynamic", "break_time": 0.35})
    vin, vk = host.real_references(POSITION), host.real_references(STIFFNESS)
    vv = host.real_references(["fairlead_vx", "fairlead_vy", "fairlead_vz"])
    moved = FAIRLEAD_1 + [1.0, 0.5, -0.2]
    velocity = np.array([2.0, -1.0, 0.5])
    try:
        np.testing.assert_allclose(host.get_real_vr(vk), catenary(FAIRLEAD_1), rtol=1e-9, atol=1e-9 * 4e4)
        host.set_real_vr(vin, moved)
        host.set_real_vr(vv, velocity)
        host.step(STEP_S)
        end = moved + STEP_S * velocity
        np.testing.assert_allclose(host.get_real_vr(vk), catenary(end), rtol=1e-9, atol=1e-9 * 4e4)
        assert np.max(np.abs(catenary(end) - catenary(moved))) > 1e-6 * 4e4   # the two differ
        # set again without a step: the line has not moved, nor its stiffness
        off_axis = FAIRLEAD_1 + [2.0, 1.5, 0.3]
        host.set_real_vr(vin, off_axis)
        host.set_real_vr(vv, np.zeros(3))
        both = host.get_real(FORCE + STIFFNESS)
        np.testing.assert_allclose(both[3:], catenary(end), rtol=1e-9, atol=1e-9 * 4e4)
        host.step(STEP_S)
        stiffness = host.get_real_vr(vk)
        np.testing.assert_allclose(stiffness, catenary(off_axis), rtol=1e-9, atol=1e-9 * 4e4)
        assert abs(stiffness[1]) > 1.0  # kxy: the azimuth is off x
        host.step(STEP_S)
        host.step(STEP_S)  # ends at 0.4 s, after 0.35 s: broken
        assert host.get_real(["fairlead_tension"])[0] == 0.0
        np.testing.assert_array_equal(host.get_real_vr(vk), 0.0)
    finally:
        host.close()
    assert "the fairlead stiffness outputs" not in capfd.readouterr().out


def test_dynamic_slave_keeps_its_stiffness_and_warns_once_when_the_catenary_fails(monkeypatch):
    """The slave itself (no FMI): a companion catenary that cannot be solved leaves the previous
    stiffness and logs one warning, however often it fails."""
    from moorcosim.fmus.common.validation import InputError
    from moorcosim.fmus.mooring_line.mooring_line_slave import MooringLine

    slave = MooringLine(instance_name="line")
    slave.other[slave.table.index("mode")] = "dynamic"
    slave.setup_experiment(0.0)
    slave.exit_initialization_mode()
    vk = [slave.table.index(name) for name in STIFFNESS]
    assert slave.do_step(0.0, STEP_S)
    before = np.array(slave.get_real(vk))
    assert np.linalg.norm(before) > 1e4
    messages = []
    monkeypatch.setattr(slave, "log", lambda text, *args, **kwargs: messages.append(text))

    def fails(_fairlead):
        raise InputError("fairlead_z", -1100.0, "must be above the seabed", "m")

    monkeypatch.setattr(slave._companion, "solve_forces", fails)
    for k in (1, 2):
        assert slave.do_step(k * STEP_S, STEP_S)
        np.testing.assert_array_equal(slave.get_real(vk), before)
    assert len(messages) == 1 and "the catenary has no solution" in messages[0]
