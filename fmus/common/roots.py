"""A bracketed scalar root finder: Brent's method.

Ours rather than ``scipy.optimize.brentq`` because an FMU imports its physics at every load, and
``scipy.optimize`` alone took about 0.5 s to import here (its docstring machinery), more than
the rest of a cached MooringLine.fmu load.
"""
from __future__ import annotations

import math

__all__ = ["brent"]

_EPS = 2.220446049250313e-16


def brent(f, a: float, b: float, xtol: float = 2e-12, rtol: float = 4 * _EPS, maxiter: int = 100) -> float:
    """A root of ``f`` in [a, b], where f(a) and f(b) differ in sign (or one is 0).

    Brent's method (R. P. Brent 1973, *Algorithms for Minimization without Derivatives*, ch. 4):
    each step takes inverse quadratic interpolation (the secant when only two points are distinct)
    when it lands inside the bracket and shrinks it fast enough, bisection otherwise, so it never
    does worse than bisection. It stops when the bracket around the best estimate x is narrower
    than xtol + rtol |x| (``rtol`` is raised to 4 eps), or f(x) = 0. ValueError if f(a) and f(b)
    have the same sign; RuntimeError after ``maxiter`` evaluations without convergence.
    """
    rtol = max(rtol, 4 * _EPS)
    fa, fb = f(a), f(b)
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    if (fa > 0.0) == (fb > 0.0):
        raise ValueError(f"f(a) = {fa:.6g} and f(b) = {fb:.6g} have the same sign: no bracket")
    # b: the best estimate; a: the previous b; c: the other end of the bracket (f(c) opposite to f(b))
    c, fc = a, fa
    d = e = b - a
    for _ in range(maxiter):
        if (fb > 0.0) == (fc > 0.0):
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):  # keep b the end with the smaller |f|
            a, fa = b, fb
            b, fb = c, fc
            c, fc = a, fa
        tol = 0.5 * (xtol + rtol * abs(b))
        half = 0.5 * (c - b)
        if abs(half) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # two distinct points: the secant
                p, q = 2.0 * half * s, 1.0 - s
            else:  # three: inverse quadratic interpolation
                q, r = fa / fc, fb / fc
                p = s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            else:
                p = -p
            # accept the interpolated step if it lands well inside the bracket and is less than
            # half the step before last (else the convergence is too slow: bisect)
            if 2.0 * p < min(3.0 * half * q - abs(tol * q), abs(e * q)):
                e, d = d, p / q
            else:
                d = e = half
        else:
            d = e = half
        a, fa = b, fb
        b += d if abs(d) > tol else math.copysign(tol, half)
        fb = f(b)
    raise RuntimeError(f"Brent's method did not converge in {maxiter} evaluations (bracket [{b:.17g}, {c:.17g}])")
