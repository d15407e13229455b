"""The paper's layered controller (CA > OA > RCF > AFF > input) over any sensor layout.

The C++ core (``afnav::LayeredController``) does the work; this module converts at the boundary:
numpy energyscapes in, a small :class:`StepResult` out. Units: metres, seconds, radians; energy in
the amplitude scale of docs/controller.md (an ideal unit reflector at 1 m peaks at 1.0).
Signs: robot x forward, y left; omega > 0 turns left; d > 0 is a wall on the left.

Example::

    from afnav import control, layouts
    ctrl = control.LayeredController(layout=layouts.load("2"))
    result = ctrl.step(energyscapes=[e0, e1, None], v_in_m_s=0.3, omega_in_rad_s=0.0)
    result.v_m_s, result.omega_rad_s, result.layer
"""

from __future__ import annotations

import math
import numbers
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Sequence

import numpy as np

from . import _core

_k = _core.control

ControllerParams = _k.ControllerParams
ControllerRegions = _k.ControllerRegions
RegionGeometry = _k.RegionGeometry
RobotLimits = _k.RobotLimits
CollisionAvoidanceParams = _k.CollisionAvoidanceParams
ObstacleAvoidanceParams = _k.ObstacleAvoidanceParams
ReactiveCorridorParams = _k.ReactiveCorridorParams
FlowFollowingParams = _k.FlowFollowingParams
default_regions = _k.default_regions

_PRESET = "controller.toml"
_SECTIONS = ("limits", "ca", "oa", "rcf", "aff", "memory", "guard", "geometry")
_TOP_LEVEL = ("clutter_floor", "stop_when_blind", "steering_full_speed_m_s")


def fields(obj) -> list[str]:
    """The data fields of a C++ parameter struct (its read/write attributes)."""
    return [n for n in dir(obj) if not n.startswith("_")
            and isinstance(attr := getattr(type(obj), n, None), property) and attr.fset is not None]


def params_to_dict(params: ControllerParams) -> dict:
    """The parameters (without custom regions) as a dict of sections, the shape of controller.toml."""
    out = {k: getattr(params, k) for k in _TOP_LEVEL}
    for s in _SECTIONS:
        sub = getattr(params, s)
        out[s] = {f: getattr(sub, f) for f in fields(sub)}
    return out


def params_from_dict(table: dict, where: str = "controller parameters") -> ControllerParams:
    """ControllerParams from a dict of the controller.toml shape; missing keys keep their defaults,
    unknown keys and wrong types raise ValueError naming ``where`` and the key."""
    params = ControllerParams()
    for key, value in table.items():
        if key in _SECTIONS:
            if not isinstance(value, dict):
                raise ValueError(f"{where}: [{key}] must be a table, got {value!r}")
            sub = getattr(params, key)
            known = fields(sub)
            for name, v in value.items():
                if name not in known:
                    raise ValueError(f"{where}: {key}.{name}: unknown (known: {', '.join(known)})")
                _set(sub, name, v, f"{where}: {key}.{name}")
            setattr(params, key, sub)
        elif key in _TOP_LEVEL:
            _set(params, key, value, f"{where}: {key}")
        else:
            raise ValueError(f"{where}: {key}: unknown (known: {', '.join(_TOP_LEVEL + _SECTIONS)})")
    try:
        params.validate()
    except ValueError as e:
        raise ValueError(f"{where}: {e}") from None
    return params


def _set(obj, name: str, value, where: str) -> None:
    current = getattr(obj, name)
    if isinstance(current, list):  # a list of numbers (memory.sidelobe_envelope)
        if isinstance(value, np.ndarray):
            value = value.tolist()
        bad = (not isinstance(value, (list, tuple)) or
               any(isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real) for v in value))
        if bad:
            text = repr(value) if len(repr(value)) <= 80 else repr(value)[:77] + "..."
            raise ValueError(f"{where} = {text}: must be a list of numbers")
        setattr(obj, name, [float(v) for v in value])
        return
    if isinstance(current, bool):
        if not isinstance(value, bool):
            raise ValueError(f"{where} = {value!r}: must be true or false")
    elif isinstance(current, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{where} = {value!r}: must be an integer")
    elif isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where} = {value!r}: must be a number")
    setattr(obj, name, type(current)(value))


def load_params(path: str | Path | None = None) -> ControllerParams:
    """Controller parameters from a TOML file of the shape of the shipped
    ``afnav/presets/controller.toml`` (the defaults, used when ``path`` is None)."""
    if path is None:
        with resources.files("afnav.presets").joinpath(_PRESET).open("rb") as fh:
            return params_from_dict(tomllib.load(fh), f"afnav/presets/{_PRESET}")
    with open(path, "rb") as fh:
        return params_from_dict(tomllib.load(fh), str(path))


@dataclass(frozen=True)
class LayerState:
    """One region layer's activation and sums, fused over the sensors used."""
    active: bool            # peak > the layer's threshold
    peak: float             # largest cell amplitude in the region
    sum: float              # sum E |M|
    signed_sum: float       # sum E M (+ left)
    signed_inv_r2: float    # sum E M / r^2 [1/m^2]
    cells: int              # mask cells read
    sanitised: int          # of those, negative or above the cap (clamped)
    remembered: int = 0     # echoes from the echo memory counted in


@dataclass(frozen=True)
class StepResult:
    """One tick: the command, the layer that acted and its diagnostics."""
    v_m_s: float                    # commanded linear velocity [m/s]
    omega_rad_s: float              # commanded angular velocity [rad/s], + left
    layer: str                      # input, collision_avoidance, obstacle_avoidance, reactive_corridor,
                                    # flow_single_wall, flow_corridor or blind
    status: str                     # ok, degraded (some sensors missing, stale or invalid) or blind
    layers: dict                    # "ca", "ca_rear", "oa", "rcf" -> LayerState
    gamma: np.ndarray               # fused Gamma(d) [amplitude sqrt(m)]
    lateral_distances_m: np.ndarray  # the d of gamma [m], ascending (right < 0 < left)
    d_s_m: float | None             # followed wall (single-wall law), signed [m]
    d_p_m: float | None             # previous wall distance the law used [m]
    d_l_m: float | None             # corridor: distance to the left wall [m]
    d_r_m: float | None             # corridor: distance to the right wall [m]
    peak_left: tuple | None         # (d_m, gamma) of the best Gamma peak on the left
    peak_right: tuple | None        # (d_m, gamma) on the right
    ca_consecutive: int             # consecutive CA ticks, this one included
    ca_turn_sign: int               # CA's turn direction (+1 left, -1 right), 0 when idle
    sensors_used: tuple             # indices of the sensors that contributed
    n_sensors_missing: int          # not used: missing, stale or invalid
    sanitised_cells: int            # masked cell reads of the used frames that were negative or above the cap
    input_sanitised: bool           # v_in or omega_in was not finite (used as 0)
    remembered_echoes: int          # echoes the echo memory holds after this tick (0: memory off)
    v_limited: bool                 # the layer's V was clamped into [v_min, v_max]
    omega_limited: bool             # the layer's |omega| was clamped to omega_max
    arc_guarded: bool               # the arc guard lowered V (docs/controller.md "The arc guard")
    v_unguarded_m_s: float          # V before the arc guard [m/s]
    sensor_state: tuple = ()        # per sensor: "used", "missing", "stale" or "invalid"
    sensors_invalid: tuple = ()     # indices of the sensors whose frame was invalid (NaN or inf in a cell read)
    non_finite_cells: int = 0       # NaN or infinite cells among those read, over the invalid frames
    negative_cells: int = 0         # negative cells among those read of the used frames (read as 0)


def _layer_state(report) -> LayerState:
    s = report.sums
    return LayerState(report.active, s.peak, s.sum, s.signed_sum, s.signed_inv_r2, s.cells, s.sanitised, s.remembered)


def _peak(p):
    return (p.d_m, p.gamma) if p.found else None


class LayeredController:
    """The layered controller for one sensor layout.

    ``layout``: a list of :class:`afnav.SensorMount`, or a layout name ("1".."10", see
    :mod:`afnav.layouts`); ``grid``: the energyscapes' :class:`afnav.PolarGrid` (default 1181 x 181,
    0.5..5 m, -90..90 deg); ``params``: :class:`ControllerParams`, a dict of the controller.toml
    shape, a TOML path, or None for the defaults. Masks are precomputed here; invalid arguments
    raise ValueError naming the field and value.
    """

    def __init__(self, layout, grid=None, params=None):
        from . import layouts as _layouts

        if isinstance(layout, (str, int)):
            layout = _layouts.load(layout)
        if isinstance(params, dict):
            params = params_from_dict(params)
        elif isinstance(params, (str, Path)):
            params = load_params(params)
        elif params is None:
            params = ControllerParams()
        self._c = _k.LayeredController(layout=list(layout), grid=grid if grid is not None else _core.PolarGrid(),
                                       params=params)
        self._d = self._c.lateral_distances_m
        self._d.setflags(write=False)

    def step(self, energyscapes: Sequence, v_in_m_s: float, omega_in_rad_s: float) -> StepResult:
        """One tick. ``energyscapes``: one entry per sensor, each a (n_ranges, n_azimuths) array
        (converted to float32) or None when that sensor is missing this tick. ``v_in_m_s`` [m/s] and
        ``omega_in_rad_s`` [rad/s] are the input velocities (non-finite values count as 0).
        A frame with a NaN or infinite value in a cell the tick reads is invalid: that sensor counts
        as missing this tick (``sensor_state``, ``sensors_invalid``; no sensor left: ``blind``).
        Negative cells count as 0, cells above 1000 (the energy cap) as 1000."""
        o = self._c.step(energyscapes=list(energyscapes), v_in_m_s=float(v_in_m_s),
                         omega_in_rad_s=float(omega_in_rad_s))
        return StepResult(
            v_m_s=o.v_m_s, omega_rad_s=o.omega_rad_s, layer=o.layer.name, status=o.status.name,
            layers={"ca": _layer_state(o.ca), "ca_rear": _layer_state(o.ca_rear), "oa": _layer_state(o.oa),
                    "rcf": _layer_state(o.rcf)},
            gamma=o.gamma, lateral_distances_m=self._d,
            d_s_m=o.d_s_m if o.has_d_s else None, d_p_m=o.d_p_m if o.has_d_p else None,
            d_l_m=o.d_l_m if o.has_corridor else None, d_r_m=o.d_r_m if o.has_corridor else None,
            peak_left=_peak(o.peak_left), peak_right=_peak(o.peak_right),
            ca_consecutive=o.ca_consecutive, ca_turn_sign=o.ca_turn_sign,
            sensors_used=tuple(j for j in range(self._c.sensor_count) if o.sensors_used >> j & 1),
            n_sensors_missing=o.n_sensors_missing, sanitised_cells=o.sanitised_cells,
            input_sanitised=o.input_sanitised, v_limited=o.v_limited, omega_limited=o.omega_limited,
            remembered_echoes=o.remembered_echoes, arc_guarded=o.arc_guarded, v_unguarded_m_s=o.v_unguarded_m_s,
            sensor_state=tuple(st.name for st in o.sensor_state),
            sensors_invalid=tuple(j for j in range(self._c.sensor_count) if o.sensors_invalid >> j & 1),
            non_finite_cells=o.non_finite_cells, negative_cells=o.negative_cells)

    def mark_stale(self, sensor: int, stale: bool = True) -> None:
        """Ignore sensor ``sensor`` (index into the layout) from now on, or use it again."""
        if not self._c.set_stale(sensor=int(sensor), stale=bool(stale)):
            raise ValueError(f"mark_stale: sensor = {sensor} out of range [0, {self._c.sensor_count})")

    def is_stale(self, sensor: int) -> bool:
        """Whether sensor ``sensor`` is marked stale."""
        return self._c.stale(sensor=int(sensor))

    def set_odometry(self, v_m_s: float, omega_rad_s: float) -> None:
        """The robot's measured motion since the last step (wheel odometry): the next step moves the
        echo memory by it instead of by the last command. Used once; non-finite values are ignored."""
        self._c.set_odometry(v_m_s=float(v_m_s), omega_rad_s=float(omega_rad_s))

    def reset(self) -> None:
        """Forget the CA count and direction and the previous wall distance d_p (stale marks stay)."""
        self._c.reset()

    @property
    def sensor_count(self) -> int:
        return self._c.sensor_count

    @property
    def layout(self) -> list:
        return list(self._c.layout)

    @property
    def grid(self):
        return self._c.grid

    @property
    def params(self) -> ControllerParams:
        """A copy of the parameters in use."""
        return self._c.params

    @property
    def lateral_distances_m(self) -> np.ndarray:
        """The AFF lateral distances d [m], ascending: right side (< 0), then left (> 0)."""
        return self._d

    def remembered_echoes(self) -> np.ndarray:
        """The echo memory after the last tick (docs/controller.md "Echo memory"): an (n, 4) array of
        rows x_m, y_m (robot frame, at the last tick's pose), amplitude, age_s."""
        return self._c.remembered_echoes()

    @property
    def ca_consecutive(self) -> int:
        return self._c.ca_consecutive

    @property
    def previous_wall_m(self) -> float | None:
        """d_p [m], the wall the single-wall law followed last tick, or None."""
        return self._c.previous_wall_m if self._c.has_previous_wall else None

    def mask_statistics(self, sensor: int) -> dict:
        """Cells and runs of sensor ``sensor``'s precomputed masks (where a tick's time goes)."""
        return self._c.mask_statistics(sensor=int(sensor))

    def bench(self, energyscapes: Sequence, n_ticks: int = 1000, v_in_m_s: float = 0.2,
              omega_in_rad_s: float = 0.0) -> dict:
        """Time ``n_ticks`` ticks on the same energyscapes (C++ loop, GIL released): a dict with
        ``tick_us`` (array, wall time per tick [us]) and the mean time of the parts
        ``regions_us``, ``lines_us``, ``decide_us`` [us]."""
        return self._c._bench(energyscapes=list(energyscapes), v_in_m_s=v_in_m_s, omega_in_rad_s=omega_in_rad_s,
                              n_ticks=int(n_ticks))


def point_scene(mount, reflectors, grid=None, sigma_r_m: float = 0.015, sigma_theta_rad: float = math.radians(2.0),
                noise_floor: float = 0.0, seed: int = 0) -> np.ndarray:
    """A hand-built energyscape for tests and figures: Gaussian blobs at the sensor-polar position
    of point reflectors ``[(x_m, y_m, strength), ...]`` given in the robot frame, amplitude
    strength / R^2 (an ideal unit reflector at 1 m peaks at 1.0), plus uniform noise in
    [0, 2 noise_floor]. Not a sonar model: independent truth for the controller."""
    grid = grid if grid is not None else _core.PolarGrid()
    r_bins, az = grid.ranges_m, grid.azimuths_rad
    rng = np.random.default_rng(seed)
    e = (rng.uniform(0.0, 2.0 * noise_floor, size=grid.shape) if noise_floor > 0
         else np.zeros(grid.shape)).astype(np.float64)
    c, s = math.cos(mount.delta_rad), math.sin(mount.delta_rad)
    px, py = mount.position_m
    for x, y, strength in reflectors:
        dx, dy = x - px, y - py
        xs, ys = c * dx + s * dy, -s * dx + c * dy
        r, th = math.hypot(xs, ys), math.atan2(ys, xs)
        if abs(th) > math.pi / 2 or r < 0.05:
            continue
        ri = np.abs(r_bins - r) <= 4 * sigma_r_m
        ki = np.abs(az - th) <= 4 * sigma_theta_rad
        if not ri.any() or not ki.any():
            continue
        gr = np.exp(-0.5 * ((r_bins[ri] - r) / sigma_r_m) ** 2)
        gt = np.exp(-0.5 * ((az[ki] - th) / sigma_theta_rad) ** 2)
        e[np.ix_(ri, ki)] += strength / r**2 * np.outer(gr, gt)
    return e.astype(np.float32)


def wall_reflectors(d_m: float, strength: float = 0.05, x_min_m: float = -3.0, x_max_m: float = 5.5,
                    spacing_m: float = 0.02) -> list:
    """Point reflectors every ``spacing_m`` along the wall y = ``d_m`` [m] (robot frame)."""
    n = int(math.floor((x_max_m - x_min_m) / spacing_m + 1e-9)) + 1
    return [(x_min_m + i * spacing_m, d_m, strength) for i in range(n)]


__all__ = [
    "CollisionAvoidanceParams", "ControllerParams", "ControllerRegions", "FlowFollowingParams", "LayerState",
    "LayeredController", "ObstacleAvoidanceParams", "ReactiveCorridorParams", "RegionGeometry", "RobotLimits",
    "StepResult", "default_regions", "load_params", "params_from_dict", "params_to_dict", "point_scene",
    "wall_reflectors",
]
