"""The three analyses of the spec (quasi-static, de-coupled dynamic, coupled dynamic) on one master.

``run_analysis(system, case, analysis, duration_s, fmu_dir)`` builds the FMUs, the connections (as
data, below) and the group order of :class:`~moorcosim.orchestrator.cosim.master.Master`, starts every model from the static
equilibrium of :func:`~moorcosim.orchestrator.analyses.equilibrium.solve_equilibrium` and records :class:`Results` at every macro
step h = analysis.macro_step_s, t_k = k h, 0 <= t_k <= duration_s.

Strategies (the same pieces, wired differently):

* ``quasi_static``: Hull + 4 MooringLine (``mode = 'quasi_static'``) + Waves (+ Wind);
* ``coupled``: Hull + 4 MooringLine (``'dynamic'``, ``use_water_inputs``) + Waves (+ Wind);
* ``decoupled``: Playback of the fairlead positions of a quasi-static run (``motion``, run first when
  not given) + 4 dynamic MooringLine + Waves; nothing goes back to a hull.

Wind (docs/wind.md, docs/hull-members.md, Wind): when the hull has windage areas or a rotor (n_w wind
points) and the case a wind (:attr:`~moorcosim.orchestrator.system.file.Case.wind_state`), an instance
``wind`` of Wind.fmu (:func:`~moorcosim.orchestrator.system.environment.wind_fmu_parameters`) is
stepped with the waves. A hull with windage in a case without wind has no Wind instance: its wind
inputs stay 0, still air (the relative-velocity drag of its windage still damps its motion). A case
with a wind on a hull without windage is refused (the wind would load nothing): ValueError naming
``hull.wind_areas``.

:func:`plan_analysis` gives an analysis as data (the FMU instances with their parameters, the
connections and the group order); :func:`run_analysis` runs a plan in :class:`~moorcosim.orchestrator.cosim.master.Master`
with FMPy, and ``moorcosim export`` writes the same plan for other hosts.

Call order per macro step t_k -> t_{k+1} (groups, Gauss-Seidel): [hull or motion], [line1..line4],
[waves] (with wind: [waves, wind]).

* hull <- lines: ``line{j}.fairlead_f{x,y,z} -> hull.fairlead{j}_f{x,y,z}`` (value: the forces at t_k);
  hull <- waves, point for point i = 1..P (P hull water points, 41 for the reference spar):
  ``velocity_{x,y,z}[i] -> water_v{x,y,z}[i]``, ``acceleration_* -> water_a*``, and where the hull
  uses them (:func:`moorcosim.fmus.hull.interface.water_points_used`) ``dynamic_pressure[i] ->
  water_pressure[i]`` (the faces and tapers: for the spar its keel, i = 1), ``elevation[i] ->
  water_elevation[i]``, ``elevation_rate[i] -> water_elevation_rate[i]`` (each member's top strip: for
  the spar i = P) (the water at t_k at the hull's points of t_k).
  With ``analysis.coupling = "interface_jacobian"`` (docs/coupling.md) also
  ``line{j}.fairlead_k{r}{c} -> hull.fairlead{j}_k{r}{c}`` (value: each line's stiffness at x_k), so
  the hull's stages take F_k + K_k (x - x_k) instead of the held F_k.
* lines <- hull (or motion): dynamic lines ``fairlead{j}_{x,y,z} -> fairlead_{x,y,z}`` *previous*
  (x_k) and *secant* into ``fairlead_v{x,y,z}`` ((x_{k+1} - x_k) / h), so each line moves on the chord
  from x_k to x_{k+1} over the step; a quasi-static line is direct feedthrough, so it takes the
  *value* x_{k+1} and its force is the catenary's at t_{k+1}, what the hull needs next (with
  *previous* it would lag one step). Lines <- waves: ``velocity_*[m] -> water_v*[i]``,
  ``acceleration_*[m] -> water_a*[i]`` with m = P + (j - 1) K + i for the K = 4 water nodes of
  line j (P = 0 without a hull).
* waves <- hull: ``water_point_{x,y,z}[i] -> query_{x,y,z}[i]``; waves <- lines:
  ``line{j}.water_node_{x,y,z}[i] -> query_{x,y,z}[m]`` (value: the new positions, then the waves
  step to t_{k+1}). One Waves.fmu serves hull and lines (its ``active_points`` = P + 4 K: the
  points beyond are not evaluated).
* wind <-> hull, i = 1..n_w: ``hull.wind_point_{x,y,z}[i] -> wind.query_{x,y,z}[i]`` and
  ``wind.velocity_{x,y,z}[i] -> hull.wind_velocity_{x,y,z}[i]``: as the waves, Wind.fmu is direct
  feedthrough and stepped last, so the hull steps from t_k on the wind of t_k at its wind points of
  t_k (held over the step) and the wind is then read at the hull's new points.

Start: hull ``initial_*`` = equilibrium offsets (rates 0); lines' fairlead start values = the
equilibrium fairleads (dynamic lines start in their static shape there, with their own current).

Recorded at every t_k (:class:`Results`): the hull's six DOF (:data:`MOTION_NAMES`: surge, sway,
heave in m, roll, pitch, yaw in rad) and fairlead{j}_{x,y,z} (m), and each line's
:data:`LINE_OUTPUTS` (N): fairlead_tension, anchor_tension, anchor_fz (the anchor uplift, + up) and
min_tension; a hull with windage also its :data:`WIND_OUTPUTS` (``wind_force_*`` N, ``wind_moment_*``
N m); a de-coupled run takes the hull's from the imposed run. The libcosim and ecos hosts
record the same (:func:`~moorcosim.orchestrator.engines.libcosim.recorded_variables`), the wind loads included.
"""
from __future__ import annotations

import csv
import functools
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from moorcosim.fmus.hull.interface import COMPONENT_INPUTS, MOTIONS, water_points_used
from moorcosim.fmus.mooring_line.interface import SEGMENT_FAMILIES
from moorcosim.orchestrator.analyses.energy import PowerBondResidual
from moorcosim.orchestrator.analyses.equilibrium import Equilibrium, hull_fmu_parameters, solve_equilibrium
from moorcosim.orchestrator.cosim.hosts import FmpyHost, FmuStepError
from moorcosim.orchestrator.cosim.master import Connection, Master, Playback
from moorcosim.orchestrator.system.environment import wind_fmu_parameters
from moorcosim.orchestrator.system.file import Case, System, line_fmu_parameters, waves_fmu_parameters

__all__ = ["ANALYSES", "LINE_ARRAYS", "LINE_OUTPUTS", "MOTION_NAMES", "WIND_OUTPUTS", "AnalysisPlan", "Instance",
           "Results", "Strategy", "WIND_KEYWORDS", "connections", "plan_analysis", "record_results", "run_analysis", "run_plan",
           "sample_keywords", "sink_takes_keywords"]

AXES = "xyz"
#: Waves.fmu output -> Hull.fmu water input stem, point for point
WAVES_TO_HULL = (("velocity_x", "water_vx"), ("velocity_y", "water_vy"), ("velocity_z", "water_vz"),
                 ("acceleration_x", "water_ax"), ("acceleration_y", "water_ay"), ("acceleration_z", "water_az"),
                 ("dynamic_pressure", "water_pressure"), ("elevation", "water_elevation"),
                 ("elevation_rate", "water_elevation_rate"))
#: Waves.fmu output -> MooringLine.fmu water input stem
WAVES_TO_LINE = WAVES_TO_HULL[:6]
#: the hull's six DOF, Hull.fmu output names, in the order of Results.motions (m, m, m, rad, rad, rad)
MOTION_NAMES = tuple(name for name, _, _ in MOTIONS)
#: the MooringLine.fmu outputs recorded per line, in the order of :data:`LINE_ARRAYS`
LINE_OUTPUTS = ("fairlead_tension", "anchor_tension", "anchor_fz", "min_tension")
#: the Results arrays (n, n_lines) of :data:`LINE_OUTPUTS`, N (anchor_fz is the uplift, + up)
LINE_ARRAYS = ("fairlead_tension_N", "anchor_tension_N", "anchor_uplift_N", "min_tension_N")
#: MooringLine.fmu's per-segment outputs (``segment_max_tension[i]`` N, ``segment_clearance[i]`` m,
#: ``segment_anchor_end_tension[i]`` N, ``segment_fairlead_end_tension[i]`` N) and their Results arrays
#: (n, n_lines, segments): each segment's largest tension, least height above the seabed, and the tension
#: at its anchor-side and at its fairlead-side end
SEGMENT_OUTPUTS = SEGMENT_FAMILIES
SEGMENT_ARRAYS = ("segment_max_tension_N", "segment_clearance_m", "segment_anchor_end_tension_N",
                  "segment_fairlead_end_tension_N")
#: the Hull.fmu outputs of a hull with windage recorded in Results.wind_force_N, .wind_moment_Nm (N, N m)
WIND_OUTPUTS = tuple(f"wind_{kind}_{a}" for kind in ("force", "moment") for a in AXES)
#: how a line's fairlead inputs are fed from the hull's fairlead outputs, by line mode:
#: (suffix of the hull output / line input: "" position, "v" velocity from the secant, mode)
FAIRLEAD_FEED = {"quasi_static": (("", "value"),), "dynamic": (("", "previous"), ("v", "secant"))}


@dataclass(frozen=True)
class Strategy:
    """An analysis: whether the hull is integrated (else a Playback drives the lines) and the line mode."""

    hull: bool
    line_mode: str


ANALYSES = {"quasi_static": Strategy(True, "quasi_static"), "decoupled": Strategy(False, "dynamic"),
            "coupled": Strategy(True, "dynamic")}


@dataclass(frozen=True)
class Results:
    """One run, at t_k = k h (earth frame, SI).

    * time_s (n,);
    * ``motions`` (n, 6): the hull's six DOF of :data:`MOTION_NAMES`, surge, sway, heave (m: CG
      offsets from the rest position) and roll, pitch, yaw (rad: z-y'-x'' Euler angles), the
      Hull.fmu outputs of those names; ``surge_m``, ``heave_m``, ``pitch_rad`` (n,) are its columns
      0, 2, 4 (views) and ``sway_m``, ``roll_rad``, ``yaw_rad`` properties of columns 1, 3, 5;
    * per line j (column j - 1, shape (n, n_lines)), the MooringLine.fmu outputs: fairlead_tension_N
      (``fairlead_tension``), anchor_tension_N (``anchor_tension``: magnitude of the line's force on
      its anchor), anchor_uplift_N (``anchor_fz``: that force's vertical component, + up, the pull
      that lifts the anchor; 0 while the line lies on the seabed at the anchor), min_tension_N
      (``min_tension``: the least tension along the line, <= 0 when slack); a line the case removed
      (``removed_lines``, its numbers) has all four columns 0;
    * fairlead_m (n, n_lines, 3): fairlead positions (the hull's outputs, removed lines' too);
    * ``wind_force_N`` (n, 3), ``wind_moment_Nm`` (n, 3): the wind's force on the hull's windage areas
      and rotor, x, y, z earth frame, and its moment about the CG (Hull.fmu's ``wind_force_*``,
      ``wind_moment_*``: the held wind on the pose at t_k; sample 0 is 0 in the built-in master, whose
      hull leaves its initialization before the wind's first values reach it, and the load of the
      wind's start values in libcosim and ecos, which pass them during initialization), with which a report splits a mean offset into wind, current and waves;
      None when the hull has no windage or the host did not record them.

    In a de-coupled run the hull quantities (motions, fairlead_m, the wind loads) are the imposed
    (quasi-static) run's. Made the old way, with surge_m, heave_m, pitch_rad and no ``motions`` (or without the
    line arrays), what was not given is NaN: not recorded.
    """

    analysis: str
    case: str
    equilibrium: Equilibrium
    time_s: np.ndarray
    surge_m: np.ndarray
    heave_m: np.ndarray
    pitch_rad: np.ndarray
    fairlead_tension_N: np.ndarray
    fairlead_m: np.ndarray
    #: False when the run stopped part-way (Ctrl-C or a failed FMU step): the arrays end at stopped_at_s
    completed: bool = True
    stopped_at_s: float | None = None
    #: why it stopped ("KeyboardInterrupt" or the FmuStepError's message); None when completed
    stop_reason: str | None = None
    #: wall-clock time in s of the time loop ("total") and of each simulator in it (Master.wall_s)
    wall_s: dict = field(default_factory=dict)
    #: wall-clock time in s before the time loop: "setup" (the plan: equilibrium, parameters), "load"
    #: (instantiate and initialise every FMU, with any kernel compile the machine's cache lacks) and
    #: "initialize" (the master's initial exchange)
    startup_s: dict = field(default_factory=dict)
    #: (n, 6) surge, sway, heave (m), roll, pitch, yaw (rad); None: built from surge/heave/pitch, NaN elsewhere
    motions: np.ndarray | None = None
    #: (n, n_lines) N: anchor tension, anchor uplift (+ up), least tension along the line; None: NaN
    anchor_tension_N: np.ndarray | None = None
    anchor_uplift_N: np.ndarray | None = None
    min_tension_N: np.ndarray | None = None
    #: numbers of the layout's lines the case removed (their columns are 0)
    removed_lines: tuple = ()
    #: (n, n_lines, segments): each segment's largest tension (N) and least height above the seabed (m),
    #: anchor first (MooringLine.fmu's segment outputs), NaN beyond a line's segments; None: not recorded
    segment_max_tension_N: np.ndarray | None = None
    segment_clearance_m: np.ndarray | None = None
    #: (n, n_lines, segments) N: the tension at each segment's anchor-side end and at its fairlead-side
    #: end (``segment_anchor_end_tension[i]``, ``segment_fairlead_end_tension[i]``; segment 1's anchor-side
    #: end is at the anchor, the last segment's fairlead-side end at the fairlead), as the two above
    segment_anchor_end_tension_N: np.ndarray | None = None
    segment_fairlead_end_tension_N: np.ndarray | None = None
    #: (n, 3) N and N m: the wind's force on the hull and its moment about the CG; None: no windage
    wind_force_N: np.ndarray | None = None
    wind_moment_Nm: np.ndarray | None = None
    #: the fairlead power-bond residual of the run (:meth:`.energy.PowerBondResidual.summary`: scheme,
    #: residual_J, line_work_J, exchanged_J, steps, creates_energy); None: not computed (no hull, or
    #: another engine than the built-in master)
    coupling_energy: dict | None = None

    def __post_init__(self):
        n = len(self.time_s)
        if self.motions is None:
            motions = np.full((n, 6), np.nan)
            for i, name in ((0, "surge_m"), (2, "heave_m"), (4, "pitch_rad")):
                motions[:, i] = getattr(self, name)
            object.__setattr__(self, "motions", motions)
        else:
            motions = np.asarray(self.motions, dtype=float)
            if motions.shape != (n, 6):
                raise ValueError(f"motions has shape {motions.shape}: must be (n, 6) = ({n}, 6), surge..yaw")
            for i, name in ((0, "surge_m"), (2, "heave_m"), (4, "pitch_rad")):
                if not np.array_equal(np.asarray(getattr(self, name), dtype=float), motions[:, i], equal_nan=True):
                    raise ValueError(f"{name} is not column {i} of motions ({MOTION_NAMES[i]}): give both alike")
            object.__setattr__(self, "motions", motions)
        for name in LINE_ARRAYS[1:]:
            value = getattr(self, name)
            if value is None:
                object.__setattr__(self, name, np.full(np.shape(self.fairlead_tension_N), np.nan))
            elif np.shape(value) != np.shape(self.fairlead_tension_N):
                raise ValueError(f"{name} has shape {np.shape(value)}: must be fairlead_tension_N's "
                                 f"{np.shape(self.fairlead_tension_N)} (n, n_lines)")
        object.__setattr__(self, "removed_lines", tuple(int(j) for j in self.removed_lines))
        for name in ("wind_force_N", "wind_moment_Nm"):
            value = getattr(self, name)
            if value is not None and np.shape(value) != (n, 3):
                raise ValueError(f"{name} has shape {np.shape(value)}: must be (n, 3) = ({n}, 3), x, y, z")

    @property
    def sway_m(self) -> np.ndarray:
        """Sway, m: y of the CG from its rest position (column 1 of motions)."""
        return self.motions[:, 1]

    @property
    def roll_rad(self) -> np.ndarray:
        """Roll, rad: Euler angle phi about x'' (column 3 of motions)."""
        return self.motions[:, 3]

    @property
    def yaw_rad(self) -> np.ndarray:
        """Yaw, rad: Euler angle psi about z (column 5 of motions)."""
        return self.motions[:, 5]


def _indexed(model_description, stem: str) -> int:
    """How many ``stem[i]`` variables an FMU has (i = 1..n)."""
    return sum(1 for v in model_description.modelVariables if v.name.startswith(stem + "["))


def _indexed_plain(model_description, prefix: str, suffix: str) -> int:
    """How many ``{prefix}{j}{suffix}`` variables an FMU has (j = 1..n), e.g. fairlead{j}_x0."""
    names = {v.name for v in model_description.modelVariables}
    n = 0
    while f"{prefix}{n + 1}{suffix}" in names:
        n += 1
    return n


def connections(lines, strategy: Strategy, hull, line_nodes: int, components: int = 0,
                wind_points: int = 0, coupling: str = "explicit") -> list[Connection]:
    """The connections of an analysis (module docstring); the motion source is "hull" or "motion".

    ``lines``: the line count n (lines 1..n), or the numbers of the lines in the run (a damaged
    condition leaves some out: their hull fairleads stay unconnected and carry no force); ``hull``:
    the :class:`moorcosim.fmus.hull.members.MembersHull` of Hull.fmu (its water points), or None
    without a hull; ``components``: a potential-flow hull's wave components (``component_*[i]``,
    waves -> hull, i = 1..components); ``wind_points``: the hull's wind points connected to the instance
    ``wind`` (Wind.fmu), i = 1..wind_points, 0 without a Wind instance; ``coupling``
    ``"interface_jacobian"``: each line's fairlead stiffness ``fairlead_k{r}{c}`` feeds the hull's
    ``fairlead{j}_k{r}{c}`` too (docs/coupling.md)."""
    source = "hull" if strategy.hull else "motion"
    hull_points = hull.n_points if strategy.hull else 0
    out = []
    numbers = range(1, lines + 1) if isinstance(lines, int) else lines
    for j in numbers:
        line = f"line{j}"
        for suffix, mode in FAIRLEAD_FEED[strategy.line_mode]:
            out += [Connection(source, f"fairlead{j}_{a}", line, f"fairlead_{suffix}{a}", mode) for a in AXES]
        if strategy.hull:
            out += [Connection(line, f"fairlead_f{a}", "hull", f"fairlead{j}_f{a}") for a in AXES]
            if coupling == "interface_jacobian":
                out += [Connection(line, f"fairlead_k{r}{c}", "hull", f"fairlead{j}_k{r}{c}") for r in AXES for c in AXES]
        if strategy.line_mode == "dynamic":
            for i in range(1, line_nodes + 1):
                m = hull_points + (j - 1) * line_nodes + i
                out += [Connection(line, f"water_node_{a}[{i}]", "waves", f"query_{a}[{m}]") for a in AXES]
                out += [Connection("waves", f"{w}[{m}]", line, f"{t}[{i}]") for w, t in WAVES_TO_LINE]
    if strategy.hull:
        for i in range(1, hull_points + 1):
            out += [Connection("hull", f"water_point_{a}[{i}]", "waves", f"query_{a}[{i}]") for a in AXES]
        for w, t in WAVES_TO_HULL:  # only the inputs the hull uses (the pressure at the faces, the surface at the tops)
            out += [Connection("waves", f"{w}[{i}]", "hull", f"{t}[{i}]") for i in water_points_used(t, hull)]
        for stem, _, _ in COMPONENT_INPUTS if components else ():
            out += [Connection("waves", f"{stem}[{i}]", "hull", f"{stem}[{i}]") for i in range(1, components + 1)]
        for i in range(1, wind_points + 1):
            out += [Connection("hull", f"wind_point_{a}[{i}]", "wind", f"query_{a}[{i}]") for a in AXES]
            out += [Connection("wind", f"velocity_{a}[{i}]", "hull", f"wind_velocity_{a}[{i}]") for a in AXES]
    return out


@dataclass(frozen=True)
class Instance:
    """One FMU instance of a plan: its name, the FMU file name in the FMU folder and its
    parameters and start values (FMI variable name -> value)."""

    name: str
    fmu: str
    parameters: dict


@dataclass(frozen=True)
class AnalysisPlan:
    """An analysis as data: FMU ``instances`` (the motion Playback of a de-coupled run is not one:
    ``motion`` holds the record), ``connections`` between them (:class:`~moorcosim.orchestrator.cosim.master.Connection`),
    ``groups`` (the master's stepping order), the macro step h in s and the number of steps, the
    equilibrium the run starts from, and the numbers of the layout's lines the case removed."""

    analysis: str
    case: str
    strategy: Strategy
    equilibrium: Equilibrium
    instances: tuple
    connections: tuple
    groups: tuple
    macro_step_s: float
    steps: int
    motion: Results | None = None
    removed_lines: tuple = ()

    @property
    def hull_wind_points(self) -> int:
        """The wind points of the hull instance's windage (its ``wind_area{i}_area`` parameters and a
        ``rotor_area``), 0 without a hull or windage: whether its wind loads are recorded."""
        hull = next((i for i in self.instances if i.name == "hull"), None)
        if hull is None:
            return 0
        p = hull.parameters
        areas = 0
        while f"wind_area{areas + 1}_area" in p:
            areas += 1
        return areas + ("rotor_area" in p)

    @property
    def line_names(self) -> list[str]:
        """The line instances, ``line{j}``, in line order (the removed lines have none)."""
        return [i.name for i in self.instances if i.name.startswith("line")]

    @property
    def n_lines(self) -> int:
        """The layout's line count (the hull's fairleads), removed lines included."""
        return len(self.line_names) + len(self.removed_lines)


def plan_analysis(system: System, case: str | Case, analysis: str, duration_s: float, fmu_dir, *,
                  motion: Results | None = None, line_mode: str | None = None) -> AnalysisPlan:
    """The instances, connections and group order of ``analysis`` (``quasi_static``, ``decoupled``,
    ``coupled``) of ``case`` for ``duration_s`` (s), for the FMUs in ``fmu_dir`` (their model
    descriptions give the numbers of hull water points and line water nodes). ``motion`` and
    ``line_mode``: as for :func:`run_analysis` (a de-coupled plan needs ``motion``).

    With a hull: a Wind instance when the hull has windage and the case a wind, none (still air) when
    the case has none; a case with a wind on a hull without windage is a ValueError naming
    ``hull.wind_areas`` (module docstring)."""
    from fmpy import read_model_description

    if analysis not in ANALYSES:
        raise ValueError(f"analysis = {analysis!r} is out of range: must be one of {', '.join(ANALYSES)}")
    c = system.case(case)
    strategy = ANALYSES[analysis]
    if line_mode is not None:
        strategy = Strategy(strategy.hull, line_mode)
    h = system.analysis.macro_step_s
    steps = int(round(duration_s / h))
    if steps < 1:
        raise ValueError(f"duration_s = {duration_s:g} s is out of range: must be >= the macro step {h:g} s")
    dynamic = strategy.line_mode == "dynamic"
    if strategy.hull and c.wind_state is not None and not system.members_hull().n_wind_points:
        raise ValueError(f"case {c.name!r} of {system.source} has a wind (environment.wind / cases.{c.name}.wind) "
                         "but the hull has no windage for it to load: give the hull [[hull.wind_areas]] (or a "
                         "[hull.rotor]), or remove the case's wind")
    if not strategy.hull:
        if motion is None:
            raise ValueError("a de-coupled plan needs the motion record of a quasi-static run")
        if abs(motion.time_s[1] - motion.time_s[0] - h) > 1e-9 * h or len(motion.time_s) < steps + 1:
            raise ValueError(f"the motion record must have the macro step {h:g} s and {steps + 1} samples")
        equilibrium = motion.equilibrium  # the de-coupled lines start where the imposed motion starts
    else:  # dynamic lines start at rest in their own static shape, drag of the current included
        equilibrium = solve_equilibrium(system, c, line_model="finite_elements" if dynamic else "catenary")
    fmu_dir = Path(fmu_dir)
    hull = system.members_hull() if strategy.hull else None
    hull_md = read_model_description(str(fmu_dir / "Hull.fmu")) if strategy.hull else None
    hull_points = _indexed(hull_md, "water_point_x") if strategy.hull else 0
    rebuild = f"rebuild it with `moorcosim build-fmus --system {system.source}`"
    if strategy.hull and hull_points != hull.n_points:
        raise ValueError(f"Hull.fmu in {fmu_dir} has {hull_points} water points; the hull of {system.source} has "
                         f"{hull.n_points}: {rebuild}")
    wind = _wind_instance(system, c, hull, hull_md, fmu_dir, rebuild) if strategy.hull else None
    line_nodes = _indexed(read_model_description(str(fmu_dir / "MooringLine.fmu")), "water_node_x") if dynamic else 0
    n_lines = len(system.layout.lines)
    active = c.active_lines(system)
    if strategy.hull:
        hull_lines = _indexed_plain(hull_md, "fairlead", "_x0")
        if hull_lines != n_lines:
            raise ValueError(f"Hull.fmu in {fmu_dir} has {hull_lines} fairleads; {system.source} has {n_lines} lines: "
                             f"rebuild it with `moorcosim build-fmus --hull-lines {n_lines}`")
    if strategy.hull and system.analysis.coupling == "interface_jacobian":
        line_md = read_model_description(str(fmu_dir / "MooringLine.fmu"))
        for fmu, md, name in (("Hull.fmu", hull_md, "fairlead1_kxx"), ("MooringLine.fmu", line_md, "fairlead_kxx")):
            if name not in {v.name for v in md.modelVariables}:
                raise ValueError(f"{fmu} in {fmu_dir} has no interface-Jacobian variables ({name}), which "
                                 f"analysis.coupling = 'interface_jacobian' of {system.source} needs: rebuild the FMUs "
                                 f"with `moorcosim build-fmus --system {system.source}`")
    query_points = _indexed(read_model_description(str(fmu_dir / "Waves.fmu")), "query_x")
    needed = hull_points + n_lines * line_nodes
    if needed > query_points:
        raise ValueError(f"Waves.fmu in {fmu_dir} has {query_points} query points; this analysis needs {needed} "
                         f"(hull {hull_points} + {n_lines} lines x {line_nodes}): rebuild it with "
                         f"`moorcosim build-fmus --waves-points {needed}`")
    instances = []
    if strategy.hull:
        instances.append(Instance("hull", "Hull.fmu", hull_fmu_parameters(system, c, equilibrium)))
    for line in active:
        parameters = line_fmu_parameters(system, c, line.number, strategy.line_mode, use_water_inputs=dynamic)
        parameters.update(zip(("fairlead_x", "fairlead_y", "fairlead_z"), equilibrium.fairleads_m[line.number - 1]))
        instances.append(Instance(f"line{line.number}", "MooringLine.fmu", parameters))
    instances.append(Instance("waves", "Waves.fmu", {**waves_fmu_parameters(system, c), "active_points": needed}))
    if wind is not None:
        instances.append(wind)
    lines = [f"line{line.number}" for line in active]
    # the wind is stepped with the waves: both direct feedthrough, read at the hull's new points
    last = ("waves",) + (("wind",) if wind is not None else ())
    groups = (("hull" if strategy.hull else "motion",), tuple(lines), last)
    components = 0
    if strategy.hull and system.hull.kind == "potential":
        components = _indexed(hull_md, "component_omega")
        if components < c.sea.n_components:
            raise ValueError(f"Hull.fmu in {fmu_dir} takes {components} wave components; case {c.name!r} has "
                             f"{c.sea.n_components}: rebuild it with `moorcosim build-fmus --system {system.source}`")
    return AnalysisPlan(analysis, c.name, strategy, equilibrium, tuple(instances),
                        tuple(connections([line.number for line in active], strategy, hull, line_nodes, components,
                                          hull.n_wind_points if wind is not None else 0,
                                          system.analysis.coupling)),
                        groups, h, steps, None if strategy.hull else motion, tuple(c.removed_lines))


def _wind_instance(system: System, case: Case, hull, hull_md, fmu_dir: Path, rebuild: str) -> Instance | None:
    """The ``wind`` instance (Wind.fmu, :func:`wind_fmu_parameters`) of a plan with a hull, or None
    (no wind in the case: still air). ValueError when Hull.fmu's wind points or Wind.fmu's query points
    in ``fmu_dir`` do not fit the system."""
    from fmpy import read_model_description

    n = hull.n_wind_points
    built = _indexed(hull_md, "wind_point_x")
    if built != n:
        raise ValueError(f"Hull.fmu in {fmu_dir} has {built} wind points; the hull of {system.source} has {n} "
                         f"(hull.wind_areas and hull.rotor): {rebuild}")
    rotor = getattr(hull, "rotor", None)
    rows = 0 if rotor is None else int(np.asarray(rotor.speeds_m_s).size)
    built_rows = _indexed(hull_md, "rotor_speed")
    if built_rows != rows:   # a table of another size would be half the old one's rows, silently
        raise ValueError(f"Hull.fmu in {fmu_dir} has a rotor thrust table of {built_rows} rows; the hull of "
                         f"{system.source} has {rows} (hull.rotor.speeds_m_s): {rebuild}")
    parameters = wind_fmu_parameters(system, case)
    if parameters is None:
        return None
    wind_fmu = fmu_dir / "Wind.fmu"
    if not wind_fmu.is_file():
        raise ValueError(f"there is no Wind.fmu in {fmu_dir}, and case {case.name!r} has a wind on the hull's {n} "
                         f"wind point(s): build it with `moorcosim build-fmus --system {system.source}`")
    queries = _indexed(read_model_description(str(wind_fmu)), "query_x")
    if queries < n:
        raise ValueError(f"Wind.fmu in {fmu_dir} has {queries} query points; the hull of {system.source} has {n} "
                         f"wind points: {rebuild}")
    return Instance("wind", "Wind.fmu", parameters)


def run_analysis(system: System, case: str | Case, analysis: str, duration_s: float, fmu_dir, out=None, *,
                 motion: Results | None = None, line_mode: str | None = None, progress=None, sink=None) -> Results:
    """Run ``analysis`` (``quasi_static``, ``decoupled``, ``coupled``) of ``case`` for ``duration_s`` (s)
    with the FMUs in ``fmu_dir`` in FMPy; macro step, line step and elements from ``system.analysis``.

    ``motion``: for ``decoupled``, the quasi-static run whose fairlead positions are imposed (run
    here when None; its macro step must be the system's, and it must last at least duration_s).
    ``line_mode``: replaces the strategy's line mode (``coupled`` with ``'quasi_static'`` lines is
    the quasi-static analysis). ``out``: a folder to write ``<analysis>_<case>.csv`` to.
    ``progress``: called as ``progress(k, n_steps)`` after sample k (0..n_steps) is recorded.
    ``sink``: called as ``sink(k, time_s, surge_m, heave_m, pitch_rad, tension_N (n_lines,),
    fairlead_m (n_lines, 3), *, motions (6,), anchor_tension_N, anchor_uplift_N, min_tension_N
    (n_lines,))`` with each sample as it is recorded (e.g. ResultsStream.append; SI units, as
    :class:`Results`); a sink that takes no such keywords (:func:`sink_takes_keywords`) gets the
    seven positional arguments only.

    Stopping part-way: a KeyboardInterrupt (Ctrl-C, or raised by ``progress``) or an FmuStepError
    after the first sample does not propagate: the FMUs are closed and the samples recorded so far
    are returned with ``completed = False``, ``stopped_at_s`` (time of the last sample) and
    ``stop_reason``. Before the first sample (during initialization) they propagate.
    """
    if analysis in ANALYSES and not ANALYSES[analysis].hull and motion is None:
        motion = run_analysis(system, case, "quasi_static", duration_s, fmu_dir)
    start = time.perf_counter()
    plan = plan_analysis(system, case, analysis, duration_s, fmu_dir, motion=motion, line_mode=line_mode)
    loading = time.perf_counter()
    fmu_dir = Path(fmu_dir)
    sims = {}
    try:
        for instance in plan.instances:
            sims[instance.name] = FmpyHost(fmu_dir / instance.fmu, instance.parameters, instance_name=instance.name)
        loaded = time.perf_counter()
        results = run_plan(plan, sims, progress, sink)
        results = replace(results, startup_s={"setup": loading - start, "load": loaded - loading,
                                              **results.startup_s})
    finally:
        for sim in sims.values():
            sim.close()
    if out is not None:
        write_results(Path(out) / f"{analysis}_{plan.case}.csv", results)
    return results


def run_plan(plan: AnalysisPlan, sims: dict, progress=None, sink=None) -> Results:
    """Run ``plan`` in :class:`~moorcosim.orchestrator.cosim.master.Master` with its instances already made in ``sims`` (name ->
    host, e.g. :class:`~moorcosim.orchestrator.cosim.hosts.FmpyHost`; a de-coupled plan's motion Playback is added here) and
    record the samples (see :func:`run_analysis` for ``progress``, ``sink`` and stopping part-way):
    the hull's :data:`MOTION_NAMES` and fairlead{j}_{x,y,z} (and its :data:`WIND_OUTPUTS` when it has
    windage: :attr:`AnalysisPlan.hull_wind_points`), each line's :data:`LINE_OUTPUTS`."""
    steps, strategy = plan.steps, plan.strategy
    lines = plan.line_names
    n_lines = plan.n_lines  # the hull's fairleads; a removed line's columns stay 0
    columns = [int(name[4:]) - 1 for name in lines]
    if not strategy.hull:
        names = [f"fairlead{j}_{a}" for j in range(1, n_lines + 1) for a in AXES]
        sims["motion"] = Playback(names, ["m"] * len(names),
                                  plan.motion.fairlead_m[:steps + 1].reshape(steps + 1, -1))
    segments = {name: _segment_count(instance, sims[name]) for name, instance in
                ((i.name, i) for i in plan.instances if i.name in lines)}
    recorded = {name: list(LINE_OUTPUTS) + [f"{o}[{i}]" for o in SEGMENT_OUTPUTS for i in range(1, segments[name] + 1)]
                for name in lines}
    # the power bonds at the fairleads (:mod:`.energy`): the lines' force vectors (and stiffnesses), read
    # with the exchange anyway
    jacobian = strategy.hull and any(c.target_variable.endswith("_kxx") for c in plan.connections)
    bond_outputs = [f"fairlead_f{a}" for a in AXES] + ([f"fairlead_k{r}{c}" for r in AXES for c in AXES]
                                                       if jacobian else [])
    bonds = PowerBondResidual(n_lines) if strategy.hull else None
    if bonds is not None:
        for name in lines:
            recorded[name] += bond_outputs
    windage = strategy.hull and plan.hull_wind_points > 0
    if strategy.hull:
        recorded["hull"] = list(MOTION_NAMES) + [f"fairlead{j}_{a}" for j in range(1, n_lines + 1) for a in AXES]
        recorded["hull"] += list(WIND_OUTPUTS) if windage else []
    initializing = time.perf_counter()
    master = Master(sims, plan.connections, plan.macro_step_s, plan.groups, recorded=recorded)
    master.initialize()
    if strategy.hull:
        hull_record = np.zeros((steps + 1, 6 + 3 * n_lines))
    else:  # the imposed run's
        m = plan.motion
        hull_record = np.concatenate([m.motions[:steps + 1], m.fairlead_m[:steps + 1].reshape(steps + 1, -1)], axis=1)
    wind_record = np.zeros((steps + 1, len(WIND_OUTPUTS))) if windage else None
    line_record = np.zeros((steps + 1, len(LINE_OUTPUTS), n_lines))  # [k, output, line]
    most = max(segments.values(), default=0)
    segment_record = np.full((steps + 1, len(SEGMENT_OUTPUTS), n_lines, most), np.nan) if most else None
    n_out = len(LINE_OUTPUTS)
    n_segment_values = {name: len(SEGMENT_OUTPUTS) * segments[name] for name in lines}
    bond_forces, bond_stiffness = np.zeros((n_lines, 3)), np.zeros((n_lines, 3, 3))  # a removed line's stay 0
    full_sink = sink is not None and sink_takes_keywords(sink)
    wind_sink = windage and sink is not None and sink_takes_keywords(sink, WIND_KEYWORDS)
    recorded, stop_reason = 0, None
    loop_start = time.perf_counter()
    startup_s = {"initialize": loop_start - initializing}
    try:
        for k in range(steps + 1):
            if k:
                master.step()
            for name, j in zip(lines, columns):
                values = master.recorded_values(name)
                line_record[k, :, j] = values[:n_out]
                if segments[name]:
                    segment_record[k, :, j, :segments[name]] = \
                        np.reshape(values[n_out:n_out + n_segment_values[name]], (len(SEGMENT_OUTPUTS), -1))
                if bonds is not None:
                    bond_forces[j] = values[-len(bond_outputs):][:3]
                    if jacobian:
                        bond_stiffness[j] = values[-9:].reshape(3, 3)
            if strategy.hull:
                values = master.recorded_values("hull")
                hull_record[k] = values[:hull_record.shape[1]]
                if windage:
                    wind_record[k] = values[hull_record.shape[1]:]
                bonds.add(hull_record[k, 6:], bond_forces, bond_stiffness if jacobian else None)
            recorded = k + 1
            if sink is not None:
                row, values = hull_record[k], line_record[k]
                keywords = sample_keywords(row[:6], values) if full_sink else {}
                if wind_sink:
                    keywords.update(zip(WIND_KEYWORDS, (wind_record[k, :3], wind_record[k, 3:])))
                sink(k, k * plan.macro_step_s, row[0], row[2], row[4], values[0], row[6:].reshape(n_lines, 3), **keywords)
            if progress is not None:
                progress(k, steps)
    except (KeyboardInterrupt, FmuStepError) as error:
        if recorded == 0:
            raise
        stop_reason = type(error).__name__ + (f": {error}" if str(error) else "")
    wall_s = dict(master.wall_s, total=time.perf_counter() - loop_start)
    completed = stop_reason is None
    results = record_results(plan, hull_record[:recorded], line_record[:recorded], completed, stop_reason, wall_s,
                             startup_s, None if segment_record is None else segment_record[:recorded],
                             None if wind_record is None else wind_record[:recorded])
    if bonds is not None:
        object.__setattr__(results, "coupling_energy", bonds.summary("interface_jacobian" if jacobian else "explicit"))
    return results


def _segment_count(instance, host) -> int:
    """The segments of a line instance whose values its FMU outputs: the composition's count (1 for
    a line of one type), 0 when the FMU lacks any of the :data:`SEGMENT_OUTPUTS` (built before them)."""
    import json

    variables = getattr(host, "variables", {})
    if any(f"{o}[1]" not in variables for o in SEGMENT_OUTPUTS):
        return 0
    text = instance.parameters.get("composition", "")
    return len(json.loads(text)["segments"]) if text.strip() else 1


#: the keywords of a sample's wind loads, for a sink that takes them (:func:`sink_takes_keywords`)
WIND_KEYWORDS = ("wind_force_N", "wind_moment_Nm")


@functools.lru_cache(maxsize=64)
def sink_takes_keywords(sink, names: tuple | None = None) -> bool:
    """Whether ``sink`` takes the keywords ``names`` (default: those of :func:`sample_keywords`; or
    :data:`WIND_KEYWORDS`) by a ``**`` parameter or every one of them by name, as
    :meth:`~moorcosim.orchestrator.results.store.ResultsStream.append`; a sink written for the seven
    positional arguments only is called with those."""
    import inspect

    try:
        parameters = inspect.signature(sink).parameters.values()
    except (TypeError, ValueError):  # no signature to read: the seven positional arguments
        return False
    if any(p.kind is p.VAR_KEYWORD for p in parameters):
        return True
    named = {p.name for p in parameters if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)}
    return set(names if names is not None else ("motions", *LINE_ARRAYS[1:])) <= named


def sample_keywords(motions, line_values) -> dict:
    """The keywords a ``sink`` gets besides its positional arguments (:func:`run_analysis`):
    ``motions`` (6,) and the (n_lines,) rows of :data:`LINE_ARRAYS` after the first, from
    ``line_values`` (4, n_lines) in the order of :data:`LINE_OUTPUTS`."""
    return {"motions": motions, **dict(zip(LINE_ARRAYS[1:], line_values[1:]))}


def record_results(plan: AnalysisPlan, hull_record, line_record, completed: bool, stop_reason: str | None,
                   wall_s: dict, startup_s: dict | None = None, segment_record=None, wind_record=None) -> Results:
    """:class:`Results` of a plan's record: ``hull_record`` (n, 6 + 3 n_lines), the hull's
    :data:`MOTION_NAMES` then fairlead{j}_{x,y,z}; ``line_record`` (n, 4, n_lines), the
    :data:`LINE_OUTPUTS` of each line (0 for a removed line); ``segment_record`` (n, 4, n_lines,
    segments) the :data:`SEGMENT_OUTPUTS`, or None; ``wind_record`` (n, 6) the hull's
    :data:`WIND_OUTPUTS` (N, N m), or None (no windage; a de-coupled plan takes its motion's); sample k
    at t = k h."""
    hull_record, line_record = np.asarray(hull_record, dtype=float), np.asarray(line_record, dtype=float)
    n, n_lines = len(hull_record), plan.n_lines
    time_s = plan.macro_step_s * np.arange(n)
    motions = hull_record[:, :6].copy()
    arrays = {name: line_record[:, i, :].copy() for i, name in enumerate(LINE_ARRAYS)}
    wind = {}
    if wind_record is not None:
        wind_record = np.asarray(wind_record, dtype=float)
        wind = {"wind_force_N": wind_record[:, :3].copy(), "wind_moment_Nm": wind_record[:, 3:].copy()}
    elif plan.motion is not None and plan.motion.wind_force_N is not None:   # de-coupled: the imposed run's
        wind = {name: getattr(plan.motion, name)[:n].copy() for name in ("wind_force_N", "wind_moment_Nm")}
    return Results(plan.analysis, plan.case, plan.equilibrium, time_s, motions[:, 0], motions[:, 2], motions[:, 4],
                   arrays["fairlead_tension_N"], hull_record[:, 6:].reshape(n, n_lines, 3).copy(),
                   completed, None if completed else float(time_s[-1]), stop_reason, wall_s, dict(startup_s or {}),
                   motions=motions, anchor_tension_N=arrays["anchor_tension_N"],
                   anchor_uplift_N=arrays["anchor_uplift_N"], min_tension_N=arrays["min_tension_N"],
                   removed_lines=tuple(plan.removed_lines), **wind,
                   **({} if segment_record is None else
                      {name: np.asarray(segment_record, dtype=float)[:, i].copy() for i, name in enumerate(SEGMENT_ARRAYS)}))


def write_results(path: Path, results: Results) -> Path:
    """CSV of a run: time_s, surge_m, heave_m, pitch_rad, line{j}_tension_N."""
    path.parent.mkdir(parents=True, exist_ok=True)
    n_lines = results.fairlead_tension_N.shape[1]
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "surge_m", "heave_m", "pitch_rad"] + [f"line{j}_tension_N" for j in range(1, n_lines + 1)])
        for row in zip(results.time_s, results.surge_m, results.heave_m, results.pitch_rad, *results.fairlead_tension_N.T):
            w.writerow([f"{row[0]:.6g}"] + [f"{v:.9e}" for v in row[1:]])
    return path
