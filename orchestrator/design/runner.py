"""Run a design load-case set on Dask (dask.distributed), one run per task, resumable.

:func:`run_design_set` reads the system file and its ``[design]`` table
(:mod:`.load_cases`), states the set (runs, runs to do, estimated disk use and wall time,
:func:`estimate_set`), builds the FMUs once into ``DIR/fmus`` (sized for the system; skipped when
``DIR/fmus/build.json`` says they were built for this system's sizes and this version of the FMU
sources) and compiles their kernels into the machine's cache if it lacks them
(:func:`~moorcosim.orchestrator.cosim.build.build_and_compile`), all before any task starts; then it submits one task per run still to do.

Where the tasks run:

* default: a ``distributed.LocalCluster`` of ``workers`` worker processes (``processes=True``,
  ``threads_per_worker=1``: one run per process at a time; FMPy and numba release little of the
  GIL), scheduler and dashboard listening on 127.0.0.1 only;
* ``scheduler="tcp://host:8786"`` (or ``tls://...``): an existing Dask scheduler, through
  ``distributed.Client(address)``, which takes the user's Dask configuration
  (``~/.config/dask/*.yaml``, ``DASK_*`` variables), TLS certificates
  (``distributed.comm.tls.*``) included. Each task loads the FMUs from ``DIR/fmus`` and writes its
  file into ``DIR/runs``: on a real cluster ``DIR`` must be on a filesystem every worker sees at
  the same path (NFS, Lustre, ...), and each machine compiles the kernels into its own cache on
  its first run (tens of seconds, charged to that run's ``load_s``).

Files (``DIR/runs/<run_id>.h5``, :mod:`~moorcosim.orchestrator.results.store` layout plus a ``design`` group):

* ``store="full"``: every ``analysis.output_interval_s``; ``"thin"``: every ``thin_interval_s``
  (default 1 s); ``"none"``: no time series, only the run's statistics and extremes (the
  ``design`` group). Statistics and maxima are always computed from every macro step in the
  worker, before any thinning.
* A run streams its samples to ``<run_id>.running.h5`` while it runs (``full``/``thin``); when it
  completes, its file is written as ``<run_id>.h5.tmp`` and renamed to ``<run_id>.h5``, so a
  complete result is never replaced by a partial one. The ``design`` group holds ``complete =
  True`` and ``config_hash``: SHA-256 of the system file's text and the run's parameters (sea,
  heading, current, wind, condition, analysis, seed, duration).

Resume: the same command on the same ``DIR`` skips every run whose ``<run_id>.h5`` is complete
with the same configuration hash and reruns the others (a missing, partial or differently
configured file). The store mode and the code version are not in the hash.

Failures: a task that raises is retried ``retries`` times (dask ``retries=``); a task whose
worker process dies (killed, out of memory) is rescheduled by the scheduler on another or the
restarted worker (up to ``distributed.scheduler.allowed-failures``, default 3). Each file is written
by the task that completes the run, so no completed result is lost. A run that stops part-way
(an FMU step failure) is reported as failed and its partial record kept in ``.running.h5``.

Progress: one tqdm bar over all runs (done/total, failed, ETA) on stderr when it is a terminal,
with the dashboard's address in the log; without a terminal, one log line per finished run.

After the runs, from the files (skipped runs included): ``maxima.csv``, ``extremes.csv``,
``design.csv``, ``offset.csv``, ``offset_split.csv``, ``runs.csv`` and ``report.html`` (:mod:`.summary`,
:mod:`.report`).
"""
from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from moorcosim.orchestrator.design.fatigue_set import SET_NAME, FatigueSet, fatigue_runs, fatigue_set, run_damage, segment_curves
from moorcosim.orchestrator.design.load_cases import DesignSet, DesignSetError, Run, design_runs, design_set
from moorcosim.orchestrator.design.run_files import (
    RUNS_FOLDER,
    config_hash,
    is_complete,
    read_run_summary,
    run_file,
    write_design_group,
)

__all__ = [
    "DEFAULT_MS_PER_LINE_STEP",
    "MOTIONS",
    "SETS",
    "STORES",
    "DesignSummary",
    "Estimate",
    "estimate_set",
    "prepare_fmus",
    "run_design_set",
    "run_one",
]

STORES = ("full", "thin", "none")
#: what a call runs: both sets, the [design] (extreme-value) set only, or the fatigue set only
SETS = ("all", "extremes", "fatigue")
#: wall time per macro step and per line in ms, measured on this project's shared 2-core machine with
#: 2 workers busy (the 8-line semi-taut spar's quick set, runs of 10 000 steps: quasi-static 3.7-4.4 ms
#: per step, coupled 2.3-2.9 ms); a loaded machine can be 2x slower
DEFAULT_MS_PER_LINE_STEP = {"quasi_static": 0.55, "coupled": 0.36}
#: start-up of a run before its time loop (equilibrium, FMU load), s, the same machine
DEFAULT_STARTUP_S = 4.0
#: bytes of a run file besides its time series, per quantity of its statistics (4 per line and 7 motions):
#: its design group, and its statistics group when the series are stored (measured on the 8-line
#: semi-taut spar: 2470 B per quantity with store "none", 4030 B with the series)
FILE_BYTES_PER_QUANTITY = {"none": 2_500, "stored": 4_100}


# ------------------------------------------------------------------------------ estimates
@dataclass(frozen=True)
class Estimate:
    """What the set will take: runs, runs to do, disk in bytes and wall time in s, and how estimated."""

    n_runs: int
    n_todo: int
    disk_bytes: float
    wall_s: float
    basis: str

    def describe(self, workers: int) -> str:
        if self.n_todo == 0:
            return f"{self.n_runs} runs, all complete: nothing to run"
        return (f"{self.n_runs} runs, {self.n_todo} to run ({self.n_runs - self.n_todo} complete); "
                f"estimated disk {self.disk_bytes / 1e6:.1f} MB, wall time {_hms(self.wall_s)} on {workers} "
                f"worker(s) ({self.basis})")


def _hms(seconds: float) -> str:
    seconds = max(0.0, float(seconds))
    h, rest = divmod(int(round(seconds)), 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}"


def _floats_per_sample(n_lines: int, wind: bool = False) -> int:
    """Float64 values per stored sample of :data:`~moorcosim.orchestrator.results.store.DATASETS` (with any
    datasets added to it), and with ``wind`` (a hull with windage) those of its ``WIND_DATASETS`` ((n, 3) each)."""
    from moorcosim.orchestrator.results import store as res

    total = 3 * len(res.WIND_DATASETS) if wind else 0
    for name in res.DATASETS:
        if name == "fairlead_m":
            total += 3 * n_lines
        elif name == "motions":
            total += 6
        elif name.endswith("_N"):
            total += n_lines
        else:
            total += 1
    return total


def _earlier_ms_per_line_step(out: Path) -> dict[str, float]:
    """Median ms per macro step and per active line of each analysis in an earlier ``out/runs.csv``."""
    path = out / "runs.csv"
    if not path.is_file():
        return {}
    values: dict[str, list[float]] = {}
    with path.open() as f:
        for row in csv.DictReader(f):
            try:
                per = float(row["ms_per_step"]) / max(1, int(row["active_lines"]))
            except (KeyError, ValueError):
                continue
            if math.isfinite(per) and per > 0:
                values.setdefault(row["analysis"], []).append(per)
    return {a: float(np.median(v)) for a, v in values.items()}


def estimate_set(system, runs: list[Run], todo: list[Run], store: str, workers: int, out=None,
                 thin_interval_s: float = 1.0) -> Estimate:
    """Disk use (bytes, every run of the set) and wall time (s, the runs to do) of a set.

    Disk: per run, stored samples x float64 values per sample (:data:`~moorcosim.orchestrator.results.store.DATASETS`,
    and the wind loads of a hull with windage) x 8 B plus :data:`FILE_BYTES_PER_QUANTITY` per quantity of its
    statistics (with windage, the wind force's three too); ``store="none"`` only the latter. Wall time: sum over
    the runs to do of
    (steps x ms per step per line x active lines + start-up), over ``workers``; ms per step per
    line from the median of ``out/runs.csv`` (an earlier set in the same folder) when it has the
    analysis, else :data:`DEFAULT_MS_PER_LINE_STEP`."""
    from moorcosim.orchestrator.results import store as res

    a = system.analysis
    n_lines = len(system.layout.lines)
    wind = bool(system.members_hull().n_wind_points)   # the wind loads are recorded in every run, wind or not
    earlier = _earlier_ms_per_line_step(Path(out)) if out is not None else {}
    disk = 0.0
    for run in runs:
        steps = int(round((a.ramp_s + run.duration_s) / a.macro_step_s))
        interval = {"full": a.output_interval_s, "thin": max(thin_interval_s, a.output_interval_s)}.get(store)
        samples = 0 if interval is None else steps // max(1, int(round(interval / a.macro_step_s))) + 1
        quantities = 4 * n_lines + len(MOTIONS) + 1 + (len(res.WIND_QUANTITIES) if wind else 0)
        disk += samples * _floats_per_sample(n_lines, wind) * 8 + quantities * FILE_BYTES_PER_QUANTITY[
            "none" if store == "none" else "stored"]
    wall = 0.0
    for run in todo:
        steps = int(round((a.ramp_s + run.duration_s) / a.macro_step_s))
        per = earlier.get(run.analysis, DEFAULT_MS_PER_LINE_STEP[run.analysis])
        active = n_lines - len(run.condition.removed_lines)
        wall += steps * per * active / 1e3 + DEFAULT_STARTUP_S
    used = sorted({r.analysis for r in todo})
    sources = [f"{x}: {earlier.get(x, DEFAULT_MS_PER_LINE_STEP[x]):.2f} ms per step and line "
               + ("(median of the earlier runs.csv)" if x in earlier else "(built-in figure, 2-core machine)")
               for x in used]
    basis = ("; ".join(sources) + f", + {DEFAULT_STARTUP_S:g} s start-up per run") if used else "nothing to run"
    return Estimate(len(runs), len(todo), disk, wall / max(1, workers), basis)


# ------------------------------------------------------------------------------ FMUs
def prepare_fmus(fmu_dir, system, log=print) -> dict[str, float]:
    """Build the FMUs for ``system`` into ``fmu_dir`` (Hull, MooringLine and Waves, and Wind for a hull
    with windage: :func:`~moorcosim.orchestrator.cosim.build.build_options`) and compile the machine's
    missing kernels, unless ``fmu_dir/build.json`` records a build for the same sizes and FMU source
    version and every one of those FMUs is there (then only the kernels are checked). Returns the wall
    time in s of each step (0 when skipped)."""
    from moorcosim.fmus.common import kernel_cache
    from moorcosim.orchestrator.cosim.build import build_and_compile, compile_kernels, fmu_sizes

    fmu_dir = Path(fmu_dir)
    forget = getattr(kernel_cache.version, "cache_clear", None)
    if forget is not None:  # the sources now, not when this process first asked (they may have been edited)
        forget()
    stamp = {"sizes": fmu_sizes(system, fmu_dir), "fmus_version": kernel_cache.version()}
    stamp_path = fmu_dir / "build.json"
    fmus = ("Hull.fmu", "MooringLine.fmu", "Waves.fmu") + (("Wind.fmu",) if "--wind" in stamp["sizes"] else ())
    if stamp_path.is_file() and all((fmu_dir / f).is_file() for f in fmus):
        try:
            if json.loads(stamp_path.read_text()) == stamp:
                start = time.perf_counter()
                compile_kernels(fmu_dir, log=log)
                return {"build_fmus": 0.0, "compile_kernels": time.perf_counter() - start}
        except ValueError:
            pass
    fmu_dir.mkdir(parents=True, exist_ok=True)
    seconds = build_and_compile(fmu_dir, system)  # builds from the sources of the stamp's version
    stamp_path.write_text(json.dumps(stamp))
    return seconds


# ------------------------------------------------------------------------------ one run (in a worker)
#: the hull's six degrees of freedom as recorded (Results.motions columns) and their units
MOTIONS = (("surge", "m"), ("sway", "m"), ("heave", "m"), ("roll", "rad"), ("pitch", "rad"), ("yaw", "rad"))


def _quantities(system, run: Run, r) -> dict[str, tuple[str, np.ndarray, str]]:
    """quantity -> (unit, record over every macro step, line state: "", "removed" or "broken") of a
    run's results ``r``: each line's fairlead, anchor and minimum tension and anchor uplift (N), each
    of its segments' largest tension (N) and least height above the seabed (m) when recorded, the six
    DOF (m, rad) and the horizontal offset (m, the CG's horizontal distance from its rest position)."""
    n_lines = len(system.layout.lines)
    out: dict[str, tuple[str, np.ndarray, str]] = {}
    tension = np.asarray(r.fairlead_tension_N, dtype=float)
    for j in range(1, n_lines + 1):
        out[f"line{j}_fairlead_tension"] = ("N", tension[:, j - 1], run.condition.line_state(j))
    motions = getattr(r, "motions", None)
    surge = np.asarray(r.surge_m, dtype=float)
    if motions is not None:
        motions = np.asarray(motions, dtype=float)
        for k, (name, unit) in enumerate(MOTIONS):
            out[name] = (unit, motions[:, k], "")
        out["offset"] = ("m", np.hypot(motions[:, 0], motions[:, 1]), "")
    else:  # no sway recorded: the horizontal offset is that along x
        out["surge"] = ("m", surge, "")
        out["offset"] = ("m", np.abs(surge), "")
    for name, field_name in (("anchor_tension", "anchor_tension_N"), ("anchor_uplift", "anchor_uplift_N"),
                             ("min_tension", "min_tension_N")):
        values = getattr(r, field_name, None)
        if values is not None:
            values = np.asarray(values, dtype=float)
            for j in range(1, n_lines + 1):
                out[f"line{j}_{name}"] = ("N", values[:, j - 1], run.condition.line_state(j))
    for name, unit, field_name in (("max_tension", "N", "segment_max_tension_N"), ("clearance", "m", "segment_clearance_m")):
        values = getattr(r, field_name, None)
        if values is None:
            continue
        values = np.asarray(values, dtype=float)
        for j in range(1, n_lines + 1):
            for k in range(1, min(len(system.line(j).composition.segments), values.shape[2]) + 1):
                out[f"line{j}_segment{k}_{name}"] = (unit, values[:, j - 1, k - 1], run.condition.line_state(j))
    return out


def _run_statistics(system, run: Run, r) -> dict[str, dict]:
    """Per quantity, over t >= ramp_s: unit, line state, max, min, mean, std and the record-based
    MPM and 0.9 fractile of the maximum over the code's exposure (:data:`.extremes.EXPOSURE_S`, 3
    hours; :func:`.extremes.mpm_from_record`, NaN with a note when the record has too few peaks);
    in a transient condition also ``max_after_break`` and ``min_after_break`` (t >= the break)."""
    from moorcosim.fmus.common.validation import InputError
    from moorcosim.orchestrator.design.extremes import EXPOSURE_S, mpm_from_record

    ramp = system.analysis.ramp_s
    t = np.asarray(r.time_s, dtype=float)
    window = t >= ramp - 1e-9
    after = t >= run.condition.break_time_s - 1e-9 if run.condition.broken_line is not None else None
    dt = system.analysis.macro_step_s
    out = {}
    for name, (unit, record, state) in _quantities(system, run, r).items():
        x = record[window]
        row = {"unit": unit, "removed": state == "removed", "line_state": state, "n_samples": int(x.size)}
        if x.size == 0:
            row.update(max=math.nan, min=math.nan, mean=math.nan, std=math.nan)
        else:
            row.update(max=float(x.max()), min=float(x.min()), mean=float(x.mean()), std=float(x.std()))
        if after is not None:
            y = record[after]
            row.update(max_after_break=float(y.max()) if y.size else math.nan,
                       min_after_break=float(y.min()) if y.size else math.nan)
        row.update(record_mpm=math.nan, record_fractile90=math.nan, record_note="")
        if not state and x.size:
            try:
                e = mpm_from_record(x, dt, EXPOSURE_S, 0.9)
                row.update(record_mpm=e.mpm, record_fractile90=e.fractile_value, record_note=f"{e.n_samples} peaks",
                           record_peaks=int(e.n_samples))
            except InputError as error:
                row["record_note"] = str(error)
        out[name] = row
    return out


def run_one(system_toml: str, system_path: str, run: Run, fmu_dir: str, out: str, store: str = "full",
            thin_interval_s: float = 1.0) -> dict:
    """Run one run of a set (a Dask task; also callable directly) and write ``out/runs/<run_id>.h5``.

    Skips (returns the file's summary) when that file is already complete with this configuration
    hash (a task retried after its first attempt finished). Returns a small summary dict
    (run_id, completed, stop_reason, wall_s, startup_s, steps, active_lines, stats); raises
    RuntimeError when the run stops part-way (the task fails)."""
    from moorcosim.orchestrator.analyses.analysis import run_analysis
    from moorcosim.orchestrator.results import store as res
    from moorcosim.orchestrator.system.file import loads_system

    path = run_file(out, run)
    digest = config_hash(system_toml, run)
    if is_complete(path, digest):
        return read_run_summary(path)
    base = loads_system(system_toml, source=system_path)
    system = run.system(base)
    case = system.cases[0]
    a = system.analysis
    total_s = a.ramp_s + run.duration_s
    path.parent.mkdir(parents=True, exist_ok=True)
    stride = int(round(a.output_interval_s / a.macro_step_s))
    if store == "thin":
        stride = max(stride, int(round(thin_interval_s / a.macro_step_s)))
    common = dict(system_toml=system_toml, system_path=system_path, ramp_s=a.ramp_s, duration_s=run.duration_s,
                  macro_step_s=a.macro_step_s)
    started = res.now_iso()
    running = path.with_name(f"{run.run_id}.running.h5")
    sink = None
    if store != "none":
        res.start_results_file(running, case=run.run_id, analysis=run.analysis, started_at=started, **common)
        stream = res.ResultsStream(running, len(system.layout.lines), output_stride=stride)
        sink = stream.append
    start = time.perf_counter()
    r = run_analysis(system, case, run.analysis, total_s, fmu_dir, sink=sink)
    wall = time.perf_counter() - start
    if sink is not None:
        stream.close()
    if not r.completed:
        raise RuntimeError(f"run {run.run_id} stopped at t = {r.stopped_at_s:g} s of {total_s:g} s: {r.stop_reason}; "
                           f"its record is kept in {running}")
    stats = _run_statistics(system, run, r)
    fatigue = None
    if run.set_name == SET_NAME:   # the fatigue set's run: its record's damage at every segment end
        fatigue = run_damage(system, run, r, segment_curves(base))
    steps = int(r.time_s.size - 1)
    summary = {"run_id": run.run_id, "load_case": run.load_case, "analysis": run.analysis, "seed": run.seed,
               "condition": run.condition.name, "completed": True, "steps": steps,
               "active_lines": len(case.active_lines(system)), "wall_s": wall,
               "loop_s": float(r.wall_s.get("total", math.nan)),
               "startup_s": {k: float(v) for k, v in r.startup_s.items()}, "host": os.uname().nodename,
               "pid": os.getpid(), "config_hash": digest}
    if fatigue is not None:
        summary["fatigue"] = fatigue
    tmp = path.with_name(f"{run.run_id}.h5.tmp")
    if store == "none":
        import h5py

        with h5py.File(tmp, "w") as f:
            f.attrs.update({**{k: v for k, v in common.items()}, "case": run.run_id, "analysis": run.analysis,
                            "started_at": started, "ended_at": res.now_iso(), "completed": True,
                            "moorcosim_version": res.version()})
    else:
        res.write_results_file(tmp, r, started_at=started, output_stride=stride, **common,
                               segment_datasets=fatigue is not None)   # a fatigue run keeps what it counted
    write_design_group(tmp, run, digest, stats, summary, store)
    os.replace(tmp, path)
    if running.exists():
        running.unlink()
    return {**summary, "stats": stats}


# ------------------------------------------------------------------------------ the set
@dataclass
class DesignSummary:
    """What a set did: its runs, those skipped (complete), run, failed (run_id -> error), the files
    written, the batch's wall time in s (from the first task to the last) and the dashboard's address."""

    out: Path
    design: DesignSet
    runs: list[Run]
    skipped: list[str] = field(default_factory=list)
    ran: list[str] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    batch_wall_s: float = 0.0
    startup_s: dict = field(default_factory=dict)
    dashboard: str | None = None
    estimate: Estimate | None = None
    workers: int = 0
    #: the design table's rows (:data:`.check.DESIGN_COLUMNS`), the notes on what was not checked, and
    #: why the set is not a design verdict (empty: it is one); filled by :func:`.summary.write_summary_files`
    checks: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    not_a_design_verdict: list = field(default_factory=list)
    #: the fatigue set (``[design.fatigue]``; None: none, or not run) and its runs
    fatigue: FatigueSet | None = None
    fatigue_runs: list = field(default_factory=list)
    #: fatigue.csv's rows (:func:`.fatigue_summary.fatigue_rows`), filled by write_summary_files
    fatigue_table: list = field(default_factory=list)
    #: fatigue_states.csv's rows (:func:`.fatigue_summary.state_rows`)
    fatigue_states: list = field(default_factory=list)

    @property
    def all_runs(self) -> list:
        """The extreme-value set's runs, then the fatigue set's."""
        return list(self.runs) + list(self.fatigue_runs)

    @property
    def completed(self) -> bool:
        return not self.failed

    @property
    def failed_checks(self) -> list:
        """The design table's failing rows."""
        return [r for r in self.checks if r["verdict"] == "fail"]


def _bar(total: int, initial: int):
    if not sys.stderr.isatty():
        return None
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover
        return None
    return tqdm(total=total, initial=initial, desc="design runs", unit="run", file=sys.stderr, mininterval=0.5,
                dynamic_ncols=True)


def _has_bokeh() -> bool:
    import importlib.util

    return importlib.util.find_spec("bokeh") is not None


def _client(workers: int, scheduler: str | None):
    """(client, cluster or None): a LocalCluster on 127.0.0.1 (module docstring) or the scheduler's."""
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address="127.0.0.1:0", scheduler_port=0, silence_logs=40)
    return Client(cluster), cluster


def run_design_set(system_path, out, *, workers: int = 2, scheduler: str | None = None,
                   duration_s: float | None = None, quick: bool = False, store: str = "full",
                   thin_interval_s: float = 1.0, retries: int = 2, log=None, report: bool = True,
                   client=None, only: str = "all") -> DesignSummary:
    """Run the ``[design]`` set of the system file at ``system_path`` into folder ``out`` (module docstring).

    ``workers`` (>= 1): worker processes of the local cluster (ignored with ``scheduler`` or
    ``client``); ``scheduler``: address of an existing Dask scheduler; ``client``: an existing
    ``distributed.Client`` (kept open); ``duration_s``: each run's record after the ramp, s
    (replaces ``design.duration_s``); ``quick``: the ``[design.quick]`` overrides; ``store``:
    "full", "thin" or "none"; ``retries``: retries of a failed task; ``log``: a function taking a
    line (default: stderr); ``report``: write the summary tables and ``report.html``; ``only``: "all"
    (the ``[design]`` set and, with a ``[design.fatigue]`` table, the fatigue set), "extremes" or "fatigue".
    Bad input raises ValueError (a :class:`.load_cases.DesignSetError` for the ``[design]`` table).
    """
    from moorcosim.orchestrator.system.file import load_system

    log = log or (lambda text: print(text, file=sys.stderr, flush=True))
    if store not in STORES:
        raise ValueError(f"store = {store!r} is out of range: must be one of {', '.join(STORES)}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers = {workers!r} is out of range: must be a whole number >= 1")
    if not (thin_interval_s > 0 and math.isfinite(thin_interval_s)):
        raise ValueError(f"thin_interval_s = {thin_interval_s!r} s is out of range: must be > 0 s")
    system_path = Path(system_path)
    system = load_system(system_path)
    text = system_path.read_text()
    if only not in SETS:
        raise ValueError(f"only = {only!r} is out of range: must be one of {', '.join(map(repr, SETS))}")
    problems = []
    design = fatigue = None
    try:
        design = design_set(system, quick=quick, duration_s=duration_s)
    except DesignSetError as error:
        problems += error.problems
    try:
        fatigue = fatigue_set(system, quick=quick)
    except DesignSetError as error:
        problems += error.problems
    if only == "fatigue" and fatigue is None and not problems:
        problems.append("design.fatigue: missing (--only fatigue needs a [design.fatigue] table)")
    if problems:
        raise DesignSetError(system.source, problems)
    runs = design_runs(design) if only != "fatigue" else []
    extra = fatigue_runs(fatigue, system) if fatigue is not None and only != "extremes" else []
    out = Path(out)
    (out / RUNS_FOLDER).mkdir(parents=True, exist_ok=True)
    hashes = {r.run_id: config_hash(text, r) for r in runs + extra}
    todo = [r for r in runs + extra if not is_complete(run_file(out, r), hashes[r.run_id])]
    summary = DesignSummary(out, design, runs, skipped=[r.run_id for r in runs + extra if r not in todo],
                            fatigue=fatigue if extra else None, fatigue_runs=extra)
    n_workers = workers if not (scheduler or client) else 0
    summary.estimate = estimate_set(system, runs + extra, todo, store, max(1, n_workers or workers), out, thin_interval_s)
    log(f"moorcosim design: {system.title or system_path}: {summary.estimate.describe(n_workers or workers)}")
    if todo:
        summary.startup_s = prepare_fmus(out / "fmus", system, log=log)
        own = client is None
        cluster = None
        if own:
            client, cluster = _client(workers, scheduler)
        try:
            summary.workers = len(client.scheduler_info().get("workers", {})) or n_workers
            summary.dashboard = getattr(client, "dashboard_link", None)
            if scheduler is None and not _has_bokeh():
                summary.dashboard = None  # a local scheduler serves no dashboard without bokeh
            log(f"dask: {summary.workers} worker(s), scheduler {client.scheduler.address}; dashboard "
                + (summary.dashboard or "not served (pip install bokeh for it)"))
            _run_tasks(client, todo, text, str(system_path), out, store, thin_interval_s, retries, summary, log)
        finally:
            if own:
                client.close()
                if cluster is not None:
                    cluster.close()
    if report:
        from moorcosim.orchestrator.design.summary import write_summary_files

        summary.files += write_summary_files(summary, system, text)
    return summary


def _run_tasks(client, todo, text, system_path, out, store, thin_interval_s, retries, summary, log) -> None:
    from distributed import as_completed

    fmu_dir = str(Path(out) / "fmus")
    start = time.perf_counter()
    futures = {}
    for run in todo:
        f = client.submit(run_one, text, system_path, run, fmu_dir, str(out), store, thin_interval_s,
                          key=f"design-{run.run_id}-{config_hash(text, run)[:10]}", pure=False, retries=retries)
        futures[f] = run
    total = len(summary.all_runs)
    bar = _bar(total, len(summary.skipped))
    done = len(summary.skipped)
    try:
        for f in as_completed(list(futures)):
            run = futures[f]
            try:
                result = f.result()
                summary.ran.append(run.run_id)
                what = f"done in {result['wall_s']:.1f} s"
            except Exception as error:  # noqa: BLE001 - reported, the other runs go on
                summary.failed[run.run_id] = f"{type(error).__name__}: {error}"
                what = f"FAILED: {type(error).__name__}: {error}"
            done += 1
            if bar is not None:
                bar.set_postfix(failed=len(summary.failed), refresh=False)
                bar.update(1)
            else:
                elapsed = time.perf_counter() - start
                finished = done - len(summary.skipped)
                eta = elapsed / finished * (len(todo) - finished) if finished else math.nan
                log(f"[{done}/{total}] {run.run_id}: {what} (failed {len(summary.failed)}, ETA {_hms(eta)})")
    except KeyboardInterrupt:
        for f in futures:
            f.cancel()
        log(f"moorcosim design: stopped (Ctrl-C or SIGTERM) after {done} of {total} runs; complete runs are kept, "
            "the same command resumes")
        raise
    finally:
        if bar is not None:
            bar.close()
        summary.batch_wall_s = time.perf_counter() - start
