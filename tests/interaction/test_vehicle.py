"""Tests of solver.interaction.vehicle: multibody vehicles (report §2.1, eurocode-facts §1.2)."""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable

import numpy as np
import pytest
import scipy.linalg

from solver.interaction.vehicle import (
    HSLM_VEHICLE_RULES,
    HSLM_VEHICLE_TABLE,
    REPORT_TABLE_2_1,
    CarProperties,
    CarriageInfo,
    CarriageParameters,
    HSLMVehicleProperties,
    HSLMVehicleRules,
    VehicleModel,
    bounce_damping_ratios,
    carriage_10dof,
    conventional_train,
    hslm_a_vehicle,
    hslm_vehicle_properties,
    moving_mass,
    quarter_car,
    sprung_mass,
)
from solver.model.trains import HSLM_A_TABLE, hslm_a
from solver.units import GRAVITY

NUMBERS = sorted(HSLM_A_TABLE)
TWO_PI = 2.0 * math.pi


def two_dof_chain(m1: float, m2: float, k1: float, k2: float) -> tuple[float, float]:
    """Frequencies [Hz] of m1 on k1 over m2 on k2 to ground (closed form of the 2x2 problem).

    Roots in ω² of m1 m2 ω⁴ − (m1 (k1 + k2) + m2 k1) ω² + k1 k2 = 0.
    """
    a = m1 * m2
    b = m1 * (k1 + k2) + m2 * k1
    c = k1 * k2
    disc = math.sqrt(b * b - 4 * a * c)
    lo, hi = (b - disc) / (2 * a), (b + disc) / (2 * a)
    return math.sqrt(lo) / TWO_PI, math.sqrt(hi) / TWO_PI


@functools.cache
def hslm(number: int) -> VehicleModel:
    """The default HSLM-A multibody train, built once per test session (it is immutable)."""
    return hslm_a_vehicle(number)


def contains(freqs: np.ndarray, f: float, rtol: float) -> bool:
    return bool(np.any(np.isclose(freqs, f, rtol=rtol, atol=0.0)))


def group(label: str) -> str:
    """Kinetic-energy group of a DOF label (module convention of solver.interaction.vehicle)."""
    if label.startswith("wheel-"):
        return "wheel"
    part = "body" if ".body." in label else "bogie"
    return f"{part} {'pitch' if label.endswith('.theta') else 'bounce'}"


GROUPS = ("body bounce", "body pitch", "bogie bounce", "bogie pitch")


def dominant_groups(model: VehicleModel) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies on clamped wheels and the index into GROUPS of each mode's largest
    kinetic-energy share (M is diagonal)."""
    modes = model.modes()
    labels = np.array([group(s) for s in model.dof_labels])
    energy = modes.shapes**2 * np.diag(model.M)[:, None]
    shares = np.array([energy[labels == g].sum(axis=0) for g in GROUPS])
    return modes.frequencies, shares.argmax(axis=0)


# =========================================================================== 10-DOF carriage


def test_carriage_10dof_matrices_symmetric_total_mass_and_dof_order() -> None:
    """Invariants: symmetric M, C, K; M = diag(mc, Ic, mb, Ib, mb, Ib, mw × 4) in the order of
    the docstring; total mass mc + 2 mb + 4 mw; the free vehicle's K has 10 DOFs − 6 springs
    = 4 zero modes: rigid bounce and pitch of the whole car, and each bogie pitching with its
    wheelsets (no spring stretched)."""
    p = CarriageParameters()
    v = carriage_10dof(p)
    assert v.n_dof == 10 and v.n_wheels == 4
    for A in (v.M, v.C, v.K):
        np.testing.assert_array_equal(A, A.T)
    np.testing.assert_array_equal(
        np.diag(v.M), [p.mc, p.Ic, p.mb, p.Ib, p.mb, p.Ib, p.mw, p.mw, p.mw, p.mw]
    )
    assert v.dof_labels[:2] == ("carriage.body.z", "carriage.body.theta")
    np.testing.assert_array_equal(v.wheel_dofs, [6, 7, 8, 9])
    assert v.total_mass == pytest.approx(p.mc + 2 * p.mb + 4 * p.mw, rel=1e-14)
    eig = np.linalg.eigvalsh(v.K)
    # 1e-9 relative: round-off of the zero eigenvalues
    assert np.sum(np.abs(eig) < 1e-9 * eig.max()) == 4
    # rigid translation of all bounce DOFs and rigid rotation are in the null space of K
    t = np.array([1, 0, 1, 0, 1, 0, 1, 1, 1, 1], dtype=float)
    np.testing.assert_allclose(v.K @ t, 0.0, atol=1e-9 * eig.max())
    x = np.array([8.5, 0, 1.5, 0, 15.5, 0, 0, 3, 14, 17])  # positions of the bounce points
    r = np.where(t == 1, 8.5 - x, 1.0)  # z = (x_c − x)·θ, pitch DOFs θ = 1
    np.testing.assert_allclose(v.K @ r, 0.0, atol=1e-9 * eig.max())


def test_carriage_10dof_frequencies_equal_decoupled_closed_forms() -> None:
    """Closed forms by symmetry of a symmetric car on clamped wheels: the symmetric bounce
    subsystem is the 2-DOF chain (mc/2 on ks over mb on 2 kp), the antisymmetric pitch
    subsystem the chain (Ic/(2 lc²) on ks over mb on 2 kp), and each bogie pitch is
    √(2 kp lb²/Ib)/2π (the secondary acts at the bogie centre)."""
    p = CarriageParameters()
    f = carriage_10dof(p).frequencies()
    lc, lb = p.bogie_distance / 2, p.wheelbase / 2
    expected = sorted(
        [
            *two_dof_chain(p.mc / 2, p.mb, p.ks, 2 * p.kp),
            *two_dof_chain(p.Ic / (2 * lc**2), p.mb, p.ks, 2 * p.kp),
            *[math.sqrt(2 * p.kp * lb**2 / p.Ib) / TWO_PI] * 2,
        ]
    )
    np.testing.assert_allclose(f, expected, rtol=1e-10)  # exact decoupling: round-off only


def test_carriage_10dof_stiff_primary_limit() -> None:
    """Closed form of the rigid-bogie limit (kp → ∞): body bounce √(2 ks/mc)/2π and body
    pitch √(2 ks lc²/Ic)/2π."""
    p = dataclasses.replace(CarriageParameters(), kp=1e13)
    f = carriage_10dof(p).frequencies()
    lc = p.bogie_distance / 2
    # kp/ks ≈ 1.5e7: the series flexibility of the primary shifts f by ~ks/(4 kp) ≈ 2e-8
    np.testing.assert_allclose(f[0], math.sqrt(2 * p.ks / p.mc) / TWO_PI, rtol=1e-6)
    np.testing.assert_allclose(f[1], math.sqrt(2 * p.ks * lc**2 / p.Ic) / TWO_PI, rtol=1e-6)


def test_carriage_10dof_massless_body_limit() -> None:
    """Closed form of the massless-body limit: the body (2 DOFs on 2 springs) follows the
    bogies freely, so each bogie bounces at √(2 kp/mb)/2π and pitches at √(2 kp lb²/Ib)/2π."""
    p = dataclasses.replace(CarriageParameters(), mc=1e-4, Ic=1e-2)
    f = carriage_10dof(p).frequencies()
    lb = p.wheelbase / 2
    bounce = math.sqrt(2 * p.kp / p.mb) / TWO_PI
    pitch = math.sqrt(2 * p.kp * lb**2 / p.Ib) / TWO_PI
    # mc/mb ≈ 3e-8: the residual body inertia shifts the bogie modes by that order
    np.testing.assert_allclose(f[:4], sorted([bounce, bounce, pitch, pitch]), rtol=1e-6)
    assert f[4] > 100 * pitch  # the two body modes have moved far above


def test_carriage_10dof_static_loads_and_static_state() -> None:
    """Statics of a symmetric car (equilibrium by hand): four equal wheel loads that sum to
    the weight; on contact springs kc the wheels sink Q/kc, the bogies a further
    (mb + mc/2) g/(2 kp) and the body a further (mc/2) g/ks, with no pitch."""
    p = CarriageParameters()
    v = carriage_10dof(p)
    W = (p.mc + 2 * p.mb + 4 * p.mw) * GRAVITY
    np.testing.assert_allclose(v.static_wheel_loads, W / 4, rtol=1e-12)
    assert np.sum(v.static_wheel_loads) == pytest.approx(v.total_mass * GRAVITY, rel=1e-12)
    kc = 1.2e9
    u = v.static_state(kc)
    zw = W / 4 / kc
    zb = zw + (p.mb + p.mc / 2) * GRAVITY / (2 * p.kp)
    zc = zb + p.mc / 2 * GRAVITY / p.ks
    np.testing.assert_allclose(u[v.wheel_dofs], zw, rtol=1e-10)
    np.testing.assert_allclose(u[[2, 4]], zb, rtol=1e-10)
    assert u[0] == pytest.approx(zc, rel=1e-10)
    np.testing.assert_allclose(u[[1, 3, 5]], 0.0, atol=1e-12)
    per_wheel = v.static_state(np.full(4, kc))
    np.testing.assert_array_equal(per_wheel, u)


def test_carriage_info_and_to_train() -> None:
    """Geometry of report §2.1's 10-DOF car: wheels at 0, 2lb, 2lc, 2lc + 2lb; body centre
    lc + lb; end lever arms ±body_length/2; to_train gives the moving-force train."""
    p = CarriageParameters(bogie_distance=17.5, wheelbase=2.5, body_length=24.0)
    v = carriage_10dof(p, name="coach")
    np.testing.assert_array_equal(v.wheel_offsets, [0.0, 2.5, 17.5, 20.0])
    (car,) = v.carriages
    assert car.name == "coach" and car.kind == "conventional"
    assert (car.bounce_dof, car.pitch_dof) == (0, 1)
    assert car.centre_offset == 10.0 and car.end_lever_arms == (12.0, 12.0)
    assert car.length == 24.0 and car.wheel_indices == (0, 1, 2, 3)
    train = v.to_train()
    np.testing.assert_array_equal(train.positions, v.wheel_offsets)
    np.testing.assert_array_equal(train.loads, v.static_wheel_loads)
    assert train.name == "coach"


def test_modes_are_mass_normalised() -> None:
    """Invariant: Φᵀ M Φ = I and Φᵀ K Φ = diag(ω²), on clamped wheels and on contact
    springs."""
    v = carriage_10dof()
    for kc in (None, 1.5e9):
        m = v.modes(kc)
        K = v.K if kc is None else v.K + np.diag(np.isin(np.arange(10), v.wheel_dofs) * kc)
        phi = m.shapes
        np.testing.assert_allclose(phi.T @ v.M @ phi, np.eye(phi.shape[1]), atol=1e-10)
        w2 = (TWO_PI * m.frequencies) ** 2
        np.testing.assert_allclose(phi.T @ K @ phi, np.diag(w2), atol=1e-8 * w2.max())
    assert v.frequencies(1.5e9).shape == (10,)
    assert v.frequencies().shape == (6,)


# =========================================================================== conventional


def test_conventional_train_block_diagonal_and_continuous_offsets() -> None:
    """Report §2.1: carriages of a conventional train do not interact, so M, C, K are block
    diagonal, the spectrum is the union of the cars' spectra, and the wheel offsets run on
    across the gaps."""
    a = CarriageParameters()
    b = CarriageParameters(mc=40e3, Ic=1.5e6, bogie_distance=17.5, wheelbase=2.5, body_length=24)
    t = conventional_train([a, b, a], gaps=[3.0, 4.5])
    assert t.n_dof == 30 and t.n_wheels == 12
    for k, cp in enumerate((a, b, a)):
        blk = slice(10 * k, 10 * k + 10)
        single = carriage_10dof(cp)
        np.testing.assert_array_equal(t.K[blk, blk], single.K)
        np.testing.assert_array_equal(t.M[blk, blk], single.M)
        np.testing.assert_array_equal(t.C[blk, blk], single.C)
    mask = np.kron(np.eye(3), np.ones((10, 10))) == 0
    assert not np.any(t.K[mask]) and not np.any(t.C[mask]) and not np.any(t.M[mask])
    expected = [0, 3, 14, 17, 20, 22.5, 37.5, 40, 44.5, 47.5, 58.5, 61.5]
    np.testing.assert_allclose(t.wheel_offsets, expected, rtol=0, atol=1e-12)
    union = np.sort(np.concatenate([carriage_10dof(c).frequencies() for c in (a, b, a)]))
    np.testing.assert_allclose(t.frequencies(), union, rtol=1e-10)
    assert [c.name for c in t.carriages] == ["car-1", "car-2", "car-3"]
    assert t.carriages[1].wheel_indices == (4, 5, 6, 7)
    assert t.carriages[2].centre_offset == pytest.approx(44.5 + 8.5)
    same_gap = conventional_train([a, a], gaps=3.0)
    np.testing.assert_allclose(same_gap.wheel_offsets[4:], [20, 23, 34, 37])


# =========================================================================== HSLM-A


@pytest.mark.parametrize("number", NUMBERS)
def test_hslm_a_vehicle_axles_match_train_layout(number: int) -> None:
    """eurocode-facts §1.2 / EN 1991-2 Table 6.3: the multibody HSLM-A wheelsets coincide with
    solver.model.trains.hslm_a (2N + 14 axles); 36 + 6N DOFs; N + 4 car bodies."""
    p = HSLM_A_TABLE[number]
    v = hslm(number)
    train = hslm_a(number)
    assert v.n_wheels == train.n_axles == 2 * p.N + 14
    assert v.n_dof == 36 + 6 * p.N
    # positions are built from the same exact decimals; 1e-9 m allows float round-off only
    np.testing.assert_allclose(v.wheel_offsets, train.positions, rtol=0, atol=1e-9)
    kinds = [c.kind for c in v.carriages]
    assert kinds == ["power", "side", *["central"] * p.N, "side", "power"]
    assert v.coach_length == p.D


@pytest.mark.parametrize("number", NUMBERS)
def test_hslm_a_vehicle_static_wheel_loads_equal_axle_loads(number: int) -> None:
    """EN 1991-2 Table 6.3 axle load P on every axle, from the static equilibrium of the
    multibody train on rigid support (report §2.1: car-body masses set to give P); the loads
    sum to the total weight."""
    v = hslm(number)
    # exact in exact arithmetic (mass rules); the linear solve adds round-off only
    np.testing.assert_allclose(v.static_wheel_loads, hslm_a(number).loads, rtol=1e-10)
    assert np.sum(v.static_wheel_loads) == pytest.approx(v.total_mass * GRAVITY, rel=1e-12)
    train = v.to_train()
    np.testing.assert_allclose(train.loads, hslm_a(number).loads, rtol=1e-10)


def test_hslm_a_static_state_is_level() -> None:
    """Equilibrium by hand: with P on every axle, every bogie carries the same load through
    the same springs, so on equal contact springs all bodies and bogies settle without pitch
    and the articulation couplings kcc stay unstretched."""
    v = hslm(1)
    u = v.static_state(1.5e9)
    pitch = np.array([s.endswith(".theta") for s in v.dof_labels])
    body_z = np.array([s.endswith(".body.z") for s in v.dof_labels])
    assert np.max(np.abs(u[pitch])) < 1e-12
    np.testing.assert_allclose(u[body_z], u[body_z][0], rtol=1e-9)


def test_hslm_a_geometry_of_carriages() -> None:
    """eurocode-facts §1.2 geometry: power body 20.525 m centred 8.5 m behind the first axle;
    side car from coupling point (18.7625 m) to the first Jacobs centre (+D); central car k
    centred at 18.7625 + (k + 1/2) D with lever arms D/2; the trailing half mirrors it."""
    p = HSLM_A_TABLE[1]
    v = hslm(1)
    cars = {c.name: c for c in v.carriages}
    c0 = 18.7625
    assert cars["power-1"].centre_offset == 8.5
    assert cars["power-1"].end_lever_arms == (10.2625, 10.2625)
    side = cars["side-1"]
    assert side.length == p.D
    assert sum(side.end_lever_arms) == pytest.approx(p.D, rel=1e-14)
    assert side.centre_offset - side.end_lever_arms[0] == pytest.approx(c0, rel=1e-14)
    for k in (1, 7, p.N):
        car = cars[f"central-{k}"]
        assert car.centre_offset == pytest.approx(c0 + (k + 0.5) * p.D, rel=1e-14)
        assert car.end_lever_arms == (p.D / 2, p.D / 2)
        offsets = v.wheel_offsets[list(car.wheel_indices)]
        np.testing.assert_allclose(
            offsets,
            car.centre_offset + np.array([-p.D - p.d, -p.D + p.d, p.D - p.d, p.D + p.d]) / 2,
        )
    rear = cars["side-2"]
    total = v.wheel_offsets[-1]
    assert rear.centre_offset == pytest.approx(total - side.centre_offset, rel=1e-14)
    assert rear.end_lever_arms == pytest.approx(side.end_lever_arms[::-1], rel=1e-12)
    assert cars["power-2"].centre_offset == pytest.approx(total - 8.5, rel=1e-14)


def test_hslm_derivation_reproduces_table_2_1() -> None:
    """Report Table 2.1 (A1 and A10 columns) from ttbi's rules: mc_central = 2 (P/g − mw) − mb,
    mc_side = 1.5 mc_central, mc_power = 2 mc_central within 1 % (found: < 0.02 %, Table 2.1
    rounds to 10 kg); Ic, mb, Ib, mw, kp exactly (anchors of the rules)."""
    t = REPORT_TABLE_2_1
    for col, number in enumerate(t.numbers):
        props = HSLM_VEHICLE_TABLE[number]
        for kind, mc_pair, ic_pair in (
            ("central", t.mc_central, t.Ic_central),
            ("side", t.mc_side, t.Ic_side),
            ("power", t.mc_power, t.Ic_power),
        ):
            car = getattr(props, kind)
            assert car.mc == pytest.approx(mc_pair[col], rel=2e-4)  # Table 2.1 rounding
            assert car.Ic == pytest.approx(ic_pair[col], rel=1e-12)
            assert car.mb == t.mb and car.mw == t.mw and car.kp == t.kp[col]
        assert props.central.Ib == t.Ib and props.power.Ib == t.Ib_power
        assert props.provenance["Ic"].startswith("Table 2.1 of the report")


@pytest.mark.parametrize("number", NUMBERS)
def test_hslm_properties_lie_between_a1_and_a10(number: int) -> None:
    """Report §2.1: "the properties for the remaining trains lie in between these values"
    (for the car-body inertias, which follow the coach length D, and for kp)."""
    props = HSLM_VEHICLE_TABLE[number]
    t = REPORT_TABLE_2_1
    for kind, pair in (("central", t.Ic_central), ("side", t.Ic_side)):
        Ic = getattr(props, kind).Ic
        assert min(pair) * (1 - 1e-12) <= Ic <= max(pair) * (1 + 1e-12)
    assert min(t.kp) <= props.central.kp <= max(t.kp)
    assert props.side.mc == pytest.approx(1.5 * props.central.mc, rel=1e-14)
    assert props.power.mc == pytest.approx(2.0 * props.central.mc, rel=1e-14)
    # one ks for all car types (report §2.1: same suspension for all carriages)
    assert props.side.ks == pytest.approx(props.central.ks, rel=1e-12)
    assert props.power.ks == pytest.approx(props.central.ks, rel=1e-12)


@pytest.mark.parametrize("number", NUMBERS)
def test_hslm_frequency_targets(number: int) -> None:
    """Report §2.1 targets on clamped wheels: car-body bounce 0.7 Hz (exact: uniform bounce of
    identical bogie quarter-models, the closed form that sets ks), car-body pitch ≈ 1 Hz,
    bogie bounce ≈ 5 Hz, bogie pitch 7–8 Hz."""
    v = hslm(number)
    props = HSLM_VEHICLE_TABLE[number]
    f, dom = dominant_groups(v)
    assert f[0] == pytest.approx(0.7, rel=1e-9)  # lowest mode = the 0.7 Hz target
    c = props.central
    assert two_dof_chain(c.mc, c.mb, c.ks, 2 * c.kp)[0] == pytest.approx(0.7, rel=1e-12)
    body = f[dom <= 1]
    suspension = body[body < 3.0]
    # body modes on the suspension span 0.7 Hz (bounce) to ≈ 1.1 Hz (alternating pitch)
    assert suspension.min() == pytest.approx(0.7, rel=1e-9) and suspension.max() < 1.2
    assert np.all(body[body >= 3.0] > 10.0)  # the rest are articulation (kcc) modes
    assert suspension.size == 2 * len(v.carriages) - (len(v.carriages) - 3)
    bogie_bounce = f[dom == 2]
    bogie_pitch = f[dom == 3]
    assert np.all((bogie_bounce > 4.9) & (bogie_bounce < 5.2))  # "≈ 5 Hz": 4.95–5.16 found
    assert np.all((bogie_pitch > 7.0) & (bogie_pitch < 8.0))
    # the independent power car: bounce 0.7 Hz and pitch ≈ 1 Hz (0.988–0.989 found)
    power = carriage_10dof(
        CarriageParameters(**dataclasses.asdict(props.power)), name="power"
    ).frequencies()
    assert power[0] == pytest.approx(0.7, rel=1e-9)
    assert 0.95 < power[1] < 1.05
    assert contains(f, power[1], rtol=1e-9)  # the power cars are not coupled to the train


def test_hslm_kcc_changes_only_articulation_modes() -> None:
    """Model property: kcc joins body ends that the static load leaves level, so static wheel
    loads and the 0.7 Hz bounce do not depend on kcc, the other suspension modes hardly, while
    the articulation modes rise as √kcc (a stiffer coupling scales them by ≈ √10)."""
    base = HSLM_VEHICLE_TABLE[1]
    stiff = dataclasses.replace(base, kcc=10 * base.kcc)
    v1, v2 = hslm_a_vehicle(1, properties=base), hslm_a_vehicle(1, properties=stiff)
    np.testing.assert_allclose(v1.static_wheel_loads, v2.static_wheel_loads, rtol=1e-10)
    f1, f2 = v1.frequencies(), v2.frequencies()
    assert f2[0] == pytest.approx(0.7, rel=1e-9)
    low = f1 < 12.0  # suspension modes: kcc is ~150 × ks, so they barely feel kcc (1.1e-4 found)
    np.testing.assert_allclose(f2[low], f1[low], rtol=1e-3)
    # articulation modes are not pure √kcc modes (bogies take part): ratio within 10 % of √10
    assert f2[-1] / f1[-1] == pytest.approx(math.sqrt(10), rel=0.1)


def test_hslm_properties_override_and_provenance() -> None:
    """The module-level data can be read and overridden: a modified rule changes the derived
    ks; every field has a provenance string marked Table 2.1 or derived by ttbi."""
    rules = dataclasses.replace(HSLM_VEHICLE_RULES, body_bounce_frequency=0.8)
    props = hslm_vehicle_properties(3, rules=rules)
    v = hslm_a_vehicle(3, properties=props)
    assert v.frequencies()[0] == pytest.approx(0.8, rel=1e-9)
    assert props.central.ks > HSLM_VEHICLE_TABLE[3].central.ks
    for key in ("mc", "Ic", "mb", "Ib", "mw", "kp", "cp", "ks", "cs", "kcc", "side_cg_fraction"):
        text = props.provenance[key]
        assert "Table 2.1 of the report" in text or "derived by ttbi" in text
    assert props.provenance["mc"].startswith("derived by ttbi")
    assert props.provenance["mb"].startswith("Table 2.1 of the report")
    # trailer bogie inertia follows d² (A2: d = 3.5 m) unless the rule is switched off
    assert HSLM_VEHICLE_TABLE[2].central.Ib == pytest.approx(1240 * (3.5 / 2) ** 2)
    off = hslm_vehicle_properties(2, rules=HSLMVehicleRules(scale_bogie_inertia=False))
    assert off.central.Ib == 1240.0


def _clamped_state_space(v: VehicleModel) -> tuple[np.ndarray, np.ndarray]:
    """State matrix of the train on clamped wheels and the free DOFs."""
    free = np.setdiff1d(np.arange(v.n_dof), v.wheel_dofs)
    M, C, K = (A[np.ix_(free, free)] for A in (v.M, v.C, v.K))
    n = free.size
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -np.linalg.solve(M, K)
    A[n:, n:] = -np.linalg.solve(M, C)
    return A, free


def test_hslm_element_damping_definition_unchanged() -> None:
    """The element definition (default) is the single-stage rule cp = 2 ζp √(kp mb/2),
    cs = 2 ζs √(ks m1) by hand (m1 = mc_central per bogie for every car type)."""
    assert HSLM_VEHICLE_RULES.damping_definition == "element"
    for number in NUMBERS:
        for car in ("central", "side", "power"):
            c = getattr(HSLM_VEHICLE_TABLE[number], car)
            m1 = HSLM_VEHICLE_TABLE[number].central.mc
            assert c.cp == pytest.approx(2 * 0.20 * math.sqrt(c.kp * c.mb / 2), rel=1e-14)
            assert c.cs == pytest.approx(2 * 0.15 * math.sqrt(c.ks * m1), rel=1e-12)
    assert HSLM_VEHICLE_TABLE[1].central.cp == pytest.approx(19799.0, abs=1.0)
    assert HSLM_VEHICLE_TABLE[1].central.cs == pytest.approx(39873.0, abs=1.0)


@pytest.mark.parametrize(("number", "zeta_p"), [(1, 0.30), (1, 0.45), (10, 0.45)])
def test_hslm_modal_damping_definition_reaches_the_modal_ratios(number: int, zeta_p: float) -> None:
    """damping_definition = "modal" tunes cp, cs on the two-mass uniform-bounce model.
    Independent references, on the whole assembled train (clamped wheels): (1)
    scipy.linalg.eig of its state matrix — the 0.7 Hz mode has ζs = 0.15 and the in-phase
    bogie bounce mode ζp; (2) a free-decay simulation by the exact matrix exponential from
    a uniform body displacement, whose logarithmic decrement δ = 2π ζ / √(1 − ζ²) after the
    bogie mode has died out gives ζs."""
    rules = dataclasses.replace(HSLM_VEHICLE_RULES, damping_definition="modal", zeta_primary=zeta_p)
    props = hslm_vehicle_properties(number, rules=rules)
    c = props.central
    assert bounce_damping_ratios(c.mc, c.mb, c.kp, c.ks, c.cp, c.cs) == pytest.approx(
        (0.15, zeta_p), abs=1e-9
    )
    v = hslm_a_vehicle(number, properties=props)
    A, free = _clamped_state_space(v)
    lam = scipy.linalg.eig(A, right=False)
    lam = lam[lam.imag > 0]
    f, z = np.abs(lam) / TWO_PI, -lam.real / np.abs(lam)
    lowest = np.argmin(f)
    assert z[lowest] == pytest.approx(0.15, abs=1e-9)
    bogie = (f > 3.0) & (f < 7.0)
    # the in-phase bogie bounce mode is the least damped one; in the others the bodies
    # move differently and cs is stretched more (up to 4.0 points more found)
    assert z[bogie].min() == pytest.approx(zeta_p, abs=1e-8)
    assert z[bogie].max() < zeta_p + 0.05
    # free decay: every body 1 mm down, bogies and wheels at rest
    labels = [v.dof_labels[d] for d in free]
    x0 = np.zeros(A.shape[0])
    body_bounce = [i for i, s in enumerate(labels) if s.endswith(".body.z")]
    x0[body_bounce] = 1e-3
    dt = 2e-3
    step = scipy.linalg.expm(A * dt)
    n_t = 6000
    x = np.empty((n_t, A.shape[0]))
    x[0] = x0
    for k in range(1, n_t):
        x[k] = step @ x[k - 1]
    y = x[:, body_bounce[len(body_bounce) // 2]]
    t = dt * np.arange(n_t)
    peaks = [k for k in range(1, n_t - 1) if y[k] > y[k - 1] and y[k] >= y[k + 1]]
    peaks = [k for k in peaks if t[k] > 1.5]  # the bogie modes (≥ 20 %, 5 Hz) are gone
    # parabolic peak values, then the decrement over the following peaks
    vals = []
    for k in peaks[:4]:
        a, b, cc = y[k - 1], y[k], y[k + 1]
        vals.append(b - 0.125 * (a - cc) ** 2 / (a - 2 * b + cc))
    delta = np.log(vals[0] / vals[-1]) / (len(vals) - 1)
    zeta = delta / math.sqrt(TWO_PI**2 + delta**2)
    assert zeta == pytest.approx(0.15, abs=2e-4)  # parabolic peak: 2e-3 s sampling


def test_hslm_modal_damping_with_the_reports_pair_is_unreachable() -> None:
    """The report's 20 % / 15 % as modal ratios need a negative primary damper: the
    secondary damper that gives the car-body bounce 15 % alone (cp = 0) already gives the
    bogie bounce more than 20 % (closed 2 × 2 state-space check, 26.3 % for A1)."""
    rules = dataclasses.replace(HSLM_VEHICLE_RULES, damping_definition="modal")
    with pytest.raises(ValueError, match=r"zeta_primary = 0\.2: .*cannot be below 0\.26"):
        hslm_vehicle_properties(1, rules=rules)
    with pytest.raises(ValueError, match=r"damping_definition = 'rayleigh'"):
        HSLMVehicleRules(damping_definition="rayleigh")


def test_hslm_with_zero_central_coaches() -> None:
    """eurocode-facts §1.2 rule with N = 0 (a user table): the two side cars share one Jacobs
    bogie; layout and loads still match solver.model.trains.hslm_a."""
    table = {1: dataclasses.replace(HSLM_A_TABLE[1], N=0)}
    v = hslm_a_vehicle(1, table=table)
    np.testing.assert_allclose(v.wheel_offsets, hslm_a(1, table).positions, atol=1e-9)
    np.testing.assert_allclose(v.static_wheel_loads, 170e3, rtol=1e-10)
    assert [c.kind for c in v.carriages] == ["power", "side", "side", "power"]


# =========================================================================== simple vehicles


def test_quarter_car_closed_form() -> None:
    """Closed form of the 2x2 problem: on clamped wheel √(ks/ms)/2π; on a contact spring kc
    the two roots of ms mu ω⁴ − (ms (ks + kc) + mu ks) ω² + ks kc = 0; static load (ms + mu) g."""
    ms, mu, ks, kc = 1200.0, 150.0, 8e4, 2e6
    q = quarter_car(ms, mu, ks, c_s=300.0)
    np.testing.assert_allclose(q.frequencies(), [math.sqrt(ks / ms) / TWO_PI], rtol=1e-12)
    np.testing.assert_allclose(q.frequencies(kc), two_dof_chain(ms, mu, ks, kc), rtol=1e-10)
    assert q.static_wheel_loads[0] == pytest.approx((ms + mu) * GRAVITY, rel=1e-12)
    np.testing.assert_array_equal(q.C, 300.0 * np.array([[1.0, -1.0], [-1.0, 1.0]]))


def test_sprung_mass_massless_contact_point() -> None:
    """Closed forms of a sprung mass on a massless contact point: √(k/m)/2π on rigid contact,
    √(k kc/(k + kc)/m)/2π on a contact spring (series springs, static condensation); static
    load m g; static deflection m g (1/k + 1/kc)."""
    m, k, kc = 5750.0, 1.595e6, 5e6
    s = sprung_mass(m, k, c_s=1e3)
    assert s.massless_wheels and s.wheel_masses[0] == 0.0
    np.testing.assert_allclose(s.frequencies(), [math.sqrt(k / m) / TWO_PI], rtol=1e-12)
    series = k * kc / (k + kc)
    np.testing.assert_allclose(s.frequencies(kc), [math.sqrt(series / m) / TWO_PI], rtol=1e-12)
    modes = s.modes(kc)
    # the massless wheel follows statically: z_w = k/(k + kc) z_s
    assert modes.shapes[1, 0] / modes.shapes[0, 0] == pytest.approx(k / (k + kc), rel=1e-12)
    assert s.static_wheel_loads[0] == pytest.approx(m * GRAVITY, rel=1e-12)
    u = s.static_state(kc)
    assert u[0] == pytest.approx(m * GRAVITY * (1 / k + 1 / kc), rel=1e-12)
    assert s.to_train().loads[0] == pytest.approx(m * GRAVITY, rel=1e-12)


def test_moving_mass() -> None:
    """Closed form: a moving mass has no mode on rigid contact and √(kc/m)/2π on a contact
    spring; its static load is m g."""
    v = moving_mass(500.0)
    assert v.frequencies().shape == (0,)
    np.testing.assert_allclose(v.frequencies(2e6), [math.sqrt(2e6 / 500) / TWO_PI], rtol=1e-12)
    assert v.static_wheel_loads[0] == pytest.approx(500 * GRAVITY, rel=1e-12)
    assert v.carriages[0].kind == "simple"


# =========================================================================== bad input


@pytest.mark.parametrize(
    ("build", "match"),
    [
        (lambda: CarriageParameters(mc=0.0), r"mc = 0\.0: expected a positive number \[kg\]"),
        (lambda: CarriageParameters(mw=0.0), r"mw = 0\.0"),
        (lambda: CarriageParameters(ks=-2e5), r"ks = -200000\.0: expected a positive"),
        (lambda: CarriageParameters(kp=-1.0), r"kp = -1\.0"),
        (lambda: CarriageParameters(cs=-1.0), r"cs = -1\.0: expected a number >= 0"),
        (lambda: CarriageParameters(wheelbase=20.0), r"wheelbase = 20\.0"),
        (lambda: CarriageParameters(body_length=10.0), r"body_length = 10\.0"),
        (lambda: quarter_car(0.0, 100.0, 1e5), r"m_s = 0\.0"),
        (lambda: quarter_car(1e3, 100.0, -1e5), r"k_s = -100000\.0"),
        (lambda: sprung_mass(1e3, -1.0), r"k_s = -1\.0"),
        (lambda: moving_mass(0.0), r"m = 0\.0"),
        (lambda: conventional_train([], 0.0), r"carriages"),
        (lambda: conventional_train([CarriageParameters()] * 3, gaps=[1.0]), r"gaps"),
        (lambda: conventional_train([CarriageParameters()] * 2, gaps=-1.0), r"gaps\[0\] = -1"),
        (lambda: hslm_a_vehicle(11), r"number = 11"),
        (lambda: HSLMVehicleRules(kcc=-1.0), r"kcc = -1\.0"),
        (lambda: CarProperties(Ic=0.0), r"Ic = 0\.0"),
        (lambda: carriage_10dof().static_state(-1.0), r"contact_stiffness\[0\] = -1\.0"),
        (lambda: carriage_10dof().frequencies([1e9, 1e9]), r"contact_stiffness"),
    ],
)
def test_bad_parameters_raise_value_error_naming_field(
    build: Callable[[], object], match: str
) -> None:
    """Style rule 5: invalid inputs raise ValueError naming the field and the value."""
    with pytest.raises(ValueError, match=match):
        build()


def _two_dof(M: np.ndarray, K: np.ndarray, C: np.ndarray | None = None) -> VehicleModel:
    return VehicleModel.from_matrices(
        "test", M, np.zeros((2, 2)) if C is None else C, K, ["body.z", "wheel-0.z"], [1], [0.0]
    )


def test_vehicle_model_validation() -> None:
    """Style rule 5 for the matrices: a vehicle without mass, a negative stiffness, an
    asymmetric matrix, a wheel offset list that does not start at 0."""
    K = 1e5 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    with pytest.raises(ValueError, match=r"M\[0, 0\] = 0\.0 \(body\.z\).*without mass"):
        _two_dof(np.diag([0.0, 10.0]), K)
    with pytest.raises(ValueError, match=r"wheel_masses\[0\] = 0\.0"):
        _two_dof(np.diag([10.0, 0.0]), K)
    with pytest.raises(ValueError, match=r"K: smallest eigenvalue .*negative stiffness"):
        _two_dof(np.eye(2), -K)
    with pytest.raises(ValueError, match=r"symmetric"):
        _two_dof(np.array([[1.0, 0.5], [0.0, 1.0]]), K)
    with pytest.raises(ValueError, match=r"C: smallest eigenvalue .*negative damping"):
        _two_dof(np.eye(2), K, C=-K)
    with pytest.raises(ValueError, match=r"wheel_offsets\[0\] = 1\.0"):
        VehicleModel.from_matrices("t", np.eye(2), np.zeros((2, 2)), K, ["a", "b"], [1], [1.0])
    with pytest.raises(ValueError, match=r"singular once the wheel DOFs are clamped"):
        _two_dof(np.eye(2), np.zeros((2, 2)))
    good = _two_dof(np.diag([1000.0, 100.0]), K)
    with pytest.raises(ValueError, match=r"static_wheel_loads"):
        dataclasses.replace(good, static_wheel_loads=np.array([1.0]))
    with pytest.raises(ValueError, match=r"kind = 'bus'"):
        CarriageInfo("x", "bus", 0, -1, 1.0, 0.0, (0.5, 0.5), (0,))
    with pytest.raises(ValueError, match=r"bounce_dof = 5"):
        dataclasses.replace(
            good, carriages=(CarriageInfo("x", "simple", 5, -1, 0.0, 0.0, (0, 0), (0,)),)
        )
    props = HSLM_VEHICLE_TABLE[1]
    with pytest.raises(ValueError, match=r"side_cg_fraction = 1\.5"):
        dataclasses.replace(props, side_cg_fraction=1.5)
    assert isinstance(props, HSLMVehicleProperties)


def test_arrays_are_read_only() -> None:
    """Frozen inputs: the model's arrays cannot be modified in place."""
    v = carriage_10dof()
    for arr in (v.M, v.C, v.K, v.wheel_dofs, v.wheel_offsets, v.static_wheel_loads):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 0
