"""The bilog warp of the constraints' GPs: the boundary g = 0 stays where it is, predictions come
back in the constraint's own units, and a constraint whose violations span orders of magnitude
gets its feasible side right."""

import numpy as np
import pytest
from pymoo.core.problem import Problem

from surrogate_mdo.optimizer import GP
from surrogate_mdo.optimizer.gp import GPSettings
from surrogate_mdo.optimizer.surrogate import SurrogateSet, bilog, bilog_inverse


class _OneConstraint(Problem):
    def __init__(self):
        super().__init__(n_var=1, n_obj=1, n_ieq_constr=1, xl=np.zeros(1), xu=np.ones(1))


def _steep(x):
    """Feasible below x = 0.5; a violation of 1 at x = 0.52 and of some 1e4 at x = 1, as
    welded_beam's stress constraints grow."""
    return np.sinh(20.0 * (x - 0.5))


def _fitted(warp: str) -> SurrogateSet:
    X = np.linspace(0.0, 1.0, 15)[:, None]
    Y = np.column_stack([X[:, 0], _steep(X[:, 0])])
    s = SurrogateSet(_OneConstraint(), GPSettings(restarts=2), constraint_warp=warp)
    s.fit(X, Y, np.ones(len(X), bool), np.random.default_rng(0), None)
    return s


def test_bilog_keeps_the_sign_and_inverts():
    y = np.array([-1e4, -3.0, -1e-9, 0.0, 1e-9, 0.5, 7e5])
    assert np.array_equal(np.sign(bilog(y)), np.sign(y))
    assert np.allclose(bilog_inverse(bilog(y)), y, rtol=1e-12, atol=0.0)


def test_warped_predictions_are_in_the_constraints_units():
    s = _fitted("bilog")
    X = np.linspace(0.0, 1.0, 15)[:, None]
    pred = s.predict(X)
    assert np.allclose(pred.mu[:, 1], _steep(X[:, 0]), rtol=1e-3, atol=1e-3)
    assert np.array_equal(s.predict_families(X)["gp"][:, 1], pred.mu[:, 1])


def test_warped_gp_finds_the_feasible_side_of_a_steep_constraint():
    x = np.linspace(0.3, 0.7, 81)
    x = x[np.abs(x - 0.5) > 0.004]
    truth = _steep(x) <= 0.0
    right = {warp: np.mean((_fitted(warp).predict(x[:, None]).mu[:, 1] <= 0.0) == truth) for warp in ("bilog", "none")}
    assert right["bilog"] == 1.0
    assert right["none"] < 0.95  # the reason for the warp: standardised raw, the boundary is lost


def test_the_default_warps_the_constraints_only():
    s = _fitted(GP().constraint_warp)
    assert s.warped == {"g0"}


def test_unknown_warp_is_refused_by_name():
    with pytest.raises(ValueError, match="constraint warp"):
        SurrogateSet(_OneConstraint(), GPSettings(), constraint_warp="log")
