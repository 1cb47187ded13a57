"""The GP kernel options: what the added kernels extrapolate, and the rejection of unknown options."""

import numpy as np
import pytest

from surrogate_mdo.optimizer import GP, Infill, SurrogateNSGA2, TrustRegion
from surrogate_mdo.optimizer.gp import GP_KERNELS, GPSettings, OutputGP


def _bowl(X):
    return np.sum((X - 0.5) ** 2, axis=1)


def _extrapolation_error(kernel: str) -> float:
    """Trained on one corner of the cube, tested on the opposite one, where the bowl rises again."""
    rng = np.random.default_rng(3)
    X_train = rng.uniform(0.0, 0.55, (40, 4))
    X_test = rng.uniform(0.75, 1.0, (200, 4))
    gp = OutputGP(4, GPSettings(restarts=1, kernel=kernel))
    gp.fit(X_train, _bowl(X_train), np.random.default_rng(0))
    return float(np.sqrt(np.mean((gp.predict(X_test)[0] - _bowl(X_test)) ** 2)))


def test_quadratic_trend_extrapolates_a_bowl_as_a_bowl():
    plain, trend = _extrapolation_error("matern"), _extrapolation_error("matern+quadratic")
    assert trend < 0.2 * plain


def _separable(X):
    return np.sin(3 * X[:, 0]) + np.sum((X[:, 1:] - 0.5) ** 2, axis=1)


def _transfer_error(kernel: str) -> float:
    """x0 in [0, 0.4] seen with every value of the other inputs; x0 in [0.6, 1] seen only with
    the others in [0, 0.3], and tested with them in [0.5, 1]."""
    rng = np.random.default_rng(3)
    X_full = np.column_stack([rng.uniform(0.0, 0.4, 30), rng.uniform(0.0, 1.0, (30, 3))])
    X_corner = np.column_stack([rng.uniform(0.6, 1.0, 15), rng.uniform(0.0, 0.3, (15, 3))])
    X_test = np.column_stack([rng.uniform(0.6, 1.0, 200), rng.uniform(0.5, 1.0, (200, 3))])
    X_train = np.vstack([X_full, X_corner])
    gp = OutputGP(4, GPSettings(restarts=2, kernel=kernel))
    gp.fit(X_train, _separable(X_train), np.random.default_rng(0))
    return float(np.sqrt(np.mean((gp.predict(X_test)[0] - _separable(X_test)) ** 2)))


def test_sum_of_materns_carries_a_separate_effect_to_unseen_regions():
    assert _transfer_error("matern+matern") < 0.5 * _transfer_error("matern")


@pytest.mark.parametrize("kernel", GP_KERNELS)
def test_prior_sd_is_the_sd_far_from_the_data_of_the_matern_part(kernel):
    rng = np.random.default_rng(1)
    X = rng.uniform(0.0, 1.0, (30, 3))
    gp = OutputGP(3, GPSettings(restarts=0, kernel=kernel))
    gp.fit(X, np.sin(6 * X[:, 0]) + X[:, 1], rng)
    near = gp.predict(X[:5])[1]
    assert gp.prior_sd > 0 and np.all(near < 0.05 * gp.prior_sd)


@pytest.mark.parametrize("kind, option", [(GP, {"kernel": "cubic"}), (Infill, {"unconstrained_criterion": "best"}),
                                          (Infill, {"criterion": "ei"}), (Infill, {"hv_box": "all"}),
                                          (GP, {"models": ("rbf",)}), (TrustRegion, {"radius_max": 2.0}),
                                          (GP, {"select": "aic"})])
def test_unknown_options_are_refused_by_name(kind, option):
    with pytest.raises(ValueError, match=next(iter(option))):
        kind(**option)


def test_settings_are_given_as_their_groups():
    with pytest.raises(TypeError, match="gp must be a GP"):
        SurrogateNSGA2(gp={"kernel": "matern"})



def test_fits_side_by_side_show_no_convergence_warnings(monkeypatch):
    """A length scale at its bound warns (ConvergenceWarning) inside a fit, and the fits run in
    threads. A filter that a fit sets for itself does not hold across threads, so the whole fit of
    the set must hold it: here every output's fit warns before it starts, from its thread."""
    import warnings

    from pymoo.core.problem import Problem
    from sklearn.exceptions import ConvergenceWarning

    from surrogate_mdo.optimizer.surrogate import SurrogateSet

    class _FirstInputOnly(Problem):
        def __init__(self):
            super().__init__(n_var=6, n_obj=2, n_ieq_constr=4, xl=np.zeros(6), xu=np.ones(6))

    fit = OutputGP.fit

    def warning_fit(self, *args, **kwargs):
        warnings.warn("length scale at its bound", ConvergenceWarning)
        return fit(self, *args, **kwargs)

    monkeypatch.setattr(OutputGP, "fit", warning_fit)
    rng = np.random.default_rng(0)
    X = rng.random((30, 6))
    Y = np.column_stack([np.sin(3 * X[:, 0]) * (k + 1) for k in range(6)])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        SurrogateSet(_FirstInputOnly(), GPSettings(restarts=0)).fit(X, Y, np.ones(30, bool), rng, None)
    assert not [w for w in caught if issubclass(w.category, ConvergenceWarning)]
