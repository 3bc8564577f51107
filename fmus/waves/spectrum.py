"""JONSWAP wave spectrum parametrised by significant wave height and peak period.

One-sided spectral density in angular frequency (DNV-RP-C205 (2021) sec. 3.5.5; Hasselmann et al. 1973):

    S(omega) = C * omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4) * gamma^r(omega),
    r(omega) = exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
    sigma = 0.07 for omega <= omega_p, 0.09 for omega > omega_p,   omega_p = 2 pi / Tp.

Normalisation.  The constant C is chosen so that the continuous zeroth moment is exactly
m0 = int_0^inf S d omega = Hs^2 / 16 (Hs = 4 sqrt(m0)).  With s = omega/omega_p and u = 5/4 s^-4,

    int_0^inf omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4) gamma^r d omega
        = I(gamma) = 1/5 int_0^inf e^-u gamma^r(s(u)) du,

a smooth, bounded integrand, evaluated by a composite 10-point Gauss-Legendre rule split at the
peak u = 5/4, where sigma changes (within 1e-14 of ``scipy.integrate.quad`` at 1e-13, tested;
ours because an FMU imports this module at every load and ``scipy.integrate`` took 0.5 s to
import).  I(1) = 1/5, so gamma = 1 gives the Pierson-Moskowitz spectrum
S = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega_p/omega)^4).  This replaces the approximate
A_gamma = 1 - 0.287 ln(gamma) of DNV-RP-C205 (error up to ~1 %) by the exact value.

Allowed peakedness: 1 <= gamma <= 20.  gamma < 1 is not a JONSWAP spectrum (it would be a
depressed peak); measured seas have gamma ~ 1-7 (DNV-RP-C205 sec. 3.5.5.5), and 20 is a generous
upper guard against unit or typing errors.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_positive, check_range

__all__ = ["jonswap", "jonswap_bin_energy", "GAMMA_MIN", "GAMMA_MAX"]

GAMMA_MIN = 1.0
GAMMA_MAX = 20.0
_SIGMA_LOW = 0.07   # omega <= omega_p
_SIGMA_HIGH = 0.09  # omega > omega_p


def _validate(hs_m, tp_s, gamma) -> tuple[float, float, float]:
    for name, value in (("Hs", hs_m), ("Tp", tp_s), ("gamma", gamma)):
        if np.ndim(value) != 0:
            raise InputError(name, np.asarray(value).shape, "must be a scalar")
    check_positive("Hs", hs_m, unit="m")
    check_positive("Tp", tp_s, unit="s")
    check_range("gamma", gamma, GAMMA_MIN, GAMMA_MAX)
    return float(hs_m), float(tp_s), float(gamma)


def _log_shape(s: np.ndarray, gamma: float) -> np.ndarray:
    """ln of s^-5 exp(-5/4 s^-4) gamma^r(s) for s = omega/omega_p > 0 (overflow-safe)."""
    sigma = np.where(s <= 1.0, _SIGMA_LOW, _SIGMA_HIGH)
    r = np.exp(-((s - 1.0) ** 2) / (2.0 * sigma**2))
    with np.errstate(over="ignore"):
        s4 = s ** -4.0                        # inf for s < ~1e-77: exp(-inf) = 0 below
    return -5.0 * np.log(s) - 1.25 * s4 + r * np.log(gamma)


@lru_cache(maxsize=64)
def _shape_integral(gamma: float) -> float:
    """I(gamma) = int_0^inf s^-5 exp(-5/4 s^-4) gamma^r(s) ds (module docstring), in u.

    Composite 10-point Gauss-Legendre in panels of width 0.025 up to u = 10 (the peak factor
    gamma^r varies over about 0.35 in u), then 0.5 up to u = 60, beyond which the integrand,
    below gamma e^-u, adds less than 1e-24 to I >= 0.2.
    """
    if gamma == 1.0:
        return 0.2
    log_gamma = np.log(gamma)
    edges = np.concatenate([np.linspace(0.0, 10.0, 401), np.linspace(10.5, 60.0, 100)])  # 1.25 is an edge
    half = 0.5 * np.diff(edges)
    u = (edges[:-1] + half)[:, None] + half[:, None] * _GL_X[None, :]
    s = (1.25 / u) ** 0.25
    sigma = np.where(s <= 1.0, _SIGMA_LOW, _SIGMA_HIGH)
    integrand = np.exp(-u + log_gamma * np.exp(-((s - 1.0) ** 2) / (2.0 * sigma**2)))
    return float(0.2 * np.sum(half * (integrand @ _GL_W)))


def jonswap(omega_rad_s, hs_m, tp_s, gamma):
    """One-sided JONSWAP spectral density S(omega) [m^2 s/rad], normalised to m0 = Hs^2/16.

    Equation and normalisation: module docstring (C = Hs^2 / (16 I(gamma)), I by quad).

    Parameters
    ----------
    omega_rad_s : array_like, any shape
        Angular frequency, rad/s, >= 0 (S(0) = 0).
    hs_m : float
        Significant wave height Hs = 4 sqrt(m0), m, > 0.
    tp_s : float
        Spectral peak period Tp = 2 pi / omega_p, s, > 0.
    gamma : float
        Peak-enhancement factor, 1 <= gamma <= 20 (1 = Pierson-Moskowitz).

    Returns
    -------
    S : numpy.ndarray, same shape as ``omega_rad_s`` (float for scalar input), m^2 s/rad.
    """
    hs, tp, gam = _validate(hs_m, tp_s, gamma)
    check_range("omega_rad_s", omega_rad_s, 0.0, None, unit="rad/s")
    omega = np.asarray(omega_rad_s, dtype=float)
    omega_p = 2.0 * np.pi / tp
    scale = hs**2 / (16.0 * _shape_integral(gam) * omega_p)
    s = omega / omega_p
    out = np.zeros(omega.shape)
    positive = s > 0.0
    out[positive] = scale * np.exp(_log_shape(s[positive], gam))
    if out.ndim == 0:
        return float(out)
    return out


# Gauss-Legendre nodes on [-1, 1]; 10 points integrate a degree-19 polynomial exactly.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(10)
_MAX_SUB_WIDTH = 0.02  # sub-interval width for the composite rule, in units of omega_p


def jonswap_bin_energy(omega_lo_rad_s, omega_hi_rad_s, hs_m, tp_s, gamma):
    """Spectral energy int_{lo}^{hi} S(omega) d omega [m^2] of each frequency bin.

    Composite 10-point Gauss-Legendre rule with sub-intervals no wider than 0.02 omega_p (the
    peak has width sigma omega_p = 0.07 omega_p) and an extra split at omega_p, where the second
    derivative of S jumps (sigma changes): ~1e-12 relative for any bin width.

    Parameters
    ----------
    omega_lo_rad_s, omega_hi_rad_s : array_like, shape (m,)
        Bin edges, rad/s, 0 <= lo <= hi.
    hs_m, tp_s, gamma : float
        As for :func:`jonswap`.

    Returns
    -------
    energy_m2 : numpy.ndarray, shape (m,), m^2.
    """
    hs, tp, gam = _validate(hs_m, tp_s, gamma)
    check_range("omega_lo_rad_s", omega_lo_rad_s, 0.0, None, unit="rad/s")
    check_range("omega_hi_rad_s", omega_hi_rad_s, 0.0, None, unit="rad/s")
    lo = np.atleast_1d(np.asarray(omega_lo_rad_s, dtype=float))
    hi = np.atleast_1d(np.asarray(omega_hi_rad_s, dtype=float))
    if lo.shape != hi.shape or lo.ndim != 1:
        raise InputError("omega_hi_rad_s", hi.shape, f"must have the shape of omega_lo_rad_s {lo.shape}")
    if np.any(hi < lo):
        i = int(np.argmax(hi < lo))
        raise InputError(f"omega_hi_rad_s[{i}]", hi[i], f"must be >= omega_lo_rad_s[{i}] = {lo[i]:.6g} rad/s", "rad/s",
                         index=(i,))
    omega_p = 2.0 * np.pi / tp
    n_sub = max(1, int(np.ceil(np.max(hi - lo) / (_MAX_SUB_WIDTH * omega_p))))
    frac = np.linspace(0.0, 1.0, n_sub + 1)
    edges = lo[:, None] + (hi - lo)[:, None] * frac[None, :]              # (m, n_sub+1)
    a, b = edges[:, :-1], edges[:, 1:]
    c = np.clip(omega_p, a, b)                                            # split at the peak
    total = np.zeros(lo.shape)
    for left, right in ((a, c), (c, b)):
        half = 0.5 * (right - left)                                       # (m, n_sub)
        nodes = (0.5 * (left + right))[..., None] + half[..., None] * _GL_X  # (m, n_sub, 10)
        values = jonswap(nodes, hs, tp, gam)
        total += np.sum(half * (values @ _GL_W), axis=1)
    return total
