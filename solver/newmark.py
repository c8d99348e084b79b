"""Generic Newmark time stepper for ``M a + C v + K u = f(t)``.

Knows nothing about bridges or trains: it takes the three matrices (dense or sparse), a
constant time step and the load history, factorises the effective stiffness once and steps.
The scheme is data (:class:`NewmarkScheme`); the default is the average-acceleration rule
(beta = 1/4, gamma = 1/2): unconditionally stable, second-order accurate, no numerical damping.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
Matrix = Any
"""A dense ndarray or a scipy sparse matrix, shape (n, n)."""


@dataclass(frozen=True)
class NewmarkScheme:
    """Newmark parameters (default: average acceleration, trapezoidal rule)."""

    beta: float = 0.25
    gamma: float = 0.5

    def __post_init__(self) -> None:
        if not (self.beta > 0 and self.gamma >= 0.5):
            raise ValueError(
                f"NewmarkScheme(beta={self.beta}, gamma={self.gamma}): expected beta > 0 and "
                "gamma >= 0.5"
            )


AVERAGE_ACCELERATION = NewmarkScheme()


@dataclass(frozen=True)
class NewmarkState:
    """Displacement [m], velocity [m/s] and acceleration [m/s²] at one instant, shape (n_dof,)."""

    u: FloatArray
    v: FloatArray
    a: FloatArray


@dataclass(frozen=True)
class NewmarkResult:
    """Histories with time last: ``u, v, a`` shape (n_dof, n_t); ``t`` shape (n_t,) [s]."""

    t: FloatArray
    u: FloatArray
    v: FloatArray
    a: FloatArray


def _solver(A: Matrix) -> Callable[[FloatArray], FloatArray]:
    if sp.issparse(A):
        lu = spla.splu(sp.csc_matrix(A))
        return lambda b: np.asarray(lu.solve(b))
    lu_piv = sla.lu_factor(np.asarray(A))
    return lambda b: np.asarray(sla.lu_solve(lu_piv, b))


class NewmarkIntegrator:
    """Constant-step Newmark integrator; the effective stiffness is factorised once.

    Parameters
    ----------
    M, C, K : ndarray or sparse matrix, shape (n, n)
        Mass [kg], damping [N s/m] and stiffness [N/m] matrices.
    dt : float
        Time step [s].
    scheme : NewmarkScheme
        Newmark parameters.
    """

    def __init__(
        self,
        M: Matrix,
        C: Matrix,
        K: Matrix,
        dt: float,
        scheme: NewmarkScheme = AVERAGE_ACCELERATION,
    ) -> None:
        if not (dt > 0):
            raise ValueError(f"dt = {dt!r}: expected a positive time step [s]")
        self.M, self.C, self.K, self.dt, self.scheme = M, C, K, dt, scheme
        b, g = scheme.beta, scheme.gamma
        self._a0 = 1.0 / (b * dt * dt)
        self._a1 = g / (b * dt)
        K_eff = K + self._a0 * M + self._a1 * C
        self._solve = _solver(K_eff)
        self._solve_mass = _solver(M)

    def initial_state(
        self, f0: ArrayLike, u0: ArrayLike | None = None, v0: ArrayLike | None = None
    ) -> NewmarkState:
        """State at t = 0 with the acceleration that satisfies the equation of motion."""
        f = np.asarray(f0, dtype=float)
        u = np.zeros_like(f) if u0 is None else np.asarray(u0, dtype=float)
        v = np.zeros_like(f) if v0 is None else np.asarray(v0, dtype=float)
        a = self._solve_mass(f - self.C @ v - self.K @ u)
        return NewmarkState(u, v, a)

    def step(self, state: NewmarkState, f_next: ArrayLike) -> NewmarkState:
        """Advance one time step with the load ``f_next`` [N] at the end of the step."""
        return _newmark_step(self, state, np.asarray(f_next, dtype=float))


def _newmark_step(it: NewmarkIntegrator, s: NewmarkState, f: FloatArray) -> NewmarkState:
    b, g, dt = it.scheme.beta, it.scheme.gamma, it.dt
    # predictors (terms of the old state)
    u_p = it._a0 * s.u + (1.0 / (b * dt)) * s.v + (0.5 / b - 1.0) * s.a
    v_p = it._a1 * s.u + (g / b - 1.0) * s.v + dt * (0.5 * g / b - 1.0) * s.a
    u = it._solve(f + it.M @ u_p + it.C @ v_p)
    a = it._a0 * (u - s.u) - (1.0 / (b * dt)) * s.v - (0.5 / b - 1.0) * s.a
    v = s.v + dt * ((1.0 - g) * s.a + g * a)
    return NewmarkState(u, v, a)


def integrate(
    M: Matrix,
    C: Matrix,
    K: Matrix,
    dt: float,
    loads: FloatArray | Callable[[int], FloatArray],
    n_steps: int | None = None,
    u0: ArrayLike | None = None,
    v0: ArrayLike | None = None,
    scheme: NewmarkScheme = AVERAGE_ACCELERATION,
) -> NewmarkResult:
    """Integrate from rest (or ``u0``, ``v0``) over a load history.

    Parameters
    ----------
    M, C, K : matrices, shape (n, n)
        Mass [kg], damping [N s/m], stiffness [N/m].
    dt : float
        Time step [s].
    loads : ndarray, shape (n, n_t), or callable
        Load at every time ``t_i = i dt`` [N]; a callable ``loads(i) -> (n,)`` is asked
        for ``i = 0 .. n_steps`` (then ``n_steps`` is required).
    n_steps : int, optional
        Number of steps when ``loads`` is a callable.

    Returns
    -------
    NewmarkResult
        Histories at ``t_i`` for ``i = 0 .. n_t - 1`` (time last).
    """
    if callable(loads):
        if n_steps is None:
            raise ValueError("n_steps is required when loads is a callable")
        load_at = loads
        n_t = n_steps + 1
    else:
        arr = np.asarray(loads, dtype=float)
        n_t = arr.shape[1]

        def load_at(i: int) -> FloatArray:
            return arr[:, i]

    it = NewmarkIntegrator(M, C, K, dt, scheme)
    state = it.initial_state(load_at(0), u0, v0)
    n = state.u.shape[0]
    U, V, A = (np.empty((n, n_t)) for _ in range(3))
    U[:, 0], V[:, 0], A[:, 0] = state.u, state.v, state.a
    for i in range(1, n_t):
        state = it.step(state, load_at(i))
        U[:, i], V[:, i], A[:, i] = state.u, state.v, state.a
    return NewmarkResult(dt * np.arange(n_t, dtype=np.float64), U, V, A)
