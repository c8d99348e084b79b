"""Static responses of the bridge: influence lines, static train envelopes and LM71.

Influence lines come from the full finite-element stiffness (no modal truncation): by
Maxwell's reciprocity the deflection at ``x_p`` due to a unit load at ``x`` equals the
deflection at ``x`` due to a unit load at ``x_p``, so one solve per output point gives the
whole line, evaluated anywhere with the element shape functions.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike, NDArray

from solver.eurocode.en1991_2 import LoadModel71
from solver.model.bridge import BridgeMesh
from solver.model.trains import Train
from solver.moving_force._train_load import front_positions_count, loaded_extremes
from solver.moving_force.forces import ForceOutputs, evaluate_element_fields

__all__ = [
    "StaticEnvelope",
    "StaticForces",
    "force_sampling",
    "influence_nodal",
    "lm71_envelope",
    "lm71_extremes",
    "lm71_forces",
    "static_envelopes",
    "static_train_envelope",
    "static_train_forces",
]


FloatArray = NDArray[np.float64]


def influence_nodal(mesh: BridgeMesh, x: ArrayLike) -> FloatArray:
    """Nodal influence lines of the deflection at points ``x`` [m].

    Returns
    -------
    G : ndarray, shape (n_dof, n_points)
        ``mesh.interpolate(G, xi)[i, p]`` is the static deflection at ``x[p]`` due to a unit
        downward load at ``xi[i]`` [m/N].
    """
    N_p = mesh.interpolation_matrix(x)
    lu = spla.splu(mesh.K.tocsc())
    rhs = np.asarray(N_p[:, mesh.free_dofs].T.toarray())
    return mesh.expand(np.asarray(lu.solve(rhs)).reshape(rhs.shape))


@dataclass(frozen=True, eq=False)
class StaticEnvelope:
    """Largest static deflections at deck points over every load position.

    Attributes
    ----------
    x : ndarray, shape (n_points,)
        Deck points [m].
    down, up : ndarray, shape (n_points,)
        Largest downward deflection (>= 0) and largest upward deflection (<= 0) [m].
    """

    x: FloatArray
    down: FloatArray
    up: FloatArray

    @property
    def max_abs(self) -> FloatArray:
        """Largest absolute deflection, shape (n_points,) [m]."""
        return np.maximum(self.down, -self.up)


def static_train_envelope(
    mesh: BridgeMesh, x: ArrayLike, train: Train, dx: float = 0.05, G: FloatArray | None = None
) -> StaticEnvelope:
    """Static deflection envelope of a train crossing the bridge (no dynamic effect).

    Parameters
    ----------
    mesh : BridgeMesh
    x : array_like, shape (n_points,)
        Deck points [m].
    train : Train
    dx : float
        Step of the front-axle position [m].
    G : ndarray, optional
        Precomputed :func:`influence_nodal` of ``x``.
    """
    xs = np.asarray(x, dtype=float)
    G = influence_nodal(mesh, xs) if G is None else G
    n = front_positions_count(train, mesh.bridge.length, dx)
    top, bottom = loaded_extremes(mesh, train, dx, n, G)
    return StaticEnvelope(xs, np.maximum(top, 0.0), np.minimum(bottom, 0.0))


def lm71_envelope(
    mesh: BridgeMesh,
    x: ArrayLike,
    lm71: LoadModel71,
    dx: float = 0.05,
    G: FloatArray | None = None,
) -> StaticEnvelope:
    """Static deflection envelope under Load Model 71 in its most unfavourable position.

    For each deck point the four point loads are placed along the whole bridge (and partly
    off it), and the distributed load ``q`` is applied, beyond ``udl_gap`` from the group
    centre, only where the influence line has the sign being maximised (the unfavourable
    parts), as EN 1991-2 6.3.2 asks. The loads are ``lm71.alpha`` times the characteristic
    values; a dynamic factor is applied by the caller.

    Parameters
    ----------
    mesh : BridgeMesh
    x : array_like, shape (n_points,)
        Deck points [m].
    lm71 : LoadModel71
    dx : float
        Sampling of the influence lines and of the load position [m].
    G : ndarray, optional
        Precomputed :func:`influence_nodal` of ``x``.
    """
    xs = np.asarray(x, dtype=float)
    G = influence_nodal(mesh, xs) if G is None else G
    L = mesh.bridge.length
    n_g = int(np.ceil(L / dx)) + 1
    xg = np.linspace(0.0, L, n_g)
    I = mesh.interpolate(G, xg).T  # noqa: E741  (n_points, n_g) influence lines [m/N]
    top, bottom = lm71_extremes(I, xg, lm71, dx)
    return StaticEnvelope(xs, np.maximum(top, 0.0), np.minimum(bottom, 0.0))


#: Lines per block of :func:`lm71_extremes`.
_LM71_ROWS = 16


def lm71_extremes(
    lines: FloatArray, xg: FloatArray, lm71: LoadModel71, dx: float = 0.05
) -> tuple[FloatArray, FloatArray]:
    """Largest and smallest effect of LM71 in its most unfavourable positions.

    Parameters
    ----------
    lines : ndarray, shape (n_effects, n_g)
        Influence lines of the effects (deflections, moments, shears) sampled at ``xg``.
    xg : ndarray, shape (n_g,)
        Increasing sample positions from 0 to the bridge length [m]; a jump of a line is
        resolved by two samples a hair apart.
    lm71 : LoadModel71
    dx : float
        Step of the load-group position [m].

    Returns
    -------
    top, bottom : ndarray, shape (n_effects,)
        Largest and smallest value over the positions (point loads everywhere, the
        distributed load on the parts of the line of the sign sought).
    """
    if lines.shape[0] > _LM71_ROWS:
        # a block of lines at a time: each line's extremes are its own (every step below
        # works line by line), and the temporaries of a block stay small (the whole of a
        # check's deflection lines at once took about 8 MB of memory new to the process)
        parts = [
            lm71_extremes(lines[r : r + _LM71_ROWS], xg, lm71, dx)
            for r in range(0, lines.shape[0], _LM71_ROWS)
        ]
        return (
            np.concatenate([top for top, _ in parts]),
            np.concatenate([bottom for _, bottom in parts]),
        )
    I = lines  # noqa: E741
    L = float(xg[-1])
    half = float(np.max(np.abs(lm71.point_positions)))
    centres = np.arange(-half, L + half + dx / 2, dx)

    tol = 1e-9 * max(L, 1.0)

    def at(values: FloatArray, pos: FloatArray) -> FloatArray:
        # a load on a bridge end up to round-off is on the bridge (a shear line is not zero there)
        pos = np.where((pos > -tol) & (pos < L + tol), np.clip(pos, 0.0, L), pos)
        return interp_rows(pos, xg, values)

    # the point loads' effect on the lines of either sign: interpolation and sums are odd in
    # the line to the bit (IEEE rounding is symmetric), so the negative lines' sums are
    # 0.0 - those of the lines (an exact cancellation stays +0.0 either way)
    point_up = np.zeros((I.shape[0], centres.size))
    for P, e in zip(lm71.point_loads, lm71.point_positions, strict=True):
        point_up += P * at(I, centres + e)
    results = []
    for sign in (1.0, -1.0):
        Is = I if sign > 0 else -I
        point = point_up if sign > 0 else 0.0 - point_up
        pos_part = np.maximum(Is, 0.0)
        cum = np.concatenate(
            (
                np.zeros((Is.shape[0], 1)),
                np.cumsum(0.5 * (pos_part[:, 1:] + pos_part[:, :-1]) * np.diff(xg), axis=1),
            ),
            axis=1,
        )
        total = cum[:, -1:]
        # the unloaded gap around the group, clipped to the bridge (interp is exact at the ends)
        lo = np.clip(centres - lm71.udl_gap, 0.0, L)
        hi = np.clip(centres + lm71.udl_gap, 0.0, L)
        gap = at(cum, hi) - at(cum, lo)
        udl = lm71.q * (total - gap)
        results.append(sign * np.max(point + udl, axis=1))
    return results[0], results[1]


def interp_rows(x: FloatArray, xp: FloatArray, fp: FloatArray) -> FloatArray:
    """``np.interp(x, xp, fp[r], left=0.0, right=0.0)`` for every row ``r`` of ``fp`` at once.

    The same arithmetic as ``np.interp`` (``slope · (x − xp[j]) + fp[j]`` on the interval
    ``xp[j] <= x < xp[j + 1]``, ``fp[-1]`` at ``x = xp[-1]``, zero outside), with the intervals
    found once for all rows.

    Parameters
    ----------
    x : ndarray, shape (n_x,)
        Points to evaluate at.
    xp : ndarray, shape (n_g,)
        Increasing sample positions.
    fp : ndarray, shape (n_rows, n_g)
        Sampled values, one line per row.

    Returns
    -------
    ndarray, shape (n_rows, n_x)
    """
    n_g = xp.size
    j = np.clip(np.searchsorted(xp, x, side="right") - 1, 0, n_g - 2)
    slope = (fp[:, j + 1] - fp[:, j]) / (xp[j + 1] - xp[j])
    out = slope * (x - xp[j]) + fp[:, j]
    out[:, x == xp[-1]] = fp[:, -1:]
    out[:, (x < xp[0]) | (x > xp[-1])] = 0.0
    return out


def force_sampling(forces: ForceOutputs, L: float, dx: float = 0.05) -> FloatArray:
    """Sample positions for force influence lines: a grid of step ``dx`` plus each output
    position and a point a hair left of it, so that the jump of a shear line is resolved."""
    n_g = int(np.ceil(L / dx)) + 1
    eps = 1e-7 * max(L, 1.0)
    near = np.concatenate((forces.x_shear, forces.x_shear - eps, forces.x_moment))
    return np.unique(np.clip(np.concatenate((np.linspace(0.0, L, n_g), near)), 0.0, L))


@dataclass(frozen=True, eq=False)
class StaticForces:
    """Static extremes of the internal forces at the force outputs.

    Attributes
    ----------
    max_moment, min_moment : ndarray, shape (n_moment_points,)
        Largest sagging (>= 0) and hogging (<= 0) bending moment [N m].
    max_shear : ndarray, shape (n_shear_points,)
        Largest absolute shear force [N].
    """

    max_moment: FloatArray
    min_moment: FloatArray
    max_shear: FloatArray


def lm71_forces(
    mesh: BridgeMesh, forces: ForceOutputs, lm71: LoadModel71, dx: float = 0.05
) -> StaticForces:
    """Bending moments and shears under LM71 in its most unfavourable positions (no Φ)."""
    xg = force_sampling(forces, mesh.bridge.length, dx)
    n_m = forces.x_moment.size
    lines = evaluate_element_fields(
        mesh, np.hstack((forces.moment_lines, forces.shear_lines)), xg
    ).T
    top, bottom = lm71_extremes(lines, xg, lm71, dx)
    return StaticForces(
        np.maximum(top[:n_m], 0.0),
        np.minimum(bottom[:n_m], 0.0),
        np.maximum(top[n_m:], -bottom[n_m:]),
    )


def static_train_forces(
    mesh: BridgeMesh, forces: ForceOutputs, train: Train, dx: float = 0.05
) -> StaticForces:
    """Static extremes of the bending moments and shears of a train crossing the bridge."""
    n = front_positions_count(train, mesh.bridge.length, dx)
    lines = np.hstack((forces.moment_lines, forces.shear_lines))
    top, bottom = loaded_extremes(mesh, train, dx, n, lines, element_wise=True)
    n_m = forces.x_moment.size
    return StaticForces(
        np.maximum(top[:n_m], 0.0),
        np.minimum(bottom[:n_m], 0.0),
        np.maximum(top[n_m:], -bottom[n_m:]),
    )


def static_envelopes(
    mesh: BridgeMesh, x: ArrayLike, trains: Sequence[Train], dx: float = 0.05
) -> list[StaticEnvelope]:
    """:func:`static_train_envelope` of several trains sharing one influence-line solve."""
    xs = np.asarray(x, dtype=float)
    G = influence_nodal(mesh, xs)
    return [static_train_envelope(mesh, xs, t, dx, G) for t in trains]
