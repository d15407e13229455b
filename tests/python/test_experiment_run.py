"""The experiment runner end to end on a short scenario: resumable, local processes and a local Dask
cluster give the same results for the same seeds, and every output file is written."""

import json

import numpy as np
import pytest

from afnav.cli import main
from afnav.experiment import make_plan, run_plan
from afnav.experiment.plan import GUIDANCE_ONLY, RunSpec
from afnav.scenario import load_scenario, parse_scenario


@pytest.fixture(scope="module")
def short_corridor():
    data = load_scenario("straight_corridor").data
    data["run"]["timeout_s"] = 25.0
    return parse_scenario(data, "short straight corridor")


def _plan():
    return [RunSpec(GUIDANCE_ONLY, "none", s) for s in (1, 2, 3)]


def test_resumable_runs_are_not_run_again(tmp_path, short_corridor):
    plan = _plan()
    first = run_plan(plan, short_corridor, tmp_path, workers=1, progress=False)
    stamps = {s.key: s.paths(tmp_path)[1].stat().st_mtime_ns for s in plan}
    # A second call finds every record and runs nothing: the files stay as they were.
    again = run_plan(plan, short_corridor, tmp_path, workers=1, progress=False)
    assert again == first
    assert stamps == {s.key: s.paths(tmp_path)[1].stat().st_mtime_ns for s in plan}
    # Removing one record reruns exactly that run, bit-identically.
    plan[1].paths(tmp_path)[1].unlink()
    third = run_plan(plan, short_corridor, tmp_path, workers=1, progress=False)
    assert third == first


def test_local_processes_and_dask_cluster_agree(tmp_path, short_corridor):
    distributed = pytest.importorskip("distributed")
    plan = _plan()
    local = run_plan(plan, short_corridor, tmp_path / "local", workers=2, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = run_plan(plan, short_corridor, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    strip = lambda rs: [{k: v for k, v in r.items() if k != "series"} for r in rs]
    assert strip(local) == strip(remote)
    import pyarrow.parquet as pq

    for s in plan:
        a = pq.read_table(s.paths(tmp_path / "local")[0]).to_pydict()
        b = pq.read_table(s.paths(tmp_path / "dask")[0]).to_pydict()
        assert a == b


def test_experiment_command_writes_every_output(tmp_path, capsys):
    out = tmp_path / "exp"
    rc = main(["experiment", "paper", "--out", str(out), "--scenario", "straight_corridor", "--layouts", "1",
               "--runs", "2", "--fast", "--workers", "2"])
    assert rc == 0
    assert "the paper's bar (no collision, no deadlock, every waypoint reached):" in capsys.readouterr().out
    summary = json.loads((out / "summary.json").read_text())
    for key in ("runs", "runs_with_collision", "collisions", "deadlocks", "waypoints_reached_fraction",
                "min_clearance_m", "per_layout"):
        assert key in summary
    assert summary["runs"] == 2 and [p["layout"] for p in summary["per_layout"]] == ["1"]
    assert set(summary["baselines"]) == {"single-sensor", "guidance-only"}
    rows = (out / "runs.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 + 2 + 2
    assert "| layout |" in (out / "per_layout.md").read_text()
    for name in ("heatmap.png", "failures.png", "trajectories_layout-1.png", "trajectories_single-sensor.png",
                 "metrics.png"):
        assert (out / "figures" / name).stat().st_size > 10_000
    assert np.isfinite(summary["min_clearance_m"])
    # A report-only invocation keeps the timing of the one that ran the runs.
    assert summary["runs_run_by_it"] == 6 and summary["wall_clock_s_last_running_invocation"] > 0
    assert main(["experiment", "paper", "--out", str(out), "--scenario", "straight_corridor", "--layouts", "1",
                 "--runs", "2", "--fast", "--report-only", "--no-figures"]) == 0
    again = json.loads((out / "summary.json").read_text())
    assert again["runs_run_by_it"] == 6
    assert again["wall_clock_s_last_running_invocation"] == summary["wall_clock_s_last_running_invocation"]
