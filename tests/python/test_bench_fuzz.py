"""afnav bench fuzz, short: the controller's tick on random layouts and hostile frames, process()
on hostile recordings and the scenario reader on random and mutated files; no NaN or out-of-limit
command, no crash, no exception but ScenarioError. And what it found."""

import re

import pytest

from afnav import scenario as S
from afnav.bench import fuzz
from afnav.cli import main


@pytest.mark.slow
def test_a_short_fuzz_run_is_clean(capsys):
    rc = main(["bench", "fuzz", "--ticks", "30000", "--chunk-ticks", "15000", "--recordings", "8",
               "--scenarios", "400", "--seed", "11"])
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "controller: 30000 ticks" in out
    assert "NaN or out-of-limit commands: 0" in out
    assert "0 other exceptions" in out and "crashes: 0" in out
    invalid = int(out.split(" frames of which ")[1].split(" invalid")[0])
    assert invalid > 1000  # hostile frames did reach the controller and were refused


def test_the_reader_part_counts_exceptions_other_than_scenario_error(monkeypatch):
    def broken(path):
        raise TypeError("a reader bug")

    monkeypatch.setattr(S, "load_scenario", broken)
    r = fuzz._scenario_part(1, 5)
    assert r["unexpected"] == 5 and "TypeError: a reader bug" in r["first_bad"][0]


def test_found_by_the_fuzzer_a_top_level_key_that_is_not_a_table():
    data = S.load_scenario("straight_corridor").data
    for key, value in (("run", []), ("run", 13.8), ("sonar", -5.2), ("guidance", [1])):
        bad = dict(data, **{key: value})
        with pytest.raises(S.ScenarioError, match="^" + re.escape(f"x.toml: {key} = {value!r}: must be a table")):
            S.parse_scenario(bad, "x.toml")
