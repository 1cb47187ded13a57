"""The fast log marginal likelihood equals scikit-learn's, value and gradient, for every kernel, in
its compiled form and in its numpy form."""

import numpy as np
import pytest
from sklearn.gaussian_process import GaussianProcessRegressor

from surrogate_mdo.optimizer.likelihood import negative_log_marginal_likelihood
from surrogate_mdo.optimizer.gp import GP_KERNELS, GPSettings, _kernel


@pytest.mark.parametrize("compiled", (True, False))
@pytest.mark.parametrize("kernel", GP_KERNELS)
def test_matches_scikit_learn(kernel, compiled):
    rng = np.random.default_rng(3)
    X = rng.random((60, 7))
    z = np.sin(4 * X[:, 0]) + (X[:, 1] - 0.5) ** 2 + 0.3 * X[:, 2] * X[:, 3]
    z = (z - z.mean()) / z.std()
    k = _kernel(7, GPSettings(kernel=kernel))
    gp = GaussianProcessRegressor(k, optimizer=None).fit(X, z)
    for _ in range(5):
        theta = np.clip(k.theta + rng.normal(0.0, 1.0, len(k.theta)), *k.bounds.T)
        lml, grad = gp.log_marginal_likelihood(theta, eval_gradient=True)
        value, gradient = negative_log_marginal_likelihood(theta, X, z, kernel, compiled=compiled)
        assert value == pytest.approx(-lml, rel=1e-10, abs=1e-9)
        np.testing.assert_allclose(gradient, -grad, rtol=1e-8, atol=1e-8 * np.max(np.abs(grad)))


@pytest.mark.parametrize("compiled", (True, False))
def test_not_positive_definite_is_infinite(compiled):
    # identical points and an amplitude so large that the jitter is lost in rounding
    X = np.zeros((4, 2))
    theta = np.array([40.0, 0.0, 0.0, np.log(1e-300)])
    value, gradient = negative_log_marginal_likelihood(theta, X, np.array([1.0, -1.0, 1.0, -1.0]), "matern",
                                                       compiled=compiled)
    assert value == np.inf and not gradient.any()
