"""Variable table of Hull.fmu (public interface: keep the names) and its parameter map.

Hull.fmu is a members hull (:mod:`.members`). Its layout (the members, their stations and strips)
and its mooring lines are fixed when the FMU is built; every number of the hull is a parameter,
whose default is the hull it was built for (``build_fmus(hull=...)``, the slave's ``hull``: a
:meth:`.members.MembersHull.to_dict` as JSON). The default build is the reference spar of
``docs/reference-case.md`` as one member with 39 strips, at rest at its design draft, with the
fairleads of its four lines, so that the FMU runs standalone: with no forces connected and still
water it rises to its free-floating draft and oscillates in heave about it.

Parameters. The body: ``mass``, the CG at rest ``cg_{x,y,z}``, the inertia tensor about the CG
(earth-parallel axes at rest) ``inertia_{xx,yy,zz,xy,xz,yz}``, and the additional linear stiffness
and damping ``added_stiffness[i,j]``, ``added_damping[i,j]`` (i, j = 1..6: surge, sway, heave, roll,
pitch, yaw; F_i = -K_ij q_j - B_ij dq_j/dt), and a steady force ``steady_force_{x,y,z}`` (earth
frame, e.g. a rotor's mean thrust) at the body point ``steady_point_{x,y,z}`` (given at rest). Member m = 1..M: its ends at rest ``member{m}_a_{x,y,z}``
and ``member{m}_b_{x,y,z}``, and per station k = 1..K_m ``member{m}_station[k]`` (distance from A),
``member{m}_diameter[k]``, ``member{m}_ca[k]``, ``member{m}_cd[k]``, ``member{m}_ca_end[k]``,
``member{m}_cd_end[k]``. Then the water (``rho``, ``g``, ``depth``), the stepping (``hull_dt``,
``surface_lead_steps``), the fairleads at rest and the initial motions.

Mooring lines. The number of lines n is fixed when the FMU is built (``n_lines``; default
:data:`DEFAULT_LINES` = 4, the reference case): line j = 1..n has the parameters
``fairlead{j}_{x,y,z}0``, the inputs ``fairlead{j}_f{x,y,z}`` and the outputs ``fairlead{j}_{x,y,z}``,
``fairlead{j}_v{x,y,z}``, each group in the order of j. With 4 lines the reference spar's default
fairleads are the reference case's (azimuths 180, 270, 0, 90 deg); with any other n they are spread
evenly in azimuth from line 1 towards -x, at 180 + 360 (j - 1) / n deg from +x towards +y, on the
hull surface (radius D/2 of the default diameter) at the reference fairlead depth z = -106.62 m
(:func:`default_fairlead`; the same rule gives the reference's four). A master sets the positions
of an actual mooring as parameters.

Water points. The hull outputs N earth-frame points (``water_point_*[i]``): member by member, one at
each station, then its strip centres from A to B, laid over its wetted length for the surface
elevation predicted for the time the waves will be evaluated at them: eta + n h d(eta)/dt from the
latest elevation input and the surface's rate (along the points' paths from the last elevation inputs,
the elevation-rate input in the first steps: docs/coupling.md), the last step h (0 before the first step) and n =
``surface_lead_steps``: 1 when the master steps the waves after the hull with its new points
(moorcosim's Gauss-Seidel master), 2 under a fixed-step Jacobi master (libcosim: the waves take the
points one step later and are evaluated at the end of their own step; the points are then also laid
on the hull moved on by one step of its velocity). A master evaluates Waves.fmu at them and sets its
velocity, acceleration, dynamic pressure, elevation and elevation-rate outputs as the hull's
``water_*[i]`` inputs, point for point (:func:`water_points_used` says which ones the hull reads).
The surface over a member is the elevation at its strip nearest its upper end. (Laid for the
elevation of the step before instead, the top strips' kinematics are taken off their centres by
the change of eta over a step, in phase with d(eta)/dt: a spurious mean force, first order in h,
that pulled the spar 10 m up-wave in the reference sea at h = 0.1 s.) The default build has 41
points: the spar's keel and top stations and its 39 strips, the first 41 query points of the
default Waves.fmu (57: the other 16 serve the lines' water nodes). Unconnected, the water inputs are
0: still water.

Interface Jacobians (docs/coupling.md). Line j's stiffness dF/dx at its fairlead, the inputs
``fairlead{j}_k{r}{c}`` (N/m, last in the table), makes the hull take F_j + K_j (x_j - x_j0) in every
Runge-Kutta stage of a step (x_j0 the fairlead at the step's start) instead of the held F_j; unconnected
(all 0) the forces are held over the step, the explicit coupling.

Wind (docs/hull-members.md, Wind). A hull with windage areas or a rotor (:mod:`.wind_loads`; none in
the default build, whose variables are unchanged) has n_w wind points, fixed when the FMU is built
(the hull's ``wind_areas`` and ``rotor``): area i = 1..n_a the parameters ``wind_area{i}_area``,
``wind_area{i}_cs`` and its centre at rest ``wind_area{i}_{x,y,z}``; a rotor ``rotor_area``, its hub at rest
``rotor_hub_{x,y,z}`` and its thrust-coefficient table ``rotor_speed[k]``, ``rotor_ct[k]``; and
``air_density``. Point i (the areas', then the hub) has the inputs ``wind_velocity_{x,y,z}[i]`` (the
wind there, held over a step) and the outputs ``wind_point_{x,y,z}[i]`` (where it is, for Wind.fmu's
queries: on the hull as it is at the end of the step); the outputs ``wind_force_{x,y,z}`` and
``wind_moment_{x,y,z}`` (about the CG) give the wind load at the end of the step on the held wind.

Radius of gyration in yaw of the reference spar (not published): 14.33 m, that of a uniform solid
cylinder of the hull's radius, R / sqrt(2). The published mass includes the entrapped water and
ballast, which fill the cross-section, and the published pitch radius 62.33 m is what a uniform
solid cylinder of 213 m (the 198 m draft and a 15 m freeboard) has, sqrt(L^2/12 + R^2/4): the
published mass is distributed like a solid, not like a thin shell (a ring would give R = 20.27 m).
Yaw is not excited in the reference case (collinear waves and current, a symmetric spread), so the
value does not affect its results.
"""
from __future__ import annotations

import json
import math
import re

import numpy as np

from ..common import reference_case as ref
from ..common.validation import InputError
from ..common.variables import VariableTable, integer, real
from .members import Member, MembersHull
from .wind_loads import Rotor, WindArea

#: Morison strips of the default build (the reference spar's one member)
DEFAULT_STRIPS = 39
#: mooring lines of the default build (the reference case's four)
DEFAULT_LINES = 4
#: the default's former name, kept for importers
N_LINES = DEFAULT_LINES
#: uniform solid cylinder of the hull's radius (module docstring)
YAW_GYRATION_M = ref.HULL_DIAMETER_M / (2.0 * math.sqrt(2.0))
HULL_DT_S = 0.1

MOTIONS = (("surge", "m", "x"), ("sway", "m", "y"), ("heave", "m", "z"),
           ("roll", "rad", "phi about x''"), ("pitch", "rad", "theta about y'"), ("yaw", "rad", "psi about z"))
RATE_NAMES = ("surge_velocity", "sway_velocity", "heave_velocity", "roll_rate", "pitch_rate", "yaw_rate")
_RATE_UNITS = ("m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s")
#: the station columns of a member: (Member field, FMU stem, unit, description)
STATION_FIELDS = (("stations_m", "station", "m", "distance of station k from end A along the axis"),
                  ("diameters_m", "diameter", "m", "outer diameter at station k"),
                  ("ca", "ca", "1", "transverse added-mass coefficient at station k"),
                  ("cd", "cd", "1", "transverse drag coefficient at station k (on the diameter)"),
                  ("ca_end", "ca_end", "1", "axial end added-mass coefficient at station k (on pi abs(D_out^3 "
                   "- D_in^3) / 12, a hemisphere's volume on the face at station k)"),
                  ("cd_end", "cd_end", "1", "axial end drag coefficient at station k (on the face area)"))
INERTIA_NAMES = ("inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz")
_INERTIA_INDEX = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))

WATER_FAMILIES = (
    ("water_vx", "m/s", "water velocity x (waves plus current), earth frame"),
    ("water_vy", "m/s", "water velocity y (waves plus current), earth frame"),
    ("water_vz", "m/s", "water velocity z, earth frame"),
    ("water_ax", "m/s2", "water acceleration x, earth frame"),
    ("water_ay", "m/s2", "water acceleration y, earth frame"),
    ("water_az", "m/s2", "water acceleration z, earth frame"),
    ("water_pressure", "Pa", "linear dynamic wave pressure"),
    ("water_elevation", "m", "surface elevation above still water at the (x, y) of"),
    ("water_elevation_rate", "m/s", "time derivative of the surface elevation at the (x, y) of"),
)


def _check_count(name: str, value) -> int:
    """``value`` if it is a whole number >= 1 (a build-time size), else ValueError naming ``name``."""
    if not isinstance(value, int) or isinstance(value, bool) or value < 1:
        raise ValueError(f"{name} = {value!r} is out of range: must be a whole number >= 1")
    return value


def default_fairlead(line: int, n_lines: int = DEFAULT_LINES) -> tuple[float, float, float]:
    """Default rest position (x, y, z), m, earth frame, of the fairlead of line 1..n_lines: with
    4 lines the reference case's (:func:`~moorcosim.fmus.common.reference_case.fairlead_at_rest`);
    otherwise at azimuth 180 + 360 (line - 1) / n_lines deg from +x towards +y, on the hull surface
    (radius D/2 of the reference hull) at the reference fairlead depth (module docstring)."""
    _check_count("n_lines", n_lines)
    if not isinstance(line, int) or isinstance(line, bool) or not 1 <= line <= n_lines:
        raise ValueError(f"line = {line!r} is out of range: must be a whole number in [1, {n_lines}]")
    if n_lines == DEFAULT_LINES:
        return ref.fairlead_at_rest(line)
    azimuth = math.radians((180.0 + 360.0 * (line - 1) / n_lines) % 360.0)
    return (ref.FAIRLEAD_RADIUS_M * math.cos(azimuth), ref.FAIRLEAD_RADIUS_M * math.sin(azimuth), ref.FAIRLEAD_Z_M)


def reference_spar(n_lines: int = DEFAULT_LINES):
    """The reference case's spar (:class:`.spar.Spar`) with the default fairleads of ``n_lines`` lines."""
    from .spar import Spar

    return Spar(diameter_m=ref.HULL_DIAMETER_M, draft_m=ref.HULL_DRAFT_M, mass_kg=ref.HULL_MASS_KG,
                cg_z_m=ref.HULL_CG_Z_M, gyration_pitch_m=ref.HULL_PITCH_GYRATION_M, gyration_yaw_m=YAW_GYRATION_M,
                fairleads_m=[default_fairlead(j, n_lines) for j in range(1, _check_count("n_lines", n_lines) + 1)])


def reference_members_hull(n_strips: int = DEFAULT_STRIPS, n_lines: int = DEFAULT_LINES) -> MembersHull:
    """The reference spar as a members hull (one member of ``n_strips`` strips), ``n_lines`` fairleads."""
    return reference_spar(n_lines).as_members(_check_count("n_strips", n_strips))


def build_time_hull(hull: str = "", n_strips: int = DEFAULT_STRIPS, n_lines: int = DEFAULT_LINES) -> MembersHull:
    """The hull of a build of Hull.fmu: ``hull`` a :meth:`.members.MembersHull.to_dict` as JSON, or
    "" for the reference spar with ``n_strips`` strips and ``n_lines`` lines."""
    if not hull:
        return reference_members_hull(n_strips, n_lines)
    return MembersHull.from_dict(json.loads(hull))


def water_points_used(stem: str, hull: MembersHull) -> range | list:
    """The water points i (1-based) at which Hull.fmu of ``hull`` uses its input family ``stem``:
    velocity and acceleration at every point; the dynamic pressure at the stations (the faces) and at
    the strips of tapered members; the elevation and its rate at each member's strip nearest its upper
    end (the surface over it). The other inputs are read but have no effect; a master need not
    connect them."""
    layout = hull.layout
    if stem == "water_pressure":
        used = []
        for m, member in enumerate(hull.members):
            if not member.n_strips:
                continue
            used += [i + 1 for i in layout.station_points(m)]
            if np.ptp(member.diameters_m) > 0.0:
                used += [i + 1 for i in layout.strip_points(m)]
        return sorted(used)
    if stem in ("water_elevation", "water_elevation_rate"):
        return sorted({_surface_point(hull, m) + 1 for m, member in enumerate(hull.members) if member.n_strips})
    return range(1, hull.n_points + 1)


def _surface_point(hull: MembersHull, m: int) -> int:
    """0-based water point whose elevation gives the surface over member m (its strip nearest its upper end)."""
    member, strips = hull.members[m], hull.layout.strip_points(m)
    return strips[-1] if member.axis[2] >= 0.0 else strips[0]


def _point_descriptions(hull: MembersHull) -> list[str]:
    """What each water point is, for its variables' descriptions."""
    out = []
    for m, member in enumerate(hull.members):
        if not member.n_strips:
            continue
        label = f"member {m + 1} ({member.name})"
        out += [f"{label}, station {k + 1}" for k in range(member.n_stations)]
        out += [f"{label}, strip {j + 1} from end A" for j in range(member.n_strips)]
    return out


def _rest_wetted_length(hull: MembersHull) -> float:
    """Wetted length (m) at rest in still water along the first member that crosses z = 0."""
    for member in hull.members:
        za, zb = member.end_a_m[2], member.end_b_m[2]
        if member.n_strips and (za < 0.0) != (zb < 0.0):
            return float(-min(za, zb) / abs(member.axis[2]))
    return 0.0


def hull_parameters(hull: MembersHull) -> dict:
    """The Hull.fmu parameters (name -> value) that describe ``hull``'s numbers (body, members,
    fairleads); the water, the stepping and the initial motions are not among them."""
    p = {"mass": hull.mass_kg}
    for axis, value in zip("xyz", hull.cg_m):
        p[f"cg_{axis}"] = float(value)
    for axis, force, point in zip("xyz", hull.steady_force_N, hull.steady_point_m):
        p[f"steady_force_{axis}"], p[f"steady_point_{axis}"] = float(force), float(point)
    for name, (i, j) in zip(INERTIA_NAMES, _INERTIA_INDEX):
        p[name] = float(hull.inertia_kg_m2[i, j])
    for stem, matrix in (("added_stiffness", hull.added_stiffness), ("added_damping", hull.added_damping)):
        for i in range(6):
            for j in range(6):
                p[f"{stem}[{i + 1},{j + 1}]"] = float(matrix[i, j])
    for m, member in enumerate(hull.members, 1):
        for end, point in (("a", member.end_a_m), ("b", member.end_b_m)):
            for axis, value in zip("xyz", point):
                p[f"member{m}_{end}_{axis}"] = float(value)
        for field, stem, _, _ in STATION_FIELDS:
            for k, value in enumerate(getattr(member, field), 1):
                p[f"member{m}_{stem}[{k}]"] = float(value)
    for j, point in enumerate(hull.fairleads_m, 1):
        for axis, value in zip("xyz", point):
            p[f"fairlead{j}_{axis}0"] = float(value)
    for i, area in enumerate(hull.wind_areas, 1):
        p[f"wind_area{i}_area"], p[f"wind_area{i}_cs"] = area.area_m2, area.shape_coefficient
        for axis, value in zip("xyz", area.centre_m):
            p[f"wind_area{i}_{axis}"] = float(value)
    if hull.rotor is not None:
        p["rotor_area"] = hull.rotor.area_m2
        for axis, value in zip("xyz", hull.rotor.hub_m):
            p[f"rotor_hub_{axis}"] = float(value)
        for k, (speed, ct) in enumerate(zip(hull.rotor.speeds_m_s, hull.rotor.ct), 1):
            p[f"rotor_speed[{k}]"], p[f"rotor_ct[{k}]"] = float(speed), float(ct)
    return p


def _wind_descriptions(hull: MembersHull) -> list[str]:
    """What each wind point is, for its variables' descriptions."""
    out = [f"wind area {i}" + (f" ({a.name})" if a.name else "") for i, a in enumerate(hull.wind_areas, 1)]
    return out + (["the rotor's hub"] if hull.rotor is not None else [])


def _wind_variables(hull: MembersHull, values: dict) -> tuple[list, list, list]:
    """(parameters, inputs, outputs) of a hull's wind points (module docstring); empty without any."""
    from .hull_model import AIR_DENSITY_KG_M3

    if not hull.n_wind_points:
        return [], [], []
    params = [real("air_density", "parameter", "kg/m3", "air density of the wind loads, > 0", AIR_DENSITY_KG_M3)]
    for i, area in enumerate(hull.wind_areas, 1):
        label = _wind_descriptions(hull)[i - 1]
        params += [real(f"wind_area{i}_area", "parameter", "m2", f"{label}: projected area A, > 0",
                        values[f"wind_area{i}_area"]),
                   real(f"wind_area{i}_cs", "parameter", "1", f"{label}: shape coefficient C_s of 1/2 rho_air C_s A "
                        f"|U - v| (U - v), in (0, 5]", values[f"wind_area{i}_cs"])]
        params += [real(f"wind_area{i}_{axis}", "parameter", "m", f"{label}: its centre in the rest position, {axis}, "
                        "earth frame" + (", > 0 (above still water)" if axis == "z" else ""),
                        values[f"wind_area{i}_{axis}"]) for axis in "xyz"]
    if hull.rotor is not None:
        params.append(real("rotor_area", "parameter", "m2", "rotor swept area A_r (pi D^2 / 4), > 0",
                           values["rotor_area"]))
        params += [real(f"rotor_hub_{axis}", "parameter", "m", f"rotor hub in the rest position, {axis}, earth frame"
                        + (", > 0" if axis == "z" else ""), values[f"rotor_hub_{axis}"]) for axis in "xyz"]
        n = hull.rotor.speeds_m_s.size
        params += [real(f"rotor_speed[{k}]", "parameter", "m/s", "thrust table: relative wind speed k at the hub, "
                        ">= 0, increasing", values[f"rotor_speed[{k}]"]) for k in range(1, n + 1)]
        params += [real(f"rotor_ct[{k}]", "parameter", "1", "thrust table: thrust coefficient C_T at speed k "
                        "(T = 1/2 rho_air A_r C_T U^2), >= 0", values[f"rotor_ct[{k}]"]) for k in range(1, n + 1)]
    labels = _wind_descriptions(hull)
    inputs, outputs = [], []
    for axis in "xyz":
        inputs += [real(f"wind_velocity_{axis}[{i}]", "input", "m/s", f"wind velocity {axis}, earth frame, at wind "
                        f"point {i} ({labels[i - 1]}), held over a step", 0.0) for i in range(1, len(labels) + 1)]
    rest = np.reshape([a.centre_m for a in hull.wind_areas] + ([hull.rotor.hub_m] if hull.rotor else []), (-1, 3))
    for c, axis in enumerate("xyz"):
        outputs += [real(f"wind_point_{axis}[{i}]", "output", "m", f"wind point {i} ({labels[i - 1]}), {axis}, earth "
                         "frame: where to evaluate the wind", float(rest[i - 1, c])) for i in range(1, len(labels) + 1)]
    outputs += [real(f"wind_force_{axis}", "output", "N", f"wind force on the hull (areas and rotor), {axis}, earth "
                     "frame", 0.0) for axis in "xyz"]
    outputs += [real(f"wind_moment_{axis}", "output", "N.m", f"moment of the wind force about the CG, {axis}, earth "
                     "frame", 0.0) for axis in "xyz"]
    return params, inputs, outputs


_MATRIX_UNIT = "1"  # the blocks of K and B have different units (N/m, N/rad, N m/m, N m/rad; times s for B)


#: a potential-flow hull's wave inputs: Waves.fmu's component outputs of the same names
COMPONENT_INPUTS = (("component_omega", "rad/s", "angular frequency of wave component i (0: no component)"),
                    ("component_heading", "rad", "direction wave component i travels towards, from +x towards +y"),
                    ("component_re", "m", "real part of wave component i's complex elevation at the reference point "
                     "(e^{+i omega t}), at the time the step starts"),
                    ("component_im", "m", "imaginary part of wave component i's complex elevation at the reference "
                     "point"))


def hull_table(hull: MembersHull | None = None, components: int = 0, displaced_volume_m3: float = 0.0) -> VariableTable:
    """The Hull.fmu interface of ``hull`` (default: the reference spar, :func:`reference_members_hull`),
    its numbers the defaults of the parameters. ``components`` > 0: a potential-flow hull
    (docs/hull-potential.md) whose body is ``hull`` (its members the drag members), with that many
    wave-component inputs (:data:`COMPONENT_INPUTS`) and the parameter ``displaced_volume``
    (default ``displaced_volume_m3``)."""
    hull = reference_members_hull() if hull is None else hull
    if not isinstance(hull, MembersHull):
        raise ValueError(f"hull must be a MembersHull, not {type(hull).__name__}")
    n_points, n_lines = hull.n_points, hull.n_fairleads
    values = hull_parameters(hull)
    params = [real("mass", "parameter", "kg", "mass of the whole hull (structure, ballast, entrapped water, "
                   "topsides), > 0", values["mass"])]
    params += [real(f"cg_{axis}", "parameter", "m", f"{axis} of the CG in the rest position, earth frame",
                    values[f"cg_{axis}"]) for axis in "xyz"]
    params += [real(f"steady_force_{axis}", "parameter", "N", f"steady force on the hull (e.g. a rotor's mean "
                    f"thrust), {axis}, earth frame", values[f"steady_force_{axis}"]) for axis in "xyz"]
    params += [real(f"steady_point_{axis}", "parameter", "m", f"the body point the steady force acts at, in the rest "
                    f"position, {axis}, earth frame", values[f"steady_point_{axis}"]) for axis in "xyz"]
    params += [real(name, "parameter", "kg.m2", f"inertia tensor about the CG, earth-parallel axes at rest, "
                    f"{name[-2:]} (off-diagonal: -integral of {name[-2]} {name[-1]} dm); positive definite",
                    values[name]) for name in INERTIA_NAMES]
    for stem, what in (("added_stiffness", "stiffness K"), ("added_damping", "damping B")):
        params += [real(f"{stem}[{i},{j}]", "parameter", _MATRIX_UNIT,
                        f"additional linear {what} (HydroDyn's AddCLin / AddBLin), row i, column j (1..6: surge, "
                        "sway, heave in m, roll, pitch, yaw in rad): F_i = -K_ij q_j - B_ij dq_j/dt, SI (N or N m "
                        "per m or rad, and per m/s or rad/s)",
                        values[f"{stem}[{i},{j}]"]) for i in range(1, 7) for j in range(1, 7)]
    for m, member in enumerate(hull.members, 1):
        for end in "ab":
            params += [real(f"member{m}_{end}_{axis}", "parameter", "m",
                            f"member {m} ({member.name}): end {end.upper()} in the rest position, {axis}, earth frame",
                            values[f"member{m}_{end}_{axis}"]) for axis in "xyz"]
        for _, stem, unit, text in STATION_FIELDS:
            params += [real(f"member{m}_{stem}[{k}]", "parameter", unit, f"member {m} ({member.name}): {text}; "
                            f"{'0 first, the member length last, non-decreasing' if stem == 'station' else '>= 0'}",
                            values[f"member{m}_{stem}[{k}]"]) for k in range(1, member.n_stations + 1)]
    params += [
        real("rho", "parameter", "kg/m3", "water density, > 0", ref.WATER_DENSITY_KG_M3),
        real("g", "parameter", "m/s2", "acceleration of gravity, > 0", ref.GRAVITY_M_S2),
        real("depth", "parameter", "m", "water depth (seabed at z = -depth), below every member", ref.WATER_DEPTH_M),
        integer("surface_lead_steps", "parameter",
                "macro steps between the elevation input and the master's next evaluation of the waves at "
                "the water points: 1 for a master that steps the waves after the hull (moorcosim's), 2 for a "
                "fixed-step Jacobi master (libcosim), in [0, 10]", 1),
        real("hull_dt", "parameter", "s", "largest Runge-Kutta step; an FMU step takes ceil(h / hull_dt) equal "
             "steps, > 0", HULL_DT_S),
    ]
    if components:
        params.append(real("displaced_volume", "parameter", "m3", "displaced volume at rest V0 (buoyancy rho g V0 at "
                           "the coefficients' reference point), > 0", displaced_volume_m3))
    for j in range(1, n_lines + 1):
        params += [real(f"fairlead{j}_{axis}0", "parameter", "m", f"fairlead of line {j} in the rest position, "
                        f"{axis}, earth frame (a point of the rigid hull)", values[f"fairlead{j}_{axis}0"])
                   for axis in "xyz"]
    for (name, unit, _), rate, rate_unit in zip(MOTIONS, RATE_NAMES, _RATE_UNITS):
        params.append(real(f"initial_{name}", "parameter", unit, f"{name} at the start time", 0.0))
    for (name, _, _), rate, rate_unit in zip(MOTIONS, RATE_NAMES, _RATE_UNITS):
        params.append(real(f"initial_{rate}", "parameter", rate_unit, f"d({name})/dt at the start time", 0.0))
    inputs = []
    for j in range(1, n_lines + 1):
        for axis in "xyz":
            inputs.append(real(f"fairlead{j}_f{axis}", "input", "N", f"force of line {j} on its fairlead, {axis}, "
                               "earth frame", 0.0))
    for stem, unit, text in COMPONENT_INPUTS if components else ():
        inputs += [real(f"{stem}[{i}]", "input", unit, text, 0.0) for i in range(1, components + 1)]
    points = _point_descriptions(hull)
    for stem, unit, text in WATER_FAMILIES:
        used = set(water_points_used(stem, hull))
        at = " at " if not stem.startswith("water_elevation") else " "
        inputs += [real(f"{stem}[{i}]", "input", unit, f"{text}{at}water point {i}: {points[i - 1]}"
                        + ("" if i in used else " (not used)"), 0.0) for i in range(1, n_points + 1)]
    outputs = []
    for j in range(1, n_lines + 1):
        rest = hull.fairleads_m[j - 1]
        for k, axis in enumerate("xyz"):
            outputs.append(real(f"fairlead{j}_{axis}", "output", "m", f"fairlead of line {j}, position {axis}, "
                                "earth frame", float(rest[k])))
        for axis in "xyz":
            outputs.append(real(f"fairlead{j}_v{axis}", "output", "m/s", f"fairlead of line {j}, velocity {axis}, "
                                "earth frame", 0.0))
    for name, unit, what in MOTIONS:
        text = (f"{name}: {what} of the CG from its rest position, earth frame" if unit == "m"
                else f"{name}: Euler angle {what} (z-y'-x'' sequence)")
        outputs.append(real(name, "output", unit, text, 0.0))
    for (name, _, _), rate, rate_unit in zip(MOTIONS, RATE_NAMES, _RATE_UNITS):
        outputs.append(real(rate, "output", rate_unit, f"d({name})/dt", 0.0))
    outputs.append(real("wetted_length", "output", "m", "wetted length along the axis of the first member that "
                        "crosses the surface (a spar's: keel to the surface)", _rest_wetted_length(hull)))
    rest_points = _rest_points(hull)
    for c, axis in enumerate("xyz"):
        outputs += [real(f"water_point_{axis}[{i}]", "output", "m", f"water point {i}, {axis}, earth frame "
                         f"({points[i - 1]}): where to evaluate the waves", float(rest_points[i - 1, c]))
                    for i in range(1, n_points + 1)]
    wind_params, wind_inputs, wind_outputs = _wind_variables(hull, values)
    params, inputs, outputs = params + wind_params, inputs + wind_inputs, outputs + wind_outputs
    # last in the table, so that every other variable keeps its value reference
    outputs += fairlead_stiffness_inputs(n_lines)
    plural = 's' if len(hull.members) != 1 else ''
    text = (f"Potential-flow hull: 6-DOF rigid body, Cummins' equation with linear radiation, excitation and "
            f"Newman drift from wave components, Morison drag on {len(hull.members)} member{plural}, fairlead forces "
            "as inputs" if components else
            f"Members hull ({len(hull.members)} member{plural}): 6-DOF rigid body with hydrostatics and Morison loads "
            "on the instantaneous wetted length of each member, fairlead forces as inputs")
    return VariableTable("Hull", text, tuple(params + inputs + outputs))


def fairlead_stiffness_inputs(n_lines: int) -> list:
    """The interface-Jacobian inputs ``fairlead{j}_k{r}{c}`` (j = 1..n_lines; r, c in x, y, z, row-major),
    N/m: d(fairlead{j}_f{r})/d(fairlead{j}_{c}), the stiffness of line j at the fairlead position where
    its force input was evaluated (MooringLine.fmu's ``fairlead_k{r}{c}``). 0 (unconnected): the force
    held over a step (docs/coupling.md)."""
    return [real(f"fairlead{j}_k{r}{c}", "input", "N/m",
                 f"interface Jacobian of line {j}: d(fairlead{j}_f{r})/d(fairlead{j}_{c}), earth frame; within a step "
                 f"the hull takes fairlead{j}_f + K (x - x0), x0 the fairlead at the step's start; 0: the force held", 0.0)
            for j in range(1, n_lines + 1) for r in "xyz" for c in "xyz"]


def _rest_points(hull: MembersHull) -> np.ndarray:
    """(N, 3) the water points at rest in still water (the outputs' start values)."""
    from .member_loads import MemberLoads

    loads = MemberLoads(hull, ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2)
    try:
        return loads.water_points(hull.cg_m, np.eye(3), 0.0)
    except ValueError:          # a hull out of the model's range at rest: its build says so at setup
        return np.zeros((hull.n_points, 3))


# -- from parameters to the physics, and errors back to parameter names --------------------------------
_FMU_NAMES = {"mass_kg": "mass", "rho_kg_m3": "rho", "g_m_s2": "g", "depth_m": "depth", "max_step_s": "hull_dt",
              "air_density_kg_m3": "air_density"}
#: a windage area's and the rotor's fields -> their Hull.fmu stems (module docstring)
_WIND_STEMS = {"area_m2": "area", "shape_coefficient": "cs", "centre_m": "", "hub_m": "hub", "speeds_m_s": "speed",
               "ct": "ct"}
_WATER_NAMES = {"water_velocity_m_s": ("water_vx", "water_vy", "water_vz"),
                "water_acceleration_m_s2": ("water_ax", "water_ay", "water_az"),
                "water_dynamic_pressure_Pa": ("water_pressure",), "water_elevation_m": ("water_elevation",),
                "water_elevation_rate_m_s": ("water_elevation_rate",)}
_INITIAL = [f"initial_{name}" for name, _, _ in MOTIONS]
_INITIAL_RATES = [f"initial_{rate}" for rate in RATE_NAMES]
_MEMBER_FIELD = re.compile(r"^member (\d+) (\w+)")


def fmu_name(field: str, index: tuple | None) -> str:
    """The Hull.fmu variable that the physics field (and element index) stands for."""
    stem = field.partition("[")[0]
    member = _MEMBER_FIELD.match(field)
    if member:
        m, name = member.group(1), member.group(2)
        if name in ("end_a_m", "end_b_m"):
            return f"member{m}_{name[4]}_{'xyz'[index[0]]}" if index else f"member{m}_{name[4]}_x, _y, _z"
        stems = {f: s for f, s, _, _ in STATION_FIELDS}
        if name in stems:
            return f"member{m}_{stems[name]}[{index[0] + 1}]" if index else f"member{m}_{stems[name]}[k]"
        return f"member{m}_{name}"
    if stem == "fairleads_m" and index is not None:
        return f"fairlead{index[0] + 1}_{'xyz'[index[1]]}0"
    if stem == "cg_m" and index is not None:
        return f"cg_{'xyz'[index[0]]}"
    if stem in ("steady_force_N", "steady_point_m") and index is not None:
        return f"{stem.rsplit('_', 1)[0]}_{'xyz'[index[0]]}"
    if stem == "inertia_kg_m2":
        return ", ".join(INERTIA_NAMES)
    if stem in ("added_stiffness", "added_damping") and index is not None:
        return f"{stem}[{index[0] + 1},{index[1] + 1}]"
    if stem == "fairlead_forces_N" and index is not None:
        return f"fairlead{index[0] + 1}_f{'xyz'[index[1]]}"
    if stem in _WATER_NAMES and index is not None:
        names = _WATER_NAMES[stem]
        return f"{names[index[1] if len(index) > 1 else 0]}[{index[0] + 1}]"
    if stem == "wind_velocity_m_s" and index is not None and len(index) > 1:
        return f"wind_velocity_{'xyz'[index[1]]}[{index[0] + 1}]"
    if stem == "offsets" and index is not None:
        return _INITIAL[index[0]]
    if stem == "rates" and index is not None:
        return _INITIAL_RATES[index[0]]
    return _FMU_NAMES.get(field, field)


def fmu_error(error: InputError) -> InputError:
    """The same error with the physics argument renamed to the Hull.fmu variable."""
    return InputError(fmu_name(error.field, error.index), error.value, error.allowed, error.unit, error.index)


def lines_in(parameters: dict) -> int:
    """The number of mooring lines n that Hull.fmu parameters (name -> value) describe: they hold
    ``fairlead{j}_{x,y,z}0`` for j = 1..n and no j > n. KeyError naming a missing one."""
    n = 0
    while any(f"fairlead{n + 1}_{axis}0" in parameters for axis in "xyz"):
        n += 1
    for j in range(1, n + 1):
        for axis in "xyz":
            if f"fairlead{j}_{axis}0" not in parameters:
                raise KeyError(f"Hull parameters have fairleads 1..{n} but no fairlead{j}_{axis}0")
    if n == 0:
        raise KeyError("Hull parameters have no fairlead1_x0: a hull has 1 or more mooring lines")
    return n


def _wind_name(prefix: str, error: InputError) -> str:
    """The Hull.fmu variable of a WindArea's (prefix ``wind_area{i}``) or the Rotor's (``rotor``) field."""
    stem = error.field.partition("[")[0]
    name = _WIND_STEMS.get(stem, stem)
    if stem in ("speeds_m_s", "ct"):
        return f"{prefix}_{name}[{error.index[0] + 1}]" if error.index else f"{prefix}_{name}[k]"
    if stem in ("centre_m", "hub_m"):
        axis = "xyz"[error.index[0]] if error.index else "x, _y, _z"
        return f"{prefix}_{name + '_' if name else ''}{axis}"
    return f"{prefix}_{name}"


def _wind_from_parameters(p: dict, layout: MembersHull) -> tuple[tuple, Rotor | None]:
    """(windage areas, rotor) of ``layout``'s wind points with the numbers of the parameters ``p``."""
    areas = []
    for i, template in enumerate(layout.wind_areas, 1):
        try:
            areas.append(WindArea(p[f"wind_area{i}_area"], p[f"wind_area{i}_cs"],
                                  [p[f"wind_area{i}_{a}"] for a in "xyz"], template.name))
        except InputError as error:
            raise InputError(_wind_name(f"wind_area{i}", error), error.value, error.allowed, error.unit) from None
    rotor = None
    if layout.rotor is not None:
        n = layout.rotor.speeds_m_s.size
        try:
            rotor = Rotor([p[f"rotor_hub_{a}"] for a in "xyz"], p["rotor_area"],
                          [p[f"rotor_speed[{k}]"] for k in range(1, n + 1)],
                          [p[f"rotor_ct[{k}]"] for k in range(1, n + 1)])
        except InputError as error:
            raise InputError(_wind_name("rotor", error), error.value, error.allowed, error.unit) from None
    return tuple(areas), rotor


def hull_from_parameters(parameters: dict, layout: MembersHull) -> MembersHull:
    """The :class:`.members.MembersHull` of ``layout``'s members, stations, strips and names with the
    numbers of the Hull.fmu ``parameters`` (name -> value). InputError naming the Hull.fmu variable."""
    p = parameters
    members = []
    for m, template in enumerate(layout.members, 1):
        try:
            stations = {field: [p[f"member{m}_{stem}[{k}]"] for k in range(1, template.n_stations + 1)]
                        for field, stem, _, _ in STATION_FIELDS}
            ends = [[p[f"member{m}_{end}_{a}"] for a in "xyz"] for end in "ab"]
            members.append(Member(str(m), *ends, n_strips=template.n_strips, **stations))
        except InputError as error:
            raise fmu_error(InputError(f"member {m} {error.field.split(' ')[-1]}", error.value, error.allowed,
                                       error.unit, error.index)) from None
    inertia = np.zeros((3, 3))
    for name, (i, j) in zip(INERTIA_NAMES, _INERTIA_INDEX):
        inertia[i, j] = inertia[j, i] = p[name]
    matrices = {stem: [[p[f"{stem}[{i},{j}]"] for j in range(1, 7)] for i in range(1, 7)]
                for stem in ("added_stiffness", "added_damping")}
    fairleads = [[p[f"fairlead{j}_{a}0"] for a in "xyz"] for j in range(1, layout.n_fairleads + 1)]
    areas, rotor = _wind_from_parameters(p, layout)
    try:
        hull = MembersHull(tuple(members), p["mass"], [p[f"cg_{a}"] for a in "xyz"], inertia, fairleads, **matrices,
                           steady_force_N=[p.get(f"steady_force_{a}", 0.0) for a in "xyz"],
                           steady_point_m=[p.get(f"steady_point_{a}", p[f"cg_{a}"]) for a in "xyz"])
    except InputError as error:
        raise fmu_error(error) from None
    return MembersHull(tuple(Member(t.name, m.end_a_m, m.end_b_m, m.stations_m, m.diameters_m, m.ca, m.cd, m.ca_end,
                                    m.cd_end, m.n_strips) for t, m in zip(layout.members, hull.members)),
                       hull.mass_kg, hull.cg_m, hull.inertia_kg_m2, hull.fairleads_m, hull.added_stiffness,
                       hull.added_damping, hull.steady_force_N, hull.steady_point_m, areas, rotor)


def build_hull(parameters: dict, layout: MembersHull | None = None, potential=None):
    """The :class:`~.hull_model.HullModel` and its initial state (12,) that the Hull.fmu parameters
    (name -> value) describe, for the members, stations and strips of ``layout`` (default: the
    reference spar's, :func:`reference_members_hull`, with as many fairleads as the parameters hold).
    ``potential``: the arrays of a potential-flow part (:func:`.potential_model.potential_arrays`):
    then a :class:`~.potential_model.PotentialHullModel` (state 12 + n_s) whose body is that hull,
    V0 the ``displaced_volume`` parameter.

    Raises InputError naming the Hull.fmu variable (``mass``, ``fairlead2_z0``, ``member1_diameter[2]``,
    ...) that is out of range.
    """
    from .hull_model import HullModel
    from .member_loads import HullStateError

    p = parameters
    found = lines_in(p)
    if layout is None:
        layout = reference_members_hull(n_lines=found)
    elif found != layout.n_fairleads:
        raise ValueError(f"Hull parameters describe {found} fairleads, not the layout's {layout.n_fairleads}")
    hull = hull_from_parameters(p, layout)
    air = {"air_density_kg_m3": p["air_density"]} if hull.n_wind_points else {}
    try:
        if potential is None:
            model = HullModel(hull, p["rho"], p["g"], p["depth"], max_step_s=p["hull_dt"], **air)
        else:
            from .potential_model import PotentialHullModel, potential_hull_from_arrays

            volume = p.get("displaced_volume")
            if volume is not None and not (math.isfinite(volume) and volume > 0.0):
                raise InputError("displaced_volume", volume, "must be > 0", "m3")
            model = PotentialHullModel(potential_hull_from_arrays(potential, hull, volume), p["rho"], p["g"],
                                       p["depth"], max_step_s=p["hull_dt"], **air)
        state = model.state_from_motions([p[name] for name in _INITIAL], [p[name] for name in _INITIAL_RATES])
    except InputError as error:
        raise fmu_error(error) from None
    try:
        model.derivative(state)
    except HullStateError as error:
        raise InputError("initial_heave, initial_roll, initial_pitch", "(the initial position)",
                         f"must keep the hull in the model's range: {error}") from None
    return model, state


def default_parameters(hull: MembersHull | None = None) -> dict:
    """The Hull.fmu parameters (name -> default value) of ``hull`` (default the reference spar)."""
    return {v.name: v.default for v in hull_table(hull).select("parameter")}


def reference_hull(n_strips: int = DEFAULT_STRIPS, n_lines: int = DEFAULT_LINES, **spar_fields):
    """(HullModel, rest state) of the reference spar with ``n_strips`` strips and ``n_lines``
    fairleads in the reference water, the :class:`.spar.Spar` fields ``spar_fields`` changed (``ca``,
    ``cd_heave``, ...); the model keeps its spar (``model.spar``). The same model as the default
    Hull.fmu's (:func:`build_hull` of :func:`default_parameters`)."""
    import dataclasses

    from .hull_model import HullModel

    spar = dataclasses.replace(reference_spar(n_lines), **spar_fields)
    model = HullModel(spar, ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2, ref.WATER_DEPTH_M, n_strips, HULL_DT_S)
    return model, model.rest_state()
