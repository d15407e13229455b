"""Property test: no energyscape (NaN, +-inf, negative, huge, any scale) and no input velocity makes
the controller emit NaN, infinity or a command outside its limits."""

import functools
import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings, strategies as st  # noqa: E402

import afnav  # noqa: E402
from afnav import control  # noqa: E402

# A coarse grid keeps the property test fast; the laws do not depend on the grid's size.
GRID = afnav.PolarGrid(n_ranges=120, n_azimuths=37)


@functools.lru_cache(maxsize=None)
def controller(layout: str) -> control.LayeredController:
    return control.LayeredController(layout=layout, grid=GRID)


special = st.sampled_from([math.nan, math.inf, -math.inf, -1e30, 3.4e38, 1e-40, -0.0, 0.0, 1e3, 5.0])
velocity = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0.0, 0.3, -0.1]))


@st.composite
def energyscape(draw):
    kind = draw(st.sampled_from(["uniform", "signed", "huge", "log", "constant"]))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    shape = GRID.shape
    if kind == "uniform":
        e = rng.uniform(0, 1e-2, shape)
    elif kind == "signed":
        e = rng.normal(0, 3, shape)
    elif kind == "huge":
        e = rng.uniform(0, 3e38, shape)
    elif kind == "log":
        e = 10.0 ** rng.uniform(-40, 38, shape)
    else:
        e = np.full(shape, draw(special))
    e = e.astype(np.float32)
    n = draw(st.integers(0, 50))
    e.flat[rng.integers(0, e.size, n)] = draw(special)
    return None if draw(st.integers(0, 9)) == 0 else e


@settings(max_examples=60, deadline=None)
@given(layout=st.sampled_from(["2", "6", "9", "10"]), data=st.data(), v=velocity, w=velocity,
       ticks=st.integers(1, 6))
def test_no_input_leaves_the_limits(layout, data, v, w, ticks):
    c = controller(layout)
    limits = c.params.limits
    scapes = [data.draw(energyscape()) for _ in range(c.sensor_count)]
    for _ in range(ticks):
        r = c.step(energyscapes=scapes, v_in_m_s=v, omega_in_rad_s=w)
        assert math.isfinite(r.v_m_s) and math.isfinite(r.omega_rad_s)
        assert limits.v_min_m_s <= r.v_m_s <= limits.v_max_m_s
        assert abs(r.omega_rad_s) <= limits.omega_max_rad_s
        assert np.all(np.isfinite(r.gamma))
        assert all(math.isfinite(s.sum) and math.isfinite(s.signed_inv_r2) for s in r.layers.values())
        if not (math.isfinite(v) and math.isfinite(w)):
            assert r.input_sanitised
