"""The energy the hull-line coupling itself creates or destroys: the power-bond residual at the fairleads.

Each fairlead j is a power bond between the hull and line j. Over the macro step t_k -> t_{k+1}
the fairlead moves by dx = x_{k+1} - x_k (m, earth frame), and the two sides see different forces
(docs/coupling.md, Energy):

* the hull integrates the force model of the scheme along its own path: the held F_k (explicit),
  or F_k + K_k (x - x_k) (interface Jacobian). Its work is exactly
  W_hull = F_k . dx + 1/2 dx . K_k dx for a symmetric K_k, whatever the path (0 for the held force);
* the line's force along the same chord, by the trapezoidal rule of its end values
  W_line = 1/2 (F_k + F_{k+1}) . dx, the estimate of the work the line did on the hull that an
  energy-conserving co-simulation (ECCO, Sadjina et al. 2017) uses.

The residual sum_k (W_hull - W_line), J, is the energy the coupling created (> 0) or destroyed
(< 0) over the record. For a spring line held explicitly it is 1/2 dx . (-K) dx > 0 every step: the
held force's negative damping. Beside it: the net work of the lines on the hull, sum_k W_line
(< 0 when the lines dissipate, e.g. by drag; ~0 for conservative catenaries over a stationary
record), and the energy exchanged, sum_k |W_line| (the scale the residual is judged on).

:data:`CREATES_ENERGY_FRACTION`: a run whose residual is positive and exceeds this fraction of the
energy exchanged is flagged as creating energy (its file's ``coupling_energy`` group,
``creates_energy``). The fraction is a noise floor, not an accuracy target: on the reference case
(600 s, quasi-static lines) the interface-Jacobian scheme measured 2.5e-10 (h = 0.1 s) and 9.9e-10
(0.2 s), the line solver's tolerance and the trapezoid's own error; the explicit scheme 7.9e-5 and
1.6e-4 (docs/coupling.md, Energy).
"""
from __future__ import annotations

import numpy as np

#: residual / energy exchanged above which a run is flagged as creating energy (docs/coupling.md)
CREATES_ENERGY_FRACTION = 1e-6


class PowerBondResidual:
    """Accumulates the fairlead power-bond residual of a run, step by step (module docstring).

    ``n_lines`` fairleads. :meth:`add` takes each sample k = 0, 1, ... of the fairlead positions
    (n, 3) m, the lines' fairlead forces (n, 3) N and, for the interface-Jacobian scheme, the
    stiffnesses dF/dx (n, 3, 3) N/m that the hull used over the step that starts at that sample
    (None: held forces)."""

    def __init__(self, n_lines: int):
        self.n_lines = int(n_lines)
        self.residual_J = 0.0
        self.line_work_J = 0.0
        self.exchanged_J = 0.0
        self.steps = 0
        self._previous = None

    def add(self, fairlead_m, force_N, stiffness_N_m=None) -> None:
        x = np.asarray(fairlead_m, dtype=float).reshape(self.n_lines, 3)
        f = np.asarray(force_N, dtype=float).reshape(self.n_lines, 3)
        k = None if stiffness_N_m is None else np.asarray(stiffness_N_m, dtype=float).reshape(self.n_lines, 3, 3)
        if self._previous is not None:
            x0, f0, k0 = self._previous
            dx = x - x0
            w_line = 0.5 * np.einsum("ja,ja->j", f0 + f, dx)
            w_hull = np.einsum("ja,ja->j", f0, dx)
            if k0 is not None:
                w_hull += 0.5 * np.einsum("ja,jab,jb->j", dx, 0.5 * (k0 + k0.transpose(0, 2, 1)), dx)
            self.residual_J += float(np.sum(w_hull - w_line))
            self.line_work_J += float(np.sum(w_line))
            self.exchanged_J += float(np.sum(np.abs(w_line)))
            self.steps += 1
        self._previous = (x.copy(), f.copy(), None if k is None else k.copy())

    @property
    def creates_energy(self) -> bool:
        """True when the residual is positive and above :data:`CREATES_ENERGY_FRACTION` of the energy exchanged."""
        return self.residual_J > CREATES_ENERGY_FRACTION * self.exchanged_J

    def summary(self, scheme: str) -> dict:
        """The record's numbers as the run's file keeps them (group ``coupling_energy``)."""
        return {"scheme": scheme, "residual_J": self.residual_J, "line_work_J": self.line_work_J,
                "exchanged_J": self.exchanged_J, "steps": self.steps, "creates_energy": self.creates_energy,
                "creates_energy_fraction": CREATES_ENERGY_FRACTION}
