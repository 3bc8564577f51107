"""h-convergence of the three analyses on the reference case (issue 25, "Measure first").

Run by hand (the defaults: 14 min here, one process, 2026-12-22)::

    python benchmarks/coupling_convergence.py --out DIR [--steps 0.4,0.2,0.1,0.05,0.025]
        [--duration 3600] [--ramp 400] [--analyses quasi_static,decoupled,coupled]
        [--system examples/jip_spar.toml] [--case waves] [--markdown FILE.md]
        [--noise-rel 1e-5] [--retry-failed] [--coupling explicit|interface_jacobian]

For every analysis (:data:`~moorcosim.orchestrator.analyses.analysis.ANALYSES`) and every macro step
h (the co-simulation communication step, which is also the hull's RK4 step), with the coupling scheme
``--coupling`` (default: the file's ``analysis.coupling``, docs/coupling.md), it runs the case
(default: ``waves`` of ``examples/jip_spar.toml``, the file's seed) for the ramp plus ``--duration``
s. The other settings stay the file's, except where h forces a change:

* line step = the file's line step (0.025 s) when h is a whole number of it, else h / ceil(h / 0.025)
  (for h <= 0.025 s that is h itself): the lines' own time step does not change with h in the
  default set;
* output interval = the file's (0.1 s) when it is a whole number of h, else h (only the stored
  files use it: the statistics use every macro step);
* the ramp and the duration must be whole numbers of h (checked before anything runs, with the
  rules of ``orchestrator/system/file.py``).

Statistics of each run, over the same window t in [ramp, ramp + duration) at every h (duration /
h samples, so the frequency bins 2 pi k / duration are the same at every h), computed with the
project's :func:`~moorcosim.orchestrator.results.statistics.record_statistics` (bands
LOW_FREQUENCY_BAND_RAD_S and WAVE_FREQUENCY_BAND_RAD_S, mean removed) on the records of
:func:`~moorcosim.orchestrator.results.store.quantity`:

* surge, heave (m) and pitch (deg): std_lf, std_wf, std_total;
* each line's fairlead tension (kN): mean, std_wf, std_lf.

A de-coupled run's motions are the imposed quasi-static run's at the same h, so its motion rows
repeat those of the quasi-static table.

Richardson extrapolation, per analysis and statistic, from the three finest h with results, s_4h,
s_2h, s_h (ratio r = 2 with the defaults): the observed order p = log((s_4h - s_2h) / (s_2h -
s_h)) / log r when both differences have the same sign, exceed the noise floor (``--noise-rel``
times the largest |s|: the line solvers' tolerances and the record's quadrature) and shrink (p > 0);
otherwise p is assumed 1 (the explicit coupling's expected order) and the table says why. The
limit is s0 = s_h + (s_h - s_2h) / (r^p - 1), and each h's error is 100 (s_h - s0) / |s0| %.

Writes into ``--out DIR``:

* ``DIR/fmus/``: the FMUs, built once for the system (``build.json`` records for which sizes and
  FMU sources, as ``moorcosim design`` does; kept and reused when they still match);
* ``DIR/runs/<analysis>_h<h>s.json``: each run's parameters, status, statistics and wall times
  (written when the run ends; a run whose file holds the same parameters is skipped, so a stopped
  or crashed set resumes where it stopped); a failed run (an FMU step failure, or any error) is
  recorded there as failed and is not retried unless ``--retry-failed``;
* ``DIR/runs/quasi_static_h<h>s_motion.npz``: the quasi-static motion a de-coupled run of that h
  imposes (when ``decoupled`` is asked for), so that a resumed set need not re-run it;
* ``DIR/coupling_convergence.csv``: columns analysis, statistic, h_s, value, unit, limit, order_p,
  order_basis, error_percent (one row per run and statistic);
* ``--markdown`` (default ``DIR/coupling_convergence.md``): a header (case, record, seed, bands,
  command, machine and time) and one table per analysis: the error in % of each h against the
  limit, the limit and p, each run's fairlead power-bond residual as a fraction of the energy
  exchanged (:mod:`~moorcosim.orchestrator.analyses.energy`) and its wall time.

Both summary files are rewritten after every run from what ``DIR/runs/`` holds. Ctrl-C stops the
running analysis; the runs already finished stay on disk, the summary files are written from them,
and the script exits with code 130. Each run's wall time and the total are printed.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import json
import math
import os
import platform
import shlex
import sys
import time
from dataclasses import replace
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "jip_spar.toml"
DEFAULT_STEPS_S = (0.4, 0.2, 0.1, 0.05, 0.025)
DEFAULT_DURATION_S = 3600.0
DEFAULT_NOISE_REL = 1e-5
ANALYSIS_ORDER = ("quasi_static", "decoupled", "coupled")
#: the statistics of each motion (m, or deg for pitch) and of each line's fairlead tension (kN)
MOTION_STATISTICS = (("surge", ("std_lf", "std_wf", "std_total")), ("heave", ("std_lf", "std_wf", "std_total")),
                     ("pitch", ("std_lf", "std_wf", "std_total")))
TENSION_STATISTICS = ("mean", "std_wf", "std_lf")
CSV_COLUMNS = ("analysis", "statistic", "h_s", "value", "unit", "limit", "order_p", "order_basis", "error_percent")
#: what a run record's parameters must match for the run to be skipped
MATCHED = ("system_sha256", "case", "analysis", "macro_step_s", "line_step_s", "ramp_s", "duration_s", "seed",
           "elements")


# ------------------------------------------------------------------------------ settings
def parse_list(text: str, name: str) -> list[str]:
    """The items of a comma-separated option, stripped; SystemExit naming the option when empty."""
    items = [item.strip() for item in text.split(",") if item.strip()]
    if not items:
        raise SystemExit(f"--{name} = {text!r}: give at least one value")
    return items


def whole_multiple(value_s: float, step_s: float) -> bool:
    """True if value / step is a whole number >= 1, with the system file's tolerance (file.py)."""
    from moorcosim.orchestrator.system.file import WHOLE_TOLERANCE

    ratio = value_s / step_s
    n = round(ratio)
    return n >= 1 and abs(ratio - n) <= WHOLE_TOLERANCE * max(1.0, ratio)


def system_for_step(system, h_s: float, ramp_s: float, duration_s: float, coupling: str | None = None):
    """``system`` with macro step ``h_s``, its line step and output interval fitted to it (module
    docstring), and the given ramp and duration (s); ValueError when h does not fit them."""
    a = system.analysis
    line_step_s = a.line_step_s if whole_multiple(h_s, a.line_step_s) else h_s / math.ceil(h_s / a.line_step_s - 1e-9)
    output_s = a.output_interval_s if a.output_interval_s >= h_s and whole_multiple(a.output_interval_s, h_s) else h_s
    for name, value in (("--ramp", ramp_s), ("--duration", duration_s)):
        if value > 0 and not whole_multiple(value, h_s):
            raise ValueError(f"{name} = {value:g} s is not a whole number of the macro step h = {h_s:g} s")
    if output_s > duration_s:
        raise ValueError(f"--duration = {duration_s:g} s is shorter than the output interval {output_s:g} s")
    analysis = replace(a, macro_step_s=h_s, line_step_s=line_step_s, output_interval_s=output_s, ramp_s=ramp_s,
                       duration_s=duration_s, coupling=a.coupling if coupling is None else coupling)
    return replace(system, analysis=analysis)


def run_parameters(system, system_sha256: str, case: str, analysis: str) -> dict:
    """The parameters that identify a run (those of :data:`MATCHED`, and the output interval)."""
    a = system.analysis
    return {"system_path": str(system.source), "system_sha256": system_sha256, "case": case, "analysis": analysis,
            "macro_step_s": a.macro_step_s, "line_step_s": a.line_step_s, "output_interval_s": a.output_interval_s,
            "ramp_s": a.ramp_s, "duration_s": a.duration_s, "seed": a.seed, "elements": a.elements,
            **({} if a.coupling == "explicit" else {"coupling": a.coupling})}


def run_name(analysis: str, h_s: float) -> str:
    """File stem of a run: ``coupled_h0.025s``."""
    return f"{analysis}_h{h_s:g}s"


# ------------------------------------------------------------------------------ machine and files
def now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def machine() -> dict:
    """The host, its CPU and cores, and its load average now (the wall times depend on it)."""
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (math.nan,) * 3
    return {"host": platform.node(), "cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "load_average_1_5_15": [round(x, 2) for x in load]}


def write_json(path: Path, data: dict) -> None:
    """Write ``data`` to ``path`` atomically (a Ctrl-C leaves the old file or the new one, never half)."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(data, indent=1, allow_nan=True) + "\n")
    os.replace(tmp, path)


def read_record(path: Path, parameters: dict) -> dict | None:
    """The run record in ``path`` when it exists and its parameters match (:data:`MATCHED`), else None."""
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    stored = record.get("parameters", {})
    return record if all(stored.get(key) == parameters[key] for key in MATCHED) else None


def prepare_fmus(fmu_dir: Path, system) -> dict:
    """Build the FMUs for ``system`` into ``fmu_dir`` and compile the kernels the machine lacks, unless
    ``fmu_dir/build.json`` records a build of the same sizes and FMU sources (as ``moorcosim design``
    writes it); return the wall time in s of each step and the FMU sources' version."""
    from moorcosim.fmus.common import kernel_cache
    from moorcosim.orchestrator.cosim.build import build_and_compile, compile_kernels, fmu_sizes

    stamp = {"sizes": fmu_sizes(system, fmu_dir), "fmus_version": kernel_cache.version()}
    stamp_path = fmu_dir / "build.json"
    names = ("Hull.fmu", "MooringLine.fmu", "Waves.fmu")
    try:
        same = json.loads(stamp_path.read_text()) == stamp and all((fmu_dir / n).is_file() for n in names)
    except (OSError, ValueError):
        same = False
    if same:
        start = time.perf_counter()
        compile_kernels(fmu_dir, log=lambda text: print(text, file=sys.stderr, flush=True))
        seconds = {"build_fmus": 0.0, "compile_kernels": time.perf_counter() - start}
    else:
        fmu_dir.mkdir(parents=True, exist_ok=True)
        seconds = build_and_compile(fmu_dir, system)
        stamp_path.write_text(json.dumps(stamp))
    return {**seconds, "fmus_version": stamp["fmus_version"]}


# ------------------------------------------------------------------------------ statistics
def statistic_units(line_numbers) -> dict[str, str]:
    """Every statistic of a run, in table order -> its unit (``surge_std_lf`` -> m, ``line1_tension_mean`` -> kN)."""
    from moorcosim.orchestrator.results.store import all_quantities

    units = all_quantities(max(line_numbers, default=0))
    out = {}
    for quantity, keys in MOTION_STATISTICS:
        out.update({f"{quantity}_{key}": units[quantity][0] for key in keys})
    for j in line_numbers:
        out.update({f"line{j}_tension_{key}": units[f"line{j}_tension"][0] for key in TENSION_STATISTICS})
    return out


def run_statistics(results, ramp_s: float, duration_s: float, line_numbers) -> dict[str, float]:
    """The statistics of :func:`statistic_units` of one run over t in [ramp_s, ramp_s + duration_s)
    (duration / h samples), in m, deg and kN, with the project's record_statistics."""
    from moorcosim.orchestrator.results.statistics import record_statistics
    from moorcosim.orchestrator.results.store import quantity

    h_s = float(results.time_s[1] - results.time_s[0])
    first, count = int(round(ramp_s / h_s)), int(round(duration_s / h_s))
    window = slice(first, first + count)
    out = {}
    groups = list(MOTION_STATISTICS) + [(f"line{j}_tension", TENSION_STATISTICS) for j in line_numbers]
    for name, keys in groups:
        stats = record_statistics(quantity(results, name)[window], h_s)
        out.update({f"{name}_{key}": stats[key] for key in keys})
    return out


def richardson(steps_s, values, noise_rel: float) -> tuple[float, float, str]:
    """(limit s0, order p, basis) of one statistic from its values at the step sizes ``steps_s`` (s;
    None or NaN where no result), by Richardson extrapolation on the finest three (module docstring).
    basis: "observed", or "assumed 1: <why>" when the order could not be estimated."""
    pairs = sorted(((h, v) for h, v in zip(steps_s, values) if v is not None and math.isfinite(v)),
                   key=lambda hv: -hv[0])   # coarse to fine
    if len(pairs) < 2:
        return math.nan, math.nan, "no limit: fewer than two results"
    (h2, s2), (h1, s1) = pairs[-2:]
    ratio_h = h2 / h1
    p, basis = 1.0, "assumed 1: only two step sizes"
    if len(pairs) >= 3:
        h4, s4 = pairs[-3]
        coarse, fine = s4 - s2, s2 - s1
        floor = noise_rel * max(abs(s4), abs(s2), abs(s1))
        if abs(h4 / h2 - ratio_h) > 1e-6 * ratio_h:
            basis = "assumed 1: unequal step ratios"
        elif min(abs(coarse), abs(fine)) <= floor:
            basis = "assumed 1: differences below noise"
        elif coarse / fine < 0:
            basis = "assumed 1: non-monotone"
        elif coarse / fine <= 1:
            basis = "assumed 1: differences not shrinking"
        else:
            p, basis = math.log(coarse / fine) / math.log(ratio_h), "observed"
    return s1 + (s1 - s2) / (ratio_h ** p - 1.0), p, basis


def error_percent(value: float | None, limit: float) -> float:
    """100 (value - limit) / |limit|, NaN when either is missing or the limit is 0."""
    if value is None or not math.isfinite(limit) or limit == 0.0:
        return math.nan
    return 100.0 * (value - limit) / abs(limit)


# ------------------------------------------------------------------------------ one run
def motion_path(runs_dir: Path, h_s: float) -> Path:
    return runs_dir / f"{run_name('quasi_static', h_s)}_motion.npz"


def save_motion(path: Path, results, parameters: dict) -> None:
    """The quasi-static record a de-coupled run imposes: time, motions, fairleads, tensions (SI)."""
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez(tmp, time_s=results.time_s, motions=results.motions, fairlead_m=results.fairlead_m,
             fairlead_tension_N=results.fairlead_tension_N, parameters=json.dumps(parameters))
    os.replace(tmp, path)


def load_motion(path: Path, system, case: str, parameters: dict):
    """The quasi-static Results saved by :func:`save_motion` when its parameters match, else None; its
    equilibrium is solved again (the quasi-static plan's, with catenary lines: it does not depend on h)."""
    from moorcosim.orchestrator.analyses.analysis import Results
    from moorcosim.orchestrator.analyses.equilibrium import solve_equilibrium

    try:
        with np.load(path) as data:
            stored = json.loads(str(data["parameters"]))
            if any(stored.get(key) != parameters[key] for key in MATCHED):
                return None
            arrays = {name: data[name] for name in ("time_s", "motions", "fairlead_m", "fairlead_tension_N")}
    except (OSError, ValueError, KeyError):
        return None
    m = arrays["motions"]
    equilibrium = solve_equilibrium(system, system.case(case), line_model="catenary")
    return Results("quasi_static", case, equilibrium, arrays["time_s"], m[:, 0], m[:, 2], m[:, 4],
                   arrays["fairlead_tension_N"], arrays["fairlead_m"], motions=m)


class Interrupted(Exception):
    """Ctrl-C during a run: the set stops, the finished runs stay."""


def one_run(system, case: str, analysis: str, fmu_dir: Path, parameters: dict, fmus_version: str,
            motion=None) -> tuple[dict, object]:
    """Run ``analysis`` of ``case`` with ``system``'s settings; return (record, Results or None).
    The record holds the parameters, "status" ("completed" or "failed", with "error"), the statistics
    and the wall times. Interrupted on Ctrl-C (the partial run is not recorded)."""
    from moorcosim.orchestrator.analyses.analysis import run_analysis
    from moorcosim.orchestrator.results.statistics import LOW_FREQUENCY_BAND_RAD_S, WAVE_FREQUENCY_BAND_RAD_S
    from moorcosim.orchestrator.results.store import version
    from moorcosim.orchestrator.studies.study import ProgressLog

    a = system.analysis
    total_s = a.ramp_s + a.duration_s
    steps = int(round(total_s / a.macro_step_s))
    log = ProgressLog(steps + 1, f"  {run_name(analysis, a.macro_step_s)}", a.macro_step_s)
    record = {"parameters": parameters, "status": "failed", "error": None, "steps": steps,
              "started_at": now_iso(), "machine": machine(), "moorcosim_version": version(),
              "fmus_version": fmus_version, "low_frequency_band_rad_s": list(LOW_FREQUENCY_BAND_RAD_S),
              "wave_frequency_band_rad_s": list(WAVE_FREQUENCY_BAND_RAD_S)}
    start = time.perf_counter()
    results = None
    try:
        results = run_analysis(system, case, analysis, total_s, fmu_dir, motion=motion,
                               progress=lambda k, n: log.update(1))
    except KeyboardInterrupt:
        raise Interrupted from None
    except Exception as error:   # an FMU step failure during initialization, or any other error: reported
        record["error"] = f"{type(error).__name__}: {error}"
    wall_s = time.perf_counter() - start
    record.update(ended_at=now_iso(), wall_s=wall_s, load_average_at_end=machine()["load_average_1_5_15"])
    if results is not None:
        loop_s = float(results.wall_s.get("total", math.nan))
        made = max(1, len(results.time_s) - 1)   # the steps made (fewer than planned when it stopped)
        record.update(loop_s=loop_s, ms_per_step=1e3 * loop_s / made, startup_s=dict(results.startup_s),
                      coupling_energy=results.coupling_energy)
        if not results.completed:
            if str(results.stop_reason).startswith("KeyboardInterrupt"):
                raise Interrupted
            record["error"] = f"stopped at t = {results.stopped_at_s:g} s of {total_s:g} s: {results.stop_reason}"
        else:
            lines = [line.number for line in system.case(case).active_lines(system)]
            try:
                record["statistics"] = run_statistics(results, a.ramp_s, a.duration_s, lines)
                record["units"] = statistic_units(lines)
                record["status"] = "completed"
            except Exception as error:   # a record the statistics refuse (too short, not finite)
                record["error"] = f"statistics: {type(error).__name__}: {error}"
    return record, results


def imposed_motion(system, case: str, fmu_dir: Path, runs_dir: Path, parameters: dict, fmus_version: str,
                   in_memory=None):
    """The quasi-static Results that the de-coupled run of ``system``'s h imposes: ``in_memory`` (this
    invocation's), else the one saved in ``runs_dir``, else the quasi-static run made now (its record
    and motion written too); None when that run failed (now or before: it is not run again here)."""
    h_s = system.analysis.macro_step_s
    if in_memory is not None:
        return in_memory
    saved = load_motion(motion_path(runs_dir, h_s), system, case, parameters)
    if saved is not None:
        return saved
    path = runs_dir / f"{run_name('quasi_static', h_s)}.json"
    earlier = read_record(path, parameters)
    if earlier is not None and earlier["status"] != "completed":
        return None
    print(f"{run_name('quasi_static', h_s)}: for the motion of the de-coupled run", flush=True)
    record, results = one_run(system, case, "quasi_static", fmu_dir, parameters, fmus_version)
    write_json(path, record)
    if record["status"] != "completed":
        return None
    save_motion(motion_path(runs_dir, h_s), results, parameters)
    return results


# ------------------------------------------------------------------------------ summary files
def collect(runs_dir: Path, requested: list[tuple[str, float]], parameters_of) -> dict:
    """(analysis, h) -> record of every requested run whose file in ``runs_dir`` matches its parameters."""
    out = {}
    for analysis, h_s in requested:
        record = read_record(runs_dir / f"{run_name(analysis, h_s)}.json", parameters_of(analysis, h_s))
        if record is not None:
            out[(analysis, h_s)] = record
    return out


def convergence(records: dict, analyses, steps_s, noise_rel: float) -> list[dict]:
    """The CSV rows (:data:`CSV_COLUMNS`): per analysis, statistic and h with a completed run."""
    rows = []
    for analysis in analyses:
        done = {h: r for (a, h), r in records.items() if a == analysis and r["status"] == "completed"}
        if not done:
            continue
        units = next(iter(done.values()))["units"]
        for statistic, unit in units.items():
            values = [done[h]["statistics"][statistic] if h in done else None for h in steps_s]
            limit, p, basis = richardson(steps_s, values, noise_rel)
            for h_s, value in zip(steps_s, values):
                if value is not None:
                    rows.append({"analysis": analysis, "statistic": statistic, "h_s": h_s, "value": value,
                                 "unit": unit, "limit": limit, "order_p": p, "order_basis": basis,
                                 "error_percent": error_percent(value, limit)})
    return rows


def write_csv(path: Path, rows: list[dict]) -> None:
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
        w.writeheader()
        for row in rows:
            w.writerow({k: f"{v:.10g}" if isinstance(v, float) else v for k, v in row.items()})


def _percent(value: float) -> str:
    if not math.isfinite(value):
        return "n/a"
    return f"{value:+.2f}" if abs(value) >= 0.01 or value == 0.0 else f"{value:+.1e}"


def _residual(record: dict | None) -> str:
    """The run's fairlead power-bond residual as a fraction of the energy exchanged (docs/coupling.md), or -."""
    energy = None if record is None else record.get("coupling_energy")
    if not energy or not energy.get("exchanged_J"):
        return "-"
    return f"{energy['residual_J'] / energy['exchanged_J']:+.2e}"


def _seconds(value_s: float) -> str:
    return f"{value_s:.1f}" if value_s < 10 else f"{value_s:.0f}"


def _order(p: float, basis: str) -> str:
    if basis == "observed":
        return f"{p:.2f}"
    if not math.isfinite(p):
        return basis
    return f"1 ({basis.removeprefix('assumed 1: ')})"


def line_steps_text(line_steps_s: dict) -> str:
    """The line step(s) of the set in words: one value when the same at every h, else per h."""
    values = sorted(set(line_steps_s.values()))
    if len(values) == 1:
        return f"the lines' own step is {values[0]:g} s at every h"
    return "the lines' own steps are " + ", ".join(f"{dt:g} s at h = {h:g} s" for h, dt in line_steps_s.items())


def provenance(command: str, records: dict) -> str:
    """The sentence saying what produced the tables: the command, the machines, when, how long, under
    what load, from which FMU sources (a set resumed across invocations may mix them: said so)."""
    done = [r for r in records.values() if r.get("wall_s")]
    text = f"Produced by `{command}`"
    if not done:
        return text + " (no run finished yet)."
    hosts = sorted({f"{r['machine']['host']} ({r['machine']['cpu']}, {r['machine']['cores']} cores)" for r in done})
    loads = [r["machine"]["load_average_1_5_15"][0] for r in done]
    versions = sorted({r.get("fmus_version", "?") for r in done})
    text += (f" on {', '.join(hosts)}; runs from {min(r['started_at'] for r in done)} to "
             f"{max(r['ended_at'] for r in done)} (UTC), {sum(r['wall_s'] for r in done):.0f} s of wall time in all; "
             f"1-min load average at the runs' starts {min(loads):.1f}-{max(loads):.1f} (other work on the machine "
             f"slows the runs); FMU sources {', '.join(versions)}")
    return text + (" (MIXED: runs of different FMU sources)." if len(versions) > 1 else ".")


def write_markdown(path: Path, rows: list[dict], records: dict, analyses, steps_s, context: dict) -> None:
    """The markdown report: header (module docstring) and one table per analysis."""
    from moorcosim.orchestrator.results.statistics import LOW_FREQUENCY_BAND_RAD_S, WAVE_FREQUENCY_BAND_RAD_S

    system, case = context["system"], context["case"]
    c = system.case(case)
    sea, a = c.sea, system.analysis
    lf, wf = LOW_FREQUENCY_BAND_RAD_S, WAVE_FREQUENCY_BAND_RAD_S
    text = [
        "# Coupling convergence: the three analyses against the macro step h", "",
        f"Case `{case}` of `{context['system_label']}` ({system.title}): {sea.spectrum} sea, Hs = {sea.hs_m:g} m, "
        f"Tp = {sea.tp_s:g} s, gamma = {sea.gamma:g}, {sea.n_components} components, heading "
        f"{math.degrees(sea.heading_rad):g} deg; "
        f"current {c.current.speed_m_s:g} m/s; seed {a.seed}. Each run simulates the {context['ramp_s']:g} s ramp "
        f"plus {context['duration_s']:g} s; the statistics are over t in [{context['ramp_s']:g}, "
        f"{context['ramp_s'] + context['duration_s']:g}) s, the same window and frequency bins at every h, with "
        f"`record_statistics` (orchestrator/results/statistics.py): LF band [{lf[0]:g}, {lf[1]:g}) rad/s, WF band "
        f"[{wf[0]:g}, {wf[1]:g}) rad/s, mean removed; std_total: all frequencies. Units: surge and heave m, "
        f"pitch deg, fairlead tensions kN. h is the co-simulation macro step and the hull's RK4 step; "
        f"{context['line_steps']} ({a.elements} elements per line). Coupling scheme: `{context['coupling']}` "
        f"(docs/coupling.md). A de-coupled run "
        f"imposes the quasi-static motion of the same h, so its motion rows are the quasi-static ones.", "",
        f"Each cell is the error in % of the statistic at that h against its Richardson limit (from the three "
        f"finest h with results; p = log((s_4h - s_2h) / (s_2h - s_h)) / log 2 when the differences are monotone, "
        f"shrinking and above {context['noise_rel']:g} of the value, else p assumed 1, the explicit coupling's order, "
        f"with the reason); limit s0 = s_h + (s_h - s_2h) / (2^p - 1), in the statistic's unit.", "",
        provenance(context["command"], records), ""]
    for analysis in analyses:
        mine = [r for r in rows if r["analysis"] == analysis]
        text += [f"## {analysis}", ""]
        head = "| statistic | unit | " + " | ".join(f"h = {h:g} s" for h in steps_s) + " | limit | p |"
        text += [head, "|---|---|" + "---:|" * len(steps_s) + "---:|---|"]
        walls = [records.get((analysis, h)) for h in steps_s]
        for statistic in dict.fromkeys(r["statistic"] for r in mine):
            cells = {r["h_s"]: r for r in mine if r["statistic"] == statistic}
            first = next(iter(cells.values()))
            text.append(f"| {statistic} | {first['unit']} | "
                        + " | ".join(_percent(cells[h]["error_percent"]) if h in cells else "-" for h in steps_s)
                        + f" | {first['limit']:.5g} | {_order(first['order_p'], first['order_basis'])} |")
        if analysis != "decoupled":
            text.append("| coupling residual / exchanged | - | " + " | ".join(_residual(r) for r in walls) + " | | |")
        text.append("| wall time, s | s | " + " | ".join("-" if r is None else _seconds(r["wall_s"]) + (
            "" if r["status"] == "completed" else " (failed)") for r in walls) + " | | |")
        failed = [(h, r) for h, r in zip(steps_s, walls) if r is not None and r["status"] != "completed"]
        missing = [h for h, r in zip(steps_s, walls) if r is None]
        text.append("")
        text += [f"- h = {h:g} s FAILED: {r['error']}" for h, r in failed]
        if missing:
            text.append(f"- not run yet: h = {', '.join(f'{h:g}' for h in missing)} s")
        text += [""] if failed or missing else []
    path.write_text("\n".join(text).rstrip() + "\n")


# ------------------------------------------------------------------------------ the set
def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="output folder (fmus/, runs/, the CSV and the markdown)")
    parser.add_argument("--system", default=str(EXAMPLE), help="system file (default examples/jip_spar.toml)")
    parser.add_argument("--case", default="waves", help="case of the system file (default waves)")
    parser.add_argument("--steps", default=",".join(f"{h:g}" for h in DEFAULT_STEPS_S),
                        help="macro steps h in s, comma-separated (default 0.4,0.2,0.1,0.05,0.025)")
    parser.add_argument("--analyses", default=",".join(ANALYSIS_ORDER), help="comma-separated (default all three)")
    parser.add_argument("--duration", type=float, default=DEFAULT_DURATION_S,
                        help="record after the ramp, s (default 3600)")
    parser.add_argument("--ramp", type=float, default=None, help="ramp, s (default the file's)")
    parser.add_argument("--markdown", default=None, help="markdown report (default DIR/coupling_convergence.md)")
    parser.add_argument("--noise-rel", type=float, default=DEFAULT_NOISE_REL,
                        help="differences below this fraction of the value do not give an order (default 1e-5)")
    parser.add_argument("--retry-failed", action="store_true", help="run again the runs recorded as failed")
    parser.add_argument("--coupling", choices=("explicit", "interface_jacobian"), default=None,
                        help="the hull-line coupling scheme (default: the system file's analysis.coupling)")
    args = parser.parse_args(argv)

    from moorcosim.orchestrator.system.file import load_system

    system_path = Path(args.system)
    base = load_system(system_path)
    base.case(args.case)   # ValueError now, not after the build
    sha256 = hashlib.sha256(system_path.read_bytes()).hexdigest()
    ramp_s = base.analysis.ramp_s if args.ramp is None else args.ramp
    analyses = parse_list(args.analyses, "analyses")
    unknown = [a for a in analyses if a not in ANALYSIS_ORDER]
    if unknown:
        raise SystemExit(f"--analyses: {', '.join(unknown)} not among {', '.join(ANALYSIS_ORDER)}")
    analyses = [a for a in ANALYSIS_ORDER if a in analyses]
    steps_s = sorted({float(h) for h in parse_list(args.steps, "steps")}, reverse=True)
    try:
        systems = {h: system_for_step(base, h, ramp_s, args.duration, args.coupling) for h in steps_s}
    except ValueError as error:
        raise SystemExit(f"--steps: {error}") from None

    out = Path(args.out)
    runs_dir, fmu_dir = out / "runs", out / "fmus"
    runs_dir.mkdir(parents=True, exist_ok=True)
    markdown = Path(args.markdown) if args.markdown else out / "coupling_convergence.md"

    def parameters_of(analysis, h_s):
        return run_parameters(systems[h_s], sha256, args.case, analysis)

    label = system_path.resolve()
    label = label.relative_to(ROOT) if label.is_relative_to(ROOT) else label
    context = {"system": base, "system_label": str(label), "case": args.case, "ramp_s": ramp_s,
               "coupling": systems[steps_s[0]].analysis.coupling,
               "duration_s": args.duration, "noise_rel": args.noise_rel,
               "line_steps": line_steps_text({h: s.analysis.line_step_s for h, s in systems.items()}),
               "command": shlex.join([Path(sys.executable).name, *sys.argv]) if argv is None
               else shlex.join(["coupling_convergence.py", *argv])}
    requested = [(a, h) for h in steps_s for a in analyses]

    def summarise():
        records = collect(runs_dir, requested, parameters_of)
        rows = convergence(records, analyses, steps_s, args.noise_rel)
        write_csv(out / "coupling_convergence.csv", rows)
        write_markdown(markdown, rows, records, analyses, steps_s, context)

    def to_do(analysis, h_s):
        record = read_record(runs_dir / f"{run_name(analysis, h_s)}.json", parameters_of(analysis, h_s))
        return record is None or (args.retry_failed and record["status"] != "completed")

    pending = [(a, h) for a, h in requested if to_do(a, h)]
    print(f"{len(requested)} runs asked for, {len(requested) - len(pending)} already on disk in {runs_dir}, "
          f"{len(pending)} to run", flush=True)
    total_start = time.perf_counter()
    fmus = prepare_fmus(fmu_dir, base)
    print(f"FMUs in {fmu_dir}: build {fmus['build_fmus']:.1f} s, kernels {fmus['compile_kernels']:.1f} s", flush=True)

    motion = {}   # h -> the quasi-static Results of this invocation (for the de-coupled run of that h)
    interrupted = False
    try:
        for analysis, h_s in pending:
            system = systems[h_s]
            imposed = None
            if analysis == "decoupled":
                imposed = imposed_motion(system, args.case, fmu_dir, runs_dir, parameters_of("quasi_static", h_s),
                                         fmus["fmus_version"], motion.pop(h_s, None))
                if imposed is None:
                    record = {"parameters": parameters_of(analysis, h_s), "status": "failed", "wall_s": 0.0,
                              "started_at": now_iso(), "ended_at": now_iso(), "machine": machine(),
                              "error": f"not run: the quasi-static run of h = {h_s:g} s failed"}
                    write_json(runs_dir / f"{run_name(analysis, h_s)}.json", record)
                    print(f"{run_name(analysis, h_s)}: {record['error']}", flush=True)
                    summarise()
                    continue
            print(f"{run_name(analysis, h_s)}: {system.analysis.ramp_s + system.analysis.duration_s:g} s at h = "
                  f"{h_s:g} s, line step {system.analysis.line_step_s:g} s", flush=True)
            record, results = one_run(system, args.case, analysis, fmu_dir, parameters_of(analysis, h_s),
                                      fmus["fmus_version"], motion=imposed)
            write_json(runs_dir / f"{run_name(analysis, h_s)}.json", record)
            if analysis == "quasi_static" and record["status"] == "completed" and ("decoupled", h_s) in pending:
                motion[h_s] = results
                save_motion(motion_path(runs_dir, h_s), results, parameters_of(analysis, h_s))
            del results, imposed
            status = "done" if record["status"] == "completed" else f"FAILED ({record['error']})"
            print(f"{run_name(analysis, h_s)}: {status}; wall {record['wall_s']:.1f} s"
                  + (f" (time loop {record['loop_s']:.1f} s, {record['ms_per_step']:.3f} ms per macro step, "
                     f"{record['steps']} steps)" if "loop_s" in record else ""), flush=True)
            summarise()
    except (Interrupted, KeyboardInterrupt):   # in a run, or between runs (the files are written atomically)
        interrupted = True
        print("\nCtrl-C: the running analysis is dropped; the finished runs stay in " + str(runs_dir), flush=True)
    summarise()
    total_s = time.perf_counter() - total_start
    records = collect(runs_dir, requested, parameters_of)
    failed = sorted(run_name(a, h) for (a, h), r in records.items() if r["status"] != "completed")
    print(f"total wall time {total_s:.1f} s; {len(records)} of {len(requested)} runs on disk"
          + (f", FAILED: {', '.join(failed)}" if failed else ""))
    print(out / "coupling_convergence.csv")
    print(markdown)
    if interrupted:
        return 130
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
