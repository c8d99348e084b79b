"""The case record: what a case file (or a workbook) holds, ready for the solver."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from solver.design.service import DesignCase, InteractionRequest
from solver.moving_force.check import EurocodeCheckInput


@dataclass(frozen=True)
class Case:
    """A case read from a file (or a mapping), ready for the solver.

    Attributes
    ----------
    name : str
        Project name.
    source : str
        File name (or a label) used in messages.
    check : EurocodeCheckInput
        The solver input in SI units.
    damping_note : str
        How the damping ratio was obtained.
    section_notes : tuple of str
        EI and mass of each span where they come from a section.
    notes : tuple of str
        Defaults taken and other remarks worth showing to the engineer.
    raw : Mapping
        The parsed file, for the run log.
    interaction : InteractionRequest or None
        The interaction study, when ``[interaction]`` is present and enabled.
    sections : tuple
        The section of each span (:mod:`solver.model.sections`: its dimensions [m], moduli
        [Pa] and ``properties()``) when the spans are given by sections; empty when EI and
        mass are given directly.
    """

    name: str
    source: str
    check: EurocodeCheckInput
    damping_note: str
    section_notes: tuple[str, ...]
    notes: tuple[str, ...]
    raw: Mapping[str, Any]
    interaction: InteractionRequest | None = None
    sections: tuple[Any, ...] = ()

    def design(self) -> DesignCase:
        """The case for the design service (:func:`solver.design.service.run_design`)."""
        return DesignCase(self.name, self.check, self.interaction)
