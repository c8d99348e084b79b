"""Running-safety and comfort indices against closed forms and hand calculations.

References
----------
* Digital Butterworth low-pass by the bilinear transform: ``|H(e^{jωΔt})|² = 1 / (1 +
  (tan(ωΔt/2) / tan(ω_cΔt/2))^{2N})`` (Oppenheim and Schafer, *Discrete-Time Signal
  Processing*, §7.1); forward–backward filtering squares the magnitude and cancels the phase.
  Checked also against ``scipy.signal.sosfreqz`` of the same sections.
* KTH report eq. (2.8): ΔQ/Q0 = (Q0 − Q_min)/Q0; §2.6 limits; §3.1.4 extraction window.
* Crossing times of a cosine: ``Q0 (1 + c cos ωt) = 0`` at ``ωt = ±arccos(−1/c) + 2πm``.
* Rigid-body kinematics of a pitching car body: ``a_end = a_z ± l a_θ``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from solver.interaction.indices import (
    COMFORT_LEVELS,
    CONTACT_LOSS_LIMIT,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_UNFILTERED,
    TimeWindow,
    car_body_acceleration,
    contact_loss_intervals,
    extraction_window,
    filter_settling_time,
    lowpass,
    lowpass_gain,
    max_contact_loss_duration,
    running_safety_indices,
    wheel_unloading,
    window_masks,
)

DT = 1.0e-3  # [s]
T = np.arange(0.0, 4.0, DT)  # [s]
Q0 = 85e3  # static wheel load [N]


def bilinear_butterworth_gain(f: float, dt: float, fc: float, order: int) -> float:
    """|H|² of the forward–backward digital Butterworth filter (Oppenheim and Schafer §7.1),
    written out here independently of :func:`lowpass_gain`."""
    ratio = math.tan(math.pi * f * dt) / math.tan(math.pi * fc * dt)
    return 1.0 / (1.0 + ratio ** (2 * order))  # |H|² of one pass = gain of the two passes


# ============================================================================ filter


@pytest.mark.parametrize("f", [5.0, 10.0, 20.0, 30.0, 60.0])
def test_lowpass_amplitude_response(f: float) -> None:
    """A long sinusoid is scaled by |H(f)|² (sosfreqz of the same sections and the bilinear
    closed form), with no phase shift, away from the ends."""
    sos = signal.butter(4, 20.0, fs=1.0 / DT, output="sos")
    _, h = signal.sosfreqz(sos, worN=[f], fs=1.0 / DT)
    gain = float(np.abs(h[0]) ** 2)
    assert gain == pytest.approx(bilinear_butterworth_gain(f, DT, 20.0, 4), rel=1e-9)
    assert float(lowpass_gain(f, DT)) == pytest.approx(gain, rel=1e-12)
    s = np.sin(2 * np.pi * f * T + 0.4)
    y = lowpass(s, DT)
    mid = (T > 1.0) & (T < 3.0)
    # 1e-6 of the amplitude: end transients of the padded record decayed by t = 1 s
    np.testing.assert_allclose(y[mid], gain * s[mid], atol=1e-6)


def test_lowpass_is_minus_6_db_at_the_cutoff() -> None:
    """Forward–backward Butterworth: gain exactly 0.5 (−6 dB) at the cut-off frequency."""
    assert float(lowpass_gain(20.0, DT)) == pytest.approx(0.5, rel=1e-12)
    assert float(lowpass_gain(20.0, 2e-4, order=2)) == pytest.approx(0.5, rel=1e-12)


def test_lowpass_handles_short_records_and_batches() -> None:
    """Records shorter than the pad are filtered (repeated odd reflection); a constant and a
    ramp — both of zero frequency content beyond DC/slope — come back nearly unchanged; the
    time axis is the last one for batches."""
    np.testing.assert_allclose(lowpass(np.full(4, 7.0), DT), 7.0, rtol=1e-12)
    # a ramp of 3 samples: the filter lags at most ~1 % of a step (odd reflection is exact
    # for a line, the residual is the start-up transient)
    np.testing.assert_allclose(lowpass(np.arange(3.0), DT), [0.0, 1.0, 2.0], atol=0.01)
    assert lowpass(np.ones(1), DT).shape == (1,)
    batch = np.vstack([np.sin(2 * np.pi * 5.0 * T), np.cos(2 * np.pi * 60.0 * T)])
    out = lowpass(batch, DT)
    np.testing.assert_allclose(out[0], lowpass(batch[0], DT), atol=1e-15)
    with pytest.raises(ValueError, match="cutoff = 600"):
        lowpass(batch, DT, cutoff=600.0)


@pytest.mark.parametrize("dt", [1e-4, 3.5e-4, 1e-3])
def test_filter_settling_time_bounds_the_influence_of_the_record_end(dt: float) -> None:
    """Reference: the same record filtered whole and cut short. Before the settling time of
    the end (exp(−σ τ) of the slowest Butterworth pole, σ = 2π f_c sin(π/2N)), the filtered
    values of the short record differ from those of the long one by less than the tolerance
    times the signal's magnitude; right at the end the difference is large (the odd-reflection
    padding pins the filtered value to the raw one there), so the bound is not trivial."""
    rng = np.random.default_rng(5)
    n, extra = round(2.0 / dt), round(0.5 / dt)
    x = np.cumsum(rng.standard_normal(n + extra)) + 50.0 * rng.standard_normal(n + extra)
    short, whole = lowpass(x[:n], dt), lowpass(x, dt)[:n]
    scale = float(np.max(np.abs(x[:n])))
    for tol in (1e-2, 1e-3, 1e-4):
        k = n - math.ceil(filter_settling_time(tolerance=tol) / dt)
        assert np.max(np.abs(short[:k] - whole[:k])) < tol * scale
    assert abs(short[-1] - whole[n - 1]) > 1e-2 * scale
    assert filter_settling_time() == pytest.approx(
        math.log(1e4) / (40 * math.pi * math.sin(math.pi / 8))
    )


# ============================================================================ unloading


@pytest.mark.parametrize("f", [5.0, 10.0, 30.0])
def test_sinusoid_gives_the_known_unloading(f: float) -> None:
    """Q = Q0 + A sin(2π f t): unfiltered ΔQ/Q0 = A/Q0 (a sample sits on the trough);
    filtered ΔQ/Q0 = |H(f)|² A/Q0 (reference: the closed-form gain)."""
    A = 30e3
    Q = (Q0 + A * np.sin(2 * np.pi * f * T))[None, :]
    assert float(wheel_unloading(Q, [Q0])[0]) == pytest.approx(A / Q0, rel=1e-12)
    mid = (T > 1.0) & (T < 3.0)
    filtered = wheel_unloading(lowpass(Q, DT), [Q0], mask=mid)
    gain = bilinear_butterworth_gain(f, DT, 20.0, 4)
    # the filtered trough falls between samples for f = 30 Hz: cos(πf·dt)-type sampling
    # error ≤ 1 − cos(2π·30 Hz·0.5 ms) = 4.4e-3 of the amplitude
    assert float(filtered[0]) == pytest.approx(gain * A / Q0, rel=5e-3)


def test_wheel_unloading_validation() -> None:
    """Static loads must be positive; every wheel needs a sample in its mask."""
    with pytest.raises(ValueError, match=r"Q0\[1\] = 0.0"):
        wheel_unloading(np.ones((2, 3)), [1.0, 0.0])
    with pytest.raises(ValueError, match="wheel 0 has no sample"):
        wheel_unloading(np.ones((1, 3)), [1.0], mask=np.zeros(3, bool))


# ============================================================================ contact loss


def cosine_case(dt: float) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Q = Q0 (1 + 1.5 cos ωt), f = 10 Hz, on 0 ≤ t ≤ 0.2 s: losses where cos ωt ≤ −2/3,
    i.e. α ≤ ωt ≤ 2π − α (mod 2π) with α = arccos(−2/3)."""
    omega = 2 * math.pi * 10.0
    t = np.arange(0.0, 0.2 + dt / 2, dt)
    Q = Q0 * (1 + 1.5 * np.cos(omega * t))
    alpha = math.acos(-1 / 1.5)
    return t, Q[None, :], alpha / omega, (2 * math.pi - alpha) / omega


def crossing_bound(dt: float, omega: float, c: float) -> float:
    """Error bound of a crossing found on the chord between two samples of Q0 (1 + c cos ωt):
    dt² max|Q''| / (8 |Q'|) at the crossing = dt² ω / (8 sin α), cos α = −1/c."""
    return dt**2 * omega / (8 * math.sin(math.acos(-1 / c)))


def test_contact_loss_intervals_of_a_sampled_cosine() -> None:
    """Crossing times by linear interpolation against the analytic ones, within the chord
    error bound, which shrinks as dt²."""
    omega = 2 * math.pi * 10.0
    for dt in (2e-3, 1e-3, 5e-4):
        t, Q, t_on, t_off = cosine_case(dt)
        (iv,) = contact_loss_intervals(Q, t)
        expected = np.array([[t_on + m * 0.1, t_off + m * 0.1] for m in range(2)])
        assert iv.shape == (2, 2)
        assert np.max(np.abs(iv - expected)) <= crossing_bound(dt, omega, 1.5)


def test_contact_loss_open_intervals_and_durations() -> None:
    """A loss running at the start or end of the record is cut there; durations per wheel;
    a window clips the intervals; no loss gives 0."""
    t = np.arange(0.0, 1.0001, 0.1)
    Q = np.vstack([np.where(t < 0.25, -1.0, 1.0), np.ones_like(t), np.where(t > 0.65, -1.0, 1.0)])
    a, b, c = contact_loss_intervals(Q, t)
    np.testing.assert_allclose(a, [[0.0, 0.25]])  # −1 at 0.2, +1 at 0.3: crossing at 0.25
    assert b.shape == (0, 2)
    np.testing.assert_allclose(c, [[0.65, 1.0]])
    np.testing.assert_allclose(max_contact_loss_duration(Q, t), [0.25, 0.0, 0.35])
    clipped = max_contact_loss_duration(Q, t, windows=[TimeWindow(0.1, 0.5), None, None])
    assert clipped[0] == pytest.approx(0.15) and math.isnan(clipped[1])


# ============================================================================ windows


def test_extraction_window_by_hand() -> None:
    """KTH report §3.1.4 window, by hand: v = 80 m/s, train front at x = −100 m at t = 0,
    carriage wheels 30 m and 48 m behind it, carriage 18.7 m, bridge 0–20 m:
    t_start = (0 + 100 + 30)/80 = 1.625 s; t_end = (20 + 18.7 + 100 + 48)/80 = 2.33375 s."""
    w = extraction_window(80.0, -100.0, 30.0, 48.0, 18.7, 0.0, 20.0)
    assert w.t_start == pytest.approx(1.625, rel=1e-14)
    assert w.t_end == pytest.approx(2.33375, rel=1e-14)
    t0, t1 = w
    assert (t0, t1) == (w.t_start, w.t_end)
    m = window_masks(np.array([1.6, 1.625, 2.0, 2.4]), [w, None])
    np.testing.assert_array_equal(m, [[False, True, True, False], [False] * 4])
    with pytest.raises(ValueError, match="last_offset = 10"):
        extraction_window(80.0, -100.0, 30.0, 10.0, 18.7, 0.0, 20.0)
    with pytest.raises(ValueError, match="t_end = 1"):
        TimeWindow(2.0, 1.0)


# ============================================================================ car body


def test_car_body_end_accelerations_for_a_pure_pitch() -> None:
    """Pure pitch (a_z = 0): the centre stays still, the front moves with +l_f a_θ
    (θ > 0 is nose-down, z downward) and the rear with −l_r a_θ."""
    a_theta = np.sin(2 * np.pi * 1.0 * T)[None, :].repeat(2, axis=0)  # [rad/s²]
    az = np.zeros_like(a_theta)
    acc = car_body_acceleration(az, a_theta, [[9.0, 9.0], [12.0, 8.0]])
    np.testing.assert_array_equal(acc.centre, 0.0)
    np.testing.assert_allclose(acc.front[1], 12.0 * a_theta[1], rtol=1e-15)
    np.testing.assert_allclose(acc.rear[1], -8.0 * a_theta[1], rtol=1e-15)
    np.testing.assert_allclose(acc.peak(), [9.0, 12.0], rtol=1e-6)
    bounce = car_body_acceleration(np.ones((1, 3)), np.zeros((1, 3)), [5.0, 5.0])
    np.testing.assert_array_equal(bounce.front, bounce.rear)
    with pytest.raises(ValueError, match="lever_arms"):
        car_body_acceleration(az, a_theta, [1.0, 2.0, 3.0])


# ============================================================================ indices


def test_running_safety_indices_and_checks() -> None:
    """Three wheels: wheel 0 a slow 5 Hz unloading of 0.5 Q0, wheel 1 a 100 Hz oscillation
    of 1.2 Q0 (contact loss, filtered out by the 20 Hz filter), wheel 2 not evaluated (no
    window) although it would govern. Car body: 0.8 m/s² at the centre, pitch adds 0.1 m/s²
    at the ends over l = 2 m."""
    t = T
    Q = np.vstack(
        [
            Q0 * (1 - 0.5 * np.sin(2 * np.pi * 5.0 * t)),
            Q0 * (1 + 1.2 * np.cos(2 * np.pi * 100.0 * t)),
            Q0 * (1 - 3.0 * np.sin(2 * np.pi * 5.0 * t)),
        ]
    )
    window = TimeWindow(1.0, 3.0)
    acc = car_body_acceleration(
        0.8 * np.sin(2 * np.pi * 1.0 * t)[None, :],
        0.05 * np.sin(2 * np.pi * 1.0 * t)[None, :],
        [2.0, 2.0],
    )
    res = running_safety_indices(
        Q, [Q0] * 3, t, DT, [window, window, None], wheel_carriage=[4, 5, 6], car_body=acc
    )
    assert res.delta_q_unfiltered == pytest.approx(1.2, rel=1e-9)
    assert res.at_delta_q_unfiltered.wheel == 1 and res.at_delta_q_unfiltered.carriage == 5
    # filtered: wheel 0 keeps 0.5·|H(5 Hz)|², wheel 1 keeps 1.2·|H(100 Hz)|² ≈ 2e-6
    assert res.delta_q_filtered == pytest.approx(0.5 * bilinear_butterworth_gain(5, DT, 20, 4))
    assert res.at_delta_q_filtered.wheel == 0
    omega = 2 * math.pi * 100.0
    duration = (2 * math.pi - 2 * math.acos(-1 / 1.2)) / omega  # 1.87 ms per dip
    # 10 samples per period: each end of a dip within the chord error bound
    bound = 2 * crossing_bound(DT, omega, 1.2)
    assert res.contact_loss_duration == pytest.approx(duration, abs=bound)
    assert math.isnan(res.per_wheel_delta_q_filtered[2])
    assert res.car_body_acceleration == pytest.approx(0.9, rel=1e-6)
    checks = {c.name: c for c in res.checks()}
    assert checks["filtered wheel unloading ΔQ/Q0"].limit == DELTA_Q_LIMIT_FILTERED == 0.6
    assert checks["filtered wheel unloading ΔQ/Q0"].passed
    assert checks["duration of contact loss"].limit == CONTACT_LOSS_LIMIT == 0.015
    assert checks["duration of contact loss"].passed
    unf = checks["unfiltered wheel unloading ΔQ/Q0 (comparison)"]
    assert unf.limit == DELTA_Q_LIMIT_UNFILTERED and not unf.passed
    assert unf.utilisation == pytest.approx(1.2 / 0.8, rel=1e-9)
    cb = checks["car-body acceleration"]
    assert cb.limit == COMFORT_LEVELS["very good"] == 1.0 and cb.passed
    assert res.checks(comfort_level="good")[-1].limit == 1.3


def test_running_safety_indices_input_errors() -> None:
    """Inconsistent time step, empty windows and no evaluated wheel are refused."""
    Q = np.full((1, T.size), Q0)
    with pytest.raises(ValueError, match=r"dt = 0\.002"):
        running_safety_indices(Q, [Q0], T, 2e-3, TimeWindow(0.0, 1.0))
    with pytest.raises(ValueError, match=r"windows\[0\]"):
        running_safety_indices(Q, [Q0], T, DT, [TimeWindow(10.0, 11.0)])
    with pytest.raises(ValueError, match="at least one wheel"):
        running_safety_indices(Q, [Q0], T, DT, [None])
