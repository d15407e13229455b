"""The figure commands write readable PNGs with the panels they promise."""

import matplotlib.image as mpimg
import numpy as np
import pytest

from afnav.cli import main


@pytest.mark.parametrize("kind", ["flowlines", "masks"])
@pytest.mark.parametrize("layout", ["2", "9"])
def test_plot_command_writes_png(tmp_path, kind, layout):
    assert main(["plot", kind, "--layout", layout, "--out", str(tmp_path)]) == 0
    png = tmp_path / f"{kind}_layout{layout}.png"
    img = mpimg.imread(png)
    assert img.shape[0] > 500 and img.shape[1] > 800
    # Not a blank canvas: a good share of the pixels carry ink.
    assert np.mean(img[..., :3].mean(axis=2) < 0.9) > 0.02


def test_plot_unknown_layout_is_a_clear_error(tmp_path, capsys):
    assert main(["plot", "flowlines", "--layout", "42", "--out", str(tmp_path)]) == 2
    assert "no layout named '42'" in capsys.readouterr().err


def test_echo_memory_scene_hits_the_post_without_the_memory_and_not_with_it(tmp_path):
    from afnav.plots import memory

    for horizon_s, hits in ((0.0, True), (3.0, False)):
        run = memory.simulate("1", horizon_s, 100)
        p = run["poses"]
        closest = np.hypot(p[:, 0] - memory.POST_M[0], p[:, 1] - memory.POST_M[1]).min()
        assert (closest < 0.2) == hits, (horizon_s, closest)
        if horizon_s > 0:
            # The remembered echoes stay where the post is, in the world frame (to within the blob's
            # near flank, a few centimetres): the prediction moves them as the robot moves.
            held = np.concatenate([e for e in run["echoes"] if len(e)])
            assert len(held) > 0
            assert np.hypot(held[:, 0] - memory.POST_M[0], held[:, 1] - memory.POST_M[1]).max() < 0.08
    assert main(["plot", "memory", "--out", str(tmp_path)]) == 0
    img = mpimg.imread(tmp_path / "echo_memory_layout1.png")
    assert img.shape[1] > 800
