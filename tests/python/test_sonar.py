"""afnav.sonar against physics and the contract: energy scale, localisation, bad input."""

import numpy as np
import pytest

import afnav
from afnav.sonar import ErtisSimulator, Scene, corridor_scene


@pytest.fixture(scope="module")
def sim():
    return ErtisSimulator(noise_std=0.0)


def test_unit_reflector_at_one_metre_is_one(sim):
    g = sim.grid
    r = g.ranges_m[np.argmin(np.abs(g.ranges_m - 1.0))]
    for mode in ("full", "fast"):
        img = sim.energyscape(positions_m=[[r, 0.0, 0.0]], mode=mode)
        assert img.dtype == np.float32 and img.shape == (1181, 181)
        assert img.min() >= 0.0
        assert img.max() == pytest.approx(1.0 / r**2, abs=0.01)


def test_point_reflector_is_found_where_it_is(sim):
    g = sim.grid
    az = np.linspace(g.az_min_rad, g.az_max_rad, g.n_azimuths)
    for r, a_deg in [(0.8, -40.0), (2.2, 15.0), (4.1, 63.0)]:
        a = np.radians(a_deg)
        img = sim.energyscape(positions_m=[[r * np.cos(a), r * np.sin(a), 0.0]])
        i, k = np.unravel_index(np.argmax(img), img.shape)
        assert abs(g.ranges_m[i] - r) <= 2 * g.range_step_m
        assert abs(np.degrees(az[k]) - a_deg) <= 2.0


def test_process_of_mic_signals_matches_full_chain(sim):
    scene = corridor_scene()
    pose = (0.0, 0.1, 0.2)
    rec = sim.mic_signals(scene=scene, sensor_pose=pose)
    assert rec.shape == (32, sim.recording_samples) and rec.dtype == np.float32
    a = sim.process(rec)
    b = sim.energyscape(scene=scene, sensor_pose=pose)
    assert np.corrcoef(a.ravel(), b.ravel())[0, 1] > 0.995


def test_process_to_3d_directions(sim):
    rec = sim.mic_signals(positions_m=[[2.0 * np.cos(0.3), 2.0 * np.sin(0.3), 0.0]])
    az = np.radians(np.arange(-60, 61, 2.0))
    img = sim.process(rec, azimuth_rad=az, elevation_rad=np.zeros_like(az))
    assert img.shape == (1181, az.size)
    k = np.argmax(img.max(axis=0))
    assert abs(np.degrees(az[k]) - np.degrees(0.3)) <= 2.5


def test_occluded_circle_is_not_reflected(sim):
    open_scene = Scene(circles_m=[[3.0, 0.0, 0.2]])
    closed = Scene(segments_m=[[1.5, -0.3, 1.5, 0.3]], segment_roughness=[0.0], circles_m=[[3.0, 0.0, 0.2]])
    assert "circle" in sim.reflectors(scene=open_scene, sensor_pose=(0, 0, 0))["kinds"]
    assert "circle" not in sim.reflectors(scene=closed, sensor_pose=(0, 0, 0))["kinds"]


def test_noise_is_seeded():
    noisy = ErtisSimulator(noise_std=0.01)
    a = noisy.energyscape(positions_m=np.zeros((0, 3)), noise_seed=3)
    b = noisy.energyscape(positions_m=np.zeros((0, 3)), noise_seed=3)
    c = noisy.energyscape(positions_m=np.zeros((0, 3)), noise_seed=4)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_bad_input_is_a_clear_error(sim):
    with pytest.raises(ValueError, match="channels = 31"):
        sim.process(np.zeros((31, 5000), dtype=np.float32))
    with pytest.raises(ValueError, match="mic_positions_m.rows = 1"):
        ErtisSimulator(mic_positions_m=[[0.0, 0.0, 0.0]])
    bad = afnav.sonar.load_microphones()
    bad[2, 1] = np.nan
    with pytest.raises(ValueError, match=r"mic_positions_m\[2\]\[1\]"):
        ErtisSimulator(mic_positions_m=bad)
    with pytest.raises(ValueError, match="fs_hz = 100000"):
        ErtisSimulator(fs_hz=100e3)
    with pytest.raises(ValueError, match="mode"):
        sim.energyscape(positions_m=[[1.0, 0.0, 0.0]], mode="slow")
    with pytest.raises(ValueError, match=r"positions_m\[0\]\[0\]"):
        sim.energyscape(positions_m=[[np.nan, 0.0, 0.0]])


def test_plot_energyscape_writes_png(tmp_path):
    import matplotlib.image as mpimg

    from afnav.cli import main

    assert main(["plot", "energyscape", "--out", str(tmp_path)]) == 0
    img = mpimg.imread(tmp_path / "energyscape_corridor.png")
    assert img.shape[0] > 500 and img.shape[1] > 1500
    assert np.mean(img[..., :3].mean(axis=2) < 0.5) > 0.1  # the two energyscapes are mostly dark ink
