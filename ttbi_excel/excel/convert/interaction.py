"""The workbook inputs of the train–track–bridge interaction analysis.

The interaction analysis (Analysis ▸ Method = Interaction or Both) becomes the case file's
``[interaction]`` table (train ``"critical"``, the interaction speed range, the track
quality, realisations, seed and the pad stiffness), parsed like a case file into
:class:`~solver.design.service.InteractionRequest`; :func:`interaction_study` then builds the
solver's :class:`~solver.interaction.study.InteractionStudy` for the critical train, with the whole
slab-track model of the Track sheet. The Limits sheet's running-safety and comfort limits
and the Track sheet are workbook-only inputs, checked here (:class:`WorkbookInteraction`).

Units: the Track sheet's cells are in GPa, cm², cm⁴, MN/m, kN·s/m and MN/m³
(:data:`_TRACK_SI` turns them into SI); the contact-loss limit is in ms, the
car-body acceleration in m/s².
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields, is_dataclass
from typing import TYPE_CHECKING, Any

from solver.design.rules import hslm_a_number, maximum_design_speed
from solver.eurocode.en1990_a2 import COMFORT_LEVELS
from solver.interaction.indices import (
    CAR_BODY_ACCELERATION,
    CONTACT_LOSS,
    DELTA_Q_FILTERED,
    DELTA_Q_UNFILTERED,
)
from solver.interaction.settings import APPROACH_LENGTH, TRACK_SECTION, default_track_length
from solver.interaction.study import InteractionStudy
from solver.interaction.track import BeamLayer, SlabTrack
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert.cells import _FieldReader
from ttbi_excel.excel.convert.messages import Loc, Message
from ttbi_excel.excel.reader import WorkbookInput
from ttbi_excel.io.casefile import Case

if TYPE_CHECKING:
    from ttbi_excel.excel.convert.conversion import Conversion


LIMIT_CHECK_KEYS = {
    "unloading": DELTA_Q_FILTERED.key,
    "unloading_unfiltered": DELTA_Q_UNFILTERED.key,
    "contact_loss_s": CONTACT_LOSS.key,
    "carbody_acceleration": CAR_BODY_ACCELERATION.key,
}
"""A limit of :attr:`WorkbookInteraction.limits` → the key of the check it limits."""


@dataclass(frozen=True)
class WorkbookInteraction:
    """Workbook inputs of the train–track–bridge interaction analysis.

    The speeds, realisations, quality and seed also reach the case mapping's
    ``[interaction]`` table (and so :attr:`Case.interaction <ttbi_excel.io.casefile.Case>`)
    when the analysis is requested; :func:`interaction_study` combines both.

    Attributes
    ----------
    requested : bool
        The method asks for the interaction analysis.
    realisations : int
        Irregularity profiles per speed.
    track_quality : str
        ``"lower"`` or ``"higher"``.
    seed : int
        Master seed of the profile generator.
    limits : dict
        Running-safety and comfort limits: ``unloading`` [-], ``unloading_unfiltered`` [-],
        ``contact_loss_s`` [s], ``carbody_acceleration`` [m/s²].
    track : dict
        The track model in SI units (``rail_E`` [Pa], ``rail_A`` [m²], ``rail_I`` [m⁴],
        ``rail_density`` [kg/m³], ``slab_E`` [Pa], ``slab_A`` [m²], ``slab_I`` [m⁴],
        ``slab_density`` [kg/m³], ``pad_k`` [N/m], ``pad_c`` [N s/m], ``pad_spacing`` [m],
        ``bed_modulus`` [N/m³], ``bed_width_embankment`` [m], ``bed_width_bridge`` [m]).
    """

    requested: bool
    realisations: int
    track_quality: str
    seed: int
    limits: dict[str, float]
    track: dict[str, float]

    def check_limits(self) -> tuple[tuple[str, float], ...]:
        """The Limits sheet's running-safety and comfort limits by check key (SI), as the
        design service takes them (:attr:`solver.design.service.InteractionRequest.limits`)."""
        return tuple(
            (LIMIT_CHECK_KEYS[k], float(v)) for k, v in self.limits.items() if k in LIMIT_CHECK_KEYS
        )

    def slab_track(self) -> SlabTrack:
        """The slab track of the Track sheet (solver units)."""
        t = self.track
        return SlabTrack(
            rail=BeamLayer(
                E=t["rail_E"], area=t["rail_A"], inertia=t["rail_I"], density=t["rail_density"]
            ),
            slab=BeamLayer(
                E=t["slab_E"], area=t["slab_A"], inertia=t["slab_I"], density=t["slab_density"]
            ),
            pad_stiffness=t["pad_k"],
            pad_damping=t["pad_c"],
            pad_spacing=t["pad_spacing"],
            bed_modulus=t["bed_modulus"],
            bed_width_embankment=t["bed_width_embankment"],
            bed_width_bridge=t["bed_width_bridge"],
        )


INTERACTION_SPEEDS = (
    ("min", "in_int_speed_min"),
    ("max", "in_int_speed_max"),
    ("step", "in_int_speed_step"),
)
"""``[interaction] speed_kmh`` key → its input field [km/h]."""

_TRACK_SI = {
    "rail_E": 1e9,
    "rail_A": 1e-4,
    "rail_I": 1e-8,
    "rail_density": 1.0,
    "slab_E": 1e9,
    "slab_A": 1.0,
    "slab_I": 1.0,
    "slab_density": 1.0,
    "pad_k": 1e6,
    "pad_c": 1e3,
    "pad_spacing": 1.0,
    "bed_modulus": 1e6,
    "bed_width_embankment": 1.0,
    "bed_width_bridge": 1.0,
}
"""Track-sheet cell unit → SI factor (GPa, cm², cm⁴, MN/m, kN·s/m, MN/m³)."""


class _InteractionInputs(_FieldReader):
    """The interaction inputs and the case mapping's ``[interaction]`` table."""

    def interaction(self, method: str | None, m: dict[str, Any]) -> WorkbookInteraction | None:
        """The interaction inputs (checked whatever the method); when the method asks for the
        analysis, also the case mapping's ``[interaction]`` table."""
        reps = self.local_number("in_realisations", "integer")
        seed = self.local_number("in_seed", "integer")
        quality = self.local_choice("in_track_quality")
        speeds = {key: self.local_number(name) for key, name in INTERACTION_SPEEDS}
        lo, hi = self.fv("in_int_speed_min"), self.fv("in_int_speed_max")
        v_lo, v_hi = speeds["min"], speeds["max"]
        if (
            lo is not None
            and hi is not None
            and v_lo is not None
            and v_hi is not None
            and v_hi < v_lo
        ):
            self.msgs.append(
                Message(
                    "ERROR",
                    f"{lo.where}:{hi.ref.local}",
                    f"(min = {v_lo:g}, max = {v_hi:g})",
                    "max >= min (the interaction speed range is upside down or empty)",
                    "[interaction] speed_kmh",
                )
            )
            speeds["max"] = None
        lims = {
            "unloading": self.local_number("in_lim_unloading"),
            "unloading_unfiltered": self.local_number("in_lim_unloading_unfiltered"),
            "contact_loss_s": self.local_number("in_lim_contact_loss"),
        }
        car = self.local_number("in_lim_carbody")
        comfort = self.raw("in_comfort")
        if car is None and isinstance(comfort, str) and comfort.lower() in COMFORT_LEVELS:
            car = COMFORT_LEVELS[comfort.lower()]
        lims["carbody_acceleration"] = car
        track: dict[str, float | None] = {}
        for f in sc.INPUT_FIELDS:
            if f.sheet == sc.SHEET_TRACK and f.name != "in_track_mass":
                x = self.local_number(f.name)
                key = f.name.removeprefix("in_")
                track[key] = None if x is None else x * _TRACK_SI[key]
        if method is None or reps is None or seed is None or quality is None:
            return None
        if any(v is None for v in (*lims.values(), *track.values(), *speeds.values())):
            return None
        if lims["contact_loss_s"] is not None:
            lims["contact_loss_s"] *= 1e-3
        settings = WorkbookInteraction(
            requested=method in (sc.METHOD_INTERACTION, sc.METHOD_BOTH),
            realisations=int(reps),
            track_quality=quality,
            seed=int(seed),
            limits={k: float(v) for k, v in lims.items() if v is not None},
            track={k: float(v) for k, v in track.items() if v is not None},
        )
        if settings.requested:
            self.interaction_table(m, settings, speeds)
        return settings

    def interaction_table(
        self, m: dict[str, Any], it: WorkbookInteraction, speeds: Mapping[str, float | None]
    ) -> None:
        """The case file's ``[interaction]`` table of a requested analysis, with the cell
        of every key (docs/case-file.md)."""
        w = "[interaction]"
        method = self.fv("in_method")
        if method is not None:
            self.locs[w] = Loc(method.where)
            self.locs[f"{w} train"] = Loc(method.where)
        for key, name in INTERACTION_SPEEDS:
            self.loc_field(f"{w} speed_kmh {key}", name)
        lo, hi = self.fv("in_int_speed_min"), self.fv("in_int_speed_max")
        if lo is not None and hi is not None:
            self.locs[f"{w} speed_kmh"] = Loc(f"{lo.where}:{hi.ref.local}")
        for key, name in (
            ("realisations", "in_realisations"),
            ("seed", "in_seed"),
            ("qualities", "in_track_quality"),
            ("qualities[0]", "in_track_quality"),
            ("pad_stiffness_MN_per_m", "in_pad_k"),
        ):
            self.loc_field(f"{w} {key}", name)
        m["interaction"] = {
            "train": "critical",
            "speed_kmh": dict(speeds),
            "qualities": [it.track_quality],
            "realisations": it.realisations,
            "seed": it.seed,
            "pad_stiffness_MN_per_m": it.track["pad_k"] / 1e6,
        }


def _where(inp: WorkbookInput, name: str) -> str:
    """``Sheet!Cell`` of an input field (where the template has it when it was not read)."""
    f = inp.fields.get(name)
    if f is not None:
        return f.where
    ref = sc.input_field(name).ref
    return f"{ref.sheet}!{ref.local}"


def _interaction_messages(
    case: Case, it: WorkbookInteraction, inp: WorkbookInput, method: str
) -> list[Message]:
    """What the parsed case says about a requested interaction analysis: the critical train
    must come from an HSLM-A train of the check, some speed must be checked, and notes on
    what the workbook chose for the engineer."""
    out: list[Message] = []
    inter = case.interaction
    if inter is None:  # the [interaction] table was not built: its inputs were reported
        return out
    chk = case.check
    if not any(hslm_a_number(train.name) is not None for train in chk.trains):
        table = inp.tables.get(sc.TRAINS.name)
        where = (table.ref if table is not None else sc.TRAINS.ref).column(0)
        out.append(
            Message(
                "ERROR",
                where,
                ", ".join(repr(train.name) for train in chk.trains),
                f"at least one HSLM-A train (HSLM-A, or HSLM-A1 … HSLM-A10) among the trains to "
                f"run: Method = {method!r} ({_where(inp, 'in_method')}) runs the interaction "
                "analysis with the critical HSLM-A train of the moving-force check",
            )
        )
    top = maximum_design_speed(ms_to_kmh(chk.line_speed))
    v = [ms_to_kmh(x) for x in inter.speeds]
    if min(v) > top + 1e-9:
        out.append(
            Message(
                "ERROR",
                _where(inp, "in_int_speed_min"),
                f"{min(v):g}",
                f"a lowest interaction speed <= 1.2 × line speed = {top:.1f} km/h (the checks use "
                "the speeds up to 1.2 × line speed; none would be checked)",
                "[interaction] speed_kmh min",
            )
        )
    elif max(v) < top - 1e-6:
        out.append(
            Message(
                "WARNING",
                _where(inp, "in_int_speed_max"),
                f"{max(v):g}",
                f"the interaction speeds end below 1.2 × line speed = {top:.1f} km/h: the "
                "running-safety and comfort checks cover the speeds run only",
            )
        )
    elif max(v) > top + 1e-6:
        out.append(
            Message(
                "NOTE",
                _where(inp, "in_int_speed_max"),
                "",
                f"interaction speeds above 1.2 × line speed = {top:.1f} km/h are on the "
                "Interaction sheet but not checked",
            )
        )
    length = default_track_length(chk.bridge)
    if length > TRACK_SECTION:
        out.append(
            Message(
                "NOTE",
                "",
                "",
                f"interaction: {length:g} m of track modelled (the report's section "
                f"of {TRACK_SECTION:g} m, 500 m for three or more spans, holding the bridge and "
                f"{APPROACH_LENGTH:g} m of plain track on each side; docs/case-file.md "
                "[interaction] track_length)",
            )
        )
    if chk.track == "ballasted":
        out.append(
            Message(
                "WARNING",
                _where(inp, "in_track_type"),
                repr(chk.track),
                "the interaction analysis models the slab track of the Track sheet (report "
                "Table 2.2); the workbook has no ballasted-track model for it",
            )
        )
    if not _close(it.slab_track(), SlabTrack(pad_stiffness=it.track["pad_k"])):
        out.append(
            Message(
                "NOTE",
                f"{sc.SHEET_TRACK} (sheet)",
                "",
                "the Track sheet's rail, slab, pad damping, spacing or bed differ from ttbi's "
                "defaults: the equivalent case file in the Log holds only the pad stiffness of "
                "them, so `ttbi check` on it models the default slab track",
            )
        )
    return out


def _close(a: object, b: object) -> bool:
    """Dataclasses (nested) equal up to the rounding of the unit conversion."""
    if is_dataclass(a) and is_dataclass(b):
        return type(a) is type(b) and all(
            _close(getattr(a, f.name), getattr(b, f.name)) for f in fields(a)
        )
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-12)
    return a == b


def interaction_study(conv: Conversion, train: int) -> InteractionStudy:
    """The solver's study input of a workbook whose method asks for the interaction analysis.

    The case's interaction request (speeds, quality, realisations, seed: the ``[interaction]``
    table, as ``ttbi check`` builds it) with the whole slab track of the Track sheet and the
    Limits sheet's limits, which :func:`convert_inputs` puts into it
    (:meth:`solver.design.service.InteractionRequest.study`).

    Parameters
    ----------
    conv : Conversion
        Converted inputs without errors, the analysis requested.
    train : int
        HSLM-A number (1..10): the critical train of the moving-force check
        (:func:`solver.design.rules.critical_hslm_train`).

    Returns
    -------
    InteractionStudy
    """
    case, it = conv.case, conv.interaction
    if case is None or case.interaction is None or it is None or not it.requested:
        raise ValueError(
            "interaction_study: the workbook does not ask for an interaction "
            "analysis (Analysis ▸ Method) or its inputs have errors"
        )
    return case.interaction.study(case.check.bridge, train)
