"""The dynamic line: a :class:`.rod_line.RodLine` moving in time under a prescribed fairlead.

Life cycle (OpenFAST style): construct (static equilibrium at the initial fairlead position),
``advance`` one coupling step (update states), ``outputs`` (forces and minimum tension),
``get_state`` / ``set_state`` (for a master that rolls back). The time scheme is
:class:`.time_integration.TrapezoidalIntegrator`; the physics, :class:`.rod_line.RodLine`.

Water. At the ``water_nodes`` top nodes (counted from the fairlead down) the caller may supply
the total water velocity and acceleration (waves plus current, earth frame); every other node
sees the line's own steady current and no wave. Kinematics are held over a coupling step.
"""
from __future__ import annotations

from dataclasses import dataclass

import math

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite, check_integer

from .rod_line import RodLine
from .time_integration import TrapezoidalIntegrator


@dataclass(frozen=True)
class LineOutputs:
    """What a line reports after a step: forces of the line on fairlead and anchor (3,) in N
    (earth frame), the minimum tension along the line (N; <= 0 when slack or in compression)
    and the node positions (N+1, 3) in m, anchor first."""

    fairlead_force_N: np.ndarray
    anchor_force_N: np.ndarray
    min_tension_N: float
    node_positions_m: np.ndarray

    @property
    def fairlead_tension_N(self) -> float:
        return float(np.linalg.norm(self.fairlead_force_N))

    @property
    def anchor_tension_N(self) -> float:
        return float(np.linalg.norm(self.anchor_force_N))


def _vector(name: str, value) -> np.ndarray:
    """``value`` as a finite 3-vector (float array), else InputError naming ``name[i]``.

    Called twice per coupling step: kept to plain float checks (numpy's reductions cost tens
    of microseconds here).
    """
    v = np.asarray(value, dtype=float)
    if v.shape != (3,):
        raise InputError(name, v.shape, "must be a 3-vector (x, y, z)")
    x, y, z = v.tolist()
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        i = [math.isfinite(c) for c in (x, y, z)].index(False)
        raise InputError(f"{name}[{i}]", float(v[i]), "must be a finite number", index=(i,))
    return v


class DynamicLine:
    """A finite-element line in time from its static shape at ``fairlead_m`` (3,), m.

    ``line_dt_s``: the line's own time step (s, > 0); every coupling step must be a whole
    number of them. ``water_nodes``: how many top nodes may receive water kinematics.
    """

    def __init__(self, line: RodLine, fairlead_m, line_dt_s: float, water_nodes: int = 0, **integrator_options):
        if not (isinstance(line_dt_s, (int, float)) and np.isfinite(line_dt_s) and line_dt_s > 0):
            raise InputError("line_dt", line_dt_s, "must be > 0 s", "s")
        self.line = line
        self.water_nodes = check_integer("water_nodes", water_nodes, 0, line.n_elements + 1)
        fairlead = _vector("fairlead", fairlead_m)
        self.static = line.solve_static(fairlead, load_steps=2)
        self.integrator = TrapezoidalIntegrator(line, self.static.x, line_dt_s, **integrator_options)
        # the line's own water (no waves) does not change with its shape when the current is
        # uniform over depth (or absent): compute it once
        current = line.current
        self._own_water_constant = current is None or np.ptp(np.asarray(current.speed_m_s)) == 0.0
        self._own_water = None
        self._own_nodes = None

    @property
    def time_s(self) -> float:
        return self.integrator.time_s

    def water_node_positions(self) -> np.ndarray:
        """(water_nodes, 3) current positions of the nodes that take water kinematics, m,
        fairlead first: where the master should evaluate the waves."""
        nodes = self.line.node_positions(self.integrator.x)
        return nodes[::-1][: self.water_nodes].copy()

    def advance(self, step_s: float, fairlead_m, fairlead_velocity_m_s, water_velocity_m_s=None,
                water_acceleration_m_s2=None) -> None:
        """One coupling step of ``step_s``: the fairlead moves from ``fairlead_m`` with
        ``fairlead_velocity_m_s``; optional water kinematics (water_nodes, 3) at the top nodes.

        Raises InputError for non-finite inputs and StepFailure if a line step fails; in both
        cases the state stays that of the start of the coupling step.
        """
        fairlead = _vector("fairlead", fairlead_m)
        velocity = _vector("fairlead_velocity", fairlead_velocity_m_s)
        if fairlead[2] <= self.line.seabed.z_m:
            raise InputError("fairlead_z", fairlead[2], f"must be above the seabed z = {self.line.seabed.z_m:.6g} m",
                             "m")
        x = self.integrator.x
        water = None
        if water_velocity_m_s is not None or water_acceleration_m_s2 is not None:
            if self._own_water_constant:  # the own current at the nodes does not change with the shape
                if self._own_nodes is None:
                    self._own_nodes = self.line.current_at_nodes(x)
                node_u = self._own_nodes.copy()
            else:
                node_u = self.line.current_at_nodes(x)
            node_a = np.zeros_like(node_u)
            k = self.water_nodes
            for name, given, target in (("water_velocity", water_velocity_m_s, node_u),
                                        ("water_acceleration", water_acceleration_m_s2, node_a)):
                if given is not None:
                    values = np.asarray(given, dtype=float)
                    if values.shape != (k, 3):
                        raise InputError(name, values.shape, f"must have shape ({k}, 3)")
                    if not math.isfinite(values.sum()):  # one reduction; name the bad entry only then
                        check_finite(name, values)
                    target[::-1][:k] = values  # fairlead first
            water = self.line.water_at_gauss(x, node_u, node_a)
        else:
            if self._own_water is None or not self._own_water_constant:
                self._own_water = self.line.water_at_gauss(x)
            water = self._own_water
        self.integrator.advance(step_s, fairlead, velocity, water)  # restores its state if it fails

    def outputs(self) -> LineOutputs:
        """Forces, minimum tension and node positions now."""
        x = self.integrator.x
        fairlead_force, anchor_force = self.integrator.fairlead_and_anchor_forces()
        return LineOutputs(fairlead_force_N=fairlead_force, anchor_force_N=anchor_force,
                           min_tension_N=float(self.integrator.outputs[6]),
                           node_positions_m=self.line.node_positions(x).copy())

    def get_state(self):
        """A copy of the state (for a master's rollback)."""
        return self.integrator.get_state()

    def set_state(self, state) -> None:
        self.integrator.set_state(state)
