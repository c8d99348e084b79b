"""Static responses against closed-form beam formulas."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from solver.eurocode.en1991_2 import LoadModel71
from solver.model.bridge import Bridge, mesh_bridge
from solver.model.trains import hslm_a, user_train
from solver.moving_force.static import (
    influence_nodal,
    interp_rows,
    lm71_envelope,
    lm71_extremes,
    static_train_envelope,
)

EI = 2.4317e10
L = 20.0


def ss_midspan_influence(a: float) -> float:
    """Deflection at midspan of a simply supported beam for a unit load at ``a`` [m/N]."""
    a = min(a, L - a)
    return a * (3 * L**2 - 4 * a**2) / (48 * EI)


def test_influence_line_simply_supported_closed_form() -> None:
    """Influence line of the midspan deflection vs the elastic-beam formula a(3L²-4a²)/(48EI)."""
    mesh = mesh_bridge(Bridge.uniform([L], EI, 15000.0, 0.0))
    G = influence_nodal(mesh, [L / 2])
    a = np.linspace(0.0, L, 41)
    got = mesh.interpolate(G, a)[:, 0]
    want = np.array([ss_midspan_influence(v) for v in a])
    # Hermite elements are exact for point loads at nodes and cubic in between
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-18)


def test_two_span_point_load_deflection() -> None:
    """Two equal continuous spans, load P at midspan of span 1: w = 23 P L³ / (1536 EI)."""
    mesh = mesh_bridge(Bridge.uniform([L, L], EI, 15000.0, 0.0))
    G = influence_nodal(mesh, [L / 2])
    w = mesh.interpolate(G, [L / 2])[0, 0]
    assert w == pytest.approx(23 * L**3 / (1536 * EI), rel=1e-9)


def test_lm71_simply_supported_midspan() -> None:
    """LM71 at midspan of a 20 m simply supported span: four 250 kN loads plus 80 kN/m
    beyond 3.2 m from the centre, summed with the closed-form influence line."""
    mesh = mesh_bridge(Bridge.uniform([L], EI, 15000.0, 0.0))
    env = lm71_envelope(mesh, [L / 2], LoadModel71(alpha=1.0))
    point = sum(250e3 * ss_midspan_influence(L / 2 + e) for e in (-2.4, -0.8, 0.8, 2.4))
    udl = 2 * 80e3 * quad(ss_midspan_influence, 0.0, L / 2 - 3.2)[0]
    # the optimum position is on the 5 cm search grid; the UDL integral is a trapezoid rule
    # on that grid (error O(dx²), 1.6e-6 measured), hence 1e-5
    assert env.down[0] == pytest.approx(point + udl, rel=1e-5)
    assert env.up[0] == 0.0  # a simply supported span never deflects upward under gravity loads


def test_lm71_alpha_scales_linearly() -> None:
    """α multiplies every LM71 load, so the deflection scales with α (linearity)."""
    mesh = mesh_bridge(Bridge.uniform([L, 25.0], EI, 15000.0, 0.0))
    x = np.linspace(0, 45, 19)
    e1 = lm71_envelope(mesh, x, LoadModel71(alpha=1.0))
    e2 = lm71_envelope(mesh, x, LoadModel71(alpha=1.33))
    np.testing.assert_allclose(e2.down, 1.33 * e1.down, rtol=1e-12)


def test_lm71_continuous_uses_unfavourable_parts() -> None:
    """On two spans the distributed load is placed only on the loaded span for the sagging
    deflection: the result equals a brute-force search over placements of the UDL on either
    span (second method: closed-form influence integral over each span)."""
    mesh = mesh_bridge(Bridge.uniform([L, L], EI, 15000.0, 0.0))
    xp = 0.42 * L
    G = influence_nodal(mesh, [xp])
    xg = np.linspace(0.0, 2 * L, 4001)
    I = mesh.interpolate(G, xg)[:, 0]  # noqa: E741
    env = lm71_envelope(mesh, [xp], LoadModel71())
    best = -np.inf
    for c in np.arange(-2.4, 2 * L + 2.4, 0.05):
        pts = sum(
            250e3 * np.interp(c + e, xg, I, left=0.0, right=0.0) for e in (-2.4, -0.8, 0.8, 2.4)
        )
        outside = (np.abs(xg - c) >= 3.2) & (I > 0)
        udl = 80e3 * np.trapezoid(np.where(outside, I, 0.0), xg)
        best = max(best, pts + udl)
    # both search the centre on the same 5 cm grid; trapezoid quadrature differs at 1e-5
    assert env.down[0] == pytest.approx(best, rel=1e-4)


def test_static_train_envelope_is_brute_force_maximum() -> None:
    """HSLM-A1 static midspan deflection = max over front positions of Σ P_k I(x_k) with the
    closed-form influence line (independent superposition)."""
    mesh = mesh_bridge(Bridge.uniform([L], EI, 15000.0, 0.0))
    train = hslm_a(1)
    env = static_train_envelope(mesh, [L / 2], train, dx=0.01)
    best = 0.0
    for s in np.arange(0.0, train.length + L, 0.01):
        xk = s - train.positions
        on = (xk >= 0) & (xk <= L)
        best = max(
            best,
            sum(P * ss_midspan_influence(x) for P, x in zip(train.loads[on], xk[on], strict=False)),
        )
    assert env.down[0] == pytest.approx(best, rel=1e-9)


def test_single_axle_static_envelope() -> None:
    """One axle P: the static midspan maximum is P L³ / (48 EI)."""
    mesh = mesh_bridge(Bridge.uniform([L], EI, 15000.0, 0.0))
    env = static_train_envelope(mesh, [L / 2], user_train("one", [0.0], [1e5]), dx=0.1)
    assert env.max_abs[0] == pytest.approx(1e5 * L**3 / (48 * EI), rel=1e-9)


def test_interp_rows_is_numpy_interp_row_by_row() -> None:
    """Reference: ``np.interp(x, xp, row, left=0, right=0)`` of each row — the same values to
    the last bit, on a grid with a jump resolved by two samples a hair apart, at the ends
    and outside them."""
    rng = np.random.default_rng(1)
    xp = np.unique(np.concatenate((np.linspace(0.0, 40.0, 801), [10.0 - 1e-7, 20.0 - 1e-7])))
    fp = rng.standard_normal((43, xp.size))
    x = np.concatenate((np.arange(-5.0, 45.0, 0.05), xp, [40.0, 0.0, -1e-12, 40.0 + 1e-12]))
    ref = np.array([np.interp(x, xp, row, left=0.0, right=0.0) for row in fp])
    assert np.array_equal(interp_rows(x, xp, fp), ref)


def test_lm71_extremes_of_negated_lines_are_negated_to_the_bit() -> None:
    """The smallest effect of LM71 on lines ``I`` is minus its largest effect on ``-I``
    (reference: the same search on the negated lines, evaluated directly), to the last bit
    and the sign of a zero: ``lm71_extremes`` forms the point loads' sums once and takes
    those of the negative lines as ``0.0 -`` them, exact because interpolation and sums
    round symmetrically."""
    rng = np.random.default_rng(7)
    xg = np.linspace(0.0, 45.0, 901)
    lines = rng.standard_normal((12, xg.size)) * 1e-6
    lines[3] = 0.0  # an effect that is zero everywhere: its extremes are +0.0
    lines[4, 300:] = 0.0
    for alpha in (1.0, 1.33):
        lm = LoadModel71(alpha=alpha)
        top, bottom = lm71_extremes(lines, xg, lm)
        top_neg, bottom_neg = lm71_extremes(-lines, xg, lm)
        assert (-top_neg).tobytes() == bottom.tobytes()
        assert (-bottom_neg).tobytes() == top.tobytes()
