"""The figure commands write readable PNGs with the panels they promise."""

import matplotlib.image as mpimg
import numpy as np
import pytest

from afnav.cli import main


@pytest.mark.parametrize("kind", ["flowlines", "masks"])
@pytest.mark.parametrize("layout", ["2", "9"])
def test_plot_command_writes_png(tmp_path, kind, layout):
    assert main(["plot", kind, "--layout", layout, "--out", str(tmp_path)]) == 0
    png = tmp_path / f"{kind}_layout{layout}.png"
    img = mpimg.imread(png)
    assert img.shape[0] > 500 and img.shape[1] > 800
    # Not a blank canvas: a good share of the pixels carry ink.
    assert np.mean(img[..., :3].mean(axis=2) < 0.9) > 0.02


def test_plot_unknown_layout_is_a_clear_error(tmp_path, capsys):
    assert main(["plot", "flowlines", "--layout", "42", "--out", str(tmp_path)]) == 2
    assert "no layout named '42'" in capsys.readouterr().err


def test_echo_memory_scene_hits_the_post_without_the_memory_and_not_with_it(tmp_path):
    from afnav.plots import memory

    for horizon_s, hits in ((0.0, True), (3.0, False)):
        run = memory.simulate("1", horizon_s, 100)
        p = run["poses"]
        closest = np.hypot(p[:, 0] - memory.POST_M[0], p[:, 1] - memory.POST_M[1]).min()
        assert (closest < 0.2) == hits, (horizon_s, closest)
        if horizon_s > 0:
            # The remembered echoes stay where the post is, in the world frame (to within the blob's
            # near flank, a few centimetres): the prediction moves them as the robot moves.
            held = np.concatenate([e for e in run["echoes"] if len(e)])
            assert len(held) > 0
            assert np.hypot(held[:, 0] - memory.POST_M[0], held[:, 1] - memory.POST_M[1]).max() < 0.08
    assert main(["plot", "memory", "--out", str(tmp_path)]) == 0
    img = mpimg.imread(tmp_path / "echo_memory_layout1.png")
    assert img.shape[1] > 800


def _summary(folder, overrides, runs, collided, deadlocks, timeouts, failing_keys, scenario="office"):
    import json

    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps({
        "scenario": scenario, "overrides": overrides, "sonar": "full chain", "runs": runs,
        "runs_with_collision": collided, "deadlocks": deadlocks, "timeouts": timeouts,
        "failing_runs": [{"key": k} for k in failing_keys]}))


def test_sweep_adds_the_folders_of_one_setting_and_keeps_settings_apart(tmp_path):
    from afnav.plots import sweep

    _summary(tmp_path / "a", [], 150, 7, 0, 2, ["paper/layout-1/seed-0004", "paper/layout-3/seed-0001",
                                                  "single-sensor/layout-1/seed-0002"])  # a baseline: not counted
    _summary(tmp_path / "b", [], 150, 7, 4, 2, ["paper/layout-7/seed-0029"])
    _summary(tmp_path / "c", ["sonar.blind_range_m=0.25"], 150, 0, 10, 1, ["paper/layout-8/seed-0002"] * 10)
    groups = sweep.read_groups([tmp_path / "a", tmp_path / "c", tmp_path / "b"])
    assert [g["label"] for g in groups] == ["defaults\n(full chain)", "sonar.blind_range_m=0.25\n(full chain)"]
    assert [(g["runs"], g["runs_with_collision"], g["deadlocks"], g["timeouts"], g["failing"]) for g in groups] == [
        (300, 14, 4, 4, 3), (150, 0, 10, 1, 10)]
    out = tmp_path / "fig"
    assert main(["plot", "sweep", str(tmp_path / "a"), str(tmp_path / "b"), str(tmp_path / "c"), "--out", str(out)]) == 0
    table = (out / "sweep.md").read_text().splitlines()
    assert table[2].startswith("| defaults (full chain) | 300 | 14 | 4 | 4 | 3 |")
    assert table[3].startswith("| sonar.blind_range_m=0.25 (full chain) | 150 | 0 | 10 | 1 | 10 |")
    img = mpimg.imread(out / "sweep.png")
    assert img.shape[1] > 600 and np.mean(img[..., :3].mean(axis=2) < 0.9) > 0.02


def test_sweep_keeps_experiments_of_different_scenarios_apart(tmp_path):
    from afnav.plots import sweep

    _summary(tmp_path / "a", [], 150, 7, 0, 2, ["paper/layout-1/seed-0004"])
    _summary(tmp_path / "b", [], 30, 1, 1, 0, ["paper/layout-2/seed-0001"], scenario="t_junction")
    groups = sweep.read_groups([tmp_path / "a", tmp_path / "b"])
    assert [g["label"] for g in groups] == ["office\ndefaults\n(full chain)", "t_junction\ndefaults\n(full chain)"]
    assert [(g["runs"], g["runs_with_collision"]) for g in groups] == [(150, 7), (30, 1)]


def test_sweep_names_a_folder_that_is_not_an_experiment(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert main(["plot", "sweep", str(tmp_path / "empty"), "--out", str(tmp_path / "fig")]) == 2
    assert "empty: no summary.json" in capsys.readouterr().err
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "summary.json").write_text('{"runs": 3}')
    assert main(["plot", "sweep", str(tmp_path / "bad"), "--out", str(tmp_path / "fig")]) == 2
    assert "missing runs_with_collision, deadlocks, timeouts, failing_runs" in capsys.readouterr().err


def test_sweep_tick_labels_break_long_keys_after_a_dot():
    from afnav.plots.sweep import _tick_label

    label = "controller.memory.guard_record_threshold=0.02\n(full chain)"
    lines = _tick_label(label).split("\n")
    assert lines == ["controller.memory.", "guard_record_threshold=0.02", "(full chain)"]
    assert "".join(lines[:2]) == "controller.memory.guard_record_threshold=0.02"  # nothing lost
    assert _tick_label("defaults\n(fast path)") == "defaults\n(fast path)"  # short lines unchanged


def test_failures_map_joins_the_folders_of_one_scenario(tmp_path, capsys):
    import json

    from afnav.plots import failures

    def folder(name, runs, scenario="office"):
        d = tmp_path / name
        (d / "runs" / "paper" / "layout-1").mkdir(parents=True)
        (d / "summary.json").write_text(json.dumps({"scenario": scenario, "overrides": []}))
        for seed, contacts in runs:
            rec = {"key": f"paper/layout-1/seed-{seed:04d}", "spec": {"variant": "paper", "layout": "1", "seed": seed},
                   "collisions": len(contacts), "deadlock": False, "waypoints_reached": 6, "waypoints_total": 6,
                   "collision_events": [{"x_m": x, "y_m": y, "what": "person 2 (corridor B)"} for x, y in contacts],
                   "deadlock_details": [], "missed_leg": None}
            (d / "runs" / "paper" / "layout-1" / f"seed-{seed:04d}.json").write_text(json.dumps(rec))
        return d

    a = folder("a", [(1, [(6.6, 4.0)]), (2, [])])
    b = folder("b", [(2, []), (16, [(6.7, 4.2), (6.8, 4.3)])])  # seed 2 again: counted once
    records, name, overrides = failures.read_records([a, b])
    assert name == "office" and overrides == []
    assert sorted(r["key"] for r in records) == ["paper/layout-1/seed-0001", "paper/layout-1/seed-0002",
                                                 "paper/layout-1/seed-0016"]
    out = tmp_path / "fig" / "failures.png"
    assert main(["plot", "failures", str(a), str(b), "--out", str(out)]) == 0
    assert out.stat().st_size > 10_000
    c = folder("c", [(3, [])], scenario="t_junction")
    assert main(["plot", "failures", str(a), str(c), "--out", str(out)]) == 2
    assert "one map per scenario" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["plot", "failures", str(tmp_path / "empty"), "--out", str(out)]) == 2
    assert "empty: no summary.json" in capsys.readouterr().err
