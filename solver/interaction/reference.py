"""Reference passage: the full physical model integrated directly (slow, simple, independent).

Every step assembles ONE sparse system of structure + vehicle + the contact springs of the
active wheels, ``(K̂ + Σ_i k_i b_i b_iᵀ) u = r̂ + Σ_i k_i r_i b_i`` with
``b_i = [e_wheel; −N_rail(x_i)]``, factorises it with SuperLU and iterates the contact
state until no wheel changes (report 2.5: "iterations are performed within each time
step"). No modal reduction, no Schur complement, no precomputed columns: it shares with
:func:`solver.interaction.passage.simulate` only the input models, the Newmark constants and the
output definitions, which is what makes it a reference for the reduced model.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from solver.interaction.contact import ContactLaw
from solver.interaction.irregularity import Profile
from solver.interaction.passage import (
    InteractionResult,
    _default_deck_points,
    _static_vehicle,
    body_points,
    default_front_end,
    newmark_constants,
    wheel_irregularity,
)
from solver.interaction.track import Structure
from solver.interaction.vehicle import VehicleModel

__all__ = ["reference_simulate"]

FloatArray = npt.NDArray[np.float64]


def reference_simulate(
    structure: Structure,
    vehicle: VehicleModel,
    speed: float,
    profile: Profile | None = None,
    *,
    step_length: float = 0.0375,
    contact: ContactLaw | None = None,
    deck_points: tuple[float, ...] = (),
    x_front0: float = 0.0,
    x_front_end: float | None = None,
    profile_taper: float = 20.0,
    observer: Callable[[int, FloatArray, FloatArray, FloatArray], None] | None = None,
) -> InteractionResult:
    """Direct Newmark integration of the full physical model (see module docstring).

    Parameters are those of :func:`solver.interaction.passage.simulate`; rigid contact is not
    offered here (use a stiff ``ContactLaw(stiffness=...)``). ``observer(step, u, v,
    f_contact)`` is called after every step with the state of structure and vehicle
    stacked ``[structure; vehicle]`` and the contact forces on those DOFs (for energy
    checks).
    """
    law = contact or ContactLaw()
    if law.kind == "rigid":
        raise ValueError("contact.kind = 'rigid': the reference supports 'hertz' and 'bilateral'")
    s = structure
    dt = step_length / speed
    x_end = default_front_end(vehicle, s, speed) if x_front_end is None else x_front_end
    n_steps = max(1, math.ceil((x_end - x_front0) / step_length))
    a = newmark_constants(dt)
    ns, nv = s.n_dof, vehicle.n_dof
    n = ns + nv
    M = sp.block_diag([s.M, sp.csr_matrix(vehicle.M)], format="csr")
    C = sp.block_diag([s.C, sp.csr_matrix(vehicle.C)], format="csr")
    K = sp.block_diag([s.K, sp.csr_matrix(vehicle.K)], format="csr")
    Kh0 = (K + a[0] * M + a[1] * C).tocsr()
    grav = np.concatenate([np.zeros(ns), np.asarray(vehicle.gravity_load, dtype=float)])
    k = law.wheelset_stiffness(vehicle.static_wheel_loads)
    wd = ns + np.asarray(vehicle.wheel_dofs, dtype=np.int64)
    nw = len(wd)
    x0_w = x_front0 - np.asarray(vehicle.wheel_offsets, dtype=float)
    t = dt * np.arange(1, n_steps + 1, dtype=np.float64)
    xw = x0_w[:, None] + speed * t[None, :]
    r_w = wheel_irregularity(profile, xw, s, profile_taper)
    u = np.zeros(n)
    u[ns:] = _static_vehicle(vehicle, k, wheel_irregularity(profile, x0_w, s, profile_taper))
    v = np.zeros(n)
    acc = np.zeros(n)
    active = np.ones(nw, dtype=bool)
    xp = np.asarray(deck_points or _default_deck_points(s), dtype=float)
    H = s.deck_interpolation(xp) if (s.bridge is not None and len(xp)) else None
    cars = vehicle.carriages
    Q = np.zeros((nw, n_steps))
    du = np.zeros((len(xp) if H is not None else 0, n_steps))
    da = np.zeros_like(du)
    bounce = np.zeros((len(cars), n_steps))
    pitch = np.zeros((len(cars), n_steps))
    iters = np.zeros(n_steps, dtype=np.int64)
    for step in range(n_steps):
        rhs = grav + M @ (a[0] * u + a[2] * v + a[3] * acc) + C @ (a[1] * u + a[4] * v + a[5] * acc)
        bs: list[np.ndarray] = []
        for i in range(nw):
            dofs, N = s.surface.shape(float(xw[i, step]))
            b = np.zeros(n)
            b[wd[i]] = 1.0
            b[dofs] -= N
            bs.append(b)
        B = sp.csr_matrix(np.array(bs))
        it = 0
        while True:
            it += 1
            kk = np.where(active | (law.kind == "bilateral"), k, 0.0)
            A = (Kh0 + B.T @ sp.diags(kk) @ B).tocsc()
            u1 = spla.spsolve(A, rhs + B.T @ (kk * r_w[:, step]))
            delta = B @ u1 - r_w[:, step]
            if law.kind == "bilateral" or it >= law.max_iterations:
                break
            new = delta > 0.0
            if np.array_equal(new, active):
                break
            active = new
        F = np.where(active | (law.kind == "bilateral"), k * delta, 0.0)
        iters[step] = it
        a1 = a[0] * (u1 - u) - a[2] * v - a[3] * acc
        v = v + dt * ((1 - a[6]) * acc + a[6] * a1)
        acc = a1
        u = u1
        Q[:, step] = F
        if observer is not None:
            observer(step, u, v, -(B.T @ F))
        if H is not None:
            du[:, step] = H @ u[:ns]
            da[:, step] = H @ acc[:ns]
        for ic, c in enumerate(cars):
            bounce[ic, step] = acc[ns + c.bounce_dof]
            pitch[ic, step] = acc[ns + c.pitch_dof] if c.pitch_dof >= 0 else 0.0
    return InteractionResult(
        t=np.asarray(t, dtype=np.float64),
        x_front=np.asarray(x_front0 + speed * t, dtype=np.float64),
        speed=float(speed),
        wheel_forces=Q,
        static_wheel_loads=np.asarray(vehicle.static_wheel_loads, dtype=float),
        wheel_x=xw,
        body_acceleration=body_points(vehicle, bounce, pitch),
        deck_points=xp,
        deck_displacement=du,
        deck_acceleration=da,
        modal_coordinates=np.zeros((0, n_steps)),
        modal_frequencies=np.zeros(0),
        iterations=iters,
        vehicle=vehicle,
        x_bridge=s.x_bridge,
        bridge_length=s.bridge.length if s.bridge is not None else 0.0,
    )
