r"""Elastic catenary of a mooring line between an anchor on a flat seabed and a fairlead above it.

Model
-----
A homogeneous, perfectly flexible line of unstretched length L, axial stiffness EA (Hooke:
ds_stretched = (1 + T/EA) ds, s the unstretched arc length from the anchor) and submerged weight
w per unit unstretched length hangs in the vertical plane through its anchor A and fairlead F,
without current or dynamics (Irvine 1981, "Cable Structures", ch. 2; Jonkman 2007,
NREL/TP-500-41958, ch. 4, the quasi-static model of FAST, MAP++ and MoorPy). The anchor is a pin
ON the flat seabed z = seabed_z_m; the seabed supports the grounded part of the line and, with
a friction coefficient C_B > 0, resists its sliding (Coulomb-like, fully mobilised towards the
anchor, as in Jonkman 2007).

Let X >= 0 be the horizontal and Z > 0 the vertical span from the anchor to the fairlead,
e_h the horizontal unit vector from the anchor towards the fairlead, H the horizontal tension
in the suspended part and V the vertical force the line carries at the fairlead. Then:

* fully suspended (V >= w L, no contact; the anchor is lifted by V_A = V - w L >= 0):

      X = H/w [asinh(V/H) - asinh(V_A/H)] + H L / EA
      Z = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + (V_A/H)^2)] + (V L - w L^2 / 2) / EA

* touchdown on the seabed (V < w L: L_B = L - V/w lies on the seabed, the suspended part leaves
  it tangentially at the touchdown point):

      X = L_B + H/w asinh(V/H) + H L / EA
          + C_B w / (2 EA) [ -L_B^2 + (L_B - H/(C_B w)) max(L_B - H/(C_B w), 0) ]
      Z = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)

  The grounded tension falls from H at the touchdown by C_B w per unit length towards the
  anchor, T(s) = max(H - C_B w (L_B - s), 0), so the anchor carries H_A = max(H - C_B w L_B, 0).

Both pairs are C^1 across V = w L. They are solved for (H, V) by Newton's method with the
analytic 2x2 Jacobian (the flexibility matrix d(X, Z)/d(H, V)), from the starting guess of
Peyrot & Goulois (1979, Computers & Structures 10, 805-813),

      lambda0 = sqrt(3 ((L^2 - Z^2)/X^2 - 1))  (0.2 if sqrt(X^2 + Z^2) >= L),
      H0 = w X / (2 lambda0),  V0 = w/2 (Z / tanh(lambda0) + L),

damped (H and V are kept positive, each step is backtracked until the span residual decreases)
and bounded (at most 100 steps). Should it ever fail, a nested bracketed solve takes over (for a
given H, Z is monotonic in V; along Z = const, X is monotonic in H), then Newton polishes. The
span residual is driven below 1e-10 of the anchor-fairlead distance.

Degenerate geometries are closed forms:

* slack: H = 0 when the line is longer than it needs to be to hang vertically from the fairlead
  and lie straight along the seabed, X <= L - L_s with L_s + w L_s^2 / (2 EA) = Z. The
  suspended length L_s hangs vertically (V = w L_s); the remaining L - L_s lies on the seabed
  with zero tension and with more length than the horizontal span (it would snake or pile).
* vertical: anchor below the fairlead and Z large enough for no contact,
  Z >= L + w L^2 / (2 EA): V = w L / 2 + EA (Z - L) / L (X = 0, or X < 1e-9 L with the anchor
  lifted by more than 1e-3 w L, where the solution is linearised in X).

Scope: a line whose anchor-fairlead distance exceeds (1 + 0.10) L, i.e. a mean strain above 10 %
(far beyond the elastic range of steel), is rejected with an InputError.

Signs (docs/conventions.md): the fairlead force is the force OF the line ON the fairlead,
-H e_h - V e_z; the anchor force is the force of the line on the anchor, H_A e_h + V_A e_z;
tensions are positive. The stiffness matrix d(fairlead force)/d(fairlead position) is therefore
negative semi-definite for the conservative (frictionless) line.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
# scipy.optimize costs about 0.5 s of an FMU's load; it is kept because without it a process that
# hosts two or more MooringLine.fmu instances aborted at exit now and then ("corrupted
# double-linked list", bisected to its removal; the cause is not found: docs/fmu-reuse.md)
from scipy.optimize import brentq

from moorcosim.fmus.common.kernel_cache import njit
from moorcosim.fmus.common.validation import InputError, check_finite, check_integer, check_positive, check_range

__all__ = ["CatenarySolution", "solve_catenary", "anchor_radius_for_pretension", "MAX_MEAN_STRAIN"]

#: Largest mean strain (anchor-fairlead distance / unstretched length - 1) the model accepts.
MAX_MEAN_STRAIN = 0.10
#: The anchor must lie on the seabed to within this distance, m.
ANCHOR_ON_SEABED_TOL_M = 1e-6

_SPAN_RTOL = 1e-10              # closure residual, relative to the anchor-fairlead distance
_VERTICAL_XTOL = 1e-9           # X below this fraction of L: vertical line, linearised in X ...
_VERTICAL_MIN_LIFT = 1e-3       # ... if the anchor is lifted by at least this fraction of w L
_MAX_NEWTON_STEPS = 100
_MAX_BACKTRACKS = 60
_MAX_BRACKET_DOUBLINGS = 400
_E_Z = np.array([0.0, 0.0, 1.0])

REGIME_SUSPENDED = "suspended"      # no seabed contact (includes taut, stretched and vertical lines)
REGIME_GROUNDED = "grounded"        # part of the line on the seabed, H > 0
REGIME_SLACK = "slack"              # H = 0: vertical hanging part, excess length on the seabed


# ----------------------------------------------------------------------------------------------
# closure equations
# ----------------------------------------------------------------------------------------------
@njit(cache=True)
def _asinh_diff(b, d):
    """asinh(b + d) - asinh(b) for b >= 0, d >= 0, without cancellation (scalars).

    With a = b + d: asinh(a) - asinh(b) = asinh(d (a + b) / (a sqrt(1 + b^2) + b sqrt(1 + a^2))).
    The difference d = w s / H is passed exactly rather than formed from two large numbers.
    """
    a = b + d
    den = a * math.hypot(1.0, b) + b * math.hypot(1.0, a)
    return math.asinh(d * (a + b) / den) if den > 0.0 else 0.0


@njit(cache=True)
def _hypot_diff(b, d):
    """sqrt(1 + (b + d)^2) - sqrt(1 + b^2) = d (2 b + d) / (sqrt(1 + (b+d)^2) + sqrt(1 + b^2)), no cancellation."""
    a = b + d
    return d * (a + b) / (math.hypot(1.0, a) + math.hypot(1.0, b))


@njit(cache=True)
def _closure(h, v, length, ea, w, cb):
    """Spans (X, Z) [m] and flexibility J = d(X, Z)/d(H, V) [m/N] for H > 0, V > 0 [N], returned
    flat as (X, Z, J_XH, J_XV, J_ZH, J_ZV) (compiled).

    Equations in the module docstring (Jonkman 2007, ch. 4). J is symmetric without friction
    (J_XV = J_ZH: the line is conservative); friction adds C_B L_B / EA (or H/(w EA)) to J_XV.
    """
    wl = w * length
    a = v / h
    qa = math.hypot(1.0, a)
    if v >= wl:  # fully suspended, anchor lifted by V_A = V - wL >= 0
        b = (v - wl) / h
        qb = math.hypot(1.0, b)
        das = _asinh_diff(b, wl / h)
        x = h / w * das + h * length / ea
        z = h / w * _hypot_diff(b, wl / h) + (v * length - 0.5 * w * length**2) / ea
        j_xv = (1.0 / qa - 1.0 / qb) / w
        j_xh = (das - (a / qa - b / qb)) / w + length / ea
        j_zv = (a / qa - b / qb) / w + length / ea
        j_zh = j_xv
    else:  # touchdown: L_B = L - V/w on the seabed
        lb = length - v / w
        x = lb + h / w * math.asinh(a) + h * length / ea
        z = h / w * a * a / (qa + 1.0) + v * v / (2.0 * ea * w)
        j_xh = (math.asinh(a) - a / qa) / w + length / ea
        j_xv = -a * a / (w * qa * (1.0 + qa))
        j_zh = j_xv
        j_zv = a / (qa * w) + v / (ea * w)
        if cb > 0.0:
            if h >= cb * w * lb:  # tension stays positive down to the anchor
                x -= cb * w * lb * lb / (2.0 * ea)
                j_xv += cb * lb / ea
            else:  # tension vanishes at L_B - H/(C_B w) from the anchor
                x += -h * lb / ea + h * h / (2.0 * cb * w * ea)
                j_xh += -lb / ea + h / (cb * w * ea)
                j_xv += h / (w * ea)
    return x, z, j_xh, j_xv, j_zh, j_zv


def _hanging_length(z, ea, w):
    """Unstretched length L_s that hangs vertically over the height Z: L_s + w L_s^2/(2 EA) = Z."""
    return 2.0 * z / (1.0 + math.sqrt(1.0 + 2.0 * w * z / ea))


def _initial_guess(x, z, length, w):
    """Peyrot & Goulois (1979) start for (H, V), as used by Jonkman (2007)."""
    if x <= 0.0:
        lam = 1.0e6
    elif math.hypot(x, z) >= length:
        lam = 0.2
    else:
        lam = math.sqrt(3.0 * ((length**2 - z**2) / x**2 - 1.0))
    lam = max(lam, 1e-6)
    h = max(abs(w * x / (2.0 * lam)), 1e-12 * w * length)
    v = 0.5 * w * (z / math.tanh(lam) + length)
    return h, max(v, 1e-12 * w * length)


@njit(cache=True)
def _solve_2x2(j_xh, j_xv, j_zh, j_zv, r_x, r_z):
    """(dH, dV) with J (dH, dV) = -(r_x, r_z), by Cramer's rule; NaNs when J is singular."""
    det = j_xh * j_zv - j_xv * j_zh
    if det == 0.0 or not math.isfinite(det):
        return math.nan, math.nan
    return (-r_x * j_zv + j_xv * r_z) / det, (j_zh * r_x - j_xh * r_z) / det


@njit(cache=True)
def _newton(x_t, z_t, length, ea, w, cb, h, v, tol):
    """Damped, bounded Newton on the closure equations from (h, v) (compiled); returns
    (converged, H, V), then one polishing step kept only if it lowers the residual."""
    x, z, j_xh, j_xv, j_zh, j_zv = _closure(h, v, length, ea, w, cb)
    r_x, r_z = x - x_t, z - z_t
    norm = max(abs(r_x), abs(r_z))
    for _ in range(_MAX_NEWTON_STEPS):
        if norm <= tol:
            break
        dh, dv = _solve_2x2(j_xh, j_xv, j_zh, j_zv, r_x, r_z)
        if not (math.isfinite(dh) and math.isfinite(dv)):
            return False, h, v
        t = 1.0
        if h + dh < 0.1 * h:  # keep H > 0 and V > 0: at most a tenfold reduction per step
            t = min(t, 0.9 * h / -dh)
        if v + dv < 0.1 * v:
            t = min(t, 0.9 * v / -dv)
        accepted = False
        for _ in range(_MAX_BACKTRACKS):
            hn, vn = h + t * dh, v + t * dv
            xn, zn, jn_xh, jn_xv, jn_zh, jn_zv = _closure(hn, vn, length, ea, w, cb)
            rn_x, rn_z = xn - x_t, zn - z_t
            nn = max(abs(rn_x), abs(rn_z))
            if math.isfinite(nn) and (nn < (1.0 - 1e-4 * t) * norm or nn <= tol):
                accepted = True
                break
            t *= 0.5
        if not accepted:
            return False, h, v
        h, v, norm = hn, vn, nn
        r_x, r_z, j_xh, j_xv, j_zh, j_zv = rn_x, rn_z, jn_xh, jn_xv, jn_zh, jn_zv
    if norm > tol:
        return False, h, v
    # polish: one more full step from the converged (h, v)
    dh, dv = _solve_2x2(j_xh, j_xv, j_zh, j_zv, r_x, r_z)
    hn, vn = h + dh, v + dv
    if math.isfinite(dh) and math.isfinite(dv) and hn > 0.0 and vn > 0.0:
        xn, zn, _, _, _, _ = _closure(hn, vn, length, ea, w, cb)
        if max(abs(xn - x_t), abs(zn - z_t)) < norm:
            return True, hn, vn
    return True, h, v


def _bracketed(x_t, z_t, length, ea, w, cb, tol):
    """Nested bracketed solve (robust fallback): V(H) from Z = Z_t, then X(H, V(H)) = X_t in H."""
    wl = w * length

    def v_of_h(h):
        # Z(H, V) rises monotonically from 0 at V = 0+: bracket by doubling, then Brent
        v_hi = wl
        for _ in range(_MAX_BRACKET_DOUBLINGS):
            if _closure(h, v_hi, length, ea, w, cb)[1] > z_t:
                break
            v_hi *= 2.0
        else:
            raise RuntimeError("no bracket for V")
        v_lo = 1e-300
        return brentq(lambda v: _closure(h, v, length, ea, w, cb)[1] - z_t, v_lo, v_hi,
                      xtol=1e-300, rtol=1e-15, maxiter=400)

    def g(h):
        return _closure(h, v_of_h(h), length, ea, w, cb)[0] - x_t

    h_lo = 1e-12 * wl
    if g(h_lo) >= 0.0:
        return h_lo, v_of_h(h_lo)
    h_hi = wl
    for _ in range(_MAX_BRACKET_DOUBLINGS):
        if g(h_hi) > 0.0:
            break
        h_lo, h_hi = h_hi, 2.0 * h_hi
    else:
        raise RuntimeError("no bracket for H")
    h = brentq(g, h_lo, h_hi, xtol=1e-300, rtol=1e-15, maxiter=400)
    return h, v_of_h(h)


# ----------------------------------------------------------------------------------------------
# solution
# ----------------------------------------------------------------------------------------------
@njit(cache=True)
def _state_kernel(s, h, v, lb, x_b, length, ea, w, cb, slack, anchor, e_h):
    """Positions (n, 3), tangents (n, 3) and tension (n,) at the unstretched arc lengths s (n,)
    (equations: CatenarySolution.state_at; compiled); e_h horizontal, e_z = (0, 0, 1)."""
    n = s.shape[0]
    xh, zz, th, tz, tension = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    v0 = max(v - w * length, 0.0)
    for i in range(n):
        si = s[i]
        if lb > 0.0 and si <= lb:  # grounded
            if slack:
                xh[i] = si * x_b / lb
                th[i] = x_b / lb
                continue
            if cb > 0.0 and h < cb * w * lb:
                # tension vanishes at s0 = L_B - H/(C_B w) > 0: T = C_B w (s - s0) beyond it
                ds = max(si - (lb - h / (cb * w)), 0.0)
                tg = cb * w * ds
                stretch = cb * w * ds * ds / (2.0 * ea)
            elif cb > 0.0:  # tension positive down to the anchor: T = H - C_B w (L_B - s)
                tg = max(h - cb * w * (lb - si), 0.0)
                stretch = (h * si - cb * w * (lb * si - 0.5 * si * si)) / ea
            else:
                tg = h
                stretch = h * si / ea
            xh[i] = si + stretch
            th[i] = 1.0 + tg / ea
            tension[i] = tg
            continue
        sigma = si - lb
        vs = v0 + w * sigma
        t_up = math.hypot(h, vs)
        if h > 0.0:
            b, d = v0 / h, w * sigma / h
            xh[i] = x_b + h / w * _asinh_diff(b, d) + h * sigma / ea
            zz[i] = h / w * _hypot_diff(b, d) + (v0 * sigma + 0.5 * w * sigma * sigma) / ea
            th[i] = h * (1.0 / t_up + 1.0 / ea)
            tz[i] = vs * (1.0 / t_up + 1.0 / ea)
        else:  # vertical hanging part
            xh[i] = x_b
            zz[i] = sigma + (v0 * sigma + 0.5 * w * sigma * sigma) / ea
            tz[i] = 1.0 + vs / ea
        tension[i] = t_up
    positions, tangents = np.empty((n, 3)), np.empty((n, 3))
    for i in range(n):
        for k in range(2):
            positions[i, k] = anchor[k] + xh[i] * e_h[k]
            tangents[i, k] = th[i] * e_h[k]
        positions[i, 2] = anchor[2] + zz[i]
        tangents[i, 2] = tz[i]
    return positions, tangents, tension


def _frozen(a) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True)
class CatenarySolution:
    """Static equilibrium of one line (earth frame, SI units); build it with :func:`solve_catenary`.

    Attributes
    ----------
    fairlead_force_N : ndarray (3,)
        Force of the line on the fairlead, N: -H e_h - V e_z.
    anchor_force_N : ndarray (3,)
        Force of the line on the anchor, N: H_A e_h + V_A e_z, with H_A = max(H - C_B w L_B, 0)
        and V_A = max(V - w L, 0).
    seabed_force_N : ndarray (3,)
        Force of the seabed on the line, N: support w L_B e_z and friction -(H - H_A) e_h.
        Equilibrium of the line: -fairlead_force - anchor_force + seabed_force - w L e_z = 0.
    horizontal_tension_N : float
        H, the horizontal tension of the suspended part (= horizontal fairlead force), N.
    vertical_force_N : float
        V, the vertical force the line carries at the fairlead (downward pull on it), N.
    fairlead_tension_N, anchor_tension_N : float
        Magnitudes of the fairlead and anchor forces, N.
    touchdown_m : ndarray (3,) or None
        Where the line leaves the seabed (None when the line does not touch it), m.
    length_on_seabed_m : float
        Unstretched length L_B lying on the seabed, m.
    stiffness_N_m : ndarray (3, 3)
        d(fairlead_force_N)_i / d(fairlead_m)_j, N/m, analytic: -P J^-1 P^T - (H/X) e_t e_t^T with
        P = [e_h, e_z] (3x2), J the flexibility d(X, Z)/d(H, V) and e_t = e_z x e_h; negative
        semi-definite (and symmetric) without friction. Limits: slack (H = 0) only
        -w / (1 + w L_s / EA) e_z e_z^T; vertical line -(I - e_z e_z^T) / J_XH(H -> 0) - (EA/L) e_z e_z^T.
    regime : str
        "suspended" (no contact), "grounded" (touchdown, H > 0) or "slack" (H = 0).
    horizontal_span_m, vertical_span_m : float
        X and Z, m.
    """

    fairlead_force_N: np.ndarray
    anchor_force_N: np.ndarray
    seabed_force_N: np.ndarray
    horizontal_tension_N: float
    vertical_force_N: float
    fairlead_tension_N: float
    anchor_tension_N: float
    touchdown_m: np.ndarray | None
    length_on_seabed_m: float
    stiffness_N_m: np.ndarray
    regime: str
    horizontal_span_m: float
    vertical_span_m: float
    # internal data for state_at
    _anchor_m: np.ndarray = field(repr=False)
    _e_h: np.ndarray = field(repr=False)
    _length_m: float = field(repr=False)
    _ea_N: float = field(repr=False)
    _wet_weight_N_m: float = field(repr=False)
    _friction: float = field(repr=False)
    _touchdown_x_m: float = field(repr=False)

    def state_at(self, s_m):
        """Position, tangent and tension at unstretched arc lengths s from the anchor.

        Parameters
        ----------
        s_m : array_like (n,) (or a scalar, n = 1)
            Unstretched arc length, m, in [0, L]: 0 at the anchor, L at the fairlead.

        Returns
        -------
        positions_m : ndarray (n, 3)
            Earth-frame positions, m.
        tangents : ndarray (n, 3)
            dr/ds including the stretch: |dr/ds| = 1 + T/EA, along the line towards the fairlead
            (on the seabed, along e_h, with the grounded tension). In the "slack" regime the
            grounded part, longer than the span it covers, is represented by its mean position,
            uniformly compressed along e_h (tangent (X / L_B) e_h, zero tension).
        tension_N : ndarray (n,)
            Effective tension, N.

        Suspended part (sigma = s - L_B, V(s) = V_0 + w sigma, V_0 = V_A or 0 at the touchdown;
        Irvine 1981, eqs. of the elastic catenary in Lagrangian coordinates):
            x = x_B + H/w [asinh(V(s)/H) - asinh(V_0/H)] + H sigma / EA
            z = H/w [sqrt(1 + (V(s)/H)^2) - sqrt(1 + (V_0/H)^2)] + (V_0 sigma + w sigma^2/2) / EA
            T = sqrt(H^2 + V(s)^2),   dr/ds = (H e_h + V(s) e_z) (1/T + 1/EA)
        Grounded part (0 <= s <= L_B): T = max(H - C_B w (L_B - s), 0), x = s + int_0^s T/EA ds.
        """
        length, ea, w, cb = self._length_m, self._ea_N, self._wet_weight_N_m, self._friction
        s = s_m
        if not (isinstance(s, np.ndarray) and s.dtype == np.float64 and s.ndim == 1):
            s = np.atleast_1d(np.asarray(s_m, dtype=float))
        if s.ndim != 1:
            raise InputError("s_m", f"array of shape {s.shape}", "must be a scalar or a 1-D array")
        if s.size and not (s.min() >= 0.0 and s.max() <= length):  # also catches NaN
            check_range("s_m", s, 0.0, length, unit="m")
        return _state_kernel(s, self.horizontal_tension_N, self.vertical_force_N, self.length_on_seabed_m,
                             self._touchdown_x_m, length, ea, w, cb, self.regime == REGIME_SLACK, self._anchor_m,
                             self._e_h)

    def profile(self, n_points: int = 101):
        """:meth:`state_at` at ``n_points`` (>= 2) equally spaced unstretched arc lengths in [0, L]."""
        n = check_integer("n_points", n_points, 2, 10_000_000)
        return self.state_at(np.linspace(0.0, self._length_m, n))


def _as_point(name: str, value) -> np.ndarray:
    p = np.asarray(value, dtype=float)
    if p.shape != (3,):
        raise InputError(name, f"array of shape {p.shape}", "must be a 3-vector (x, y, z) in m")
    if not (math.isfinite(p[0]) and math.isfinite(p[1]) and math.isfinite(p[2])):
        check_finite(name, p, unit="m")
    return p


def solve_catenary(anchor_m, fairlead_m, length_m, ea_N, wet_weight_N_m, seabed_z_m,
                   friction_coefficient=0.0, guess=None) -> CatenarySolution:
    """Static elastic catenary between a pinned anchor on a flat seabed and a fairlead above it.

    Equations, solver and regimes: see the module docstring (Jonkman 2007, NREL/TP-500-41958;
    Irvine 1981; Peyrot & Goulois 1979 for the starting guess).

    Parameters
    ----------
    anchor_m : array_like (3,)
        Anchor position, earth frame, m; must lie on the seabed (|z - seabed_z_m| <= 1e-6 m).
    fairlead_m : array_like (3,)
        Fairlead position, earth frame, m; z > seabed_z_m. It may lie vertically above the anchor.
    length_m : float
        Unstretched line length L, m, > 0.
    ea_N : float
        Axial stiffness EA, N, > 0.
    wet_weight_N_m : float
        Submerged weight per unit unstretched length w, N/m, > 0 (see LineType.wet_weight_N_m).
    seabed_z_m : float
        Height of the flat seabed, m (the reference case: -1018).
    friction_coefficient : float
        Seabed friction coefficient C_B >= 0 (0: frictionless seabed).
    guess : CatenarySolution or None
        A solution of the same line for a nearby fairlead (the previous time step): Newton starts
        from its (H, V) instead of the Peyrot-Goulois guess when both are > 0. Only the start
        changes, so the result is the same to the closure tolerance.

    Returns
    -------
    CatenarySolution

    Raises
    ------
    InputError
        For a non-positive length, EA or weight, a negative friction coefficient, an anchor off
        the seabed, a fairlead not above the seabed, or an anchor-fairlead distance beyond
        (1 + MAX_MEAN_STRAIN) L.
    """
    line = CatenaryLine(anchor_m, length_m, ea_N, wet_weight_N_m, seabed_z_m, friction_coefficient)
    return line.solve(fairlead_m, guess)


class CatenaryLine:
    """The constants of :func:`solve_catenary` (anchor, L, EA, w, seabed, C_B), validated once, for
    solving the same line for many fairlead positions (the quasi-static line, every time step):
    ``solve(fairlead_m, guess)`` then checks only the fairlead. Arguments as :func:`solve_catenary`'s."""

    def __init__(self, anchor_m, length_m, ea_N, wet_weight_N_m, seabed_z_m, friction_coefficient=0.0):
        check_positive("length_m", length_m, unit="m")
        check_positive("ea_N", ea_N, unit="N")
        check_positive("wet_weight_N_m", wet_weight_N_m, unit="N/m")
        check_finite("seabed_z_m", seabed_z_m, unit="m")
        check_range("friction_coefficient", friction_coefficient, 0.0, None)
        anchor = _frozen(_as_point("anchor_m", anchor_m))
        seabed = float(seabed_z_m)
        if abs(anchor[2] - seabed) > ANCHOR_ON_SEABED_TOL_M:
            raise InputError("anchor_z", float(anchor[2]),
                             f"must equal seabed_z = {seabed:.6g} m to within {ANCHOR_ON_SEABED_TOL_M:g} m "
                             "(the anchor is pinned on the seabed)", "m")
        self.anchor_m, self.seabed_z_m = anchor, seabed
        self.length_m, self.ea_N = float(length_m), float(ea_N)
        self.wet_weight_N_m, self.friction_coefficient = float(wet_weight_N_m), float(friction_coefficient)

    def solve(self, fairlead_m, guess=None) -> CatenarySolution:
        """The :class:`CatenarySolution` for the fairlead at ``fairlead_m`` (3,), m (see :func:`solve_catenary`)."""
        return _solve(self.anchor_m, _as_point("fairlead_m", fairlead_m), self.length_m, self.ea_N,
                      self.wet_weight_N_m, self.seabed_z_m, self.friction_coefficient, guess)

    def equilibrium(self, fairlead_m, guess_hv=None) -> Equilibrium:
        """The :class:`Equilibrium` (the solution's scalars, no arrays built) for the fairlead at
        ``fairlead_m`` (3,), m; ``guess_hv``: (H, V) in N to start Newton from, or None. The same
        numbers as :meth:`solve`, for a caller that needs only the forces every time step."""
        return _equilibrium(self.anchor_m, _as_point("fairlead_m", fairlead_m), self.length_m, self.ea_N,
                            self.wet_weight_N_m, self.seabed_z_m, self.friction_coefficient, guess_hv)

    def solution(self, eq: Equilibrium) -> CatenarySolution:
        """The whole :class:`CatenarySolution` of an :meth:`equilibrium`."""
        return _make(self.anchor_m, eq, self.length_m, self.ea_N, self.wet_weight_N_m, self.friction_coefficient)

    def positions_at(self, eq: Equilibrium, s_m) -> np.ndarray:
        """Positions (n, 3), m, earth frame, at unstretched arc lengths ``s_m`` (n,) from the anchor (m, in
        [0, L]) of an :meth:`equilibrium`: :meth:`CatenarySolution.state_at` of its solution."""
        return self.solution(eq).state_at(s_m)[0]


class Equilibrium(NamedTuple):
    """The scalars of a solved line (what :func:`_equilibrium` finds), in SI units: the horizontal
    direction e_h (ex, ey) from anchor to fairlead, the spans X, Z (m), H and V (N), the length on
    the seabed L_B (m), the anchor's horizontal force H_A (N), the touchdown's distance from the
    anchor along e_h (m), the regime, and the in-plane stiffness entries (k_hh, k_hz, k_zh, k_zz,
    k_tt) of :attr:`CatenarySolution.stiffness_N_m` (N/m)."""

    ex: float
    ey: float
    x_t: float
    z_t: float
    h: float
    v: float
    lb: float
    h_anchor: float
    touchdown_x: float
    regime: str
    stiffness_terms: tuple

    def end_forces(self, length_m: float, wet_weight_N_m: float) -> tuple:
        """(force of the line on the fairlead (3), on the anchor (3)), N, earth frame, as floats:
        -H e_h - V e_z and H_A e_h + V_A e_z with V_A = max(V - w L, 0) (see :class:`CatenarySolution`)."""
        h, v, h_a, ex, ey = self.h, self.v, self.h_anchor, self.ex, self.ey
        v_a = max(v - wet_weight_N_m * length_m, 0.0)
        return (-h * ex, -h * ey, -v), (h_a * ex, h_a * ey, v_a)


def _solve(anchor, fairlead, length, ea, w, seabed, cb, guess) -> CatenarySolution:
    """:func:`solve_catenary` for validated constants and a finite fairlead (3,) array."""
    hv = (guess.horizontal_tension_N, guess.vertical_force_N) if guess is not None else None
    return _make(anchor, _equilibrium(anchor, fairlead, length, ea, w, seabed, cb, hv), length, ea, w, cb)


def _equilibrium(anchor, fairlead, length, ea, w, seabed, cb, guess_hv) -> Equilibrium:
    """The regime and the :class:`Equilibrium` of the line (module docstring); ``guess_hv``: (H, V)
    of a nearby solution to start Newton from, or None."""
    z_t = float(fairlead[2]) - seabed
    if not z_t > 0.0:
        raise InputError("fairlead_z", float(fairlead[2]),
                         f"must be > seabed_z = {seabed:.6g} m (the fairlead must lie above the seabed and the anchor)",
                         "m")
    dx, dy = float(fairlead[0] - anchor[0]), float(fairlead[1] - anchor[1])
    x_t = math.hypot(dx, dy)
    distance = math.hypot(x_t, z_t)
    if distance > (1.0 + MAX_MEAN_STRAIN) * length:
        raise InputError("anchor-to-fairlead distance", distance,
                         f"must be <= (1 + {MAX_MEAN_STRAIN:g}) x length_m = {(1.0 + MAX_MEAN_STRAIN) * length:.6g} m "
                         f"(length_m = {length:.6g} m): a line this short spans it only with a mean strain "
                         f"above {100 * MAX_MEAN_STRAIN:g} %", "m")
    ex, ey = (dx / x_t, dy / x_t) if x_t > 0.0 else (1.0, 0.0)

    wl = w * length
    z_contact = length + wl * length / (2.0 * ea)    # Z at which a vertical line just lifts off
    if z_t < z_contact:
        l_hang = _hanging_length(z_t, ea, w)
        if x_t <= length - l_hang:
            # H = 0: L_s hangs vertically, L - L_s lies slack on the seabed; dV/dZ = w / (1 + w L_s / EA)
            return Equilibrium(ex, ey, x_t, z_t, 0.0, w * l_hang, length - l_hang, 0.0, x_t, REGIME_SLACK,
                               (0.0, 0.0, 0.0, -w / (1.0 + w * l_hang / ea), 0.0))
    if z_t >= z_contact:
        v_anchor = 0.5 * wl + ea * (z_t - length) / length - wl     # of the vertical line
        # linearise in X only where it is accurate to O((H / V_A)^2): anchor well lifted
        if x_t == 0.0 or (x_t <= _VERTICAL_XTOL * length and v_anchor >= _VERTICAL_MIN_LIFT * wl):
            return _vertical(ex, ey, x_t, z_t, length, ea, w)

    tol = _SPAN_RTOL * distance
    ok = False
    if guess_hv is not None and guess_hv[0] > 0.0 and guess_hv[1] > 0.0:
        ok, h, v = _newton(x_t, z_t, length, ea, w, cb, guess_hv[0], guess_hv[1], tol)
    if not ok:
        h0, v0 = _initial_guess(x_t, z_t, length, w)
        ok, h, v = _newton(x_t, z_t, length, ea, w, cb, h0, v0, tol)
    if not ok:
        try:
            h1, v1 = _bracketed(x_t, z_t, length, ea, w, cb, tol)
        except (RuntimeError, ValueError) as exc:  # pragma: no cover - defensive: never seen
            raise InputError("catenary geometry", f"X = {x_t:.6g} m, Z = {z_t:.6g} m, L = {length:.6g} m",
                             f"has no static solution found by the solver ({exc})") from exc
        ok, h, v = _newton(x_t, z_t, length, ea, w, cb, h1, v1, tol)
        if not ok:
            h, v = h1, v1
    _, _, j_xh, j_xv, j_zh, j_zv = _closure(h, v, length, ea, w, cb)
    det = j_xh * j_zv - j_xv * j_zh  # k = -J^-1 = d(-H, -V)/d(X, Z)
    terms = (-j_zv / det, j_xv / det, j_zh / det, -j_xh / det, -h / x_t)
    if v >= wl:
        return Equilibrium(ex, ey, x_t, z_t, h, v, 0.0, h, 0.0, REGIME_SUSPENDED, terms)
    lb = length - v / w
    if cb > 0.0 and h < cb * w * lb:
        grounded_stretch = h * h / (2.0 * cb * w * ea)
    else:
        grounded_stretch = (h * lb - 0.5 * cb * w * lb * lb) / ea
    return Equilibrium(ex, ey, x_t, z_t, h, v, lb, max(h - cb * w * lb, 0.0), lb + grounded_stretch,
                       REGIME_GROUNDED, terms)


def _vertical(ex, ey, x_t, z_t, length, ea, w) -> Equilibrium:
    """Fully suspended line with the anchor (nearly) below the fairlead.

    X = 0: H = 0 and Z = L + (V L - w L^2/2) / EA, so V = w L / 2 + EA (Z - L) / L. For
    0 < X <= 1e-9 L the line is linearised in X: H = X / J_XH(H -> 0), with
    J_XH(0) = ln(V / V_A) / w + L / EA (the limit of the suspended flexibility), an error O(X^2).
    The horizontal stiffness is isotropic, -1/J_XH(0), and the vertical one -EA/L.
    """
    v = 0.5 * w * length + ea * (z_t - length) / length
    v_anchor = v - w * length
    if v_anchor > 0.0:
        k_h = 1.0 / (math.log(v / v_anchor) / w + length / ea)
    else:  # anchor just at lift-off: infinite horizontal flexibility
        k_h = 0.0
    h = k_h * x_t
    return Equilibrium(ex, ey, x_t, z_t, h, v, 0.0, h, 0.0, REGIME_SUSPENDED, (-k_h, 0.0, 0.0, -ea / length, -k_h))


def _make(anchor, eq: Equilibrium, length, ea, w, cb) -> CatenarySolution:
    """The :class:`CatenarySolution` of an :class:`Equilibrium`. Its vectors are rows of one
    read-only block (one allocation instead of six)."""
    ex, ey, h, v, lb, h_anchor, touchdown_x = eq.ex, eq.ey, eq.h, eq.v, eq.lb, eq.h_anchor, eq.touchdown_x
    fairlead_force, anchor_force = eq.end_forces(length, w)
    v_anchor = anchor_force[2]
    friction = h - h_anchor
    block = np.array((fairlead_force, anchor_force,
                      (-friction * ex, -friction * ey, w * lb),     # seabed force
                      (anchor[0] + touchdown_x * ex, anchor[1] + touchdown_x * ey, anchor[2]),  # touchdown
                      (ex, ey, 0.0)))                               # e_h
    block.setflags(write=False)
    stiffness = _in_plane(block[4], *eq.stiffness_terms)
    stiffness.setflags(write=False)
    return CatenarySolution(
        fairlead_force_N=block[0],
        anchor_force_N=block[1],
        seabed_force_N=block[2],
        horizontal_tension_N=float(h),
        vertical_force_N=float(v),
        fairlead_tension_N=float(math.hypot(h, v)),
        anchor_tension_N=float(math.hypot(h_anchor, v_anchor)),
        touchdown_m=block[3] if lb > 0.0 else None,
        length_on_seabed_m=float(lb),
        stiffness_N_m=stiffness,
        regime=eq.regime,
        horizontal_span_m=float(eq.x_t),
        vertical_span_m=float(eq.z_t),
        _anchor_m=anchor if not anchor.flags.writeable else _frozen(anchor),
        _e_h=block[4],
        _length_m=length,
        _ea_N=ea,
        _wet_weight_N_m=w,
        _friction=cb,
        _touchdown_x_m=float(touchdown_x),
    )


def _in_plane(e_h, k_hh, k_hz, k_zh, k_zz, k_tt):
    """3x3 earth-frame matrix from in-plane (e_h, e_z) entries and the transverse entry k_tt:
    k_hh e_h e_h^T + k_hz e_h e_z^T + k_zh e_z e_h^T + k_zz e_z e_z^T + k_tt e_t e_t^T, with
    e_t = e_z x e_h = (-e_hy, e_hx, 0) (e_h horizontal)."""
    cx, cy = float(e_h[0]), float(e_h[1])
    return np.array([[k_hh * cx * cx + k_tt * cy * cy, (k_hh - k_tt) * cx * cy, k_hz * cx],
                     [(k_hh - k_tt) * cx * cy, k_hh * cy * cy + k_tt * cx * cx, k_hz * cy],
                     [k_zh * cx, k_zh * cy, k_zz]])


# ----------------------------------------------------------------------------------------------
# anchor placement
# ----------------------------------------------------------------------------------------------
def anchor_radius_for_pretension(pretension_N, fairlead_radius_m, fairlead_z_m, seabed_z_m, length_m,
                                 ea_N, wet_weight_N_m, friction_coefficient=0.0) -> float:
    """Anchor radius (horizontal distance from the centreline), m, giving a fairlead tension.

    The anchor lies on the same azimuth as the fairlead, outboard of it: horizontal span
    X = radius - fairlead_radius_m. The fairlead tension sqrt(H^2 + V^2) of :func:`solve_catenary`
    rises monotonically with X from the slack limit (X_0 = max(L - L_s, 0), tension w L_s, or
    the vertical line's tension) to the strain limit (distance (1 + MAX_MEAN_STRAIN) L); the
    root is found by Brent's method on that bracket.

    Parameters
    ----------
    pretension_N : float
        Target fairlead tension, N, > 0.
    fairlead_radius_m : float
        Horizontal distance of the fairlead from the centreline, m, >= 0.
    fairlead_z_m, seabed_z_m : float
        Heights of the fairlead and the seabed, m (fairlead above the seabed).
    length_m, ea_N, wet_weight_N_m, friction_coefficient
        As in :func:`solve_catenary`.

    Raises
    ------
    InputError
        For bad line data or a pretension outside the reachable range (named with that range).
    """
    check_positive("pretension_N", pretension_N, unit="N")
    check_range("fairlead_radius_m", fairlead_radius_m, 0.0, None, unit="m")
    check_finite("fairlead_z_m", fairlead_z_m, unit="m")
    check_finite("seabed_z_m", seabed_z_m, unit="m")
    check_positive("length_m", length_m, unit="m")
    check_positive("ea_N", ea_N, unit="N")
    check_positive("wet_weight_N_m", wet_weight_N_m, unit="N/m")
    check_range("friction_coefficient", friction_coefficient, 0.0, None)
    target = float(pretension_N)
    length, ea, w = float(length_m), float(ea_N), float(wet_weight_N_m)
    z_t = float(fairlead_z_m) - float(seabed_z_m)
    if not z_t > 0.0:
        raise InputError("fairlead_z_m", float(fairlead_z_m), f"must be > seabed_z_m = {float(seabed_z_m):.6g} m", "m")
    reach = (1.0 + MAX_MEAN_STRAIN) * length
    if z_t >= reach:
        raise InputError("fairlead_z_m", float(fairlead_z_m),
                         f"must be less than (1 + {MAX_MEAN_STRAIN:g}) x length_m = {reach:.6g} m above the seabed", "m")

    def tension(x):
        sol = solve_catenary([0.0, 0.0, seabed_z_m], [x, 0.0, fairlead_z_m], length, ea, w, seabed_z_m,
                             friction_coefficient)
        return sol.fairlead_tension_N

    z_contact = length + w * length**2 / (2.0 * ea)
    x_lo = max(length - _hanging_length(z_t, ea, w), 0.0) if z_t < z_contact else 0.0
    x_hi = math.sqrt(reach**2 - z_t**2) * (1.0 - 1e-12)
    t_lo, t_hi = tension(x_lo), tension(x_hi)
    if not t_lo <= target <= t_hi:
        raise InputError("pretension_N", target,
                         f"must be in [{t_lo:.6g}, {t_hi:.6g}] N for this line: from slack (horizontal span "
                         f"{x_lo:.6g} m) to a mean strain of {100 * MAX_MEAN_STRAIN:g} % (span {x_hi:.6g} m)", "N")
    if target == t_lo:
        x = x_lo
    else:
        x = brentq(lambda xx: tension(xx) - target, x_lo, x_hi, xtol=1e-13 * length, rtol=1e-15, maxiter=300)
    return float(fairlead_radius_m) + x
