"""The compass-search polish of the surrogate search's candidates, and the credit of predictions
beyond the true front's ideal (infill.credited)."""

from __future__ import annotations

import numpy as np

from surrogate_mdo.optimizer.infill import FLOOR_TOLERANCE, credited, floors
from surrogate_mdo.optimizer.polish import polish


def _zdt_like(U):
    """Two objectives; the front is u[1:] = 0.3, along u[0]. Violation: u[0] above 0.9."""
    g = 1.0 + np.sum((U[:, 1:] - 0.3) ** 2, axis=1)
    F = np.column_stack([U[:, 0], g * (1.0 - np.sqrt(U[:, 0] / g))])
    return F, np.maximum(U[:, 0] - 0.9, 0.0)


def test_polish_moves_candidates_onto_the_front_and_never_worsens_one():
    rng = np.random.default_rng(3)
    U = rng.uniform(0.0, 0.85, (20, 4))
    F0, V0 = _zdt_like(U)
    P = polish(_zdt_like, U, step=0.05, min_step=1e-5, max_rounds=60)
    F1, V1 = _zdt_like(P)
    assert np.all(V1 <= 0.0)
    assert np.all(F1 <= F0 + 1e-15), "a polished candidate is worse in some objective"
    assert np.max(np.abs(P[:, 1:] - 0.3)) < 1e-3, np.max(np.abs(P[:, 1:] - 0.3))


def test_polish_reduces_the_violation_of_infeasible_candidates_first():
    U = np.array([[0.99, 0.3, 0.3, 0.3], [0.97, 0.8, 0.1, 0.5]])
    P = polish(_zdt_like, U, step=0.05, min_step=1e-4, max_rounds=40)
    _, V = _zdt_like(P)
    assert np.all(V <= 0.0)


def test_polish_is_deterministic_and_stays_in_the_unit_cube():
    U = np.random.default_rng(0).random((15, 3))
    a = polish(_zdt_like, U, 0.05, 1e-5, 60)
    b = polish(_zdt_like, U.copy(), 0.05, 1e-5, 60)
    assert np.array_equal(a, b)
    assert a.min() >= 0.0 and a.max() <= 1.0


def test_polish_with_no_rounds_changes_nothing():
    U = np.random.default_rng(1).random((5, 3))
    assert np.array_equal(polish(_zdt_like, U, 0.05, 1e-5, 0), U)


def test_the_credit_beyond_the_front_ideal():
    # f1 has a floor (two front designs share f1 = 0, as along DTLZ2's edge); f2 has none
    front = np.array([[0.0, 1.0], [0.0 + 1e-6, 1.2], [0.5, 0.3], [1.0, 0.1]])
    mu = np.array([[-0.04, 1.7],      # DTLZ2's phantom beyond the floor
                   [0.40, 0.35],      # inside the front's range: untouched
                   [1.05, -0.05]])    # an end the front has not reached (ZDT1's f2)
    c = credited(mu, front)
    assert c[0, 0] == 0.0 and c[0, 1] == 1.7, "beyond a floor: the floor"
    assert np.array_equal(c[1:], mu[1:]), "inside the range, and an unreached end in full"
    assert np.array_equal(credited(mu, np.zeros((0, 2))), mu)


def test_a_floor_is_an_ideal_that_two_front_designs_share():
    span = 1.0
    tol = FLOOR_TOLERANCE * span
    front = np.array([[0.0, 1.0], [0.5 * tol, 0.5], [1.0, 0.0]])
    assert floors(front).tolist() == [True, False]
    front[1, 0] = 2.0 * tol                     # no longer within the tolerance of the ideal
    assert floors(front).tolist() == [False, False]
    assert floors(np.array([[0.3, 0.3]])).tolist() == [False, False]
    assert floors(np.zeros((0, 3))).tolist() == [False] * 3
