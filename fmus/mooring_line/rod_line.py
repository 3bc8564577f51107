"""A mooring line assembled from Garrett rod elements: loads, boundary conditions, statics.

Unknowns (``shared/spec/garrett-rod.md``, "Assembly"): at each node k = 0..N its position
r_k (m), tangent r'_k = dr/ds (stretched, |r'| = 1 + strain) and multiplier lambda_k (N);
per element e its mid-point multiplier. Global order: [r_0, r'_0, lambda_0, lambda_mid_0,
r_1, r'_1, lambda_1, lambda_mid_1, ..., r_N, r'_N, lambda_N]: 8N + 7 unknowns, element e's
15 unknowns contiguous from index 8e, so the Jacobian is banded with half-bandwidth 14 and a
banded LU (``scipy.linalg.solve_banded``) costs O(N).

Node 0 is the anchor (pinned, fixed position), node N the fairlead (position prescribed). Both
are ideal hinges: no moment, the tangents are free. The support reaction on the line at a
pinned node is the residual of that node's position equations; the force of the line on the
fairlead (or anchor) is its negative.

Loads per unit unstretched length, evaluated at the 4 Gauss points of each element:
* wet weight -w e_z, w = (m - rho A) g;
* Morison drag on the water velocity relative to the line (a steady current in statics):
  normal 1/2 rho Cd_n d |u_n| u_n and tangential 1/2 rho Cd_t d |u_t| u_t (both coefficients
  referred to the diameter d, as in :mod:`.line_type`), both per unit stretched length (times |r'| per unit unstretched length);
* seabed: an elastic foundation, k_b (z_b - z) per unit length wherever the line is below the
  seabed plane z_b (and a damper c_b in dynamics), integrated along each element with
  ``CONTACT_POINTS`` Gauss points so that the contact can end inside an element (a touchdown
  point resolved finer than the element length). No seabed friction in the finite-element line.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_banded

from moorcosim.fmus.common.validation import InputError, check_finite, check_integer, check_positive, check_range
from moorcosim.fmus.waves.current import CurrentProfile

from .line_type import LineType
from .rod_element import ELEMENT_DOFS, NODE_DOFS, ElementMatrices, GAUSS_XI, hermite, position_at_gauss, split
from .rod_kernels import assemble

BANDWIDTH = ELEMENT_DOFS - 1  # 14 sub- and super-diagonals
CONTACT_POINTS = 16  # Gauss points per element for the (non-smooth) seabed contact


@dataclass(frozen=True)
class Seabed:
    """Flat elastic seabed at z = ``z_m``; stiffness and damping per unit line length.

    ``stiffness_N_m2``: N per m of line per m of penetration; ``damping_N_s_m2``: N per m of
    line per m/s of vertical velocity into the seabed.
    """

    z_m: float
    stiffness_N_m2: float
    damping_N_s_m2: float

    def __post_init__(self):
        check_finite("seabed_z", self.z_m, "m")
        check_positive("seabed_stiffness", self.stiffness_N_m2, "N/m2")
        check_range("seabed_damping", self.damping_N_s_m2, 0.0, None, unit="N.s/m2")


@dataclass(frozen=True)
class StaticSolution:
    """A converged static state of a :class:`RodLine`.

    ``x``: the unknown vector (8N + 7); ``fairlead_force_N`` / ``anchor_force_N``: (3,) force of
    the line on the fairlead / anchor, earth frame; ``iterations``: Newton iterations in all.
    """

    x: np.ndarray
    fairlead_force_N: np.ndarray
    anchor_force_N: np.ndarray
    iterations: int

    @property
    def fairlead_tension_N(self) -> float:
        return float(np.linalg.norm(self.fairlead_force_N))


class RodLine:
    """A line of ``n_elements`` equal Garrett elements from a pinned anchor to a fairlead."""

    def __init__(self, line_type: LineType, n_elements: int, anchor_m, rho_kg_m3: float, g_m_s2: float,
                 seabed: Seabed, current: CurrentProfile | None = None):
        self.n_elements = check_integer("n_elements", n_elements, 1, 10000)
        self._gauss_interpolation = None  # built on first use by _node_to_gauss
        self.line_type = line_type
        self.anchor_m = np.array(check_finite("anchor", np.asarray(anchor_m, dtype=float), "m"))
        if self.anchor_m.shape != (3,):
            raise InputError("anchor", self.anchor_m.shape, "must be a 3-vector (x, y, z) in m")
        self.rho = float(check_positive("rho", rho_kg_m3, "kg/m3"))
        self.g = float(check_positive("g", g_m_s2, "m/s2"))
        self.seabed = seabed
        if self.anchor_m[2] < seabed.z_m - 1e-6:
            raise InputError("anchor_z", self.anchor_m[2], f"must be >= the seabed z = {seabed.z_m:.6g} m", "m")
        self.current = current
        self.wet_weight_N_m = line_type.wet_weight_N_m(self.rho, self.g)
        self.element_length_m = line_type.length_m / self.n_elements
        self.em = ElementMatrices.for_length(self.element_length_m)
        self.n_dof = NODE_DOFS * self.n_elements + 7
        self.element_index = NODE_DOFS * np.arange(self.n_elements)[:, None] + np.arange(ELEMENT_DOFS)[None]
        n_nodes = self.n_elements + 1
        self.node_r = NODE_DOFS * np.arange(n_nodes)[:, None] + np.arange(3)[None]  # (N+1, 3)
        self.node_tangent = self.node_r + 3
        self.node_lambda = NODE_DOFS * np.arange(n_nodes) + 6
        self.mid_lambda = NODE_DOFS * np.arange(self.n_elements) + 7
        xg, wg = np.polynomial.legendre.leggauss(CONTACT_POINTS)
        self._contact_a = hermite(0.5 * (xg + 1.0), self.element_length_m)[0]  # (4, CONTACT_POINTS)
        self._contact_w = 0.5 * wg * self.element_length_m  # m
        self.constrained = np.concatenate([self.node_r[0], self.node_r[-1]])
        lt = line_type
        #: line, water and seabed constants of the compiled element loop (rod_kernels.assemble)
        self.kernel_props = np.array([
            lt.mass_per_length_kg_m, lt.bending_stiffness_N_m2, lt.ea_N, lt.diameter_m, lt.cd_normal,
            lt.cd_tangential, lt.ca_normal, self.rho, self.wet_weight_N_m, seabed.z_m, seabed.stiffness_N_m2,
            seabed.damping_N_s_m2])
        self._residual = np.zeros(self.n_dof)
        self._band = np.zeros((2 * BANDWIDTH + 1, self.n_dof))
        self._zeros = np.zeros(self.n_dof)

    # -- state helpers ------------------------------------------------------------------------
    def node_positions(self, x) -> np.ndarray:
        """(N+1, 3) node positions in m."""
        return x[self.node_r]

    def shape(self, x, points_per_element: int = 20) -> tuple[np.ndarray, np.ndarray]:
        """Arc lengths s (m, unstretched, from the anchor) and positions (m) along the line.

        Sampled on the elements' cubic Hermite interpolation: ``points_per_element`` per element
        plus the fairlead; returns s (n,) and positions (n, 3).
        """
        xi = np.linspace(0.0, 1.0, points_per_element, endpoint=False)
        a, _, _ = hermite(xi, self.element_length_m)
        U, _ = split(x[self.element_index])
        positions = np.einsum("ig,eik->egk", a, U).reshape(-1, 3)
        s = (np.arange(self.n_elements)[:, None] + xi[None]).ravel() * self.element_length_m
        return np.append(s, self.line_type.length_m), np.vstack([positions, x[self.node_r[-1]]])

    def length_on_seabed_m(self, x) -> float:
        """Length of line resting on the seabed, m, from the load it puts there.

        (total seabed reaction + the weight the anchor carries) / wet weight per length: the
        grounded part of a line on a flat seabed presses w per unit length into it. This
        integral measure does not depend on where, inside an element, the cubic shape crosses
        the seabed plane (it ripples by a few cm about it near the touchdown).
        """
        U, _ = split(x[self.element_index])
        z = np.einsum("ig,ei->eg", self._contact_a, U[:, :, 2])
        reaction = self.seabed.stiffness_N_m2 * np.sum(np.maximum(self.seabed.z_m - z, 0.0) * self._contact_w)
        anchor_down = max(0.0, self.static_residual(x)[self.node_r[0][2]])  # the anchor holds the line up
        return float((reaction + anchor_down) / self.wet_weight_N_m) if reaction > 0.0 else 0.0

    def state_from_profile(self, positions_m, tangents, tension_N, mid_tension_N) -> np.ndarray:
        """Unknown vector from node positions (N+1, 3), stretched tangents (N+1, 3) and tensions.

        The multiplier of a stretched, unbent line under Hooke's law: lambda = T / (1 + T/EA).
        """
        ea = self.line_type.ea_N
        to_lambda = lambda t: ea * np.asarray(t) / (ea + np.asarray(t))  # noqa: E731
        x = np.zeros(self.n_dof)
        x[self.node_r] = positions_m
        x[self.node_tangent] = tangents
        x[self.node_lambda] = to_lambda(tension_N)
        x[self.mid_lambda] = to_lambda(mid_tension_N)
        return x

    def state_from_catenary(self, fairlead_m) -> np.ndarray:
        """Initial guess: the elastic catenary between anchor and fairlead, sampled at the nodes."""
        from .catenary import solve_catenary

        lt = self.line_type
        sol = solve_catenary(self.anchor_m, np.asarray(fairlead_m, dtype=float), lt.length_m, lt.ea_N,
                             self.wet_weight_N_m, self.seabed.z_m)
        s_nodes = np.linspace(0.0, lt.length_m, self.n_elements + 1)
        s_mid = 0.5 * (s_nodes[:-1] + s_nodes[1:])
        positions, tangents, tension = sol.state_at(s_nodes)
        _, _, mid_tension = sol.state_at(s_mid)
        return self.state_from_profile(positions, tangents, tension, mid_tension)

    # -- water ------------------------------------------------------------------------------
    def water_at_gauss(self, x, node_velocity_m_s=None, node_acceleration_m_s2=None):
        """Water velocity and acceleration at the Gauss points, each (n_el, 4, 3).

        Without node values: the line's steady current at each Gauss point's depth and no
        acceleration. With node values ((N+1, 3) arrays, m/s and m/s2, earth frame, the total
        water velocity including any current): interpolated linearly along each element.
        """
        shape = (self.n_elements, 4, 3)
        if node_velocity_m_s is None:
            if self.current is None:
                velocity = np.zeros(shape)
            else:
                U, _ = split(x[self.element_index])
                z = position_at_gauss(self.em, U)[:, :, 2]
                velocity = self.current.velocity(z.ravel()).reshape(shape)
        else:
            velocity = self._node_to_gauss(node_velocity_m_s)
        if node_acceleration_m_s2 is None:
            acceleration = np.zeros(shape)
        else:
            acceleration = self._node_to_gauss(node_acceleration_m_s2)
        return velocity, acceleration

    def _node_to_gauss(self, node_values):
        """(N+1, 3) node values -> (N, 4, 3) at the Gauss points, linear along each element:
        (1 - xi) v_e + xi v_{e+1}, as one product with a (4N, N+1) interpolation matrix."""
        if self._gauss_interpolation is None:
            n = self.n_elements
            g = np.zeros((n, len(GAUSS_XI), n + 1))
            for e in range(n):
                g[e, :, e], g[e, :, e + 1] = 1.0 - GAUSS_XI, GAUSS_XI
            self._gauss_interpolation = g.reshape(n * len(GAUSS_XI), n + 1)
        return (self._gauss_interpolation @ np.asarray(node_values, dtype=float)).reshape(self.n_elements, -1, 3)

    def current_at_nodes(self, x) -> np.ndarray:
        """(N+1, 3) the line's own steady current at the nodes' depth, m/s (zero without current)."""
        if self.current is None:
            return np.zeros((self.n_elements + 1, 3))
        return self.current.velocity(x[self.node_r[:, 2]])

    # -- residual and Jacobian ----------------------------------------------------------------
    def evaluate(self, x, v, a, water, mass_coefficient: float = 0.0, damping_coefficient: float = 0.0,
                 drag_factor: float = 1.0, want_jacobian: bool = True):
        """Unconstrained residual (8N + 7,) and banded J = c_m M + c_d C + K (29, 8N + 7).

        x, v, a: unknowns and their first and second time derivatives; water: the pair from
        :meth:`water_at_gauss`. At a node's position rows the residual is the external point
        force that the node needs (the support reaction at a pinned node), N. The arrays
        returned are reused by the next call: copy them to keep them.
        """
        em = self.em
        assemble(x, v, a, water[0], water[1], self.n_elements, em.K, em.C, em.A_gauss, em.dA_gauss, em.P_gauss,
                 em.w_gauss, self._contact_a, self._contact_w, self.kernel_props, mass_coefficient,
                 damping_coefficient, drag_factor, want_jacobian, self._residual, self._band)
        return self._residual, self._band

    def static_residual(self, x, load_factor: float = 1.0) -> np.ndarray:
        """Static residual (a copy): internal forces minus weight, drag and seabed, and constraints."""
        residual, _ = self.evaluate(x, self._zeros, self._zeros, self.water_at_gauss(x), drag_factor=load_factor,
                                    want_jacobian=False)
        return residual.copy()

    def reactions(self, residual) -> tuple[np.ndarray, np.ndarray]:
        """Force of the line on the fairlead and on the anchor, (3,) each, N, from a residual."""
        return -residual[self.node_r[-1]].copy(), -residual[self.node_r[0]].copy()

    def energy(self, x, v) -> dict:
        """Mechanical energy of the line, J: kinetic, strain, bending, gravity (wet weight) and seabed.

        The discrete energies of the finite-element equations (same quadrature): strain energy
        int EA eps^2 / 2 ds with eps = lambda / (EA - lambda) at the Gauss points, bending
        B/2 U.K.U per element, potential w z and k pen^2 / 2 under the seabed. Kinetic energy
        1/2 int (m |v|^2 + Ca rho A |Pn v|^2) ds.
        """
        lt, em = self.line_type, self.em
        U, lam = split(x[self.element_index])
        V, _ = split(v[self.element_index])
        vg = np.einsum("ig,eik->egk", em.A_gauss, V)
        tangent = np.einsum("ig,eik->egk", em.dA_gauss, U)
        t_hat = tangent / np.linalg.norm(tangent, axis=2, keepdims=True)
        vn = vg - np.sum(vg * t_hat, axis=2, keepdims=True) * t_hat
        added = lt.ca_normal * self.rho * lt.displaced_area_m2()
        kinetic = 0.5 * np.sum((lt.mass_per_length_kg_m * np.sum(vg**2, axis=2) + added * np.sum(vn**2, axis=2))
                               * em.w_gauss)
        lam_g = lam @ em.P_gauss
        eps = lam_g / (lt.ea_N - lam_g)
        strain = 0.5 * lt.ea_N * np.sum(eps**2 * em.w_gauss)
        bending = 0.5 * lt.bending_stiffness_N_m2 * np.einsum("ij,eik,ejk->", em.K, U, U)
        gravity = self.wet_weight_N_m * np.sum(position_at_gauss(em, U)[:, :, 2] * em.w_gauss)
        z_c = np.einsum("ig,ei->eg", self._contact_a, U[:, :, 2])
        seabed = 0.5 * self.seabed.stiffness_N_m2 * np.sum(np.maximum(self.seabed.z_m - z_c, 0.0) ** 2
                                                         * self._contact_w)
        return {"kinetic": kinetic, "strain": strain, "bending": bending, "gravity": gravity, "seabed": seabed}

    def _constrain(self, ab, residual, x, fairlead_m):
        """Replace the pinned nodes' position rows by r - r_prescribed = 0 (in place)."""
        for d in self.constrained:
            cols = np.arange(max(0, d - BANDWIDTH), min(self.n_dof, d + BANDWIDTH + 1))
            ab[BANDWIDTH + d - cols, cols] = 0.0
            ab[BANDWIDTH, d] = 1.0
        residual[self.node_r[0]] = x[self.node_r[0]] - self.anchor_m
        residual[self.node_r[-1]] = x[self.node_r[-1]] - fairlead_m

    # -- statics ------------------------------------------------------------------------------
    def solve_static(self, fairlead_m, x0=None, load_steps: int = 1, max_iterations: int = 60,
                     position_tol_m: float = 1e-7, lambda_tol_N: float = 1e-2) -> StaticSolution:
        """Static equilibrium by Newton, from ``x0`` or the catenary, load-stepping the drag.

        Convergence on scaled increments: positions and tangents below ``position_tol_m`` (m,
        and per unit for tangents) and multipliers below ``lambda_tol_N`` (N). The drag is
        stepped from 0 to full in ``load_steps`` steps, and the number of steps doubles (up to
        64) if Newton fails. Raises RuntimeError naming the load step if it never converges.
        """
        fairlead = np.asarray(check_finite("fairlead", np.asarray(fairlead_m, dtype=float), "m"), dtype=float)
        if fairlead.shape != (3,):
            raise InputError("fairlead", fairlead.shape, "must be a 3-vector (x, y, z) in m")
        if fairlead[2] <= self.seabed.z_m:
            raise InputError("fairlead_z", fairlead[2], f"must be above the seabed z = {self.seabed.z_m:.6g} m", "m")
        start = self.state_from_catenary(fairlead) if x0 is None else np.array(x0, dtype=float)
        steps = max(1, int(load_steps)) if self.current is not None else 1
        while True:
            x, total, failed_at = start.copy(), 0, None
            for k in range(1, steps + 1):
                x, its, ok = self._newton(x, fairlead, k / steps, max_iterations, position_tol_m, lambda_tol_N)
                total += its
                if not ok:
                    failed_at = k
                    break
            if failed_at is None:
                break
            if steps >= 64 or self.current is None:
                raise RuntimeError(f"static solution did not converge (load step {failed_at} of {steps}, "
                                   f"{max_iterations} Newton iterations)")
            steps *= 2
        fairlead_force, anchor_force = self.reactions(self.static_residual(x))
        return StaticSolution(x=x, fairlead_force_N=fairlead_force, anchor_force_N=anchor_force, iterations=total)

    def _newton(self, x, fairlead, load_factor, max_iterations, position_tol_m, lambda_tol_N):
        is_lambda = np.zeros(self.n_dof, dtype=bool)
        is_lambda[self.node_lambda] = True
        is_lambda[self.mid_lambda] = True
        for iteration in range(1, max_iterations + 1):
            residual, ab = self.evaluate(x, self._zeros, self._zeros, self.water_at_gauss(x), drag_factor=load_factor)
            self._constrain(ab, residual, x, fairlead)
            dx = solve_banded((BANDWIDTH, BANDWIDTH), ab, -residual, check_finite=False)
            if not np.all(np.isfinite(dx)):
                return x, iteration, False
            # damp very large position steps (first iterations from a poor guess)
            step_max = np.max(np.abs(dx[~is_lambda]))
            scale = min(1.0, 0.1 * self.element_length_m / step_max) if step_max > 0 else 1.0
            x = x + scale * dx
            if (scale == 1.0 and np.max(np.abs(dx[~is_lambda])) < position_tol_m
                    and np.max(np.abs(dx[is_lambda])) < lambda_tol_N):
                return x, iteration, True
        return x, max_iterations, False
