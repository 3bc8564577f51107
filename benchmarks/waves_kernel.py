"""Cost of the wave kinematics kernel per call, at the coupled run's query points.

Run by hand: ``python benchmarks/waves_kernel.py [--calls 2000] [--repeats 5]``. Evaluates the
reference sea (JONSWAP Hs 13.1 m, Tp 14 s, gamma 2, 200 components, 1018 m of water, the Waves.fmu
defaults) at the coupled run's 56 query points: the hull's 40 water points (keel centre, then 39
strip centres, evenly spaced along the spar's axis, tilted by a slow pitch and moved by surge, laid
as ``fmus/hull`` ``points_along_axis`` does, from z = -198.1 m up to the free surface) and 16
scattered line nodes near the four fairleads (about (+-30, +-30, -70..-106) m). Calls are at
t = 400 + 0.1 k s, k = 0 .. calls - 1, once without current and once with a 1 m/s uniform current.

Prints, per case, microseconds per call of ``WaveField.evaluate_into``'s ``_kinematics_kernel``,
called directly with the field's own arguments: the median over all calls and the mean of the best
repeat; and the runs of points it advances by the spatial phase recurrence. (Measured when the
recurrence and the skipped seabed term came in, against the kernel before them, alternating in
blocks of 50 calls: 1.31 to 1.42 times faster, outputs within 1.3e-15 of each row's scale.)
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from moorcosim.fmus.waves import wave_field
from moorcosim.fmus.waves.interface import build_wave_field, waves_table

STEP_S = 0.1
T0_S = 400.0
N_STRIPS = 39                       # hull strips: 39 strip centres and the keel centre
DRAFT_M, KEEL_Z_BODY_M = 198.12, -92.14   # design draft; keel below the CG (body frame), m
CG_Z_M = DRAFT_M + KEEL_Z_BODY_M    # CG below still water, m (magnitude): z_cg = -105.98
LINE_AZIMUTHS_DEG = (180.0, 270.0, 0.0, 90.0)

# ---------------------------------------------------------------------------------------------
def query_points(field, t: float, rng_offsets: np.ndarray) -> np.ndarray:
    """(3, 56) query points at time t (s), m: the hull's 40, keel first, then 16 line nodes."""
    surge = 8.0 + 3.0 * np.sin(0.45 * t)                 # m
    sway = 0.5 * np.sin(0.31 * t)
    heave = 0.3 * np.sin(0.52 * t)
    pitch = np.radians(2.0 + 1.5 * np.sin(0.45 * t + 0.4))
    roll = np.radians(0.2 * np.sin(0.37 * t))
    axis = np.array([np.sin(pitch), -np.sin(roll) * np.cos(pitch), np.cos(roll) * np.cos(pitch)])
    cg = np.array([surge, sway, -CG_Z_M + heave])
    # wetted length from the keel to the surface at the CG's (x, y) (the hull's own approximation)
    keel = cg + KEEL_Z_BODY_M * axis
    eta = field.elevation(t, cg[0], cg[1])[0]
    length = (eta - keel[2]) / axis[2]
    unit = (np.arange(N_STRIPS) + 0.5) / N_STRIPS
    hull = np.empty((N_STRIPS + 1, 3))
    for c in range(3):                                   # as fmus/hull points_along_axis
        hull[0, c] = cg[c] + KEEL_Z_BODY_M * axis[c]
        hull[1:, c] = cg[c] + (KEEL_Z_BODY_M + length * unit) * axis[c]
    lines = []
    for j, azimuth in enumerate(np.radians(LINE_AZIMUTHS_DEG)):
        s = np.arange(4)                                 # 4 nodes a line, from the fairlead out
        radius = 22.0 + 3.0 * s + rng_offsets[j, :, 0]
        x = cg[0] + radius * np.cos(azimuth) + rng_offsets[j, :, 1]
        y = cg[1] + radius * np.sin(azimuth) + rng_offsets[j, :, 2]
        z = -72.0 - 11.0 * s + rng_offsets[j, :, 0] + heave
        lines.append(np.column_stack([x, y, z]))
    return np.ascontiguousarray(np.vstack([hull] + lines).T)


def timed_calls(kernel, field, points, times, out, wet, args, calls: slice, durations: np.ndarray) -> None:
    """Call kernel for the calls in ``calls`` (points[k] at times[k], into out[k], wet[k]) and store each
    call's duration in s in durations[k]."""
    table, h, headings, cz, cs = args
    clock = time.perf_counter
    for k in range(*calls.indices(times.size)):
        t = times[k]
        r, r_rate = field._ramp_value(t), field._ramp_rate(t)
        start = clock()
        kernel(points[k], t, table, h, r, r_rate, headings, cz, cs, out[k], wet[k])
        durations[k] = clock() - start


def run_case(label: str, current_m_s: float, calls: int, repeats: int) -> None:
    parameters = {v.name: v.default for v in waves_table(1).select("parameter")}
    parameters["current_speed"] = current_m_s
    field = build_wave_field(parameters)
    rng = np.random.default_rng(11)
    offsets = rng.uniform(-2.0, 2.0, (4, 4, 3))
    times = T0_S + STEP_S * np.arange(calls)
    points = [query_points(field, t, offsets) for t in times]
    n = points[0].shape[1]
    args = (field._table, field.depth_m, field._headings, field._current[0], field._current[1])
    out, wet = np.empty((calls, 9, n)), np.empty((calls, n), dtype=np.bool_)
    kernel = wave_field._kinematics_kernel
    timed_calls(kernel, field, points, times, out, wet, args, slice(0, 50), np.empty(calls))  # load, warm up
    durations = np.empty((repeats, calls))
    for rep in range(repeats):
        timed_calls(kernel, field, points, times, out, wet, args, slice(0, calls), durations[rep])
    median = np.median(durations) * 1e6
    best_mean = np.min(np.mean(durations, axis=1)) * 1e6
    # the public path gives the same numbers as the kernel called directly
    check = np.empty((9, n))
    field.evaluate_into(times[-1], points[-1], check)
    assert np.array_equal(check, out[-1])

    print(f"\n{label}: {calls} calls x {repeats} repeats, {n} points, {field._table.shape[1]} components")
    print(f"  us per call: median of all calls {median:.1f}, mean of the best repeat {best_mean:.1f}")
    tolerance = 0.5 * wave_field._RECURRENCE_PHASE_RAD / field._table[0].max()
    runs, i = [], 0
    while i < n:
        end, _ = wave_field._progression_end(points[0][0] * field._cos_b + points[0][1] * field._sin_b, i, tolerance)
        runs += [(i, end)] if end > i else []
        i = end + 1
    print(f"  runs of points in arithmetic progression (first call): {runs}")
    print(f"  wet points a call: {wet.sum(axis=1).min()}..{wet.sum(axis=1).max()} of {n}")

def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    run_case("reference sea, no current", 0.0, args.calls, args.repeats)
    run_case("reference sea, 1 m/s uniform current", 1.0, args.calls, args.repeats)


if __name__ == "__main__":
    main()
