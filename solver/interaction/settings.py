"""What an interaction passage and study are set up with, in a module light to import: the
passage's integration settings (:class:`InteractionSettings`), the modelled track of a study
(report 3.1.3: :func:`default_track_length`, :func:`minimum_track_length`) and the study's
default speeds. :mod:`solver.interaction.passage` and :mod:`solver.interaction.study`
re-export them; the design service and the case files read them without loading the
passage's compiled kernel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from solver.interaction.contact import ContactLaw
from solver.model.bridge import Bridge

__all__ = [
    "APPROACH_LENGTH",
    "TRACK_SECTION",
    "TRACK_SECTION_THREE_SPANS",
    "InteractionSettings",
    "check_track_length",
    "default_study_speeds",
    "default_track_length",
    "minimum_track_length",
]


@dataclass(frozen=True)
class InteractionSettings:
    """How a passage is integrated.

    Parameters
    ----------
    step_length : float
        Distance the train travels per time step [m]; ``dt = step_length / v``. The
        default 0.0375 m is 1/16 of the pad spacing (convergence in docs/interaction.md).
    f_cut : float
        Highest fixed-interface mode kept in the bridge component [Hz]; ``inf`` keeps all.
    residual_flexibility : bool
        Add the static compliance of the truncated modes at the contact points.
    contact : ContactLaw
        Contact law and Hertz data.
    deck_points : tuple of float
        Deck output positions measured from the bridge's left end [m]; default: every
        span's quarter points and mid-span.
    max_contact_dt_ratio : float
        Warn when ``dt`` exceeds this fraction of the contact period of a wheelset on its
        contact spring [-] (0.25: fewer than 4 steps per period; docs/interaction.md).
    refine_contact_loss : bool
        In a study (:func:`solver.interaction.study.run_passage`), run a passage that loses contact
        again with half the step and report that one: where contact is lost the default
        step underestimates the contact-loss duration (by up to 0.5 ms in the full-train
        convergence study, docs/interaction.md; the filtered ΔQ/Q0 is converged to 0.001
        there); half the step is within 0.2 ms. Off by default: it doubles the cost of those
        passages.
    """

    step_length: float = 0.0375
    f_cut: float = 400.0
    residual_flexibility: bool = True
    contact: ContactLaw = field(default_factory=ContactLaw)
    deck_points: tuple[float, ...] = ()
    max_contact_dt_ratio: float = 0.25
    profile_taper: float = 20.0
    refine_contact_loss: bool = False

    def __post_init__(self) -> None:
        if not (self.step_length > 0 and math.isfinite(self.step_length)):
            raise ValueError(
                f"settings.step_length = {self.step_length!r}: expected a positive distance [m]"
            )
        if not self.f_cut > 0:
            raise ValueError(f"settings.f_cut = {self.f_cut!r}: expected > 0 [Hz]")


APPROACH_LENGTH = 150.0
"""Least plain track modelled before and after the bridge (report 3.1.3) [m]."""
TRACK_SECTION = 400.0
"""The report's modelled track section [m] (500 m for three or more spans)."""
TRACK_SECTION_THREE_SPANS = 500.0


def minimum_track_length(bridge: Bridge) -> float:
    """The bridge plus :data:`APPROACH_LENGTH` of plain track on each side [m]."""
    return float(bridge.length + 2.0 * APPROACH_LENGTH)


def default_track_length(bridge: Bridge) -> float:
    """The modelled track of an interaction study (report 3.1.3) [m]: a 400 m section, 500 m
    for three or more spans, and at least :func:`minimum_track_length` (rounded up to a
    metre) where the bridge needs more."""
    section = TRACK_SECTION_THREE_SPANS if bridge.n_spans >= 3 else TRACK_SECTION
    return max(section, float(math.ceil(minimum_track_length(bridge) - 1e-9)))


def check_track_length(bridge: Bridge, length: float, field: str) -> None:
    """ValueError naming ``field`` when ``length`` [m] is shorter than
    :func:`minimum_track_length` of ``bridge``."""
    need = minimum_track_length(bridge)
    if length < need - 1e-9:
        raise ValueError(
            f"{field} = {length:g} m: expected at least the bridge length + 2 × "
            f"{APPROACH_LENGTH:g} m of approach track = {need:g} m"
        )


def default_study_speeds() -> tuple[float, ...]:
    """148–400 km/h in 51 steps (about 5 km/h), the report's range, in m/s."""
    return tuple(float(v) / 3.6 for v in np.linspace(148.0, 400.0, 51))
