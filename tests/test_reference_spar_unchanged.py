"""The reference spar's results do not move unnoticed: a 1-hour coupled run of examples/jip_spar.toml,
both cases, every statistic of every quantity within 0.1 % of tests/data/reference_spar_1h (first the
spar-only hull's of commit 630b2ad, which the members hull reproduced, issue 21; made again when the
coupling changed the results on purpose, issue 25: its README says what moved and why).

Slow (two coupled runs of 400 s ramp + 1 h, about 3 min on 2 cores): `python -m pytest -m slow
tests/test_reference_spar_unchanged.py`.
"""
import csv
import subprocess
import sys
from pathlib import Path

import pytest

REFERENCE = Path(__file__).parent / "data" / "reference_spar_1h" / "statistics_all.csv"
STATISTICS = ("mean", "std_wf", "std_lf", "std_total", "max", "min")


def _rows(path: Path) -> dict:
    with open(path, newline="") as f:
        return {(r["case"], r["analysis"], r["quantity"]): r for r in csv.DictReader(f)}


def _floor(row: dict) -> float:
    """The absolute tolerance below which a statistic is numerical noise: 1e-9 of the quantity's
    largest magnitude (the sway and roll of a wave-plane sea are ~1e-11 m, deg: zero)."""
    return 1e-9 * max(abs(float(row["max"])), abs(float(row["min"])), 1.0)


@pytest.mark.slow
def test_one_coupled_hour_is_within_a_tenth_of_a_percent_of_the_reference_file(tmp_path):
    subprocess.run([sys.executable, "-m", "moorcosim.orchestrator.cli", "run", "jip_spar", "--analysis", "coupled",
                    "--duration", "3600", "--workers", "1", "--out", str(tmp_path)], check=True, capture_output=True)
    reference, ours = _rows(REFERENCE), _rows(tmp_path / "statistics_all.csv")
    assert ours.keys() == reference.keys()
    worst = 0.0
    for key, ref in reference.items():
        for stat in STATISTICS:
            a, b = float(ours[key][stat]), float(ref[stat])
            tolerance = max(1e-3 * abs(b), _floor(ref))
            assert abs(a - b) <= tolerance, f"{key} {stat}: {a!r} vs {b!r} before"
            if abs(b) > _floor(ref):
                worst = max(worst, abs(a - b) / abs(b))
    assert worst < 1e-3
