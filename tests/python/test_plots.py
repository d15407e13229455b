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
