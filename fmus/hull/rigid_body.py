"""6-DOF rigid-body kinematics and dynamics (the compiled evaluation: :mod:`.hull_kernels`).

State (12,), SI units (``docs/conventions.md``)::

    y = [x (3), v (3), Theta (3), omega (3)]
    x      CG position, earth frame, m          v      CG velocity, earth frame, m/s
    Theta  Euler angles (phi, theta, psi), rad  omega  angular velocity in the body frame (p, q, r), rad/s

Euler angles: z-y'-x'' (yaw psi, then pitch theta about the new y, then roll phi about the newest x),
R = Rz(psi) Ry(theta) Rx(phi) maps body vectors to the earth frame. With B as in the conventions,

    omega = B(Theta) dTheta/dt,   B = [[1, 0, -s_theta], [0, c_phi, s_phi c_theta], [0, -s_phi, c_phi c_theta]]
    dTheta/dt = B^-1 omega = [p + (q s_phi + r c_phi) t_theta, q c_phi - r s_phi, (q s_phi + r c_phi) / c_theta]

(singular at theta = +-90 deg; e.g. Fossen, Handbook of Marine Craft Hydrodynamics, 2011, sec. 2.2).

Dynamics (Newton-Euler about the CG, written in the earth frame so that the hydrodynamic added mass
A (6x6, from the strips) stays on the left-hand side with the rigid-body mass)::

    [ m I + A_tt   A_tr        ] [ dv/dt ]   [ F                               ]
    [ A_rt         I_e + A_rr  ] [ alpha ] = [ M - omega_e x (I_e omega_e)     ]

with I_e = R I_b R^T, omega_e = R omega and alpha = d omega_e / dt = R d omega / dt; F and M (about
the CG) are every load that does not depend on the accelerations. This is the body-frame Euler
equation I_b domega/dt + omega x I_b omega = M_b rotated by R, plus the added-mass terms.
"""
from __future__ import annotations

import math

import numpy as np

from .hull_kernels import accelerations, rotation_entries

__all__ = ["STATE_SIZE", "POSITION", "VELOCITY", "EULER", "OMEGA", "rotation_matrix", "euler_rate_matrix",
           "euler_rates", "rotation_entries", "skew", "solve_accelerations"]

STATE_SIZE = 12
POSITION, VELOCITY, EULER, OMEGA = slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 12)


def rotation_matrix(euler_rad) -> np.ndarray:
    """R = Rz(psi) Ry(theta) Rx(phi) (3, 3) for Euler angles (phi, theta, psi) in rad: earth = R body."""
    phi, theta, psi = (float(a) for a in euler_rad)
    return np.array(rotation_entries(phi, theta, psi)).reshape(3, 3)


def euler_rate_matrix(euler_rad) -> np.ndarray:
    """B (3, 3) with omega_body = B dTheta/dt (module docstring), Euler angles in rad."""
    phi, theta, _ = euler_rad
    cf, sf, ct, st = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta)
    return np.array([[1.0, 0.0, -st], [0.0, cf, sf * ct], [0.0, -sf, cf * ct]])


def euler_rates(euler_rad, omega_body_rad_s) -> np.ndarray:
    """dTheta/dt = B^-1 omega (3,), rad/s, for Euler angles in rad and body angular velocity in rad/s."""
    phi, theta = float(euler_rad[0]), float(euler_rad[1])
    p, q, r = (float(c) for c in omega_body_rad_s)
    cf, sf, ct = math.cos(phi), math.sin(phi), math.cos(theta)
    a = q * sf + r * cf
    return np.array([p + a * math.tan(theta), q * cf - r * sf, a / ct])


def skew(v) -> np.ndarray:
    """[v]x (3, 3), the matrix with [v]x w = v x w."""
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def solve_accelerations(mass_kg: float, inertia_earth_kg_m2, added_mass, force_N, moment_Nm, omega_earth_rad_s):
    """Solve the Newton-Euler equations with added mass (module docstring) for (dv/dt, alpha).

    mass_kg: m; inertia_earth_kg_m2: I_e about the CG, (3, 3); added_mass: A, (6, 6), [dv/dt,
    alpha] ordering, earth frame (kg, kg m, kg m2 blocks); force_N (3,), moment_Nm (3,) about the
    CG, earth frame; omega_earth_rad_s (3,). Returns dv/dt (3,) m/s2 and alpha (3,) rad/s2, earth
    frame (:func:`.hull_kernels.accelerations`; LinAlgError for a singular mass matrix).
    """
    wx, wy, wz = (float(c) for c in omega_earth_rad_s)
    acc = accelerations(float(mass_kg), np.asarray(inertia_earth_kg_m2, dtype=float).reshape(3, 3),
                        np.asarray(added_mass, dtype=float).reshape(6, 6), np.asarray(force_N, dtype=float),
                        np.asarray(moment_Nm, dtype=float), wx, wy, wz)
    return acc[:3], acc[3:]
