"""Numba time loop of the coupled train–track–bridge model (see :mod:`solver.interaction.passage`).

Newmark average acceleration on two blocks, coupled only through the contact forces:

- the structure (reduced coordinates ``z``): ``K̂s z = r_s + Σ_j F_j g_j``, with the sparse
  LU factors of ``K̂s`` (SuperLU) and precomputed, truncated columns ``K̂s⁻¹ e_k``;
- the vehicle: ``K̂v u = r_v − E F`` with the dense inverse of ``K̂v``.

The contact forces ``F`` of the active wheels solve the small system
``(1/k + Gv + Gs + R) F = u_w⁰ − u_r⁰ − r`` (``R`` the residual flexibility of the truncated
modes); the active set is iterated within the step.

:func:`run_kernel` takes its inputs as the named tuples of :mod:`solver.interaction._kernel_inputs`.
Each phase of a step is a function inlined into the loop (``inline="always"``, so that the
compiled loop is the one of a single function): the wheels' coupling
(:func:`_locate_wheels`), the predictors of structure and vehicle
(:func:`_structure_predictor`, :func:`_vehicle_predictor`), the contact system
(:func:`_compliance`, :func:`_contact_forces`), the updates and the outputs.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import numpy.typing as npt
from numba import njit

from solver._numba_cache import compiled_for_this_processor
from solver.interaction._kernel_inputs import ELL_WIDTH

__all__ = ["run_kernel"]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]


class _Wheels(NamedTuple):
    """Per-wheel coupling data of the current step (``nw`` wheelsets, ``m`` DOFs per
    element); see :func:`_locate_wheels`."""

    on: BoolArray  # (nw,) on the modelled surface
    element: IntArray  # (nw,) current element, -1 off the surface
    n_gen: IntArray  # (nw,) reduced DOFs of the element
    gen: IntArray  # (nw, m) those DOFs
    coef: FloatArray  # (nw, m) their coupling weights at the wheel
    gen_min: IntArray  # (nw,)
    gen_max: IntArray  # (nw,)
    col_lo: IntArray  # (nw,) window of the wheel's structure column
    col_hi: IntArray  # (nw,)
    residual_row: IntArray  # (nw, 4) rows of the residual flexibility, -1 where none
    shape: FloatArray  # (nw, 4) Hermite weights of the element DOFs at the wheel
    s: FloatArray  # (nw,) local coordinate of the wheel in its element
    col_ptr: IntArray  # (nw,) the element's cubic column K̂s⁻¹ g(s) in SurfaceCoupling.col_val
    irregularity: FloatArray  # (nw,) rail irregularity under the wheel [m]
    profile_at: IntArray  # (nw,) the profile interval of the wheel's last position


class _Work(NamedTuple):
    """Work vectors of a step (``n`` reduced DOFs, ``nv`` vehicle DOFs, ``nw`` wheels)."""

    tmp1: FloatArray  # (n,) a0 z + a2 ż + a3 z̈
    tmp2: FloatArray  # (n,) a1 z + a4 ż + a5 z̈
    y: FloatArray  # (n,) structure predictor, then the new z
    sweep: FloatArray  # (n,) the triangular sweeps' vector
    rhs_v: FloatArray  # (nv,)
    tv1: FloatArray  # (nv,)
    tv2: FloatArray  # (nv,)
    yv: FloatArray  # (nv,) vehicle predictor, then the new u
    rail0: FloatArray  # (nw,) rail displacement under each wheel from the predictor
    gap: FloatArray  # (nw,) right-hand side of the contact system
    G: FloatArray  # (nw, nw) compliance matrix, lower triangle within its envelope
    first: IntArray  # (nw,) first wheel each wheel is coupled to (the envelope)
    has_res: BoolArray  # (nw,) wheel on a DOF with residual flexibility
    gv_first: IntArray  # (nw,) first wheel each wheel is coupled to through the vehicle
    active: BoolArray  # (nw,) wheels in contact
    forces: FloatArray  # (nw,) contact forces [N]
    idx: IntArray  # (nw,) active wheels
    env: IntArray  # (nw,) envelope of the active system
    A: FloatArray  # (nw, nw) the active system
    rhs: FloatArray  # (nw,) its right-hand side, then the forces


# --------------------------------------------------------------------------- small solvers


@njit(inline="always")
def _envelope_cholesky_solve(A, env, b, n):  # type: ignore[no-untyped-def]
    """Solve the leading ``n × n`` SPD block in place, ``b`` becomes x.

    Only the lower triangle within the envelope is read: row ``p`` holds columns
    ``env[p] .. p`` (``env`` non-decreasing is not required); entries left of the envelope
    are zero, and so are those of the Cholesky factor, which overwrites the envelope.
    """
    for p in range(n):
        e_p = env[p]
        for q in range(e_p, p):
            s = A[p, q]
            k0 = e_p if e_p > env[q] else env[q]
            for k in range(k0, q):
                s -= A[p, k] * A[q, k]
            A[p, q] = s / A[q, q]
        s = A[p, p]
        for k in range(e_p, p):
            s -= A[p, k] * A[p, k]
        A[p, p] = np.sqrt(s)
    for p in range(n):
        s = b[p]
        for k in range(env[p], p):
            s -= A[p, k] * b[k]
        b[p] = s / A[p, p]
    for p in range(n - 1, -1, -1):
        b[p] /= A[p, p]
        x = b[p]
        for k in range(env[p], p):
            b[k] -= A[p, k] * x


@njit(inline="always")
def _band_solve(ab, b, x):  # type: ignore[no-untyped-def]
    """Solve ``A x = b`` with ``A = Uᵀ U`` and U upper banded as from
    ``scipy.linalg.cholesky_banded`` (``U[i, j] = ab[u + i - j, j]``)."""
    u = ab.shape[0] - 1
    n = b.shape[0]
    for j in range(n):
        acc = b[j]
        for i in range(max(0, j - u), j):
            acc -= ab[u + i - j, j] * x[i]
        x[j] = acc / ab[u, j]
    for i in range(n - 1, -1, -1):
        acc = x[i]
        for j in range(i + 1, min(n, i + u + 1)):
            acc -= ab[u + i - j, j] * x[j]
        x[i] = acc / ab[u, i]


@njit(inline="always")
def _csr_matvec_add(p, idx, val, x, alpha, out):  # type: ignore[no-untyped-def]
    """``out += alpha · A x`` with ``A`` in CSR ``(p, idx, val)``."""
    n = out.shape[0]
    for i in range(n):
        s = 0.0
        for k in range(p[i], p[i + 1]):
            s += val[k] * x[idx[k]]
        out[i] += alpha * s


# --------------------------------------------------------------------------- time loop


@njit(inline="always")
def _new_wheels(nw, m):  # type: ignore[no-untyped-def]
    """Zeroed per-wheel data (:class:`_Wheels`), no wheel in an element yet."""
    return _Wheels(
        on=np.zeros(nw, dtype=np.bool_),
        element=-np.ones(nw, dtype=np.int64),
        n_gen=np.zeros(nw, dtype=np.int64),
        gen=np.empty((nw, m), dtype=np.int64),
        coef=np.zeros((nw, m)),
        gen_min=np.zeros(nw, dtype=np.int64),
        gen_max=np.zeros(nw, dtype=np.int64),
        col_lo=np.zeros(nw, dtype=np.int64),
        col_hi=np.zeros(nw, dtype=np.int64),
        residual_row=np.empty((nw, 4), dtype=np.int64),
        shape=np.zeros((nw, 4)),
        s=np.zeros(nw),
        col_ptr=np.zeros(nw, dtype=np.int64),
        irregularity=np.zeros(nw),
        profile_at=np.zeros(nw, dtype=np.int64),
    )


@njit(inline="always")
def _new_work(n, nv, nw, Gv, F_prev, unilateral):  # type: ignore[no-untyped-def]
    """Work vectors (:class:`_Work`): the vehicle envelope of the contact system from the
    vehicle compliance ``Gv``, the active set and the forces from ``F_prev``."""
    # first wheel each wheel is coupled to through the vehicle alone
    gv_first = np.zeros(nw, dtype=np.int64)
    for i in range(nw):
        gv_first[i] = i
        for j in range(i):
            if Gv[i, j] != 0.0:
                gv_first[i] = j
                break
    active = np.ones(nw, dtype=np.bool_)
    for i in range(nw):
        active[i] = F_prev[i] > 0.0 or not unilateral
    return _Work(
        tmp1=np.zeros(n),
        tmp2=np.zeros(n),
        y=np.zeros(n),
        sweep=np.zeros(n),
        rhs_v=np.zeros(nv),
        tv1=np.zeros(nv),
        tv2=np.zeros(nv),
        yv=np.zeros(nv),
        rail0=np.zeros(nw),
        gap=np.zeros(nw),
        G=np.zeros((nw, nw)),
        first=np.zeros(nw, dtype=np.int64),
        has_res=np.zeros(nw, dtype=np.bool_),
        gv_first=gv_first,
        active=active,
        forces=F_prev.copy(),
        idx=np.zeros(nw, dtype=np.int64),
        env=np.zeros(nw, dtype=np.int64),
        A=np.zeros((nw, nw)),
        rhs=np.zeros(nw),
    )


@njit(inline="always")
def _profile_at(x, px, pr, slope, j):  # type: ignore[no-untyped-def]
    """The profile ``(px, pr)`` at ``x`` [m] by linear interpolation, 0 outside it, with
    ``np.interp``'s arithmetic (the same value bit for bit); ``j`` is the interval of an
    earlier position (a start for the search, the wheels move forward). Returns the value and
    the interval of ``x``."""
    n = px.shape[0]
    if n == 0 or x < px[0] or x > px[n - 1]:
        return 0.0, j
    if x == px[n - 1]:
        return pr[n - 1], j
    if px[j] > x:
        j = np.searchsorted(px, x, side="right") - 1
    while px[j + 1] <= x:
        j += 1
    if px[j] == x:
        return pr[j], j
    return slope[j] * (x - px[j]) + pr[j], j


@njit(inline="always")
def _taper_at(x, taper):  # type: ignore[no-untyped-def]
    """The cosine fade ``taper = [x_min, x_max, length]`` at ``x`` [m] (0 off the track,
    1 beyond the ramps), as :func:`solver.interaction.passage._taper`."""
    x_min, x_max, length = taper[0], taper[1], taper[2]
    if length <= 0.0:
        return 1.0 if x >= x_min and x <= x_max else 0.0
    u = min(max(min(x - x_min, x_max - x) / length, 0.0), 1.0)
    if u >= 1.0:
        return 1.0
    if u > 0.0:
        return 0.5 - 0.5 * np.cos(np.pi * u)
    return 0.0


@njit(inline="always")
def _column_at(col_val, q, ln_, s, s2, s3):  # type: ignore[no-untyped-def]
    """A wheel's structure column ``K̂s⁻¹ g(s) = Σ_p s^p V_p`` at entry ``q`` of its element's
    coefficients in ``col_val`` (the four vectors ``V_p`` of length ``ln_`` one after the
    other; ``s2``, ``s3`` the powers of the wheel's local coordinate ``s``)."""
    return (
        col_val[q] + s * col_val[q + ln_] + s2 * col_val[q + 2 * ln_] + (s3 * col_val[q + 3 * ln_])
    )


@njit(inline="always")
def _locate_wheels(t1, motion, surface, wh):  # type: ignore[no-untyped-def]
    """Wheel positions at time ``t1`` [s], the irregularity under them
    (``wh.irregularity``) and their coupling to the structure: weights ``wh.coef``, Hermite
    weights ``wh.shape``, and where their structure columns are: the cubic in ``wh.s`` at
    ``wh.col_ptr`` (independent of the state)."""
    x_wheel0, speed = motion.x_wheel0, motion.speed
    px, pr, slope, taper = motion.profile_x, motion.profile_r, motion.profile_slope, motion.taper
    r_w, r_at = wh.irregularity, wh.profile_at
    sf = surface
    el_x, el_h, el_gen, el_mk = sf.x_start, sf.length, sf.gen, sf.n_gen
    el_A, el_gmin, el_gmax, el_res = sf.coef, sf.gen_min, sf.gen_max, sf.residual_row
    ev_lo, ev_len, ev_ptr = sf.col_lo, sf.col_len, sf.col_ptr
    on, cur_el, mw, gen, coef = wh.on, wh.element, wh.n_gen, wh.gen, wh.coef
    gmin, gmax, wlo, whi = wh.gen_min, wh.gen_max, wh.col_lo, wh.col_hi
    res_i, Nw, w_s, w_ptr = wh.residual_row, wh.shape, wh.s, wh.col_ptr
    nw = x_wheel0.shape[0]
    n_el = el_x.shape[0]
    x_min = el_x[0]
    x_max = el_x[n_el - 1] + el_h[n_el - 1]
    for i in range(nw):
        x = x_wheel0[i] + speed * t1
        r, r_at[i] = _profile_at(x, px, pr, slope, r_at[i])
        r_w[i] = r * _taper_at(x, taper)
        on[i] = False
        if x >= x_min and x <= x_max:
            e = np.searchsorted(el_x, x, side="right") - 1
            if e < 0:
                e = 0
            if e > n_el - 1:
                e = n_el - 1
            h = el_h[e]
            s = (x - el_x[e]) / h
            Nw[i, 0] = 1.0 - 3.0 * s * s + 2.0 * s * s * s
            Nw[i, 1] = h * (s - 2.0 * s * s + s * s * s)
            Nw[i, 2] = 3.0 * s * s - 2.0 * s * s * s
            Nw[i, 3] = h * (-s * s + s * s * s)
            on[i] = True
            if e != cur_el[i]:
                # entering element e: its coupling c_k(s) and column K̂⁻¹ g(s) are
                # cubics in s with coefficients precomputed per element
                cur_el[i] = e
                mw[i] = el_mk[e]
                for k in range(el_mk[e]):
                    gen[i, k] = el_gen[e, k]
                gmin[i] = el_gmin[e]
                gmax[i] = el_gmax[e]
                for d in range(4):
                    res_i[i, d] = el_res[e, d]
                wlo[i] = ev_lo[e]
                whi[i] = ev_lo[e] + ev_len[e]
            s2 = s * s
            s3 = s2 * s
            for k in range(mw[i]):
                coef[i, k] = (
                    el_A[e, k, 0] + el_A[e, k, 1] * s + el_A[e, k, 2] * s2 + (el_A[e, k, 3] * s3)
                )
            w_s[i] = s
            w_ptr[i] = ev_ptr[e]
        else:
            cur_el[i] = -1


@njit(inline="always")
def _structure_predictor(structure, wk):  # type: ignore[no-untyped-def]
    """``wk.y = K̂s⁻¹ (M tmp1 + C tmp2)``: the product formed row by row inside the forward
    sweep of L, the short rows of L and U with their last results in registers (see
    :class:`SweepRows`)."""
    lu, rows = structure.lu, structure.rows
    Lp, Li, Lx = lu.L_ptr, lu.L_start, lu.L_val
    Up, Ui, Ux, Ud = lu.U_ptr, lu.U_start, lu.U_val, lu.U_inv_diag
    perm_c = lu.perm_c
    Ei, Em, Ec = rows.ell_col, rows.ell_mass, rows.ell_damping
    Op, Oi, Om, Oc = rows.overflow_ptr, rows.overflow_col, rows.overflow_mass, rows.overflow_damping
    Lb, Lreg, Ub, Ureg = rows.L_band, rows.L_banded, rows.U_band, rows.U_banded
    tmp1, tmp2, work, y = wk.tmp1, wk.tmp2, wk.sweep, wk.y
    n = y.shape[0]
    w1 = 0.0
    w2 = 0.0
    w3 = 0.0
    w4 = 0.0
    w5 = 0.0
    for i in range(n):
        acc = 0.0
        for k in range(ELL_WIDTH):
            j = Ei[i, k]
            acc += Em[i, k] * tmp1[j] + Ec[i, k] * tmp2[j]
        for k in range(Op[i], Op[i + 1]):
            j = Oi[k]
            acc += Om[k] * tmp1[j] + Oc[k] * tmp2[j]
        if Lreg[i]:
            acc -= Lb[i, 4] * w5 + Lb[i, 3] * w4 + Lb[i, 2] * w3 + Lb[i, 1] * w2
            acc -= Lb[i, 0] * w1
        else:
            p0 = Lp[i]
            c0 = Li[i]
            for k in range(Lp[i + 1] - p0):
                acc -= Lx[p0 + k] * work[c0 + k]
        x_ = acc  # L has a unit diagonal
        work[i] = x_
        w5 = w4
        w4 = w3
        w3 = w2
        w2 = w1
        w1 = x_
    w1 = 0.0
    w2 = 0.0
    w3 = 0.0
    w4 = 0.0
    w5 = 0.0
    for i in range(n - 1, -1, -1):
        if Ureg[i]:
            # the band is divided by the diagonal: one multiply-add on the chain
            acc = work[i] * Ud[i]
            acc -= Ub[i, 4] * w5 + Ub[i, 3] * w4 + Ub[i, 2] * w3 + Ub[i, 1] * w2
            x_ = acc - Ub[i, 0] * w1
        else:
            acc = work[i]
            p0 = Up[i]
            c0 = Ui[i]
            for k in range(Up[i + 1] - p0):
                acc -= Ux[p0 + k] * work[c0 + k]
            x_ = acc * Ud[i]
        work[i] = x_
        w5 = w4
        w4 = w3
        w3 = w2
        w2 = w1
        w1 = x_
    for i in range(n):
        y[i] = work[perm_c[i]]


@njit(inline="always")
def _rail_predictor(wh, wk):  # type: ignore[no-untyped-def]
    """``wk.rail0``: the rail displacement under each wheel from the structure predictor."""
    on, mw, gen, coef = wh.on, wh.n_gen, wh.gen, wh.coef
    y, ur0 = wk.y, wk.rail0
    for i in range(on.shape[0]):
        ur0[i] = 0.0
        if on[i]:
            u = 0.0
            for k in range(mw[i]):
                u += coef[i, k] * y[gen[i, k]]
            ur0[i] = u


@njit(inline="always")
def _contact_gap(r_wheel, wheel_dof, wk):  # type: ignore[no-untyped-def]
    """``wk.gap``: right-hand side of the contact system, the predicted wheel minus rail
    displacement minus the irregularity ``r_wheel`` under each wheel."""
    yv, ur0, b = wk.yv, wk.rail0, wk.gap
    for i in range(b.shape[0]):
        b[i] = yv[wheel_dof[i]] - ur0[i] - r_wheel[i]


@njit(inline="always")
def _vehicle_predictor(a, vehicle, state, wk):  # type: ignore[no-untyped-def]
    """``wk.yv = K̂v⁻¹ (f_g + M tv1 + C tv2)``, the vehicle without contact forces."""
    a0, a1, a2, a3, a4, a5 = a[0], a[1], a[2], a[3], a[4], a[5]
    uv, vv, av = state.u, state.u_vel, state.u_acc
    grav, rhs_v, tv1, tv2 = vehicle.gravity, wk.rhs_v, wk.tv1, wk.tv2
    nv = uv.shape[0]
    for i in range(nv):
        rhs_v[i] = grav[i]
        tv1[i] = a0 * uv[i] + a2 * vv[i] + a3 * av[i]
        tv2[i] = a1 * uv[i] + a4 * vv[i] + a5 * av[i]
    _csr_matvec_add(vehicle.mass_ptr, vehicle.mass_col, vehicle.mass_val, tv1, 1.0, rhs_v)
    _csr_matvec_add(vehicle.damping_ptr, vehicle.damping_col, vehicle.damping_val, tv2, 1.0, rhs_v)
    _band_solve(vehicle.stiffness_band, rhs_v, wk.yv)


@njit(inline="always")
def _compliance(R, Gv, col_val, wh, wk):  # type: ignore[no-untyped-def]
    """Compliance matrix ``wk.G = Gv + Gs + R`` of the wheels, lower triangle within its
    envelope: ``wk.first[i]`` is the first wheel j <= i that wheel i is coupled to (through
    the vehicle, an overlapping structure column or the residual flexibility ``R``)."""
    on, mw, gen, coef = wh.on, wh.n_gen, wh.gen, wh.coef
    gmin, gmax, wlo, whi = wh.gen_min, wh.gen_max, wh.col_lo, wh.col_hi
    res_i, Nw, w_s, w_ptr = wh.residual_row, wh.shape, wh.s, wh.col_ptr
    G, first, has_res, gv_first = wk.G, wk.first, wk.has_res, wk.gv_first
    nw = on.shape[0]
    for i in range(nw):
        has_res[i] = False
        if on[i] and R.shape[0] > 0:
            for d in range(4):
                if res_i[i, d] >= 0:
                    has_res[i] = True
    for i in range(nw):
        lo_i = gv_first[i]
        if on[i]:
            for j in range(lo_i):
                if on[j] and (
                    not (gmax[i] < wlo[j] or gmin[i] >= whi[j]) or (has_res[i] and has_res[j])
                ):
                    lo_i = j
                    break
        first[i] = lo_i
        for j in range(lo_i, i + 1):
            G[i, j] = Gv[i, j]
        if not on[i]:
            continue
        for j in range(lo_i, i + 1):
            if not on[j]:
                continue
            overlap = not (gmax[i] < wlo[j] or gmin[i] >= whi[j])
            if not overlap and not (has_res[i] and has_res[j]):
                continue
            s = 0.0
            sj = w_s[j]
            sj2 = sj * sj
            sj3 = sj2 * sj
            ln_ = whi[j] - wlo[j]
            for k in range(mw[i]):
                g = gen[i, k]
                if g >= wlo[j] and g < whi[j]:
                    q = w_ptr[j] + g - wlo[j]  # wheel j's column at DOF g
                    s += coef[i, k] * _column_at(col_val, q, ln_, sj, sj2, sj3)
            if has_res[i] and has_res[j]:
                for d1 in range(4):
                    p = res_i[i, d1]
                    if p < 0:
                        continue
                    for d2 in range(4):
                        q = res_i[j, d2]
                        if q >= 0:
                            s += Nw[i, d1] * R[p, q] * Nw[j, d2]
            G[i, j] += s


@njit(inline="always")
def _contact_forces(contact, wk):  # type: ignore[no-untyped-def]
    """Contact forces ``wk.forces`` of the active wheels from ``(1/k + G) F = gap``, the
    active set iterated (unilateral contact); returns the number of iterations."""
    inv_k, unilateral, max_iter = contact.inv_stiffness, contact.unilateral, contact.max_iterations
    active, F, idx, env, first = wk.active, wk.forces, wk.idx, wk.env, wk.first
    G, b, Abuf, bbuf = wk.G, wk.gap, wk.A, wk.rhs
    nw = F.shape[0]
    it = 0
    while True:
        it += 1
        na = 0
        for i in range(nw):
            if active[i]:
                idx[na] = i
                na += 1
        for i in range(nw):
            F[i] = 0.0
        if na > 0:
            q0 = 0
            for p in range(na):
                while idx[q0] < first[idx[p]]:
                    q0 += 1
                env[p] = q0
                for q in range(q0, p + 1):
                    Abuf[p, q] = G[idx[p], idx[q]]
                Abuf[p, p] += inv_k[idx[p]]
                bbuf[p] = b[idx[p]]
            _envelope_cholesky_solve(Abuf, env, bbuf, na)
            for p in range(na):
                F[idx[p]] = bbuf[p]
        if not unilateral or it >= max_iter:
            break
        changed = False
        for i in range(nw):
            if active[i] and F[i] < 0.0:
                active[i] = False
                changed = True
            elif not active[i]:
                delta = b[i]
                for j in range(first[i], i + 1):
                    delta -= G[i, j] * F[j]
                for j in range(i + 1, nw):
                    if first[j] <= i:
                        delta -= G[j, i] * F[j]
                if delta > 0.0:
                    active[i] = True
                    changed = True
        if not changed:
            break
    return it


@njit(inline="always")
def _newmark_vectors(a, state, wk):  # type: ignore[no-untyped-def]
    """The structure's predictor vectors ``tmp1``, ``tmp2`` of the state."""
    a0, a1, a2, a3, a4, a5 = a[0], a[1], a[2], a[3], a[4], a[5]
    z, zv, za, tmp1, tmp2 = state.z, state.z_vel, state.z_acc, wk.tmp1, wk.tmp2
    for i in range(z.shape[0]):
        tmp1[i] = a0 * z[i] + a2 * zv[i] + a3 * za[i]
        tmp2[i] = a1 * z[i] + a4 * zv[i] + a5 * za[i]


@njit(inline="always")
def _update_structure(a, dt, col_val, wh, state, wk):  # type: ignore[no-untyped-def]
    """The structure's new state ``z = y + Σ_j F_j K̂s⁻¹ g_j`` and the next step's predictor
    vectors."""
    a0, a1, a2, a3, a4, a5, gam = a[0], a[1], a[2], a[3], a[4], a[5], a[6]
    on, wlo, whi, w_s, w_ptr = wh.on, wh.col_lo, wh.col_hi, wh.s, wh.col_ptr
    z, zv, za = state.z, state.z_vel, state.z_acc
    F, y, tmp1, tmp2 = wk.forces, wk.y, wk.tmp1, wk.tmp2
    for i in range(F.shape[0]):
        if on[i] and F[i] != 0.0:
            # the wheel's column K̂s⁻¹ g(s), a cubic in s, evaluated as it is added
            f = F[i]
            s = w_s[i]
            s2 = s * s
            s3 = s2 * s
            lo = wlo[i]
            ln_ = whi[i] - lo
            p0 = w_ptr[i]
            for j in range(ln_):
                y[lo + j] += f * _column_at(col_val, p0 + j, ln_, s, s2, s3)
    for i in range(z.shape[0]):
        acc = a0 * (y[i] - z[i]) - a2 * zv[i] - a3 * za[i]
        zv[i] = zv[i] + dt * ((1.0 - gam) * za[i] + gam * acc)
        za[i] = acc
        z[i] = y[i]
        # the next step's predictor vectors
        tmp1[i] = a0 * z[i] + a2 * zv[i] + a3 * za[i]
        tmp2[i] = a1 * z[i] + a4 * zv[i] + a5 * za[i]


@njit(inline="always")
def _update_vehicle(a, dt, vehicle, state, wk):  # type: ignore[no-untyped-def]
    """The vehicle's new state ``u = yv − K̂v⁻¹ E F``."""
    a0, a2, a3, gam = a[0], a[2], a[3], a[6]
    wheel_dof, uv, vv, av = vehicle.wheel_dof, state.u, state.u_vel, state.u_acc
    F, rhs_v, tv1, yv = wk.forces, wk.rhs_v, wk.tv1, wk.yv
    nv = uv.shape[0]
    for k in range(nv):
        rhs_v[k] = 0.0
    for i in range(F.shape[0]):
        rhs_v[wheel_dof[i]] += F[i]
    _band_solve(vehicle.stiffness_band, rhs_v, tv1)
    for k in range(nv):
        yv[k] -= tv1[k]
    for i in range(nv):
        acc = a0 * (yv[i] - uv[i]) - a2 * vv[i] - a3 * av[i]
        vv[i] = vv[i] + dt * ((1.0 - gam) * av[i] + gam * acc)
        av[i] = acc
        uv[i] = yv[i]


@njit(inline="always")
def _record(step, state, F, out):  # type: ignore[no-untyped-def]
    """Column ``step`` of the records in ``out`` (:class:`Outputs`)."""
    z, za, av = state.z, state.z_acc, state.u_acc
    out_H_p, out_H_i, out_H_x = out.deck_ptr, out.deck_col, out.deck_val
    out_veh_dofs, out_q_idx = out.vehicle_dofs, out.modal_index
    out_Q, out_deck_u, out_deck_a = out.wheel_forces, out.deck_displacement, out.deck_acceleration
    out_veh_a, out_q = out.vehicle_acceleration, out.modal_coordinates
    for i in range(F.shape[0]):
        out_Q[i, step] = F[i]
    for p in range(out_H_p.shape[0] - 1):
        su = 0.0
        sa = 0.0
        for k in range(out_H_p[p], out_H_p[p + 1]):
            su += out_H_x[k] * z[out_H_i[k]]
            sa += out_H_x[k] * za[out_H_i[k]]
        out_deck_u[p, step] = su
        out_deck_a[p, step] = sa
    for k in range(out_veh_dofs.shape[0]):
        out_veh_a[k, step] = av[out_veh_dofs[k]]
    for k in range(out_q_idx.shape[0]):
        out_q[k, step] = z[out_q_idx[k]]


@njit(cache=True)
def run_kernel(motion, surface, structure, vehicle, contact, state, out):  # type: ignore[no-untyped-def]
    """Integrate the passage: ``motion.n_steps`` Newmark steps of the coupled model.

    Parameters
    ----------
    motion : Motion
        Time grid, wheel positions and the irregularity profile.
    surface : SurfaceCoupling
        The contact surface per element.
    structure : StructureOperator
        The reduced structure's factors and sweep rows.
    vehicle : VehicleOperator
        The train's matrices and compliance.
    contact : ContactSystem
        Contact compliances and the active-set iteration.
    state : State
        Initial state, updated in place to the final one.
    out : Outputs
        Filled in place, one column per step.

    Returns
    -------
    ndarray, shape (nw,)
        Contact forces of the last step [N].
    """
    a = motion.newmark
    dt = motion.dt
    wheel_dof = vehicle.wheel_dof
    n = state.z.shape[0]
    nv = state.u.shape[0]
    nw = motion.x_wheel0.shape[0]
    wh = _new_wheels(nw, surface.gen.shape[1])
    wk = _new_work(n, nv, nw, vehicle.compliance, state.forces, contact.unilateral)
    _newmark_vectors(a, state, wk)
    for step in range(motion.n_steps):
        t1 = (step + 1) * dt
        # ---- wheel positions and their coupling vectors (independent of the state)
        _locate_wheels(t1, motion, surface, wh)
        # ---- predictors: structure, then the rail under each wheel, then the vehicle
        _structure_predictor(structure, wk)
        _rail_predictor(wh, wk)
        _vehicle_predictor(a, vehicle, state, wk)
        # ---- the contact system and its forces
        _compliance(structure.residual, vehicle.compliance, surface.col_val, wh, wk)
        _contact_gap(wh.irregularity, wheel_dof, wk)
        out.iterations[step] = _contact_forces(contact, wk)
        # ---- updates and outputs
        _update_structure(a, dt, surface.col_val, wh, state, wk)
        _update_vehicle(a, dt, vehicle, state, wk)
        _record(step, state, wk.forces, out)
    return wk.forces


def compiled_code_cached() -> bool | None:
    """Whether numba's cache holds compiled code of the passage's kernel for its present
    source: ``False`` when the next passage compiles it first (after installing or updating;
    about 20 s in each process of a study on the 2-core machine of docs/performance.md),
    ``None`` when numba's cache cannot be read
    (:func:`solver._numba_cache.compiled_for_this_processor`)."""
    return compiled_for_this_processor(run_kernel)
