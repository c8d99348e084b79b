"""Moving-force modal solver against closed forms, an exact reference recurrence and the
full finite-element direct integration (:mod:`solver.moving_force.direct`).

References
----------
* Frýba, *Vibration of Solids and Structures under Moving Loads* (1972/1999), §1.3: series
  solution for a constant force crossing an undamped simply supported beam.
* The damped oscillator under ``sin(Ω t)`` from rest (steady state plus the homogeneous
  solution fixing ``q(0) = q'(0) = 0``), then damped free vibration: classical closed forms
  (Clough & Penzien, *Dynamics of Structures*, ch. 3), written out here independently.
* :func:`solver.moving_force.direct.direct_moving_force`: Newmark integration of every DOF of
  the same finite-element model, with the consistent load vector of the axles at each time
  step.
* Resonance of a regular row of axles at spacing D: excitation frequency ``v / D = f1 / i``
  (EN 1991-2 6.4.6.2; Frýba §9).

The benchmark deck has EI = 2.4317e10 N m² and m = 15 000 kg/m, so that a 20 m span has
f1 = 5.00 Hz (HSLM-A1, D = 18 m, is resonant at 90 m/s, i = 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from itertools import pairwise

import numpy as np
import pytest
import scipy.linalg as sla

from solver.model.bridge import Bridge, BridgeMesh, Support, mesh_bridge
from solver.model.trains import Train, hslm_a, hslm_a_all, user_train
from solver.moving_force.direct import _load_history, direct_moving_force, modal_damping_matrix
from solver.moving_force.modal import ModalBasis, compute_modes
from solver.moving_force.solver import (
    MovingForceSolver,
    SweepSettings,
    deck_points,
    hold_matrices,
    sweep,
)
from solver.moving_force.static import influence_nodal, static_train_envelope

EI = 2.4317e10  # [N m²]
MASS = 15000.0  # [kg/m]
L = 20.0  # [m]
F1 = math.pi / (2 * L**2) * math.sqrt(EI / MASS)  # closed-form f1 of the 20 m span [Hz]
P = 1.0e5  # [N] single moving force


@cache
def mesh(spans: tuple[float, ...], damping: float) -> BridgeMesh:
    return mesh_bridge(Bridge.uniform(list(spans), EI, MASS, damping))


@cache
def modes(spans: tuple[float, ...], damping: float, f_max: float | None = None) -> ModalBasis:
    return compute_modes(mesh(spans, damping), f_max=f_max)


def single(load: float = P) -> Train:
    return user_train("single force", [0.0], [load])


# ============================================================================ closed forms


def odd_terms(n_terms: int) -> np.ndarray:
    """Mode numbers 1, 3, 5, …: the even modes have a node at midspan (sin(jπ/2) = 0)."""
    return np.arange(1, n_terms + 1, 2)[:, None]


def fryba_series(alpha: float, t: np.ndarray, n_terms: int = 199) -> np.ndarray:
    """Frýba §1.3, undamped, force on the beam (0 <= t <= L/v), at midspan x = L/2:

    w(x, t) = w0 Σ_j 1/j² / (j² − α²) [sin(j ω t) − (α/j) sin(ω_j t)] sin(j π x / L),
    w0 = 2 P L³ / (π⁴ EI), ω = π v / L, α = v / (2 f1 L), ω_j = j² 2π f1.
    Terms up to j = 199: the truncation error is below Σ_{j>199} 1/j⁴ ≈ 4e-8 of w0.
    """
    v = 2 * F1 * L * alpha
    om = math.pi * v / L
    j = odd_terms(n_terms)
    w0 = 2 * P * L**3 / (math.pi**4 * EI)
    term = (
        (1 / j**2)
        / (j**2 - alpha**2)
        * (np.sin(j * om * t) - alpha / j * np.sin(j**2 * 2 * math.pi * F1 * t))
    )
    return np.asarray(w0 * np.sum(term * np.sin(j * math.pi / 2), axis=0))


@dataclass(frozen=True)
class SeriesResponse:
    """Midspan deflection of the damped modal series: forced phase and free vibration [m]."""

    forced: np.ndarray
    free: np.ndarray


def damped_series(
    alpha: float, zeta: float, tail_periods: float, n_terms: int = 199, n_t: int = 20001
) -> SeriesResponse:
    """Modal series of the simply supported beam with damping ratio ``zeta`` in every mode,
    at midspan.

    Mode j (shape sin(jπx/L)) obeys q'' + 2ζω_j q' + ω_j² q = (2P/mL) sin(Ω t), Ω = jπv/L,
    from rest while the force is on the beam (steady state + homogeneous part), then damped
    free vibration from the state at t = L/v for ``tail_periods`` periods of mode 1.
    """
    v = 2 * F1 * L * alpha
    T = L / v
    j = odd_terms(n_terms)
    wj = j**2 * 2 * math.pi * F1
    Om = j * math.pi * v / L
    A = 2 * P / (MASS * L)
    s, wd = zeta * wj, wj * math.sqrt(1 - zeta**2)
    den = (wj**2 - Om**2) ** 2 + (2 * zeta * wj * Om) ** 2
    a, b = A * (wj**2 - Om**2) / den, -A * 2 * zeta * wj * Om / den  # a sin Ωt + b cos Ωt
    c1 = -b  # q(0) = 0
    c2 = (s * c1 - a * Om) / wd  # q'(0) = 0

    def q(t: np.ndarray) -> np.ndarray:
        e = np.exp(-s * t)
        return (
            a * np.sin(Om * t)
            + b * np.cos(Om * t)
            + e * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t))
        )

    e_T = np.exp(-s * T)
    qT = q(np.array([[T]]))
    qdT = (
        a * Om * np.cos(Om * T)
        - b * Om * np.sin(Om * T)
        + e_T * ((wd * c2 - s * c1) * np.cos(wd * T) - (wd * c1 + s * c2) * np.sin(wd * T))
    )
    shape = np.sin(j * math.pi / 2)
    t2 = np.linspace(0.0, tail_periods / F1, n_t)[None, :]
    q2 = np.exp(-s * t2) * (qT * np.cos(wd * t2) + (qdT + s * qT) / wd * np.sin(wd * t2))
    forced = np.sum(shape * q(np.linspace(0.0, T, n_t)[None, :]), axis=0)
    return SeriesResponse(forced, np.sum(shape * q2, axis=0))


ALPHAS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.6, 0.8, 0.95)  # speed parameter, away from α = 1
STATIC_MIDSPAN = P * L**3 / (48 * EI)  # [m]


def solver_daf(zeta: float, tail_periods: float) -> np.ndarray:
    """Max |midspan deflection| / P L³/(48 EI) from the compiled sweep, 10 modes."""
    basis = compute_modes(mesh((L,), zeta), n_modes=10)
    solver = MovingForceSolver(basis, [L / 2], SweepSettings(max_tail_periods=tail_periods))
    U, _ = solver.envelopes([single()], [2 * F1 * L * a for a in ALPHAS])
    return np.asarray(U[0, :, 0] / STATIC_MIDSPAN)


def test_fryba_undamped_dynamic_amplification() -> None:
    """Frýba's series (terms to j = 199) vs the modal solver (10 FE modes plus the
    static residual) for α = 0.05 … 0.95: max midspan deflection over the passage and two
    periods of free vibration, divided by P L³/(48 EI)."""
    tail = 2.0
    got = solver_daf(0.0, tail)
    expected = []
    for alpha in ALPHAS:
        t = np.linspace(0.0, L / (2 * F1 * L * alpha), 20001)
        forced = fryba_series(alpha, t)
        free = damped_series(alpha, 0.0, tail).free  # undamped continuation
        expected.append(max(np.abs(forced).max(), np.abs(free).max()) / STATIC_MIDSPAN)
    # sources: FE modes vs sines (O(h⁴), ≈ 1e-7), peak between time samples 1/(12 f10) ≈
    # 0.17 ms apart (parabolic refinement), hold error at the exit sample; measured ≤ 7e-6
    np.testing.assert_allclose(got, expected, rtol=5e-5)
    # the reference reproduces the classical curve: largest amplification ≈ 1.73 at α ≈ 0.6
    assert ALPHAS[int(np.argmax(expected))] == 0.6
    assert 1.70 < max(expected) < 1.76


def test_damped_closed_form_dynamic_amplification() -> None:
    """ζ = 2 % in every mode: the damped modal closed form (checked here to reduce to Frýba's
    series at ζ = 0) vs the modal solver, max over the passage and two free periods."""
    alpha = 0.6
    t = np.linspace(0.0, L / (2 * F1 * L * alpha), 20001)
    np.testing.assert_allclose(
        damped_series(alpha, 0.0, 1.0).forced,
        fryba_series(alpha, t),
        atol=1e-12 * STATIC_MIDSPAN,  # two arrangements of the same sums
    )
    tail = 2.0
    got = solver_daf(0.02, tail)
    expected = []
    for a in ALPHAS:
        r = damped_series(a, 0.02, tail)
        expected.append(max(np.abs(r.forced).max(), np.abs(r.free).max()) / STATIC_MIDSPAN)
    # as the undamped case (measured ≤ 4e-6)
    np.testing.assert_allclose(got, expected, rtol=5e-5)
    undamped = np.array(solver_daf(0.0, tail))
    assert np.all(np.asarray(expected) < undamped)  # damping lowers every maximum


# ============================================================================ recurrence


def test_hold_recurrence_is_fourth_order_for_a_smooth_load() -> None:
    """One damped mode under F(t) = sin(Ω t) from rest vs the closed form at t = 1.37 s (not
    an extremum): the exact recurrence with the cubic Hermite hold of the sampled load has
    error O(h⁴) (Hermite interpolation error h⁴ F''''/384)."""
    w, z, Om, T = 2 * math.pi * 5.0, 0.02, 2 * math.pi * 3.1, 1.37
    wd, s = w * math.sqrt(1 - z * z), z * w
    den = (w * w - Om * Om) ** 2 + (2 * z * w * Om) ** 2
    a, b = (w * w - Om * Om) / den, -2 * z * w * Om / den
    c1, c2 = -b, (s * -b - a * Om) / wd
    exact = (
        a * math.sin(Om * T)
        + b * math.cos(Om * T)
        + math.exp(-s * T) * (c1 * math.cos(wd * T) + c2 * math.sin(wd * T))
    )
    errors = []
    for n in (16, 32, 64, 128):
        h = T / n
        Phi, W = (arr[0, 0] for arr in hold_matrices(np.array([w]), np.array([z]), np.array([h])))
        t = h * np.arange(n + 1)
        F, S = np.sin(Om * t), h * Om * np.cos(Om * t)  # S = h F'
        state = np.zeros(2)
        for k in range(n):
            state = Phi @ state + W[0] * F[k] + W[1] * S[k] + W[2] * F[k + 1] + W[3] * S[k + 1]
        errors.append(abs(state[0] - exact))
    err = np.array(errors)
    orders = np.log2(err[:-1] / err[1:])
    assert np.all((orders > 3.5) & (orders < 4.5)), orders  # measured 4.05, 3.99, 4.00


def _quadrature_hold(w: float, z: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Phi from the free-vibration closed form, and the polynomial-input responses
    ``J_k = ∫_0^h [g, g'](s) (h − s)^k / k! ds`` by adaptive quadrature of the impulse
    response ``g(s) = e^{−ζωs} sin(ω_d s) / ω_d``."""
    from scipy.integrate import quad

    wd = w * math.sqrt(1 - z * z)

    def g(s: float) -> float:
        return math.exp(-z * w * s) * math.sin(wd * s) / wd

    def gd(s: float) -> float:
        return math.exp(-z * w * s) * (math.cos(wd * s) - z * w / wd * math.sin(wd * s))

    Phi = np.array([[gd(h) + 2 * z * w * g(h), g(h)], [-(w**2) * g(h), gd(h)]])
    J = np.array(
        [
            [
                quad(
                    lambda s, f=f, k=k: f(s) * (h - s) ** k / math.factorial(k),
                    0,
                    h,
                    epsabs=0,
                    epsrel=1e-10,
                    limit=200,
                )[0]
                for f in (g, gd)
            ]
            for k in range(4)
        ]
    )
    return Phi, J


@pytest.mark.parametrize("wh", [1e-4, 1e-2, 0.3, 0.99, 1.01, 3.0, 20.0])
@pytest.mark.parametrize("z", [0.0, 0.005, 0.05, 0.3])
def test_closed_form_hold_matrices_equal_the_quadrature_of_the_impulse_response(
    wh: float, z: float
) -> None:
    """Reference: adaptive quadrature (scipy.integrate.quad) of the convolution integrals of
    the closed-form impulse response, a second method. The closed form agrees to 1e-9 of
    each entry's scale from tiny steps (ωh = 1e-4, where the recurrence of the φ-functions
    would cancel) to coarse ones, on both sides of the series/recurrence switch at
    |λh| = 1. (Van Loan's matrix exponential, used before, is off by up to 1e-7 in J at
    ωh = 0.01 against a 50-digit evaluation; the closed form by 3e-16.)"""
    w = 2 * math.pi * 7.3
    h = wh / w
    Phi, W = (a[0, 0] for a in hold_matrices(np.array([w]), np.array([z]), np.array([h])))
    Phi_ref, J = _quadrature_hold(w, z, h)
    np.testing.assert_allclose(Phi, Phi_ref, rtol=1e-12, atol=1e-15)
    j0, j1, j2, j3 = J[0], J[1] / h, 2 * J[2] / h**2, 6 * J[3] / h**3
    W_ref = np.stack((j0 - 3 * j2 + 2 * j3, j1 - 2 * j2 + j3, 3 * j2 - 2 * j3, -j2 + j3))
    scale = np.abs(np.stack((j0, j1, j2, j3))).max(axis=0)
    assert np.all(np.abs(W - W_ref) <= 1e-9 * scale), np.abs(W - W_ref) / scale


def test_hold_matrices_reproduce_the_free_decay() -> None:
    """Phi is the exact free-vibration transition: q(h) from q(0) = 1, q'(0) = 0 equals
    e^{-ζωh}(cos ω_d h + ζω/ω_d sin ω_d h); a constant unit load has the static fixed point
    q = 1/ω², q' = 0."""
    w, z, h = np.array([31.4, 200.0]), np.array([0.01, 0.05]), np.array([1e-3, 7e-3])
    Phi, W = hold_matrices(w, z, h)
    for i, hh in enumerate(h):
        wd = w * np.sqrt(1 - z**2)
        expected = np.exp(-z * w * hh) * (np.cos(wd * hh) + z * w / wd * np.sin(wd * hh))
        np.testing.assert_allclose(Phi[i, :, 0, 0], expected, rtol=1e-12)
        for j in range(w.size):  # fixed point of s = Phi s + (W_F0 + W_F1) · 1
            fixed = np.linalg.solve(np.eye(2) - Phi[i, j], W[i, j, 0] + W[i, j, 2])
            np.testing.assert_allclose(fixed, [1 / w[j] ** 2, 0.0], rtol=1e-9, atol=1e-12)


@dataclass(frozen=True)
class ReferenceMaxima:
    """Maxima over the samples of the reference recurrence, and the time of each maximum."""

    u: np.ndarray
    a: np.ndarray
    t_u: np.ndarray
    t_a: np.ndarray
    t_off: float


def reference_passage(
    solver: MovingForceSolver, train: Train, speed: float, tail_periods: float
) -> ReferenceMaxima:
    """The moving-force recurrence written out independently of the solver's tables and
    kernel: modal loads and slopes from ``basis.shape``/``basis.slope`` at every axle, the
    static residual from :func:`solver.moving_force.static.influence_nodal`, the state-space step
    with
    :func:`hold_matrices`, a fixed long tail, maxima over the samples."""
    basis = solver.basis
    Lb = basis.bridge.length
    h = 1.0 / (float(basis.frequencies.max()) * solver.settings.samples_per_period)
    dx = speed * h
    n_on = math.floor((train.length + Lb) / dx) + 2
    n_t = n_on + math.ceil(tail_periods / float(basis.frequencies[0]) / h) + 1
    X = dx * np.arange(n_t)[:, None] - train.positions[None, :]  # axle positions (n_t, n_ax)
    step, axle = np.nonzero((X >= -1e-12) & (Lb + 1e-12 >= X))
    xa = np.clip(X[step, axle], 0.0, Lb)
    Pk = train.loads[axle][:, None]
    n_m = basis.n_modes
    F, S = np.zeros((n_t, n_m)), np.zeros((n_t, n_m))
    np.add.at(F, step, Pk * basis.shape(xa))
    np.add.at(S, step, Pk * dx * basis.slope(xa))
    phi_x = basis.shape(solver.x)
    R = np.zeros((n_t, solver.x.size))
    if solver.settings.static_correction:
        G = basis.mesh.interpolate(influence_nodal(basis.mesh, solver.x), xa)  # (n_on, n_p)
        modal = basis.shape(xa) @ (phi_x / basis.omega**2).T
        np.add.at(R, step, Pk * (G - modal))
    Phi, W = (arr[0] for arr in hold_matrices(basis.omega, basis.damping, np.array([h])))
    q = np.zeros((n_t, n_m, 2))
    for n in range(n_t - 1):
        q[n + 1] = (
            np.einsum("mij,mj->mi", Phi, q[n])
            + W[:, 0] * F[n, :, None]
            + W[:, 1] * S[n, :, None]
            + W[:, 2] * F[n + 1, :, None]
            + W[:, 3] * S[n + 1, :, None]
        )
    qdd = F - 2 * basis.damping * basis.omega * q[..., 1] - basis.omega**2 * q[..., 0]
    u = np.abs(q[..., 0] @ phi_x.T + R)
    a = np.abs(qdd @ phi_x.T)
    t = h * np.arange(n_t)
    return ReferenceMaxima(
        u.max(axis=0), a.max(axis=0), t[u.argmax(axis=0)], t[a.argmax(axis=0)], n_on * h
    )


@pytest.mark.parametrize(
    ("spans", "train", "speed"),
    [
        ((L, L), hslm_a(1), 90.0),  # resonant: maxima while the train is on the bridge
        ((L, L), user_train("two axles", [0.0, 3.0], [2e5, 2e5]), 150.0),  # maxima in the tail
        ((L,), hslm_a(4), 80.0),
    ],
)
def test_compiled_kernel_equals_reference_recurrence_with_long_tail(
    spans: tuple[float, ...], train: Train, speed: float
) -> None:
    """``envelopes`` (compiled kernel, adaptive tail, no peak refinement) vs the reference
    recurrence above with a fixed tail of 40 periods of mode 1: the same maxima to
    round-off. The adaptive stop therefore loses nothing; for the two-axle case the test
    checks that maxima do lie in the free vibration. With refinement the maxima can only
    grow, by at most the documented bound 1/cos(π/N) − 1."""
    basis = modes(spans, 0.01)
    x = deck_points(basis.bridge)
    raw = MovingForceSolver(basis, x, SweepSettings(peak_refinement=False))
    U, A = raw.envelopes([train], [speed])
    ref = reference_passage(raw, train, speed, tail_periods=40.0)
    # same arithmetic in a different order: round-off only
    np.testing.assert_allclose(U[0, 0], ref.u, rtol=1e-10, atol=1e-12 * ref.u.max())
    np.testing.assert_allclose(A[0, 0], ref.a, rtol=1e-10, atol=1e-12 * ref.a.max())
    if train.n_axles == 2:
        assert np.sum(ref.t_u > ref.t_off) >= 3 and np.sum(ref.t_a > ref.t_off) >= 3
    Ur, Ar = MovingForceSolver(basis, x).envelopes([train], [speed])
    bound = 1 / math.cos(math.pi / raw.settings.samples_per_period) - 1
    assert np.all(Ur >= U) and np.all(Ar >= A)
    assert np.all(Ur <= U * (1 + bound) + 1e-300) and np.all(Ar <= A * (1 + bound) + 1e-300)


def test_history_starts_at_rest() -> None:
    """Definition of the passage: at t = 0 the bridge is at rest (q = q' = 0)."""
    basis = modes((L,), 0.01)
    h = MovingForceSolver(basis, [L / 2]).history(single(), 50.0)
    # the start-up state is removed by subtracting its free response: zero up to round-off
    assert np.all(np.abs(h.q[:, 0]) <= 1e-12 * np.abs(h.q).max(axis=1))
    assert np.all(np.abs(h.q_dot[:, 0]) <= 1e-12 * np.abs(h.q_dot).max(axis=1))


@pytest.mark.parametrize(("train", "speed"), [(hslm_a(1), 90.0), (hslm_a(4), 80.0)])
def test_envelopes_equal_history_maxima(train: Train, speed: float) -> None:
    """The compiled sweep and the lfilter path evaluate the same recurrence (module
    docstrings): with peak refinement off and a long history tail the maxima agree to
    round-off."""
    basis = modes((L, L), 0.01)
    x = deck_points(basis.bridge)
    solver = MovingForceSolver(basis, x, SweepSettings(peak_refinement=False))
    U, A = solver.envelopes([train], [speed])
    h = solver.history(train, speed, tail_periods=10.0)
    np.testing.assert_allclose(U[0, 0], np.abs(h.displacement).max(axis=1), rtol=1e-9)
    np.testing.assert_allclose(A[0, 0], np.abs(h.acceleration).max(axis=1), rtol=1e-9)


def test_envelopes_do_not_depend_on_the_calls_before() -> None:
    """A solver writes each band's load tables in memory kept from its calls before (larger
    bands, more trains, other values left in it). Reference: the same call on a fresh
    solver, which has none; every envelope the same to the bit, with and without the
    internal forces."""
    basis = modes((L, L), 0.01)
    x = deck_points(basis.bridge)
    for forces in (False, True):
        settings = SweepSettings(internal_forces=forces, max_tail_periods=4.0)
        used = MovingForceSolver(basis, x, settings)
        used.envelopes_all([hslm_a(1), hslm_a(7)], [40.0, 61.0, 95.0])  # slow: long tables
        for trains, speeds in (([hslm_a(4)], [70.0, 88.0]), ([hslm_a(2), hslm_a(9)], [83.0])):
            again = used.envelopes_all(trains, speeds)
            fresh = MovingForceSolver(basis, x, settings).envelopes_all(trains, speeds)
            for a, b in zip(again, fresh, strict=True):
                assert (a is None and b is None) or (a is not None and b is not None)
                if a is not None and b is not None:
                    assert a.tobytes() == b.tobytes()


def _parabola_peak(y: np.ndarray, bound: float) -> float:
    """Largest sample of ``y`` (its first occurrence) raised to the vertex of the parabola
    through it and its two neighbours, capped at ``bound`` times the sample: the peak
    refinement as docs/verification.md defines it, evaluated on a stored history."""
    k = int(np.argmax(y))
    best = float(y[k])
    if k == 0 or k + 1 >= y.size or y[k + 1] < 0:
        return best
    curv = y[k - 1] - 2 * best + y[k + 1]
    if curv >= 0:
        return best
    return best + min(-((y[k + 1] - y[k - 1]) ** 2) / (8 * curv), bound * best)


@pytest.mark.parametrize("n_modes", [3, 4, 5, 9])
def test_refined_envelopes_equal_the_parabola_through_the_history_samples(n_modes: int) -> None:
    """The compiled sweep with peak refinement, internal forces and hogging moments against
    the lfilter histories of the same recurrence (a second implementation in the project):
    each maximum is the largest sample raised to the parabola through its neighbours, for
    the deck displacement and acceleration, the sagging and hogging moments (shears are not
    refined). Three, four, five and nine modes: the blocks of the forced part have loops of
    their own for three and four modes, the free vibration adds the modes four at a time; a
    maximum found in the wrong step of its block would take the wrong neighbours."""
    basis = compute_modes(mesh((L, 25.0), 0.015), n_modes=n_modes)
    settings = SweepSettings(internal_forces=True, max_tail_periods=4.0)
    sol = MovingForceSolver(basis, settings=settings)
    bound = 1 / math.cos(math.pi / settings.samples_per_period) - 1
    for train, v in ((hslm_a(1), 62.0), (hslm_a(7), 91.0)):
        env = sol.envelopes_all([train], [v])
        h = sol.history(train, v, tail_periods=4.0)
        assert env.max_moment is not None and env.min_moment is not None and h.moment is not None
        assert env.max_shear is not None and h.shear is not None
        for got, series in (
            (env.displacement, np.abs(h.displacement)),
            (env.acceleration, np.abs(h.acceleration)),
            (env.max_moment, h.moment),
            (env.min_moment, -h.moment),
        ):
            ref = np.array([_parabola_peak(y, bound) for y in series])
            sign = -1.0 if got is env.min_moment else 1.0
            np.testing.assert_allclose(sign * got[0, 0], ref, rtol=1e-9, atol=1e-9 * ref.max())
        np.testing.assert_allclose(
            env.max_shear[0, 0], np.abs(h.shear).max(axis=1), rtol=1e-9, atol=1e-9
        )


@pytest.mark.parametrize("n_modes", [3, 4, 5])
def test_maxima_in_the_free_vibration_equal_the_history_samples(n_modes: int) -> None:
    """Two axles at 150 m/s, whose deck maxima lie in the free vibration: the compiled sweep
    (peak refinement, internal forces, hogging moments) against the lfilter histories of the
    same recurrence (a second implementation in the project). The kernel takes the free
    vibration in chunks of TAIL steps, each output's chunk at once, while the passage cannot
    end in the chunk, and a maximum raised in a chunk takes its first step from the chunk
    evaluated again; three, four and more than four modes have loops of their own. The deck
    maxima and their parabolas agree to round-off; the force extremes to the 0.1 % that the
    free vibration's stop allows them (module docstring of the kernel, ``_forces_done``)."""
    basis = compute_modes(mesh((L, 25.0), 0.015), n_modes=n_modes)
    settings = SweepSettings(internal_forces=True, max_tail_periods=4.0)
    sol = MovingForceSolver(basis, settings=settings)
    bound = 1 / math.cos(math.pi / settings.samples_per_period) - 1
    train, v = user_train("two axles", [0.0, 3.0], [2e5, 2e5]), 150.0
    env = sol.envelopes_all([train], [v])
    h = sol.history(train, v, tail_periods=4.0)
    t_off = (train.length + basis.bridge.length) / v
    in_tail = h.t[np.argmax(np.abs(h.acceleration), axis=1)] > t_off
    assert (
        np.sum(in_tail) >= 3 and np.sum(h.t[np.argmax(np.abs(h.displacement), axis=1)] > t_off) >= 3
    )
    for got, series in (
        (env.displacement, np.abs(h.displacement)),
        (env.acceleration, np.abs(h.acceleration)),
    ):
        ref = np.array([_parabola_peak(y, bound) for y in series])
        np.testing.assert_allclose(got[0, 0], ref, rtol=1e-9, atol=1e-9 * ref.max())
    assert env.max_moment is not None and env.min_moment is not None and h.moment is not None
    assert env.max_shear is not None and h.shear is not None
    for got, series in ((env.max_moment, h.moment), (env.min_moment, -h.moment)):
        ref = np.array([_parabola_peak(y, bound) for y in series])
        sign = -1.0 if got is env.min_moment else 1.0
        np.testing.assert_allclose(sign * got[0, 0], ref, rtol=0, atol=1e-3 * np.abs(ref).max())
    top = np.abs(h.shear).max(axis=1)
    np.testing.assert_allclose(env.max_shear[0, 0], top, rtol=0, atol=1e-3 * top.max())


# ============================================================================ convergence


def self_convergence(
    basis: ModalBasis, train: Train, speed: float, s0: float, levels: int
) -> np.ndarray:
    """Max error of the acceleration history at the common samples of N = s0 2^k samples per
    period, against N = s0 2^levels, relative to the largest acceleration."""
    x = deck_points(basis.bridge)
    runs = [
        MovingForceSolver(basis, x, SweepSettings(samples_per_period=s0 * 2**k)).history(
            train, speed, tail_periods=1.0
        )
        for k in range(levels + 1)
    ]
    ref = runs[-1].acceleration
    errors = []
    for k, run in enumerate(runs[:-1]):
        fine = ref[:, :: 2 ** (levels - k)]
        n = min(run.acceleration.shape[1], fine.shape[1])
        errors.append(np.abs(run.acceleration[:, :n] - fine[:, :n]).max() / np.abs(ref).max())
    return np.array(errors)


def aligned_speed(basis: ModalBasis, s0: float) -> float:
    """Speed whose front-axle step dx = v / (f_max N) is 0.5 m / 2^k for N = s0 2^k: every
    sample falls on element nodes, supports and axle entries/exits of a single force."""
    return float(basis.frequencies.max()) * s0 * 0.5


def test_passage_hold_is_exact_for_piecewise_cubic_loads() -> None:
    """Clamped–clamped span, single force, samples on the element nodes: the modal load
    φ_j(v t) is cubic in t between samples and C¹ at them (φ = φ' = 0 at clamped ends), so
    the cubic Hermite hold is exact and every sampling gives the same history (round-off)."""
    clamped = Support(k_rotation=math.inf)
    basis = compute_modes(Bridge.uniform([L], EI, MASS, 0.01, supports=(clamped, clamped)))
    err = self_convergence(basis, single(), aligned_speed(basis, 4.0), 4.0, 3)
    assert np.all(err < 1e-10), err  # measured ≤ 1.1e-13


@pytest.mark.xfail(
    strict=True,
    reason="the sampled hold uses one slope per sample: at an axle's entry/exit sample the "
    "one-sided slope P phi'(0 or L) also shapes the load of the interval outside the bridge, "
    "an O(h²) error (observed order 2.0): a known limitation, see docs/verification.md",
)
def test_passage_hold_is_exact_on_a_simply_supported_span() -> None:
    """As the clamped case, on a simply supported span: the load is still cubic between the
    aligned samples (its slope jumps only at the entry and exit samples), so an exact hold
    with one-sided slopes there gives the same history for every sampling."""
    basis = modes((L,), 0.01)
    err = self_convergence(basis, single(), aligned_speed(basis, 4.0), 4.0, 3)
    assert np.all(err < 1e-10), err  # measured 3.4e-2, 9.5e-3, 2.0e-3


def test_passage_self_convergence_order_with_hslm() -> None:
    """HSLM-A1 on 2 × 20 m at 90 m/s, N = 6 … 48 against N = 192: the modal loads have slope
    jumps wherever an axle enters or leaves between samples, where a cubic Hermite hold is
    first-order accurate over one step, so the history converges at order 2 (not the
    hold's order 4 for smooth loads, shown above); the error at the default N = 12 is below
    0.1 % of the peak acceleration."""
    basis = modes((L, L), 0.01)
    err = self_convergence(basis, hslm_a(1), 90.0, 6.0, 5)
    orders = np.log2(err[:-1] / err[1:])
    # N = 6 → 12 is pre-asymptotic (measured 1.40); from N = 12 on: 1.86, 2.20, 2.15
    assert np.all((orders[1:] > 1.5) & (orders[1:] < 2.6)), orders
    assert err[1] < 1e-3, err  # N = 12 (the default)


def test_default_settings_within_half_percent_of_very_fine() -> None:
    """2 × 20 m, HSLM-A1 … A10 at 60 … 105 m/s: the default SweepSettings vs 96 samples per
    period: max deck displacement and acceleration, and every point's envelope relative to
    the deck maximum, within 0.5 % (the target accuracy of the default)."""
    basis = modes((L, L), 0.01)
    x = deck_points(basis.bridge)
    trains = hslm_a_all()
    speeds = [60.0, 75.0, 90.0, 105.0]
    U0, A0 = MovingForceSolver(basis, x).envelopes(trains, speeds)
    U1, A1 = MovingForceSolver(basis, x, SweepSettings(samples_per_period=96)).envelopes(
        trains, speeds
    )
    for coarse, fine in ((U0, U1), (A0, A1)):
        deck = fine.max(axis=2)
        assert np.all(np.abs(coarse.max(axis=2) - deck) <= 5e-3 * deck)  # ≤ 1.1e-4 u, 1.9e-3 a
        assert np.all(np.abs(coarse - fine).max(axis=2) <= 5e-3 * deck)  # ≤ 5.2e-4 u, 4.8e-3 a


# ============================================================================ resonance


@pytest.mark.parametrize(
    ("train", "shift"),
    [
        (user_train("regular", 18.0 * np.arange(20), np.full(20, 2e5), coach_length=18.0), 0.0),
        # the non-periodic power cars and end coaches move the HSLM peak off f1 D by up to
        # 0.35 % (scan at 0.05 m/s steps: A1 90.30, A4 104.77 m/s for f1 D = 90.0, 105.0)
        (hslm_a(1), 0.004),
        (hslm_a(4), 0.004),
    ],
)
def test_peak_acceleration_speed_is_the_resonance_speed(train: Train, shift: float) -> None:
    """20 m simply supported span, sweep 40 … 110 m/s in 2.5 m/s steps with the resonance
    refinement (0.5 m/s steps): the largest deck acceleration occurs at v = f1 D (i = 1)
    and a local maximum at f1 D / 2 (i = 2), within the refinement step (plus the HSLM
    shift)."""
    basis = modes((L,), 0.01)
    res = sweep(basis, [train], np.arange(40.0, 110.01, 2.5))
    assert train.coach_length is not None
    f1D = float(basis.frequencies[0]) * train.coach_length
    ok = res.computed[0]
    v = res.speeds[ok]
    acc = res.max_acceleration[0][ok].max(axis=1)
    fine_step = 2.5 / 5
    tol = fine_step + shift * f1D
    assert abs(v[np.argmax(acc)] - f1D) <= tol
    local = [v[i] for i in range(1, v.size - 1) if acc[i] >= acc[i - 1] and acc[i] >= acc[i + 1]]
    assert min(abs(vi - f1D / 2) for vi in local) <= tol
    assert acc.max() > 3 * acc[np.argmin(np.abs(v - f1D / 2))]  # i = 1 dominates


# ============================================================================ static residual


def test_static_correction_recovers_the_full_static_deflection() -> None:
    """Very slow HSLM-A1 (0.2 m/s, α = v / (2 f1 L) = 0.002) on 2 × 20 m with ONE mode: with
    the static residual the maximum deflections equal the static envelope of the full FE
    model (:func:`solver.moving_force.static.static_train_envelope`); without it they do not (the
    antisymmetric mode 1 alone misses the symmetric part of the deflection)."""
    basis = compute_modes(mesh((L, L), 0.01), n_modes=1)
    x = deck_points(basis.bridge)
    train, v = hslm_a(1), 0.2
    static = static_train_envelope(basis.mesh, x, train, dx=0.01).max_abs
    U_on, _ = MovingForceSolver(basis, x).envelopes([train], [v])
    off = SweepSettings(static_correction=False)
    U_off, _ = MovingForceSolver(basis, x, off).envelopes([train], [v])
    scale = static.max()
    # the dynamic part is of order α = 2e-3 (quasi-static limit); measured 4.0e-6
    np.testing.assert_allclose(U_on[0, 0], static, atol=1e-3 * scale)
    assert np.abs(U_off[0, 0] - static).max() > 0.3 * scale  # measured 0.52


# ============================================================================ full FE reference


DT_REFERENCE = 1e-4  # [s]: ω dt = 0.13 for the 200 Hz modes, period error (ω dt)²/12 ≈ 0.13 %
F_LIKE_FOR_LIKE = 200.0  # [Hz]: the modal solver's cut-off for the like-for-like acceleration


@dataclass(frozen=True)
class DirectMaxima:
    """Per deck point: max |u|, max |a| of the full model, max |a| of its lowest n modes for
    n = (default cut-off, 200 Hz), and max over time of |a − a_lowest| (truncated part)."""

    u: np.ndarray
    a: np.ndarray
    a_lowest: np.ndarray  # (2, n_points)
    truncated: np.ndarray  # (2, n_points)


@cache
def direct_maxima(spans: tuple[float, ...], number: int, speed: float, dt: float) -> DirectMaxima:
    basis_default, basis_200 = modes(spans, 0.01), modes(spans, 0.01, F_LIKE_FOR_LIKE)
    x = deck_points(basis_default.bridge)
    r = direct_moving_force(
        mesh(spans, 0.01),
        hslm_a(number),
        speed,
        dt,
        x,
        tail_periods=2.0,
        mode_counts=(basis_default.n_modes, basis_200.n_modes),
    )
    low = r.acceleration_lowest_modes
    return DirectMaxima(
        r.max_abs_displacement,
        r.max_abs_acceleration,
        np.abs(low).max(axis=2),
        np.abs(r.acceleration[None] - low).max(axis=2),
    )


@cache
def modal_maxima(
    spans: tuple[float, ...], number: int, speed: float, f_max: float | None
) -> tuple[np.ndarray, np.ndarray]:
    basis = modes(spans, 0.01, f_max)
    U, A = MovingForceSolver(basis, deck_points(basis.bridge)).envelopes([hslm_a(number)], [speed])
    return U[0, 0], A[0, 0]


CASES = [
    # (spans, HSLM-A number, speed [m/s]): f1 = 5.0 Hz for both bridges
    ((L,), 1, 90.0),  # resonant, f1 D = 5.0 × 18
    ((L,), 1, 75.0),  # non-resonant
    ((L,), 4, 105.0),  # resonant, f1 D = 5.0 × 21
    ((L,), 4, 95.0),  # non-resonant
    ((L, L), 1, 90.0),
    ((L, L), 1, 75.0),
    ((L, L), 4, 105.0),
    ((L, L), 4, 95.0),
]


def midspan_index(spans: tuple[float, ...]) -> int:
    return int(np.argmin(np.abs(deck_points(Bridge.uniform(list(spans), EI, MASS, 0.01)) - L / 2)))


@pytest.mark.slow
@pytest.mark.parametrize(("spans", "number", "speed"), CASES)
def test_modal_solver_equals_full_fe_direct_integration(
    spans: tuple[float, ...], number: int, speed: float
) -> None:
    """Modal solver vs Newmark on the full FE model (all DOFs, modal damping ζ = 1 % in every
    mode, Δt = 0.1 ms), HSLM-A1/A4 at resonant and non-resonant speeds: max displacement at
    midspan and over the deck, both with 200 Hz and with the default cut-off (static
    residual added); max acceleration like for like, i.e. the modal solver with modes up to
    200 Hz against the part of the full-model acceleration carried by the same modes; and
    the default cut-off's acceleration against the full model's, within what the truncated
    modes carry (one reference passage serves both: it is the test's cost)."""
    ref = direct_maxima(spans, number, speed, DT_REFERENCE)
    mid = midspan_index(spans)
    U200, A200 = modal_maxima(spans, number, speed, F_LIKE_FOR_LIKE)
    U30, A30 = modal_maxima(spans, number, speed, None)
    u_deck, a200_deck = ref.u.max(), ref.a_lowest[1].max()
    # Newmark error ∝ Δt² (test_direct_reference_converges_in_dt); measured ≤ 1.1e-5
    np.testing.assert_allclose(U200, ref.u, rtol=0, atol=1e-4 * u_deck)
    assert U200[mid] == pytest.approx(ref.u[mid], rel=1e-4)
    # the static residual covers the truncated modes quasi-statically only: their dynamic
    # amplification, of order (f_load / f_cut)², is missed; measured ≤ 5.3e-4
    np.testing.assert_allclose(U30, ref.u, rtol=0, atol=2e-3 * u_deck)
    # Newmark period error (ω Δt)²/12 up to 0.13 % at 200 Hz and phase drift of the 5 Hz
    # build-up; measured ≤ 3.2e-3, falling ~3.6× per halving of Δt
    np.testing.assert_allclose(A200, ref.a_lowest[1], rtol=0, atol=5e-3 * a200_deck)
    assert A200[mid] == pytest.approx(ref.a_lowest[1][mid], rel=5e-3)
    # default cut-off against the same few modes of the full model: the default sampling
    # (12 per period of the highest retained mode, O(h²) hold error at axle entries and
    # exits) is within 0.5 % at the deck maximum (measured ≤ 6.2e-4) but up to 0.56 % of it
    # at x = 2 m on the 20 m span at 75 m/s (0.03 % with 24 samples per period)
    a30_deck = ref.a_lowest[0].max()
    assert A30.max() == pytest.approx(a30_deck, rel=5e-3)
    assert A30[mid] == pytest.approx(ref.a_lowest[0][mid], rel=5e-3)
    np.testing.assert_allclose(A30, ref.a_lowest[0], rtol=0, atol=1e-2 * a30_deck)
    # full-model acceleration (every FE mode) against the default cut-off: the difference
    # of the maxima is bounded by the largest contribution of the truncated modes,
    # max_t |a_full − a_lowest| (triangle inequality), plus the 0.5 % like-for-like
    # tolerance above. At resonance the truncated modes add ≤ 12 % to the peak; off
    # resonance, where the peak is small, the axle entries and exits (slope jumps of the
    # modal loads, contributions decaying only as 1/j with the mode number) make them large.
    slack = 5e-3 * ref.a.max()
    assert np.all(np.abs(A30 - ref.a) <= ref.truncated[0] + slack)
    if speed in (90.0, 105.0):  # resonant: the retained modes carry the peak
        assert ref.truncated[0].max() <= 0.15 * ref.a.max()  # measured 2.6 … 11.9 %


@pytest.mark.slow
def test_direct_reference_converges_in_dt() -> None:
    """Halving Δt from 0.2 ms to 0.1 ms divides the direct-vs-modal (200 Hz) difference by
    about 4 (observed order 2 of the average-acceleration rule): the difference is the
    reference's own time-discretisation error, and at 0.1 ms it is a third of the change."""
    spans, number, speed = (L,), 1, 75.0  # the case with the largest acceleration difference
    U200, A200 = modal_maxima(spans, number, speed, F_LIKE_FOR_LIKE)
    coarse = direct_maxima(spans, number, speed, 2 * DT_REFERENCE)
    fine = direct_maxima(spans, number, speed, DT_REFERENCE)
    for modal, c, f in ((U200, coarse.u, fine.u), (A200, coarse.a_lowest[1], fine.a_lowest[1])):
        order = math.log2(np.abs(modal - c).max() / np.abs(modal - f).max())
        assert 1.6 < order < 2.5, order  # measured 1.96 (displacement), 1.86 (acceleration)


def test_direct_load_history_is_the_consistent_load_vector() -> None:
    """The batched loads of the reference equal ``BridgeMesh.load_vector`` of the axles on
    the deck, step by step (block boundaries included)."""
    m2 = mesh((L, L), 0.01)
    train, v, dt = hslm_a(1), 90.0, 2e-4
    load_at = _load_history(m2, train, v, dt, block=64)
    for i in (0, 1, 63, 64, 65, 500, 4095, 20000, 30000):
        x = v * dt * i - train.positions
        on = (x >= 0.0) & (x <= 2 * L)
        expected = m2.load_vector(x[on], train.loads[on])
        np.testing.assert_allclose(load_at(i), expected, rtol=1e-13, atol=1e-9)


def test_direct_free_vibration_damping_matches_the_modal_ratio() -> None:
    """C = M Φ diag(2ζω) Φᵀ M gives every mode exactly the ratio ζ: ΦᵀCΦ = diag(2ζω)."""
    m1 = mesh((L,), 0.01)
    M, K = m1.M.toarray(), m1.K.toarray()
    w2, phi = sla.eigh(K, M)
    C = modal_damping_matrix(M, np.sqrt(w2), phi, 0.03)
    np.testing.assert_allclose(
        phi.T @ C @ phi, np.diag(0.06 * np.sqrt(w2)), atol=1e-9 * 0.06 * np.sqrt(w2).max()
    )


def test_progress_starts_at_zero_and_counts_every_passage() -> None:
    """The sweep's progress callback: first ``(0, total)`` before any passage (a progress bar
    then times the first band too, which compiles the kernel on a first run), then the
    passages done, never fewer than before, up to the final total: every computed passage,
    the refinement's included."""
    basis = modes((20.0,), 0.01)
    calls: list[tuple[int, int]] = []
    res = sweep(
        basis,
        [hslm_a(1), hslm_a(4)],
        np.arange(250.0, 330.0, 10.0) / 3.6,
        progress=lambda d, n: calls.append((d, n)),
    )
    assert calls[0] == (0, 2 * 8)
    assert all(b[0] >= a[0] for a, b in pairwise(calls))
    assert calls[-1][0] == calls[-1][1] == int(res.computed.sum())
