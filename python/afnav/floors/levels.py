"""What a generated floor of each difficulty level is drawn from (``afnav scenario generate
--difficulty``). The level a floor is finally labelled with is measured, not drawn: the generator
redraws until the floor's measured difficulty index falls in its level's range (difficulty.LEVELS).
"""

from __future__ import annotations

from dataclasses import dataclass

WALL_THICKNESS_M = 0.15  # wall between a room and a corridor or another room [m]


@dataclass(frozen=True)
class LevelDraw:
    corridor_width_m: tuple[float, float]  # width of each corridor [m]
    door_width_m: tuple[float, float]      # doorway from a corridor into a room [m]
    hall_chance: float                     # chance that the floor has a hall (a large room) [0..1]
    rooms: tuple[int, int]                 # rooms besides the hall
    furniture_per_room: tuple[int, int]    # pieces (a table with its chairs counts once)
    gap_m: float                           # smallest gap between furniture, round objects and free walls [m]
    round_objects: tuple[int, int]         # pillars and bins
    free_walls: tuple[int, int]            # free-standing walls (in the hall, else the largest room)
    recesses: tuple[int, int]              # recessed (closed) doors in corridor walls
    people: tuple[int, int]
    agvs: tuple[int, int]
    non_yielding_share: float              # chance that a person does not stop for the robot [0..1]
    waypoints: tuple[int, int]
    room_waypoints: tuple[int, int]        # of the waypoints, how many lie in a room or the hall (behind a doorway)
    max_route_m: float                     # longest route through the waypoints (keeps runs short) [m]

    def validate(self) -> None:
        for name in ("corridor_width_m", "door_width_m"):
            lo, hi = getattr(self, name)
            if not 0 < lo <= hi:
                raise ValueError(f"LevelDraw.{name} = {(lo, hi)!r}: must be 0 < min <= max")
        for name in ("rooms", "furniture_per_room", "round_objects", "free_walls", "recesses", "people", "agvs",
                     "waypoints", "room_waypoints"):
            lo, hi = getattr(self, name)
            if not 0 <= lo <= hi:
                raise ValueError(f"LevelDraw.{name} = {(lo, hi)!r}: must be 0 <= min <= max")
        if not 4 <= self.waypoints[0] <= self.waypoints[1] <= 8:
            raise ValueError(f"LevelDraw.waypoints = {self.waypoints!r}: must lie in 4..8")
        for name in ("hall_chance", "non_yielding_share"):
            if not 0 <= getattr(self, name) <= 1:
                raise ValueError(f"LevelDraw.{name} = {getattr(self, name)!r}: must be in [0, 1]")
        if not self.max_route_m > 0:
            raise ValueError(f"LevelDraw.max_route_m = {self.max_route_m!r}: must be > 0")
        if not self.gap_m > 0:
            raise ValueError(f"LevelDraw.gap_m = {self.gap_m!r}: must be > 0")


DRAWS = {
    "easy": LevelDraw(corridor_width_m=(2.0, 3.0), door_width_m=(1.0, 1.2), hall_chance=0.5, rooms=(1, 2),
                      furniture_per_room=(0, 2), gap_m=1.2, round_objects=(1, 2), free_walls=(0, 1),
                      recesses=(0, 2), people=(0, 1), agvs=(0, 1), non_yielding_share=0.0, waypoints=(4, 5),
                      room_waypoints=(0, 1), max_route_m=40.0),
    "medium": LevelDraw(corridor_width_m=(1.5, 2.4), door_width_m=(0.9, 1.2), hall_chance=0.6, rooms=(2, 3),
                        furniture_per_room=(1, 3), gap_m=0.9, round_objects=(2, 3), free_walls=(1, 1),
                        recesses=(1, 3), people=(1, 2), agvs=(0, 1), non_yielding_share=0.3, waypoints=(5, 6),
                        room_waypoints=(1, 2), max_route_m=50.0),
    "hard": LevelDraw(corridor_width_m=(1.2, 1.8), door_width_m=(0.8, 1.0), hall_chance=0.7, rooms=(3, 4),
                      furniture_per_room=(2, 4), gap_m=0.7, round_objects=(2, 4), free_walls=(1, 1),
                      recesses=(1, 3), people=(2, 3), agvs=(1, 1), non_yielding_share=0.5, waypoints=(6, 8),
                      room_waypoints=(2, 3), max_route_m=60.0),
}
