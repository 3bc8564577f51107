"""The two shipped floaters of other shapes, examples/oc3_hywind.toml and examples/oc4_semi.toml,
against what their definition reports publish (not against our own code):

- OC3-Hywind, Jonkman 2010 (NREL/TP-500-47535): the displaced volume at rest, 8029.21 m3 (Sec. 3),
  the system's mass (platform 7,466,330 kg + tower 249,718 kg + RNA 350,000 kg) and its natural
  periods (as issue 21 quotes them from the OC3 Phase IV definition: surge 0.0080 Hz, heave
  0.0324 Hz, roll 0.0342 Hz, pitch 0.0343 Hz, yaw 0.1210 Hz);
- OC4-DeepCwind, Robertson et al. 2014 (NREL/TP-5000-60601): the displaced volume, 13,917 m3
  (columns, pontoons and braces), and the natural periods surge 0.0093 Hz, heave 0.0578 Hz, roll
  0.0375 Hz, pitch 0.0373 Hz.

The eigen periods (orchestrator/analyses/periods.py) are within 5 % (yaw 10 %) of the published
ones, but OC4's surge, roll and pitch: there the published periods come from potential flow
(WAMIT), whose added mass of the squat base columns (24 m across, 6 m tall) is far below strip
theory's Ca = 1 (RAFT's value in its OC4 file), and our members hull is strip theory. Those three
are strict xfails that name the cause (a BEM hull, the next issue, is the like-for-like model).
"""
import math

import numpy as np
import pytest

from moorcosim.orchestrator.analyses.periods import natural_periods
from moorcosim.orchestrator.system.examples import system_path
from moorcosim.orchestrator.system.file import SystemFileError, load_system, loads_system
from moorcosim.orchestrator.system.hulls import rest_hydrostatics

OC3 = load_system(system_path("oc3_hywind"))
OC4 = load_system(system_path("oc4_semi"))
DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")


def displaced_volume_m3(system) -> float:
    env = system.environment
    buoyancy, _, _ = rest_hydrostatics(system.members_hull(), env.rho_kg_m3, env.g_m_s2)
    return buoyancy / (env.rho_kg_m3 * env.g_m_s2)


def test_oc3_displacement_and_mass_are_jonkman_2010s():
    assert displaced_volume_m3(OC3) == pytest.approx(8029.21, rel=1e-5)
    assert OC3.hull.mass_kg == pytest.approx(7_466_330 + 249_718 + 350_000, rel=1e-12)
    # the system's CM: Jonkman 2010 quotes 78.0 m below SWL for the whole floating system
    assert OC3.hull.mass.cg_m[2] == pytest.approx(-78.0, abs=0.05)


def test_oc4_displacement_is_robertson_2014s():
    assert displaced_volume_m3(OC4) == pytest.approx(13917.0, rel=1e-3)


PUBLISHED_HZ = {
    "oc3": {"surge": 0.0080, "heave": 0.0324, "roll": 0.0342, "pitch": 0.0343, "yaw": 0.1210},
    "oc4": {"surge": 0.0093, "heave": 0.0578, "roll": 0.0375, "pitch": 0.0373},
}
_STRIP_THEORY = ("strip theory's Ca = 1 on OC4's squat base columns gives far more surge added mass (and a "
                 "different pitch added inertia) than the potential flow (WAMIT) behind the published periods")


@pytest.fixture(scope="module")
def eigen():
    return {"oc3": natural_periods(OC3).eigen_s, "oc4": natural_periods(OC4).eigen_s}


@pytest.mark.parametrize("system, dof", [
    ("oc3", "surge"), ("oc3", "heave"), ("oc3", "roll"), ("oc3", "pitch"), ("oc3", "yaw"), ("oc4", "heave"),
    pytest.param("oc4", "surge", marks=pytest.mark.xfail(strict=True, reason=_STRIP_THEORY)),
    pytest.param("oc4", "roll", marks=pytest.mark.xfail(strict=True, reason=_STRIP_THEORY)),
    pytest.param("oc4", "pitch", marks=pytest.mark.xfail(strict=True, reason=_STRIP_THEORY)),
])
def test_eigen_periods_are_the_published(eigen, system, dof):
    published_s = 1.0 / PUBLISHED_HZ[system][dof]
    tolerance = 0.10 if dof == "yaw" else 0.05
    assert eigen[system][DOFS.index(dof)] == pytest.approx(published_s, rel=tolerance)


def test_symmetric_pairs_agree(eigen):
    for periods in eigen.values():
        assert periods[0] == pytest.approx(periods[1], rel=1e-3)   # three lines 120 deg apart: isotropic
        assert periods[3] == pytest.approx(periods[4], rel=1e-2)   # roll and pitch (the RNA's offset aside)


# -- bad input: one message naming the key ------------------------------------------------------

def _oc3_text(**replace) -> str:
    text = system_path("oc3_hywind").read_text()
    for old, new in replace.items():
        assert old in text, old
        text = text.replace(old, new)
    return text


def _problems(text: str) -> list[str]:
    with pytest.raises(SystemFileError) as error:
        loads_system(text, "oc3.toml")
    return error.value.problems


def test_a_hull_that_does_not_float_near_its_draft_is_named():
    problems = _problems(_oc3_text(**{"mass_kg = 7466330.0": "mass_kg = 9466330.0"}))
    assert len(problems) == 1
    assert problems[0].startswith("hull.mass_kg with hull.point_masses = 1.0066e+07 kg: the hull does not float "
                                  "near its draft")
    assert "displacement 8029.21 m3" in problems[0] and "sinks" in problems[0]


def test_mass_properties_that_are_not_a_body_are_named():
    problems = _problems(_oc3_text(**{"[4229230000.0, 4229230000.0, 164230000.0]": "[4.0e8, 4.0e8, 1.6e10]"}))
    assert len(problems) == 1 and problems[0].startswith("hull.inertia_kg_m2: principal moments")


def test_a_cg_above_the_metacentre_is_named():
    problems = _problems(_oc3_text(**{"cg_m = [0.0, 0.0, -89.9155]": "cg_m = [0.0, 0.0, -20.0]"}))
    assert len(problems) == 1 and problems[0].startswith("hull.cg_m: the hull is unstable in roll and pitch")


def test_a_member_whose_stations_miss_its_length_is_named():
    problems = _problems(_oc3_text(**{"stations_m = [0.0, 108.0, 116.0, 130.0]":
                                      "stations_m = [0.0, 108.0, 116.0, 131.0]"}))
    assert problems == ["hull.members[1].stations_m[4] = 131.0: must be the member length |B - A| = 130 m (end B)"]


def test_the_oc3_yaw_spring_is_in_the_yaw_period(eigen):
    # without the crowfoot's 98.34e6 N m/rad the yaw period is that of the three 5.2 m-radius
    # fairleads alone: several times longer (the spring is what Jonkman 2010 adds for the delta)
    text = _oc3_text(**{"[0.0, 0.0, 0.0, 0.0, 0.0, 98340000.0]": "[0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"})
    without = natural_periods(loads_system(text, "oc3.toml")).eigen_s[5]
    assert without > 3.0 * eigen["oc3"][5]
    assert math.isfinite(without) and np.isfinite(eigen["oc3"]).all()


def test_a_fairlead_far_from_every_member_is_named():
    # a typo: 52 m instead of 5.2 m from the axis
    problems = _problems(_oc3_text(**{"fairlead_radius_m = 5.2 ": "fairlead_radius_m = 52.0 "}))
    assert len(problems) == 3 and problems[0].startswith(
        "layout.fairlead_radius_m, layout.fairlead_z_m: line 1's fairlead (52.0, 0.0, -70.0) m is 47.3 m from the "
        "nearest member's surface ('spar', 9.4 m across there)")
