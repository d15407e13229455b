"""Floors for the scenario suite: generated indoor floors, imported ROS map_server floor plans,
and the checks that a floor's task is possible.

- ``generate.generate(seed, difficulty)`` / ``generate.to_toml``: a procedurally generated floor
  as a scenario (``afnav scenario generate``);
- ``feasibility.check(scenario)``: start zone, waypoints and agents' paths clear of the static map,
  a route for the robot's disc between consecutive waypoints, and the floor's measured difficulty
  (``difficulty.py``, after the BARN benchmark's metrics);
- ``rosmap`` and ``import_map``: ROS map_server maps (YAML + PGM/PNG) read, written, and turned
  into scenario walls (``afnav scenario import-map``).

docs/suite.md describes how floors are made and measured.
"""
