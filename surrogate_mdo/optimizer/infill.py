"""Infill criteria: which q of the surrogate search's candidates go to the true model.

``hvi_lcb`` (the default) — greedy hypervolume improvement of the bound mu - beta*sigma.
    Picks are made one at a time: the candidate whose bound adds the most hypervolume to the
    current true feasible front (plus the bounds already picked) is taken. Hypervolume gain
    rewards convergence and spread along the front at once; adding each pick's bound to the
    front before the next pick makes the batch spread out rather than pile onto one optimum.
    With beta > 0 the bound is optimistic and credits uncertain regions; the default beta = 0
    ranks by the predicted mean and leaves model uncertainty to the trust region of the
    surrogate search (``algorithms``), which the benchmark found the better split: an
    optimistic bound pulled picks to the box corners where the GPs were wrong with confidence.
    A distance rule keeps every pick at least ``min_distance`` (unit cube, scaled by sqrt(d))
    from evaluated designs and from the other picks, so the GPs never get near-duplicate
    training points. When no candidate improves the hypervolume, the most uncertain remaining
    one is taken.
``spread`` — the simpler rule of the ablation: the predicted-mean front, thinned by greedy
    max-min distance in normalised objective space from the true front and the picks; no
    uncertainty and no hypervolume.

Candidates predicted infeasible (constraint means, failure model or trust constraints > 0) are used only
when no predicted-feasible candidate is left, least predicted violation first. ``select_infill``
returns fewer than q picks when the candidates run out (the search converged onto designs already
evaluated); the algorithm completes the batch (``space_filling``).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist

from .hv import hypervolume, non_dominated

INFILL_CRITERIA = ("hvi_lcb", "spread")


def _normaliser(front_F: np.ndarray, cand_F: np.ndarray, union_box: bool = True):
    """Objectives scaled so that the hypervolume's reference point is 1.1 in each: from the ideal
    of the front and candidates to the nadir of the non-dominated set of both (``union_box``) or
    of the true front alone. With the true front's nadir, a candidate that would restore a lost
    part of the front beyond it (ZDT3's first patch, whose f2 reaches 1 while the rest of the
    front stays below 0.6) lies outside the box and gains nothing, so the patch stays lost."""
    both = np.vstack([front_F, cand_F])
    lo = np.min(both, axis=0)
    if union_box and len(both):
        hi = np.max(both[non_dominated(both)], axis=0)
    else:
        hi = np.max(front_F if len(front_F) else cand_F, axis=0)
    span = np.where(hi - lo > 1e-12, hi - lo, 1.0)
    return lambda F: (F - lo) / span


def _run_normaliser(front_F: np.ndarray, cand_F: np.ndarray, ref_point: np.ndarray, inside: bool = True):
    """Objectives scaled so that the run's own reference point is 1.1 in each, from the ideal of
    the front and candidates; None where the point does not lie beyond that ideal, and, with
    ``inside``, until the whole true front lies inside it. The hypervolume rule asks for
    ``inside``; the spread rule of the unconstrained picks does not (their front holds designs of
    every feasibility), and measuring its distances in this scale is what raised the launcher's
    median from 0.689 to 0.846 (``results/optimizer/benchmark_validation.md``, session 13)."""
    lo = np.min(np.vstack([front_F, cand_F]), axis=0)
    ref = np.asarray(ref_point, float)
    if not (np.all(ref > lo) and (not inside or np.all(front_F < ref))):
        return None
    span = (ref - lo) / 1.1
    return lambda F: (F - lo) / span


# An objective's ideal that at least FLOOR_DESIGNS designs of the true front share, to within
# FLOOR_TOLERANCE of the front's span in it, is a floor of that objective (``floors``).
FLOOR_DESIGNS = 2
FLOOR_TOLERANCE = 1e-3


def floors(front_F: np.ndarray) -> np.ndarray:
    """Which objectives the true front presses against a floor: at least ``FLOOR_DESIGNS`` of its
    designs share the objective's ideal, to within ``FLOOR_TOLERANCE`` of the front's span. A
    front reaches a floor along a whole edge (DTLZ2's f1 = 0 wherever x1 = 1, with f2 and f3
    along the arc); an end that the front has not yet reached is held by one design (ZDT1's
    smallest f2, ZDT3's last patch)."""
    front_F = np.asarray(front_F, float)
    if len(front_F) == 0:
        return np.zeros(front_F.shape[1], dtype=bool)
    ideal, span = np.min(front_F, axis=0), np.ptp(front_F, axis=0)
    near = front_F <= ideal + FLOOR_TOLERANCE * np.where(span > 0, span, 1.0)
    return np.sum(near, axis=0) >= FLOOR_DESIGNS


def credited(target: np.ndarray, front_F: np.ndarray) -> np.ndarray:
    """The objectives a candidate is credited with: ``target``, except that a prediction beyond
    the true front's ideal counts as that ideal in an objective the front presses against a floor
    (``floors``), and in full in any other.

    A GP undershoots where an objective is bounded below. On DTLZ2 it predicted f1 = -0.028 +-
    0.023 at the front's corner x1 = 1 (truth 0), and a design there looked as if it dominated a
    slab beyond f1 = 0 that no design can reach. In seed 3's run such designs (f3 = 1.03-1.40,
    where the front has f3 = 1) were the first pick of 6 of the last 10 batches; crediting them as
    far as mu + sd reaches, the rule before, still credited this one with f1 = -0.0055.

    That rule, applied to every objective, also stopped a front from growing at an end it had not
    yet reached. On ZDT1 seed 6 the GP predicted f2 = 0.044 +- 0.28 at x1 = 0.98 (truth 0.010),
    beyond the front's smallest f2 (0.073 at x1 = 0.87); credited only as far as that smallest
    value, the design dominated nothing, and the run ended with its front at x1 <= 0.87. ZDT3
    seed 7 lost its last two patches the same way."""
    if len(front_F) == 0:
        return target
    return np.where(floors(front_F), np.maximum(target, np.min(front_F, axis=0)), target)


def select_infill(
    criterion: str,
    U_cand: np.ndarray,
    mu_f: np.ndarray,
    sd_f: np.ndarray,
    G_cand: np.ndarray,
    front_F: np.ndarray,
    U_seen: np.ndarray,
    q: int,
    beta: float,
    min_distance: float,
    rng: np.random.Generator,
    union_box: bool = True,
    ref_point: np.ndarray | None = None,
) -> np.ndarray:
    """Unit-cube designs of the q picks. mu_f, sd_f: predicted objectives; G_cand: the surrogate
    search's constraints at the candidates (<= 0 predicted feasible); front_F: the true feasible
    non-dominated objectives; U_seen: every design already proposed (unit cube); ref_point: the
    run's hypervolume reference point, or None.

    The run's reference point weighs the ends of the front as the run is judged: the launcher's
    lies at twice the baseline's cost and 30 x the front's touchdown speed, so the front's
    payload end holds most of its hypervolume, and the box of 1.1 x the front's extent gave that
    end a sliver (``_run_normaliser``). It takes over from the box once the whole true front lies
    inside it. Kursawe's point is its true front's nadir + 10 %, and most early candidates lie
    beyond it: taken as soon as one candidate lay inside, it ended seeds 0-7 at a median of 0.259
    of HV* (0.604 over ten seeds with the box alone). Ranking the candidates that gain nothing
    at the run's point by their gain in the box, before their uncertainty, restored Kursawe
    (0.807 over seeds 0-4) but took the launcher's gain away (seeds 1-5: 0.798 / 0.527 / 0.584 /
    0.689 / 0.914 of the reference front's HV, against 0.856 / 0.720 / 0.438 / 0.846 / 0.967);
    so did taking, per objective, the farther of the run's point and the box (seeds 1-4: 0.774 /
    0.681 / 0.545 / 0.584).
    """
    if criterion not in INFILL_CRITERIA:
        raise ValueError(f"unknown infill criterion {criterion!r}; choose from {INFILL_CRITERIA}")
    d = U_cand.shape[1]
    radius = min_distance * np.sqrt(d)
    alive = np.ones(len(U_cand), dtype=bool)
    if len(U_seen):
        alive &= cdist(U_cand, U_seen).min(axis=1) >= radius
    violation = np.sum(np.maximum(G_cand, 0.0), axis=1)
    feasible = violation <= 0.0
    lcb = mu_f - beta * sd_f
    target = credited(lcb if criterion == "hvi_lcb" else mu_f, front_F)
    scored = target[feasible] if feasible.any() else target
    # the hypervolume gain at the run's own point ranks the picks once the whole front lies
    # inside it, the gain in the box before; a candidate that gains nothing goes by uncertainty
    norm = ref_point is not None and _run_normaliser(front_F, scored, ref_point, criterion == "hvi_lcb")
    norm = norm or _normaliser(front_F, scored, union_box)
    T = norm(target)
    P = norm(front_F) if len(front_F) else np.zeros((0, mu_f.shape[1]))
    ref = np.full(mu_f.shape[1], 1.1)
    uncertainty = np.sum(norm(mu_f + sd_f) - norm(mu_f), axis=1)

    picks: list[int] = []
    while len(picks) < q and alive.any():
        pool = np.flatnonzero(alive & feasible)
        if len(pool) == 0:
            pool = np.flatnonzero(alive)
            best = pool[np.argmin(violation[pool])]
        elif criterion == "hvi_lcb":
            base = hypervolume(P, ref)
            gain = np.array([hypervolume(np.vstack([P, T[i]]), ref) - base for i in pool])
            best = pool[np.argmax(gain)] if gain.max() > 0 else pool[np.argmax(uncertainty[pool])]
        else:
            nd = pool[non_dominated(T[pool])]
            spacing = cdist(T[nd], P).min(axis=1) if len(P) else np.zeros(len(nd))
            best = nd[np.argmax(spacing)]
        picks.append(int(best))
        P = np.vstack([P, T[best]])
        alive &= cdist(U_cand, U_cand[best][None, :])[:, 0] >= radius
    return U_cand[picks].reshape(len(picks), d)


def space_filling(U_pool: np.ndarray, violation: np.ndarray, U_seen: np.ndarray, q: int,
                  min_distance: float) -> np.ndarray:
    """Up to q designs of ``U_pool`` by greedy max-min distance to ``U_seen`` and to each other,
    predicted-feasible ones (violation <= 0) first, then the least violating."""
    radius = min_distance * np.sqrt(U_pool.shape[1])
    dist = cdist(U_pool, U_seen).min(axis=1) if len(U_seen) else np.full(len(U_pool), np.inf)
    picks: list[int] = []
    for feasible in (True, False):
        tier = (violation <= 0.0) == feasible
        while len(picks) < q:
            pool = np.flatnonzero(tier & (dist >= radius))
            if len(pool) == 0:
                break
            best = pool[np.argmax(dist[pool])] if feasible else pool[np.argmin(violation[pool])]
            picks.append(int(best))
            dist = np.minimum(dist, cdist(U_pool, U_pool[best][None, :])[:, 0])
    return U_pool[picks].reshape(len(picks), U_pool.shape[1])


def free_picks(n: int, history: list, seen) -> int:
    """How many picks of this batch go to the search that ignores the constraints (at most n).

    None while no evaluated design is feasible: that search cannot look for the feasible region,
    the feasibility-first one can. After that, ``n`` unless none of the unconstrained picks of
    the last ``Infill.FREE_WINDOW`` batches that had any (``history``: [cycle, number of
    unconstrained picks], which were the last picks of that cycle) was feasible; then
    ``Infill.FREE_PROBE``, which keeps watching in case that changes."""
    from .settings import Infill

    feasible = seen.feasible
    if n == 0 or not feasible.any():
        return 0
    judged = [(c, k) for c, k in history if k > 0][-Infill.FREE_WINDOW:]
    if len(judged) < Infill.FREE_WINDOW:
        return n
    for c, k in judged:
        rows = np.flatnonzero(seen.cycle == c)
        if len(rows) < k or feasible[rows[-k:]].any():
            return n
    return min(n, Infill.FREE_PROBE)


def explore_due(n: int, history: list, seen) -> int:
    """How many picks of this batch go to the exploring search (at most n).

    None while no evaluated design is feasible. After that, ``n`` until the exploring picks of
    ``Infill.EXPLORE_WINDOW`` batches in a row (``history``: [cycle, first row in the batch,
    number of exploring picks] of the batches that had any) have added nothing to the feasible
    front: none of them feasible and undominated by the feasible designs evaluated before it.
    Then none for the rest of the run. Without this rule, an exploring pick in each batch of a
    launcher run was infeasible in 23 of 26 batches, and seeds 1 and 2 ended at 0.52 of the
    reference front's hypervolume instead of 0.96 and 0.80 (docs/optimizer.md, "The exploring
    pick")."""
    from .settings import Infill

    feasible = seen.feasible
    if n == 0 or not feasible.any():
        return 0
    judged = history[-Infill.EXPLORE_WINDOW:]
    if len(judged) < Infill.EXPLORE_WINDOW:
        return n
    for c, first, k in judged:
        rows = np.flatnonzero(seen.cycle == c)[first: first + k]
        if any(_entered_front(seen, r) for r in rows):
            return n
    return 0


def _entered_front(seen, row: int) -> bool:
    """Whether evaluated design ``row`` was feasible and no feasible design evaluated before it
    dominates it."""
    if not seen.feasible[row]:
        return False
    before = seen.F[:row][seen.feasible[:row]]
    f = seen.F[row]
    return not np.any(np.all(before <= f, axis=1) & np.any(before < f, axis=1))
