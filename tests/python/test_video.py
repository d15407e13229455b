"""The run video: MP4 (H.264 through imageio-ffmpeg's ffmpeg) by default, GIF on request; read back
frame by frame."""

import re
import subprocess

import numpy as np
import pytest

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

from afnav import cli  # noqa: E402


def test_run_video_is_an_mp4_with_one_frame_per_video_tick(tmp_path):
    assert cli.main(["run", "straight_corridor", "--seed", "1", "--fast", "--timeout", "3", "--out", str(tmp_path),
                     "--video", "--video-every", "5"]) == 0
    path = tmp_path / "run.mp4"
    assert path.read_bytes()[4:8] == b"ftyp"  # an ISO base media (MP4) file
    # decode with the same ffmpeg into raw RGB frames; its log names the stream's codec and size
    p = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", str(path), "-f", "rawvideo",
                        "-pix_fmt", "rgb24", "-"], capture_output=True, check=True)
    log = p.stderr.decode()
    assert "Video: h264" in log
    w, h = map(int, re.search(r", (\d+)x(\d+)", log[log.index("Video: h264"):]).groups())
    assert w % 2 == 0 and h % 2 == 0
    raw = np.frombuffer(p.stdout, np.uint8)
    assert raw.size % (w * h * 3) == 0
    frames = list(raw.reshape(-1, h, w, 3))
    assert len(frames) == 6  # ticks 0, 5, ..., 25 of a 3 s run
    assert frames[0].std() > 10  # a picture, not a blank
    assert not np.array_equal(frames[0], frames[-1])  # the robot moved


def test_run_video_as_gif(tmp_path):
    assert cli.main(["run", "straight_corridor", "--seed", "1", "--fast", "--timeout", "1", "--out", str(tmp_path),
                     "--video", "--video-format", "gif"]) == 0
    assert (tmp_path / "run.gif").read_bytes()[:6] in (b"GIF89a", b"GIF87a")
