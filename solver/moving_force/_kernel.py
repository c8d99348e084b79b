"""Compiled inner loop of the moving-force sweep (numba).

One call handles every (train, speed) passage of a speed band: it advances the exact
recurrence of each mode (load cubic in time between samples, see
:func:`solver.moving_force.solver.hold_matrices`) and reduces the deck displacement and
acceleration at the output points to their maxima on the fly, so no output history is
stored. After the last axle has left, it continues the free vibration only until the
decaying amplitude bound of every mode can no longer raise any maximum.

Each step evaluates every output and keeps, per output, its largest value and the first
step it was met, without branches (so the loop over the points runs in vector registers);
the modal sums take the modes four at a time. The modal coordinates of every step are kept
(16 bytes per mode and step: about 0.25 MB for the longest passage of the benchmark case of
docs/performance.md), and the two samples beside each
maximum, which the parabolic peak refinement needs, are evaluated again from them at the
end, with the same additions in the same order, so the values are those of the step itself
to the last bit.

The numpy path ``MovingForceSolver.history`` evaluates the same recurrence with
:func:`scipy.signal.lfilter`; the tests check one against the other.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@numba.njit(cache=True, inline="always")
def _running_max(v: float, t: int, best: FloatArray, best_t: IntArray, o: int) -> None:
    """``best[o]`` the largest value so far, ``best_t[o]`` the first step it was met."""
    b = best[o]
    new = v > b
    best[o] = v if new else b
    best_t[o] = t if new else best_t[o]


@numba.njit(cache=True, inline="always")
def _refined(best: float, prev: float, nxt: float, bt: int, bound: float) -> float:
    """Vertex of the parabola through the samples around the peak, capped at ``bound``."""
    if bt <= 0 or nxt < 0.0:
        return best
    curv = prev - 2.0 * best + nxt
    if curv >= 0.0:
        return best
    corr = -((nxt - prev) ** 2) / (8.0 * curv)
    return best + min(corr, bound * best)


@numba.njit(cache=True, inline="always")
def _free_vibration_done(
    q: FloatArray,
    qd: FloatArray,
    sigma: FloatArray,
    omega: FloatArray,
    omega_d: FloatArray,
    amp: FloatArray,
    phi_x: FloatArray,
    bu: FloatArray,
    ba: FloatArray,
    tu: IntArray,
    ta: IntArray,
    t: int,
) -> bool:
    """True once no mode's decaying amplitude can raise a maximum at any output point.

    ``amp`` is work space (each mode's amplitude); ``bu``/``ba`` are the maxima of the deck
    displacement [m] and acceleration [m/s²] so far, ``tu``/``ta`` the steps they were met.
    """
    n_modes = q.shape[0]
    for j in range(n_modes):
        amp[j] = math.sqrt(q[j] ** 2 + ((qd[j] + sigma[j] * q[j]) / omega_d[j]) ** 2)
    for p in range(phi_x.shape[0]):
        if tu[p] == t or ta[p] == t:
            return False
        bound_u = 0.0
        bound_a = 0.0
        for j in range(n_modes):
            bound_u += abs(phi_x[p, j]) * amp[j]
            bound_a += abs(phi_x[p, j]) * omega[j] * omega[j] * amp[j]
        if bound_u > bu[p] or bound_a > ba[p]:
            return False
    return True


@numba.njit(cache=True, inline="always")
def _forces_done(
    amp: FloatArray,
    phi_f: FloatArray,
    n_m: int,
    hogging: bool,
    fb: FloatArray,
    ft: IntArray,
    t: int,
) -> bool:
    """True once no mode's decaying amplitude (``amp``, from :func:`_free_vibration_done`) can
    raise a force extreme by more than 0.1 % of the largest extreme of its kind so far.

    ``phi_f`` holds ``n_m`` moments then shears; ``fb``/``ft`` the extremes so far and the
    steps they were met (the negated hogging moments after the ``n_f`` maxima). The tolerance
    lets a free vibration stop although a tiny hogging moment of a simply supported span,
    which only the vibration makes, could still grow by a negligible amount.
    """
    n_f = phi_f.shape[0]
    n_modes = phi_f.shape[1]
    n_hog = n_m if hogging else 0
    top_m = 0.0
    top_v = 0.0
    for p in range(n_f + n_hog):
        if ft[p] == t:
            return False
        if p < n_m or p >= n_f:
            top_m = max(top_m, fb[p])
        else:
            top_v = max(top_v, fb[p])
    for p in range(n_f):
        bound = 0.0
        for j in range(n_modes):
            bound += abs(phi_f[p, j]) * amp[j]
        tol = 1e-3 * (top_m if p < n_m else top_v)
        if bound > fb[p] + tol:
            return False
        if p < n_hog and bound > fb[n_f + p] + tol:
            return False
    return True


@numba.njit(cache=True, inline="always")
def _deck_step(
    xT4: FloatArray,
    n_modes: int,
    q: FloatArray,
    qdd: FloatArray,
    r: FloatArray,
    t: int,
    uu: FloatArray,
    aa: FloatArray,
    bu: FloatArray,
    tu: IntArray,
    ba: FloatArray,
    ta: IntArray,
) -> None:
    """|Deck displacement| (modal sum plus the static residual ``r``) and |acceleration| of
    step ``t`` into their running maxima.

    ``xT4`` holds the mode shapes at the points, one row per mode, padded with zero rows to a
    multiple of four (``q``/``qdd`` padded with zeros alike: a padded mode adds +0.0). The
    modes are added one after the other from 0.0, as a plain loop over the modes would, so
    the sums are the same to the last bit; with up to four modes there is one pass over the
    points, which also tracks the maxima (three modes, the usual count of one span, without
    the padded term).
    """
    n_p = uu.shape[0]
    n4 = xT4.shape[0]
    if n_modes == 3:  # one span's usual count: three terms, no padded one
        c0, c1, c2 = q[0], q[1], q[2]
        d0, d1, d2 = qdd[0], qdd[1], qdd[2]
        x0, x1, x2 = xT4[0], xT4[1], xT4[2]
        for p in range(n_p):
            u = abs((((0.0 + x0[p] * c0) + x1[p] * c1) + x2[p] * c2) + r[p])
            a = abs(((0.0 + x0[p] * d0) + x1[p] * d1) + x2[p] * d2)
            _running_max(u, t, bu, tu, p)
            _running_max(a, t, ba, ta, p)
        return
    for j0 in range(0, n4, 4):
        c0, c1, c2, c3 = q[j0], q[j0 + 1], q[j0 + 2], q[j0 + 3]
        d0, d1, d2, d3 = qdd[j0], qdd[j0 + 1], qdd[j0 + 2], qdd[j0 + 3]
        x0, x1, x2, x3 = xT4[j0], xT4[j0 + 1], xT4[j0 + 2], xT4[j0 + 3]
        if n4 == 4:
            for p in range(n_p):
                u = abs(((((0.0 + x0[p] * c0) + x1[p] * c1) + x2[p] * c2) + x3[p] * c3) + r[p])
                a = abs((((0.0 + x0[p] * d0) + x1[p] * d1) + x2[p] * d2) + x3[p] * d3)
                _running_max(u, t, bu, tu, p)
                _running_max(a, t, ba, ta, p)
            return
        if j0 == 0:
            uu[:] = 0.0
            aa[:] = 0.0
        for p in range(n_p):
            uu[p] = (((uu[p] + x0[p] * c0) + x1[p] * c1) + x2[p] * c2) + x3[p] * c3
            aa[p] = (((aa[p] + x0[p] * d0) + x1[p] * d1) + x2[p] * d2) + x3[p] * d3
    for p in range(n_p):
        _running_max(abs(uu[p] + r[p]), t, bu, tu, p)
        _running_max(abs(aa[p]), t, ba, ta, p)


@numba.njit(cache=True, inline="always")
def _force_step(
    fT4: FloatArray,
    n_modes: int,
    q: FloatArray,
    r: FloatArray,
    t: int,
    n_signed: int,
    hogging: bool,
    ff: FloatArray,
    fb: FloatArray,
    ft: IntArray,
) -> None:
    """The internal forces of step ``t`` (the static correction ``r`` plus the modal sum, the
    modes added in order, four at a time as in :func:`_deck_step`) into their running
    extremes: sagging and, with ``hogging``, hogging moments (negated, after the ``n_f``
    maxima), shears by their largest absolute value."""
    n_f = ff.shape[0]
    if n_modes == 3:
        c0, c1, c2 = q[0], q[1], q[2]
        y0, y1, y2 = fT4[0], fT4[1], fT4[2]
        for p in range(n_f):
            ff[p] = ((r[p] + y0[p] * c0) + y1[p] * c1) + y2[p] * c2
    else:
        ff[:] = r[:n_f]
        for j0 in range(0, fT4.shape[0], 4):
            c0, c1, c2, c3 = q[j0], q[j0 + 1], q[j0 + 2], q[j0 + 3]
            y0, y1, y2, y3 = fT4[j0], fT4[j0 + 1], fT4[j0 + 2], fT4[j0 + 3]
            for p in range(n_f):
                ff[p] = (((ff[p] + y0[p] * c0) + y1[p] * c1) + y2[p] * c2) + y3[p] * c3
    for p in range(n_signed):
        _running_max(ff[p], t, fb, ft, p)
    for p in range(n_signed, n_f):
        # a shear jumps as an axle passes: its maximum is kept unrefined
        _running_max(abs(ff[p]), t, fb, ft, p)
    if hogging:
        for p in range(n_signed):
            _running_max(-ff[p], t, fb, ft, n_f + p)


@numba.njit(cache=True, inline="always")
def _sum_at(a: float, c: FloatArray, H: FloatArray, s: int) -> float:
    """``a + Σ_j c[j] H[s, j]``, the modes added in order (the sums of the step loop)."""
    for j in range(H.shape[1]):
        a += c[j] * H[s, j]
    return a


@numba.njit(cache=True, inline="always")
def _advance(
    q: FloatArray,
    qd: FloatArray,
    F: FloatArray,
    S: FloatArray,
    Phi: FloatArray,
    W: FloatArray,
    i: int,
    k: int,
    t: int,
) -> None:
    """One exact step of every mode of train ``i`` at speed ``k`` (load cubic in time), in place."""
    n_steps = F.shape[1]
    for j in range(q.shape[0]):
        if t + 1 < n_steps:
            f0 = F[i, t, j]
            s0 = S[i, t, j]
            f1 = F[i, t + 1, j]
            s1 = S[i, t + 1, j]
        elif t < n_steps:
            f0 = F[i, t, j]
            s0 = S[i, t, j]
            f1 = 0.0
            s1 = 0.0
        else:
            f0 = 0.0
            s0 = 0.0
            f1 = 0.0
            s1 = 0.0
        q0 = q[j]
        v0 = qd[j]
        q[j] = (
            Phi[k, j, 0, 0] * q0
            + Phi[k, j, 0, 1] * v0
            + W[k, j, 0, 0] * f0
            + W[k, j, 1, 0] * s0
            + W[k, j, 2, 0] * f1
            + W[k, j, 3, 0] * s1
        )
        qd[j] = (
            Phi[k, j, 1, 0] * q0
            + Phi[k, j, 1, 1] * v0
            + W[k, j, 0, 1] * f0
            + W[k, j, 1, 1] * s0
            + W[k, j, 2, 1] * f1
            + W[k, j, 3, 1] * s1
        )


@numba.njit(cache=True, parallel=True)
def envelope_band(
    F: FloatArray,
    S: FloatArray,
    R: FloatArray,
    n_on: int,
    n_cap: IntArray,
    Phi: FloatArray,
    W: FloatArray,
    omega: FloatArray,
    zeta: FloatArray,
    phi_x: FloatArray,
    use_residual: bool,
    refine: bool,
    bound: float,
    out_u: FloatArray,
    out_a: FloatArray,
    phi_f: FloatArray,
    Rf: FloatArray,
    n_signed: int,
    hogging: bool,
    out_fmax: FloatArray,
    out_fmin: FloatArray,
) -> None:
    """Maxima of |deck displacement| and |deck acceleration| for every passage of a band, and
    the extremes of the internal forces where asked.

    Parameters
    ----------
    F : ndarray, shape (n_trains, n_steps, n_modes)
        Modal loads at the front-axle positions ``n dx`` [N kg^-1/2] (step-major).
    S : ndarray, shape (n_trains, n_steps, n_modes)
        ``dx`` times the rate of change of the modal loads per metre of travel [N kg^-1/2].
    R : ndarray, shape (n_trains, n_steps, n_points)
        Static residual displacement of the truncated modes [m] (ignored unless
        ``use_residual``).
    n_on : int
        Steps until the last axle has left the bridge (loads are zero from there on).
    n_cap : ndarray, shape (n_speeds,)
        Largest number of steps of each speed (train on the bridge plus the longest tail).
    Phi : ndarray, shape (n_speeds, n_modes, 2, 2)
        State transition of each mode over one time step.
    W : ndarray, shape (n_speeds, n_modes, 4, 2)
        Weights of ``F_n, S_n, F_{n+1}, S_{n+1}`` in the new state.
    omega, zeta : ndarray, shape (n_modes,)
        Circular frequencies [rad/s] and damping ratios [-].
    phi_x : ndarray, shape (n_points, n_modes)
        Mode shapes at the output points [kg^-1/2].
    out_u, out_a : ndarray, shape (n_trains, n_speeds, n_points)
        Filled with the maxima [m] and [m/s²].
    phi_f : ndarray, shape (n_forces, n_modes)
        Internal force of each mode at the force outputs (none when ``n_forces`` is 0):
        ``n_signed`` bending moments [N m] first, then shears [N].
    Rf : ndarray, shape (n_trains, n_steps, n_forces)
        Static correction of the forces for the truncated modes (always applied).
    hogging : bool
        Also the most negative moments (hogging); otherwise ``out_fmin`` is left as given.
    out_fmax, out_fmin : ndarray, shape (n_trains, n_speeds, n_forces) and (…, n_signed)
        Filled with the largest value of each moment (its largest sagging value, >= 0) and
        the largest |shear|, and with the most negative moment (hogging, <= 0).
    """
    n_tr, n_steps, n_modes = F.shape
    n_sp = n_cap.shape[0]
    n_p = phi_x.shape[0]
    n_f = phi_f.shape[0]
    n_hog = n_signed if hogging else 0
    sigma = zeta * omega
    omega_d = omega * np.sqrt(1.0 - zeta * zeta)
    # mode shapes at the outputs, one row per mode, padded with zero rows to a multiple of 4
    n4 = (n_modes + 3) // 4 * 4
    xT4 = np.zeros((n4, n_p))
    xT4[:n_modes] = phi_x.T
    fT4 = np.zeros((n4, n_f))
    fT4[:n_modes] = phi_f.T
    zero_row = np.zeros(max(n_p, n_f))
    n_r = R.shape[1] if use_residual else 0
    n_rf = Rf.shape[1]
    for job in numba.prange(n_tr * n_sp):
        i = job // n_sp
        k = job % n_sp
        qh = np.empty((n_cap[k] + 1, n_modes))  # modal coordinates of every step
        qddh = np.empty((n_cap[k] + 1, n_modes))  # and their accelerations
        q = np.zeros(n4)
        qd = np.zeros(n4)
        qdd = np.zeros(n4)
        amp = np.zeros(n_modes)
        bu = np.zeros(n_p)
        tu = np.full(n_p, -2, dtype=np.int64)
        ba = np.zeros(n_p)
        ta = np.full(n_p, -2, dtype=np.int64)
        # force extremes: 0..n_f-1 the maxima, n_f.. the negated minima of the moments
        fb = np.zeros(n_f + n_signed)
        ft = np.full(n_f + n_signed, -2, dtype=np.int64)
        uu = np.empty(n_p)
        aa = np.empty(n_p)
        ff = np.empty(n_f)
        qm = q[:n_modes]
        qdm = qd[:n_modes]
        t = 0
        while True:
            for j in range(n_modes):
                f = F[i, t, j] if t < n_steps else 0.0
                qdd[j] = f - 2.0 * sigma[j] * qd[j] - omega[j] * omega[j] * q[j]
                qh[t, j] = q[j]
                qddh[t, j] = qdd[j]
            r = R[i, t] if t < n_r else zero_row
            _deck_step(xT4, n_modes, q, qdd, r, t, uu, aa, bu, tu, ba, ta)
            if n_f > 0:
                rf = Rf[i, t] if t < n_rf else zero_row
                _force_step(fT4, n_modes, q, rf, t, n_signed, hogging, ff, fb, ft)
            if t >= n_cap[k]:
                break
            if (
                t >= n_on
                and _free_vibration_done(
                    qm, qdm, sigma, omega, omega_d, amp, phi_x, bu, ba, tu, ta, t
                )
                and _forces_done(amp, phi_f, n_signed, hogging, fb, ft, t)
            ):
                break  # free vibration: no mode's decaying amplitude can raise a maximum
            _advance(qm, qdm, F, S, Phi, W, i, k, t)
            t += 1
        # the samples beside each maximum, from the modal history, for the parabola
        for p in range(n_p):
            c = phi_x[p]
            s = tu[p]
            prev = 0.0
            nxt = -1.0
            if s >= 1:
                prev = abs(_sum_at(0.0, c, qh, s - 1) + (R[i, s - 1, p] if s - 1 < n_r else 0.0))
            if s + 1 <= t:
                nxt = abs(_sum_at(0.0, c, qh, s + 1) + (R[i, s + 1, p] if s + 1 < n_r else 0.0))
            out_u[i, k, p] = _refined(bu[p], prev, nxt, s, bound) if refine else bu[p]
            s = ta[p]
            prev = abs(_sum_at(0.0, c, qddh, s - 1)) if s >= 1 else 0.0
            nxt = abs(_sum_at(0.0, c, qddh, s + 1)) if s + 1 <= t else -1.0
            out_a[i, k, p] = _refined(ba[p], prev, nxt, s, bound) if refine else ba[p]
        for o in range(n_f + n_hog):
            val = fb[o]
            # a shear jumps as an axle passes: no parabola through its samples
            if refine and (o < n_signed or o >= n_f):
                pf = o if o < n_f else o - n_f
                sign = 1.0 if o < n_f else -1.0
                c = phi_f[pf]
                s = ft[o]
                prev = 0.0
                nxt = -1.0
                if s >= 1:
                    prev = sign * _sum_at(Rf[i, s - 1, pf] if s - 1 < n_rf else 0.0, c, qh, s - 1)
                if s + 1 <= t:
                    nxt = sign * _sum_at(Rf[i, s + 1, pf] if s + 1 < n_rf else 0.0, c, qh, s + 1)
                val = _refined(val, prev, nxt, s, bound)
            if o < n_f:
                out_fmax[i, k, o] = val
            else:
                out_fmin[i, k, o - n_f] = -val
