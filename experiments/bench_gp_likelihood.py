"""Side by side: one log-marginal-likelihood + gradient evaluation with scikit-learn's kernels
and with ``surrogate_mdo.optimizer.likelihood`` in its numpy form (``compiled=False``, the form
used until the compiled one) and its compiled form, on the same data and hyperparameters.

    python experiments/bench_gp_likelihood.py

It prints the time of each and the ratios at n = 100, 200, 300 and 1000 training points, in
12 and 16 dimensions (16: the launcher's design space), and checks that all give the same value.
"""

from __future__ import annotations

import time

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor

from surrogate_mdo.optimizer.likelihood import negative_log_marginal_likelihood
from surrogate_mdo.optimizer.gp import GP_KERNELS, GPSettings, _kernel


def _best_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)
    rng = np.random.default_rng(0)
    print("| n | d | kernel | scikit-learn ms | numpy form ms | compiled ms | scikit-learn / compiled "
          "| numpy / compiled | largest |value difference| |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in (12, 16):
        for n in (100, 200, 300, 1000):
            for kernel in GP_KERNELS:
                X = rng.random((n, d))
                z = np.cos(3 * X[:, 0]) * (1 + np.sum((X[:, 2:] - 0.5) ** 2, axis=1))
                z = (z - z.mean()) / z.std()
                k = _kernel(d, GPSettings(kernel=kernel))
                gp = GaussianProcessRegressor(k, optimizer=None).fit(X, z)
                theta = k.theta
                repeats = 3 if n >= 1000 else 10
                t_sk = _best_time(lambda: gp.log_marginal_likelihood(theta, eval_gradient=True), repeats)
                forms = {}
                for compiled in (False, True):
                    forms[compiled] = _best_time(
                        lambda: negative_log_marginal_likelihood(theta, X, z, kernel, compiled=compiled), repeats)
                lml = gp.log_marginal_likelihood(theta)
                diff = max(abs(lml + negative_log_marginal_likelihood(theta, X, z, kernel, compiled=c)[0])
                           for c in (False, True))
                t_np, t_jit = forms[False], forms[True]
                print(f"| {n} | {d} | {kernel} | {1e3 * t_sk:.1f} | {1e3 * t_np:.2f} | {1e3 * t_jit:.2f} "
                      f"| {t_sk / t_jit:.1f} | {t_np / t_jit:.2f} | {diff:.1e} |")


if __name__ == "__main__":
    main()
