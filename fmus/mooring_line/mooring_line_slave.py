"""MooringLine.fmu: the thin pythonfmu slave over :mod:`moorcosim.fmus.mooring_line`.

Quasi-static mode is direct feedthrough: the outputs are the catenary's forces for the fairlead
position currently set (the velocity and water inputs are not used). Dynamic mode integrates
the finite-element line over each FMU step (the fairlead moving from the position input with
the velocity input, MoorDyn's convention); its outputs are those at the end of the step.
No ``from __future__`` import here: pythonfmu prepends a line to this file at build time.
"""

import math

import numpy as np

from moorcosim.fmus.common.slave import TableSlave
from moorcosim.fmus.common.validation import InputError
from moorcosim.fmus.mooring_line.interface import (DEFAULT_WATER_NODES, build_line, fmu_error,
                                                   mooring_line_table)


class MooringLine(TableSlave):
    """One mooring line; ``mode`` selects the quasi-static catenary or the finite-element line."""

    def __init__(self, water_nodes: int = DEFAULT_WATER_NODES, node_outputs: int = 0, **kwargs):
        super().__init__(mooring_line_table(water_nodes, node_outputs), **kwargs)
        index = self.table.index
        self.water_nodes, self.node_outputs = water_nodes, node_outputs
        self._fairlead = slice(index("fairlead_x"), index("fairlead_z") + 1)
        self._fairlead_velocity = slice(index("fairlead_vx"), index("fairlead_vz") + 1)
        # the nine force outputs are contiguous in the table: fairlead (3), its tension, anchor (3),
        # its tension, the minimum tension
        self._forces = slice(index("fairlead_fx"), index("min_tension") + 1)
        assert self._forces.stop - self._forces.start == 9
        self._slack = index("slack")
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
        # the water-node and node position outputs, one contiguous block (None without any)
        positions = [i for i, v in enumerate(self.table) if v.name.startswith(("water_node_", "node_"))]
        self._positions = slice(positions[0], positions[-1] + 1) if positions else None
        if positions and positions != list(range(positions[0], positions[-1] + 1)):
            raise ValueError("MooringLine: the node position outputs must be contiguous")
        self.line = None

    def kernel_set(self, parameters):
        return f"MooringLine {parameters['mode']}"  # the catenary's kernels or the rod's

    def setup(self, parameters):
        inputs = {v.name: self.value(v.name) for v in self.table.select("input")}
        self.line = build_line({**parameters, **inputs}, self.water_nodes)
        self.dynamic = parameters["mode"] == "dynamic"
        self.feedthrough = not self.dynamic
        if not self.dynamic:
            # node outputs: the element ends of an n_elements line (water nodes: its top ones)
            arc = np.linspace(0.0, self.line.line_type.length_m, parameters["n_elements"] + 1)
            self._qs_arc_lengths = arc if self.node_outputs else arc[len(arc) - self.water_nodes:]
            self._length_m = self.line.line_type.length_m
        self.use_water = self.dynamic and bool(parameters["use_water_inputs"]) and self.water_nodes > 0
        if self.use_water:  # (water_nodes, 3) views of the input families (the wrapper never rebinds self.real)
            k = self.water_nodes
            self._water_views = (self.real[self._water_u].reshape(3, k).T, self.real[self._water_a].reshape(3, k).T)
        # quasi-static: the node positions are computed when they are read (they cost more than the forces)
        self.lazy_outputs = None if self.dynamic or not self._positions else self._positions
        if self.dynamic and self.water_nodes:
            # where the water-node position outputs come from in the unknown vector: x of the top
            # water_nodes nodes (fairlead first), then y, then z, as the outputs are laid out
            top = self.line.line.node_r[::-1][: self.water_nodes]
            self._water_source = np.concatenate([top[:, k] for k in range(3)])
        if self.node_outputs and self.node_outputs != parameters["n_elements"] + 1:
            raise InputError("n_elements", parameters["n_elements"],
                             f"must be {self.node_outputs - 1}: this FMU was built with {self.node_outputs} node "
                             "outputs")

    def advance(self, time_s, step_s):
        if not self.dynamic:
            return
        real = self.real
        water_u, water_a = self._water_views if self.use_water else (None, None)
        try:
            self.line.advance(step_s, real[self._fairlead], real[self._fairlead_velocity], water_u, water_a)
        except InputError as error:
            raise fmu_error(error) from None

    def update_outputs(self, time_s):
        real = self.real
        if self.dynamic:
            integrator = self.line.integrator
            fx, fy, fz, ax, ay, az, minimum = integrator.outputs.tolist()  # forces on fairlead and anchor, min tension
            real[self._forces] = (fx, fy, fz, math.sqrt(fx * fx + fy * fy + fz * fz), ax, ay, az,
                                  math.sqrt(ax * ax + ay * ay + az * az), minimum)
            self.other[self._slack] = bool(minimum <= 0.0)
            if self.water_nodes:
                real[self._water_target] = integrator.x[self._water_source]
            if self.node_outputs:
                nodes = integrator.x[self.line.line.node_r]
                for k, s in enumerate(self._nodes_out):
                    real[s] = nodes[:, k]
            return
        # quasi-static: the catenary at the fairlead position now
        try:
            eq = self.line.equilibrium(real[self._fairlead])
        except InputError as error:
            raise fmu_error(error) from None
        # a catenary's tension is least at the anchor: it grows with V(s) along the suspended part
        # and falls towards the anchor (friction) along the grounded part
        fairlead, anchor = eq.end_forces(self._length_m, self.line.wet_weight_N_m)
        minimum = math.hypot(eq.h_anchor, anchor[2])  # the anchor tension
        real[self._forces] = (*fairlead, math.hypot(eq.h, eq.v), *anchor, minimum, minimum)
        self.other[self._slack] = bool(minimum <= 0.0)
        self._equilibrium = eq

    def update_lazy_outputs(self, time_s):
        """Quasi-static mode: the node positions of the catenary last solved."""
        real = self.real
        nodes = self.line.node_positions(self._equilibrium, self._qs_arc_lengths)
        if self.water_nodes:  # fairlead first: x of each, then y, then z
            real[self._water_target] = nodes[::-1][: self.water_nodes].T.ravel()
        if self.node_outputs:
            for k, s in enumerate(self._nodes_out):
                real[s] = nodes[:, k]

    def get_physics_state(self):
        if self.dynamic:
            return self.line.get_state()
        return getattr(self, "_equilibrium", None)  # quasi-static: the catenary the lazy positions come from

    def set_physics_state(self, state):
        if self.dynamic and state is not None:
            self.line.set_state(state)
        elif not self.dynamic:
            self._equilibrium = state
