"""
Simulated world, waypoint guidance and closed loop (use afnav.world).
"""
from __future__ import annotations
import afnav._core
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AGENT_SERIES', 'AgentSpec', 'GuidanceParams', 'LoopParams', 'RUN_SERIES', 'RobotParams', 'SensorFault', 'StartZone', 'WaypointGuidance', 'World', 'WorldSpec', 'draw_start_pose', 'run_closed_loop']
class RobotParams:
    """
    Differential-drive robot: a disc with speed, turn-rate and acceleration limits.
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def accel_max_m_s2(self) -> float:
        ...
    @accel_max_m_s2.setter
    def accel_max_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_accel_max_rad_s2(self) -> float:
        ...
    @angular_accel_max_rad_s2.setter
    def angular_accel_max_rad_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass_kg(self) -> float:
        ...
    @mass_kg.setter
    def mass_kg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_max_rad_s(self) -> float:
        ...
    @omega_max_rad_s.setter
    def omega_max_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_max_m_s(self) -> float:
        ...
    @v_max_m_s.setter
    def v_max_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_min_m_s(self) -> float:
        ...
    @v_min_m_s.setter
    def v_min_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StartZone:
    """
    Rectangle [m] and heading range [rad] the start pose is drawn from.
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def heading_max_rad(self) -> float:
        ...
    @heading_max_rad.setter
    def heading_max_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heading_min_rad(self) -> float:
        ...
    @heading_min_rad.setter
    def heading_min_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_clearance_m(self) -> float:
        ...
    @min_clearance_m.setter
    def min_clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_max_m(self) -> float:
        ...
    @x_max_m.setter
    def x_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_min_m(self) -> float:
        ...
    @x_min_m.setter
    def x_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_max_m(self) -> float:
        ...
    @y_max_m.setter
    def y_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_min_m(self) -> float:
        ...
    @y_min_m.setter
    def y_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class GuidanceParams:
    """
    Waypoint guidance (Aicardi et al. 1995, h = 0) and its limits.
    """
    detour_follows_slide: bool
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def accel_max_m_s2(self) -> float:
        ...
    @accel_max_m_s2.setter
    def accel_max_m_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def acceptance_radius_m(self) -> float:
        ...
    @acceptance_radius_m.setter
    def acceptance_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_accel_max_rad_s2(self) -> float:
        ...
    @angular_accel_max_rad_s2.setter
    def angular_accel_max_rad_s2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detour_after_s(self) -> float:
        ...
    @detour_after_s.setter
    def detour_after_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detour_angle_rad(self) -> float:
        ...
    @detour_angle_rad.setter
    def detour_angle_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detour_max_s(self) -> float:
        ...
    @detour_max_s.setter
    def detour_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def detour_progress_m(self) -> float:
        ...
    @detour_progress_m.setter
    def detour_progress_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma_1_s(self) -> float:
        ...
    @gamma_1_s.setter
    def gamma_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_1_s(self) -> float:
        ...
    @k_1_s.setter
    def k_1_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_max_rad_s(self) -> float:
        ...
    @omega_max_rad_s.setter
    def omega_max_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_half_width_m(self) -> float:
        ...
    @slide_half_width_m.setter
    def slide_half_width_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_look_ahead_m(self) -> float:
        ...
    @slide_look_ahead_m.setter
    def slide_look_ahead_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_step_rad(self) -> float:
        ...
    @slide_step_rad.setter
    def slide_step_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_switch_margin_rad(self) -> float:
        ...
    @slide_switch_margin_rad.setter
    def slide_switch_margin_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_in_place_rad(self) -> float:
        ...
    @turn_in_place_rad.setter
    def turn_in_place_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_stall_exit_rad(self) -> float:
        ...
    @turn_stall_exit_rad.setter
    def turn_stall_exit_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_stall_max_s(self) -> float:
        ...
    @turn_stall_max_s.setter
    def turn_stall_max_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_stall_rate_rad_s(self) -> float:
        ...
    @turn_stall_rate_rad_s.setter
    def turn_stall_rate_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_stall_s(self) -> float:
        ...
    @turn_stall_s.setter
    def turn_stall_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_stall_speed_m_s(self) -> float:
        ...
    @turn_stall_speed_m_s.setter
    def turn_stall_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_max_m_s(self) -> float:
        ...
    @v_max_m_s.setter
    def v_max_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class WaypointGuidance:
    def __init__(self, waypoints_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], params: GuidanceParams = ...) -> None:
        ...
    def reset(self) -> None:
        ...
    def step(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex, heading_rad: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, obstacles_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None) -> tuple[float, float, int, bool, int, int]:
        """
        One tick: (V_i [m/s], omega_i [rad/s], waypoint index, finished, detour side, slide side; sides 0 none, +1 left, -1 right). obstacles_m: (n, 2) robot-frame obstacle points [m] to slide round (slide_look_ahead_m > 0).
        """
    @property
    def finished(self) -> bool:
        ...
class LoopParams:
    """
    Tick, physics substeps, timeout, stop on collision, energyscape recording.
    """
    stop_on_collision: bool
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def odometry(self) -> bool:
        """
        Hand the policy the robot's measured motion each tick (the echo memory follows it).
        """
    @odometry.setter
    def odometry(self, arg0: bool) -> None:
        ...
    @property
    def physics_substeps(self) -> int:
        ...
    @physics_substeps.setter
    def physics_substeps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def record_every_ticks(self) -> int:
        ...
    @record_every_ticks.setter
    def record_every_ticks(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def record_obstacle_points(self) -> bool:
        """
        Keep every tick's obstacle points the guidance slides on (the echo memory).
        """
    @record_obstacle_points.setter
    def record_obstacle_points(self, arg0: bool) -> None:
        ...
    @property
    def record_range_pool(self) -> int:
        ...
    @record_range_pool.setter
    def record_range_pool(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def render_only_read_cells(self) -> bool:
        """
        Render only the cells the controller reads (recorded ticks in full); same run either way.
        """
    @render_only_read_cells.setter
    def render_only_read_cells(self, arg0: bool) -> None:
        ...
    @property
    def tick_s(self) -> float:
        ...
    @tick_s.setter
    def tick_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def timeout_s(self) -> float:
        ...
    @timeout_s.setter
    def timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SensorFault:
    """
    A sensor fault from from_s to to_s: dead, nan, stale, noise (x factor) or delay (delay_ticks).
    """
    MAX_DELAY_TICKS: typing.ClassVar[int] = 100
    def __init__(self, sensor: typing.SupportsInt | typing.SupportsIndex, kind: str, from_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, to_s: typing.SupportsFloat | typing.SupportsIndex = ..., factor: typing.SupportsFloat | typing.SupportsIndex = 1.0, delay_ticks: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def active(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        Active at the tick that starts at t_s.
        """
    @property
    def delay_ticks(self) -> int:
        ...
    @property
    def factor(self) -> float:
        ...
    @property
    def from_s(self) -> float:
        ...
    @property
    def kind(self) -> str:
        ...
    @property
    def sensor(self) -> int:
        ...
    @property
    def to_s(self) -> float:
        ...
class AgentSpec:
    """
    A person (circle) or AGV (box) walking its own waypoint loop.
    """
    DEFAULTS: typing.ClassVar[dict] = {'speed_m_s': 1.0, 'radius_m': 0.25, 'length_m': 0.8, 'width_m': 0.5, 'turn_rate_rad_s': 3.0, 'start_delay_s': 0.0, 'loop': True, 'reflectivity': 1.0, 'yield_distance_m': 0.5, 'yield_side_margin_m': 0.15, 'yield_patience_s': 3.0, 'sidestep_max_m': 1.0}
    def __init__(self, label: str, shape: str, waypoints_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], speed_m_s: typing.SupportsFloat | typing.SupportsIndex = 1.0, radius_m: typing.SupportsFloat | typing.SupportsIndex = 0.25, length_m: typing.SupportsFloat | typing.SupportsIndex = 0.8, width_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, turn_rate_rad_s: typing.SupportsFloat | typing.SupportsIndex = 3.0, start_delay_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, loop: bool = True, reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, yield_distance_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, yield_side_margin_m: typing.SupportsFloat | typing.SupportsIndex = 0.15, yield_patience_s: typing.SupportsFloat | typing.SupportsIndex = 3.0, sidestep_max_m: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    @property
    def label(self) -> str:
        ...
    @property
    def length_m(self) -> float:
        ...
    @property
    def loop(self) -> bool:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @property
    def reflectivity(self) -> float:
        ...
    @property
    def shape(self) -> str:
        ...
    @property
    def sidestep_max_m(self) -> float:
        ...
    @property
    def speed_m_s(self) -> float:
        ...
    @property
    def start_delay_s(self) -> float:
        ...
    @property
    def turn_rate_rad_s(self) -> float:
        ...
    @property
    def waypoints_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def width_m(self) -> float:
        ...
    @property
    def yield_distance_m(self) -> float:
        ...
    @property
    def yield_patience_s(self) -> float:
        ...
    @property
    def yield_side_margin_m(self) -> float:
        ...
class WorldSpec:
    """
    Static walls (segments), circles and moving agents, world frame [m].
    """
    CIRCLE_DEFAULTS: typing.ClassVar[dict] = {'reflectivity': 1.0}
    WALL_DEFAULTS: typing.ClassVar[dict] = {'reflectivity': 1.0, 'roughness': 1.0}
    def __init__(self) -> None:
        ...
    def add_agent(self, agent: AgentSpec) -> None:
        ...
    def add_box(self, center_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], length_m: typing.SupportsFloat | typing.SupportsIndex, width_m: typing.SupportsFloat | typing.SupportsIndex, heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, label: str = 'box', reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, roughness: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def add_circle(self, center_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], radius_m: typing.SupportsFloat | typing.SupportsIndex, label: str = 'circle', reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def add_polygon(self, vertices_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], label: str = 'polygon', reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, roughness: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def add_thick_wall(self, a_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], b_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], thickness_m: typing.SupportsFloat | typing.SupportsIndex, label: str = 'single wall', reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, roughness: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def add_wall(self, a_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], b_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], label: str = 'wall', reflectivity: typing.SupportsFloat | typing.SupportsIndex = 1.0, roughness: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def agents(self) -> list[AgentSpec]:
        ...
    @property
    def circle_labels(self) -> list[str]:
        ...
    @property
    def circles_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Circles as rows (cx, cy, r) [m].
        """
    @property
    def wall_labels(self) -> list[str]:
        ...
    @property
    def walls_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Walls as rows (ax, ay, bx, by) [m].
        """
class World:
    """
    Box2D world with a dynamic robot disc, kinematic agents, collisions and clearance.
    """
    def __init__(self, spec: WorldSpec, robot: RobotParams = ..., x_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, y_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, heading_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, physics_dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> None:
        ...
    def scene_arrays(self) -> dict:
        """
        What the sonars see now: segments (n, 4) and circles (n, 3) [m].
        """
    def step(self, v_m_s: typing.SupportsFloat | typing.SupportsIndex, omega_rad_s: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Drive the command (within the robot's limits) for `steps` physics steps.
        """
    @property
    def agent_poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Rows (x, y, heading) of every agent.
        """
    @property
    def clearance_m(self) -> float:
        ...
    @property
    def collisions(self) -> list:
        ...
    @property
    def drive(self) -> tuple[float, float]:
        """
        (V [m/s], omega [rad/s]) after the limits.
        """
    @property
    def in_contact(self) -> bool:
        ...
    @property
    def pose(self) -> tuple[float, float, float]:
        """
        (x [m], y [m], heading [rad]) of the robot.
        """
    @property
    def time_s(self) -> float:
        ...
def _fuzz_controller(seed: typing.SupportsInt | typing.SupportsIndex, ticks: typing.SupportsInt | typing.SupportsIndex, ticks_per_config: typing.SupportsInt | typing.SupportsIndex = 200) -> dict:
    """
    afnav bench fuzz: a randomised run of LayeredController.step (sim/fuzz/controller_fuzz.hpp); counts.
    """
def draw_start_pose(zone: StartZone, world: ..., robot_radius_m: typing.SupportsFloat | typing.SupportsIndex, seed: typing.SupportsInt | typing.SupportsIndex) -> tuple[float, float, float]:
    ...
def run_closed_loop(world: WorldSpec, robot: RobotParams, start_zone: StartZone, waypoints_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], guidance: GuidanceParams, sensors: collections.abc.Sequence[afnav._core.SensorMount], loop: LoopParams, seed: typing.SupportsInt | typing.SupportsIndex, reactive: bool = True, sonar_mode: str = 'full', mic_csv: str = '', sonar: typing.Any = None, controller: typing.Any = None, faults: collections.abc.Sequence[SensorFault] = [], route_costs: typing.Any = None, route_origin_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], route_cell_m: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> dict:
    """
    One closed-loop run in C++ (the GIL is released). route_costs: the static map's route cost grid (afnav.floors.grid.Grid.costs, cells of route_cell_m [m] from route_origin_m) for planned guidance; None: the waypoint guidance alone. faults: SensorFaults of the sensors (ignored with reactive=False). reactive=False: the guidance input alone (no sonar). Otherwise every sensor's energyscape comes from the eRTIS simulator (sonar_mode 'full' or 'fast'; `sonar` a bound ErtisSimulator, or None to build the default one with the microphone file mic_csv) and the layered controller (`controller`, or None for default parameters) commands the robot. Returns a dict of per-tick arrays, collisions, reached waypoints and the outcome.
    """
AGENT_SERIES: tuple = ('agent_x_m', 'agent_y_m', 'agent_heading_rad', 'agent_memory_gap_m', 'agent_seen_gap_m', 'agent_memory_clearance_m')
RUN_SERIES: tuple = ('t_s', 'x_m', 'y_m', 'heading_rad', 'v_m_s', 'omega_rad_s', 'v_cmd_m_s', 'omega_cmd_rad_s', 'v_in_m_s', 'omega_in_rad_s', 'layer_id', 'waypoint_index', 'detour_side', 'slide_side', 'stalled_turn', 'arc_guarded', 'sensors_used', 'clearance_m')
