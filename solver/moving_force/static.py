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
from solver.moving_force._train_load import front_positions_count, loaded_fields

__all__ = [
    "StaticEnvelope",
    "influence_nodal",
    "lm71_envelope",
    "static_envelopes",
    "static_train_envelope",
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
    w = loaded_fields(mesh, train, dx, n, G)  # (n_points, n_steps)
    return StaticEnvelope(xs, np.maximum(w.max(axis=1), 0.0), np.minimum(w.min(axis=1), 0.0))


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
    half = float(np.max(np.abs(lm71.point_positions)))
    centres = np.arange(-half, L + half + dx / 2, dx)

    def at(values: FloatArray, pos: FloatArray) -> FloatArray:
        out = np.empty((values.shape[0], pos.size))
        for p in range(values.shape[0]):
            out[p] = np.interp(pos, xg, values[p], left=0.0, right=0.0)
        return out

    results = []
    for sign in (1.0, -1.0):
        Is = sign * I
        point = np.zeros((Is.shape[0], centres.size))
        for P, e in zip(lm71.point_loads, lm71.point_positions, strict=True):
            point += P * at(Is, centres + e)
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
    return StaticEnvelope(xs, np.maximum(results[0], 0.0), np.minimum(results[1], 0.0))


def static_envelopes(
    mesh: BridgeMesh, x: ArrayLike, trains: Sequence[Train], dx: float = 0.05
) -> list[StaticEnvelope]:
    """:func:`static_train_envelope` of several trains sharing one influence-line solve."""
    xs = np.asarray(x, dtype=float)
    G = influence_nodal(mesh, xs)
    return [static_train_envelope(mesh, xs, t, dx, G) for t in trains]
