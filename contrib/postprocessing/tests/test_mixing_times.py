"""Flows-through (Eq. 7.25), times to 70/80/90/95 % mixing and the NNM principal
component rule (thesis 7.5.3)."""

import numpy as np
import pytest

from eunoe_post.mixing_indices import flows_through, mixing_times, nnm_principal_component, time_to_reach


def test_flows_through():
    np.testing.assert_allclose(flows_through([10.0, 12.0, 20.0], 10.0, 0.25, 1.1), [0.0, 0.5 / 1.1, 2.5 / 1.1])


def test_times_of_exponential_mixing():
    """M = 1 - exp(-k N): N_level = -ln(1 - level) / k; linear interpolation on 400
    outputs is within 0.1 %."""
    k = 3.0
    n = np.linspace(0, 2, 401)
    m = 1.0 - np.exp(-k * n)
    got = mixing_times(n, m)
    for level, value in got.items():
        assert value == pytest.approx(-np.log(1 - level) / k, rel=1e-3)
    assert np.isnan(time_to_reach(n, 0.5 * m, 0.9))


def test_nnm_principal_component():
    n = np.linspace(0, 1, 101)
    fast, slow = 1 - np.exp(-8 * n), 1 - np.exp(-4 * n)
    comp, crit, vals = nnm_principal_component(n, {"r": fast, "theta": fast, "z": slow})
    assert comp == "z" and crit == "N_flows^90"
    assert vals["z"] == pytest.approx(np.log(10) / 4, rel=1e-3)
    # none reaches 90 %: the smallest M_max / N_flows^max is the slowest
    comp, crit, vals = nnm_principal_component(n, {"r": 0.5 * fast, "theta": 0.3 * fast, "z": 0.4 * slow})
    assert comp == "theta" and crit == "M_max/N_flows^max"
