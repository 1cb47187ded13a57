"""The Gaussian process of one standardised output.

Inputs are in the unit cube and each output is standardised. Each GP has its own anisotropic
Matérn-5/2 kernel times a constant, plus white noise (``kernel="matern"``). ``"matern+matern"``
adds a second such Matérn with its own amplitude and length scales. Either part can ignore an
input by taking the upper length-scale bound, so the sum can represent an output that is the sum
of effects of separate groups of inputs. A GP that has learned such a split transfers what it
learned about one group (DTLZ2's distance variables, say) to values of the other group that it
has not seen yet. ``"matern+quadratic"`` adds a quadratic-polynomial kernel instead, which
extrapolates a bowl-shaped output as a bowl.

Hyperparameters are fitted by L-BFGS-B on the log marginal likelihood from the previous
optimum (warm start) and from ``restarts`` random starts drawn from the cycle's generator.
Among the optima the GP uses the most likely; with ``select="leave_one_out"`` another one when it
predicts each training output from the others clearly better. A spiky optimum, one with a length
scale at its lower bound, fits single points: as the most likely it yields to any optimum that
predicts them 1.5x better, and from the warm start it gets the kernel's default start as one more
candidate. The likelihood alone (``"likelihood"``) kept a warm-started optimum with spiky length
scales that predicted missed orbits as met, cycle after cycle, in a launcher run
(docs/optimizer.md).
Above ``max_fit_points`` training points they are fitted on a random subset of that size and
the GP is then conditioned on all points: the likelihood gradient dominates the cycle, while a
few hundred points already pin down the hyperparameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_triangular
from scipy.optimize import minimize as scipy_minimize
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel, DotProduct, Exponentiation, Matern, WhiteKernel

from .likelihood import JITTER, negative_log_marginal_likelihood
from .matern import add_matern52

GP_KERNELS = ("matern", "matern+matern", "matern+quadratic")
GP_SELECTIONS = ("likelihood", "leave_one_out")
# select="leave_one_out" overrules the likelihood only when another optimum predicts the left-out
# training outputs clearly better: by this factor in mean squared error, and by this much in
# squared output sds. Optima of near-equal likelihood often differ in that error by 1.0-1.3x,
# and by 2x where both are ~1e-5; the spiky optimum of the launcher's perigee (seed 3,
# cycle 9) erred 0.064 against the default start's 0.032.
LOO_MARGIN = 1.5
LOO_FLOOR = 0.01
# ... except for a most likely optimum with a length scale at its lower bound, which the margin
# alone overrules: on ZDT1 such optima, 3-56 nats more likely than the warm start's, predicted
# whole batches off the front (g - 1 up to 0.13) and erred on the left-out outputs 2-7x more
# than another optimum, yet by only 0.9-2e-3 squared output sds.

# L-BFGS-B stops once an iteration improves the negative log likelihood by less than this
# fraction of it (SciPy's default, 2.2e-9, ran most searches to the iteration cap). On nine
# launcher outputs at 200 points a search from the default start then took a median of 55
# likelihood evaluations instead of 108, and ended within 0.6 nats of the default's optimum.
# With it the launcher's study (seed 1, 300 evaluations) ran in 0.68x the wall time; over the
# protocol's 10 seeds the medians moved by at most 0.002 (docs/optimizer.md).
LIKELIHOOD_FTOL = 1e-6


@dataclass(frozen=True)
class GPSettings:
    restarts: int = 2
    max_fit_points: int = 200
    max_iter: int = 100
    length_scale_bounds: tuple[float, float] = (1e-2, 1e2)
    noise_bounds: tuple[float, float] = (1e-9, 1e-4)
    kernel: str = "matern"
    select: str = "likelihood"

    def __post_init__(self):
        if self.select not in GP_SELECTIONS:
            raise ValueError(f"unknown GP selection {self.select!r}; choose from {GP_SELECTIONS}")
        if self.kernel not in GP_KERNELS:
            raise ValueError(f"unknown gp_kernel {self.kernel!r}; choose from {GP_KERNELS}")


def _kernel(d: int, s: GPSettings):
    k = ConstantKernel(1.0, (1e-2, 1e2)) * Matern(
        length_scale=np.full(d, 0.5), length_scale_bounds=s.length_scale_bounds, nu=2.5)
    if s.kernel == "matern+quadratic":
        k = k + ConstantKernel(0.1, (1e-4, 1e2)) * Exponentiation(DotProduct(1.0, (1e-2, 1e2)), 2)
    elif s.kernel == "matern+matern":
        # a different start from the first part's, or the two would stay identical
        k = k + ConstantKernel(0.1, (1e-4, 1e2)) * Matern(
            length_scale=np.full(d, 2.0), length_scale_bounds=s.length_scale_bounds, nu=2.5)
    return k + WhiteKernel(1e-6, s.noise_bounds)


def leave_one_out_error(kernel, X: np.ndarray, z: np.ndarray) -> float:
    """Mean squared error of the GP's predictions of each training output from all the others,
    with the kernel's hyperparameters fixed: r_i = [K^-1 z]_i / [K^-1]_ii (Rasmussen & Williams,
    Gaussian Processes for Machine Learning, sec. 5.4.2), from one inverse of K; inf when K is
    singular."""
    K = kernel(X)
    K[np.diag_indices_from(K)] += JITTER
    try:
        K_inv = np.linalg.inv(K)
    except np.linalg.LinAlgError:
        return float("inf")
    residual = (K_inv @ z) / np.diag(K_inv)
    error = float(np.mean(residual**2))
    return error if np.isfinite(error) else float("inf")


def _has_length_scale_at_lower_bound(kernel, theta) -> bool:
    """Whether some Matérn length scale of ``theta`` (log) sits at its lower bound."""
    names = [h.name for h in kernel.hyperparameters for _ in range(h.n_elements)]
    lower = kernel.bounds[:, 0]
    return any(name.endswith("length_scale") and t <= low + 1e-9 for name, t, low in zip(names, theta, lower))


def _conditioned_gp(kernel, X, z) -> GaussianProcessRegressor:
    """A GP with fixed hyperparameters conditioned on (X, z)."""
    return GaussianProcessRegressor(kernel, optimizer=None, normalize_y=False).fit(X, z)


class _Posterior:
    """Mean and standard deviation of a fitted GP, from the kernel's parameters, the training
    inputs, alpha and the inverse Cholesky factor: the same values as
    ``GaussianProcessRegressor.predict(return_std=True)`` (tested), without the kernel objects
    and input checks that made it the larger part of a search's predictions."""

    def __init__(self, gp: GaussianProcessRegressor, kernel: str):
        theta = np.exp(gp.kernel_.theta)
        X = gp.X_train_
        d = X.shape[1]
        n_matern = 2 if kernel == "matern+matern" else 1
        self.X = X
        self.parts = [(theta[m * (d + 1)], theta[m * (d + 1) + 1: (m + 1) * (d + 1)]) for m in range(n_matern)]
        self._scaled = [np.ascontiguousarray(X / ls) for _, ls in self.parts]
        self.quadratic = (theta[d + 1], theta[d + 2] ** 2) if kernel == "matern+quadratic" else None
        self.noise = theta[-1]
        self.alpha = gp.alpha_
        self.L_inv = solve_triangular(gp.L_, np.eye(len(X)), lower=True)

    def mean(self, U: np.ndarray) -> np.ndarray:
        return self._cross(U)[0] @ self.alpha

    def __call__(self, U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        K, prior = self._cross(U)
        V = K @ self.L_inv.T
        return K @ self.alpha, np.sqrt(np.maximum(prior - np.sum(V * V, axis=1), 0.0))

    def _cross(self, U: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Kernel between U and the training inputs, and the prior variance at U."""
        K = np.zeros((len(U), len(self.alpha)))
        prior = np.full(len(U), self.noise)
        for (c, ls), A in zip(self.parts, self._scaled):
            add_matern52(K, np.ascontiguousarray(U / ls), A, float(c))
            prior += c
        if self.quadratic is not None:
            c_t, s0_sq = self.quadratic
            K += c_t * (s0_sq + U @ self.X.T) ** 2
            prior += c_t * (s0_sq + np.sum(U * U, axis=1)) ** 2
        return K, prior


class OutputGP:
    """One standardised output."""

    def __init__(self, d: int, settings: GPSettings):
        self.d, self.settings = d, settings
        self.gp: GaussianProcessRegressor | None = None
        self.mean, self.scale = 0.0, 1.0

    def _lbfgs(self, initial_theta, bounds):
        # scikit-learn's own objective builds an n x n x d gradient tensor; ours gives the same
        # values from matrix products (``likelihood``), 5-9x faster at 100-300 points
        # (experiments/bench_gp_likelihood.py)
        X, z = self._fit_data
        res = scipy_minimize(negative_log_marginal_likelihood, initial_theta, args=(X, z, self.settings.kernel),
                             method="L-BFGS-B", jac=True, bounds=bounds,
                             options={"maxiter": self.settings.max_iter, "ftol": LIKELIHOOD_FTOL})
        return res.x, res.fun

    def fit(self, X: np.ndarray, y: np.ndarray, rng: np.random.Generator, warm_theta=None) -> list[float]:
        self.mean = float(np.mean(y))
        self.scale = float(np.std(y)) or 1.0
        z = (y - self.mean) / self.scale
        restart_seed = int(rng.integers(2**31 - 1))
        subset = None
        if len(X) > self.settings.max_fit_points:
            subset = np.sort(rng.choice(len(X), self.settings.max_fit_points, replace=False))
        self._fit_data = (X, z) if subset is None else (X[subset], z[subset])
        kernel = _kernel(self.d, self.settings)
        bounds = kernel.bounds
        warm = warm_theta is not None and len(warm_theta) == len(kernel.theta)
        optima = [self._lbfgs(np.clip(warm_theta, *bounds.T) if warm else kernel.theta, bounds)]
        if warm and self.settings.select == "leave_one_out" and _has_length_scale_at_lower_bound(kernel, optima[0][0]):
            # a spiky warm optimum, and on a cycle without restarts the only candidate
            optima.append(self._lbfgs(kernel.theta, bounds))
        # drawn as GaussianProcessRegressor(n_restarts_optimizer=..., random_state=restart_seed) draws them
        draws = np.random.RandomState(restart_seed)
        optima += [self._lbfgs(draws.uniform(bounds[:, 0], bounds[:, 1]), bounds) for _ in range(self.settings.restarts)]
        best = int(np.argmin([nll for _, nll in optima]))
        if self.settings.select == "leave_one_out" and len(optima) > 1:
            errors = [leave_one_out_error(kernel.clone_with_theta(theta), X, z) for theta, _ in optima]
            predicts_best = int(np.argmin(errors))
            spiky = _has_length_scale_at_lower_bound(kernel, optima[best][0])
            if errors[best] > LOO_MARGIN * errors[predicts_best] and (
                    spiky or errors[best] - errors[predicts_best] > LOO_FLOOR):
                best = predicts_best
        self.gp = _conditioned_gp(kernel.clone_with_theta(optima[best][0]), X, z)
        self._posterior = _Posterior(self.gp, self.settings.kernel)
        return [float(t) for t in self.gp.kernel_.theta]

    def conditioned(self, X: np.ndarray, y: np.ndarray) -> "OutputGP":
        """The same hyperparameters and output scaling, conditioned on other data."""
        other = OutputGP(self.d, self.settings)
        other.mean, other.scale = self.mean, self.scale
        other.gp = _conditioned_gp(self.gp.kernel_, X, (y - self.mean) / self.scale)
        other._posterior = _Posterior(other.gp, self.settings.kernel)
        return other

    def predict(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        mu, sd = self._posterior(np.atleast_2d(np.asarray(X, float)))
        return self.mean + self.scale * mu, self.scale * sd

    def predict_mean(self, X: np.ndarray) -> np.ndarray:
        return self.mean + self.scale * self._posterior.mean(np.atleast_2d(np.asarray(X, float)))

    @property
    def prior_sd(self) -> float:
        """Standard deviation far from all data: the Matern amplitudes (a quadratic trend's
        variance grows without bound, so it is left out)."""
        k = self.gp.kernel_.k1
        if self.settings.kernel == "matern":
            return self.scale * float(np.sqrt(k.k1.constant_value))
        amplitudes = [k.k1.k1.constant_value] + ([k.k2.k1.constant_value] if self.settings.kernel == "matern+matern" else [])
        return self.scale * float(np.sqrt(sum(amplitudes)))
