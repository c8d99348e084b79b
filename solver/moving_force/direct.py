"""Full finite-element direct-integration reference for moving loads.

:func:`direct_moving_force` integrates the whole finite-element model of the bridge,

    M u'' + C u' + K u = f(t),

on every free DOF (no modal truncation, no static correction) with the project's Newmark
stepper (:func:`solver.newmark.integrate`, average acceleration). The load at each time step
is the consistent nodal load vector (:meth:`solver.model.bridge.BridgeMesh.load_vector`) of the
axles then on the deck. The bridge starts at rest with the front axle at ``x = 0`` and the
integration continues for a free-vibration tail after the last axle has left.

It shares with :mod:`solver.moving_force.solver` only the mesh (element matrices and shape
functions); it uses neither the modal basis, nor the train-load tables, nor the exact
recurrence, and so serves as an independent second method in the tests.

Notes
-----
Damping is classical modal damping with one ratio ``zeta`` for every mode, built from the
full dense eigen-decomposition ``K Phi = M Phi diag(omega²)``, ``Phi.T M Phi = I``
(:func:`scipy.linalg.eigh`):

    C = M Phi diag(2 zeta omega) Phi.T M,

so that every mode of the full model has exactly the damping ratio that the modal solver
assumes for its retained modes (and the truncated modes are damped alike, not left undamped
or over-damped as Rayleigh damping would leave them).

The matrices are dense and the eigen-decomposition is O(n³): the function is meant for
reference-sized models (a few hundred DOFs), not for production sweeps.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from numpy.typing import ArrayLike, NDArray

from solver.model.bridge import Bridge, BridgeMesh, mesh_bridge
from solver.model.trains import Train
from solver.newmark import integrate

FloatArray = NDArray[np.float64]

__all__ = ["DirectResult", "direct_moving_force", "modal_damping_matrix"]


@dataclass(frozen=True, eq=False)
class DirectResult:
    """Deck response of one passage from the full finite-element model (time last).

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        Time from the front axle entering the bridge [s].
    x : ndarray, shape (n_points,)
        Deck output points [m].
    displacement : ndarray, shape (n_points, n_t)
        Vertical deck displacement, positive downward [m].
    acceleration : ndarray, shape (n_points, n_t)
        Vertical deck acceleration, positive downward [m/s²].
    mode_counts : tuple of int
        Numbers of lowest modes of the slices of :attr:`acceleration_lowest_modes`.
    acceleration_lowest_modes : ndarray, shape (n_counts, n_points, n_t)
        The part of :attr:`acceleration` carried by the lowest ``mode_counts[k]`` modes of
        the full model (its modal projection) [m/s²]: the like-for-like quantity for a modal
        solution truncated to those modes.
    """

    t: FloatArray
    x: FloatArray
    displacement: FloatArray
    acceleration: FloatArray
    mode_counts: tuple[int, ...]
    acceleration_lowest_modes: FloatArray

    @property
    def max_abs_displacement(self) -> FloatArray:
        """Largest absolute displacement over time at each point, shape (n_points,) [m]."""
        return np.asarray(np.max(np.abs(self.displacement), axis=1))

    @property
    def max_abs_acceleration(self) -> FloatArray:
        """Largest absolute acceleration over time at each point, shape (n_points,) [m/s²]."""
        return np.asarray(np.max(np.abs(self.acceleration), axis=1))


def modal_damping_matrix(
    M: FloatArray, omega: FloatArray, phi: FloatArray, zeta: float
) -> FloatArray:
    """Classical damping matrix with the ratio ``zeta`` in every mode.

    Parameters
    ----------
    M : ndarray, shape (n, n)
        Mass matrix [kg].
    omega : ndarray, shape (n,)
        Circular natural frequencies of all modes [rad/s].
    phi : ndarray, shape (n, n)
        All mass-normalised mode shapes, ``phi.T @ M @ phi = I`` [kg^-1/2].
    zeta : float
        Damping ratio of every mode [-].

    Returns
    -------
    C : ndarray, shape (n, n)
        ``M phi diag(2 zeta omega) phi.T M`` [N s/m], so that ``phi.T C phi = diag(2 zeta
        omega)``.
    """
    mphi = M @ phi
    C = (mphi * (2.0 * zeta * omega)) @ mphi.T
    return np.asarray(0.5 * (C + C.T))


def direct_moving_force(
    bridge_or_mesh: Bridge | BridgeMesh,
    train: Train,
    speed: float,
    dt: float,
    x_points: ArrayLike,
    damping: float | None = None,
    tail_periods: float = 2.0,
    mode_counts: Sequence[int] = (),
) -> DirectResult:
    """Moving-force passage by direct Newmark integration of the full finite-element model.

    Parameters
    ----------
    bridge_or_mesh : Bridge or BridgeMesh
        The bridge (meshed here) or its mesh.
    train : Train
        Axle positions behind the front axle [m] and axle loads [N].
    speed : float
        Train speed [m/s], > 0.
    dt : float
        Time step [s], > 0.
    x_points : array_like, shape (n_points,)
        Deck output points [m].
    damping : float, optional
        Damping ratio of every mode [-]; default ``bridge.damping``.
    tail_periods : float
        Free vibration followed after the last axle has left the bridge, in periods of the
        fundamental mode of the full model [-].
    mode_counts : sequence of int
        Also return the part of the acceleration carried by the lowest ``mode_counts[k]``
        modes of the full model (see :class:`DirectResult`).

    Returns
    -------
    DirectResult
        Responses at ``x_points`` at ``t_i = i dt`` [s].
    """
    if not (speed > 0 and math.isfinite(speed)):
        raise ValueError(f"speed = {speed!r}: expected a positive speed [m/s]")
    if not (dt > 0 and math.isfinite(dt)):
        raise ValueError(f"dt = {dt!r}: expected a positive time step [s]")
    if not (tail_periods >= 0 and math.isfinite(tail_periods)):
        raise ValueError(f"tail_periods = {tail_periods!r}: expected a finite number >= 0 [-]")
    mesh = bridge_or_mesh if isinstance(bridge_or_mesh, BridgeMesh) else mesh_bridge(bridge_or_mesh)
    zeta = mesh.bridge.damping if damping is None else float(damping)
    if not (0.0 <= zeta < 1.0):
        raise ValueError(f"damping = {damping!r}: expected a ratio in [0, 1)")
    n_free = mesh.K.shape[0]
    counts = tuple(int(n) for n in mode_counts)
    for n in counts:
        if not (1 <= n <= n_free):
            raise ValueError(f"mode_counts contains {n!r}: expected integers in 1..{n_free}")

    M = mesh.M.toarray()
    K = mesh.K.toarray()
    w2, phi = sla.eigh(K, M)  # all modes, ascending, phi.T M phi = I
    omega = np.sqrt(np.clip(w2, 0.0, None))
    C = modal_damping_matrix(M, omega, phi, zeta)

    t_on = (train.length + mesh.bridge.length) / speed
    n_steps = math.ceil((t_on + tail_periods * 2.0 * math.pi / omega[0]) / dt)
    result = integrate(M, C, K, dt, _load_history(mesh, train, speed, dt), n_steps=n_steps)

    xs = np.atleast_1d(np.asarray(x_points, dtype=float))
    N = mesh.interpolation_matrix(xs)[:, mesh.free_dofs]
    a_modal = phi.T @ (M @ result.a)  # modal accelerations (n_free, n_t)
    phi_x = np.asarray(N @ phi)  # shapes at the output points (n_points, n_free)
    lowest = (
        np.stack([phi_x[:, :n] @ a_modal[:n] for n in counts])
        if counts
        else np.empty((0, xs.size, result.t.size))
    )
    return DirectResult(
        t=result.t,
        x=xs,
        displacement=np.asarray(N @ result.u),
        acceleration=np.asarray(N @ result.a),
        mode_counts=counts,
        acceleration_lowest_modes=lowest,
    )


def _load_history(
    mesh: BridgeMesh, train: Train, speed: float, dt: float, block: int = 4096
) -> Callable[[int], FloatArray]:
    """Load callback ``f(i)``: consistent nodal loads of the axles on the deck at ``t = i dt``.

    Column ``i`` equals ``mesh.load_vector(x_on, P_on)`` for the axles at ``x = v i dt - a_k``
    within ``[0, L]``; the vectors are assembled ``block`` steps at a time with one sparse
    interpolation operator (the same shape functions as ``load_vector``, batched for speed).
    """
    L = mesh.bridge.length
    a, P = train.positions, train.loads
    cache: dict[int, FloatArray] = {}

    def assemble(b: int) -> FloatArray:
        steps = np.arange(b * block, (b + 1) * block)
        x = speed * dt * steps[:, None] - a[None, :]  # (block, n_axles) axle positions [m]
        step_idx, axle = np.nonzero((x >= 0.0) & (x <= L))
        N = mesh.interpolation_matrix(x[step_idx, axle])  # (n_on, n_dof)
        S = sp.csr_matrix((P[axle], (np.arange(axle.size), step_idx)), shape=(axle.size, block))
        F = (N.T @ S).toarray()  # (n_dof, block)
        return np.ascontiguousarray(F[mesh.free_dofs])

    def load_at(i: int) -> FloatArray:
        b = i // block
        if b not in cache:
            cache.clear()
            cache[b] = assemble(b)
        return cache[b][:, i - b * block]

    return load_at
