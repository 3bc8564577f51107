"""RAFT designs as system files: ``moorcosim import-raft FILE.yaml --out SYSTEM.toml``.

A RAFT design (WISDEM/RAFT's YAML, read by :mod:`.raft_design` as RAFT e6cb69e and MoorPy read it)
becomes a system file with a hull of members (:mod:`moorcosim.orchestrator.system.hulls`): the platform
members and the tower with their shells, ballast and caps (the hull's mass is summed from them by
:mod:`moorcosim.fmus.hull.mass_properties`), the rotor-nacelle assembly as a point mass, the yaw
stiffness, the mooring as line types, compositions and lines at rest, one case per case row with a
JONSWAP sea, and moorcosim's own analysis settings. Every value has a comment naming its RAFT field;
``docs/import-raft.md`` has the mapping and what is refused. The text is checked by
:func:`~moorcosim.orchestrator.system.file.loads_system` before it is returned.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from moorcosim.orchestrator.formats.raft_design import (
    RAFT_COMMIT,
    RaftImportError,
    Reader,
    case_tables,
    hull_tables,
    mooring_tables,
)

__all__ = ["RaftImportError", "add_import_raft_parser", "import_raft", "import_raft_command", "raft_to_system_text"]

#: RAFT's g and water density when the design has none (raft_fowt.py: site.g, site.rho_water)
RAFT_G_M_S2, RAFT_RHO_KG_M3 = 9.81, 1025.0
#: moorcosim's choices, not RAFT's (a frequency-domain model): value, comment
ANALYSIS = {"macro_step_s": (0.1, "the hull's RK4 step = the coupling step"),
            "line_step_s": (0.0125, "8 line steps per coupling step (extremes converge: docs/import-raft.md)"),
            "duration_s": (3600.0, "1 hour of statistics after the ramp"),
            "ramp_s": (200.0, "cosine taper of the wave loads"), "output_interval_s": (0.1, "every coupling step"),
            "elements": (20, "finite elements per line (shared by length among segments)"),
            "seed": (1, "of the random sea")}
N_COMPONENTS = 200
#: the seabed under the dynamic lines (MoorPy's is rigid): MoorDyn's kBot, cBot per unit area, times d
SEABED_KBOT_PA_M, SEABED_CBOT_PA_S_M = 3.0e6, 3.0e5


def raft_to_system_text(design, source: str = "<design>", rectangular_as_circular: bool = False):
    """(the system file's TOML text, the notes) of the RAFT design ``design`` (its parsed YAML), named
    ``source`` in messages and the header. ``rectangular_as_circular``: rectangular members become the
    circular members of the same outer, shell and inner section areas (:func:`.raft_design.hull_tables`),
    else they are refused.
    Raises :class:`RaftImportError`, also when the system file made does not validate."""
    from moorcosim.orchestrator.system.file import SystemFileError, loads_system

    rd = Reader(source)
    if not isinstance(design, dict):
        rd.fail("(the document)", design, "must be a RAFT design: a mapping with site, platform, mooring, cases")
    for key in ("array", "array_mooring", "turbines", "platforms", "moorings", "joints"):
        if key in design:
            rd.fail(key, "...", "a multibody or flexible structure (joints) is not supported" if key == "joints"
                    else "several FOWTs (an array) are not supported: import one FOWT's design")
    site, mooring = rd.table(design, "site"), rd.table(design, "mooring")
    sections, masses, yaw = hull_tables(rd, design, rectangular_as_circular)
    site_depth = rd.real("site.water_depth", rd.get(site, "water_depth", "site"), positive=True)
    depth = rd.real("mooring.water_depth", mooring.get("water_depth", site_depth), positive=True)
    if depth != site_depth:
        rd.notes.append(f"site.water_depth = {site_depth:g} m (RAFT's wave kinematics) differs from "
                        f"mooring.water_depth = {depth:g} m (the mooring's seabed): depth_m is the latter")
    rho = rd.real("site.rho_water", site.get("rho_water", RAFT_RHO_KG_M3), positive=True)
    g = rd.real("site.g", site.get("g", RAFT_G_M_S2), positive=True)
    if rd.real("mooring.rho", mooring.get("rho", mooring.get("water_density", rho))) != rho:
        rd.notes.append(f"the mooring's water density differs from site.rho_water = {rho:g}: rho_kg_m3 is the latter")
    types, compositions, lines = mooring_tables(rd, mooring, depth, ANALYSIS["elements"][0])
    cases = case_tables(rd, rd.table(design, "cases"))
    first_type = compositions[lines[0][0][1]][0]["segments"][0]["line_type"]
    seabed_d = next(v for k, v, _ in types[first_type] if k == "diameter_m")

    out = [f"# {row}" for row in _header(source, rd.notes)] + [""]
    out.append(_line("title = " + _toml(f"{design.get('name', Path(source).stem)} (RAFT design {Path(source).name})"),
                     "name"))
    _section(out, "[environment]", "RAFT: site, mooring", [
        ("depth_m", depth, "mooring.water_depth" if "water_depth" in mooring else "site.water_depth"),
        ("rho_kg_m3", rho, "site.rho_water" + ("" if "rho_water" in site else " (RAFT's default)")),
        ("g_m_s2", g, "site.g" + ("" if "g" in site else " (absent: RAFT's 9.81, raft_fowt.py)"))])
    _section(out, "[environment.sea]", f"{cases[0][1]}, the first case a system file can hold",
             [(k[4:], v, c) for k, v, c in cases[0][2] if k.startswith("sea.")]
             + [("n_components", N_COMPONENTS, "moorcosim's choice")])
    _section(out, "[environment.current]", "RAFT's cases have a current only with current_speed in cases.keys",
             [("speed_m_s", 0.0, "none"), ("heading_deg", 0.0, "(none)")])
    _section(out, "[hull]", "RAFT: platform, turbine; the mass is summed from the members and point masses", [
        ("kind", "members", "RAFT's members, strip theory"),
        ("added_stiffness", [[yaw if i == j == 5 else 0.0 for j in range(6)] for i in range(6)],
         f"platform.yaw_stiffness = {yaw:g} N m/rad in [6][6] (yaw)")])
    for header, comment, rows in [("[[hull.members]]", c, r) for c, r in sections] + \
            [("[[hull.point_masses]]", c, r) for c, r in masses]:
        _section(out, header, comment, rows)
    for name, rows in types.items():
        _section(out, f"[line_types.{_key(name)}]", "RAFT mooring.line_types (MoorPy)", rows)
    for name, (comp, comment) in compositions.items():
        _section(out, f"[compositions.{_key(name)}]", comment, [(k, v, "RAFT's lengths; elements: moorcosim's" if
                                                                  k == "segments" else "free points: mass, volume")
                                                                 for k, v in comp.items()])
    _section(out, "[layout.seabed]", "moorcosim's choice (MoorPy's seabed is rigid): MoorDyn's defaults", [
        ("stiffness_N_m2", round(SEABED_KBOT_PA_M * seabed_d, 6), f"kBot 3e6 Pa/m x d = {seabed_d:g} m (line 1)"),
        ("damping_N_s_m2", round(SEABED_CBOT_PA_S_M * seabed_d, 6), "cBot 3e5 Pa s/m x d"),
        ("friction", 0.0, "MoorPy's default: none")])
    for rows in lines:
        _section(out, "[[layout.lines]]", "", rows)
    _section(out, "[analysis]", "moorcosim's defaults, not RAFT's (a frequency-domain model)",
             [(k, v, c) for k, (v, c) in ANALYSIS.items()])
    for name, comment, rows in cases:
        _section(out, f"[cases.{name}]", comment, rows)
    text = "\n".join(out) + "\n"
    try:
        loads_system(text, f"<import of {source}>")
    except SystemFileError as error:
        raise RaftImportError(f"{source}: the system file made from it does not validate:\n"
                              + "\n".join(f"  {p}" for p in error.problems)) from None
    return text, tuple(rd.notes)


def _header(source: str, notes: list[str]) -> list[str]:
    return [f"System file imported from the RAFT design {source} by moorcosim import-raft",
            f"(moorcosim.orchestrator.formats.system_raft; the design read as RAFT {RAFT_COMMIT} and MoorPy read it).",
            "Each value's comment names its RAFT field; docs/import-raft.md has the mapping. Frame: RAFT's (z up",
            "from still water, the origin at the platform reference point); headings towards, from +x to +y.",
            "Not carried: aerodynamics (the wind is kept in the cases), potential flow (strip theory on every",
            "member), RAFT's frequency-domain settings."] + [f"Note: {n}" for n in notes]


def _key(name: str) -> str:
    return name if re.fullmatch(r"[A-Za-z0-9_\-]+", name) else json.dumps(name)


def _toml(value) -> str:
    """A value as TOML (numbers, strings, lists, inline tables; a list of several lists or tables a row each)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return str(int(value)) if isinstance(value, (int, np.integer)) else repr(float(value))
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_toml(v)}" for k, v in value.items()) + " }" if value else "{}"
    if len(value) > 1 and isinstance(value[0], (list, dict)):
        return "[\n" + "".join(f"  {_toml(v)},\n" for v in value) + "]"
    return "[" + ", ".join(_toml(v) for v in value) + "]"


def _line(text: str, comment: str) -> str:
    first, newline, rest = text.partition("\n")
    return (f"{first:<42} # {comment}" if comment else first) + newline + rest


def _section(out: list, header: str, comment: str, rows: list) -> None:
    out += ["", _line(header, comment)] + [_line(f"{key} = {_toml(value)}", c) for key, value, c in rows]


def import_raft(path, out_path, rectangular_as_circular: bool = False):
    """Read the RAFT design at ``path`` (YAML), write its system file to ``out_path``; return (the
    :class:`~moorcosim.orchestrator.system.file.System` loaded from it, the notes)."""
    import yaml

    from moorcosim.orchestrator.system.file import load_system

    try:
        design = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise RaftImportError(f"{path}: cannot be read ({error})") from None
    except yaml.YAMLError as error:
        raise RaftImportError(f"{path}: is not valid YAML ({' '.join(str(error).split())})") from None
    text, notes = raft_to_system_text(design, str(path), rectangular_as_circular)
    Path(out_path).write_text(text, encoding="utf-8")
    return load_system(out_path), notes


def add_import_raft_parser(subparsers):
    """Add ``import-raft`` to an argparse ``subparsers`` object; returns its parser."""
    im = subparsers.add_parser("import-raft", help="a system file from a RAFT design (YAML)")
    im.add_argument("file", help="RAFT design file (YAML), e.g. OC3spar.yaml")
    im.add_argument("--out", required=True, help="system file to write (TOML)")
    im.add_argument("--rectangular-as-circular", action="store_true",
                    help="replace rectangular members by circular ones of the same outer, shell and inner section "
                         "areas (default: refuse them)")
    im.set_defaults(run=import_raft_command)
    return im


def import_raft_command(args) -> int:
    """``moorcosim import-raft``: the system file's path on stdout, the notes on stderr; a bad design
    raises RaftImportError (a ValueError: one line from the command line, exit 2)."""
    import sys

    system, notes = import_raft(args.file, args.out, args.rectangular_as_circular)
    print(args.out)
    for note in notes:
        print(f"moorcosim import-raft: note: {note}", file=sys.stderr)
    print(f"{len(system.hull.members)} members (heading copies included), {len(system.layout.lines)} lines, "
          f"{len(system.cases)} cases", file=sys.stderr)
    return 0
