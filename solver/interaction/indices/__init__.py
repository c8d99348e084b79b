"""Running-safety and comfort indices from interaction results.

Post-processing only (KTH report §2.6, §2.7, §3.1.4; see ``docs/interaction-data.md``):

- :mod:`~solver.interaction.indices.filters` — the 20 Hz low-pass filter, its amplitude
  response and its settling time;
- :mod:`~solver.interaction.indices.wheel_forces` — the wheel-unloading ratio ΔQ/Q0, the
  intervals and durations of loss of wheel–rail contact;
- :mod:`~solver.interaction.indices.windows` — time windows, the report's extraction window
  of a carriage and their masks;
- :mod:`~solver.interaction.indices.car_body` — car-body accelerations at the centre and the
  ends;
- :mod:`~solver.interaction.indices.limits` — the limits, their sources and the check kinds;
- :mod:`~solver.interaction.indices.running_safety` — the indices of a passage with their
  governing points and their checks.

Every public name is re-exported here.

Conventions
-----------
* Time is the last axis: wheel–rail forces ``Q`` shape (n_wheels, n_t) [N], car-body
  histories shape (n_bodies, n_t).
* ``Q`` is the vertical wheel–rail contact force, positive in compression; ``Q0`` the static
  wheel load [N]; ``Q ≤ 0`` means loss of contact.
* Car body: bounce ``z`` positive downward [m], pitch ``θ`` positive when the front end goes
  down [rad], so ``z_front = z + l_front θ`` and ``z_rear = z − l_rear θ``.
* The train runs towards +x at constant speed.
"""

from __future__ import annotations

from solver.interaction.indices.car_body import CarBodyAcceleration, car_body_acceleration
from solver.interaction.indices.filters import (
    FILTER_CUTOFF,
    FILTER_END_TOLERANCE,
    FILTER_ORDER,
    filter_settling_time,
    lowpass,
    lowpass_gain,
)
from solver.interaction.indices.limits import (
    CAR_BODY_ACCELERATION,
    CLAUSE_COMFORT_ACCELERATION,
    CLAUSE_CONTACT_LOSS,
    CLAUSE_DELTA_Q_FILTERED,
    CLAUSE_DELTA_Q_UNFILTERED,
    COMFORT_LEVELS,
    COMFORT_LEVELS_PROVENANCE,
    CONTACT_LOSS,
    CONTACT_LOSS_LIMIT,
    CONTACT_LOSS_LIMIT_PROVENANCE,
    DELTA_Q_FILTERED,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_FILTERED_PROVENANCE,
    DELTA_Q_LIMIT_UNFILTERED,
    DELTA_Q_LIMIT_UNFILTERED_PROVENANCE,
    DELTA_Q_UNFILTERED,
)
from solver.interaction.indices.running_safety import (
    GoverningPoint,
    RunningSafetyIndices,
    running_safety_indices,
)
from solver.interaction.indices.wheel_forces import (
    contact_loss_intervals,
    max_contact_loss_duration,
    wheel_unloading,
)
from solver.interaction.indices.windows import TimeWindow, extraction_window, window_masks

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
    "FILTER_CUTOFF",
    "FILTER_END_TOLERANCE",
    "FILTER_ORDER",
    "CarBodyAcceleration",
    "GoverningPoint",
    "RunningSafetyIndices",
    "TimeWindow",
    "car_body_acceleration",
    "contact_loss_intervals",
    "extraction_window",
    "filter_settling_time",
    "lowpass",
    "lowpass_gain",
    "max_contact_loss_duration",
    "running_safety_indices",
    "wheel_unloading",
    "window_masks",
]
