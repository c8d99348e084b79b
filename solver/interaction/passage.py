"""Coupled train–track–bridge passage: reduced structure, multibody train, Hertz contact.

The product model (report 2.5, reduced as described in docs/interaction.md):

- the **bridge zone** — bridge beam, slab on its mortar bed and the rail on the bridge — is
  one component reduced by Craig–Bampton: its fixed-interface modes up to ``f_cut``
  (computed once per bridge and track) plus the static constraint modes of the rail DOFs
  at the two bridge ends; the **residual flexibility** of the truncated modes is added at
  the contact points as a static compliance;
- the **approach tracks** keep their physical coordinates: a rail-on-pads track is a
  locally reacting, banded structure, and measurement (benchmarks/bench_interaction.py,
  docs/performance.md) shows its sparse factorisation is cheaper per step than any modal
  basis of the 400 m track, whose coupling to ~50 moving wheels is dense;
- the **train** (:mod:`solver.interaction.vehicle`) starts in static equilibrium on rigid
  ground before the track; wheels beyond the modelled track run on rigid ground with the
  profile;
- **contact** (:mod:`solver.interaction.contact`): linearised Hertz with loss of contact, iterated
  within each Newmark (average acceleration) step.

:func:`simulate` runs one passage; :func:`reference_simulate` (module
:mod:`solver.interaction.reference`) integrates the full physical model directly and is the
reference of the tests.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import numpy.typing as npt
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from solver._threads import single_threaded_blas
from solver.interaction._kernel import (
    ELL_WIDTH,
    SWEEP_BAND,
    element_vectors,
    run_kernel,
    truncated_columns,
)
from solver.interaction.contact import ContactLaw
from solver.interaction.indices import car_body_acceleration, filter_settling_time
from solver.interaction.track import Structure
from solver.interaction.vehicle import VehicleModel
from solver.newmark import AVERAGE_ACCELERATION, NewmarkScheme

__all__ = [
    "InteractionResult",
    "InteractionSettings",
    "ReducedStructure",
    "body_points",
    "default_front_end",
    "newmark_constants",
    "passage_end",
    "reduce_structure",
    "simulate",
    "wheel_irregularity",
    "wheel_profile",
]

log = logging.getLogger(__name__)

#: Columns ``K̂⁻¹ e_k`` are cut where they fall below this fraction of their peak [-].
COLUMN_TOLERANCE = 1e-11

#: Vehicle compliances between wheels below this fraction of the geometric mean of their
#: diagonal compliances are dropped from the contact system [-].
VEHICLE_COUPLING_TOLERANCE = 1e-16

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


def newmark_constants(dt: float, scheme: NewmarkScheme = AVERAGE_ACCELERATION) -> FloatArray:
    """``[a0, a1, a2, a3, a4, a5, gamma]`` of the displacement form of Newmark's method."""
    b, g = scheme.beta, scheme.gamma
    return np.array(
        [
            1.0 / (b * dt * dt),
            g / (b * dt),
            1.0 / (b * dt),
            1.0 / (2.0 * b) - 1.0,
            g / b - 1.0,
            dt / 2.0 * (g / b - 2.0),
            g,
        ]
    )


@dataclass(frozen=True)
class InteractionSettings:
    """How a passage is integrated.

    Parameters
    ----------
    step_length : float
        Distance the train travels per time step [m]; ``dt = step_length / v``. The
        default 0.0375 m is 1/16 of the pad spacing (convergence in docs/interaction.md).
    f_cut : float
        Highest fixed-interface mode kept in the bridge component [Hz]; ``inf`` keeps all.
    residual_flexibility : bool
        Add the static compliance of the truncated modes at the contact points.
    contact : ContactLaw
        Contact law and Hertz data.
    deck_points : tuple of float
        Deck output positions measured from the bridge's left end [m]; default: every
        span's quarter points and mid-span.
    max_contact_dt_ratio : float
        Warn when ``dt`` exceeds this fraction of the contact period of a wheelset on its
        contact spring [-] (0.25: fewer than 4 steps per period; docs/interaction.md).
    refine_contact_loss : bool
        In a study (:func:`solver.interaction.study.run_passage`), run a passage that loses contact
        again with half the step and report that one: where contact is lost the default
        step underestimates the contact-loss duration (by up to 0.5 ms in the full-train
        convergence study, docs/interaction.md; the filtered ΔQ/Q0 is converged to 0.001
        there); half the step is within 0.2 ms. Off by default: it doubles the cost of those
        passages.
    """

    step_length: float = 0.0375
    f_cut: float = 400.0
    residual_flexibility: bool = True
    contact: ContactLaw = field(default_factory=ContactLaw)
    deck_points: tuple[float, ...] = ()
    max_contact_dt_ratio: float = 0.25
    profile_taper: float = 20.0
    refine_contact_loss: bool = False

    def __post_init__(self) -> None:
        if not (self.step_length > 0 and math.isfinite(self.step_length)):
            raise ValueError(
                f"settings.step_length = {self.step_length!r}: expected a positive distance [m]"
            )
        if not self.f_cut > 0:
            raise ValueError(f"settings.f_cut = {self.f_cut!r}: expected > 0 [Hz]")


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

    # residual flexibility on the component's contact-surface DOFs
    surf = np.unique(structure.surface.dofs[structure.surface.dofs >= 0])
    surf_c = np.intersect1d(surf, comp)
    res_index = -np.ones(n, dtype=np.int64)
    R = np.zeros((0, 0))
    if residual_flexibility and len(surf_c) and n_q < len(comp):
        loc = np.searchsorted(comp, surf_c)
        E = np.zeros((len(comp), len(loc)))
        E[loc, np.arange(len(loc))] = 1.0
        full = lu_cc.solve(E)[loc]
        ph = phi[loc]
        R = full - (ph / w2) @ ph.T
        R = 0.5 * (R + R.T)
        res_index[surf_c] = np.arange(len(surf_c))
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


@dataclass(frozen=True, eq=False)
class InteractionResult:
    """One passage of a train over the structure.

    Time is the last axis of every array.

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        Time [s] (0 = start, first wheel at ``x_front0``).
    x_front : ndarray, shape (n_t,)
        Track position of the first wheelset [m].
    speed : float
        Train speed [m/s].
    wheel_forces : ndarray, shape (n_wheels, n_t)
        Wheel–rail force per wheelset [N], positive in compression, 0 in loss of contact.
    static_wheel_loads : ndarray, shape (n_wheels,)
        Static loads Q0 [N].
    wheel_x : ndarray, shape (n_wheels, n_t)
        Track position of each wheelset [m].
    body_acceleration : ndarray, shape (n_carriages, 3, n_t)
        Car-body vertical acceleration at the centre, front end and rear end [m/s²].
    deck_points : ndarray, shape (n_points,)
        Deck output positions from the bridge's left end [m].
    deck_displacement, deck_acceleration : ndarray, shape (n_points, n_t)
        Deck response (unfiltered) [m], [m/s²], from the static position under self-weight.
    modal_coordinates : ndarray, shape (n_modes, n_t)
        Fixed-interface modal coordinates of the bridge component [kg^½ m].
    modal_frequencies : ndarray, shape (n_modes,)
        Their frequencies [Hz].
    iterations : ndarray, shape (n_t,)
        Contact-state iterations per step.
    warnings : tuple of str
        Anything the engineer should know (coarse step, iteration limit reached, ...).
    """

    t: FloatArray
    x_front: FloatArray
    speed: float
    wheel_forces: FloatArray
    static_wheel_loads: FloatArray
    wheel_x: FloatArray
    body_acceleration: FloatArray
    deck_points: FloatArray
    deck_displacement: FloatArray
    deck_acceleration: FloatArray
    modal_coordinates: FloatArray
    modal_frequencies: FloatArray
    iterations: IntArray
    vehicle: VehicleModel
    x_bridge: float
    bridge_length: float
    warnings: tuple[str, ...] = ()

    @property
    def dt(self) -> float:
        """Time step [s]."""
        return float(self.t[1] - self.t[0])


def _default_deck_points(structure: Structure) -> FloatArray:
    if structure.bridge is None:
        return np.zeros(0)
    pts: list[float] = []
    x0 = 0.0
    for L in structure.bridge.span_lengths:
        pts += [x0 + L / 4, x0 + L / 2, x0 + 3 * L / 4]
        x0 += float(L)
    return np.asarray(pts)


def wheel_profile(profile: object | None, x: FloatArray) -> FloatArray:
    """Irregularity ``r`` [m] at positions ``x`` [m] (0 outside the profile or without one).

    ``profile`` is anything with arrays ``x`` and ``r`` (e.g.
    :class:`solver.interaction.irregularity. Profile`).
    """
    if profile is None:
        return np.zeros_like(x)
    px: FloatArray = np.asarray(profile.x, dtype=np.float64)  # type: ignore[attr-defined]
    pr: FloatArray = np.asarray(profile.r, dtype=np.float64)  # type: ignore[attr-defined]
    return np.asarray(np.interp(x, px, pr, left=0.0, right=0.0), dtype=np.float64)


def passage_end(vehicle: VehicleModel, window_end: float, speed: float) -> float:
    """Front-wheel position [m] when every carriage's extraction window has ended and the
    filtered indices no longer depend on the record's end.

    A carriage's window ends when its last wheel is one carriage length past
    ``window_end`` (the bridge's right end; report 2.6); the last central carriage's window
    (every carriage's for a train without central carriages) ends last. The passage then
    runs on for the settling time of the 20 Hz filter
    (:func:`solver.interaction.indices.filter_settling_time`, 0.19 s), i.e. ``speed × 0.19 s``
    further: the filter's padding at a record's end pins the filtered force to the raw one there, so
    a record that ended with a window would make the filtered ΔQ/Q0 depend on where it ends.
    """
    cars = [c for c in vehicle.carriages if c.kind == "central"] or list(vehicle.carriages)
    if cars:
        last = max(float(vehicle.wheel_offsets[max(c.wheel_indices)]) + c.length for c in cars)
    else:
        last = float(vehicle.wheel_offsets[-1])
    return window_end + last + speed * filter_settling_time()


def default_front_end(vehicle: VehicleModel, structure: Structure, speed: float) -> float:
    """Where a passage at ``speed`` [m/s] ends by default [m]: :func:`passage_end` of the
    bridge, or, on plain track, when the last wheel has left the modelled track."""
    if structure.bridge is not None:
        return passage_end(vehicle, structure.x_bridge + structure.bridge.length, speed)
    return structure.length + float(vehicle.wheel_offsets[-1])


def wheel_irregularity(
    profile: object | None, x: FloatArray, structure: Structure, taper: float
) -> FloatArray:
    """Irregularity under wheels at ``x`` [m]: the profile faded in and out over ``taper``
    [m] at the ends of the modelled track, 0 off it."""
    surf = structure.surface
    return wheel_profile(profile, x) * _taper(x, surf.x_min, surf.x_max, taper)


def body_points(vehicle: VehicleModel, bounce: FloatArray, pitch: FloatArray) -> FloatArray:
    """Car-body acceleration at centre, front and rear end, shape (n_carriages, 3, n_t)
    [m/s²], from bounce (n_carriages, n_t) [m/s²] and pitch (n_carriages, n_t) [rad/s²]
    accelerations (:func:`solver.interaction.indices.car_body_acceleration`)."""
    arms = np.array([c.end_lever_arms for c in vehicle.carriages], dtype=float).reshape(-1, 2)
    b = car_body_acceleration(bounce, pitch, arms)
    return np.stack([b.centre, b.front, b.rear], axis=1)


@single_threaded_blas
def simulate(
    reduced: ReducedStructure,
    vehicle: VehicleModel,
    speed: float,
    profile: object | None = None,
    settings: InteractionSettings | None = None,
    *,
    x_front0: float = 0.0,
    x_front_end: float | None = None,
) -> InteractionResult:
    """One passage of ``vehicle`` at ``speed`` [m/s] over the reduced structure.

    Parameters
    ----------
    reduced : ReducedStructure
        From :func:`reduce_structure` (reused for every speed and profile).
    vehicle : VehicleModel
        The train; it starts in static equilibrium on rigid ground.
    speed : float
        Constant speed [m/s].
    profile : Profile, optional
        Vertical rail irregularity (positive down) [m]; must cover the modelled track.
        None: a smooth rail.
    settings : InteractionSettings, optional
    x_front0 : float
        Initial position of the first wheelset [m] (default: the start of the track).
    x_front_end : float, optional
        Final position of the first wheelset [m] (default :func:`passage_end`).
    """
    st = settings or InteractionSettings()
    s = reduced.structure
    if not (speed > 0 and math.isfinite(speed)):
        raise ValueError(f"speed = {speed!r}: expected a positive speed [m/s]")
    warnings: list[str] = []
    if profile is not None:
        px = np.asarray(profile.x)  # type: ignore[attr-defined]
        if px[0] > s.surface.x_min + 1e-6 or px[-1] < s.surface.x_max - 1e-6:
            raise ValueError(
                f"profile covers {px[0]:g}–{px[-1]:g} m but the modelled track needs "
                f"{s.surface.x_min:g}–{s.surface.x_max:g} m"
            )
    dt = st.step_length / speed
    x_end = default_front_end(vehicle, s, speed) if x_front_end is None else x_front_end
    n_steps = max(1, math.ceil((x_end - x_front0) / st.step_length))
    k = st.contact.wheelset_stiffness(vehicle.static_wheel_loads)
    inv_k = np.where(np.isinf(k), 0.0, 1.0 / k)
    # step check against the contact frequency of an unsprung wheelset
    if st.contact.kind != "rigid" and not vehicle.massless_wheels:
        f_c = float(np.max(np.sqrt(k / np.maximum(vehicle.wheel_masses, 1e-12)))) / (2 * math.pi)
        if dt > st.max_contact_dt_ratio / f_c:
            warnings.append(
                f"time step {dt * 1e3:.3g} ms is coarse for the contact frequency "
                f"{f_c:.0f} Hz (more than {st.max_contact_dt_ratio:g} of its period): "
                "reduce settings.step_length"
            )
    a = newmark_constants(dt)
    op = _operator(reduced, dt)
    n_red = reduced.n_dof
    surf = s.surface
    # vehicle
    Mv, Cv, Kv = vehicle.M, vehicle.C, vehicle.K
    Kv_hat = Kv + a[0] * Mv + a[1] * Cv
    Kv_band = _banded_cholesky(Kv_hat)
    wd = np.asarray(vehicle.wheel_dofs, dtype=np.int64)
    Gv = _vehicle_compliance(Kv_hat, wd)
    x0_w = x_front0 - np.asarray(vehicle.wheel_offsets, dtype=float)
    t: FloatArray = dt * np.arange(1, n_steps + 1, dtype=np.float64)
    xw = x0_w[:, None] + speed * t[None, :]
    r_w = wheel_irregularity(profile, xw, s, st.profile_taper)
    # initial static equilibrium on rigid ground (with the profile under the wheels)
    uv = _static_vehicle(vehicle, k, wheel_irregularity(profile, x0_w, s, st.profile_taper))
    F0 = np.asarray(vehicle.static_wheel_loads, dtype=float)
    # outputs
    xp = np.asarray(st.deck_points or _default_deck_points(s), dtype=float)
    if s.bridge is not None and len(xp):
        H = sp.csr_matrix(s.deck_interpolation(xp) @ reduced.T)
    else:
        H = sp.csr_matrix((0, n_red))
    cars = vehicle.carriages
    veh_dofs = []
    for c in cars:
        veh_dofs.append(c.bounce_dof)
        veh_dofs.append(c.pitch_dof if c.pitch_dof >= 0 else c.bounce_dof)
    veh_dofs_a = np.asarray(veh_dofs, dtype=np.int64)
    nw = len(wd)
    out_Q = np.zeros((nw, n_steps))
    out_du = np.zeros((H.shape[0], n_steps))
    out_da = np.zeros((H.shape[0], n_steps))
    out_va = np.zeros((len(veh_dofs_a), n_steps))
    out_q = np.zeros((len(reduced.modal_index), n_steps))
    out_it = np.zeros(n_steps, dtype=np.int64)
    z = np.zeros(n_red)
    t_kernel = time.perf_counter()
    F_end = run_kernel(  # type: ignore[call-arg]
        n_steps,
        dt,
        a,
        x0_w,
        float(speed),
        surf.x_start,
        surf.length,
        op.el_gen,
        *op.elements,
        op.el_res,
        *op.rows[:7],
        *op.lu,
        *op.rows[7:],
        np.ascontiguousarray(reduced.residual),
        *_csr_parts(Mv),
        *_csr_parts(Cv),
        Kv_band,
        Gv,
        wd,
        np.ascontiguousarray(vehicle.gravity_load, dtype=float),
        inv_k,
        st.contact.unilateral,
        st.contact.max_iterations,
        r_w,
        z,
        np.zeros(n_red),
        np.zeros(n_red),
        uv.copy(),
        np.zeros(len(uv)),
        np.zeros(len(uv)),
        F0.astype(float),
        H.indptr.astype(np.int64),
        H.indices.astype(np.int64),
        H.data,
        out_Q,
        out_du,
        out_da,
        veh_dofs_a,
        out_va,
        reduced.modal_index,
        out_q,
        out_it,
    )
    del F_end
    log.info("kernel %.3f s for %d steps", time.perf_counter() - t_kernel, n_steps)
    if np.any(out_it >= st.contact.max_iterations) and st.contact.unilateral:
        warnings.append(
            f"the contact state did not settle within {st.contact.max_iterations} iterations "
            f"in {int(np.sum(out_it >= st.contact.max_iterations))} steps"
        )
    pitch = np.array(
        [out_va[2 * i + 1] if c.pitch_dof >= 0 else np.zeros(n_steps) for i, c in enumerate(cars)]
    ).reshape(len(cars), n_steps)
    body = body_points(vehicle, out_va[0::2], pitch)
    return InteractionResult(
        t=t,
        x_front=np.asarray(x_front0 + speed * t, dtype=np.float64),
        speed=float(speed),
        wheel_forces=out_Q,
        static_wheel_loads=np.asarray(vehicle.static_wheel_loads, dtype=float),
        wheel_x=xw,
        body_acceleration=body,
        deck_points=xp,
        deck_displacement=out_du,
        deck_acceleration=out_da,
        modal_coordinates=out_q,
        modal_frequencies=reduced.frequencies,
        iterations=out_it,
        vehicle=vehicle,
        x_bridge=s.x_bridge,
        bridge_length=s.bridge.length if s.bridge is not None else 0.0,
        warnings=tuple(warnings),
    )


@dataclass(frozen=True, eq=False)
class _Operator:
    """Everything of the structure that depends on the time step only."""

    lu: tuple[npt.NDArray[np.generic], ...]
    rows: tuple[npt.NDArray[np.generic], ...]
    el_gen: IntArray
    elements: tuple[npt.NDArray[np.generic], ...]
    el_res: IntArray


def _split_lu(lu: spla.SuperLU) -> tuple[npt.NDArray[np.generic], ...]:
    """SuperLU factors as strictly triangular rows in envelope form and inverse diagonals
    (see :func:`solver.interaction._kernel._lu_solve`)."""
    out: list[npt.NDArray[np.generic]] = []
    for F, lower in ((lu.L, True), (lu.U, False)):
        F = sp.csr_matrix(F)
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
        out += [ptr, start, np.concatenate(vals) if vals else np.zeros(0), 1.0 / d]
    out += [lu.perm_r.astype(np.int64), lu.perm_c.astype(np.int64)]
    return tuple(out)


@lru_cache(maxsize=8)
def _operator(reduced: ReducedStructure, dt: float) -> _Operator:
    """Factorise ``K̂ = K + a0 M + a1 C`` and precompute the contact columns."""
    a = newmark_constants(dt)
    Kh = (reduced.K + a[0] * reduced.M + a[1] * reduced.C).tocsc()
    # natural order: the reduced DOFs are ordered along the track, so the factors keep
    # the band (a fill-reducing order spreads them)
    lu = spla.splu(Kh, permc_spec="NATURAL", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    parts = _split_lu(lu)
    surf = reduced.structure.surface
    T = reduced.T.tocsr()
    d = surf.dofs
    n_el = d.shape[0]
    rows = T[np.maximum(d, 0).ravel()]
    rows = sp.csr_matrix(rows.multiply((d.ravel() >= 0)[:, None]))
    rows.eliminate_zeros()
    gens: list[IntArray] = []
    for e in range(n_el):
        blk = rows[4 * e : 4 * e + 4]
        gens.append(np.unique(blk.indices).astype(np.int64))
    m = max(len(g) for g in gens)
    el_gen = -np.ones((n_el, m), dtype=np.int64)
    el_map = np.zeros((n_el, 4, m))
    for e, g in enumerate(gens):
        el_gen[e, : len(g)] = g
        el_map[e, :, : len(g)] = rows[4 * e : 4 * e + 4][:, g].toarray()
    el_res = np.where(d >= 0, reduced.residual_index[np.maximum(d, 0)], -1)
    contact_dofs = np.unique(el_gen[el_gen >= 0]).astype(np.int64)
    cols = truncated_columns(contact_dofs, COLUMN_TOLERANCE, *parts)
    sweep_rows = _structure_rows(reduced.M.tocsr(), reduced.C.tocsr(), parts)
    elements = element_vectors(el_gen, el_map, np.asarray(surf.length, dtype=float), *cols)
    return _Operator(parts, sweep_rows, el_gen, tuple(elements), el_res.astype(np.int64))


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


def _structure_rows(
    M: sp.csr_matrix, C: sp.csr_matrix, lu: tuple[npt.NDArray[np.generic], ...]
) -> tuple[npt.NDArray[np.generic], ...]:
    """The per-step structure data of the kernel in the layouts its sweeps want.

    Returns ``(Ei, Em, Ec, Op, Oi, Om, Oc, Lb, Lreg, Ub, Ureg)``:

    - the mass/damping product ``M tmp1 + C tmp2`` on the union pattern of M and C, row
      ``i`` being the right-hand side row the forward sweep needs at its row ``i``
      (``perm_r`` applied): the first ``ELL_WIDTH`` entries of each row in fixed-width
      arrays ``Ei`` (columns), ``Em``, ``Ec`` (values, zero-padded, padding pointing at
      column 0), the rest in an overflow CSR ``Op``, ``Oi``, ``Om``, ``Oc``;
    - the strictly triangular rows of L and U that reach at most ``SWEEP_BAND`` columns
      from the diagonal, as ``Lb[i, d-1] = L[i, i-d]``, ``Ub[i, d-1] = U[i, i+d]`` with
      flags ``Lreg``, ``Ureg``; the sweeps keep the last ``SWEEP_BAND`` results in
      registers for those rows, so each row waits for one multiply-add of the previous
      one; the other rows use the envelope storage of ``lu``.
    """
    Sp, Si, Mx, Cx = (np.asarray(a) for a in _merged_csr(M, C))
    Lp, Ls, Lx, _, Up, Us, Ux, _, perm_r, _ = (np.asarray(a) for a in lu)
    n = len(Sp) - 1
    order = np.empty(n, dtype=np.int64)
    order[np.asarray(perm_r, dtype=np.int64)] = np.arange(n)  # forward row i <- rhs row
    counts = np.diff(Sp)
    Ei = np.zeros((n, ELL_WIDTH), dtype=np.int64)
    Em = np.zeros((n, ELL_WIDTH))
    Ec = np.zeros((n, ELL_WIDTH))
    o_ptr = np.zeros(n + 1, dtype=np.int64)
    o_idx: list[npt.NDArray[np.generic]] = []
    o_m: list[npt.NDArray[np.generic]] = []
    o_c: list[npt.NDArray[np.generic]] = []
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

    def banded(
        ptr: npt.NDArray[np.generic],
        start: npt.NDArray[np.generic],
        vals: npt.NDArray[np.generic],
        lower: bool,
    ) -> tuple[FloatArray, npt.NDArray[np.bool_]]:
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

    Lb, Lreg = banded(Lp, Ls, Lx, True)
    Ub, Ureg = banded(Up, Us, Ux, False)
    return (
        Ei,
        Em,
        Ec,
        o_ptr,
        np.concatenate(o_idx).astype(np.int64),
        np.concatenate(o_m),
        np.concatenate(o_c),
        Lb,
        Lreg,
        Ub,
        Ureg,
    )


def _merged_csr(M: sp.csr_matrix, C: sp.csr_matrix) -> tuple[npt.NDArray[np.generic], ...]:
    """``(indptr, indices, M values, C values)`` on the union pattern of M and C."""
    S = sp.csr_matrix(abs(M) + abs(C))
    S.sort_indices()
    rows = np.repeat(np.arange(S.shape[0]), np.diff(S.indptr))
    mv = np.asarray(M[rows, S.indices]).ravel()
    cv = np.asarray(C[rows, S.indices]).ravel()
    return S.indptr.astype(np.int64), S.indices.astype(np.int64), mv, cv


def _csr_parts(A: npt.ArrayLike) -> tuple[npt.NDArray[np.generic], ...]:
    """``(indptr, indices, data)`` of a matrix in CSR, int64 indices."""
    S = sp.csr_matrix(A)
    return S.indptr.astype(np.int64), S.indices.astype(np.int64), S.data.astype(float)


def _taper(x: FloatArray, x_min: float, x_max: float, length: float) -> FloatArray:
    """Cosine ramp 0 → 1 over ``length`` [m] from each end of the modelled track, 0 off it."""
    if length <= 0:
        return ((x >= x_min) & (x <= x_max)).astype(float)
    u = np.clip(np.minimum(x - x_min, x_max - x) / length, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * u)


def _static_vehicle(vehicle: VehicleModel, k: FloatArray, r0: FloatArray) -> FloatArray:
    """Static state on rigid ground with contact springs ``k`` (rigid: wheels at ``r0``)."""
    K = np.array(vehicle.K, dtype=float)
    f = np.array(vehicle.gravity_load, dtype=float)
    wd = np.asarray(vehicle.wheel_dofs)
    rigid = np.isinf(k)
    for i, d in enumerate(wd):
        if not rigid[i]:
            K[d, d] += k[i]
            f[d] += k[i] * r0[i]
    free = np.setdiff1d(np.arange(len(f)), wd[rigid])
    u = np.zeros(len(f))
    u[wd[rigid]] = r0[rigid]
    u[free] = np.linalg.solve(
        K[np.ix_(free, free)], f[free] - K[np.ix_(free, wd[rigid])] @ r0[rigid]
    )
    return u
