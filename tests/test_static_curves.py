"""`moorcosim static`: the reference case's static curves, against MoorPy's catenary."""
import csv

import numpy as np
import pytest
from moorpy.Catenary import catenary

from moorcosim.fmus.common import reference_case as ref
from moorcosim.fmus.mooring_line.interface import reference_anchor
from moorcosim.fmus.mooring_line.line_type import reference_line_type
from moorcosim.orchestrator.cli import main


def moorpy_fairlead_force(line, surge_m):
    """Force of line 1..4 on its fairlead (N, earth frame) by MoorPy's catenary, spar at ``surge_m``."""
    lt = reference_line_type()
    anchor = np.array(reference_anchor(line))
    fairlead = np.array(ref.fairlead_at_rest(line)) + [surge_m, 0.0, 0.0]
    span = fairlead[:2] - anchor[:2]
    horizontal = np.linalg.norm(span)
    w = lt.wet_weight_N_m(ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2)
    fah, fav, fbh, fbv, _ = catenary(horizontal, fairlead[2] - anchor[2], lt.length_m, lt.ea_N, w, CB=0, Tol=1e-10)
    # MoorPy's end-B forces are the line's pull on end B, horizontal along anchor -> fairlead
    return np.array([fbh * span[0] / horizontal, fbh * span[1] / horizontal, fbv])


@pytest.fixture(scope="module")
def static_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("static")
    assert main(["static", "--out", str(out)]) == 0
    return out


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def test_files_and_columns(static_dir):
    header, data = read(static_dir / "tension_offset.csv")
    assert header == ["offset_m", "line1_tension_kN", "line3_tension_kN"]
    np.testing.assert_allclose(data[:, 0], np.arange(-75, 76, 5))
    header, data = read(static_dir / "restoring.csv")
    assert header == ["offset_m", "restoring_force_kN"]
    np.testing.assert_allclose(data[:, 0], np.arange(0, 71, 5))
    for png in ("tension_offset.png", "restoring.png"):
        assert (static_dir / png).stat().st_size > 10_000


def test_tension_offset_against_moorpy(static_dir):
    _, data = read(static_dir / "tension_offset.csv")
    for offset, t1, t3 in data:
        assert t1 == pytest.approx(np.linalg.norm(moorpy_fairlead_force(1, offset)) / 1e3, rel=1e-6, abs=1e-3)
        assert t3 == pytest.approx(np.linalg.norm(moorpy_fairlead_force(3, offset)) / 1e3, rel=1e-6, abs=1e-3)
    zero = data[data[:, 0] == 0.0][0]
    assert zero[1] == pytest.approx(ref.PRETENSION_N / 1e3, abs=1e-3)  # the anchors give the pretension


def test_restoring_against_moorpy(static_dir):
    _, data = read(static_dir / "restoring.csv")
    for offset, restoring in data:
        total = sum(moorpy_fairlead_force(line, offset) for line in range(1, 5))
        assert restoring == pytest.approx(np.linalg.norm(total[:2]) / 1e3, rel=1e-6, abs=1e-3)
        if offset > 0:
            assert total[0] < 0.0  # it opposes the offset
    assert np.all(np.diff(data[:, 1]) > 0.0)


def test_restoring_meets_the_hull_current_drag_near_58_m(static_dir):
    # docs/hull-members.md: 1/2 rho Cd D draft U^2 = 4.17e6 N meets the restoring curve at ~58 m
    _, data = read(static_dir / "restoring.csv")
    drag_kN = 0.5 * ref.WATER_DENSITY_KG_M3 * 0.6 * ref.HULL_DIAMETER_M * ref.HULL_DRAFT_M * 1.3**2 / 1e3
    offset = np.interp(drag_kN, data[:, 1], data[:, 0])
    assert offset == pytest.approx(58.0, abs=2.0)
