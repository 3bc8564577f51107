"""Wall time of one coupled run per floater, side by side, per FMU: the reference spar (one member,
four lines) and the OC4 semi-submersible (19 members, three lines), and OC3-Hywind.

Run by hand: ``python benchmarks/floater_cost.py [--duration 10800] [--systems jip_spar oc4_semi]``.
Each system runs as a user runs it: ``moorcosim run SYSTEM --analysis coupled --duration D
--workers 1`` in a new process (the FMUs built into a fresh folder, the kernels from the machine's
cache; its cases in turn). From the first case's row of ``runs.csv``: the time loop's wall time, ms
per macro step, and each FMU's share (Hull, the lines summed, Waves, the master), and the ratio to
the spar's, in one table; "process s" is the whole command (every case, build and start-up).
"""
import argparse
import csv
import subprocess
import sys
import tempfile
import time
from pathlib import Path

COLUMNS = ("wall_time_s", "ms_per_step", "hull_ms_per_step", "lines_ms_per_step", "waves_ms_per_step",
           "master_ms_per_step")


def one_run(system: str, duration_s: float, out: Path) -> dict:
    """The coupled run of every case of ``system`` in a new process (one worker: the cases in turn);
    the first case's runs.csv row, its lines summed, and the process's wall time."""
    begin = time.perf_counter()
    subprocess.run([sys.executable, "-m", "moorcosim.orchestrator.cli", "run", system, "--analysis", "coupled",
                    "--duration", str(duration_s), "--workers", "1", "--out", str(out / system)], check=True,
                   capture_output=True)
    process_s = time.perf_counter() - begin
    with open(out / system / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    row = rows[0]
    lines = sum(float(v) for k, v in row.items() if k.startswith("line") and k.endswith("_ms_per_step"))
    n_lines = sum(1 for k in row if k.startswith("line") and k.endswith("_ms_per_step"))
    return {"case": row["case"], "cases": len(rows), "process_s": process_s, "lines": n_lines,
            "lines_ms_per_step": lines, **{k: float(row[k]) for k in COLUMNS if k in row}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=10800.0, help="record after the ramp, s (default 3 h)")
    parser.add_argument("--systems", nargs="+", default=["jip_spar", "oc4_semi", "oc3_hywind"])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        rows = {s: one_run(s, args.duration, Path(tmp)) for s in args.systems}
    base = rows[args.systems[0]]
    print(f"coupled run of {args.duration:g} s after the ramp, one process per system, 1 worker")
    print("| system | case | lines | process s (cases) | loop s | ms/step | hull | lines | waves | master |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for s, r in rows.items():
        print(f"| {s} | {r['case']} | {r['lines']} | {r['process_s']:.1f} ({r['cases']}) | {r['wall_time_s']:.1f} | "
              f"{r['ms_per_step']:.3f} | {r['hull_ms_per_step']:.3f} | {r['lines_ms_per_step']:.3f} | "
              f"{r['waves_ms_per_step']:.3f} | {r['master_ms_per_step']:.3f} |")
    print(f"ratio to {args.systems[0]} (ms per step): " + ", ".join(
        f"{s} {r['ms_per_step'] / base['ms_per_step']:.2f} (hull {r['hull_ms_per_step'] / base['hull_ms_per_step']:.2f})"
        for s, r in rows.items()))


if __name__ == "__main__":
    main()
