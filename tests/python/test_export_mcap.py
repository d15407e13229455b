"""MCAP export (afnav run --mcap, afnav export): read back with the mcap library's reader and
mcap-ros2-support's decoder (independent of the rosbags serialiser that wrote it), checked against
the run's own series and against hand-built runs whose every message is known."""

import json
import math

import numpy as np
import pytest

pytest.importorskip("mcap_ros2")
pytest.importorskip("rosbags")

from mcap.reader import make_reader  # noqa: E402
from mcap_ros2.decoder import DecoderFactory  # noqa: E402

from afnav import cli  # noqa: E402
from afnav.export import run_dir as rd  # noqa: E402
from afnav.export.mcap_writer import occupancy_cells, write_mcap  # noqa: E402


def read_all(path):
    """{topic: [(log_time_ns, decoded message, schema name)]} in file order."""
    out = {}
    with open(path, "rb") as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        for schema, channel, message, ros in reader.iter_decoded_messages(log_time_order=False):
            out.setdefault(channel.topic, []).append((message.log_time, ros, schema.name))
    return out


def yaw_of(q):
    return 2.0 * math.atan2(q.z, q.w)


@pytest.fixture(scope="module")
def simulated_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    assert cli.main(["run", "people_corridor", "--seed", "2", "--fast", "--layout", "2", "--timeout", "3",
                     "--out", str(out), "--mcap", "--energyscapes-every", "2"]) == 0
    import pyarrow.parquet as pq

    return out, pq.read_table(out / "series.parquet").to_pydict(), read_all(out / "run.mcap")


def test_simulated_run_topics_counts_and_monotone_stamps(simulated_run):
    out, series, msgs = simulated_run
    n = len(series["t_s"])
    assert n == 30  # 3 s of 0.1 s ticks
    per_tick = ["/tf", "/odom", "/cmd_vel", "/guidance", "/layer", "/agents"]
    once = ["/tf_static", "/map", "/map_markers", "/waypoints"]
    sonar = [f"/sonar_{i}/{k}" for i in range(3) for k in ("energyscape", "image", "echoes")]  # layout 2: 3 sonars
    assert set(msgs) == set(per_tick + once + sonar)
    for t in per_tick:
        assert len(msgs[t]) == n, t
    for t in once:
        assert len(msgs[t]) == 1, t
    for t in sonar:
        assert len(msgs[t]) == 15, t  # every 2nd tick
    for t, items in msgs.items():
        stamps = np.array([s for s, _, _ in items])
        assert np.all(np.diff(stamps) > 0), t
        assert stamps[0] == 0  # simulated time from 0
    assert msgs["/sonar_0/energyscape"][0][2] == "rtis_msgs/msg/Energyscape"
    with open(out / "run.mcap", "rb") as fh:  # the energyscape's definition travels in the file
        schemas = make_reader(fh).get_summary().schemas.values()
    text = next(s.data.decode() for s in schemas if s.name == "rtis_msgs/msg/Energyscape")
    assert "float32[] ranges" in text and "float32[] data" in text and "MSG: std_msgs/Header" in text


def test_simulated_run_odometry_and_commands_match_the_series(simulated_run):
    _, series, msgs = simulated_run
    k = 17
    t_ns, odom, _ = msgs["/odom"][k]
    assert t_ns == round(series["t_s"][k] * 1e9)
    assert odom.header.frame_id == "odom" and odom.child_frame_id == "base_link"
    assert odom.pose.pose.position.x == pytest.approx(series["x_m"][k], abs=1e-12)
    assert odom.pose.pose.position.y == pytest.approx(series["y_m"][k], abs=1e-12)
    assert yaw_of(odom.pose.pose.orientation) == pytest.approx(series["heading_rad"][k], abs=1e-9)
    assert odom.twist.twist.linear.x == pytest.approx(series["v_m_s"][k], abs=1e-12)
    assert odom.twist.twist.angular.z == pytest.approx(series["omega_rad_s"][k], abs=1e-12)
    cmd = msgs["/cmd_vel"][k][1]
    assert (cmd.linear.x, cmd.angular.z) == pytest.approx((series["v_cmd_m_s"][k], series["omega_cmd_rad_s"][k]))
    gui = msgs["/guidance"][k][1]
    assert (gui.linear.x, gui.angular.z) == pytest.approx((series["v_in_m_s"][k], series["omega_in_rad_s"][k]))
    assert msgs["/layer"][k][1].data == series["layer"][k]
    # the agents where the series has them (people_corridor: two people)
    agents = msgs["/agents"][k][1].markers
    assert [a.pose.position.x for a in agents] == pytest.approx([series["agent_0_x_m"][k], series["agent_1_x_m"][k]])


def test_simulated_run_image_is_the_recorded_energyscape(simulated_run):
    out, _, msgs = simulated_run
    frames = rd.read_frames(out / "energyscapes.npz")
    f, j = 4, 1
    t_ns, img, _ = msgs[f"/sonar_{j}/image"][f]
    assert t_ns == round(frames.ticks[f] * 0.1 * 1e9)
    assert (img.encoding, img.height, img.width) == ("32FC1", len(frames.ranges_m), len(frames.azimuths_rad))
    pix = np.frombuffer(bytes(img.data), dtype="<f4").reshape(img.height, img.width)
    np.testing.assert_array_equal(pix, frames.images[f, j][::-1, ::-1])
    es = msgs[f"/sonar_{j}/energyscape"][f][1]
    data = np.asarray(es.data, dtype=np.float32).reshape(len(es.ranges), len(es.azimuths))
    np.testing.assert_allclose(data, 20 * np.log10(np.maximum(frames.images[f, j], 1e-6)), atol=1e-4)


def _hand_run():
    """One tick, one sonar mounted on the robot's left looking left, one bright cell, one wall."""
    ranges = np.linspace(0.5, 5.0, 10)
    az = np.radians(np.linspace(-90, 90, 7))   # 30 deg steps
    image = np.zeros((1, 1, 10, 7), np.float32)
    image[0, 0, 3, 5] = 0.8                   # r = 2.0 m, theta = +60 deg
    image[0, 0, 8, 1] = 0.04                  # below T_OA: no echo
    series = {"t_s": np.array([0.0, 0.1]), "x_m": np.array([1.0, 1.1]), "y_m": np.array([2.0, 2.0]),
              "heading_rad": np.array([0.5, 0.5]), "v_m_s": np.array([0.2, 0.2]), "omega_rad_s": np.zeros(2),
              "v_cmd_m_s": np.array([0.25, 0.25]), "omega_cmd_rad_s": np.array([0.1, 0.1]),
              "v_in_m_s": np.array([0.3, 0.3]), "omega_in_rad_s": np.zeros(2), "layer": np.array(["OA", "input"])}
    return rd.RunData(series=series, mounts=[(math.pi / 2, 0.0, 0.2)], t0_ns=1_700_000_000_000_000_000,
                      walls_m=np.array([[0.0, 0.0, 2.0, 0.0]]), waypoints_m=np.array([[5.0, 2.0]]),
                      acceptance_radius_m=0.4,
                      frames=rd.Frames(ticks=np.array([1]), images=image, ranges_m=ranges, azimuths_rad=az,
                                       echo_threshold=0.05))


def test_hand_built_run_every_message_is_where_the_geometry_puts_it(tmp_path):
    counts = write_mcap(tmp_path / "h.mcap", _hand_run())
    msgs = read_all(tmp_path / "h.mcap")
    assert counts == {t: len(v) for t, v in msgs.items()}
    # the stamp: t0 + t_s
    assert msgs["/odom"][1][0] == 1_700_000_000_100_000_000
    # the mount: alpha = 90 deg, beta = 0, l = 0.2 -> (0, 0.2), yaw 90 deg, on /tf_static and /tf
    static = {t.child_frame_id: t for t in msgs["/tf_static"][0][1].transforms}
    s0 = static["sonar_0"].transform
    assert static["sonar_0"].header.frame_id == "base_link"
    assert (s0.translation.x, s0.translation.y) == pytest.approx((0.0, 0.2), abs=1e-12)
    assert yaw_of(s0.rotation) == pytest.approx(math.pi / 2)
    chain = [(t.header.frame_id, t.child_frame_id) for t in msgs["/tf"][0][1].transforms]
    assert chain == [("map", "odom"), ("odom", "base_link"), ("base_link", "sonar_0")]
    # echoes: only the 0.8 cell, at r = 2 m, theta = 60 deg in the sonar's frame
    cloud = msgs["/sonar_0/echoes"][0][1]
    assert cloud.header.frame_id == "sonar_0" and cloud.width == 1 and cloud.point_step == 16
    x, y, z, inten = np.frombuffer(bytes(cloud.data), dtype="<f4")
    assert (x, y, z) == pytest.approx((2.0 * math.cos(math.radians(60)), 2.0 * math.sin(math.radians(60)), 0.0),
                                      abs=1e-6)
    assert inten == pytest.approx(0.8)
    # the image: far range on row 0, +90 deg in column 0 -> the cell (3, 5) is at row 6, column 1
    img = msgs["/sonar_0/image"][0][1]
    pix = np.frombuffer(bytes(img.data), dtype="<f4").reshape(10, 7)
    assert np.unravel_index(np.argmax(pix), pix.shape) == (6, 1)
    es = msgs["/sonar_0/energyscape"][0][1]
    assert es.method == "das" and es.header.frame_id == "sonar_0"
    data = np.asarray(es.data).reshape(10, 7)
    assert data[3, 5] == pytest.approx(20 * math.log10(0.8), abs=1e-5)
    assert data[0, 0] == pytest.approx(-120.0)
    assert list(es.azimuths) == pytest.approx(np.radians(np.linspace(-90, 90, 7)), abs=1e-6)
    # the map: the wall y = 0 from x = 0 to 2 m is one row of occupied 5 cm cells
    grid = msgs["/map"][0][1]
    cells = np.asarray(grid.data, dtype=np.int8).reshape(grid.info.height, grid.info.width)
    rows = np.nonzero(cells.any(axis=1))[0]
    assert len(rows) == 1
    y_row = grid.info.origin.position.y + (rows[0] + 0.5) * grid.info.resolution
    assert abs(y_row) <= grid.info.resolution
    assert cells[rows[0]].sum() // 100 == pytest.approx(2.0 / 0.05, abs=1)


def test_without_energyscapes_the_echoes_stay(tmp_path):
    write_mcap(tmp_path / "h.mcap", _hand_run(), energyscapes=False)
    topics = set(read_all(tmp_path / "h.mcap"))
    assert "/sonar_0/echoes" in topics
    assert not {"/sonar_0/energyscape", "/sonar_0/image"} & topics


def test_occupancy_of_a_circle_is_a_disc():
    cells, origin = occupancy_cells(np.zeros((0, 4)), np.array([[1.0, 1.0, 0.3]]), resolution_m=0.05)
    area = (cells == 100).sum() * 0.05 ** 2
    assert area == pytest.approx(math.pi * 0.3 ** 2, rel=0.15)


def test_export_names_a_missing_file(tmp_path):
    (tmp_path / "summary.json").write_text(json.dumps({}))
    with pytest.raises(FileNotFoundError, match="series.parquet"):
        rd.load_run(tmp_path)
    assert cli.main(["export", str(tmp_path), "--mcap", str(tmp_path / "x.mcap")]) == 2


def test_export_of_a_run_folder_equals_the_runs_own_file(simulated_run, tmp_path):
    out, _, msgs = simulated_run
    assert cli.main(["export", str(out), "--mcap", str(tmp_path / "again.mcap")]) == 0
    again = read_all(tmp_path / "again.mcap")
    assert {t: len(v) for t, v in again.items()} == {t: len(v) for t, v in msgs.items()}


def test_a_run_without_mcap_drops_an_earlier_runs_energyscapes(tmp_path):
    """afnav export reads the folder: energyscapes left by an earlier run there must not join a new run."""
    assert cli.main(["run", "straight_corridor", "--seed", "1", "--fast", "--timeout", "1", "--out", str(tmp_path),
                     "--mcap"]) == 0
    assert (tmp_path / "energyscapes.npz").exists()
    assert cli.main(["run", "straight_corridor", "--seed", "2", "--fast", "--timeout", "1", "--out", str(tmp_path)]) == 0
    assert not (tmp_path / "energyscapes.npz").exists()
    assert cli.main(["run", "straight_corridor", "--fast", "--timeout", "1", "--out", str(tmp_path), "--mcap",
                     "--energyscapes-every", "-1"]) == 2
