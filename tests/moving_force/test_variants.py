"""Bounds of mass and stiffness as variants of one check (EN 1991-2 6.4.6.3)."""

from __future__ import annotations

import dataclasses
import math
from itertools import pairwise

import numpy as np
import pytest

from solver.model.bridge import Bridge
from solver.model.trains import hslm_a
from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check
from solver.moving_force.variants import BridgeVariant
from solver.units import kmh_to_ms

VARIANTS = (
    BridgeVariant("lower mass", mass_factor=0.9, source="test"),
    BridgeVariant("upper mass", mass_factor=1.05, added_mass=800.0, source="test"),
    BridgeVariant("lower stiffness", stiffness_factor=0.81, source="test"),
)


@pytest.fixture(scope="module")
def case():  # type: ignore[no-untyped-def]
    bridge = Bridge.uniform([20.0, 20.0], 2.4317e10, 15000.0, 0.01)
    speeds = tuple(kmh_to_ms(v) for v in np.arange(250.0, 340.1, 10.0))
    base = EurocodeCheckInput(bridge, (hslm_a(1), hslm_a(4)), speeds, line_speed=kmh_to_ms(280))
    with_variants = run_eurocode_check(dataclasses.replace(base, variants=VARIANTS))
    separate = [run_eurocode_check(base)] + [
        run_eurocode_check(dataclasses.replace(base, bridge=v.apply(bridge))) for v in VARIANTS
    ]
    return with_variants, separate


def test_every_result_is_the_envelope_of_the_separate_checks(case) -> None:  # type: ignore[no-untyped-def]
    """Each check, span peak and design load effect equals the largest of four separate
    checks (nominal bridge and the three variants run on their own: a second path through
    the project), and names the variant it comes from."""
    res, separate = case
    names = ["nominal", *(v.name for v in VARIANTS)]
    for j, c in enumerate(res.checks):
        options = [r.checks[j] for r in separate]
        k = int(np.argmax([o.utilisation for o in options]))
        assert c.value == options[k].value and c.limit == options[k].limit
        assert c.note.endswith(f"governing variant: {names[k]}")
    for j, p in enumerate(res.span_peaks):
        options = [r.span_peaks[j].value for r in separate]
        assert p.value == max(options) and p.variant == names[int(np.argmax(options))]
    for j, e in enumerate(res.design_load_effects):
        options = [r.design_load_effects[j].design_value for r in separate]
        assert e.design_value == pytest.approx(max(options), rel=1e-12)
    assert res.passed == all(r.passed for r in separate)


def test_variant_frequencies_follow_the_beam_formula(case) -> None:  # type: ignore[no-untyped-def]
    """f1 ∝ √(EI/m) (closed form of the Euler–Bernoulli beam): mass × 0.9 raises f1 by
    1/√0.9, EI × 0.81 lowers it by 0.9; each variant's record keeps its factors and source."""
    res, _ = case
    f = {o.variant.name: o.f1 for o in res.variants}
    assert f["lower mass"] == pytest.approx(f["nominal"] / math.sqrt(0.9), rel=1e-9)
    assert f["lower stiffness"] == pytest.approx(0.9 * f["nominal"], rel=1e-9)
    assert f["upper mass"] == pytest.approx(f["nominal"] / math.sqrt(1.05 + 800 / 15000), rel=1e-9)
    assert [o.variant.source for o in res.variants[1:]] == ["test"] * 3


def test_a_variant_equal_to_the_nominal_bridge_changes_nothing() -> None:
    """A variant with factors 1 gives every value of the nominal check, and ties go to the
    nominal bridge."""
    bridge = Bridge.uniform([20.0], 2.4317e10, 15000.0, 0.01)
    speeds = tuple(kmh_to_ms(v) for v in (250.0, 280.0, 310.0))
    base = EurocodeCheckInput(bridge, (hslm_a(2),), speeds, line_speed=kmh_to_ms(250))
    plain = run_eurocode_check(base)
    same = run_eurocode_check(dataclasses.replace(base, variants=(BridgeVariant("same"),)))
    assert [c.value for c in same.checks] == [c.value for c in plain.checks]
    assert all(c.note.endswith("governing variant: nominal") for c in same.checks)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"mass_factor": 3.0}, "mass_factor = 3.0: expected 0.5–2.0"),
        ({"stiffness_factor": 0.1}, "stiffness_factor = 0.1: expected 0.5–2.0"),
        ({"added_mass": math.nan}, "added_mass = nan"),
    ],
)
def test_bad_variants_are_refused(kwargs, message: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=message):
        BridgeVariant("v", **kwargs)


def test_too_light_a_variant_is_refused() -> None:
    bridge = Bridge.uniform([20.0], 2.4317e10, 15000.0, 0.01)
    with pytest.raises(ValueError, match="expected at least half the nominal mass"):
        BridgeVariant("light", added_mass=-9000.0).apply(bridge)


def test_progress_of_a_check_with_variants_never_goes_back() -> None:
    """The nominal bridge and each variant run one after the other: the passages done count
    on from run to run (never less than before, although each run's total grows with its
    refinement), and the last call is every passage of every run, done."""
    bridge = Bridge.uniform([20.0], 2.4317e10, 15000.0, 0.01)
    speeds = tuple(kmh_to_ms(v) for v in np.arange(250.0, 340.1, 10.0))
    base = EurocodeCheckInput(
        bridge, (hslm_a(1), hslm_a(4)), speeds, line_speed=kmh_to_ms(280), variants=VARIANTS[:2]
    )
    calls: list[tuple[int, int]] = []
    res = run_eurocode_check(base, progress=lambda d, n: calls.append((d, n)))
    assert all(b[0] >= a[0] for a, b in pairwise(calls)), calls
    assert all(d <= n for d, n in calls)
    separate = [bridge] + [v.apply(bridge) for v in VARIANTS[:2]]
    n_all = sum(
        int(
            run_eurocode_check(
                dataclasses.replace(base, bridge=b, variants=())
            ).sweep.computed.sum()
        )
        for b in separate
    )
    assert len(res.variants) == 3
    assert calls[-1] == (n_all, n_all)
