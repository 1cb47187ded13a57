"""The infill rule: picks improve the front, spread out, and respect the distance rule."""

import numpy as np

from surrogate_mdo.optimizer.infill import select_infill, space_filling


def _candidates(n=60, seed=0):
    rng = np.random.default_rng(seed)
    U = rng.random((n, 2))
    mu = np.column_stack([U[:, 0], 1 - np.sqrt(U[:, 0]) + U[:, 1]])  # U1 = 0 is the predicted front
    return U, mu


def test_hvi_lcb_picks_improving_spread_points_far_from_seen():
    U, mu = _candidates()
    sd = np.zeros_like(mu)
    front = np.array([[0.0, 1.5], [1.0, 0.5]])
    seen = np.array([[0.5, 0.5]])
    picks = select_infill("hvi_lcb", U, mu, sd, np.zeros((len(U), 0)), front, seen, 5, 1.0, 0.05,
                          np.random.default_rng(1))
    assert picks.shape == (5, 2)
    rows = [np.flatnonzero((U == p).all(axis=1))[0] for p in picks]
    assert len(set(rows)) == 5
    d = np.linalg.norm(picks[:, None] - np.vstack([picks, seen])[None], axis=2)
    d[np.arange(5), np.arange(5)] = np.inf
    assert d.min() >= 0.05 * np.sqrt(2)
    # the first pick has the largest hypervolume gain: among the best predicted designs
    assert mu[rows[0], 1] - (1 - np.sqrt(mu[rows[0], 0])) < np.quantile(U[:, 1], 0.25)
    # the batch spreads along f1 instead of piling onto one spot
    assert np.ptp(mu[rows, 0]) > 0.3


def test_uncertainty_makes_a_dominated_mean_worth_sampling():
    U = np.array([[0.1, 0.1], [0.9, 0.9]])
    mu = np.array([[0.5, 0.5], [0.6, 0.6]])
    front = np.array([[0.45, 0.45]])
    none = np.zeros((2, 0))
    pick_mean = select_infill("hvi_lcb", U, mu, np.zeros_like(mu), none, front, np.zeros((0, 2)), 1,
                              1.0, 1e-3, np.random.default_rng(0))
    sd = np.array([[0.0, 0.0], [0.3, 0.3]])
    pick_ucb = select_infill("hvi_lcb", U, mu, sd, none, front, np.zeros((0, 2)), 1, 1.0, 1e-3,
                             np.random.default_rng(0))
    assert np.allclose(pick_ucb[0], U[1])
    assert pick_mean.shape == (1, 2)


def test_predicted_feasible_candidates_come_first_and_a_short_batch_is_not_padded():
    U = np.array([[0.2, 0.2], [0.8, 0.8]])
    mu = np.array([[0.0, 0.0], [1.0, 1.0]])
    mu_g = np.array([[0.5], [-0.1]])  # the better design is predicted infeasible
    picks = select_infill("hvi_lcb", U, mu, np.zeros_like(mu), mu_g, np.zeros((0, 2)), np.zeros((0, 2)),
                          4, 1.0, 1e-3, np.random.default_rng(0))
    assert np.allclose(picks[0], U[1]) and np.allclose(picks[1], U[0])
    # the algorithm completes the batch (space_filling inside its trust region), not select_infill
    assert picks.shape == (2, 2)


def test_space_filling_takes_predicted_feasible_designs_far_from_the_data_first():
    pool = np.array([[0.1, 0.1], [0.5, 0.5], [0.9, 0.9], [0.95, 0.1], [0.1, 0.1005]])
    violation = np.array([0.0, 0.0, 1.0, 0.0, 0.0])
    seen = np.array([[0.1, 0.12]])
    picks = space_filling(pool, violation, seen, 4, 1e-3)
    # farthest feasible first, each pick then counting as data; the near-duplicate of a pick is never
    # taken; the predicted-infeasible design only once the feasible ones are used up
    assert np.allclose(picks, pool[[3, 1, 0, 2]])


def test_with_the_runs_reference_point_the_first_pick_gains_most_hypervolume_there():
    """The picks are ranked by the hypervolume the run is judged by: far from the front in f2,
    an extension beyond the front's f1 end is worth more there than one in its middle, which
    the box of 1.1 x the front's extent ranks first."""
    from surrogate_mdo.optimizer.hv import hypervolume

    front = np.array([[0.0, 1.0], [0.5, 0.5], [1.0, 0.0]])
    mu = np.array([[0.2, 0.2], [-0.15, 1.0]])  # the middle, and beyond the f1 end
    U = np.array([[0.3, 0.3], [0.7, 0.7]])
    none, seen = np.zeros((2, 0)), np.zeros((0, 2))
    ref = np.array([1.2, 10.0])
    gain = [hypervolume(np.vstack([front, m]), ref) - hypervolume(front, ref) for m in mu]
    assert gain[1] > gain[0]
    pick = select_infill("hvi_lcb", U, mu, np.zeros_like(mu), none, front, seen, 1, 0.0, 1e-3,
                         np.random.default_rng(0), ref_point=ref)
    assert np.allclose(pick[0], U[1])
    boxed = select_infill("hvi_lcb", U, mu, np.zeros_like(mu), none, front, seen, 1, 0.0, 1e-3,
                          np.random.default_rng(0))
    assert np.allclose(boxed[0], U[0])


def test_with_no_candidate_inside_the_runs_reference_point_the_box_ranks_them():
    """Every candidate beyond the run's point would gain nothing there: the picks then follow the
    box of the front and candidates, not the uncertainty."""
    front = np.array([[5.0, 6.0], [6.0, 5.0]])
    mu = np.array([[5.2, 5.2], [5.9, 5.9]])
    U = np.array([[0.3, 0.3], [0.7, 0.7]])
    sd = np.array([[0.0, 0.0], [1.0, 1.0]])  # the worse candidate is the more uncertain
    pick = select_infill("hvi_lcb", U, mu, sd, np.zeros((2, 0)), front, np.zeros((0, 2)), 1, 0.0, 1e-3,
                         np.random.default_rng(0), ref_point=np.array([5.1, 7.0]))
    assert np.allclose(pick[0], U[0])
