"""PNG figures: time series, spectra and x-y curves, with axis labels and units (matplotlib, Agg)."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def _save(fig, ax, path, xlabel: str, ylabel: str, title: str, legend: bool, legend_loc: str = "best") -> Path:
    """Label, grid, legend (at ``legend_loc``), save as PNG and close."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if legend:
        ax.legend(loc=legend_loc)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return Path(path)


def time_series(path: str | Path, time_s, series: dict[str, object], ylabel: str, title: str,
                window_s: tuple[float, float] | None = None) -> Path:
    """One panel of one or more time series (label -> values) against time in s; with ``window_s``
    (t0, t1) in s, a second panel below shows that stretch of the record, so that the waves can be seen."""
    if window_s is None:
        fig, ax = plt.subplots(figsize=(10, 3.6))
        axes = [ax]
    else:
        fig, axes = plt.subplots(2, 1, figsize=(10, 6.4))
    for label, values in series.items():
        axes[0].plot(time_s, values, lw=0.6, label=label)
    if window_s is not None:
        import numpy as np

        t = np.asarray(time_s)
        inside = (t >= window_s[0]) & (t <= window_s[1])
        for label, values in series.items():
            axes[1].plot(t[inside], np.asarray(values)[inside], lw=1.0, label=label)
        axes[1].set_xlabel("time (s)")
        axes[1].set_ylabel(ylabel)
        axes[1].set_title(f"{window_s[0]:.0f} to {window_s[1]:.0f} s", fontsize="medium")
        axes[1].grid(True, alpha=0.3)
        axes[0].axvspan(*window_s, color="0.85", zorder=0)
    # a fixed corner: "best" searches the overlap with every point (2 s for three 3-hour records)
    return _save(fig, axes[0], path, "time (s)", ylabel, title, legend=len(series) > 1, legend_loc="upper right")


def spectra(path: str | Path, curves: dict[str, tuple[object, object]], ylabel: str, title: str,
            xlim: tuple[float, float] | None = None) -> Path:
    """Spectral densities (label -> (omega in rad/s, S)) on one linear-scale panel."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, (omega, values) in curves.items():
        ax.plot(omega, values, lw=1.2, label=label)
    if xlim:
        ax.set_xlim(*xlim)
    return _save(fig, ax, path, "angular frequency (rad/s)", ylabel, title, legend=True)


def curves(path: str | Path, lines: dict[str, tuple[object, object]], xlabel: str, ylabel: str, title: str,
           markers: dict[str, tuple[object, object]] | None = None) -> Path:
    """x-y curves (label -> (x, y)) as lines, and optional point sets as markers in the same colours."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for k, (label, (x, y)) in enumerate(lines.items()):
        ax.plot(x, y, lw=1.5, color=f"C{k}", label=label)
    for k, (label, (x, y)) in enumerate((markers or {}).items()):  # the k-th marker set goes with the k-th line
        ax.plot(x, y, "o", ms=5, mfc="none", color=f"C{k}", label=label)
    return _save(fig, ax, path, xlabel, ylabel, title, legend=True)
