"""A design run's result file, ``DIR/runs/<run_id>.h5``: its name, its configuration hash, whether
it is complete, and its ``design`` group (the run's statistics and extremes, written by the task
that completes the run and read by the summary). Layout: :mod:`moorcosim.orchestrator.design.runner`."""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from moorcosim.orchestrator.design.load_cases import Run

__all__ = ["RUNS_FOLDER", "config_hash", "is_complete", "read_run_summary", "run_file", "text_attr", "write_design_group"]

RUNS_FOLDER = "runs"


def config_hash(system_toml: str, run: Run) -> str:
    """SHA-256 (hex) of the system file's text, the run's parameters (:meth:`Run.parameters`) and the
    version of the FMUs' physics (:func:`~moorcosim.fmus.common.kernel_cache.version`, the hash of their
    sources): a set resumed after the physics changed runs again instead of mixing old results in."""
    from moorcosim.fmus.common.kernel_cache import version

    payload = json.dumps({"system_toml": system_toml, "run": run.parameters(), "fmus_version": version()},
                         sort_keys=True)
    return hashlib.sha256(payload.encode()).hexdigest()


def run_file(out, run: Run) -> Path:
    """The run's result file, ``out/runs/<run_id>.h5``."""
    return Path(out) / RUNS_FOLDER / f"{run.run_id}.h5"


def is_complete(path, expected_hash: str) -> bool:
    """Whether ``path`` holds a complete run of configuration hash ``expected_hash``."""
    import h5py

    path = Path(path)
    if not path.is_file():
        return False
    try:
        with h5py.File(path, "r") as f:
            g = f.get("design")
            return bool(g is not None and g.attrs.get("complete", False)
                        and text_attr(g.attrs.get("config_hash", "")) == expected_hash)
    except OSError:  # not an HDF5 file (truncated)
        return False


def text_attr(value) -> str:
    """An HDF5 string attribute as str (h5py gives bytes or str)."""
    return value.decode() if isinstance(value, bytes) else str(value)


def write_design_group(path: Path, run: Run, digest: str, stats: dict, summary: dict, store: str) -> None:
    """Add the ``design`` group to the run file ``path``: the run's id, parameters, configuration hash
    ``digest``, store mode, ``summary`` (JSON) and ``stats`` (quantity -> statistics row, SI units),
    then ``complete = True`` last."""
    import h5py

    with h5py.File(path, "a") as f:
        g = f.require_group("design")
        g.attrs.update({"run_id": run.run_id, "load_case": run.load_case, "config_hash": digest,
                        "parameters": json.dumps(run.parameters()), "store": store,
                        "summary": json.dumps(summary)})
        q = g.require_group("quantities")
        for name, row in stats.items():
            h = q.require_group(name)
            h.attrs.update({k: (v if not isinstance(v, bool) else bool(v)) for k, v in row.items()})
        g.attrs["complete"] = True


def read_run_summary(path) -> dict:
    """The ``design`` group of a run file: its summary dict with ``stats`` (quantity -> row)."""
    import h5py

    with h5py.File(path, "r") as f:
        g = f["design"]
        summary = json.loads(text_attr(g.attrs["summary"]))
        stats = {}
        for name, h in g["quantities"].items():
            row = {}
            for k, v in h.attrs.items():
                v = text_attr(v) if isinstance(v, (bytes, str)) else (v.item() if isinstance(v, np.generic) else v)
                row[k] = v
            row["removed"] = bool(row.get("removed", False))
            row.setdefault("line_state", "removed" if row["removed"] else "")
            stats[name] = row
    summary["stats"] = stats
    return summary
