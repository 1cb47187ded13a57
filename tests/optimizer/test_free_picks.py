"""The picks that ignore the constraints earn their share of the batch by landing feasible, and
none are made while no design is feasible."""

import numpy as np

from surrogate_mdo.optimizer.algorithms import Evaluated
from surrogate_mdo.optimizer.infill import free_picks
from surrogate_mdo.optimizer.settings import Infill


def _batches(free_feasible: list[bool], q=4, k=2, initial_feasible=True, first_feasible=2) -> tuple[Evaluated, list]:
    """An initial design, then one batch per entry: q - k feasibility-first picks (the first
    ``first_feasible`` of them feasible, or a number per batch) and k unconstrained picks (the last of the batch),
    feasible or not as given."""
    G, cycle = [[-1.0] if initial_feasible else [1.0]] + [[1.0]] * 3, [0] * 4
    per_batch = first_feasible if isinstance(first_feasible, list) else [first_feasible] * len(free_feasible)
    for c, (ok, n_first) in enumerate(zip(free_feasible, per_batch), start=1):
        first = [[-1.0] if i < n_first else [3.0] for i in range(q - k)]
        G += first + [[-1.0] if ok else [2.0]] * k
        cycle += [c] * q
    n = len(G)
    seen = Evaluated(X=np.zeros((n, 1)), F=np.zeros((n, 2)), G=np.array(G), status=np.full(n, "ok", dtype=object),
                     cycle=np.array(cycle))
    return seen, [[c, k] for c in range(1, len(free_feasible) + 1)]


def test_no_unconstrained_picks_while_nothing_is_feasible():
    seen, _ = _batches([], initial_feasible=False)
    assert free_picks(5, [], seen) == 0
    seen, _ = _batches([])
    assert free_picks(5, [], seen) == 5


def test_unconstrained_picks_shrink_to_a_probe_when_none_lands_feasible():
    w = Infill.FREE_WINDOW
    seen, history = _batches([False] * w)
    assert free_picks(5, history, seen) == Infill.FREE_PROBE
    # judged only once there are FREE_WINDOW batches with unconstrained picks
    seen, history = _batches([False] * (w - 1))
    assert free_picks(5, history, seen) == 5
    # one feasible unconstrained pick in the window keeps the full share
    seen, history = _batches([True] + [False] * (w - 1))
    assert free_picks(5, history, seen) == 5
    # ... but not once it has left the window
    seen, history = _batches([True] + [False] * w)
    assert free_picks(5, history, seen) == Infill.FREE_PROBE
    # batches without unconstrained picks are not judged
    seen, history = _batches([False] * w + [True])
    history[-1][1] = 0
    assert free_picks(5, history, seen) == Infill.FREE_PROBE


def test_the_algorithm_splits_its_batch_by_the_rule_and_records_it():
    from pymoo.core.problem import Problem

    from surrogate_mdo.optimizer.algorithms import SurrogateNSGA2
    from surrogate_mdo.optimizer.settings import GP

    class Ring(Problem):
        def __init__(self):
            super().__init__(n_var=2, n_obj=2, n_ieq_constr=1, xl=np.zeros(2), xu=np.ones(2))

        def _evaluate(self, X, out, *args, **kwargs):
            out["F"] = X.copy()
            out["G"] = 0.3 - np.sum(X, axis=1, keepdims=True)   # feasible where x0 + x1 >= 0.3

    p = Ring()
    w = Infill.FREE_WINDOW
    X = np.random.default_rng(0).random((8 + 4 * w, 2))
    X[-4 * w:][np.arange(4 * w) % 4 >= 2] = 0.05          # every unconstrained pick infeasible
    cycle = np.r_[np.zeros(8, int), np.repeat(np.arange(1, w + 1), 4)]
    out = p.evaluate(X, return_as_dictionary=True)
    seen = Evaluated(X=X, F=out["F"], G=out["G"], status=np.full(len(X), "ok", dtype=object), cycle=cycle)
    alg = SurrogateNSGA2(pop_size=20, generations=2, batch_size=4, gp=GP(restarts=0), infill=Infill(unconstrained_picks=2))
    alg.start(p, 0)
    history = {"free": [[c, 2] for c in range(1, w + 1)]}
    prop = alg.propose(w + 1, 4, seen, np.random.default_rng(1), history)
    assert prop.X.shape == (4, 2)
    assert prop.hyperparameters["free"][-1] == [w + 1, Infill.FREE_PROBE]
    assert len(prop.hyperparameters["free"]) <= w
    prop = alg.propose(w + 1, 4, seen, np.random.default_rng(1), None)
    assert prop.hyperparameters["free"] == [[w + 1, 2]]
