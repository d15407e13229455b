"""Why a run failed, measured from its time series (docs/experiment.md, "Why runs fail").

For every collision event: who closed in (the robot's and the agent's speed along the line from the
robot's centre to the contact point, over the last ``lookback_s``), where on the robot's body it
touched (bearing from its heading), which layer acted at the contact and when a reactive layer (CA,
OA, RCF) last acted before it. For a contact with an agent, also what the controller knew of it
(:func:`perception`): whether its echo memory held a point on the agent's outline at the contact,
and when one was last held and last seen there. For every deadlock episode: where it began, on which
leg, which layers acted during it, and how near the nearest agent came. For a run that missed
waypoints: the leg it was on at the end and how long it had been on it. ``failures.md`` lists them
run by run.
"""

from __future__ import annotations

import math

import numpy as np

REACTIVE = ("CA", "OA", "RCF")
# Closing speeds within this of each other count as "both", both below it as "neither" [m/s].
MOVER_TOLERANCE_M_S = 0.02


def _tick_at(t_s: np.ndarray, when_s: float) -> int:
    """The last tick at or before when_s (the first tick if none)."""
    return max(int(np.searchsorted(t_s, when_s, side="right")) - 1, 0)


def _velocity(t_s: np.ndarray, x: np.ndarray, y: np.ndarray, i: int, lookback_s: float) -> np.ndarray:
    j = _tick_at(t_s, t_s[i] - lookback_s)
    dt = t_s[i] - t_s[j]
    return np.zeros(2) if dt <= 0 else np.array([x[i] - x[j], y[i] - y[j]]) / dt


def mover(robot_closing_m_s: float, agent_closing_m_s: float) -> str:
    """Who closed in at a contact: "robot", "agent", "both", or "neither" (both closing slower than
    the tolerance: a touch while side by side, or a contact that goes on)."""
    tol = MOVER_TOLERANCE_M_S
    if robot_closing_m_s < tol and agent_closing_m_s < tol:
        return "neither"
    if robot_closing_m_s > agent_closing_m_s + tol:
        return "robot"
    if agent_closing_m_s > robot_closing_m_s + tol:
        return "agent"
    return "both"


# A point this near an agent's outline counts as a point on it [m] (a tick's travel at 0.3 m/s is
# 0.03 m, a range bin 4 mm, an azimuth bin 1 deg: 1.7 cm at 1 m). The closed loop's
# agent_memory_clearance_m uses the same bound (kOnAgentM, cpp/include/afnav/sim/loop/agent_perception.hpp).
ON_OUTLINE_M = 0.1
# How far back perception() looks [s].
PERCEPTION_WINDOW_S = 10.0


def _finite_or_none(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def perception(t_s: np.ndarray, memory_gap_m: np.ndarray, seen_gap_m: np.ndarray, i: int,
               memory_clearance_m: np.ndarray | None = None, window_s: float = PERCEPTION_WINDOW_S,
               on_outline_m: float = ON_OUTLINE_M) -> dict:
    """What the controller knew of one agent at tick i, from its per-tick gaps (the distance from the
    agent's outline to the nearest of the echo memory's points, and to the nearest seen that tick;
    inf: none; and the robot body's distance to the nearest point on the agent). Keys:
    ``memory_gap_m`` at tick i (None: no point); ``memory_clearance_m`` at tick i (None: no point
    on it, or not recorded): how far from the robot the memory put the agent; ``held_s_before`` /
    ``seen_s_before``: how long before tick i a point was last held / seen within on_outline_m of it
    (0: at tick i; None: not within window_s); ``perceived``: "held" (a point on it at tick i),
    "lost" (held before, not at tick i) or "never" (not held within window_s)."""
    t_s, mem, seen = (np.asarray(a, dtype=float) for a in (t_s, memory_gap_m, seen_gap_m))
    j0 = _tick_at(t_s, t_s[i] - window_s)

    def last_within(gaps: np.ndarray) -> float | None:
        hits = np.flatnonzero(gaps[j0: i + 1] <= on_outline_m)
        return None if hits.size == 0 else float(t_s[i] - t_s[j0 + hits[-1]])

    held, seen_before = last_within(mem), last_within(seen)
    state = "never" if held is None else ("held" if held == 0.0 else "lost")
    clearance = None if memory_clearance_m is None else _finite_or_none(np.asarray(memory_clearance_m, dtype=float)[i])
    return {"memory_gap_m": _finite_or_none(mem[i]), "memory_clearance_m": clearance, "held_s_before": held,
            "seen_s_before": seen_before, "perceived": state}


def perception_sentence(p: dict) -> str:
    """perception()'s dict in words."""
    seen = "never seen" if p["seen_s_before"] is None else f"last seen {p['seen_s_before']:.1f} s before"
    gap = "no point held" if p["memory_gap_m"] is None else f"nearest point {p['memory_gap_m']:.2f} m off it"
    if p["perceived"] == "held":
        where = "" if p.get("memory_clearance_m") is None else \
            f", its nearest point on it {p['memory_clearance_m']:.2f} m from the robot's body"
        return f"held in memory at the contact{where} ({seen})"
    if p["perceived"] == "lost":
        return f"lost: last held {p['held_s_before']:.1f} s before ({seen}; at the contact {gap})"
    return f"never held in the {PERCEPTION_WINDOW_S:.0f} s before ({gap})"


def contact_details(series: dict, agents: dict | None, events: list[dict], lookback_s: float = 0.5) -> list[dict]:
    """One dict per collision event (keys below). ``series``: t_s, x_m, y_m, heading_rad, layer;
    ``agents``: agent_x_m, agent_y_m and optionally agent_memory_gap_m, agent_seen_gap_m,
    agent_memory_clearance_m as (ticks, agents) arrays, or None. A contact with an agent gets
    ``perception`` (perception()) when the gaps are there, else None."""
    t = np.asarray(series["t_s"], dtype=float)
    x, y, h = (np.asarray(series[k], dtype=float) for k in ("x_m", "y_m", "heading_rad"))
    layer = np.asarray(series["layer"]).astype(str)
    out = []
    for e in events:
        i = _tick_at(t, float(e["t_s"]))
        u = np.array([e["x_m"] - e["robot_x_m"], e["y_m"] - e["robot_y_m"]], dtype=float)
        norm = float(np.hypot(*u))
        u = u / norm if norm > 0 else np.array([math.cos(h[i]), math.sin(h[i])])
        robot_closing = float(_velocity(t, x, y, i, lookback_s) @ u)
        agent_closing = 0.0
        known = None
        if e.get("kind") == "agent" and agents is not None:
            k = int(e["index"])
            ax, ay = np.asarray(agents["agent_x_m"])[:, k], np.asarray(agents["agent_y_m"])[:, k]
            agent_closing = float(-(_velocity(t, ax, ay, i, lookback_s) @ u))
            if "agent_memory_gap_m" in agents and "agent_seen_gap_m" in agents:
                clear = agents.get("agent_memory_clearance_m")
                known = perception(t, np.asarray(agents["agent_memory_gap_m"])[:, k],
                                   np.asarray(agents["agent_seen_gap_m"])[:, k], i,
                                   None if clear is None else np.asarray(clear)[:, k])
        bearing = math.degrees(math.atan2(u[1], u[0]) - h[i])
        bearing = (bearing + 180.0) % 360.0 - 180.0
        reactive = np.flatnonzero(np.isin(layer[: i + 1], REACTIVE))
        out.append({
            "t_s": float(e["t_s"]), "what": e.get("what", e.get("kind", "?")), "kind": e.get("kind", "?"),
            "bearing_deg": bearing, "robot_closing_m_s": robot_closing, "agent_closing_m_s": agent_closing,
            "mover": mover(robot_closing, agent_closing), "layer": str(layer[i]),
            "since_reactive_s": float(t[i] - t[reactive[-1]]) if reactive.size else None,  # None: never
            "perception": known,
        })
    return out


def deadlock_details(series: dict, agents: dict | None, episodes: list) -> list[dict]:
    """One dict per deadlock episode (start, end): start position, waypoint index, the share of its
    ticks each layer acted, and the nearest any agent came to the robot's centre during it."""
    t = np.asarray(series["t_s"], dtype=float)
    x, y = np.asarray(series["x_m"], dtype=float), np.asarray(series["y_m"], dtype=float)
    layer = np.asarray(series["layer"]).astype(str)
    wp = np.asarray(series["waypoint_index"])
    out = []
    for t0, t1 in episodes:
        i0, i1 = _tick_at(t, t0), _tick_at(t, t1)
        sl = slice(i0, i1 + 1)
        names, counts = np.unique(layer[sl], return_counts=True)
        nearest = None  # no agent in the world
        if agents is not None and np.asarray(agents["agent_x_m"]).size:
            ax, ay = np.asarray(agents["agent_x_m"])[sl], np.asarray(agents["agent_y_m"])[sl]
            nearest = float(np.min(np.hypot(ax - x[sl, None], ay - y[sl, None])))
        out.append({
            "t0_s": float(t0), "t1_s": float(t1), "x_m": float(x[i0]), "y_m": float(y[i0]),
            "waypoint_index": int(wp[i0]),
            "layers": {str(n): float(c / counts.sum()) for n, c in zip(names, counts)},
            "nearest_agent_m": nearest,  # robot centre to agent centre [m]
        })
    return out


def missed_leg(series: dict, reached_t_s: list[float]) -> dict:
    """The leg a run was on at its end: waypoint index, since when [s], where it ended."""
    t = np.asarray(series["t_s"], dtype=float)
    wp = np.asarray(series["waypoint_index"])
    since = max(reached_t_s) if reached_t_s else 0.0
    return {"waypoint_index": int(wp[-1]) if len(wp) else 0, "since_s": float(since),
            "x_m": float(series["x_m"][-1]), "y_m": float(series["y_m"][-1])}


def explain(record: dict) -> list[str]:
    """Sentences on why the run failed, from a run record with the fields above ([] when it did not)."""
    lines = []
    for c in record.get("contact_details", []):
        who = {"robot": "the robot drove into it", "agent": "it moved into the robot", "both": "both closed in",
               "neither": "neither closed in (touching side by side)"}[mover(c["robot_closing_m_s"],
                                                                          c["agent_closing_m_s"])]
        since = c["since_reactive_s"]
        react = "no reactive layer before" if since is None else f"last CA/OA/RCF {since:.1f} s before"
        known = c.get("perception")
        lines.append(f"contact with {c['what']} at {c['t_s']:.1f} s, {c['bearing_deg']:+.0f} deg off the heading: "
                     f"{who} (robot {c['robot_closing_m_s']:.2f} m/s, agent {c['agent_closing_m_s']:.2f} m/s); "
                     f"layer {c['layer']}, {react}" + (f"; {perception_sentence(known)}" if known else ""))
    for d in record.get("deadlock_details", []):
        top = sorted(d["layers"].items(), key=lambda kv: -kv[1])[:3]
        near = d["nearest_agent_m"]
        agent = "no agent" if near is None else f"nearest agent {near:.1f} m"
        lines.append(f"deadlock {d['t0_s']:.0f}-{d['t1_s']:.0f} s at ({d['x_m']:.1f}, {d['y_m']:.1f}) on the way to "
                     f"waypoint {d['waypoint_index'] + 1}: " + ", ".join(f"{n} {s:.0%}" for n, s in top)
                     + f"; {agent}")
    if record.get("waypoints_reached", 0) < record.get("waypoints_total", 0) and "missed_leg" in record:
        m = record["missed_leg"]
        lines.append(f"{record['outcome']}: on the way to waypoint {m['waypoint_index'] + 1} since {m['since_s']:.0f} s, "
                     f"ended at ({m['x_m']:.1f}, {m['y_m']:.1f})")
    return lines


def failures_markdown(records: list[dict]) -> str:
    """Every failing run of ``records`` with its explanation, as Markdown."""
    md = ["# Why runs fail\n\n",
          "Measured from each run's time series (`afnav/experiment/failures.py`, docs/experiment.md).\n\n"]
    n = 0
    for r in records:
        lines = explain(r)
        if not lines:
            continue
        n += 1
        md.append(f"- **{r['key']}** ({r['outcome']}, {r['waypoints_reached']}/{r['waypoints_total']} waypoints)\n")
        md += [f"  - {s}\n" for s in lines]
    if n == 0:
        md.append("No run failed.\n")
    return "".join(md)
