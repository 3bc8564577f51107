"""``moorcosim design`` on a LocalCluster through the real FMUs (orchestrator/design/runner.py).

The set: the semi-taut spar (8 lines, examples/semi_taut_spar.toml) with a 10 s ramp, Hs 13.1 m,
Tp 14 s, waves and a 1.3 m/s current towards +x, 2 seeds x (intact, line 1 removed, line 1 breaking at
25 s) x 30 s, quasi-static: 6 runs on 2 workers. One worker process is killed (SIGKILL, by pid) while
it runs a task: the set must still complete. 30 s records hold too few peaks for the 3-hour
extrapolation: the set is not a design verdict, and its tension and offset checks have no value
(INCOMPLETE), but for the transient (the largest tension after the break) and the minimum tension. Physics checked against laws the code does not encode: the
mirror symmetry of the intact layout about the x-z plane (lines 1 and 2 at 177 and 183 deg see the
same tension), a removed line carries nothing, losing the windward line increases the offset and
loads its neighbour more; the design check against MBL / T by hand with API RP 2SK's factors.
"""
import argparse
import base64
import csv
import os
import signal
import threading
import time
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")

from moorcosim.orchestrator.design import command
from moorcosim.orchestrator.design.run_files import config_hash, is_complete, read_run_summary, run_file
from moorcosim.orchestrator.design.runner import run_design_set
from moorcosim.orchestrator.results import store as res

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "semi_taut_spar.toml"
DESIGN = """
[design]
sea_states = [{ hs_m = 13.1, tp_s = 14.0, gamma = 2.0 }]
headings_deg = [0.0]
currents = [{ speed_m_s = 1.3 }]
seeds = 2
conditions = ["intact", { name = "damaged_1", remove_lines = [1] },
              { name = "break_1", break_line = 1, break_time_s = 25.0 }]
analyses = ["quasi_static"]
duration_s = 30.0
offset_limit_percent_of_depth = 8.0
min_tension_N = 1.0e5
[design.anchor]
uplift_limit_N = { intact = 0.0, damaged = 0.0 }
[design.seabed_clearance]
line_types = ["polyester"]
min_m = 5.0
"""
INTACT = "hs13.1_tp14_g2_h0_c1.3_intact_quasi_static"
DAMAGED = "hs13.1_tp14_g2_h0_c1.3_damaged_1_quasi_static"
BREAK = "hs13.1_tp14_g2_h0_c1.3_break_1_quasi_static"


def _system_file(folder: Path) -> Path:
    text = EXAMPLE.read_text().split("\n[design]\n")[0]
    assert "ramp_s = 400.0 " in text
    path = folder / "semi_taut_short.toml"
    path.write_text(text.replace("ramp_s = 400.0 ", "ramp_s = 10.0 ").rstrip() + "\n" + DESIGN)
    return path


def _read_csv(path: Path) -> list[dict]:
    with path.open() as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def design_set(tmp_path_factory):
    """The set run once, with a worker killed part-way: (system file, out folder, summary, killed pid)."""
    from distributed import Client, LocalCluster

    root = tmp_path_factory.mktemp("design")
    system_path, out = _system_file(root), root / "out"
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, silence_logs=50)
    client = Client(cluster)
    killed = {}

    def kill_a_busy_worker():
        deadline = time.monotonic() + 600
        while time.monotonic() < deadline and not list((out / "runs").glob("*.running.h5")):
            time.sleep(0.2)
        pids = client.run(os.getpid)
        busy = [address for address, keys in client.processing().items() if keys]
        if busy:
            killed["pid"] = pids[busy[0]]
            os.kill(killed["pid"], signal.SIGKILL)

    watcher = threading.Thread(target=kill_a_busy_worker, daemon=True)
    watcher.start()
    lines = []
    try:
        summary = run_design_set(system_path, out, client=client, log=lines.append)
    finally:
        watcher.join(timeout=5)
        client.close()
        cluster.close()
    return system_path, out, summary, killed.get("pid"), lines


def test_the_set_completes_after_a_worker_is_killed(design_set):
    system_path, out, summary, killed_pid, lines = design_set
    assert killed_pid is not None, "no worker was killed"
    assert summary.completed and not summary.failed and len(summary.ran) == 6 and not summary.skipped
    text = system_path.read_text()
    writers = set()
    for run in summary.runs:
        path = run_file(out, run)
        assert is_complete(path, config_hash(text, run))
        writers.add(read_run_summary(path)["pid"])
    assert killed_pid not in writers  # its run was done again by another (or the restarted) worker
    assert not list((out / "runs").glob("*.running.h5")) and not list((out / "runs").glob("*.tmp"))
    assert any(line.startswith("moorcosim design:") and "6 runs, 6 to run" in line for line in lines)
    assert sum(line.startswith("[") for line in lines) == 6  # one line per finished run (no terminal)


def _maxima(out):
    rows = _read_csv(out / "maxima.csv")
    return {(r["load_case"], r["seed"], r["quantity"]): r for r in rows}


def test_the_physics_of_the_set(design_set):
    _, out, summary, _, _ = design_set
    maxima = _maxima(out)
    for seed in ("1", "2"):
        intact = {q: float(maxima[(INTACT, seed, q)]["max"]) for q in ("line1_fairlead_tension",
                                                                         "line2_fairlead_tension", "offset")}
        damaged = {q: float(maxima[(DAMAGED, seed, q)]["max"]) for q in ("line1_fairlead_tension",
                                                                           "line2_fairlead_tension", "offset")}
        # mirror symmetry of the intact layout about the x-z plane, waves and current along +x
        assert intact["line1_fairlead_tension"] == pytest.approx(intact["line2_fairlead_tension"], rel=1e-6)
        # the removed line carries nothing; its neighbour takes more; the hull drifts further
        removed = maxima[(DAMAGED, seed, "line1_fairlead_tension")]
        assert removed["removed"] == "True" and float(removed["max"]) == 0.0 == float(removed["min"])
        assert damaged["line2_fairlead_tension"] > 1.3 * intact["line2_fairlead_tension"]
        assert damaged["offset"] > intact["offset"] + 5.0
    # the stored record: every macro step, the removed line's tension exactly 0, the table's maximum
    run = next(r for r in summary.runs if r.run_id == f"{DAMAGED}_s1")
    stored = res.read_results(run_file(out, run))
    window = stored.time_s >= stored.ramp_s - 1e-9
    assert stored.time_s.size == 401 and np.all(stored.fairlead_tension_N[:, 0] == 0.0)
    assert float(maxima[(DAMAGED, "1", "line2_fairlead_tension")]["max"]) == pytest.approx(
        stored.fairlead_tension_N[window, 1].max(), rel=1e-12)
    for seed in ("1", "2"):  # the broken line: its tension before the break, exactly 0 after it
        broken = maxima[(BREAK, seed, "line1_fairlead_tension")]
        assert broken["line_state"] == "broken" and float(broken["max_after_break"]) == 0.0 < float(broken["max"])
    # the disk estimate against the files written (full store)
    written = sum(run_file(out, r).stat().st_size for r in summary.runs)
    assert written == pytest.approx(summary.estimate.disk_bytes, rel=0.3)


MBL = {1: 1.364e7, 2: 1.232e7, 3: 1.364e7}  # the segments' own: chain, polyester, chain


def test_the_design_check_by_hand(design_set):
    """Each segment of each line in service against its own MBL. The transient: SF = MBL / T with
    T the segment's largest tension after the break over the seeds, against API RP 2SK's
    quasi-static transient factor 1.18; the minimum tension: the least over the seeds against
    100 kN; the polyester's clearance: its least height over the seeds against 5 m; the intact and
    damaged tension and offset: no design value from 30 s records (a "no value" row naming why),
    so INCOMPLETE, and not a design verdict."""
    _, out, summary, _, _ = design_set
    rows = _read_csv(out / "design.csv")
    maxima = _read_csv(out / "maxima.csv")

    def least(load_case, quantity, column="min"):
        values = [float(m[column]) for m in maxima if m["load_case"] == load_case and m["quantity"] == quantity]
        return min(values) if column == "min" else max(values)

    tension = [r for r in rows if r["check"] == "line tension"]
    assert len(tension) == 3 * (8 + 7 + 7)  # every segment of every line but the removed and the broken one
    assert not any(r["load_case"] in (DAMAGED, BREAK) and r["line"] == "1" for r in tension)
    for r in tension:
        assert r["quantity"] == f"line{r['line']}_segment{r['segment']}_max_tension"
        assert float(r["limit"]) == MBL[int(r["segment"])] and r["limit_name"] == "MBL"  # the segment's own
        if r["load_case"] != BREAK:
            assert r["verdict"] == "no value" and "min_peaks = 20" in r["basis"]
            continue
        largest = least(BREAK, r["quantity"], "max_after_break")
        assert float(r["design_value"]) == largest and "after line 1 breaks at 25 s" in r["basis"]
        assert float(r["factor"]) == pytest.approx(MBL[int(r["segment"])] / largest, rel=1e-9)
        assert float(r["required_factor"]) == 1.18 and r["kind"] == "transient"
        assert r["verdict"] == ("pass" if float(r["factor"]) >= 1.18 else "fail")
    for load_case in (INTACT, DAMAGED, BREAK):  # the physics of the segment outputs (quasi-static lines)
        for j in range(2, 9):
            # the tension of a catenary is largest at its top: the top segment's largest is the fairlead's
            assert least(load_case, f"line{j}_segment3_max_tension", "max") == pytest.approx(
                least(load_case, f"line{j}_fairlead_tension", "max"), rel=1e-9)
            assert least(load_case, f"line{j}_segment1_clearance") == pytest.approx(0.0, abs=1e-6)  # the anchor
            assert least(load_case, f"line{j}_segment2_clearance") > 5.0  # the buoy holds the polyester up
    clear = [r for r in rows if r["check"] == "seabed clearance"]
    assert len(clear) == 22 and {r["segment"] for r in clear} == {"2"} and {r["verdict"] for r in clear} == {"pass"}
    for r in clear:
        assert float(r["design_value"]) == least(r["load_case"], f"line{r['line']}_segment2_clearance")
        assert float(r["limit"]) == 5.0
    low = [r for r in rows if r["check"] == "minimum tension"]
    assert len(low) == 22 and all(r["verdict"] in ("pass", "fail") for r in low)
    for r in low:
        assert float(r["design_value"]) == least(r["load_case"], f"line{r['line']}_min_tension")
        assert float(r["limit"]) == 1.0e5
    assert {r["verdict"] for r in rows if r["check"] == "offset" and r["load_case"] != BREAK} == {"no value"}
    assert summary.not_a_design_verdict and "records of 30 s" in summary.not_a_design_verdict[0]
    assert any(n.startswith("anchor load: not checked") for n in summary.notes)
    lines = command.verdict_lines(summary)
    assert lines[0].startswith("NOT A DESIGN VERDICT: records of 30 s")
    assert lines[-1].startswith("verdict: INCOMPLETE:") and lines[-1].endswith("(not a design verdict)")
    assert any(line.lstrip().startswith("line tension") and "governing:" in line for line in lines)


class _Report(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tables, self.images, self.cells, self._cell, self._in_td = {}, [], [], "", False
        self._table = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table":
            self._table = attrs.get("id")
            self.tables[self._table] = 0
        elif tag == "tr" and self._table:
            self.tables[self._table] += 1
        elif tag == "td":
            self._in_td, self._cell = True, ""
        elif tag == "img":
            self.images.append(attrs.get("src", ""))

    def handle_endtag(self, tag):
        if tag == "td":
            self._in_td = False
            self.cells.append(self._cell.strip())
        elif tag == "table":
            self._table = None

    def handle_data(self, data):
        if self._in_td:
            self._cell += data


def test_the_report_parses_with_every_table_filled_and_every_figure_embedded(design_set):
    _, out, _, _, _ = design_set
    html = (out / "report.html").read_text()
    parser = _Report()
    parser.feed(html)
    for table in ("governing_table", "line_types", "line_segments", "layout", "load_case_table", "line_tension_table",
                  "offset_table", "minimum_tension_table", "anchor_uplift_table", "seabed_clearance_table",
                  "extremes_table", "statistics_table", "runs_table"):
        assert parser.tables.get(table, 0) >= 2, f"table {table} is empty"  # header + at least one row
    assert parser.tables["line_tension_table"] == 1 + 66 and parser.tables["runs_table"] == 1 + 6
    assert parser.tables["governing_table"] == 1 + 5  # one governing row per check
    assert html.index('id="verdict"') < html.index('id="inputs"')  # the governing cases first
    assert "Not a design verdict: records of 30 s" in html
    assert "INCOMPLETE: " in html and "PASS: all" not in html  # checks without a design value are not a pass
    assert "e+" not in " ".join(parser.cells) and "-0.00" not in parser.cells  # plain numbers
    assert all(cell for cell in parser.cells)
    assert len(parser.images) >= 4
    for src in parser.images:
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    assert "http" not in html.replace("http://127.0.0.1", "")  # self-contained: nothing fetched


def test_resume_skips_complete_runs_and_reruns_a_broken_one(design_set, capsys):
    system_path, out, summary, _, _ = design_set
    text = system_path.read_text()
    stamps = {r.run_id: run_file(out, r).stat().st_mtime_ns for r in summary.runs}
    # the command, again: nothing to run (no cluster is started)
    parser = argparse.ArgumentParser()
    command.add_parser(parser.add_subparsers())
    args = parser.parse_args(["design", str(system_path), "--out", str(out)])
    assert args.run(args) == 0  # INCOMPLETE, but no check fails and the set is not a design verdict
    captured = capsys.readouterr()
    assert "6 runs, all complete: nothing to run" in captured.err and "disk" not in captured.err
    assert "verdict: INCOMPLETE" in captured.out
    assert {r.run_id: run_file(out, r).stat().st_mtime_ns for r in summary.runs} == stamps
    # another configuration is not the same run
    run = summary.runs[0]
    assert not is_complete(run_file(out, run), config_hash(text + "\n# edited\n", run))
    # a truncated file (a run killed while its file was being renamed into place) is run again
    broken = summary.runs[1]
    path = run_file(out, broken)
    path.write_bytes(path.read_bytes()[:4096])
    lines = []
    again = run_design_set(system_path, out, workers=1, log=lines.append, report=False)
    assert again.ran == [broken.run_id] and sorted(again.skipped) == sorted(r.run_id for r in summary.runs
                                                                            if r != broken)
    assert is_complete(path, config_hash(text, broken))


@pytest.mark.slow
def test_one_coupled_run_stored_as_statistics_only(tmp_path):
    """One seed of the coupled analysis, intact, ``store="none"``: no time series in the file; the
    mirror symmetry of lines 1 and 2 and no sway; the one-seed route (the record's mean-up-crossing
    peaks, Weibull, to 3 hours) refuses a 300 s record whose tension is dominated by the slow surge
    (3 mean up-crossings, fewer than the 20 peaks it needs) and says so, rather than guess."""
    import h5py

    system_path = _system_file(tmp_path)
    text = system_path.read_text().replace("seeds = 2", "seeds = 1").replace(
        'conditions = ["intact", { name = "damaged_1", remove_lines = [1] }]', 'conditions = ["intact"]').replace(
        'analyses = ["quasi_static"]', 'analyses = ["coupled"]').replace("duration_s = 30.0", "duration_s = 300.0")
    system_path.write_text(text)
    summary = run_design_set(system_path, tmp_path / "out", workers=1, store="none", log=lambda line: None)
    assert summary.completed and len(summary.ran) == 1
    (run,) = summary.runs
    with h5py.File(run_file(tmp_path / "out", run), "r") as f:
        assert "time_s" not in f and f["design"].attrs["complete"]
    extremes = {r["quantity"]: r for r in _read_csv(tmp_path / "out" / "extremes.csv")}
    line1, line2 = extremes["line1_fairlead_tension"], extremes["line2_fairlead_tension"]
    assert float(line1["max_of_maxima"]) == pytest.approx(float(line2["max_of_maxima"]), rel=1e-6)
    assert abs(float(extremes["sway"]["max_of_maxima"])) < 1e-6
    if line1["estimator"] == "none":
        assert "min_peaks = 20" in line1["note"] and line1["mpm"] == "nan"
    else:
        assert line1["estimator"].startswith("mean-upcrossing-peaks")
        assert float(line1["mpm"]) >= float(line1["max_of_maxima"])  # 3 hours hold more than 300 s


@pytest.mark.slow
def test_sigterm_stops_the_set_says_where_and_keeps_the_complete_runs(tmp_path):
    """``kill PID`` of ``moorcosim design`` part-way: exit 143, a message naming SIGTERM and the output
    folder, the complete runs on disk, no process left (opt-in: about a minute)."""
    import subprocess
    import sys

    system_path, out = _system_file(tmp_path), tmp_path / "out"
    run = subprocess.Popen([sys.executable, "-m", "moorcosim.orchestrator.cli", "design", str(system_path), "--out",
                            str(out), "--workers", "1", "--only", "extremes"], start_new_session=True,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    try:
        for line in run.stdout:       # the first run done: then stop it
            lines.append(line)
            if line.startswith("[1/"):
                run.send_signal(signal.SIGTERM)
                break
        rest, _ = run.communicate(timeout=120)
    finally:
        if run.poll() is None:
            os.killpg(run.pid, signal.SIGKILL)
    text = "".join(lines) + rest
    assert run.returncode == 143, text
    assert "stopped by SIGTERM" in text and str(out) in text, text
    assert list((out / "runs").glob("*.h5")), text
    deadline, left = time.monotonic() + 20.0, ["?"]
    while left and time.monotonic() < deadline:   # a worker may still be on its way out
        left = subprocess.run(["pgrep", "-a", "-s", str(run.pid)], capture_output=True, text=True).stdout.splitlines()
        time.sleep(0.5)
    assert not left, f"processes left in the session: {left}"


def test_a_change_of_the_physics_changes_every_runs_configuration_hash(monkeypatch):
    """A set resumed after the FMUs' sources changed runs again (its complete runs were made by other
    physics): the configuration hash holds the sources' version."""
    from moorcosim.fmus.common import kernel_cache
    from moorcosim.orchestrator.design.load_cases import design_runs, design_set
    from moorcosim.orchestrator.system.file import load_system

    run = design_runs(design_set(load_system(EXAMPLE)))[0]
    text = EXAMPLE.read_text()
    before = config_hash(text, run)
    monkeypatch.setattr(kernel_cache, "version", lambda: "0123456789abcdef")
    assert config_hash(text, run) != before
