"""Failure analysis (afnav.experiment.failures) on hand-built runs with known kinematics."""

import numpy as np
import pytest

from afnav.experiment.failures import (contact_details, deadlock_details, explain, failures_markdown, missed_leg,
                                       mover, perception, perception_sentence)

DT = 0.1


def _series(x, y, heading, layer, wp=None):
    n = len(x)
    return {"t_s": np.arange(n) * DT, "x_m": np.asarray(x, float), "y_m": np.asarray(y, float),
            "heading_rad": np.full(n, heading) if np.isscalar(heading) else np.asarray(heading, float),
            "layer": np.asarray(layer), "waypoint_index": np.zeros(n, int) if wp is None else np.asarray(wp)}


def test_robot_driving_into_a_standing_agent_is_the_robots_doing():
    n = 20
    x = 0.3 * np.arange(n) * DT  # 0.3 m/s along +x
    layer = ["input"] * n
    layer[4] = "OA"
    s = _series(x, np.zeros(n), 0.0, layer)
    agents = {"agent_x_m": np.full((n, 1), x[-1] + 0.45), "agent_y_m": np.zeros((n, 1))}
    event = {"t_s": s["t_s"][-1], "x_m": x[-1] + 0.2, "y_m": 0.0, "robot_x_m": x[-1], "robot_y_m": 0.0,
             "kind": "agent", "index": 0, "what": "person 1"}
    (c,) = contact_details(s, agents, [event])
    assert c["mover"] == "robot"
    assert c["robot_closing_m_s"] == pytest.approx(0.3, abs=1e-9)
    assert c["agent_closing_m_s"] == pytest.approx(0.0, abs=1e-12)
    assert c["bearing_deg"] == pytest.approx(0.0, abs=1e-9)
    assert c["since_reactive_s"] == pytest.approx((n - 1 - 4) * DT)
    assert "the robot drove into it" in explain({"contact_details": [c]})[0]


def test_agent_walking_into_a_standing_robot_from_its_left_is_the_agents_doing():
    n = 15
    ay = 0.45 + 0.5 * (n - 1 - np.arange(n)) * DT  # walks -y at 0.5 m/s, ends touching the robot
    s = _series(np.zeros(n), np.zeros(n), 0.0, ["input"] * n)
    agents = {"agent_x_m": np.zeros((n, 1)), "agent_y_m": ay[:, None]}
    event = {"t_s": s["t_s"][-1], "x_m": 0.0, "y_m": 0.2, "robot_x_m": 0.0, "robot_y_m": 0.0, "kind": "agent",
             "index": 0, "what": "AGV"}
    (c,) = contact_details(s, agents, [event])
    assert c["mover"] == "agent"
    assert c["agent_closing_m_s"] == pytest.approx(0.5, abs=1e-9)
    assert c["robot_closing_m_s"] == pytest.approx(0.0, abs=1e-12)
    assert c["bearing_deg"] == pytest.approx(90.0, abs=1e-9)
    assert c["since_reactive_s"] is None


def test_wall_contact_on_the_right_of_a_robot_heading_north():
    n = 10
    y = 0.2 * np.arange(n) * DT
    s = _series(np.zeros(n), y, np.pi / 2, ["CA"] * n)
    event = {"t_s": s["t_s"][-1], "x_m": 0.2, "y_m": y[-1], "robot_x_m": 0.0, "robot_y_m": y[-1], "kind": "wall",
             "index": 3, "what": "corridor wall"}
    (c,) = contact_details(s, None, [event])
    assert c["bearing_deg"] == pytest.approx(-90.0, abs=1e-9)
    assert c["robot_closing_m_s"] == pytest.approx(0.0, abs=1e-9)  # sliding along it, not into it
    assert c["mover"] == "neither" and c["since_reactive_s"] == 0.0
    assert "neither closed in" in explain({"contact_details": [c]})[0]


def test_mover_needs_a_closing_speed_above_the_tolerance():
    assert mover(0.30, 0.0) == "robot" and mover(0.0, 0.5) == "agent"
    assert mover(0.30, 0.29) == "both" and mover(0.01, -0.04) == "neither"


def test_deadlock_details_give_place_leg_layers_and_nearest_agent():
    n = 400
    layer = np.array(["OA"] * 300 + ["RCF"] * 100)
    s = _series(np.full(n, 2.0), np.full(n, 3.0), 0.0, layer, wp=np.full(n, 4))
    agents = {"agent_x_m": np.stack([np.full(n, 10.0), np.linspace(2.0, 9.0, n)], 1),
              "agent_y_m": np.stack([np.full(n, 3.0), np.full(n, 4.5)], 1)}
    (d,) = deadlock_details(s, agents, [(0.0, s["t_s"][-1])])
    assert (d["x_m"], d["y_m"], d["waypoint_index"]) == (2.0, 3.0, 4)
    assert d["layers"] == {"OA": pytest.approx(0.75), "RCF": pytest.approx(0.25)}
    assert d["nearest_agent_m"] == pytest.approx(1.5)  # the second agent at (2, 4.5) at the start
    line = explain({"deadlock_details": [d]})[0]
    assert "waypoint 5" in line and "OA 75%" in line and "nearest agent 1.5 m" in line


def test_missed_leg_and_markdown():
    s = _series([0.0, 1.0, 2.0], [0.0, 0.0, 1.0], 0.0, ["input"] * 3, wp=[0, 1, 1])
    m = missed_leg(s, [0.1])
    assert m == {"waypoint_index": 1, "since_s": 0.1, "x_m": 2.0, "y_m": 1.0}
    rec = {"key": "paper/layout-1/seed-0001", "outcome": "timeout", "waypoints_reached": 1, "waypoints_total": 3,
           "missed_leg": m, "contact_details": [], "deadlock_details": []}
    md = failures_markdown([rec])
    assert "paper/layout-1/seed-0001" in md and "on the way to waypoint 2 since 0 s" in md
    ok = {**rec, "waypoints_reached": 3}
    assert explain(ok) == [] and "No run failed." in failures_markdown([ok])


def test_perception_tells_held_lost_and_never_from_the_gaps():
    t = np.arange(50) * DT  # 0 .. 4.9 s
    inf = np.inf
    # Seen on the agent until 2.0 s, held (older points) until 3.0 s, then nothing near it.
    seen = np.where(t <= 2.0 + 1e-9, 0.02, inf)
    mem = np.where(t <= 3.0 + 1e-9, 0.03, 0.6)
    clear = np.where(t <= 3.0 + 1e-9, 0.4, inf)
    p = perception(t, mem, seen, 49, clear)
    assert p["perceived"] == "lost"
    assert p["held_s_before"] == pytest.approx(4.9 - 3.0)
    assert p["seen_s_before"] == pytest.approx(4.9 - 2.0)
    assert p["memory_gap_m"] == pytest.approx(0.6)
    assert p["memory_clearance_m"] is None  # no point on it at the contact
    assert "lost: last held 1.9 s before (last seen 2.9 s before" in perception_sentence(p)
    p = perception(t, mem, seen, 25, clear)  # at 2.5 s: held, not seen this tick
    assert p["perceived"] == "held" and p["held_s_before"] == 0.0
    assert p["seen_s_before"] == pytest.approx(0.5)
    assert p["memory_clearance_m"] == pytest.approx(0.4)
    assert "0.40 m from the robot's body" in perception_sentence(p)
    p = perception(t, np.full(50, inf), np.full(50, inf), 49)
    assert p["perceived"] == "never" and p["memory_gap_m"] is None and p["seen_s_before"] is None
    # Held only longer ago than the window: never, within it.
    p = perception(t, mem, seen, 49, window_s=1.0)
    assert p["perceived"] == "never"


def test_contact_details_carry_the_perception_of_the_agent_hit():
    n = 20
    x = 0.3 * np.arange(n) * DT
    s = _series(x, np.zeros(n), 0.0, ["input"] * n)
    gap = np.full((n, 1), np.inf)
    gap[:10] = 0.01  # on it until tick 9, nothing after
    agents = {"agent_x_m": np.full((n, 1), x[-1] + 0.45), "agent_y_m": np.zeros((n, 1)), "agent_memory_gap_m": gap,
              "agent_seen_gap_m": gap, "agent_memory_clearance_m": np.where(np.isfinite(gap), 0.3, np.inf)}
    event = {"t_s": s["t_s"][-1], "x_m": x[-1] + 0.2, "y_m": 0.0, "robot_x_m": x[-1], "robot_y_m": 0.0,
             "kind": "agent", "index": 0, "what": "person 1"}
    (c,) = contact_details(s, agents, [event])
    assert c["perception"]["perceived"] == "lost"
    assert c["perception"]["held_s_before"] == pytest.approx((n - 1 - 9) * DT)
    assert "lost: last held 1.0 s before" in explain({"contact_details": [c]})[0]
    (c,) = contact_details(s, {"agent_x_m": agents["agent_x_m"], "agent_y_m": agents["agent_y_m"]}, [event])
    assert c["perception"] is None  # no gaps recorded: not judged
