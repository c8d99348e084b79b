"""The rules a design applies, each named once; the front ends and the studies call these.

- :func:`critical_train`: the one train of the interaction analysis (KTH report 3.1.2: "the
  critical train for the deciding design limit").
- :func:`damping_material`: the EN 1991-2 Table 6.6 material of a bridge when the user names
  none (the report's rule, 3.1.1).
- :func:`maximum_design_speed`: the top of the speed range, 1.2 × the line speed
  (EN 1991-2 6.4.6.2(1)); :data:`MAXIMUM_SPEED_FACTOR`.
- :func:`default_track_length`: the modelled track of an interaction study (report 3.1.3),
  with :data:`APPROACH_LENGTH` of plain track before and after the bridge.
- :func:`hslm_a_number`: the number of an HSLM-A train from its name.

Rules that a lower wing applies itself live there (the speed factor in
:mod:`solver.eurocode.en1991_2`, the track length in :mod:`solver.interaction.study`, the
train names in :mod:`solver.model.trains`) and are named here too, so that a front end needs
this module alone.
"""

from __future__ import annotations

from collections.abc import Iterable

from solver.eurocode.checks import COMFORT_HSLM, DECK_ACCELERATION
from solver.eurocode.en1991_2 import MAXIMUM_SPEED_FACTOR, maximum_design_speed
from solver.interaction.settings import (
    APPROACH_LENGTH,
    default_track_length,
    minimum_track_length,
)
from solver.model.trains import hslm_a_number
from solver.moving_force.check import EurocodeCheckResult

__all__ = [
    "APPROACH_LENGTH",
    "CONCRETE_PRESTRESSED_FROM",
    "DECIDING_CHECKS",
    "MAXIMUM_SPEED_FACTOR",
    "critical_hslm_train",
    "critical_train",
    "damping_material",
    "default_track_length",
    "hslm_a_number",
    "maximum_design_speed",
    "minimum_track_length",
]

DECIDING_CHECKS = (DECK_ACCELERATION.key, COMFORT_HSLM.key)
"""The design limits whose governing train is the critical train: the deck acceleration and
the HSLM deck deflection for comfort (the criteria of the report's sizing)."""

CONCRETE_PRESTRESSED_FROM = 30.0
"""Concrete spans longer than this are taken as prestressed for Table 6.6 (report 3.1.1) [m]."""


def critical_train(utilisations: Iterable[tuple[str, str, float]]) -> int | None:
    """The HSLM-A train of the deciding design limit.

    Among ``(train name, check key, utilisation)`` of the :data:`DECIDING_CHECKS`, the
    HSLM-A train with the largest utilisation (KTH report 3.1.2); None when no HSLM-A train
    is among them. For a bridge governed by its deck acceleration this is the HSLM-A train
    with the largest deck acceleration.
    """
    best, best_u = None, -float("inf")
    for train, key, u in utilisations:
        n = hslm_a_number(train)
        if n is not None and key in DECIDING_CHECKS and u == u and u > best_u:
            best, best_u = n, u
    return best


def critical_hslm_train(check: EurocodeCheckResult) -> int:
    """:func:`critical_train` of a moving-force check over several trains
    (:meth:`~solver.moving_force.check.EurocodeCheckResult.train_utilisations`); ValueError
    naming the input when the check ran no HSLM-A train."""
    n = critical_train(check.train_utilisations())
    if n is None:
        raise ValueError(
            "interaction.train = 'critical': the moving-force check ran no HSLM-A train; "
            "name the train (e.g. 'HSLM-A1')"
        )
    return n


def damping_material(steel: bool, longest_span: float) -> str:
    """The EN 1991-2 Table 6.6 material of a bridge whose material is not given (report
    3.1.1): ``"steel"`` for steel and composite bridges; concrete spans longer than
    :data:`CONCRETE_PRESTRESSED_FROM` are ``"prestressed"``, shorter ones ``"reinforced"``.

    Parameters
    ----------
    steel : bool
        Steel or steel–concrete composite.
    longest_span : float
        The longest span [m].
    """
    if steel:
        return "steel"
    return "prestressed" if longest_span > CONCRETE_PRESTRESSED_FROM else "reinforced"
