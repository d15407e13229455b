"""Sensor faults from the scenario ([[faults]], docs/world.md "Sensor faults"): the reader's errors
name file, key and value; --set takes an array of tables; in the closed loop a fault changes
nothing before it begins, a dead and a NaN sensor are the same to the controller (missing), and
with the only sensor gone the robot stops."""

import numpy as np
import pytest

import afnav
from afnav import scenario as S

GOOD = """
waypoints = [[9.0, 0.0]]
[world]
corridors = [{ start = [0.0, 0.0], end = [12.0, 0.0], width_m = 2.0, closed_start = true }]
[start]
x_m = [0.8, 1.0]
y_m = [-0.1, 0.1]
heading_deg = [-5, 5]
[run]
timeout_s = 6.0
sonar = "fast"
[sensors]
layout = "1"
"""


def write(tmp_path, text, name="f.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_faults_are_read_and_checked(tmp_path):
    sc = S.load_scenario(write(tmp_path, GOOD + """
[[faults]]
sensor = 0
kind = "noise"
factor = 3.0
from_s = 1.0
to_s = 2.0
[[faults]]
sensor = 0
kind = "delay"
delay_ticks = 4
from_s = 2.0
"""))
    a, b = sc.faults()
    assert (a.sensor, a.kind, a.from_s, a.to_s, a.factor) == (0, "noise", 1.0, 2.0, 3.0)
    assert (b.kind, b.delay_ticks, b.from_s, b.to_s) == ("delay", 4, 2.0, float("inf"))
    assert not b.active(1.99) and b.active(2.0) and b.active(1e9)
    cases = [
        ('kind = "x"\nsensor = 0', "faults[0].kind = 'x': must be one of 'dead', 'nan', 'stale', 'noise', 'delay'"),
        ('kind = "dead"\nsensor = 1', "faults[0].sensor = 1: must be < the number of sensors (1)"),
        ('kind = "dead"\nsensor = -1', "faults[0].sensor = -1: must be >= 0"),
        ('kind = "dead"', "faults[0].sensor: missing"),
        ('sensor = 0', "faults[0].kind: missing"),
        ('kind = "dead"\nsensor = 0\nfactor = 2.0', "faults[0].factor = 2.0: is only for kind = 'noise'"),
        ('kind = "noise"\nsensor = 0', "faults[0].factor: missing"),
        ('kind = "delay"\nsensor = 0', "faults[0].delay_ticks: missing"),
        ('kind = "delay"\nsensor = 0\ndelay_ticks = 0', "faults[0].delay_ticks = 0: must be >= 1"),
        ('kind = "delay"\nsensor = 0\ndelay_ticks = 1000', "faults[0].delay_ticks = 1000: must be <= 100"),
        ('kind = "dead"\nsensor = 0\nfrom_s = 5.0\nto_s = 5.0', "faults[0].to_s = 5.0: must be > from_s (5)"),
        ('kind = "dead"\nsensor = 0\nfrom_s = -1', "faults[0].from_s = -1: must be >= 0"),
        ('kind = "dead"\nsensor = 0\nwhen = 3', "faults[0].when = 3: unknown key"),
    ]
    for body, message in cases:
        path = write(tmp_path, GOOD + "[[faults]]\n" + body + "\n")
        with pytest.raises(S.ScenarioError) as e:
            S.load_scenario(path)
        assert str(e.value).startswith(f"{path}: {message}"), str(e.value)
    path = write(tmp_path, GOOD + '[[faults]]\nsensor = 0\nkind = "dead"\nfrom_s = 1.0\n'
                                  '[[faults]]\nsensor = 0\nkind = "nan"\nfrom_s = 3.0\n')
    with pytest.raises(S.ScenarioError, match=r"faults\[1\].from_s = 3.0: overlaps faults\[0\]"):
        S.load_scenario(path)


def test_faults_through_set_and_a_layout_with_fewer_sensors(tmp_path):
    sc = S.load_scenario("straight_corridor", ['faults=[{sensor=2, kind="dead", from_s=60}]'])
    (f,) = sc.faults()
    assert (f.sensor, f.kind, f.from_s) == (2, "dead", 60.0)
    with pytest.raises(S.ScenarioError, match=r"faults\[0\].sensor = 2: must be < the number of sensors \(1\)"):
        S.run_scenario(sc, seed=1, layout="1", fast=True, timeout_s=0.2)
    with pytest.raises(S.ScenarioError, match=r"faults = 3: must be an array"):
        S.load_scenario("straight_corridor", ["faults=3"])
    # The guidance alone has no sensor to fail: the fault is ignored.
    S.run_scenario(sc, seed=1, reactive=False, timeout_s=0.2)


@pytest.mark.slow
def test_a_fault_changes_nothing_before_it_begins_and_dead_equals_nan(tmp_path):
    base = S.load_scenario(write(tmp_path, GOOD))
    runs = {}
    for kind in (None, "dead", "nan"):
        over = [] if kind is None else [f'faults=[{{sensor=0, kind="{kind}", from_s=2.0}}]']
        runs[kind] = S.run_scenario(S.load_scenario(base, over), seed=3)
    clean, dead, nan = runs[None].raw, runs["dead"].raw, runs["nan"].raw
    before = clean["t_s"] < 2.0 - 1e-9
    assert before.sum() == 20
    for k in ("x_m", "y_m", "heading_rad", "v_cmd_m_s", "omega_cmd_rad_s"):
        np.testing.assert_array_equal(dead[k][:20], clean[k][:20])
    assert (clean["sensors_used"] == 1).all() and (dead["sensors_used"][:20] == 1).all()
    # From 2 s on the only sensor is gone: blind, commanded to stand, and it stands.
    assert (dead["sensors_used"][20:] == 0).all()
    assert (dead["layer_id"][20:] == S.LAYER_NAMES.index("blind")).all()
    assert (dead["v_cmd_m_s"][20:] == 0).all() and (dead["omega_cmd_rad_s"][20:] == 0).all()
    assert abs(dead["x_m"][-1] - dead["x_m"][30]) < 1e-3  # stopped within 1 s (0.5 m/s^2 from 0.3 m/s)
    assert clean["x_m"][-1] - clean["x_m"][30] > 0.5  # without the fault it drives on
    # A NaN frame is invalid, so the controller treats it as missing: the very same run.
    for k in ("x_m", "y_m", "heading_rad", "v_cmd_m_s", "layer_id", "sensors_used"):
        np.testing.assert_array_equal(nan[k], dead[k])


def test_the_noise_fault_scales_the_sonars_noise():
    sim = S._simulator(())
    assert sim.noise_scale == 1.0
    one = sim.energyscape(noise_seed=5, mode="fast")  # no reflector: noise only
    try:
        sim.noise_scale = 3.0
        three = sim.energyscape(noise_seed=5, mode="fast")
        sim.noise_scale = 0.0
        zero = sim.energyscape(noise_seed=5, mode="fast")
    finally:
        sim.noise_scale = 1.0
    assert one.max() > 0
    np.testing.assert_allclose(three, 3.0 * one, rtol=1e-5, atol=1e-9)
    assert not zero.any()
    with pytest.raises(ValueError, match="factor = -1"):
        sim.noise_scale = -1.0
