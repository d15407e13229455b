"""The run's per-tick series are listed once (cpp/include/afnav/sim/loop/run_series.hpp): the
binding's RUN_SERIES / AGENT_SERIES are that list (read from the header's text), a run has one
value per tick of each, and the exports (RunResult.series(), afnav run's series.parquet, the
experiment's per-run parquet) have exactly those columns."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from afnav.cli import main
from afnav.experiment.execute import run_one
from afnav.experiment.plan import PAPER, RunSpec
from afnav.scenario import AGENT_SERIES, RUN_SERIES, load_scenario, run_scenario

HEADER = Path(__file__).resolve().parents[2] / "cpp" / "include" / "afnav" / "sim" / "loop" / "run_series.hpp"
DTYPES = {"double": np.float64, "int": np.int32}


def listed(macro: str) -> list[tuple[str, str]]:
    """(type, name) of every X(...) entry of ``macro`` in run_series.hpp, in order."""
    text = HEADER.read_text()
    body = re.search(rf"#define {macro}\(X\)(.*?)(?:\n\n|\Z)", text, re.S).group(1)
    return re.findall(r"X\((\w+), (\w+), \"", body)


def agent_columns(n_agents: int) -> list[str]:
    return [name.replace("agent_", f"agent_{i}_", 1) for name in AGENT_SERIES for i in range(n_agents)]


@pytest.fixture(scope="module")
def run():
    return run_scenario("people_corridor", seed=2, layout="2", fast=True, timeout_s=3)


def test_the_bindings_lists_are_the_headers():
    assert list(RUN_SERIES) == [n for _, n in listed("AFNAV_RUN_SERIES")]
    assert list(AGENT_SERIES) == [n for _, n in listed("AFNAV_AGENT_SERIES")]
    assert len(RUN_SERIES) >= 18 and all(n.startswith("agent_") for n in AGENT_SERIES)


def test_a_run_has_one_value_per_tick_of_every_series(run):
    ticks = len(run.raw["t_s"])
    assert ticks == 30
    for kind, name in listed("AFNAV_RUN_SERIES"):
        a = np.asarray(run.raw[name])
        assert a.shape == (ticks,) and a.dtype == DTYPES[kind], name
    for kind, name in listed("AFNAV_AGENT_SERIES"):
        a = np.asarray(run.raw[name])
        assert a.shape == (ticks, 2) and a.dtype == DTYPES[kind], name  # two people
    assert np.allclose(np.diff(run.raw["t_s"]), 0.1)


def test_series_is_the_list_and_the_layer_name(run):
    s = run.series()
    assert list(s) == [*RUN_SERIES, "layer"]
    assert all(len(v) == 30 for v in s.values())
    assert list(run.agent_series()) == list(AGENT_SERIES)


def test_afnav_runs_parquet_has_the_listed_columns(tmp_path):
    assert main(["run", "people_corridor", "--seed", "2", "--fast", "--layout", "2", "--timeout", "3",
                 "--out", str(tmp_path)]) == 0
    table = pq.read_table(tmp_path / "series.parquet")
    assert table.column_names == [*RUN_SERIES, "layer", *agent_columns(2)]
    assert table.num_rows == 30


def test_the_experiments_parquet_has_the_listed_columns(tmp_path):
    sc = load_scenario("people_corridor", ["run.timeout_s=3"])
    spec = RunSpec(PAPER, "2", 2, fast=True)
    record = run_one(spec, sc, str(tmp_path))
    table = pq.read_table(tmp_path / record["series"])
    assert table.column_names == [*RUN_SERIES, "layer", *agent_columns(2)]
    assert table.num_rows == 30
