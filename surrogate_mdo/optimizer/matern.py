"""The Matérn-5/2 cross-kernel between search designs and training inputs, compiled.

The surrogate search spends nearly all of its time here: on the launcher (14 outputs, 300
training points) NSGA-II and the polish evaluate about 10^5 designs per cycle, and the numpy
form (``cdist``, then five elementwise passes over the m x n matrix) cost 110 of a cycle's
125 s. One compiled pass per element computes the same kernel without the temporaries. Each
element is computed alone, in a fixed order, so the result does not depend on the machine's
thread count. With ``SURROGATE_MDO_NOJIT=1`` the numpy form runs instead, since the loops
uncompiled would take minutes per search.
"""

from __future__ import annotations

import math

import numpy as np

from scipy.spatial.distance import cdist

from surrogate_mdo.jit import JIT_ENABLED, njit


@njit(inline=True)
def root5_distance(U: np.ndarray, i: int, A: np.ndarray, j: int) -> float:
    """sqrt(5) |U[i] - A[j]|, the Matérn-5/2's scaled distance, summed in a fixed order."""
    s = 0.0
    for k in range(U.shape[1]):
        t = U[i, k] - A[j, k]
        s += t * t
    return math.sqrt(5.0) * math.sqrt(s)


@njit
def add_matern52(K: np.ndarray, U: np.ndarray, A: np.ndarray, amplitude: float) -> None:
    """K[i, j] += amplitude * (1 + r + r^2/3) exp(-r), r = sqrt(5) |U[i] - A[j]|, for inputs
    already divided by the length scales."""
    for i in range(U.shape[0]):
        for j in range(A.shape[0]):
            r = root5_distance(U, i, A, j)
            K[i, j] += amplitude * (1.0 + r + r * r / 3.0) * math.exp(-r)


def add_matern52_numpy(K: np.ndarray, U: np.ndarray, A: np.ndarray, amplitude: float) -> None:
    r = np.sqrt(5.0) * cdist(U, A)
    K += amplitude * (1.0 + r + r**2 / 3.0) * np.exp(-r)


if not JIT_ENABLED:
    add_matern52 = add_matern52_numpy  # noqa: F811
