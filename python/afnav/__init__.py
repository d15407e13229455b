"""afnav: adaptive acoustic-flow navigation with in-air 3D imaging sonar.

Frames (everywhere): robot x forward, y left, z up; omega > 0 turns left. A sensor mount
(alpha, beta, l) sits at l (cos alpha, sin alpha) and looks along delta = alpha + beta; its polar
image (r, theta) has theta from boresight, positive to the left.
"""

from __future__ import annotations

import os as _os

# A development build outside a wheel puts _core in <build>/afnav_core (see bindings/CMakeLists.txt).
if _os.environ.get("AFNAV_CORE_DIR"):
    __path__.insert(0, _os.environ["AFNAV_CORE_DIR"])  # noqa: F821 (package __path__)

from . import _core  # noqa: E402
from ._core import (  # noqa: E402
    Disc,
    LateralLine,
    PolarGrid,
    Rectangle,
    Region,
    Sector,
    SensorMount,
    Trapezoid,
)
from . import flow, layouts  # noqa: E402
from .masks import ternary_mask  # noqa: E402

_LAZY_MODULES = {"sonar", "control", "world", "scenario", "experiment", "plots", "bench", "commands", "export",
                 "recordings"}


def __getattr__(name: str):
    # Heavier parts load on first use: afnav.sonar, afnav.control, afnav.run_scenario, ...
    import importlib

    if name in _LAZY_MODULES:
        return importlib.import_module(f"{__name__}.{name}")
    if name == "run_scenario":
        return importlib.import_module(f"{__name__}.scenario").run_scenario
    raise AttributeError(f"module 'afnav' has no attribute {name!r}")


__all__ = [
    "run_scenario",
    "Disc",
    "LateralLine",
    "PolarGrid",
    "Rectangle",
    "Region",
    "Sector",
    "SensorMount",
    "Trapezoid",
    "flow",
    "layouts",
    "ternary_mask",
]
