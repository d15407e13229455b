"""The Python examples (examples/*/*.py) run as a user runs them, with what they print checked
against physics and geometry: the blind range, spreading loss, points on the map's surfaces, a
figure of the asked-for panels, and a clear error for a run with nothing to show."""

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run_example(name: str, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    env = dict(os.environ, MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([sys.executable, str(EXAMPLES / name / f"{name}.py"), *args], capture_output=True, text=True,
                       env=env, timeout=300)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def test_agent_visibility_is_blind_inside_half_a_metre_and_fades_with_range():
    out = run_example("agent_visibility").stdout
    rows = {}
    for line in out.splitlines()[1:]:
        gap, agv, person = (part.strip() for part in line.split("|"))
        rows[float(gap)] = ([float(v) for v in agv.split("/")], float(person))
    assert sorted(rows) == [0.4, 0.7, 1.0, 1.4]
    # A 0.25 m person 0.4 m away is wholly inside the sonar's 0.5 m blind range: no energy at all.
    assert rows[0.4][1] == 0.0
    # Beyond it, spreading loss: the person and the AGV's face seen head-on fade with the gap.
    person = [rows[g][1] for g in (0.7, 1.0, 1.4)]
    head_on = [rows[g][0][0] for g in (0.7, 1.0, 1.4)]
    assert person[0] > person[1] > person[2] > 0.0
    assert head_on[0] > head_on[1] > head_on[2] > 0.0
    # The flat face returns more than the smaller, weaker cylinder at every gap it is seen head-on.
    assert all(a > p for a, p in zip(head_on, person))


def test_memory_phantoms_finds_most_points_on_the_maps_surfaces():
    out = run_example("memory_phantoms", "--fast", "--from", "5", "--to", "20").stdout
    n, off = map(int, re.search(r": (\d+) points, (\d+) more than 0.1 m off the map", out).groups())
    hist = np.array(re.search(r"distance to the map: ([\d ]+)", out).group(1).split(), dtype=int)
    assert len(hist) == 12 and hist.sum() == n and hist[1:].sum() == off
    # Echoes come from surfaces: most remembered points lie within 0.1 m of a wall, circle or agent.
    assert n > 1000 and off < 0.5 * n


def test_contact_diagnosis_draws_one_panel_per_time_asked(tmp_path):
    png = tmp_path / "contact.png"
    out = run_example("contact_diagnosis", "--fast", "--layout", "3", "--seed", "9", "--before", "1.5", "0",
                      "--out", str(png)).stdout
    t_contact = float(re.search(r"contact with .+ at ([\d.]+) s", out).group(1))
    assert 0.0 < t_contact < 400.0
    assert re.search(r"(held in memory|lost|never)", out), out
    import matplotlib.image as mpimg

    img = mpimg.imread(png)
    height, width = img.shape[:2]
    assert width > 1.6 * height  # two panels side by side (4.2 x 4.9 in each)
    assert np.ptp(img[..., :3]) > 0.5  # drawn, not blank


def test_contact_diagnosis_says_so_when_a_run_touches_no_agent(tmp_path):
    p = run_example("contact_diagnosis", "--fast", "--layout", "1", "--seed", "1", "--out", str(tmp_path / "x.png"),
                    check=False)
    assert p.returncode != 0
    assert "layout 1 seed 1: no contact with an agent" in p.stderr
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("name", sorted(d.name for d in EXAMPLES.iterdir() if (d / f"{d.name}.py").exists()))
def test_every_python_example_is_tested_here(name):
    assert f'"{name}"' in Path(__file__).read_text(), f"examples/{name} has no test in {Path(__file__).name}"


def test_replay_demo_recording_replays_into_corridor_following(tmp_path):
    """replay_demo: a robot 0.3 m right of the middle of a 2 m corridor, in the CHIRP layout. Replayed,
    the corridor law omega = lambda (d_l - d_r) = 1 x (1.3 - 0.7) = 0.6 rad/s turns it back to the middle."""
    h5 = tmp_path / "demo.h5"
    out = run_example("replay_demo", "--out", str(h5), "--frames", "3").stdout
    assert "3 captures of 32 channels" in out
    from afnav import recordings
    from afnav.recordings.replay import replay

    with recordings.open(h5) as rec:
        assert len(rec) == 3 and rec.odometry is not None
        np.testing.assert_allclose(np.diff(rec.odometry.x_m), 0.05)  # 0.25 m/s x 0.2 s
    rep = replay(h5)
    assert list(rep.series["layer"]) == ["AFF_corridor"] * 3
    np.testing.assert_allclose(rep.series["omega_cmd_rad_s"], 0.6, atol=0.08)


def test_experiment_query_counts_every_tick_of_every_run(tmp_path):
    """experiment_query: one DuckDB query over a small experiment's series, against the files' own row
    counts; the guidance-only baseline has no layers, so its command is its input at every tick."""
    import csv

    pytest.importorskip("duckdb")
    import pyarrow.parquet as pq

    from afnav.cli import main

    exp = tmp_path / "exp"
    assert main(["experiment", "paper", "--out", str(exp), "--scenario", "straight_corridor", "--layouts", "1,2",
                 "--runs", "2", "--fast", "--workers", "2", "--no-figures", "--set", "run.timeout_s=8"]) == 0
    lines = run_example("experiment_query", str(exp)).stdout.strip().splitlines()
    cols = [c.strip() for c in lines[0].split("|")]
    rows = {(r[0], r[1]): dict(zip(cols, r)) for r in ([c.strip() for c in ln.split("|")] for ln in lines[1:])}
    assert set(rows) == {("paper", "1"), ("paper", "2"), ("single-sensor", "single-forward"), ("guidance-only", "none")}
    for (variant, layout), r in rows.items():
        files = sorted((exp / "runs" / variant / f"layout-{layout}").glob("*.parquet"))
        assert int(r["runs"]) == len(files) == 2
        assert int(r["ticks"]) == sum(pq.read_metadata(f).num_rows for f in files)
        shares = sum(float(r[k]) for k in ("share_CA", "share_OA", "share_RCF", "share_AFF"))
        assert 0.0 <= shares <= 1.0 + 1e-9
    g = rows[("guidance-only", "none")]
    assert float(g["mean_turn_change_rad_s"]) == 0.0 and float(g["share_OA"]) == 0.0
    with open(exp / "runs.csv") as fh:
        reached = sum(row["outcome"] == "reached" for row in csv.DictReader(fh) if row["variant"] == "paper")
    assert int(rows[("paper", "1")]["runs_reached"]) + int(rows[("paper", "2")]["runs_reached"]) == reached
