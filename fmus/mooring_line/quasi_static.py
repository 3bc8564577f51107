"""The quasi-static line: a nonlinear spring whose force is the elastic catenary's.

The quasi-static analysis of the reference case (spec, "The three analyses", 1) treats each
line as the static solution for the instantaneous fairlead position: no line inertia, no
hydrodynamic load on the line. :class:`QuasiStaticLine` wraps the single-segment elastic
catenary (:mod:`.catenary`, compiled) with a fixed anchor, seabed and line;
:class:`MultiSegmentQuasiStaticLine` the multi-segment one (:mod:`.multi_catenary`: segments of
different line types, clumps and buoys at the joints). :func:`quasi_static_line` picks the one a
:class:`.composition.LineComposition` needs.

Both answer the same questions every time step, the interface of the quasi-static
MooringLine.fmu: ``solve_forces(fairlead_m) -> (LineForces, state)`` (the end forces and the
minimum tension, and an immutable record of the solution), ``stiffness_N_m(state)`` (the 3x3
fairlead stiffness dF/dx of that solution, the FMU's ``fairlead_k*`` interface Jacobian) and
``node_positions(state, s_m)`` (positions at unstretched arc lengths, computed only when asked for).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite, check_range

from .catenary import CatenaryLine, CatenarySolution, Equilibrium, _in_plane
from .composition import LineComposition
from .line_type import LineType
from .multi_catenary import MultiCatenaryLine, MultiCatenarySolution
from .segments import SegmentValues


class LineForces(NamedTuple):
    """What a quasi-static line gives at a fairlead position (N, earth frame; a tuple of 9 floats in
    MooringLine.fmu's output order): the force of the line on the fairlead and its magnitude, the
    force on the anchor and its magnitude, the least tension along the line (0 when slack)."""

    fairlead_fx_N: float
    fairlead_fy_N: float
    fairlead_fz_N: float
    fairlead_tension_N: float
    anchor_fx_N: float
    anchor_fy_N: float
    anchor_fz_N: float
    anchor_tension_N: float
    min_tension_N: float


class QuasiStaticLine:
    """One line as a catenary spring between a pinned anchor and a moving fairlead.

    ``anchor_m`` (3,) earth frame, m, on the seabed; ``seabed_z_m`` the seabed plane (m);
    ``friction_coefficient`` the seabed friction of the catenary (>= 0).
    """

    def __init__(self, line_type: LineType, anchor_m, rho_kg_m3: float, g_m_s2: float, seabed_z_m: float,
                 friction_coefficient: float = 0.0):
        self.line_type = line_type
        self.anchor_m = np.asarray(check_finite("anchor", np.asarray(anchor_m, dtype=float), "m"), dtype=float)
        if self.anchor_m.shape != (3,):
            raise InputError("anchor", self.anchor_m.shape, "must be a 3-vector (x, y, z) in m")
        check_range("seabed_z", seabed_z_m, None, 0.0, high_inclusive=False, unit="m")
        self.seabed_z_m = float(seabed_z_m)
        self.friction_coefficient = float(check_range("friction_coefficient", friction_coefficient, 0.0, None))
        self.wet_weight_N_m = line_type.wet_weight_N_m(rho_kg_m3, g_m_s2)
        self.last: CatenarySolution | None = None  # the last solve()'s
        self._last: Equilibrium | None = None       # the last solution, solve()'s or equilibrium()'s
        # fail now, not at the first step, if anchor and seabed are inconsistent
        if abs(self.anchor_m[2] - self.seabed_z_m) > 1e-6:
            raise InputError("anchor_z", self.anchor_m[2], f"must equal the seabed z = {self.seabed_z_m:.6g} m "
                             "(the anchor is pinned on the seabed)", "m")
        self._catenary = CatenaryLine(self.anchor_m, line_type.length_m, line_type.ea_N, self.wet_weight_N_m,
                                      self.seabed_z_m, self.friction_coefficient)

    def equilibrium(self, fairlead_m) -> Equilibrium:
        """The catenary's :class:`.catenary.Equilibrium` (forces, spans, regime: scalars) for the fairlead
        at ``fairlead_m`` (3,), m, earth frame (Newton warm-started from the previous solution)."""
        self._last = self._catenary.equilibrium(fairlead_m, None if self._last is None else (self._last.h, self._last.v))
        return self._last

    def solve(self, fairlead_m) -> CatenarySolution:
        """The catenary for the fairlead at ``fairlead_m`` (3,), m, earth frame (Newton warm-started
        from the previous solution)."""
        self.last = self._catenary.solution(self.equilibrium(fairlead_m))
        return self.last

    def node_positions(self, eq: Equilibrium, s_m: np.ndarray) -> np.ndarray:
        """Positions (n, 3), m, at unstretched arc lengths ``s_m`` (n,) from the anchor (m) of ``eq``."""
        return self._catenary.positions_at(eq, s_m)

    def get_state(self) -> Equilibrium | None:
        """The last solution (:meth:`equilibrium`'s): the next solve's warm start (FMU state)."""
        return self._last

    def set_state(self, state: Equilibrium | None) -> None:
        """Resume from :meth:`get_state`'s value."""
        self._last = state

    def solve_forces(self, fairlead_m) -> tuple[LineForces, Equilibrium]:
        """(:class:`LineForces`, the :class:`.catenary.Equilibrium`) for the fairlead at ``fairlead_m``
        (3,), m. A single catenary's tension is least at the anchor: it grows with V(s) along the
        suspended part and falls towards the anchor (friction) along the grounded part."""
        eq = self.equilibrium(fairlead_m)
        (fx, fy, fz), (ax, ay, az) = eq.end_forces(self.line_type.length_m, self.wet_weight_N_m)
        anchor_tension = math.hypot(eq.h_anchor, az)
        return LineForces(fx, fy, fz, math.hypot(eq.h, eq.v), ax, ay, az, anchor_tension, anchor_tension), eq

    def stiffness_N_m(self, eq: Equilibrium) -> np.ndarray:
        """The fairlead stiffness of ``eq`` (what :meth:`solve_forces` returns second), (3, 3), N/m,
        earth frame: ``K[i, j] = d(fairlead force)_i / d(fairlead position)_j``, the derivative of the
        force OF the line ON the fairlead (:class:`LineForces`' fairlead_f*) with respect to the
        fairlead's position, the anchor fixed (a new array, row-major as MooringLine.fmu's
        ``fairlead_k{r}{c}``).

        Sign: a restoring spring, negative semi-definite and symmetric without seabed friction
        (MoorPy's K is its negative). Equation (:mod:`.catenary`, implicit differentiation of the
        closure): ``K = -P J^-1 P^T - (H / X) e_t e_t^T`` with P = [e_h, e_z] (3x2), J = d(X, Z)/d(H, V)
        the catenary's flexibility, e_h the horizontal unit vector from anchor to fairlead and
        e_t = e_z x e_h (a transverse motion turns the line's plane about the anchor); the slack and
        vertical limits are :attr:`.catenary.CatenarySolution.stiffness_N_m`'s. The in-plane entries come
        with the solution (:attr:`.catenary.Equilibrium.stiffness_terms`): a few microseconds, no solve."""
        return _in_plane((eq.ex, eq.ey, 0.0), *eq.stiffness_terms)

    def segment_extremes(self, eq: Equilibrium) -> tuple[np.ndarray, np.ndarray]:
        """(largest tension (1,) N, least height above the seabed (1,) m) of the one segment
        (:mod:`.segments`): its tension is largest at the fairlead (as :meth:`solve_forces` says why),
        and its anchor lies on the seabed."""
        return np.array([math.hypot(eq.h, eq.v)]), np.array([self.anchor_m[2] - self.seabed_z_m])

    def segment_end_tensions(self, eq: Equilibrium) -> tuple[np.ndarray, np.ndarray]:
        """(tension at the one segment's anchor-side end (1,) N, at its fairlead-side end (1,) N): the
        anchor tension and the fairlead tension of the solution, as :meth:`solve_forces` gives them."""
        _, (_, _, az) = eq.end_forces(self.line_type.length_m, self.wet_weight_N_m)
        return np.array([math.hypot(eq.h_anchor, az)]), np.array([math.hypot(eq.h, eq.v)])

    def segment_values(self, eq: Equilibrium) -> SegmentValues:
        """:meth:`segment_extremes` and :meth:`segment_end_tensions` of ``eq`` as one
        :class:`.segments.SegmentValues`."""
        return SegmentValues(*self.segment_extremes(eq), *self.segment_end_tensions(eq))


class MultiSegmentQuasiStaticLine:
    """A multi-segment line (:class:`.composition.LineComposition`, clumps and buoys at the joints)
    as a catenary spring between a pinned anchor and a moving fairlead (:mod:`.multi_catenary`).

    ``anchor_m`` (3,) earth frame, m, on the seabed ``seabed_z_m`` (m, < 0); water density (kg/m^3),
    gravity (m/s^2); ``friction_coefficient`` the seabed friction (>= 0).
    """

    def __init__(self, composition: LineComposition, anchor_m, rho_kg_m3: float, g_m_s2: float, seabed_z_m: float,
                 friction_coefficient: float = 0.0):
        check_range("seabed_z", seabed_z_m, None, 0.0, high_inclusive=False, unit="m")
        self.composition = composition
        self._line = MultiCatenaryLine(composition, anchor_m, rho_kg_m3, g_m_s2, -float(seabed_z_m),
                                       friction_coefficient)
        self.anchor_m = self._line.anchor_m
        self.seabed_z_m = float(seabed_z_m)
        self.friction_coefficient = self._line.friction
        self._last: MultiCatenarySolution | None = None

    def solve(self, fairlead_m) -> MultiCatenarySolution:
        """The :class:`.multi_catenary.MultiCatenarySolution` for the fairlead at ``fairlead_m`` (3,), m,
        earth frame (Newton warm-started from the previous solution)."""
        self._last = self._line.solve(fairlead_m, self._last)
        return self._last

    def get_state(self) -> MultiCatenarySolution | None:
        """The last solution (:meth:`solve`'s): the next solve's warm start (FMU state)."""
        return self._last

    def set_state(self, state: MultiCatenarySolution | None) -> None:
        """Resume from :meth:`get_state`'s value."""
        self._last = state

    def solve_forces(self, fairlead_m) -> tuple[LineForces, MultiCatenarySolution]:
        """(:class:`LineForces`, the solution) for the fairlead at ``fairlead_m`` (3,), m; the least
        tension is :attr:`.multi_catenary.MultiCatenarySolution.min_tension_N` (with a buoy it need
        not be at the anchor)."""
        sol = self.solve(fairlead_m)
        (fx, fy, fz), (ax, ay, az) = sol.fairlead_force_N.tolist(), sol.anchor_force_N.tolist()
        return LineForces(fx, fy, fz, sol.fairlead_tension_N, ax, ay, az, sol.anchor_tension_N,
                          sol.min_tension_N), sol

    def stiffness_N_m(self, sol: MultiCatenarySolution) -> np.ndarray:
        """The fairlead stiffness of ``sol`` (what :meth:`solve_forces` returns second), (3, 3), N/m,
        earth frame: ``K[i, j] = d(fairlead force)_i / d(fairlead position)_j``, the derivative of the
        force OF the line ON the fairlead with respect to the fairlead's position, the anchor fixed,
        the joints (clumps, buoys) in equilibrium (read-only; row-major as MooringLine.fmu's
        ``fairlead_k{r}{c}``).

        Sign: negative semi-definite and symmetric without seabed friction (MoorPy's K is its
        negative, :attr:`.multi_catenary.MultiCatenarySolution.restoring_stiffness_N_m`). Equation
        (:mod:`.multi_catenary`): ``K = -P J^-1 P^T - (H / X) e_t e_t^T``, P = [e_h, e_z], J = d(X, Z)/d(H, V)
        the whole line's flexibility (a sum over its suspended pieces and grounded part),
        e_t = e_z x e_h: :attr:`.multi_catenary.MultiCatenarySolution.stiffness_N_m`, computed with the
        solution (no solve)."""
        return sol.stiffness_N_m

    def node_positions(self, sol: MultiCatenarySolution, s_m: np.ndarray) -> np.ndarray:
        """Positions (n, 3), m, at unstretched arc lengths ``s_m`` (n,) from the anchor (m) of ``sol``."""
        return sol.state_at(s_m)[0]

    def segment_extremes(self, sol: MultiCatenarySolution) -> tuple[np.ndarray, np.ndarray]:
        """(largest tension (n_segments,) N, least height above the seabed (n_segments,) m) of each
        segment, anchor first, exactly, from the catenary's analytics (no sampled profile).

        Largest tension: the larger of the segment's two end tensions (:meth:`segment_end_tensions`).
        Proof: T(s) = sqrt(H^2 + V(s)^2), V affine in s (dV/ds = w_i, the only distributed load),
        is convex on the suspended piece, and on the grounded piece T rises monotonically towards
        the fairlead (friction lowers it towards the anchor, clipped at 0) to H at the touchdown,
        the suspended piece's least value; point loads act only at the ends; so max T = max(T(0), T(L)).

        Least height: :attr:`.multi_catenary.MultiCatenarySolution.segment_lowest_z_m` minus the
        seabed z: 0 on a grounded part (the anchor's height), else the lower end or the sag's
        lowest point where V(s) = 0 inside the segment."""
        end = sol.segment_end_tensions_N
        return np.maximum(end[:, 0], end[:, 1]), sol.segment_lowest_z_m - self.seabed_z_m

    def segment_end_tensions(self, sol: MultiCatenarySolution) -> tuple[np.ndarray, np.ndarray]:
        """(tension at each segment's anchor-side end (n_segments,) N, at its fairlead-side end
        (n_segments,) N), anchor first: :attr:`.multi_catenary.MultiCatenarySolution.segment_end_tensions_N`,
        the catenary's exact tensions there (the first and the last point of each segment's profile).
        Each side of a joint its own: segment k's fairlead-side end and segment k + 1's anchor-side
        end are :attr:`.multi_catenary.MultiCatenarySolution.joint_tensions_N`'s two columns, equal
        without a clump or buoy and apart by its load with one (the vertical force jumps by the
        joint's net weight, the horizontal tension is the same each side); segment 1's anchor-side
        end is the anchor tension, the last segment's fairlead-side end the fairlead tension."""
        end = sol.segment_end_tensions_N
        return end[:, 0].copy(), end[:, 1].copy()

    def segment_values(self, sol: MultiCatenarySolution) -> SegmentValues:
        """:meth:`segment_extremes` and :meth:`segment_end_tensions` of ``sol`` as one
        :class:`.segments.SegmentValues` (exact, a few microseconds: no profile is evaluated)."""
        end = sol.segment_end_tensions_N
        anchor_end, fairlead_end = end[:, 0].copy(), end[:, 1].copy()
        return SegmentValues(np.maximum(anchor_end, fairlead_end), sol.segment_lowest_z_m - self.seabed_z_m,
                             anchor_end, fairlead_end)


def quasi_static_line(composition: LineComposition, anchor_m, rho_kg_m3: float, g_m_s2: float, seabed_z_m: float,
                      friction_coefficient: float = 0.0):
    """The quasi-static model of ``composition``: a :class:`QuasiStaticLine` (the compiled single
    catenary) for one segment, else a :class:`MultiSegmentQuasiStaticLine`. Arguments as theirs."""
    if len(composition.segments) == 1:
        return QuasiStaticLine(composition.segments[0].line_type, anchor_m, rho_kg_m3, g_m_s2, seabed_z_m,
                               friction_coefficient)
    return MultiSegmentQuasiStaticLine(composition, anchor_m, rho_kg_m3, g_m_s2, seabed_z_m, friction_coefficient)
