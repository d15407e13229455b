"""An experiment's per-run table as parquet too (runs.parquet beside runs.csv)."""

import csv

import pyarrow.parquet as pq
import pytest

from afnav.cli import main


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

