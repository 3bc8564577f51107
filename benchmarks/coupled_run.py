"""Wall time of one coupled run of the reference spar (Hull, 4 MooringLine, Waves in FMPy), with
a per-FMU breakdown, and of the FMI floor that any Python FMU pays.

Run by hand: ``python benchmarks/coupled_run.py [--duration 10800] [--case waves]``. The run
simulates the 400 s ramp plus ``--duration`` s (the issue's "3-hour run": 10800 s, 112 000
macro steps of 0.1 s). Prints the wall time of the time loop, ms per macro step, and the time
spent in each FMU (its doStep, and the reads and writes of its variables, where a
direct-feedthrough FMU does its work), from :attr:`Master.wall_s`; then the cost of one FMI
call into a pythonfmu FMU that does nothing (fmi2GetReal of one value), times the number of
calls a coupled macro step makes: the floor below which no Python-FMU master can go.
"""
import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def fmi_call_floor_us(fmu_dir: Path, calls: int = 20000) -> float:
    """Wall time of one fmi2GetReal of one value from MooringLine.fmu (quasi-static, outputs up to date), us."""
    from moorcosim.orchestrator.fmu_hosts import FmpyHost

    host = FmpyHost(fmu_dir / "MooringLine.fmu", {"mode": "quasi_static"})
    refs = host.real_references(["fairlead_tension"])
    host.get_real_vr(refs)
    start = time.perf_counter()
    for _ in range(calls):
        host.get_real_vr(refs)
    floor = (time.perf_counter() - start) / calls * 1e6
    host.close()
    return floor


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=10800.0, help="record after the ramp, s (default 3 h)")
    parser.add_argument("--case", default="waves", choices=("waves", "waves_current"))
    args = parser.parse_args()

    from moorcosim.orchestrator.analyses import run_analysis
    from moorcosim.orchestrator.system_file import load_system

    system = load_system(ROOT / "examples" / "jip_spar.toml")
    ramp_s = system.analysis.ramp_s
    with tempfile.TemporaryDirectory() as tmp:
        fmu_dir = Path(tmp)
        subprocess.run([sys.executable, "-m", "moorcosim.orchestrator.cli", "build-fmus", "--out", tmp], check=True,
                       capture_output=True)
        run_analysis(system, args.case, "coupled", 1.0, fmu_dir)  # compile or load the numba caches first
        start = time.perf_counter()
        results = run_analysis(system, args.case, "coupled", ramp_s + args.duration, fmu_dir)
        wall = time.perf_counter() - start
        floor_us = fmi_call_floor_us(fmu_dir)
    steps = len(results.time_s) - 1
    loop = results.wall_s["total"]
    print(f"coupled run, case {args.case}: {ramp_s:g} s ramp + {args.duration:g} s = {steps} macro steps")
    print(f"wall time {wall:.1f} s (time loop {loop:.1f} s; set-up, equilibrium and initialisation "
          f"{wall - loop:.1f} s); {loop / steps * 1e3:.3f} ms per macro step")
    print("\n| part | ms per macro step | share of the loop |\n|---|---|---|")
    parts = {name: seconds for name, seconds in results.wall_s.items() if name != "total"}
    for name, seconds in parts.items():
        print(f"| {name} | {seconds / steps * 1e3:.3f} | {seconds / loop:.0%} |")
    rest = loop - sum(parts.values())
    print(f"| master and recording | {rest / steps * 1e3:.3f} | {rest / loop:.0%} |")
    # FMI calls of one coupled macro step: per FMU one doStep, one write of its inputs and one read
    # of its outputs (Master reads and writes each simulator once per change)
    calls = 3 * len(parts)
    print(f"\nFMI floor: one call into a Python FMU costs {floor_us:.1f} us; a coupled macro step makes about "
          f"{calls} ({len(parts)} FMUs x doStep, set, get): {calls * floor_us / 1e3:.3f} ms per step, "
          f"{calls * floor_us * 1e-6 * steps:.0f} s per run")


if __name__ == "__main__":
    main()
