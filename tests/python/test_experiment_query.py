"""An experiment's tables as parquet (runs.parquet beside runs.csv), and the docs' DuckDB example
that queries every run's per-tick series at once (examples/experiment_query)."""

import csv
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("duckdb")
import pyarrow.parquet as pq  # noqa: E402

from afnav.cli import main  # noqa: E402

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "experiment_query" / "experiment_query.py"


@pytest.fixture(scope="module")
def experiment(tmp_path_factory):
    out = tmp_path_factory.mktemp("exp")
    assert main(["experiment", "paper", "--out", str(out), "--scenario", "straight_corridor", "--layouts", "1,2",
                 "--runs", "2", "--fast", "--workers", "2", "--no-figures", "--set", "run.timeout_s=8"]) == 0
    return out


def test_runs_parquet_is_runs_csv_typed(experiment):
    with open(experiment / "runs.csv") as fh:
        rows = list(csv.DictReader(fh))
    table = pq.read_table(experiment / "runs.parquet").to_pylist()
    assert len(table) == len(rows) == 8  # 2 layouts x 2 seeds + 2 single-sensor + 2 guidance-only
    for r_csv, r_pq in zip(rows, table):
        assert list(r_pq) == list(r_csv)
        assert str(r_pq["layout"]) == r_csv["layout"] and r_pq["outcome"] == r_csv["outcome"]
        assert isinstance(r_pq["seed"], int) and r_pq["seed"] == int(r_csv["seed"])
        assert r_pq["min_clearance_m"] == pytest.approx(float(r_csv["min_clearance_m"]))


def test_duckdb_example_counts_every_tick_of_every_run(experiment):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(EXAMPLE), str(experiment)], capture_output=True, text=True, env=env,
                       timeout=300, check=True)
    lines = p.stdout.strip().splitlines()
    cols = [c.strip() for c in lines[0].split("|")]
    rows = {(r[0], r[1]): dict(zip(cols, r)) for r in ([c.strip() for c in ln.split("|")] for ln in lines[1:])}
    assert set(rows) == {("paper", "1"), ("paper", "2"), ("single-sensor", "single-forward"), ("guidance-only", "none")}
    for (variant, layout), r in rows.items():
        files = sorted((experiment / "runs" / variant / f"layout-{layout}").glob("*.parquet"))
        assert int(r["runs"]) == len(files) == 2
        assert int(r["ticks"]) == sum(pq.read_metadata(f).num_rows for f in files)
        shares = sum(float(r[k]) for k in ("share_CA", "share_OA", "share_RCF", "share_AFF"))
        assert 0.0 <= shares <= 1.0 + 1e-9
    # the guidance alone has no layers: its command is its input, tick by tick
    g = rows[("guidance-only", "none")]
    assert float(g["mean_turn_change_rad_s"]) == 0.0 and float(g["share_OA"]) == 0.0
    with open(experiment / "runs.csv") as fh:
        reached = sum(row["outcome"] == "reached" for row in csv.DictReader(fh) if row["variant"] == "paper")
    assert int(rows[("paper", "1")]["runs_reached"]) + int(rows[("paper", "2")]["runs_reached"]) == reached
