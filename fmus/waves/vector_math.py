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
Accuracy against libm over |x| <= 3000 rad: within 2 ulp (``tests/test_vector_math.py``).

* :func:`exp_nonpositive`: e^x for x <= 0, the wave kernel's depth factor e^{k z'}. x = n ln 2 + r
  with |r| <= ln(2) / 2 (ln 2 split into a 32-bit and a 53-bit part, n ln2_hi exact for |n| < 2^21),
  the Taylor series of e^r to r^13 (truncation < (ln(2)/2)^14 / 14! = 5e-18), and 2^n made from its
  bit pattern, (n + 1023) 2^52 (an LLVM bitcast: :func:`_float_bits`, :func:`_bits_float`), so that
  nothing in it calls libm or branches. Below x = -708 (e^x < 3.3e-308, where 2^n would be
  subnormal) it returns 0. Within 2 ulp of libm's exp on [-708, 0] (tests), twice as fast in
  the kernel's loop as numba's call to libm.
The constants are computed here, at import, from pi and ln 2 to 60 digits.
"""
from __future__ import annotations

import math
from decimal import Decimal, getcontext

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

__all__ = ["exp_nonpositive", "sincos"]

getcontext().prec = 60
_PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494")


def _leading_bits(value: Decimal, bits: int) -> float:
    """``value`` rounded down to a float with ``bits`` significant bits (so n * it is exact for small n)."""
    mantissa, exponent = math.frexp(float(value))
    return math.ldexp(math.floor(mantissa * 2**bits), exponent - bits)


_LN2 = Decimal(2).ln()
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


_LN2_HI = _leading_bits(_LN2, 32)
_LN2_LO = float(_LN2 - Decimal(_LN2_HI))
_LOG2_E = float(1 / _LN2)
_E = tuple(1.0 / math.factorial(k) for k in range(14))  # Taylor coefficients of e^r, 1/k!
_ROUNDER = 6755399441055744.0  # 1.5 * 2^52: adding it leaves round(n) in the low bits of the mantissa
_EXP_MIN = -708.0


@intrinsic
def _float_bits(typingctx, x):
    """The int64 with the IEEE-754 bit pattern of the float64 ``x`` (an LLVM bitcast)."""
    if x != types.float64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))
    return types.int64(types.float64), codegen


@intrinsic
def _bits_float(typingctx, bits):
    """The float64 whose IEEE-754 bit pattern is the int64 ``bits`` (an LLVM bitcast)."""
    if bits != types.int64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())
    return types.float64(types.int64), codegen


_ROUNDER_BITS = int(np.float64(_ROUNDER).view(np.int64))


@njit(inline="always")
def exp_nonpositive(x):
    """e^x for x <= 0 (module docstring): branch-free for SIMD loops; 0 below x = -708, NaN for NaN."""
    shifted = x * _LOG2_E + _ROUNDER            # round(x / ln 2) + 1.5 * 2^52, exactly
    n = shifted - _ROUNDER
    r = (x - n * _LN2_HI) - n * _LN2_LO
    p = _E[0] + r * (_E[1] + r * (_E[2] + r * (_E[3] + r * (_E[4] + r * (_E[5] + r * (_E[6] + r * (
        _E[7] + r * (_E[8] + r * (_E[9] + r * (_E[10] + r * (_E[11] + r * (_E[12] + r * _E[13]))))))))))))
    n_int = _float_bits(shifted) - _ROUNDER_BITS  # n as an integer, from the mantissa's low bits
    scale = _bits_float((n_int + 1023) << 52)     # 2^n, valid for n >= -1022
    return p * scale if x >= _EXP_MIN else (0.0 if x < _EXP_MIN else x)  # NaN stays NaN
