"""The branch-free sin/cos of the wave kernel against libm (numpy)."""
import numpy as np
from numba import njit

from moorcosim.fmus.waves.vector_math import exp_nonpositive, sincos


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


@njit
def _exp_array(x):
    out = np.empty_like(x)
    for i in range(x.shape[0]):
        out[i] = exp_nonpositive(x[i])
    return out


def test_exp_nonpositive_matches_libm_to_two_ulp():
    rng = np.random.default_rng(11)
    x = np.concatenate([-rng.exponential(30.0, 300_000), rng.uniform(-708.0, 0.0, 100_000),
                        -np.arange(0, 1022) * np.log(2.0), [0.0, -0.0, -1e-300, -708.0]])
    x = x[x >= -708.0]
    got, want = _exp_array(x), np.exp(x)
    assert np.max(np.abs(got - want) / want) <= 2 * np.finfo(float).eps
    assert _exp_array(np.array([0.0]))[0] == 1.0
    # below -708 (where 2^n would be subnormal) it flushes to 0: e^-708 = 3.3e-308
    assert np.all(_exp_array(np.array([-708.1, -745.0, -1e4, -np.inf])) == 0.0)
    assert np.isnan(_exp_array(np.array([np.nan]))[0])
