"""The exploring picks: one search of each cycle goes beyond the trust region, on the lower
confidence bound, so that a run can leave the basin of the front it found first."""

import numpy as np
import pytest

from surrogate_mdo.optimizer.algorithms import Evaluated, SurrogateNSGA2, latin_hypercube, trust_distance
from surrogate_mdo.optimizer.settings import GP, Infill, TrustRegion
from tradeoff_problem import TradeOff


def _seen(problem) -> Evaluated:
    """An LHS and a converged front that covers only x0 <= 0.3: the rest of it lies beyond a
    small trust region."""
    lhs = latin_hypercube(16, problem.n_var, np.random.default_rng(0))
    front = np.column_stack([np.linspace(0, 0.3, 12), np.full((12, problem.n_var - 1), 0.5)])
    X = np.vstack([lhs[lhs[:, 0] < 0.3], front])
    out = problem.evaluate(X, return_as_dictionary=True)
    G = np.asarray(out.get("G", np.zeros((len(X), 0)))).reshape(len(X), -1)
    n_lhs = len(X) - len(front)
    return Evaluated(X=X, F=out["F"], G=G, status=np.full(len(X), "ok", dtype=object),
                     cycle=np.r_[np.zeros(n_lhs, int), np.ones(len(front), int)])


def _algorithm(explore_picks, radius=0.05, unconstrained_picks=0, radius_max=None):
    return SurrogateNSGA2(infill=Infill(explore_picks=explore_picks, unconstrained_picks=unconstrained_picks),
                          pop_size=40, generations=20, gp=GP(restarts=0), batch_size=6,
                          trust_region=TrustRegion(radius=radius, radius_max=radius_max or radius))


def _distance_from_front(problem, X, seen):
    front = seen.X[seen.front(seen.feasible)]
    return trust_distance(X, front)


def test_the_exploring_pick_leaves_the_trust_region():
    p = TradeOff()
    seen = _seen(p)
    local, exploring = ({}, {})
    for explore_picks, out in ((0, local), (1, exploring)):
        alg = _algorithm(explore_picks)
        alg.start(p, 0)
        out["X"] = alg.propose(2, 6, seen, np.random.default_rng(1), None).X
    assert local["X"].shape == exploring["X"].shape == (6, 3)
    slack = 1e-9
    assert np.all(_distance_from_front(p, local["X"], seen) <= 0.05 + slack)
    # the first q - 1 picks stay in the trust region; the last one leaves it
    assert np.all(_distance_from_front(p, exploring["X"][:5], seen) <= 0.05 + slack)
    assert _distance_from_front(p, exploring["X"][5:], seen)[0] > 0.1


@pytest.mark.parametrize("radius, explore_picks, expected",
                         [(0.05, 1, 1), (0.05, 0, 0), (0.1, 1, 0), (0.5, 1, 0), (1.0, 1, 1), (1.0, 0, 0), (None, 1, 0),
                          (0.05, 3, 3)])
def test_the_plan_has_an_exploring_search_while_the_trust_region_is_at_its_floor_or_cap(
        radius, explore_picks, expected):
    p = TradeOff()
    alg = _algorithm(explore_picks, radius or 0.05, radius_max=1.0)
    alg.start(p, 0)
    plans = alg._plan(_seen(p), 6, radius, 0)
    assert sum(plan.n_picks for plan in plans) == 6
    exploring = [plan for plan in plans if plan.role == "explore"]
    assert sum(plan.n_picks for plan in exploring) == expected
    for plan in exploring:
        assert plan.radius is None and plan.beta == Infill.EXPLORE_BETA and plan.max_relative_sd == np.inf
    for plan in plans:
        if plan.role != "explore":
            assert plan.radius == radius and plan.beta == 0.0 and plan.max_relative_sd == TrustRegion.MAX_RELATIVE_SD


def test_on_a_constrained_problem_too_the_exploring_search_comes_at_the_floor_and_the_cap():
    p = TradeOff(limit=0.9)
    for radius, expected in ((0.05, 1), (0.5, 0), (1.0, 1)):
        alg = _algorithm(1, radius, radius_max=1.0)
        alg.start(p, 0)
        plans = alg._plan(_seen(p), 6, radius, 0)
        assert sum(plan.n_picks for plan in plans if plan.role == "explore") == expected


def test_the_unconstrained_picks_stay_last_in_the_batch():
    p = TradeOff(limit=0.9)
    alg = _algorithm(1, unconstrained_picks=2)
    alg.start(p, 0)
    plans = alg._plan(_seen(p), 6, 0.05, 2)
    assert [plan.n_picks for plan in plans] == [3, 1, 2]
    assert [plan.role for plan in plans] == ["trust", "explore", "free"]
    assert plans[1].radius is None and plans[1].n_constr == 1
    assert plans[2].n_constr == 0 and plans[2].radius == 0.05


def test_explore_picks_must_not_be_negative():
    with pytest.raises(ValueError, match="explore_picks"):
        Infill(explore_picks=-1)


def _explored(outcomes: list[str], initial_feasible=True):
    """An initial design at F = (1, 1), then one batch of three per entry: two trust-region picks
    at F = (2, 2) and the exploring pick last, which is "front" (feasible and undominated),
    "dominated" (feasible at F = (3, 3)) or "infeasible"."""
    F, G, cycle = [[1.0, 1.0]], [[-1.0 if initial_feasible else 1.0]], [0]
    for c, outcome in enumerate(outcomes, start=1):
        F += [[2.0, 2.0], [2.0, 2.0], [0.5, 3.0 + c] if outcome == "front" else [3.0, 3.0]]
        G += [[-1.0], [-1.0], [1.0] if outcome == "infeasible" else [-1.0]]
        cycle += [c] * 3
    n = len(F)
    seen = Evaluated(X=np.zeros((n, 1)), F=np.array(F), G=np.array(G), status=np.full(n, "ok", dtype=object),
                     cycle=np.array(cycle))
    return seen, [[c, 2, 1] for c in range(1, len(outcomes) + 1)]


def test_no_exploring_picks_while_nothing_is_feasible():
    from surrogate_mdo.optimizer.infill import explore_due

    seen, history = _explored([], initial_feasible=False)
    assert explore_due(1, history, seen) == 0
    seen, history = _explored([])
    assert explore_due(1, history, seen) == 1


def test_exploring_picks_stop_once_a_window_of_them_adds_nothing_to_the_front():
    from surrogate_mdo.optimizer.infill import explore_due

    w = Infill.EXPLORE_WINDOW
    assert explore_due(2, *reversed(_explored(["infeasible"] * (w - 1)))) == 2   # not judged yet
    assert explore_due(2, *reversed(_explored(["infeasible"] * w))) == 0
    assert explore_due(2, *reversed(_explored(["dominated"] * w))) == 0         # feasible is not enough
    assert explore_due(2, *reversed(_explored(["front"] + ["infeasible"] * (w - 1)))) == 2
    assert explore_due(2, *reversed(_explored(["front"] + ["infeasible"] * w))) == 0


def test_a_run_records_its_exploring_picks_and_stops_them():
    p = TradeOff()
    seen = _seen(p)
    alg = _algorithm(1)
    alg.start(p, 0)
    proposal = alg.propose(2, 6, seen, np.random.default_rng(1), None)
    assert proposal.hyperparameters["explore"] == [[2, 5, 1]]
    stopped = {"explore": [[c, 5, 1] for c in range(-Infill.EXPLORE_WINDOW, 0)]}   # rows no batch has
    plans = alg._plan(seen, 6, 0.05, 0, stopped["explore"])
    assert [plan.n_picks for plan in plans] == [6]
