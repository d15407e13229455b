"""
Layered controller (C++ core; use afnav.control).
"""
from __future__ import annotations
import afnav._core
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ActiveLayer', 'ArcGuardParams', 'CollisionAvoidanceParams', 'ControllerOutput', 'ControllerParams', 'ControllerRegions', 'EchoMemoryParams', 'FlowFollowingParams', 'LayerReport', 'LayeredController', 'MAX_LATERAL_DISTANCES', 'MAX_SENSORS', 'ObstacleAvoidanceParams', 'ReactiveCorridorParams', 'RegionGeometry', 'RegionSums', 'RobotLimits', 'SIDELOBE_ENVELOPE_STEP', 'SensorState', 'StepStatus', 'WallPeak', 'default_regions', 'free_arc_length']
class RobotLimits:
    """
    Command limits; every output is clamped into them.
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def omega_max_rad_s(self) -> float:
        """
        |omega| limit [rad/s]
        """
    @omega_max_rad_s.setter
    def omega_max_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_max_m_s(self) -> float:
        """
        top linear velocity [m/s]
        """
    @v_max_m_s.setter
    def v_max_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_min_m_s(self) -> float:
        """
        most negative linear velocity, CA's reversing speed [m/s]
        """
    @v_min_m_s.setter
    def v_min_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CollisionAvoidanceParams:
    """
    CA layer (paper Eq. 12).
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def omega_rad_s(self) -> float:
        """
        fixed rotation rate [rad/s]
        """
    @omega_rad_s.setter
    def omega_rad_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rear_guard(self) -> bool:
        """
        no reversing while the rear CA region is occupied [on/off]
        """
    @rear_guard.setter
    def rear_guard(self, arg0: bool) -> None:
        ...
    @property
    def reverse_after_ticks(self) -> int:
        """
        consecutive CA ticks before reversing [ticks]
        """
    @reverse_after_ticks.setter
    def reverse_after_ticks(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold(self) -> float:
        """
        T_CA: peak cell amplitude above the clutter floor [amplitude]
        """
    @threshold.setter
    def threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_toward_input(self) -> bool:
        """
        CA turns the way the input turns (when |omega_i| >= 0.05 rad/s) [on/off]
        """
    @turn_toward_input.setter
    def turn_toward_input(self, arg0: bool) -> None:
        ...
class ObstacleAvoidanceParams:
    """
    OA layer (paper Eq. 13).
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def lambda_rad_m2_s(self) -> float:
        """
        lambda_OA [rad m^2/s]
        """
    @lambda_rad_m2_s.setter
    def lambda_rad_m2_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_per_amplitude(self) -> float:
        """
        mu_OA [1/(amplitude x cell)]
        """
    @mu_per_amplitude.setter
    def mu_per_amplitude(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold(self) -> float:
        """
        T_OA: peak cell amplitude above the clutter floor [amplitude]
        """
    @threshold.setter
    def threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EchoMemoryParams:
    """
    Echo memory: obstacles seen, moved with the robot's motion, kept while unobservable.
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def approach_gain_exponent(self) -> float:
        """
        a remembered echo counts with its amplitude x (range seen / range now)^this [dimensionless]; 0: off
        """
    @approach_gain_exponent.setter
    def approach_gain_exponent(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ghost_margin(self) -> float:
        """
        > 0: an echo at most this x the sidelobes there is a ghost and not recorded [dimensionless]; 0: off
        """
    @ghost_margin.setter
    def ghost_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon_s(self) -> float:
        """
        an unobservable echo is kept at most this long [s]; 0: off
        """
    @horizon_s.setter
    def horizon_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_distance_m(self) -> float:
        """
        dropped beyond this distance from the centre [m]
        """
    @max_distance_m.setter
    def max_distance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def record_radius_m(self) -> float:
        """
        echoes this close to the centre and above T_OA are remembered [m]
        """
    @record_radius_m.setter
    def record_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sidelobe_envelope(self) -> list[float]:
        """
        the sonar's sidelobe envelope G(du) (odd length, step SIDELOBE_ENVELOPE_STEP in u; empty: no ghost test)
        """
    @sidelobe_envelope.setter
    def sidelobe_envelope(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tick_period_s(self) -> float:
        """
        time between ticks [s]
        """
    @tick_period_s.setter
    def tick_period_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ReactiveCorridorParams:
    """
    RCF layer (paper Eq. 14).
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def lambda_rad_m2_s(self) -> float:
        """
        lambda_RCF [rad m^2/s]
        """
    @lambda_rad_m2_s.setter
    def lambda_rad_m2_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold(self) -> float:
        """
        T_RCF: peak cell amplitude above the clutter floor [amplitude]
        """
    @threshold.setter
    def threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FlowFollowingParams:
    """
    AFF layer (paper Eqs. 15-17).
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def d_max_m(self) -> float:
        """
        farthest lateral distance [m]
        """
    @d_max_m.setter
    def d_max_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_min_m(self) -> float:
        """
        nearest lateral distance [m]
        """
    @d_min_m.setter
    def d_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_step_m(self) -> float:
        """
        spacing of lateral distances [m]
        """
    @d_step_m.setter
    def d_step_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lambda_rad_per_m_s(self) -> float:
        """
        lambda_AFF [rad/(m s)]
        """
    @lambda_rad_per_m_s.setter
    def lambda_rad_per_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lateral_distance_count(self) -> int:
        ...
    @property
    def max_wall_jump_m(self) -> float:
        """
        largest |d_s - d_p| the single-wall law uses [m]
        """
    @max_wall_jump_m.setter
    def max_wall_jump_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold_corridor(self) -> float:
        """
        T_AF,corr [amplitude sqrt(m)]
        """
    @threshold_corridor.setter
    def threshold_corridor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold_single(self) -> float:
        """
        T_AF,single [amplitude sqrt(m)]
        """
    @threshold_single.setter
    def threshold_single(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RegionGeometry:
    """
    The numbers the default control regions are built from [m].
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def ca_radius_m(self) -> float:
        """
        CA disc radius [m]
        """
    @ca_radius_m.setter
    def ca_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def clearance_m(self) -> float:
        """
        the swept lane's clearance each side of the robot [m]
        """
    @clearance_m.setter
    def clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def half_width_m(self) -> float:
        """
        the swept lane's half width [m]
        """
    @property
    def oa_length_m(self) -> float:
        """
        OA lane's reach ahead of the centre [m]
        """
    @oa_length_m.setter
    def oa_length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rcf_length_m(self) -> float:
        """
        RCF bands' reach ahead [m]
        """
    @rcf_length_m.setter
    def rcf_length_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rcf_outer_m(self) -> float:
        """
        RCF bands' outer edge |y| [m]
        """
    @rcf_outer_m.setter
    def rcf_outer_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rcf_x_min_m(self) -> float:
        """
        where the RCF bands start, 2 x radius [m]
        """
    @property
    def robot_radius_m(self) -> float:
        """
        the robot's radius [m]
        """
    @robot_radius_m.setter
    def robot_radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControllerRegions:
    """
    The control regions of CA, the CA rear guard, OA and RCF.
    """
    ca: afnav._core.Region
    ca_rear: afnav._core.Region
    oa: afnav._core.Region
    rcf: afnav._core.Region
    def __init__(self, ca: afnav._core.Region, ca_rear: afnav._core.Region, oa: afnav._core.Region, rcf: afnav._core.Region) -> None:
        ...
    def validate(self) -> None:
        ...
class ArcGuardParams:
    """
    Arc guard: V no larger than leaves horizon_s of the commanded arc free of obstacle points.
    """
    def __getstate__(self) -> bytes:
        ...
    def __init__(self) -> None:
        ...
    def __setstate__(self, arg0: bytes) -> None:
        ...
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def horizon_s(self) -> float:
        """
        V <= free arc length / this [s]; 0: off
        """
    @horizon_s.setter
    def horizon_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def margin_m(self) -> float:
        """
        clearance added to the robot's radius [m]
        """
    @margin_m.setter
    def margin_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControllerParams:
    """
    All parameters of the layered controller.
    """
    aff: FlowFollowingParams
    ca: CollisionAvoidanceParams
    geometry: RegionGeometry
    guard: ArcGuardParams
    limits: RobotLimits
    memory: EchoMemoryParams
    oa: ObstacleAvoidanceParams
    rcf: ReactiveCorridorParams
    def __init__(self) -> None:
        ...
    def regions(self) -> ControllerRegions:
        """
        The regions in effect.
        """
    def validate(self) -> None:
        """
        Throws ValueError naming the field and value.
        """
    @property
    def clutter_floor(self) -> float:
        """
        CA, OA and RCF count each cell's amplitude above this floor [amplitude]
        """
    @clutter_floor.setter
    def clutter_floor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def custom_regions(self) -> ControllerRegions | None:
        """
        replaces the default regions when set
        """
    @custom_regions.setter
    def custom_regions(self, arg0: ControllerRegions | None) -> None:
        ...
    @property
    def steering_full_speed_m_s(self) -> float:
        """
        OA, RCF, AFF-corridor steering x clamp(V_i / this, 0, 1): none when turning on the spot [m/s]; 0: always full
        """
    @steering_full_speed_m_s.setter
    def steering_full_speed_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_when_blind(self) -> bool:
        """
        no usable sensor: stop (else pass the input through) [on/off]
        """
    @stop_when_blind.setter
    def stop_when_blind(self, arg0: bool) -> None:
        ...
class ActiveLayer:
    """
    Members:
    
      input
    
      collision_avoidance
    
      obstacle_avoidance
    
      reactive_corridor
    
      flow_single_wall
    
      flow_corridor
    
      blind
    """
    __members__: typing.ClassVar[dict[str, ActiveLayer]]
    blind: typing.ClassVar[ActiveLayer]
    collision_avoidance: typing.ClassVar[ActiveLayer]
    flow_corridor: typing.ClassVar[ActiveLayer]
    flow_single_wall: typing.ClassVar[ActiveLayer]
    input: typing.ClassVar[ActiveLayer]
    obstacle_avoidance: typing.ClassVar[ActiveLayer]
    reactive_corridor: typing.ClassVar[ActiveLayer]
    @typing.overload
    def __eq__(self, other: ActiveLayer) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ActiveLayer) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class StepStatus:
    """
    Members:
    
      ok
    
      degraded
    
      blind
    """
    __members__: typing.ClassVar[dict[str, StepStatus]]
    blind: typing.ClassVar[StepStatus]
    degraded: typing.ClassVar[StepStatus]
    ok: typing.ClassVar[StepStatus]
    @typing.overload
    def __eq__(self, other: StepStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: StepStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SensorState:
    """
    What became of one sensor's frame in a tick.
    
    Members:
    
      used
    
      missing
    
      stale
    
      invalid
    """
    __members__: typing.ClassVar[dict[str, SensorState]]
    invalid: typing.ClassVar[SensorState]
    missing: typing.ClassVar[SensorState]
    stale: typing.ClassVar[SensorState]
    used: typing.ClassVar[SensorState]
    @typing.overload
    def __eq__(self, other: SensorState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SensorState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class RegionSums:
    """
    A region layer's sums, fused over the sensors used.
    """
    @property
    def cells(self) -> int:
        ...
    @property
    def peak(self) -> float:
        """
        largest cell amplitude
        """
    @property
    def remembered(self) -> int:
        """
        echoes from the echo memory counted in
        """
    @property
    def sanitised(self) -> int:
        ...
    @property
    def signed_inv_r2(self) -> float:
        """
        sum E M / r^2 [1/m^2]
        """
    @property
    def signed_sum(self) -> float:
        """
        sum E M (+ left)
        """
    @property
    def steering_ratio_per_m2(self) -> float:
        ...
    @property
    def sum(self) -> float:
        """
        sum E |M|
        """
class LayerReport:
    @property
    def active(self) -> bool:
        ...
    @property
    def sums(self) -> RegionSums:
        ...
class WallPeak:
    @property
    def d_m(self) -> float:
        ...
    @property
    def found(self) -> bool:
        ...
    @property
    def gamma(self) -> float:
        ...
    @property
    def index(self) -> int:
        ...
class ControllerOutput:
    """
    One tick's command and diagnostics.
    """
    @property
    def arc_guarded(self) -> bool:
        """
        the arc guard lowered V
        """
    @property
    def ca(self) -> LayerReport:
        ...
    @property
    def ca_consecutive(self) -> int:
        ...
    @property
    def ca_rear(self) -> LayerReport:
        ...
    @property
    def ca_turn_sign(self) -> int:
        ...
    @property
    def d_l_m(self) -> float:
        ...
    @property
    def d_p_m(self) -> float:
        ...
    @property
    def d_r_m(self) -> float:
        ...
    @property
    def d_s_m(self) -> float:
        ...
    @property
    def gamma(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        fused Gamma(d) at the lateral distances [amplitude sqrt(m)]
        """
    @property
    def has_corridor(self) -> bool:
        ...
    @property
    def has_d_p(self) -> bool:
        ...
    @property
    def has_d_s(self) -> bool:
        ...
    @property
    def input_sanitised(self) -> bool:
        ...
    @property
    def layer(self) -> ActiveLayer:
        ...
    @property
    def n_sensors_invalid(self) -> int:
        ...
    @property
    def n_sensors_missing(self) -> int:
        ...
    @property
    def n_sensors_used(self) -> int:
        ...
    @property
    def negative_cells(self) -> int:
        """
        negative cells among those read of the used frames (read as 0)
        """
    @property
    def non_finite_cells(self) -> int:
        """
        NaN or infinite cells among those read, over the invalid frames
        """
    @property
    def oa(self) -> LayerReport:
        ...
    @property
    def omega_in_rad_s(self) -> float:
        ...
    @property
    def omega_limited(self) -> bool:
        ...
    @property
    def omega_rad_s(self) -> float:
        ...
    @property
    def peak_left(self) -> WallPeak:
        ...
    @property
    def peak_right(self) -> WallPeak:
        ...
    @property
    def rcf(self) -> LayerReport:
        ...
    @property
    def remembered_echoes(self) -> int:
        """
        echoes the echo memory holds
        """
    @property
    def sanitised_cells(self) -> int:
        ...
    @property
    def sensor_state(self) -> list[SensorState]:
        """
        per sensor: used, missing, stale or invalid (a NaN or inf in a cell the tick reads)
        """
    @property
    def sensors_invalid(self) -> int:
        """
        bit j: sensor j's frame was invalid
        """
    @property
    def sensors_used(self) -> int:
        ...
    @property
    def status(self) -> StepStatus:
        ...
    @property
    def v_in_m_s(self) -> float:
        ...
    @property
    def v_limited(self) -> bool:
        ...
    @property
    def v_m_s(self) -> float:
        ...
    @property
    def v_unguarded_m_s(self) -> float:
        """
        V before the arc guard [m/s]
        """
class LayeredController:
    """
    The paper's layered controller over a sensor layout.
    """
    def __copy__(self) -> LayeredController:
        """
        An independent controller in the same state (masks, parameters, echo memory, layer state).
        """
    def __deepcopy__(self, memo: dict) -> LayeredController:
        ...
    def __init__(self, layout: collections.abc.Sequence[afnav._core.SensorMount], grid: afnav._core.PolarGrid = ..., params: ControllerParams = ...) -> None:
        ...
    def _bench(self, energyscapes: collections.abc.Sequence, v_in_m_s: typing.SupportsFloat | typing.SupportsIndex, omega_in_rad_s: typing.SupportsFloat | typing.SupportsIndex, n_ticks: typing.SupportsInt | typing.SupportsIndex) -> dict:
        ...
    def cells_read(self, sensor: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.uint32]:
        """
        Flat indices (range * n_azimuths + azimuth, sorted, unique) of every cell a tick reads from sensor j's energyscape: the CA, CA-rear, OA, RCF regions and the AFF flow lines.
        """
    def mask_statistics(self, sensor: typing.SupportsInt | typing.SupportsIndex) -> dict:
        ...
    def remembered_echoes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The echo memory after the last tick: (n, 4) rows x_m, y_m (robot frame), amplitude, age_s.
        """
    def reset(self) -> None:
        ...
    def set_odometry(self, v_m_s: typing.SupportsFloat | typing.SupportsIndex, omega_rad_s: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Measured motion since the last step; the next step moves the echo memory by it (once).
        """
    def set_stale(self, sensor: typing.SupportsInt | typing.SupportsIndex, stale: bool) -> bool:
        ...
    def stale(self, sensor: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def step(self, energyscapes: collections.abc.Sequence, v_in_m_s: typing.SupportsFloat | typing.SupportsIndex, omega_in_rad_s: typing.SupportsFloat | typing.SupportsIndex) -> ControllerOutput:
        ...
    @property
    def ca_consecutive(self) -> int:
        ...
    @property
    def grid(self) -> afnav._core.PolarGrid:
        ...
    @property
    def has_previous_wall(self) -> bool:
        ...
    @property
    def lateral_distances_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def layout(self) -> list[afnav._core.SensorMount]:
        ...
    @property
    def params(self) -> ControllerParams:
        ...
    @property
    def previous_wall_m(self) -> float:
        ...
    @property
    def sensor_count(self) -> int:
        ...
def default_regions(geometry: RegionGeometry = ...) -> ControllerRegions:
    """
    The default control regions built from a RegionGeometry.
    """
def free_arc_length(x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex, curvature_per_m: typing.SupportsFloat | typing.SupportsIndex, radius_m: typing.SupportsFloat | typing.SupportsIndex, max_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    How far [m] a disc of radius_m starting at the origin heading +x travels along the arc of this curvature (+ left, 1/m) before it touches the point (x_m, y_m) (robot frame), at most max_m.
    """
MAX_LATERAL_DISTANCES: int = 128
MAX_SENSORS: int = 8
SIDELOBE_ENVELOPE_STEP: float = 0.01
