"""Eigen-analysis of the bridge, done once per bridge and reused for every train and speed.

:func:`compute_modes` solves ``K phi = omega² M phi`` on the sparse finite-element model by
shift-invert Lanczos (ARPACK through :func:`scipy.sparse.linalg.eigsh`), asking only for the
modes needed, and returns a :class:`ModalBasis`: natural frequencies, mass-normalised shapes
(``phi.T @ M @ phi = I``), modal damping and the evaluation of shapes, slopes and curvatures
at any deck position.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike, NDArray

from solver._threads import single_threaded_blas
from solver.limits import WorkLimitError
from solver.model.bridge import Bridge, BridgeMesh, mesh_bridge

__all__ = [
    "DEFAULT_F_MIN_CUTOFF",
    "ModalBasis",
    "compute_modes",
    "default_cutoff_frequency",
]


FloatArray = NDArray[np.float64]

log = logging.getLogger(__name__)

DEFAULT_F_MIN_CUTOFF = 30.0
"""Lower bound of the default frequency cut-off [Hz] (EN 1990 A2.4.4.2.1(4))."""


def default_cutoff_frequency(frequencies: ArrayLike) -> float:
    """Default highest frequency to include: ``max(30 Hz, 1.5 f1, f3)`` [Hz].

    EN 1990 A2.4.4.2.1(4) as given in eurocode-facts §4 (the 1.5 f1 term is UNVERIFIED,
    recollection). ``frequencies`` [Hz] must hold at least the lowest mode; ``f3`` is used
    when three modes are given.
    """
    f = np.sort(np.asarray(frequencies, dtype=float))
    f3 = f[2] if f.size >= 3 else 0.0
    return float(max(DEFAULT_F_MIN_CUTOFF, 1.5 * f[0], f3))


@dataclass(frozen=True, eq=False)
class ModalBasis:
    """Mass-normalised modes of a bridge.

    Attributes
    ----------
    mesh : BridgeMesh
        The finite-element model the modes belong to.
    frequencies : ndarray, shape (n_modes,)
        Natural frequencies, ascending [Hz].
    damping : ndarray, shape (n_modes,)
        Modal damping ratios [-].
    nodal_shapes : ndarray, shape (n_dof, n_modes)
        Mass-normalised shapes on all global DOFs (zeros at rigid supports) [kg^-1/2].
    f_cutoff : float
        The frequency cut-off that selected the modes [Hz] (``inf`` when a count was given).
    """

    mesh: BridgeMesh
    frequencies: FloatArray
    damping: FloatArray
    nodal_shapes: FloatArray
    f_cutoff: float

    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return len(self.frequencies)

    @property
    def omega(self) -> FloatArray:
        """Circular natural frequencies, shape (n_modes,) [rad/s]."""
        return 2.0 * np.pi * self.frequencies

    @property
    def bridge(self) -> Bridge:
        """The bridge the modes belong to."""
        return self.mesh.bridge

    def shape(self, x: ArrayLike) -> FloatArray:
        """Mode shapes at deck positions ``x`` [m] → shape (n_x, n_modes) [kg^-1/2]."""
        return self.mesh.interpolate(self.nodal_shapes, x, 0)

    def slope(self, x: ArrayLike) -> FloatArray:
        """Mode-shape slopes at ``x`` [m] → shape (n_x, n_modes) [kg^-1/2 / m]."""
        return self.mesh.interpolate(self.nodal_shapes, x, 1)

    def curvature(self, x: ArrayLike) -> FloatArray:
        """Mode-shape curvatures at ``x`` [m] → shape (n_x, n_modes) [kg^-1/2 / m²]."""
        return self.mesh.interpolate(self.nodal_shapes, x, 2)

    def select(self, n_modes: int) -> ModalBasis:
        """The first ``n_modes`` modes of this basis."""
        if not (1 <= n_modes <= self.n_modes):
            raise ValueError(f"n_modes = {n_modes!r}: expected 1..{self.n_modes}")
        return ModalBasis(
            self.mesh,
            self.frequencies[:n_modes],
            self.damping[:n_modes],
            self.nodal_shapes[:, :n_modes],
            self.f_cutoff if n_modes == self.n_modes else float(self.frequencies[n_modes - 1]),
        )

    def with_damping(self, damping: ArrayLike) -> ModalBasis:
        """Same modes with other damping ratios (scalar or one per mode) [-]."""
        z = np.broadcast_to(np.asarray(damping, dtype=float), self.frequencies.shape).copy()
        if np.any(z < 0) or np.any(z >= 1):
            raise ValueError(f"damping = {damping!r}: expected ratios in [0, 1)")
        return ModalBasis(self.mesh, self.frequencies, z, self.nodal_shapes, self.f_cutoff)


def _eigen(mesh: BridgeMesh, k: int) -> tuple[FloatArray, FloatArray]:
    """Lowest ``k`` eigenpairs (omega², free-DOF vectors) of the generalised problem."""
    n = mesh.K.shape[0]
    if k >= n - 1 or n <= 60:
        w2, v = sla.eigh(mesh.K.toarray(), mesh.M.toarray(), subset_by_index=(0, min(k, n) - 1))
        return np.asarray(w2), np.asarray(v)
    # a fixed start vector: ARPACK starts from a random one, and the modes must not differ in
    # their last digits from one run to the next
    v0 = np.linspace(1.0, 2.0, n)
    w2, v = spla.eigsh(mesh.K, k=k, M=mesh.M, sigma=0.0, which="LM", v0=v0)
    order = np.argsort(w2)
    return np.asarray(w2[order]), np.asarray(v[:, order])


@single_threaded_blas
def compute_modes(
    bridge: Bridge | BridgeMesh,
    f_max: float | None = None,
    n_modes: int | None = None,
) -> ModalBasis:
    """Natural modes of a bridge, computing only the modes needed.

    Parameters
    ----------
    bridge : Bridge or BridgeMesh
        The bridge (meshed here) or an existing mesh.
    f_max : float, optional
        Include every mode with frequency <= ``f_max`` [Hz]. Default
        :func:`default_cutoff_frequency`, ``max(30 Hz, 1.5 f1, f3)``.
    n_modes : int, optional
        Number of modes; overrides ``f_max`` when given.

    Returns
    -------
    ModalBasis
        Modes in ascending frequency, mass-normalised, with ``bridge.damping`` for every mode.
    """
    mesh = bridge if isinstance(bridge, BridgeMesh) else mesh_bridge(bridge)
    n_free = mesh.K.shape[0]
    if n_modes is not None:
        if not (1 <= n_modes <= n_free):
            raise ValueError(f"n_modes = {n_modes!r}: expected an integer in 1..{n_free}")
        w2, vecs = _eigen(mesh, n_modes)
        cutoff = float("inf")
    else:
        k = min(max(6, 3), n_free)
        w2, vecs = _eigen(mesh, k)
        freqs = np.sqrt(np.abs(w2)) / (2 * np.pi)
        if freqs.size == 0 or not np.all(np.isfinite(freqs)):
            raise WorkLimitError(
                "the eigen-analysis found no finite natural frequency: check the units of EI "
                "[N m²] and mass [kg/m] (their ratio sets the frequencies)"
            )
        cutoff = default_cutoff_frequency(freqs) if f_max is None else float(f_max)
        if not (cutoff > 0):
            raise ValueError(f"f_max = {f_max!r}: expected a positive frequency [Hz]")
        while freqs[-1] <= cutoff and k < n_free:
            k = min(2 * k, n_free)
            w2, vecs = _eigen(mesh, k)
            freqs = np.sqrt(np.abs(w2)) / (2 * np.pi)
        keep = max(int(np.searchsorted(freqs, cutoff, side="right")), 1)
        w2, vecs = w2[:keep], vecs[:, :keep]
    # mass-normalise and fix the sign: the first displacement component (from the left end)
    # that reaches the largest magnitude to within 1e-6 is positive; "first" decides between
    # the equal peaks of a symmetric or antisymmetric mode, which round-off would otherwise
    mnorm = np.sqrt(np.einsum("ij,ij->j", vecs, mesh.M @ vecs))
    vecs = vecs / mnorm
    full = mesh.expand(vecs)
    w = np.abs(full[0::2])
    first = np.argmax(w >= (1.0 - 1e-6) * w.max(axis=0), axis=0)
    sign = np.sign(full[0::2][first, np.arange(w.shape[1])])
    full = full * np.where(sign == 0, 1.0, sign)
    freqs = np.sqrt(np.abs(w2)) / (2 * np.pi)
    log.debug("computed %d modes up to %.2f Hz", len(freqs), freqs[-1])
    damping = np.full(len(freqs), mesh.bridge.damping)
    return ModalBasis(mesh, freqs, damping, full, cutoff)
