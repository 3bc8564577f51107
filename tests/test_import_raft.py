"""RAFT designs as system files (orchestrator/formats/system_raft.py, ``moorcosim import-raft``).

The published designs (tests/data/raft, RAFT e6cb69e) are imported and checked against numbers that do
not come from the importer: the OC3-Hywind definition (Jonkman 2010, NREL/TP-500-47535), the OC4
DeepCwind semi (Robertson et al. 2014, NREL/TP-5000-60601), hand formulas for the prisms and boxes of
the YAML files, MoorPy's catenary for the pretension; bad designs give one message naming the file and
the key path, and the command line exits 2 without a traceback.
"""
import copy
import math
import sys
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

import numpy as np
import pytest
import yaml

from moorcosim.fmus.hull.mass_properties import member_mass_properties
from moorcosim.fmus.mooring_line.interface import build_line
from moorcosim.orchestrator import cli
from moorcosim.orchestrator.formats.system_raft import (
    RaftImportError,
    import_raft,
    raft_to_system_text,
)
from moorcosim.orchestrator.system.file import line_fmu_parameters, loads_system
from moorcosim.orchestrator.system.hulls import rest_hydrostatics

DATA = Path(__file__).resolve().parent / "data" / "raft"
G_JONKMAN = 9.80665       # the g of Jonkman's and Robertson's tables (the files use RAFT's 9.81)


def _design(name):
    return yaml.safe_load((DATA / f"{name}.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def designs():
    return {name: _design(name) for name in ("OC3spar", "OC4semi", "VolturnUS-S")}


def _imported(design, name="design.yaml", **options):
    text, notes = raft_to_system_text(copy.deepcopy(design), name, **options)
    return text, notes, loads_system(text, name)


@pytest.fixture(scope="module")
def oc3(designs):
    return _imported(designs["OC3spar"], "OC3spar.yaml")


def _member_mass(table):
    """Our mass properties of one [[hull.members]] table of an imported file (its shell, fill and caps)."""
    keys = ("fill_length_m", "fill_density_kg_m3", "cap_stations_m", "cap_thickness_m", "cap_inner_diameter_m")
    return member_mass_properties(table["end_a_m"], table["end_b_m"], table["stations_m"], table["diameters_m"],
                                  table["shell_thickness_m"], table["shell_density_kg_m3"],
                                  **{k: table[k] for k in keys if k in table})


def _members(text):
    return {m["name"]: m for m in tomllib.loads(text)["hull"]["members"]}


# ------------------------------------------------------------------ OC3-Hywind against Jonkman 2010
def test_oc3_displacement_and_waterplane_are_jonkmans(oc3):
    system = oc3[2]
    env = system.environment
    buoyancy, area, restoring = rest_hydrostatics(system.members_hull(), env.rho_kg_m3, env.g_m_s2)
    assert buoyancy / (env.rho_kg_m3 * env.g_m_s2) == pytest.approx(8029.21, rel=1e-4)   # Jonkman 2010 Sec. 3
    assert area == pytest.approx(math.pi / 4 * 6.5 ** 2, rel=1e-9)       # the 6.5 m column above the taper
    # hydrostatic heave restoring 332,941 N/m (Jonkman 2010 Sec. 3, at g = 9.80665; 0.2 % below rho g pi 6.5^2 / 4)
    assert env.rho_kg_m3 * env.g_m_s2 * area == pytest.approx(332941.0 * env.g_m_s2 / G_JONKMAN, rel=3e-3)
    assert restoring.min() > 0.0


def test_oc3_platform_and_tower_masses_are_jonkmans(oc3):
    members = _members(oc3[0])
    platform, tower = _member_mass(members["center_spar"]), _member_mass(members["tower"])
    # RAFT's OC3 file (shell t = 27 mm of 8500 kg/m3, 52.9 m of 1800 kg/m3 ballast) is 0.3 % above Jonkman's
    assert platform.mass_kg == pytest.approx(7466330.0, rel=5e-3)
    assert platform.cg_m[2] == pytest.approx(-89.9155, abs=0.05)
    assert tower.mass_kg == pytest.approx(249718.0, rel=1e-3)                               # Jonkman 2009
    assert tower.cg_m[2] == pytest.approx(43.4, abs=0.1)
    total = oc3[2].hull.mass
    assert total.mass_kg == pytest.approx(7466330.0 + 249718.0 + 350000.0, rel=5e-3)
    assert total.mass_kg == pytest.approx(platform.mass_kg + tower.mass_kg + 350000.0, rel=1e-12)


def test_oc3_mooring_is_jonkmans(oc3):
    system = oc3[2]
    assert system.environment.depth_m == 320.0          # the mooring's water_depth, not site.water_depth = 200
    assert len(system.layout.lines) == 3
    for line in system.layout.lines:
        assert math.hypot(*line.fairlead_m[:2]) == pytest.approx(5.2, abs=1e-3)
        assert line.fairlead_m[2] == -70.0
        assert math.hypot(*line.anchor_m[:2]) == pytest.approx(853.87, abs=1e-3)
        assert line.anchor_m[2] == -320.0
        lt = line.line_type
        assert (lt.length_m, lt.mass_per_length_kg_m, lt.ea_N) == (902.2, 77.7066, 384.243e6)
        # apparent weight in water 698.094 N/m (Jonkman 2010 Table 2-2): the diameter is the volume-equivalent one
        assert lt.wet_weight_N_m(1025.0, G_JONKMAN) == pytest.approx(698.094, rel=1e-5)
    azimuths = sorted(math.degrees(math.atan2(line.anchor_m[1], line.anchor_m[0])) % 360 for line in
                      system.layout.lines)
    assert azimuths == pytest.approx([0.0, 120.0, 240.0], abs=1e-4)
    stiffness = system.hull.added_stiffness
    assert stiffness[5, 5] == 98.34e6 and np.count_nonzero(stiffness) == 1


def test_oc3_pretension_is_moorpys_catenary(oc3):
    catenary = pytest.importorskip("moorpy.Catenary").catenary
    system = oc3[2]
    w = (77.7066 - 1025.0 * math.pi / 4 * 0.09 ** 2) * system.environment.g_m_s2
    _, _, h, v, _ = catenary(853.87 - 5.2, 320.0 - 70.0, 902.2, 384.243e6, w, CB=0.0)   # Jonkman's line, at rest
    for number in (1, 2, 3):
        model = build_line(line_fmu_parameters(system, system.cases[0], number, "quasi_static"))
        force = model.solve(system.line(number).fairlead_m).fairlead_force_N
        assert np.linalg.norm(force) == pytest.approx(math.hypot(h, v), rel=1e-6)
    assert math.hypot(h, v) == pytest.approx(0.911e6, rel=1e-3)


def test_oc3_rna_is_a_point_mass_with_its_inertia_about_the_tilted_shaft(oc3):
    rna = tomllib.loads(oc3[0])["hull"]["point_masses"][0]
    assert rna["mass_kg"] == 350000.0
    tilt = math.radians(5.0)                        # shaft_tilt -5 deg: the shaft dips towards +x (downwind)
    ixx, iyy, izz, ixy, ixz, iyz = rna["inertia_kg_m2"]
    i_shaft, i_across = 35444067.0, 26159984.0      # IxRNA, IrRNA
    assert iyy == i_across and ixy == iyz == 0.0
    assert ixx == pytest.approx(i_shaft * math.cos(tilt) ** 2 + i_across * math.sin(tilt) ** 2, rel=1e-9)
    assert izz == pytest.approx(i_shaft * math.sin(tilt) ** 2 + i_across * math.cos(tilt) ** 2, rel=1e-9)
    assert ixz == pytest.approx(-(i_shaft - i_across) * math.sin(tilt) * math.cos(tilt), rel=1e-9)
    # the hub (overhang -5 m along the shaft from the RNA reference point) is at hHub = 90 m
    assert rna["position_m"][2] + (-5.0) * (-math.sin(tilt)) == pytest.approx(90.0, abs=1e-9)


def test_oc3_cases_keep_the_jonswap_rows_with_raft_gamma_and_wind(oc3):
    _, notes, system = oc3
    assert system.case_names == ("case1", "case3")
    assert any("cases.data[2] left out" in n and "'unit'" in n for n in notes)
    case1, case3 = system.cases
    assert (case1.sea.hs_m, case1.sea.tp_s, case1.sea.gamma) == (2.0, 8.0, 1.0)      # Tp / sqrt(Hs) = 5.7 >= 5
    assert case3.sea.gamma == pytest.approx(math.exp(5.75 - 1.15 * 10.0 / math.sqrt(6.0)), rel=1e-9)
    assert case1.wind.speed_m_s == 10.0 and case1.wind.turbine_status == "operating"
    assert case1.wind.turbulence == 0.1 and case1.current.speed_m_s == 0.0
    assert system.environment.sea.hs_m == 2.0


def test_headings_stay_towards_and_a_current_is_carried(designs):
    design = copy.deepcopy(designs["OC3spar"])
    design["cases"] = {"keys": ["wave_spectrum", "wave_period", "wave_height", "wave_heading", "wave_gamma",
                                "current_speed", "current_heading"],
                       "data": [["JONSWAP", 12.0, 4.0, 30.0, 2.5, 0.8, -45.0]]}
    case = _imported(design)[2].cases[0]
    assert case.sea.heading_rad == pytest.approx(math.radians(30.0))
    assert case.sea.gamma == 2.5 and case.wind is None
    assert (case.current.speed_m_s, case.current.heading_rad) == pytest.approx((0.8, math.radians(-45.0)))


def test_wind_fields_are_kept_as_raft_gives_them(designs):
    design = copy.deepcopy(designs["OC3spar"])
    design["cases"]["data"][0][2:5] = ["2B_NTM", "parked", 350.0]      # turbulence, turbine_status, yaw_misalign
    wind = _imported(design)[2].cases[0].wind
    assert (wind.turbulence, wind.turbine_status) == ("2B_NTM", "parked")
    assert wind.yaw_misalign_rad == pytest.approx(math.radians(-10.0))


def test_a_point_inertia_and_a_line_given_fairlead_first_are_read(designs, oc3):
    design = copy.deepcopy(designs["OC3spar"])
    design["platform"]["additional_effects"] = [{"type": "point_inertia", "mass": 1.0e5, "location": [0, 0, -100.0],
                                                 "moments_of_inertia": [1e6, 1e6, 2e6]}]
    line2 = design["mooring"]["lines"][1]
    line2["endA"], line2["endB"] = line2["endB"], line2["endA"]
    system = _imported(design)[2]
    assert system.hull.mass_kg == pytest.approx(oc3[2].hull.mass_kg + 1.0e5, rel=1e-12)
    assert system.line(2).anchor_m == oc3[2].line(2).anchor_m and system.line(2).fairlead_m[2] == -70.0


def test_the_file_names_its_source_and_comments_every_value(oc3):
    text = oc3[0]
    assert text.startswith("# System file imported from the RAFT design OC3spar.yaml by moorcosim import-raft")
    assert "OC3spar.yaml" in oc3[2].title
    values = [row for row in text.splitlines() if " = " in row and not row.startswith(("#", " "))
              and not row.startswith("description")]
    assert values and [row for row in values if " # " not in row] == []


def test_stations_in_any_unit_give_the_same_member(designs):
    design = copy.deepcopy(designs["OC3spar"])
    spar = design["platform"]["members"][0]
    spar["stations"] = [0.0, 108.0 / 130.0, 116.0 / 130.0, 1.0]      # fractions of the length
    spar["l_fill"] = [52.9 / 130.0, 0.0, 0.0]                         # in the stations' unit, as RAFT reads it
    spar["cap_stations"] = [0.0]
    fraction = _member_mass(_members(_imported(design)[0])["center_spar"])
    metres = _member_mass(_members(_imported(designs["OC3spar"])[0])["center_spar"])
    assert fraction.mass_kg == pytest.approx(metres.mass_kg, rel=1e-9)
    assert fraction.cg_m == pytest.approx(metres.cg_m, abs=1e-6)


# ------------------------------------------------------------------ OC4 DeepCwind (numbered member types)
def test_oc4_with_numbered_member_types_is_robertsons_semi(designs):
    text, notes, system = _imported(designs["OC4semi"], "OC4semi.yaml")
    assert len(system.hull.members) == 1 + 6 * 3 + 1                # headings give 3 copies; the tower
    assert any("type: numbers" in n for n in notes)
    env = system.environment
    buoyancy, _, _ = rest_hydrostatics(system.members_hull(), env.rho_kg_m3, env.g_m_s2)
    assert buoyancy / (env.rho_kg_m3 * env.g_m_s2) == pytest.approx(13917.0, rel=1e-3)   # Robertson 2014
    assert system.hull.mass_kg == pytest.approx(1.3473e7 + 249718.0 + 350000.0, rel=5e-3)
    lt = system.line(1).line_type
    assert lt.ea_N == 753.6e6 and lt.length_m == 835.5     # '753.6e6': a string to YAML 1.1, a number to RAFT
    pontoon = _members(text)["delta_upper_pontoon"]          # stations [0, 1] spread over |rB - rA|
    assert pontoon["stations_m"][-1] == pytest.approx(math.hypot(23.67 + 9.2, 3.0 - 22.0), rel=1e-12)


# ------------------------------------------------------------------ VolturnUS-S (a rectangular pontoon)
def test_volturnus_rectangular_pontoon_is_refused_unless_replaced(designs):
    with pytest.raises(RaftImportError) as error:
        raft_to_system_text(copy.deepcopy(designs["VolturnUS-S"]), "VolturnUS-S.yaml")
    assert "VolturnUS-S.yaml: platform.members[3].shape = 'rect'" in str(error.value)
    assert "--rectangular-as-circular" in str(error.value)
    text, _, system = _imported(designs["VolturnUS-S"], rectangular_as_circular=True)
    env = system.environment
    buoyancy, _, _ = rest_hydrostatics(system.members_hull(), env.rho_kg_m3, env.g_m_s2)
    prisms = math.pi / 4 * 10.0 ** 2 * 20.0 + 3 * math.pi / 4 * 12.5 ** 2 * 20.0 + 3 * 12.5 * 7.0 * 40.5
    assert buoyancy / (env.rho_kg_m3 * env.g_m_s2) == pytest.approx(prisms, rel=1e-6)
    box = _member_mass(_members(text)["pontoon"])           # a 12.5 x 7 m box, 50 mm of 7850 kg/m3, sea water
    inner = (12.5 - 0.1) * (7.0 - 0.1)
    assert box.mass_kg == pytest.approx(40.5 * (7850.0 * (12.5 * 7.0 - inner) + 1025.0 * inner), rel=1e-9)


def test_a_twisted_rectangular_member_is_refused_even_when_replaced(designs):
    design = copy.deepcopy(designs["VolturnUS-S"])
    design["platform"]["members"][2]["gamma"] = 30.0
    with pytest.raises(RaftImportError, match=r"platform\.members\[3\]\.shape = 'rect'.*twist gamma = 30"):
        raft_to_system_text(design, "v.yaml", rectangular_as_circular=True)


# ------------------------------------------------------------------ lines of several segments
def _split_line1(design, mass=2000.0, volume=1.0):
    m = design["mooring"]
    m["points"].append({"name": "joint", "type": "free", "location": [450.0, 0.0, -300.0], "mass": mass,
                        "volume": volume})
    m["lines"][0].update(endB="joint", length=400.0)
    m["lines"].append({"name": "line1_top", "endA": "line1_vessel", "endB": "joint", "type": "main",
                       "length": 502.2})
    return design


def test_a_free_point_between_two_segments_makes_a_composition(designs):
    system = _imported(_split_line1(copy.deepcopy(designs["OC3spar"])))[2]
    composition = system.line(1).composition
    assert [s.line_type.length_m for s in composition.segments] == [400.0, 502.2]   # anchor first
    assert (composition.joints[0].mass_kg, composition.joints[0].volume_m3) == (2000.0, 1.0)
    assert system.line(2).composition.segments[0].line_type.length_m == 902.2


# ------------------------------------------------------------------ bad designs: one message each
def _bad(designs, change, name="OC3spar"):
    design = copy.deepcopy(designs[name])
    change(design)
    with pytest.raises(RaftImportError) as error:
        raft_to_system_text(design, "bad.yaml")
    return str(error.value)


def _member1(key, value):
    return lambda d: d["platform"]["members"][0].__setitem__(key, value)


@pytest.mark.parametrize("change, expected", [
    (_member1("type", "flexy"), "bad.yaml: platform.members[1].type = 'flexy': must be 'rigid'"),
    (_member1("type", 2.5), "bad.yaml: platform.members[1].type = 2.5: must be 'rigid' (or, as in RAFT files"),
    (_member1("type", -1), "bad.yaml: platform.members[1].type = -1: must be 'rigid'"),
    (_member1("type", "beam"), "platform.members[1].type = 'beam': a flexible member"),
    (_member1("shape", "rect"), "bad.yaml: platform.members[1].shape = 'rect': a rectangular member is not supported"),
    (_member1("shape", "hexagon"), "platform.members[1].shape = 'hexagon': must be 'circ'"),
    (lambda d: d["platform"]["members"][0].pop("rB"), "bad.yaml: platform.members[1].rB: missing"),
    (lambda d: d.update(array={"keys": ["x_location"], "data": [[0.0]]}), "bad.yaml: array = '...': several FOWTs"),
    (lambda d: d.update(platforms=[d["platform"]]), "bad.yaml: platforms = '...': several FOWTs"),
    (lambda d: d["mooring"]["lines"][0].update(endA="line2_vessel"), "a line between two vessel points"),
    (lambda d: d["cases"]["data"][0].__setitem__(5, "Bretschneider"),
     "bad.yaml: cases.data[1].wave_spectrum = 'Bretschneider': must be 'JONSWAP'"),
    (lambda d: d["platform"].update(additional_effects=[{"type": "mean_load", "load": [1e5, 0, 0, 0, 0, 0]}]),
     "platform.additional_effects[1].type = 'mean_load'"),
    (lambda d: d["mooring"]["points"][0]["location"].__setitem__(2, -300.0),
     "bad.yaml: mooring.points[1].location = [853.87, 0.0, -300.0]: an anchor must lie on the seabed"),
    (lambda d: d["mooring"]["line_types"][0].update(stiffness="stiff"),
     "bad.yaml: mooring.line_types[1].stiffness = 'stiff': must be a finite number > 0"),
])
def test_a_bad_design_gives_one_message_naming_the_key(designs, change, expected):
    assert expected in _bad(designs, change)


def test_a_free_point_joining_three_lines_is_refused(designs):
    def bridle(design):
        _split_line1(design)
        design["mooring"]["lines"].append({"name": "extra", "endA": "line2_anchor", "endB": "joint", "type": "main",
                                           "length": 600.0})
    assert "mooring.points[7].name = 'joint': a free point joining 3 lines is not supported" in _bad(designs, bridle)


def test_the_command_line_reports_a_bad_design_in_one_line(designs, tmp_path, capsys):
    bad = copy.deepcopy(designs["OC4semi"])
    bad["platform"]["members"][2]["type"] = 0
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(bad), encoding="utf-8")
    assert cli.main(["import-raft", str(path), "--out", str(tmp_path / "bad.toml")]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert err.startswith(f"moorcosim import-raft: error: {path}: platform.members[3].type = 0: must be 'rigid'")
    assert not (tmp_path / "bad.toml").exists()


def test_the_command_line_writes_the_system_file(tmp_path, capsys):
    out = tmp_path / "oc3.toml"
    assert cli.main(["import-raft", str(DATA / "OC3spar.yaml"), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert captured.out.strip() == str(out)
    assert "note: cases.data[2] left out" in captured.err
    system, _ = import_raft(DATA / "OC3spar.yaml", tmp_path / "again.toml")
    assert out.read_text() == (tmp_path / "again.toml").read_text() and len(system.layout.lines) == 3


def test_an_unreadable_design_is_one_message(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("platform: [unclosed\n", encoding="utf-8")
    with pytest.raises(RaftImportError, match="broken.yaml: is not valid YAML"):
        import_raft(path, tmp_path / "x.toml")
    with pytest.raises(RaftImportError, match="missing.yaml: cannot be read"):
        import_raft(tmp_path / "missing.yaml", tmp_path / "x.toml")


@pytest.mark.slow
def test_volturnus_s_imported_runs_a_coupled_hour(tmp_path):
    """RAFT's VolturnUS-S (its rectangular pontoons as circular members of equal section areas) as a
    user runs it: import-raft, then a coupled hour in a new process (about 1.5 min)."""
    import csv
    import subprocess

    system = tmp_path / "volturnus.toml"
    command = [sys.executable, "-m", "moorcosim.orchestrator.cli"]
    subprocess.run(command + ["import-raft", str(DATA / "VolturnUS-S.yaml"), "--out", str(system),
                              "--rectangular-as-circular"], check=True, capture_output=True)
    subprocess.run(command + ["run", str(system), "--analysis", "coupled", "--duration", "3600", "--workers", "1",
                              "--out", str(tmp_path / "run")], check=True, capture_output=True)
    with open(tmp_path / "run" / "runs.csv", newline="") as f:
        runs = list(csv.DictReader(f))
    assert runs and all(r["completed"] == "True" and float(r["record_end_s"]) >= 3600.0 for r in runs)
    with open(tmp_path / "run" / "statistics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    tension = [r for r in rows if r["quantity"] == "line1_tension"]
    # a 15 MW semi's line at rest carries about 2.4 MN (the static import above); the sea moves it
    assert tension and all(2000.0 < float(r["mean"]) < 3000.0 and float(r["std_wf"]) > 10.0 for r in tension)
