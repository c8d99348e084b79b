"""A check without load effects (``load_effects=False``, what a sizing search evaluates on its
way) gives the same limit checks, bit for bit, as the whole check: the second method is the
whole check itself, on a simply supported span and a two-span continuous bridge."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from solver.model.bridge import Bridge
from solver.model.trains import hslm_a
from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check


@pytest.mark.parametrize("spans", [[20.0], [18.0, 24.0]])
def test_limit_checks_do_not_depend_on_the_load_effects(spans: list[float]) -> None:
    bridge = Bridge.uniform(spans, EI=2.4317e10, mass=15000.0, damping=0.01)
    speeds = tuple(np.arange(200.0, 384.1, 8.0) / 3.6)
    inp = EurocodeCheckInput(bridge, (hslm_a(1), hslm_a(7)), speeds, line_speed=320 / 3.6)
    whole = run_eurocode_check(inp)
    light = run_eurocode_check(dataclasses.replace(inp, load_effects=False))
    assert whole.design_load_effects and not light.design_load_effects
    assert light.sweep.max_moment is None and whole.sweep.max_moment is not None
    np.testing.assert_array_equal(light.sweep.speeds, whole.sweep.speeds)
    np.testing.assert_array_equal(light.sweep.max_displacement, whole.sweep.max_displacement)
    np.testing.assert_array_equal(light.sweep.max_acceleration, whole.sweep.max_acceleration)
    assert [(c.key, c.span, c.value, c.limit, c.passed) for c in light.checks] == [
        (c.key, c.span, c.value, c.limit, c.passed) for c in whole.checks
    ]
