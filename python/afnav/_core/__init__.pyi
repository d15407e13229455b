"""
afnav C++ core: flow model, regions and masks, sonar simulator, controller, world
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import flow
from . import sonar
from . import control
from . import world
__all__: list[str] = ['Disc', 'LateralLine', 'PolarGrid', 'Rectangle', 'Region', 'Sector', 'SensorMount', 'Trapezoid', 'control', 'dependency_versions', 'flow', 'sonar', 'world']
class SensorMount:
    """
    Where a sonar sits on the robot (robot frame: x forward, y left). It sits at l (cos alpha, sin alpha) and looks along delta = alpha + beta.
    """
    def __getstate__(self) -> tuple[float, float, float]:
        ...
    def __init__(self, alpha: typing.SupportsFloat | typing.SupportsIndex, beta: typing.SupportsFloat | typing.SupportsIndex, l: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        alpha: bearing of the mounting point [rad]; beta: rotation about its pivot [rad]; l: distance from the robot's centre [m], >= 0.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def alpha_rad(self) -> float:
        ...
    @property
    def beta_rad(self) -> float:
        ...
    @property
    def delta_rad(self) -> float:
        """
        Boresight heading alpha + beta [rad].
        """
    @property
    def l_m(self) -> float:
        ...
    @property
    def position_m(self) -> tuple[float, float]:
        """
        Mounting point (x, y) in the robot frame [m].
        """
class PolarGrid:
    """
    Range x azimuth grid of an energyscape; arrays over it are [range, azimuth], both ascending; azimuth from boresight, + left.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: PolarGrid) -> bool:
        ...
    def __getstate__(self) -> tuple[float, float, int, float, float, int]:
        ...
    def __init__(self, r_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.5, r_max_m: typing.SupportsFloat | typing.SupportsIndex = 5.0, n_ranges: typing.SupportsInt | typing.SupportsIndex = 1181, az_min_rad: typing.SupportsFloat | typing.SupportsIndex = -1.5707963267948966, az_max_rad: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, n_azimuths: typing.SupportsInt | typing.SupportsIndex = 181) -> None:
        ...
    def __ne__(self, arg0: PolarGrid) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def nearest_azimuth_index(self, theta_rad: typing.SupportsFloat | typing.SupportsIndex) -> int:
        ...
    def nearest_range_index(self, r_m: typing.SupportsFloat | typing.SupportsIndex) -> int:
        ...
    @property
    def az_max_rad(self) -> float:
        ...
    @property
    def az_min_rad(self) -> float:
        ...
    @property
    def azimuth_step_rad(self) -> float:
        ...
    @property
    def azimuths_rad(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Azimuth of every bin [rad], ascending.
        """
    @property
    def n_azimuths(self) -> int:
        ...
    @property
    def n_ranges(self) -> int:
        ...
    @property
    def r_max_m(self) -> float:
        ...
    @property
    def r_min_m(self) -> float:
        ...
    @property
    def range_step_m(self) -> float:
        ...
    @property
    def ranges_m(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Range of every bin [m], ascending.
        """
    @property
    def shape(self) -> tuple[int, int]:
        ...
class Disc:
    """
    Disc in the robot frame [m] (default centre: the robot's centre).
    """
    def __init__(self, radius_m: typing.SupportsFloat | typing.SupportsIndex, center_x_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, center_y_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def center_x_m(self) -> float:
        ...
    @property
    def center_y_m(self) -> float:
        ...
    @property
    def radius_m(self) -> float:
        ...
class Rectangle:
    """
    Rectangle between the lateral lines y_min..y_max, from x_min to x_max [m].
    """
    def __init__(self, x_min_m: typing.SupportsFloat | typing.SupportsIndex, x_max_m: typing.SupportsFloat | typing.SupportsIndex, y_min_m: typing.SupportsFloat | typing.SupportsIndex, y_max_m: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def x_max_m(self) -> float:
        ...
    @property
    def x_min_m(self) -> float:
        ...
    @property
    def y_max_m(self) -> float:
        ...
    @property
    def y_min_m(self) -> float:
        ...
class Trapezoid:
    """
    Trapezoid symmetric about y = center_y, from x_near to x_far [m].
    """
    def __init__(self, x_near_m: typing.SupportsFloat | typing.SupportsIndex, x_far_m: typing.SupportsFloat | typing.SupportsIndex, half_width_near_m: typing.SupportsFloat | typing.SupportsIndex, half_width_far_m: typing.SupportsFloat | typing.SupportsIndex, center_y_m: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def center_y_m(self) -> float:
        ...
    @property
    def half_width_far_m(self) -> float:
        ...
    @property
    def half_width_near_m(self) -> float:
        ...
    @property
    def x_far_m(self) -> float:
        ...
    @property
    def x_near_m(self) -> float:
        ...
class Sector:
    """
    Angular sector from the robot's centre: bearing [rad] and distance [m] bounds.
    """
    def __init__(self, angle_min_rad: typing.SupportsFloat | typing.SupportsIndex, angle_max_rad: typing.SupportsFloat | typing.SupportsIndex, r_min_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, r_max_m: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def angle_max_rad(self) -> float:
        ...
    @property
    def angle_min_rad(self) -> float:
        ...
    @property
    def r_max_m(self) -> float:
        ...
    @property
    def r_min_m(self) -> float:
        ...
class LateralLine:
    """
    The lateral line y = d [m] with a width [m], between x_min and x_max.
    """
    def __init__(self, d_m: typing.SupportsFloat | typing.SupportsIndex, width_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, x_min_m: typing.SupportsFloat | typing.SupportsIndex = ..., x_max_m: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def d_m(self) -> float:
        ...
    @property
    def width_m(self) -> float:
        ...
    @property
    def x_max_m(self) -> float:
        ...
    @property
    def x_min_m(self) -> float:
        ...
class Region:
    """
    Points in any `include` primitive and in no `exclude` primitive.
    """
    def __init__(self, include: collections.abc.Sequence[Disc | Rectangle | Trapezoid | Sector | LateralLine], exclude: collections.abc.Sequence[Disc | Rectangle | Trapezoid | Sector | LateralLine] = []) -> None:
        ...
    def contains(self, x_m: typing.SupportsFloat | typing.SupportsIndex, y_m: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        ...
    @property
    def exclude(self) -> list[Disc | Rectangle | Trapezoid | Sector | LateralLine]:
        ...
    @property
    def include(self) -> list[Disc | Rectangle | Trapezoid | Sector | LateralLine]:
        ...
def _ternary_mask(region: Region, mount: SensorMount, grid: PolarGrid) -> numpy.typing.NDArray[numpy.int8]:
    ...
def dependency_versions() -> str:
    """
    Versions of Box2D, FCL and the FFT library afnav was built with.
    """
