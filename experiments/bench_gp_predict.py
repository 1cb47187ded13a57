"""Side by side: the Matérn-5/2 cross-kernel of the surrogate search's predictions, in numpy
(``cdist`` and elementwise passes, the form used before ``optimizer/matern.py``) and compiled,
on the same designs and training inputs.

    python experiments/bench_gp_predict.py

It prints the time of each and their ratio for a block of 2 800 designs (one polish round on
the launcher: 100 candidates x 2 x 14 axis moves) against 100, 300 and 1 000 training points,
and checks that both give the same kernel.
"""

from __future__ import annotations

import time

import numpy as np
from surrogate_mdo.optimizer.matern import add_matern52, add_matern52_numpy


def numpy_matern52(U: np.ndarray, A: np.ndarray, amplitude: float) -> np.ndarray:
    K = np.zeros((len(U), len(A)))
    add_matern52_numpy(K, U, A, amplitude)
    return K


def compiled_matern52(U: np.ndarray, A: np.ndarray, amplitude: float) -> np.ndarray:
    K = np.zeros((len(U), len(A)))
    add_matern52(K, U, A, amplitude)
    return K


def _seconds(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main() -> None:
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    rng = np.random.default_rng(0)
    d, m = 14, 2800
    U = rng.random((m, d)) / 0.4
    compiled_matern52(U[:2], U[:3], 1.0)  # compile (or load from the cache) before timing
    print("| designs | training points | numpy ms | compiled ms | ratio | max |difference| |")
    print("|---|---|---|---|---|---|")
    for n in (100, 300, 1000):
        A = rng.random((n, d)) / 0.4
        diff = float(np.max(np.abs(numpy_matern52(U, A, 1.3) - compiled_matern52(U, A, 1.3))))
        # alternate the two, so that a change of machine load falls on both alike
        t_np, t_jit = [], []
        for _ in range(5):
            t_np.append(_seconds(lambda: numpy_matern52(U, A, 1.3)))
            t_jit.append(_seconds(lambda: compiled_matern52(U, A, 1.3)))
        a, b = min(t_np), min(t_jit)
        print(f"| {m} | {n} | {1e3 * a:.1f} | {1e3 * b:.1f} | {a / b:.2f} | {diff:.1e} |")


if __name__ == "__main__":
    main()
