"""The picks of each batch that ignore the constraints: they go where the constraint model
predicts infeasible but the unconstrained front can still improve, and leave unconstrained
problems alone."""

import numpy as np

from surrogate_mdo.optimizer.algorithms import Evaluated, SurrogateNSGA2, latin_hypercube
from surrogate_mdo.optimizer.settings import GP, Infill, TrustRegion
from tradeoff_problem import TradeOff


def _seen(problem) -> Evaluated:
    """An LHS and the converged feasible half of the front, so only x0 > 0.5 can still add to it."""
    lhs = latin_hypercube(16, problem.n_var, np.random.default_rng(0))
    front = np.column_stack([np.linspace(0, 0.5, 12), np.full((12, problem.n_var - 1), 0.5)])
    X = np.vstack([lhs, front])
    out = problem.evaluate(X, return_as_dictionary=True)
    G = out.get("G", np.zeros((len(X), 0)))
    return Evaluated(X=X, F=out["F"], G=np.asarray(G).reshape(len(X), -1),
                     status=np.full(len(X), "ok", dtype=object), cycle=np.r_[np.zeros(16, int), np.ones(12, int)])


def _propose(problem, unconstrained_picks):
    alg = SurrogateNSGA2(infill=Infill(unconstrained_picks=unconstrained_picks), pop_size=40, generations=20,
                         gp=GP(restarts=0), batch_size=6, trust_region=TrustRegion(radius=None))
    alg.start(problem, 0)
    return alg.propose(2, 6, _seen(problem), np.random.default_rng(1), None).X


def test_unconstrained_picks_explore_beyond_the_predicted_feasible_region():
    p = TradeOff(limit=0.5)
    feasibility_first = _propose(p, 0)
    mixed = _propose(p, 3)
    assert feasibility_first.shape == mixed.shape == (6, 3)
    assert np.all(feasibility_first[:, 0] <= 0.52)
    # the first q - 3 picks are still the feasibility-first ones; the last 3 may leave the region
    assert np.all(mixed[:3, 0] <= 0.52)
    assert np.any(mixed[3:, 0] > 0.55)


def test_unconstrained_picks_change_nothing_without_constraints():
    p = TradeOff()
    assert np.array_equal(_propose(p, 0), _propose(p, 3))
