"""The compiled Matérn-5/2 passes equal their numpy forms: the search's cross-kernel, and the
likelihood's Gram matrix with its length-scale derivative term."""

import numpy as np

from surrogate_mdo.optimizer.likelihood import matern52_terms, matern52_terms_numpy
from surrogate_mdo.optimizer.matern import add_matern52, add_matern52_numpy


def test_cross_kernel_equals_numpy_form():
    rng = np.random.default_rng(5)
    U, A = rng.random((40, 6)) / 0.3, rng.random((25, 6)) / 0.3
    K, K_ref = np.full((40, 25), 0.25), np.full((40, 25), 0.25)
    add_matern52(K, U, A, 1.7)
    add_matern52_numpy(K_ref, U, A, 1.7)
    np.testing.assert_allclose(K, K_ref, rtol=1e-13, atol=1e-15)


def test_gram_terms_equal_numpy_form():
    rng = np.random.default_rng(6)
    A = rng.random((30, 5)) / 0.4
    out = [np.eye(30), np.empty((30, 30)), np.empty((30, 30))]
    ref = [np.eye(30), np.empty((30, 30)), np.empty((30, 30))]
    matern52_terms(A, 0.8, *out)
    matern52_terms_numpy(A, 0.8, *ref)
    for got, want in zip(out, ref):
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-15)
    assert np.array_equal(out[1], out[1].T) and np.array_equal(out[2], out[2].T)
