"""MooringLine.fmu: the thin pythonfmu slave over :mod:`moorcosim.fmus.mooring_line`.

Quasi-static mode is direct feedthrough: the outputs are the catenary's forces for the fairlead
position currently set (the velocity and water inputs are not used). Dynamic mode integrates
the finite-element line over each FMU step (the fairlead moving from the position input with
the velocity input, MoorDyn's convention); its outputs are those at the end of the step.
The ``composition`` parameter (JSON) makes the line multi-segment, ``break_time`` breaks it
(:class:`~moorcosim.fmus.mooring_line.breaking.BreakableLine`: from then on zero forces, ``broken``
true, one info message; node positions keep their last values).

Fairlead stiffness. The last nine outputs ``fairlead_kxx`` .. ``fairlead_kzz`` (N/m, row-major) are
the interface Jacobian d(fairlead_f{r})/d(fairlead_{c}), earth frame (negative semi-definite without
friction). Quasi-static mode: the catenary's, from the solution of the forces (written with them,
a few microseconds). Dynamic mode: the finite elements have no cheap tangent, so they are the
quasi-static stiffness of the same line (a companion catenary, frictionless, of the same
composition, anchor, water and seabed, built in setup) at the fairlead node's position now, the end
of the last step (where the force outputs are: the position input plus the step times the velocity
input); they are the FMU's lazy outputs, solved only when a master reads one after a step. Should that catenary have no solution there (or the line no catenary,
e.g. a floating segment), they keep their previous values (0 at first) and one warning is logged.
Once broken they are 0.
No ``from __future__`` import here: pythonfmu prepends a line to this file at build time.
"""

import math

import numpy as np
from pythonfmu.enums import Fmi2Status

from moorcosim.fmus.common.slave import TableSlave
from moorcosim.fmus.common.validation import InputError
from moorcosim.fmus.mooring_line.breaking import BROKEN_FORCES, BreakableLine
from moorcosim.fmus.mooring_line.interface import (
    DEFAULT_SEGMENT_OUTPUTS,
    DEFAULT_WATER_NODES,
    SEGMENT_FAMILIES,
    STIFFNESS_OUTPUTS,
    build_line,
    fmu_error,
    line_composition,
    mooring_line_table,
)
from moorcosim.fmus.mooring_line.quasi_static import quasi_static_line


class MooringLine(TableSlave):
    """One mooring line; ``mode`` selects the quasi-static catenary or the finite-element line."""

    def __init__(self, water_nodes: int = DEFAULT_WATER_NODES, node_outputs: int = 0,
                 segment_outputs: int = DEFAULT_SEGMENT_OUTPUTS, **kwargs):
        super().__init__(mooring_line_table(water_nodes, node_outputs, segment_outputs), **kwargs)
        index = self.table.index
        self.water_nodes, self.node_outputs, self.segment_outputs = water_nodes, node_outputs, segment_outputs
        self._fairlead = slice(index("fairlead_x"), index("fairlead_z") + 1)
        self._fairlead_velocity = slice(index("fairlead_vx"), index("fairlead_vz") + 1)
        # the nine force outputs are contiguous in the table: fairlead (3), its tension, anchor (3),
        # its tension, the minimum tension
        self._forces = slice(index("fairlead_fx"), index("min_tension") + 1)
        assert self._forces.stop - self._forces.start == 9
        self._slack, self._broken = index("slack"), index("broken")
        # the nine stiffness outputs, row-major and contiguous (the table's last variables)
        names = [f"fairlead_k{r}{c}" for r, c in STIFFNESS_OUTPUTS]
        self._stiffness = slice(index(names[0]), index(names[-1]) + 1)
        assert [v.name for v in self.table.variables[self._stiffness]] == names
        if water_nodes:
            # the x, y, z families of each water input follow one another in the table: one slice
            # each, read as a (3, water_nodes) block
            self._water_u = slice(self.family("water_vx").start, self.family("water_vz").stop)
            self._water_a = slice(self.family("water_ax").start, self.family("water_az").stop)
            assert self._water_u.stop - self._water_u.start == 3 * water_nodes == self._water_a.stop - self._water_a.start
            self._water_nodes_out = [self.family(f"water_node_{a}") for a in "xyz"]
            self._water_target = slice(self._water_nodes_out[0].start, self._water_nodes_out[2].stop)
        if node_outputs:
            self._nodes_out = [self.family(f"node_{a}") for a in "xyz"]
        # the per-segment families, in the order of the models' SegmentValues
        self._segment_families = [self.family(stem) for stem in SEGMENT_FAMILIES] if segment_outputs else []
        # the water-node and node position outputs and the segment values, one contiguous block
        # (None without any): in quasi-static mode they are computed when read
        positions = [i for i, v in enumerate(self.table) if v.name.startswith(("water_node_", "node_", "segment_"))]
        self._positions = slice(positions[0], positions[-1] + 1) if positions else None
        if positions and positions != list(range(positions[0], positions[-1] + 1)):
            raise ValueError("MooringLine: the node position and segment outputs must be contiguous")
        self.line = None
        self.dynamic = False
        self._companion = None  # dynamic mode: the quasi-static line whose stiffness is output

    def kernel_set(self, parameters):
        return f"MooringLine {parameters['mode']}"  # the catenary's kernels or the rod's

    def setup(self, parameters):
        inputs = {v.name: self.value(v.name) for v in self.table.select("input")}
        composition, given = line_composition(parameters)
        n_nodes = composition.n_elements + 1
        if self.node_outputs and self.node_outputs != n_nodes:
            if given:
                raise InputError("composition", f"{composition.n_elements} elements in all",
                                 f"must have {self.node_outputs - 1} elements in all (the sum of its segments' "
                                 f"n_elements): this FMU was built with {self.node_outputs} node outputs")
            raise InputError("n_elements", parameters["n_elements"],
                             f"must be {self.node_outputs - 1}: this FMU was built with {self.node_outputs} node "
                             "outputs")
        if len(composition.segments) > self.segment_outputs:
            raise InputError("composition", f"{len(composition.segments)} segments",
                             f"must have at most {self.segment_outputs}: this FMU was built with "
                             f"{self.segment_outputs} segment outputs (moorcosim build-fmus --line-segments N)")
        self.model = build_line({**parameters, **inputs}, self.water_nodes, composition)
        try:
            self.line = BreakableLine(self.model, parameters["break_time"])
        except InputError as error:
            raise fmu_error(error) from None
        self.dynamic = parameters["mode"] == "dynamic"
        self.feedthrough = not self.dynamic
        if not self.dynamic:
            # node outputs: the element ends of each segment, anchor first (water nodes: the top ones)
            arc = np.array(composition.node_arc_lengths_m())
            self._qs_arc_lengths = arc if self.node_outputs else arc[len(arc) - self.water_nodes:]
        self.use_water = self.dynamic and bool(parameters["use_water_inputs"]) and self.water_nodes > 0
        if self.use_water:  # (water_nodes, 3) views of the input families (the wrapper never rebinds self.real)
            k = self.water_nodes
            self._water_views = (self.real[self._water_u].reshape(3, k).T, self.real[self._water_a].reshape(3, k).T)
        # quasi-static: the node positions are computed when they are read (they cost more than the
        # forces); dynamic: the stiffness, a catenary solve
        self.lazy_outputs = self._stiffness if self.dynamic else self._positions
        self._companion, self._companion_warned = None, False
        self.real[self._stiffness] = 0.0
        if self.dynamic:
            try:
                self._companion = quasi_static_line(
                    composition, (parameters["anchor_x"], parameters["anchor_y"], parameters["anchor_z"]),
                    rho_kg_m3=parameters["rho"], g_m_s2=parameters["g"], seabed_z_m=-parameters["depth"],
                    friction_coefficient=0.0)
            except InputError as error:
                self._warn_stiffness(f"the line has no quasi-static catenary ({fmu_error(error)})")
        if self.dynamic and self.water_nodes:
            # where the water-node position outputs come from in the unknown vector: x of the top
            # water_nodes nodes (fairlead first), then y, then z, as the outputs are laid out
            top = self.model.line.node_r[::-1][: self.water_nodes]
            self._water_source = np.concatenate([top[:, k] for k in range(3)])

    def advance(self, time_s, step_s):
        if self.line.check_break(time_s, step_s):
            self.other[self._broken] = self.other[self._slack] = True  # read without a Real output too
            self.log(f"line broken at t = {self.line.broken_at_s:.6g} s (break_time = {self.line.break_time_s:.6g} s)",
                     Fmi2Status.ok)
        if not self.dynamic or self.line.broken:
            return
        real = self.real
        water_u, water_a = self._water_views if self.use_water else (None, None)
        try:
            self.model.advance(step_s, real[self._fairlead], real[self._fairlead_velocity], water_u, water_a)
        except InputError as error:
            raise fmu_error(error) from None

    def update_outputs(self, time_s):
        real = self.real
        self.other[self._broken] = broken = self.line.broken
        if self.dynamic and not broken:
            integrator = self.model.integrator
            fx, fy, fz, ax, ay, az, minimum = integrator.outputs.tolist()  # forces on fairlead and anchor, min tension
            real[self._forces] = (fx, fy, fz, math.sqrt(fx * fx + fy * fy + fz * fz), ax, ay, az,
                                  math.sqrt(ax * ax + ay * ay + az * az), minimum)
            self.other[self._slack] = bool(minimum <= 0.0)
            if self.water_nodes:
                real[self._water_target] = integrator.x[self._water_source]
            if self.node_outputs:
                nodes = integrator.x[self.model.line.node_r]
                for k, s in enumerate(self._nodes_out):
                    real[s] = nodes[:, k]
            if self.segment_outputs:
                self._write_segments(self.model.segment_values())
            return
        if broken:  # the broken line is no longer computed; its positions keep their last values
            forces = BROKEN_FORCES
            real[self._stiffness] = 0.0
            if self.segment_outputs:
                self._write_segments(())
        else:  # quasi-static: the catenary at the fairlead position now
            try:
                forces, state = self.line.solve_forces(real[self._fairlead])
            except InputError as error:
                raise fmu_error(error) from None
            real[self._stiffness] = self.model.stiffness_N_m(state).ravel()  # exact, with the forces
        real[self._forces] = forces
        self.other[self._slack] = bool(forces.min_tension_N <= 0.0)

    def _warn_stiffness(self, why):
        """Log, once per setup, that the dynamic mode's stiffness outputs are not computed and why."""
        if not self._companion_warned:
            self._companion_warned = True
            self.log(f"MooringLine '{self.instance_name}' at t = {self.time_s:.6g} s: the fairlead stiffness "
                     f"outputs (fairlead_k*): {why}", Fmi2Status.warning)

    def _write_segments(self, values):
        """The segment values (a :class:`~moorcosim.fmus.mooring_line.segments.SegmentValues`, each
        anchor first; () once broken) into their output families, 0 beyond the line's segments."""
        real = self.real
        for family in self._segment_families:
            real[family] = 0.0
        for family, value in zip(self._segment_families, values):
            real[family.start:family.start + len(value)] = value

    def update_lazy_outputs(self, time_s):
        """Quasi-static mode: the node positions and the segment values of the catenary last solved
        (the positions kept once broken; the segment values then 0). Dynamic mode: the stiffness
        (module docstring)."""
        if self.line.broken:
            return
        real = self.real
        if self.dynamic:
            if self._companion is None:
                return
            # at the fairlead node now, the end of the last step (x + h v of its inputs): where the
            # force outputs are
            fairlead = self.model.integrator.x[self.model.line.node_r[-1]]
            try:
                state = self._companion.solve_forces(fairlead)[1]
            except InputError as error:  # keep the previous values
                self._warn_stiffness(f"the catenary has no solution at fairlead = {fairlead.tolist()} m "
                                     f"({fmu_error(error)}); they keep their previous values")
                return
            real[self._stiffness] = self._companion.stiffness_N_m(state).ravel()
            return
        state = self.model.get_state()
        if self.water_nodes or self.node_outputs:
            nodes = self.model.node_positions(state, self._qs_arc_lengths)
            if self.water_nodes:  # fairlead first: x of each, then y, then z
                real[self._water_target] = nodes[::-1][: self.water_nodes].T.ravel()
            if self.node_outputs:
                for k, s in enumerate(self._nodes_out):
                    real[s] = nodes[:, k]
        if self.segment_outputs:
            self._write_segments(self.model.segment_values(state))

    def get_physics_state(self):
        # ((broken, when, the model's state: the dynamic line's, or the quasi-static line's last solution,
        # which the lazy positions come from), the companion catenary's last solution: its warm start)
        if self.line is None:
            return None
        return self.line.get_state(), None if self._companion is None else self._companion.get_state()

    def set_physics_state(self, state):
        if state is not None:
            self.line.set_state(state[0])
            if self._companion is not None:
                self._companion.set_state(state[1])
