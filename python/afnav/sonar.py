"""The eRTIS sonar simulator: reflectors -> 32 microphone signals -> energyscapes.

Frames and units: the sensor frame has x along the boresight, y to the left, z up (metres); azimuth
is measured from the boresight, positive to the left (radians). Energyscapes are float32 arrays
``[range, azimuth]`` over a :class:`afnav.PolarGrid` (default 1181 ranges 0.5..5 m x 181 azimuths
-90..90 deg), in amplitude units where a point reflector of strength 1 at 1 m on boresight gives a
peak of 1.0 (no noise). See docs/sonar.md for the model, its sources and measured figures.

The heavy work runs in C++ (``afnav._core.sonar``) with the GIL released.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources

import numpy as np

from . import _core

_k = _core.sonar

CellDemand = _k.CellDemand  # CellDemand(grid, cells): the cells to render, built once (see energyscape)

KIND_NAMES = {0: "point", 1: "specular", 2: "diffuse", 3: "edge", 4: "corner", 5: "circle"}


def blind_range_grid(blind_range_m: float, base: _core.PolarGrid | None = None) -> _core.PolarGrid:
    """``base`` (default: the standard eRTIS grid, 0.5..5 m in ~3.8 mm steps) with its first range
    moved to ``blind_range_m`` [m]: the same range step and last range, so the range bins beyond the
    old first range are the same bins; the first range is rounded to a whole number of steps (at
    most half a step, ~1.9 mm, off). A sonar with another blind range (a shorter call, a faster
    emitter ring-down) sees from there on; the published eRTIS is blind within 0.5 m."""
    g = base if base is not None else _core.PolarGrid()
    b = blind_range_m
    if isinstance(b, bool) or not isinstance(b, (int, float, np.floating, np.integer)) or not np.isfinite(b):
        raise ValueError(f"blind_range_m = {b!r}: must be a finite number")
    step = g.range_step_m
    if not (step <= b <= g.r_max_m - step):
        raise ValueError(f"blind_range_m = {b!r}: must be in [{step:.4f}, {g.r_max_m - step:.4f}] m (one "
                         f"{step * 1000:.2f} mm range step, up to the grid's last range {g.r_max_m} m less one)")
    steps = max(1, int(round((g.r_max_m - float(b)) / step)))
    return _core.PolarGrid(r_min_m=g.r_max_m - steps * step, r_max_m=g.r_max_m, n_ranges=steps + 1,
                           az_min_rad=g.az_min_rad, az_max_rad=g.az_max_rad, n_azimuths=g.n_azimuths)


def default_microphones_csv() -> str:
    """Path of the shipped eRTIS v3D1 microphone layout (32 microphones, metres, sensor frame)."""
    return str(resources.files("afnav.data").joinpath("ertis_v3d1_microphones_m.csv"))


def load_microphones(path: str | None = None) -> np.ndarray:
    """(n, 3) microphone positions [m] from a ``name,x,y,z`` CSV (default: the eRTIS v3D1 array)."""
    return np.asarray(_k.load_microphone_csv(path or default_microphones_csv()))


@dataclass
class Scene:
    """World geometry a sonar sees, world frame [m]: wall segments ``(k, 4)`` rows ``ax, ay, bx, by``
    and circles ``(c, 3)`` rows ``cx, cy, radius``. Reflectivity (amplitude factor in [0, 1]) and
    roughness (density factor of diffuse scatterers, 0 = mirror-smooth) default to 1."""

    segments_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    circles_m: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    segment_reflectivity: np.ndarray | None = None
    segment_roughness: np.ndarray | None = None
    circle_reflectivity: np.ndarray | None = None

    def _arrays(self):
        seg = np.asarray(self.segments_m, dtype=float).reshape(-1, 4)
        cir = np.asarray(self.circles_m, dtype=float).reshape(-1, 3)
        ones = lambda n, v: np.ones(n) if v is None else np.asarray(v, dtype=float).ravel()  # noqa: E731
        return (seg, ones(len(seg), self.segment_reflectivity), ones(len(seg), self.segment_roughness), cir,
                ones(len(cir), self.circle_reflectivity))


def _pose(sensor_pose) -> np.ndarray:
    p = np.asarray(sensor_pose, dtype=float).ravel()
    if p.size != 3:
        raise ValueError(f"sensor_pose must be (x_m, y_m, heading_rad), got {sensor_pose!r}")
    return p


def _points(positions_m, strengths):
    pos = np.asarray(positions_m, dtype=float)
    if pos.ndim == 1:
        pos = pos.reshape(1, -1)
    if pos.ndim != 2 or pos.shape[1] not in (2, 3):
        raise ValueError(f"positions_m must have shape (n, 3) or (n, 2) [m, sensor frame], got {pos.shape}")
    if pos.shape[1] == 2:
        pos = np.column_stack([pos, np.zeros(len(pos))])
    s = np.ones(len(pos)) if strengths is None else np.broadcast_to(np.asarray(strengths, dtype=float), (len(pos),))
    return np.ascontiguousarray(pos), np.ascontiguousarray(s)


class ErtisSimulator(_k.ErtisSimulator):
    """An eRTIS sonar: one emitter, a microphone array, the eRTIS call and processing.

    Every argument is named. Defaults are the published eRTIS facts: the v3D1 32-microphone array,
    emitter at the array origin, a 2.5 ms hyperbolic sweep 80 -> 25 kHz with 10 % Hann tapers,
    450 kHz sampling, c = 343 m/s, air absorption 0.038 f[kHz] - 0.3 dB/m.

    mic_positions_m: (n, 3) microphone positions [m] (default: ``microphones_csv`` or the v3D1 file).
    emitter_position_m: emitter position [m]. grid: the energyscape's PolarGrid.
    noise_std: white noise per microphone sample, in echo amplitude units (a strength-1 reflector
    at 1 m gives an echo of peak ~1). fs_hz [Hz], f_start_hz / f_end_hz [Hz], duration_s [s],
    taper_fraction, speed_of_sound_m_s [m/s], emitter_directivity_p / mic_directivity_p (P of
    (1 - P) + P cos(angle)). params: a full ``afnav._core.sonar.ErtisParams`` (the other arguments
    then override its fields). Building takes ~0.5 s (tables); reuse the object.
    """

    def __init__(self, *, mic_positions_m=None, microphones_csv: str | None = None, emitter_position_m=None,
                 grid=None, noise_std: float | None = None, fs_hz: float | None = None,
                 f_start_hz: float | None = None, f_end_hz: float | None = None, duration_s: float | None = None,
                 taper_fraction: float | None = None, speed_of_sound_m_s: float | None = None,
                 emitter_directivity_p: float | None = None, mic_directivity_p: float | None = None,
                 params=None):
        p = params if params is not None else _k.ErtisParams()
        if mic_positions_m is not None:
            p.array.mic_positions_m = np.asarray(mic_positions_m, dtype=float)
        elif params is None or np.asarray(p.array.mic_positions_m).size == 0:
            p.array.mic_positions_m = load_microphones(microphones_csv)
        if emitter_position_m is not None:
            p.array.emitter_position_m = np.asarray(emitter_position_m, dtype=float)
        if grid is not None:
            p.processing.grid = grid
        for obj, names in ((p, {"noise_std": noise_std}),
                           (p.call, {"fs_hz": fs_hz, "f_start_hz": f_start_hz, "f_end_hz": f_end_hz,
                                     "duration_s": duration_s, "taper_fraction": taper_fraction}),
                           (p.medium, {"speed_of_sound_m_s": speed_of_sound_m_s}),
                           (p.array, {"emitter_directivity_p": emitter_directivity_p,
                                      "mic_directivity_p": mic_directivity_p})):
            for name, value in names.items():
                if value is not None:
                    setattr(obj, name, float(value))
        super().__init__(p)

    # ---- reflectors -> images -------------------------------------------------------------------
    def energyscape(self, *, positions_m=None, strengths=None, scene: Scene | None = None, sensor_pose=None,
                    noise_seed: int = 0, mode: str = "full", demand: CellDemand | None = None) -> np.ndarray:
        """Energyscape ``[range, azimuth]`` (float32, energy scale of the module docstring).

        Either ``positions_m`` (n, 3) point reflectors in the sensor frame [m] with ``strengths``
        (n,) (default 1), or a ``scene`` (world frame) seen from ``sensor_pose`` = (x_m, y_m,
        heading_rad) of the sonar in the world. mode: "full" (echo-domain synthesis, delay-and-sum,
        envelope) or "fast" (measured point-spread function). noise_seed: seeds the noise.
        demand: a :class:`CellDemand` (e.g. of ``LayeredController.cells_read``): only its cells are
        computed, with exactly the full render's values, every other cell is 0.
        """
        if scene is not None:
            return self._energyscape_scene(*scene._arrays(), _pose(sensor_pose), int(noise_seed), mode, demand)
        pos, s = _points(positions_m if positions_m is not None else np.zeros((0, 3)), strengths)
        return self._energyscape_points(pos, s, int(noise_seed), mode, demand)

    def mic_signals(self, *, positions_m=None, strengths=None, scene: Scene | None = None, sensor_pose=None,
                    noise_seed: int = 0) -> np.ndarray:
        """Time-domain microphone signals ``(n_mics, recording_samples)`` float32 at fs_hz, t = 0 at
        emission: every echo with its exact sub-sample delay, spreading, directivity and absorption,
        plus white noise of ``noise_std``. Same reflector arguments as :meth:`energyscape`."""
        if scene is not None:
            return self._mic_signals_scene(*scene._arrays(), _pose(sensor_pose), int(noise_seed))
        pos, s = _points(positions_m if positions_m is not None else np.zeros((0, 3)), strengths)
        return self._mic_signals_points(pos, s, int(noise_seed))

    def process(self, recording, *, azimuth_rad=None, elevation_rad=None) -> np.ndarray:
        """Processes a recording ``(channels, samples)`` (channels = n_mics, sampled at fs_hz, t = 0
        at emission; e.g. a real eRTIS measurement) into an energyscape on the grid: matched filter
        (FFT), delay-and-sum, envelope, range decimation. With ``azimuth_rad`` and ``elevation_rad``
        (1-D, same length) it beamforms to those 3D directions instead: ``[range, direction]``."""
        rec = np.ascontiguousarray(recording, dtype=np.float32)
        if azimuth_rad is None and elevation_rad is None:
            return self._process(rec)
        az = np.atleast_1d(np.asarray(azimuth_rad, dtype=float))
        el = np.zeros_like(az) if elevation_rad is None else np.atleast_1d(np.asarray(elevation_rad, dtype=float))
        return self._process_directions(rec, az, el)

    def reflectors(self, *, scene: Scene, sensor_pose) -> dict:
        """Reflectors of ``scene`` seen from ``sensor_pose`` (occlusion applied), in the sensor frame:
        ``{"positions_m": (n, 3), "strengths": (n,), "kinds": list of names}``."""
        pos, s, kinds = self._reflectors_scene(*scene._arrays(), _pose(sensor_pose))
        return {"positions_m": pos, "strengths": s, "kinds": [KIND_NAMES[int(k)] for k in kinds]}

    @property
    def fs_hz(self) -> float:
        """Sampling rate of microphone signals and recordings [Hz]."""
        return self.params.call.fs_hz


def corridor_scene(width_m: float = 2.0, length_m: float = 8.0, end_x_m: float | None = 4.0,
                   door_m: tuple[float, float] | None = (1.0, 1.8), pillar_m=(2.5, -0.3, 0.15)) -> Scene:
    """A corridor along x (walls at y = +-width/2 from x = -length/2), optionally closed at end_x_m,
    with a door gap (x from, x to) in the left wall and a round pillar (cx, cy, r) [m]."""
    h = width_m / 2
    x0 = -length_m / 2
    x1 = end_x_m if end_x_m is not None else length_m / 2
    segs = [[x0, -h, x1, -h]]
    if end_x_m is not None:
        segs.append([x1, -h, x1, h])
    if door_m is None:
        segs.append([x1, h, x0, h])
    else:
        segs += [[x1, h, door_m[1], h], [door_m[0], h, x0, h]]
    circles = np.zeros((0, 3)) if pillar_m is None else np.array([pillar_m], dtype=float)
    return Scene(segments_m=np.array(segs, dtype=float), circles_m=circles)
