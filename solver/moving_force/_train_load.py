"""Train load operator shared by the moving-force and the static analyses.

For a train moving over the bridge, the front axle at ``s_n = n dx`` puts axle ``k`` (at
``a_k`` behind the front) at ``s_n - a_k``. Any linear functional of the load — the modal
force of a mode, the static deflection at a point through its influence line — is then
``sum_k P_k g(s_n - a_k)`` over the axles on the bridge, with ``g`` a nodal field
interpolated on the mesh. The operator below collects those sums as one sparse matrix so that
``T @ nodal_fields`` gives all of them at once.
"""

from __future__ import annotations

import numba
import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from solver.model.beam import hermite_shape
from solver.model.bridge import BridgeMesh
from solver.model.trains import Train

#: Rows (front positions) of a block of the compiled accumulation, the unit shared among
#: threads.
ROWS = 256

_F = NDArray[np.float64]
_I = NDArray[np.int64]
#: The arguments of the compiled accumulation after its output (:func:`_loaded_args`).
_LoadArgs = tuple[_F, _I, _F, _F, _F, _F, _I, _I, float, float, int]


def front_positions_count(train: Train, bridge_length: float, dx: float) -> int:
    """Number of front-axle positions ``0, dx, …`` until the last axle has left the bridge."""
    return int(np.floor((train.length + bridge_length) / dx + 1e-9)) + 2


def train_load_operator(
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    n_steps: int,
    derivative: int = 0,
    element_wise: bool = False,
) -> sp.csr_matrix:
    """Sparse operator ``T``, shape (n_steps, n_dof): ``(T @ g)[n] = sum_k P_k g(n dx - a_k)``.

    With ``derivative=1`` the operator sums the slopes ``g'`` instead (the rate of change of
    the loaded field per metre of train travel). With ``element_wise`` it acts on element
    fields (4 values per element, shape (4 n_elements, k); see
    :mod:`solver.moving_force.forces`) instead of nodal ones.

    Parameters
    ----------
    mesh : BridgeMesh
        Finite-element model whose nodal fields ``g`` (shape (n_dof, k)) will be loaded.
    train : Train
        Axle positions behind the front axle [m] and loads [N].
    dx : float
        Spatial step of the front axle [m].
    n_steps : int
        Number of front positions ``n = 0 .. n_steps - 1``.
    derivative : {0, 1}
        Field (0) or its slope along the deck (1).
    """
    L = mesh.bridge.length
    a = train.positions
    n_first = np.ceil(a / dx - 1e-12).astype(np.int64)
    n_last = np.minimum(np.floor((a + L) / dx + 1e-12).astype(np.int64), n_steps - 1)
    counts = np.maximum(n_last - n_first + 1, 0)
    axle = np.repeat(np.arange(train.n_axles), counts)
    starts = np.repeat(n_first - np.concatenate(([0], np.cumsum(counts)[:-1])), counts)
    n_idx = np.arange(axle.size) + starts
    x = np.clip(n_idx * dx - a[axle], 0.0, L)
    e, xi = mesh.locate(x)
    vals = hermite_shape(xi, mesh.lengths[e], derivative) * train.loads[axle][:, None]
    if element_wise:
        cols = 4 * e[:, None] + np.arange(4)[None, :]
        n_cols = 4 * len(mesh.lengths)
    else:
        n1, n2 = mesh.elements[e, 0], mesh.elements[e, 1]
        cols = np.stack((2 * n1, 2 * n1 + 1, 2 * n2, 2 * n2 + 1), axis=-1)
        n_cols = mesh.n_dof
    rows = np.repeat(n_idx, 4)
    op = sp.csr_matrix((vals.ravel(), (rows, cols.ravel())), shape=(n_steps, n_cols))
    op.sum_duplicates()
    return op


def loaded_fields(
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    n_steps: int,
    nodal: NDArray[np.float64],
    derivative: int = 0,
    element_wise: bool = False,
) -> NDArray[np.float64]:
    """``sum_k P_k g_j(n dx - a_k)`` for nodal fields ``g`` (n_dof, k) → (k, n_steps), time last.

    With ``element_wise`` the fields are element fields (4 n_elements, k). The sums are
    accumulated by a compiled loop over the axles and their positions on the bridge (the
    same sums as ``train_load_operator(...) @ nodal``, to round-off, without building the
    sparse operator). :func:`loaded_fields_by_step` gives the same sums step-major."""
    return loaded_fields_by_step(mesh, train, dx, n_steps, nodal, derivative, element_wise).T


def _loaded_args(
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    n_steps: int,
    nodal: NDArray[np.float64],
    derivative: int,
    element_wise: bool,
) -> _LoadArgs:
    """The arguments of the compiled accumulation after its output: the fields, their rows
    per element, the mesh, the axles and the range of front positions each is on the
    bridge."""
    if derivative not in (0, 1):
        raise ValueError(f"derivative = {derivative!r}: expected 0 or 1")
    L = mesh.bridge.length
    a = np.ascontiguousarray(train.positions, dtype=np.float64)
    n_first = np.ceil(a / dx - 1e-12).astype(np.int64)
    n_last = np.minimum(np.floor((a + L) / dx + 1e-12).astype(np.int64), n_steps - 1)
    if element_wise:
        cols = 4 * np.arange(len(mesh.lengths), dtype=np.int64)[:, None] + np.arange(4)
    else:
        n1, n2 = mesh.elements[:, 0].astype(np.int64), mesh.elements[:, 1].astype(np.int64)
        cols = np.stack((2 * n1, 2 * n1 + 1, 2 * n2, 2 * n2 + 1), axis=-1)
    return (
        np.ascontiguousarray(nodal, dtype=np.float64),
        np.ascontiguousarray(cols),
        np.ascontiguousarray(mesh.x_start, dtype=np.float64),
        np.ascontiguousarray(mesh.lengths, dtype=np.float64),
        a,
        np.ascontiguousarray(train.loads, dtype=np.float64),
        n_first,
        n_last,
        float(dx),
        float(L),
        int(derivative),
    )


def loaded_fields_by_step(
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    n_steps: int,
    nodal: NDArray[np.float64],
    derivative: int = 0,
    element_wise: bool = False,
) -> NDArray[np.float64]:
    """As :func:`loaded_fields`, shape (n_steps, k): one contiguous row per front position."""
    out = np.empty((n_steps, nodal.shape[1]))
    loaded_fields_into(out, (), mesh, train, dx, nodal, element_wise, derivative)
    return out


def loaded_fields_into(
    step_major: NDArray[np.float64],
    point_major: tuple[NDArray[np.float64], ...],
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    nodal: NDArray[np.float64],
    element_wise: bool = False,
    derivative: int = 0,
) -> None:
    """The sums of :func:`loaded_fields` written where the sweep reads them, without the
    whole table: the first ``m`` fields (``step_major``, shape (n_steps, m)) one row per
    front position, the next ones in groups (each array of ``point_major``, shape
    (k_g, n_steps)) one row per field, in the order of the columns of ``nodal``. Each block
    of :data:`ROWS` front positions is summed in a buffer of its own and copied out from
    there (:func:`_accumulate`)."""
    n_steps = step_major.shape[0]
    if len(point_major) > 2:
        raise ValueError("point_major: expected at most two arrays")
    empty = np.empty((0, n_steps))
    first, second = (*point_major, empty, empty)[:2]
    k = step_major.shape[1] + first.shape[0] + second.shape[0]
    if nodal.shape[1] != k or first.shape[1] != n_steps or second.shape[1] != n_steps:
        raise ValueError(
            f"outputs of {k} fields over {n_steps} steps for nodal fields of shape {nodal.shape}"
        )
    args = _loaded_args(mesh, train, dx, n_steps, nodal, derivative, element_wise)
    _accumulate(step_major, first, second, *args)


def loaded_extremes(
    mesh: BridgeMesh,
    train: Train,
    dx: float,
    n_steps: int,
    nodal: NDArray[np.float64],
    element_wise: bool = False,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The largest and the smallest value over the front positions of each loaded field of
    :func:`loaded_fields`, shape (k,) each, without the (k, n_steps) table: the same sums,
    block by block of rows, reduced where they are made."""
    args = _loaded_args(mesh, train, dx, n_steps, nodal, 0, element_wise)
    top = np.empty(nodal.shape[1])
    bottom = np.empty(nodal.shape[1])
    _extremes(top, bottom, n_steps, *args)
    return top, bottom


@numba.njit(cache=True, inline="always")
def _add_rows(
    out: NDArray[np.float64],
    r0: int,
    r1: int,
    fields: NDArray[np.float64],
    cols: NDArray[np.int64],
    x_start: NDArray[np.float64],
    lengths: NDArray[np.float64],
    a: NDArray[np.float64],
    loads: NDArray[np.float64],
    n_first: NDArray[np.int64],
    n_last: NDArray[np.int64],
    dx: float,
    L: float,
    derivative: int,
) -> None:  # pragma: no cover - compiled
    """The sums of the front positions ``r0 .. r1 - 1`` into the rows ``n - r0`` of ``out``,
    the axles in their order: ``out[n - r0, j] += P_k Σ_i H_i(x) fields[cols[e, i], j]`` for
    each axle ``k`` on the bridge, ``x = n dx - a_k`` in element ``e``."""
    n_el = x_start.size
    k = fields.shape[1]
    for ax in range(a.size):
        P = loads[ax]
        for n in range(max(n_first[ax], r0), min(n_last[ax] + 1, r1)):
            x = min(max(n * dx - a[ax], 0.0), L)
            lo, hi = 0, n_el  # searchsorted(x_start, x, "right") - 1, clipped
            while lo < hi:
                mid = (lo + hi) // 2
                if x_start[mid] <= x:
                    lo = mid + 1
                else:
                    hi = mid
            e = min(max(lo - 1, 0), n_el - 1)
            le = lengths[e]
            s = min(max((x - x_start[e]) / le, 0.0), 1.0)
            s2 = s * s
            s3 = s2 * s
            if derivative == 0:
                h0 = 1.0 - 3.0 * s2 + 2.0 * s3
                h1 = le * (s - 2.0 * s2 + s3)
                h2 = 3.0 * s2 - 2.0 * s3
                h3 = le * (-s2 + s3)
            else:
                h0 = (-6.0 * s + 6.0 * s2) / le
                h1 = 1.0 - 4.0 * s + 3.0 * s2
                h2 = (6.0 * s - 6.0 * s2) / le
                h3 = -2.0 * s + 3.0 * s2
            c0, c1, c2, c3 = cols[e, 0], cols[e, 1], cols[e, 2], cols[e, 3]
            h0 *= P
            h1 *= P
            h2 *= P
            h3 *= P
            r = n - r0
            for j in range(k):
                out[r, j] += (
                    h0 * fields[c0, j]
                    + h1 * fields[c1, j]
                    + h2 * fields[c2, j]
                    + h3 * fields[c3, j]
                )


@numba.njit(cache=True, inline="always")
def _block_sums(
    blk: int,
    n_rows: int,
    fields: NDArray[np.float64],
    cols: NDArray[np.int64],
    x_start: NDArray[np.float64],
    lengths: NDArray[np.float64],
    a: NDArray[np.float64],
    loads: NDArray[np.float64],
    n_first: NDArray[np.int64],
    n_last: NDArray[np.int64],
    dx: float,
    L: float,
    derivative: int,
) -> NDArray[np.float64]:  # pragma: no cover - compiled
    """The sums of the front positions of block ``blk`` (:data:`ROWS` rows, fewer in the
    last of ``n_rows``) in a buffer of their own, (rows, fields), the axles in their order:
    the sums are the same whatever the blocks are shared out among the threads."""
    r0 = blk * ROWS
    r1 = min(r0 + ROWS, n_rows)
    buf = np.zeros((r1 - r0, fields.shape[1]))
    _add_rows(
        buf, r0, r1, fields, cols, x_start, lengths, a, loads, n_first, n_last, dx, L,
        derivative,
    )  # fmt: skip
    return buf


@numba.njit(cache=True, parallel=True)
def _accumulate(
    step_major: NDArray[np.float64],
    first: NDArray[np.float64],
    second: NDArray[np.float64],
    fields: NDArray[np.float64],
    cols: NDArray[np.int64],
    x_start: NDArray[np.float64],
    lengths: NDArray[np.float64],
    a: NDArray[np.float64],
    loads: NDArray[np.float64],
    n_first: NDArray[np.int64],
    n_last: NDArray[np.int64],
    dx: float,
    L: float,
    derivative: int,
) -> None:  # pragma: no cover - compiled
    """``P_k Σ_i H_i(x) fields[cols[e, i], j]`` summed over the axles ``k`` on the bridge at
    every front position ``n`` (``x = n dx - a_k`` in element ``e``), block by block of
    :data:`ROWS` rows shared out among the threads (:func:`_block_sums`); the first fields
    copied into ``step_major`` (rows × fields), the next into ``first`` and then ``second``
    (fields × rows)."""
    n_rows = step_major.shape[0]
    m = step_major.shape[1]
    m1 = m + first.shape[0]
    k = fields.shape[1]
    for blk in numba.prange((n_rows + ROWS - 1) // ROWS):
        buf = _block_sums(
            blk, n_rows, fields, cols, x_start, lengths, a, loads, n_first, n_last, dx, L,
            derivative,
        )  # fmt: skip
        r0 = blk * ROWS
        for r in range(buf.shape[0]):
            for j in range(m):
                step_major[r0 + r, j] = buf[r, j]
        for j in range(m, m1):
            for r in range(buf.shape[0]):
                first[j - m, r0 + r] = buf[r, j]
        for j in range(m1, k):
            for r in range(buf.shape[0]):
                second[j - m1, r0 + r] = buf[r, j]


@numba.njit(cache=True, parallel=True)
def _extremes(
    top: NDArray[np.float64],
    bottom: NDArray[np.float64],
    n_rows: int,
    fields: NDArray[np.float64],
    cols: NDArray[np.int64],
    x_start: NDArray[np.float64],
    lengths: NDArray[np.float64],
    a: NDArray[np.float64],
    loads: NDArray[np.float64],
    n_first: NDArray[np.int64],
    n_last: NDArray[np.int64],
    dx: float,
    L: float,
    derivative: int,
) -> None:  # pragma: no cover - compiled
    """``top[j]``, ``bottom[j]``: the largest and smallest of the sums of :func:`_accumulate`
    over its ``n_rows`` rows, each block of rows (:func:`_block_sums`, the same sums to the
    bit) reduced where it is summed."""
    k = fields.shape[1]
    n_blk = (n_rows + ROWS - 1) // ROWS
    hi = np.empty((n_blk, k))
    lo = np.empty((n_blk, k))
    for blk in numba.prange(n_blk):
        buf = _block_sums(
            blk, n_rows, fields, cols, x_start, lengths, a, loads, n_first, n_last, dx, L,
            derivative,
        )  # fmt: skip
        for j in range(k):
            hi[blk, j] = buf[0, j]
            lo[blk, j] = buf[0, j]
        for r in range(1, buf.shape[0]):
            for j in range(k):
                v = buf[r, j]
                hi[blk, j] = v if v > hi[blk, j] else hi[blk, j]
                lo[blk, j] = v if v < lo[blk, j] else lo[blk, j]
    for j in range(k):
        t = hi[0, j]
        b = lo[0, j]
        for blk in range(1, n_blk):
            t = hi[blk, j] if hi[blk, j] > t else t
            b = lo[blk, j] if lo[blk, j] < b else b
        top[j] = t
        bottom[j] = b
