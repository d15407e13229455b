"""Scenario files (TOML) and ``run_scenario``: one seeded closed-loop run, in C++.

A scenario names the world (walls, corridors with doors, free-standing walls, boxes, polygons,
circles), the moving agents, the start zone (the start pose is drawn from the run's seed), the
waypoints, the robot, the sensor layout (a Table I name or explicit mounts), and the guidance, run,
sonar and controller parameters. The format is in docs/world.md. Every error names the file, the key
path and the bad value: ``ScenarioError: corridor.toml: world.corridors[0].width_m = -2: must be > 0``.

``run_scenario(scenario, seed=...)`` takes a path, the name of a shipped scenario
(``afnav.scenario.names()``) or a loaded ``Scenario``; the result is a ``RunResult`` of numpy arrays
(picklable, so it crosses process boundaries). The same seed gives bit-identical results.
"""

from .. import world as _world  # noqa: F401  (tests run afnav.scenario._world.run_closed_loop)
from .faults import FAULT_KINDS
from .load import load_scenario, names, parse_scenario
from .overrides import apply_overrides, parse_override
from .reader import ScenarioError
from .run import AGENT_SERIES, LAYER_NAMES, RUN_SERIES, RunResult, run_scenario
from .spec import _TOP_KEYS, GUIDANCE_TURN_SHARE, Scenario  # noqa: F401

# The per-process caches and the parts run_scenario builds, for tests and benches that look inside.
from .run import _controller_prototype, _mic_csv, _reactive_parts, _simulator, _with_sidelobe_envelope  # noqa: F401,E402

__all__ = ["AGENT_SERIES", "FAULT_KINDS", "GUIDANCE_TURN_SHARE", "LAYER_NAMES", "RUN_SERIES", "RunResult",
           "Scenario", "ScenarioError", "apply_overrides", "load_scenario", "names", "parse_override",
           "parse_scenario", "run_scenario"]
