"""Log marginal likelihood and its gradient for the surrogates' kernels, without the n x n x d
gradient tensor that scikit-learn's kernels build.

The kernel is c * Matern52(r) [+ c_2 * Matern52(r_2) | + c_t * (sigma0^2 + x.x')^2] + noise * I,
with r^2 = sum_k (x_k - x'_k)^2 / l_k^2, as ``gp._kernel`` builds it, and hyperparameters
in scikit-learn's order and log scale: [log c, log l_1..l_d, (log c_2, log l_2,1..l_2,d |
log c_t, log sigma0,) log noise]. The value and gradient equal
``GaussianProcessRegressor.log_marginal_likelihood(theta, eval_gradient=True)`` for the same
kernel (tested); only the arithmetic differs. With W = alpha alpha^T - K^-1 the gradient in
log l_k is 1/2 sum_ij W_ij dK_ij = sum_i a_ik^2 s_i - a_k^T P a_k, where a_k = x_k / l_k,
P = W o (5/3 c (1 + sqrt5 r) exp(-sqrt5 r)) and s = P 1: two matrix products instead of a
tensor of n^2 d elements, which stops fitting in cache at a few hundred points.

The likelihood search calls this a few hundred times per output and cycle, and the fit was 3/4
of the launcher's wall time. Two parts dominated each call: the Matérn terms (a distance matrix,
then six elementwise passes) and the inverse of K by solving against the identity. The terms
are now one compiled pass over the pairs
(``matern52_terms``), and the inverse comes from the Cholesky factor by LAPACK's ``potri``
(experiments/bench_gp_likelihood.py times both forms side by side). ``compiled=False``, the
default with ``SURROGATE_MDO_NOJIT=1``, runs the former numpy form with the inverse by solving.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import LinAlgError, cho_solve, cholesky
from scipy.linalg.lapack import dpotri
from scipy.spatial.distance import pdist, squareform

from surrogate_mdo.jit import JIT_ENABLED, njit

from .matern import root5_distance

JITTER = 1e-10  # GaussianProcessRegressor's default alpha, added to the diagonal


@njit
def matern52_terms(A: np.ndarray, amplitude: float, K: np.ndarray, K_m: np.ndarray, per_sq: np.ndarray) -> None:
    """For inputs A already divided by the length scales, with s = sqrt5 |a_i - a_j|:
    K_m = amplitude (1 + s + s^2/3) exp(-s), the Matérn's Gram matrix (also added to K), and
    per_sq = 5/3 amplitude (1 + s) exp(-s), its derivative in log l_k per (a_ik - a_jk)^2.
    Each pair is computed once, in a fixed order, and mirrored."""
    for i in range(A.shape[0]):
        K_m[i, i] = amplitude
        per_sq[i, i] = 5.0 / 3.0 * amplitude
        K[i, i] += amplitude
        for j in range(i):
            r = root5_distance(A, i, A, j)
            e = math.exp(-r)
            km = amplitude * (1.0 + r + r * r / 3.0) * e
            pm = 5.0 / 3.0 * amplitude * (1.0 + r) * e
            K_m[i, j] = km
            K_m[j, i] = km
            per_sq[i, j] = pm
            per_sq[j, i] = pm
            K[i, j] += km
            K[j, i] += km


def matern52_terms_numpy(A: np.ndarray, amplitude: float, K: np.ndarray, K_m: np.ndarray, per_sq: np.ndarray) -> None:
    r = squareform(pdist(A))
    e = np.exp(-np.sqrt(5.0) * r)
    K_m[:] = amplitude * (1.0 + np.sqrt(5.0) * r + 5.0 / 3.0 * r**2) * e
    per_sq[:] = 5.0 / 3.0 * amplitude * (1.0 + np.sqrt(5.0) * r) * e
    K += K_m


@njit
def _w_from_factor_inverse(alpha: np.ndarray, inverse_lower: np.ndarray) -> np.ndarray:
    """W = alpha alpha^T - K^-1 from the lower triangle of K^-1, mirrored, in one pass."""
    n = len(alpha)
    W = np.empty((n, n))
    for i in range(n):
        for j in range(i + 1):
            w = alpha[i] * alpha[j] - inverse_lower[i, j]
            W[i, j] = w
            W[j, i] = w
    return W


def _w_compiled(L: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    inv, info = dpotri(L, lower=1)   # K^-1 from the Cholesky factor, lower triangle only
    if info != 0:
        raise LinAlgError(f"potri failed on a Cholesky factor (info {info})")
    return _w_from_factor_inverse(alpha, inv)


def _w_numpy(L: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    return np.outer(alpha, alpha) - cho_solve((L, True), np.eye(len(L)), check_finite=False)


def negative_log_marginal_likelihood(theta: np.ndarray, X: np.ndarray, z: np.ndarray, kernel: str,
                                     compiled: bool = JIT_ENABLED):
    """(-LML, -gradient) at log-hyperparameters ``theta`` of ``kernel`` (one of
    ``gp.GP_KERNELS``); (inf, 0) where K is not positive definite."""
    terms, w_matrix = (matern52_terms, _w_compiled) if compiled else (matern52_terms_numpy, _w_numpy)
    n, d = X.shape
    n_matern = 2 if kernel == "matern+matern" else 1
    noise = np.exp(theta[-1])
    K = np.zeros((n, n))
    materns = []
    for m in range(n_matern):
        c, ls = np.exp(theta[m * (d + 1)]), np.exp(theta[m * (d + 1) + 1: (m + 1) * (d + 1)])
        A = np.ascontiguousarray(X / ls)
        K_m, per_sq = np.empty((n, n)), np.empty((n, n))
        terms(A, float(c), K, K_m, per_sq)
        materns.append((A, K_m, per_sq))
    if kernel == "matern+quadratic":
        c_t, s0_sq = np.exp(theta[d + 1]), np.exp(2.0 * theta[d + 2])
        base = s0_sq + X @ X.T
        K_t = c_t * base**2
        K += K_t
    K[np.diag_indices(n)] += noise + JITTER
    try:
        L = cholesky(K, lower=True, check_finite=False)
        alpha = cho_solve((L, True), z, check_finite=False)
        W = w_matrix(L, alpha)
    except LinAlgError:
        return np.inf, np.zeros_like(theta)
    lml = -0.5 * z @ alpha - np.log(np.diag(L)).sum() - 0.5 * n * np.log(2.0 * np.pi)
    grad = []
    for A, K_m, per_sq_distance in materns:
        P = W * per_sq_distance
        grad.append(0.5 * np.sum(W * K_m))
        grad.extend((A**2).T @ P.sum(axis=1) - np.sum(A * (P @ A), axis=0))
    if kernel == "matern+quadratic":
        grad.append(0.5 * np.sum(W * K_t))
        grad.append(0.5 * np.sum(W * (4.0 * c_t * s0_sq * base)))
    grad.append(0.5 * noise * np.trace(W))
    return -lml, -np.asarray(grad)
