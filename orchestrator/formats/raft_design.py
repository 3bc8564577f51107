"""Reading a RAFT design (WISDEM/RAFT's YAML) as RAFT e6cb69e and MoorPy read it, into the rows of
system-file tables: each row is (our key, its value in SI units, a comment naming the RAFT field).

:mod:`.system_raft` assembles the rows into a system file (``moorcosim import-raft``); the mapping, field
by field, is in ``docs/import-raft.md``. Everything here raises :class:`RaftImportError` for a design
the system file cannot hold, naming the file, the key path (lists 1-based: ``platform.members[3].type``),
the value and what is allowed; what is carried in part or left out is added to :attr:`Reader.notes`.
Positions are RAFT's: earth frame at rest, z up from still water, the origin at the platform reference
point; angles in degrees, headings towards, from +x to +y (RAFT's and ours).
"""
from __future__ import annotations

import math
import re

import numpy as np

__all__ = ["RAFT_COMMIT", "RaftImportError", "Reader", "case_tables", "hull_tables", "jonswap_gamma", "mooring_tables"]

RAFT_COMMIT = "e6cb69e"
#: RAFT's defaults (raft_member.py's getFromDict defaults; platform.dlsMax, raft_fowt.py)
MEMBER_DEFAULTS = {"t": 0.0, "rho_shell": 8500.0, "rho_fill": 1025.0, "Cd": 0.6, "Ca": 0.97, "CdEnd": 0.6,
                   "CaEnd": 0.6, "dlsMax": 5.0}
#: the longest strip, m (moorcosim's): ours are laid evenly over the wetted length, across the stations (RAFT
#: lays its dlsMax strips within each station segment), so a step or a taper needs short ones
MAX_STRIP_M = 1.0
_CASE_KEYS = ("wind_speed", "wind_heading", "turbulence", "turbine_status", "yaw_misalign", "wave_spectrum",
              "wave_period", "wave_height", "wave_heading", "wave_gamma", "current_speed", "current_heading")
_LEFT_OUT_SPECTRA = {"unit": "a white spectrum of 1 m^2/(rad/s)", "constant": "a white spectrum of wave_height",
                     "none": "still water", "still": "still water"}
_PLATFORM_KEYS = ("members", "yaw_stiffness", "dlsMax", "additional_effects")
_TURBINE_KEYS = ("mRNA", "IxRNA", "IrRNA", "xCG_RNA", "hHub", "overhang", "shaft_tilt", "shaft_toe", "rRNA",
                 "nrotors", "tower", "nacelle")


class RaftImportError(ValueError):
    """A RAFT design that cannot become a system file; the message names the file and the key path."""


def _clean(x) -> float:
    """A computed value as written: 12 significant digits (no 107.99999999999999)."""
    return float(f"{float(x):.12g}")


def _old_type(kind) -> bool:
    """A member type as RAFT wrote it before a2816bb (2025): 1 a turbine member, 2 or more a substructure one."""
    return isinstance(kind, int) and not isinstance(kind, bool) and kind >= 1


class Reader:
    """Reads one design's values; :meth:`fail` raises RaftImportError naming ``source`` and the key path."""

    def __init__(self, source: str):
        self.source, self.notes = source, []

    def fail(self, path: str, value, allowed: str):
        shown = repr(value) if len(repr(value)) <= 80 else repr(value)[:77] + "..."
        raise RaftImportError(f"{self.source}: {path} = {shown}: {allowed}")

    def get(self, table, key: str, path: str, default=None):
        """``table[key]``, or ``default``; missing without a default is an error (RAFT requires it)."""
        if not isinstance(table, dict):
            self.fail(path or "(the document)", table, "must be a mapping (a YAML section of keys)")
        if key not in table and default is None:
            raise RaftImportError(f"{self.source}: {path + '.' if path else ''}{key}: missing (RAFT requires it)")
        return table.get(key, default)

    def table(self, parent, key: str, path: str = "") -> dict:
        value = self.get(parent, key, path)
        if not isinstance(value, dict):
            self.fail(f"{path}.{key}".lstrip("."), value, "must be a mapping (a YAML section of keys)")
        return value

    def tables(self, parent, key: str, path: str) -> list[dict]:
        value = self.get(parent, key, path)
        if not isinstance(value, list) or not value or not all(isinstance(v, dict) for v in value):
            self.fail(f"{path}.{key}", value, "must be a list of one or more mappings")
        return value

    def real(self, path: str, value, low: float | None = None, positive: bool = False) -> float:
        """A finite number; a numeric string too (YAML 1.1 reads ``1e8`` as one; RAFT's float() takes it)."""
        try:
            x = float(value) if isinstance(value, (int, float, str)) and not isinstance(value, bool) else math.nan
        except ValueError:
            x = math.nan
        if not math.isfinite(x) or (low is not None and x < low) or (positive and not x > 0.0):
            self.fail(path, value, "must be a finite number" + (" > 0" if positive else f" >= {low:g}"
                                                                  if low is not None else ""))
        return x

    def reals(self, path: str, value, n: int | None = None, low: float | None = None) -> list[float]:
        if not isinstance(value, list) or not value or (n is not None and len(value) != n):
            self.fail(path, value, f"must be a list of {n or 'one or more'} numbers")
        return [self.real(f"{path}[{i + 1}]", v, low) for i, v in enumerate(value)]

    def per(self, path: str, value, n: int, low: float | None = 0.0):
        """One number (kept as one) or n numbers (RAFT's getFromDict with shape=n)."""
        return self.reals(path, value, n, low) if isinstance(value, list) else self.real(path, value, low)


def _member(rd: Reader, mi, path: str, rect_as_circ: bool, dls: float) -> list[tuple]:
    """The rows (key, value, comment) of the ``[[hull.members]]`` of RAFT member ``mi`` (raft_member.py)."""
    name, kind = str(rd.get(mi, "name", path)), rd.get(mi, "type", path)
    if kind == "beam":
        rd.fail(f"{path}.type", kind, "a flexible member (with joints) is not supported: the hull is one rigid body")
    if kind != "rigid" and not _old_type(kind):
        rd.fail(f"{path}.type", kind, "must be 'rigid' (or, as in RAFT files before a2816bb (2025), a whole number: 1 "
                "a turbine member, 2 or more a substructure member, all rigid); 'beam' (flexible) is not supported")
    a, b = (rd.reals(f"{path}.{k}", rd.get(mi, k, path), 3) for k in ("rA", "rB"))
    length = math.dist(a, b)
    if not length > 0.0:
        rd.fail(f"{path}.rB", b, "must differ from rA (a member has a length)")
    st = rd.reals(f"{path}.stations", rd.get(mi, "stations", path))
    n = len(st)
    if n < 2 or st != sorted(st) or st[-1] == st[0]:
        rd.fail(f"{path}.stations", st, "must be 2 or more ascending values, the last above the first (RAFT maps "
                "them linearly onto the member, the first at rA, the last at rB)")
    scale = length / (st[-1] - st[0])                          # RAFT: (st - st[0]) / (st[-1] - st[0]) * l

    def metres(values, origin):
        return [_clean((v - origin) * scale) for v in values] if isinstance(values, list) else \
            _clean((values - origin) * scale)

    shape = str(rd.get(mi, "shape", path))
    rect = shape[:1].lower() == "r"
    t = rd.per(f"{path}.t", mi.get("t", MEMBER_DEFAULTS["t"]), n)
    caps = rd.reals(f"{path}.cap_stations", mi["cap_stations"]) if mi.get("cap_stations") else []
    holes = rd.get(mi, "cap_d_in", path) if caps else None
    if shape[:1].lower() == "c":
        d = rd.per(f"{path}.d", rd.get(mi, "d", path), n)
        holes = rd.per(f"{path}.cap_d_in", holes, len(caps)) if caps else None
    elif rect:
        gamma = rd.real(f"{path}.gamma", mi.get("gamma", 0.0))
        if not rect_as_circ or gamma != 0.0:
            rd.fail(f"{path}.shape", shape, "a rectangular member is not supported (moorcosim's members are circular)"
                    + (f"; and its twist gamma = {gamma:g} deg is not carried" if gamma != 0.0 else
                       "; rectangular_as_circular (--rectangular-as-circular) replaces it by the circular member of "
                       "the same outer, shell and inner section areas (docs/import-raft.md)"))
        d, t, holes = _equivalent_circle(rd, path, mi, n, t, holes, len(caps))
        rd.notes.append(f"{path} ({name}): rectangular, replaced by the circular member of the same outer, shell and "
                        "inner section areas (the same displacement, shell and ballast mass) at each station")
    else:
        rd.fail(f"{path}.shape", shape, "must be 'circ' (circular; RAFT reads the first letter)")
    rows = [("name", name, f"{path}.name"), ("end_a_m", a, "rA"), ("end_b_m", b, "rB"),
            ("stations_m", metres(st, st[0])[:-1] + [_clean(length)], f"stations {st} mapped onto 0..|rB - rA|"),
            ("diameters_m", d, "d" + (" (the circle of the same area)" if rect else ""))]
    for key, ours in (("Ca", "ca"), ("Cd", "cd"), ("CaEnd", "ca_end"), ("CdEnd", "cd_end")):
        value = mi.get(key, MEMBER_DEFAULTS[key])
        if isinstance(value, list) and value and all(isinstance(v, list) for v in value):   # (p1, p2) per station
            pairs = [rd.reals(f"{path}.{key}[{i + 1}]", v, 2) for i, v in enumerate(value)]
            if any(p != q for p, q in pairs):
                rd.fail(f"{path}.{key}", value, "must be one coefficient per station (p1 = p2): the members here "
                        "are circular")
            value = [p for p, _ in pairs]
        rows.append((ours, rd.per(f"{path}.{key}", value, n), key + ("" if key in mi else " (RAFT's default)")))
    low, high = sorted((a[2], b[2]))
    wet = length if high <= 0.0 else 0.0 if low >= 0.0 else length * -low / (high - low)
    strip = min(rd.real(f"{path}.dlsMax", mi.get("dlsMax", dls), positive=True), MAX_STRIP_M)
    rows.append(("n_strips", math.ceil(wet / strip - 1e-9) if wet > 0.0 else 0,
                 f"{wet:.6g} m wet at rest / {strip:g} m (dlsMax, at most {MAX_STRIP_M:g} m)" if wet > 0.0 else
                 "above still water: no water loads"))
    headings = mi.get("heading", 0.0)
    headings = rd.reals(f"{path}.heading", headings) if isinstance(headings, list) else \
        [rd.real(f"{path}.heading", headings)]
    if headings != [0.0]:
        rows.append(("headings_deg", headings, "heading: copies turned about z"))
    rows += [("shell_thickness_m", t, "t" + (" (the same shell area)" if rect else "")),
             ("shell_density_kg_m3", rd.real(f"{path}.rho_shell", mi.get("rho_shell", MEMBER_DEFAULTS["rho_shell"]),
                                             0.0), "rho_shell")]
    fill = rd.per(f"{path}.l_fill", mi.get("l_fill", 0.0), n - 1)
    if np.any(np.asarray(fill) > 0.0):
        rows += [("fill_length_m", metres(fill, 0.0), "l_fill, in the stations' unit"),
                 ("fill_density_kg_m3", rd.per(f"{path}.rho_fill", mi.get("rho_fill", MEMBER_DEFAULTS["rho_fill"]),
                                               n - 1), "rho_fill" + ("" if "rho_fill" in mi else " (RAFT's default)"))]
    if caps:
        rows += [("cap_stations_m", metres(caps, st[0]), "cap_stations, in the stations' unit"),
                 ("cap_thickness_m", rd.per(f"{path}.cap_t", rd.get(mi, "cap_t", path), len(caps)), "cap_t"),
                 ("cap_inner_diameter_m", holes, "cap_d_in")]
    for key, why in (("MCF", "the MacCamy-Fuchs correction is not applied"),
                     ("Cd_q", "axial drag per unit length is not modelled"),
                     ("Ca_q", "axial added mass per unit length is not modelled")):
        if mi.get(key) not in (None, False, 0, 0.0):
            rd.notes.append(f"{path}.{key} ({name}) = {mi[key]!r}: {why}")
    return rows


def _equivalent_circle(rd: Reader, path: str, mi: dict, n: int, t, holes, n_caps: int) -> tuple:
    """(diameters, thicknesses, cap hole diameters) of the circular member with, at each station, the
    rectangle's outer area a b and shell area a b - (a - 2t)(b - 2t), hence its inner area; a cap's hole
    has the area of the rectangular hole [a, b]."""
    sides = rd.get(mi, "d", path)
    sides = [sides] * n if isinstance(sides, list) and len(sides) == 2 and not isinstance(sides[0], list) else sides
    if not isinstance(sides, list) or len(sides) != n:
        rd.fail(f"{path}.d", sides, f"must be one pair of side lengths [a, b] or {n} pairs (one per station)")
    sides = [rd.reals(f"{path}.d[{i + 1}]", s, 2, 0.0) for i, s in enumerate(sides)]
    walls = t if isinstance(t, list) else [t] * n
    d = [_clean(math.sqrt(4.0 * p * q / math.pi)) for p, q in sides]
    inner = [max(p - 2 * w, 0.0) * max(q - 2 * w, 0.0) for (p, q), w in zip(sides, walls)]
    t_eq = [_clean((dd - math.sqrt(4.0 * s / math.pi)) / 2.0) for dd, s in zip(d, inner)]
    if n_caps:
        holes = holes if isinstance(holes, list) and holes and isinstance(holes[0], list) else [holes] * n_caps
        if len(holes) != n_caps:
            rd.fail(f"{path}.cap_d_in", holes, f"must be {n_caps} pairs [a, b] (one per cap)")
        holes = [_clean(math.sqrt(4.0 * p * q / math.pi)) for p, q in
                 (rd.reals(f"{path}.cap_d_in[{i + 1}]", h, 2, 0.0) for i, h in enumerate(holes))]
    return d, t_eq, holes


def _rna(rd: Reader, turbine: dict) -> list[tuple]:
    """The rows of the rotor-nacelle assembly's ``[[hull.point_masses]]`` (raft_rotor.py at zero yaw: the
    shaft axis q from shaft_tilt and shaft_toe, the CG xCG_RNA along it from the RNA reference point on
    the tower axis at hHub - q_z overhang; IxRNA about q, IrRNA about the axes across it)."""
    p = "turbine"
    if rd.real(f"{p}.nrotors", turbine.get("nrotors", 1)) != 1:
        rd.fail(f"{p}.nrotors", turbine["nrotors"], "must be 1: a hull with several rotors is not supported")
    tilt, toe = (math.radians(rd.real(f"{p}.{k}", turbine.get(k, 0.0))) for k in ("shaft_tilt", "shaft_toe"))
    q = np.array([math.cos(toe) * math.cos(tilt), math.sin(toe) * math.cos(tilt), math.sin(tilt)])
    overhang, x_cg = (rd.real(f"{p}.{k}", rd.get(turbine, k, p)) for k in ("overhang", "xCG_RNA"))
    ref = np.array(rd.reals(f"{p}.rRNA", turbine["rRNA"], 3) if "rRNA" in turbine else [0.0, 0.0, 0.0])
    if "hHub" in turbine:
        ref[2] = rd.real(f"{p}.hHub", turbine["hHub"]) - q[2] * overhang
    if ref[2] + q[2] * overhang < 0.0:
        rd.fail(f"{p}.hHub", turbine.get("hHub", ref[2]), "an underwater rotor (a current turbine) is not supported")
    mass, i_x, i_r = (rd.real(f"{p}.{k}", rd.get(turbine, k, p), 0.0) for k in ("mRNA", "IxRNA", "IrRNA"))
    tensor = i_r * np.eye(3) + (i_x - i_r) * np.outer(q, q)
    return [("name", "rna", "the rotor-nacelle assembly, zero yaw"), ("mass_kg", mass, "turbine.mRNA"),
            ("position_m", [_clean(v) for v in ref + x_cg * q], "hHub, overhang, shaft_tilt, xCG_RNA along the shaft"),
            ("inertia_kg_m2", [_clean(tensor[i, j]) for i, j in ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))],
             "IxRNA about the shaft, IrRNA across it")]


def _line_type(rd: Reader, t: dict, path: str) -> list[tuple]:
    """The rows of a ``[line_types.<name>]`` from MoorPy's line type (System.parseYAML; defaults 0)."""
    rows = [(ours, rd.real(f"{path}.{key}", rd.get(t, key, path), positive=True), comment) for ours, key, comment in (
        ("mass_per_length_kg_m", "mass_density", f"{path}.mass_density"), ("ea_N", "stiffness", "stiffness"),
        ("diameter_m", "diameter", "diameter: volume-equivalent (MoorPy's d_vol)"))]
    rows.append(("bending_stiffness_N_m2", 0.0, "none in MoorPy"))
    for ours, key, factor in (("cd_normal", "transverse_drag", 1.0), ("cd_tangential", "tangential_drag", math.pi),
                              ("ca_normal", "transverse_added_mass", 1.0),
                              ("ca_tangential", "tangential_added_mass", 1.0)):
        rows.append((ours, _clean(factor * rd.real(f"{path}.{key}", t.get(key, 0.0), 0.0)),
                     key if factor == 1.0 else f"pi x {key} (MoorPy's CdAx is on pi d)"))
    mbl = rd.real(f"{path}.breaking_load", t.get("breaking_load", 0.0), 0.0)
    return rows + ([("mbl_N", mbl, "breaking_load")] if mbl > 0.0 else [])


def _point_kind(rd: Reader, path: str, value) -> str:
    """'fixed', 'vessel' or 'free': MoorPy's reading of a point's type (substrings of it, lower case)."""
    kind = str(value).lower()
    found = [out for words, out in ((("anch", "fix"), "fixed"), (("fair", "ves"), "vessel"), (("con", "free"), "free"))
             if any(w in kind for w in words)]
    if "body" in kind or not found:
        rd.fail(path, value, "must be 'fixed' (an anchor), 'vessel' (a fairlead on the platform) or 'free' (a joint)"
                + ("; a point on a MoorPy body (several bodies) is not supported" if "body" in kind else ""))
    return found[0]


def mooring_tables(rd: Reader, m: dict, depth: float, elements: int) -> tuple[dict, dict, list]:
    """(line types, compositions, layout lines) of RAFT's ``mooring`` section (MoorPy's YAML): each line
    from a vessel point through free points (each joining two lines) to a fixed point, anchor first."""
    p = "mooring"
    if m.get("file"):
        rd.fail(f"{p}.file", m["file"], "a MoorDyn file as the mooring is not read here: import it with moorcosim "
                "import-moordyn --template on this import")
    types = {str(rd.get(t, "name", f"{p}.line_types[{i}]")): _line_type(rd, t, f"{p}.line_types[{i}]")
             for i, t in enumerate(rd.tables(m, "line_types", p), 1)}
    points, ends = {}, {}
    for i, pt in enumerate(rd.tables(m, "points", p), 1):
        pp = f"{p}.points[{i}]"
        name = str(rd.get(pt, "name", pp))
        points[name] = (pp, _point_kind(rd, f"{pp}.type", rd.get(pt, "type", pp)),
                        rd.reals(f"{pp}.location", rd.get(pt, "location", pp), 3), pt)
        ends[name] = []
    raw = rd.tables(m, "lines", p)
    lengths = []
    for i, line in enumerate(raw, 1):
        lp = f"{p}.lines[{i}]"
        for key in ("endA", "endB"):
            if str(rd.get(line, key, lp)) not in points:
                rd.fail(f"{lp}.{key}", line[key], f"must name a point of {p}.points ({', '.join(points)})")
            ends[str(line[key])].append(i)
        if str(rd.get(line, "type", lp)) not in types:
            rd.fail(f"{lp}.type", line["type"], f"must name a line type of {p}.line_types ({', '.join(types)})")
        lengths.append(rd.real(f"{lp}.length", rd.get(line, "length", lp), positive=True))
    compositions, layout, used = {}, [], set()
    for start in (name for name in points if points[name][1] == "vessel"):
        for k in ends[start]:
            chain, joints, at = [], [], start
            while True:                                          # from the fairlead down to the anchor
                chain.append(k)
                at = str(raw[k - 1]["endB"] if str(raw[k - 1]["endA"]) == at else raw[k - 1]["endA"])
                where, kind, location, pt = points[at]
                if kind == "vessel":
                    rd.fail(f"{p}.lines[{k}].endA", raw[k - 1]["endA"], f"a line between two vessel points ({start} "
                            f"and {at}: a shared line) is not supported: a line runs from an anchor to one fairlead")
                if kind == "fixed":
                    break
                others = [j for j in ends[at] if j != k]
                if len(others) != 1:
                    rd.fail(f"{where}.name", at, f"a free point joining {len(ends[at])} lines is not supported (only a "
                            "joint between two segments of one line)")
                joints.insert(0, {ours: rd.real(f"{where}.{key}", pt[key], 0.0)
                                  for key, ours in (("mass", "mass_kg"), ("volume", "volume_m3")) if pt.get(key)})
                k = others[0]
            if abs(location[2] + depth) > 1e-6:
                rd.fail(f"{where}.location", location, f"an anchor must lie on the seabed, z = -{depth:g} m")
            used.update(chain)
            total = sum(lengths[j - 1] for j in chain)
            comp = {"segments": [{"line_type": str(raw[j - 1]["type"]), "length_m": lengths[j - 1],
                                  "elements": max(1, round(elements * lengths[j - 1] / total))}
                                 for j in reversed(chain)], **({"joints": joints} if joints else {})}
            label = str(raw[chain[0] - 1].get("name", ""))
            key = next((c for c, (v, _) in compositions.items() if v == comp), None)
            if key is None:
                key = base = re.sub(r"[^A-Za-z0-9_\-]", "_", label) or f"line{chain[0]}"
                for count in range(2, len(raw) + 2):
                    if key not in compositions:
                        break
                    key = f"{base}_{count}"
                compositions[key] = (comp, f"{p}.lines[{', '.join(map(str, chain))}] ({label}), anchor first")
            layout.append((min(chain), [("composition", key, f"RAFT line {label}"),
                                        ("fairlead_m", points[start][2], f"{points[start][0]} ({start}), at rest"),
                                        ("anchor_m", location, f"{where} ({at})")]))
    for i, line in enumerate(raw, 1):
        if i not in used:
            rd.fail(f"{p}.lines[{i}]", str(line.get("name", "")), "is not part of a line from an anchor (a fixed "
                    "point) to a fairlead (a vessel point): not supported")
    return types, compositions, [rows for _, rows in sorted(layout, key=lambda item: item[0])]


def jonswap_gamma(hs_m: float, tp_s: float) -> float:
    """RAFT's JONSWAP gamma without ``wave_gamma`` (helpers.JONSWAP, after IEC 61400-3; DNV-RP-C205's too):
    5 for Tp / sqrt(Hs) <= 3.6, 1 for >= 5, exp(5.75 - 1.15 Tp / sqrt(Hs)) between."""
    r = tp_s / math.sqrt(hs_m)
    return 5.0 if r <= 3.6 else 1.0 if r >= 5.0 else _clean(math.exp(5.75 - 1.15 * r))


def case_tables(rd: Reader, cases: dict) -> list[tuple[str, str, list]]:
    """(name, comment, rows) of each ``cases.data`` row with one JONSWAP sea of Hs > 0 (others: a note)."""
    keys, data = rd.get(cases, "keys", "cases"), rd.get(cases, "data", "cases")
    if not isinstance(keys, list) or not isinstance(data, list) or not data:
        rd.fail("cases", cases, "must hold keys (a list of names) and data (one or more rows)")
    if [k for k in keys if k not in _CASE_KEYS]:
        rd.notes.append(f"cases.keys {', '.join(str(k) for k in keys if k not in _CASE_KEYS)}: not carried")
    out, left_out = [], []
    for i, row in enumerate(data, 1):
        path = f"cases.data[{i}]"
        if not isinstance(row, list) or len(row) != len(keys):
            rd.fail(path, row, f"must be a list of {len(keys)} values, one per cases.keys")
        c = dict(zip(keys, row))
        spectrum = c.get("wave_spectrum", "JONSWAP")
        if any(isinstance(c.get(k), list) for k in ("wave_heading", "wave_height", "wave_period", "wave_spectrum")):
            left_out.append(f"{path} left out: several wave systems in one case (a system file has one sea)")
            continue
        if isinstance(spectrum, str) and spectrum in _LEFT_OUT_SPECTRA:
            left_out.append(f"{path} left out: wave_spectrum = {spectrum!r} ({_LEFT_OUT_SPECTRA[spectrum]}): a system "
                            "file's sea is a JONSWAP spectrum of Hs > 0")
            continue
        if spectrum != "JONSWAP":
            rd.fail(f"{path}.wave_spectrum", spectrum, "must be 'JONSWAP' (or one whose case is left out: 'unit', "
                    "'constant', 'none', 'still')")
        hs = rd.real(f"{path}.wave_height", rd.get(c, "wave_height", "cases.keys"), 0.0)
        if hs == 0.0:
            left_out.append(f"{path} left out: wave_height 0 is still water")
            continue
        tp = rd.real(f"{path}.wave_period", rd.get(c, "wave_period", "cases.keys"), positive=True)
        gamma = rd.real(f"{path}.wave_gamma", c.get("wave_gamma", 0.0), 0.0)
        rows = [("description", f"RAFT {path}: " + ", ".join(f"{k} {v}" for k, v in c.items()), ""),
                ("sea.spectrum", "jonswap", "wave_spectrum JONSWAP"), ("sea.hs_m", hs, "wave_height"),
                ("sea.tp_s", tp, "wave_period"),
                ("sea.gamma", gamma or jonswap_gamma(hs, tp), "wave_gamma" if gamma else
                 f"RAFT's default (no wave_gamma): IEC 61400-3 for Tp/sqrt(Hs) = {tp / math.sqrt(hs):.3g}"),
                ("sea.heading_deg", rd.real(f"{path}.wave_heading", c.get("wave_heading", 0.0)),
                 "wave_heading (towards, as ours)")]
        if "current_speed" in c:
            rows += [("current.speed_m_s", rd.real(f"{path}.current_speed", c["current_speed"], 0.0),
                      "current_speed at the surface, uniform here (RAFT: a power law, site.shearExp_water)"),
                     ("current.heading_deg", rd.real(f"{path}.current_heading", c.get("current_heading", 0.0)),
                      "current_heading (towards)")]
        if "wind_speed" in c:
            turbulence = c.get("turbulence", 0.0)
            try:
                turbulence = rd.real(f"{path}.turbulence", float(turbulence), 0.0)
            except (TypeError, ValueError):
                turbulence = str(turbulence)                     # an IEC class, e.g. "2B_NTM"
            misalign = rd.real(f"{path}.yaw_misalign", c.get("yaw_misalign", 0.0))
            rows += [("wind.speed_m_s", rd.real(f"{path}.wind_speed", c["wind_speed"], 0.0),
                      "wind_speed (kept; no aerodynamics)"),
                     ("wind.heading_deg", rd.real(f"{path}.wind_heading", c.get("wind_heading", 0.0)), "wind_heading"),
                     ("wind.turbulence", turbulence, "turbulence"),
                     ("wind.turbine_status", str(c.get("turbine_status", "operating")), "turbine_status"),
                     ("wind.yaw_misalign_deg", _clean((misalign + 180.0) % 360.0 - 180.0), "yaw_misalign")]
        out.append((f"case{i}", f"RAFT {path}", rows))
    if not out:
        rd.fail("cases.data", data, "has no row with a JONSWAP sea of Hs > 0, which a system file needs: "
                + "; ".join(left_out))
    rd.notes += left_out
    return out


def hull_tables(rd: Reader, design: dict, rect_as_circ: bool) -> tuple[list, list, float]:
    """(the ``[[hull.members]]`` (comment, rows) of the platform members and the tower, the
    ``[[hull.point_masses]]`` (comment, rows) of the rotor-nacelle assembly and the point inertias, the yaw
    stiffness N m/rad) of a design; ``rect_as_circ``: rectangular members as :func:`_equivalent_circle`
    (else they are refused)."""
    if isinstance(design.get("platform"), list):
        rd.fail("platform", "a list", "several platforms are not supported: one FOWT's platform")
    platform = rd.table(design, "platform")
    members = rd.tables(platform, "members", "platform")
    dls = rd.real("platform.dlsMax", platform.get("dlsMax", MEMBER_DEFAULTS["dlsMax"]), positive=True)
    sections = [(f"platform.members[{i}]", _member(rd, mi, f"platform.members[{i}]", rect_as_circ, dls))
                for i, mi in enumerate(members, 1)]
    masses = []
    turbine = design.get("turbine")
    if turbine is not None:
        towers = rd.table(design, "turbine").get("tower", [])
        towers = [towers] if isinstance(towers, dict) else towers
        if len(towers) > 1:
            rd.fail("turbine.tower", f"{len(towers)} towers", "must be one tower (one rotor)")
        sections += [("turbine.tower", _member(rd, t, "turbine.tower", rect_as_circ, dls)) for t in towers]
        masses.append(("turbine: mRNA, IxRNA, IrRNA", _rna(rd, turbine)))
        if turbine.get("nacelle"):
            rd.notes.append("turbine.nacelle left out: RAFT gives it hydrostatics only (its mass is in mRNA)")
        aero = [k for k in turbine if k not in _TURBINE_KEYS]
        if aero:
            rd.notes.append(f"turbine {', '.join(aero[:5])}{', ...' if len(aero) > 5 else ''}: aerodynamics and "
                            "control, not carried (no aerodynamics in moorcosim)")
    for i, effect in enumerate(platform.get("additional_effects") or [], 1):
        ep = f"platform.additional_effects[{i}]"
        if rd.get(effect, "type", ep) != "point_inertia":
            rd.fail(f"{ep}.type", effect["type"], "must be 'point_inertia' ('mean_load', a constant load, is not "
                    "supported)")
        moments = rd.reals(f"{ep}.moments_of_inertia", effect.get("moments_of_inertia", [0.0, 0.0, 0.0]))
        if len(moments) not in (3, 6):
            rd.fail(f"{ep}.moments_of_inertia", moments, "must be [Jxx, Jyy, Jzz] or [Jxx, Jyy, Jzz, Jxy, Jxz, Jyz]")
        masses.append((ep, [("name", f"additional_effects_{i}", ep),
                            ("mass_kg", rd.real(f"{ep}.mass", effect.get("mass", 0.0), 0.0), "mass"),
                            ("position_m", rd.reals(f"{ep}.location", effect.get("location", [0.0] * 3), 3),
                             "location"), ("inertia_kg_m2", moments, "moments_of_inertia, about the point")]))
    master = rd.real("platform.potModMaster", platform.get("potModMaster", 0))
    bem = [str(i) for i, mi in enumerate(members, 1) if master in (2, 3) or (master == 0 and mi.get("potMod"))]
    numbered = [str(i) for i, mi in enumerate(members, 1) if _old_type(mi.get("type"))]
    unused = [k for k in platform if k not in _PLATFORM_KEYS]
    if bem:
        rd.notes.append(f"platform.members[{', '.join(bem)}]: potential flow (BEM) in RAFT (potMod, potModMaster): "
                        "strip theory here")
    if numbered:
        rd.notes.append(f"platform.members[{', '.join(numbered)}].type: numbers, as RAFT wrote them before a2816bb "
                        "(2025; 1 a turbine member, 2 or more a substructure member): read as 'rigid'")
    if unused:
        rd.notes.append(f"platform {', '.join(unused)}: potential-flow (BEM) and solver settings, not used")
    yaw = rd.real("platform.yaw_stiffness", platform.get("yaw_stiffness", 0.0), 0.0)
    return sections, masses, yaw
