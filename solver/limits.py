"""Limits on the size of an analysis, checked before any large array is allocated.

An input that is legal but would make the work explode (a span typed in mm, EI in N mm²,
a speed step of 10⁻⁶ km/h) must stop with a clear message, not exhaust the memory or hang.
Front ends check the counts they read against these limits and name the input; the solver
checks the work it derives from them (time steps per passage, table sizes) and raises
:class:`WorkLimitError`, which front ends report as an input problem. docs/reliability.md
lists them.
"""

from __future__ import annotations

__all__ = [
    "MAX_AXLES",
    "MAX_ELEMENTS",
    "MAX_LOAD_STEPS",
    "MAX_MODES",
    "MAX_PASSAGES",
    "MAX_PROFILE_POINTS",
    "MAX_SPANS",
    "MAX_SPEEDS",
    "MAX_TABLE_ENTRIES",
    "MAX_TIME_STEPS",
    "MAX_TRACK_ELEMENTS",
    "WorkLimitError",
]

MAX_SPANS = 50
"""Spans of one bridge [-]."""

MAX_SPEEDS = 2000
"""Speeds of one moving-force sweep [-] (150–400 km/h at 0.125 km/h)."""

MAX_AXLES = 1000
"""Axles of one train [-] (an HSLM-A train has at most 100)."""

MAX_PASSAGES = 200_000
"""Passages of one moving-force check [-]: trains × speeds × (1 + bridge variants); ten
HSLM-A trains at the most speeds with the most variants (10 × 2000 × 9) stay within."""

MAX_ELEMENTS = 20000
"""Beam elements of one bridge model [-]."""

MAX_MODES = 40
"""Modes of one modal basis [-]."""

MAX_LOAD_STEPS = 2_000_000
"""Load steps of one passage of the moving-force sweep [-]."""

MAX_TABLE_ENTRIES = 200_000_000
"""Entries of the modal-load tables of one speed band [-] (1.6 GB of float64)."""

MAX_TRACK_ELEMENTS = 100_000
"""Rail elements of one train–track–bridge model [-] (60 km of track at 0.6 m)."""

MAX_TIME_STEPS = 2_000_000
"""Time steps of one interaction passage [-] (75 km of travel at 0.0375 m)."""

MAX_PROFILE_POINTS = 2_000_000
"""Points of one irregularity profile [-] (100 km at the 0.05 m step of synthesised profiles),
read from a file or synthesised."""


class WorkLimitError(ValueError):
    """The analysis asked for is larger than a limit of this module.

    The message names the quantity, its value, the limit and the inputs that set it (so that
    a unit slip can be found); front ends report it as an input problem (exit code 2).
    """
