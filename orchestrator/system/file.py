"""The system file: one human-readable TOML file that describes a moored system and its cases.

A system file (the reference case is ``examples/jip_spar.toml``) has the tables

* ``[environment]`` ``depth_m``, ``rho_kg_m3``, ``g_m_s2``, optionally ``air_density_kg_m3`` (the wind
  loads of a hull's windage; default 1.225, the ISO standard atmosphere); ``[environment.sea]`` ``spectrum``
  (``"jonswap"``), ``hs_m``, ``tp_s``, ``gamma``, ``heading_deg``, ``n_components``, or instead up to three
  ``[[environment.seas]]`` sea systems (``name``, ``spectrum``, its keys, ``heading_deg``, optional
  ``spreading``, ``n_components``); ``[environment.current]`` ``speed_m_s``, ``heading_deg`` (uniform over
  depth); optionally ``[environment.wind]`` (Wind.fmu's wind: ``speed_10m_m_s``, ``heading_deg``,
  ``spectrum``, ...): :mod:`~moorcosim.orchestrator.system.environment`;
* ``[hull]`` a spar (``kind = "spar"``, the default): ``diameter_m``, ``draft_m``, ``mass_kg``,
  ``cg_z_m``, ``pitch_gyration_m``, ``yaw_gyration_m``, ``ca``, ``ca_heave``, ``cd_transverse``,
  ``cd_heave``, ``n_strips``; or a hull of members (``kind = "members"``:
  :mod:`~moorcosim.orchestrator.system.hulls`); any kind may have ``[[hull.wind_areas]]`` and a
  ``[hull.rotor]`` (:func:`~moorcosim.orchestrator.system.hulls.parse_wind`);
* ``[line_types.<name>]`` ``length_m``, ``mass_per_length_kg_m``, ``ea_N``, ``diameter_m``,
  ``bending_stiffness_N_m2``, ``cd_normal``, ``cd_tangential``, ``ca_normal`` (one table per type);
* ``[layout]`` ``line_type``, ``azimuths_deg`` (one per line: lines 1..n), ``fairlead_radius_m``,
  ``fairlead_z_m`` and exactly one of ``pretension_N`` (the anchor is placed to give it) or
  ``anchor_radius_m``; each of these but ``azimuths_deg`` is one value for every line or a list
  of one value per line. ``[layout.seabed]`` ``stiffness_N_m2``, ``damping_N_s_m2`` (per unit
  line length), ``friction``;
* ``[analysis]`` ``macro_step_s``, ``line_step_s``, ``duration_s`` (of the statistics, after the
  ramp), ``ramp_s``, ``output_interval_s``, ``elements``, ``seed``, and optionally ``coupling``
  (``"explicit"`` or ``"interface_jacobian"``, docs/coupling.md; default :data:`DEFAULT_COUPLING`);
* ``[design]`` (optional): the load-case set of ``moorcosim design``, kept as read in
  :attr:`System.design` and checked by :mod:`moorcosim.orchestrator.design`;
* ``[cases.<name>]`` (optional) ``description`` and ``sea`` / ``current`` / ``wind`` sub-tables whose keys
  override those of ``environment.sea`` / ``environment.current`` / ``environment.wind`` for that case,
  ``seas.<system>.<key>`` overrides of one sea system or ``[[cases.<name>.seas]]`` systems of its own
  (wind, each sea system and the current each keep their own heading). Without a ``cases`` table the
  system has one case, ``default``, the environment as given.

Every key is required (a physical constant is stated in the file, never a hidden default), and
no other key is allowed.

Validation. Besides unknown keys (with the closest allowed key, by difflib; the key it is a
likely misspelling of is then not reported again as missing), missing keys and wrong types
(a number where a number is due, booleans are not numbers, NaN and inf are refused; whole
numbers for ``n_components``, ``n_strips``, ``elements``, ``seed``):
ranges (Hs, Tp, depth, rho, g, diameter, draft, mass, gyration radii, line properties, steps,
durations > 0; coefficients, seabed damping and friction, current speed, ramp >= 0; gamma in
[1, 20]); ``macro_step_s`` a whole number of ``line_step_s`` and ``output_interval_s``,
``duration_s`` and ``ramp_s`` whole numbers of ``macro_step_s`` (relative tolerance 1e-9);
``output_interval_s <= duration_s``; ``-draft_m < cg_z_m``; ``draft_m < depth_m``; the hull floats
within 10 % of its draft from the design draft at rest with its lines (``HEAVE_LIMIT``); every line
has a static shape between its anchor and its fairlead at rest; fairleads on
the hull surface (radius D/2 to 1e-6 m, -draft_m <= z <= 0); a line that sinks (m > rho pi d^2/4);
the anchor radius beyond the fairlead radius, or a pretension the line can reach (the range is
given); a line type that exists; per-line lists as long as ``azimuths_deg``. Angles are in degrees in the file (``heading_deg``, ``azimuths_deg``)
and in radians in the dataclasses (``heading_rad``, ``azimuth_rad``); a heading is the
direction the waves or current travel towards, an azimuth the direction from the centreline to
the line's fairlead and anchor, both from +x towards +y (``docs/conventions.md``).

:func:`load_system` / :func:`parse_system` return a frozen :class:`System`. A bad file raises one
:class:`SystemFileError` that lists every problem, one line each, naming the full key::

    jip_spar.toml: 3 problems
      environment.sea.hs_m = -1: must be > 0 m
      hull.mass_kgg: unknown key (did you mean mass_kg?)
      analysis.line_step_s: missing

:func:`waves_fmu_parameters` and :func:`line_fmu_parameters` map a system and one of its cases on
the Waves.fmu and MooringLine.fmu variables (``fmus/*/interface.py``).
"""
from __future__ import annotations

import dataclasses
import difflib
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

from moorcosim.fmus.common.validation import InputError, describe_range
from moorcosim.fmus.mooring_line.catenary import anchor_radius_for_pretension
from moorcosim.fmus.mooring_line.composition import LineComposition
from moorcosim.fmus.mooring_line.interface import MODES
from moorcosim.fmus.mooring_line.line_type import LineType
from moorcosim.orchestrator.system import lines as system_lines
from moorcosim.orchestrator.system.environment import (
    SEVERAL_SYSTEMS,
    WIND_KEYS,
    SeaSystemSpec,
    WindState,
    parse_seas,
    parse_wind_state,
    sea_summary,
    wave_headings,
    wind_fmu_parameters,
)
from moorcosim.orchestrator.system.hulls import (
    MembersHullSpec,
    fairlead_gap_m,
    parse_members_hull,
    parse_wind,
    rest_hydrostatics,
)
from moorcosim.orchestrator.system.potential_hull import PotentialHullSpec, parse_potential_hull

__all__ = [
    "SystemFileError", "SeaState", "SeaSystemSpec", "Current", "Wind", "WindState", "Environment", "Hull", "MembersHullSpec", "PotentialHullSpec",
    "Seabed", "Line", "Layout",
    "Analysis",
    "Case", "System", "load_system", "loads_system", "parse_system", "waves_fmu_parameters",
    "line_fmu_parameters", "wind_fmu_parameters",
]

SPECTRA = ("jonswap",)
#: relative tolerance of the "whole number of steps" checks (that of the line FMU's own check)
WHOLE_TOLERANCE = 1e-9
#: a fairlead is on the hull surface when its radius is D/2 to within this, m
SURFACE_TOLERANCE_M = 1e-6
#: the same for a fairlead given as x, y, z in ``layout.lines`` (written with a few decimals), m
LINE_SURFACE_TOLERANCE_M = 1e-3
#: largest heave at rest from the design draft, as a fraction of the draft, that a file may imply
#: (the reference spar settles 1.7 m, 0.9 % of its draft; a hull outside it is mis-specified)
HEAVE_LIMIT = 0.1


class SystemFileError(ValueError):
    """A system file with problems; ``problems`` holds one line per problem, each naming its key."""

    def __init__(self, source: str, problems: list[str]):
        self.source = source
        self.problems = list(problems)
        count = f"{len(self.problems)} problem" + ("s" if len(self.problems) != 1 else "")
        super().__init__(f"{source}: {count}\n" + "\n".join(f"  {p}" for p in self.problems))


# ------------------------------------------------------------------------------ dataclasses
@dataclass(frozen=True)
class SeaState:
    """Long-crested irregular sea: JONSWAP spectrum S(omega; Hs, Tp, gamma), ``n_components``
    linear components travelling towards ``heading_rad`` (from +x towards +y).

    With ``spectrum = "systems"`` the summary of a case's sea systems (:func:`.environment.sea_summary`:
    the total Hs, the dominant system's Tp, gamma and heading, the sum of the components); the sea is
    then :attr:`Case.seas`."""

    spectrum: str
    hs_m: float
    tp_s: float
    gamma: float
    heading_rad: float
    n_components: int


@dataclass(frozen=True)
class Current:
    """Steady current, uniform over depth: ``speed_m_s`` (>= 0) towards ``heading_rad``."""

    speed_m_s: float
    heading_rad: float


@dataclass(frozen=True)
class Wind:
    """A case's wind as a RAFT case row gives it: mean hub-height ``speed_m_s`` (>= 0) towards
    ``heading_rad``, ``turbulence`` (a number, e.g. 0.1, or an IEC class such as "2B_NTM"),
    ``turbine_status`` (e.g. "operating", "parked") and ``yaw_misalign_rad``. Read and kept, not
    loading the hull (no aerodynamics in moorcosim): the wind that loads it is :class:`WindState`."""

    speed_m_s: float
    heading_rad: float = 0.0
    turbulence: float | str = 0.0
    turbine_status: str = ""
    yaw_misalign_rad: float = 0.0


@dataclass(frozen=True)
class Environment:
    """Water depth (flat seabed at z = -depth_m), density, gravity, and the base sea and current
    (each case may override the sea and the current); the air density of the wind loads.
    ``seas``: the sea systems of ``[[environment.seas]]`` (``sea`` their summary), () for the one
    JONSWAP sea; ``wind_state``: the wind of ``[environment.wind]`` that loads the hull, or None."""

    depth_m: float
    rho_kg_m3: float
    g_m_s2: float
    sea: SeaState
    current: Current
    air_density_kg_m3: float = 1.225
    seas: tuple[SeaSystemSpec, ...] = ()
    wind_state: WindState | None = None


@dataclass(frozen=True)
class Hull:
    """A uniform circular-cylinder spar at its design draft (rest position, earth frame).

    ``cg_z_m``: z of the CG (on the axis); gyration radii about the CG (roll = pitch) and the
    axis (yaw); ``ca``, ``cd_transverse``: Morison added-mass and drag coefficients of the
    ``n_strips`` strips (on D); ``cd_heave``: drag of the keel disc along the axis (on pi D^2/4);
    ``ca_heave``: heave added mass of the keel disc in units of rho D^3 / 6. ``wind_areas``,
    ``rotor``: the windage (:mod:`moorcosim.fmus.hull.wind_loads`; none by default).
    """

    diameter_m: float
    draft_m: float
    mass_kg: float
    cg_z_m: float
    pitch_gyration_m: float
    yaw_gyration_m: float
    ca: float
    ca_heave: float
    cd_transverse: float
    cd_heave: float
    n_strips: int
    wind_areas: tuple = ()
    rotor: Any = None

    kind = "spar"

    def spar(self, fairleads_m):
        """The physics spar (:class:`moorcosim.fmus.hull.spar.Spar`) with these fairleads ((k, 3), m)."""
        from moorcosim.fmus.hull.spar import Spar

        return Spar(diameter_m=self.diameter_m, draft_m=self.draft_m, mass_kg=self.mass_kg, cg_z_m=self.cg_z_m,
                    gyration_pitch_m=self.pitch_gyration_m, gyration_yaw_m=self.yaw_gyration_m, fairleads_m=fairleads_m,
                    ca=self.ca, cd=self.cd_transverse, cd_heave=self.cd_heave, ca_heave=self.ca_heave)

    def members_hull(self, fairleads_m):
        """The spar as a members hull of one member (:meth:`moorcosim.fmus.hull.spar.Spar.as_members`), with
        the windage."""
        hull = self.spar(fairleads_m).as_members(self.n_strips)
        if self.wind_areas or self.rotor is not None:
            hull = dataclasses.replace(hull, wind_areas=self.wind_areas, rotor=self.rotor)
        return hull


@dataclass(frozen=True)
class Seabed:
    """Seabed under the lines: stiffness k (N/m per m of line per m of penetration, N/m^2) and
    damping c (N s/m^2) per unit line length (finite-element lines), Coulomb friction coefficient
    (catenary)."""

    stiffness_N_m2: float
    damping_N_s_m2: float
    friction: float


@dataclass(frozen=True)
class Line:
    """One mooring line at rest, earth frame: fairlead on the hull surface with the spar at its
    design draft, anchor pinned on the seabed.

    ``line_type_name``: the name of its line type or of its composition in the file;
    ``composition``: its segments anchor first (one segment of ``analysis.elements`` elements for a
    line of one type). ``azimuth_rad``: direction of the anchor seen from the fairlead (from +x
    towards +y); in the symmetric layout also that of the fairlead from the centreline:
    ``fairlead_m = (r_f cos a, r_f sin a, z_f)``, ``anchor_m = (R cos a, R sin a, -depth)``.
    ``anchor_radius_m``: horizontal distance of the anchor from the centreline.
    ``pretension_N``: the fairlead tension the anchor was placed for (None when the file gives
    the anchor).
    """

    number: int
    line_type_name: str
    composition: LineComposition
    azimuth_rad: float
    fairlead_m: tuple[float, float, float]
    anchor_m: tuple[float, float, float]
    anchor_radius_m: float
    pretension_N: float | None

    @property
    def line_type(self) -> LineType | None:
        """The line type of a line of one segment without joint loads, else None."""
        c = self.composition
        return c.segments[0].line_type if len(c.segments) == 1 else None


@dataclass(frozen=True)
class Layout:
    """The lines (numbered 1..n in file order) and the seabed they rest on."""

    lines: tuple[Line, ...]
    seabed: Seabed


#: the hull-line coupling schemes of ``[analysis] coupling`` (docs/coupling.md): the fairlead forces held
#: over a macro step, or corrected in every hull stage by the lines' stiffnesses (interface Jacobians)
COUPLINGS = ("explicit", "interface_jacobian")
DEFAULT_COUPLING = "interface_jacobian"


@dataclass(frozen=True)
class Analysis:
    """Time settings: the master's macro (communication) step, the line's own step (a whole
    number of them per macro step), the ramp and the statistics duration after it (the run
    covers 0 <= t <= ramp_s + duration_s), the output interval, the finite elements per line and
    the seed of the random sea; the coupling scheme (:data:`COUPLINGS`, docs/coupling.md)."""

    macro_step_s: float
    line_step_s: float
    duration_s: float
    ramp_s: float
    output_interval_s: float
    elements: int
    seed: int
    coupling: str = DEFAULT_COUPLING

    @property
    def end_time_s(self) -> float:
        """End of the run, s: t_end = ramp_s + duration_s."""
        return self.ramp_s + self.duration_s

    @property
    def line_steps_per_macro_step(self) -> int:
        """macro_step_s / line_step_s, a whole number."""
        return int(round(self.macro_step_s / self.line_step_s))


@dataclass(frozen=True)
class Case:
    """A named case: the sea and current of the environment with the case's overrides applied.

    ``removed_lines``: numbers of the lines left out (a damaged condition: the equilibrium and the
    run are without them); ``broken_line`` / ``break_time_s``: a line that breaks at its fairlead
    at that time in the run (a transient), or None. ``wind``: RAFT's row, kept, not a load;
    ``wind_state``: the wind that loads the hull (Wind.fmu's), or None. ``steady_force_N``:
    a steady force on the hull (earth frame, N; e.g. a rotor's mean thrust) at the body point
    ``steady_point_m`` (at rest, m; None: the CG), in the equilibrium and in every run.
    ``seas``: the sea systems (Waves.fmu's ``sea_systems``), ``sea`` then their summary
    (``spectrum = "systems"``, ``n_components`` their sum); () for the one JONSWAP sea ``sea``.
    """

    name: str
    description: str
    sea: SeaState
    current: Current
    removed_lines: tuple[int, ...] = ()
    broken_line: int | None = None
    break_time_s: float | None = None
    wind: Wind | None = None
    steady_force_N: tuple[float, float, float] = (0.0, 0.0, 0.0)
    steady_point_m: tuple[float, float, float] | None = None
    seas: tuple[SeaSystemSpec, ...] = ()
    wind_state: WindState | None = None

    def __post_init__(self):
        several = self.sea.spectrum == SEVERAL_SYSTEMS
        if several != bool(self.seas) or (self.seas and self.sea != SeaState(SEVERAL_SYSTEMS, **sea_summary(self.seas))):
            raise ValueError(f"case {self.name!r}: sea and seas disagree: a sea of several systems has seas and their "
                             "summary as sea (replace both, or give a SeaState('jonswap', ...) and no seas)")

    def active_lines(self, system: "System") -> tuple["Line", ...]:
        """The lines of ``system`` that are in this case (all but the removed ones)."""
        return tuple(line for line in system.layout.lines if line.number not in self.removed_lines)


@dataclass(frozen=True)
class System:
    """A moored system and its cases, as read from a system file."""

    title: str
    source: str
    environment: Environment
    hull: Hull | MembersHullSpec | PotentialHullSpec
    line_types: tuple[tuple[str, LineType], ...]
    layout: Layout
    analysis: Analysis
    cases: tuple[Case, ...] = field(default=())
    compositions: tuple[tuple[str, LineComposition], ...] = field(default=())
    #: the file's ``[design]`` table as read (the load-case set; checked by moorcosim.orchestrator.design)
    design: dict = field(default_factory=dict, compare=False)
    #: every ``[line_types.<name>]`` table by name, as a LineType of length 1 m (those used only in
    #: compositions included): :meth:`line_type_name` names a segment's type
    type_tables: tuple[tuple[str, LineType], ...] = field(default=(), compare=False)

    def line_type_name(self, line_type: LineType) -> str | None:
        """The file's name of ``line_type`` (any length): the ``[line_types]`` table with all its other
        properties equal, or None."""
        key = dataclasses.replace(line_type, length_m=1.0)
        return next((name for name, t in self.type_tables if t == key), None)

    def members_hull(self):
        """The hull as the physics takes it (:class:`moorcosim.fmus.hull.members.MembersHull`), with the
        layout's fairleads."""
        return self.hull.members_hull([line.fairlead_m for line in self.layout.lines])

    def potential_hull(self):
        """A potential-flow hull as the physics takes it (:class:`moorcosim.fmus.hull.potential_model.PotentialHull`,
        the radiation fitted), with the layout's fairleads; None for another kind of hull."""
        if self.hull.kind != "potential":
            return None
        return self.hull.potential_hull([line.fairlead_m for line in self.layout.lines])

    def wave_components(self) -> int:
        """The most wave components any case's sea has (``n_components``)."""
        return max([self.environment.sea.n_components] + [c.sea.n_components for c in self.cases])

    @property
    def case_names(self) -> tuple[str, ...]:
        """Names of the cases, in file order."""
        return tuple(c.name for c in self.cases)

    def case(self, name: str | Case) -> Case:
        """The case called ``name`` (a :class:`Case` is returned as it is); ValueError if none."""
        if isinstance(name, Case):
            return name
        for c in self.cases:
            if c.name == name:
                return c
        raise ValueError(f"case {name!r} is not in {self.source}: the cases are "
                         f"{', '.join(repr(n) for n in self.case_names)}"
                         + _suggest(str(name), self.case_names, " (did you mean '{}'?)"))

    def line(self, number: int) -> Line:
        """Line ``number`` (1..n); ValueError if there is none."""
        n = len(self.layout.lines)
        if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= n:
            raise ValueError(f"line_number = {number!r} is out of range: must be a whole number in [1, {n}]")
        return self.layout.lines[number - 1]


# ------------------------------------------------------------------------------ reading
def load_system(path: str | Path) -> System:
    """Read and validate the system file at ``path``; raises SystemFileError (never a traceback
    from the TOML parser or the physics) when it cannot be read or has problems."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise SystemFileError(source, [f"cannot be read: {error}"]) from None
    return loads_system(text, source)


def loads_system(text: str, source: str = "<string>") -> System:
    """Parse and validate a system file given as TOML text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise SystemFileError(source, [f"is not valid TOML: {error}"]) from None
    return parse_system(data, source)


def parse_system(data: dict, source: str = "<string>") -> System:
    """Validate the parsed TOML ``data`` (nested dicts) and build the :class:`System`.

    Collects every problem (unknown and missing keys, wrong types, values out of range, steps
    that do not divide, an unreachable pretension) and raises one SystemFileError listing them.
    """
    return _Parser(source).system(data)


_TOP_KEYS = ("title", "environment", "hull", "line_types", "compositions", "layout", "analysis", "cases", "design")
_ENVIRONMENT_KEYS = ("depth_m", "rho_kg_m3", "g_m_s2", "air_density_kg_m3", "sea", "seas", "current", "wind")
#: the default of ``environment.air_density_kg_m3``: the ISO standard atmosphere at sea level, 15 deg C
AIR_DENSITY_KG_M3 = 1.225
#: its allowed range, kg/m3 (about 1.1 .. 1.4 at sea level; beyond 2 it is likely a water density)
AIR_DENSITY_RANGE = (0.0, 2.0)
_SEA_KEYS = ("spectrum", "hs_m", "tp_s", "gamma", "heading_deg", "n_components")
_CURRENT_KEYS = ("speed_m_s", "heading_deg")
_HULL_KEYS = ("kind", "diameter_m", "draft_m", "mass_kg", "cg_z_m", "pitch_gyration_m", "yaw_gyration_m", "ca",
              "ca_heave", "cd_transverse", "cd_heave", "n_strips", "wind_areas", "rotor")
_LINE_TYPE_KEYS = ("length_m", "mass_per_length_kg_m", "ea_N", "diameter_m", "bending_stiffness_N_m2", "cd_normal",
                   "cd_tangential", "ca_normal", "ca_tangential", "mbl_N", "drag_diameter_m")
_LAYOUT_KEYS = ("line_type", "composition", "azimuths_deg", "group_azimuths_deg", "lines_per_group",
                "group_spacing_deg", "fairlead_radius_m", "fairlead_z_m", "pretension_N", "anchor_radius_m", "lines",
                "seabed")
#: the keys of the symmetric pattern, which ``layout.lines`` replaces
_PATTERN_KEYS = ("line_type", "composition", "azimuths_deg", "group_azimuths_deg", "lines_per_group",
                 "group_spacing_deg", "fairlead_radius_m", "fairlead_z_m", "pretension_N", "anchor_radius_m")
_SEABED_KEYS = ("stiffness_N_m2", "damping_N_s_m2", "friction")
_ANALYSIS_KEYS = ("macro_step_s", "line_step_s", "duration_s", "ramp_s", "output_interval_s", "elements", "seed",
                  "coupling")
_CASE_KEYS = ("description", "sea", "seas", "current", "wind", "steady_load", "remove_lines", "break_line", "break_time_s")
_STEADY_LOAD_KEYS = ("force_N", "point_m")
#: a case's RAFT wind keys (:class:`Wind`; ``heading_deg`` is also the load wind's)
_WIND_KEYS = ("speed_m_s", "heading_deg", "turbulence", "turbine_status", "yaw_misalign_deg")
_CASE_WIND_KEYS = _WIND_KEYS + tuple(k for k in WIND_KEYS if k not in _WIND_KEYS)

_MISSING = object()


def _suggest(key: str, allowed, template: str) -> str:
    close = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    return template.format(close[0]) if close else ""


def _shown(value) -> str:
    """A value as the message shows it: as written in the file (repr), tables and lists by kind."""
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "a list"
    return repr(value)


def _key(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _radians(deg: float | None) -> float | None:
    return None if deg is None else math.radians(deg)


def _whole_multiple(value: float, step: float) -> bool:
    """True if value / step is a whole number >= 1 (to WHOLE_TOLERANCE relative)."""
    ratio = value / step
    n = round(ratio)
    return n >= 1 and abs(ratio - n) <= WHOLE_TOLERANCE * max(1.0, ratio)


class _Parser:
    """Reads one system file's data, recording every problem before building anything."""

    MISSING = _MISSING

    @staticmethod
    def suggest(value: str, allowed) -> str:
        """" (did you mean 'x'?)" for the closest of ``allowed``, or ""."""
        return _suggest(value, allowed, " (did you mean '{}'?)")

    def __init__(self, source: str):
        self.source = source
        self.problems: list[str] = []
        #: full key -> value, for every value that passed its own checks (for the cross checks)
        self.valid: dict[str, Any] = {}
        #: full keys an unknown key is a likely misspelling of: not reported again as missing
        self.misspelled: set[str] = set()

    def problem(self, text: str) -> None:
        if text not in self.problems:
            self.problems.append(text)

    # -- generic readers: each returns None after recording a problem ------------------------
    def table(self, parent: dict, name: str, path: str, keys, required: bool = True) -> dict | None:
        """The sub-table ``parent[name]``, its unknown keys reported; None if missing or not a table."""
        value = parent.get(name, _MISSING)
        if value is _MISSING:
            if required and path not in self.misspelled:
                self.problem(f"{path}: missing")
            return None
        if not isinstance(value, dict):
            self.problem(f"{path} = {_shown(value)}: must be a table")
            return None
        self.unknown(value, path, keys)
        return value

    def unknown(self, table: dict, path: str, keys) -> None:
        """Report every key of ``table`` not in ``keys``, with the closest allowed key if any."""
        for key in table:
            if key not in keys:
                close = difflib.get_close_matches(key, list(keys), n=1, cutoff=0.6)
                hint = f" (did you mean {close[0]}?)" if close else ""
                if close and close[0] not in table:
                    self.misspelled.add(_key(path, close[0]))
                self.problem(f"{_key(path, key)}: unknown key{hint}")

    def get(self, table: dict | None, key: str, path: str, required: bool = True):
        """``table[key]``, or _MISSING (reported as missing when required). A table that is None
        (itself missing or bad, and reported so) has no keys to report."""
        if table is None:
            return _MISSING
        value = table.get(key, _MISSING)
        full = _key(path, key)
        if value is _MISSING and required and full not in self.misspelled:
            self.problem(f"{full}: missing")
        return value

    def real(self, table: dict | None, key: str, path: str, unit: str = "", low: float | None = None,
             high: float | None = None, low_inclusive: bool = True, high_inclusive: bool = True,
             required: bool = True) -> float | None:
        """A finite real ``table[key]`` within the bounds; ints are accepted, booleans are not."""
        value = self.get(table, key, path, required)
        if value is _MISSING:
            return None
        return self.check_real(_key(path, key), value, unit, low, high, low_inclusive, high_inclusive)

    def check_real(self, full: str, value, unit: str = "", low=None, high=None, low_inclusive=True,
                   high_inclusive=True) -> float | None:
        """``value`` as a float if it is a finite number within the bounds, else None (reported)."""
        u = f" {unit}" if unit else ""
        if not _is_number(value):
            self.problem(f"{full} = {_shown(value)}: must be a number{(' (in' + u + ')') if unit else ''}")
            return None
        x = float(value)
        if not math.isfinite(x):
            self.problem(f"{full} = {_shown(value)}: must be a finite number")
            return None
        bad_low = low is not None and (x < low if low_inclusive else x <= low)
        bad_high = high is not None and (x > high if high_inclusive else x >= high)
        if bad_low or bad_high:
            self.problem(f"{full} = {_shown(value)}: {describe_range(low, high, low_inclusive, high_inclusive, unit)}")
            return None
        self.valid[full] = x
        return x

    def integer(self, table: dict | None, key: str, path: str, low: int | None = None,
                required: bool = True) -> int | None:
        """A whole number ``table[key]`` >= low (an integral float such as 20.0 is accepted)."""
        value = self.get(table, key, path, required)
        if value is _MISSING:
            return None
        full = _key(path, key)
        if not _is_number(value) or not (isinstance(value, int) or (math.isfinite(value) and value.is_integer())):
            self.problem(f"{full} = {_shown(value)}: must be a whole number")
            return None
        n = int(value)
        if low is not None and n < low:
            self.problem(f"{full} = {_shown(value)}: must be >= {low}")
            return None
        self.valid[full] = n
        return n

    def string(self, table: dict | None, key: str, path: str, choices=None, required: bool = True) -> str | None:
        value = self.get(table, key, path, required)
        if value is _MISSING:
            return None
        full = _key(path, key)
        if not isinstance(value, str):
            self.problem(f"{full} = {_shown(value)}: must be a string")
            return None
        if choices is not None and value not in choices:
            hint = _suggest(value, choices, " (did you mean '{}'?)") if len(choices) > 1 else ""
            self.problem(f"{full} = {value!r}: must be {'one of ' if len(choices) > 1 else ''}"
                         f"{', '.join(repr(c) for c in choices)}{hint}")
            return None
        self.valid[full] = value
        return value

    # -- the sections -------------------------------------------------------------------------
    def system(self, data: dict) -> System:
        if not isinstance(data, dict):
            raise SystemFileError(self.source, [f"must be a TOML document (a table), not {type(data).__name__}"])
        self.unknown(data, "", _TOP_KEYS)
        title = self.string(data, "title", "", required=False) if "title" in data else ""
        env = self.environment(data)
        hull = self.hull(data, env)
        type_props = self.line_types(data)
        analysis = self.analysis(data)
        line_types = {name: LineType(length_m=length, **props) for name, (props, length) in type_props.items()
                      if props is not None and length is not None}
        compositions = system_lines.parse_compositions(
            self, data, {name: props for name, (props, _) in type_props.items()},
            analysis.elements if analysis else None)
        layout = self.layout(data, line_types, compositions, analysis)
        if layout is not None and hull is not None and env is not None:
            self._floats(layout, hull, env, data)
        cases = self.cases(data, env, layout, analysis)
        if hull is not None and hull.kind == "potential":
            for case in cases:     # the coefficients must cover every heading of every case's waves
                for key, heading in wave_headings(case):
                    problem = hull.heading_problem(heading)
                    if problem and key.endswith(".spreading"):
                        self.problem(f"{key}: a spread sea has components up to {key[:-10]}.heading_deg +- its "
                                     f"support's half-width; at {math.degrees(heading):g} deg: {problem}")
                        break
                    if problem:
                        self.problem(f"{key} = {math.degrees(heading):g}: {problem}")
        if self.problems:
            raise SystemFileError(self.source, self.problems)
        design = data.get("design", {})
        if not isinstance(design, dict):
            raise SystemFileError(self.source, [f"design = {_shown(design)}: must be a table ([design])"])
        tables = tuple((name, LineType(length_m=1.0, **props)) for name, (props, _) in type_props.items()
                       if props is not None)
        return System(title=title or "", source=self.source, environment=env, hull=hull,
                      line_types=tuple(line_types.items()), layout=layout, analysis=analysis, cases=cases,
                      compositions=tuple(compositions.items()), design=design, type_tables=tables)

    def sea(self, table: dict | None, path: str, base: SeaState | None = None) -> SeaState | None:
        """A sea state from ``table``; with ``base`` (a case's override), absent keys keep its values."""
        if table is None:
            return None
        req = base is None
        read = {
            "spectrum": lambda: self.string(table, "spectrum", path, SPECTRA, required=req),
            "hs_m": lambda: self.real(table, "hs_m", path, "m", low=0.0, low_inclusive=False, required=req),
            "tp_s": lambda: self.real(table, "tp_s", path, "s", low=0.0, low_inclusive=False, required=req),
            "gamma": lambda: self.real(table, "gamma", path, "", low=1.0, high=20.0, required=req),
            "heading_rad": lambda: _radians(self.real(table, "heading_deg", path, "deg", required=req)),
            "n_components": lambda: self.integer(table, "n_components", path, low=1, required=req),
        }
        values = {}
        for name, reader in read.items():
            in_file = (name if name != "heading_rad" else "heading_deg") in table
            values[name] = reader() if req or in_file else getattr(base, name)
        return None if None in values.values() else SeaState(**values)

    def current(self, table: dict | None, path: str, base: Current | None = None) -> Current | None:
        """A uniform current from ``table``; with ``base``, absent keys keep its values."""
        if table is None:
            return None
        req = base is None
        speed = (self.real(table, "speed_m_s", path, "m/s", low=0.0, required=req)
                 if req or "speed_m_s" in table else base.speed_m_s)
        heading = (_radians(self.real(table, "heading_deg", path, "deg", required=req))
                   if req or "heading_deg" in table else base.heading_rad)
        return None if None in (speed, heading) else Current(speed, heading)

    def environment(self, data: dict) -> Environment | None:
        t = self.table(data, "environment", "environment", _ENVIRONMENT_KEYS)
        depth = self.real(t, "depth_m", "environment", "m", low=0.0, low_inclusive=False)
        rho = self.real(t, "rho_kg_m3", "environment", "kg/m3", low=0.0, low_inclusive=False)
        g = self.real(t, "g_m_s2", "environment", "m/s2", low=0.0, low_inclusive=False)
        air = AIR_DENSITY_KG_M3
        if t is not None and "air_density_kg_m3" in t:
            air = self.real(t, "air_density_kg_m3", "environment", "kg/m3", *AIR_DENSITY_RANGE, low_inclusive=False)
        sea = current = None
        seas, wind = (), None
        #: the environment's tables given (a case's overrides are not checked against a bad one)
        self.environment_tables = {k for k in ("seas", "wind") if t is not None and k in t}
        if t is not None:
            if "seas" in t and "sea" in t:
                self.problem("environment: give exactly one of [environment.sea] (one JONSWAP sea) or "
                             "[[environment.seas]] (sea systems) (both are given)")
            elif "seas" in t:
                seas = parse_seas(self, t["seas"], "environment.seas", depth, g)
                sea = None if seas is None else SeaState(SEVERAL_SYSTEMS, **sea_summary(seas))
            else:
                sea = self.sea(self.table(t, "sea", "environment.sea", _SEA_KEYS), "environment.sea")
            current = self.current(self.table(t, "current", "environment.current", _CURRENT_KEYS),
                                   "environment.current")
            wind_t = self.table(t, "wind", "environment.wind", WIND_KEYS, required=False)
            wind = parse_wind_state(self, wind_t, "environment.wind") if wind_t is not None else None
            if wind_t is not None and wind is None:
                return None
        if None in (depth, rho, g, air, sea, current):
            return None
        return Environment(depth, rho, g, sea, current, air, seas, wind)

    def hull(self, data: dict, env: Environment | None) -> Hull | MembersHullSpec | PotentialHullSpec | None:
        p = "hull"
        raw = data.get("hull")
        kind = raw.get("kind", "spar") if isinstance(raw, dict) else "spar"
        if kind not in ("spar", "members", "potential"):
            self.problem(f"hull.kind = {kind!r}: must be 'spar' (the default), 'members' or 'potential'"
                         + _suggest(str(kind), ("spar", "members", "potential"), " (did you mean '{}'?)"))
            return None
        if kind in ("members", "potential"):
            spec = parse_members_hull(self, raw, p) if kind == "members" else parse_potential_hull(self, raw, p, env)
            depth = self.valid.get("environment.depth_m")
            if spec is not None and depth is not None and not spec.draft_m < depth:
                self.problem(f"hull.members: the deepest station at z = {-spec.draft_m:g} m must be above the seabed "
                             f"z = -environment.depth_m = {-depth:g} m")
                return None
            return spec
        t = self.table(data, "hull", p, _HULL_KEYS)
        pos = dict(unit="m", low=0.0, low_inclusive=False)
        diameter = self.real(t, "diameter_m", p, **pos)
        draft = self.real(t, "draft_m", p, **pos)
        mass = self.real(t, "mass_kg", p, "kg", low=0.0, low_inclusive=False)
        cg_z = self.real(t, "cg_z_m", p, "m")
        pitch = self.real(t, "pitch_gyration_m", p, **pos)
        yaw = self.real(t, "yaw_gyration_m", p, **pos)
        ca = self.real(t, "ca", p, low=0.0)
        ca_heave = self.real(t, "ca_heave", p, low=0.0)
        cd = self.real(t, "cd_transverse", p, low=0.0)
        cd_heave = self.real(t, "cd_heave", p, low=0.0)
        n_strips = self.integer(t, "n_strips", p, low=1)
        if cg_z is not None and draft is not None and not cg_z > -draft:
            self.problem(f"hull.cg_z_m = {t['cg_z_m']!r}: must be > -hull.draft_m = {-draft:g} m (the CG in the hull)")
            cg_z = None
        depth = self.valid.get("environment.depth_m")
        if draft is not None and depth is not None and not draft < depth:
            self.problem(f"hull.draft_m = {t['draft_m']!r}: must be < environment.depth_m = {depth:g} m")
            draft = None
        values = (diameter, draft, mass, cg_z, pitch, yaw, ca, ca_heave, cd, cd_heave, n_strips)
        wind = parse_wind(self, t, p) if t is not None else ((), None)
        if None in values or wind is None:
            return None
        return Hull(*values, *wind)

    def line_types(self, data: dict) -> dict[str, tuple[dict | None, float | None]]:
        """name -> (LineType keyword arguments without the length, or None if bad; the length, m,
        or None when not given: a line type used only in compositions, whose segments give it)."""
        t = data.get("line_types", _MISSING)
        out: dict[str, tuple[dict | None, float | None]] = {}
        if t is _MISSING:
            self.problem("line_types: missing (at least one [line_types.<name>] table)")
            return out
        if not isinstance(t, dict) or not t:
            self.problem(f"line_types = {_shown(t)}: must hold at least one [line_types.<name>] table")
            return out
        for name in t:
            path = f"line_types.{name}"
            lt = self.table(t, name, path, _LINE_TYPE_KEYS)
            if lt is None:
                out[name] = (None, None)
                continue
            pos = dict(low=0.0, low_inclusive=False)
            length = self.real(lt, "length_m", path, "m", required=False, **pos) if "length_m" in lt else None
            values = dict(
                mass_per_length_kg_m=self.real(lt, "mass_per_length_kg_m", path, "kg/m", **pos),
                ea_N=self.real(lt, "ea_N", path, "N", **pos),
                diameter_m=self.real(lt, "diameter_m", path, "m", **pos),
                bending_stiffness_N_m2=self.real(lt, "bending_stiffness_N_m2", path, "N m2", low=0.0),
                cd_normal=self.real(lt, "cd_normal", path, low=0.0),
                cd_tangential=self.real(lt, "cd_tangential", path, low=0.0),
                ca_normal=self.real(lt, "ca_normal", path, low=0.0),
            )
            optional = dict(
                ca_tangential=(self.real(lt, "ca_tangential", path, low=0.0) if "ca_tangential" in lt else 0.0),
                mbl_N=self.real(lt, "mbl_N", path, "N", **pos) if "mbl_N" in lt else _MISSING,
                drag_diameter_m=self.real(lt, "drag_diameter_m", path, "m", **pos) if "drag_diameter_m" in lt
                else _MISSING,
            )
            if None in values.values() or None in optional.values() or ("length_m" in lt and length is None):
                out[name] = (None, None)
                continue
            values.update({k: (None if v is _MISSING else v) for k, v in optional.items()})
            line_type = LineType(length_m=1.0, **values)
            rho = self.valid.get("environment.rho_kg_m3")
            if rho is not None:
                displaced = rho * line_type.displaced_area_m2()
                if not line_type.mass_per_length_kg_m > displaced:
                    self.problem(f"{path}.mass_per_length_kg_m = {lt['mass_per_length_kg_m']!r}: must exceed the "
                                 f"displaced mass rho pi d^2 / 4 = {displaced:.6g} kg/m (environment.rho_kg_m3 = "
                                 f"{rho:g}, {path}.diameter_m = {line_type.diameter_m:g}, the volume-equivalent "
                                 "diameter): the line must sink")
                    out[name] = (None, None)
                    continue
            out[name] = (values, length)
        return out

    def analysis(self, data: dict) -> Analysis | None:
        p = "analysis"
        t = self.table(data, "analysis", p, _ANALYSIS_KEYS)
        pos = dict(unit="s", low=0.0, low_inclusive=False)
        macro = self.real(t, "macro_step_s", p, **pos)
        line = self.real(t, "line_step_s", p, **pos)
        duration = self.real(t, "duration_s", p, **pos)
        ramp = self.real(t, "ramp_s", p, "s", low=0.0)
        output = self.real(t, "output_interval_s", p, **pos)
        elements = self.integer(t, "elements", p, low=1)
        seed = self.integer(t, "seed", p, low=0)
        coupling = DEFAULT_COUPLING
        if t is not None and "coupling" in t:
            coupling = self.string(t, "coupling", p, choices=COUPLINGS)
        if macro is not None and line is not None and not _whole_multiple(macro, line):
            self.problem(f"analysis.macro_step_s = {t['macro_step_s']!r} is not a whole number of "
                         f"analysis.line_step_s = {t['line_step_s']!r}")
            macro = None
        if macro is not None:
            for key, value in (("output_interval_s", output), ("duration_s", duration)):
                if value is not None and not _whole_multiple(value, macro):
                    self.problem(f"analysis.{key} = {t[key]!r} is not a whole number of "
                                 f"analysis.macro_step_s = {t['macro_step_s']!r}")
                    if key == "output_interval_s":
                        output = None
                    else:
                        duration = None
            if ramp is not None and ramp > 0 and not _whole_multiple(ramp, macro):
                self.problem(f"analysis.ramp_s = {t['ramp_s']!r} is not a whole number of "
                             f"analysis.macro_step_s = {t['macro_step_s']!r}")
                ramp = None
        if output is not None and duration is not None and output > duration:
            self.problem(f"analysis.output_interval_s = {t['output_interval_s']!r}: must be <= analysis.duration_s "
                         f"= {t['duration_s']!r} s")
            output = None
        values = (macro, line, duration, ramp, output, elements, seed, coupling)
        if None in values:
            return None
        return Analysis(*values)

    def _per_line(self, t: dict, key: str, n: int | None, reader) -> list | None:
        """``layout[key]``: one value for all n lines, or a list of n values (read by ``reader``)."""
        value = t[key]
        path = f"layout.{key}"
        if isinstance(value, list):
            if n is not None and len(value) != n:
                self.problem(f"{path}: has {len(value)} values for the {n} lines of layout.azimuths_deg: give "
                             "one value for all lines or one per line")
                return None
            items = [reader(f"{path}[{i + 1}]", v) for i, v in enumerate(value)]
            return None if any(v is None for v in items) else items
        item = reader(path, value)
        if item is None or n is None:
            return None
        return [item] * n

    def layout(self, data: dict, line_types: dict[str, LineType], compositions: dict[str, LineComposition],
               analysis: Analysis | None) -> Layout | None:
        p = "layout"
        t = self.table(data, "layout", p, _LAYOUT_KEYS)
        if t is None:
            return None
        sb = self.table(t, "seabed", "layout.seabed", _SEABED_KEYS)
        seabed_values = (self.real(sb, "stiffness_N_m2", "layout.seabed", "N/m2", low=0.0, low_inclusive=False),
                         self.real(sb, "damping_N_s_m2", "layout.seabed", "N s/m2", low=0.0),
                         self.real(sb, "friction", "layout.seabed", low=0.0))
        seabed = None if None in seabed_values else Seabed(*seabed_values)
        env = {k: self.valid.get(f"environment.{k}") for k in ("depth_m", "rho_kg_m3", "g_m_s2")}
        raw_types = data.get("line_types")
        known_types = list(raw_types) if isinstance(raw_types, dict) else []
        raw_comps = data.get("compositions")
        known_comps = list(raw_comps) if isinstance(raw_comps, dict) else []
        elements = analysis.elements if analysis is not None else None

        def composition_of(path, key, v):
            """(name, LineComposition) of ``layout.<key>`` = v, or None (reported, or bad elsewhere)."""
            known = known_types if key == "line_type" else known_comps
            table = "line_types" if key == "line_type" else "compositions"
            if not isinstance(v, str):
                self.problem(f"{path} = {_shown(v)}: must be the name of a [{table}.<name>] table")
                return None
            if v not in known:
                what = "line type" if key == "line_type" else "composition"
                self.problem(f"{path} = {v!r}: unknown {what}{self.suggest(v, known)}; the {what}s are "
                             f"{', '.join(repr(k) for k in known) or 'none'}")
                return None
            if key == "composition":
                return (v, compositions[v]) if v in compositions else None
            if v not in line_types:
                if isinstance(raw_types.get(v), dict) and "length_m" not in raw_types[v]:
                    self.problem(f"line_types.{v}.length_m: missing (the line type is used as a whole line by "
                                 f"{path}; a type used only in compositions needs none)")
                return None
            return (v, LineComposition.uniform(line_types[v], elements)) if elements is not None else None

        def kind(table, where):
            """Which of ``line_type`` and ``composition`` the table ``where`` gives (exactly one)."""
            given = [k for k in ("line_type", "composition") if k in table]
            if len(given) != 1:
                self.problem(f"{where}: give exactly one of {where}.line_type or {where}.composition"
                             + (" (both are given)" if given else " (neither is given)"))
                return None
            return given[0]

        if "lines" in t:
            pattern = [f"layout.{k}" for k in _PATTERN_KEYS if k in t]
            if pattern:
                self.problem(f"layout.lines: gives each line on its own; remove the symmetric pattern's "
                             f"{', '.join(pattern)}")
                return None
            lines = self._line_list(t["lines"], composition_of, kind, env, seabed)
            return None if lines is None or seabed is None else Layout(tuple(lines), seabed)

        azimuths = self._azimuths(t)
        n = len(azimuths) if azimuths is not None else None
        diameter = self.valid.get("hull.diameter_m")
        draft = self.valid.get("hull.draft_m")

        def fairlead_radius(path, v):
            r = self.check_real(path, v, "m", low=0.0)
            if r is not None and diameter is not None and abs(r - diameter / 2.0) > SURFACE_TOLERANCE_M:
                self.problem(f"{path} = {v!r}: must equal hull.diameter_m / 2 = {diameter / 2.0:g} m "
                             "(fairleads on the hull surface)")
                return None
            return r

        def fairlead_z(path, v):
            z = self.check_real(path, v, "m", high=0.0)
            if z is not None and draft is not None and not z >= -draft:
                self.problem(f"{path} = {v!r}: must be >= -hull.draft_m = {-draft:g} m "
                             "(fairleads on the hull surface, above the keel)")
                return None
            return z

        def positive(unit):
            return lambda path, v: self.check_real(path, v, unit, low=0.0, low_inclusive=False)

        key = kind(t, "layout")
        kinds = (self._per_line(t, key, n, lambda path, v: composition_of(path, key, v) or False)
                 if key is not None else None)
        if kinds is not None and False in kinds:
            kinds = None
        radii = (self._per_line(t, "fairlead_radius_m", n, fairlead_radius)
                 if self.get(t, "fairlead_radius_m", p) is not _MISSING else None)
        zs = self._per_line(t, "fairlead_z_m", n, fairlead_z) if self.get(t, "fairlead_z_m", p) is not _MISSING else None

        has_pre, has_anchor = "pretension_N" in t, "anchor_radius_m" in t
        pretensions = anchor_radii = None
        if has_pre == has_anchor:
            self.problem("layout: give exactly one of layout.pretension_N (anchors placed to give it) or "
                         "layout.anchor_radius_m" + (" (both are given)" if has_pre else " (neither is given)"))
        elif has_pre:
            pretensions = self._per_line(t, "pretension_N", n, positive("N"))
        else:
            anchor_radii = self._per_line(t, "anchor_radius_m", n, positive("m"))
            if anchor_radii is not None and radii is not None:
                listed = isinstance(t["anchor_radius_m"], list)
                for i, (ra, rf) in enumerate(zip(anchor_radii, radii)):
                    if not ra > rf:
                        name = "layout.anchor_radius_m" + (f"[{i + 1}]" if listed else "")
                        self.problem(f"{name} = {ra!r}: must be > layout.fairlead_radius_m = {rf:g} m")
                        anchor_radii = None
                        break

        if None in env.values() or None in (seabed, azimuths, kinds, radii, zs):
            return None
        if pretensions is None and anchor_radii is None:
            return None
        lines = []
        solved: dict[tuple, float | None] = {}
        for i in range(n):
            name, composition = kinds[i]
            az = math.radians(azimuths[i]) % (2.0 * math.pi)
            c, s = math.cos(az), math.sin(az)
            fairlead = (radii[i] * c, radii[i] * s, zs[i])
            if pretensions is not None:
                pkey = "layout.pretension_N" + (f"[{i + 1}]" if isinstance(t["pretension_N"], list) else "")
                args = (pkey, pretensions[i], radii[i], zs[i], name)
                if args not in solved:  # one solve for a value given once for all lines
                    solved[args] = self._anchor_radius(pkey, pretensions[i], radii[i], zs[i], composition, env,
                                                       seabed)
                radius = solved[args]
                if radius is None:
                    continue
            else:
                radius = anchor_radii[i]
            lines.append(Line(
                number=i + 1, line_type_name=name, composition=composition, azimuth_rad=az, fairlead_m=fairlead,
                anchor_m=(radius * c, radius * s, -env["depth_m"]), anchor_radius_m=radius,
                pretension_N=pretensions[i] if pretensions is not None else None))
        if len(lines) != n:
            return None
        return Layout(tuple(lines), seabed)

    def _floats(self, layout: Layout, hull: Hull, env: Environment, data: dict) -> None:
        """Physical consistency at rest (hull at the design draft): every line reaches its anchor
        (its catenary has a solution there), and the hull floats near its design draft.

        Heave at rest is estimated from the vertical balance B - W - sum V_j = rho g A_wp dz (A_wp =
        pi D^2 / 4, a cylinder); |dz| must stay within HEAVE_LIMIT of the draft, and the hull must
        neither sink below its draft (dz < -draft) nor leave the water."""
        from moorcosim.fmus.mooring_line.quasi_static import quasi_static_line

        listed = "lines" in data["layout"]
        pulls = []
        for line in layout.lines:
            key = (f"layout.lines[{line.number}].anchor_m" if listed else
                   "layout.anchor_radius_m" if line.pretension_N is None else "layout.pretension_N")
            try:
                model = quasi_static_line(line.composition, line.anchor_m, env.rho_kg_m3, env.g_m_s2, -env.depth_m,
                                          layout.seabed.friction)
                pulls.append(-float(model.solve(line.fairlead_m).fairlead_force_N[2]))
            except (InputError, ValueError, ArithmeticError) as error:
                self.problem(f"{key}: line {line.number} has no static shape between its anchor and its fairlead at "
                             f"rest ({error})")
                return
        if hull.kind in ("members", "potential"):
            members = hull.members if hull.kind == "members" else hull.members.members
            for line in layout.lines:
                gap, diameter, name = fairlead_gap_m(members, line.fairlead_m)
                if gap > diameter:
                    key = (f"layout.lines[{line.number}].fairlead_m" if listed else
                           "layout.fairlead_radius_m, layout.fairlead_z_m")
                    self.problem(f"{key}: line {line.number}'s fairlead {tuple(round(v, 6) for v in line.fairlead_m)} "
                                 f"m is {gap:.4g} m from the nearest member's surface ('{name}', {diameter:g} m "
                                 "across there): a fairlead must lie on a member or within one diameter of it")
            if hull.kind == "members":
                self._members_float(hull, env, layout, sum(pulls))
            else:
                self._potential_float(hull, env, sum(pulls))
            return
        area = math.pi * hull.diameter_m**2 / 4.0
        buoyancy = env.rho_kg_m3 * env.g_m_s2 * area * hull.draft_m
        weight = hull.mass_kg * env.g_m_s2
        dz = (buoyancy - weight - sum(pulls)) / (env.rho_kg_m3 * env.g_m_s2 * area)
        if abs(dz) > HEAVE_LIMIT * hull.draft_m:
            where = "sinks" if dz < 0 else "rises"
            self.problem(f"hull.mass_kg = {hull.mass_kg:g}: the hull does not float near its design draft: buoyancy "
                         f"{buoyancy:.4g} N against weight {weight:.4g} N and the lines' vertical pull "
                         f"{sum(pulls):.4g} N at rest: it {where} about {abs(dz):.3g} m "
                         f"(more than {HEAVE_LIMIT:.0%} of hull.draft_m = {hull.draft_m:g} m)")

    def _potential_float(self, hull: PotentialHullSpec, env: Environment, pull_N: float) -> None:
        """A potential-flow hull at rest: its buoyancy rho g V0 holds its weight and the lines' pull
        (``pull_N`` down) within a heave of HEAVE_LIMIT of its draft on its C_33, and it is stable in
        roll and pitch: C_ii - m g (z_G - z_P) > 0 (i = 4, 5; P the reference point)."""
        mass_key = "hull.mass_kg" if hull.mass_source.startswith("given") else "hull.members (their mass)"
        volume_key = "hull.displaced_volume_m3" if "hull.displaced_volume_m3" in self.valid else (
            "the displaced volume (" + ("hull.coefficients" if hull.coefficients.displaced_volume_m3
                                        and hull.hydrostatics == "coefficients" else "of hull.members") + ")")
        c = hull.hydrostatic_stiffness
        rho_g = env.rho_kg_m3 * env.g_m_s2
        buoyancy, weight = rho_g * hull.displaced_volume_m3, hull.mass_kg * env.g_m_s2
        if not c[2, 2] > 0.0:
            self.problem(f"hull.coefficients: the heave restoring C_33 = {c[2, 2]:.4g} N/m ({hull.hydrostatics}) must be "
                         "> 0 (a waterplane)")
            return
        dz = (buoyancy - weight - pull_N) / c[2, 2]
        if abs(dz) > HEAVE_LIMIT * hull.draft_m:
            where = "sinks" if dz < 0 else "rises"
            self.problem(f"{mass_key} = {hull.mass_kg:.6g} kg and {volume_key} = {hull.displaced_volume_m3:.6g} m3 "
                         f"disagree: buoyancy {buoyancy:.4g} N against weight {weight:.4g} N and the lines' vertical "
                         f"pull {pull_N:.4g} N at rest: the hull {where} about {abs(dz):.3g} m on its C_33 = "
                         f"{c[2, 2]:.4g} N/m (more than {HEAVE_LIMIT:.0%} of its draft {hull.draft_m:g} m)")
        lever = hull.mass.cg_m[2] - hull.coefficients.reference_point_m[2]
        restoring = [c[i, i] - weight * lever for i in (3, 4)]
        unstable = [(dof, k) for dof, k in zip(("roll", "pitch"), restoring) if not k > 0.0]
        if unstable:
            self.problem(f"{mass_key}: the hull is unstable in {' and '.join(d for d, _ in unstable)} at rest (restoring "
                         f"{', '.join(f'{k:.4g}' for _, k in unstable)} N m/rad: C_44, C_55 ({hull.hydrostatics}) minus "
                         f"m g (z_G - z_P) with the CG at z = {hull.mass.cg_m[2]:.6g} m)")

    def _members_float(self, hull: MembersHullSpec, env: Environment, layout: Layout, pull_N: float) -> None:
        """A members hull at rest: it has a waterplane, floats near its draft with the lines' pull
        (``pull_N`` down), and is stable in roll and pitch on its hydrostatics (GM > 0)."""
        given = hull.mass_source.startswith("given")
        mass_key = "hull.mass_kg" if given else "hull.members (their mass)"
        if hull.mass_source.endswith("point masses"):
            mass_key += " with hull.point_masses"
        try:
            body = hull.members_hull([line.fairlead_m for line in layout.lines])
            buoyancy, area, restoring = rest_hydrostatics(body, env.rho_kg_m3, env.g_m_s2)
        except (InputError, ValueError) as error:
            self.problem(f"hull.members: the hull at rest is outside the model's range ({error})")
            return
        if not area > 0.0:
            self.problem("hull.members: no member crosses the still-water surface at rest: the hull has no waterplane "
                         "and cannot float (a member with strips must run from below z = 0 to above it)")
            return
        weight = hull.mass_kg * env.g_m_s2
        rho_g = env.rho_kg_m3 * env.g_m_s2
        dz = (buoyancy - weight - pull_N) / (rho_g * area)
        draft = hull.draft_m
        if abs(dz) > HEAVE_LIMIT * draft:
            where = "sinks" if dz < 0 else "rises"
            self.problem(f"{mass_key} = {hull.mass_kg:.6g} kg: the hull does not float near its draft: buoyancy "
                         f"{buoyancy:.4g} N (displacement {buoyancy / rho_g:.6g} m3) against weight {weight:.4g} N and "
                         f"the lines' vertical pull {pull_N:.4g} N at rest: it {where} about {abs(dz):.3g} m (more "
                         f"than {HEAVE_LIMIT:.0%} of its draft {draft:g} m; waterplane {area:.4g} m2)")
        unstable = [(dof, k) for dof, k in zip(("roll", "pitch"), restoring) if not k > 0.0]
        if unstable:
            where = "hull.cg_m" if given else mass_key
            self.problem(f"{where}: the hull is unstable in {' and '.join(d for d, _ in unstable)} at rest on its "
                         f"hydrostatics (restoring {', '.join(f'{k:.4g}' for _, k in unstable)} N m/rad, GM "
                         f"{', '.join(f'{k / buoyancy:.3g}' for _, k in unstable)} m): the CG at z = "
                         f"{hull.mass.cg_m[2]:.6g} m is above the metacentre")


    def _azimuths(self, t: dict) -> list[float] | None:
        """The lines' azimuths (deg): ``layout.azimuths_deg``, or the line groups'."""
        group_keys = ("group_azimuths_deg", "lines_per_group", "group_spacing_deg")
        groups = [k for k in group_keys if k in t]
        if ("azimuths_deg" in t) == bool(groups):
            self.problem("layout: give either layout.azimuths_deg (one per line) or the line groups' "
                         "layout.group_azimuths_deg, layout.lines_per_group and layout.group_spacing_deg"
                         + (" (both are given)" if groups else " (neither is given)"))
            return None
        if "azimuths_deg" in t:
            value = t["azimuths_deg"]
            if not isinstance(value, list) or not value:
                self.problem(f"layout.azimuths_deg = {_shown(value)}: must be a list of one azimuth (deg) per line")
                return None
            items = [self.check_real(f"layout.azimuths_deg[{i + 1}]", v, "deg") for i, v in enumerate(value)]
            return None if None in items else items
        for k in group_keys:
            if k not in t:
                self.problem(f"layout.{k}: missing (the line groups need layout.group_azimuths_deg, "
                             "layout.lines_per_group and layout.group_spacing_deg)")
        centres = t.get("group_azimuths_deg")
        if centres is not None and (not isinstance(centres, list) or not centres):
            self.problem(f"layout.group_azimuths_deg = {_shown(centres)}: must be a list of one azimuth (deg) per "
                         "group")
            return None
        items = [self.check_real(f"layout.group_azimuths_deg[{i + 1}]", v, "deg") for i, v in enumerate(centres or [])]
        per_group = self.integer(t, "lines_per_group", "layout", low=1, required=False)
        spacing = self.real(t, "group_spacing_deg", "layout", "deg", low=0.0, required=False)
        if None in items or per_group is None or spacing is None or not items:
            return None
        return system_lines.group_azimuths_deg(items, per_group, spacing)

    def _line_list(self, value, composition_of, kind, env: dict, seabed: Seabed | None) -> list[Line] | None:
        """``[[layout.lines]]``: each line with its own fairlead, anchor (or pretension) and composition."""
        if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
            self.problem(f"layout.lines = {_shown(value)}: must be one or more [[layout.lines]] tables")
            return None
        diameter, draft = self.valid.get("hull.diameter_m"), self.valid.get("hull.draft_m")
        depth = env["depth_m"]
        lines, ok = [], True
        for i, lt in enumerate(value):
            path = f"layout.lines[{i + 1}]"
            self.unknown(lt, path, system_lines.LINE_KEYS)
            key = kind(lt, path)
            chosen = composition_of(f"{path}.{key}", key, lt[key]) if key is not None else None
            fairlead = (system_lines.vector(self, f"{path}.fairlead_m", lt["fairlead_m"]) if "fairlead_m" in lt
                        else self.problem(f"{path}.fairlead_m: missing"))
            if fairlead is not None and diameter is not None and draft is not None:
                radius = math.hypot(fairlead[0], fairlead[1])
                if abs(radius - diameter / 2.0) > LINE_SURFACE_TOLERANCE_M or not -draft <= fairlead[2] <= 0.0:
                    self.problem(f"{path}.fairlead_m = {lt['fairlead_m']!r}: must lie on the hull surface: radius "
                                 f"sqrt(x^2 + y^2) = {radius:.6g} m must be hull.diameter_m / 2 = {diameter / 2:g} m "
                                 f"(to {LINE_SURFACE_TOLERANCE_M:g} m) and -hull.draft_m = {-draft:g} m <= z <= 0")
                    fairlead = None
            has_pre, has_anchor = "pretension_N" in lt, "anchor_m" in lt
            anchor = pretension = None
            if has_pre == has_anchor:
                self.problem(f"{path}: give exactly one of {path}.anchor_m or {path}.pretension_N"
                             + (" (both are given)" if has_pre else " (neither is given)"))
            elif has_anchor:
                anchor = system_lines.vector(self, f"{path}.anchor_m", lt["anchor_m"])
                if anchor is not None and depth is not None and abs(anchor[2] + depth) > 1e-6:
                    self.problem(f"{path}.anchor_m = {lt['anchor_m']!r}: z must be -environment.depth_m = {-depth:g} m "
                                 "(the anchor on the seabed)")
                    anchor = None
            else:
                pretension = self.real(lt, "pretension_N", path, "N", low=0.0, low_inclusive=False)
            if None in env.values() or seabed is None or chosen is None or fairlead is None or \
                    (anchor is None and pretension is None):
                ok = False
                continue
            name, composition = chosen
            if pretension is not None:
                radius_f = math.hypot(fairlead[0], fairlead[1])
                if radius_f == 0.0:
                    self.problem(f"{path}.pretension_N: the fairlead is on the centreline, so the anchor's azimuth is "
                                 f"not defined: give {path}.anchor_m instead")
                    ok = False
                    continue
                e = (fairlead[0] / radius_f, fairlead[1] / radius_f)
                radius = self._anchor_radius(f"{path}.pretension_N", pretension, radius_f, fairlead[2], composition,
                                             env, seabed)
                if radius is None:
                    ok = False
                    continue
                anchor = (radius * e[0], radius * e[1], -depth)
            dx, dy = anchor[0] - fairlead[0], anchor[1] - fairlead[1]
            if math.hypot(dx, dy) < 1e-6:
                self.problem(f"{path}.anchor_m = {lt['anchor_m']!r}: must not lie right below the fairlead")
                ok = False
                continue
            lines.append(Line(number=i + 1, line_type_name=name, composition=composition,
                              azimuth_rad=math.atan2(dy, dx) % (2.0 * math.pi), fairlead_m=tuple(fairlead),
                              anchor_m=tuple(anchor),
                              anchor_radius_m=math.hypot(anchor[0], anchor[1]), pretension_N=pretension))
        return lines if ok else None

    def _anchor_radius(self, key: str, pretension_N: float, fairlead_radius_m: float, fairlead_z_m: float,
                       composition: LineComposition, env: dict, seabed: Seabed) -> float | None:
        """Anchor radius R (m, on the fairlead's azimuth) giving the fairlead tension ``pretension_N``,
        or None (reported): catenary.anchor_radius_for_pretension for a line of one type,
        system_lines.anchor_distance_for_pretension for a composition."""
        rho, g, depth = env["rho_kg_m3"], env["g_m_s2"], env["depth_m"]
        lt = composition.segments[0].line_type if len(composition.segments) == 1 else None
        try:
            if lt is not None:
                return anchor_radius_for_pretension(
                    pretension_N, fairlead_radius_m, fairlead_z_m, -depth, lt.length_m, lt.ea_N,
                    lt.wet_weight_N_m(rho, g), seabed.friction)
            distance = system_lines.anchor_distance_for_pretension(
                composition, pretension_N, (fairlead_radius_m, 0.0, fairlead_z_m), (1.0, 0.0, 0.0), depth, rho, g,
                seabed.friction)
            return fairlead_radius_m + distance
        except InputError as error:
            names = {"pretension_N": key, "fairlead_z_m": "layout.fairlead_z_m",
                     "fairlead_radius_m": "layout.fairlead_radius_m"}
            name = names.get(error.field, f"{key} ({error.field})")
            shown = error.value if error.field != "pretension_N" else pretension_N
            self.problem(f"{name} = {shown!r}: {error.allowed}")
        except (ValueError, ArithmeticError) as error:  # a catenary that does not converge
            self.problem(f"{key} = {pretension_N!r}: the anchor position giving it could not be found ({error})")
        return None

    def cases(self, data: dict, env: Environment | None, layout: Layout | None = None,
              analysis: Analysis | None = None) -> tuple[Case, ...]:
        t = data.get("cases", _MISSING)
        if t is _MISSING:
            return (Case("default", "the environment as given", env.sea, env.current, seas=env.seas,
                         wind_state=env.wind_state),) if env else ()
        if not isinstance(t, dict) or not t:
            self.problem(f"cases = {_shown(t)}: must hold at least one [cases.<name>] table (or leave cases out)")
            return ()
        out = []
        for name in t:
            path = f"cases.{name}"
            ct = self.table(t, name, path, _CASE_KEYS)
            if ct is None:
                continue
            description = self.string(ct, "description", path, required=False) if "description" in ct else ""
            cur_t = self.table(ct, "current", f"{path}.current", _CURRENT_KEYS, required=False)
            # without a valid environment, the overrides are still checked (against a stand-in base)
            base_current = env.current if env is not None else Current(0.0, 0.0)
            sea, seas = self._case_sea(ct, path, env)
            current = self.current(cur_t, f"{path}.current", base_current) if cur_t is not None else base_current
            lines = self._case_lines(ct, path, layout, analysis)
            wind_t = self.table(ct, "wind", f"{path}.wind", _CASE_WIND_KEYS, required=False)
            wind, wind_state = self._case_wind(wind_t, f"{path}.wind", env)
            load_t = self.table(ct, "steady_load", f"{path}.steady_load", _STEADY_LOAD_KEYS, required=False)
            load = self.steady_load(load_t, f"{path}.steady_load") if load_t is not None else ((0.0,) * 3, None)
            if (env is None or sea is None or current is None or description is None or lines is None
                    or wind is False or wind_state is False or load is None):
                continue
            out.append(Case(name, description, sea, current, *lines, wind=wind, steady_force_N=load[0],
                            steady_point_m=load[1], seas=seas, wind_state=wind_state))
        return tuple(out)

    def _case_sea(self, ct: dict, path: str, env: Environment | None):
        """(sea, seas) of a case: ``sea.*`` overrides of the one JONSWAP sea, or ``seas`` (overrides by
        system name, or systems of its own); sea None when bad (reported)."""
        base_seas = env.seas if env is not None else ()
        if env is None and "seas" in self.environment_tables and "seas" in ct:
            return None, ()     # the environment's systems are bad (reported)
        if "sea" in ct and ("seas" in ct or base_seas):
            other = f"{path}.seas" if "seas" in ct else "[[environment.seas]]"
            self.problem(f"{path}.sea: the case's sea is given by {other} (sea systems): override a system's key "
                         f"as {path}.seas.<name>.<key>")
            return None, ()
        if "seas" in ct:
            value = ct["seas"]
            if isinstance(value, dict) and not base_seas:
                self.problem(f"{path}.seas = a table: the environment has no [[environment.seas]] to override: "
                             f"give [[{path}.seas]] tables (every key)")
                return None, ()
            seas = parse_seas(self, value, f"{path}.seas", self.valid.get("environment.depth_m"),
                              self.valid.get("environment.g_m_s2"), base=base_seas or None)
            return (None, ()) if seas is None else (SeaState(SEVERAL_SYSTEMS, **sea_summary(seas)), seas)
        if base_seas:
            return env.sea, base_seas
        sea_t = self.table(ct, "sea", f"{path}.sea", _SEA_KEYS, required=False)
        base_sea = env.sea if env is not None else SeaState("jonswap", 1.0, 1.0, 1.0, 0.0, 1)
        return (self.sea(sea_t, f"{path}.sea", base_sea) if sea_t is not None else base_sea), ()

    def _case_wind(self, t: dict | None, path: str, env: Environment | None):
        """(RAFT wind, load wind) of a case's ``wind`` table; each None when absent, False when bad."""
        base = env.wind_state if env is not None else None
        if t is None:
            return None, base
        if env is None and "wind" in self.environment_tables:
            return None, False  # the environment's wind is bad (reported)
        raft = any(k in t for k in _WIND_KEYS if k != "heading_deg")
        load = any(k in t for k in WIND_KEYS if k != "heading_deg")
        wind = None
        if raft or not (load or base is not None):
            wind = self.wind({k: v for k, v in t.items() if k in _WIND_KEYS}, path)
            wind = False if wind is None else wind
        state = base
        if load or (base is not None and "heading_deg" in t):
            state = parse_wind_state(self, {k: v for k, v in t.items() if k in WIND_KEYS}, path, base)
            state = False if state is None else state
        return wind, state

    def steady_load(self, t: dict, path: str):
        """A case's ``steady_load`` table: (force (3,) N, point (3,) m or None for the CG), or None (reported)."""
        force = system_lines.vector(self, f"{path}.force_N", t["force_N"], "N") if "force_N" in t else \
            self.problem(f"{path}.force_N: missing (the steady force, [Fx, Fy, Fz] in N, earth frame)")
        point = system_lines.vector(self, f"{path}.point_m", t["point_m"]) if "point_m" in t else None
        if force is None or ("point_m" in t and point is None):
            return None
        return tuple(force), (tuple(point) if point is not None else None)

    def wind(self, t: dict, path: str) -> Wind | None:
        """A case's ``wind`` table (kept for the metocean issue; see :class:`Wind`), or None (reported)."""
        speed = self.real(t, "speed_m_s", path, "m/s", low=0.0)
        heading = self.real(t, "heading_deg", path, "deg", required=False) if "heading_deg" in t else 0.0
        misalign = (self.real(t, "yaw_misalign_deg", path, "deg", low=-180.0, high=180.0, required=False)
                    if "yaw_misalign_deg" in t else 0.0)
        status = self.string(t, "turbine_status", path, required=False) if "turbine_status" in t else ""
        turbulence = t.get("turbulence", 0.0)
        if isinstance(turbulence, bool) or not isinstance(turbulence, (int, float, str)):
            self.problem(f"{path}.turbulence = {_shown(turbulence)}: must be a number (intensity, e.g. 0.1) "
                         "or a string (an IEC class, e.g. \"2B_NTM\")")
            turbulence = None
        elif not isinstance(turbulence, str):
            turbulence = self.check_real(f"{path}.turbulence", turbulence, "", low=0.0)
        if None in (speed, heading, misalign, status, turbulence):
            return None
        return Wind(speed, math.radians(heading), turbulence, status, math.radians(misalign))

    def _case_lines(self, ct: dict, path: str, layout: Layout | None, analysis: Analysis | None):
        """(removed_lines, broken_line, break_time_s) of a case, or None (reported)."""
        n = len(layout.lines) if layout is not None else None
        ok = True

        def line_number(key, value):
            nonlocal ok
            if isinstance(value, bool) or not isinstance(value, int):
                self.problem(f"{key} = {_shown(value)}: must be a line number (a whole number)")
                ok = False
                return None
            if n is not None and not 1 <= value <= n:
                self.problem(f"{key} = {value!r}: must be a line number in [1, {n}] (the lines of the layout)")
                ok = False
                return None
            return value

        removed: tuple[int, ...] = ()
        if "remove_lines" in ct:
            value = ct["remove_lines"]
            if not isinstance(value, list):
                self.problem(f"{path}.remove_lines = {_shown(value)}: must be a list of line numbers, e.g. [1]")
                return None
            items = [line_number(f"{path}.remove_lines[{i + 1}]", v) for i, v in enumerate(value)]
            if not ok:
                return None
            if len(set(items)) != len(items):
                self.problem(f"{path}.remove_lines = {value!r}: names a line twice")
                return None
            if n is not None and len(items) >= n:
                self.problem(f"{path}.remove_lines = {value!r}: must leave at least one of the {n} lines")
                return None
            removed = tuple(sorted(items))
        broken = break_time = None
        if ("break_line" in ct) != ("break_time_s" in ct):
            given, other = ("break_line", "break_time_s") if "break_line" in ct else ("break_time_s", "break_line")
            self.problem(f"{path}.{other}: missing ({path}.{given} is given: a break needs the line and the time)")
            return None
        if "break_line" in ct:
            broken = line_number(f"{path}.break_line", ct["break_line"])
            end = analysis.end_time_s if analysis is not None else None
            break_time = self.real(ct, "break_time_s", path, "s", low=0.0, low_inclusive=False,
                                   high=end)
            if broken is None or break_time is None:
                return None
            if broken in removed:
                self.problem(f"{path}.break_line = {broken}: is one of {path}.remove_lines")
                return None
        return removed, broken, break_time

# ------------------------------------------------------------------------------ FMU parameters
def waves_fmu_parameters(system: System, case: str | Case) -> dict[str, Any]:
    """Waves.fmu parameters (names of ``fmus/waves/interface.py`` ``waves_table()``) for a case.

    Uniform current (``current_levels = 0``); headings in rad; ``ramp_duration`` = analysis.ramp_s; a case
    of sea systems adds ``sea_systems`` and their ``sea_*[i]`` (``Hs`` ... then its summary, unused); for a
    potential-flow hull, the point of the component outputs (``phasor_x``, ``phasor_y``).
    """
    c = system.case(case)
    env = system.environment
    systems = {"sea_systems": len(c.seas)} if c.seas else {}
    for i, s in enumerate(c.seas, 1):
        systems.update(s.waves_parameters(i))
    return {
        "Hs": c.sea.hs_m,
        "Tp": c.sea.tp_s,
        "gamma": c.sea.gamma,
        "seed": system.analysis.seed,
        "n_components": c.sea.n_components,
        "wave_heading": c.sea.heading_rad,
        "depth": env.depth_m,
        "rho": env.rho_kg_m3,
        "g": env.g_m_s2,
        "ramp_duration": system.analysis.ramp_s,
        "current_speed": c.current.speed_m_s,
        "current_heading": c.current.heading_rad,
        "current_levels": 0,
        **systems,
        # a potential-flow hull takes the components at its coefficients' reference point
        **({"phasor_x": float(system.hull.coefficients.reference_point_m[0]),
            "phasor_y": float(system.hull.coefficients.reference_point_m[1])} if system.hull.kind == "potential" else {}),
    }


def line_fmu_parameters(system: System, case: str | Case, line_number: int, mode: str,
                        use_water_inputs: bool = False) -> dict[str, Any]:
    """MooringLine.fmu parameters (names of ``fmus/mooring_line/interface.py``
    ``mooring_line_table()``) of line ``line_number`` (1..n) in ``mode`` ('quasi_static' or
    'dynamic') for a case, with the start values of the fairlead inputs ``fairlead_x/y/z`` (the
    fairlead at rest, design draft). ``use_water_inputs`` is the master's choice (see the FMU).

    A line of one type gives the scalar line parameters (``length``, ``EA``, ...) and an empty
    ``composition``; a line of several segments, with joint loads, a tangential added mass or a
    drag diameter of its own gives its ``composition`` (JSON, :func:`composition_to_json`), and
    the scalar ones then describe its fairlead segment (the FMU does not use them).
    ``break_time``: the case's break time for its broken line, else -1 (never).
    """
    from moorcosim.fmus.mooring_line.composition import composition_to_json

    if mode not in MODES:
        raise ValueError(f"mode = {mode!r} is out of range: must be one of {', '.join(repr(m) for m in MODES)}")
    c = system.case(case)
    line = system.line(line_number)
    composition = line.composition
    lt = composition.segments[-1].line_type
    plain = (line.line_type is not None and lt.ca_tangential == 0.0 and lt.drag_diameter_m is None)
    env = system.environment
    seabed = system.layout.seabed
    return {
        "mode": mode,
        "composition": "" if plain else composition_to_json(composition),
        "length": lt.length_m,
        "mass_per_length": lt.mass_per_length_kg_m,
        "EA": lt.ea_N,
        "diameter": lt.diameter_m,
        "bending_stiffness": lt.bending_stiffness_N_m2,
        "cd_normal": lt.cd_normal,
        "cd_tangential": lt.cd_tangential,
        "ca_normal": lt.ca_normal,
        "anchor_x": line.anchor_m[0],
        "anchor_y": line.anchor_m[1],
        "anchor_z": line.anchor_m[2],
        "depth": env.depth_m,
        "rho": env.rho_kg_m3,
        "g": env.g_m_s2,
        "seabed_stiffness": seabed.stiffness_N_m2,
        "seabed_damping": seabed.damping_N_s_m2,
        "seabed_friction": seabed.friction,
        "n_elements": composition.n_elements,
        "current_speed": c.current.speed_m_s,
        "current_heading": c.current.heading_rad,
        "line_dt": system.analysis.line_step_s,
        "use_water_inputs": bool(use_water_inputs),
        "break_time": c.break_time_s if c.broken_line == line_number else -1.0,
        "fairlead_x": line.fairlead_m[0],
        "fairlead_y": line.fairlead_m[1],
        "fairlead_z": line.fairlead_m[2],
    }
