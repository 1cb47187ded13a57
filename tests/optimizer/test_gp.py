"""The GP posterior the search evaluates, against scikit-learn's."""

import numpy as np
import pytest

from surrogate_mdo.optimizer.gp import GP_KERNELS, GPSettings, OutputGP


@pytest.mark.parametrize("kernel", GP_KERNELS)
def test_posterior_equals_scikit_learn_predict(kernel):
    rng = np.random.default_rng(0)
    X, T = rng.random((60, 4)), rng.random((50, 4))
    gp = OutputGP(4, GPSettings(kernel=kernel, restarts=0, max_iter=30))
    gp.fit(X, np.sin(3 * X[:, 0]) + X[:, 1] ** 2, rng)
    mu, sd = gp.predict(T)
    mu_ref, sd_ref = gp.gp.predict(T, return_std=True)
    assert np.allclose(mu, gp.mean + gp.scale * mu_ref, rtol=0, atol=1e-9)
    assert np.allclose(sd, gp.scale * sd_ref, rtol=0, atol=1e-9)
    assert np.allclose(gp.predict_mean(T), mu, rtol=0, atol=1e-12)


def _smooth_data(n=40, d=3, seed=1):
    rng = np.random.default_rng(seed)
    X = rng.random((n, d))
    return X, np.sin(3 * X[:, 0]) + X[:, 1] ** 2, rng


@pytest.mark.filterwarnings("ignore::sklearn.exceptions.ConvergenceWarning")  # scikit-learn's own fit
def test_likelihood_choice_is_scikit_learns_choice_among_the_same_starts():
    """The fit runs the warm start and the restarts itself; under select="likelihood" it must
    end on the optimum scikit-learn's own restarts end on, drawn from the same seed."""
    from sklearn.gaussian_process import GaussianProcessRegressor

    from surrogate_mdo.optimizer.gp import _kernel

    X, y, _ = _smooth_data()
    settings = GPSettings(kernel="matern+matern", restarts=2, max_iter=40, select="likelihood")
    gp = OutputGP(3, settings)
    theta = gp.fit(X, y, np.random.default_rng(7), warm_theta=None)
    z = (y - gp.mean) / gp.scale
    seed = int(np.random.default_rng(7).integers(2**31 - 1))
    reference = GaussianProcessRegressor(_kernel(3, settings), optimizer=lambda f, t, bounds: gp._lbfgs(t, bounds),
                                         n_restarts_optimizer=2, random_state=seed).fit(X, z)
    assert np.array_equal(theta, reference.kernel_.theta)


def test_leave_one_out_error_equals_refitting_without_each_point():
    from surrogate_mdo.optimizer.gp import _conditioned_gp, _kernel, leave_one_out_error

    X, y, _ = _smooth_data(n=25)
    z = (y - y.mean()) / y.std()
    kernel = _kernel(3, GPSettings()).clone_with_theta(np.log([0.8, 0.3, 0.5, 2.0, 1e-6]))
    residuals = [z[i] - _conditioned_gp(kernel, np.delete(X, i, 0), np.delete(z, i)).predict(X[i:i + 1])[0]
                 for i in range(len(X))]
    assert np.isclose(leave_one_out_error(kernel, X, z), np.mean(np.square(residuals)), rtol=1e-6)


@pytest.mark.parametrize("select, expected", [("likelihood", 0), ("leave_one_out", 1)])
def test_the_choice_among_optima_follows_the_selection(monkeypatch, select, expected):
    """Two optima: spiky length scales with the higher likelihood, smooth ones with the lower.
    The likelihood keeps the spiky one; leave-one-out prediction prefers the smooth one."""
    X, y, rng = _smooth_data()
    spiky = np.log([1.0, 0.01, 0.01, 0.01, 1e-6])
    smooth = np.log([1.0, 0.5, 0.5, 2.0, 1e-6])
    optima = iter([(spiky, -100.0), (smooth, 0.0)])
    monkeypatch.setattr(OutputGP, "_lbfgs", lambda self, theta0, bounds: next(optima))
    gp = OutputGP(3, GPSettings(restarts=0, select=select))
    theta = gp.fit(X, y, rng, warm_theta=spiky)  # warm start, then the default start
    assert np.allclose(theta, (spiky, smooth)[expected])


@pytest.mark.parametrize("likely_length_scale, ratio, expected", [(0.3, 2.0, 0), (0.01, 2.0, 1), (0.01, 1.2, 0)])
def test_a_spiky_most_likely_optimum_yields_to_the_margin_alone(monkeypatch, likely_length_scale, ratio, expected):
    """Another optimum predicts the left-out outputs ``ratio`` times better than the most likely,
    by less than LOO_FLOOR. A smooth most likely optimum is kept; one with a length scale at the
    lower bound (0.01) yields once the ratio passes LOO_MARGIN (1.5)."""
    import surrogate_mdo.optimizer.gp as gp_module

    X, y, rng = _smooth_data()
    likely = np.log([1.0, likely_length_scale, 0.5, 0.5, 1e-6])
    other = np.log([1.0, 0.5, 0.5, 2.0, 1e-6])
    monkeypatch.setattr(OutputGP, "_lbfgs", lambda self, theta0, bounds: (
        (likely, -100.0) if np.allclose(theta0, likely) else (other, 0.0)))
    monkeypatch.setattr(gp_module, "leave_one_out_error",
                        lambda kernel, X, z: ratio * 1e-3 if np.allclose(kernel.theta, likely) else 1e-3)
    theta = OutputGP(3, GPSettings(restarts=1, select="leave_one_out")).fit(X, y, rng, warm_theta=likely)
    assert np.allclose(theta, (likely, other)[expected])


@pytest.mark.parametrize("warm_length_scale, fits", [(0.5, 1), (0.01, 2)])
def test_the_default_start_runs_only_after_a_spiky_warm_optimum(monkeypatch, warm_length_scale, fits):
    """Without restarts the warm start is the only fit, unless its optimum has a length scale at
    the lower bound (0.01): then the kernel's default start is fitted too."""
    X, y, rng = _smooth_data()
    warm = np.log([1.0, warm_length_scale, 0.5, 0.5, 1e-6])
    calls = []
    monkeypatch.setattr(OutputGP, "_lbfgs", lambda self, theta0, bounds: calls.append(theta0) or (theta0, 0.0))
    OutputGP(3, GPSettings(restarts=0, select="leave_one_out")).fit(X, y, rng, warm_theta=warm)
    assert len(calls) == fits
