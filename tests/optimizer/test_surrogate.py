"""The GP kernel options: the quadratic trend, and the rejection of unknown options."""

import numpy as np
import pytest

from surrogate_mdo.optimizer import SurrogateNSGA2
from surrogate_mdo.optimizer.surrogate import GPSettings, OutputGP


def _bowl(X):
    return np.sum((X - 0.5) ** 2, axis=1)


def _extrapolation_error(trend: str) -> float:
    """Trained on one corner of the cube, tested on the opposite one, where the bowl rises again."""
    rng = np.random.default_rng(3)
    X_train = rng.uniform(0.0, 0.55, (40, 4))
    X_test = rng.uniform(0.75, 1.0, (200, 4))
    gp = OutputGP(4, GPSettings(restarts=1, trend=trend))
    gp.fit(X_train, _bowl(X_train), np.random.default_rng(0))
    return float(np.sqrt(np.mean((gp.predict(X_test)[0] - _bowl(X_test)) ** 2)))


def test_quadratic_trend_extrapolates_a_bowl_as_a_bowl():
    plain, trend = _extrapolation_error("none"), _extrapolation_error("quadratic")
    assert trend < 0.2 * plain


@pytest.mark.parametrize("trend", ["none", "quadratic"])
def test_prior_sd_is_the_sd_far_from_the_data_of_the_matern_part(trend):
    rng = np.random.default_rng(1)
    X = rng.uniform(0.0, 1.0, (30, 3))
    gp = OutputGP(3, GPSettings(restarts=0, trend=trend))
    gp.fit(X, np.sin(6 * X[:, 0]) + X[:, 1], rng)
    near = gp.predict(X[:5])[1]
    assert gp.prior_sd > 0 and np.all(near < 0.05 * gp.prior_sd)


@pytest.mark.parametrize("option", [{"gp_trend": "cubic"}, {"unconstrained_infill": "best"}, {"infill": "ei"}])
def test_unknown_options_are_refused_by_name(option):
    with pytest.raises(ValueError, match=next(iter(option.values()))):
        SurrogateNSGA2(**option)
