"""Variable table of MooringLine.fmu (public interface: keep the names) and its parameter map.

Defaults are line 1 of the reference case at rest (``docs/reference-case.md``): the anchor
placed so that the top tension at the design-draft fairlead is the 1.37e7 N pretension, the
fairlead inputs at that fairlead. So the FMU runs standalone out of the box.

The last nine outputs, ``fairlead_kxx`` .. ``fairlead_kzz`` (row-major, N/m), are the interface
Jacobian d(fairlead_f{r})/d(fairlead_{c}) of the force of the line on the fairlead with respect to
the fairlead position, earth frame, for a master that couples implicitly or predicts the line's
reaction: quasi-static mode the catenary's (exact, with the forces), dynamic mode the quasi-static
stiffness of the same line (its catenary, frictionless, at the fairlead's position at the end of the
step), since the finite elements have no cheap tangent; 0 once the line has broken. They come after every other
variable so that those keep their value references.
"""
from __future__ import annotations

import math
from functools import lru_cache

from ..common import reference_case as ref
from ..common.validation import InputError, check_positive, check_range
from ..common.variables import VariableTable, boolean, integer, real, real_family, string

MODES = ("quasi_static", "dynamic")


@lru_cache(maxsize=1)
def reference_anchor_radius_m() -> float:
    """Horizontal distance from the spar's centreline to each anchor, m (from the pretension)."""
    from .catenary import anchor_radius_for_pretension
    from .line_type import reference_line_type

    lt = reference_line_type()
    return anchor_radius_for_pretension(
        ref.PRETENSION_N, ref.FAIRLEAD_RADIUS_M, ref.FAIRLEAD_Z_M, -ref.WATER_DEPTH_M, lt.length_m, lt.ea_N,
        lt.wet_weight_N_m(ref.WATER_DENSITY_KG_M3, ref.GRAVITY_M_S2))


def reference_anchor(line: int) -> tuple[float, float, float]:
    """Earth-frame anchor position (m) of line 1..4 of the reference case, rounded to 1e-9 m (below
    the pretension solve's tolerance, so the defaults do not move with the last bits of a solver)."""
    azimuth = math.radians(ref.LINE_AZIMUTHS_DEG[line - 1])
    radius = reference_anchor_radius_m()
    return (round(radius * math.cos(azimuth), 9) + 0.0, round(radius * math.sin(azimuth), 9) + 0.0,
            -ref.WATER_DEPTH_M)


#: the description of the ``composition`` parameter (the modelDescription's): the JSON form of
#: :func:`.composition.composition_from_json`
COMPOSITION_DESCRIPTION = (
    "multi-segment line as JSON text; empty: one segment of the scalar parameters length .. ca_normal and "
    "n_elements. Else {\"segments\": [{\"length_m\", \"mass_per_length_kg_m\", \"ea_N\", \"diameter_m\", "
    "\"bending_stiffness_N_m2\", \"cd_normal\", \"cd_tangential\", \"ca_normal\": numbers; optional "
    "\"ca_tangential\" (0), \"mbl_N\" (null), \"drag_diameter_m\" (null), \"n_elements\" (10)}, ...] anchor first, "
    "\"joints\": "
    "[{\"mass_kg\", \"volume_m3\", \"drag_area_m2\", \"added_mass_kg\": numbers, each optional (0)}, ...] one "
    "between each two segments, optional}, SI units; it replaces length .. ca_normal, and n_elements must then be "
    "0 or the sum of the segments' n_elements")

#: top nodes that take water kinematics in the default build: for the reference sea the wave
#: kinematics fall under 1 % of their surface value below z = ln(0.01) g / omega_p^2 = -225 m
#: (deep water, Tp = 14 s); at rest the top four nodes of 20 elements reach down to z = -385 m
DEFAULT_WATER_NODES = 4


#: segments whose values the default build outputs (chain-polyester-chain and shorter)
DEFAULT_SEGMENT_OUTPUTS = 3

#: the per-segment output families ``<stem>[i]`` (i = 1 at the anchor), in the table's order and that of
#: :class:`.segments.SegmentValues`: largest tension (N), least height above the seabed (m), tension at
#: the anchor-side end and at the fairlead-side end (N)
SEGMENT_FAMILIES = ("segment_max_tension", "segment_clearance", "segment_anchor_end_tension",
                    "segment_fairlead_end_tension")


#: (row, column) of the fairlead stiffness outputs ``fairlead_k{row}{column}``, row-major, the last
#: variables of the table: d(fairlead force along row)/d(fairlead position along column), N/m
#: (:meth:`.quasi_static.QuasiStaticLine.stiffness_N_m`)
STIFFNESS_OUTPUTS = tuple((r, c) for r in "xyz" for c in "xyz")


def mooring_line_table(water_nodes: int = DEFAULT_WATER_NODES, node_outputs: int = 0,
                       segment_outputs: int = DEFAULT_SEGMENT_OUTPUTS) -> VariableTable:
    """The MooringLine.fmu interface, with ``water_nodes`` top nodes taking water kinematics,
    ``node_outputs`` node-position outputs (0: none; else n_elements + 1) and the values of up to
    ``segment_outputs`` segments (:data:`SEGMENT_FAMILIES`, :mod:`.segments`), and last the nine
    fairlead stiffness outputs ``fairlead_k{r}{c}`` (:data:`STIFFNESS_OUTPUTS`, N/m): the interface
    Jacobian d(fairlead force)/d(fairlead position) of the force of the line on the fairlead, earth
    frame; negative semi-definite without seabed friction; 0 once broken."""
    from .line_type import reference_line_type

    lt = reference_line_type()
    anchor = reference_anchor(1)
    fairlead = ref.fairlead_at_rest(1)
    params = [
        string("mode", "parameter", "line model: 'quasi_static' (elastic catenary) or 'dynamic' (finite elements)",
               "quasi_static"),
        real("length", "parameter", "m", "unstretched length, > 0", lt.length_m),
        real("mass_per_length", "parameter", "kg/m", "mass per unit unstretched length in air, > 0",
             lt.mass_per_length_kg_m),
        real("EA", "parameter", "N", "axial stiffness, > 0", lt.ea_N),
        real("diameter", "parameter", "m", "hydrodynamic (volume-equivalent) diameter, > 0", lt.diameter_m),
        real("bending_stiffness", "parameter", "N.m2", "bending stiffness EI, >= 0 (finite elements only)",
             lt.bending_stiffness_N_m2),
        real("cd_normal", "parameter", "1", "normal drag coefficient on the diameter, >= 0", lt.cd_normal),
        real("cd_tangential", "parameter", "1", "tangential drag coefficient on the diameter, >= 0",
             lt.cd_tangential),
        real("ca_normal", "parameter", "1", "normal added-mass coefficient, >= 0", lt.ca_normal),
        real("anchor_x", "parameter", "m", "anchor x, earth frame", anchor[0]),
        real("anchor_y", "parameter", "m", "anchor y, earth frame", anchor[1]),
        real("anchor_z", "parameter", "m", "anchor z, earth frame: on the seabed, z = -depth", anchor[2]),
        real("depth", "parameter", "m", "water depth: the flat seabed is z = -depth, > 0", ref.WATER_DEPTH_M),
        real("rho", "parameter", "kg/m3", "water density, > 0", ref.WATER_DENSITY_KG_M3),
        real("g", "parameter", "m/s2", "acceleration of gravity, > 0", ref.GRAVITY_M_S2),
        real("seabed_stiffness", "parameter", "N/m2",
             "seabed stiffness per unit line length per m of penetration (finite elements), > 0",
             ref.SEABED_STIFFNESS_N_M2),
        real("seabed_damping", "parameter", "N.s/m2",
             "seabed damping per unit line length per m/s into the seabed (finite elements), >= 0",
             ref.SEABED_DAMPING_N_S_M2),
        real("seabed_friction", "parameter", "1", "seabed friction coefficient (catenary only), >= 0", 0.0),
        integer("n_elements", "parameter", "number of equal finite elements, >= 1; with a composition: 0 or "
                "the sum of its segments' n_elements", ref.DEFAULT_ELEMENTS),
        real("current_speed", "parameter", "m/s", "uniform current when no water kinematics are connected, >= 0",
             0.0),
        real("current_heading", "parameter", "rad", "direction the current flows towards, from +x towards +y", 0.0),
        real("line_dt", "parameter", "s", "time step of the finite-element line; each FMU step must be a whole "
             "number of them (dynamic mode), > 0", 0.025),
        boolean("use_water_inputs", "parameter", "dynamic mode: take the water velocity and acceleration inputs at "
                f"the top {water_nodes} nodes (else the line's own current, no waves)", False),
        string("composition", "parameter", COMPOSITION_DESCRIPTION, ""),
        real("break_time", "parameter", "s", "time at which the line breaks at the fairlead: from the first step "
             "that ends at or after it the force outputs (fairlead and anchor) and min_tension are 0, broken is "
             "true and the line is no longer computed; < 0: never", -1.0),
    ]
    inputs = [
        real("fairlead_x", "input", "m", "fairlead position x, earth frame", fairlead[0]),
        real("fairlead_y", "input", "m", "fairlead position y, earth frame", fairlead[1]),
        real("fairlead_z", "input", "m", "fairlead position z, earth frame", fairlead[2]),
        real("fairlead_vx", "input", "m/s", "fairlead velocity x, earth frame", 0.0),
        real("fairlead_vy", "input", "m/s", "fairlead velocity y, earth frame", 0.0),
        real("fairlead_vz", "input", "m/s", "fairlead velocity z, earth frame", 0.0),
    ]
    for stem, unit, what in (("water_vx", "m/s", "water velocity x"), ("water_vy", "m/s", "water velocity y"),
                             ("water_vz", "m/s", "water velocity z"), ("water_ax", "m/s2", "water acceleration x"),
                             ("water_ay", "m/s2", "water acceleration y"), ("water_az", "m/s2", "water acceleration z")):
        inputs += real_family(stem, water_nodes, "input", unit, f"{what} (waves plus current, earth frame) at water "
                              "node i (i = 1 at the fairlead), used when use_water_inputs")
    outputs = [
        real("fairlead_fx", "output", "N", "force of the line on the fairlead, x, earth frame", 0.0),
        real("fairlead_fy", "output", "N", "force of the line on the fairlead, y, earth frame", 0.0),
        real("fairlead_fz", "output", "N", "force of the line on the fairlead, z, earth frame", 0.0),
        real("fairlead_tension", "output", "N", "magnitude of the fairlead force", 0.0),
        real("anchor_fx", "output", "N", "force of the line on the anchor, x, earth frame", 0.0),
        real("anchor_fy", "output", "N", "force of the line on the anchor, y, earth frame", 0.0),
        real("anchor_fz", "output", "N", "force of the line on the anchor, z, earth frame", 0.0),
        real("anchor_tension", "output", "N", "magnitude of the anchor force", 0.0),
        real("min_tension", "output", "N", "minimum tension along the line (<= 0: slack or in compression)", 0.0),
        boolean("slack", "output", "true when the minimum tension is <= 0", False),
        boolean("broken", "output", "true once the line has broken (break_time)", False),
    ]
    for axis in "xyz":
        outputs += real_family(f"water_node_{axis}", water_nodes, "output", "m", f"position {axis} of water node i "
                               "(i = 1 at the fairlead): where to evaluate the water kinematics")
    for axis in "xyz":
        outputs += real_family(f"node_{axis}", node_outputs, "output", "m", f"position {axis} of node i (i = 1 at the "
                               "anchor), earth frame")
    outputs += real_family("segment_max_tension", segment_outputs, "output", "N",
                           "largest tension in segment i (i = 1 at the anchor) now; 0 beyond the line's segments and "
                           "once broken")
    outputs += real_family("segment_clearance", segment_outputs, "output", "m",
                           "least height of segment i (i = 1 at the anchor) above the seabed now (0: touching it, "
                           "< 0: pressed into it); 0 beyond the line's segments and once broken")
    outputs += real_family("segment_anchor_end_tension", segment_outputs, "output", "N",
                           "tension at the anchor-side end of segment i (i = 1 at the anchor) now: the catenary's just "
                           "above the joint below it (segment 1: the anchor tension), the finite elements' node "
                           "tension at its first node (a joint's node shared by its two segments); 0 beyond the "
                           "line's segments and once broken")
    outputs += real_family("segment_fairlead_end_tension", segment_outputs, "output", "N",
                           "tension at the fairlead-side end of segment i (i = 1 at the anchor) now: the catenary's "
                           "just below the joint above it (the last segment: the fairlead tension), the finite "
                           "elements' node tension at its last node; 0 beyond the line's segments and once broken")
    # last, so that every variable above keeps its value reference
    outputs += [real(f"fairlead_k{r}{c}", "output", "N/m", f"interface Jacobian: d(fairlead_f{r})/d(fairlead_{c}), "
                     "the fairlead force's derivative with respect to the fairlead position, earth frame "
                     "(quasi-static: the catenary's; dynamic: the catenary's at the fairlead at the end of the step, "
                     "the line's quasi-static stiffness); 0 once broken", 0.0)
                for r, c in STIFFNESS_OUTPUTS]
    return VariableTable(
        "MooringLine",
        "One mooring line between a pinned anchor and a moving fairlead: elastic catenary "
        "(quasi-static) or Garrett-rod finite elements",
        tuple(params + inputs + outputs),
    )


#: physics argument name -> MooringLine.fmu variable name, so that errors name what the user set
_FMU_NAMES = {
    "length_m": "length", "mass_per_length_kg_m": "mass_per_length", "ea_N": "EA", "diameter_m": "diameter",
    "bending_stiffness_N_m2": "bending_stiffness", "anchor_z": "anchor_z", "seabed_z": "depth",
    "fairlead_m[2]": "fairlead_z", "fairlead_m[0]": "fairlead_x", "fairlead_m[1]": "fairlead_y",
    "wet_weight_N_m": "mass_per_length", "rho_kg_m3": "rho", "g_m_s2": "g",
    "friction_coefficient": "seabed_friction", "seabed_z_m": "depth",
    "anchor_m[0]": "anchor_x", "anchor_m[1]": "anchor_y", "anchor_m[2]": "anchor_z",
    "anchor[0]": "anchor_x", "anchor[1]": "anchor_y", "anchor[2]": "anchor_z",
    "fairlead[0]": "fairlead_x", "fairlead[1]": "fairlead_y", "fairlead[2]": "fairlead_z",
    "fairlead_velocity[0]": "fairlead_vx", "fairlead_velocity[1]": "fairlead_vy", "fairlead_velocity[2]": "fairlead_vz",
    "stiffness_N_m2": "seabed_stiffness", "seabed_stiffness": "seabed_stiffness", "seabed_damping": "seabed_damping",
    "depth_m": "depth", "friction": "seabed_friction", "fairlead_m": "fairlead",
}


def fmu_error(error: InputError) -> InputError:
    """The same error with the physics argument renamed to the MooringLine.fmu variable (a segment's
    or a joint's field of a multi-segment line: ``composition.segments[i].key``)."""
    name = _FMU_NAMES.get(error.field, error.field)
    if name.startswith(("segments[", "joints[")):
        name = "composition." + name.replace(".line_type.", ".").replace(".wet_weight_N_m", ".mass_per_length_kg_m")
    return InputError(name, error.value, error.allowed, error.unit, error.index)


def line_composition(parameters: dict):
    """(the :class:`~.composition.LineComposition` the MooringLine.fmu parameters describe, whether
    it came from the ``composition`` parameter). Empty ``composition``: one segment of the scalar
    parameters with ``n_elements`` elements; else its JSON text, and ``n_elements`` must be 0 or the
    sum of its segments' counts. Raises InputError naming the MooringLine.fmu variable."""
    from .composition import LineComposition, composition_from_json
    from .line_type import LineType

    p = parameters
    text = p.get("composition", "")
    if not text.strip():
        try:
            line_type = LineType(
                length_m=p["length"], mass_per_length_kg_m=p["mass_per_length"], ea_N=p["EA"],
                diameter_m=p["diameter"], bending_stiffness_N_m2=p["bending_stiffness"], cd_normal=p["cd_normal"],
                cd_tangential=p["cd_tangential"], ca_normal=p["ca_normal"])
            return LineComposition.uniform(line_type, p["n_elements"]), False
        except InputError as error:
            raise fmu_error(error) from None
    composition = composition_from_json(text)
    total = composition.n_elements
    if p["n_elements"] not in (0, total):
        counts = " + ".join(str(s.n_elements) for s in composition.segments)
        raise InputError("n_elements", p["n_elements"], f"must be 0 or {total}, the composition's element count "
                         f"(composition.segments[*].n_elements: {counts}), when a composition is given")
    return composition, True


def build_line(parameters: dict, water_nodes: int = 0, composition=None):
    """The line model that the MooringLine.fmu parameters (name -> value) describe.

    ``composition``: the parameters' :func:`line_composition` if already made. Quasi-static mode:
    :func:`~.quasi_static.quasi_static_line` (the single catenary for one segment, the multi-segment
    catenary otherwise); ``'dynamic'``: a :class:`~.dynamic_line.DynamicLine` in its static shape at
    the fairlead inputs' start values (``parameters`` holds those too) over a
    :class:`~.rod_line.RodLine` (``RodLine.from_composition`` for several segments). Raises
    InputError naming the MooringLine.fmu variable.
    """
    from .dynamic_line import DynamicLine
    from .quasi_static import quasi_static_line
    from .rod_line import RodLine, Seabed

    p = parameters
    if p["mode"] not in MODES:
        raise InputError("mode", repr(p["mode"]), f"must be one of {', '.join(repr(m) for m in MODES)}")
    try:
        check_positive("depth", p["depth"], "m")
        if composition is None:
            composition = line_composition(p)[0]
        anchor = (p["anchor_x"], p["anchor_y"], p["anchor_z"])
        if p["mode"] == "quasi_static":
            return quasi_static_line(composition, anchor, rho_kg_m3=p["rho"], g_m_s2=p["g"], seabed_z_m=-p["depth"],
                                     friction_coefficient=p["seabed_friction"])
        from moorcosim.fmus.waves.current import CurrentProfile

        check_range("current_speed", p["current_speed"], 0.0, None, unit="m/s")
        current = CurrentProfile.uniform(p["current_speed"], p["current_heading"]) if p["current_speed"] > 0 else None
        seabed = Seabed(-p["depth"], p["seabed_stiffness"], p["seabed_damping"])
        if len(composition.segments) == 1:
            segment = composition.segments[0]
            line = RodLine(segment.line_type, segment.n_elements, anchor, p["rho"], p["g"], seabed, current=current)
        else:
            line = RodLine.from_composition(composition, anchor, p["rho"], p["g"], seabed, current=current)
        if abs(line.anchor_m[2] - seabed.z_m) > 1e-6:
            raise InputError("anchor_z", line.anchor_m[2], f"must equal the seabed z = {seabed.z_m:.6g} m", "m")
        fairlead = (p["fairlead_x"], p["fairlead_y"], p["fairlead_z"])
        return DynamicLine(line, fairlead, p["line_dt"], water_nodes=min(water_nodes, line.n_elements + 1))
    except InputError as error:
        raise fmu_error(error) from None
