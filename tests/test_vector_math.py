"""The branch-free sin/cos of the wave kernel against libm (numpy)."""
import numpy as np
from numba import njit

from moorcosim.fmus.waves.vector_math import sincos


@njit
def _sincos_array(x):
    s, c = np.empty_like(x), np.empty_like(x)
    for i in range(x.shape[0]):
        s[i], c[i] = sincos(x[i])
    return s, c


def test_sincos_matches_libm_to_two_ulp():
    rng = np.random.default_rng(7)
    x = np.concatenate([rng.uniform(-3000.0, 3000.0, 400_000), rng.uniform(-7.0, 7.0, 100_000),
                        np.arange(-40, 41) * np.pi / 4, [0.0, -0.0, 1e-300, 1e5]])
    s, c = _sincos_array(x)
    assert np.max(np.abs(s - np.sin(x))) <= 2 * np.finfo(float).eps
    assert np.max(np.abs(c - np.cos(x))) <= 2 * np.finfo(float).eps
