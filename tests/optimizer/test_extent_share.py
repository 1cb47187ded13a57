"""The share of a reference front's hypervolume within the extent a run reached."""

import numpy as np

from surrogate_mdo.optimizer.hv import extent_share, hypervolume


def _linear_front(lo: float, hi: float, n: int = 20001) -> np.ndarray:
    f1 = np.linspace(lo, hi, n)
    return np.c_[f1, 1.0 - f1]


def test_share_of_a_linear_front_cut_at_half_is_three_quarters():
    # f2 = 1 - f1 with the reference point (1, 1): the whole front dominates 1/2, the part with
    # f1 >= 1/2 dominates the integral of f1 from 1/2 to 1, 3/8
    ref = np.array([1.0, 1.0])
    reached = _linear_front(0.5, 1.0, 50)
    assert abs(extent_share(reached, _linear_front(0.0, 1.0), ref, 0) - 0.75) < 1e-3
    # along the other objective the same run reached f2 = 0, the whole extent
    assert abs(extent_share(reached, _linear_front(0.0, 1.0), ref, 1) - 1.0) < 1e-3


def test_share_times_quality_within_is_the_hypervolume_ratio():
    ref = np.array([1.0, 1.0])
    reference = _linear_front(0.0, 1.0)
    run = _linear_front(0.3, 1.0, 40) + 0.05     # short at the f1 end, and behind the front
    share = extent_share(run, reference, ref, 0)
    within = hypervolume(run, ref) / hypervolume(reference[reference[:, 0] >= run[:, 0].min()], ref)
    assert 0.0 < within < 1.0
    assert np.isclose(share * within, hypervolume(run, ref) / hypervolume(reference, ref))


def test_a_run_without_designs_reaches_no_share():
    assert extent_share(np.zeros((0, 2)), _linear_front(0.0, 1.0), np.array([1.0, 1.0]), 0) == 0.0
