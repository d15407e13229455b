"""The scenario suite: fixed, disjoint splits; a 2-floor suite gives the same records on a local
Dask cluster as on local processes; the command writes every output with contacts by kind."""

import csv
import json

import pytest

from afnav.cli import main
from afnav.experiment import run_plan
from afnav.experiment.execute import contacts_by_kind, scenario_of
from afnav.experiment.plan import RunSpec
from afnav.experiment.suite import (DEFAULT_FLOORS, SPLIT_FIRST_SEED, SPLIT_SEEDS_PER_SPLIT, build_floors,
                                    make_suite_plan, suite_floors)
from afnav.experiment.suite_report import SUITE_COLUMNS


def test_splits_are_fixed_and_disjoint():
    train, test = suite_floors(("train",), 50), suite_floors(("test",), 50)
    assert [f.seed for f in train] == list(range(1000, 1050)) and [f.seed for f in test] == list(range(2000, 2050))
    assert not {f.seed for f in suite_floors(("train",), SPLIT_SEEDS_PER_SPLIT)} & \
        {f.seed for f in suite_floors(("test",), SPLIT_SEEDS_PER_SPLIT)}
    assert [f.level for f in train[:4]] == ["easy", "medium", "hard", "easy"]
    assert len(suite_floors()) == 2 * DEFAULT_FLOORS and set(SPLIT_FIRST_SEED) == {"train", "test"}
    with pytest.raises(ValueError, match="split = 'validation'"):
        suite_floors(("validation",))
    with pytest.raises(ValueError, match="floors = 0"):
        suite_floors(("train",), 0)


def test_plan_covers_every_floor_layout_and_seed():
    floors = suite_floors(("test",), 3)
    plan = make_suite_plan(floors, ["1", "4"], runs_per_floor=2)
    assert len(plan) == 3 * 2 * 2 and len({s.key for s in plan}) == len(plan)
    assert {(s.floor, s.layout, s.seed) for s in plan} == {(f.name, lay, k) for f in floors for lay in "14"
                                                          for k in (1, 2)}
    assert plan[0].key == "paper/test-2000-easy/layout-1/seed-0001"
    with pytest.raises(ValueError, match="floor 'nowhere'"):
        scenario_of(RunSpec("paper", "1", 1, True, "nowhere"), {})


def test_contacts_are_counted_by_kind():
    ev = [{"kind": "wall"}, {"kind": "agent"}, {"kind": "circle"}, {"kind": "wall"}]
    assert contacts_by_kind(ev) == {"contacts_wall": 2, "contacts_round": 1, "contacts_agent": 1}


@pytest.fixture(scope="module")
def two_floors(tmp_path_factory):
    floors = suite_floors(("train",), 2)
    out = tmp_path_factory.mktemp("floors")
    return floors, build_floors(floors, out, ["run.timeout_s=12"])


def test_a_two_floor_suite_agrees_on_processes_and_a_dask_cluster(tmp_path, two_floors):
    distributed = pytest.importorskip("distributed")
    floors, scenarios = two_floors
    plan = make_suite_plan(floors, ["1", "9"], fast=True)
    local = run_plan(plan, scenarios, tmp_path / "local", workers=2, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = run_plan(plan, scenarios, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    assert local == remote
    assert [r["spec"]["floor"] for r in local] == [s.floor for s in plan]


def test_suite_command_writes_every_output(tmp_path, capsys):
    out = tmp_path / "suite"
    rc = main(["experiment", "suite", "--out", str(out), "--floors", "1", "--layouts", "1", "--fast", "--workers", "2",
               "--set", "run.timeout_s=10"])
    assert rc == 0
    for name in ("runs.csv", "runs.parquet", "summary.json", "per_floor.md", "per_layout.md", "failures.md",
                 "floors/train-1000-easy.toml", "floors/test-2000-easy.toml", "figures/floors_train.png",
                 "figures/floors_test.png", "figures/by_difficulty.png"):
        assert (out / name).exists(), name
    rows = list(csv.DictReader((out / "runs.csv").read_text().splitlines()))
    assert list(rows[0]) == SUITE_COLUMNS and {r["split"] for r in rows} == {"train", "test"}
    assert all(float(r["time_s"]) <= 10.0 for r in rows)
    s = json.loads((out / "summary.json").read_text())
    assert s["runs"] == 2 and set(s["splits"]) == {"train", "test"} and set(s["per_level"]) == {"easy"}
    for split in s["splits"].values():
        assert split["runs"] == 1 and split["per_level"]["easy"]["runs"] == 1
        assert split["per_floor"][0]["level"] == "easy" and "narrowest_passage_m" in split["per_floor"][0]
    text = capsys.readouterr().out
    assert "train: " in text and "test: " in text
    # Resumed, it runs nothing and reports the same.
    assert main(["experiment", "suite", "--out", str(out), "--floors", "1", "--layouts", "1", "--fast",
                 "--set", "run.timeout_s=10", "--no-figures"]) == 0
    assert list(csv.DictReader((out / "runs.csv").read_text().splitlines())) == rows
    capsys.readouterr()
    assert main(["experiment", "suite", "--out", str(out), "--seeds", "1,2"]) == 2
    assert "--scenario, --seeds" in capsys.readouterr().err


def test_an_imported_map_joins_a_suite(tmp_path, capsys):
    from pathlib import Path

    lab = tmp_path / "lab.toml"
    example = Path(__file__).parents[2] / "examples" / "ros_map" / "lab_floor.yaml"
    assert main(["scenario", "import-map", str(example), "--out", str(lab)]) == 0
    out = tmp_path / "suite"
    assert main(["experiment", "suite", "--out", str(out), "--split", "added", "--add", str(lab), "--layouts", "9",
                 "--fast", "--set", "run.timeout_s=8", "--no-figures"]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert list(s["splits"]) == ["added"] and s["runs"] == 1
    assert s["splits"]["added"]["per_floor"][0]["floor"] == "added-lab"
    assert (out / "runs" / "paper" / "added-lab" / "layout-9" / "seed-0001.json").exists()
    assert main(["experiment", "suite", "--out", str(out), "--split", "added"]) == 2
    assert "--split added needs --add" in capsys.readouterr().err
