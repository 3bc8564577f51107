"""The surface rate along the water points' paths (fmus/hull/hull_model.py, surface_rate_along_path):
against the derivatives of known signals sampled as a master samples them."""
import numpy as np
import pytest

from moorcosim.fmus.hull.hull_model import surface_rate_along_path


def test_three_samples_give_the_exact_derivative_of_a_parabola_at_unequal_steps():
    def eta(t):
        return 0.3 - 1.2 * t + 0.7 * t ** 2

    t0, h1, h2 = 5.0, 0.1, 0.25           # t_k-2, then the two steps
    t1, t2 = t0 + h1, t0 + h1 + h2
    rate = surface_rate_along_path([np.array([eta(t2)]), np.array([eta(t1)]), np.array([eta(t0)])], [h2, h1])
    assert rate[0] == pytest.approx(-1.2 + 1.4 * t2, rel=1e-12)


def test_the_rate_of_a_wave_seen_by_a_moving_point_converges_at_second_order():
    """eta(x, t) = a cos(k x - w t) seen at x(t) = x0 + V t + X sin(W t): the rate along the path is
    d(eta)/dt + x'(t) d(eta)/dx, not the local d(eta)/dt."""
    a, k, w, V, X, W = 6.0, 0.02, 0.45, 0.3, 2.0, 0.45

    def x(t):
        return 10.0 + V * t + X * np.sin(W * t)

    def seen(t):
        return a * np.cos(k * x(t) - w * t)

    t = 97.5           # a generic time: the third derivative and the convective term not small
    exact = -a * np.sin(k * x(t) - w * t) * (k * (V + X * W * np.cos(W * t)) - w)
    local = a * w * np.sin(k * x(t) - w * t)
    errors = []
    for h in (0.2, 0.1, 0.05):
        samples = [np.array([seen(t - i * h)]) for i in range(3)]
        errors.append(abs(surface_rate_along_path(samples, [h, h])[0] - exact))
        first = surface_rate_along_path(samples[:2], [h])[0]
        assert abs(first - exact) > errors[-1]            # the backward difference is first order only
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.05)
    assert errors[1] / errors[2] == pytest.approx(4.0, rel=0.05)
    assert errors[1] < 0.02 * abs(exact - local)          # the path's rate, not the local one


def test_too_few_samples_or_a_zero_step_give_none():
    e = np.zeros(3)
    assert surface_rate_along_path([e], []) is None
    assert surface_rate_along_path([e, e], [0.0]) is None
    assert surface_rate_along_path([e, e, e], [0.1, 0.0]) is None
    assert surface_rate_along_path([e, e, e], [0.1, 0.1]) is not None
    out = np.empty(3)
    assert surface_rate_along_path([e + 1.0, e], [0.5], out) is out and np.all(out == 2.0)
