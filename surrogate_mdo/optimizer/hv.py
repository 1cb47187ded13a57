"""Pareto filtering and hypervolume (minimisation convention throughout)."""

from __future__ import annotations

import numpy as np
from pymoo.indicators.hv import HV
from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting


def non_dominated(F: np.ndarray) -> np.ndarray:
    """Indices of the non-dominated rows of F (duplicates keep one copy each)."""
    F = np.asarray(F, dtype=float)
    if len(F) == 0:
        return np.zeros(0, dtype=int)
    return np.asarray(NonDominatedSorting().do(F, only_non_dominated_front=True), dtype=int)


def hypervolume(F: np.ndarray, ref_point: np.ndarray) -> float:
    """Hypervolume dominated by F and bounded by ref_point; points not strictly better
    than the reference in every objective contribute nothing."""
    F = np.asarray(F, dtype=float).reshape(-1, len(ref_point))
    F = F[np.all(F < ref_point, axis=1)]
    if len(F) == 0:
        return 0.0
    return float(HV(ref_point=np.asarray(ref_point, dtype=float)).do(F))


def feasible_mask(G: np.ndarray, status: np.ndarray) -> np.ndarray:
    """Rows that evaluated successfully and satisfy every inequality constraint G <= 0."""
    ok = np.asarray(status) == "ok"
    if G.shape[1] == 0:
        return ok
    with np.errstate(invalid="ignore"):
        return ok & np.all(np.nan_to_num(G, nan=np.inf) <= 0.0, axis=1)


def extent_share(F: np.ndarray, F_ref: np.ndarray, ref_point: np.ndarray, k: int) -> float:
    """The share of ``F_ref``'s hypervolume that lies within the extent ``F`` reached along
    objective ``k``: the hypervolume of the reference points no better in ``k`` than F's best,
    over the whole reference front's. A run's hypervolume over the reference front's is this
    share times its quality within that extent (``hypervolume(F) / `` the restricted
    reference's), so the two tell a front that is short at one end from one that is poor
    throughout."""
    F, F_ref = np.asarray(F, float), np.asarray(F_ref, float)
    whole = hypervolume(F_ref, ref_point)
    if len(F) == 0 or whole == 0.0:
        return 0.0
    return hypervolume(F_ref[F_ref[:, k] >= F[:, k].min()], ref_point) / whole
