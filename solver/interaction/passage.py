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

The steps of a passage live in their own modules: the Craig–Bampton reduction in
:mod:`solver.interaction.reduction`, the operator of one time step (factors, contact
columns, the train's banded factor) in :mod:`solver.interaction._operator`, and the numba
time loop in :mod:`solver.interaction._kernel`, which takes the named records of
:mod:`solver.interaction._kernel_inputs`.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp

from solver._threads import single_threaded_blas
from solver.interaction._kernel import run_kernel
from solver.interaction._kernel_inputs import (
    ContactSystem,
    Motion,
    Outputs,
    State,
    newmark_constants,
)
from solver.interaction._operator import (  # the operator's truncations, re-exported
    COLUMN_TOLERANCE as COLUMN_TOLERANCE,
)
from solver.interaction._operator import (
    VEHICLE_COUPLING_TOLERANCE as VEHICLE_COUPLING_TOLERANCE,
)
from solver.interaction._operator import step_operator, vehicle_step_operator
from solver.interaction.indices import car_body_acceleration, filter_settling_time
from solver.interaction.irregularity import Profile
from solver.interaction.reduction import ReducedStructure, reduce_structure
from solver.interaction.settings import InteractionSettings
from solver.interaction.track import Structure
from solver.interaction.vehicle import VehicleModel
from solver.limits import MAX_TIME_STEPS, WorkLimitError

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

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

#: The profile of a smooth rail as the kernel gets it: read-only, as a Profile's arrays are,
#: so that numba compiles the passage for one signature (a writable array is another type,
#: and another compilation of about 20 s on a first run).
_NO_PROFILE = np.zeros(0)
_NO_PROFILE.setflags(write=False)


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


def wheel_profile(profile: Profile | None, x: FloatArray) -> FloatArray:
    """Irregularity ``r`` [m] of ``profile`` (:class:`solver.interaction.irregularity.Profile`)
    at positions ``x`` [m] (0 outside the profile or without one)."""
    if profile is None:
        return np.zeros_like(x)
    px: FloatArray = np.asarray(profile.x, dtype=np.float64)
    pr: FloatArray = np.asarray(profile.r, dtype=np.float64)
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
    profile: Profile | None, x: FloatArray, structure: Structure, taper: float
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
    profile: Profile | None = None,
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
    _check_passage(s, speed, profile)
    dt = st.step_length / speed
    x_end = default_front_end(vehicle, s, speed) if x_front_end is None else x_front_end
    travel = x_end - x_front0
    if not travel / st.step_length <= MAX_TIME_STEPS:
        raise WorkLimitError(
            f"the passage of {travel:g} m at step_length = {st.step_length:g} m needs "
            f"{travel / st.step_length:.3g} time steps (limit {MAX_TIME_STEPS}): a longer "
            "step_length [m] or a shorter track"
        )
    n_steps = max(1, math.ceil(travel / st.step_length))
    k = st.contact.wheelset_stiffness(vehicle.static_wheel_loads)
    warnings = _contact_step_warnings(st, vehicle, k, dt)
    a = newmark_constants(dt)
    op = step_operator(reduced, dt)
    x0_w = x_front0 - np.asarray(vehicle.wheel_offsets, dtype=float)
    t: FloatArray = dt * np.arange(1, n_steps + 1, dtype=np.float64)
    px, pr = (profile.x, profile.r) if profile is not None else (_NO_PROFILE, _NO_PROFILE)
    motion = Motion(
        n_steps=n_steps,
        dt=dt,
        newmark=a,
        x_wheel0=x0_w,
        speed=float(speed),
        # the kernel interpolates the profile under each wheel at each step, with the
        # arithmetic of wheel_irregularity (np.interp and _taper)
        profile_x=np.asarray(px, dtype=np.float64),
        profile_r=np.asarray(pr, dtype=np.float64),
        profile_slope=np.diff(pr) / np.diff(px),
        taper=np.array([s.surface.x_min, s.surface.x_max, st.profile_taper], dtype=np.float64),
    )
    contact = ContactSystem(
        inv_stiffness=np.where(np.isinf(k), 0.0, 1.0 / k),
        unilateral=st.contact.unilateral,
        max_iterations=st.contact.max_iterations,
    )
    # initial static equilibrium on rigid ground (with the profile under the wheels)
    state = _initial_state(
        reduced, vehicle, k, wheel_irregularity(profile, x0_w, s, st.profile_taper)
    )
    xp = np.asarray(st.deck_points or _default_deck_points(s), dtype=float)
    out = _outputs(reduced, vehicle, tuple(float(x) for x in xp), n_steps)
    t_kernel = time.perf_counter()
    vop = vehicle_step_operator(vehicle, dt)
    run_kernel(motion, op.surface, op.structure, vop, contact, state, out)
    log.info("kernel %.3f s for %d steps", time.perf_counter() - t_kernel, n_steps)
    if np.any(out.iterations >= st.contact.max_iterations) and st.contact.unilateral:
        warnings.append(
            f"the contact state did not settle within {st.contact.max_iterations} iterations "
            f"in {int(np.sum(out.iterations >= st.contact.max_iterations))} steps"
        )
    return InteractionResult(
        t=t,
        x_front=np.asarray(x_front0 + speed * t, dtype=np.float64),
        speed=float(speed),
        wheel_forces=out.wheel_forces,
        static_wheel_loads=np.asarray(vehicle.static_wheel_loads, dtype=float),
        wheel_x=x0_w[:, None] + speed * t[None, :],
        body_acceleration=_body_acceleration(vehicle, out.vehicle_acceleration),
        deck_points=xp,
        deck_displacement=out.deck_displacement,
        deck_acceleration=out.deck_acceleration,
        modal_coordinates=out.modal_coordinates,
        modal_frequencies=reduced.frequencies,
        iterations=out.iterations,
        vehicle=vehicle,
        x_bridge=s.x_bridge,
        bridge_length=s.bridge.length if s.bridge is not None else 0.0,
        warnings=tuple(warnings),
    )


def _check_passage(structure: Structure, speed: float, profile: Profile | None) -> None:
    """Raise ValueError for a speed that is not positive or a profile that does not cover
    the modelled track."""
    s = structure
    if not (speed > 0 and math.isfinite(speed)):
        raise ValueError(f"speed = {speed!r}: expected a positive speed [m/s]")
    if profile is not None:
        px = np.asarray(profile.x)
        if px[0] > s.surface.x_min + 1e-6 or px[-1] < s.surface.x_max - 1e-6:
            raise ValueError(
                f"profile covers {px[0]:g}–{px[-1]:g} m but the modelled track needs "
                f"{s.surface.x_min:g}–{s.surface.x_max:g} m"
            )


def _contact_step_warnings(
    st: InteractionSettings, vehicle: VehicleModel, k: FloatArray, dt: float
) -> list[str]:
    """The step check against the contact frequency of an unsprung wheelset on its contact
    spring ``k`` [N/m], shape (n_wheels,): a warning when ``dt`` [s] exceeds
    ``st.max_contact_dt_ratio`` of its period."""
    warnings: list[str] = []
    if st.contact.kind != "rigid" and not vehicle.massless_wheels:
        f_c = float(np.max(np.sqrt(k / np.maximum(vehicle.wheel_masses, 1e-12)))) / (2 * math.pi)
        if dt > st.max_contact_dt_ratio / f_c:
            warnings.append(
                f"time step {dt * 1e3:.3g} ms is coarse for the contact frequency "
                f"{f_c:.0f} Hz (more than {st.max_contact_dt_ratio:g} of its period): "
                "reduce settings.step_length"
            )
    return warnings


def _initial_state(
    reduced: ReducedStructure, vehicle: VehicleModel, k: FloatArray, r0: FloatArray
) -> State:
    """The kernel's initial state: the structure at rest in its static position, the train
    in static equilibrium on rigid ground with contact springs ``k`` [N/m] on the
    irregularity ``r0`` [m] under its wheels (shapes (n_wheels,)), the static wheel loads as
    contact forces."""
    uv = _static_vehicle(vehicle, k, r0)
    F0 = np.asarray(vehicle.static_wheel_loads, dtype=float)
    n_red = reduced.n_dof
    return State(
        z=np.zeros(n_red),
        z_vel=np.zeros(n_red),
        z_acc=np.zeros(n_red),
        u=uv.copy(),
        u_vel=np.zeros(len(uv)),
        u_acc=np.zeros(len(uv)),
        forces=F0.astype(float),
    )


@lru_cache(maxsize=8)
def _deck_matrix(reduced: ReducedStructure, deck_points: tuple[float, ...]) -> sp.csr_matrix:
    """The deck displacement at ``deck_points`` [m from the bridge's left end] from the
    reduced coordinates, ``w = H z`` in CSR (kept for the structure's next passages)."""
    s = reduced.structure
    if s.bridge is not None and len(deck_points):
        return sp.csr_matrix(s.deck_interpolation(np.asarray(deck_points)) @ reduced.T)
    return sp.csr_matrix((0, reduced.n_dof))


def _outputs(
    reduced: ReducedStructure,
    vehicle: VehicleModel,
    deck_points: tuple[float, ...],
    n_steps: int,
) -> Outputs:
    """What the kernel records over ``n_steps`` steps: the deck at ``deck_points`` [m from
    the bridge's left end], the bounce and pitch of every car body (bounce twice for a car
    without pitch), the modal coordinates of the bridge component, zero-filled."""
    H = _deck_matrix(reduced, deck_points)
    veh_dofs = []
    for c in vehicle.carriages:
        veh_dofs.append(c.bounce_dof)
        veh_dofs.append(c.pitch_dof if c.pitch_dof >= 0 else c.bounce_dof)
    veh_dofs_a = np.asarray(veh_dofs, dtype=np.int64)
    nw = len(vehicle.wheel_dofs)
    return Outputs(
        deck_ptr=H.indptr.astype(np.int64),
        deck_col=H.indices.astype(np.int64),
        deck_val=H.data,
        vehicle_dofs=veh_dofs_a,
        modal_index=reduced.modal_index,
        wheel_forces=np.zeros((nw, n_steps)),
        deck_displacement=np.zeros((H.shape[0], n_steps)),
        deck_acceleration=np.zeros((H.shape[0], n_steps)),
        vehicle_acceleration=np.zeros((len(veh_dofs_a), n_steps)),
        modal_coordinates=np.zeros((len(reduced.modal_index), n_steps)),
        iterations=np.zeros(n_steps, dtype=np.int64),
    )


def _body_acceleration(vehicle: VehicleModel, out_va: FloatArray) -> FloatArray:
    """Car-body acceleration at centre, front and rear end, shape (n_carriages, 3, n_t)
    [m/s²], from the recorded bounce and pitch accelerations ``out_va``, shape
    (2 n_carriages, n_t) (:func:`_outputs`)."""
    cars = vehicle.carriages
    n_steps = out_va.shape[1]
    pitch = np.array(
        [out_va[2 * i + 1] if c.pitch_dof >= 0 else np.zeros(n_steps) for i, c in enumerate(cars)]
    ).reshape(len(cars), n_steps)
    return body_points(vehicle, out_va[0::2], pitch)


def _taper(x: FloatArray, x_min: float, x_max: float, length: float) -> FloatArray:
    """Cosine ramp 0 → 1 over ``length`` [m] from each end of the modelled track, 0 off it."""
    if length <= 0:
        return ((x >= x_min) & (x <= x_max)).astype(float)
    u = np.clip(np.minimum(x - x_min, x_max - x) / length, 0.0, 1.0)
    # the cosine only inside the ramps (a few per cent of the wheel positions of a passage);
    # at u = 0 and u = 1 the ramp is exactly 0 and 1
    out = (u >= 1.0).astype(float)
    ramp = (u > 0.0) & (u < 1.0)
    out[ramp] = 0.5 - 0.5 * np.cos(np.pi * u[ramp])
    return out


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
