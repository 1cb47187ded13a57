"""Per-output model choice by out-of-sample rank correlation, and the RBF family."""

import json

import numpy as np
import pytest

from surrogate_mdo.optimizer import GP, SurrogateNSGA2, optimize
from surrogate_mdo.optimizer.benchmarks import BENCHMARKS
from surrogate_mdo.optimizer.model_choice import batch_scores, choose, worst_error
from surrogate_mdo.optimizer.surrogate import OutputRBF


def test_rbf_reproduces_a_linear_output_beyond_its_data():
    rng = np.random.default_rng(1)
    X = rng.random((30, 3)) * 0.5  # trained on one corner of the cube only
    f = lambda X: 2 * X[:, 0] - 3 * X[:, 1] + 0.5 * X[:, 2]  # noqa: E731
    far = 0.5 + 0.5 * rng.random((20, 3))
    assert np.allclose(OutputRBF(3).fit(X, f(X)).predict_mean(far), f(far), atol=1e-8)


def test_choice_prefers_the_better_ranking_then_the_smaller_error():
    truth = np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]])
    predicted = {"gp": np.array([[1.1, 4.0], [2.1, 3.0], [2.9, 2.0], [4.2, 1.0]]),  # output 2 ranked backwards
                 "rbf": np.array([[1.0, 1.5], [2.0, 2.5], [3.0, 3.5], [4.0, 4.5]])}  # both ranked right
    scores = batch_scores(predicted, truth, scale=np.ones(2))
    assert scores["gp"][1][0] == pytest.approx(-1.0) and scores["rbf"][1][0] == pytest.approx(1.0)
    # output 0: both rank it perfectly, rbf has no error; output 1: only rbf ranks it right
    assert choose([scores], ("gp", "rbf"), 2) == ["rbf", "rbf"]
    assert choose([], ("gp", "rbf"), 2) == ["gp", "gp"]


def test_osy_linear_constraints_choose_the_rbf_and_accuracy_is_archived(tmp_path):
    path = tmp_path / "osy.sqlite"
    optimize(BENCHMARKS["osy"].make(), SurrogateNSGA2(pop_size=20, generations=5, gp=GP(models=("gp", "rbf"))),
             budget=44, seed=0, archive=path)
    import sqlite3

    db = sqlite3.connect(path)
    states = [json.loads(h) for (h,) in db.execute("SELECT hyperparameters FROM cycles WHERE cycle > 0 ORDER BY cycle")]
    db.close()
    last = states[-1]
    # OSY's g0..g3 are linear in x: the RBF's linear tail predicts them exactly
    assert last["choice"][2:6] == ["rbf"] * 4
    tau, rel_error = last["accuracy"]["g0"]
    assert tau > 0.99 and rel_error < 1e-6
    assert set(last["accuracy"]) >= {"f0", "f1", "g4", "g5"}


def test_worst_error_is_the_least_accurate_of_the_outputs_asked_for():
    w = [{"gp": [[1.0, 0.01], None, [0.9, 0.20]]}, {"gp": [[1.0, 0.03], None, [0.9, 0.40]]},
         {"gp": [[1.0, 0.02], None, [0.9, 0.30]]}]
    assert worst_error(w, ["gp"] * 3, [0, 1, 2]) == pytest.approx(0.30)   # output 2's median
    assert worst_error(w, ["gp"] * 3, [0, 1]) == pytest.approx(0.02)
    assert worst_error(w[:1], ["gp"] * 3, [2]) == pytest.approx(0.20)
    assert worst_error(w, ["gp"] * 3, [1]) is None and worst_error([], ["gp"] * 3, [0]) is None


def _polished(tmp_path, name, max_error, budget):
    import sqlite3

    path = tmp_path / f"{name}-{max_error}.sqlite"
    # OSY's constraints are linear or quadratic: a GP of g itself, not of its bilog, predicts them
    # to within the bar after a few cycles (the bilog's GPs get there 2-3 cycles later)
    algo = SurrogateNSGA2(pop_size=20, generations=5, polish_rounds=5, gp=GP(constraint_warp="none"))
    algo.POLISH_MAX_ERROR = max_error
    optimize(BENCHMARKS[name].make(), algo, budget=budget, seed=0, archive=path)
    db = sqlite3.connect(path)
    states = [json.loads(h) for (h,) in db.execute("SELECT hyperparameters FROM cycles WHERE cycle > 0 ORDER BY cycle")]
    db.close()
    return [s["polished"] for s in states if "polished" in s]


def test_the_polish_waits_for_accurate_constraint_models(tmp_path):
    """OSY's constraint models (of g, unwarped) are exact within a few cycles, so the polish comes on; with the
    bar at zero error it never does; the first surrogate cycle, with nothing scored, never
    polishes; an unconstrained problem always does."""
    shipped = _polished(tmp_path, "osy", SurrogateNSGA2.POLISH_MAX_ERROR, 54)
    assert not shipped[0] and any(shipped)
    assert not any(_polished(tmp_path, "osy", -1.0, 54))
    assert all(_polished(tmp_path, "zdt1", -1.0, 42))
