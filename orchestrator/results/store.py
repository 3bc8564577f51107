"""A run's results in a self-describing HDF5 file, and the spec's statistics of it.

File ``<analysis>_<case>.h5`` (h5py), one per run:

* datasets (float64, each with ``units`` and ``description`` attributes), n samples at
  t_k = k h: ``time_s`` (n,); the hull's six DOF, one dataset each (so each has one unit):
  ``surge_m``, ``sway_m``, ``heave_m`` (n,) (CG offsets from the rest position, earth frame),
  ``roll_rad``, ``pitch_rad``, ``yaw_rad`` (n,) (z-y'-x'' Euler angles); per line j (column j - 1)
  ``fairlead_tension_N``, ``anchor_tension_N`` (magnitude of the line's force on its anchor),
  ``anchor_uplift_N`` (its vertical component, + up: the pull that lifts the anchor),
  ``min_tension_N`` (the least tension along the line, <= 0 when slack), each (n, n_lines), and
  ``fairlead_m`` (n, n_lines, 3) (earth frame); for a hull with windage (:data:`WIND_DATASETS`, only
  then) ``wind_force_N`` (n, 3) and ``wind_moment_Nm`` (n, 3), the wind's force on the hull and its
  moment about the CG, x, y, z earth frame; when asked for (:func:`write_results_file`'s
  ``segment_datasets``, not streamed) and the run recorded MooringLine.fmu's per-segment outputs,
  :data:`SEGMENT_DATASETS`: ``segment_max_tension_N``, ``segment_clearance_m``,
  ``segment_anchor_end_tension_N`` and ``segment_fairlead_end_tension_N``, each (n, n_lines,
  segments), anchor first, NaN beyond a line's segments (and for a removed line); :func:`read_results`
  gives them as None when the file lacks them. A line the case removed has its tension columns 0
  (root attribute ``removed_lines``). Files written before sway, roll, yaw and the anchor and
  minimum tensions were recorded lack those datasets: :func:`read_results` gives them as NaN
  (not recorded), and their statistics are NaN;
* root attributes: ``system_toml`` (the system file's text, verbatim), ``system_path``,
  ``case``, ``analysis``, ``moorcosim_version``, ``ramp_s``, ``duration_s`` (requested length
  after the ramp), ``macro_step_s``, ``started_at`` / ``ended_at`` (ISO 8601, UTC),
  ``completed`` (bool) and, when not completed, ``stopped_at_s`` and ``stop_reason``; the static
  equilibrium the run starts from (``equilibrium_surge_m``, ``equilibrium_heave_m``,
  ``equilibrium_pitch_rad``, ``equilibrium_offsets`` (6,) surge..yaw in m and rad,
  ``equilibrium_fairlead_tension_N``); ``removed_lines`` (int array, the numbers of the lines the
  case removed, possibly empty);
* group ``wall_time``: attributes ``total_s`` (wall-clock s of the time loop) and ``<simulator>_s``
  per simulator (s spent in its steps, reads and writes; :attr:`~moorcosim.orchestrator.cosim.master.Master.wall_s`);
* group ``coupling_energy`` (runs of the built-in master with a hull): the fairlead power-bond
  residual (:mod:`~moorcosim.orchestrator.analyses.energy`, docs/coupling.md): ``scheme``,
  ``residual_J`` (the energy the coupling created, > 0, or destroyed), ``line_work_J`` (the net work
  of the lines on the hull), ``exchanged_J``, ``steps``, ``creates_energy`` (bool: the flag) and
  ``creates_energy_fraction``;
* group ``startup_time``: attributes ``setup_s`` (the plan: equilibrium, parameters), ``load_s``
  (instantiate and initialise every FMU, with any kernel compile the machine's cache lacks) and
  ``initialize_s`` (the master's initial exchange), the wall-clock s before the time loop;
* group ``statistics/<quantity>``, every quantity of :func:`all_quantities` (the six DOF,
  ``surge``, ``sway``, ``heave`` in m and ``roll``, ``pitch``, ``yaw`` in deg, and per line j
  ``line{j}_tension``, ``line{j}_anchor_tension``, ``line{j}_anchor_uplift``,
  ``line{j}_min_tension`` in kN, and with windage ``wind_force_x``, ``_y``, ``_z`` in kN), with the
  attributes ``unit``, ``description``, ``mean``, ``std_wf``, ``std_lf``, ``std_total``, ``max``,
  ``min``, and ``statistics/`` attributes ``window`` and ``note``. :data:`QUANTITIES` (``surge`` in m,
  ``line1_tension`` in kN) are the spec's, those of ``statistics.csv``.

The file is created, marked ``completed = False``, when the run starts; :class:`ResultsStream`
appends the samples to it as the run goes (every ``flush_every`` samples, opening and closing
the file each time, so the file on disk is always whole; the wind loads when its caller passes
them, as the libcosim and ecos engines do for a hull with windage), with ``stopped_at_s`` the time
its record reaches and ``stop_reason`` saying it is still running; when the run ends (or stops
part-way) :func:`write_results_file` rewrites it with the statistics. A run that dies hard
(killed, power cut) so leaves a readable file that says where its record stops.

Output interval: the file's time series hold every ``output_stride``-th macro step
(``analysis.output_interval_s`` / ``macro_step_s``); the statistics are computed from every
macro step whatever the stride (so max and min are not under-sampled).

Statistics (:func:`run_statistics`): over the record after the ramp, t >= ramp_s, with
:func:`~moorcosim.orchestrator.results.statistics.record_statistics`. A run of ``duration_s`` simulates ramp_s + duration_s,
so the window is duration_s long (plus the sample at its start). When the window is too short
for the low-frequency band (T = N dt <= 2 pi / 0.15 = 41.9 s) ``std_wf`` and ``std_lf`` are
NaN, the others are computed, and ``note`` says why; when it holds fewer than 2 samples (a run
stopped during the ramp) every statistic is NaN.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from moorcosim.orchestrator.results.statistics import LOW_FREQUENCY_BAND_RAD_S, record_statistics

__all__ = [
    "DATASETS",
    "MOTION_DATASETS",
    "SEGMENT_DATASETS",
    "WIND_DATASETS",
    "QUANTITIES",
    "STATISTICS",
    "ResultsStream",
    "StoredResults",
    "all_quantities",
    "now_iso",
    "quantity",
    "read_results",
    "run_statistics",
    "start_results_file",
    "version",
    "write_results_file",
]

#: dataset -> (units, description)
DATASETS = {
    "time_s": ("s", "time of the sample, t_k = k h from the start of the run (the waves ramp up over ramp_s)"),
    "surge_m": ("m", "surge: x of the hull CG from its rest position, earth frame (de-coupled: the imposed motion)"),
    "sway_m": ("m", "sway: y of the hull CG from its rest position, earth frame (de-coupled: the imposed motion)"),
    "heave_m": ("m", "heave: z of the hull CG from its rest position, earth frame (de-coupled: the imposed motion)"),
    "roll_rad": ("rad", "roll: Euler angle phi about x'' (z-y'-x'') (de-coupled: the imposed motion)"),
    "pitch_rad": ("rad", "pitch: Euler angle theta about y' (z-y'-x'') (de-coupled: the imposed motion)"),
    "yaw_rad": ("rad", "yaw: Euler angle psi about z (z-y'-x'') (de-coupled: the imposed motion)"),
    "fairlead_tension_N": ("N", "fairlead tension of line j (column j - 1), shape (n, n_lines)"),
    "anchor_tension_N": ("N", ("anchor tension of line j: magnitude of the line's force on its anchor, shape "
                               "(n, n_lines)")),
    "anchor_uplift_N": ("N", ("anchor uplift of line j: vertical component of the line's force on its anchor, + up "
                              "(the pull that lifts the anchor; 0 while the line lies on the seabed there), shape "
                              "(n, n_lines)")),
    "min_tension_N": ("N", "least tension along line j (<= 0 when slack or in compression), shape (n, n_lines)"),
    "fairlead_m": ("m", "fairlead position of line j, earth frame, shape (n, n_lines, 3): x, y, z"),
}
#: the datasets of a hull with windage, written only when the run recorded them (Results.wind_force_N, .wind_moment_Nm)
WIND_DATASETS = {
    "wind_force_N": ("N", "wind force on the hull's windage areas and rotor, earth frame, shape (n, 3): x, y, z"),
    "wind_moment_Nm": ("N.m", "moment of the wind force about the hull CG, earth frame, shape (n, 3): x, y, z"),
}
#: the per-segment datasets (Results.segment_*: MooringLine.fmu's segment outputs), written only when asked for
#: (write_results_file's segment_datasets) and the run recorded them; each (n, n_lines, segments), segment 1 at
#: the anchor, NaN beyond a line's segments
SEGMENT_DATASETS = {
    "segment_max_tension_N": ("N", "largest tension in segment k of line j, shape (n, n_lines, segments), anchor "
                                   "first; NaN beyond the line's segments"),
    "segment_clearance_m": ("m", "least height of segment k of line j above the seabed (< 0: pressed into it), shape "
                                 "(n, n_lines, segments), anchor first; NaN beyond the line's segments"),
    "segment_anchor_end_tension_N": ("N", "tension at the anchor-side end of segment k of line j (segment 1: at the "
                                          "anchor), shape (n, n_lines, segments), anchor first; NaN beyond the "
                                          "line's segments"),
    "segment_fairlead_end_tension_N": ("N", "tension at the fairlead-side end of segment k of line j (the last "
                                            "segment: at the fairlead), shape (n, n_lines, segments), anchor first; "
                                            "NaN beyond the line's segments"),
}
#: wind_force_<axis> -> (column of wind_force_N, description); in kN
WIND_QUANTITIES = {f"wind_force_{a}": (k, f"wind force on the hull, {a}") for k, a in enumerate("xyz")}
#: the six DOF datasets in the order of Results.motions (surge, sway, heave, roll, pitch, yaw)
MOTION_DATASETS = ("surge_m", "sway_m", "heave_m", "roll_rad", "pitch_rad", "yaw_rad")
#: datasets added after the first files were written: absent from those (read as NaN)
LATER_DATASETS = ("sway_m", "roll_rad", "yaw_rad", "anchor_tension_N", "anchor_uplift_N", "min_tension_N")
#: the spec's reported quantities (statistics.csv, the figures): quantity -> (unit, description)
QUANTITIES = {"surge": ("m", "CG surge"), "line1_tension": ("kN", "line-1 fairlead tension")}
#: every DOF: quantity -> (dataset, unit, factor from the dataset's unit, description)
MOTION_QUANTITIES = {
    "surge": ("surge_m", "m", 1.0, "CG surge"), "sway": ("sway_m", "m", 1.0, "CG sway"),
    "heave": ("heave_m", "m", 1.0, "CG heave"), "roll": ("roll_rad", "deg", 180.0 / math.pi, "roll angle"),
    "pitch": ("pitch_rad", "deg", 180.0 / math.pi, "pitch angle"), "yaw": ("yaw_rad", "deg", 180.0 / math.pi,
                                                                         "yaw angle"),
}
#: every line j: line{j}_<key> -> (dataset, description); in kN
LINE_QUANTITIES = {
    "tension": ("fairlead_tension_N", "fairlead tension"),
    "anchor_tension": ("anchor_tension_N", "anchor tension"),
    "anchor_uplift": ("anchor_uplift_N", "anchor uplift (vertical force on the anchor, + up)"),
    "min_tension": ("min_tension_N", "minimum tension along the line"),
}
STATISTICS = ("mean", "std_wf", "std_lf", "std_total", "max", "min")
#: the low-frequency band needs a record longer than one period of its upper edge
MIN_BAND_RECORD_S = 2 * math.pi / LOW_FREQUENCY_BAND_RAD_S[1]


def now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def version() -> str:
    try:
        from importlib.metadata import version as v

        return v("moorcosim")
    except Exception:  # pragma: no cover - not installed
        return "unknown"


@dataclass
class StoredResults:
    """A results file read back: the arrays of :class:`~moorcosim.orchestrator.analyses.analysis.Results` (one per dataset, SI
    units: :data:`DATASETS`) and the file's attributes. The later datasets (:data:`LATER_DATASETS`)
    are NaN when the file lacks them (or when not given); ``motions`` (n, 6) stacks the six DOF."""

    case: str
    analysis: str
    time_s: np.ndarray
    surge_m: np.ndarray
    heave_m: np.ndarray
    pitch_rad: np.ndarray
    fairlead_tension_N: np.ndarray
    fairlead_m: np.ndarray
    completed: bool
    stopped_at_s: float | None
    ramp_s: float
    system_toml: str
    attrs: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict)
    statistics: dict = field(default_factory=dict)
    #: wall-clock seconds of the time loop ("total") and per simulator, as the file's wall_time group holds them
    wall_s: dict = field(default_factory=dict)
    #: wall-clock seconds before the time loop (setup, load, initialize), the file's startup_time group
    startup_s: dict = field(default_factory=dict)
    sway_m: np.ndarray | None = None
    roll_rad: np.ndarray | None = None
    yaw_rad: np.ndarray | None = None
    anchor_tension_N: np.ndarray | None = None
    anchor_uplift_N: np.ndarray | None = None
    min_tension_N: np.ndarray | None = None
    #: numbers of the lines the case removed (their tension columns are 0)
    removed_lines: tuple = ()
    #: (n, 3) N and N m, the wind's force on the hull and its moment about the CG; None: not recorded
    wind_force_N: np.ndarray | None = None
    wind_moment_Nm: np.ndarray | None = None
    #: (n, n_lines, segments) per segment (:data:`SEGMENT_DATASETS`): largest tension (N), least height
    #: above the seabed (m), tension at the anchor-side and at the fairlead-side end (N); None: not recorded
    segment_max_tension_N: np.ndarray | None = None
    segment_clearance_m: np.ndarray | None = None
    segment_anchor_end_tension_N: np.ndarray | None = None
    segment_fairlead_end_tension_N: np.ndarray | None = None
    #: the file's ``coupling_energy`` group (the fairlead power-bond residual); None: not in the file
    coupling_energy: dict | None = None

    def __post_init__(self):
        n = len(self.time_s)
        for name in ("sway_m", "roll_rad", "yaw_rad"):
            if getattr(self, name) is None:
                setattr(self, name, np.full(n, np.nan))
        for name in ("anchor_tension_N", "anchor_uplift_N", "min_tension_N"):
            if getattr(self, name) is None:
                setattr(self, name, np.full(np.shape(self.fairlead_tension_N), np.nan))
        self.removed_lines = tuple(int(j) for j in self.removed_lines)

    @property
    def motions(self) -> np.ndarray:
        """(n, 6) surge, sway, heave (m), roll, pitch, yaw (rad), as :attr:`~moorcosim.orchestrator.analyses.analysis.Results.motions`."""
        return np.column_stack([np.asarray(getattr(self, name), dtype=float) for name in MOTION_DATASETS]) \
            if len(self.time_s) else np.zeros((0, 6))


def removed_line_numbers(stored) -> set[int]:
    """The lines the case of a stored run removed: the file's ``removed_lines``; a file without that
    attribute: the lines whose fairlead tension is 0 over the whole record."""
    if "removed_lines" in getattr(stored, "attrs", {}):
        return set(stored.removed_lines)
    tension = np.asarray(stored.fairlead_tension_N, dtype=float)
    if tension.ndim != 2 or not tension.size:
        return set(stored.removed_lines)
    return {j + 1 for j in range(tension.shape[1]) if not np.any(tension[:, j])}


def all_quantities(n_lines: int, wind: bool = False) -> dict[str, tuple[str, str]]:
    """Every quantity of a run with ``n_lines`` lines: quantity -> (unit, description): the six DOF
    (surge, sway, heave in m; roll, pitch, yaw in deg), then per line j ``line{j}_tension``,
    ``line{j}_anchor_tension``, ``line{j}_anchor_uplift``, ``line{j}_min_tension`` in kN; with
    ``wind`` (a hull with windage) ``wind_force_x``, ``_y``, ``_z`` in kN."""
    out = {name: (unit, description) for name, (_, unit, _, description) in MOTION_QUANTITIES.items()}
    for j in range(1, n_lines + 1):
        out.update({f"line{j}_{key}": ("kN", f"line-{j} {description}")
                    for key, (_, description) in LINE_QUANTITIES.items()})
    if wind:
        out.update({name: ("kN", description) for name, (_, description) in WIND_QUANTITIES.items()})
    return out


def quantity(results, name: str) -> np.ndarray:
    """The record of a quantity of :func:`all_quantities` in its unit: the DOF in m or deg, the
    line forces in kN (``line1_tension``: line-1 fairlead tension). NaN where not recorded."""
    if name in MOTION_QUANTITIES:
        dataset, _, factor, _ = MOTION_QUANTITIES[name]
        return np.asarray(getattr(results, dataset), dtype=float) * factor
    if name in WIND_QUANTITIES:
        force = getattr(results, "wind_force_N", None)
        if force is None:
            return np.full(len(results.time_s), np.nan)
        return np.asarray(force, dtype=float)[:, WIND_QUANTITIES[name][0]] / 1e3
    head, _, key = name.partition("_")
    if head.startswith("line") and head[4:].isdigit() and key in LINE_QUANTITIES:
        j = int(head[4:])
        values = np.asarray(getattr(results, LINE_QUANTITIES[key][0]), dtype=float)
        if not 1 <= j <= values.shape[1]:
            raise ValueError(f"quantity = {name!r} is out of range: line {j} of lines 1..{values.shape[1]}")
        return values[:, j - 1] / 1e3
    raise ValueError(f"quantity = {name!r} is out of range: must be one of {', '.join(MOTION_QUANTITIES)}, "
                     f"{', '.join(WIND_QUANTITIES)} or line<j>_<{'|'.join(LINE_QUANTITIES)}>")


def run_statistics(results, ramp_s: float, quantities=None) -> tuple[dict[str, dict[str, float]], str, str]:
    """The spec's statistics of ``quantities`` (names of :func:`all_quantities`; None: :data:`QUANTITIES`,
    surge in m and line-1 tension in kN) over t >= ramp_s (module docstring).

    Returns (quantity -> {mean, std_wf, std_lf, std_total, max, min}, window, note); note is ""
    when every statistic was computed. A record that is not finite (not recorded: NaN) has every
    statistic NaN.
    """
    t = np.asarray(results.time_s, dtype=float)
    dt = float(t[1] - t[0]) if t.size > 1 else math.nan
    in_window = t >= ramp_s - 1e-9 * max(dt if t.size > 1 else 1.0, 1.0)
    n = int(np.count_nonzero(in_window))
    window = f"t >= {ramp_s:g} s (after the ramp): {n} samples"
    note = ""
    out = {}
    for name in (QUANTITIES if quantities is None else quantities):
        x = quantity(results, name)[in_window]
        nan = dict.fromkeys(STATISTICS, math.nan)
        if n >= 2 and not np.all(np.isfinite(x)):
            out[name] = nan  # not recorded
        elif n < 2:
            note = (f"no record after the ramp: the run ends at t = {t[-1] if t.size else 0:g} s < ramp_s = "
                    f"{ramp_s:g} s; statistics not computed (nan)")
            out[name] = nan
        elif n * dt <= MIN_BAND_RECORD_S:
            note = (f"the record after the ramp ({n * dt:g} s) is too short for the low-frequency band "
                    f"(needs > 2 pi / 0.15 = {MIN_BAND_RECORD_S:.1f} s): std_wf and std_lf not computed (nan)")
            y = x - x.mean()
            out[name] = {**nan, "mean": float(x.mean()), "std_total": float(np.sqrt(np.mean(y * y))),
                         "max": float(x.max()), "min": float(x.min())}
        else:
            out[name] = record_statistics(x, dt)
    return out, window, note


def _common_attrs(f, *, system_toml: str, system_path: str, case: str, analysis: str, ramp_s: float,
                  duration_s: float, macro_step_s: float, started_at: str, removed_lines=()) -> None:
    f.attrs.update({"system_toml": system_toml, "system_path": str(system_path), "case": case,
                    "analysis": analysis, "moorcosim_version": version(), "ramp_s": float(ramp_s),
                    "duration_s": float(duration_s), "macro_step_s": float(macro_step_s),
                    "started_at": started_at, "title": f"moorcosim {analysis} run, case {case}",
                    "removed_lines": np.asarray(tuple(removed_lines), dtype=np.int64)})


def start_results_file(path, **attrs) -> Path:
    """Create the file of a run that starts now, ``completed = False``, no data yet (keywords as
    :func:`write_results_file` takes besides ``results``, and ``removed_lines``: the numbers of the
    lines the case removed)."""
    import h5py

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w") as f:
        _common_attrs(f, **attrs)
        f.attrs["completed"] = False
        f.attrs["stop_reason"] = "running (or died without writing its data)"
    return path


class ResultsStream:
    """Appends a run's samples to its started file (:func:`start_results_file`) as they come.

    ``append(k, time_s, surge_m, heave_m, pitch_rad, tension_N (n_lines,), fairlead_m (n_lines, 3), *,
    motions (6,), anchor_tension_N, anchor_uplift_N, min_tension_N (n_lines,), wind_force_N (3,),
    wind_moment_Nm (3,))`` (SI units, as :class:`~moorcosim.orchestrator.analyses.analysis.Results`; a
    keyword not given is stored NaN: not recorded, and without ``motions`` sway, roll and yaw are NaN;
    the wind datasets (:data:`WIND_DATASETS`) are written only when every sample gives them) takes
    every macro step k (0, 1, ...) and keeps those with k % output_stride == 0; every
    ``flush_every`` kept samples (and at ``close``) they are written to the file, which is
    opened and closed for it, and ``stopped_at_s`` is set to the last time written.
    """

    def __init__(self, path, n_lines: int, output_stride: int = 1, flush_every: int = 1000):
        if not (isinstance(output_stride, int) and output_stride >= 1):
            raise ValueError(f"output_stride = {output_stride!r} is out of range: must be a whole number >= 1")
        self.path, self.n_lines, self.output_stride, self.flush_every = Path(path), n_lines, output_stride, flush_every
        self._rows: list = []
        self._wind: list = []
        self.written = 0

    def append(self, k: int, time_s, surge_m, heave_m, pitch_rad, tension_N, fairlead_m, *, motions=None,
               anchor_tension_N=None, anchor_uplift_N=None, min_tension_N=None, wind_force_N=None,
               wind_moment_Nm=None) -> None:
        if k % self.output_stride:
            return
        if motions is None:
            motions = (surge_m, math.nan, heave_m, math.nan, pitch_rad, math.nan)
        missing = np.full(len(tension_N), math.nan)
        self._rows.append((float(time_s), *(float(v) for v in motions), np.array(tension_N, dtype=float),
                           *(missing if a is None else np.array(a, dtype=float)
                             for a in (anchor_tension_N, anchor_uplift_N, min_tension_N)),
                           np.array(fairlead_m, dtype=float)))
        self._wind.append(None if wind_force_N is None or wind_moment_Nm is None else
                          (np.array(wind_force_N, dtype=float), np.array(wind_moment_Nm, dtype=float)))
        if len(self._rows) >= self.flush_every:
            self.flush()

    def flush(self) -> None:
        import h5py

        if not self._rows:
            return
        names = ("time_s",) + MOTION_DATASETS + ("fairlead_tension_N", "anchor_tension_N", "anchor_uplift_N",
                                                  "min_tension_N", "fairlead_m")
        blocks = {name: np.array(column) for name, column in zip(names, zip(*self._rows))}
        if all(w is not None for w in self._wind):
            blocks.update({name: np.array(column) for name, column in zip(WIND_DATASETS, zip(*self._wind))})
        n = len(self._rows)
        with h5py.File(self.path, "a") as f:
            for name, block in blocks.items():
                if name not in f:
                    d = f.create_dataset(name, shape=(0,) + block.shape[1:], maxshape=(None,) + block.shape[1:],
                                         dtype=float, chunks=(1024,) + block.shape[1:])
                    d.attrs["units"], d.attrs["description"] = {**DATASETS, **WIND_DATASETS}[name]
                d = f[name]
                d.resize(self.written + n, axis=0)
                d[self.written:] = block
            f.attrs["stopped_at_s"] = float(blocks["time_s"][-1])
            f.attrs["stop_reason"] = (f"running (or died): the record reaches t = {blocks['time_s'][-1]:g} s "
                                      f"at {now_iso()}")
        self.written += n
        self._rows.clear()
        self._wind.clear()

    def close(self) -> None:
        self.flush()


def write_results_file(path, results, *, system_toml: str, system_path: str, ramp_s: float, duration_s: float,
                       macro_step_s: float, started_at: str, ended_at: str | None = None,
                       output_stride: int = 1, segment_datasets: bool = False) -> Path:
    """Write ``results`` (:class:`~moorcosim.orchestrator.analyses.analysis.Results`) and its statistics to ``path`` (module docstring):
    the time series every ``output_stride`` samples, the statistics from all of them. ``segment_datasets``:
    also the :data:`SEGMENT_DATASETS` the run recorded (off by default: with 8 lines of 3 segments they
    are 96 floats a sample, more than the other datasets together)."""
    import h5py

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".h5.part")
    with h5py.File(tmp, "w") as f:
        _common_attrs(f, system_toml=system_toml, system_path=system_path, case=results.case,
                      analysis=results.analysis, ramp_s=ramp_s, duration_s=duration_s, macro_step_s=macro_step_s,
                      started_at=started_at, removed_lines=getattr(results, "removed_lines", ()))
        f.attrs["ended_at"] = ended_at or now_iso()
        f.attrs["completed"] = bool(results.completed)
        if not results.completed:
            f.attrs["stopped_at_s"] = float(results.stopped_at_s)
            f.attrs["stop_reason"] = str(results.stop_reason)
        eq = results.equilibrium
        if eq is not None:
            f.attrs.update({"equilibrium_surge_m": float(eq.surge_m), "equilibrium_heave_m": float(eq.heave_m),
                            "equilibrium_pitch_rad": float(eq.pitch_rad),
                            "equilibrium_offsets": np.asarray(eq.offsets, dtype=float),
                            "equilibrium_fairlead_tension_N": np.asarray(eq.fairlead_tensions_N, dtype=float)})
        f.attrs["output_interval_s"] = float(output_stride * macro_step_s)
        windage = getattr(results, "wind_force_N", None) is not None
        segments = {name: d for name, d in SEGMENT_DATASETS.items()
                    if segment_datasets and getattr(results, name, None) is not None}
        for name, (units, description) in {**DATASETS, **(WIND_DATASETS if windage else {}), **segments}.items():
            d = f.create_dataset(name, data=np.asarray(getattr(results, name), dtype=float)[::output_stride])
            d.attrs["units"] = units
            d.attrs["description"] = description
        described = all_quantities(np.shape(results.fairlead_tension_N)[1], wind=windage)
        stats, window, note = run_statistics(results, ramp_s, described)
        g = f.create_group("statistics")
        g.attrs["window"] = window
        g.attrs["note"] = note
        timing = f.require_group("wall_time")
        timing.attrs.update({f"{name}_s": float(seconds) for name, seconds in getattr(results, "wall_s", {}).items()})
        startup = f.require_group("startup_time")
        startup.attrs.update({f"{name}_s": float(s) for name, s in getattr(results, "startup_s", {}).items()})
        energy = getattr(results, "coupling_energy", None)
        if energy:
            f.create_group("coupling_energy").attrs.update(energy)
        for name, values in stats.items():
            q = g.create_group(name)
            q.attrs["unit"], q.attrs["description"] = described[name]
            q.attrs.update({k: float(v) for k, v in values.items()})
    tmp.replace(path)
    return path


def _plain(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


def read_results(path) -> StoredResults:
    """Read a file written by :func:`write_results_file` (or one only started: empty arrays; or one
    written before the :data:`LATER_DATASETS` were recorded: those NaN)."""
    import h5py

    with h5py.File(path, "r") as f:
        attrs = {k: _plain(v) for k, v in f.attrs.items()}
        arrays = {name: f[name][()] for name in DATASETS if name in f}
        arrays.update({name: np.zeros(0) for name in DATASETS if name not in f and name not in LATER_DATASETS})
        if "time_s" not in f:  # only started: every array empty
            arrays.update({name: np.zeros(0) for name in LATER_DATASETS})
        arrays.update({name: f[name][()] for name in (*WIND_DATASETS, *SEGMENT_DATASETS) if name in f})
        units = {name: _plain(f[name].attrs["units"]) for name in {**DATASETS, **WIND_DATASETS, **SEGMENT_DATASETS}
                 if name in f}
        stats = {}
        if "statistics" in f:
            for name, q in f["statistics"].items():
                stats[name] = {k: _plain(v) for k, v in q.attrs.items()}
            stats["_window"] = _plain(f["statistics"].attrs["window"])
            stats["_note"] = _plain(f["statistics"].attrs["note"])
        seconds = {group: {k[:-2]: float(v) for k, v in f[group].attrs.items()} if group in f else {}
                   for group in ("wall_time", "startup_time")}
        energy = {k: _plain(v) for k, v in f["coupling_energy"].attrs.items()} if "coupling_energy" in f else None
    return StoredResults(attrs["case"], attrs["analysis"], completed=bool(attrs["completed"]),
                         stopped_at_s=attrs.get("stopped_at_s"), ramp_s=float(attrs["ramp_s"]),
                         system_toml=attrs["system_toml"], attrs=attrs, units=units, statistics=stats,
                         wall_s=seconds["wall_time"], startup_s=seconds["startup_time"], coupling_energy=energy,
                         removed_lines=tuple(np.atleast_1d(attrs.get("removed_lines", ())).tolist()), **arrays)
