"""MoorDyn v2 input files in and out, and their mooring lines as :class:`LineComposition`.

The format (MoorDyn's docs, ``docs/inputs.rst``, and MoorDyn-C 2.7's reader, ``MoorDyn2.cpp``)
-------------------------------------------------------------------------------------------
A plain-text file of sections. A section starts at a *header line*: a line holding ``---`` and
one of the section's names (upper case, anywhere in the line); any other line holding ``---``
ends it. The lines before the first section are free text (the title). The sections, with the
names MoorDyn-C 2.7 accepts (v1 names included):

=========== ============================================================================
LINE TYPES  ``LINE TYPES``, ``LINE DICTIONARY``
ROD TYPES   ``ROD TYPES``, ``ROD DICTIONARY``
BODIES      ``BODIES``, ``BODY LIST``, ``BODY PROPERTIES``
RODS        ``RODS``, ``ROD LIST``, ``ROD PROPERTIES``
POINTS      ``POINTS``, ``POINT LIST``, ``POINT PROPERTIES``, ``CONNECTION PROPERTIES``,
            ``NODE PROPERTIES``
LINES       ``LINES``, ``LINE LIST``, ``LINE PROPERTIES``
OPTIONS     ``OPTIONS`` (so also ``SOLVER OPTIONS``): one ``value name [comment]`` a line
OUTPUTS     ``OUTPUT`` (so also ``OUTPUTS``): channel names, any number a line
=========== ============================================================================

A table section has a row of column names, a row of units (both skipped by MoorDyn) and then
one row per object, values separated by spaces; ``#`` starts a comment. The sections FAILURE,
SYROPE IC, CONTROL and EXTERNAL LOADS are kept as text (:attr:`MoorDynInput.extra_sections`),
and so is, with a warning, any other section that has content (MoorDyn ignores those).

Columns by name, not by position
--------------------------------
This reader maps every column by the name in its header row (case-insensitive, a trailing
``*`` ignored; accepted aliases in :data:`COLUMN_NAMES`, e.g. ``Diam``/``d``, ``Mass/m``/
``MassDen``, ``Node``/``ID``, ``NodeA``/``AttachA``, v1's ``Can Cat Cdn Cdt``). MoorDyn itself
reads by *position* (MoorDyn-C 2.7 and MoorDyn-F alike: the header row is never read), so a file
whose columns are named in another order than MoorDyn v2's (:data:`MOORDYN_COLUMN_ORDER`) is run
by MoorDyn with other values than its names say. Several of MoorDyn's own test files do that (a
v1 header ``Can Cat Cdn Cdt`` over v2 columns ``Cd Ca CdAx CaAx``): the reader then warns
(:class:`MoorDynFileWarning`), and ``columns="moordyn"`` reads such a file as MoorDyn runs it, by
position, ignoring the names. :func:`write_moordyn` always writes MoorDyn v2's order, so both
read its files alike.

Values
------
Numbers are written with ``repr`` (the shortest text that reads back to the same double, also
through MoorDyn's ``atof``/``stold``), so :func:`parse_moordyn` of :func:`write_moordyn` gives the
same data exactly. Non-numeric entries MoorDyn allows are kept as text: a line type's EA, BA and
EI may name a curve file or hold ``|``-separated values (viscoelastic and Syrope models); a
body's CG, inertia, CdA and Ca hold 1 to 6 ``|``-separated numbers; options may be words
(``tScheme``, ``fileIC``). Anything else that is not a number where one is expected is an error
(MoorDyn's ``atof`` would silently read ``1.6O`` as 1.6 and ``abc`` as 0).

Errors are :class:`MoorDynFileError`, naming the file, line, section and column, e.g.
``lines.txt:23 (LINES, column LnTypes): 'chainx' is not a line type of this file (chain, polyester)``.
"""
from __future__ import annotations

import math
import re
import warnings
from dataclasses import dataclass, field, fields
from pathlib import Path

from moorcosim.fmus.common.validation import InputError, check_positive
from moorcosim.fmus.mooring_line.composition import Joint, LineComposition, Segment
from moorcosim.fmus.mooring_line.line_type import LineType

__all__ = [
    "MoorDynFileError",
    "MoorDynFileWarning",
    "MoorDynLineType",
    "MoorDynRodType",
    "MoorDynBody",
    "MoorDynRod",
    "MoorDynPoint",
    "MoorDynLine",
    "MoorDynInput",
    "MoorDynMooringLine",
    "read_moordyn",
    "parse_moordyn",
    "write_moordyn",
    "line_compositions",
    "COLUMN_NAMES",
    "MOORDYN_COLUMN_ORDER",
]

# MoorDyn-C 2.7's defaults (MoorDyn2.cpp) of the two options line_compositions compares with
MOORDYN_DEFAULT_RHO_KG_M3 = 1025.0
MOORDYN_DEFAULT_G_M_S2 = 9.80665


# --- errors --------------------------------------------------------------------------------------

class MoorDynFileError(ValueError):
    """A MoorDyn input file that cannot be read: names the file, line, section and column.

    Attributes ``file``, ``line`` (1-based, or None), ``section`` and ``column`` (or None).
    """

    def __init__(self, file: str, line: int | None, message: str, section: str | None = None,
                 column: str | None = None):
        where = f"{file}:{line}" if line else str(file)
        context = f"{section}, column {column}" if section and column else section
        super().__init__(f"{where} ({context}): {message}" if context else f"{where}: {message}")
        self.file, self.line, self.section, self.column = file, line, section, column


class MoorDynFileWarning(UserWarning):
    """A file MoorDyn would read differently from its column names, or partly ignore."""


# --- the data ------------------------------------------------------------------------------------

def _floats(values, n: int | None = None) -> tuple[float, ...]:
    out = tuple(float(v) for v in values)
    if n is not None and len(out) != n:
        raise ValueError(f"expected {n} values, got {len(out)}")
    return out


@dataclass(frozen=True)
class MoorDynLineType:
    """One row of LINE TYPES (SI units; coefficients as MoorDyn defines them).

    name : the type's name, referred to by LINES.
    diameter_m : volume-equivalent diameter d, m (displaced volume pi d^2/4 per unit length).
    mass_per_length_kg_m : mass per unit length in air, kg/m.
    ea_N : axial stiffness EA, N; or, as text, MoorDyn's other forms: a tension-strain curve
        file (path relative to the input file), ``EA_s|EA_d`` (viscoelastic, constant dynamic
        stiffness), ``EA_s|EA_Dc|EA_D_Lm`` (load-dependent dynamic stiffness) or
        ``SYROPE:file|alpha|beta``.
    damping : MoorDyn's ``BA/-zeta``, kept as given: >= 0 is the internal (axial) damping BA in
        N s; < 0 is minus a damping ratio (fraction of critical: MoorDyn sets each line's BA from
        it and the line's segment length); text for ``BA_s|BA_d`` or a curve file.
    ei_N_m2 : bending stiffness EI, N m^2 (or a curve file, as text).
    cd_normal, ca_normal : transverse drag (on the frontal area d l) and added-mass (on the
        displaced volume) coefficients.
    cd_axial : tangential drag coefficient CdAx, on the *surface* area pi d l (MoorDyn's
        convention; :class:`LineType`'s ``cd_tangential`` is on d l, so it is pi CdAx).
    ca_axial : tangential added-mass coefficient CaAx (on the displaced volume).
    viv_cl, viv_df, viv_cf : the optional VIV columns Cl, dF, cF (None when absent; dF and cF
        come together, and only with Cl).
    lineno : the file line it was read from (not compared).
    """

    name: str
    diameter_m: float
    mass_per_length_kg_m: float
    ea_N: float | str
    damping: float | str
    ei_N_m2: float | str
    cd_normal: float
    ca_normal: float
    cd_axial: float
    ca_axial: float
    viv_cl: float | None = None
    viv_df: float | None = None
    viv_cf: float | None = None
    lineno: int | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        if (self.viv_df is None) != (self.viv_cf is None) or (self.viv_df is not None and self.viv_cl is None):
            raise ValueError(f"line type {self.name!r}: viv_df and viv_cf come together, and only with viv_cl")


@dataclass(frozen=True)
class MoorDynRodType:
    """One row of ROD TYPES: diameter (m), mass per length (kg/m), normal Cd/Ca and end CdEnd/CaEnd."""

    name: str
    diameter_m: float
    mass_per_length_kg_m: float
    cd_normal: float
    ca_normal: float
    cd_end: float
    ca_end: float
    lineno: int | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class MoorDynBody:
    """One row of BODIES (kept whole, not used by :func:`line_compositions`).

    attachment : ``Fixed``, ``Coupled``/``Vessel``, ``CoupledPinned`` or ``Free`` (as written).
    position_m, orientation_deg : X0 Y0 Z0 (m) and r0 p0 y0 (deg), global frame.
    mass_kg, volume_m3 : the body's own mass and displaced volume (rods and points excluded).
    cg_m : 1 value (z of the centre of gravity) or 3 (x, y, z), m.
    inertia_kg_m2 : 1 value (all three) or 3 (the diagonal), kg m^2.
    cda_m2 : 1, 2, 3 or 6 drag areas (m^2, MoorDyn's rules); ca : 1 or 3 added-mass coefficients.
    """

    id: int
    attachment: str
    position_m: tuple
    orientation_deg: tuple
    mass_kg: float
    cg_m: tuple
    inertia_kg_m2: tuple
    volume_m3: float
    cda_m2: tuple
    ca: tuple
    lineno: int | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        for name, n in (("position_m", 3), ("orientation_deg", 3), ("cg_m", None), ("inertia_kg_m2", None),
                        ("cda_m2", None), ("ca", None)):
            object.__setattr__(self, name, _floats(getattr(self, name), n))


@dataclass(frozen=True)
class MoorDynRod:
    """One row of RODS (kept minimally): type, attachment (``Fixed``, ``Body1``, ``Pinned``, ...),
    end coordinates A and B (m; in the body frame for ``Body<N>``), segments and output flags."""

    id: int
    rod_type: str
    attachment: str
    end_a_m: tuple
    end_b_m: tuple
    n_segments: int
    outputs: str = "-"
    lineno: int | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "end_a_m", _floats(self.end_a_m, 3))
        object.__setattr__(self, "end_b_m", _floats(self.end_b_m, 3))


@dataclass(frozen=True)
class MoorDynPoint:
    """One row of POINTS.

    attachment : as written: ``Fixed`` (also Anchor, Fix), ``Coupled`` (also Vessel, Fairlead,
        Cpld, Ves), ``Free`` (also Point, Connect, Con) or ``Body<N>``; see :attr:`kind`.
    position_m : X Y Z, m: global frame, except for ``Body<N>`` (the body's frame); for a free
        point, the initial guess.
    mass_kg : point mass in air, kg (a clump weight); volume_m3 : displaced volume, m^3 (a buoy).
    cda_m2 : drag coefficient times area, m^2 (drag 0.5 rho CdA |u| u); ca : added-mass
        coefficient on volume_m3 (added mass ca rho volume_m3).
    force_N : a steady external force, N (v1's FX FY FZ columns; zero when absent).
    """

    id: int
    attachment: str
    position_m: tuple
    mass_kg: float = 0.0
    volume_m3: float = 0.0
    cda_m2: float = 0.0
    ca: float = 0.0
    force_N: tuple = (0.0, 0.0, 0.0)
    lineno: int | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "position_m", _floats(self.position_m, 3))
        object.__setattr__(self, "force_N", _floats(self.force_N, 3))

    @property
    def kind(self) -> str:
        """'fixed', 'coupled', 'free' or 'body' (MoorDyn's meaning of the attachment word)."""
        return _point_kind(self.attachment)[0]

    @property
    def body_id(self) -> int | None:
        """The body's id for ``Body<N>``, else None."""
        return _point_kind(self.attachment)[1]


@dataclass(frozen=True)
class MoorDynLine:
    """One row of LINES: its line type's name, end A and end B, unstretched length (m), segments.

    point_a, point_b : a point id (int), or a rod end as text ``R<n>A`` / ``R<n>B`` (MoorDyn's
        ``P3``, ``Point3``, ``C3`` and ``Rod1a`` forms are normalised to 3 and ``R1A``).
    outputs : MoorDyn's per-line output flags (``-`` for none).
    """

    id: int
    line_type: str
    point_a: int | str
    point_b: int | str
    length_m: float
    n_segments: int
    outputs: str = "-"
    lineno: int | None = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        for name in ("point_a", "point_b"):
            end = _line_end(getattr(self, name))
            if end is None:
                raise ValueError(f"line {self.id}: {name} = {getattr(self, name)!r} is not a point id or a rod end")
            object.__setattr__(self, name, end)


@dataclass
class MoorDynInput:
    """A whole MoorDyn input file.

    title : the free text before the first section (dashed banner lines left out).
    options : name (as written) -> value (int, float or text), in file order; look one up with
        MoorDyn's aliases through :meth:`option`.
    outputs : the OUTPUTS channel names.
    extra_sections : (name, lines) of the sections kept as text (FAILURE, SYROPE IC, ...).
    source : the file name used in messages (not compared).
    """

    title: str = ""
    line_types: list = field(default_factory=list)
    rod_types: list = field(default_factory=list)
    bodies: list = field(default_factory=list)
    rods: list = field(default_factory=list)
    points: list = field(default_factory=list)
    lines: list = field(default_factory=list)
    options: dict = field(default_factory=dict)
    outputs: list = field(default_factory=list)
    extra_sections: list = field(default_factory=list)
    source: str = field(default="<string>", compare=False)

    def line_type(self, name: str) -> MoorDynLineType:
        """The line type of that name (KeyError if none)."""
        for lt in self.line_types:
            if lt.name == name:
                return lt
        raise KeyError(name)

    def point(self, point_id: int) -> MoorDynPoint:
        """The point of that id (KeyError if none)."""
        for p in self.points:
            if p.id == point_id:
                return p
        raise KeyError(point_id)

    def option(self, name: str, default=None):
        """The value MoorDyn-C uses for an option: case-insensitive, through its aliases
        (``rho``/``WtrDnsty``, ``kBot``/``kb``, ``dtM``/``dt``, ...), the last one given winning."""
        key = _option_key(name)
        value = default
        for written, v in self.options.items():
            if _option_key(written) == key:
                value = v
        return value


@dataclass(frozen=True)
class MoorDynMooringLine:
    """One mooring line of a file, anchor to fairlead (:func:`line_compositions`).

    composition : the segments (one per MoorDyn line, anchor first) and the joints (one per free
        point between two of them).
    line_ids, point_ids : the MoorDyn lines (anchor first) and points (anchor, joints, fairlead).
    anchor_m : the anchor's position (global frame), m.
    fairlead_m : the fairlead point's position as written, m: global frame for a ``Coupled`` /
        ``Vessel`` point, the body's frame for ``Body<N>`` (then ``fairlead_body`` = N).
    fairlead_attachment : the fairlead point's attachment word as written.
    """

    composition: LineComposition
    line_ids: tuple
    point_ids: tuple
    anchor_m: tuple
    fairlead_m: tuple
    fairlead_attachment: str
    fairlead_body: int | None


# --- the columns of each table -------------------------------------------------------------------

@dataclass(frozen=True)
class _Column:
    key: str
    label: str                      # written header
    unit: str                       # written units row
    kind: str                       # text, int, float, value (number or text), multi, end, attachment
    aliases: tuple = ()             # lower case, no '*'
    optional: bool = False


def _c(key, label, unit, kind, *aliases, optional=False) -> _Column:
    return _Column(key, label, unit, kind, (label.lower(),) + aliases, optional)


_TABLES = {
    "LINE TYPES": (
        _c("name", "TypeName", "(name)", "text", "linetype", "name", "type", "ltype", "lntype"),
        _c("diameter_m", "Diam", "(m)", "float", "d", "diameter", "dia"),
        _c("mass_per_length_kg_m", "Mass/m", "(kg/m)", "float", "massden", "massdeninair", "massperlength",
           "mass", "m", "w", "mass/length", "massdensity"),
        _c("ea_N", "EA", "(N)", "value"),
        _c("damping", "BA/-zeta", "(N-s/-)", "value", "ba/zeta", "ba-zeta", "ba", "c", "damping",
           "cintdamp"),
        _c("ei_N_m2", "EI", "(N-m^2)", "value"),
        _c("cd_normal", "Cd", "(-)", "float", "cdn"),
        _c("ca_normal", "Ca", "(-)", "float", "can"),
        _c("cd_axial", "CdAx", "(-)", "float", "cdt"),
        _c("ca_axial", "CaAx", "(-)", "float", "cat"),
        _c("viv_cl", "Cl", "(-)", "float", optional=True),
        _c("viv_df", "dF", "(-)", "float", optional=True),
        _c("viv_cf", "cF", "(-)", "float", optional=True),
    ),
    "ROD TYPES": (
        _c("name", "TypeName", "(name)", "text", "rodtype", "name", "type"),
        _c("diameter_m", "Diam", "(m)", "float", "d", "diameter", "dia"),
        _c("mass_per_length_kg_m", "Mass/m", "(kg/m)", "float", "massden", "massdeninair", "massperlength",
           "mass", "m", "w", "mass/length"),
        _c("cd_normal", "Cd", "(-)", "float", "cdn"),
        _c("ca_normal", "Ca", "(-)", "float", "can"),
        _c("cd_end", "CdEnd", "(-)", "float"),
        _c("ca_end", "CaEnd", "(-)", "float"),
    ),
    "BODIES": (
        _c("id", "ID", "(#)", "int", "body", "num", "number"),
        _c("attachment", "Attachment", "(word)", "attachment", "type", "attach"),
        _c("x", "X0", "(m)", "float", "x"),
        _c("y", "Y0", "(m)", "float", "y"),
        _c("z", "Z0", "(m)", "float", "z"),
        _c("roll", "r0", "(deg)", "float", "roll", "rx"),
        _c("pitch", "p0", "(deg)", "float", "pitch", "ry"),
        _c("yaw", "y0", "(deg)", "float", "yaw", "rz"),
        _c("mass_kg", "Mass", "(kg)", "float", "m"),
        _c("cg_m", "CG", "(m)", "multi", "rcg"),
        _c("inertia_kg_m2", "I", "(kg-m^2)", "multi", "inertia"),
        _c("volume_m3", "Volume", "(m^3)", "float", "v", "vol"),
        _c("cda_m2", "CdA", "(m^2)", "multi"),
        _c("ca", "Ca", "(-)", "multi"),
    ),
    "RODS": (
        _c("id", "ID", "(#)", "int", "rod", "num", "number"),
        _c("rod_type", "RodType", "(name)", "text", "rtype"),
        _c("attachment", "Attachment", "(word/ID)", "attachment", "attach"),
        _c("xa", "Xa", "(m)", "float"), _c("ya", "Ya", "(m)", "float"), _c("za", "Za", "(m)", "float"),
        _c("xb", "Xb", "(m)", "float"), _c("yb", "Yb", "(m)", "float"), _c("zb", "Zb", "(m)", "float"),
        _c("n_segments", "NumSegs", "(-)", "int", "nsegs", "numseg", "nseg", "segments", "n"),
        _c("outputs", "RodOutputs", "(-)", "text", "outputs", "flags/outputs", "flags", "output"),
    ),
    "POINTS": (
        _c("id", "ID", "(#)", "int", "node", "point", "num", "number", "connection", "conn", "con"),
        _c("attachment", "Attachment", "(word/ID)", "attachment", "type", "attach"),
        _c("x", "X", "(m)", "float"), _c("y", "Y", "(m)", "float"), _c("z", "Z", "(m)", "float"),
        _c("mass_kg", "Mass", "(kg)", "float", "m"),
        _c("volume_m3", "Volume", "(m^3)", "float", "v", "vol"),
        _c("fx", "FX", "(N)", "float", optional=True),
        _c("fy", "FY", "(N)", "float", optional=True),
        _c("fz", "FZ", "(N)", "float", optional=True),
        _c("cda_m2", "CdA", "(m^2)", "float"),
        _c("ca", "Ca", "(-)", "float"),
    ),
    "LINES": (
        _c("id", "ID", "(#)", "int", "line", "num", "number"),
        _c("line_type", "LineType", "(name)", "text", "type", "lntype", "lntypes", "ltype"),
        _c("point_a", "AttachA", "(ID)", "end", "nodea", "nodeanch", "anchor", "enda", "pointa", "conna"),
        _c("point_b", "AttachB", "(ID)", "end", "nodeb", "nodefair", "fairlead", "endb", "pointb", "connb"),
        _c("length_m", "UnstrLen", "(m)", "float", "length", "len", "l", "unstrlength"),
        _c("n_segments", "NumSegs", "(-)", "int", "nsegs", "numseg", "nseg", "segments", "n"),
        _c("outputs", "LineOutputs", "(-)", "text", "outputs", "flags/outputs", "flags", "output",
           "outputflags"),
    ),
}

#: Accepted column names of each table (lower case, a trailing '*' ignored): key -> names.
COLUMN_NAMES = {section: {c.key: c.aliases for c in cols} for section, cols in _TABLES.items()}

# MoorDyn's positional layouts (MoorDyn2.cpp): line types have 10, 11 or 13 values; points 9, or
# 12 with the steady force; the other tables a fixed count (extra values are ignored by MoorDyn)
_LAYOUTS = {
    "LINE TYPES": (10, 11, 13),
    "ROD TYPES": (7,),
    "BODIES": (14,),
    "RODS": (11,),
    "POINTS": (9, 12),
    "LINES": (7,),
}
_POINT_LAYOUT_9 = ("id", "attachment", "x", "y", "z", "mass_kg", "volume_m3", "cda_m2", "ca")


def _layout(section: str, n: int) -> tuple[str, ...]:
    """The column keys MoorDyn reads from a row of n values of that section (its positional order)."""
    keys = tuple(c.key for c in _TABLES[section])
    if section == "POINTS" and n == 9:
        return _POINT_LAYOUT_9
    return keys[:n]


#: MoorDyn v2's column order of each table (what MoorDyn reads by position), as written here.
MOORDYN_COLUMN_ORDER = {s: tuple(c.label for c in cols) for s, cols in _TABLES.items()}

_SECTION_NAMES = {
    "LINE TYPES": ("LINE TYPES", "LINE DICTIONARY"),
    "ROD TYPES": ("ROD TYPES", "ROD DICTIONARY"),
    "BODIES": ("BODIES", "BODY LIST", "BODY PROPERTIES"),
    "RODS": ("RODS", "ROD LIST", "ROD PROPERTIES"),
    "POINTS": ("POINTS", "POINT LIST", "POINT PROPERTIES", "CONNECTION PROPERTIES", "NODE PROPERTIES"),
    "LINES": ("LINES", "LINE LIST", "LINE PROPERTIES"),
    "OPTIONS": ("OPTIONS",),
    "OUTPUTS": ("OUTPUT",),
}
_TEXT_SECTIONS = ("FAILURE", "SYROPE IC", "CONTROL", "EXTERNAL LOADS")

# MoorDyn-C's option aliases (readOptionsLine): lower-case name -> the one it stands for
_OPTION_ALIASES = {"dt": "dtm", "gravity": "g", "wtrdnsty": "rho", "kb": "kbot", "cb": "cbot", "icdt": "dtic",
                   "ictmax": "tmaxic", "icdfac": "cdscaleic", "icthresh": "threshic",
                   "icgendynamic": "gendynamicic", "icfile": "fileic"}
_OPTION_NOTES = {
    "writelog": "log file verbosity (0: none)", "dtm": "time step of the mooring integration (s)",
    "cfl": "Courant-Friedrichs-Lewy factor (-)", "tscheme": "time integration scheme",
    "g": "gravity (m/s^2)", "rho": "water density (kg/m^3)", "wtrdpth": "water depth (m)",
    "kbot": "seabed stiffness (Pa/m)", "cbot": "seabed damping (Pa-s/m)",
    "dtic": "IC convergence check interval (s)", "tmaxic": "IC generation time limit (s)",
    "cdscaleic": "drag scale of the dynamic IC generation (-)", "threshic": "IC convergence threshold (-)",
    "gendynamicic": "1: dynamic (legacy) IC generation", "fileic": "initial-condition file",
    "wavekin": "wave kinematics mode", "currents": "currents mode", "dtout": "output time step (s)",
    "frictioncoefficient": "seabed friction coefficient (-)", "fricdamp": "friction damping (-)",
    "statdynfricscale": "static/dynamic friction ratio (-)", "disableoutput": "1: no output files",
    "disableouttime": "1: no time printed", "writeunits": "1: units row in output files",
    "seafloorfile": "3D seafloor file", "dtwave": "wave grid time step (s)",
    "unifycurrentgrid": "1: sum wave and current grids",
}


def _option_key(name: str) -> str:
    low = name.lower()
    return _OPTION_ALIASES.get(low, low)


# --- small parsing helpers -----------------------------------------------------------------------

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_INTEGER = re.compile(r"[+-]?\d+")
_POINT_END = re.compile(r"(?:C|CON|P|POINT)?(\d+)", re.IGNORECASE)
_ROD_END = re.compile(r"(?:R|ROD)(\d+)([AB])", re.IGNORECASE)
_WORD = re.compile(r"([A-Za-z]+)(\d*)([A-Za-z]*)")

_POINT_WORDS = {"fixed": ("ANCHOR", "FIXED", "FIX"), "coupled": ("FAIRLEAD", "VESSEL", "VES", "COUPLED", "CPLD"),
                "free": ("POINT", "CONNECT", "CON", "FREE")}
_BODY_WORDS = {"fixed": ("ANCHOR", "FIXED", "FIX"), "coupled": ("VESSEL", "VES", "COUPLED", "CPLD"),
               "coupledpinned": ("VESSELPINNED", "VESPIN", "CPLDPIN", "COUPLEDPINNED"),
               "free": ("FREE", "POINT", "CONNECT", "CON")}
_ROD_WORDS = {"fixed": ("ANCHOR", "FIXED", "FIX"), "pinned": ("PINNED", "PIN"),
              "coupled": ("VESSEL", "VES", "COUPLED", "CPLD"),
              "coupledpinned": ("VESSELPINNED", "VESPIN", "CPLDPIN", "COUPLEDPINNED"),
              "free": ("POINT", "CON", "FREE")}


def _is_number(token: str) -> bool:
    return _NUMBER.fullmatch(token) is not None


def _tokens(raw: str) -> list[str]:
    """The values of a line, as MoorDyn splits it: a token holding '#' ends the line."""
    out = []
    for token in raw.split():
        if "#" in token:
            break
        out.append(token)
    return out


def _line_end(token) -> int | str | None:
    """A line end as a point id (int) or a rod end 'R<n>A'/'R<n>B'; None if neither."""
    if isinstance(token, int) and not isinstance(token, bool):
        return token
    text = str(token)
    if m := _POINT_END.fullmatch(text):
        return int(m.group(1))
    if m := _ROD_END.fullmatch(text):
        return f"R{int(m.group(1))}{m.group(2).upper()}"
    return None


def _classify(word: str, table: dict) -> tuple[str | None, int | None, str]:
    """(kind, number, suffix) of an attachment word such as 'Fixed', 'Body2' or 'Body1Pinned'."""
    m = _WORD.fullmatch(word)
    if not m:
        return None, None, ""
    letters, number, suffix = m.group(1).upper(), m.group(2), m.group(3).upper()
    if letters == "BODY":
        return ("body" if number else None), (int(number) if number else None), suffix
    for kind, words in table.items():
        if letters in words and not number and not suffix:
            return kind, None, ""
    return None, None, ""


def _point_kind(word: str) -> tuple[str | None, int | None]:
    kind, number, suffix = _classify(word, _POINT_WORDS)
    return (kind, number) if not suffix else (None, None)


def _format_number(value) -> str:
    """An int as is, a float with repr (exact through MoorDyn's atof), text unchanged."""
    if isinstance(value, bool):
        return str(int(value))
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    return str(value)


# --- sections ------------------------------------------------------------------------------------

@dataclass
class _Section:
    name: str                       # canonical, or the header text for an unknown section
    known: bool
    lineno: int
    header_text: str = ""
    body: list = field(default_factory=list)   # (lineno, raw)


def _section_of(raw: str, file: str, lineno: int) -> tuple[str, bool]:
    """The section a header line opens: (canonical name, True), or (its text, False) if unknown."""
    upper = raw.upper()
    found = [s for s, names in _SECTION_NAMES.items() if any(n in upper for n in names)]
    found += [s for s in _TEXT_SECTIONS if s in upper]
    if len(found) > 1:
        raise MoorDynFileError(file, lineno, f"the header line names several sections ({', '.join(found)})")
    if found:
        return found[0], True
    return raw.strip().strip("-").strip(), False


def _split_sections(lines: list[str], file: str) -> tuple[list[str], list[_Section]]:
    """The front matter and the sections, in file order (unknown dashed lines included)."""
    front, sections, current = [], [], None
    for lineno, raw in enumerate(lines, 1):
        if "---" in raw:
            name, known = _section_of(raw, file, lineno)
            if known or current is not None:
                current = _Section(name, known, lineno, raw)
                sections.append(current)
            continue                                    # a banner in the front matter
        if current is None:
            front.append(raw.rstrip())
        else:
            current.body.append((lineno, raw))
    return front, sections


def _title(front: list[str]) -> str:
    return "\n".join(front).strip("\n")


def _sections_by_name(sections: list[_Section], file: str) -> dict[str, _Section]:
    out = {}
    for s in sections:
        if s.known and s.name in _SECTION_NAMES:
            if s.name in out:
                raise MoorDynFileError(file, s.lineno, f"a second {s.name} section (the first is at line "
                                       f"{out[s.name].lineno}); MoorDyn would read only the first")
            out[s.name] = s
    return out


def _extra_sections(sections: list[_Section], file: str) -> list[tuple[str, tuple[str, ...]]]:
    out = []
    for s in sections:
        if s.known and s.name in _SECTION_NAMES:
            continue
        body = [raw.rstrip() for _, raw in s.body]
        while body and not body[-1].strip():
            body.pop()
        if not s.known and not any(b.strip() for b in body):
            continue                                    # a closing line such as '--- need this line ---'
        if not s.known:
            warnings.warn(f"{file}:{s.lineno}: section {s.name!r} is not one MoorDyn reads; kept as text",
                          MoorDynFileWarning)
        out.append((s.name, tuple(body)))
    return out


# --- table rows ----------------------------------------------------------------------------------

@dataclass
class _Row:
    """One table row: the token and the header's name of each column key, for messages."""

    file: str
    section: str
    lineno: int
    tokens: dict
    labels: dict

    def error(self, key: str, message: str) -> MoorDynFileError:
        return MoorDynFileError(self.file, self.lineno, message, self.section, self.labels.get(key, key))

    def has(self, key: str) -> bool:
        return key in self.tokens

    def text(self, key: str) -> str:
        return self.tokens[key]

    def number(self, key: str) -> float:
        token = self.tokens[key]
        if not _is_number(token):
            raise self.error(key, f"{token!r} is not a number")
        return float(token)

    def optional_number(self, key: str) -> float | None:
        return self.number(key) if key in self.tokens else None

    def integer(self, key: str, low: int) -> int:
        token = self.tokens[key]
        if not _INTEGER.fullmatch(token):
            raise self.error(key, f"{token!r} is not an integer")
        if int(token) < low:
            raise self.error(key, f"{token} must be >= {low}")
        return int(token)

    def value(self, key: str) -> float | str:
        """A number, or text MoorDyn reads otherwise (a curve file; '|'-separated values)."""
        token = self.tokens[key]
        if _is_number(token):
            return float(token)
        parts = token.split("|")
        syrope = parts[0].upper().startswith("SYROPE:")
        if len(parts) > 1 and all(_is_number(p) for p in parts[1:]) and (syrope or _is_number(parts[0])):
            return token
        if len(parts) == 1 and not re.match(r"[+\-.\d]", token):
            return token                                # a curve file, relative to the input file
        raise self.error(key, f"{token!r} is neither a number, nor '|'-separated numbers, nor a curve-file name")

    def numbers(self, key: str, counts: tuple[int, ...]) -> tuple[float, ...]:
        token = self.tokens[key]
        parts = token.split("|")
        if len(parts) not in counts or not all(_is_number(p) for p in parts):
            want = " or ".join(str(n) for n in counts)
            raise self.error(key, f"{token!r} must be {want} '|'-separated numbers")
        return tuple(float(p) for p in parts)

    def vector(self, *keys: str) -> tuple[float, float, float]:
        return tuple(self.number(k) for k in keys)


def _match_column(section: str, token: str, taken: set) -> str | None:
    """The column key a header name stands for (case-insensitive, a trailing '*' ignored).

    BODIES name both Y0 (position) and y0 (yaw): 'Y0' is the position, a lower-case 'y0' the
    position if none came before it, else the yaw.
    """
    low = token.lower().rstrip("*")
    if section == "BODIES" and low == "y0":
        return "y" if token.rstrip("*") == "Y0" or "y" not in taken else "yaw"
    for col in _TABLES[section]:
        if low in col.aliases:
            return col.key
    return None


def _header_keys(section: _Section, names_raw: str, ctx) -> tuple[list[str], dict]:
    """Column keys and their header names from the column-name row; checks missing/duplicates."""
    file, lineno = ctx
    keys, labels = [], {}
    for token in names_raw.split():
        key = _match_column(section.name, token, set(keys))
        if key is None:
            accepted = ", ".join(sorted({c.label for c in _TABLES[section.name]}))
            raise MoorDynFileError(file, lineno, f"unknown column name {token!r} (columns: {accepted}; see "
                                   "COLUMN_NAMES for the aliases; columns='moordyn' reads the table by position, "
                                   "as MoorDyn does)", section.name, token)
        if key in keys:
            raise MoorDynFileError(file, lineno, f"column {token!r} repeats column {labels[key]!r}",
                                   section.name, token)
        keys.append(key)
        labels[key] = token
    _check_required(section, keys, ctx)
    return keys, labels


def _check_required(section: _Section, keys: list[str], ctx) -> None:
    file, lineno = ctx
    v1_dictionary = section.name == "LINE TYPES" and "DICTIONARY" in section.header_text.upper()
    for col in _TABLES[section.name]:
        optional = col.optional or (v1_dictionary and col.key == "ei_N_m2")
        if col.key not in keys and not optional:
            names = ", ".join(repr(a) for a in col.aliases)
            raise MoorDynFileError(file, lineno, f"missing column {col.label} (named one of {names})",
                                   section.name, col.label)
    groups = (("fx", "fy", "fz"),) if section.name == "POINTS" else (("viv_df", "viv_cf"),)
    for group in groups:
        if 0 < sum(k in keys for k in group) < len(group):
            labels = [_column(section.name, k).label for k in group]
            missing = next(_column(section.name, k).label for k in group if k not in keys)
            raise MoorDynFileError(file, lineno, f"columns {', '.join(labels)} come together", section.name, missing)
    if section.name == "LINE TYPES" and "viv_df" in keys and "viv_cl" not in keys:
        raise MoorDynFileError(file, lineno, "dF and cF need the Cl column", section.name, "Cl")


def _warn_order(section: _Section, keys: list[str], labels: dict, ctx) -> None:
    """Warn when MoorDyn, reading by position, would take these columns for others."""
    file, lineno = ctx
    theirs = _layout(section.name, len(keys))
    if tuple(keys) == theirs:
        return
    labels_by_key = {c.key: c.label for c in _TABLES[section.name]}
    clash = [f"column {i + 1} {labels[k]!r} (MoorDyn reads {labels_by_key[t]})"
             for i, (k, t) in enumerate(zip(keys, theirs)) if k != t]
    fewest = min(_LAYOUTS[section.name])
    short = f" MoorDyn v2 needs at least {fewest} values a row here." if len(keys) < fewest else ""
    warnings.warn(
        f"{file}:{lineno} ({section.name}): the columns are not in MoorDyn v2's order "
        f"({' '.join(labels_by_key[k] for k in theirs)}); MoorDyn reads them by position, not by name: "
        f"{'; '.join(clash[:4])}.{short} Read here by their names; columns='moordyn' reads them as MoorDyn does.",
        MoorDynFileWarning)


def _check_units_row(section: _Section, keys: list[str], units: tuple[int, str], file: str) -> None:
    """The row after the names is skipped as units (by MoorDyn too): it must not be a data row."""
    lineno, raw = units
    values = raw.split()
    numeric = [i for i, k in enumerate(keys) if _column(section.name, k).kind in ("int", "float")]
    if len(values) >= len(keys) - 3 and all(i < len(values) and _is_number(values[i]) for i in numeric):
        raise MoorDynFileError(file, lineno, "this line looks like a data row, but the line after the column "
                               "names must be the units row, e.g. '(m) (kg/m) ...' (MoorDyn skips it)",
                               section.name)


def _column(section: str, key: str) -> _Column:
    return next(c for c in _TABLES[section] if c.key == key)


def _table_rows(section: _Section, file: str, columns: str) -> list[_Row]:
    """The data rows of a table section, each value keyed by its column."""
    if len(section.body) < 2:
        raise MoorDynFileError(file, section.lineno, "expected a row of column names and a row of units after "
                               "the header line", section.name)
    (names_line, names_raw), units = section.body[0], section.body[1]
    data = [(n, _tokens(raw)) for n, raw in section.body[2:]]
    if any(not t for _, t in data):
        blank = next(n for n, t in data if not t)
        warnings.warn(f"{file}:{blank} ({section.name}): a blank or comment line inside a table; skipped here, "
                      "but MoorDyn-C stops with an error at it", MoorDynFileWarning)
    data = [(n, t) for n, t in data if t]
    if columns == "moordyn":
        return [_positional_row(section.name, n, t, file) for n, t in data]
    keys, labels = _header_keys(section, names_raw, (file, names_line))
    _warn_order(section, keys, labels, (file, names_line))
    _check_units_row(section, keys, units, file)
    return [_named_row(section.name, keys, labels, n, t, file) for n, t in data]


def _named_row(section: str, keys: list[str], labels: dict, lineno: int, tokens: list[str], file: str) -> _Row:
    if len(tokens) > len(keys):
        raise MoorDynFileError(file, lineno, f"{len(tokens)} values, but the header names {len(keys)} columns",
                               section)
    missing = [k for k in keys[len(tokens):] if not _column(section, k).optional]
    if missing:
        raise MoorDynFileError(file, lineno, f"{len(tokens)} values for {len(keys)} columns: no value for "
                               f"column {labels[missing[0]]}", section, labels[missing[0]])
    row = _Row(file, section, lineno, dict(zip(keys, tokens)), labels)
    if row.has("viv_df") != row.has("viv_cf"):
        raise row.error("viv_cf", "dF and cF come together (MoorDyn reads 10, 11 or 13 values)")
    return row


def _positional_row(section: str, lineno: int, tokens: list[str], file: str) -> _Row:
    """A row read as MoorDyn reads it: by position (line types need exactly 10, 11 or 13 values)."""
    counts = _LAYOUTS[section]
    usable = [n for n in counts if n <= len(tokens)]
    if not usable or (section == "LINE TYPES" and len(tokens) not in counts):
        want = ", ".join(str(n) for n in counts)
        raise MoorDynFileError(file, lineno, f"{len(tokens)} values; MoorDyn reads {want}", section)
    keys = _layout(section, max(usable))
    labels = {k: f"{i + 1} ({_column(section, k).label})" for i, k in enumerate(keys)}
    return _Row(file, section, lineno, dict(zip(keys, tokens)), labels)


# --- rows to objects -----------------------------------------------------------------------------

def _line_type(row: _Row) -> MoorDynLineType:
    diameter = row.number("diameter_m")
    if not diameter > 0.0:
        raise row.error("diameter_m", f"diameter {diameter!r} m must be > 0")
    return MoorDynLineType(
        name=row.text("name"), diameter_m=diameter, mass_per_length_kg_m=row.number("mass_per_length_kg_m"),
        ea_N=row.value("ea_N"), damping=row.value("damping"),
        ei_N_m2=row.value("ei_N_m2") if row.has("ei_N_m2") else 0.0,
        cd_normal=row.number("cd_normal"), ca_normal=row.number("ca_normal"),
        cd_axial=row.number("cd_axial"), ca_axial=row.number("ca_axial"),
        viv_cl=row.optional_number("viv_cl"), viv_df=row.optional_number("viv_df"),
        viv_cf=row.optional_number("viv_cf"), lineno=row.lineno)


def _rod_type(row: _Row) -> MoorDynRodType:
    return MoorDynRodType(
        name=row.text("name"), diameter_m=row.number("diameter_m"),
        mass_per_length_kg_m=row.number("mass_per_length_kg_m"), cd_normal=row.number("cd_normal"),
        ca_normal=row.number("ca_normal"), cd_end=row.number("cd_end"), ca_end=row.number("ca_end"),
        lineno=row.lineno)


def _attachment(row: _Row, words: dict, n_bodies: int, what: str) -> str:
    """The attachment word, checked: one MoorDyn knows for a body, rod or point; Body<N> existing."""
    word = row.text("attachment")
    kind, number, suffix = _classify(word, words)
    if kind == "body" and (what == "body" or (suffix and (what != "rod" or suffix not in ("PINNED", "PIN")))):
        kind = None
    if kind is None:
        allowed = ", ".join(w.capitalize() for ws in words.values() for w in ws)
        bodies = " or Body<N>" if what != "body" else ""
        raise row.error("attachment", f"{word!r} is not a {what} attachment MoorDyn knows ({allowed}{bodies})")
    if kind == "body" and not 1 <= number <= n_bodies:
        raise row.error("attachment", f"{word!r}: there is no body {number} (this file has {n_bodies} bodies)")
    return word


def _body(row: _Row) -> MoorDynBody:
    return MoorDynBody(
        id=row.integer("id", 1), attachment=_attachment(row, _BODY_WORDS, 0, "body"),
        position_m=row.vector("x", "y", "z"), orientation_deg=row.vector("roll", "pitch", "yaw"),
        mass_kg=row.number("mass_kg"), cg_m=row.numbers("cg_m", (1, 3)),
        inertia_kg_m2=row.numbers("inertia_kg_m2", (1, 3)), volume_m3=row.number("volume_m3"),
        cda_m2=row.numbers("cda_m2", (1, 2, 3, 6)), ca=row.numbers("ca", (1, 3)), lineno=row.lineno)


def _rod(row: _Row, rod_types: list, n_bodies: int) -> MoorDynRod:
    names = [t.name for t in rod_types]
    if row.text("rod_type") not in names:
        raise row.error("rod_type", f"{row.text('rod_type')!r} is not a rod type of this file "
                        f"({', '.join(names) or 'no ROD TYPES'})")
    return MoorDynRod(
        id=row.integer("id", 1), rod_type=row.text("rod_type"),
        attachment=_attachment(row, _ROD_WORDS, n_bodies, "rod"),
        end_a_m=row.vector("xa", "ya", "za"), end_b_m=row.vector("xb", "yb", "zb"),
        n_segments=row.integer("n_segments", 0), outputs=row.text("outputs"), lineno=row.lineno)


def _point(row: _Row, n_bodies: int) -> MoorDynPoint:
    force = row.vector("fx", "fy", "fz") if row.has("fx") else (0.0, 0.0, 0.0)
    return MoorDynPoint(
        id=row.integer("id", 1), attachment=_attachment(row, _POINT_WORDS, n_bodies, "point"),
        position_m=row.vector("x", "y", "z"), mass_kg=row.number("mass_kg"), volume_m3=row.number("volume_m3"),
        cda_m2=row.number("cda_m2"), ca=row.number("ca"), force_N=force, lineno=row.lineno)


def _end(row: _Row, key: str, point_ids: set, n_rods: int) -> int | str:
    token = row.text(key)
    end = _line_end(token)
    if end is None:
        raise row.error(key, f"{token!r} is neither a point id (e.g. 3) nor a rod end (e.g. R1A)")
    if isinstance(end, int) and end not in point_ids:
        known = f"points 1 to {max(point_ids)}" if point_ids else "no POINTS"
        raise row.error(key, f"{token!r} is not a point of this file ({known})")
    if isinstance(end, str) and not 1 <= int(end[1:-1]) <= n_rods:
        raise row.error(key, f"{token!r}: there is no rod {end[1:-1]} (this file has {n_rods} rods)")
    return end


def _line(row: _Row, type_names: list[str], point_ids: set, n_rods: int) -> MoorDynLine:
    name = row.text("line_type")
    if name not in type_names:
        raise row.error("line_type", f"{name!r} is not a line type of this file ({', '.join(type_names)})")
    length = row.number("length_m")
    if not length > 0.0:
        raise row.error("length_m", f"unstretched length {length!r} m must be > 0")
    return MoorDynLine(
        id=row.integer("id", 1), line_type=name, point_a=_end(row, "point_a", point_ids, n_rods),
        point_b=_end(row, "point_b", point_ids, n_rods), length_m=length,
        n_segments=row.integer("n_segments", 1), outputs=row.text("outputs"), lineno=row.lineno)


def _check_ids(objects: list, section: str, file: str, label: str) -> None:
    """Unique ids, and MoorDyn's rule: 1, 2, 3, ... in order."""
    first = {}
    for index, obj in enumerate(objects, 1):
        if obj.id in first:
            raise MoorDynFileError(file, obj.lineno, f"duplicate id {obj.id} (first at line {first[obj.id]})",
                                   section, label)
        first[obj.id] = obj.lineno
        if obj.id != index:
            raise MoorDynFileError(file, obj.lineno, f"id {obj.id} out of sequence: MoorDyn needs the ids "
                                   f"1, 2, 3, ... in order (expected {index})", section, label)


def _check_names(types: list, section: str, file: str, label: str) -> None:
    first = {}
    for t in types:
        if t.name in first:
            raise MoorDynFileError(file, t.lineno, f"duplicate type name {t.name!r} (first at line "
                                   f"{first[t.name]})", section, label)
        first[t.name] = t.lineno


def _option_value(token: str):
    if _INTEGER.fullmatch(token):
        return int(token)
    if _is_number(token):
        return float(token)
    return token


def _options(section: _Section | None, file: str) -> dict:
    out, seen = {}, {}
    for lineno, raw in section.body if section else ():
        tokens = _tokens(raw)
        if len(tokens) == 1:
            warnings.warn(f"{file}:{lineno} (OPTIONS): {tokens[0]!r} has no option name; MoorDyn ignores the line",
                          MoorDynFileWarning)
        if len(tokens) < 2:
            continue
        value, name = tokens[0], tokens[1]
        key = _option_key(name)
        if key in seen:
            warnings.warn(f"{file}:{lineno} (OPTIONS): {name} repeats {seen[key][1]} of line {seen[key][0]}; "
                          "MoorDyn uses the last one", MoorDynFileWarning)
            out.pop(name, None)
        seen[key] = (lineno, name)
        out[name] = _option_value(value)
    return out


def _outputs(section: _Section | None) -> list[str]:
    out = []
    for _, raw in section.body if section else ():
        out += [t for t in _tokens(raw) if t.upper() != "END"]     # v1 closed the list with END
    return out


# --- reading -------------------------------------------------------------------------------------

def read_moordyn(path, columns: str = "header") -> MoorDynInput:
    """Read a MoorDyn input file (see :func:`parse_moordyn`); UTF-8, else Latin-1 text."""
    path = Path(path)
    data = path.read_bytes()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    md, notes = _parse_noting(text, path.name, columns)
    for note in notes:
        warnings.warn(note, MoorDynFileWarning, stacklevel=2)
    return md


def parse_moordyn(text: str, name: str = "<string>", columns: str = "header") -> MoorDynInput:
    """Parse the text of a MoorDyn input file.

    ``name`` is the file name used in messages. ``columns``: ``"header"`` (default) maps each
    column by its header name; ``"moordyn"`` by position, as MoorDyn itself reads it (module
    docstring). Raises :class:`MoorDynFileError`; warns (:class:`MoorDynFileWarning`) where
    MoorDyn would read the file otherwise.
    """
    md, notes = _parse_noting(text, name, columns)
    for note in notes:
        warnings.warn(note, MoorDynFileWarning, stacklevel=2)
    return md


def _parse_noting(text: str, name: str, columns: str) -> tuple[MoorDynInput, list[str]]:
    """:func:`_parse`, and the texts of the warnings it gave (to be given again at the caller's level)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", MoorDynFileWarning)
        md = _parse(text, name, columns)
    notes = []
    for w in caught:
        if issubclass(w.category, MoorDynFileWarning):
            notes.append(str(w.message))
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return md, notes


def _parse(text: str, name: str, columns: str) -> MoorDynInput:
    if columns not in ("header", "moordyn"):
        raise ValueError(f"columns = {columns!r}: must be 'header' or 'moordyn'")
    lines = text.splitlines()
    if not any(line.strip() for line in lines):
        raise MoorDynFileError(name, 1, "empty file: expected MoorDyn sections (LINE TYPES, POINTS, LINES, "
                               "OPTIONS, ...)")
    if any("\t" in line for line in lines):
        warnings.warn(f"{name}: tabs read here as spaces, but MoorDyn-C separates values by spaces only",
                      MoorDynFileWarning)
    front, sections = _split_sections(lines, name)
    found = _sections_by_name(sections, name)
    md = MoorDynInput(title=_title(front), source=name)
    _read_tables(md, found, name, columns, len(lines))
    md.options = _options(found.get("OPTIONS"), name)
    md.outputs = _outputs(found.get("OUTPUTS"))
    md.extra_sections = _extra_sections(sections, name)
    return md


def _rows(found: dict, section: str, file: str, columns: str) -> list[_Row]:
    return _table_rows(found[section], file, columns) if section in found else []


def _label(rows: list[_Row], key: str, default: str) -> str:
    """The file's name of a column (e.g. 'Node' for the id), for messages."""
    return rows[0].labels.get(key, default) if rows else default


def _read_tables(md: MoorDynInput, found: dict, file: str, columns: str, n_lines: int) -> None:
    """The tables, in MoorDyn's reading order (each may refer to the ones before it)."""
    if "LINES" not in found:
        raise MoorDynFileError(file, n_lines, "no LINES section (sections found: "
                               f"{', '.join(found) or 'none'}); MoorDyn needs at least one line")
    if "LINE TYPES" not in found:
        raise MoorDynFileError(file, found["LINES"].lineno, "the LINES need a LINE TYPES section, and this file "
                               "has none", "LINES")
    rows = _rows(found, "LINE TYPES", file, columns)
    md.line_types = [_line_type(r) for r in rows]
    _check_names(md.line_types, "LINE TYPES", file, _label(rows, "name", "TypeName"))
    rows = _rows(found, "ROD TYPES", file, columns)
    md.rod_types = [_rod_type(r) for r in rows]
    _check_names(md.rod_types, "ROD TYPES", file, _label(rows, "name", "TypeName"))
    rows = _rows(found, "BODIES", file, columns)
    md.bodies = [_body(r) for r in rows]
    _check_ids(md.bodies, "BODIES", file, _label(rows, "id", "ID"))
    rows = _rows(found, "RODS", file, columns)
    md.rods = [_rod(r, md.rod_types, len(md.bodies)) for r in rows]
    _check_ids(md.rods, "RODS", file, _label(rows, "id", "ID"))
    rows = _rows(found, "POINTS", file, columns)
    md.points = [_point(r, len(md.bodies)) for r in rows]
    _check_ids(md.points, "POINTS", file, _label(rows, "id", "ID"))
    type_names, point_ids = [t.name for t in md.line_types], {p.id for p in md.points}
    rows = _rows(found, "LINES", file, columns)
    md.lines = [_line(r, type_names, point_ids, len(md.rods)) for r in rows]
    if not md.lines:
        raise MoorDynFileError(file, found["LINES"].lineno, "no lines in the LINES section; MoorDyn needs at "
                               "least one", "LINES")
    _check_ids(md.lines, "LINES", file, _label(rows, "id", "ID"))


# --- writing -------------------------------------------------------------------------------------

_BANNER = "--------------------- MoorDyn Input File ------------------------------------"
_CLOSING = "--------------------- need this line ------------------------------------------"


def _header_line(name: str) -> str:
    return f"---------------------- {name} " + "-" * max(4, 56 - len(name))


def _table_lines(section: str, keys: list[str], rows: list[list[str]]) -> list[str]:
    """A table: header line, column names, units and the rows, columns aligned."""
    cols = [_column(section, k) for k in keys]
    grid = [[c.label for c in cols], [c.unit for c in cols]] + rows
    widths = [max(len(r[i]) for r in grid if i < len(r)) for i in range(len(keys))]
    body = ["  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in grid]
    return [_header_line(section)] + body


def _cells(*values) -> list[str]:
    out = []
    for v in values:
        if isinstance(v, tuple):
            out.append("|".join(_format_number(x) for x in v))
        elif v is not None:
            out.append(_format_number(v))
    return out


def _line_type_table(types: list[MoorDynLineType]) -> list[str]:
    n = 13 if any(t.viv_df is not None for t in types) else 11 if any(t.viv_cl is not None for t in types) else 10
    keys = _all_keys("LINE TYPES")[:n]
    rows = [_cells(t.name, t.diameter_m, t.mass_per_length_kg_m, t.ea_N, t.damping, t.ei_N_m2, t.cd_normal,
                   t.ca_normal, t.cd_axial, t.ca_axial, t.viv_cl, t.viv_df, t.viv_cf) for t in types]
    return _table_lines("LINE TYPES", keys, rows)


def _point_table(points: list[MoorDynPoint]) -> list[str]:
    forces = any(any(p.force_N) for p in points)
    keys = [c.key for c in _TABLES["POINTS"]] if forces else list(_POINT_LAYOUT_9)
    rows = [_cells(p.id, p.attachment, *p.position_m, p.mass_kg, p.volume_m3,
                   *(p.force_N if forces else ()), p.cda_m2, p.ca) for p in points]
    return _table_lines("POINTS", keys, rows)


def _all_keys(section: str) -> list[str]:
    return [c.key for c in _TABLES[section]]


def _object_tables(md: MoorDynInput) -> list[str]:
    out = _line_type_table(md.line_types)
    if md.rod_types:
        out += _table_lines("ROD TYPES", _all_keys("ROD TYPES"), [_cells(
            t.name, t.diameter_m, t.mass_per_length_kg_m, t.cd_normal, t.ca_normal, t.cd_end, t.ca_end)
            for t in md.rod_types])
    if md.bodies:
        out += _table_lines("BODIES", _all_keys("BODIES"), [_cells(
            b.id, b.attachment, *b.position_m, *b.orientation_deg, b.mass_kg, b.cg_m, b.inertia_kg_m2,
            b.volume_m3, b.cda_m2, b.ca) for b in md.bodies])
    if md.rods:
        out += _table_lines("RODS", _all_keys("RODS"), [_cells(
            r.id, r.rod_type, r.attachment, *r.end_a_m, *r.end_b_m, r.n_segments, r.outputs) for r in md.rods])
    if md.points:
        out += _point_table(md.points)
    out += _table_lines("LINES", _all_keys("LINES"), [_cells(
        ln.id, ln.line_type, ln.point_a, ln.point_b, ln.length_m, ln.n_segments, ln.outputs) for ln in md.lines])
    return out


def _option_lines(options: dict) -> list[str]:
    values = {name: _format_number(v) for name, v in options.items()}
    w_value = max((len(v) for v in values.values()), default=0)
    w_name = max((len(n) for n in values), default=0)
    out = [_header_line("OPTIONS")]
    for name, value in values.items():
        note = _OPTION_NOTES.get(_option_key(name), "")
        out.append(f"{value.ljust(w_value)}  {name.ljust(w_name)}  {note}".rstrip())
    return out


def write_moordyn(md: MoorDynInput) -> str:
    """The text of a MoorDyn v2 input file holding ``md``: standard headers and units rows, the
    columns in MoorDyn v2's order, numbers with repr (exact round trip), OPTIONS and OUTPUTS.

    Checked by reading it back: raises ValueError if that does not give ``md`` again (e.g. a title
    line holding ``---``, a name with a space, a broken reference).
    """
    for line in md.title.splitlines():
        if "---" in line:
            raise ValueError(f"title line {line!r}: a line holding '---' would be read as a section header")
    parts = [_BANNER, *md.title.splitlines()] + _object_tables(md)
    for name, body in md.extra_sections:
        parts += [_header_line(name), *body]
    parts += _option_lines(md.options)
    if md.outputs:
        parts += [_header_line("OUTPUTS"), *md.outputs]
    text = "\n".join(parts + [_CLOSING]) + "\n"
    _check_written(text, md)
    return text


def _check_written(text: str, md: MoorDynInput) -> None:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MoorDynFileWarning)
            back = parse_moordyn(text, name="<write_moordyn>")
    except MoorDynFileError as err:
        raise ValueError(f"this MoorDynInput cannot be written as a valid MoorDyn file: {err}") from err
    for f in fields(MoorDynInput):
        if f.compare and getattr(back, f.name) != getattr(md, f.name):
            raise ValueError(f"this MoorDynInput cannot be written exactly: its {f.name} read back differently "
                             "(a name or value holding spaces, '#' or '---'?)")


# --- mooring lines as line compositions ----------------------------------------------------------

def line_compositions(md: MoorDynInput, rho_kg_m3: float, g_m_s2: float) -> list[MoorDynMooringLine]:
    """Every mooring line of the file as a :class:`LineComposition`, in the order of their lines.

    A mooring line is a chain of MoorDyn lines from an anchor (a ``Fixed`` point) through free
    points (the joints: exactly two lines each) to a fairlead (a ``Coupled``/``Vessel`` point or a
    point on a body). Each MoorDyn line becomes a :class:`Segment` (``n_elements`` = its
    NumSegs) of a :class:`LineType` with its length, mass, EA, diameter, EI and coefficients
    (``cd_tangential = pi CdAx``: MoorDyn's CdAx is on the surface area pi d; ``ca_tangential``
    = CaAx); each free point a :class:`Joint` (mass, volume, ``drag_area_m2`` = CdA,
    ``added_mass_kg`` = Ca rho V). MoorDyn's internal damping (BA/-zeta) and VIV lift have no
    counterpart in a LineType and are left out.

    rho_kg_m3 : water density for the joints' added mass, kg/m^3 > 0.
    g_m_s2 : gravity, m/s^2 > 0, checked against the file's (as rho is).
    A warning says so if the file's rho or g (MoorDyn's defaults 1025 and 9.80665 when absent)
    differ: MoorDyn would run the file with its own.

    Raises :class:`MoorDynFileError` for what a LineComposition cannot hold: a free point shared
    by more than two lines (a bridle, a 3-way connection), a line end on a rod, a free end, a
    line from anchor to anchor, a line on no anchor-to-fairlead path, a nonlinear EA or EI, a
    steady force on a joint.
    """
    check_positive("rho_kg_m3", rho_kg_m3, unit="kg/m3")
    check_positive("g_m_s2", g_m_s2, unit="m/s2")
    _warn_environment(md, rho_kg_m3, g_m_s2)
    at_point = _lines_at_points(md)
    found = []
    for anchor in (p for p in md.points if p.kind == "fixed"):
        for line in at_point.get(anchor.id, []):
            found.append(_trace(md, anchor, line, at_point, rho_kg_m3))
    used = {i for m in found for i in m.line_ids}
    for line in md.lines:
        if line.id not in used:
            raise _line_error(md, line, f"line {line.id} (points {line.point_a} to {line.point_b}) is on no path "
                              "from an anchor (a Fixed point) to a fairlead")
    return sorted(found, key=lambda m: min(m.line_ids))


def _warn_environment(md: MoorDynInput, rho: float, g: float) -> None:
    for name, given, default in (("rho", rho, MOORDYN_DEFAULT_RHO_KG_M3), ("g", g, MOORDYN_DEFAULT_G_M_S2)):
        theirs = md.option(name, default)
        if isinstance(theirs, (int, float)) and not math.isclose(float(theirs), given, rel_tol=1e-12):
            warnings.warn(f"{md.source}: the file's {name} = {theirs!r} (what MoorDyn runs it with) differs from "
                          f"the {given!r} given here", MoorDynFileWarning, stacklevel=3)


def _line_error(md: MoorDynInput, line: MoorDynLine, message: str, column: str | None = None) -> MoorDynFileError:
    return MoorDynFileError(md.source, line.lineno, message, "LINES", column)


def _lines_at_points(md: MoorDynInput) -> dict[int, list[MoorDynLine]]:
    """Point id -> the lines with an end on it (a line with both ends on one point is an error)."""
    out: dict[int, list[MoorDynLine]] = {}
    for line in md.lines:
        for end, column in ((line.point_a, "AttachA"), (line.point_b, "AttachB")):
            if isinstance(end, str):
                raise _line_error(md, line, f"line {line.id} ends on the rod end {end}: rods are outside a "
                                  "LineComposition", column)
        if line.point_a == line.point_b:
            raise _line_error(md, line, f"line {line.id} starts and ends on point {line.point_a}")
        for end in (line.point_a, line.point_b):
            out.setdefault(end, []).append(line)
    return out


def _trace(md: MoorDynInput, anchor: MoorDynPoint, first: MoorDynLine, at_point: dict,
           rho: float) -> MoorDynMooringLine:
    """Follow one mooring line from its anchor, through its free points, to its fairlead."""
    lines, points, here, line = [first], [anchor], anchor, first
    while True:
        there = md.point(line.point_b if line.point_a == here.id else line.point_a)
        points.append(there)
        if there.kind in ("coupled", "body"):
            break
        if there.kind == "fixed":
            raise _line_error(md, line, f"line {line.id} runs from anchor {here.id} to anchor {there.id}: two "
                              "Fixed points, no fairlead")
        line = _next_line(md, there, line, at_point)
        lines.append(line)
        here = there
    segments = tuple(_segment(md, ln) for ln in lines)
    joints = tuple(_joint(md, p, rho) for p in points[1:-1])
    fairlead = points[-1]
    return MoorDynMooringLine(
        composition=LineComposition(segments, joints), line_ids=tuple(ln.id for ln in lines),
        point_ids=tuple(p.id for p in points), anchor_m=anchor.position_m, fairlead_m=fairlead.position_m,
        fairlead_attachment=fairlead.attachment, fairlead_body=fairlead.body_id)


def _point_error(md: MoorDynInput, point: MoorDynPoint, message: str) -> MoorDynFileError:
    return MoorDynFileError(md.source, point.lineno, message, "POINTS")


def _next_line(md: MoorDynInput, point: MoorDynPoint, arriving: MoorDynLine, at_point: dict) -> MoorDynLine:
    """The other line at a free point (a joint joins exactly two)."""
    attached = at_point[point.id]
    ids = ", ".join(str(ln.id) for ln in attached)
    if len(attached) > 2:
        raise _point_error(md, point, f"free point {point.id} joins {len(attached)} lines ({ids}): a bridle or a "
                           "multi-way connection, outside a LineComposition (one chain of segments)")
    if len(attached) == 1:
        raise _point_error(md, point, f"free point {point.id} ends line {ids} and joins nothing else: a free end, "
                           "not a fairlead")
    return attached[1] if attached[0] is arriving else attached[0]


def _number_of(md: MoorDynInput, lt: MoorDynLineType, attr: str, column: str) -> float:
    value = getattr(lt, attr)
    if isinstance(value, str):
        raise MoorDynFileError(md.source, lt.lineno, f"line type {lt.name!r} has {column} = {value!r} (a curve or "
                               f"a viscoelastic model): a LineType needs a constant {column}", "LINE TYPES", column)
    return float(value)


def _segment(md: MoorDynInput, line: MoorDynLine) -> Segment:
    lt = md.line_type(line.line_type)
    try:
        line_type = LineType(
            length_m=line.length_m, mass_per_length_kg_m=lt.mass_per_length_kg_m,
            ea_N=_number_of(md, lt, "ea_N", "EA"), diameter_m=lt.diameter_m,
            bending_stiffness_N_m2=_number_of(md, lt, "ei_N_m2", "EI"), cd_normal=lt.cd_normal,
            cd_tangential=math.pi * lt.cd_axial, ca_normal=lt.ca_normal, ca_tangential=lt.ca_axial)
    except InputError as err:
        raise MoorDynFileError(md.source, lt.lineno, f"line type {lt.name!r} (line {line.id}): {err}",
                               "LINE TYPES") from err
    return Segment(line_type, n_elements=line.n_segments)


def _joint(md: MoorDynInput, point: MoorDynPoint, rho: float) -> Joint:
    if any(point.force_N):
        raise _point_error(md, point, f"free point {point.id} has a steady force {point.force_N} N, which a Joint "
                           "cannot hold")
    try:
        return Joint(mass_kg=point.mass_kg, volume_m3=point.volume_m3, drag_area_m2=point.cda_m2,
                     added_mass_kg=point.ca * rho * point.volume_m3)
    except InputError as err:
        raise _point_error(md, point, f"free point {point.id}: {err}") from err
