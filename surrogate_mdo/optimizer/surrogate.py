"""The surrogates of a problem: one model per modelled objective and constraint, plus a failure
model, fitted side by side and predicted together (the GPs themselves are in ``gp``).

A constraint is modelled, by default, as its bilog ``sign(g) log(1 + |g|)`` (Eriksson and
Poloczek, "Scalable constrained Bayesian optimization", AISTATS 2021; BoTorch's ``Bilog``
outcome transform), and its predictions are mapped back. The transform keeps the sign, so the
feasible boundary g = 0 is where it was, and it spreads the values near that boundary while
compressing designs that violate a constraint by orders of magnitude. Standardised as it came,
welded_beam's bending-stress constraint (median |g| 0.7, largest 1.3e4, sd 640) put the whole band
around the boundary within the noise a GP may fit (``GP.NOISE_MAX``).
"""

from __future__ import annotations

import os
import warnings
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from sklearn.exceptions import ConvergenceWarning

from .gp import GPSettings, OutputGP

FAILURE_KEY = "failed"


class OutputRBF:
    """One standardised output as a cubic radial-basis interpolant with a polynomial tail
    (SciPy's ``RBFInterpolator``): quadratic once there are twice as many points as quadratic
    terms, linear before. It reproduces a linear or quadratic output exactly, where a Matérn GP
    reverts to its mean between and beyond the data: OSY's constraints are linear and
    quadratic, and the corner of the front where four of them are active was never predicted
    feasible. It gives no standard deviation (0)."""

    def __init__(self, d: int):
        self.d = d
        self.mean, self.scale = 0.0, 1.0

    def fit(self, X: np.ndarray, y: np.ndarray) -> "OutputRBF":
        from scipy.interpolate import RBFInterpolator

        self.mean = float(np.mean(y))
        self.scale = float(np.std(y)) or 1.0
        quadratic_terms = (self.d + 1) * (self.d + 2) // 2
        degree = 2 if len(X) >= 2 * quadratic_terms else 1
        self._rbf = RBFInterpolator(X, (y - self.mean) / self.scale, kernel="cubic", degree=degree)
        return self

    def predict_mean(self, X: np.ndarray) -> np.ndarray:
        return self.mean + self.scale * self._rbf(np.atleast_2d(X))

    def predict(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        mu = self.predict_mean(X)
        return mu, np.zeros_like(mu)


MODEL_FAMILIES = ("gp", "rbf")
CONSTRAINT_WARPS = ("bilog", "none")


def bilog(y):
    return np.sign(y) * np.log1p(np.abs(y))


def bilog_inverse(z):
    return np.sign(z) * np.expm1(np.abs(z))


def output_keys(n_obj: int, n_constr: int) -> list[str]:
    return [f"f{i}" for i in range(n_obj)] + [f"g{i}" for i in range(n_constr)]


class SurrogateSet:
    """All outputs of a problem: GPs for the modelled ones, the problem's own function for the
    cheap exact ones, and a failure model when some training evaluations failed.

    The failure model is a GP regression on labels (+1 failed, -1 succeeded); its predicted mean
    is used as an extra constraint (<= 0), so the search steers away from regions that failed.
    """

    def __init__(self, problem, settings: GPSettings, families: tuple[str, ...] = ("gp",),
                 constraint_warp: str = "bilog"):
        if constraint_warp not in CONSTRAINT_WARPS:
            raise ValueError(f"unknown constraint warp {constraint_warp!r}; choose from {CONSTRAINT_WARPS}")
        self.families = families
        self.problem = problem
        self.settings = settings
        self.xl, self.xu = np.asarray(problem.xl, float), np.asarray(problem.xu, float)
        self.keys = output_keys(problem.n_obj, problem.n_ieq_constr)
        self.exact = sorted(exact_output_indices(problem))
        # keys of the outputs whose GP models their bilog: the modelled constraints (an RBF models
        # the value itself, which its polynomial tail can reproduce exactly)
        self.warped = ({key for j, key in enumerate(self.keys) if j >= problem.n_obj and j not in self.exact}
                       if constraint_warp == "bilog" else set())
        self.models: dict[str, OutputGP] = {}
        self.rbf: dict[str, OutputRBF] = {}
        self.choice: dict[str, str] = {}  # output key -> model family used by predict (default "gp")

    def to_unit(self, X):
        return (np.asarray(X, float) - self.xl) / (self.xu - self.xl)

    def from_unit(self, U):
        return self.xl + np.asarray(U, float) * (self.xu - self.xl)

    @property
    def has_failure_model(self) -> bool:
        return FAILURE_KEY in self.models

    def fit(self, X, Y, ok, rng, warm: dict | None, on_output=None) -> dict[str, list[float]]:
        """X designs, Y outputs [F | G] (rows of evaluations that are not ok are ignored), ok mask.
        ``on_output(k, K)`` is called before the first and after each of the K fits.

        The outputs are fitted side by side in threads (the linear algebra releases the GIL),
        each from its own generator drawn here in a fixed order, so the fits do not depend on
        how many run at once. The caller pins BLAS to one thread (``SurrogateNSGA2.propose``)."""
        warm = warm or {}
        U = self.to_unit(X)
        d = U.shape[1]
        jobs = [(key, U[ok], Y[ok, j]) for j, key in enumerate(self.keys) if j not in self.exact]
        if not np.all(ok):
            jobs.append((FAILURE_KEY, U, np.where(ok, -1.0, 1.0)))
        seeds = rng.integers(2**63 - 1, size=len(jobs))
        report = on_output or (lambda k, n: None)
        report(0, len(jobs))

        def fit_one(job, seed):
            key, U_fit, y = job
            model = OutputGP(d, self.settings)
            y = bilog(y) if key in self.warped else y
            return key, model, model.fit(U_fit, y, np.random.default_rng(seed), warm.get(key))

        fitted = []
        # A length scale at its bound is an irrelevant input, not a fault: scikit-learn warns of it
        # when a kernel is fitted through its own optimizer. warnings.catch_warnings swaps one
        # process-wide filter list, so a filter set inside each fit would not hold across the
        # threads: it is set here, in this thread, for as long as any fit runs.
        with warnings.catch_warnings(), ThreadPoolExecutor(max(1, min(len(jobs), os.cpu_count() or 1))) as pool:
            warnings.simplefilter("ignore", ConvergenceWarning)
            for item in pool.map(fit_one, jobs, seeds):  # in order, reported from this thread
                fitted.append(item)
                report(len(fitted), len(jobs))
        theta = {}
        for key, model, t in fitted:
            self.models[key], theta[key] = model, t
        if "rbf" in self.families:
            for key, U_fit, y in jobs:
                if key != FAILURE_KEY:
                    self.rbf[key] = OutputRBF(d).fit(U_fit, y)
        return theta

    def model(self, key: str, family: str | None = None):
        family = family or self.choice.get(key, "gp")
        return self.rbf[key] if family == "rbf" else self.models[key]

    def predict_families(self, X) -> dict[str, np.ndarray]:
        """Mean of every modelled output by every fitted family: {family: [n, outputs]}, NaN for
        exact outputs, to score the families on the batch once it is evaluated."""
        U = self.to_unit(np.atleast_2d(np.asarray(X, float)))
        out = {}
        for family in self.families:
            mu = np.full((len(U), len(self.keys)), np.nan)
            for j, key in enumerate(self.keys):
                if j not in self.exact:
                    mu[:, j] = self._unwarp_mean(key, family, self.model(key, family).predict_mean(U))
            out[family] = mu
        return out

    def objective_errors(self, X_train, F_train, X_test, F_test) -> np.ndarray:
        """|prediction - truth| / output scale of each modelled objective at X_test, from the
        fitted hyperparameters conditioned on (X_train, F_train) only: how well the model of
        this cycle would have predicted a held-out batch."""
        U, V = self.to_unit(X_train), self.to_unit(X_test)
        errs = [np.abs(self.models[k].conditioned(U, F_train[:, j]).predict(V)[0] - F_test[:, j]) / self.models[k].scale
                for j, k in enumerate(self.keys[: self.problem.n_obj]) if k in self.models]
        return np.array(errs).T if errs else np.zeros((len(X_test), 0))

    def _is_warped(self, key: str, family: str) -> bool:
        return family == "gp" and key in self.warped

    def _unwarp_mean(self, key: str, family: str, mu: np.ndarray) -> np.ndarray:
        return bilog_inverse(mu) if self._is_warped(key, family) else mu

    def predict(self, X, constraint_sd: bool = True) -> "Prediction":
        """Predictions at X; ``constraint_sd=False`` leaves the constraints' sd at 0 instead of
        computing it (the search uses only their means: 5x fewer solves on the launcher)."""
        X = np.atleast_2d(np.asarray(X, float))
        U = self.to_unit(X)
        mu = np.empty((len(X), len(self.keys)))
        sd = np.zeros_like(mu)
        exact = exact_outputs(self.problem, X) if self.exact else {}
        n_obj = self.problem.n_obj
        for j, key in enumerate(self.keys):
            family = self.choice.get(key, "gp")
            if j in exact:
                mu[:, j] = exact[j]
            elif j < n_obj or constraint_sd:
                m, sd[:, j] = self.model(key).predict(U)
                mu[:, j] = self._unwarp_mean(key, family, m)
                if self._is_warped(key, family):  # to first order: the slope of the inverse times the sd
                    sd[:, j] *= np.exp(np.abs(m))
            else:
                mu[:, j] = self._unwarp_mean(key, family, self.model(key).predict_mean(U))
        fail = self.models[FAILURE_KEY].predict_mean(U) if self.has_failure_model else None
        relative = [sd[:, j] / self.models[k].prior_sd for j, k in enumerate(self.keys[:n_obj])
                    if k in self.models and self.choice.get(k, "gp") == "gp"]
        trust = np.max(relative, axis=0) if relative else np.zeros(len(X))
        return Prediction(mu=mu, sd=sd, fail=fail, relative_sd=trust)


@dataclass(frozen=True)
class Prediction:
    """mu, sd: mean and standard deviation of [F | G] (sd 0 for exact outputs); fail: the failure
    model's mean (None without one); relative_sd: the largest objective sd as a fraction of that
    GP's prior sd (0 near data, 1 far from it)."""

    mu: np.ndarray
    sd: np.ndarray
    fail: np.ndarray | None
    relative_sd: np.ndarray


def exact_outputs(problem, X) -> dict[int, np.ndarray]:
    """The problem's cheap exact outputs at X, keyed by index into [F | G]; {} if it declares none."""
    fn = getattr(problem, "exact_outputs", None)
    if fn is None:
        return {}
    return {int(k): np.asarray(v, float).reshape(len(X)) for k, v in fn(np.atleast_2d(X)).items()}


def exact_output_indices(problem) -> set[int]:
    probe = np.asarray(problem.xl, float)[None, :]
    idx = set(exact_outputs(problem, probe))
    n_out = problem.n_obj + problem.n_ieq_constr
    if any(not 0 <= i < n_out for i in idx):
        raise ValueError(f"exact_outputs keys must index [F | G], 0..{n_out - 1}; got {sorted(idx)}")
    return idx
