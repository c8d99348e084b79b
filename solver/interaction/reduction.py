"""Craig–Bampton reduction of the bridge zone (report 2.5, docs/interaction.md).

The bridge zone — bridge beam, slab on its mortar bed and the rail on the bridge — is one
component (:attr:`solver.interaction.track.Structure.component`) reduced to its
fixed-interface modes up to ``f_cut`` plus the static constraint modes of the DOFs that
couple it to the rest (the rail at the two bridge ends); the approach tracks keep their
physical coordinates. The residual flexibility of the truncated modes on the contact
surface is kept as a static compliance for the contact points.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from solver._threads import single_threaded_blas
from solver.interaction.track import Structure

__all__ = ["ReducedStructure", "reduce_structure"]

log = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@dataclass(frozen=True, eq=False)
class ReducedStructure:
    """The structure in reduced coordinates (computed once per bridge and track).

    Attributes
    ----------
    structure : Structure
        The physical model it comes from.
    T : scipy.sparse.csr_matrix, shape (n_full, n_red)
        ``u_full = T @ z``.
    K, M, C : scipy.sparse.csr_matrix, shape (n_red, n_red)
        Reduced matrices.
    modal_index : ndarray, shape (n_modes,)
        Positions of the component's modal coordinates in ``z``.
    frequencies : ndarray, shape (n_modes,)
        Fixed-interface natural frequencies of the bridge component [Hz].
    residual : ndarray, shape (n_res, n_res)
        Residual static flexibility on the component's rail DOFs [m/N].
    residual_index : ndarray, shape (n_full,)
        Row of ``residual`` for each full DOF, -1 where none.
    """

    structure: Structure
    T: sp.csr_matrix
    K: sp.csr_matrix
    M: sp.csr_matrix
    C: sp.csr_matrix
    modal_index: IntArray
    frequencies: FloatArray
    residual: FloatArray
    residual_index: IntArray
    f_cut: float

    @property
    def n_dof(self) -> int:
        """Number of reduced coordinates."""
        return int(self.K.shape[0])


@single_threaded_blas
def reduce_structure(
    structure: Structure, f_cut: float = 400.0, residual_flexibility: bool = True
) -> ReducedStructure:
    """Craig–Bampton reduction of the bridge zone, approach tracks kept physical.

    Parameters
    ----------
    structure : Structure
        Physical model (:func:`solver.interaction.track.build_structure`).
    f_cut : float
        Highest fixed-interface mode kept [Hz] (``inf``: all, no reduction error).
    residual_flexibility : bool
        Compute the residual flexibility of the truncated modes on the rail DOFs.
    """
    n = structure.n_dof
    comp = np.nonzero(structure.component)[0]
    if len(comp) == 0:
        eye = sp.identity(n, format="csr")
        return ReducedStructure(
            structure,
            eye,
            structure.K,
            structure.M,
            structure.C,
            np.zeros(0, dtype=np.int64),
            np.zeros(0),
            np.zeros((0, 0)),
            -np.ones(n, dtype=np.int64),
            f_cut,
        )
    other = np.nonzero(~structure.component)[0]
    K = structure.K.tocsc()
    M = structure.M.tocsc()
    Kcc = K[comp][:, comp]
    Mcc = M[comp][:, comp]
    Kcb = K[comp][:, other]
    # fixed-interface modes up to f_cut
    w_max = (2 * math.pi * f_cut) ** 2 if math.isfinite(f_cut) else math.inf
    if math.isfinite(w_max):
        w2, phi = sla.eigh(Kcc.toarray(), Mcc.toarray(), subset_by_value=(-np.inf, w_max))
    else:
        w2, phi = sla.eigh(Kcc.toarray(), Mcc.toarray())
    # constraint modes of the DOFs that couple to the component (the interface)
    coupled = np.unique(Kcb.nonzero()[1])
    lu_cc = spla.splu(Kcc)
    psi = np.zeros((len(comp), len(coupled)))
    if len(coupled):
        psi = -lu_cc.solve(Kcb[:, coupled].toarray())
    # reduced ordering: physical DOFs in their order, modal coordinates inserted after the
    # first interface DOF (keeps the structure x-ordered and the columns contiguous)
    n_q = len(w2)
    insert_after = int(coupled[0]) if len(coupled) else -1
    keys = np.concatenate([other.astype(float), np.full(n_q, insert_after + 0.5)])
    order = np.argsort(keys, kind="stable")
    pos = np.empty_like(order)
    pos[order] = np.arange(len(order))
    pos_other = pos[: len(other)]
    pos_q = pos[len(other) :]
    n_red = len(other) + n_q
    rows: list[IntArray] = []
    cols: list[IntArray] = []
    vals: list[FloatArray] = []
    rows.append(other)
    cols.append(pos_other)
    vals.append(np.ones(len(other)))
    rr, cc = np.meshgrid(comp, pos_q, indexing="ij")
    rows.append(rr.ravel())
    cols.append(cc.ravel())
    vals.append(phi.ravel())
    col_of_other = -np.ones(n, dtype=np.int64)
    col_of_other[other] = pos_other
    rr, cc = np.meshgrid(comp, col_of_other[other[coupled]], indexing="ij")
    rows.append(rr.ravel())
    cols.append(cc.ravel())
    vals.append(psi.ravel())
    T = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n_red)
    )
    T.eliminate_zeros()
    Kr = sp.csr_matrix(T.T @ K @ T)
    Mr = sp.csr_matrix(T.T @ M @ T)
    Cr = sp.csr_matrix(T.T @ structure.C.tocsc() @ T)
    for A in (Kr, Mr, Cr):
        if A.nnz == 0:
            continue
        A.data[np.abs(A.data) < 1e-14 * (np.abs(A.data).max() or 1.0)] = 0.0
        A.eliminate_zeros()
    R, res_index = _residual_flexibility(structure, comp, lu_cc, w2, phi, residual_flexibility)
    freqs = np.sqrt(np.maximum(w2, 0.0)) / (2 * math.pi)
    log.info("bridge component: %d DOFs -> %d modes up to %.0f Hz", len(comp), n_q, f_cut)
    return ReducedStructure(
        structure,
        T,
        Kr,
        Mr,
        Cr,
        pos_q.astype(np.int64),
        freqs,
        R,
        res_index,
        f_cut,
    )


def _residual_flexibility(
    structure: Structure,
    comp: IntArray,
    lu_cc: spla.SuperLU,
    w2: FloatArray,
    phi: FloatArray,
    wanted: bool,
) -> tuple[FloatArray, IntArray]:
    """Residual static flexibility of the truncated fixed-interface modes on the component's
    contact-surface DOFs: ``R = K_cc⁻¹ − Φ Ω⁻² Φᵀ`` there [m/N] (``lu_cc`` the factors of
    ``K_cc`` on the component DOFs ``comp``, ``w2`` [rad²/s²] and ``phi`` the kept modes),
    and the row of ``R`` of each full DOF (-1 where none). Empty when not ``wanted``, when
    no contact-surface DOF lies in the component or when every mode is kept."""
    surf = np.unique(structure.surface.dofs[structure.surface.dofs >= 0])
    surf_c = np.intersect1d(surf, comp)
    res_index = -np.ones(structure.n_dof, dtype=np.int64)
    R = np.zeros((0, 0))
    if wanted and len(surf_c) and len(w2) < len(comp):
        loc = np.searchsorted(comp, surf_c)
        E = np.zeros((len(comp), len(loc)))
        E[loc, np.arange(len(loc))] = 1.0
        full = lu_cc.solve(E)[loc]
        ph = phi[loc]
        R = full - (ph / w2) @ ph.T
        R = 0.5 * (R + R.T)
        res_index[surf_c] = np.arange(len(surf_c))
    return R, res_index
