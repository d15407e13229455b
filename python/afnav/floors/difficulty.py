"""How hard a floor is, after the BARN benchmark's metrics (Perille et al., "Benchmarking Metric
Ground Navigation", SSRR 2020), measured on the route the robot's disc can take between its
waypoints, plus the moving agents and the doors.

- ``narrowest_passage_m``: the free width of the tightest place the route passes: twice the
  smallest, along the route, of the largest clearance within 0.4 m of it (so a route that cuts a
  doorway's corner still measures the doorway);
- ``min_obstacle_distance_m``: the smallest clearance along the route;
- ``mean_obstacle_distance_m``: the mean clearance along the route (BARN's "distance to closest
  obstacle");
- ``tortuosity``: the route's length over the sum of the straight legs between its waypoints
  (BARN's tortuosity; 1 = every leg straight);
- ``agents``, ``doors``: people and AGVs; doorways and recessed doors.

They combine into one ``index`` in [0, 1] (weights below), and the levels are disjoint ranges of
it (``LEVELS``): ``afnav scenario generate --difficulty`` redraws until a floor's measured index
falls in its level's range.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

# (metric, value scored 0, value scored 1, weight): each metric scored linearly between its two
# values and clipped to [0, 1]; the index is the weighted sum (weights add up to 1).
INDEX_TERMS = (
    ("narrowest_passage_m", 1.4, 0.6, 0.30),
    ("mean_obstacle_distance_m", 1.1, 0.6, 0.25),
    ("tortuosity", 1.0, 1.8, 0.20),
    ("agents", 0.0, 4.0, 0.15),
    ("doors", 0.0, 8.0, 0.10),
)

# Level -> [low, high) of the index.
LEVELS = {"easy": (0.0, 0.3), "medium": (0.3, 0.5), "hard": (0.5, 1.01)}


@dataclass
class Difficulty:
    narrowest_passage_m: float       # free width of the tightest place along the route [m]
    min_obstacle_distance_m: float   # smallest clearance along the route [m]
    mean_obstacle_distance_m: float  # mean clearance along the route [m]
    tortuosity: float                # route length / sum of straight legs [-]
    route_length_m: float            # the route from the start zone's centre through every waypoint [m]
    agents: int                      # people and AGVs
    doors: int                       # doorways and recessed doors
    index: float = 0.0               # INDEX_TERMS' weighted score in [0, 1]
    level: str = ""                  # the LEVELS range the index falls in

    def as_dict(self) -> dict:
        return asdict(self)


def index_of(metrics: dict) -> float:
    total = 0.0
    for key, zero, one, weight in INDEX_TERMS:
        total += weight * float(np.clip((metrics[key] - zero) / (one - zero), 0.0, 1.0))
    return total


def level_of(index: float) -> str:
    for name, (lo, hi) in LEVELS.items():
        if lo <= index < hi:
            return name
    raise ValueError(f"difficulty index = {index!r}: outside every level's range")


def measure(route_m: np.ndarray, route_clearance_m: np.ndarray, passage_clearance_m: np.ndarray, chord_m: float,
            agents: int, doors: int) -> Difficulty:
    """The difficulty of a route (n, 2) [m] with the clearance at each of its points and the
    passage's half width there (Grid.passage_clearance_m) [m]; chord_m is the sum of its straight
    legs [m]."""
    length = float(np.sum(np.hypot(*np.diff(route_m, axis=0).T))) if len(route_m) > 1 else 0.0
    m = {"narrowest_passage_m": 2.0 * float(np.min(passage_clearance_m)),
         "min_obstacle_distance_m": float(np.min(route_clearance_m)),
         "mean_obstacle_distance_m": float(np.mean(route_clearance_m)),
         "tortuosity": length / chord_m if chord_m > 0 else 1.0,
         "route_length_m": length, "agents": int(agents), "doors": int(doors)}
    idx = index_of(m)
    return Difficulty(**m, index=idx, level=level_of(idx))
