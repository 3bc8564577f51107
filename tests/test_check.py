"""`moorcosim check`: the user's own system against the peer codes (MoorPy statics, MoorDyn dynamics
through the exported MoorDyn file), with its table and verdict."""
from __future__ import annotations

import csv
import importlib.util
from pathlib import Path

import pytest

from moorcosim.orchestrator.cli import main
from moorcosim.orchestrator.peers import check
from moorcosim.orchestrator.system.file import load_system

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "moordyn"


def test_statics_of_the_semi_taut_example_agree_with_moorpy(tmp_path, capsys):
    """Each of the 8 lines' fairlead and anchor tension at equilibrium and at a 50.9 m offset
    (5 % of the depth) against MoorPy: within 0.1 %; the command exits 0 and writes the table."""
    table = tmp_path / "check.csv"
    assert main(["check", "semi_taut_spar", "--statics-only", "--out", str(table)]) == 0
    printed = capsys.readouterr().out
    assert "verdict: PASS: 32 of 32 comparisons" in printed
    with table.open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 32 and {r["check"] for r in rows} == {"statics"}
    assert max(abs(float(r["deviation_percent"])) for r in rows) < 1e-3
    assert all(r["verdict"] == "pass" for r in rows)


@pytest.mark.slow
def test_dynamics_of_the_semi_taut_example_agree_with_a_converged_moordyn():
    """Under a 5 m / 12 s surge of the fairleads (60 s after a 24 s ramp, still water), every
    line's mean fairlead tension within 1 % and its standard deviation within 10 % (or the floor)
    of MoorDyn running the exported MoorDyn file, converged (its change between its last two
    resolutions at most half the tolerance). Opt-in (`pytest -m slow`, about a minute, the default
    suite's longest test): the buoyed leg's converged-peer check below stays in the default suite."""
    system = load_system(ROOT / "examples" / "semi_taut_spar.toml")
    rows, notes = check.dynamic_rows(system, system.cases[0], duration_s=84.0)
    assert len(rows) == 16
    assert all(r.peer_converged and r.peer_coarse is not None for r in rows)
    failed = [(r.line, r.quantity, r.deviation_percent) for r in rows if not r.passed]
    assert not failed, failed
    assert "MoorDyn RK4" in notes[1]


def test_a_buoyed_leg_moordyn_file_passes_against_a_converged_peer(tmp_path, capfd):
    """The buoyed-leg case (tests/data/moordyn/buoyed_legs.dat: four chain-polyester-chain legs,
    6 m3 buoys on legs 1 and 3, anchors at unequal radii, written with dtM 0.001 s and no tScheme,
    so MoorDyn's RK2) imported as a user would, then checked. The peer runs RK4 whatever the file
    says, its banner and progress stay out of the terminal, in the log beside the CSV. Measured
    over 150 s (the command's default): buoyed lines' std within 0.3 % of the converged peer,
    transverse lines' within 3.4 % (benchmarks/check_convergence.py has the resolution study)."""
    system_file = tmp_path / "buoyed.toml"
    assert main(["import-moordyn", str(DATA / "buoyed_legs.dat"), "--out", str(system_file)]) == 0
    capfd.readouterr()
    table = tmp_path / "check.csv"
    assert main(["check", str(system_file), "--out", str(table), "--duration", "84"]) == 0
    out, err = capfd.readouterr()
    assert "verdict: PASS: 24 of 24 comparisons" in out
    assert "t = " not in out + err and "MoorDyn v2" not in out + err  # MoorDyn's own output
    log = (tmp_path / "check_moordyn.log").read_text()
    assert "Running MoorDyn" in log and "4th order Runge-Kutta" in log and "2nd order Runge-Kutta" not in log
    with table.open() as f:
        rows = [r for r in csv.DictReader(f) if r["check"] == "dynamics"]
    assert len(rows) == 8 and all(r["verdict"] == "pass" and r["peer_change_percent"] for r in rows)
    std = {int(r["line"]): float(r["deviation_percent"]) for r in rows if r["quantity"].endswith("std")}
    assert abs(std[1]) < 2.0 and abs(std[3]) < 2.0, std  # the buoyed legs, along the motion
    assert abs(std[2]) < 10.0 and abs(std[4]) < 10.0, std  # across it: within 10 % without the floor


def test_a_small_std_passes_within_the_floor_and_a_large_one_does_not():
    """The tolerance of a tension std: 10 % of the peer's, or 1 % of the check's largest peer std."""
    floor = 0.01 * 290e3
    across = check.CheckRow("dynamics", 2, "fairlead tension std", 1.14e3, 1.47e3, 10.0, floor, 1.45e3)
    along = check.CheckRow("dynamics", 1, "fairlead tension std", 250e3, 290e3, 10.0, floor, 289e3)
    assert across.deviation_percent < -20 and across.passed and across.allowed_N == floor
    assert not along.passed and along.verdict == "FAIL" and along.allowed_N == 29e3


def test_a_deviation_counts_only_against_a_converged_peer():
    """A peer that changed by more than half the tolerance between its last two resolutions gives
    no verdict; the check is then INCONCLUSIVE, and only PASS exits 0."""
    drifting = check.CheckRow("dynamics", 1, "fairlead tension std", 250e3, 290e3, 10.0, 0.0, 270e3)
    steady = check.CheckRow("dynamics", 1, "fairlead tension mean", 1.0e6, 1.001e6, 1.0, 0.0, 1.0009e6)
    assert drifting.peer_change_percent > 5.0 and drifting.verdict == "unconverged peer" and not drifting.passed
    assert steady.verdict == "pass"
    assert check.verdict([steady])[0] == "PASS"
    word, line = check.verdict([steady, drifting])
    assert word == "INCONCLUSIVE" and "1 against a peer that is not converged" in line
    failing = check.CheckRow("dynamics", 3, "fairlead tension mean", 1.1e6, 1.0e6, 1.0, 0.0, 1.0e6)
    assert check.verdict([steady, drifting, failing])[0] == "FAIL"


def test_a_failed_comparison_makes_the_exit_code_1(monkeypatch, capsys):
    real = check.moorpy_line_tensions

    def off_by_a_percent(*args, **kwargs):  # a peer 1 % above: every statics row is outside 0.1 %
        return tuple(1.01 * t for t in real(*args, **kwargs))

    monkeypatch.setattr(check, "moorpy_line_tensions", off_by_a_percent)
    assert main(["check", "jip_spar", "--statics-only"]) == 1
    assert "verdict: FAIL: 0 of 16 comparisons within their tolerance, 16 outside it" in capsys.readouterr().out


def test_without_the_peers_the_command_says_how_to_get_them(monkeypatch, capsys):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "moorpy" else real(name, *a))
    assert main(["check", "jip_spar", "--statics-only"]) == 2
    assert "pip install 'moorcosim[peers]'" in capsys.readouterr().err
