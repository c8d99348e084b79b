"""Verification case: one constant force crossing a simply supported beam (Frýba 1972).

Problem: a force P crosses a 20 m simply supported span (EI = 2.4317e10 N m², m = 15 t/m,
f1 = 5 Hz, no damping) at the speed parameter α = v / (2 f1 L). Reference answer: Frýba's
series solution for the midspan deflection,

    w(t) = w0 Σ_j 1/(j² (j² − α²)) [sin(jωt) − (α/j) sin(ω_j t)] sin(jπ/2),
    w0 = 2 P L³ / (π⁴ EI),  ω = π v / L,

whose maximum over the passage divided by P L³/(48 EI) is the dynamic amplification. The
script prints ttbi's amplification next to the series and the relative error.

Run:  python examples/fryba_single_force.py
"""

from __future__ import annotations

import numpy as np

from solver.model.bridge import Bridge
from solver.model.trains import user_train
from solver.moving_force.modal import compute_modes
from solver.moving_force.solver import MovingForceSolver, SweepSettings

L, EI, M, P = 20.0, 2.4317e10, 15000.0, 1.0e5
ALPHAS = (0.1, 0.25, 0.5, 0.75)


def fryba_amplification(alpha: float, f1: float, n_terms: int = 199) -> float:
    """Largest midspan deflection over the passage / static midspan deflection (series)."""
    v = alpha * 2.0 * f1 * L
    omega = np.pi * v / L
    t = np.linspace(0.0, L / v, 20001)
    j = np.arange(1, n_terms + 1)[:, None]
    w_j = j**2 * 2.0 * np.pi * f1  # ω_j = j² ω_1 for a simply supported beam
    terms = (np.sin(j * omega * t) - alpha / j * np.sin(w_j * t)) / (j**2 * (j**2 - alpha**2))
    w = 2.0 * P * L**3 / (np.pi**4 * EI) * np.sum(terms * np.sin(j * np.pi / 2), axis=0)
    return float(np.abs(w).max() / (P * L**3 / (48.0 * EI)))


def ttbi_amplification(alpha: float) -> float:
    """The same amplification from ttbi's moving-force sweep (modes up to 200 Hz)."""
    basis = compute_modes(Bridge.uniform([L], EI, M, damping=0.0), f_max=200.0)
    f1 = float(basis.frequencies[0])
    v = alpha * 2.0 * f1 * L
    solver = MovingForceSolver(basis, [L / 2], SweepSettings(max_tail_periods=0.0))
    U, _ = solver.envelopes([user_train("P", [0.0], [P])], [v])
    return float(U[0, 0, 0] / (P * L**3 / (48.0 * EI)))


def errors() -> dict[float, float]:
    """Relative error of ttbi against the series for each α."""
    f1 = float(compute_modes(Bridge.uniform([L], EI, M, 0.0), n_modes=1).frequencies[0])
    return {a: abs(ttbi_amplification(a) / fryba_amplification(a, f1) - 1.0) for a in ALPHAS}


if __name__ == "__main__":
    f1 = float(compute_modes(Bridge.uniform([L], EI, M, 0.0), n_modes=1).frequencies[0])
    print(" alpha   Frýba series   ttbi      rel. error")
    for a in ALPHAS:
        ref, got = fryba_amplification(a, f1), ttbi_amplification(a)
        print(f" {a:5.2f}   {ref:10.5f}   {got:8.5f}   {abs(got / ref - 1):.1e}")
