"""Compiled inner loop of the moving-force sweep (numba).

One call handles every (train, speed) passage of a speed band: it advances the exact
recurrence of each mode (load cubic in time between samples, see
:func:`solver.moving_force.solver.hold_matrices`) and reduces the deck displacement and
acceleration (and the internal forces where asked) at the output points to their maxima, so
no output history is stored. After the last axle has left, it continues the free vibration
only until the decaying amplitude bound of every mode can no longer raise any maximum.

The modal coordinates of every step are kept, mode-major (16 bytes per mode and step: about
0.25 MB for the longest passage of the benchmark case of docs/performance.md). While the
train is on the bridge, the passage first runs the recurrence alone, then evaluates each
output over blocks of :data:`BLOCK` steps with the time innermost, each block's largest
value an integer maximum of the IEEE bit patterns (:func:`_bits`) that the loops run in
vector registers, and finally finds the first step of each maximum by evaluating its block
again. The free vibration goes in chunks of :data:`TAIL` steps, each output's chunk at once
in the same loops, as long as the passage cannot end within the chunk: the stop (the first
step at which no mode's decaying amplitude can raise a maximum) is tested at the chunk's
last step with the maxima the whole chunk gives, and since the amplitudes only decay and
the maxima only grow, a stop that does not hold there held at no earlier step of the chunk
(for a damping above zero; the decay of a step is far above round-off). The chunk where
the stop may hold is taken again step by step, from its first state, as the passage
decides its end per step. Every value is formed with the additions of a step in their
order (modes in order from 0.0, the residual last for the deck, first for the forces), so
the maxima, the steps they were met and the two samples beside each maximum (for the
parabolic peak refinement, evaluated again at the end) are those of a plain step-by-step
evaluation to the last bit.

The numpy path ``MovingForceSolver.history`` evaluates the same recurrence with
:func:`scipy.signal.lfilter`; the tests check one against the other.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import cast

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


#: Steps of a block of the forced part of a passage (the modal coordinates of a block, 1 kB
#: per mode, stay in the first-level cache while every output runs over them).
BLOCK = 128


@intrinsic
def _bits_intrinsic(typingctx, x):  # type: ignore[no-untyped-def]
    """The IEEE bit pattern of a float64 as an int64. For values >= +0.0 the integers are in
    the order of the values, and every negative value (−0.0 too) maps to a negative integer:
    an integer maximum starting from 0 is the float maximum of the values >= 0, exactly, and
    the loops run it in vector registers (a float maximum with its NaN rules they do not)."""
    sig = types.int64(types.float64)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        return builder.bitcast(args[0], ir.IntType(64))

    return sig, codegen


@intrinsic
def _from_bits_intrinsic(typingctx, x):  # type: ignore[no-untyped-def]
    """The float64 of an IEEE bit pattern (the inverse of :func:`_bits`)."""
    sig = types.float64(types.int64)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        return builder.bitcast(args[0], ir.DoubleType())

    return sig, codegen


# as compiled code calls them
_bits = cast(Callable[[float], int], _bits_intrinsic)
_from_bits = cast(Callable[[int], float], _from_bits_intrinsic)


@numba.njit(cache=True)
def hold_coefficients(
    omega: FloatArray, zeta: FloatArray, h: FloatArray
) -> tuple[FloatArray, FloatArray]:  # pragma: no cover - compiled
    """``Phi`` (n_speeds, n_modes, 2, 2) and ``W`` (n_speeds, n_modes, 4, 2) of
    :func:`solver.moving_force.solver.hold_matrices` (its closed form, one mode and step at a
    time): ``λ = −ζω + iω_d``, ``z = λh``, the φ-functions ``φ_1 … φ_4`` of ``z`` by their
    recurrence from ``e^z`` where ``|z| >= 1`` and by 30 terms of their series below."""
    n_s, n_m = h.shape[0], omega.shape[0]
    Phi = np.empty((n_s, n_m, 2, 2))
    W = np.empty((n_s, n_m, 4, 2))
    inv_fact = np.empty(35)  # 1 / m!
    inv_fact[0] = 1.0
    for m in range(1, 35):
        inv_fact[m] = inv_fact[m - 1] / m
    phi = np.empty(4, dtype=np.complex128)
    J = np.empty((4, 2))
    for k in range(n_s):
        hb = h[k]
        for j in range(n_m):
            w = omega[j]
            zt = zeta[j]
            wd = w * np.sqrt(1.0 - zt * zt)
            lam = complex(-zt * w, wd)
            z = lam * hb
            e = np.exp(z)
            g = e.imag / wd
            gd = (lam * e).imag / wd
            Phi[k, j, 0, 0] = gd + 2.0 * zt * w * g
            Phi[k, j, 0, 1] = g
            Phi[k, j, 1, 0] = -(w * w) * g
            Phi[k, j, 1, 1] = gd
            if abs(z) < 1.0:
                for o in range(4):  # Horner: Σ z^m / (m + o + 1)!
                    ser = 0.0j
                    for m in range(29, -1, -1):
                        ser = ser * z + inv_fact[m + o + 1]
                    phi[o] = ser
            else:
                rec = e
                for o in range(4):
                    rec = (rec - inv_fact[o]) / z
                    phi[o] = rec
            hp = hb
            for o in range(4):
                c = hp * phi[o]
                J[o, 0] = c.imag / wd
                J[o, 1] = (lam * c).imag / wd
                hp *= hb
            # F(τ) = c0 + c1 τ + c2 τ² + c3 τ³ from the Hermite data (hold_matrices)
            for r in range(2):
                j0 = J[0, r]
                j1 = J[1, r] / hb
                j2 = 2.0 * J[2, r] / (hb * hb)
                j3 = 6.0 * J[3, r] / (hb * hb * hb)
                W[k, j, 0, r] = j0 - 3.0 * j2 + 2.0 * j3  # F_n
                W[k, j, 1, r] = j1 - 2.0 * j2 + j3  # h F'_n
                W[k, j, 2, r] = 3.0 * j2 - 2.0 * j3  # F_{n+1}
                W[k, j, 3, r] = -j2 + j3  # h F'_{n+1}
    return Phi, W


@numba.njit(cache=True, inline="always")
def _raise(blk: FloatArray, p: int, v: float) -> None:
    """``blk[p] = max(blk[p], v)`` as a select."""
    b = blk[p]
    blk[p] = v if v > b else b


@numba.njit(cache=True, inline="always")
def _close_block(blk: FloatArray, best: FloatArray, best_t: IntArray, tag: int) -> None:
    """Each output's value of a step of the free vibration (``blk``) into its maximum so far
    (``best_t`` the step ``tag`` where it was first met); ``blk`` reset to 0."""
    for o in range(blk.shape[0]):
        v = blk[o]
        new = v > best[o]
        best[o] = v if new else best[o]
        best_t[o] = tag if new else best_t[o]
        blk[o] = 0.0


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
    uu: FloatArray,
    aa: FloatArray,
    bu: FloatArray,
    ba: FloatArray,
) -> None:
    """|Deck displacement| (modal sum plus the static residual ``r``) and |acceleration| of
    one step of the free vibration into ``bu`` and ``ba`` (raised to the step's values, then
    taken into the maxima by :func:`_close_block`).

    ``xT4`` holds the mode shapes at the points, one row per mode, padded with zero rows to a
    multiple of four (``q``/``qdd`` padded with zeros alike: a padded mode adds +0.0). The
    modes are added one after the other from 0.0, as a plain loop over the modes would, so
    the sums are the same to the last bit; with up to four modes there is one pass over the
    points (three modes, the usual count of one span, without the padded term). ``xT4`` is
    indexed in two dimensions, not sliced into rows (a view per step costs a reference
    count).
    """
    n_p = uu.shape[0]
    n4 = xT4.shape[0]
    if n_modes == 3:  # one span's usual count: three terms, no padded one
        c0, c1, c2 = q[0], q[1], q[2]
        d0, d1, d2 = qdd[0], qdd[1], qdd[2]
        for p in range(n_p):
            x0, x1, x2 = xT4[0, p], xT4[1, p], xT4[2, p]
            _raise(bu, p, abs((((0.0 + x0 * c0) + x1 * c1) + x2 * c2) + r[p]))
            _raise(ba, p, abs(((0.0 + x0 * d0) + x1 * d1) + x2 * d2))
        return
    for j0 in range(0, n4, 4):
        c0, c1, c2, c3 = q[j0], q[j0 + 1], q[j0 + 2], q[j0 + 3]
        d0, d1, d2, d3 = qdd[j0], qdd[j0 + 1], qdd[j0 + 2], qdd[j0 + 3]
        j1, j2, j3 = j0 + 1, j0 + 2, j0 + 3
        if n4 == 4:
            for p in range(n_p):
                x0, x1, x2, x3 = xT4[0, p], xT4[1, p], xT4[2, p], xT4[3, p]
                u = ((((0.0 + x0 * c0) + x1 * c1) + x2 * c2) + x3 * c3) + r[p]
                _raise(bu, p, abs(u))
                _raise(ba, p, abs((((0.0 + x0 * d0) + x1 * d1) + x2 * d2) + x3 * d3))
            return
        if j0 == 0:
            uu[:] = 0.0
            aa[:] = 0.0
        for p in range(n_p):
            x0, x1, x2, x3 = xT4[j0, p], xT4[j1, p], xT4[j2, p], xT4[j3, p]
            uu[p] = (((uu[p] + x0 * c0) + x1 * c1) + x2 * c2) + x3 * c3
            aa[p] = (((aa[p] + x0 * d0) + x1 * d1) + x2 * d2) + x3 * d3
    for p in range(n_p):
        _raise(bu, p, abs(uu[p] + r[p]))
        _raise(ba, p, abs(aa[p]))


@numba.njit(cache=True, inline="always")
def _force_step(
    fT4: FloatArray,
    n_modes: int,
    q: FloatArray,
    r: FloatArray,
    n_signed: int,
    hogging: bool,
    ff: FloatArray,
    fb: FloatArray,
) -> None:
    """The internal forces of one step (the static correction ``r`` plus the modal sum, the
    modes added in order, four at a time as in :func:`_deck_step`) into ``fb`` as there:
    sagging and, with ``hogging``, hogging moments (negated, after the ``n_f`` maxima),
    shears by their largest absolute value."""
    n_f = ff.shape[0]
    if n_modes == 3:
        c0, c1, c2 = q[0], q[1], q[2]
        for p in range(n_f):
            ff[p] = ((r[p] + fT4[0, p] * c0) + fT4[1, p] * c1) + fT4[2, p] * c2
    else:
        for j0 in range(0, fT4.shape[0], 4):
            c0, c1, c2, c3 = q[j0], q[j0 + 1], q[j0 + 2], q[j0 + 3]
            j1, j2, j3 = j0 + 1, j0 + 2, j0 + 3
            if j0 == 0:
                for p in range(n_f):
                    y0, y1, y2, y3 = fT4[0, p], fT4[1, p], fT4[2, p], fT4[3, p]
                    ff[p] = (((r[p] + y0 * c0) + y1 * c1) + y2 * c2) + y3 * c3
            else:
                for p in range(n_f):
                    y0, y1, y2, y3 = fT4[j0, p], fT4[j1, p], fT4[j2, p], fT4[j3, p]
                    ff[p] = (((ff[p] + y0 * c0) + y1 * c1) + y2 * c2) + y3 * c3
    for p in range(n_signed):
        _raise(fb, p, ff[p])
    for p in range(n_signed, n_f):
        # a shear jumps as an axle passes: its maximum is kept unrefined
        _raise(fb, p, abs(ff[p]))
    if hogging:
        for p in range(n_signed):
            _raise(fb, n_f + p, -ff[p])


@numba.njit(cache=True, inline="always")
def _series(
    H: FloatArray,
    C: FloatArray,
    p: int,
    a: int,
    m: int,
    R: FloatArray,
    rp: int,
    deck: bool,
    acc: FloatArray,
) -> None:
    """``acc[:m]`` the output with coefficients ``C[p]`` at the steps ``a .. a + m - 1`` from
    the mode-major history ``H``, the additions of the step in their order: for the deck
    ``(0 + Σ_j C[p, j] H[j, s]) + R[rp, s]``, for a force ``R[rp, s] + Σ_j C[p, j] H[j, s]``;
    ``rp`` < 0 adds no residual. (Where the step adds a padded mode's +0.0, only a −0.0
    becomes +0.0.) The arrays are indexed in two dimensions, never sliced: a row view made
    per block and output would cost a reference count, as much as the block's arithmetic."""
    n = H.shape[0]
    has_r = rp >= 0
    for t in range(m):
        acc[t] = 0.0 if deck or not has_r else R[rp, a + t]
    for j in range(n):
        cj = C[p, j]
        for t in range(m):
            acc[t] = acc[t] + cj * H[j, a + t]
    if deck and has_r:
        for t in range(m):
            acc[t] = acc[t] + R[rp, a + t]


@numba.njit(cache=True, inline="always")
def _max_abs(acc: FloatArray, m: int) -> float:
    """The largest |acc[t]|, t < m (0 for none): an integer maximum of the bit patterns."""
    top = 0
    for t in range(m):
        v = _bits(abs(acc[t]))
        top = v if v > top else top
    return _from_bits(top)


@numba.njit(cache=True, inline="always")
def _max_signed(acc: FloatArray, m: int) -> tuple[float, float]:
    """The largest value of ``acc[:m]`` and of its negation, each at least 0."""
    top = 0
    low = 0
    for t in range(m):
        v = _bits(acc[t])
        w = _bits(-acc[t])
        top = v if v > top else top
        low = w if w > low else low
    return _from_bits(top), _from_bits(low)


@numba.njit(cache=True, inline="always")
def _block_loop(
    H: FloatArray,
    C: FloatArray,
    p: int,
    a: int,
    m: int,
    R: FloatArray,
    rp: int,
    deck: bool,
    signed: bool,
    four: bool,
    has_r: bool,
) -> tuple[float, float]:
    """The loop of :func:`_block_abs` and :func:`_block_signed` for three modes, or with
    ``four`` four, with the residual row ``rp`` where ``has_r``. Every flag is a constant
    where it is inlined: the loop has no condition left and runs in vector registers."""
    c0, c1, c2 = C[p, 0], C[p, 1], C[p, 2]
    c3 = C[p, 3] if four else 0.0
    top = 0
    low = 0
    # unsigned indices: the compiler then knows they are not negative and adds no
    # wrap-around, so the loads stay contiguous vector loads (signed ones became gathers)
    ua = np.uint64(a)
    ur = np.uint64(rp if has_r else 0)
    for s in range(ua, ua + np.uint64(m)):
        rr = R[ur, s] if has_r else 0.0
        v = (((0.0 if deck or not has_r else rr) + c0 * H[0, s]) + c1 * H[1, s]) + c2 * H[2, s]
        if four:
            v = v + c3 * H[3, s]
        if deck and has_r:
            v = v + rr
        if signed:
            w = _bits(-v)
            low = w if w > low else low
        else:
            v = abs(v)
        u = _bits(v)
        top = u if u > top else top
    return _from_bits(top), _from_bits(low)


@numba.njit(cache=True, inline="always")
def _block_abs(
    H: FloatArray,
    C: FloatArray,
    p: int,
    a: int,
    m: int,
    R: FloatArray,
    rp: int,
    deck: bool,
    acc: FloatArray,
) -> float:
    """The largest absolute value of an output over the steps ``a .. a + m - 1`` (the values
    of :func:`_series`, for any number of modes; ``acc`` is work space). Three and four
    modes take :func:`_block_loop` instead."""
    _series(H, C, p, a, m, R, rp, deck, acc)
    return _max_abs(acc, m)


@numba.njit(cache=True, inline="always")
def _block_signed(
    H: FloatArray, C: FloatArray, p: int, a: int, m: int, R: FloatArray, rp: int, acc: FloatArray
) -> tuple[float, float]:
    """:func:`_block_abs` of a moment: its largest value and the largest of its negation,
    each at least 0. (Not a flag of one helper: numba inlines both sides of a branch on a
    constant flag, and the kernel's first compilation grows with every inlined loop.)"""
    _series(H, C, p, a, m, R, rp, False, acc)
    return _max_signed(acc, m)


@numba.njit(cache=True, inline="always")
def _deck_blocks(
    qh: FloatArray,
    qddh: FloatArray,
    C: FloatArray,
    R: FloatArray,
    a: int,
    m: int,
    b: int,
    bu: FloatArray,
    tu: IntArray,
    ba: FloatArray,
    ta: IntArray,
    four: bool,
    has_r: bool,
) -> None:
    """Block ``b`` (the steps ``a .. a + m - 1``) of the deck displacement (with the residual
    rows of ``R`` where ``has_r``) and acceleration at every point into their maxima so far
    (``tu``, ``ta`` the first block that held each), for three modes or with ``four`` four
    (:func:`_block_loop`). The flags are constants where this is inlined, and the maxima
    are kept in the loop itself: a helper taking an array, inlined per point and block,
    would cost a reference count on every call."""
    for p in range(C.shape[0]):
        top = _block_loop(qh, C, p, a, m, R, p, True, False, four, has_r)[0]
        if top > bu[p]:
            bu[p] = top
            tu[p] = b
        top = _block_loop(qddh, C, p, a, m, R, p, True, False, four, False)[0]
        if top > ba[p]:
            ba[p] = top
            ta[p] = b


@numba.njit(cache=True, inline="always")
def _force_blocks(
    qh: FloatArray,
    C: FloatArray,
    R: FloatArray,
    a: int,
    m: int,
    b: int,
    n_signed: int,
    hogging: bool,
    fb: FloatArray,
    ft: IntArray,
    four: bool,
    has_r: bool,
) -> None:
    """Block ``b`` of the internal forces into their extremes so far, as
    :func:`_deck_blocks`: the ``n_signed`` moments by their largest value and, with
    ``hogging``, the largest of their negation (after the ``n_f`` maxima), the shears by
    their largest absolute value."""
    n_f = C.shape[0]
    for p in range(n_signed):
        top, low = _block_loop(qh, C, p, a, m, R, p, False, True, four, has_r)
        if top > fb[p]:
            fb[p] = top
            ft[p] = b
        if hogging and low > fb[n_f + p]:
            fb[n_f + p] = low
            ft[n_f + p] = b
    for p in range(n_signed, n_f):
        top = _block_loop(qh, C, p, a, m, R, p, False, False, four, has_r)[0]
        if top > fb[p]:
            fb[p] = top
            ft[p] = b


@numba.njit(cache=True, inline="always")
def _blocks_any(
    qh: FloatArray,
    qddh: FloatArray,
    phi_x: FloatArray,
    R: FloatArray,
    phi_f: FloatArray,
    Rf: FloatArray,
    a: int,
    m: int,
    b: int,
    n_signed: int,
    hogging: bool,
    bu: FloatArray,
    tu: IntArray,
    ba: FloatArray,
    ta: IntArray,
    fb: FloatArray,
    ft: IntArray,
    acc: FloatArray,
) -> None:
    """Block ``b`` of every output as :func:`_deck_blocks` and :func:`_force_blocks` do, for
    more than four modes (:func:`_block_abs` and :func:`_block_signed`)."""
    n_f = phi_f.shape[0]
    has_r = R.shape[0] > 0
    has_rf = Rf.shape[1] > 0
    for p in range(phi_x.shape[0]):
        top = _block_abs(qh, phi_x, p, a, m, R, p if has_r else -1, True, acc)
        if top > bu[p]:
            bu[p] = top
            tu[p] = b
        top = _block_abs(qddh, phi_x, p, a, m, R, -1, True, acc)
        if top > ba[p]:
            ba[p] = top
            ta[p] = b
    for p in range(n_signed):
        top, low = _block_signed(qh, phi_f, p, a, m, Rf, p if has_rf else -1, acc)
        if top > fb[p]:
            fb[p] = top
            ft[p] = b
        if hogging and low > fb[n_f + p]:
            fb[n_f + p] = low
            ft[n_f + p] = b
    for p in range(n_signed, n_f):
        top = _block_abs(qh, phi_f, p, a, m, Rf, p if has_rf else -1, False, acc)
        if top > fb[p]:
            fb[p] = top
            ft[p] = b


@numba.njit(cache=True)
def _forced_maxima(
    qh: FloatArray,
    qddh: FloatArray,
    t1: int,
    phi_x: FloatArray,
    R: FloatArray,
    phi_f: FloatArray,
    Rf: FloatArray,
    n_signed: int,
    hogging: bool,
    bu: FloatArray,
    tu: IntArray,
    ba: FloatArray,
    ta: IntArray,
    fb: FloatArray,
    ft: IntArray,
    acc: FloatArray,
) -> None:
    """The maxima of every output over the steps ``0 .. t1 - 1`` from the mode-major modal
    history (``qh``, ``qddh``) and the residual tables ``R`` (points × steps, zeros without
    the residual) and ``Rf`` (forces × steps): block by block of :data:`BLOCK` steps, each
    output's block at once with the time innermost (the count of modes decided once per
    block, not per output); then each maximum's first step, from its block evaluated again.
    The values are those of a step-by-step evaluation to the bit. Called once per passage, a
    function of its own (not inlined): numba's compilation of one large function grows
    faster than its size: the passage with this inlined took 29 s to compile, apart 16 s for
    both (benchmarks/bench_kernel_compile.py --by-function)."""
    n_p = phi_x.shape[0]
    n_f = phi_f.shape[0]
    has_r = R.shape[0] > 0
    has_rf = Rf.shape[1] > 0
    n = qh.shape[0]
    for b in range((t1 + BLOCK - 1) // BLOCK):
        a = b * BLOCK
        m = min(BLOCK, t1 - a)
        if n > 4:
            _blocks_any(
                qh, qddh, phi_x, R, phi_f, Rf, a, m, b, n_signed, hogging,
                bu, tu, ba, ta, fb, ft, acc,
            )  # fmt: skip
            continue
        # the count of modes as a constant of the loops (one copy each); the residual tables
        # always have their rows and steps (zeros without the residual, from envelope_band)
        if n == 4:
            _deck_blocks(qh, qddh, phi_x, R, a, m, b, bu, tu, ba, ta, True, True)
            _force_blocks(qh, phi_f, Rf, a, m, b, n_signed, hogging, fb, ft, True, True)
        else:
            _deck_blocks(qh, qddh, phi_x, R, a, m, b, bu, tu, ba, ta, False, True)
            _force_blocks(qh, phi_f, Rf, a, m, b, n_signed, hogging, fb, ft, False, True)
    for p in range(n_p):
        rp = p if has_r else -1
        _first_step(bu, tu, p, phi_x, p, qh, R, rp, 1.0, True, t1, acc)
        _first_step(ba, ta, p, phi_x, p, qddh, R, -1, 1.0, True, t1, acc)
    for o in range(n_f + (n_signed if hogging else 0)):
        if n_signed <= o < n_f:
            # a shear's maximum is not refined: the first step of its block will do (the
            # free vibration's stop only asks whether a maximum was met at its own step)
            ft[o] = ft[o] * BLOCK if ft[o] >= 0 else ft[o]
            continue
        pf = o if o < n_f else o - n_f
        sign = 1.0 if o < n_signed else -1.0
        rp = pf if has_rf else -1
        _first_step(fb, ft, o, phi_f, pf, qh, Rf, rp, sign, False, t1, acc)


@numba.njit(cache=True, inline="always")
def _first_step(
    best: FloatArray,
    best_t: IntArray,
    o: int,
    C: FloatArray,
    p: int,
    H: FloatArray,
    R: FloatArray,
    rp: int,
    sign: float,
    deck: bool,
    t1: int,
    acc: FloatArray,
) -> None:
    """Replace the block ``best_t[o]`` (negative: none) by the first of its steps at which
    output ``o`` (coefficients ``C[p]``, residual row ``rp`` of ``R``) met its maximum
    ``best[o]``: the block's values evaluated again (:func:`_series`), absolute for the deck
    and a shear (``sign`` 0), else times ``sign``."""
    b = best_t[o]
    if b < 0:
        return
    a = b * BLOCK
    best_t[o] = _first_in(C, p, H, R, rp, sign, deck, a, min(BLOCK, t1 - a), best[o], acc)


@numba.njit(cache=True, inline="always")
def _sum_at(a: float, c: FloatArray, H: FloatArray, s: int) -> float:
    """``a + Σ_j c[j] H[j, s]`` (``H`` mode-major), the modes added in order (the sums of
    the step loop)."""
    for j in range(H.shape[0]):
        a += c[j] * H[j, s]
    return a


@numba.njit(cache=True, inline="always")
def _mode_step(
    c: FloatArray, j: int, q0: float, v0: float, f0: float, s0: float, f1: float, s1: float
) -> tuple[float, float]:
    """The new ``(q, q̇)`` of mode ``j`` after one exact step (load cubic in time) from
    ``q0, v0`` and the loads ``F_n, S_n, F_{n+1}, S_{n+1}``, with the coefficients ``c`` of
    :func:`_step_coefficients` at the passage's speed (indexed, not sliced: a row view per
    mode and step would cost a reference count each)."""
    # the loads' terms first and the state's last: a step then waits on the previous one
    # for one product and one sum, not for a chain of five sums
    lq = ((c[j, 2] * f0 + c[j, 3] * s0) + c[j, 4] * f1) + c[j, 5] * s1
    lv = ((c[j, 8] * f0 + c[j, 9] * s0) + c[j, 10] * f1) + c[j, 11] * s1
    return (c[j, 0] * q0 + c[j, 1] * v0) + lq, (c[j, 6] * q0 + c[j, 7] * v0) + lv


@numba.njit(cache=True, inline="always")
def _acceleration(c: FloatArray, j: int, f: float, q0: float, v0: float) -> float:
    """``q̈ = f − 2σ q̇ − ω² q`` of mode ``j`` (``c`` as in :func:`_mode_step`)."""
    return f - c[j, 12] * v0 - c[j, 13] * q0


@numba.njit(cache=True, inline="always")
def _advance(
    q: FloatArray, qd: FloatArray, F: FloatArray, S: FloatArray, coef: FloatArray, t: int
) -> None:
    """One exact step from step ``t`` of every mode, in place: ``F``, ``S`` the loads of one
    train (n_steps, n_modes), zero past their rows; ``coef`` of :func:`_step_coefficients` at
    the passage's speed."""
    n_steps = F.shape[0]
    for j in range(q.shape[0]):
        f0 = F[t, j] if t < n_steps else 0.0
        s0 = S[t, j] if t < n_steps else 0.0
        f1 = F[t + 1, j] if t + 1 < n_steps else 0.0
        s1 = S[t + 1, j] if t + 1 < n_steps else 0.0
        q[j], qd[j] = _mode_step(coef, j, q[j], qd[j], f0, s0, f1, s1)


@numba.njit(cache=True, inline="always")
def _record(
    q: FloatArray,
    qd: FloatArray,
    qdd: FloatArray,
    F: FloatArray,
    coef: FloatArray,
    t: int,
    qh: FloatArray,
    qddh: FloatArray,
) -> None:
    """The accelerations ``qdd`` of step ``t`` (loads ``F`` of one train, zero past its rows),
    and the step's ``q``, ``q̈`` into the mode-major history ``qh``, ``qddh``."""
    for j in range(F.shape[1]):
        f = F[t, j] if t < F.shape[0] else 0.0
        qdd[j] = _acceleration(coef, j, f, q[j], qd[j])
        qh[j, t] = q[j]
        qddh[j, t] = qdd[j]


@numba.njit(cache=True, inline="always")
def _step_coefficients(
    Phi: FloatArray, W: FloatArray, sigma: FloatArray, omega: FloatArray
) -> FloatArray:
    """The coefficients of one step of each mode at each speed in one contiguous row, shape
    (n_speeds, n_modes, 14): the new q from ``q, q̇, F_n, S_n, F_{n+1}, S_{n+1}`` (0–5), the
    new q̇ from the same (6–11), then ``2σ`` and ``ω²`` of the acceleration (12, 13): the rows
    :func:`_mode_step` and :func:`_acceleration` read."""
    n_sp, n_modes = Phi.shape[0], Phi.shape[1]
    c = np.empty((n_sp, n_modes, 14))
    for k in range(n_sp):
        for j in range(n_modes):
            for r in range(2):
                c[k, j, 6 * r] = Phi[k, j, r, 0]
                c[k, j, 6 * r + 1] = Phi[k, j, r, 1]
                for w in range(4):
                    c[k, j, 6 * r + 2 + w] = W[k, j, w, r]
            c[k, j, 12] = 2.0 * sigma[j]
            c[k, j, 13] = omega[j] * omega[j]
    return c


@numba.njit(cache=True)
def _forced_history(
    q: FloatArray,
    qd: FloatArray,
    F: FloatArray,
    S: FloatArray,
    coef: FloatArray,
    n: int,
    qh: FloatArray,
    qddh: FloatArray,
) -> None:
    """Steps ``0 .. n - 1`` of every mode from the state ``q``, ``qd`` (unpadded, advanced in
    place), each step's ``q`` and ``q̈`` into the mode-major history ``qh``, ``qddh``: the
    operations of :func:`_record` and :func:`_advance`, for steps that have a
    next row of loads (``n`` below the rows of ``F``, ``S``: (n_steps, n_modes) of one train).
    Called once per passage, not inlined (as :func:`_forced_maxima`)."""
    for j in range(q.shape[0]):
        # one mode at a time, its state in registers
        q0 = q[j]
        v0 = qd[j]
        for t in range(n):
            f0, s0, f1, s1 = F[t, j], S[t, j], F[t + 1, j], S[t + 1, j]
            qh[j, t] = q0
            qddh[j, t] = _acceleration(coef, j, f0, q0, v0)
            q0, v0 = _mode_step(coef, j, q0, v0, f0, s0, f1, s1)
        q[j] = q0
        qd[j] = v0


@numba.njit(cache=True)
def _band_tables(
    F: FloatArray,
    R: FloatArray,
    Phi: FloatArray,
    W: FloatArray,
    omega: FloatArray,
    zeta: FloatArray,
    phi_x: FloatArray,
    use_residual: bool,
    phi_f: FloatArray,
    Rf: FloatArray,
) -> tuple[
    FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, int, int,
    FloatArray, FloatArray,
]:  # fmt: skip
    """The per-band arrays :func:`envelope_band` hands every passage (:func:`_passage`):
    the decay ``sigma``, the damped ``omega_d``, the padded mode shapes, the residual's
    steps, the zeros in its place and the step coefficients. A serial function of its own:
    in the parallel function each array expression would become a parallel loop of its own
    to compile."""
    n_modes = F.shape[2]
    n_p = phi_x.shape[0]
    n_f = phi_f.shape[0]
    # element by element, not as array expressions: their shape checks took about 4 s to
    # compile
    sigma = np.empty(n_modes)
    omega_d = np.empty(n_modes)
    for j in range(n_modes):
        sigma[j] = zeta[j] * omega[j]
        omega_d[j] = omega[j] * math.sqrt(1.0 - zeta[j] * zeta[j])
    # mode shapes at the outputs, one row per mode, padded with zero rows to a multiple of 4;
    # the same, one row per output, padded with zero columns to three modes where fewer
    n4 = (n_modes + 3) // 4 * 4
    n_h = max(n_modes, 3)
    xT4 = np.zeros((n4, n_p))
    cx = np.zeros((n_p, n_h))
    for p in range(n_p):
        for j in range(n_modes):
            xT4[j, p] = phi_x[p, j]
            cx[p, j] = phi_x[p, j]
    fT4 = np.zeros((n4, n_f))
    cf = np.zeros((n_f, n_h))
    for p in range(n_f):
        for j in range(n_modes):
            fT4[j, p] = phi_f[p, j]
            cf[p, j] = phi_f[p, j]
    n_r = R.shape[2] if use_residual else 0
    n_rf = Rf.shape[2]
    # without the residual, a table of zeros in its place (adding +0.0 changes no |value|):
    # the block loops then need one copy per count of modes, not two
    Rz = np.zeros((0 if use_residual else n_p, F.shape[1]))
    coef = _step_coefficients(Phi, W, sigma, omega)
    return sigma, omega_d, xT4, fT4, cx, cf, n_r, n_rf, Rz, coef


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
    R : ndarray, shape (n_trains, n_points, n_steps)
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
    Rf : ndarray, shape (n_trains, n_forces, n_steps)
        Static correction of the forces for the truncated modes (always applied).
    hogging : bool
        Also the most negative moments (hogging); otherwise ``out_fmin`` is left as given.
    out_fmax, out_fmin : ndarray, shape (n_trains, n_speeds, n_forces) and (…, n_signed)
        Filled with the largest value of each moment (its largest sagging value, >= 0) and
        the largest |shear|, and with the most negative moment (hogging, <= 0).
    """
    n_tr, n_sp = F.shape[0], n_cap.shape[0]
    sigma, omega_d, xT4, fT4, cx, cf, n_r, n_rf, Rz, coef = _band_tables(
        F, R, Phi, W, omega, zeta, phi_x, use_residual, phi_f, Rf
    )
    for job in numba.prange(n_tr * n_sp):
        _passage(
            job // n_sp,
            job % n_sp,
            F,
            S,
            R,
            Rf,
            Rz,
            n_on,
            n_cap,
            coef,
            sigma,
            omega,
            omega_d,
            phi_x,
            xT4,
            cx,
            phi_f,
            fT4,
            cf,
            n_r,
            n_rf,
            n_signed,
            hogging,
            refine,
            bound,
            out_u,
            out_a,
            out_fmax,
            out_fmin,
        )


#: Steps of a chunk of the free vibration (module docstring; 8, 32 and 64 measured slower).
TAIL = 16


@numba.njit(cache=True, inline="always")
def _chunk_maxima(
    qh: FloatArray,
    qddh: FloatArray,
    cx: FloatArray,
    cf: FloatArray,
    a: int,
    m: int,
    n_signed: int,
    hogging: bool,
    no_rows: FloatArray,
    cu: FloatArray,
    ca: FloatArray,
    cfb: FloatArray,
    four: bool,
) -> None:
    """The largest values of every output over the steps ``a .. a + m - 1`` of the free
    vibration (no loads, no residual) into ``cu``, ``ca``, ``cfb`` (laid out as the maxima of
    :func:`_passage`), by :func:`_block_loop`: three modes, or with ``four`` four."""
    n_f = cf.shape[0]
    for p in range(cx.shape[0]):
        cu[p] = _block_loop(qh, cx, p, a, m, no_rows, 0, True, False, four, False)[0]
        ca[p] = _block_loop(qddh, cx, p, a, m, no_rows, 0, True, False, four, False)[0]
    for p in range(n_signed):
        top, low = _block_loop(qh, cf, p, a, m, no_rows, 0, False, True, four, False)
        cfb[p] = top
        if hogging:
            cfb[n_f + p] = low
    for p in range(n_signed, n_f):
        cfb[p] = _block_loop(qh, cf, p, a, m, no_rows, 0, False, False, four, False)[0]


@numba.njit(cache=True, inline="always")
def _chunk_maxima_any(
    qh: FloatArray,
    qddh: FloatArray,
    cx: FloatArray,
    cf: FloatArray,
    a: int,
    m: int,
    n_signed: int,
    hogging: bool,
    no_rows: FloatArray,
    cu: FloatArray,
    ca: FloatArray,
    cfb: FloatArray,
    acc: FloatArray,
) -> None:
    """:func:`_chunk_maxima` for more than four modes, by :func:`_block_abs` and
    :func:`_block_signed`. (Not a flag of one helper: numba inlines both sides of a branch on
    a constant flag, so every call would carry both kinds of loop.)"""
    n_f = cf.shape[0]
    for p in range(cx.shape[0]):
        cu[p] = _block_abs(qh, cx, p, a, m, no_rows, -1, True, acc)
        ca[p] = _block_abs(qddh, cx, p, a, m, no_rows, -1, True, acc)
    for p in range(n_signed):
        top, low = _block_signed(qh, cf, p, a, m, no_rows, -1, acc)
        cfb[p] = top
        if hogging:
            cfb[n_f + p] = low
    for p in range(n_signed, n_f):
        cfb[p] = _block_abs(qh, cf, p, a, m, no_rows, -1, False, acc)


@numba.njit(cache=True, inline="always")
def _first_in(
    C: FloatArray,
    p: int,
    H: FloatArray,
    R: FloatArray,
    rp: int,
    sign: float,
    deck: bool,
    a: int,
    m: int,
    target: float,
    acc: FloatArray,
) -> int:
    """The first of the steps ``a .. a + m - 1`` at which the output with coefficients
    ``C[p]`` (residual row ``rp`` of ``R``) has the value ``target``: absolute for the deck
    and a shear (``sign`` 0), else times ``sign`` (-1 where none has)."""
    _series(H, C, p, a, m, R, rp, deck, acc)
    for t in range(m):
        v = abs(acc[t]) if deck or sign == 0.0 else sign * acc[t]
        if v == target:
            return a + t
    return -1


@numba.njit(cache=True)
def _free_chunks(
    t: int,
    cap: int,
    q: FloatArray,
    qd: FloatArray,
    qdd: FloatArray,
    n_modes: int,
    Fi: FloatArray,
    Si: FloatArray,
    ck: FloatArray,
    qh: FloatArray,
    qddh: FloatArray,
    cx: FloatArray,
    cf: FloatArray,
    n_signed: int,
    hogging: bool,
    sigma: FloatArray,
    omega: FloatArray,
    omega_d: FloatArray,
    amp: FloatArray,
    phi_x: FloatArray,
    phi_f: FloatArray,
    bu: FloatArray,
    tu: IntArray,
    ba: FloatArray,
    ta: IntArray,
    fb: FloatArray,
    ft: IntArray,
    bu_blk: FloatArray,
    ba_blk: FloatArray,
    fb_blk: FloatArray,
    acc: FloatArray,
) -> int:
    """The free vibration of :func:`_passage` from step ``t`` (no loads, no residual left) in
    chunks of :data:`TAIL` steps while the passage cannot end within one and the chunk stays
    below the step ``cap``: each output's chunk at once, the maxima raised with their first
    steps, the state advanced past the chunk (module docstring). Returns the step at which the
    passage goes on step by step, its state ``q``, ``qd`` there. A function of its own, so that
    the passage's large function stays quicker to compile."""
    n_p = phi_x.shape[0]
    n_f = phi_f.shape[0]
    n_hog = n_signed if hogging else 0
    n_h = cx.shape[1]
    n4 = q.shape[0]
    no_rows = np.zeros((0, 1))
    qm = q[:n_modes]
    qdm = qd[:n_modes]
    cu = np.empty(n_p)
    ca = np.empty(n_p)
    cfb = np.zeros(n_f + n_signed)
    q_start = np.empty(n4)
    qd_start = np.empty(n4)
    n_h4 = n_h == 4
    while t + TAIL <= cap:
        e = t + TAIL - 1
        for j in range(n4):  # a loop, not an array copy with its shape check to compile
            q_start[j] = q[j]
            qd_start[j] = qd[j]
        for s in range(t, e + 1):
            _record(q, qd, qdd, Fi, ck, s, qh, qddh)
            if s < e:
                _advance(qm, qdm, Fi, Si, ck, s)
        if n_h > 4:
            _chunk_maxima_any(
                qh, qddh, cx, cf, t, TAIL, n_signed, hogging, no_rows, cu, ca, cfb, acc
            )
        elif n_h4:
            _chunk_maxima(qh, qddh, cx, cf, t, TAIL, n_signed, hogging, no_rows, cu, ca, cfb, True)
        else:
            _chunk_maxima(qh, qddh, cx, cf, t, TAIL, n_signed, hogging, no_rows, cu, ca, cfb, False)
        for p in range(n_p):
            bu_blk[p] = max(bu[p], cu[p])
            ba_blk[p] = max(ba[p], ca[p])
        for o in range(n_f + n_hog):
            fb_blk[o] = max(fb[o], cfb[o])
        # the maxima with the whole chunk's: where the bounds at its last step are below
        # them, the passage may end within the chunk, which is then taken step by step
        if _free_vibration_done(
            qm, qdm, sigma, omega, omega_d, amp, phi_x, bu_blk, ba_blk, tu, ta, -1
        ) and _forces_done(amp, phi_f, n_signed, hogging, fb_blk, ft, -1):
            for j in range(n4):
                q[j] = q_start[j]
                qd[j] = qd_start[j]
            break
        for p in range(n_p):
            if cu[p] > bu[p]:
                bu[p] = cu[p]
                tu[p] = _first_in(cx, p, qh, no_rows, -1, 1.0, True, t, TAIL, cu[p], acc)
            if ca[p] > ba[p]:
                ba[p] = ca[p]
                ta[p] = _first_in(cx, p, qddh, no_rows, -1, 1.0, True, t, TAIL, ca[p], acc)
        for o in range(n_f + n_hog):
            if cfb[o] > fb[o]:
                pf = o if o < n_f else o - n_f
                sign = 1.0 if o < n_signed else (0.0 if o < n_f else -1.0)
                fb[o] = cfb[o]
                ft[o] = _first_in(cf, pf, qh, no_rows, -1, sign, False, t, TAIL, cfb[o], acc)
        _advance(qm, qdm, Fi, Si, ck, e)
        t = e + 1
    bu_blk[:] = 0.0
    ba_blk[:] = 0.0
    fb_blk[:] = 0.0
    return t


@numba.njit(cache=True)
def _passage(
    i: int,
    k: int,
    F: FloatArray,
    S: FloatArray,
    R: FloatArray,
    Rf: FloatArray,
    Rz: FloatArray,
    n_on: int,
    n_cap: IntArray,
    coef: FloatArray,
    sigma: FloatArray,
    omega: FloatArray,
    omega_d: FloatArray,
    phi_x: FloatArray,
    xT4: FloatArray,
    cx: FloatArray,
    phi_f: FloatArray,
    fT4: FloatArray,
    cf: FloatArray,
    n_r: int,
    n_rf: int,
    n_signed: int,
    hogging: bool,
    refine: bool,
    bound: float,
    out_u: FloatArray,
    out_a: FloatArray,
    out_fmax: FloatArray,
    out_fmin: FloatArray,
) -> None:
    """The passage of train ``i`` at speed ``k`` of :func:`envelope_band` (its arguments, and
    the per-band arrays it prepares: ``coef`` of :func:`_step_coefficients`, the decay
    ``sigma``, the damped ``omega_d``, the padded mode shapes ``xT4``, ``fT4`` (a row per
    mode) and ``cx``, ``cf`` (a row per output, at least three columns), ``Rz`` the zeros
    that stand for the residual without one), its maxima into ``out_*[i, k]``. A function
    of its own, so that the parallel loop that calls it stays small to compile."""
    n_steps, n_modes = F.shape[1], F.shape[2]
    n4 = xT4.shape[0]
    n_p = phi_x.shape[0]
    n_f = phi_f.shape[0]
    n_hog = n_signed if hogging else 0
    # the modal coordinates of every step and their accelerations, with zero rows up to
    # three modes (the coefficients ``cx``, ``cf`` padded alike)
    n_h = cx.shape[1]
    qh = np.empty((n_h, n_cap[k] + 1))
    qddh = np.empty((n_h, n_cap[k] + 1))
    qh[n_modes:] = 0.0
    qddh[n_modes:] = 0.0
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
    Ri = R[i] if n_r > 0 else Rz  # points × steps (zeros without the residual)
    Rfi = Rf[min(i, Rf.shape[0] - 1)]  # forces × steps
    qm = q[:n_modes]
    qdm = qd[:n_modes]
    # the train's tables and the speed's coefficients, sliced once (a view made per step
    # would cost a reference count per step)
    Fi = F[i]
    Si = S[i]
    ck = coef[k]
    # while the train is on the bridge: the modal history first, then every output's
    # maximum over it, block by block
    t1 = min(n_on, n_cap[k])
    t_next = min(t1, n_steps - 1)  # the steps with a next row of loads
    _forced_history(qm, qdm, Fi, Si, ck, t_next, qh, qddh)
    for t in range(t_next, t1):
        _record(q, qd, qdd, Fi, ck, t, qh, qddh)
        _advance(qm, qdm, Fi, Si, ck, t)
    acc = np.empty(BLOCK)
    _forced_maxima(
        qh,
        qddh,
        t1,
        cx,
        Ri,
        cf,
        Rfi,
        n_signed,
        hogging,
        bu,
        tu,
        ba,
        ta,
        fb,
        ft,
        acc,
    )
    # the free vibration: in chunks while it cannot end within one (below), then step by
    # step, since its end is decided per step: each step's values (``*_blk``) into the maxima
    bu_blk = np.zeros(n_p)
    ba_blk = np.zeros(n_p)
    fb_blk = np.zeros(n_f + n_signed)
    r_row = np.zeros(n_p)
    rf_row = np.zeros(n_f)
    uu = np.empty(n_p)
    aa = np.empty(n_p)
    ff = np.empty(n_f)
    t = t1
    # the free vibration in chunks of TAIL steps while it cannot end in the chunk: each
    # output's chunk at once, as the forced part's blocks; the chunk where it may end is
    # taken step by step below
    if t1 >= n_steps and t1 >= n_r and t1 >= n_rf and t1 >= n_on:
        t = _free_chunks(
            t, n_cap[k], q, qd, qdd, n_modes, Fi, Si, ck, qh, qddh, cx, cf, n_signed, hogging,
            sigma, omega, omega_d, amp, phi_x, phi_f, bu, tu, ba, ta, fb, ft, bu_blk, ba_blk,
            fb_blk, acc,
        )  # fmt: skip
    while True:
        _record(q, qd, qdd, Fi, ck, t, qh, qddh)
        for p in range(Ri.shape[0]):
            r_row[p] = Ri[p, t] if t < n_r else 0.0
        _deck_step(xT4, n_modes, q, qdd, r_row, uu, aa, bu_blk, ba_blk)
        if n_f > 0:
            for p in range(n_f):
                rf_row[p] = Rfi[p, t] if t < n_rf else 0.0
            _force_step(fT4, n_modes, q, rf_row, n_signed, hogging, ff, fb_blk)
        _close_block(bu_blk, bu, tu, t)
        _close_block(ba_blk, ba, ta, t)
        _close_block(fb_blk, fb, ft, t)
        if t >= n_cap[k]:
            break
        if (
            t >= n_on
            and _free_vibration_done(qm, qdm, sigma, omega, omega_d, amp, phi_x, bu, ba, tu, ta, t)
            and _forces_done(amp, phi_f, n_signed, hogging, fb, ft, t)
        ):
            break  # free vibration: no mode's decaying amplitude can raise a maximum
        _advance(qm, qdm, Fi, Si, ck, t)
        t += 1
    # the samples beside each maximum, from the modal history, for the parabola
    for p in range(n_p):
        c = cx[p]
        s = tu[p]
        prev = 0.0
        nxt = -1.0
        if s >= 1:
            prev = abs(_sum_at(0.0, c, qh, s - 1) + (Ri[p, s - 1] if s - 1 < n_r else 0.0))
        if s + 1 <= t:
            nxt = abs(_sum_at(0.0, c, qh, s + 1) + (Ri[p, s + 1] if s + 1 < n_r else 0.0))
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
            c = cf[pf]
            s = ft[o]
            prev = 0.0
            nxt = -1.0
            if s >= 1:
                prev = sign * _sum_at(Rfi[pf, s - 1] if s - 1 < n_rf else 0.0, c, qh, s - 1)
            if s + 1 <= t:
                nxt = sign * _sum_at(Rfi[pf, s + 1] if s + 1 < n_rf else 0.0, c, qh, s + 1)
            val = _refined(val, prev, nxt, s, bound)
        if o < n_f:
            out_fmax[i, k, o] = val
        else:
            out_fmin[i, k, o - n_f] = -val


def compiled_code_cached() -> bool | None:
    """Whether numba's cache holds compiled code of the sweep's kernel for its present source:
    ``False`` when the next check compiles it first (after installing or updating; about a
    minute on the 2-core machine of docs/performance.md), ``None`` when numba's cache cannot
    be read (:func:`solver._numba_cache.compiled_for_this_processor`)."""
    # imported here: the kernel's module itself needs only numpy, numba and llvmlite
    # (benchmarks/ab_kernel.py loads versions of this file side by side)
    from solver._numba_cache import compiled_for_this_processor

    return compiled_for_this_processor(envelope_band)
