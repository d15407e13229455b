"""Per-run metrics from a run's time series: clearance, path length, layer shares, deadlocks.

Definitions (docs/experiment.md):
- *deadlock*: while the run is not finished, the robot stays within ``deadlock_radius_m`` of where it
  was for ``deadlock_window_s`` seconds (stuck against something, or oscillating in place);
- *stall*: no new waypoint reached for ``stall_window_s`` seconds (driving but getting nowhere);
- outcome ``timeout``: the run hit its time limit before the last waypoint; it is reported, never hidden.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LAYERS = ("CA", "OA", "RCF", "AFF", "input", "blind")


@dataclass(frozen=True)
class DeadlockRule:
    deadlock_window_s: float = 30.0
    deadlock_radius_m: float = 0.5
    stall_window_s: float = 180.0

    def validate(self) -> None:
        for name in ("deadlock_window_s", "deadlock_radius_m", "stall_window_s"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"DeadlockRule.{name} = {v!r}: must be a finite number > 0")


def path_length_m(x_m: np.ndarray, y_m: np.ndarray) -> float:
    return float(np.sum(np.hypot(np.diff(x_m), np.diff(y_m))))


def deadlock_episodes(t_s: np.ndarray, x_m: np.ndarray, y_m: np.ndarray, rule: DeadlockRule,
                      start_step_s: float = 1.0) -> list[tuple[float, float]]:
    """(start, end) times [s] of windows in which the robot stayed within rule.deadlock_radius_m of
    the window's first position for at least rule.deadlock_window_s. Windows start every
    start_step_s; overlapping windows merge into one episode."""
    episodes: list[tuple[float, float]] = []
    next_start_t = -np.inf
    for i in range(len(t_s)):
        if t_s[i] < next_start_t:
            continue
        next_start_t = t_s[i] + start_step_s
        d = np.hypot(x_m[i:] - x_m[i], y_m[i:] - y_m[i])
        leave = np.flatnonzero(d > rule.deadlock_radius_m)
        end = i + (int(leave[0]) - 1 if leave.size else len(d) - 1)
        if t_s[end] - t_s[i] >= rule.deadlock_window_s:
            if episodes and t_s[i] <= episodes[-1][1]:
                episodes[-1] = (episodes[-1][0], max(episodes[-1][1], float(t_s[end])))
            else:
                episodes.append((float(t_s[i]), float(t_s[end])))
    return episodes


def longest_gap_between_waypoints_s(t_end_s: float, reached_t_s: list[float]) -> float:
    marks = [0.0, *sorted(reached_t_s), t_end_s]
    return float(max(b - a for a, b in zip(marks[:-1], marks[1:])))


def layer_shares(layer: np.ndarray) -> dict[str, float]:
    """Share of ticks each layer was the one acting (``layer`` holds the layer names)."""
    layer = np.asarray(layer).astype(str)
    n = max(len(layer), 1)
    groups = {"CA": ("CA",), "OA": ("OA",), "RCF": ("RCF",), "AFF": ("AFF", "AFF_single", "AFF_corridor"),
              "input": ("input",), "blind": ("blind",)}
    return {k: float(np.isin(layer, v).sum() / n) for k, v in groups.items()}


def run_metrics(series: dict, reached_t_s: list[float], n_waypoints: int, collisions: int, outcome: str,
                rule: DeadlockRule = DeadlockRule()) -> dict:
    t, x, y = (np.asarray(series[k], dtype=float) for k in ("t_s", "x_m", "y_m"))
    clearance = np.asarray(series["clearance_m"], dtype=float)
    finished = outcome == "reached"
    episodes = deadlock_episodes(t, x, y, rule) if len(t) else []
    gap = longest_gap_between_waypoints_s(float(t[-1]) if len(t) else 0.0, reached_t_s)
    return {
        "outcome": outcome,
        "collisions": int(collisions),
        "min_clearance_m": float(np.min(clearance)) if clearance.size else float("nan"),
        "mean_clearance_m": float(np.mean(clearance)) if clearance.size else float("nan"),
        "waypoints_reached": len(reached_t_s),
        "waypoints_total": int(n_waypoints),
        "time_s": float(t[-1]) if len(t) else 0.0,
        "path_length_m": path_length_m(x, y) if len(t) else 0.0,
        "deadlock": bool(episodes),
        "deadlock_episodes": episodes,
        "stalled": bool(gap >= rule.stall_window_s and not finished),
        "longest_waypoint_gap_s": gap,
        **{f"share_{k}": v for k, v in layer_shares(series["layer"]).items()},
    }
