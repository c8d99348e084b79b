"""Track irregularities against closed forms, an independent spectral estimator and invariants.

References
----------
* The German PSD ``S(Ω) = A Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²))`` (KTH report §2.3, eq. (2.2)) and its
  band variance by numerical quadrature (``scipy.integrate.quad``), independent of the
  partial-fraction closed form in :meth:`GermanPSD.variance`.
* Welch's averaged periodogram (``scipy.signal.welch``) as an estimator of the PSD of the
  synthesised samples, independent of the FFT synthesis.
* Parseval: a sum of harmonics ``Σ a_k cos(Ω_k x + φ_k)`` over one period has the variance
  ``Σ a_k²/2`` whatever the phases.
* KTH report §3.1.3: worst of 1000 samples of 800 m, 400 m cut with the largest deviation at
  mid-span, σ3–25 = 1.0 mm (lower) and 0.4 mm (higher quality).
"""

from __future__ import annotations

import itertools
import math
import time
from pathlib import Path

import numpy as np
import pytest
from scipy import signal
from scipy.integrate import quad

from solver.interaction.irregularity import (
    D1,
    D2,
    D3,
    GERMAN_HIGH,
    GERMAN_LOW,
    GERMAN_LOW_A,
    HIGHER_QUALITY,
    LOWER_QUALITY,
    PROFILE_STEP,
    TRACK_QUALITIES,
    GermanPSD,
    Profile,
    TrackQuality,
    band_filter,
    band_statistics,
    candidate,
    place_on_bridge,
    read_profile_csv,
    realisations,
    require_coverage,
    scale_to_quality,
    smooth_profile,
    synthesise,
    worst_of,
    write_profile_csv,
)

TWO_PI = 2 * math.pi


def quad_variance(psd: GermanPSD, lam_min: float, lam_max: float) -> float:
    """∫ S(Ω) dΩ over TWO_PI/lam_max ≤ Ω ≤ TWO_PI/lam_min by adaptive quadrature [m²]."""
    value, _ = quad(psd.S, TWO_PI / lam_max, TWO_PI / lam_min, limit=200, epsrel=1e-12)
    return float(value)


def spawned_rng(seed: int, index: int, n: int) -> np.random.Generator:
    """The generator of candidate ``index``, built the documented way: spawn(n)[index]."""
    return np.random.default_rng(np.random.SeedSequence(seed).spawn(n)[index])


# ============================================================================ PSD


def test_psd_formula_at_a_point() -> None:
    """S(Ω) evaluated by hand at Ω = Ωc: A Ωc² / ((Ωc² + Ωr²) 2 Ωc²) = A / (2 (Ωc² + Ωr²))."""
    Oc, Or = 0.8246, 0.0206
    expected = GERMAN_LOW_A / (2 * (Oc**2 + Or**2))
    assert GERMAN_LOW.S(Oc) == pytest.approx(expected, rel=1e-14)
    assert GERMAN_LOW.S(np.zeros((2, 3))).shape == (2, 3)


@pytest.mark.parametrize(("lo", "hi"), [D1, D2, D3, (1.0, 150.0)])
def test_band_variance_closed_form_matches_quadrature(lo: float, hi: float) -> None:
    """Partial-fraction closed form of ∫ S dΩ against adaptive quadrature (independent)."""
    assert GERMAN_LOW.variance(lo, hi) == pytest.approx(quad_variance(GERMAN_LOW, lo, hi), 1e-10)


def test_low_disturbance_level_gives_the_reports_sigma_3_25() -> None:
    """KTH report §2.3/§3.1.3: the German low-disturbance level corresponds to σ3–25 ≈ 1.0 mm.
    With A = 4.032e-7 m rad the D1 band holds σ = 0.984 mm; this fixes the power of ten
    lost in the report text."""
    sigma = math.sqrt(quad_variance(GERMAN_LOW, *D1))
    assert sigma == pytest.approx(1.0e-3, rel=0.02)  # "≈ 1.0 mm" in the report: 2 %
    assert math.sqrt(GERMAN_HIGH.variance(*D1)) > sigma


def test_presets_and_validation() -> None:
    """Quality presets of KTH report §3.1.3; invalid inputs name field and value."""
    assert TRACK_QUALITIES["lower"].sigma_3_25 == 1.0e-3
    assert TRACK_QUALITIES["higher"] is HIGHER_QUALITY
    assert HIGHER_QUALITY.sigma_3_25 == 0.4e-3
    with pytest.raises(ValueError, match="sigma_3_25 = -1"):
        TrackQuality("bad", -1.0)
    with pytest.raises(ValueError, match="A = 0"):
        GermanPSD(0.0)


# ============================================================================ synthesis


def test_averaged_periodogram_reproduces_the_psd() -> None:
    """Welch's estimate averaged over 200 samples of 800 m matches S(Ω) in log-spaced
    wavenumber bands between 2 m and 100 m wavelength (reference: the PSD formula)."""
    dx = 0.25
    r = np.stack([synthesise(GERMAN_LOW, 800.0, dx, seed).r[:-1] for seed in range(200)])
    f, P = signal.welch(r, fs=1.0 / dx, nperseg=1600, axis=-1)  # m²/(1/m), one-sided
    estimate = P.mean(axis=0) / TWO_PI  # → m²/(rad/m)
    Omega = TWO_PI * f
    edges = np.geomspace(TWO_PI / 100.0, TWO_PI / 2.0, 9)
    for lo, hi in itertools.pairwise(edges):
        sel = (Omega >= lo) & (Omega < hi)
        ratio = estimate[sel].mean() / GERMAN_LOW.S(Omega[sel]).mean()
        # 600 Hann segments × ≥ 3 bins per band: random error ≈ 2.5 % (1σ); 10 % is ~4σ
        assert ratio == pytest.approx(1.0, abs=0.10), (2 * math.pi / hi, 2 * math.pi / lo)


def test_parseval_variance_of_a_sample() -> None:
    """Parseval: over one period the sample variance is Σ S(Ω_k) ΔΩ exactly, and for a
    long sample this sum tends to ∫ S dΩ over 1–150 m (quadrature reference)."""
    length, dx = 10_000.0, 0.25
    p = synthesise(GERMAN_LOW, length, dx, 3)
    dO = TWO_PI / length
    k = np.arange(1, round(length / dx) // 2)
    lam = length / k
    k = k[(lam >= 1.0) & (lam <= 150.0)]
    line_sum = float(np.sum(GERMAN_LOW.S(k * dO) * dO))
    period = p.r[:-1]
    assert np.mean(period**2) == pytest.approx(line_sum, rel=1e-10)  # round-off of the FFT
    # Riemann sum with ΔΩ = 6.3e-4 rad/m: the partial cells at the band edges weigh
    # ≤ ΔΩ/2·S(2π/150 m) / ∫S ≈ 0.7 %; 1 % allows for it
    assert np.mean(period**2) == pytest.approx(quad_variance(GERMAN_LOW, 1.0, 150.0), rel=0.01)
    assert abs(np.mean(period)) < 1e-12  # no DC line


def test_sample_grid_is_periodic_and_closed() -> None:
    """Synthesised samples cover 0..length at dx, with r[-1] == r[0] and period = length."""
    p = synthesise(GERMAN_LOW, 100.0, 0.5, 1)
    assert p.x.size == 201 and p.x[-1] == 100.0 and p.dx == 0.5
    assert p.period == 100.0 and p.r[-1] == p.r[0]
    assert p.seed == 1 and "seed 1" in p.source


def test_synthesis_rejects_inconsistent_grids() -> None:
    """The shortest wavelength must be ≥ 2 dx and the length a whole number of steps."""
    with pytest.raises(ValueError, match=r"wavelength_min = 0\.4"):
        synthesise(GERMAN_LOW, 100.0, 0.25, 1, wavelength_min=0.4)
    with pytest.raises(ValueError, match="whole number"):
        synthesise(GERMAN_LOW, 100.1, 0.25, 1)
    with pytest.raises(ValueError, match="rng = -3"):
        synthesise(GERMAN_LOW, 100.0, 0.25, -3)


def test_same_seed_same_profile_different_seed_different() -> None:
    """Reproducibility (style rule 12): equal seeds give identical samples, others differ."""
    a = synthesise(GERMAN_LOW, 200.0, 0.25, 42)
    b = synthesise(GERMAN_LOW, 200.0, 0.25, np.random.default_rng(42))
    c = synthesise(GERMAN_LOW, 200.0, 0.25, 43)
    np.testing.assert_array_equal(a.r, b.r)
    assert not np.allclose(a.r, c.r)
    w1 = worst_of(GERMAN_LOW, LOWER_QUALITY, 5, n_samples=20)
    w2 = worst_of(GERMAN_LOW, LOWER_QUALITY, 5, n_samples=20)
    w3 = worst_of(GERMAN_LOW, LOWER_QUALITY, 6, n_samples=20)
    np.testing.assert_array_equal(w1.r, w2.r)
    assert w1.source == w2.source
    assert not np.allclose(w1.r, w3.r)


# ============================================================================ bands and scaling


@pytest.mark.parametrize("quality", [LOWER_QUALITY, HIGHER_QUALITY])
def test_scaling_sets_the_d1_sigma_exactly(quality: TrackQuality) -> None:
    """σ of the D1 band equals the target after scaling (to round-off), for a plain sample
    and for the worst-of sample (scaled through Parseval on the spectral lines)."""
    p = scale_to_quality(synthesise(GERMAN_LOW, 800.0, 0.25, 9), quality)
    assert band_statistics(p).sigma_of("D1") == pytest.approx(quality.sigma_3_25, rel=1e-12)
    w = worst_of(GERMAN_LOW, quality, 9, n_samples=10)
    assert band_statistics(w).sigma_of("D1") == pytest.approx(quality.sigma_3_25, rel=1e-12)


def test_band_statistics_add_up() -> None:
    """Parseval over one period: D1–D3 are disjoint sets of lines (for a period of 810 m no
    line falls on the shared edges 25 m and 70 m), so their variances add up to the variance
    of the 3–150 m band."""
    p = synthesise(GERMAN_LOW, 810.0, 0.25, 2)
    s = band_statistics(p)
    whole = band_filter(p.x, p.r, 3.0, 150.0, period=p.period)[:-1]
    assert s.names == ("D1", "D2", "D3")
    assert np.sum(s.sigma**2) == pytest.approx(np.var(whole), rel=1e-12)
    assert np.all(s.max_abs >= s.sigma)
    assert s.sigma_total == pytest.approx(np.std(p.r[:-1]), rel=1e-14)


def test_band_filter_passes_a_sinusoid_inside_and_rejects_one_outside() -> None:
    """A sinusoid whose wavelength is a line of the period passes D1 unchanged and one
    outside D1 is removed, to round-off (periodic brick wall); for a non-periodic record the
    mirrored FFT does the same away from the ends."""
    x = np.arange(0.0, 800.0 + 0.125, 0.25)
    inside = 1e-3 * np.sin(TWO_PI * x / 10.0 + 0.3)  # λ = 10 m in D1 (3–25 m)
    outside = 1e-3 * np.sin(TWO_PI * x / 50.0 + 1.1)  # λ = 50 m in D2
    y = band_filter(x, inside + outside, *D1, period=800.0)
    np.testing.assert_allclose(y, inside, atol=1e-15)
    y2 = band_filter(x, inside + outside, *D2, period=800.0)
    np.testing.assert_allclose(y2, outside, atol=1e-15)
    # non-periodic record (400.3 m does not hold whole periods): brick-wall ringing decays as
    # 1/distance from the ends; measured ≤ 2.5 % of the amplitude beyond 100 m
    xs = np.arange(0.0, 400.3, 0.25)
    a = 1e-3 * np.sin(TWO_PI * xs / 10.0 + 0.3)
    b = 1e-3 * np.sin(TWO_PI * xs / 50.0 + 1.1)
    ys = band_filter(xs, a + b, *D1)
    interior = (xs > 100.0) & (xs < xs[-1] - 100.0)
    assert np.max(np.abs(ys - a)[interior]) < 0.03e-3


def test_band_filter_input_errors() -> None:
    """Non-uniform grids and mismatched shapes are refused with a clear message."""
    with pytest.raises(ValueError, match="uniformly spaced"):
        band_filter([0.0, 1.0, 3.0], [0.0, 0.0, 0.0], *D1)
    with pytest.raises(ValueError, match="shape"):
        band_filter([0.0, 1.0], [0.0, 0.0, 0.0], *D1)


# ============================================================================ worst of N


def test_worst_of_returns_the_largest_deviation_among_all_candidates() -> None:
    """Regenerate all 300 candidates with the documented seeds (SeedSequence(seed).spawn(n))
    through synthesise + scale_to_quality: none has a larger max |r| than the selection, and
    the selected one is the candidate named in ``source``."""
    seed, n = 11, 300
    w = worst_of(GERMAN_LOW, LOWER_QUALITY, seed, n_samples=n, batch_size=64)
    peaks = np.array(
        [
            np.max(
                np.abs(
                    scale_to_quality(
                        synthesise(GERMAN_LOW, 800.0, PROFILE_STEP, spawned_rng(seed, i, n)),
                        LOWER_QUALITY,
                    ).r
                )
            )
            for i in range(n)
        ]
    )
    best = float(np.max(np.abs(w.r)))
    assert np.all(peaks <= best * (1 + 1e-12))  # scale factors differ in the last bits
    index = int(w.source.split("sample ")[1].split(" of")[0])
    assert peaks[index] == pytest.approx(best, rel=1e-12)
    assert w.source == f"German PSD low, lower quality, seed {seed}, sample {index} of {n}"
    assert w.seed == seed and w.period == 800.0
    np.testing.assert_allclose(candidate(GERMAN_LOW, LOWER_QUALITY, seed, index).r, w.r, 0, 1e-18)


def test_worst_of_is_fast() -> None:
    """Report sizes (1000 samples of 800 m at dx = 0.05 m) in well under a few seconds
    (≈ 0.3 s measured; the bound leaves room for slow CI machines)."""
    t0 = time.perf_counter()
    worst_of(GERMAN_LOW, LOWER_QUALITY, 1)
    assert time.perf_counter() - t0 < 3.0


# ============================================================================ placement


def test_placement_puts_the_largest_deviation_at_the_target() -> None:
    """KTH report §3.1.3: 400 m cut with the largest |r| at the target (here 210 m and an
    off-grid 123.4 m): argmax |r| within dx of x_target, grid uniform, 0–400 m."""
    w = worst_of(GERMAN_LOW, LOWER_QUALITY, 21, n_samples=50)
    for x_target in (210.0, 123.4):
        p = place_on_bridge(w, x_target=x_target)
        assert p.x[0] == 0.0 and p.x[-1] == pytest.approx(400.0) and p.dx == PROFILE_STEP
        i = int(np.argmax(np.abs(p.r)))
        assert abs(p.x[i] - x_target) <= PROFILE_STEP
        assert np.max(np.abs(p.r)) == np.max(np.abs(w.r))
        assert p.seed == 21 and "cut" in p.source


def test_placement_wraps_a_periodic_profile_and_refuses_a_short_one() -> None:
    """A periodic profile is extended periodically (its period-shifted copy is the same
    sample); a non-periodic one without enough track before the peak raises ValueError."""
    x = np.arange(0.0, 100.0, 1.0)
    r = np.zeros_like(x)
    r[95] = 5e-3
    r[10] = -1e-3
    periodic = Profile(x, r, source="spike", period=100.0)
    p = place_on_bridge(periodic, x_target=50.0, cut_length=80.0)
    assert p.at(50.0) == 5e-3
    assert p.at(65.0) == -1e-3  # x = 110 ≡ 10 of the next period
    plain = Profile(x, r, source="spike")
    with pytest.raises(ValueError, match="after it"):
        place_on_bridge(plain, x_target=50.0, cut_length=80.0)
    with pytest.raises(ValueError, match="x_target = 90"):
        place_on_bridge(plain, x_target=90.0, cut_length=80.0)


def test_realisations_are_reproducible_and_regenerable() -> None:
    """Each realisation stores its own seed (from SeedSequence(seed).spawn(n)); worst_of +
    place_on_bridge with that seed regenerate it; the same master seed gives the same set."""
    kw = {"x_target": 200.0, "n_samples": 40}
    a = realisations(GERMAN_LOW, HIGHER_QUALITY, 3, 2024, **kw)
    b = realisations(GERMAN_LOW, HIGHER_QUALITY, 3, 2024, **kw)
    assert len(a) == 3 and len({p.seed for p in a}) == 3
    for j, (p, q) in enumerate(zip(a, b, strict=True)):
        np.testing.assert_array_equal(p.r, q.r)
        child = np.random.SeedSequence(2024).spawn(3)[j]
        assert p.seed == int(child.generate_state(1, np.uint64)[0])
        assert p.seed is not None
        again = place_on_bridge(
            worst_of(GERMAN_LOW, HIGHER_QUALITY, p.seed, n_samples=40), x_target=200.0
        )
        np.testing.assert_array_equal(again.r, p.r)
        assert abs(p.x[int(np.argmax(np.abs(p.r)))] - 200.0) <= 0.25
        assert f"realisation {j} of 3 from seed 2024" in p.source


# ============================================================================ Profile helpers


def test_profile_interpolation_cut_and_coverage() -> None:
    """Linear interpolation by hand; cut re-bases to 0; out-of-range access is refused."""
    p = Profile([0.0, 1.0, 2.0, 4.0], [0.0, 2e-3, 0.0, 4e-3], seed=3, source="hand")
    assert p.at(0.5) == pytest.approx(1e-3)
    assert p.at(3.0) == pytest.approx(2e-3)
    assert p.length == 4.0 and p.dx is None
    c = p.cut(0.5, 3.0)
    np.testing.assert_allclose(c.x, [0.0, 0.5, 1.5, 3.0])
    np.testing.assert_allclose(c.r, [1e-3, 2e-3, 0.0, 3e-3])
    np.testing.assert_allclose(p.shifted(10.0).x, [10.0, 11.0, 12.0, 14.0])
    with pytest.raises(ValueError, match=r"x = 4\.5: outside the profile's range 0–4 m"):
        p.at([1.0, 4.5])
    with pytest.raises(ValueError, match="outside"):
        p.cut(2.0, 3.0)
    short = smooth_profile(300.0, 0.5)
    require_coverage(short, 0.0, 300.0)
    with pytest.raises(ValueError, match=r"^profile covers 0–300 m but the track needs 0–400 m$"):
        require_coverage(short, 0.0, 400.0)


def test_smooth_profile_is_zero() -> None:
    """The smooth reference case (KTH report §3.1.3): r = 0 m on 0..length, step ≤ dx."""
    p = smooth_profile(400.0, 0.3)
    assert p.x[0] == 0.0 and p.x[-1] == 400.0 and np.all(p.r == 0.0)
    assert np.max(np.diff(p.x)) <= 0.3 and p.seed is None


def test_profile_validation_names_the_field() -> None:
    """Frozen-dataclass validation (style rule 5)."""
    with pytest.raises(ValueError, match=r"x\[2\] = 1.0: expected strictly increasing"):
        Profile([0.0, 1.0, 1.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="at least 2 points"):
        Profile([0.0], [0.0])
    with pytest.raises(ValueError, match=r"r\[1\] = nan"):
        Profile([0.0, 1.0], [0.0, math.nan])
    with pytest.raises(ValueError, match="period = 7"):
        Profile([0.0, 1.0, 2.0], [0.0, 1.0, 0.0], period=7.0)


# ============================================================================ CSV


def test_csv_round_trip_is_exact(tmp_path: Path) -> None:
    """write_profile_csv → read_profile_csv returns the same numbers bit for bit."""
    p = worst_of(GERMAN_LOW, LOWER_QUALITY, 3, n_samples=5, sample_length=100.0)
    path = tmp_path / "profile.csv"
    write_profile_csv(p, path)
    q = read_profile_csv(path)
    np.testing.assert_array_equal(q.x, p.x)
    np.testing.assert_array_equal(q.r, p.r)
    assert q.source == str(path)


def test_csv_in_millimetres_and_without_header(tmp_path: Path) -> None:
    """Header ``x_m,r_mm`` converts mm to m; no header means metres; comments are skipped."""
    mm = tmp_path / "mm.csv"
    mm.write_text("# measured\nx_m,r_mm\n0,1.5\n0.5,-2\n\n1.0,0\n", encoding="utf-8")
    p = read_profile_csv(mm)
    np.testing.assert_allclose(p.r, [1.5e-3, -2e-3, 0.0])
    plain = tmp_path / "plain.csv"
    plain.write_text("0,0.001\n1,0.002\n", encoding="utf-8")
    np.testing.assert_allclose(read_profile_csv(plain).r, [1e-3, 2e-3])


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x_m,r_m\n0,0\n1,abc\n", r"bad\.csv, line 3: r = 'abc' is not a number"),
        ("x_m,r_m\n0,0\n2,0\n2,1\n", r"bad\.csv, line 4: x = 2\.0 m is not greater"),
        ("x_m,r_m\n0,0\n", r"bad\.csv: expected at least 2 data rows \(x, r\), found 1"),
        ("x_m,r_mm\n0,0\n1,nan\n", r"bad\.csv, line 3: r = 'nan' is not a finite number"),
        ("pos,height\n0,0\n1,0\n", r"bad\.csv, line 1: header 'pos,height' not understood"),
        ("0,0,0\n1,0,0\n", r"bad\.csv, line 1: expected 2 columns"),
    ],
)
def test_bad_csv_messages_name_file_line_and_value(tmp_path: Path, text: str, message: str) -> None:
    """Bad input items: every error names the file, the line and the value."""
    path = tmp_path / "bad.csv"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ValueError, match=message):
        read_profile_csv(path)


def test_profile_fades_in_and_out_over_the_taper_at_the_track_ends() -> None:
    """The irregularity under a wheel is faded in and out by a cosine ramp over the taper
    length at each end of the modelled track, 0 off it: against the closed form
    ½ − ½ cos(π u), u = clip(min(x − x_min, x_max − x) / taper, 0, 1), evaluated at every
    position (the passage evaluates the cosine only inside the ramps), bit for bit."""
    from solver.interaction.passage import _taper

    x = np.concatenate([np.linspace(-5.0, 405.0, 41001), [0.0, 20.0, 380.0, 400.0]])
    for taper in (20.0, 7.3):
        u = np.clip(np.minimum(x, 400.0 - x) / taper, 0.0, 1.0)
        np.testing.assert_array_equal(_taper(x, 0.0, 400.0, taper), 0.5 - 0.5 * np.cos(np.pi * u))
    ramp = _taper(x, 0.0, 400.0, 20.0)
    assert ramp[(x <= 0.0) | (x >= 400.0)].max() == 0.0
    assert ramp[(x >= 20.0) & (x <= 380.0)].min() == 1.0
    np.testing.assert_array_equal(_taper(x, 0.0, 400.0, 0.0), ((x >= 0) & (x <= 400)) * 1.0)


def test_kernel_irregularity_under_the_wheels_equals_np_interp_bit_for_bit() -> None:
    """The passage kernel interpolates the profile under each wheel at each step itself
    (solver.interaction._kernel._profile_at, _taper_at, walking each wheel's interval
    forward). Reference: ``np.interp`` (0 outside the profile) times the cosine fade of
    :func:`solver.interaction.passage._taper`, i.e. what :func:`wheel_irregularity` gives,
    compared bit for bit on a non-uniform profile at positions that include its grid points,
    both ends, positions off it and a search restarted from a later interval."""
    from solver.interaction._kernel import _profile_at, _taper_at
    from solver.interaction.passage import _taper

    rng = np.random.default_rng(5)
    px = np.cumsum(rng.uniform(0.05, 0.6, 400)) - 3.0
    pr = rng.normal(0.0, 1e-3, px.size)
    slope = np.diff(pr) / np.diff(px)
    taper = np.array([0.0, 100.0, 12.5])
    walk = np.sort(np.concatenate([rng.uniform(-8.0, 130.0, 3000), px[::7], px[[0, -1]]]))
    for x_all, j0 in ((walk, 0), (walk[walk > 40.0], px.size - 2)):
        got = np.empty_like(x_all)
        j = j0
        for i, x in enumerate(x_all):
            r, j = _profile_at(x, px, pr, slope, j)
            got[i] = r * _taper_at(x, taper)
        ref = np.interp(x_all, px, pr, left=0.0, right=0.0) * _taper(x_all, 0.0, 100.0, 12.5)
        np.testing.assert_array_equal(got, ref)
    empty = np.zeros(0)
    assert _profile_at(5.0, empty, empty, empty, 0) == (0.0, 0)
    assert _taper_at(50.0, np.array([0.0, 100.0, 0.0])) == 1.0
    assert _taper_at(100.5, np.array([0.0, 100.0, 0.0])) == 0.0
