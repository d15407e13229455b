"""
eRTIS sonar simulator (C++ core; use afnav.sonar).
"""
from __future__ import annotations
import afnav._core
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArrayParams', 'CallParams', 'CellDemand', 'ErtisParams', 'ErtisSimulator', 'FastPathParams', 'MediumParams', 'ProcessingParams', 'ReflectorModelParams', 'Steering', 'load_microphone_csv']
class ArrayParams:
    """
    Microphone array and emitter, sensor frame (x boresight, y left, z up).
    """
    def __init__(self) -> None:
        ...
    @property
    def emitter_directivity_p(self) -> float:
        """
        P of (1-P)+P cos
        """
    @emitter_directivity_p.setter
    def emitter_directivity_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def emitter_position_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        emitter position [m]
        """
    @emitter_position_m.setter
    def emitter_position_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def mic_directivity_p(self) -> float:
        """
        P of (1-P)+P cos
        """
    @mic_directivity_p.setter
    def mic_directivity_p(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mic_positions_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (n, 3) microphone positions [m]
        """
    @mic_positions_m.setter
    def mic_positions_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"]) -> None:
        ...
class CallParams:
    """
    Hyperbolic FM call and sampling rate.
    """
    def __init__(self) -> None:
        ...
    @property
    def duration_s(self) -> float:
        ...
    @duration_s.setter
    def duration_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def f_end_hz(self) -> float:
        ...
    @f_end_hz.setter
    def f_end_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def f_start_hz(self) -> float:
        ...
    @f_start_hz.setter
    def f_start_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fs_hz(self) -> float:
        ...
    @fs_hz.setter
    def fs_hz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def taper_fraction(self) -> float:
        ...
    @taper_fraction.setter
    def taper_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MediumParams:
    """
    Speed of sound and air absorption alpha(f) = slope f[kHz] + offset [dB/m].
    """
    def __init__(self) -> None:
        ...
    @property
    def absorption_db_per_m_per_khz(self) -> float:
        ...
    @absorption_db_per_m_per_khz.setter
    def absorption_db_per_m_per_khz(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def absorption_offset_db_per_m(self) -> float:
        ...
    @absorption_offset_db_per_m.setter
    def absorption_offset_db_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed_of_sound_m_s(self) -> float:
        ...
    @speed_of_sound_m_s.setter
    def speed_of_sound_m_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ReflectorModelParams:
    """
    How a Scene turns into reflectors.
    """
    def __init__(self) -> None:
        ...
    @property
    def circle_gain(self) -> float:
        ...
    @circle_gain.setter
    def circle_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def corner_gain(self) -> float:
        ...
    @corner_gain.setter
    def corner_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def diffuse_spacing_m(self) -> float:
        ...
    @diffuse_spacing_m.setter
    def diffuse_spacing_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def diffuse_strength(self) -> float:
        ...
    @diffuse_strength.setter
    def diffuse_strength(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def edge_strength(self) -> float:
        ...
    @edge_strength.setter
    def edge_strength(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def joint_tolerance_m(self) -> float:
        ...
    @joint_tolerance_m.setter
    def joint_tolerance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_abs_azimuth_rad(self) -> float:
        ...
    @max_abs_azimuth_rad.setter
    def max_abs_azimuth_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_range_m(self) -> float:
        ...
    @max_range_m.setter
    def max_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_range_m(self) -> float:
        ...
    @min_range_m.setter
    def min_range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def specular_gain(self) -> float:
        ...
    @specular_gain.setter
    def specular_gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def specular_lobe_rad(self) -> float:
        ...
    @specular_lobe_rad.setter
    def specular_lobe_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Steering:
    """
    Steering delays of the delay-and-sum: whole_sample (as on the eRTIS hardware), carrier_phase (whole-sample envelope, exact carrier phase; default), linear_baseband (also interpolates the envelope).
    
    Members:
    
      whole_sample
    
      carrier_phase
    
      linear_baseband
    """
    __members__: typing.ClassVar[dict[str, Steering]]
    carrier_phase: typing.ClassVar[Steering]
    linear_baseband: typing.ClassVar[Steering]
    whole_sample: typing.ClassVar[Steering]
    @typing.overload
    def __eq__(self, other: Steering) -> bool:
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
    def __ne__(self, other: Steering) -> bool:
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
class ProcessingParams:
    """
    Energyscape grid and synthesis/processing settings.
    """
    grid: afnav._core.PolarGrid
    def __init__(self) -> None:
        ...
    @property
    def fractional_delay_steps(self) -> int:
        ...
    @fractional_delay_steps.setter
    def fractional_delay_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_reflectors(self) -> int:
        ...
    @max_reflectors.setter
    def max_reflectors(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def pulse_half_length_samples(self) -> int:
        ...
    @pulse_half_length_samples.setter
    def pulse_half_length_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def pulse_table_path_step_m(self) -> float:
        ...
    @pulse_table_path_step_m.setter
    def pulse_table_path_step_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pulse_tail_noise_fraction(self) -> float:
        """
        Full chain with noise: each echo's pulse is cut where its left-out samples stay below this fraction of the image's noise RMS in every cell (0: whole pulses).
        """
    @pulse_tail_noise_fraction.setter
    def pulse_tail_noise_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_block_bins(self) -> int:
        ...
    @range_block_bins.setter
    def range_block_bins(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def single_tap_max_abs_azimuth_rad(self) -> float:
        """
        linear_baseband: azimuths within this angle of boresight use one tap (carrier phase) [rad].
        """
    @single_tap_max_abs_azimuth_rad.setter
    def single_tap_max_abs_azimuth_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def steering(self) -> Steering:
        """
        Steering delays of the delay-and-sum (see Steering).
        """
    @steering.setter
    def steering(self, arg0: Steering) -> None:
        ...
class FastPathParams:
    """
    Point-spread-function table of the fast path.
    """
    def __init__(self) -> None:
        ...
    @property
    def du(self) -> float:
        ...
    @du.setter
    def du(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def half_length_samples(self) -> int:
        ...
    @half_length_samples.setter
    def half_length_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_block_bins(self) -> int:
        ...
    @noise_block_bins.setter
    def noise_block_bins(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_images(self) -> int:
        ...
    @noise_images.setter
    def noise_images(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def psf_ranges_m(self) -> list[float]:
        ...
    @psf_ranges_m.setter
    def psf_ranges_m(self, arg1: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def psf_threshold(self) -> float:
        ...
    @psf_threshold.setter
    def psf_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ErtisParams:
    """
    Everything an ErtisSimulator is built from (eRTIS defaults).
    """
    array: ArrayParams
    call: CallParams
    fast_path: FastPathParams
    medium: MediumParams
    processing: ProcessingParams
    reflectors: ReflectorModelParams
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def noise_std(self) -> float:
        ...
    @noise_std.setter
    def noise_std(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CellDemand:
    """
    The cells of an energyscape to render (e.g. LayeredController.cells_read(j)), built once: per azimuth column the intervals of range bins. Pass it as `demand` to ErtisSimulator.energyscape: only those cells are computed (exactly the full render's values there), every other cell is 0.
    """
    def __init__(self, grid: afnav._core.PolarGrid, cells: typing.Annotated[numpy.typing.ArrayLike, numpy.int64]) -> None:
        ...
    def cells(self) -> numpy.typing.NDArray[numpy.uint32]:
        """
        Flat indices of the demanded cells, sorted.
        """
    def mask(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        Boolean [range, azimuth] image of the demand.
        """
    @property
    def cell_count(self) -> int:
        ...
    @property
    def fraction(self) -> float:
        """
        Demanded cells / grid cells.
        """
    @property
    def interval_count(self) -> int:
        ...
    @property
    def n_azimuths(self) -> int:
        ...
    @property
    def n_ranges(self) -> int:
        ...
class ErtisSimulator:
    """
    C++ eRTIS simulator; use afnav.sonar.ErtisSimulator.
    """
    def __init__(self, params: ErtisParams) -> None:
        ...
    def _energyscape_points(self, positions_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], strengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], noise_seed: typing.SupportsInt | typing.SupportsIndex, mode: str, demand: CellDemand = None) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _energyscape_scene(self, segments_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_roughness: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circles_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circle_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], sensor_pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], noise_seed: typing.SupportsInt | typing.SupportsIndex, mode: str, demand: CellDemand = None) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _mic_signals_points(self, positions_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], strengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], noise_seed: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _mic_signals_scene(self, segments_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_roughness: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circles_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circle_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], sensor_pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], noise_seed: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _process(self, recording: typing.Annotated[numpy.typing.ArrayLike, numpy.float32]) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _process_directions(self, recording: typing.Annotated[numpy.typing.ArrayLike, numpy.float32], azimuth_rad: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], elevation_rad: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float32]:
        ...
    def _reflectors_scene(self, segments_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], segment_roughness: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circles_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], circle_reflectivity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], sensor_pose: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int8]]:
        ...
    def sidelobe_envelope(self, max_range_m: typing.SupportsFloat | typing.SupportsIndex = 1.2, du_step: typing.SupportsFloat | typing.SupportsIndex = 0.01, window_m: typing.SupportsFloat | typing.SupportsIndex = 0.045) -> numpy.typing.NDArray[numpy.float32]:
        """
        The array's azimuth sidelobe envelope G(du) from full-chain point-reflector images (0 over the main lobe), du = (j - (n - 1) / 2) x du_step: EchoMemoryParams.sidelobe_envelope
        """
    @property
    def calibration(self) -> float:
        ...
    @property
    def call(self) -> numpy.typing.NDArray[numpy.float32]:
        ...
    @property
    def grid(self) -> afnav._core.PolarGrid:
        ...
    @property
    def memory_bytes(self) -> int:
        ...
    @property
    def n_mics(self) -> int:
        ...
    @property
    def noise_scale(self) -> float:
        """
        factor on params.noise_std of the energyscapes that follow (1: as built)
        """
    @noise_scale.setter
    def noise_scale(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def params(self) -> ErtisParams:
        ...
    @property
    def recording_samples(self) -> int:
        ...
def load_microphone_csv(path: str) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
    """
    (n, 3) microphone positions [m] from a CSV.
    """
