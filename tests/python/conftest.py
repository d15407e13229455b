import os

import numpy as np
import pytest

import afnav


@pytest.fixture(scope="session")
def table1():
    """Every Table I layout, by name "1".."10"."""
    return afnav.layouts.table1()


@pytest.fixture(scope="session")
def table1_sensors(table1):
    return [(name, j, m) for name, layout in table1.items() for j, m in enumerate(layout)]


@pytest.fixture
def rng():
    return np.random.default_rng(int(os.environ.get("AFNAV_TEST_SEED", "1234")))
