"""Validation of the train–track–bridge interaction solver (issue item 8)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from solver.interaction import vehicle as V  # noqa: N812
from solver.interaction.contact import ContactLaw, hertz_stiffness
from solver.interaction.irregularity import Profile
from solver.interaction.passage import InteractionSettings, reduce_structure, simulate
from solver.interaction.reference import reference_simulate
from solver.interaction.track import SlabTrack, build_structure
from solver.model.bridge import Bridge
from solver.model.trains import user_train
from solver.moving_force.direct import direct_moving_force
from solver.units import GRAVITY


def _sine_profile(x0: float, x1: float, amplitude: float, wavelength: float) -> Profile:
    x = np.linspace(x0, x1, int((x1 - x0) / 0.05) + 1)
    return Profile(x=x, r=amplitude * np.sin(2 * np.pi * x / wavelength))


@pytest.fixture(scope="module")
def short_case():  # type: ignore[no-untyped-def]
    """One 10-DOF car over a 20 m bridge on 80 m of slab track, 1 mm sine profile."""
    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    structure = build_structure(bridge, SlabTrack(), track_length=80.0)
    vehicle = V.carriage_10dof()
    profile = _sine_profile(-1.0, 81.0, 1e-3, 6.1)
    return structure, vehicle, profile


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def test_unreduced_kernel_equals_the_direct_reference(short_case) -> None:  # type: ignore[no-untyped-def]
    """Reference: the full physical FE model integrated directly (solver.interaction.reference,
    one sparse system per step). Without truncation (f_cut = inf) the reduced solver is an
    exact reformulation, so the two agree to round-off."""
    structure, vehicle, profile = short_case
    kw = {"x_front0": 0.0, "x_front_end": 60.0}
    ref = reference_simulate(structure, vehicle, 70.0, profile, step_length=0.075, **kw)
    red = reduce_structure(structure, math.inf)
    res = simulate(red, vehicle, 70.0, profile, InteractionSettings(step_length=0.075), **kw)
    assert _rel(res.wheel_forces, ref.wheel_forces) < 1e-7
    assert _rel(res.deck_displacement, ref.deck_displacement) < 1e-7
    assert _rel(res.body_acceleration, ref.body_acceleration) < 1e-6


def test_modal_model_within_two_percent_of_the_full_fe_reference(short_case) -> None:  # type: ignore[no-untyped-def]
    """Reference: the full physical-coordinate FE model with direct Newmark integration
    (solver.interaction.reference). The product model (bridge zone reduced to modes up to
    400 Hz plus residual flexibility) matches peak wheel–rail force, deck displacement
    and acceleration and car-body acceleration within 2 % (issue item 8)."""
    structure, vehicle, profile = short_case
    kw = {"x_front0": 0.0, "x_front_end": 60.0}
    ref = reference_simulate(structure, vehicle, 80.0, profile, **kw)
    red = reduce_structure(structure, 400.0)
    res = simulate(red, vehicle, 80.0, profile, **kw)
    assert len(red.frequencies) < 0.2 * np.count_nonzero(structure.component)
    for a, b in [
        (res.wheel_forces, ref.wheel_forces),
        (res.deck_displacement, ref.deck_displacement),
        (res.deck_acceleration, ref.deck_acceleration),
        (res.body_acceleration, ref.body_acceleration),
    ]:
        peak_a, peak_b = np.max(np.abs(a)), np.max(np.abs(b))
        assert abs(peak_a / peak_b - 1) < 0.02


def test_residual_flexibility_improves_the_truncated_contact_force(short_case) -> None:  # type: ignore[no-untyped-def]
    """Reference: the full FE model (solver.interaction.reference). With few modes
    (60 Hz) the static correction at the contact points brings the wheel–rail force on
    the bridge much closer to the reference than plain truncation."""
    structure, vehicle, profile = short_case
    kw = {"x_front0": 0.0, "x_front_end": 60.0}
    ref = reference_simulate(structure, vehicle, 80.0, profile, **kw)
    on_bridge = (ref.wheel_x > 31.0) & (ref.wheel_x < 49.0)
    errors = []
    for flag in (False, True):
        red = reduce_structure(structure, 60.0, residual_flexibility=flag)
        res = simulate(red, vehicle, 80.0, profile, **kw)
        err = np.abs(res.wheel_forces - ref.wheel_forces)[on_bridge].max()
        errors.append(err)
    assert errors[1] < 0.5 * errors[0]


def _sprung_mass_semi_analytical(L, EI, m, ms, ks, v, n_modes=20):  # type: ignore[no-untyped-def]
    """Sprung mass on a simply supported beam: sine modes + the mass's ODE, integrated
    with an adaptive Runge–Kutta method (DOP853) — independent of ttbi's FE and Newmark."""
    j = np.arange(1, n_modes + 1)
    omega = (j * np.pi / L) ** 2 * np.sqrt(EI / m)
    norm = np.sqrt(2.0 / (m * L))

    def rhs(t, y):  # type: ignore[no-untyped-def]
        q, qd, z, zd = y[:n_modes], y[n_modes : 2 * n_modes], y[-2], y[-1]
        phi = norm * np.sin(j * np.pi * v * t / L)
        wc = phi @ q
        F = ks * (z - wc)  # spring force on the beam, downward
        return np.concatenate([qd, -(omega**2) * q + phi * F, [zd, GRAVITY - F / ms]])

    y0 = np.zeros(2 * n_modes + 2)
    y0[-2] = ms * GRAVITY / ks
    T = L / v
    t = np.linspace(0, T, 401)
    sol = solve_ivp(rhs, (0, T), y0, method="DOP853", t_eval=t, rtol=1e-10, atol=1e-13)
    mid = norm * np.sin(j * np.pi / 2) @ sol.y[:n_modes]
    phi_t = norm * np.sin(np.outer(j, np.pi * v * t / L))
    wc = np.einsum("jt,jt->t", phi_t, sol.y[:n_modes])
    zdd = GRAVITY - ks * (sol.y[-2] - wc) / ms
    return t, mid, zdd


def test_sprung_mass_on_a_simply_supported_beam() -> None:
    """Reference: an independent semi-analytical modal solution (20 sine modes of the
    beam and the mass's equation, adaptive DOP853 integration). Data of the classic
    benchmark (Yang & Yau 1997): L = 25 m, EI = 2.87e9 N m², m = 2303 kg/m,
    m_s = 5750 kg, k_s = 1595 kN/m, 100 km/h. Mid-span deflection and sprung-mass
    acceleration agree within 0.2 % of their peaks."""
    L, EI, m, ms, ks, v = 25.0, 2.87e9, 2303.0, 5750.0, 1.595e6, 100 / 3.6
    t_ref, mid_ref, zdd_ref = _sprung_mass_semi_analytical(L, EI, m, ms, ks, v)
    bridge = Bridge.uniform([L], EI=EI, mass=m, damping=0.0, element_length=0.5)
    structure = build_structure(bridge, None)
    red = reduce_structure(structure, math.inf)
    veh = V.sprung_mass(ms, ks)
    st = InteractionSettings(step_length=0.01, contact=ContactLaw("rigid"), deck_points=(L / 2,))
    res = simulate(red, veh, v, None, st, x_front0=0.0, x_front_end=L)
    mid = np.interp(t_ref, res.t, res.deck_displacement[0])
    zdd = np.interp(t_ref, res.t, res.body_acceleration[0, 0])
    assert np.max(np.abs(mid - mid_ref)) < 0.002 * np.max(np.abs(mid_ref))
    assert np.max(np.abs(zdd - zdd_ref)[5:]) < 0.002 * np.max(np.abs(zdd_ref))


def test_stiff_light_vehicle_converges_to_the_moving_force_result() -> None:
    """Reference: the project's direct moving-force integration (solver.moving_force.direct). A
    quarter car with a stiff suspension and a vanishing mass relative to the bridge
    (smooth rail, rigid contact) loads the bridge like a constant moving force; the error
    falls as the vehicle's mass falls."""
    L, EI, m, v = 20.0, 2.4317e10, 15000.0, 60.0
    bridge = Bridge.uniform([L], EI=EI, mass=m, damping=0.02, element_length=0.5)
    structure = build_structure(bridge, None)
    red = reduce_structure(structure, math.inf)
    train = user_train("P", [0.0], [1.0])
    mf = direct_moving_force(bridge, train, v, 0.02 / v, [L / 2], tail_periods=0.0)
    keep = mf.t <= L / v
    errors = []
    for mass in (20000.0, 2000.0, 200.0):
        veh = V.quarter_car(0.9 * mass, 0.1 * mass, 1e3 * mass)
        P = mass * GRAVITY
        st = InteractionSettings(
            step_length=0.02, contact=ContactLaw("rigid"), deck_points=(L / 2,)
        )
        res = simulate(red, veh, v, None, st, x_front0=0.0, x_front_end=L)
        w = np.interp(mf.t[keep], res.t, res.deck_displacement[0]) / P
        ref = mf.displacement[0, keep]
        errors.append(np.max(np.abs(w - ref)) / np.max(np.abs(ref)))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.01


def test_time_step_convergence_is_second_order(short_case) -> None:  # type: ignore[no-untyped-def]
    """Reference: Richardson — Newmark's average-acceleration method is second order, so
    halving the step divides the deck-displacement difference by about 4."""
    structure, vehicle, profile = short_case
    red = reduce_structure(structure, 400.0)
    out = []
    for h in (0.15, 0.075, 0.0375):
        res = simulate(
            red,
            vehicle,
            80.0,
            profile,
            InteractionSettings(step_length=h),
            x_front0=0.0,
            x_front_end=60.0,
        )
        x = np.linspace(1.0, 59.0, 300)
        out.append(np.interp(x, res.x_front, res.deck_displacement[1]))
    e1 = np.max(np.abs(out[0] - out[1]))
    e2 = np.max(np.abs(out[1] - out[2]))
    assert 3.0 < e1 / e2 < 5.5


def test_contact_stiffness_from_hertz() -> None:
    """References: hand calculations of the linearised Hertz law at F0 = 85 kN.
    Classical (report eqs. 2.3–2.4, the default): C_H = 2 E (R_w R_r)^{1/4} / (3 (1 − ν²))
    with E = 210 GPa, ν = 0.3, R_w = 0.46 m, R_r = 0.30 m, and k = dF/dδ at F0 by a central
    difference of F = C_H δ^{3/2}: 1.36e9 N/m per wheel. Empirical: k = 3 F0^{1/3} / (2 G),
    G = 4.57e-8 R^-0.149: 1.29e9 N/m, 5.5 % softer."""
    C = 2 * 210e9 * (0.46 * 0.30) ** 0.25 / (3 * (1 - 0.3**2))
    d0 = (85e3 / C) ** (2 / 3)
    h = 1e-4 * d0
    k_fd = C * ((d0 + h) ** 1.5 - (d0 - h) ** 1.5) / (2 * h)
    assert hertz_stiffness(85e3, 0.46) == pytest.approx(k_fd, rel=1e-7)
    assert hertz_stiffness(85e3, 0.46) == pytest.approx(1.36e9, rel=0.01)
    G = 4.57e-8 * 0.46**-0.149
    k_emp = hertz_stiffness(85e3, 0.46, form="empirical")
    assert k_emp == pytest.approx(1.5 * 85e3 ** (1 / 3) / G)
    assert k_emp == pytest.approx(1.29e9, rel=0.01)
    assert k_emp / hertz_stiffness(85e3) == pytest.approx(1 - 0.055, abs=0.002)
    law = ContactLaw()
    assert law.wheelset_stiffness([170e3])[0] == pytest.approx(2 * hertz_stiffness(85e3))
    emp = ContactLaw(hertz="empirical")
    assert emp.wheelset_stiffness([170e3])[0] == pytest.approx(2 * k_emp)
    with pytest.raises(ValueError, match=r"contact\.hertz"):
        ContactLaw(hertz="Hertz")


def test_bad_inputs_are_named() -> None:
    """A too-short profile, a coarse step and bad settings give clear messages."""
    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    structure = build_structure(bridge, SlabTrack(), track_length=60.0)
    red = reduce_structure(structure, 200.0)
    veh = V.carriage_10dof()
    short = _sine_profile(0.0, 30.0, 1e-3, 5.0)
    with pytest.raises(ValueError, match="profile covers 0–30 m but the modelled track needs"):
        simulate(red, veh, 50.0, short)
    res = simulate(red, veh, 50.0, None, InteractionSettings(step_length=0.6), x_front_end=10.0)
    assert any("coarse for the contact frequency" in w for w in res.warnings)
    with pytest.raises(ValueError, match=r"settings\.step_length"):
        InteractionSettings(step_length=-1.0)
    with pytest.raises(ValueError, match=r"contact\.kind"):
        ContactLaw("glue")
    with pytest.raises(ValueError, match="speed"):
        simulate(red, veh, 0.0)


def test_energy_balance_without_damping() -> None:
    """Reference: the discrete energy identity of Newmark's average-acceleration method
    for an undamped linear block, ``E(n+1) − E(n) = ½ Δuᵀ (f(n) + f(n+1))``. Without any
    damping (bridge, pads, bed, suspensions) the energy of the structure and of the train
    changes only by the work of the contact forces and of gravity: no numerical
    dissipation or creation of energy, step by step, over a whole passage with moving
    contact points and a rough rail."""
    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.0)
    track = SlabTrack(pad_damping=0.0, bed_damping_ratio=0.0)
    structure = build_structure(bridge, track, track_length=60.0)
    car = V.carriage_10dof()
    veh = V.VehicleModel.from_matrices(
        "undamped car",
        car.M,
        np.zeros_like(car.C),
        car.K,
        car.dof_labels,
        car.wheel_dofs,
        car.wheel_offsets,
        rotational_dofs=[1, 3, 5],
        carriages=car.carriages,
    )
    assert np.abs(structure.C).max() == 0.0
    ns = structure.n_dof
    import scipy.sparse as sp

    M = sp.block_diag([structure.M, sp.csr_matrix(veh.M)]).tocsr()
    K = sp.block_diag([structure.K, sp.csr_matrix(veh.K)]).tocsr()
    g = np.concatenate([np.zeros(ns), veh.gravity_load])
    rows: list[tuple[float, float]] = []
    state: dict[str, np.ndarray] = {}

    def observe(step: int, u: np.ndarray, v: np.ndarray, f: np.ndarray) -> None:
        energy = 0.5 * v @ (M @ v) + 0.5 * u @ (K @ u)
        f_all = f + g
        if state:
            work = 0.5 * (u - state["u"]) @ (f_all + state["f"])
            rows.append((energy - state["E"], work))
        state.update(u=u.copy(), f=f_all.copy(), E=energy)

    reference_simulate(
        structure,
        veh,
        70.0,
        _sine_profile(-1, 61, 1e-3, 4.3),
        step_length=0.075,
        contact=ContactLaw("bilateral"),
        x_front0=0.0,
        x_front_end=50.0,
        observer=observe,
    )
    d = np.array(rows)
    scale = np.max(np.abs(d[:, 1]))
    assert np.max(np.abs(d[:, 0] - d[:, 1])) < 1e-8 * scale
    assert np.max(np.abs(np.cumsum(d[:, 0] - d[:, 1]))) < 1e-7 * np.sum(np.abs(d[:, 1]))


def test_smooth_and_irregular_rails_run_one_compiled_passage() -> None:
    """A passage on a smooth rail (no profile) gives the compiled kernel the same argument
    types as one on an irregular rail (a Profile's read-only arrays): numba compiles a
    signature once (a writable empty profile was another, about 20 s on a first run).
    Reference: the dispatcher's signatures in this process after the irregular passage and
    after the smooth one (whatever other tests of the process compiled before)."""
    from solver.interaction._kernel import run_kernel

    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    structure = build_structure(bridge, SlabTrack(), track_length=60.0)
    reduced = reduce_structure(structure, 400.0)
    settings = InteractionSettings(step_length=0.2)
    signatures = []
    for profile in (_sine_profile(-1.0, 61.0, 1e-3, 6.1), None):
        simulate(
            reduced, V.carriage_10dof(), 70.0, profile, settings, x_front0=0.0, x_front_end=20.0
        )
        signatures.append(set(run_kernel.signatures))
    assert signatures[1] == signatures[0], signatures[1] - signatures[0]
