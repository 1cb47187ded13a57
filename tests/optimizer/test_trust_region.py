"""The trust region of the surrogate search: its distance, its adaptive radius, and that the
picks stay inside it."""

import numpy as np
import pytest
from pymoo.core.problem import Problem

from surrogate_mdo.optimizer.algorithms import Evaluated, SurrogateNSGA2, latin_hypercube, trust_distance
from surrogate_mdo.optimizer.gp import GPSettings
from surrogate_mdo.optimizer.settings import GP, Infill, TrustRegion
from surrogate_mdo.optimizer.surrogate import SurrogateSet


class _Quadratic(Problem):
    """Two objectives whose trade-off is in x0 and whose other inputs have an optimum at 0.5:
    smooth, so a GP predicts it well once it has seen enough of it."""

    def __init__(self, d=4):
        super().__init__(n_var=d, n_obj=2, xl=np.zeros(d), xu=np.ones(d))

    def _evaluate(self, X, out, *args, **kwargs):
        g = 1 + np.sum((X[:, 1:] - 0.5) ** 2, axis=1)
        out["F"] = np.column_stack([g * X[:, 0], g * (1 - X[:, 0])])


def _seen(problem, X, cycles) -> Evaluated:
    F = problem.evaluate(X)
    return Evaluated(X=X, F=F, G=np.zeros((len(X), 0)), status=np.full(len(X), "ok", dtype=object),
                     cycle=np.asarray(cycles))


def test_trust_distance_is_linf_to_nearest_centre():
    centres = np.array([[0.0, 0.0], [1.0, 1.0]])
    U = np.array([[0.1, 0.3], [0.8, 0.95], [0.5, 0.5]])
    assert np.allclose(trust_distance(U, centres), [0.3, 0.2, 0.5])


def test_objective_errors_hold_out_the_test_batch():
    p = _Quadratic()
    rng = np.random.default_rng(0)
    X = latin_hypercube(40, 4, rng)
    F = p.evaluate(X)
    s = SurrogateSet(p, GPSettings(restarts=0))
    s.fit(X, F, np.ones(40, bool), rng, None)
    # the fitted GPs interpolate their own data; held out, the same points are predicted with error
    on_data = s.objective_errors(X, F, X[:5], F[:5])
    held_out = s.objective_errors(X[5:], F[5:], X[:5], F[:5])
    assert on_data.shape == held_out.shape == (5, 2)
    assert on_data.max() < 1e-2 < held_out.max()


def _radius_after(problem, X_test):
    """Radius at cycle 3, after two batches X_test[:k], X_test[k:] judged against an LHS."""
    alg = SurrogateNSGA2(trust_region=TrustRegion(radius=0.15, radius_max=0.5), gp=GP(restarts=0))
    alg.start(problem, 0)
    X0 = latin_hypercube(60, problem.n_var, np.random.default_rng(0))
    X = np.vstack([X0, X_test])
    cycles = np.r_[np.zeros(60, int), np.ones(len(X_test) // 2, int), np.full(len(X_test) - len(X_test) // 2, 2)]
    seen = _seen(problem, X, cycles)
    s = SurrogateSet(problem, GPSettings(restarts=0))
    s.fit(seen.X, seen.F, seen.ok, np.random.default_rng(1), None)
    return alg._radius(s, seen, cycle=3)


def test_radius_opens_where_predictions_come_true_and_closes_where_they_do_not():
    p = _Quadratic()
    rng = np.random.default_rng(2)
    # batches inside the sampled region of a smooth function: predicted well, the radius grows
    inside = 0.5 + 0.05 * rng.uniform(-1, 1, (10, 4))
    wide = _radius_after(p, inside)
    # a problem the LHS cannot have taught: sharp bumps at two corners, one batch in each
    class Bumpy(_Quadratic):
        def _evaluate(self, X, out, *args, **kwargs):
            super()._evaluate(X, out)
            bump = sum(3.0 * np.exp(-np.sum(((X - c) / 0.05) ** 2, axis=1)) for c in (0.1, 0.9))
            out["F"] = out["F"] + bump[:, None]
    corners = np.vstack([0.9 + 0.03 * rng.uniform(-1, 1, (5, 4)), 0.1 + 0.03 * rng.uniform(-1, 1, (5, 4))])
    narrow = _radius_after(Bumpy(), corners)
    assert wide > 0.15 > narrow
    assert 0.05 <= narrow and wide <= 0.5


def test_picks_lie_in_the_trust_region_of_the_true_front():
    p = _Quadratic()
    # the exploring picks leave the trust region by design (test_explore_picks)
    alg = SurrogateNSGA2(trust_region=TrustRegion(radius=0.1, radius_max=0.1), pop_size=24,
                         generations=10, gp=GP(restarts=0), batch_size=6, infill=Infill(explore_picks=0))
    alg.start(p, 0)
    X = latin_hypercube(20, 4, np.random.default_rng(3))
    seen = _seen(p, X, np.zeros(20, int))
    prop = alg.propose(1, 6, seen, np.random.default_rng(4), None)
    centres = alg._elite(seen)
    assert prop.X.shape == (6, 4)
    assert np.all(trust_distance(prop.X, centres) <= 0.1 + 1e-9)


def test_no_trust_region_searches_the_whole_box():
    alg = SurrogateNSGA2(trust_region=TrustRegion(radius=None), pop_size=24, generations=10, gp=GP(restarts=0),
                         batch_size=6)
    p = _Quadratic()
    alg.start(p, 0)
    X = latin_hypercube(20, 4, np.random.default_rng(3))
    seen = _seen(p, X, np.zeros(20, int))
    prop = alg.propose(1, 6, seen, np.random.default_rng(4), None)
    assert prop.X.shape == (6, 4)
    assert np.all((prop.X >= 0) & (prop.X <= 1))
