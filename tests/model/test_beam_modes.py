"""Hermite beam element, bridge mesh and modal analysis against closed forms and invariants.

References: Euler–Bernoulli beam theory (e.g. Clough & Penzien, *Dynamics of Structures*,
ch. 18; Blevins, *Formulas for Natural Frequency and Mode Shape*, Table 8-1): the natural
frequencies of a uniform beam are ``f = (λ L)² / (2 π L²) √(EI/m)`` with ``λ L = n π``
(pinned–pinned), the roots of ``tan λL = tanh λL`` (clamped–pinned: 3.9266, 7.0686, …) and of
``cos λL cosh λL = 1`` (clamped–clamped: 4.7300, 7.8532, …). The roots are found here by
bracketing the transcendental equations, independently of the finite-element code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from solver.model.beam import beam_consistent_mass, beam_stiffness, hermite_shape
from solver.model.bridge import Bridge, Segment, Span, Support, mesh_bridge
from solver.moving_force.modal import compute_modes

EI = 2.4317e10  # [N m²] benchmark deck of the moving-force tests (f1 = 5 Hz on 20 m)
MASS = 15000.0  # [kg/m]
L = 20.0  # [m]


def beam_frequency(lam_L: float, length: float = L) -> float:
    """Euler–Bernoulli frequency [Hz] for the eigenvalue parameter ``λ L`` [-]."""
    return lam_L**2 / (2.0 * math.pi * length**2) * math.sqrt(EI / MASS)


def roots(equation, offset: float, width: float, n: int) -> list[float]:  # type: ignore[no-untyped-def]
    """First ``n`` roots of ``equation(z) = 0``, one in each ``(k π + offset, … + width)``."""
    return [
        brentq(equation, k * math.pi + offset + 1e-9, k * math.pi + offset + width - 1e-9)
        for k in range(1, n + 1)
    ]


# tan λL = tanh λL: tan rises from 0 to +inf on (k π, k π + π/2) and crosses tanh ≈ 1 once
CLAMPED_PINNED = roots(lambda z: math.tan(z) - math.tanh(z), 0.0, math.pi / 2, 3)
# cos λL cosh λL = 1: the left side changes sign between k π and (k + 1) π
CLAMPED_CLAMPED = roots(lambda z: math.cos(z) * math.cosh(z) - 1.0, 0.0, math.pi, 3)


def test_transcendental_roots_match_the_tabulated_values() -> None:
    """Blevins Table 8-1: λL = 3.9266 (clamped–pinned) and 4.7300 (clamped–clamped)."""
    assert CLAMPED_PINNED[0] == pytest.approx(3.9266, abs=1e-4)
    assert CLAMPED_CLAMPED[0] == pytest.approx(4.7300, abs=1e-4)


# ----------------------------------------------------------------------------- element


@pytest.mark.parametrize("h", [0.37, 1.0, 2.5])
def test_element_matrices_symmetric_and_rigid_body_invariants(h: float) -> None:
    """Invariants of the exact Hermite integrals: symmetry; rigid translation has mass m h
    and no strain energy; rigid rotation about the centre has inertia m h³/12 and no strain
    energy; a unit constant curvature (w = x²/2) stores EI h (∫ EI κ² dx)."""
    K = beam_stiffness(EI, h)
    M = beam_consistent_mass(MASS, h)
    np.testing.assert_allclose(K, K.T, rtol=0, atol=0)
    np.testing.assert_allclose(M, M.T, rtol=0, atol=0)
    translation = np.array([1.0, 0.0, 1.0, 0.0])
    rotation = np.array([-h / 2, 1.0, h / 2, 1.0])  # w = x - h/2, theta = 1
    curvature = np.array([0.0, 0.0, h**2 / 2, h])  # w = x²/2, theta = x
    scale_K = np.abs(K).max()
    # round-off of a 4 × 4 product, relative to the largest entry
    np.testing.assert_allclose(K @ translation, 0.0, atol=1e-13 * scale_K)
    np.testing.assert_allclose(K @ rotation, 0.0, atol=1e-13 * scale_K * h)
    assert translation @ M @ translation == pytest.approx(MASS * h, rel=1e-14)
    assert rotation @ M @ rotation == pytest.approx(MASS * h**3 / 12, rel=1e-13)
    assert curvature @ K @ curvature == pytest.approx(EI * h, rel=1e-13)
    # positive semi-definite stiffness with exactly the two rigid-body modes in its null space
    eig = np.linalg.eigvalsh(K)
    assert np.sum(np.abs(eig) < 1e-10 * eig.max()) == 2
    assert np.all(np.linalg.eigvalsh(M) > 0)


def test_hermite_shape_functions_interpolate_nodal_values_and_derivatives() -> None:
    """Definition of the Hermite basis: N(0) = [1, 0, 0, 0], N(1) = [0, 0, 1, 0], slopes
    N'(0) = [0, 1, 0, 0], N'(1) = [0, 0, 0, 1]; the functions reproduce any cubic exactly."""
    h = 1.7
    ends = np.array([0.0, 1.0])
    np.testing.assert_allclose(hermite_shape(ends, h, 0), [[1, 0, 0, 0], [0, 0, 1, 0]], atol=1e-15)
    np.testing.assert_allclose(hermite_shape(ends, h, 1), [[0, 1, 0, 0], [0, 0, 0, 1]], atol=1e-15)
    xi = np.linspace(0.0, 1.0, 7)
    x = xi * h
    c = np.array([0.3, -1.1, 0.7, 0.45])  # w = c0 + c1 x + c2 x² + c3 x³
    w = lambda s: c[0] + c[1] * s + c[2] * s**2 + c[3] * s**3  # noqa: E731
    dw = lambda s: c[1] + 2 * c[2] * s + 3 * c[3] * s**2  # noqa: E731
    nodal = np.array([w(0.0), dw(0.0), w(h), dw(h)])
    np.testing.assert_allclose(hermite_shape(xi, h, 0) @ nodal, w(x), rtol=1e-13)
    np.testing.assert_allclose(hermite_shape(xi, h, 1) @ nodal, dw(x), rtol=1e-13)
    np.testing.assert_allclose(hermite_shape(xi, h, 2) @ nodal, 2 * c[2] + 6 * c[3] * x, rtol=1e-12)
    with pytest.raises(ValueError, match="derivative"):
        hermite_shape(xi, h, 3)


def test_assembled_mass_of_a_free_bridge_is_the_total_mass() -> None:
    """Global invariant: with soft springs instead of pins every DOF is free, and the rigid
    translation v (w = 1, theta = 0) has v^T M v = sum(m_i L_i); the beam stiffness
    annihilates it (only the end springs act: v^T K v = 2 k). Two spans of different mass
    per length in series (each span its own free beam)."""
    k_soft = 1.0  # [N/m]: keeps every DOF free; tiny against the beam stiffness
    spans = (Span.uniform(20.0, EI, MASS), Span.uniform(15.0, 2 * EI, 2 * MASS))
    supports = tuple(Support(k_vertical=k_soft) for _ in range(3))
    bridge = Bridge(spans, 0.01, continuous=False, supports=supports)
    mesh = mesh_bridge(bridge)
    assert mesh.free_dofs.size == mesh.n_dof
    v = np.zeros(mesh.n_dof)
    v[0::2] = 1.0
    assert v @ (mesh.M @ v) == pytest.approx(20.0 * MASS + 15.0 * 2 * MASS, rel=1e-13)
    # four span ends, one spring each; the beam part is exactly zero up to round-off of the
    # 12 EI / h³ terms (~1e12 N/m) that cancel
    assert v @ (mesh.K @ v) == pytest.approx(4 * k_soft, abs=1e-3)
    np.testing.assert_allclose((mesh.K - mesh.K.T).toarray(), 0.0, atol=0)
    np.testing.assert_allclose((mesh.M - mesh.M.T).toarray(), 0.0, atol=0)


def test_inner_support_spring_of_a_continuous_bridge_counts_once() -> None:
    """Rigid translation of a continuous two-span beam on three vertical springs k: the beam
    stiffness annihilates it, so v^T K v = 3 k (each bearing once)."""
    k = 1e9  # [N/m]
    bridge = Bridge.uniform(
        [L, L], EI, MASS, 0.01, supports=tuple(Support(k_vertical=k) for _ in range(3))
    )
    mesh = mesh_bridge(bridge)
    v = np.zeros(mesh.n_dof)
    v[0::2] = 1.0
    assert v @ (mesh.K @ v) == pytest.approx(3 * k, rel=1e-9)  # found 4 k


# ----------------------------------------------------------------------------- frequencies


def test_simply_supported_frequencies_match_closed_form() -> None:
    """f_n = (n² π / 2 L²) √(EI/m), n = 1..5 (Euler–Bernoulli, pinned–pinned)."""
    basis = compute_modes(Bridge.uniform([L], EI, MASS, 0.01, element_length=0.5), n_modes=5)
    expected = [beam_frequency(n * math.pi) for n in range(1, 6)]
    assert expected[0] == pytest.approx(5.0, rel=1e-3)  # the benchmark is tuned to f1 = 5 Hz
    # Hermite cubic, h = 0.5 m: relative error ≈ (n π h / L)⁴ / 1440 (O(h⁴), see the order
    # test below), 1.65e-5 for mode 5 (measured 1.64e-5)
    np.testing.assert_allclose(basis.frequencies, expected, rtol=2e-5)


def test_two_equal_continuous_spans_match_closed_form() -> None:
    """Two equal continuous spans: the antisymmetric modes are the simply supported ones of
    one span (zero moment at the middle support), the symmetric ones the clamped–pinned
    modes (zero slope there), λL from tan λL = tanh λL."""
    bridge = Bridge.uniform([L, L], EI, MASS, 0.01, element_length=0.5)
    basis = compute_modes(bridge, n_modes=6)
    anti = [beam_frequency(n * math.pi) for n in range(1, 4)]
    sym = [beam_frequency(z) for z in CLAMPED_PINNED]
    expected = np.sort(np.concatenate((anti, sym)))
    # O(h⁴) discretisation error as above, largest for the highest mode (λL = 3π)
    np.testing.assert_allclose(basis.frequencies, expected, rtol=2e-5)
    # mode 1 antisymmetric, mode 2 symmetric about the middle support
    x = np.linspace(0.0, L, 9)
    s1, s2 = basis.shape(x)[:, 0], basis.shape(2 * L - x)[:, 0]
    np.testing.assert_allclose(s1, -s2, atol=1e-9 * np.abs(s1).max())
    t1, t2 = basis.shape(x)[:, 1], basis.shape(2 * L - x)[:, 1]
    np.testing.assert_allclose(t1, t2, atol=1e-9 * np.abs(t1).max())


def test_frequency_error_converges_at_fourth_order_under_h_refinement() -> None:
    """Hermite cubic elements with consistent mass: eigenvalue error O(h⁴) (Strang & Fix,
    *An Analysis of the Finite Element Method*, §6.3: error O(h^{2(k+1-m)}) with k = 3,
    m = 2). Mode 5 of a simply supported span, 10 / 20 / 40 / 80 elements; the errors stay
    far above round-off (smallest ≈ 1e-8 relative)."""
    exact = beam_frequency(5 * math.pi)
    errors = []
    for h in (2.0, 1.0, 0.5, 0.25):
        f5 = compute_modes(Bridge.uniform([L], EI, MASS, 0.0, element_length=h), n_modes=5)
        errors.append(abs(f5.frequencies[4] - exact) / exact)
    err = np.array(errors)
    assert err[-1] > 1e-10  # not at round-off, so the ratios measure the discretisation
    orders = np.log2(err[:-1] / err[1:])
    assert np.all((orders > 3.5) & (orders < 4.5)), orders
    assert np.all(np.diff(err) < 0)  # the Rayleigh–Ritz bound: monotone from above
    f_coarse = compute_modes(Bridge.uniform([L], EI, MASS, 0.0, element_length=2.0), n_modes=5)
    assert f_coarse.frequencies[4] > exact


def test_support_springs_reproduce_pinned_and_clamped_limits() -> None:
    """A very stiff vertical spring → the pinned frequencies (n π); rotational springs at
    both ends → the clamped–clamped closed form (λL = 4.7300, cos λL cosh λL = 1);
    ``k_rotation = inf`` removes the rotation and gives the same limit."""
    k_ref = 48 * EI / L**3  # midspan bending stiffness of the span [N/m]
    stiff_v = Support(k_vertical=1e7 * k_ref)
    b_v = Bridge.uniform([L], EI, MASS, 0.01, supports=(stiff_v, stiff_v), element_length=0.5)
    pinned = [beam_frequency(n * math.pi) for n in range(1, 4)]
    # the spring flexibility adds ~1/(1e7) relative; discretisation ≤ 1e-6
    np.testing.assert_allclose(compute_modes(b_v, n_modes=3).frequencies, pinned, rtol=1e-5)

    clamped = [beam_frequency(z) for z in CLAMPED_CLAMPED]
    b_inf = Bridge.uniform(
        [L], EI, MASS, 0.01, supports=(Support(k_rotation=math.inf),) * 2, element_length=0.5
    )
    np.testing.assert_allclose(compute_modes(b_inf, n_modes=3).frequencies, clamped, rtol=1e-5)
    k_theta = 1e8 * EI / L  # rotational spring 1e8 times the span's rotational stiffness
    b_k = Bridge.uniform(
        [L], EI, MASS, 0.01, supports=(Support(k_rotation=k_theta),) * 2, element_length=0.5
    )
    # end flexibility 1e-8 relative; discretisation as above
    np.testing.assert_allclose(compute_modes(b_k, n_modes=3).frequencies, clamped, rtol=1e-5)
    # a finite spring lies strictly between the two limits
    b_mid = Bridge.uniform([L], EI, MASS, 0.01, supports=(Support(k_rotation=EI / L),) * 2)
    f_mid = compute_modes(b_mid, n_modes=1).frequencies[0]
    assert pinned[0] < f_mid < clamped[0]


def test_piecewise_segments() -> None:
    """Segments: a span of two equal segments is the uniform span (same mesh, same
    frequencies to round-off); a stiffer segment raises f1 (Rayleigh quotient monotone in EI);
    a heavier one lowers it."""
    uniform = compute_modes(Bridge.uniform([L], EI, MASS, 0.01), n_modes=4)
    halves = Span((Segment(L / 2, EI, MASS), Segment(L / 2, EI, MASS)))
    split = compute_modes(Bridge((halves,), 0.01), n_modes=4)
    np.testing.assert_allclose(split.frequencies, uniform.frequencies, rtol=1e-12)
    stiff = Span((Segment(L / 2, EI, MASS), Segment(L / 2, 2 * EI, MASS)))
    heavy = Span((Segment(L / 2, EI, MASS), Segment(L / 2, EI, 2 * MASS)))
    f_stiff = compute_modes(Bridge((stiff,), 0.01), n_modes=1).frequencies[0]
    f_heavy = compute_modes(Bridge((heavy,), 0.01), n_modes=1).frequencies[0]
    f1 = uniform.frequencies[0]
    assert f1 < f_stiff < math.sqrt(2) * f1
    assert f1 / math.sqrt(2) < f_heavy < f1


def test_simply_supported_spans_in_series_are_uncoupled() -> None:
    """``continuous=False``: two spans of 20 m and 13 m have the union of the two simply
    supported spectra (no two frequencies within 5 %), and each mode lives on one span."""
    bridge = Bridge.uniform([20.0, 13.0], EI, MASS, 0.01, continuous=False, element_length=0.5)
    basis = compute_modes(bridge, n_modes=6)
    expected = np.sort(
        [beam_frequency(n * math.pi, Ls) for n in range(1, 5) for Ls in (20.0, 13.0)]
    )[:6]
    # discretisation as above; the 13 m span has the coarser relative mesh
    np.testing.assert_allclose(basis.frequencies, expected, rtol=2e-5)
    x1 = np.linspace(0.0, 20.0, 11)
    x2 = np.linspace(20.0 + 1e-9, 33.0, 11)
    for j in range(basis.n_modes):
        on1, on2 = np.abs(basis.shape(x1)[:, j]).max(), np.abs(basis.shape(x2)[:, j]).max()
        assert min(on1, on2) < 1e-9 * max(on1, on2)


# ----------------------------------------------------------------------------- shapes


def test_modes_are_mass_normalised() -> None:
    """phi^T M phi = I and phi^T K phi = diag(omega²) on the free DOFs (definition)."""
    bridge = Bridge.uniform([L, 1.3 * L], EI, MASS, 0.01)
    basis = compute_modes(bridge, f_max=200.0)
    mesh = basis.mesh
    phi = basis.nodal_shapes[mesh.free_dofs]
    np.testing.assert_allclose(phi.T @ (mesh.M @ phi), np.eye(basis.n_modes), atol=1e-10)
    np.testing.assert_allclose(phi.T @ (mesh.K @ phi), np.diag(basis.omega**2), rtol=1e-9,
                               atol=1e-9 * basis.omega.max() ** 2)  # fmt: skip
    # rigid supports carry zero displacement; the sign convention makes the largest nodal
    # displacement positive
    np.testing.assert_allclose(basis.shape(bridge.support_positions), 0.0, atol=1e-14)
    w = basis.nodal_shapes[0::2]
    assert np.all(w[np.argmax(np.abs(w), axis=0), np.arange(basis.n_modes)] > 0)


def test_shape_slope_curvature_consistent_with_finite_differences() -> None:
    """Central differences of ``shape`` reproduce ``slope`` (O(d²) with d = 1e-4 m) and of
    ``slope`` reproduce ``curvature``, at arbitrary points inside elements; the slope is
    continuous across element nodes (C¹ Hermite field)."""
    basis = compute_modes(Bridge.uniform([L, L], EI, MASS, 0.01), f_max=100.0)
    x = np.array([0.37, 3.14159, 9.71, 17.2, 23.456, 33.3])  # not on nodes (1 m elements)
    d = 1e-4
    fd_slope = (basis.shape(x + d) - basis.shape(x - d)) / (2 * d)
    fd_curv = (basis.slope(x + d) - basis.slope(x - d)) / (2 * d)
    s_scale = np.abs(basis.slope(x)).max()
    c_scale = np.abs(basis.curvature(x)).max()
    # truncation error d² w'''/6 ≈ 1e-8 d relative for these modes; round-off ε/d ≈ 1e-12
    np.testing.assert_allclose(fd_slope, basis.slope(x), atol=1e-7 * s_scale)
    np.testing.assert_allclose(fd_curv, basis.curvature(x), atol=1e-7 * c_scale)
    nodes = np.array([5.0, 12.0, 20.0, 31.0])
    left = basis.slope(nodes - 1e-10)
    right = basis.slope(nodes + 1e-10)
    np.testing.assert_allclose(left, right, atol=1e-7 * s_scale)
