"""Local polish of the surrogate search's candidates: a compass search on the same predictions.

NSGA-II spreads a population along the predicted front but converges slowly onto it: on DTLZ2,
the picks of a cycle sat 0.02-0.05 (unit cube) off the distance variables' optimum that the
GPs located to 0.01, and the archive's non-dominated designs kept a distance g of 5-8e-3, which
alone cost 0.03 of HV* (0.900 where the same designs moved onto the front give 0.93). The
polish moves each candidate along each coordinate axis while the move improves it by
constrained domination of the predictions (less violation if it violates; otherwise feasible,
and no objective worse with one better), with a step that halves when no move improves. It is
deterministic and uses no random numbers, and each candidate only ever moves to a design its
predictions say is better, so the infill's choice among them is unchanged in kind.
"""

from __future__ import annotations

import numpy as np

from .search import Evaluate


def polish(evaluate: Evaluate, U: np.ndarray, step: float, min_step: float, max_rounds: int) -> np.ndarray:
    """Each row of ``U`` after a compass search of at most ``max_rounds`` rounds: every round
    tries +-step along each axis from every row, takes the trial that improves a row most (by
    constrained domination, with the largest smallest objective gain in the population's
    objective ranges), and halves the step of the rows no trial improved, until all steps are
    below ``min_step``."""
    U = np.array(U, float, copy=True)
    n, d = U.shape
    if n == 0:
        return U
    F, V = evaluate(U)
    scale = np.ptp(F, axis=0)
    scale = np.where(scale > 1e-12, scale, 1.0)
    steps = np.full(n, float(step))
    moves = np.vstack([np.eye(d), -np.eye(d)])                      # (2d, d)
    for _ in range(max_rounds):
        active = np.flatnonzero(steps >= min_step)
        if len(active) == 0:
            break
        trials = np.clip(U[active, None, :] + steps[active, None, None] * moves[None], 0.0, 1.0)
        Ft, Vt = evaluate(trials.reshape(-1, d))
        Ft = Ft.reshape(len(active), 2 * d, -1)
        Vt = Vt.reshape(len(active), 2 * d)
        F0, V0 = F[active][:, None, :], V[active][:, None]
        gain = np.min((F0 - Ft) / scale, axis=2)                    # > 0: better in every objective
        dominates = np.all(Ft <= F0, axis=2) & np.any(Ft < F0, axis=2)
        better = np.where(V0 > 0.0, Vt < V0, (Vt <= 0.0) & dominates)
        score = np.where(V0 > 0.0, V0 - Vt, gain)
        score = np.where(better, score, -np.inf)
        best = np.argmax(score, axis=1)
        moved = np.isfinite(score[np.arange(len(active)), best])
        rows = active[moved]
        U[rows] = trials[moved, best[moved]]
        F[rows], V[rows] = Ft[moved, best[moved]], Vt[moved, best[moved]]
        steps[active[~moved]] *= 0.5
    return U
