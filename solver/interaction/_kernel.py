"""Numba time loop of the coupled train–track–bridge model (see :mod:`solver.interaction.passage`).

Newmark average acceleration on two blocks, coupled only through the contact forces:

- the structure (reduced coordinates ``z``): ``K̂s z = r_s + Σ_j F_j g_j``, with the sparse
  LU factors of ``K̂s`` (SuperLU) and precomputed, truncated columns ``K̂s⁻¹ e_k``;
- the vehicle: ``K̂v u = r_v − E F`` with the dense inverse of ``K̂v``.

The contact forces ``F`` of the active wheels solve the small system
``(1/k + Gv + Gs + R) F = u_w⁰ − u_r⁰ − r`` (``R`` the residual flexibility of the truncated
modes); the active set is iterated within the step.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: Entries per row of the mass/damping product in fixed-width (ELL) storage; longer rows
#: continue in an overflow CSR (see solver.interaction.passage._structure_rows).
ELL_WIDTH = 6
#: Half-bandwidth of the triangular rows kept in registers during the sweeps; rows that
#: reach further use the envelope storage.
SWEEP_BAND = 5


@njit(cache=True)
def _lu_solve(b, Lp, Ls, Lx, Ld, Up, Us, Ux, Ud, perm_r, perm_c, work, out):  # type: ignore[no-untyped-def]
    """x = Pc U⁻¹ L⁻¹ Pr b.

    L and U are strictly triangular in envelope form: row ``i`` holds the contiguous
    values ``x[p[i]:p[i+1]]`` of the columns from ``s[i]`` on; ``Ld``, ``Ud`` the inverse
    diagonals.
    """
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
def truncated_columns(dofs, tol, Lp, Li, Lx, Ld, Up, Ui, Ux, Ud, perm_r, perm_c):  # type: ignore[no-untyped-def]
    """Columns ``K̂⁻¹ e_k`` of the DOFs ``dofs``, each cut to the window where
    ``|value| > tol · max``: returns (lo, length, pointer, values) indexed by DOF."""
    n = Ld.shape[0]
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
        _lu_solve(e, Lp, Li, Lx, Ld, Up, Ui, Ux, Ud, perm_r, perm_c, work, out)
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
    return lo, ln, ptr, vals


@njit(cache=True)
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


@njit(cache=True)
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


@njit(cache=True)
def _csr_matvec_add(p, idx, val, x, alpha, out):  # type: ignore[no-untyped-def]
    n = out.shape[0]
    for i in range(n):
        s = 0.0
        for k in range(p[i], p[i + 1]):
            s += val[k] * x[idx[k]]
        out[i] += alpha * s


@njit(cache=True)
def element_vectors(el_gen, el_map, el_h, col_lo, col_len, col_ptr, col_val):  # type: ignore[no-untyped-def]
    """Per surface element, the coupling of a wheel at local coordinate s ∈ [0, 1]:
    ``c_k(s) = Σ_p A[e, k, p] s^p`` on the element's generalised DOFs ``el_gen[e, k]``
    (cubic Hermite interpolation of the rail) and the column ``K̂⁻¹ g(s) = Σ_p s^p V_p``
    with ``V_p = Σ_k A[e, k, p] K̂⁻¹ e_{g_k}`` over the union window of the truncated
    columns. Returns ``(mk, A, gmin, gmax, lo, length, ptr, values)``; ``V_p`` of element
    ``e`` is ``values[ptr[e] + p·length[e] : ptr[e] + (p + 1)·length[e]]``, from row
    ``lo[e]``."""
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


@njit(cache=True)
def run_kernel(  # type: ignore[no-untyped-def]
    n_steps,
    dt,
    a,
    x_wheel0,
    speed,
    # surface
    el_x,
    el_h,
    el_gen,
    el_mk,
    el_A,
    el_gmin,
    el_gmax,
    ev_lo,
    ev_len,
    ev_ptr,
    ev_val,
    el_res,
    # structure
    Ei,
    Em,
    Ec,
    Op,
    Oi,
    Om,
    Oc,
    Lp,
    Li,
    Lx,
    Ld,
    Up,
    Ui,
    Ux,
    Ud,
    perm_r,
    perm_c,
    Lb,
    Lreg,
    Ub,
    Ureg,
    R,
    # vehicle
    Mvp,
    Mvi,
    Mvx,
    Cvp,
    Cvi,
    Cvx,
    Kv_band,
    Gv,
    wheel_dof,
    grav,
    inv_k,
    unilateral,
    max_iter,
    # profile at each wheel and step
    r_wheel,
    # initial state
    z,
    zv,
    za,
    uv,
    vv,
    av,
    F_prev,
    # outputs
    out_H_p,
    out_H_i,
    out_H_x,
    out_Q,
    out_deck_u,
    out_deck_a,
    out_veh_dofs,
    out_veh_a,
    out_q_idx,
    out_q,
    out_iter,
):
    a0, a1, a2, a3, a4, a5, gam = a[0], a[1], a[2], a[3], a[4], a[5], a[6]
    n = z.shape[0]
    nv = uv.shape[0]
    nw = x_wheel0.shape[0]
    m = el_gen.shape[1]
    # per-wheel data
    gen = np.empty((nw, m), dtype=np.int64)
    coef = np.zeros((nw, m))
    res_i = np.empty((nw, 4), dtype=np.int64)
    Nw = np.zeros((nw, 4))
    on = np.zeros(nw, dtype=np.bool_)
    wlo = np.zeros(nw, dtype=np.int64)
    whi = np.zeros(nw, dtype=np.int64)
    gmin = np.zeros(nw, dtype=np.int64)
    cur_el = -np.ones(nw, dtype=np.int64)
    mw = np.zeros(nw, dtype=np.int64)
    gmax = np.zeros(nw, dtype=np.int64)
    wbuf = np.zeros((nw, n))  # the column K̂s⁻¹ g_j of each wheel (window only is valid)
    tmp1 = np.zeros(n)
    tmp2 = np.zeros(n)
    y = np.zeros(n)
    work = np.zeros(n)
    rhs_v = np.zeros(nv)
    tv1 = np.zeros(nv)
    tv2 = np.zeros(nv)
    Abuf = np.zeros((nw, nw))
    bbuf = np.zeros(nw)
    yv = np.zeros(nv)
    G = np.zeros((nw, nw))
    first = np.zeros(nw, dtype=np.int64)
    has_res = np.zeros(nw, dtype=np.bool_)
    idx = np.zeros(nw, dtype=np.int64)
    env = np.zeros(nw, dtype=np.int64)
    # first wheel each wheel is coupled to through the vehicle alone
    gv_first = np.zeros(nw, dtype=np.int64)
    for i in range(nw):
        gv_first[i] = i
        for j in range(i):
            if Gv[i, j] != 0.0:
                gv_first[i] = j
                break
    b = np.zeros(nw)
    ur0 = np.zeros(nw)
    active = np.ones(nw, dtype=np.bool_)
    for i in range(nw):
        active[i] = F_prev[i] > 0.0 or not unilateral
    F = F_prev.copy()
    n_el = el_x.shape[0]
    x_min = el_x[0]
    x_max = el_x[n_el - 1] + el_h[n_el - 1]
    for i in range(n):
        tmp1[i] = a0 * z[i] + a2 * zv[i] + a3 * za[i]
        tmp2[i] = a1 * z[i] + a4 * zv[i] + a5 * za[i]
    for step in range(n_steps):
        t1 = (step + 1) * dt
        # ---- wheel positions and their coupling vectors (independent of the state)
        for i in range(nw):
            x = x_wheel0[i] + speed * t1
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
                        el_A[e, k, 0]
                        + el_A[e, k, 1] * s
                        + el_A[e, k, 2] * s2
                        + (el_A[e, k, 3] * s3)
                    )
                ln_ = ev_len[e]
                p0 = ev_ptr[e]
                lo = ev_lo[e]
                for j in range(ln_):
                    wbuf[i, lo + j] = (
                        ev_val[p0 + j]
                        + s * ev_val[p0 + ln_ + j]
                        + s2 * ev_val[p0 + 2 * ln_ + j]
                        + (s3 * ev_val[p0 + 3 * ln_ + j])
                    )
            else:
                cur_el[i] = -1
        # ---- predictors: structure, y = K̂⁻¹ (M tmp1 + C tmp2) (see _structure_rows)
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
            x_ = acc * Ld[i]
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
            acc = work[i]
            if Ureg[i]:
                acc -= Ub[i, 4] * w5 + Ub[i, 3] * w4 + Ub[i, 2] * w3 + Ub[i, 1] * w2
                acc -= Ub[i, 0] * w1
            else:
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
        for i in range(nw):
            ur0[i] = 0.0
            if on[i]:
                u = 0.0
                for k in range(mw[i]):
                    u += coef[i, k] * y[gen[i, k]]
                ur0[i] = u
        # ---- predictors: vehicle
        for i in range(nv):
            rhs_v[i] = grav[i]
            tv1[i] = a0 * uv[i] + a2 * vv[i] + a3 * av[i]
            tv2[i] = a1 * uv[i] + a4 * vv[i] + a5 * av[i]
        _csr_matvec_add(Mvp, Mvi, Mvx, tv1, 1.0, rhs_v)
        _csr_matvec_add(Cvp, Cvi, Cvx, tv2, 1.0, rhs_v)
        _band_solve(Kv_band, rhs_v, yv)
        # ---- compliance matrix G = Gv + Gs + R, lower triangle within its envelope:
        # first[i] is the first wheel j <= i that wheel i is coupled to (through the
        # vehicle, an overlapping structure column or the residual flexibility)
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
                for k in range(mw[i]):
                    g = gen[i, k]
                    if g >= wlo[j] and g < whi[j]:
                        s += coef[i, k] * wbuf[j, g]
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
        for i in range(nw):
            b[i] = yv[wheel_dof[i]] - ur0[i] - r_wheel[i, step]
        # ---- contact forces with the active-set iteration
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
        out_iter[step] = it
        # ---- updates: structure
        for i in range(nw):
            if on[i] and F[i] != 0.0:
                for j in range(wlo[i], whi[i]):
                    y[j] += F[i] * wbuf[i, j]
        for i in range(n):
            acc = a0 * (y[i] - z[i]) - a2 * zv[i] - a3 * za[i]
            zv[i] = zv[i] + dt * ((1.0 - gam) * za[i] + gam * acc)
            za[i] = acc
            z[i] = y[i]
            # the next step's predictor vectors
            tmp1[i] = a0 * z[i] + a2 * zv[i] + a3 * za[i]
            tmp2[i] = a1 * z[i] + a4 * zv[i] + a5 * za[i]
        # ---- vehicle
        for k in range(nv):
            rhs_v[k] = 0.0
        for i in range(nw):
            rhs_v[wheel_dof[i]] += F[i]
        _band_solve(Kv_band, rhs_v, tv1)
        for k in range(nv):
            yv[k] -= tv1[k]
        for i in range(nv):
            acc = a0 * (yv[i] - uv[i]) - a2 * vv[i] - a3 * av[i]
            vv[i] = vv[i] + dt * ((1.0 - gam) * av[i] + gam * acc)
            av[i] = acc
            uv[i] = yv[i]
        # ---- outputs
        for i in range(nw):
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
    return F
