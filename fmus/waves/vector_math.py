"""sin and cos as a branch-free polynomial, so that numba's loops over wave components vectorise.

numba calls libm for ``np.sin`` and ``np.cos``; LLVM cannot vectorise those calls (numba's SVML
path needs Intel's short-vector math library, which the PyPI llvmlite lacks), and they were half
of the wave kinematics' cost (200 components at every query point, every step). :func:`sincos` is
plain arithmetic, inlined into the caller's loop, which LLVM turns into SIMD code (3 times faster
than the two libm calls here):

* :func:`sincos`: x = n pi/2 + r with |r| <= pi/4 (Cody and Waite 1980 reduction, pi/2 split into
  three parts of 33, 33 and 53 bits, exact for |n| < 2^20, i.e. |x| < 1.6e6 rad), then the Taylor
  series of sin r to r^17 and of cos r to r^18 (truncation < (pi/4)^19 / 19! = 1.3e-19), and the
  quadrant n mod 4 picks and signs them.
Accuracy against libm over |x| <= 3000 rad: within 2 ulp (``tests/test_vector_math.py``). (A
polynomial exp was tried as well: without vector gathers for its 2^n it was no faster than libm's.)
The constants are computed here, at import, from pi to 60 digits.
"""
from __future__ import annotations

import math
from decimal import Decimal, getcontext

import numpy as np
from numba import njit

__all__ = ["sincos"]

getcontext().prec = 60
_PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494")


def _leading_bits(value: Decimal, bits: int) -> float:
    """``value`` rounded down to a float with ``bits`` significant bits (so n * it is exact for small n)."""
    mantissa, exponent = math.frexp(float(value))
    return math.ldexp(math.floor(mantissa * 2**bits), exponent - bits)


_HALF_PI = _PI / 2
_PIO2_1 = _leading_bits(_HALF_PI, 33)
_PIO2_2 = _leading_bits(_HALF_PI - Decimal(_PIO2_1), 33)
_PIO2_3 = float(_HALF_PI - Decimal(_PIO2_1) - Decimal(_PIO2_2))
_TWO_OVER_PI = float(2 / _PI)
_S3, _S5, _S7, _S9, _S11, _S13, _S15, _S17 = ((-1) ** k / math.factorial(2 * k + 1) for k in range(1, 9))
_C4, _C6, _C8, _C10, _C12, _C14, _C16, _C18 = ((-1) ** k / math.factorial(2 * k) for k in range(2, 10))


@njit(inline="always")
def sincos(x):
    """(sin x, cos x) for |x| < 1.6e6 rad (module docstring), branch-free for SIMD loops."""
    n = np.floor(x * _TWO_OVER_PI + 0.5)
    r = ((x - n * _PIO2_1) - n * _PIO2_2) - n * _PIO2_3
    z = r * r
    s = r + r * z * (_S3 + z * (_S5 + z * (_S7 + z * (_S9 + z * (_S11 + z * (_S13 + z * (_S15 + z * _S17)))))))
    c = 1.0 - 0.5 * z + z * z * (_C4 + z * (_C6 + z * (_C8 + z * (_C10 + z * (_C12 + z * (_C14 + z * (_C16
                                                                                                  + z * _C18)))))))
    q = np.int64(n) & 3
    odd = (q & 1) == 1
    sin_x = c if odd else s
    cos_x = s if odd else c
    sin_x = -sin_x if q >= 2 else sin_x
    cos_x = -cos_x if (q == 1 or q == 2) else cos_x
    return sin_x, cos_x
