"""``moorcosim design``: the command-line front of :func:`.runner.run_design_set`.

Wired into ``orchestrator/cli.py`` with one line in ``parser()``:
``from moorcosim.orchestrator.design.command import add_parser``, then ``add_parser(sub)``. Usage::

    moorcosim design SYSTEM --out DIR [--workers N | --scheduler ADDRESS] [--duration S] [--quick]
                     [--store full|thin|none] [--only all|extremes|fatigue]

It prints the files it wrote, then the verdict: whether the set can give a design verdict (and
why not), the governing row of each check (tension, anchors, minimum tension, offset: the failing
one first, else the highest utilisation or the smallest margin) with its basis, and what was not
checked.

Exit status (:func:`exit_code`): 1 when a check fails (the quick set too) or a run failed; when a
check has no design value (INCOMPLETE), 1 for a design verdict, 0 for a set that is not one (the
quick set, short records: it says so, and says which checks have no value); else 0; 130 after Ctrl-C (the complete runs are kept: the same command
resumes); 2 for bad input (cli.main's ValueError handler).
"""
from __future__ import annotations

import math
import signal
import sys

__all__ = ["add_parser", "design_command", "exit_code", "verdict_lines"]

HELP = "a load-case set of the system file's [design] table on Dask: extremes, the API RP 2SK check, report.html"


def design_command(args) -> int:
    """Handler of ``moorcosim design`` (``args`` from :func:`add_parser`'s parser)."""
    import importlib.util

    from moorcosim.orchestrator.design.runner import run_design_set
    from moorcosim.orchestrator.system.examples import system_path

    if importlib.util.find_spec("distributed") is None:
        raise ValueError("moorcosim design needs Dask (dask.distributed): pip install 'moorcosim[design]'")
    args.system = str(system_path(args.system))
    # SIGTERM (a scheduler's kill, `kill PID`) stops the set as Ctrl-C does: the runs not complete are
    # cancelled, the complete ones kept, and it says so (without this Python died silently)
    terminated = []

    def on_sigterm(signum, _frame):
        terminated.append(signum)
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, on_sigterm)
    except ValueError:      # not the main thread
        previous = None
    try:
        summary = run_design_set(args.system, args.out, workers=args.workers, scheduler=args.scheduler,
                                 duration_s=args.duration, quick=args.quick, store=args.store,
                                 thin_interval_s=args.thin_interval, retries=args.retries, only=args.only)
    except KeyboardInterrupt:
        why = "SIGTERM" if terminated else "Ctrl-C"
        print(f"moorcosim design: stopped by {why}; the complete runs in {args.out} are kept, the same command "
              "resumes", file=sys.stderr)
        return 143 if terminated else 130
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    for path in summary.files:
        print(path)
    for line in verdict_lines(summary):
        print(line)
    for run_id, error in summary.failed.items():
        print(f"moorcosim design: failed: {run_id}: {error}", file=sys.stderr)
    return exit_code(summary)


def exit_code(summary) -> int:
    """1 when a run failed or a check fails; when a check has no design value (INCOMPLETE), 1 for a
    design verdict and 0 for a set that is not one (it says so); else 0."""
    from moorcosim.orchestrator.design.check import verdict

    word = verdict(summary.checks)
    if not summary.completed or word == "FAIL":
        return 1
    return 1 if word == "INCOMPLETE" and not summary.not_a_design_verdict else 0


def _where(row) -> str:
    """The load case, line and segment of a check row, in words."""
    return (row["load_case"] + (f", line {row['line']}" if row["line"] != "" else "")
            + (f", segment {row['segment']}" if row["segment"] != "" else ""))


def _row_text(row) -> str:
    """One check row in words: where, the value and its basis, the limit, the factor or utilisation."""
    from moorcosim.orchestrator.results.numbers import plain

    unit = row["unit"]
    where = _where(row)
    text = (f"{where}: {plain(row['design_value'], unit, with_unit=True)} ({row['basis']}) against "
            f"{row['limit_name']} {plain(row['limit'], unit, with_unit=True)}")
    if math.isfinite(row["required_factor"]):  # a factor check
        text += (f": factor {plain(row['factor'], '1')}, required {plain(row['required_factor'], '1')}, "
                 f"utilisation {plain(row['utilisation'], '1')}")
    elif not math.isnan(row["utilisation"]):
        text += f": utilisation {plain(row['utilisation'], '1')}"
    else:
        text += f": margin {plain(row['margin'], unit, with_unit=True)}"
    return text


def verdict_lines(summary) -> list[str]:
    """The terminal summary of a set (module docstring)."""
    from moorcosim.orchestrator.design.check import NO_VALUE, governing_rows, verdict

    lines = []
    if summary.not_a_design_verdict:
        lines.append("NOT A DESIGN VERDICT: " + "; ".join(summary.not_a_design_verdict))
    governing = governing_rows(summary.checks)
    width = max((len(c) for c in governing), default=0)
    for check, row in governing.items():
        mine = [r for r in summary.checks if r["check"] == check]
        failing = sum(r["verdict"] == "fail" for r in mine)
        missing = sum(r["verdict"] == NO_VALUE for r in mine)
        word = "FAIL" if failing else "INCOMPLETE" if missing else "pass"
        counts = f"{len(mine) - failing - missing} of {len(mine)} pass" + (f", {missing} without a value" if missing
                                                                          else "")
        shown = f"{_where(row)}: no design value: {row['basis']}" if row["verdict"] == NO_VALUE else _row_text(row)
        lines.append(f"  {check.ljust(width)}  {word}  ({counts}) governing: {shown}")
    for note in summary.notes:
        lines.append(f"  {note}")
    word = verdict(summary.checks)
    if summary.failed:
        word = "FAIL" if word == "PASS" else word
    failed = summary.failed_checks
    missing = sum(r["verdict"] == NO_VALUE for r in summary.checks)
    tail = f"{len(summary.checks) - len(failed) - missing} of {len(summary.checks)} checks pass"
    if failed:
        tail += f", {len(failed)} fail"
    if missing:
        tail += f", {missing} without a design value"
    if summary.failed:
        tail += f"; {len(summary.failed)} run(s) failed"
    lines.append(f"verdict: {word}: {tail}" + (" (not a design verdict)" if summary.not_a_design_verdict else ""))
    return lines


def add_parser(subparsers):
    """Add the ``design`` sub-command to an argparse ``subparsers`` object; returns its parser."""
    d = subparsers.add_parser("design", help=HELP, description=HELP + ". " + (
        "DIR/fmus must be on a filesystem every worker sees with --scheduler; the same command on the same DIR "
        "skips complete runs of the same configuration."))
    d.add_argument("system", help="system file (TOML) with a [design] table, e.g. examples/semi_taut_spar.toml")
    d.add_argument("--out", required=True, help="output folder (runs/, fmus/, design.csv, report.html, ...)")
    where = d.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=2,
                       help="worker processes of a local Dask cluster on 127.0.0.1 (default 2)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler (tcp://host:8786 or tls://...), with your Dask config "
                            "(~/.config/dask/*.yaml, TLS settings included)")
    d.add_argument("--duration", type=float,
                   help="each run's record after the ramp, s (default: design.duration_s)")
    d.add_argument("--quick", action="store_true", help="apply the [design.quick] overrides (a short set)")
    d.add_argument("--store", choices=["full", "thin", "none"], default="full",
                   help="time series stored per run: full (every output interval, ~17 MB per 3-hour 4-line run), "
                        "thin (every --thin-interval s) or none (statistics and extremes only)")
    d.add_argument("--thin-interval", type=float, default=1.0, help="sample interval of --store thin, s (default 1)")
    d.add_argument("--only", choices=["all", "extremes", "fatigue"], default="all",
                   help="run both sets (default: the [design] set and, with a [design.fatigue] table, the fatigue "
                        "set), only the [design] (extreme-value) set, or only the fatigue set")
    d.add_argument("--retries", type=int, default=2, help="retries of a failed run (default 2)")
    d.set_defaults(run=design_command)
    return d
