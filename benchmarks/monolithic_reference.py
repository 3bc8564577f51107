"""The quasi-static analysis solved monolithically: the h -> 0 reference of the co-simulation (issue 25).

Run by hand (about 40 s per 1000 s of record at h = 0.1 s here)::

    python benchmarks/monolithic_reference.py [--steps 0.2,0.1,0.05] [--duration 3600]
        [--system examples/jip_spar.toml] [--case waves] [--variant monolithic] [--out FILE.json]

The same physics as the co-simulated quasi-static analysis (the hull's model, the lines' catenaries,
the waves' field, all built from the Hull.fmu, MooringLine.fmu and Waves.fmu parameters of the
analysis plan), integrated with one classical RK4 over the whole system:

* ``monolithic``: at every Runge-Kutta stage the hull's water points are laid for the stage's pose
  and for the surface at the stage's time (the elevation at its surface point, two fixed-point
  passes), the waves are evaluated there and then, and the lines' forces are those of the stage's
  fairlead positions. No value is held or extrapolated over a step, so the result converges at RK4's
  order and its h -> 0 limit is that of the co-simulation, with nothing exchanged.
* ``exchange``: Hull.fmu's step as the built-in master drives it, emulated with the library: the waves
  at t_k at the points laid at the end of the step before (for the surface one step on), moved on
  their tangents over the step by the rates of ``tangent_rates`` (the acceleration input for the
  velocity; the change since the step before for the acceleration and the pressure; the elevation
  rate), the lines' forces at t_k with their interface Jacobians. It reproduces the co-simulation's
  statistics (tested to 5 digits by hand, docs/coupling.md), so it isolates what the exchange does.
* ``exchange_held``: the same with the forces held (no Jacobians): the explicit coupling.

Statistics over t in [ramp, ramp + duration) (the file's ramp), with the project's
``record_statistics``: LF, WF and total std of surge, heave (m) and pitch (deg), and line 1's mean, WF
and LF fairlead tension (kN), printed as JSON per h and written to ``--out``.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _defaults(table) -> dict:
    return {v.name: v.default for v in table.variables if v.causality in ("parameter", "input")}


class System:
    """The physics of a quasi-static plan, built from its FMU parameters (no FMU is run)."""

    def __init__(self, system, case: str, duration_s: float):
        from moorcosim.fmus.hull.interface import build_hull, hull_table
        from moorcosim.fmus.mooring_line.interface import build_line, mooring_line_table
        from moorcosim.fmus.waves.interface import build_wave_field, waves_table
        from moorcosim.orchestrator.analyses.analysis import plan_analysis
        from moorcosim.orchestrator.cosim.build import build_fmus_in_child

        with tempfile.TemporaryDirectory() as fmus:   # the plan reads the FMUs' sizes
            build_fmus_in_child(Path(fmus), system)
            plan = plan_analysis(system, case, "quasi_static", system.analysis.ramp_s + duration_s, fmus)
        instances = {i.name: i for i in plan.instances}
        self.layout = system.members_hull()
        self.model, self.state0 = build_hull({**_defaults(hull_table(self.layout)), **instances["hull"].parameters},
                                             self.layout)
        self.lines = [build_line({**_defaults(mooring_line_table()), **instances[name].parameters})
                      for name in plan.line_names]
        self.field = build_wave_field({**_defaults(waves_table()), **instances["waves"].parameters})
        self.n = self.model.n_points
        # the first member's surface point (the spar's top strip): its elevation lays the strips
        from moorcosim.fmus.hull.member_kernels import I_SURF

        if len(self.layout.members) != 1:
            raise SystemExit("monolithic_reference.py: a hull of one member only (the surface of each member "
                             "would need its own point)")
        self.surface_point = int(self.model.hydro.mi[0, I_SURF])

    def forces(self, state, stiffness: bool = False):
        x = self.model.outputs(state).fairlead_positions_m
        solutions = [line.solve_forces(xj) for line, xj in zip(self.lines, x)]
        forces = np.array([s[0][:3] for s in solutions])
        tension = solutions[0][0].fairlead_tension_N
        if not stiffness:
            return forces, None, tension
        return forces, np.array([line.stiffness_N_m(s[1]) for line, s in zip(self.lines, solutions)]), tension

    def water(self, t_s, state, surface):
        """The water kinematics at the points laid for ``state`` and the surface z (N,), and the surface
        at the surface point then (N,)."""
        from moorcosim.fmus.hull.hull_model import WaterKinematics

        kin = self.field.kinematics(t_s, self.model.water_points(state, surface))
        eta = np.full(self.n, kin.elevation_m[self.surface_point])
        rate = np.full(self.n, kin.elevation_rate_m_s[self.surface_point])
        return kin, WaterKinematics(kin.velocity_m_s, kin.acceleration_m_s2, kin.dynamic_pressure_Pa, eta, rate)


def run(s: System, h_s: float, total_s: float, variant: str):
    """(time series of surge, heave (m), pitch (rad), line-1 tension (N)) at t = k h, k = 0..steps."""
    from moorcosim.fmus.hull.hull_model import tangent_rates

    model, y = s.model, s.state0.copy()
    steps = int(round(total_s / h_s))
    out = np.empty((steps + 1, 4))
    cg = s.layout.cg_m

    def record(k, state, tension):
        out[k] = (state[0] - cg[0], state[2] - cg[2], state[7], tension)

    surface = np.zeros(s.n)
    if variant == "monolithic":
        def derivative(t, state, surface):
            _, water = s.water(t, state, surface)        # two passes: the surface at the stage's pose
            _, water = s.water(t, state, water.elevation_m)
            forces, _, tension = s.forces(state)
            return model.derivative(state, water._replace(elevation_rate_m_s=None), forces), water.elevation_m, tension

        for k in range(steps):
            t = k * h_s
            k1, surface, tension = derivative(t, y, surface)
            record(k, y, tension)
            k2 = derivative(t + h_s / 2, y + h_s / 2 * k1, surface)[0]
            k3 = derivative(t + h_s / 2, y + h_s / 2 * k2, surface)[0]
            k4 = derivative(t + h_s, y + h_s * k3, surface)[0]
            y = y + h_s / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        record(steps, y, s.forces(y)[2])
        return out
    jacobian = variant == "exchange"
    points_surface, previous = np.zeros(s.n), None
    for k in range(steps):
        kin, water = s.water(k * h_s, y, points_surface)
        rates = tangent_rates(water, previous, h_s if previous is not None else 0.0)
        previous = (kin.acceleration_m_s2.copy(), kin.dynamic_pressure_Pa.copy())
        forces, stiffness, tension = s.forces(y, jacobian)
        record(k, y, tension)
        y = model.advance(y, h_s, water, forces, rates, fairlead_stiffness_N_m=stiffness)
        points_surface = water.elevation_m + h_s * water.elevation_rate_m_s    # laid for the surface one step on
    record(steps, y, s.forces(y)[2])
    return out


def statistics(series, h_s: float, ramp_s: float, duration_s: float) -> dict:
    from moorcosim.orchestrator.results.statistics import record_statistics

    first, count = int(round(ramp_s / h_s)), int(round(duration_s / h_s))
    window = slice(first, first + count)
    out = {}
    for column, name, scale, keys in ((0, "surge", 1.0, ("std_lf", "std_wf", "std_total")),
                                      (1, "heave", 1.0, ("std_lf", "std_wf", "std_total")),
                                      (2, "pitch", 180.0 / math.pi, ("std_lf", "std_wf", "std_total")),
                                      (3, "line1_tension", 1e-3, ("mean", "std_wf", "std_lf"))):
        stats = record_statistics(series[window, column] * scale, h_s)
        out.update({f"{name}_{key}": float(stats[key]) for key in keys})
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--system", default=str(ROOT / "examples" / "jip_spar.toml"))
    parser.add_argument("--case", default="waves")
    parser.add_argument("--steps", default="0.2,0.1,0.05", help="macro steps h, s, comma-separated")
    parser.add_argument("--duration", type=float, default=3600.0, help="record after the ramp, s (default 3600)")
    parser.add_argument("--variant", choices=("monolithic", "exchange", "exchange_held"), default="monolithic")
    parser.add_argument("--out", default=None, help="JSON file of the results (default: printed only)")
    args = parser.parse_args(argv)

    from moorcosim.orchestrator.system.file import load_system

    system = load_system(args.system)
    s = System(system, args.case, args.duration)
    ramp = system.analysis.ramp_s
    results = []
    for h in (float(v) for v in args.steps.split(",")):
        start = time.perf_counter()
        series = run(s, h, ramp + args.duration, args.variant)
        row = {"variant": args.variant, "h_s": h, "wall_s": time.perf_counter() - start,
               **statistics(series, h, ramp, args.duration)}
        results.append(row)
        print(json.dumps(row), flush=True)
    if args.out:
        Path(args.out).write_text(json.dumps({"system": args.system, "case": args.case, "duration_s": args.duration,
                                              "ramp_s": ramp, "results": results}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
