"""The Table I preset and the C++ tests' copy against the paper's table, and layout errors."""

import math
import re
from pathlib import Path

import pytest

import afnav

# Table I of the paper: (alpha deg, beta deg, l cm) per sensor.
TABLE1 = {
    "1": [(0, 0, 18)],
    "2": [(0, -20, 14), (90, -10, 10), (-90, -5, 8)],
    "3": [(90, -20, 10), (-90, 20, 10)],
    "4": [(0, 0, 12), (90, 0, 12), (-90, 0, 12)],
    "5": [(45, 0, 4), (-135, 0, 4)],
    "6": [(0, 0, 10), (-180, 0, 0)],
    "7": [(0, 20, 6), (90, 10, 0), (-90, 20, 14)],
    "8": [(0, 0, 0), (120, -120, 14), (-120, 120, 14)],
    "9": [(180, -180, 6)],
    "10": [(45, -10, 6), (-45, 10, 6), (-180, 0, 0)],
}


def test_preset_equals_table1(table1):
    assert set(table1) == set(TABLE1)
    for name, sensors in TABLE1.items():
        got = table1[name]
        assert len(got) == len(sensors)
        for m, (a, b, l_cm) in zip(got, sensors):
            assert m.alpha_rad == pytest.approx(math.radians(a))
            assert m.beta_rad == pytest.approx(math.radians(b))
            assert m.l_m == pytest.approx(l_cm / 100)


def test_load_by_int_and_unknown_name():
    assert len(afnav.layouts.load(4)) == 3
    with pytest.raises(ValueError, match="no layout named 'nope'"):
        afnav.layouts.load("nope")


def test_layout_file_errors_name_the_key(tmp_path):
    p = tmp_path / "mine.toml"
    p.write_text('[layouts.a]\nsensors = [{ alpha_deg = 0, beta_deg = 0, l_m = -0.1 }]\n'
                 '[layouts.b]\nsensors = []\n[layouts.c]\nsensors = [{ alpha_deg = "x", beta_deg = 0, l_m = 0 }]\n')
    with pytest.raises(ValueError, match=r"layouts\.a\.sensors\[0\].*l_m = -0\.1"):
        afnav.layouts.load("a", path=p)
    with pytest.raises(ValueError, match=r"layouts\.b\.sensors.*at least one sensor"):
        afnav.layouts.load("b", path=p)
    with pytest.raises(ValueError, match=r"layouts\.c\.sensors\[0\]\.alpha_deg = 'x'"):
        afnav.layouts.load("c", path=p)


def test_the_cpp_tests_table1_is_the_papers():
    """tests/cpp/control/table1.hpp (the C++ tests' copy, in degrees and metres) holds Table I too."""
    text = (Path(__file__).resolve().parents[1] / "cpp" / "control" / "table1.hpp").read_text()
    body = text[text.index("table1_layouts()"):]
    body = body[:body.index("};")]
    rows = re.findall(r"\{(mount_deg\(.*?)\},", body)
    number = r"([-\d.]+)"
    got = [[tuple(float(v) for v in m) for m in re.findall(rf"mount_deg\({number}, {number}, {number}\)", r)]
           for r in rows]
    want = [[(a, b, l_cm / 100) for a, b, l_cm in TABLE1[str(i)]] for i in range(1, 11)]

    def rounded(layouts):
        return [[tuple(round(v, 9) for v in m) for m in r] for r in layouts]

    assert rounded(got) == rounded(want)
