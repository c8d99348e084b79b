"""The cases of a study: :class:`StudyCase` with its stable id (a content hash of everything
that determines its result, and the results version), and the expansion of a study into its
sizing, eurocode and interaction cases.
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from solver.interaction.irregularity import (
    LOWER_QUALITY,
)
from solver.model.bridge import Bridge
from solver.studies.parametric.definition import (
    RESULTS_VERSION,
    BridgeVariant,
    InteractionOptions,
    ParametricStudy,
    _digest,
)
from solver.units import ms_to_kmh

__all__ = ["StudyCase"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StudyCase:
    """One independent case of a study.

    Attributes
    ----------
    stage : str
        ``"sizing"``, ``"eurocode"`` or ``"interaction"``.
    variant : BridgeVariant
        The bridge as defined in the study (its id groups the rows of one bridge).
    height : float or None
        The section height of this case [m] (the sized one for later stages).
    params : tuple of (str, object)
        Stage parameters: ``train``, ``speed``, ``quality``, ``realisation``, ``reference``.
    options : object
        The stage's options (EurocodeOptions, SizingOptions + EurocodeOptions, or
        InteractionOptions).
    """

    stage: str
    variant: BridgeVariant
    height: float | None
    params: tuple[tuple[str, object], ...]
    options: Any

    @property
    def id(self) -> str:
        """Stable id from everything that determines the result, and the
        :data:`RESULTS_VERSION` of the solver."""
        opts = self.options
        extra: object = None
        if self.stage == "interaction":
            # the grid (speeds, qualities, realisations) selects cases, it is not part of
            # one; the case's own quality (σ) is
            extra = next((q for q in opts.qualities if q.name == self.param["quality"]), None)
            opts = dataclasses.replace(
                opts, speeds=(1.0,), qualities=(LOWER_QUALITY,), n_realisations=1
            )
        elif self.stage == "eurocode":
            opts = dataclasses.replace(opts, trains=("HSLM-A1",))
        digest = _digest(
            [RESULTS_VERSION, self.stage, self.variant, self.height, self.params, opts, extra]
        )
        return f"{self.stage[:2]}-{digest}"

    @property
    def param(self) -> dict[str, object]:
        """``params`` as a dict."""
        return dict(self.params)

    def bridge(self) -> Bridge:
        """The bridge of the case."""
        return self.variant.bridge(self.height)

    def describe(self) -> str:
        """One line for messages and logs."""
        extra = ", ".join(
            f"{k} {ms_to_kmh(v):.1f} km/h" if k == "speed" else f"{k} {v}"  # type: ignore[arg-type]
            for k, v in self.params
        )
        bridge = self.variant.describe(self.height)
        return f"{self.stage}: {bridge}" + (f"; {extra}" if extra else "")


def sizing_cases(study: ParametricStudy) -> list[StudyCase]:
    """One case per variant to be sized."""
    if study.sizing is None:
        return []
    return [
        StudyCase("sizing", b, None, (), (study.sizing, study.eurocode))
        for b in study.bridges
        if b.sized
    ]


def eurocode_cases(study: ParametricStudy, heights: Mapping[str, float | None]) -> list[StudyCase]:
    """One case per bridge (with a known height) and train."""
    opt = study.eurocode
    if opt is None:
        return []
    return [
        StudyCase("eurocode", b, heights[b.id], (("train", t),), opt)
        for b in study.bridges
        if b.id in heights
        for t in opt.trains
    ]


def interaction_cases(
    study: ParametricStudy, heights: Mapping[str, float | None], trains: Mapping[str, int]
) -> list[StudyCase]:
    """One case per bridge, speed, quality, realisation and reference, sorted by bridge and
    speed (neighbouring cases share the bridge model and the time-step operator)."""
    opt = study.interaction
    if opt is None:
        return []
    out: list[StudyCase] = []
    for b in study.bridges:
        if b.id not in heights or b.id not in trains:
            continue
        h, t = heights[b.id], int(trains[b.id])
        for v in opt.speeds:
            jobs: list[tuple[str, str, int | None]] = []
            for q in opt.qualities:
                for j in range(opt.n_realisations):
                    jobs.append(("bridge", q.name, j))
                    if opt.references:
                        jobs.append(("plain track", q.name, j))
            if opt.references:
                jobs.append(("smooth", "smooth", None))
            for ref, qname, real in jobs:
                params: tuple[tuple[str, object], ...] = (
                    ("train", f"HSLM-A{t}"),
                    ("speed", v),
                    ("reference", ref),
                    ("quality", qname),
                    ("realisation", real),
                )
                out.append(StudyCase("interaction", b, h, params, opt))
    return out


def n_interaction_cases(opt: InteractionOptions | None) -> int:
    """Interaction cases of one bridge."""
    if opt is None:
        return 0
    per_speed = len(opt.qualities) * opt.n_realisations * (2 if opt.references else 1)
    return len(opt.speeds) * (per_speed + (1 if opt.references else 0))
