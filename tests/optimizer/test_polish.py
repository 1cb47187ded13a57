"""The compass-search polish of the surrogate search's candidates, and the credit of predictions
beyond the true front's ideal (infill.credited)."""

from __future__ import annotations

import numpy as np

from surrogate_mdo.optimizer.infill import credited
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


def test_a_prediction_beyond_the_ideal_counts_only_as_far_as_its_pessimistic_bound():
    front = np.array([[0.0, 1.0], [0.5, 0.3], [1.0, 0.0]])
    mu = np.array([[-0.04, 1.7],      # DTLZ2's phantom: undershoot within its sd
                   [-0.30, 0.9],      # a real extension, known to 0.01
                   [0.40, 0.35]])     # inside the front's range: untouched
    sd = np.array([[0.06, 0.03], [0.01, 0.01], [0.2, 0.2]])
    c = credited(mu, mu, sd, front)
    assert c[0, 0] == 0.0 and c[0, 1] == 1.7
    assert np.isclose(c[1, 0], -0.29) and c[1, 1] == 0.9
    assert np.array_equal(c[2], mu[2])
    assert np.array_equal(credited(mu, mu, sd, np.zeros((0, 2))), mu)
