"""The echo memory's sidelobe ghost test from Python: the simulated sonar's envelope, how a scenario's
[controller] table gets it, and the errors a malformed one gives. Truth: the envelope's own
definition (0 over the main lobe, odd length) and hand-built tables."""

import numpy as np
import pytest

from afnav import control as C
from afnav import scenario as S


def test_the_simulated_sonars_envelope_is_zero_over_the_main_lobe_and_near_minus_20_db_beyond():
    g = np.asarray(S._simulator(()).sidelobe_envelope())
    assert g.shape == (401,) and g.dtype == np.float32
    du = (np.arange(401) - 200) * 0.01
    assert np.all(g[np.abs(du) < 0.1] == 0.0)
    far = g[(np.abs(du) > 0.6) & (g > 0)]
    assert 0.06 < np.median(far) < 0.2 and far.max() < 0.3


def test_a_scenario_table_gets_the_sonars_envelope_only_when_the_ghost_test_is_on():
    on = S._with_sidelobe_envelope({"memory": {"ghost_margin": 1.5}}, ())
    env = on["memory"]["sidelobe_envelope"]
    assert len(env) == 401 and env == [float(v) for v in S._simulator(()).sidelobe_envelope()]
    assert on["memory"]["ghost_margin"] == 1.5
    assert C.params_from_dict(on).memory.sidelobe_envelope == pytest.approx(env)
    own = {"memory": {"ghost_margin": 1.5, "sidelobe_envelope": [0.0, 0.0, 0.1]}}
    assert S._with_sidelobe_envelope(own, ()) is own  # the table's own envelope stays
    off = {"memory": {"ghost_margin": 0.0}}
    assert S._with_sidelobe_envelope(off, ()) is off
    assert S._with_sidelobe_envelope("not a table", ()) == "not a table"  # params_from_dict reports it


@pytest.mark.parametrize("value, says", [
    ([0.1, "x", 0.2], "must be a list of numbers"),
    (0.5, "must be a list of numbers"),
    ([0.1, 0.2], "length must be odd"),
    ([0.0, 3.0, 0.0], "sidelobe_envelope[1] = 3"),
])
def test_a_malformed_envelope_names_the_key_and_the_value(value, says):
    with pytest.raises(ValueError) as e:
        C.params_from_dict({"memory": {"sidelobe_envelope": value}}, where="f.toml [controller]")
    assert "f.toml [controller]" in str(e.value) and "sidelobe_envelope" in str(e.value) and says in str(e.value)
