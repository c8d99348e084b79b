"""Design sizing (report 3.1.1): the stiff-side search, the Figure 6.10 band, and the trend
with span.

References
----------
* The report's procedure: the shallowest section that meets the EN 1990 A2 limits, with
  the section 5 % shallower failing (KTH report §3.1.1).
* EN 1991-2 Figure 6.10 band (:func:`solver.eurocode.en1991_2.n0_lower`), a closed form.
* The first frequency of a simply supported beam, n0 = π/(2 L²) √(EI/m), a closed form: the
  height of the band floor.
* An independent check: every evaluated height of the search is rechecked by
  :func:`solver.moving_force.check.run_eurocode_check` in tests/studies/test_parametric.py.
"""

from __future__ import annotations

import math

import pytest
from scipy.optimize import brentq

from solver.eurocode.en1991_2 import n0_lower
from solver.studies.parametric import BridgeVariant, EurocodeOptions
from solver.studies.sizing import BAND_FLOOR, SizingOptions, size_section
from solver.units import kmh_to_ms

COARSE = tuple(kmh_to_ms(v) for v in range(145, 390, 10))
"""145–385 km/h in 10 km/h steps: coarse, but the sweep refines around resonances."""

EUROCODE = EurocodeOptions(speeds=COARSE)
QUICK = {"tolerance": 0.02, "scan_ratio": 1.2}
"""A coarser search than the default (2 % bracket): enough to order the spans."""


def _size(kind: str, span: float, **options: object):  # type: ignore[no-untyped-def]
    v = BridgeVariant(kind, span, 1, tracks=2)
    check = EUROCODE.check_input(v.bridge(1.0), EUROCODE.trains, v.track)
    return size_section(v.bridge, check, SizingOptions(**{**QUICK, **options}))  # type: ignore[arg-type]


def _band_floor_height(span: float) -> float:
    """The slab height whose first frequency is n0,lower(span) (Figure 6.10): the closed
    form n0 = π/(2 L²) √(EI/m) of a simply supported beam, solved for the height."""
    v = BridgeVariant("slab", span, 1, tracks=2)

    def n0(h: float) -> float:
        p = v.section(h).properties()
        return math.pi / (2 * span**2) * math.sqrt(p.EI / (p.mass + v.non_structural_mass))

    return float(brentq(lambda h: n0(h) - n0_lower(span), 0.3, 6.0, xtol=1e-9))


def _assert_40_m_slab_in_the_band(res) -> None:  # type: ignore[no-untyped-def]
    """The 40 m double-track slab once came out at 1.546 m, thinner than the 30 m one, with
    n0 = 1.57 Hz below the Figure 6.10 lower limit of 2.66 Hz (every resonance under the
    speed range). By default n0 ≥ n0,lower is a criterion: the result lies in the band at the
    band floor and every height evaluated above it passes (nothing was jumped over)."""
    band = res.frequency_band
    assert band.within is True and band.n0_lower == pytest.approx(n0_lower(40.0))
    assert res.n0 >= n0_lower(40.0) * (1 - 1e-9)
    assert res.governing.key == BAND_FLOOR.key
    assert res.height >= _band_floor_height(40.0) * (1 - 1e-3)
    assert all(s.passed for s in res.history if s.height >= res.height)
    assert not res.shallower.passed


@pytest.mark.slow(cost=15)
def test_a_40_m_slab_below_the_frequency_band_only_when_asked() -> None:
    """The low-frequency section under the 40 m slab's band (the default sizing of the same
    slab lies in it, at the band floor: checked in the trend test below, which sizes it) is
    returned only when asked for, with a warning naming the band: well below the band floor
    height of the closed form."""
    low = _size("slab", 40.0, search="lowest", below_band=True, height_min=0.8)
    assert low.height < 0.7 * _band_floor_height(40.0)
    assert low.frequency_band.within is False and low.n0 < n0_lower(40.0)
    assert any("below the EN 1991-2 Figure 6.10 band" in w for w in low.warnings)


@pytest.mark.slow(cost=40)
@pytest.mark.parametrize("kind", ["slab", "beam", "composite"])
def test_sized_heights_do_not_decrease_with_span(kind: str) -> None:
    """Invariance an engineer relies on: a longer span needs at least as deep a section
    (10–50 m in 10 m steps, each section type, HSLM-A1..A10 up to 1.2 × 320 km/h). Between
    these spans a light section can dip a little where the span cancels a train's
    resonance (composite 25 → 30 m: −6 %, docs/studies.md); the governing criterion of every
    result is acceleration, deflection or the band floor, never a section below the band.
    The 40 m slab of this sweep is also the case of :func:`_assert_40_m_slab_in_the_band`
    (one sizing serves both).

    The stiff-side search starts at span / 6 (at most the default 6 m), 1.2–2.9 times the
    sized heights: the sections of the 10 m spans come out below 1.2 m, and their
    evaluations from 6 m down (f1 ≈ 130 Hz, f3 ≈ 1.2 kHz at 6 m for the composite: the finest
    time steps of the test) took half of it."""
    heights = []
    for span in (10.0, 20.0, 30.0, 40.0, 50.0):
        res = _size(kind, span, height_min=0.3, height_max=min(6.0, span / 6))
        assert res.frequency_band.within is not False or res.n0 > res.frequency_band.n0_lower  # type: ignore[operator]
        if kind == "slab" and span == 40.0:
            _assert_40_m_slab_in_the_band(res)
        heights.append(res.height)
    assert heights == sorted(heights), heights
