"""run_scenario builds each layered controller's masks once per (sensor mounts, [controller] table)
and process, and hands every run a copy of that never-run prototype. Truth: a run with a
controller built afresh for it; a changed table or layout must give another controller."""

import copy

import numpy as np

from afnav import _core
from afnav import control as C
from afnav import scenario as S


def _fresh_run(sc, seed, layout, timeout_s):
    """The same run as run_scenario(sc, seed, fast=True, layout, timeout_s), with a controller
    built for it (no cache)."""
    sensors = sc.sensors(layout)
    loop = sc.loop_params()
    loop.timeout_s = timeout_s
    sim, _ = S._reactive_parts(sc, sensors)
    ctl = _core.control.LayeredController(layout=list(sensors), grid=_core.PolarGrid(),
                                          params=C.params_from_dict(sc.data.get("controller", {})))
    return S._world.run_closed_loop(sc.world_spec(), sc.robot_params(), sc.start_zone(), sc.waypoints_m,
                                    sc.guidance_params(), sensors, loop, seed, reactive=True, sonar_mode="fast",
                                    mic_csv=S._mic_csv(), sonar=sim, controller=ctl)


def _assert_same(raw_a, raw_b):
    assert raw_a.keys() == raw_b.keys()
    for k in raw_a:
        assert np.array_equal(np.asarray(raw_a[k]), np.asarray(raw_b[k])), k


def test_runs_with_the_cached_controller_equal_runs_with_a_fresh_one():
    sc = S.load_scenario("doors_corridor")
    S._controller_prototype.cache_clear()
    first = S.run_scenario(sc, seed=3, fast=True, layout="2", timeout_s=3.0)
    other = S.run_scenario(sc, seed=4, fast=True, layout="2", timeout_s=3.0)  # steps a copy in between
    again = S.run_scenario(sc, seed=3, fast=True, layout="2", timeout_s=3.0)
    info = S._controller_prototype.cache_info()
    assert (info.misses, info.hits) == (1, 2)  # one build, two copies reused
    assert len(first.raw["t_s"]) == 30 and set(first.layer) - {"input"}  # the reactive layers ran
    assert not np.array_equal(first.raw["x_m"], other.raw["x_m"])
    _assert_same(first.raw, again.raw)
    _assert_same(first.raw, _fresh_run(sc, 3, "2", 3.0))


def test_a_copy_is_independent_of_its_prototype():
    sc = S.load_scenario("doors_corridor")
    _, a = S._reactive_parts(sc, sc.sensors("2"))
    b = copy.copy(a)
    scapes = [np.full((_core.PolarGrid().n_ranges, _core.PolarGrid().n_azimuths), 0.2, np.float32)] * 3
    out_a = a.step(scapes, 0.3, 0.0)
    out_b = b.step(scapes, 0.3, 0.0)
    assert (out_a.v_m_s, out_a.omega_rad_s) == (out_b.v_m_s, out_b.omega_rad_s)
    _, c = S._reactive_parts(sc, sc.sensors("2"))  # a new copy of the prototype: no step in it
    _, d = S._reactive_parts(sc, sc.sensors("2"))
    assert c is not d and c is not a
    out_c, out_d = c.step(scapes, 0.3, 0.0), d.step(scapes, 0.3, 0.0)
    assert (out_c.v_m_s, out_c.omega_rad_s) == (out_a.v_m_s, out_a.omega_rad_s)
    assert (out_d.v_m_s, out_d.omega_rad_s) == (out_a.v_m_s, out_a.omega_rad_s)


def test_a_changed_controller_table_or_layout_gives_another_controller():
    base = S.load_scenario("doors_corridor")
    changed = S.load_scenario("doors_corridor", ["controller.oa.threshold=0.07"])
    _, c0 = S._reactive_parts(base, base.sensors("2"))
    _, c1 = S._reactive_parts(changed, changed.sensors("2"))
    _, c2 = S._reactive_parts(base, base.sensors("4"))
    assert c0.params.oa.threshold != 0.07 and c1.params.oa.threshold == 0.07
    assert [(m.alpha_rad, m.l_m) for m in c2.layout] == [(m.alpha_rad, m.l_m) for m in base.sensors("4")]
    assert [(m.alpha_rad, m.l_m) for m in c0.layout] != [(m.alpha_rad, m.l_m) for m in c2.layout]
    fresh = _core.control.LayeredController(layout=list(changed.sensors("2")), grid=_core.PolarGrid(),
                                            params=C.params_from_dict(changed.data["controller"]))
    for j in range(3):  # the cached one has the changed table's masks
        assert np.array_equal(c1.cells_read(j), fresh.cells_read(j))
