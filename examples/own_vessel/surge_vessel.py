"""MooringLine.fmu on your own vessel: a surge-only vessel model in plain Python, moored by four
instances of MooringLine.fmu, co-simulated with FMPy.

    python examples/own_vessel/surge_vessel.py --fmu build/fmus/MooringLine.fmu [--mode dynamic]
           [--force 1e6] [--duration 200] [--out vessel.csv]

Needs only FMPy and numpy here (``pip install fmpy numpy``); the FMU itself runs Python inside this
process and needs numpy, scipy and numba (docs/fmu-reuse.md). Build the FMU with
``moorcosim build-fmus --out build/fmus``.

The vessel (replace it with yours): a rigid body moving in surge only, x(t) in m (heave, pitch
and the rest restrained), total mass ``mass_kg`` (structure plus added mass), linear damping
``damping_N_s_m``, and a steady environmental force ``force_N`` along +x ramped in over
``ramp_s``. Its four fairleads are fixed on it at the reference case's points (radius 20.27 m,
z = -106.62 m, azimuths 180, 270, 0, 90 deg), so the lines are the reference case's: anchors
1576.51 m from the centre on the seabed (1018 m), pretension 1.37e7 N each.

Coupling (what the built-in master of moorcosim does, Gauss-Seidel): per macro step h,

1. the vessel steps from t_k to t_{k+1} with the lines' fairlead forces of t_k
   (``fairlead_f{x,y,z}``, N, the force of the line on the fairlead, earth frame);
2. each line then steps with its fairlead position input at t_k (``fairlead_{x,y,z}``, m) and
   its velocity input the secant (x_{k+1} - x_k) / h (``fairlead_v{x,y,z}``, m/s): the line moves
   its top on the chord to where the vessel now is.

A master that cannot step the vessel first (fixed-step Jacobi, e.g. libcosim) passes x_k and the
vessel's own velocity v_k instead; see docs/fmu-reuse.md for what that changes.

Printed and written (``--out``, CSV): time_s, surge_m, line{j}_tension_N. With a steady force the
vessel settles where the lines' horizontal restoring force balances it (about 14 m for 1 MN).
"""
from __future__ import annotations

import argparse
import csv
import math
import shutil

import numpy as np

FAIRLEAD_RADIUS_M, FAIRLEAD_Z_M = 20.27, -106.62
ANCHOR_RADIUS_M, DEPTH_M = 1576.512259547, 1018.0  # MooringLine.fmu's default line 1, at each azimuth
AZIMUTHS_DEG = (180.0, 270.0, 0.0, 90.0)


class SurgeVessel:
    """Your vessel: surge x (m) and its velocity v (m/s) under a force (N), semi-implicit Euler."""

    def __init__(self, mass_kg: float, damping_N_s_m: float):
        self.mass_kg, self.damping_N_s_m = mass_kg, damping_N_s_m
        self.x_m, self.v_m_s = 0.0, 0.0

    def step(self, h_s: float, force_N: float) -> None:
        self.v_m_s += h_s * (force_N - self.damping_N_s_m * self.v_m_s) / self.mass_kg
        self.x_m += h_s * self.v_m_s

    def fairleads_m(self) -> np.ndarray:
        """(4, 3) fairlead positions, earth frame, m."""
        a = np.radians(AZIMUTHS_DEG)
        return np.column_stack([FAIRLEAD_RADIUS_M * np.cos(a) + self.x_m, FAIRLEAD_RADIUS_M * np.sin(a),
                                np.full(4, FAIRLEAD_Z_M)])


class Line:
    """One MooringLine.fmu instance in FMPy, by variable name."""

    def __init__(self, unzipped: str, model_description, name: str, parameters: dict):
        from fmpy.fmi2 import FMU2Slave

        self.md = model_description
        self.vr = {v.name: v.valueReference for v in model_description.modelVariables}
        self.types = {v.name: v.type for v in model_description.modelVariables}
        self.fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipped,
                             modelIdentifier=model_description.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for key, value in parameters.items():  # parameters and the fairlead's start position
            setter = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean,
                      "String": self.fmu.setString}[self.types[key]]
            setter([self.vr[key]], [value])
        self.fmu.exitInitializationMode()  # a dynamic line takes its static shape at the fairlead here
        self.inputs = [self.vr[n] for n in ("fairlead_x", "fairlead_y", "fairlead_z",
                                            "fairlead_vx", "fairlead_vy", "fairlead_vz")]
        self.outputs = [self.vr[n] for n in ("fairlead_fx", "fairlead_fy", "fairlead_fz", "fairlead_tension")]

    def set_fairlead(self, position_m, velocity_m_s) -> None:
        self.fmu.setReal(self.inputs, [*map(float, position_m), *map(float, velocity_m_s)])

    def step(self, t_s: float, h_s: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t_s, communicationStepSize=h_s)

    def forces(self) -> np.ndarray:
        """fairlead force x, y, z (N, on the vessel) and the fairlead tension (N)."""
        return np.array(self.fmu.getReal(self.outputs))

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


def simulate(fmu_path: str, mode: str = "dynamic", force_N: float = 1.0e6, duration_s: float = 200.0,
             h_s: float = 0.1, mass_kg: float = 6.0e6, damping_N_s_m: float = 1.3e6, ramp_s: float = 20.0):
    """Run the vessel and its four lines; return (time_s (n,), surge_m (n,), tension_N (n, 4))."""
    from fmpy import extract, read_model_description

    md = read_model_description(fmu_path)
    unzipped = extract(fmu_path)
    vessel = SurgeVessel(mass_kg, damping_N_s_m)
    lines = []
    try:
        for j, (azimuth, fairlead) in enumerate(zip(np.radians(AZIMUTHS_DEG), vessel.fairleads_m()), start=1):
            parameters = {"mode": mode, "anchor_x": ANCHOR_RADIUS_M * math.cos(azimuth),
                          "anchor_y": ANCHOR_RADIUS_M * math.sin(azimuth), "anchor_z": -DEPTH_M,
                          "fairlead_x": fairlead[0], "fairlead_y": fairlead[1], "fairlead_z": fairlead[2]}
            lines.append(Line(unzipped, md, f"line{j}", parameters))
        steps = int(round(duration_s / h_s))
        time_s = h_s * np.arange(steps + 1)
        surge, tension = np.zeros(steps + 1), np.zeros((steps + 1, 4))
        for line, fairlead in zip(lines, vessel.fairleads_m()):  # quasi-static lines: forces for this position
            line.set_fairlead(fairlead, np.zeros(3))
        for k in range(steps + 1):
            out = np.array([line.forces() for line in lines])
            surge[k], tension[k] = vessel.x_m, out[:, 3]
            if k == steps:
                break
            environment = force_N * min(1.0, time_s[k] / ramp_s) if ramp_s > 0 else force_N
            before = vessel.fairleads_m()
            vessel.step(h_s, environment + out[:, 0].sum())        # 1. the vessel, with the forces of t_k
            after = vessel.fairleads_m()
            for line, x0, x1 in zip(lines, before, after):          # 2. the lines, on the chord
                if mode == "dynamic":
                    line.set_fairlead(x0, (x1 - x0) / h_s)
                    line.step(time_s[k], h_s)
                else:  # quasi-static: direct feedthrough, the catenary at the new position
                    line.step(time_s[k], h_s)
                    line.set_fairlead(x1, np.zeros(3))
        return time_s, surge, tension
    finally:
        for line in lines:
            line.close()
        shutil.rmtree(unzipped, ignore_errors=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", required=True, help="path of MooringLine.fmu")
    parser.add_argument("--mode", choices=("dynamic", "quasi_static"), default="dynamic", help="line model")
    parser.add_argument("--force", type=float, default=1.0e6, help="steady force on the vessel along +x, N")
    parser.add_argument("--duration", type=float, default=200.0, help="simulated time, s")
    parser.add_argument("--out", help="CSV file for the record")
    args = parser.parse_args(argv)
    time_s, surge, tension = simulate(args.fmu, args.mode, args.force, args.duration)
    print(f"after {time_s[-1]:g} s: surge {surge[-1]:.3f} m; fairlead tensions "
          + ", ".join(f"{t / 1e3:.0f} kN" for t in tension[-1]))
    if args.out:
        with open(args.out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time_s", "surge_m"] + [f"line{j}_tension_N" for j in range(1, 5)])
            for row in zip(time_s, surge, *tension.T):
                w.writerow([f"{v:.9g}" for v in row])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
