"""eRTIS recordings in the CHIRP HDF5 layout: files written here from simulated microphone signals
of reflectors at known places, read back and imaged with the recording's own array, rate and call;
broken files give errors naming the file, the group or field and the value."""

import math

import numpy as np
import pytest

h5py = pytest.importorskip("h5py")

import afnav  # noqa: E402
from afnav import cli, recordings  # noqa: E402
from afnav.recordings import RecordingError  # noqa: E402

FS = 450e3


def polar(r_m, th_rad):
    return [r_m * math.cos(th_rad), r_m * math.sin(th_rad), 0.0]


def peaks(img, grid, n, band_m=0.05):
    """The n strongest peaks (r_m, theta_rad, amplitude), each found after blanking the range band
    of the ones before it (a point echo's azimuth sidelobes lie along its own range)."""
    a = np.array(img, dtype=float)
    out = []
    for _ in range(n):
        i, k = np.unravel_index(np.argmax(a), a.shape)
        r = grid.ranges_m[i]
        out.append((float(r), float(grid.azimuths_rad[k]), float(a[i, k])))
        a[np.abs(grid.ranges_m - r) <= band_m, :] = 0
    return out


def assert_peaks_at(img, grid, places, tol_m=0.02, tol_rad=math.radians(3)):
    found = sorted(peaks(img, grid, len(places)))
    for (r, th, _), (r0, th0) in zip(found, sorted(places)):
        assert abs(r - r0) <= tol_m and abs(th - th0) <= tol_rad, (found, places)
    return found


@pytest.fixture(scope="module")
def odd_array_recording(tmp_path_factory):
    """A 34-channel array (v3D1 stretched 1.4 x, two channels disabled: NaN positions, junk signals)
    and a call of its own (70 -> 30 kHz, 2 ms, 15 % tapers), two reflectors."""
    mics = afnav.sonar.load_microphones() * 1.4
    call = dict(f_start_hz=70e3, f_end_hz=30e3, duration_s=2e-3, taper_fraction=0.15)
    sim = afnav.sonar.ErtisSimulator(mic_positions_m=mics, noise_std=0.005, **call)
    places = [(1.6, math.radians(25)), (2.7, math.radians(-40))]
    pos = [polar(*p) for p in places]
    sig = np.stack([sim.mic_signals(positions_m=pos, noise_seed=k).T for k in range(2)])   # (2, samples, 32)
    rng = np.random.default_rng(5)
    junk = rng.normal(0, 5.0, size=(2, sig.shape[1], 2)).astype(np.float32)
    sig = np.concatenate([sig[:, :, :10], junk[:, :, :1], sig[:, :, 10:], junk[:, :, 1:]], axis=2)  # 34 channels
    all_pos = np.concatenate([mics[:10], np.full((1, 3), np.nan), mics[10:], np.full((1, 3), np.nan)])
    path = recordings.write_chirp(tmp_path_factory.mktemp("rec") / "odd.h5", sig, 1.7e9 + np.array([0.0, 0.1]),
                                  all_pos, sim.call, FS)
    return path, places, call


def test_recording_reads_its_own_array_rate_and_call(odd_array_recording):
    path, places, call = odd_array_recording
    with recordings.open(path) as rec:
        assert len(rec) == 2 and rec.sample_rate_hz == FS
        assert list(rec.disabled_channels) == [10, 33]
        assert rec.mic_positions_m.shape == (32, 3)
        np.testing.assert_allclose(rec.mic_positions_m, afnav.sonar.load_microphones() * 1.4)
        assert rec[1].signals.shape[0] == 32 and rec[1].timestamp_s == pytest.approx(1.7e9 + 0.1)
        fit = recordings.fit_call(rec.call, rec.sample_rate_hz)
        assert fit["f_start_hz"] == pytest.approx(call["f_start_hz"], rel=0.01)
        assert fit["f_end_hz"] == pytest.approx(call["f_end_hz"], rel=0.01)
        assert fit["duration_s"] == pytest.approx(call["duration_s"], rel=0.01)
        assert fit["taper_fraction"] == pytest.approx(call["taper_fraction"], abs=0.051)
        sim = rec.simulator()
        signals = rec[1].signals
    with pytest.raises(ValueError, match="odd.h5: the recording is closed"):
        rec[0]
    img = sim.process(signals)
    found = assert_peaks_at(img, sim.grid, places)
    # the same signals through the default eRTIS array and call (not the file's) peak far lower
    plain = afnav.sonar.ErtisSimulator().process(signals)
    wrong = sorted(peaks(plain, sim.grid, 2))
    assert max(p[2] for p in wrong) < 0.7 * max(p[2] for p in found)
    # ... and where an array 1 / 1.4 the size puts them: sin(theta') = 1.4 sin(theta)
    for (r, th, _), (r0, th0) in zip(wrong, sorted(places)):
        assert abs(th - math.asin(1.4 * math.sin(th0))) <= math.radians(3), wrong


def test_a_call_that_is_no_sweep_is_refused():
    noise = np.random.default_rng(1).normal(size=900)
    with pytest.raises(RecordingError, match="no hyperbolic FM sweep"):
        recordings.fit_call(noise, FS, source="x.h5: /sensors/acoustic_transmitter_00")


def _good(tmp_path, name="good.h5", **kw):
    sim = afnav.sonar.ErtisSimulator(noise_std=0.0)
    sig = np.stack([sim.mic_signals(positions_m=[polar(2.0, 0.3)]).T] * 2)
    args = dict(signals=sig, timestamps_s=[0.0, 0.1], mic_positions_m=afnav.sonar.load_microphones(), call=sim.call,
                sample_rate_hz=FS)
    args.update(kw)
    return recordings.write_chirp(tmp_path / name, **args)


def test_missing_transmitter_group_is_named(tmp_path):
    path = _good(tmp_path)
    with h5py.File(path, "a") as f:
        del f["sensors/acoustic_transmitter_00"]
    with pytest.raises(RecordingError, match=r"good\.h5: /sensors: no group with sensor_type = 'acoustic_transmitter'"):
        recordings.open(path)
    assert cli.main(["replay", str(path), "--out", str(tmp_path / "out")]) == 2


def test_missing_calibration_dataset_is_named(tmp_path):
    path = _good(tmp_path)
    with h5py.File(path, "a") as f:
        del f["sensors/acoustic_sensor_00/calibration/receiver_relative_translations"]
    with pytest.raises(RecordingError,
                       match="/sensors/acoustic_sensor_00/calibration/receiver_relative_translations: missing"):
        recordings.open(path)


def test_wrong_channel_count_names_both_counts(tmp_path):
    path = _good(tmp_path)
    with h5py.File(path, "a") as f:
        f["sensors/acoustic_sensor_00"].attrs["num_channels"] = 31
    with pytest.raises(RecordingError, match=r"data/signals: 32 channels \(shape \(2, 14924, 32\)\), but attribute "
                                             r"num_channels = 31"):
        recordings.open(path)
    path = _good(tmp_path, "rows.h5", mic_positions_m=afnav.sonar.load_microphones()[:31])
    with pytest.raises(RecordingError, match=r"receiver_relative_translations: shape \(31, 3\): must be \(32, 3\)"):
        recordings.open(path)


def test_nan_in_signals_names_frame_and_channel(tmp_path):
    sim = afnav.sonar.ErtisSimulator(noise_std=0.0)
    sig = np.stack([sim.mic_signals(positions_m=[polar(2.0, 0.3)]).T] * 2)
    sig[1, 700, 5] = np.nan
    path = _good(tmp_path, signals=sig)
    with recordings.open(path) as rec:
        rec[0]
        with pytest.raises(RecordingError, match="nan in frame 1, channel 5, sample 700: must be finite"):
            rec[1]


def test_other_bad_values_are_named(tmp_path):
    pos = afnav.sonar.load_microphones().copy()
    pos[4, 1] = np.nan
    with pytest.raises(RecordingError, match=r"row 4 = \[.*nan.*\]: a microphone is either all NaN"):
        recordings.open(_good(tmp_path, "p.h5", mic_positions_m=pos))
    with pytest.raises(RecordingError, match=r"data/timestamps: 0\.0 at index 1 after 0\.0: must increase"):
        recordings.open(_good(tmp_path, "t.h5", timestamps_s=[0.0, 0.0]))
    with pytest.raises(RecordingError, match="attribute sample_rate_hz: -1.0: must be a finite number > 0"):
        recordings.open(_good(tmp_path, "f.h5", sample_rate_hz=-1.0))
    with pytest.raises(FileNotFoundError, match="nope.h5"):
        recordings.open(tmp_path / "nope.h5")


def test_replay_drives_at_a_pole_and_collision_avoidance_takes_over(tmp_path):
    """A robot driving straight at 0.2 m/s (odometry) towards a pole dead ahead of its sonar: from
    3 m the controller keeps the input; at 0.6 m collision avoidance acts. The replay's series has
    a run's columns with the odometry's pose and speed; its MCAP file the recording's Unix times."""
    sim = afnav.sonar.ErtisSimulator(noise_std=0.005)
    n = 13
    t = 1.7e9 + 0.2 * np.arange(n)                 # 5 Hz
    dist = 3.0 - 0.2 * np.arange(n)                  # 3.0 .. 0.6 m
    sig = np.stack([sim.mic_signals(positions_m=[polar(d, 0.0)], strengths=[1.0], noise_seed=k).T
                    for k, d in enumerate(dist)])
    x = 0.04 * np.arange(n)                          # 0.2 m/s x 0.2 s
    odo = {"t_s": t, "position": np.column_stack([x + 5.0, np.full(n, 2.0), np.zeros(n)]),
           "orientation": np.tile([0.0, 0.0, 0.0, 1.0], (n, 1))}
    path = recordings.write_chirp(tmp_path / "pole.h5", sig, t, afnav.sonar.load_microphones(), sim.call, FS,
                                  odometry=odo)
    out = tmp_path / "out"
    assert cli.main(["replay", str(path), "--out", str(out), "--mcap", "--video"]) == 0
    import pyarrow.parquet as pq

    s = pq.read_table(out / "series.parquet").to_pydict()
    assert list(s) == [*afnav.scenario.RUN_SERIES, "layer"]  # a run's columns (run_series.hpp)
    assert s["sensors_used"][0] == 1 and s["waypoint_index"][0] == -1
    np.testing.assert_allclose(s["t_s"], 0.2 * np.arange(n), atol=1e-6)
    np.testing.assert_allclose(s["x_m"], x, atol=1e-9)       # relative to the first frame's pose
    np.testing.assert_allclose(s["v_in_m_s"], 0.2, atol=1e-5)  # Unix times near 1.7e9 s: ~0.2 us steps
    assert s["layer"][0] == "input"
    assert s["layer"][-1] == "CA"
    assert s["v_cmd_m_s"][-1] <= 0.0
    from mcap.reader import make_reader

    with open(out / "run.mcap", "rb") as fh:
        summary = make_reader(fh).get_summary()
    assert summary.statistics.message_start_time == int(round(t[0] * 1e9))
    topics = {c.topic for c in summary.channels.values()}
    assert {"/odom", "/cmd_vel", "/sonar_0/energyscape", "/sonar_0/echoes"} <= topics
    assert (out / "replay.png").stat().st_size > 10_000 and (out / "run.mp4").stat().st_size > 1000


def test_replay_layout_must_match_the_sensors(tmp_path):
    path = _good(tmp_path)
    with pytest.raises(RecordingError, match="--layout 2 has 3 sensors, the recording 1 acoustic sensor"):
        from afnav.recordings.replay import replay

        replay(path, layout="2")


def test_replay_set_takes_controller_values_only():
    from afnav.commands.replay import _controller_table

    assert _controller_table(["controller.oa.threshold=0.08"]) == {"oa": {"threshold": 0.08}}
    with pytest.raises(ValueError, match="replay takes controller.\\* values only"):
        _controller_table(["sonar.noise_std=0.1"])


def test_two_sonars_each_on_its_own_mount(tmp_path):
    """Two acoustic sensors: 0 at (0.1, 0) m looking ahead, 1 at (0, 0.1) m looking left (their
    calibration/to_origin). A pole 1.6 m ahead of the robot and one 1.1 m to its left: each sonar
    images its own 1.5 m / 1.0 m straight ahead, and placed with its mount both land where they are."""
    from afnav.plots._replay import echo_map
    from afnav.recordings.replay import mount_from_pose, replay

    assert mount_from_pose(0.0, 0.1, math.pi / 2) == pytest.approx((math.pi / 2, 0.0, 0.1))
    sim = afnav.sonar.ErtisSimulator(noise_std=0.002)
    mics = afnav.sonar.load_microphones()
    ahead = np.stack([sim.mic_signals(positions_m=[polar(1.5, 0.0)], noise_seed=k).T for k in range(2)])
    left = np.stack([sim.mic_signals(positions_m=[polar(1.0, 0.0)], noise_seed=10 + k).T for k in range(2)])
    T0, T1 = np.eye(4), np.eye(4)
    T0[0, 3] = 0.1
    T1[:3, :3] = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]  # yaw +90 deg
    T1[1, 3] = 0.1
    t = [100.0, 100.1]
    path = recordings.write_chirp(tmp_path / "two.h5", ahead, t, mics, sim.call, FS, to_origin=T0)
    with h5py.File(path, "a") as f:
        g = f.create_group("sensors/acoustic_sensor_01")
        g.attrs.update({"sensor_type": "acoustic_sensor", "sample_rate_hz": FS, "num_channels": 32})
        g.create_dataset("data/signals", data=left.astype(np.float32))
        g.create_dataset("data/timestamps", data=np.asarray(t))
        g.create_dataset("calibration/receiver_relative_translations", data=mics)
        g.create_dataset("calibration/to_origin", data=T1)
    rep = replay(path)
    assert rep.sensors == ["acoustic_sensor_00", "acoustic_sensor_01"]
    assert rep.mounts[0] == pytest.approx((0.0, 0.0, 0.1)) and rep.mounts[1] == pytest.approx((math.pi / 2, 0.0, 0.1))
    fr = rep.frames
    for j, r0 in ((0, 1.5), (1, 1.0)):
        i, k = np.unravel_index(np.argmax(fr.images[1, j]), fr.images.shape[2:])
        assert abs(fr.ranges_m[i] - r0) <= 0.03 and abs(fr.azimuths_rad[k]) <= math.radians(2)
    # the strongest cells of each sonar, placed in the robot frame (pose 0: no odometry)
    only = rd_frames_of(fr, 1)
    for j, (x0, y0) in ((0, (1.6, 0.0)), (1, (0.0, 1.1))):
        keep = rd_frames_of(fr, 1)
        keep.images = np.zeros_like(only.images)
        keep.images[0, j] = np.where(only.images[0, j] >= 0.9 * only.images[0, j].max(), 1.0, 0.0)
        keep.echo_threshold = 0.5
        ex, ey = echo_map(rep.series, keep, rep.mounts)
        assert np.median(ex) == pytest.approx(x0, abs=0.04) and np.median(ey) == pytest.approx(y0, abs=0.04)


def rd_frames_of(frames, f):
    """Frames holding only frame f (as tick 0)."""
    from afnav.export.run_dir import Frames

    return Frames(ticks=np.array([0]), images=frames.images[f:f + 1].copy(), ranges_m=frames.ranges_m,
                  azimuths_rad=frames.azimuths_rad, echo_threshold=frames.echo_threshold)
