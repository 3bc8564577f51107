"""The hull rows of `moorcosim check --raft` (orchestrator/peers/raft_hull.py).

Without RAFT: its band standard deviations against samples with known answers (a sinusoid of
amplitude a has std a / sqrt 2; RAFT's reference-point surge moved to the CG by z_CG times the
pitch), and ours against the same from a record. With RAFT (an interpreter that imports ``raft``:
this one, or MOORCOSIM_RAFT_PYTHON): the OC3 spar of RAFT's own design file, imported, against
RAFT in Hs 6 m, Tp 10 s, every row within its tolerance.
"""
import dataclasses
import importlib.util
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from moorcosim.orchestrator.peers.raft_hull import _raft_band_stds, our_band_stds, sea_band_rad_s
from moorcosim.orchestrator.system.examples import system_path
from moorcosim.orchestrator.system.file import load_system

DATA = Path(__file__).resolve().parent / "data" / "raft"


def _raft_like(w, surge, heave, pitch_deg, tension_psd, z_cg=-78.0):
    pair = lambda x: [np.real(np.atleast_2d(x)).tolist(), np.imag(np.atleast_2d(x)).tolist()]  # noqa: E731
    return {"w": list(w), "z_cg_m": z_cg, "surge": pair(surge), "heave": pair(heave), "pitch_deg": pair(pitch_deg),
            "fairlead_tension_psd": [list(tension_psd)]}


def test_raft_band_stds_are_those_of_the_amplitudes_in_the_band():
    w = np.arange(1, 81) * 0.0314159
    k = int(np.argmin(abs(w - 0.628)))          # one component at 0.628 rad/s (inside 0.314-1.2)
    surge, heave, pitch = (np.zeros(w.size, complex) for _ in range(3))
    surge[k], heave[k], pitch[k] = 0.5, 0.2j, 1.0 + 0.0j          # m, m, deg
    heave[3] = 10.0                                                # 0.126 rad/s: outside the band
    psd = np.zeros(w.size)
    psd[k] = 4.0e6 / (w[1] - w[0])                                 # N^2/(rad/s): variance 4e6 N^2
    stds = _raft_band_stds(_raft_like(w, surge, heave, pitch, psd), (0.314, 1.2))
    # the CG's surge: 0.5 m + z_CG (-78 m) x 1 deg in phase
    assert stds["surge"] == pytest.approx(abs(0.5 - 78.0 * math.radians(1.0)) / math.sqrt(2), rel=1e-12)
    assert stds["heave"] == pytest.approx(0.2 / math.sqrt(2), rel=1e-12)
    assert stds["pitch"] == pytest.approx(1.0 / math.sqrt(2), rel=1e-12)
    assert stds["line1"] == pytest.approx(2.0e3, rel=1e-12)


def test_our_band_stds_are_those_of_a_record_with_known_parts():
    t = np.arange(0.0, 3800.0, 0.1)
    ramp = 200.0
    omega = 2 * np.pi * 100 / 3600.0          # a whole number of cycles after the ramp (0.1745 rad/s)
    wave = 2 * np.pi * 600 / 3600.0           # 1.047 rad/s
    results = dataclasses.make_dataclass("R", ["time_s", "surge_m", "heave_m", "pitch_rad", "fairlead_tension_N"])(
        t, 3.0 * np.sin(omega * (t - ramp)) + 0.4 * np.sin(wave * (t - ramp)), 0.1 * np.cos(wave * (t - ramp)),
        np.radians(2.0) * np.sin(wave * (t - ramp)), (1e6 + 5e4 * np.sin(wave * (t - ramp)))[:, None])
    stds = our_band_stds(results, ramp, (0.314, 1.2))
    assert stds["surge"] == pytest.approx(0.4 / math.sqrt(2), rel=1e-6)      # the slow part is outside the band
    assert stds["heave"] == pytest.approx(0.1 / math.sqrt(2), rel=1e-6)
    assert stds["pitch"] == pytest.approx(2.0 / math.sqrt(2), rel=1e-6)
    assert stds["line1"] == pytest.approx(5e4 / math.sqrt(2), rel=1e-6)


def test_the_band_is_the_seas():
    case = load_system(system_path("oc3_hywind")).case("hs6_tp10")
    assert sea_band_rad_s(case) == pytest.approx((math.pi / 10.0, 1.2))


def _raft_python():
    """MOORCOSIM_RAFT_PYTHON, else this interpreter if it imports RAFT (a module named raft with a
    Model: PyPI has other packages called raft), else None."""
    python = os.environ.get("MOORCOSIM_RAFT_PYTHON")
    if python:
        return python
    if importlib.util.find_spec("raft") is None:
        return None
    probe = subprocess.run([sys.executable, "-c", "import raft; raft.Model"], capture_output=True)
    return sys.executable if probe.returncode == 0 else None


@pytest.mark.slow
@pytest.mark.skipif(_raft_python() is None, reason="RAFT is not installed (pip install openraft, or set "
                                                  "MOORCOSIM_RAFT_PYTHON to a Python that has it)")
def test_oc3_against_raft_passes_every_hull_row(tmp_path):
    system = tmp_path / "oc3.toml"
    command = [sys.executable, "-m", "moorcosim.orchestrator.cli"]
    subprocess.run(command + ["import-raft", str(DATA / "OC3spar.yaml"), "--out", str(system)], check=True,
                   capture_output=True)
    done = subprocess.run(command + ["check", str(system), "--case", "case3", "--statics-only", "--raft",
                                     str(DATA / "OC3spar.yaml"), "--raft-python", _raft_python()],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    hull = [line for line in done.stdout.splitlines() if line.startswith("hull")]
    assert len(hull) == 8 and all(line.endswith("pass") for line in hull)


def test_a_missing_raft_or_design_is_one_message_before_any_run(tmp_path):
    from moorcosim.orchestrator.peers.raft_hull import RaftMissing, require_raft

    design = DATA / "OC3spar.yaml"
    with pytest.raises(ValueError, match=r"--raft = '.*nothing\.yaml': no such RAFT design file"):
        require_raft(tmp_path / "nothing.yaml")
    with pytest.raises(RaftMissing, match=r"--raft-python = '/no/such/python': cannot be run"):
        require_raft(design, "/no/such/python")
    if _raft_python() != sys.executable:     # this interpreter has no RAFT (or another module named raft)
        with pytest.raises(RaftMissing, match=r"pip install openraft there \(it pulls in WISDEM\), or give "
                                               r"--raft-python a Python that has it"):
            require_raft(design)
