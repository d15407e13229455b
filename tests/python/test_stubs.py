"""The shipped .pyi stubs (python/afnav/_core/) are those pybind11-stubgen makes from the built module.
Regenerate with `make stubs` after changing a binding."""

import filecmp
import subprocess
import sys
from pathlib import Path

import pytest

SHIPPED = Path(__file__).resolve().parents[2] / "python" / "afnav" / "_core"


def test_stubs_are_up_to_date(tmp_path):
    pytest.importorskip("pybind11_stubgen")
    subprocess.run([sys.executable, "-m", "pybind11_stubgen", "afnav._core", "-o", str(tmp_path)], check=True,
                   capture_output=True)
    made = tmp_path / "afnav" / "_core"
    names = sorted(p.relative_to(made).as_posix() for p in made.rglob("*.pyi"))
    shipped = sorted(p.relative_to(SHIPPED).as_posix() for p in SHIPPED.rglob("*.pyi"))
    assert names == shipped, "stub files differ: run `make stubs`"
    for name in names:
        assert filecmp.cmp(made / name, SHIPPED / name, shallow=False), f"{name} is stale: run `make stubs`"
