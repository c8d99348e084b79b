"""The workbook inputs → the case mapping → a parsed :class:`~ttbi_excel.io.casefile.Case`.

:func:`convert_inputs` builds the case mapping sheet by sheet (:class:`_Builder`), parses it
like a case file, moves every problem the parser reports to its ``Sheet!Cell`` and adds the
checks of a requested interaction analysis; :class:`Conversion` holds the outcome.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import parse_ref
from ttbi_excel.excel.convert.analysis_trains import _AnalysisSheets
from ttbi_excel.excel.convert.interaction import (
    WorkbookInteraction,
    _interaction_messages,
    _InteractionInputs,
)
from ttbi_excel.excel.convert.messages import (
    EchoLine,
    Loc,
    Message,
    _contains_reported,
    _inside,
    translate,
)
from ttbi_excel.excel.convert.project_bridge import _ProjectBridgeSheets
from ttbi_excel.excel.reader import WorkbookInput
from ttbi_excel.io.casefile import Case, parse_case
from ttbi_excel.io.errors import InputError


@dataclass
class Conversion:
    """Outcome of :func:`convert_inputs`.

    Attributes
    ----------
    case : Case or None
        The solver input; None when there are errors.
    mapping : dict
        The case-file mapping built from the workbook.
    locations : dict
        Case-file location → :class:`Loc`.
    messages : list of Message
        Errors (then ``case`` is None), warnings and notes.
    method : str
        One of :data:`ttbi_excel.excel.schema.METHODS`.
    interaction : WorkbookInteraction or None
    report : dict
        Report-only texts: ``name``, ``reference``, ``engineer``, ``structure``,
        ``checker``, ``revision``, ``date`` (``""`` when blank).
    echo : list of EchoLine
    """

    case: Case | None
    mapping: dict[str, Any]
    locations: dict[str, Loc]
    messages: list[Message]
    method: str
    interaction: WorkbookInteraction | None
    report: dict[str, str]
    echo: list[EchoLine] = field(default_factory=list)

    @property
    def errors(self) -> list[Message]:
        """The messages of level ERROR."""
        return [m for m in self.messages if m.level == "ERROR"]

    def raise_if_errors(self, source: str) -> None:
        """Raise :class:`InputError` listing every error."""
        if self.errors:
            raise InputError(source, [m.problem() for m in self.errors])


class _Builder(_ProjectBridgeSheets, _AnalysisSheets, _InteractionInputs):
    """The case mapping of a workbook, built sheet by sheet, with the cell of every
    case-file location and the messages of the checks made here."""


def convert_inputs(inp: WorkbookInput) -> Conversion:
    """Build the case mapping from the workbook inputs and parse it.

    Parameters
    ----------
    inp : WorkbookInput
        From :func:`ttbi_excel.excel.reader.read_inputs`.

    Returns
    -------
    Conversion
        ``case`` is None when any ERROR message is present.
    """
    if inp.problems and not inp.fields and not inp.tables:
        # nothing could be read (another workbook, every input sheet gone): only the reasons
        return Conversion(
            case=None,
            mapping={},
            locations={},
            messages=[Message("ERROR", p.where, p.value, p.expected) for p in inp.problems],
            method=sc.METHOD_EUROCODE,
            interaction=None,
            report={},
        )
    bld = _Builder(inp)
    mapping: dict[str, Any] = {}
    report = bld.project(mapping)
    bld.bridge(mapping)
    bld.analysis(mapping)
    bld.figure(mapping)
    bld.variants(mapping)
    method = bld.local_choice("in_method")
    settings = bld.interaction(method, mapping)
    bld.echo_all()
    structural = [Message("ERROR", p.where, p.value, p.expected) for p in inp.problems]
    refused = [r for w in inp.refused if (r := parse_ref(w)) is not None]
    # a refused cell (a formula without its value, a cell error) reads as blank: what the
    # builder finds there, or at a range holding it, follows from the reported problem
    own = [
        m
        for m in bld.msgs
        if m.level == "ERROR" and not _inside(m.where, refused) and m.where not in inp.refused
    ]
    reported = [r for m in own if (r := parse_ref(m.where)) is not None] + refused
    own_cells = {m.where for m in own}
    unreadable = [r for w in inp.unreadable if (r := parse_ref(w)) is not None] + refused
    # the case-file keys of refused cells: a problem that names one (a speed range left
    # without the line speed it defaults from) follows from the refused cell too
    refused_keys = {
        key.split()[-1] for key, loc in bld.locs.items() if loc.where in inp.refused and " " in key
    }
    case: Case | None = None
    parsed: list[Message] = []
    try:
        case = parse_case(mapping, inp.label)
    except InputError as exc:
        for p in exc.problems:
            msg = translate(p, bld.locs, inp.label)
            if (
                _inside(msg.where, unreadable)
                or _contains_reported(msg.where, reported)
                or msg.where in own_cells
                or any(k in p.expected for k in refused_keys)
            ):
                continue
            parsed.append(msg)
    seen: set[tuple[str, str, str]] = set()
    errors: list[Message] = []
    for msg in [*structural, *own, *parsed]:
        k = (msg.where, msg.value, msg.text)
        if k not in seen:
            seen.add(k)
            errors.append(msg)
    others = [m for m in bld.msgs if m.level != "ERROR"]
    if case is not None:
        others += [Message("NOTE", "", "", n) for n in case.notes]
        if settings is not None and settings.requested and not errors:
            found = _interaction_messages(case, settings, inp, method or "")
            errors += [m for m in found if m.level == "ERROR"]
            others += [m for m in found if m.level != "ERROR"]
    if errors:
        case = None
    elif case is not None and case.interaction is not None and settings is not None:
        # the design service runs the workbook's whole slab track and its Limits sheet
        case = replace(
            case,
            interaction=replace(
                case.interaction, track=settings.slab_track(), limits=settings.check_limits()
            ),
        )
    return Conversion(
        case=case,
        mapping=mapping,
        locations=bld.locs,
        messages=[*errors, *others],
        method=method or sc.METHOD_EUROCODE,
        interaction=settings,
        report=report,
        echo=bld.echo,
    )
