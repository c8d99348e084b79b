"""The design rules, each named once (solver.design.rules), and their users agree on them."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from solver.design.rules import (
    critical_hslm_train,
    critical_train,
    damping_material,
    hslm_a_number,
    maximum_design_speed,
)
from solver.eurocode.checks import COMFORT_HSLM, DECK_ACCELERATION
from solver.model.bridge import Bridge
from solver.model.trains import trains_by_name
from solver.moving_force.check import EurocodeCheckInput, run_eurocode_check
from solver.studies import parametric
from solver.units import kmh_to_ms

SPEEDS = tuple(kmh_to_ms(v) for v in range(200, 361, 10))
BRIDGE = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
TRAINS = ("HSLM-A1", "HSLM-A4", "HSLM-A8")


def test_critical_train_is_the_train_of_the_deciding_limit() -> None:
    """Reference: the report's rule (3.1.2), the train governing the larger-utilised of the
    deck acceleration and the HSLM comfort deflection — by hand on given utilisations; a
    user train never becomes the critical HSLM-A train; NaN utilisations are skipped."""
    rows = [
        ("HSLM-A2", DECK_ACCELERATION.key, 0.5),
        ("HSLM-A7", COMFORT_HSLM.key, 0.9),
        ("HSLM-A3", COMFORT_HSLM.key, float("nan")),
        ("my train", COMFORT_HSLM.key, 2.0),
        ("HSLM-A9", "deflection_l600", 3.0),  # not a deciding limit
    ]
    assert critical_train(rows) == 7
    assert critical_train([("my train", DECK_ACCELERATION.key, 1.0)]) is None


def test_the_check_and_the_study_stage_pick_the_same_critical_train() -> None:
    """Two paths, one rule: the check of several trains (the case file, the workbook) and the
    study's Eurocode rows of one check per train give the same critical train; on this
    acceleration-governed bridge it is the train with the largest deck acceleration of the
    sweep's own envelope (argmax over the trains)."""
    trains = tuple(t for name in TRAINS for t in trains_by_name(name))
    inp = EurocodeCheckInput(BRIDGE, trains, SPEEDS, line_speed=kmh_to_ms(300.0))
    res = run_eurocode_check(inp)
    best = int(np.nanargmax(np.nanmax(res.sweep.max_acceleration, axis=(1, 2))))
    assert critical_hslm_train(res) == hslm_a_number(res.sweep.train_names[best])
    rows = []
    for t in trains:
        one = run_eurocode_check(
            EurocodeCheckInput(BRIDGE, (t,), SPEEDS, line_speed=inp.line_speed)
        )
        acc = next(c for c in one.checks if c.key == DECK_ACCELERATION.key)
        comfort = max(
            (c for c in one.checks if c.key == COMFORT_HSLM.key), key=lambda c: c.utilisation
        )
        rows.append(
            {
                "status": "done",
                "train": t.name,
                "deck_acceleration_utilisation": acc.utilisation,
                "comfort_deflection_utilisation": comfort.utilisation,
            }
        )
    assert parametric.critical_train(pd.DataFrame(rows)) == critical_hslm_train(res)


def test_critical_train_of_a_check_without_hslm_a_is_an_input_problem() -> None:
    from solver.model.trains import user_train

    t = user_train("mine", [0.0, 3.0], [150e3, 150e3])
    res = run_eurocode_check(EurocodeCheckInput(BRIDGE, (t,), SPEEDS, line_speed=kmh_to_ms(300.0)))
    with pytest.raises(ValueError, match="name the train"):
        critical_hslm_train(res)


def test_damping_material_speed_range_and_names() -> None:
    """References: the report's rule (3.1.1: concrete spans > 30 m prestressed, composite
    steel), EN 1991-2 6.4.6.2(1) (1.2 × the line speed) and the train names of Table 6.3."""
    assert damping_material(True, 12.0) == "steel"
    assert damping_material(False, 30.0) == "reinforced"
    assert damping_material(False, 30.5) == "prestressed"
    assert maximum_design_speed(320.0) == pytest.approx(384.0)
    assert [hslm_a_number(n) for n in ("HSLM-A7", "hslm a10", "HSLMA3", "HSLM-A", "HSLM-A11")] == [
        7,
        10,
        3,
        None,
        None,
    ]
