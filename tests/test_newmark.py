"""Newmark average-acceleration stepper against closed forms and invariants.

References: the exact damped SDOF free vibration ``u = e^{-ζωt}(cos ω_d t + ζω/ω_d sin ω_d t)``;
the average-acceleration rule is the trapezoidal rule, whose free-vibration solution from
``u0 = 1, v0 = 0`` is ``cos(ω̄ t)`` with ``tan(ω̄ Δt / 2) = ω Δt / 2`` (Hughes, *The Finite
Element Method*, §9.3: no amplitude error, period elongation ``(ωΔt)²/12``); energy
conservation ``½ vᵀMv + ½ uᵀKu = const`` of the undamped scheme (Hughes §9.3.3).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.sparse as sp

from solver.model.bridge import Bridge, mesh_bridge
from solver.newmark import NewmarkIntegrator, NewmarkScheme, integrate

OMEGA = 2 * math.pi * 1.7  # [rad/s]


def sdof(zeta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit-mass oscillator: M = 1 kg, C = 2 ζ ω, K = ω² as 1 × 1 matrices."""
    return np.eye(1), np.array([[2 * zeta * OMEGA]]), np.array([[OMEGA**2]])


def test_sdof_free_vibration_is_the_trapezoidal_closed_form() -> None:
    """Undamped free vibration from u0 = 1: the discrete solution is exactly cos(ω̄ t) with
    tan(ω̄ Δt/2) = ω Δt/2 (no amplitude error), and it approaches the exact cos(ω t) as
    Δt → 0 with the phase error ω t (ωΔt)²/12."""
    M, C, K = sdof(0.0)
    dt = 0.02  # ω Δt = 0.21: a visible period elongation of 0.4 %
    n = 500
    res = integrate(M, C, K, dt, np.zeros((1, n + 1)), u0=[1.0])
    omega_bar = 2.0 / dt * math.atan(OMEGA * dt / 2)
    # round-off accumulated over 500 steps
    np.testing.assert_allclose(res.u[0], np.cos(omega_bar * res.t), atol=1e-11)
    # v_n = -ω sin(ω̄ t_n) (from u_{n+1} - u_n = Δt (v_n + v_{n+1}) / 2 with tan(ω̄Δt/2) =
    # ωΔt/2) and a_n = -ω² u_n (equilibrium at every step)
    np.testing.assert_allclose(res.v[0], -OMEGA * np.sin(omega_bar * res.t), atol=1e-10)
    np.testing.assert_allclose(res.a[0], -(OMEGA**2) * res.u[0], atol=1e-9)
    # against the exact solution: the error is the phase lag ω t (ωΔt)²/12 (0.41 rad at
    # t = 10 s), and it falls as Δt²; 10 % margin for the O(Δt⁴) term of the lag
    lag = OMEGA * res.t[-1] * (OMEGA * dt) ** 2 / 12
    assert np.max(np.abs(res.u[0] - np.cos(OMEGA * res.t))) < 1.1 * lag
    fine = integrate(M, C, K, dt / 10, np.zeros((1, 10 * n + 1)), u0=[1.0])
    assert np.max(np.abs(fine.u[0] - np.cos(OMEGA * fine.t))) < 1.1 * lag / 100


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_second_order_convergence_at_a_non_peak_time(zeta: float) -> None:
    """Damped free vibration vs the exact solution at t* = 1.23 s (not an extremum of u, v
    or a): halving Δt divides the error by 4 (observed order 2 for u, v and a)."""
    M, C, K = sdof(zeta)
    wd = OMEGA * math.sqrt(1 - zeta**2)
    t_star = 1.23
    s = zeta * OMEGA

    def exact(t: float) -> np.ndarray:
        e = math.exp(-s * t)
        u = e * (math.cos(wd * t) + s / wd * math.sin(wd * t))
        v = -e * (OMEGA**2 / wd) * math.sin(wd * t)
        a = -2 * s * v - OMEGA**2 * u
        return np.array([u, v, a])

    errors = []
    for k in range(4):
        n = 123 * 2 ** (k + 1)  # Δt = t*/n, so that t* is a time step
        dt = t_star / n
        res = integrate(M, C, K, dt, np.zeros((1, n + 1)), u0=[1.0])
        got = np.array([res.u[0, -1], res.v[0, -1], res.a[0, -1]])
        errors.append(np.abs(got - exact(t_star)))
    err = np.array(errors)  # (n_dt, 3)
    orders = np.log2(err[:-1] / err[1:])
    # asymptotic order 2; the range allows the O(Δt⁴) term at the coarsest step
    assert np.all((orders > 1.95) & (orders < 2.05)), orders


def beam_system() -> tuple[sp.csc_matrix, sp.csc_matrix, np.ndarray]:
    """Simply supported 20 m beam, 20 Hermite elements, and its static deflection under a
    point load at 7 m as the initial displacement (excites many modes)."""
    mesh = mesh_bridge(Bridge.uniform([20.0], 2.4317e10, 15000.0, 0.0))
    f = mesh.load_vector([7.0], [1e6])
    u0 = sp.linalg.spsolve(mesh.K, f)
    return mesh.M, mesh.K, u0


def test_energy_is_conserved_without_damping() -> None:
    """Undamped multi-DOF beam released from a static deflection: the average-acceleration
    rule conserves ½ vᵀMv + ½ uᵀKu exactly (to round-off), even with ω_max Δt ≫ 1."""
    M, K, u0 = beam_system()
    C = sp.csc_matrix(M.shape)
    dt = 1e-3  # ω Δt from 0.03 (mode 1) to about 60 (highest mesh mode)
    res = integrate(M, C, K, dt, np.zeros((M.shape[0], 3001)), u0=u0)
    energy = 0.5 * np.einsum("it,it->t", res.v, M @ res.v) + 0.5 * np.einsum(
        "it,it->t", res.u, K @ res.u
    )
    # round-off of 3000 LU solves with cond(K_eff) ≈ 1e5
    np.testing.assert_allclose(energy, energy[0], rtol=1e-10)
    assert np.max(np.abs(res.v)) > 0  # it did vibrate
    # a dissipative scheme (gamma > 1/2) loses energy: the check has teeth
    lossy = integrate(M, C, K, dt, np.zeros((M.shape[0], 3001)), u0=u0,
                      scheme=NewmarkScheme(beta=0.3025, gamma=0.6))  # fmt: skip
    e_lossy = 0.5 * np.einsum("it,it->t", lossy.v, M @ lossy.v) + 0.5 * np.einsum(
        "it,it->t", lossy.u, K @ lossy.u
    )
    assert e_lossy[-1] < 0.999 * e_lossy[0]


def test_sparse_and_dense_matrices_give_identical_results() -> None:
    """The same damped beam under a moving-load-like history, once with sparse and once with
    dense matrices (different LU codes): identical histories to round-off; the array and the
    callable load forms agree exactly."""
    M, K, u0 = beam_system()
    C = 0.4 * M + 1e-4 * K  # Rayleigh damping, sparse
    n, n_t = M.shape[0], 801
    rng = np.random.default_rng(12345)
    loads = np.cumsum(rng.standard_normal((n, n_t)), axis=1) * 1e3
    dt = 5e-4
    res_s = integrate(M, C, K, dt, loads, u0=u0)
    res_d = integrate(M.toarray(), C.toarray(), K.toarray(), dt, loads, u0=u0)
    for a, b in ((res_s.u, res_d.u), (res_s.v, res_d.v), (res_s.a, res_d.a)):
        # two LU factorisations of the same matrix agree to ~cond × ε
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * np.abs(b).max())
    res_c = integrate(M, C, K, dt, lambda i: loads[:, i], n_steps=n_t - 1, u0=u0)
    np.testing.assert_array_equal(res_c.u, res_s.u)
    np.testing.assert_array_equal(res_c.a, res_s.a)


def test_initial_acceleration_satisfies_the_equation_of_motion() -> None:
    """Definition: a0 = M⁻¹ (f0 − C v0 − K u0); every later step satisfies M a + C v + K u = f
    at t_{n+1} (the Newmark equilibrium condition)."""
    M, K, u0 = beam_system()
    C = 0.4 * M
    it = NewmarkIntegrator(M, C, K, 1e-3)
    f0 = np.ones(M.shape[0])
    s0 = it.initial_state(f0, u0)
    np.testing.assert_allclose(M @ s0.a + K @ s0.u, f0, atol=1e-6 * np.abs(K @ u0).max())
    s1 = it.step(s0, 2 * f0)
    residual = M @ s1.a + C @ s1.v + K @ s1.u - 2 * f0
    np.testing.assert_allclose(residual, 0.0, atol=1e-6 * np.abs(K @ u0).max())
    with pytest.raises(ValueError, match="dt"):
        NewmarkIntegrator(M, C, K, 0.0)
