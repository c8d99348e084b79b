"""The operator of one time step: everything of structure and train that the passage
kernel (:mod:`solver.interaction._kernel`) needs and that depends on the time step only.

- the structure: the SuperLU factors of ``K̂s = K + a0 M + a1 C`` in envelope form
  (:class:`~solver.interaction._kernel_inputs.LUFactors`), the mass/damping product and the
  short triangular rows in the sweeps' layouts
  (:class:`~solver.interaction._kernel_inputs.SweepRows`);
- the contact surface: per element, the coupling weights of a wheel and its structure
  column ``K̂s⁻¹ g(s)`` as cubics in the local coordinate, from the truncated columns
  ``K̂s⁻¹ e_k`` of the contact DOFs
  (:class:`~solver.interaction._kernel_inputs.SurfaceCoupling`);
- the train: ``K̂v`` as a banded Cholesky factor and its compliance at the wheels
  (:class:`~solver.interaction._kernel_inputs.VehicleOperator`).

:func:`step_operator` builds (and caches) the structure's part per reduced structure and
time step; :func:`vehicle_operator` the train's (:func:`vehicle_step_operator` cached per
time step).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numba import njit

from solver.interaction._kernel_inputs import (
    ELL_WIDTH,
    SWEEP_BAND,
    LUFactors,
    StructureOperator,
    SurfaceCoupling,
    SweepRows,
    TruncatedColumns,
    VehicleOperator,
    newmark_constants,
)
from solver.interaction.vehicle import VehicleModel

if TYPE_CHECKING:
    from solver.interaction.reduction import ReducedStructure

__all__ = [
    "COLUMN_TOLERANCE",
    "VEHICLE_COUPLING_TOLERANCE",
    "StepOperator",
    "csr_parts",
    "element_vectors",
    "split_lu",
    "step_operator",
    "structure_rows",
    "truncated_columns",
    "vehicle_operator",
    "vehicle_step_operator",
]

#: Columns ``K̂⁻¹ e_k`` are cut where they fall below this fraction of their peak [-].
COLUMN_TOLERANCE = 1e-11

#: Vehicle compliances between wheels below this fraction of the geometric mean of their
#: diagonal compliances are dropped from the contact system [-].
VEHICLE_COUPLING_TOLERANCE = 1e-16

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


# --------------------------------------------------------------------------- numba


@njit(cache=True)
def _lu_solve(b, lu, work, out):  # type: ignore[no-untyped-def]
    """``out = Pc U⁻¹ L⁻¹ Pr b`` with the factors ``lu`` (:class:`LUFactors`); ``work`` is
    overwritten."""
    Lp, Ls, Lx, Ld = lu.L_ptr, lu.L_start, lu.L_val, lu.L_inv_diag
    Up, Us, Ux, Ud = lu.U_ptr, lu.U_start, lu.U_val, lu.U_inv_diag
    perm_r, perm_c = lu.perm_r, lu.perm_c
    n = b.shape[0]
    for i in range(n):
        work[perm_r[i]] = b[i]
    for i in range(n):
        acc = work[i]
        p0 = Lp[i]
        c0 = Ls[i]
        for k in range(Lp[i + 1] - p0):
            acc -= Lx[p0 + k] * work[c0 + k]
        work[i] = acc * Ld[i]
    for i in range(n - 1, -1, -1):
        acc = work[i]
        p0 = Up[i]
        c0 = Us[i]
        for k in range(Up[i + 1] - p0):
            acc -= Ux[p0 + k] * work[c0 + k]
        work[i] = acc * Ud[i]
    for i in range(n):
        out[i] = work[perm_c[i]]


@njit(cache=True)
def truncated_columns(dofs, tol, lu):  # type: ignore[no-untyped-def]
    """Columns ``K̂⁻¹ e_k`` of the DOFs ``dofs`` (int64, shape (n_dofs,)) from the factors
    ``lu`` (:class:`LUFactors`), each cut to the window where ``|value| > tol · max``
    (:class:`TruncatedColumns`, indexed by DOF)."""
    n = lu.L_inv_diag.shape[0]
    lo = np.zeros(n, dtype=np.int64)
    ln = np.zeros(n, dtype=np.int64)
    ptr = np.zeros(n, dtype=np.int64)
    cols = np.empty((dofs.shape[0], n))
    e = np.zeros(n)
    work = np.zeros(n)
    out = np.zeros(n)
    total = 0
    for j in range(dofs.shape[0]):
        d = dofs[j]
        e[d] = 1.0
        _lu_solve(e, lu, work, out)
        e[d] = 0.0
        big = 0.0
        for i in range(n):
            if abs(out[i]) > big:
                big = abs(out[i])
        a = 0
        while abs(out[a]) <= tol * big:
            a += 1
        b = n - 1
        while abs(out[b]) <= tol * big:
            b -= 1
        lo[d] = a
        ln[d] = b + 1 - a
        ptr[d] = total
        total += b + 1 - a
        cols[j] = out
    vals = np.empty(total)
    for j in range(dofs.shape[0]):
        d = dofs[j]
        for i in range(ln[d]):
            vals[ptr[d] + i] = cols[j, lo[d] + i]
    return TruncatedColumns(lo, ln, ptr, vals)


@njit(cache=True)
def element_vectors(el_gen, el_map, el_h, cols):  # type: ignore[no-untyped-def]
    """Per surface element, the coupling of a wheel at local coordinate s ∈ [0, 1].

    ``c_k(s) = Σ_p A[e, k, p] s^p`` on the element's generalised DOFs ``el_gen[e, k]``
    (int64, shape (n_el, m), -1-padded; ``el_map[e, :, k]``, shape (n_el, 4, m), the rows
    of ``T`` of the element DOFs ``[w1, θ1, w2, θ2]``; ``el_h`` the element lengths [m];
    cubic Hermite interpolation of the rail) and the column ``K̂⁻¹ g(s) = Σ_p s^p V_p``
    with ``V_p = Σ_k A[e, k, p] K̂⁻¹ e_{g_k}`` over the union window of the truncated
    columns ``cols`` (:class:`TruncatedColumns`). Returns ``(mk, A, gmin, gmax, lo, length,
    ptr, values)`` (the fields ``n_gen`` to ``col_val`` of :class:`SurfaceCoupling`);
    ``V_p`` of element ``e`` is ``values[ptr[e] + p·length[e] : ptr[e] + (p + 1)·length[e]]``,
    from row ``lo[e]``."""
    col_lo, col_len, col_ptr, col_val = cols.lo, cols.length, cols.ptr, cols.values
    n_el = el_gen.shape[0]
    m = el_gen.shape[1]
    mk = np.zeros(n_el, dtype=np.int64)
    A = np.zeros((n_el, m, 4))
    gmin = np.zeros(n_el, dtype=np.int64)
    gmax = np.zeros(n_el, dtype=np.int64)
    lo = np.zeros(n_el, dtype=np.int64)
    ln = np.zeros(n_el, dtype=np.int64)
    ptr = np.zeros(n_el + 1, dtype=np.int64)
    for e in range(n_el):
        h = el_h[e]
        k_ = 0
        while k_ < m and el_gen[e, k_] >= 0:
            k_ += 1
        mk[e] = k_
        a = col_lo.shape[0]
        b = 0
        gmin[e] = col_lo.shape[0]
        gmax[e] = -1
        for k in range(k_):
            g = el_gen[e, k]
            t0_ = el_map[e, 0, k]
            t1_ = el_map[e, 1, k]
            t2_ = el_map[e, 2, k]
            t3_ = el_map[e, 3, k]
            A[e, k, 0] = t0_
            A[e, k, 1] = h * t1_
            A[e, k, 2] = -3.0 * t0_ - 2.0 * h * t1_ + 3.0 * t2_ - h * t3_
            A[e, k, 3] = 2.0 * t0_ + h * t1_ - 2.0 * t2_ + h * t3_
            if col_lo[g] < a:
                a = col_lo[g]
            if col_lo[g] + col_len[g] > b:
                b = col_lo[g] + col_len[g]
            if g < gmin[e]:
                gmin[e] = g
            if g > gmax[e]:
                gmax[e] = g
        if b < a:
            a = 0
            b = 0
        lo[e] = a
        ln[e] = b - a
        ptr[e + 1] = ptr[e] + 4 * (b - a)
    vals = np.zeros(ptr[n_el])
    for e in range(n_el):
        for k in range(mk[e]):
            g = el_gen[e, k]
            p0 = col_ptr[g]
            off = col_lo[g] - lo[e]
            for pp in range(4):
                c = A[e, k, pp]
                if c == 0.0:
                    continue
                base = ptr[e] + pp * ln[e] + off
                for j in range(col_len[g]):
                    vals[base + j] += c * col_val[p0 + j]
    return mk, A, gmin, gmax, lo, ln, ptr, vals


# --------------------------------------------------------------------------- structure


@dataclass(frozen=True, eq=False)
class StepOperator:
    """Everything of the structure that depends on the time step only.

    Attributes
    ----------
    structure : StructureOperator
        Factors, sweep rows and residual flexibility of the reduced structure.
    surface : SurfaceCoupling
        The contact surface per element.
    """

    structure: StructureOperator
    surface: SurfaceCoupling


def split_lu(lu: spla.SuperLU) -> LUFactors:
    """SuperLU factors as strictly triangular rows in envelope form and inverse diagonals
    (see :func:`_lu_solve`)."""
    L_ptr, L_start, L_val, L_inv_diag = _envelope_rows(sp.csr_matrix(lu.L), lower=True)
    U_ptr, U_start, U_val, U_inv_diag = _envelope_rows(sp.csr_matrix(lu.U), lower=False)
    return LUFactors(
        L_ptr=L_ptr,
        L_start=L_start,
        L_val=L_val,
        L_inv_diag=L_inv_diag,
        U_ptr=U_ptr,
        U_start=U_start,
        U_val=U_val,
        U_inv_diag=U_inv_diag,
        perm_r=lu.perm_r.astype(np.int64),
        perm_c=lu.perm_c.astype(np.int64),
    )


def _envelope_rows(
    F: sp.csr_matrix, lower: bool
) -> tuple[IntArray, IntArray, FloatArray, FloatArray]:
    """The strictly lower (``lower``) or upper triangle of the triangular factor ``F`` in
    envelope form and its inverse diagonal: ``(ptr, start, values, 1 / diag)``, row ``i``
    holding ``values[ptr[i]:ptr[i + 1]]`` of the columns from ``start[i]`` on."""
    d = F.diagonal()
    strict = sp.csr_matrix(sp.tril(F, k=-1) if lower else sp.triu(F, k=1))
    strict.sort_indices()
    n = F.shape[0]
    ptr = np.zeros(n + 1, dtype=np.int64)
    start = np.zeros(n, dtype=np.int64)
    vals: list[FloatArray] = []
    for i in range(n):
        idx = strict.indices[strict.indptr[i] : strict.indptr[i + 1]]
        if len(idx) == 0:
            start[i] = i
            ptr[i + 1] = ptr[i]
            continue
        row = np.zeros(idx[-1] - idx[0] + 1)
        row[idx - idx[0]] = strict.data[strict.indptr[i] : strict.indptr[i + 1]]
        start[i] = idx[0]
        vals.append(row)
        ptr[i + 1] = ptr[i] + len(row)
    values: FloatArray = np.concatenate(vals) if vals else np.zeros(0)
    return ptr, start, values, 1.0 / d


@lru_cache(maxsize=8)
def _surface_map(reduced: ReducedStructure) -> tuple[IntArray, FloatArray, IntArray]:
    """Per surface element: the reduced DOFs its four DOFs depend on (``el_gen``, padded
    with -1), the rows of ``T`` for its DOFs on those (``el_map``, (n_el, 4, m)), and the
    rows of the residual flexibility (-1 where none). They depend on the reduced structure
    only, not on the time step: built once for every speed's operator."""
    surf = reduced.structure.surface
    d = surf.dofs
    n_el = d.shape[0]
    rows = reduced.T.tocsr()[np.maximum(d, 0).ravel()]
    rows = sp.csr_matrix(rows.multiply((d.ravel() >= 0)[:, None]))
    rows.eliminate_zeros()
    ptr, idx, val = rows.indptr, rows.indices, rows.data
    gens = [np.unique(idx[ptr[4 * e] : ptr[4 * e + 4]]).astype(np.int64) for e in range(n_el)]
    m = max(len(g) for g in gens)
    el_gen = -np.ones((n_el, m), dtype=np.int64)
    el_map = np.zeros((n_el, 4, m))
    for e, g in enumerate(gens):
        el_gen[e, : len(g)] = g
        for r in range(4):
            a, b = ptr[4 * e + r], ptr[4 * e + r + 1]
            np.add.at(el_map[e, r], np.searchsorted(g, idx[a:b]), val[a:b])
    el_res = np.where(d >= 0, reduced.residual_index[np.maximum(d, 0)], -1)
    return el_gen, el_map, el_res


@lru_cache(maxsize=8)
def step_operator(reduced: ReducedStructure, dt: float) -> StepOperator:
    """Factorise ``K̂ = K + a0 M + a1 C`` and precompute the contact columns."""
    a = newmark_constants(dt)
    Kh = (reduced.K + a[0] * reduced.M + a[1] * reduced.C).tocsc()
    # natural order: the reduced DOFs are ordered along the track, so the factors keep
    # the band (a fill-reducing order spreads them)
    lu = spla.splu(Kh, permc_spec="NATURAL", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    parts = split_lu(lu)
    surf = reduced.structure.surface
    el_gen, el_map, el_res = _surface_map(reduced)
    contact_dofs = np.unique(el_gen[el_gen >= 0]).astype(np.int64)
    cols = truncated_columns(contact_dofs, COLUMN_TOLERANCE, parts)
    sweep_rows = structure_rows(reduced.M.tocsr(), reduced.C.tocsr(), parts)
    mk, A, gmin, gmax, lo, ln, ptr, vals = element_vectors(
        el_gen, el_map, np.asarray(surf.length, dtype=float), cols
    )
    surface = SurfaceCoupling(
        x_start=surf.x_start,
        length=surf.length,
        gen=el_gen,
        n_gen=mk,
        coef=A,
        gen_min=gmin,
        gen_max=gmax,
        col_lo=lo,
        col_len=ln,
        col_ptr=ptr,
        col_val=vals,
        residual_row=el_res.astype(np.int64),
    )
    structure = StructureOperator(
        lu=parts, rows=sweep_rows, residual=np.ascontiguousarray(reduced.residual)
    )
    return StepOperator(structure=structure, surface=surface)


def structure_rows(M: sp.csr_matrix, C: sp.csr_matrix, lu: LUFactors) -> SweepRows:
    """The per-step structure data of the kernel in the layouts its sweeps want.

    - the mass/damping product ``M tmp1 + C tmp2`` on the union pattern of M and C, row
      ``i`` being the right-hand side row the forward sweep needs at its row ``i``
      (``perm_r`` applied): the first ``ELL_WIDTH`` entries of each row in fixed-width
      arrays (columns, zero-padded values, padding pointing at column 0), the rest in an
      overflow CSR;
    - the strictly triangular rows of L and U that reach at most ``SWEEP_BAND`` columns
      from the diagonal, as ``L_band[i, d-1] = L[i, i-d]``, ``U_band[i, d-1] = U[i, i+d]``
      with flags; the sweeps keep the last ``SWEEP_BAND`` results in registers for those
      rows, so each row waits for one multiply-add of the previous one; the other rows use
      the envelope storage of ``lu``.
    """
    Sp, Si, Mx, Cx = _merged_csr(M, C)
    n = len(Sp) - 1
    order = np.empty(n, dtype=np.int64)
    order[lu.perm_r] = np.arange(n)  # forward row i <- rhs row
    counts = np.diff(Sp)
    Ei = np.zeros((n, ELL_WIDTH), dtype=np.int64)
    Em = np.zeros((n, ELL_WIDTH))
    Ec = np.zeros((n, ELL_WIDTH))
    o_ptr = np.zeros(n + 1, dtype=np.int64)
    o_idx: list[IntArray] = []
    o_m: list[FloatArray] = []
    o_c: list[FloatArray] = []
    for i, r in enumerate(order):
        a, b = Sp[r], Sp[r + 1]
        k = min(ELL_WIDTH, int(counts[r]))
        Ei[i, :k] = Si[a : a + k]
        Em[i, :k] = Mx[a : a + k]
        Ec[i, :k] = Cx[a : a + k]
        o_idx.append(Si[a + k : b])
        o_m.append(Mx[a + k : b])
        o_c.append(Cx[a + k : b])
        o_ptr[i + 1] = o_ptr[i] + (b - a - k)
    if not np.all(lu.L_inv_diag == 1.0):
        raise ValueError("the forward sweep expects the unit lower factor of SuperLU")
    Lb, Lreg = _banded_rows(lu.L_ptr, lu.L_start, lu.L_val, lower=True)
    Ub, Ureg = _banded_rows(lu.U_ptr, lu.U_start, lu.U_val, lower=False)
    Ub *= lu.U_inv_diag[:, None]  # the banded rows of U divided by the diagonal
    return SweepRows(
        ell_col=Ei,
        ell_mass=Em,
        ell_damping=Ec,
        overflow_ptr=o_ptr,
        overflow_col=np.concatenate(o_idx).astype(np.int64),
        overflow_mass=np.concatenate(o_m),
        overflow_damping=np.concatenate(o_c),
        L_band=Lb,
        L_banded=Lreg,
        U_band=Ub,
        U_banded=Ureg,
    )


def _banded_rows(
    ptr: IntArray, start: IntArray, vals: FloatArray, lower: bool
) -> tuple[FloatArray, BoolArray]:
    """The rows of a strictly triangular factor in envelope form that reach at most
    ``SWEEP_BAND`` columns from the diagonal: ``(band, regular)`` with
    ``band[i, d - 1]`` the entry ``d`` columns away, shape (n, SWEEP_BAND), and the flags
    of those rows, shape (n,)."""
    n = len(ptr) - 1
    band = np.zeros((n, SWEEP_BAND))
    regular = np.zeros(n, dtype=bool)
    for i in range(n):
        p0, p1 = int(ptr[i]), int(ptr[i + 1])
        cols = int(start[i]) + np.arange(p1 - p0)
        dist = i - cols if lower else cols - i
        if p1 == p0 or dist.max() <= SWEEP_BAND:
            regular[i] = True
            band[i, dist - 1] = vals[p0:p1]
    return band, regular


def _merged_csr(
    M: sp.csr_matrix, C: sp.csr_matrix
) -> tuple[IntArray, IntArray, FloatArray, FloatArray]:
    """``(indptr, indices, M values, C values)`` on the union pattern of M and C."""
    S = sp.csr_matrix(abs(M) + abs(C))
    S.sort_indices()
    rows = np.repeat(np.arange(S.shape[0]), np.diff(S.indptr))
    mv = np.asarray(M[rows, S.indices]).ravel()
    cv = np.asarray(C[rows, S.indices]).ravel()
    return S.indptr.astype(np.int64), S.indices.astype(np.int64), mv, cv


def csr_parts(A: npt.ArrayLike) -> tuple[IntArray, IntArray, FloatArray]:
    """``(indptr, indices, data)`` of a matrix in CSR, int64 indices."""
    S = sp.csr_matrix(A)
    return S.indptr.astype(np.int64), S.indices.astype(np.int64), S.data.astype(float)


# --------------------------------------------------------------------------- train


@lru_cache(maxsize=8)
def vehicle_step_operator(vehicle: VehicleModel, dt: float) -> VehicleOperator:
    """:func:`vehicle_operator` for the time step ``dt`` [s], kept for the train's next
    passages at that step (a study passes one train at one speed over many profiles; the
    kernel only reads it)."""
    return vehicle_operator(vehicle, newmark_constants(dt))


def vehicle_operator(vehicle: VehicleModel, a: FloatArray) -> VehicleOperator:
    """The train for the Newmark constants ``a`` (:func:`newmark_constants`): its mass and
    damping in CSR, the banded Cholesky factor of ``K̂v = K + a0 M + a1 C`` and its
    compliance at the wheels."""
    Mv, Cv, Kv = vehicle.M, vehicle.C, vehicle.K
    Kv_hat = Kv + a[0] * Mv + a[1] * Cv
    Kv_band = _banded_cholesky(Kv_hat)
    wd = np.asarray(vehicle.wheel_dofs, dtype=np.int64)
    Gv = _vehicle_compliance(Kv_hat, wd)
    Mp, Mi, Mx = csr_parts(Mv)
    Cp, Ci, Cx = csr_parts(Cv)
    return VehicleOperator(
        mass_ptr=Mp,
        mass_col=Mi,
        mass_val=Mx,
        damping_ptr=Cp,
        damping_col=Ci,
        damping_val=Cx,
        stiffness_band=Kv_band,
        compliance=Gv,
        wheel_dof=wd,
        gravity=np.ascontiguousarray(vehicle.gravity_load, dtype=float),
    )


def _vehicle_compliance(Kv_hat: FloatArray, wheel_dofs: IntArray) -> FloatArray:
    """``K̂v⁻¹`` at the wheel DOFs, shape (n_wheels, n_wheels) [m/N], with the couplings
    below ``VEHICLE_COUPLING_TOLERANCE`` of the geometric mean of their diagonals set to
    zero (they decay by orders of magnitude per bogie along a train and would otherwise
    make the contact system dense; below round-off, they do not change the forces)."""
    Gv = np.linalg.inv(Kv_hat)[np.ix_(wheel_dofs, wheel_dofs)]
    d = np.sqrt(np.abs(np.diag(Gv)))
    Gv[np.abs(Gv) < VEHICLE_COUPLING_TOLERANCE * np.outer(d, d)] = 0.0
    return np.ascontiguousarray(Gv)


def _banded_cholesky(A: FloatArray) -> FloatArray:
    """Upper banded Cholesky factor of the SPD matrix ``A`` (scipy layout)."""
    i, j = np.nonzero(A)
    u = int(np.max(np.abs(i - j))) if len(i) else 0
    n = A.shape[0]
    ab = np.zeros((u + 1, n))
    for k in range(u + 1):
        ab[u - k, k:] = np.diagonal(A, offset=k)
    return np.ascontiguousarray(sla.cholesky_banded(ab, lower=False))
