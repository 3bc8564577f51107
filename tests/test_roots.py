"""Brent's root finder (moorcosim.fmus.common.roots) against roots known in closed form."""
import math

import numpy as np
import pytest
from scipy import optimize

from moorcosim.fmus.common.roots import brent


@pytest.mark.parametrize("f, a, b, root", [
    (lambda x: x**3 - 2.0, 0.0, 2.0, 2.0 ** (1.0 / 3.0)),
    (lambda x: math.cos(x) - x, 0.0, 1.0, 0.7390851332151607),  # the Dottie number
    (lambda x: math.tanh(50.0 * (x - 0.3)), -1.0, 1.0, 0.3),  # steep: interpolation fails, bisection saves it
    (lambda x: math.exp(x) - 1e6, 0.0, 30.0, math.log(1e6)),
    (lambda x: (x - 1.0) ** 3, -3.0, 2.5, 1.0),  # a triple root
    (lambda x: x * 1e-300, -1.0, 2.0, 0.0),  # tiny values
])
def test_brent_finds_the_closed_form_root(f, a, b, root):
    assert brent(f, a, b, xtol=1e-15, rtol=1e-15, maxiter=200) == pytest.approx(root, rel=4e-15, abs=1e-14)


def test_brent_agrees_with_scipy_on_random_cubics():
    """Cubics with one real root in the bracket: our root and scipy's brentq within their tolerance."""
    rng = np.random.default_rng(7)
    for _ in range(200):
        r = rng.uniform(-5.0, 5.0)
        c = rng.uniform(0.1, 3.0)
        f = lambda x, r=r, c=c: (x - r) * ((x - r) ** 2 + c)  # noqa: E731
        a, b = r - rng.uniform(0.1, 10.0), r + rng.uniform(0.1, 10.0)
        ours = brent(f, a, b, xtol=1e-300, rtol=1e-15, maxiter=400)
        theirs = optimize.brentq(f, a, b, xtol=1e-300, rtol=1e-15, maxiter=400)
        assert ours == pytest.approx(r, rel=1e-14, abs=1e-300)
        assert ours == pytest.approx(theirs, rel=1e-14, abs=1e-300)


def test_brent_returns_an_end_that_is_a_root_and_refuses_no_bracket():
    assert brent(lambda x: x - 1.0, 1.0, 3.0) == 1.0
    assert brent(lambda x: x - 3.0, 1.0, 3.0) == 3.0
    with pytest.raises(ValueError, match="same sign"):
        brent(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(RuntimeError, match="did not converge in 3"):
        brent(lambda x: math.tanh(50.0 * (x - 0.3)), -1.0, 1.0, xtol=1e-300, rtol=1e-15, maxiter=3)
