"""The world through Python: collisions, clearance against exact geometry, corridors with doors."""

import math

import numpy as np
import pytest

from afnav import world as W


def test_robot_driven_into_a_wall_collides_and_stops():
    spec = W.WorldSpec()
    spec.add_wall((1.0, -2.0), (1.0, 2.0), label="end wall")
    w = W.World(spec)
    w.step(0.3, 0.0, steps=1000)
    assert len(w.collisions) == 1
    e = w.collisions[0]
    assert e["what"] == "end wall" and e["kind"] == "wall"
    assert e["x_m"] == pytest.approx(1.0, abs=0.02)
    # A kinematic robot body would have driven through: x would be ~2.9 m.
    assert w.pose[0] == pytest.approx(0.8, abs=0.02)
    assert w.in_contact


def test_clearance_is_exact_geometry():
    spec = W.WorldSpec()
    spec.add_wall((1.0, 1.0), (3.0, 1.0))
    spec.add_circle((-2.0, 0.0), 0.5)
    w = W.World(spec, x_m=0.0, y_m=0.0)
    # Nearest: the wall's end (1, 1) at sqrt(2) versus the circle at 2 - 0.5.
    assert w.clearance_m == pytest.approx(min(math.sqrt(2.0), 1.5) - 0.2, abs=1e-6)
    w2 = W.World(spec, x_m=2.0, y_m=0.3)
    assert w2.clearance_m == pytest.approx(0.7 - 0.2, abs=1e-6)


def test_corridor_with_doors_walls_face_inwards():
    spec = W.WorldSpec()
    W.corridor(spec, (0.0, 0.0), (10.0, 0.0), 2.0,
               doors=[W.Door("left", 3.0, 1.0, depth_m=0.3), W.Door("right", 6.0, 1.0)], closed_start=True)
    walls = spec.walls_m
    # left: 2 pieces + 3 recess walls; right: 2 pieces; start cap: 1
    assert len(walls) == 8
    mid = (walls[:, :2] + walls[:, 2:]) / 2
    d = walls[:, 2:] - walls[:, :2]
    normal = np.column_stack([d[:, 1], -d[:, 0]])  # right-hand normal = the Scene's outward normal
    # Every wall's normal points towards the corridor's centre line region (x in [0, 10], y = 0).
    to_centre = np.column_stack([np.clip(mid[:, 0], 0.5, 9.5), np.zeros(len(mid))]) - mid
    recess_sides = np.abs(d[:, 1]) > 0  # the recess's side walls face along x
    assert np.all((normal * to_centre).sum(axis=1)[~recess_sides] > 0)
    labels = spec.wall_labels
    assert sum(lab.startswith("door") for lab in labels) == 3
    # The opening on the right at x = 5.5..6.5 has no wall.
    right = walls[np.isclose(walls[:, 1], -1.0) & np.isclose(walls[:, 3], -1.0)]
    assert not any(min(a, b) < 6.0 < max(a, b) for a, b in right[:, [0, 2]])
    with pytest.raises(ValueError, match="overlaps"):
        W.corridor(W.WorldSpec(), (0, 0), (2, 0), 2.0, doors=[W.Door("left", 1.9, 1.0)])


def test_agents_are_in_the_scene_and_push_the_robot():
    spec = W.WorldSpec()
    spec.add_agent(W.AgentSpec(label="person", shape="circle", waypoints_m=np.array([[3.0, 0.0], [-3.0, 0.0]]),
                               speed_m_s=1.0, radius_m=0.25, loop=False, yield_distance_m=0.0))  # blind
    spec.add_agent(W.AgentSpec(label="agv", shape="box", waypoints_m=np.array([[0.0, 5.0], [4.0, 5.0]]),
                               speed_m_s=0.5))
    w = W.World(spec)
    s = w.scene_arrays()
    assert s["segments_m"].shape == (4, 4) and s["circles_m"].shape == (1, 3)
    w.step(0.0, 0.0, steps=500)
    assert [e["what"] for e in w.collisions][:1] == ["person"]
    assert w.agent_poses[1][0] == pytest.approx(2.5, abs=1e-3)
    with pytest.raises(ValueError, match="speed_m_s"):
        W.AgentSpec(label="p", shape="circle", waypoints_m=np.array([[0.0, 0.0], [1.0, 0.0]]), speed_m_s=0.0)


def test_guidance_converges_within_limits():
    g = W.WaypointGuidance(np.array([[3.0, 2.0]]))
    x = y = h = 0.0
    vs = []
    for _ in range(400):
        v, om, idx, done, detour, slide = g.step(x, y, h, 0.1)
        assert detour == 0 and slide == 0  # a free approach makes progress: no detour, nothing to slide round
        if done:
            break
        assert 0 <= v <= 0.3 and abs(om) <= 1.0
        vs.append(v)
        x += 0.1 * v * math.cos(h)
        y += 0.1 * v * math.sin(h)
        h += 0.1 * om
    assert done and math.hypot(x - 3.0, y - 2.0) <= 0.45
    assert np.all(np.abs(np.diff(vs)) <= 0.05 + 1e-12)
