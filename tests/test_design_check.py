"""Mooring design check: hand-computed line checks, the API RP 2SK factors, the offset check,
the rows of the design table (factor, upper and lower limits), its governing rows and CSV file,
and the errors for bad input."""
import csv
import math

import pytest

from moorcosim.fmus.common.validation import InputError
from moorcosim.orchestrator.design.check import (
    ANALYSES,
    CITATIONS,
    CONDITIONS,
    DEFAULT_CODE,
    DESIGN_COLUMNS,
    NO_VALUE,
    SAFETY_FACTORS,
    LineCheck,
    factor_row,
    governing_rows,
    line_check,
    lower_limit_row,
    offset_check,
    required_safety_factor,
    tension_row,
    upper_limit_row,
    write_design_csv,
)
from moorcosim.orchestrator.design.extremes import mpm_from_seeds


def test_api_rp_2sk_factor_table():
    """API RP 2SK 3rd ed. (2005), tension limits and factors of safety: intact, damaged, transient."""
    assert DEFAULT_CODE == "API-RP-2SK-3"
    assert SAFETY_FACTORS["API-RP-2SK-3"] == {
        ("dynamic", "intact"): 1.67, ("dynamic", "damaged"): 1.25, ("dynamic", "transient"): 1.05,
        ("quasi-static", "intact"): 2.00, ("quasi-static", "damaged"): 1.43, ("quasi-static", "transient"): 1.18,
    }
    assert "API RP 2SK" in CITATIONS["API-RP-2SK-3"] and "3rd ed." in CITATIONS["API-RP-2SK-3"]
    # the table's tension limits in % of MBL are the reciprocals: 60, 80, 95, 50, 70, 85 %
    for (analysis, condition), limit in {("dynamic", "intact"): 0.60, ("dynamic", "damaged"): 0.80,
                                         ("dynamic", "transient"): 0.95, ("quasi-static", "intact"): 0.50,
                                         ("quasi-static", "damaged"): 0.70,
                                         ("quasi-static", "transient"): 0.85}.items():
        assert 1.0 / required_safety_factor(analysis, condition) == pytest.approx(limit, abs=0.003)
    assert set(SAFETY_FACTORS) == set(CITATIONS)
    assert ANALYSES == ("dynamic", "quasi-static") and CONDITIONS == ("intact", "damaged", "transient")


def test_line_check_by_hand():
    # MBL 9.0 MN, tension 4.5 MN: SF = 2.0; dynamic intact needs 1.67: utilisation 1.67 / 2 = 0.835
    result = line_check(9.0e6, 4.5e6, "dynamic", "intact")
    assert isinstance(result, LineCheck)
    assert result.safety_factor == pytest.approx(2.0, rel=1e-15)
    assert result.required == 1.67
    assert result.utilisation == pytest.approx(0.835, rel=1e-15)
    assert result.passed
    # the same line in a quasi-static intact check: SF = 2.00 exactly at the limit passes
    boundary = line_check(9.0e6, 4.5e6, "quasi-static", "intact")
    assert boundary.safety_factor == 2.0 and boundary.utilisation == 1.0 and boundary.passed
    # 1 N more tension fails it
    assert not line_check(9.0e6, 4.5e6 + 1.0, "quasi-static", "intact").passed
    # damaged dynamic: MBL 5 MN, T = 4.2 MN: SF = 1.1905 < 1.25, utilisation = 1.25 x 4.2 / 5 = 1.05
    damaged = line_check(5.0e6, 4.2e6, "dynamic", "damaged")
    assert damaged.safety_factor == pytest.approx(5.0 / 4.2, rel=1e-15)
    assert damaged.utilisation == pytest.approx(1.05, rel=1e-14)
    assert not damaged.passed


@pytest.mark.parametrize("analysis, condition, factor", [
    ("dynamic", "intact", 1.67), ("dynamic", "damaged", 1.25), ("dynamic", "transient", 1.05),
    ("quasi-static", "intact", 2.00), ("quasi-static", "damaged", 1.43), ("quasi-static", "transient", 1.18),
])
def test_boundary_of_each_factor(analysis, condition, factor):
    # T = 1 MN and MBL = factor x 1 MN (an integer in N): SF is the factor itself, and passes
    mbl = round(factor * 100) * 1.0e4
    at_limit = line_check(mbl, 1.0e6, analysis, condition)
    assert at_limit.safety_factor == factor and at_limit.utilisation == 1.0 and at_limit.passed
    assert not line_check(mbl - 1.0, 1.0e6, analysis, condition).passed
    assert line_check(mbl + 1.0, 1.0e6, analysis, condition).passed


def test_offset_check_by_hand():
    # 1018 m of water, 61.08 m offset = 6 % of depth; against an 8 % limit: utilisation 0.75
    result = offset_check(61.08, 1018.0, 8.0)
    assert result.offset_percent_of_depth == pytest.approx(6.0, rel=1e-14)
    assert result.utilisation == pytest.approx(0.75, rel=1e-14)
    assert result.passed and result.offset_m == 61.08 and result.limit_percent_of_depth == 8.0
    assert offset_check(50.0, 1000.0, 5.0).passed  # exactly at 5 %: passes
    assert not offset_check(50.0 + 1e-9, 1000.0, 5.0).passed
    assert offset_check(0.0, 1000.0, 5.0).utilisation == 0.0


WHERE = {"load_case": "LC01", "condition": "intact", "kind": "intact", "analysis": "dynamic", "line": 1}


def test_the_tension_row_by_hand():
    row = tension_row(WHERE, "line1_fairlead_tension", 3.0e6, "3-hour MPM", 5.4e6)
    assert tuple(row) == DESIGN_COLUMNS
    assert row["check"] == "line tension" and row["design_value"] == 3.0e6 and row["limit"] == 5.4e6
    assert row["factor"] == pytest.approx(1.8, rel=1e-15) and row["required_factor"] == 1.67
    assert row["utilisation"] == pytest.approx(1.67 / 1.8, rel=1e-15)
    assert row["margin"] == pytest.approx(5.4e6 / 1.67 - 3.0e6, rel=1e-15)  # the tension that still passes, less T
    assert row["verdict"] == "pass" and row["unit"] == "N"
    # 3.3 MN: SF = 5.4 / 3.3 = 1.636 < 1.67: fails, and the margin is negative
    fails = tension_row(WHERE, "line1_fairlead_tension", 3.3e6, "3-hour 0.9 fractile", 5.4e6)
    assert fails["verdict"] == "fail" and fails["margin"] < 0
    transient = tension_row({**WHERE, "kind": "transient"}, "line1_fairlead_tension", 5.0e6, "after the break", 5.4e6)
    assert transient["required_factor"] == 1.05 and transient["verdict"] == "pass"  # SF 1.08


def test_the_limit_rows_by_hand():
    # anchor load: capacity 8 MN, factor 1.5 required, load 5 MN: factor 1.6, utilisation 0.9375
    anchor = factor_row("anchor load", WHERE, "line1_anchor_tension", 5.0e6, "b", 8.0e6, "anchor capacity", 1.5)
    assert anchor["factor"] == 1.6 and anchor["utilisation"] == pytest.approx(0.9375) and anchor["verdict"] == "pass"
    # anchor uplift: 1 kN against 0 allowed fails (infinite utilisation); 0 passes
    uplift = upper_limit_row("anchor uplift", WHERE, "line1_anchor_uplift", 1.0e3, "N", "b", 0.0, "uplift allowed")
    assert uplift["verdict"] == "fail" and uplift["utilisation"] == math.inf and uplift["margin"] == -1.0e3
    none = upper_limit_row("anchor uplift", WHERE, "line1_anchor_uplift", 0.0, "N", "b", 0.0, "uplift allowed")
    assert none["verdict"] == "pass" and none["utilisation"] == 0.0
    offset = upper_limit_row("offset", WHERE, "offset", 61.08, "m", "b", 81.44, "8 % of the depth")
    assert offset["utilisation"] == pytest.approx(0.75, rel=1e-3) and offset["verdict"] == "pass"
    # minimum tension: a lower limit; 200 kN against 0 passes with a 200 kN margin, -5 kN fails
    slack = lower_limit_row("minimum tension", WHERE, "line1_min_tension", 2.0e5, "N", "b", 0.0, "least tension")
    assert slack["verdict"] == "pass" and slack["margin"] == 2.0e5 and math.isnan(slack["utilisation"])
    assert lower_limit_row("minimum tension", WHERE, "line1_min_tension", -5e3, "N", "b", 0.0, "x")["verdict"] == "fail"


def test_the_governing_row_of_each_check_and_the_csv(tmp_path):
    # seed maxima of two lines; line 2 fails
    lines = {1: [3.02e6, 3.11e6, 2.95e6, 3.20e6, 3.07e6], 2: [4.10e6, 4.35e6, 4.02e6, 4.28e6, 4.15e6]}
    rows = [tension_row({**WHERE, "line": n}, f"line{n}_fairlead_tension", mpm_from_seeds(m).mpm, "MPM", 6.5e6)
            for n, m in lines.items()]
    rows += [lower_limit_row("minimum tension", {**WHERE, "line": n}, f"line{n}_min_tension", t, "N", "b", 0.0, "x")
             for n, t in ((1, 3e5), (2, 1e5))]
    assert [r["verdict"] for r in rows] == ["pass", "fail", "pass", "pass"]
    governing = governing_rows(rows)
    assert list(governing) == ["line tension", "minimum tension"]
    assert governing["line tension"]["line"] == 2 and governing["minimum tension"]["line"] == 2  # the least margin
    path = write_design_csv(tmp_path / "design.csv", rows)
    with open(path, newline="") as handle:
        read = list(csv.DictReader(handle))
    assert list(read[0]) == list(DESIGN_COLUMNS)
    for written, original in zip(read, rows):
        assert written["verdict"] == original["verdict"] and written["line"] == str(original["line"])
        assert float(written["design_value"]) == original["design_value"]  # round-trip exact
        assert float(written["margin"]) == original["margin"]


@pytest.mark.parametrize("kwargs, field", [
    (dict(analysis="static"), "analysis = 'static'"),
    (dict(condition="transit"), "condition = 'transit'"),
    (dict(condition="Intact"), "condition = 'Intact'"),
    (dict(mbl_N=None), "mbl_N = None"),
    (dict(mbl_N=0.0), "mbl_N = 0 N is out of range: must be > 0 N"),
    (dict(mbl_N=-5.0e6), "mbl_N = -5e+06 N"),
    (dict(mbl_N=float("nan")), "mbl_N = nan"),
    (dict(mbl_N="5e6"), "mbl_N = '5e6'"),
    (dict(design_tension_N=0.0), "design_tension_N = 0 N"),
    (dict(design_tension_N=None), "design_tension_N = None"),
    (dict(code="DNV-OS-E301"), "code = 'DNV-OS-E301'"),
])
def test_line_check_errors(kwargs, field):
    args = dict(mbl_N=5.0e6, design_tension_N=2.0e6, analysis="dynamic", condition="intact")
    args.update(kwargs)
    with pytest.raises(ValueError) as err:
        line_check(**args)
    assert isinstance(err.value, InputError) and str(err.value).startswith(field)


def test_offset_check_errors():
    with pytest.raises(InputError, match=r"^max_offset_m = -1 m"):
        offset_check(-1.0, 1000.0, 5.0)
    with pytest.raises(InputError, match=r"^depth_m = 0 m"):
        offset_check(10.0, 0.0, 5.0)
    with pytest.raises(InputError, match=r"^limit_percent_of_depth = 0 %"):
        offset_check(10.0, 1000.0, 0.0)
    with pytest.raises(InputError, match=r"^limit_percent_of_depth = 150 %"):
        offset_check(10.0, 1000.0, 150.0)
    with pytest.raises(InputError, match=r"^depth_m = None"):
        offset_check(10.0, None, 5.0)


def test_row_errors(tmp_path):
    with pytest.raises(InputError, match=r"^check = 'tension'"):
        factor_row("tension", WHERE, "q", 1e6, "b", 5e6, "MBL", 1.67)
    with pytest.raises(InputError, match=r"^design_value = nan"):
        upper_limit_row("offset", WHERE, "offset", math.nan, "m", "b", 80.0, "limit")
    with pytest.raises(InputError, match=r"^mbl_N = None"):
        tension_row(WHERE, "q", 1e6, "b", None)
    with pytest.raises(InputError, match=r"^where"):
        factor_row("anchor load", {"load_case": "LC"}, "q", 1e6, "b", 5e6, "capacity", 1.5)
    with pytest.raises(InputError, match=r"^rows\[0\]"):
        write_design_csv(tmp_path / "x.csv", [{"line": "1"}])


@pytest.mark.parametrize("verdicts, completed, not_a_verdict, code", [
    (["pass", "pass"], True, False, 0),
    (["pass", "fail"], True, True, 1),          # a failing check fails the quick set too
    (["pass", NO_VALUE], True, False, 1),       # missing evidence in a design verdict is not a pass
    (["pass", NO_VALUE], True, True, 0),        # ... in a set that says it is not one: it says so
    (["pass", "pass"], False, False, 1),        # a run failed
])
def test_the_exit_code_is_never_more_confident_than_the_evidence(verdicts, completed, not_a_verdict, code):
    from types import SimpleNamespace

    from moorcosim.orchestrator.design.command import exit_code

    summary = SimpleNamespace(checks=[{"verdict": v} for v in verdicts], completed=completed,
                              not_a_design_verdict=not_a_verdict)
    assert exit_code(summary) == code
