"""The quasi-static line: a nonlinear spring whose force is the elastic catenary's.

The quasi-static analysis of the reference case (spec, "The three analyses", 1) treats each
line as the static solution for the instantaneous fairlead position: no line inertia, no
hydrodynamic load on the line. :class:`QuasiStaticLine` wraps :func:`.catenary.solve_catenary`
with a fixed anchor, seabed and line.
"""
from __future__ import annotations

import numpy as np

from moorcosim.fmus.common.validation import InputError, check_finite, check_range

from .catenary import CatenaryLine, CatenarySolution, Equilibrium
from .line_type import LineType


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
