"""System files to MoorDyn v2 input files and back (``export-moordyn`` / ``import-moordyn``).

Export: :func:`system_to_moordyn` / :func:`export_moordyn`
---------------------------------------------------------
The mooring of a :class:`~moorcosim.orchestrator.system.file.System` (of one case: its removed
lines are left out) as a MoorDyn v2 input file, the hull held in its rest position at the design
draft (earth frame, z up from still water, as MoorDyn's global frame):

* LINE TYPES: one per distinct :class:`LineType` of the lines (length aside), named after the
  system file's line type (sanitised to a MoorDyn word). ``Diam`` = ``diameter_m`` (the
  volume-equivalent diameter); ``Cd`` and ``CdAx`` from
  :meth:`LineType.drag_coefficients_on_diameter` (re-referred to ``Diam``), ``CdAx = cd_t / pi``
  (MoorDyn's CdAx is on the surface area pi d; the reader takes ``cd_tangential = pi CdAx``);
  ``Ca`` = ``ca_normal``, ``CaAx`` = ``ca_tangential``, ``EA``, ``EI``, ``Mass/m``.
  ``BA/-zeta`` = -:data:`INTERNAL_DAMPING_RATIO` (= -0.01, a damping ratio; MoorDyn has no
  default, and our lines have no axial internal damping). It is negligible for the physics:
  MoorDyn sets ``BA = zeta l sqrt(EA m)`` per segment of length l, whose axial force relative to
  the elastic one at a frequency omega is ``BA omega / EA = zeta omega l / c`` with c =
  sqrt(EA / m) the axial wave speed: below 1e-4 for wave frequencies (omega < 1 rad/s) on
  segments shorter than c / 100 s. It damps the highest (element) axial mode by 1 % of critical,
  which keeps the explicit RK2 steps stable (RK2 amplifies an undamped oscillation by
  (omega dtM)^4 / 8 a step). Our MBL (``mbl_N``) has no MoorDyn column.
* POINTS, line by line: a ``Fixed`` point at the anchor, a ``Free`` point at each joint (``Mass``
  = mass_kg, ``Volume`` = volume_m3, ``CdA`` = drag_area_m2, ``Ca`` = added_mass_kg / (rho
  volume_m3); a joint with an added mass but no volume cannot be written: MoorDyn's point added
  mass is Ca rho V; written at the joint of our multi-segment catenary at rest, which MoorDyn
  takes as the initial guess of its static solution) and a ``Coupled`` point at the fairlead
  (earth frame). The coupled DOFs are
  the fairleads' x, y, z in line order.
* LINES: one per segment, anchor end first (``AttachA``), ``NumSegs`` = the segment's element
  count, ``UnstrLen`` = its length; numbered in order, line by line.
* OPTIONS: ``WtrDpth`` = depth, ``rho``, ``g``; ``kBot`` = seabed stiffness_N_m2 / d and
  ``cBot`` = damping_N_s_m2 / d (MoorDyn's are per unit *area*: the force on a node is
  ``kBot d l`` per m of penetration; MoorDyn has one kBot for all lines, so d is the diameter of
  line 1's bottom (anchor) segment, :func:`seabed_diameter_m`); ``FrictionCoefficient`` when the
  seabed friction is not 0; ``tScheme RK2``; ``dtM`` (:func:`moordyn_time_step_s`); the
  initial-condition solver's ``TmaxIC``, ``dtIC``, ``threshIC`` (:data:`IC_OPTIONS`).

Import: :func:`moordyn_to_system_text` / :func:`import_moordyn`
--------------------------------------------------------------
A system file from a MoorDyn file. The mooring comes from the file
(:func:`~.moordyn_file.line_compositions`): ``[line_types.<name>]`` named after MoorDyn's line
types (sanitised to TOML bare keys; ``cd_tangential = pi CdAx``, ``ca_tangential = CaAx``),
``[compositions.line<N>]`` (identical compositions share the first one's name), one
``[[layout.lines]]`` per mooring line with ``fairlead_m`` and ``anchor_m``, ``[layout.seabed]``
with stiffness = kBot d and damping = cBot d (d as above) and friction 0 (our catenary's friction
has no MoorDyn counterpart; a file's ``FrictionCoefficient`` is noted in the header, not carried).
``[environment]`` ``depth_m``, ``rho_kg_m3``, ``g_m_s2`` come from the file's ``WtrDpth``, ``rho``,
``g`` (MoorDyn-C's defaults when absent, as ``MoorDyn2.cpp`` sets them: rho 1025 kg/m^3, g
9.80665 m/s^2, :data:`~.moordyn_file.MOORDYN_DEFAULT_RHO_KG_M3`; kBot 3e6 Pa/m, cBot 3e5 Pa s/m;
WtrDpth 0 m, also the default MoorDyn's docs state, ``docs/inputs.rst``: "WtrDpth (0.0)". A depth
of 0 leaves no seabed for the anchors, so a file without ``WtrDpth`` cannot be imported). Everything else (sea, current,
hull, analysis, cases) comes from the ``template`` system file, by default the reference spar
``examples/jip_spar.toml`` (:data:`DEFAULT_TEMPLATE`, the file ``study.EXAMPLE_SYSTEM`` names);
a template case naming a line the import does not have is left out (and noted). A line type
whose MoorDyn properties all equal (to 1e-12) those of the template's line type of the same
name takes the template's values, its ``mbl_N`` and ``drag_diameter_m`` included (MoorDyn has
neither).

Fairleads: ``Coupled``/``Vessel`` points are in the earth frame; a point on ``Body<N>`` is in the
body's frame and gets the body's position (a rotated body is refused). Each must lie on the
template's hull surface (radius D/2 to 1 mm, -draft <= z <= 0), else
:class:`MoorDynConversionError` names the point, its radius and D/2, and says that a template
with a matching hull is needed; ``snap_fairleads_m`` > 0 moves fairleads that are off the surface
by at most that much radially onto it (same azimuth and z; listed in the header). Anchors must lie
on the seabed z = -WtrDpth (to 1e-6 m). The text is checked by
:func:`~moorcosim.orchestrator.system.file.loads_system` before it is returned.

The TOML is written by :func:`toml_text`, a small emitter for the subset used here (tables,
arrays of tables, numbers with ``repr``, strings, lists, inline tables), checked by reading it
back.
"""
from __future__ import annotations

import dataclasses
import json
import math
import re
import sys
import warnings
from pathlib import Path

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

from moorcosim.fmus.common.validation import check_range
from moorcosim.fmus.mooring_line.line_type import LineType
from moorcosim.fmus.mooring_line.multi_catenary import solve_multi_catenary
from moorcosim.orchestrator.formats.moordyn_file import (
    MOORDYN_DEFAULT_G_M_S2,
    MOORDYN_DEFAULT_RHO_KG_M3,
    MoorDynFileWarning,
    MoorDynInput,
    MoorDynLine,
    MoorDynLineType,
    MoorDynPoint,
    line_compositions,
    read_moordyn,
    write_moordyn,
)
from moorcosim.orchestrator.system.examples import EXAMPLE_SYSTEM

__all__ = [
    "DEFAULT_TEMPLATE",
    "IC_OPTIONS",
    "INTERNAL_DAMPING_RATIO",
    "MoorDynConversionError",
    "export_moordyn",
    "import_moordyn",
    "moordyn_time_step_s",
    "moordyn_to_system_text",
    "seabed_diameter_m",
    "system_to_moordyn",
    "toml_text",
]

#: the reference spar, the default template of an import
DEFAULT_TEMPLATE = EXAMPLE_SYSTEM

#: damping ratio written as MoorDyn's BA/-zeta = -zeta (module docstring: negligible)
INTERNAL_DAMPING_RATIO = 0.01
#: dtM is at most this fraction of the shortest segment's axial wave transit time l / sqrt(EA/m)
AXIAL_STEP_FRACTION = 0.1
#: MoorDyn-C's initial-condition (stationary) solver: the longest pseudo-time (s), the interval
#: of its convergence checks (s) and their relative threshold. MoorDyn-C's defaults are 120 s,
#: 1 s and 1e-3; the tighter threshold costs little because the free points start at our
#: catenary's joints: on examples/semi_taut_spar.toml it stops after ~1 s of CPU with the fairlead
#: tension within 1e-8 of the one after the full 500 s at threshIC 1e-6
IC_OPTIONS = {"TmaxIC": 120.0, "dtIC": 1.0, "threshIC": 1e-5}

#: MoorDyn's defaults (docs/inputs.rst; MoorDyn-C 2.7) of the options an import reads
MOORDYN_DEFAULT_WTRDPTH_M = 0.0
MOORDYN_DEFAULT_KBOT_PA_M = 3.0e6
MOORDYN_DEFAULT_CBOT_PA_S_M = 3.0e5

#: the system file's fairlead tolerance for layout.lines (system_file.LINE_SURFACE_TOLERANCE_M), m
_FAIRLEAD_TOLERANCE_M = 1e-3
#: anchors on the seabed to this, m (system_file's check)
_ANCHOR_TOLERANCE_M = 1e-6
#: relative tolerance of "same MoorDyn properties as the template's line type"
_SAME_REL = 1e-12


class MoorDynConversionError(ValueError):
    """A system that cannot be written as a MoorDyn file, or a MoorDyn file that cannot become a
    system file (with the template given); the message says which object and why."""


# ================================================================================ export
def _moordyn_word(name: str) -> str:
    """A line type name as one MoorDyn word: letters, digits, '_' and '-' (others -> '_')."""
    word = re.sub(r"[^A-Za-z0-9_\-]", "_", name).replace("--", "_-")
    return word or "type"


def _unique(name: str, taken: set) -> str:
    out, k = name, 2
    while out in taken:
        out, k = f"{name}_{k}", k + 1
    taken.add(out)
    return out


def _without_length(lt: LineType) -> LineType:
    return dataclasses.replace(lt, length_m=1.0)


_TYPE_KEYS = ("mass_per_length_kg_m", "ea_N", "diameter_m", "bending_stiffness_N_m2", "cd_normal", "cd_tangential",
              "ca_normal", "ca_tangential", "mbl_N", "drag_diameter_m")


def _system_type_names(system) -> dict:
    """LineType (length 1) -> its name in the system file: the system's whole-line types, and
    the ``[line_types]`` tables of its source file when it can be read (types used only in
    compositions carry no name in the System)."""
    names = {}
    try:
        data = tomllib.loads(Path(system.source).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        data = {}
    tables = data.get("line_types") if isinstance(data.get("line_types"), dict) else {}
    for name, t in tables.items():
        if not isinstance(t, dict):
            continue
        try:
            lt = LineType(length_m=1.0, **{k: t[k] for k in _TYPE_KEYS if k in t})
        except (TypeError, ValueError):
            continue
        names.setdefault(lt, name)
    for name, lt in system.line_types:
        names.setdefault(_without_length(lt), name)
    return names


def seabed_diameter_m(composition) -> float:
    """The diameter d (m) of a line's bottom (anchor) segment: MoorDyn's kBot, cBot (per unit
    area) = our seabed stiffness, damping (per unit length) / d, with d that of line 1."""
    return composition.segments[0].line_type.diameter_m


def moordyn_time_step_s(lines, seabed, line_step_s: float) -> float:
    """MoorDyn's ``dtM`` for these lines, s: the smallest of

    * ``line_step_s`` (the system's own line step);
    * :data:`AXIAL_STEP_FRACTION` times the shortest segment's axial transit time l / sqrt(EA/m)
      (l = segment length / element count): the highest axial mode omega = 2 c / l then has
      omega dtM = 0.2, where RK2's growth (omega dtM)^4 / 8 = 2e-4 a step is below the damping
      of :data:`INTERNAL_DAMPING_RATIO` (zeta omega dtM = 2e-3);
    * for each line's bottom segment (on the seabed at rest), 1 / |lambda| of a grounded node, a
      mass m per m on MoorDyn's spring k and dashpot c per m (kBot d, cBot d with the segment's own
      d, from line 1's d as written): |lambda| = c / 2m + sqrt(c^2 / 4m^2 - k / m) when
      overdamped, else sqrt(k / m); half RK2's limit 2 / |lambda| on the real axis.
    """
    d_ref = seabed_diameter_m(lines[0].composition)
    k_bot, c_bot = seabed.stiffness_N_m2 / d_ref, seabed.damping_N_s_m2 / d_ref
    dt = line_step_s
    for line in lines:
        for segment in line.composition.segments:
            lt = segment.line_type
            element = lt.length_m / segment.n_elements
            dt = min(dt, AXIAL_STEP_FRACTION * element / math.sqrt(lt.ea_N / lt.mass_per_length_kg_m))
        lt = line.composition.segments[0].line_type
        m, k, c = lt.mass_per_length_kg_m, k_bot * lt.diameter_m, c_bot * lt.diameter_m
        a, w2 = c / (2.0 * m), k / m
        lam = a + math.sqrt(a * a - w2) if a * a > w2 else math.sqrt(w2)
        if lam > 0.0:
            dt = min(dt, 1.0 / lam)
    return dt


def _point_ca(system, line, index: int, joint) -> float:
    """MoorDyn's Ca of a joint: added_mass_kg / (rho volume_m3)."""
    if joint.added_mass_kg == 0.0:
        return 0.0
    if joint.volume_m3 == 0.0:
        raise MoorDynConversionError(
            f"{system.source}: line {line.number} ({line.line_type_name!r}), joint {index + 1} (between segments "
            f"{index + 1} and {index + 2}): added_mass_kg = {joint.added_mass_kg!r} with volume_m3 = 0 cannot be "
            "written: MoorDyn's point added mass is Ca rho V, so it needs a volume > 0 (give the joint's volume, or "
            "drop its added mass)")
    return joint.added_mass_kg / (system.environment.rho_kg_m3 * joint.volume_m3)


def system_to_moordyn(system, case=None) -> MoorDynInput:
    """The MoorDyn v2 input of ``system``'s mooring (module docstring), the hull at rest.

    system : a :class:`~moorcosim.orchestrator.system.file.System`.
    case : a case name or :class:`Case` whose ``removed_lines`` are left out; None: every line.
    Raises :class:`MoorDynConversionError` for what MoorDyn cannot hold (a joint with an added
    mass but no volume), ValueError for an unknown case.
    """
    lines = system.layout.lines if case is None else system.case(case).active_lines(system)
    names = _system_type_names(system)
    env, seabed = system.environment, system.layout.seabed
    types: dict[LineType, MoorDynLineType] = {}
    taken: set = set()
    points, md_lines = [], []
    for line in lines:
        comp = line.composition
        guesses = _joint_guesses(system, line) if comp.joints else []
        ids = []
        for i in range(len(comp.segments) + 1):
            if i == 0:
                kind, pos, joint, ca = "Fixed", line.anchor_m, None, 0.0
            elif i == len(comp.segments):
                kind, pos, joint, ca = "Coupled", line.fairlead_m, None, 0.0
            else:
                joint = comp.joints[i - 1]
                kind, pos, ca = "Free", guesses[i - 1], _point_ca(system, line, i - 1, joint)
            ids.append(len(points) + 1)
            points.append(MoorDynPoint(
                id=ids[-1], attachment=kind, position_m=tuple(float(v) for v in pos),
                mass_kg=joint.mass_kg if joint else 0.0, volume_m3=joint.volume_m3 if joint else 0.0,
                cda_m2=joint.drag_area_m2 if joint else 0.0, ca=ca))
        for i, segment in enumerate(comp.segments):
            lt = segment.line_type
            key = _without_length(lt)
            if key not in types:
                name = _unique(_moordyn_word(names.get(key, f"type{len(types) + 1}")), taken)
                cd_n, cd_t = lt.drag_coefficients_on_diameter()
                types[key] = MoorDynLineType(
                    name=name, diameter_m=lt.diameter_m, mass_per_length_kg_m=lt.mass_per_length_kg_m,
                    ea_N=lt.ea_N, damping=-INTERNAL_DAMPING_RATIO, ei_N_m2=lt.bending_stiffness_N_m2,
                    cd_normal=cd_n, ca_normal=lt.ca_normal, cd_axial=cd_t / math.pi, ca_axial=lt.ca_tangential)
            md_lines.append(MoorDynLine(id=len(md_lines) + 1, line_type=types[key].name, point_a=ids[i],
                                        point_b=ids[i + 1], length_m=lt.length_m, n_segments=segment.n_elements))
    d = seabed_diameter_m(lines[0].composition)
    options = {"writeLog": 0, "tScheme": "RK2",
               "dtM": moordyn_time_step_s(lines, seabed, system.analysis.line_step_s),
               "g": env.g_m_s2, "rho": env.rho_kg_m3, "WtrDpth": env.depth_m,
               "kBot": seabed.stiffness_N_m2 / d, "cBot": seabed.damping_N_s_m2 / d}
    if seabed.friction > 0.0:
        options["FrictionCoefficient"] = seabed.friction
    options.update(IC_OPTIONS)
    case_name = system.case(case).name if case is not None else None
    return MoorDynInput(title=_export_title(system, case_name, lines, d), line_types=list(types.values()),
                        points=points, lines=md_lines, options=options)


def _joint_guesses(system, line) -> list:
    """The free points' initial guesses (MoorDyn starts its static solution from them), m: the
    joints of our multi-segment catenary at rest; where it has no solution, points on the straight
    chord anchor -> fairlead at the joints' arc lengths."""
    comp = line.composition
    env = system.environment
    try:
        solution = solve_multi_catenary(comp, line.anchor_m, line.fairlead_m, env.rho_kg_m3, env.g_m_s2, env.depth_m,
                                        system.layout.seabed.friction)
        return [tuple(float(v) for v in p) for p in solution.joint_positions_m]
    except (ValueError, ArithmeticError):      # InputError is a ValueError
        fractions = [s / comp.length_m for s in comp.joint_arc_lengths_m()]
        return [tuple(a + s * (f - a) for a, f in zip(line.anchor_m, line.fairlead_m)) for s in fractions]


def _export_title(system, case_name, lines, d) -> str:
    numbers = ", ".join(str(line.number) for line in lines)
    rows = [
        f"Mooring of the moorcosim system file {Path(system.source).name}: {system.title}",
        (f"Written by moorcosim.orchestrator.formats.system_moordyn{f' for case {case_name!r}' if case_name else ''}; "
         f"mooring lines {numbers} (each: Fixed anchor, Free joints, Coupled fairlead)"),
        "Hull at rest at its design draft; the coupled DOFs are the fairleads' x y z in line order (earth frame)",
        f"BA/-zeta = {-INTERNAL_DAMPING_RATIO!r}: a damping ratio, negligible (our lines have no internal damping)",
        f"kBot, cBot = seabed stiffness, damping per unit length / d = {d!r} m (line 1's bottom segment)",
    ]
    return "\n".join(rows).replace("---", "- -")   # a line holding '---' would open a section


def export_moordyn(system, path, case=None) -> Path:
    """Write :func:`system_to_moordyn` of ``system`` (and ``case``) to ``path``; returns the path."""
    path = Path(path)
    path.write_text(write_moordyn(system_to_moordyn(system, case)), encoding="utf-8")
    return path


# ================================================================================ TOML
_BARE_KEY = re.compile(r"[A-Za-z0-9_\-]+")


def _toml_key(key: str) -> str:
    return key if _BARE_KEY.fullmatch(key) else json.dumps(key, ensure_ascii=False)


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"{value!r} cannot be written: the system file refuses NaN and inf")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)   # JSON's escapes are valid in TOML basic strings
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        if not value:
            return "{}"
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"{type(value).__name__} {value!r} has no TOML form here")


def _is_table_array(value) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def _plain_keys(path: tuple, table: dict, inline_lists: set) -> dict:
    """The keys written as ``key = value`` (not as sub-tables or arrays of tables)."""
    return {k: v for k, v in table.items() if not isinstance(v, dict) and
            not (_is_table_array(v) and ".".join(path + (k,)) not in inline_lists)}


def _toml_table(out: list, path: tuple, table: dict, inline_lists: set) -> None:
    """Emit ``table``'s plain keys under its header, then its sub-tables and arrays of tables."""
    plain = _plain_keys(path, table, inline_lists)
    for k, v in plain.items():
        if _is_table_array(v):
            rows = ",\n".join(f"  {_toml_value(item)}" for item in v)
            out.append(f"{_toml_key(k)} = [\n{rows},\n]")
        else:
            out.append(f"{_toml_key(k)} = {_toml_value(v)}")
    for k, v in table.items():
        if k in plain:
            continue
        sub = path + (k,)
        header = ".".join(_toml_key(p) for p in sub)
        if isinstance(v, dict):
            if not v or _plain_keys(sub, v, inline_lists):
                out += ["", f"[{header}]"]
            _toml_table(out, sub, v, inline_lists)
        else:
            for item in v:
                out += ["", f"[[{header}]]"]
                _toml_table(out, sub, item, inline_lists)


def toml_text(data: dict, header: str = "", inline_lists=()) -> str:
    """TOML text of ``data`` (nested dicts of numbers, strings, booleans, lists and dicts): top-level
    keys first, then one ``[table]`` per dict and ``[[table]]`` per list of dicts, except the lists
    whose dotted path is in ``inline_lists`` (written as a list of inline tables, one a line).
    ``header`` becomes ``#`` comment lines at the top. Checked by reading it back (ValueError)."""
    out = [f"# {row}".rstrip() for row in header.splitlines()]
    if out:
        out.append("")
    _toml_table(out, (), data, set(inline_lists))
    text = "\n".join(out).replace("\n\n\n", "\n\n").lstrip("\n") + "\n"
    if tomllib.loads(text) != _plain(data):
        raise ValueError("the TOML written does not read back to the same data")
    return text


def _plain(value):
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


# ================================================================================ import
def _toml_bare(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_\-]", "_", name) or "type"


def _option_number(md: MoorDynInput, name: str, default: float, what: str) -> float:
    value = md.option(name, default)
    if isinstance(value, (str, bool)):
        raise MoorDynConversionError(f"{md.source}: option {name} = {value!r} ({what}) must be a number here")
    return float(value)


def _line_type_table(lt: MoorDynLineType) -> dict:
    """Our line-type keys of a MoorDyn line type (no length: the compositions give it)."""
    return {"mass_per_length_kg_m": float(lt.mass_per_length_kg_m), "ea_N": float(lt.ea_N),
            "diameter_m": float(lt.diameter_m), "bending_stiffness_N_m2": float(lt.ei_N_m2),
            "cd_normal": float(lt.cd_normal), "cd_tangential": math.pi * float(lt.cd_axial),
            "ca_normal": float(lt.ca_normal), "ca_tangential": float(lt.ca_axial)}


def _moordyn_view(t: dict) -> dict | None:
    """The values MoorDyn would get from one of our line-type tables (for the template match)."""
    try:
        lt = LineType(length_m=1.0, **{k: t[k] for k in _TYPE_KEYS if k in t})
    except (TypeError, ValueError, KeyError):
        return None
    cd_n, cd_t = lt.drag_coefficients_on_diameter()
    return {"mass_per_length_kg_m": lt.mass_per_length_kg_m, "ea_N": lt.ea_N, "diameter_m": lt.diameter_m,
            "bending_stiffness_N_m2": lt.bending_stiffness_N_m2, "cd_normal": cd_n, "cd_tangential": cd_t,
            "ca_normal": lt.ca_normal, "ca_tangential": lt.ca_tangential}


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(math.isclose(a[k], b[k], rel_tol=_SAME_REL, abs_tol=0.0) for k in a)


def _body_offset(md: MoorDynInput, mooring, point_id: int) -> tuple:
    """The position of the fairlead's body (earth frame, m); (0, 0, 0) for a Coupled point."""
    if mooring.fairlead_body is None:
        return (0.0, 0.0, 0.0)
    body = md.bodies[mooring.fairlead_body - 1]
    if any(a != 0.0 for a in body.orientation_deg):
        raise MoorDynConversionError(
            f"{md.source}:{body.lineno} (BODIES): body {body.id} is rotated (r0, p0, y0 = "
            f"{', '.join(repr(a) for a in body.orientation_deg)} deg), and fairlead point {point_id} is on it: only "
            "an unrotated body's points can be placed on the hull here (its frame is then the earth frame shifted "
            "by the body's position)")
    return body.position_m


def _template_data(template) -> tuple:
    """(path, raw TOML data, System) of the template."""
    from moorcosim.orchestrator.system.file import load_system

    path = Path(template) if template is not None else DEFAULT_TEMPLATE
    system = load_system(path)
    data = tomllib.loads(path.read_text(encoding="utf-8"))
    return path, data, system


def moordyn_to_system_text(md: MoorDynInput, template=None, snap_fairleads_m: float = 0.0) -> str:
    """A system file (TOML text) holding the mooring of the MoorDyn file ``md`` (module docstring)
    and the sea, current, hull, analysis and cases of ``template`` (a system file path; None: the
    reference spar, :data:`DEFAULT_TEMPLATE`).

    snap_fairleads_m : m, >= 0: fairleads off the hull surface by at most this are moved radially
        onto it (listed in the header); 0 keeps them as written.
    Raises :class:`MoorDynConversionError` (a fairlead off the template's hull, an anchor off the
    seabed, a rotated body, no mooring line, no water depth, a result the system file refuses) or
    :class:`~.moordyn_file.MoorDynFileError` (a line a LineComposition cannot hold).
    """
    from moorcosim.orchestrator.system.file import SystemFileError, loads_system

    check_range("snap_fairleads_m", snap_fairleads_m, 0.0, None, unit="m")
    src = md.source
    template_path, template_data, template_system = _template_data(template)
    fixed = [p.id for p in md.points if p.kind == "fixed"]
    tops = [p.id for p in md.points if p.kind in ("coupled", "body")]
    if not fixed or not tops:
        raise MoorDynConversionError(
            f"{src}: no mooring lines: a mooring line runs from an anchor (a Fixed point) through free points to a "
            f"fairlead (a Coupled/Vessel point or a point on a body); this file has "
            f"{'Fixed points ' + str(fixed) if fixed else 'no Fixed point'} and "
            f"{'fairlead points ' + str(tops) if tops else 'no Coupled/Vessel or body point'}")
    depth = _option_number(md, "WtrDpth", MOORDYN_DEFAULT_WTRDPTH_M, "water depth, m")
    rho = _option_number(md, "rho", MOORDYN_DEFAULT_RHO_KG_M3, "water density, kg/m^3")
    g = _option_number(md, "g", MOORDYN_DEFAULT_G_M_S2, "gravity, m/s^2")
    if not depth > 0.0:
        shown = "absent: MoorDyn's default is 0 m" if md.option("WtrDpth") is None else f"{depth!r} m"
        raise MoorDynConversionError(f"{src}: option WtrDpth (the water depth) is {shown}; the system file needs a "
                                     "depth > 0 with the anchors on the seabed z = -WtrDpth")
    for name, value in (("rho", rho), ("g", g)):
        if not value > 0.0:
            raise MoorDynConversionError(f"{src}: option {name} = {value!r} (the value MoorDyn reads: the last of "
                                         f"{name} and its aliases): must be > 0 for a system file")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MoorDynFileWarning)
        moorings = line_compositions(md, rho, g)

    hull = template_system.hull
    # a spar's fairleads are on its surface; a members hull's may be anywhere on the rigid body
    on_surface = hull.kind == "spar"
    radius_hull, draft = (hull.diameter_m / 2.0, hull.draft_m) if on_surface else (0.0, hull.draft_m)
    notes, problems, placed, radius_off = [], [], [], []
    for n, m in enumerate(moorings, 1):
        anchor_id, top_id = m.point_ids[0], m.point_ids[-1]
        anchor = tuple(float(v) for v in m.anchor_m)
        if abs(anchor[2] + depth) > _ANCHOR_TOLERANCE_M:
            problems.append(f"line {n}: anchor (point {anchor_id}) at z = {anchor[2]!r} m is not on the seabed "
                            f"z = -WtrDpth = {-depth!r} m")
        offset = _body_offset(md, m, top_id)
        fairlead = tuple(float(a) + float(b) for a, b in zip(m.fairlead_m, offset))
        r = math.hypot(fairlead[0], fairlead[1])
        off = abs(r - radius_hull) if on_surface else 0.0
        where = (f"line {n}: fairlead (point {top_id}, {m.fairlead_attachment}"
                 + (f", body at {tuple(offset)}" if m.fairlead_body is not None else "") + ")")
        if off > _FAIRLEAD_TOLERANCE_M and off <= snap_fairleads_m and r > 0.0:
            fairlead = (fairlead[0] * radius_hull / r, fairlead[1] * radius_hull / r, fairlead[2])
            notes.append(f"{where} moved radially by {radius_hull - r:.6g} m onto the hull surface "
                         f"(radius {r:.6g} m -> D/2 = {radius_hull:g} m)")
        elif off > _FAIRLEAD_TOLERANCE_M:
            radius_off.append(off if r > 0.0 else math.inf)
            problems.append(f"{where} at ({fairlead[0]:.6g}, {fairlead[1]:.6g}, {fairlead[2]:.6g}) m has radius "
                            f"{r:.6g} m from the hull's axis, but the template's hull has D/2 = {radius_hull:g} m "
                            f"(they must agree to {_FAIRLEAD_TOLERANCE_M * 1e3:g} mm)")
        if on_surface and not -draft <= fairlead[2] <= 0.0:
            problems.append(f"{where} at z = {fairlead[2]:.6g} m is not on the template's hull: -draft = {-draft:g} m "
                            "<= z <= 0")
        placed.append((m, anchor, fairlead))
    if problems:
        raise MoorDynConversionError(
            f"{src}: its fairleads and anchors do not fit the template {template_path} ("
            + (f"hull diameter {hull.diameter_m:g} m, " if on_surface else "a members hull, ")
            + f"draft {draft:g} m; water depth {depth:g} m from the file):\n  "
            + "\n  ".join(problems)
            + "\nGive a template (--template) whose hull matches the file's fairleads: a system file with "
            "hull.diameter_m = 2 x the fairlead radius and hull.draft_m at or below the deepest fairlead"
            + (f"; or, as they are off the surface by at most {max(radius_off):.3g} m, snap_fairleads_m >= that to "
               "move them radially onto it" if radius_off and max(radius_off) <= 0.01 * radius_hull else ""))

    # line types: MoorDyn's, in the order the lines use them; a template type of the same name
    # and the same MoorDyn properties lends its values (mbl_N, drag_diameter_m)
    template_types = template_data.get("line_types", {}) if isinstance(template_data.get("line_types"), dict) else {}
    type_names: dict[str, str] = {}
    line_types: dict[str, dict] = {}
    taken: set = set()
    for m in moorings:
        for line_id in m.line_ids:
            md_name = md.lines[line_id - 1].line_type
            if md_name in type_names:
                continue
            name = _unique(_toml_bare(md_name), taken)
            type_names[md_name] = name
            table = _line_type_table(md.line_type(md_name))
            theirs = template_types.get(name)
            view = _moordyn_view(theirs) if isinstance(theirs, dict) else None
            if view is not None and _same(view, table):
                table = {k: theirs[k] for k in _TYPE_KEYS if k in theirs}
                kept = [k for k in ("mbl_N", "drag_diameter_m") if k in theirs]
                if kept:
                    notes.append(f"line type {name!r} has the MoorDyn values of the template's line type of that "
                                 f"name, whose {' and '.join(kept)} (not in MoorDyn) it takes")
            line_types[name] = table

    compositions: dict[str, dict] = {}
    layout_lines = []
    for n, (m, anchor, fairlead) in enumerate(placed, 1):
        comp = {"segments": [
            {"line_type": type_names[md.lines[line_id - 1].line_type], "length_m": float(seg.line_type.length_m),
             "elements": int(seg.n_elements)} for line_id, seg in zip(m.line_ids, m.composition.segments)]}
        if m.composition.joints:
            comp["joints"] = [{k: v for k, v in (("mass_kg", j.mass_kg), ("volume_m3", j.volume_m3),
                                                 ("drag_area_m2", j.drag_area_m2), ("added_mass_kg", j.added_mass_kg))
                               if v != 0.0} for j in m.composition.joints]
        name = next((k for k, v in compositions.items() if v == comp), None)
        if name is None:
            name = f"line{n}"
            compositions[name] = comp
        layout_lines.append({"composition": name, "fairlead_m": list(fairlead), "anchor_m": list(anchor)})

    d = seabed_diameter_m(moorings[0].composition)
    k_bot = _option_number(md, "kBot", MOORDYN_DEFAULT_KBOT_PA_M, "seabed stiffness, Pa/m")
    c_bot = _option_number(md, "cBot", MOORDYN_DEFAULT_CBOT_PA_S_M, "seabed damping, Pa s/m")
    friction = md.option("FrictionCoefficient", 0.0)
    if friction not in (0, 0.0):
        notes.append(f"the file's FrictionCoefficient = {friction!r} is not carried: seabed friction 0")

    env = dict(template_data["environment"])
    env.update(depth_m=depth, rho_kg_m3=rho, g_m_s2=g)
    data = {"title": _import_title(md)}
    data["environment"] = {k: env[k] for k in ("depth_m", "rho_kg_m3", "g_m_s2", "sea", "current") if k in env}
    data["hull"] = template_data["hull"]
    data["line_types"] = line_types
    data["compositions"] = compositions
    data["layout"] = {"seabed": {"stiffness_N_m2": k_bot * d, "damping_N_s_m2": c_bot * d, "friction": 0.0},
                      "lines": layout_lines}
    data["analysis"] = template_data["analysis"]
    cases = _template_cases(template_data, len(layout_lines), notes)
    if cases:
        data["cases"] = cases
    header = _import_header(md, template_path, d, k_bot, c_bot, notes)
    inline = [f"compositions.{name}.segments" for name in compositions]
    inline += [f"compositions.{name}.joints" for name in compositions if "joints" in compositions[name]]
    text = toml_text(data, header, inline_lists=inline)
    try:
        loads_system(text, f"<import of {src}>")
    except SystemFileError as err:
        raise MoorDynConversionError(f"{src}: the system file made from it (with the template {template_path}) does "
                                     f"not validate:\n" + "\n".join(f"  {p}" for p in err.problems)) from None
    return text


def _template_cases(data: dict, n_lines: int, notes: list) -> dict:
    """The template's cases that fit n_lines lines (those naming another line are left out, noted)."""
    cases = data.get("cases")
    if not isinstance(cases, dict):
        return {}
    out = {}
    for name, case in cases.items():
        named = list(case.get("remove_lines", [])) if isinstance(case, dict) else []
        if isinstance(case, dict) and "break_line" in case:
            named.append(case["break_line"])
        removed = case.get("remove_lines", []) if isinstance(case, dict) else []
        if any(not isinstance(k, int) or not 1 <= k <= n_lines for k in named) or len(removed) >= n_lines:
            notes.append(f"the template's case {name!r} is left out: it names lines {named} (this file has "
                         f"{n_lines} mooring lines)")
            continue
        out[name] = case
    return out


def _import_title(md: MoorDynInput) -> str:
    first = next((row.strip() for row in md.title.splitlines() if row.strip()), "")
    return f"imported from the MoorDyn file {md.source}" + (f": {first}" if first else "")


def _import_header(md, template_path, d, k_bot, c_bot, notes) -> str:
    rows = [
        f"System file made from the MoorDyn input file {md.source} by moorcosim.orchestrator.formats.system_moordyn.",
        "From the MoorDyn file: the line types (cd_tangential = pi CdAx, ca_tangential = CaAx; MoorDyn's BA/-zeta",
        "has no counterpart and is left out), the compositions (one segment per MoorDyn line, anchor first;",
        "joints from the free points: added_mass_kg = Ca rho V), the lines' fairleads and anchors (earth frame),",
        "environment.depth_m / rho_kg_m3 / g_m_s2 (WtrDpth, rho, g; MoorDyn's defaults when absent) and the",
        f"seabed: stiffness_N_m2 = kBot d, damping_N_s_m2 = cBot d with kBot = {k_bot!r} Pa/m, cBot = {c_bot!r} Pa s/m",
        f"and d = {d!r} m, the diameter of line 1's bottom segment (MoorDyn's kBot, cBot are per unit area); friction 0.",
        f"From the template {template_path}: the sea, the current, the hull, the analysis settings and the cases.",
    ]
    rows += [f"Note: {n}" for n in notes]
    return "\n".join(rows)


def import_moordyn(path, out_path, template=None, columns: str = "header", snap_fairleads_m: float = 0.0):
    """Read the MoorDyn file ``path`` (``columns`` as :func:`~.moordyn_file.read_moordyn`), write the
    system file of :func:`moordyn_to_system_text` to ``out_path`` and return it loaded
    (:func:`~moorcosim.orchestrator.system.file.load_system`)."""
    from moorcosim.orchestrator.system.file import load_system

    md = read_moordyn(path, columns=columns)
    text = moordyn_to_system_text(md, template, snap_fairleads_m=snap_fairleads_m)
    out_path = Path(out_path)
    out_path.write_text(text, encoding="utf-8")
    return load_system(out_path)
