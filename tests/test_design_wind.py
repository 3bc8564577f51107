"""Winds in the design set (orchestrator/design/load_cases.py), the mean-offset split
(orchestrator/design/offset_split.py, summary.offset_split_rows) and its report table; no FMU is run.

The split is checked on the windy reference spar of tests/test_wind_coupled.py (one 2000 m2 area,
C_s 1.0, 25 m above still water; a constant wind) against direct static equilibria and, for the
wind's part, against the hand force of that wind (the lines' horizontal pull balances it).
"""
import dataclasses
import hashlib
import json
import math
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

from moorcosim.fmus.common import kernel_cache
from moorcosim.orchestrator.analyses.equilibrium import solve_equilibrium
from moorcosim.orchestrator.design import load_cases as lc
from moorcosim.orchestrator.design.check import no_value_row, tension_row
from moorcosim.orchestrator.design.offset_split import offset_split
from moorcosim.orchestrator.design.report import render_report
from moorcosim.orchestrator.design.run_files import config_hash
from moorcosim.orchestrator.design.runner import DesignSummary
from moorcosim.orchestrator.design.summary import OFFSET_SPLIT_COLUMNS, offset_split_rows
from moorcosim.orchestrator.system.file import Current, loads_system
from test_wind_coupled import hand_wind, spar_text

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEMI_TAUT = (EXAMPLES / "semi_taut_spar.toml").read_text()   # its hull has windage
JIP = (EXAMPLES / "jip_spar.toml").read_text()               # no windage

BASE = """sea_states = [{ hs_m = 13.1, tp_s = 14.0, gamma = 2.0 }]
headings_deg = [0.0, 30.0]
currents = [{ speed_m_s = 1.3 }]
seeds = 2
conditions = ["intact", { name = "damaged_1", remove_lines = [1] }]
analyses = ["quasi_static"]
duration_s = 600.0
"""


def _system(text: str, design: str, name: str = "test.toml"):
    head = text.split("\n[design]\n")[0]
    return loads_system(head.rstrip() + "\n\n[design]\n" + design, name)


def _runs(text: str, design: str):
    system = _system(text, design)
    return system, lc.design_runs(lc.design_set(system))


def _problems(text: str, design: str) -> list[str]:
    with pytest.raises(lc.DesignSetError) as info:
        lc.design_set(_system(text, design))
    return info.value.problems


# -- the product ------------------------------------------------------------------------------------------
def test_winds_enter_the_product_and_a_set_without_them_keeps_its_ids_and_hashes():
    _, plain = _runs(SEMI_TAUT, BASE)
    _, none = _runs(SEMI_TAUT, BASE + 'winds = ["none"]\n')
    _, zero = _runs(SEMI_TAUT, BASE + "winds = [{ speed_10m_m_s = 0.0 }]\n")
    assert len(plain) == 1 * 2 * 1 * 2 * 2                   # sea x headings x current x conditions x seeds
    assert [r.run_id for r in plain] == [r.run_id for r in none] == [r.run_id for r in zero]
    assert plain[0].run_id == "hs13.1_tp14_g2_h0_c1.3_intact_quasi_static_s1" and plain[0].wind is None
    # the configuration hash of a run without wind: that of the parameters the runs had before winds
    run = plain[0]
    before = {"sea": {"hs_m": 13.1, "tp_s": 14.0, "gamma": 2.0}, "heading_deg": 0.0, "current_speed_m_s": 1.3,
              "current_heading_deg": 0.0, "condition": "intact", "removed_lines": [], "analysis": "quasi_static",
              "seed": 1, "duration_s": 600.0}
    payload = json.dumps({"system_toml": "x", "run": before, "fmus_version": kernel_cache.version()}, sort_keys=True)
    assert config_hash("x", run) == hashlib.sha256(payload.encode()).hexdigest()

    system, windy = _runs(SEMI_TAUT, BASE + 'winds = ["none", { speed_10m_m_s = 40.0 }, '
                                            '{ speed_10m_m_s = 30.0, heading_offset_deg = 30.0, spectrum = "api" }, '
                                            '{ speed_10m_m_s = 25.0, heading_deg = 90.0 }]\n')
    assert len(windy) == 4 * len(plain) and len({r.run_id for r in windy}) == len(windy)
    assert {r.run_id for r in plain} <= {r.run_id for r in windy}   # the no-wind runs keep their ids
    ids = {r.run_id: r for r in windy}
    collinear = ids["hs13.1_tp14_g2_h30_c1.3_w40_intact_quasi_static_s2"]
    offset = ids["hs13.1_tp14_g2_h30_c1.3_w30h60-api_damaged_1_quasi_static_s1"]   # 30 deg off waves at 30
    absolute = ids["hs13.1_tp14_g2_h0_c1.3_w25h90_intact_quasi_static_s1"]
    case = collinear.case(system)
    assert case.wind_state.speed_10m_m_s == 40.0 and case.wind_state.spectrum == "npd"
    assert math.isclose(case.wind_state.heading_rad, math.radians(30.0)) and collinear.wind_collinear
    case = offset.case(system)
    assert math.isclose(case.wind_state.heading_rad, math.radians(60.0)) and case.wind_state.spectrum == "api"
    assert case.removed_lines == (1,) and not offset.wind_collinear
    assert math.isclose(absolute.case(system).wind_state.heading_rad, math.pi / 2)
    assert offset.parameters()["wind"]["speed_10m_m_s"] == 30.0
    assert config_hash("x", offset) != config_hash("x", dataclasses.replace(offset, wind=None))


def test_a_current_off_the_waves_by_an_offset():
    system, runs = _runs(SEMI_TAUT, BASE.replace("currents = [{ speed_m_s = 1.3 }]",
                                                 "currents = [{ speed_m_s = 1.3, heading_offset_deg = 45.0 }]"))
    by_id = {r.run_id: r for r in runs}
    run = by_id["hs13.1_tp14_g2_h30_c1.3h75_intact_quasi_static_s1"]     # 30 + 45 deg
    assert math.isclose(run.case(system).current.heading_rad, math.radians(75.0))
    assert "hs13.1_tp14_g2_h0_c1.3h45_intact_quasi_static_s1" in by_id


def test_the_environment_wind_is_the_default_and_gives_its_settings():
    windy = spar_text()   # [environment.wind]: 30 m/s towards +x, constant
    system = _system(windy, BASE.replace(', { name = "damaged_1", remove_lines = [1] }', ""))
    runs = lc.design_runs(lc.design_set(system))
    assert runs[0].run_id == "hs13.1_tp14_g2_h0_c1.3_w30-constant_intact_quasi_static_s1"
    assert runs[-1].run_id == "hs13.1_tp14_g2_h30_c1.3_w30h0-constant_intact_quasi_static_s2"  # absolute heading
    runs = lc.design_runs(lc.design_set(_system(windy, BASE.replace(', { name = "damaged_1", remove_lines = [1] }', "")
                                                + "winds = [{ speed_10m_m_s = 20.0 }]\n")))
    assert runs[0].wind.spectrum == "constant" and runs[0].run_id.endswith("_w20-constant_intact_quasi_static_s1")


# -- bad input ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("winds, expected", [
    ('[{ speed_10m_m_s = -5.0 }]', "design.winds[1].speed_10m_m_s = -5.0: must be >= 0 and <= 100 m/s"),
    ('["none", { speed_10m_m_s = 40.0, spectrum = "froya" }]',
     "design.winds[2].spectrum = 'froya': must be one of 'constant', 'npd', 'api'"),
    ('[{ speed_10m_m_s = 40.0, heading_deg = 0.0, heading_offset_deg = 30.0 }]',
     "design.winds[1]: heading_deg and heading_offset_deg: give one"),
    ('[{ speed_10m_m_s = 40.0, speed_m_s = 3.0 }]', "design.winds[1].speed_m_s: unknown key"),
    ('[{ spectrum = "npd" }]', "design.winds[1].speed_10m_m_s: missing"),
    ('[{ speed_10m_m_s = 40.0, gust_period_min_s = 4000.0 }]', "design.winds[1].gust_period_max_s = 3600.0: "),
    ('["calm"]', "design.winds[1] = 'calm': must be a table"),
    ('["none", { speed_10m_m_s = 0.0 }]',
     "design: the load case hs13.1_tp14_g2_h0_c1.3_intact_quasi_static comes twice"),
])
def test_a_bad_wind_is_one_message_naming_its_key(winds, expected):
    problems = _problems(SEMI_TAUT, BASE + f"winds = {winds}\n")
    assert any(p.startswith(expected) for p in problems), problems


def test_a_wind_on_a_hull_without_windage_is_refused_by_name():
    problems = _problems(JIP, BASE.replace(', { name = "damaged_1", remove_lines = [1] }', "")
                         + 'winds = ["none", { speed_10m_m_s = 40.0 }]\n')
    assert len(problems) == 1
    assert problems[0].startswith("design.winds[2]: a wind of 40 m/s, but the hull has no windage")
    assert "hull.wind_areas" in problems[0]
    lc.design_set(_system(JIP, BASE + 'winds = ["none"]\n'))   # no wind: no windage needed


# -- the split ----------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def windy_set():
    """The windy spar with a set of (no wind, 30 m/s constant) x (no current, 1 m/s) at heading 0, intact."""
    design = """sea_states = [{ hs_m = 6.0, tp_s = 10.0, gamma = 1.0 }]
currents = [{ speed_m_s = 0.0 }, { speed_m_s = 1.0 }]
winds = ["none", { speed_10m_m_s = 30.0 }]
seeds = 1
duration_s = 600.0
code = "none"
"""
    system = loads_system(spar_text() + "\n[design]\n" + design, "windy_spar.toml")
    runs = lc.design_runs(lc.design_set(system))
    return system, runs


def _x(system, case) -> float:
    q = solve_equilibrium(system, case).offsets
    return math.hypot(q[0], q[1])


def test_the_split_against_direct_equilibria_and_the_hand_wind_force(windy_set):
    system, runs = windy_set
    run = next(r for r in runs if r.wind is not None and r.current_speed_m_s == 1.0)
    case = run.case(system)
    mean = (60.0, 1.5)    # a run's mean position (synthetic)
    split = offset_split(system, case, mean)
    still = dataclasses.replace(case, current=Current(0.0, 0.0))
    wind_only = solve_equilibrium(system, still)
    assert abs(split.rest_m) < 1e-6                                   # intact and symmetric: no offset at rest
    assert split.wind_m == pytest.approx(_x(system, still) - split.rest_m, abs=1e-9)
    # the wind-only equilibrium: the lines' horizontal pull balances the hand wind force (still water)
    assert -wind_only.fairlead_forces_N[:, 0].sum() == pytest.approx(hand_wind(wind_only.offsets)[0], rel=1e-6)
    assert split.current_m == pytest.approx(_x(system, case) - _x(system, still), abs=1e-9)
    assert split.waves_m == pytest.approx(math.hypot(*mean) - _x(system, case), abs=1e-9)
    assert split.rest_m + split.wind_m + split.current_m + split.waves_m == pytest.approx(math.hypot(*mean), abs=1e-12)
    assert split.wind_m > 0 and split.current_m > 0


def test_no_wind_and_no_current_leave_all_of_the_mean_to_the_waves(windy_set):
    system, runs = windy_set
    run = next(r for r in runs if r.wind is None and r.current_speed_m_s == 0.0)
    split = offset_split(system, run.case(system), (3.0, 4.0))
    assert (split.rest_m, split.wind_m, split.current_m) == pytest.approx((0.0, 0.0, 0.0), abs=1e-6)
    assert split.waves_m == pytest.approx(5.0, abs=1e-6) and split.total_m == 5.0


def test_the_split_rows_of_a_set_from_its_mean_surge_and_sway(windy_set):
    system, runs = windy_set
    cases = list(dict.fromkeys(r.load_case for r in runs))
    assert len(cases) == 4
    extremes = []
    for k, load_case in enumerate(cases):
        extremes += [{"load_case": load_case, "quantity": "surge", "mean": 10.0 * (k + 1)},
                     {"load_case": load_case, "quantity": "sway", "mean": 0.0}]
    rows = offset_split_rows(system, runs, extremes)
    assert [r["load_case"] for r in rows] == cases and all(set(OFFSET_SPLIT_COLUMNS) <= set(r) for r in rows)
    for k, (row, load_case) in enumerate(zip(rows, cases)):
        run = next(r for r in runs if r.load_case == load_case)
        case = run.case(system)
        no_current = dataclasses.replace(case, current=Current(0.0, 0.0))
        expected_wind = _x(system, no_current) if run.wind is not None else 0.0
        assert row["wind_m"] == pytest.approx(expected_wind, abs=1e-6)
        assert row["current_m"] == pytest.approx(_x(system, case) - expected_wind, abs=1e-6)
        assert row["total_m"] == 10.0 * (k + 1) and row["line_model"] == "catenary"
        assert row["rest_m"] + row["wind_m"] + row["current_m"] + row["waves_m"] == pytest.approx(row["total_m"])
        assert row["wind_speed_10m_m_s"] == (30.0 if run.wind is not None else 0.0)
    no_wind, with_wind = rows[2], rows[3]   # current 1 m/s, without and with the wind: the wind moves it further
    assert with_wind["wind_current_x_m"] > no_wind["wind_current_x_m"] > 0


# -- the report ---------------------------------------------------------------------------------------------
class _Tables(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tables, self._table, self._row, self._cell = {}, None, None, None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self._table = dict(attrs).get("id")
            self.tables[self._table] = []
        elif tag == "tr" and self._table:
            self._row = []
        elif tag in ("td", "th") and self._row is not None:
            self._cell = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._row.append(self._cell.strip())
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.tables[self._table].append(self._row)
            self._row = None
        elif tag == "table":
            self._table = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


def test_the_report_has_the_split_table_and_the_checks_with_and_without_wind(tmp_path):
    system, runs = _runs(SEMI_TAUT, BASE.replace("headings_deg = [0.0, 30.0]", "headings_deg = [0.0]")
                         .replace(', { name = "damaged_1", remove_lines = [1] }', "")
                         + 'winds = ["none", { speed_10m_m_s = 40.0 }]\n')
    design = lc.design_set(system)
    calm, windy = list(dict.fromkeys(r.load_case for r in runs))
    where = {"condition": "intact", "kind": "intact", "analysis": "quasi-static", "line": 1, "segment": ""}
    checks = [tension_row({**where, "load_case": calm}, "line1_fairlead_tension", 4.0e6, "3-hour MPM", 1.0e7),
              tension_row({**where, "load_case": windy}, "line1_fairlead_tension", 5.0e6, "3-hour MPM", 1.0e7),
              no_value_row("line tension", {**where, "load_case": windy, "line": 2}, "line2_fairlead_tension", "N",
                           "too few peaks", 1.0e7, "MBL")]
    summary = DesignSummary(tmp_path, design, runs, checks=checks)
    split = [{"load_case": calm, "condition": "intact", "analysis": "quasi_static", "wind_speed_10m_m_s": 0.0,
              "current_speed_m_s": 1.3, "rest_m": 0.0, "wind_m": 0.0, "current_m": 32.3, "waves_m": 1.25,
              "total_m": 33.55, "note": ""},
             {"load_case": windy, "condition": "intact", "analysis": "quasi_static", "wind_speed_10m_m_s": 40.0,
              "current_speed_m_s": 1.3, "rest_m": 0.0, "wind_m": 22.3, "current_m": 23.86, "waves_m": 2.0,
              "total_m": 48.16, "note": ""}]
    html = render_report(summary=summary, system=system, maxima=[], extremes=[], runs=[], offset_split=split)
    parser = _Tables()
    parser.feed(html)
    table = parser.tables["offset_split_table"]
    assert table[0][:3] == ["load case", "condition", "analysis"] and table[0][5:10] == [
        "at rest (m)", "wind (m)", "current (m)", "waves (m)", "total mean offset (m)"]
    assert table[1][0] == "no wind" and table[2][0] == "wind 40 m/s"   # the load cases named by their wind
    assert table[2][3:10] == ["40.0", "1.30", "0.00", "22.30", "23.86", "2.00", "48.16"]
    assert "sequential" in html and "in this order" in html
    tension = parser.tables["line_tension_table"]
    assert [row[0] for row in tension[1:]] == ["no wind", "wind 40 m/s", "wind 40 m/s"]
    by_wind = parser.tables["checks_by_wind_table"]
    assert by_wind[0][-2:] == ["no wind: worst utilisation", "wind 40 m/s: worst utilisation"]
    # utilisation = required factor 2.00 (quasi-static intact) x T / MBL
    # a row without a value is not hidden behind the worst of the others
    assert by_wind[1][-2:] == ["0.800 (pass)", "1.000 of those with a value, 1 of 2 without one (incomplete)"]
    loads = parser.tables["load_case_table"]
    assert loads[0][8:11] == ["wind at 10 m (m/s)", "wind heading (deg)", "wind spectrum"]
    assert loads[2][8:11] == ["40.0", "0.0", "npd"] and loads[1][8:11] == ["0", "–", "no wind"]
    assert np.all([cell for row in table for cell in row])
