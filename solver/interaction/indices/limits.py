"""The limits of the running-safety and comfort indices, their sources and their checks.

The limits of the wheel unloading ΔQ/Q0 (filtered and unfiltered) and of the duration of a
loss of contact with their :class:`~solver.provenance.Provenance`, the clauses that name
them, the comfort levels of EN 1990 A2 (re-exported) and the :class:`CheckKind` of each
check (KTH report §2.6, §2.7; see ``docs/interaction-data.md``).
"""

from __future__ import annotations

from solver.eurocode.checks import CheckKind
from solver.eurocode.en1990_a2 import COMFORT_LEVELS, COMFORT_LEVELS_PROVENANCE
from solver.provenance import UNVERIFIED_SINGLE, Provenance

__all__ = [
    "CAR_BODY_ACCELERATION",
    "CLAUSE_COMFORT_ACCELERATION",
    "CLAUSE_CONTACT_LOSS",
    "CLAUSE_DELTA_Q_FILTERED",
    "CLAUSE_DELTA_Q_UNFILTERED",
    "COMFORT_LEVELS",
    "COMFORT_LEVELS_PROVENANCE",
    "CONTACT_LOSS",
    "CONTACT_LOSS_LIMIT",
    "CONTACT_LOSS_LIMIT_PROVENANCE",
    "DELTA_Q_FILTERED",
    "DELTA_Q_LIMIT_FILTERED",
    "DELTA_Q_LIMIT_FILTERED_PROVENANCE",
    "DELTA_Q_LIMIT_UNFILTERED",
    "DELTA_Q_LIMIT_UNFILTERED_PROVENANCE",
    "DELTA_Q_UNFILTERED",
]

DELTA_Q_LIMIT_FILTERED = 0.6
"""Limit of the wheel-unloading ratio ΔQ/Q0 from forces filtered at 20 Hz [-]."""
DELTA_Q_LIMIT_FILTERED_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (EN 14363 quasi-static limit ΔQ/Q0 < 0.6, applied by the report "
    "to forces low-pass filtered at 20 Hz; also the Chinese code)",
    clause="EN 14363",
)
DELTA_Q_LIMIT_UNFILTERED = 0.8
"""Japanese limit of the unfiltered wheel unloading ΔQ/Q0, normal track maintenance [-]."""
DELTA_Q_LIMIT_UNFILTERED_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (RTRI 2007; 0.37 for smooth profiles)",
    clause="RTRI (2007) design standard",
    note="not adopted by the report as a criterion; shown for comparison",
)
CONTACT_LOSS_LIMIT = 0.015
"""Limit of the duration of one loss of contact, unfiltered force [s]."""
CONTACT_LOSS_LIMIT_PROVENANCE = Provenance(
    status=UNVERIFIED_SINGLE,
    source="KTH report §2.6 (Ishida and Matsuo 1999, 15 ms for Y/Q; adopted by the report for "
    "the duration of contact loss)",
)

CLAUSE_DELTA_Q_FILTERED = "EN 14363 ΔQ/Q0 (KTH report §2.6)"
CLAUSE_DELTA_Q_UNFILTERED = "RTRI 2007 ΔQ/Q0 (KTH report §2.6)"
CLAUSE_CONTACT_LOSS = "Ishida and Matsuo 1999 (KTH report §2.6)"
CLAUSE_COMFORT_ACCELERATION = "EN 1990 A2.4.4.3.1, Table A2.9"

DELTA_Q_FILTERED = CheckKind(
    "delta_q_filtered", "filtered wheel unloading ΔQ/Q0", CLAUSE_DELTA_Q_FILTERED
)
CONTACT_LOSS = CheckKind("contact_loss_duration", "duration of contact loss", CLAUSE_CONTACT_LOSS)
CAR_BODY_ACCELERATION = CheckKind(
    "car_body_acceleration", "car-body acceleration", CLAUSE_COMFORT_ACCELERATION
)
DELTA_Q_UNFILTERED = CheckKind(
    "delta_q_unfiltered",
    "unfiltered wheel unloading ΔQ/Q0 (comparison)",
    CLAUSE_DELTA_Q_UNFILTERED,
    role="comparison",
)
"""The running-safety and comfort checks of a passage or a study (KTH report §2.6, §2.7); the
unfiltered wheel unloading is the report's comparison, never part of a verdict."""
