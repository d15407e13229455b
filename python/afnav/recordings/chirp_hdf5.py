"""eRTIS recordings in the CHIRP HDF5 layout (Cosys-Lab's in-air sonar datasets), read with h5py.

The parts of the layout afnav uses (checked against the format's public Python package):

    /sensors/<name>                 attribute sensor_type: acoustic_sensor | acoustic_transmitter | odometry
      acoustic_sensor               attributes sample_rate_hz, num_channels
        data/signals                (N, n_samples, n_channels): one capture per frame, sample 0 at emission
        data/timestamps             (N,) Unix time [s]
        calibration/receiver_relative_translations   (n_channels, 3) [m], sensor frame x forward,
                                    y left, z up; a row of NaN is a disabled microphone
        calibration/to_origin       (4, 4): the sensor's pose in the robot's origin frame
      acoustic_transmitter          data/signals (n_samples,): the emitted call; attribute sample_rate_hz
      odometry                      data/position (N, 3) [m], data/orientation (N, 4) quaternion
                                    [x, y, z, w], data/timestamps (N,) Unix time [s]; base_link in odom

Every malformed part raises :class:`RecordingError` (a ValueError) naming the file, the HDF5 path
and the value: ``rec.h5: /sensors/acoustic_sensor_00/data/signals: 31 channels (shape (4, 14924, 31)),
but attribute num_channels = 32``. Signals are checked frame by frame as they are read (NaN or
infinite samples in an enabled channel name the frame and the channel).

``write_chirp`` writes the same layout (the tests build recordings with it from simulated signals).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ACOUSTIC, TRANSMITTER, ODOMETRY = "acoustic_sensor", "acoustic_transmitter", "odometry"


class RecordingError(ValueError):
    """A recording that cannot be read as CHIRP: the message names the file, the HDF5 path and the value."""


@dataclass(frozen=True)
class Frame:
    """One capture: ``signals`` (enabled channels, samples) float32, sample 0 at the emission, with
    what processing it needs: the enabled microphones' positions [m, sensor frame], the emitted
    call and the sample rate (the recording's, shared by every frame)."""

    index: int
    timestamp_s: float
    signals: np.ndarray
    mic_positions_m: np.ndarray
    call: np.ndarray
    sample_rate_hz: float


@dataclass(frozen=True)
class Odometry:
    """base_link in odom, per sample: Unix time [s], x [m], y [m], yaw [rad] (from the quaternion)."""

    t_s: np.ndarray
    x_m: np.ndarray
    y_m: np.ndarray
    yaw_rad: np.ndarray

    def at(self, t_s) -> tuple:
        """(x_m, y_m, yaw_rad) interpolated linearly at the times ``t_s`` (held at the ends)."""
        yaw = np.unwrap(self.yaw_rad)
        return (np.interp(t_s, self.t_s, self.x_m), np.interp(t_s, self.t_s, self.y_m),
                np.interp(t_s, self.t_s, yaw))


def _attr(obj, key):
    v = obj.attrs[key]
    if isinstance(v, bytes):
        v = v.decode()
    if isinstance(v, np.ndarray) and v.size == 1:
        v = v.item()
    if isinstance(v, np.generic):
        v = v.item()
    return v


class ChirpRecording:
    """One acoustic sensor of a CHIRP file (and its transmitter and the robot's odometry, if present).

    sensor: the acoustic sensor's group name (default: the first by name); transmitter and
    odometry likewise (default: the first of their type; odometry=False ignores it).
    """

    def __init__(self, path, sensor: str | None = None, transmitter: str | None = None, odometry=None):
        import h5py

        self.path = Path(path)
        if not self.path.is_file():
            raise FileNotFoundError(f"{self.path}: no such recording")
        try:
            self._h5 = h5py.File(self.path, "r")
        except OSError as e:
            raise RecordingError(f"{self.path}: not an HDF5 file ({e})") from None
        try:
            self._open(sensor, transmitter, odometry)
        except Exception:
            self._h5.close()
            raise

    # -- checks --------------------------------------------------------------------------------------------------
    def _fail(self, where: str, what: str):
        raise RecordingError(f"{self.path.name}: {where}: {what}")

    def _group(self, where: str):
        import h5py

        obj = self._h5.get(where)
        if obj is None:
            self._fail(where, "missing")
        if not isinstance(obj, h5py.Group):
            self._fail(where, "must be a group")
        return obj

    def _dataset(self, where: str, ndim: int | None = None):
        import h5py

        obj = self._h5.get(where)
        if obj is None:
            self._fail(where, "missing")
        if not isinstance(obj, h5py.Dataset):
            self._fail(where, "must be a dataset")
        if ndim is not None and obj.ndim != ndim:
            self._fail(where, f"shape {obj.shape}: must have {ndim} dimension{'s' if ndim != 1 else ''}")
        return obj

    def _finite(self, where: str, a: np.ndarray) -> np.ndarray:
        bad = ~np.isfinite(a)
        if bad.any():
            idx = tuple(int(i) for i in np.argwhere(bad)[0])
            self._fail(where, f"{float(a[idx])} at index {idx}: must be finite")
        return a

    def _positive_attr(self, group_path: str, key: str) -> float:
        g = self._group(group_path)
        if key not in g.attrs:
            self._fail(f"{group_path} attribute {key}", "missing")
        v = _attr(g, key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            self._fail(f"{group_path} attribute {key}", f"{v!r}: must be a finite number > 0")
        return float(v)

    def _by_type(self, kind: str) -> list:
        sensors = self._group("/sensors")
        return sorted(n for n, g in sensors.items()
                      if hasattr(g, "attrs") and "sensor_type" in g.attrs and _attr(g, "sensor_type") == kind)

    def _pick(self, kind: str, name: str | None, required: bool) -> str | None:
        names = self._by_type(kind)
        if name is not None:
            if name not in names:
                found = ", ".join(f"{n} ({_attr(g, 'sensor_type') if 'sensor_type' in g.attrs else '?'})"
                                  for n, g in self._group("/sensors").items()) or "none"
                self._fail(f"/sensors/{name}", f"no {kind} of that name (found: {found})")
            return name
        if not names:
            if required:
                found = ", ".join(self._group("/sensors").keys()) or "none"
                self._fail("/sensors", f"no group with sensor_type = {kind!r} (groups: {found})")
            return None
        return names[0]

    # -- reading -------------------------------------------------------------------------------------------------
    def _open(self, sensor, transmitter, odometry) -> None:
        self.sensor_name = self._pick(ACOUSTIC, sensor, required=True)
        g = f"/sensors/{self.sensor_name}"
        self.sample_rate_hz = self._positive_attr(g, "sample_rate_hz")
        n_channels_attr = self._positive_attr(g, "num_channels")
        sig = self._dataset(f"{g}/data/signals", ndim=3)
        n, n_samples, n_channels = sig.shape
        if n_channels != int(n_channels_attr):
            self._fail(f"{g}/data/signals", f"{n_channels} channels (shape {sig.shape}), but attribute num_channels = "
                                            f"{int(n_channels_attr)}")
        ts = self._finite(f"{g}/data/timestamps", np.asarray(self._dataset(f"{g}/data/timestamps", ndim=1), float))
        if len(ts) != n:
            self._fail(f"{g}/data/timestamps", f"{len(ts)} timestamps for {n} captures in data/signals")
        if n > 1 and np.any(np.diff(ts) <= 0):
            k = int(np.argmax(np.diff(ts) <= 0))
            self._fail(f"{g}/data/timestamps", f"{float(ts[k + 1])!r} at index {k + 1} after {float(ts[k])!r}: must increase")
        pos_path = f"{g}/calibration/receiver_relative_translations"
        pos = np.asarray(self._dataset(pos_path, ndim=2), dtype=float)
        if pos.shape != (n_channels, 3):
            self._fail(pos_path, f"shape {pos.shape}: must be ({n_channels}, 3), one row per channel of data/signals")
        disabled = np.isnan(pos).all(axis=1)
        partial = np.isnan(pos).any(axis=1) & ~disabled
        if partial.any():
            k = int(np.argmax(partial))
            self._fail(pos_path, f"row {k} = {pos[k].tolist()}: a microphone is either all NaN (disabled) or finite")
        self._finite(pos_path, pos[~disabled])
        if (~disabled).sum() < 2:
            self._fail(pos_path, f"{int((~disabled).sum())} enabled microphones: need at least 2")
        T_path = f"{g}/calibration/to_origin"
        self.to_origin = (self._finite(T_path, np.asarray(self._dataset(T_path, ndim=2), float))
                          if T_path in self._h5 else np.eye(4))
        if self.to_origin.shape != (4, 4):
            self._fail(T_path, f"shape {self.to_origin.shape}: must be (4, 4)")
        self._signals = sig
        self.timestamps_s = ts
        self.n_samples = int(n_samples)
        self.channels = np.nonzero(~disabled)[0]
        self.disabled_channels = np.nonzero(disabled)[0]
        self.mic_positions_m = pos[~disabled]

        self.transmitter_name = self._pick(TRANSMITTER, transmitter, required=True)
        tg = f"/sensors/{self.transmitter_name}"
        call = np.asarray(self._dataset(f"{tg}/data/signals"), dtype=float).ravel()
        self._finite(f"{tg}/data/signals", call)
        if len(call) < 16:
            self._fail(f"{tg}/data/signals", f"{len(call)} samples: the emitted call needs at least 16")
        if "sample_rate_hz" in self._group(tg).attrs:
            fs_tx = self._positive_attr(tg, "sample_rate_hz")
            if fs_tx != self.sample_rate_hz:
                self._fail(f"{tg} attribute sample_rate_hz", f"{fs_tx!r}: differs from {g}'s {self.sample_rate_hz!r}")
        self.call = call

        self.odometry_name = None if odometry is False else self._pick(ODOMETRY, odometry, required=False)
        self.odometry = None
        if self.odometry_name is not None:
            og = f"/sensors/{self.odometry_name}/data"
            t = self._finite(f"{og}/timestamps", np.asarray(self._dataset(f"{og}/timestamps", ndim=1), float))
            p = self._finite(f"{og}/position", np.asarray(self._dataset(f"{og}/position", ndim=2), float))
            q = self._finite(f"{og}/orientation", np.asarray(self._dataset(f"{og}/orientation", ndim=2), float))
            if p.shape != (len(t), 3):
                self._fail(f"{og}/position", f"shape {p.shape}: must be ({len(t)}, 3), one row per timestamp")
            if q.shape != (len(t), 4):
                self._fail(f"{og}/orientation", f"shape {q.shape}: must be ({len(t)}, 4), quaternions [x, y, z, w]")
            if len(t) > 1 and np.any(np.diff(t) <= 0):
                k = int(np.argmax(np.diff(t) <= 0))
                self._fail(f"{og}/timestamps", f"{float(t[k + 1])!r} at index {k + 1} after {float(t[k])!r}: must increase")
            x, y, z, w = q.T
            yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
            self.odometry = Odometry(t_s=t, x_m=p[:, 0], y_m=p[:, 1], yaw_rad=yaw)

    def __len__(self) -> int:
        return len(self.timestamps_s)

    def __getitem__(self, i: int) -> Frame:
        n = len(self)
        if not -n <= int(i) < n:
            raise IndexError(f"{self.path.name}: frame {i} outside [0, {n})")
        i = int(i) % n
        if not self._h5.id.valid:
            raise ValueError(f"{self.path.name}: the recording is closed")
        raw = np.asarray(self._signals[i], dtype=np.float32)          # (n_samples, n_channels)
        sig = np.ascontiguousarray(raw[:, self.channels].T)            # (enabled channels, samples)
        bad = ~np.isfinite(sig)
        if bad.any():
            c, s = np.argwhere(bad)[0]
            self._fail(f"/sensors/{self.sensor_name}/data/signals",
                       f"{float(sig[c, s])} in frame {i}, channel {int(self.channels[c])}, sample {int(s)}: must be finite")
        return Frame(index=i, timestamp_s=float(self.timestamps_s[i]), signals=sig, mic_positions_m=self.mic_positions_m,
                     call=self.call, sample_rate_hz=self.sample_rate_hz)

    def __iter__(self):
        for i in range(len(self)):
            yield self[i]

    @property
    def frame_period_s(self) -> float:
        """The median time between frames [s] (the rate the controller is stepped at)."""
        return float(np.median(np.diff(self.timestamps_s))) if len(self) > 1 else 0.1

    @property
    def mount(self) -> tuple:
        """(x_m, y_m, yaw_rad) of the sensor in the robot's origin frame (calibration/to_origin)."""
        T = self.to_origin
        return float(T[0, 3]), float(T[1, 3]), float(math.atan2(T[1, 0], T[0, 0]))

    def simulator(self, **kwargs):
        """An :class:`afnav.sonar.ErtisSimulator` with this recording's enabled microphones, sample
        rate and call (its hyperbolic sweep fitted by :func:`fit_call`); other arguments are the
        simulator's (grid, noise_std, ...)."""
        from ..sonar import ErtisSimulator

        fit = fit_call(self.call, self.sample_rate_hz, source=f"{self.path.name}: /sensors/{self.transmitter_name}")
        return ErtisSimulator(mic_positions_m=self.mic_positions_m, fs_hz=self.sample_rate_hz,
                              f_start_hz=fit["f_start_hz"], f_end_hz=fit["f_end_hz"], duration_s=fit["duration_s"],
                              taper_fraction=fit["taper_fraction"], **kwargs)

    def close(self) -> None:
        self._h5.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def open(path, sensor: str | None = None, transmitter: str | None = None, odometry=None) -> ChirpRecording:  # noqa: A001
    """A CHIRP recording: the frames of one acoustic sensor, its microphone positions, sample rate
    and call, and the robot's odometry if the file has it (see :class:`ChirpRecording`)."""
    return ChirpRecording(path, sensor=sensor, transmitter=transmitter, odometry=odometry)


def _hyperbolic(fs, f0, f1, duration_s, taper):
    """The simulator's call shape (afnav::sim::hyperbolic_call): f(t) = 1 / T(t), T linear, Hann tapers."""
    n = int(round(duration_s * fs))
    t = np.arange(n) / fs
    a, b = 1.0 / f0, (1.0 / f1 - 1.0 / f0) / duration_s
    phase = 2 * np.pi / b * np.log1p(b * t / a) if b != 0 else 2 * np.pi * f0 * t
    w = np.ones(n)
    m = int(round(taper * n))
    if m > 0:
        ramp = 0.5 - 0.5 * np.cos(np.pi * np.arange(m) / m)
        w[:m], w[n - m:] = ramp, ramp[::-1]
    return np.sin(phase) * w


def _compression(x: np.ndarray, y: np.ndarray) -> float:
    """The peak of |analytic cross-correlation| of x and y over all lags, normalised (1: the same
    sweep): what a matched filter built on y keeps of x's pulse compression."""
    m = 1 << int(np.ceil(np.log2(len(x) + len(y))))
    spec = np.fft.fft(x, m) * np.conj(np.fft.fft(y, m))
    spec[m // 2 + 1:] = 0
    spec[1:m // 2] *= 2
    return float(np.max(np.abs(np.fft.ifft(spec))) / (np.linalg.norm(x) * np.linalg.norm(y) + 1e-300))


def fit_call(call: np.ndarray, fs_hz: float, source: str = "call", min_correlation: float = 0.9) -> dict:
    """The hyperbolic FM sweep (f_start_hz, f_end_hz, duration_s, taper_fraction) closest to the
    emitted ``call``: its length sets the duration, its instantaneous frequency (analytic signal)
    near both ends the sweep, a grid search the taper. ``correlation`` is the peak of the normalised
    analytic cross-correlation of the fit with the call (how much of the call's pulse compression a
    matched filter on the fit keeps); below ``min_correlation`` it raises RecordingError (the
    simulator models only such sweeps)."""
    x = np.asarray(call, dtype=float)
    nz = np.nonzero(np.abs(x) > 1e-6 * np.max(np.abs(x)))[0] if np.any(x) else []
    if len(nz) < 16:
        raise RecordingError(f"{source}: the emitted call has {len(nz)} non-zero samples: need at least 16")
    x = x[nz[0]:nz[-1] + 1]
    n = len(x)
    spec = np.fft.fft(x)
    h = np.zeros(n)
    h[0] = 1
    h[1:(n + 1) // 2] = 2
    if n % 2 == 0:
        h[n // 2] = 1
    phase = np.unwrap(np.angle(np.fft.ifft(spec * h)))
    f_inst = np.gradient(phase) * fs_hz / (2 * np.pi)
    edge = max(2, int(0.2 * n))
    mid = slice(edge, n - edge)
    tt = np.arange(n)[mid] / fs_hz
    # 1 / f is linear in t for a hyperbolic sweep: fit it over the middle 60 %, extrapolate to the ends
    coef = np.polyfit(tt, 1.0 / np.clip(f_inst[mid], 1.0, None), 1)
    duration = n / fs_hz
    f0, f1 = 1.0 / np.polyval(coef, 0.0), 1.0 / np.polyval(coef, duration)
    best = None
    for taper in (0.0, 0.05, 0.1, 0.15, 0.2, 0.25):
        c = _compression(x, _hyperbolic(fs_hz, f0, f1, duration, taper))
        if best is None or c > best[1]:
            best = (taper, c)
    if not (np.isfinite(f0) and np.isfinite(f1) and f0 > 0 and f1 > 0) or best[1] < min_correlation:
        raise RecordingError(f"{source}: the emitted call is no hyperbolic FM sweep the simulator can model "
                             f"(best fit {f0:.0f} -> {f1:.0f} Hz over {duration * 1e3:.2f} ms correlates "
                             f"{best[1]:.2f} < {min_correlation})")
    return {"f_start_hz": float(f0), "f_end_hz": float(f1), "duration_s": float(duration),
            "taper_fraction": float(best[0]), "correlation": float(best[1])}


def write_chirp(path, signals: np.ndarray, timestamps_s, mic_positions_m, call, sample_rate_hz: float,
                to_origin=None, odometry: dict | None = None, sensor: str = "acoustic_sensor_00",
                transmitter: str = "acoustic_transmitter_00") -> Path:
    """Write frames in the CHIRP layout: ``signals`` (N, n_samples, n_channels), ``timestamps_s``
    (N,) Unix time, ``mic_positions_m`` (n_channels, 3), the emitted ``call``; ``odometry`` a dict
    of ``t_s`` (M,), ``position`` (M, 3), ``orientation`` (M, 4) [x, y, z, w] for odometry_00."""
    import h5py

    path = Path(path)
    sig = np.asarray(signals, dtype=np.float32)
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "CHIRP"
        f.attrs["reference_sensor"] = sensor
        f.attrs["n_reference_captures"] = sig.shape[0]
        s = f.create_group(f"sensors/{sensor}")
        s.attrs.update({"sensor_type": ACOUSTIC, "sample_rate_hz": float(sample_rate_hz),
                        "num_channels": int(sig.shape[2])})
        s.create_dataset("data/signals", data=sig, chunks=(1,) + sig.shape[1:])
        s.create_dataset("data/timestamps", data=np.asarray(timestamps_s, dtype=np.float64))
        s.create_dataset("calibration/receiver_relative_translations", data=np.asarray(mic_positions_m, float))
        s.create_dataset("calibration/to_origin", data=np.eye(4) if to_origin is None else np.asarray(to_origin, float))
        t = f.create_group(f"sensors/{transmitter}")
        t.attrs.update({"sensor_type": TRANSMITTER, "sample_rate_hz": float(sample_rate_hz)})
        t.create_dataset("data/signals", data=np.asarray(call, dtype=np.float64))
        t.create_dataset("data/timestamps", data=np.asarray(timestamps_s, dtype=np.float64))
        if odometry is not None:
            o = f.create_group("sensors/odometry_00")
            o.attrs.update({"sensor_type": ODOMETRY, "source": "ekf"})
            o.create_dataset("data/timestamps", data=np.asarray(odometry["t_s"], dtype=np.float64))
            o.create_dataset("data/position", data=np.asarray(odometry["position"], dtype=np.float64))
            o.create_dataset("data/orientation", data=np.asarray(odometry["orientation"], dtype=np.float64))
    return path

