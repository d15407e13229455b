"""`--set KEY.PATH=VALUE` overrides (afnav.scenario.load_scenario(..., overrides)): they change exactly
the value named, tables are created when missing, and every mistake names the key path or text."""

import json

import pytest

from afnav import scenario as S
from afnav.cli import main


def test_override_sets_the_value_and_leaves_the_file_alone():
    sc = S.load_scenario("office", ["run.timeout_s=12.5", "controller.memory.horizon_s=0", "controller.oa.threshold=0.07"])
    assert sc.loop_params().timeout_s == 12.5
    assert sc.data["controller"]["memory"] == {"horizon_s": 0}
    assert sc.data["controller"]["oa"] == {"threshold": 0.07}
    assert "with --set" in sc.source
    assert S.load_scenario("office").loop_params().timeout_s == 400.0
    again = S.load_scenario(sc, ["sensors.layout=\"4\""])
    assert again.layout_name == "4" and again.loop_params().timeout_s == 12.5


@pytest.mark.parametrize("text, words", [
    ("run.timeout_s", ["KEY.PATH=VALUE"]),
    ("run..timeout_s=1", ["KEY.PATH=VALUE"]),
    ("run.timeout_s=fast", ["'fast'", "not a TOML value"]),
    ("name.x=1", ["name", "is not a table"]),
])
def test_malformed_override_names_the_text(text, words):
    with pytest.raises(S.ScenarioError) as e:
        S.load_scenario("office", [text])
    for w in words:
        assert w in str(e.value)


def test_unknown_key_from_an_override_is_named():
    with pytest.raises(S.ScenarioError) as e:
        S.run_scenario(S.load_scenario("office", ["controller.memory.horizon=1"]), seed=0, timeout_s=0.1)
    assert "horizon" in str(e.value)


def test_run_command_applies_overrides(tmp_path):
    rc = main(["run", "straight_corridor", "--seed", "1", "--out", str(tmp_path), "--fast",
               "--set", "run.timeout_s=2.0"])
    assert rc == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["duration_s"] <= 2.0 + 1e-9
    assert summary["outcome"] == "timeout"
