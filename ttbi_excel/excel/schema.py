"""The workbook contract: sheets, defined names, input cells and tables, result blocks.

Everything the template builder, the reader, the writer and the documentation need to
agree on lives here, once:

- **input fields** (one cell each) and **input tables** (a fixed-size body range), each with
  its defined name, unit, default, description, data validation and the case-file location
  it maps to (docs/case-file.md);
- **result blocks**: fixed-size ranges on the result sheets, addressed by defined names, that
  Python fills with values and the template's charts point at;
- the template version.

Code outside this module never uses a literal cell address: it goes through the defined
names (which the reader resolves in the workbook, so rows an engineer inserts in Excel move
the names with them).

Units: the workbook uses engineering units (km/h, t/m, GN·m², GPa, kN, MN/m, %); every
field states its ``unit`` and the ``scale`` that turns a cell value into the case-file
value (``case value = cell value × scale``).
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Literal

from solver.eurocode.checks import COMFORT_HSLM, COMFORT_LM71, DECK_ACCELERATION, DEFLECTION_L600
from solver.eurocode.en1990_a2 import FIGURE_A2_3_DEFAULT
from solver.eurocode.en1991_2 import MAXIMUM_SPEED_FACTOR
from solver.model.sections import BALLASTED_TRACK_MASS_PER_TRACK, SLAB_TRACK_MASS_PER_TRACK
from solver.units import ms_to_kmh
from ttbi_excel.excel._refs import Ref

TEMPLATE_VERSION = "2.1.0"
"""Version of the workbook contract. The major number changes when a defined name, a
sheet or a table layout changes incompatibly; the reader refuses other major versions.
2.0.0: the interaction speed inputs (``in_int_speed_*``), the wider Interaction block with
the reference cases, and the Summary and Report blocks moved to make room for the
interaction facts."""

CellValue = str | int | float | bool | datetime | None
"""What crosses a workbook port: a scalar cell value (``None`` for an empty cell)."""

Kind = Literal["number", "integer", "text", "choice", "yesno"]

# ----------------------------------------------------------------------------- sheets
SHEET_START = "Start"
SHEET_PROJECT = "Project"
SHEET_BRIDGE = "Bridge"
SHEET_TRACK = "Track"
SHEET_TRAINS = "Trains"
SHEET_ANALYSIS = "Analysis"
SHEET_LIMITS = "Limits"
SHEET_MESSAGES = "Messages"
SHEET_SUMMARY = "Summary"
SHEET_ENVELOPES = "Envelopes"
SHEET_MODES = "Modes"
SHEET_INTERACTION = "Interaction"
SHEET_REPORT = "Report"
SHEET_LOG = "Log"
SHEET_LISTS = "Lists"
SHEET_STUDY = "Study"
SHEET_STUDY_SUMMARY = "Study summary"
SHEET_STUDY_CASES = "Study cases"
SHEET_STUDY_FAILURES = "Study failures"

INPUT_SHEETS = (
    SHEET_PROJECT,
    SHEET_BRIDGE,
    SHEET_TRACK,
    SHEET_TRAINS,
    SHEET_ANALYSIS,
    SHEET_LIMITS,
    SHEET_STUDY,
)
"""Sheets an engineer fills in (protected: only the input cells are unlocked)."""

RESULT_SHEETS = (
    SHEET_SUMMARY,
    SHEET_ENVELOPES,
    SHEET_MODES,
    SHEET_INTERACTION,
    SHEET_REPORT,
    SHEET_LOG,
    SHEET_STUDY_SUMMARY,
    SHEET_STUDY_CASES,
    SHEET_STUDY_FAILURES,
)
"""Sheets ttbi writes results into (unprotected; never holding inputs)."""

SHEETS = (
    SHEET_START,
    *INPUT_SHEETS,
    SHEET_MESSAGES,
    *RESULT_SHEETS,
    SHEET_LISTS,
)
"""Every sheet of the template, in tab order (``Lists`` is hidden)."""

VERSION_NAME = "ttbi_template_version"
"""Defined name of the cell holding :data:`TEMPLATE_VERSION` (Start sheet)."""

VERSION_CELL = Ref(SHEET_START, 3, 3, 3, 3)

YES, NO = "yes", "no"

METHOD_EUROCODE = "Eurocode moving force"
METHOD_INTERACTION = "Interaction"
METHOD_BOTH = "Both"
METHODS = (METHOD_EUROCODE, METHOD_INTERACTION, METHOD_BOTH)

DAMPING_TABLE = "EN 1991-2 Table 6.6"
DAMPING_USER = "user value"

SECTION_KINDS = ("slab", "beam", "composite", "direct")

HSLM_CHOICES = ("HSLM-A", *(f"HSLM-A{i}" for i in range(1, 11)), "HSLM-B")


# ----------------------------------------------------------------------------- inputs
@dataclass(frozen=True)
class InputField:
    """One input cell.

    Attributes
    ----------
    name : str
        Defined name (workbook scope), e.g. ``"in_line_speed"``.
    sheet : str
    row : int
        Row of the cell; the value sits in column C, label in B, unit in D, default in E,
        description in F.
    label : str
    unit : str
        Unit of the cell value (``"-"`` dimensionless, ``""`` for text and choices).
    kind : {"number", "integer", "text", "choice", "yesno"}
    default : CellValue
        Value the template holds (``None``: blank).
    default_text : str
        How the default reads for people (e.g. ``"blank = 1.2 × line speed"``).
    description : str
    choices : tuple of str
        Allowed values of a ``choice`` field.
    minimum, maximum : float, optional
        Range of the data validation (and of the workbook-only checks).
    min_open : bool
        True: value > minimum; False: value >= minimum.
    number_format : str
        Excel number format of the cell (the unit is shown in the next column).
    case_key : str, optional
        Case-file location (docs/case-file.md) the value feeds, e.g.
        ``"[analysis] line_speed_kmh"``; None for workbook-only inputs.
    scale : float
        Case-file value = cell value × scale.
    case_unit : str
        Unit of the case-file value when it differs from ``unit``.
    """

    name: str
    sheet: str
    row: int
    label: str
    unit: str
    kind: Kind
    default: CellValue
    default_text: str
    description: str
    choices: tuple[str, ...] = ()
    minimum: float | None = None
    maximum: float | None = None
    min_open: bool = True
    number_format: str = "General"
    case_key: str | None = None
    scale: float = 1.0
    case_unit: str = ""

    @property
    def ref(self) -> Ref:
        """The cell in the template."""
        return Ref(self.sheet, self.row, VALUE_COL, self.row, VALUE_COL)


@dataclass(frozen=True)
class Column:
    """One column of an input table.

    Attributes
    ----------
    key : str
        Identifier used by the converter (a case-file field name where there is one).
    header : str
    unit : str
    kind : {"number", "integer", "text", "choice", "yesno"}
    default_text : str
        What a blank cell means.
    description : str
    choices, minimum, maximum, min_open, number_format, scale, case_unit
        As for :class:`InputField`.
    width : float
        Column width in the template [characters].
    """

    key: str
    header: str
    unit: str
    kind: Kind
    default_text: str
    description: str
    choices: tuple[str, ...] = ()
    minimum: float | None = None
    maximum: float | None = None
    min_open: bool = True
    number_format: str = "General"
    scale: float = 1.0
    case_unit: str = ""
    width: float = 11.0


@dataclass(frozen=True)
class InputTable:
    """A fixed-size input table; its defined name covers the body (the input cells).

    Layout from ``top`` (a row): title, description, header, unit, default, then the body of
    ``n_rows`` rows starting in column ``col``. Column B holds a row label.

    Attributes
    ----------
    name : str
        Defined name of the body range.
    sheet : str
    top : int
        Row of the table title.
    col : int
        First body column.
    n_rows : int
        Capacity.
    title, description : str
    columns : tuple of Column
    row_label : str
        Label of each body row in column B (``"{i}"`` is replaced by the row number).
    default_rows : tuple of tuple of CellValue
        Rows the template fills in (the rest is blank).
    """

    name: str
    sheet: str
    top: int
    col: int
    n_rows: int
    title: str
    description: str
    columns: tuple[Column, ...]
    row_label: str = "{i}"
    default_rows: tuple[tuple[CellValue, ...], ...] = ()

    @property
    def first_row(self) -> int:
        """First body row."""
        return self.top + 5

    @property
    def ref(self) -> Ref:
        """The body range in the template."""
        return Ref(
            self.sheet,
            self.first_row,
            self.col,
            self.first_row + self.n_rows - 1,
            self.col + len(self.columns) - 1,
        )

    def index(self, key: str) -> int:
        """0-based position of the column ``key``."""
        for j, c in enumerate(self.columns):
            if c.key == key:
                return j
        raise KeyError(key)


@dataclass(frozen=True)
class Heading:
    """A group heading between input fields (template layout only)."""

    sheet: str
    row: int
    text: str


@dataclass(frozen=True)
class Preview:
    """A locked formula cell that previews a value from the inputs (never read back).

    ``formula`` may use ``{name}`` placeholders for defined names' absolute references
    and ``{row}`` for the row of a table preview column.
    """

    sheet: str
    row: int
    label: str
    unit: str
    formula: str
    description: str
    number_format: str = "General"


VALUE_COL = 3  # column C
"""Column of input values on the input sheets (B label, C value, D unit, E default, F text)."""


def _layout(
    sheet: str, start: int, items: list[tuple[str, dict[str, object]] | str]
) -> tuple[list[InputField], list[Heading], int]:
    fields: list[InputField] = []
    heads: list[Heading] = []
    row = start
    for it in items:
        if isinstance(it, str):
            if row > start:
                row += 1
            heads.append(Heading(sheet, row, it))
        else:
            name, kw = it
            fields.append(InputField(name=name, sheet=sheet, row=row, **kw))  # type: ignore[arg-type]
        row += 1
    return fields, heads, row


def _num(
    label: str,
    unit: str,
    default: float | int | None,
    default_text: str,
    description: str,
    case_key: str | None,
    *,
    kind: Kind = "number",
    minimum: float | None = 0.0,
    maximum: float | None = None,
    min_open: bool = True,
    number_format: str = "General",
    scale: float = 1.0,
    case_unit: str = "",
) -> dict[str, object]:
    return {
        "label": label,
        "unit": unit,
        "kind": kind,
        "default": default,
        "default_text": default_text,
        "description": description,
        "minimum": minimum,
        "maximum": maximum,
        "min_open": min_open,
        "number_format": number_format,
        "case_key": case_key,
        "scale": scale,
        "case_unit": case_unit,
    }


def _choice(
    label: str,
    choices: tuple[str, ...],
    default: str | None,
    description: str,
    case_key: str | None,
    kind: Kind = "choice",
) -> dict[str, object]:
    return {
        "label": label,
        "unit": "",
        "kind": kind,
        "choices": choices,
        "default": default,
        "default_text": default if default is not None else "blank",
        "description": description,
        "case_key": case_key,
    }


def _text(
    label: str, default_text: str, description: str, case_key: str | None
) -> dict[str, object]:
    return {
        "label": label,
        "unit": "",
        "kind": "text",
        "default": None,
        "default_text": default_text,
        "description": description,
        "case_key": case_key,
    }


def _yesno(label: str, default: str, description: str, case_key: str | None) -> dict[str, object]:
    return _choice(label, (YES, NO), default, description, case_key, kind="yesno")


_T_SLAB = SLAB_TRACK_MASS_PER_TRACK / 1e3
_T_BALLAST = BALLASTED_TRACK_MASS_PER_TRACK / 1e3

# ----------------------------------------------------------------------------- Project
_project_fields, _project_heads, _ = _layout(
    SHEET_PROJECT,
    5,
    [
        "Project",
        (
            "in_project_name",
            _text(
                "Project / bridge name",
                "the file name",
                "Shown in every output and the report header.",
                "[project] name",
            ),
        ),
        (
            "in_project_ref",
            _text(
                "Reference",
                "blank",
                "Document or job number for the report header (not used in the analysis).",
                None,
            ),
        ),
        (
            "in_engineer",
            _text(
                "Engineer", "blank", "Name for the report header (not used in the analysis).", None
            ),
        ),
        (
            "in_description",
            _text("Description", "blank", "Free text, echoed in the Log.", "[project] description"),
        ),
        "Line and track",
        (
            "in_line_speed",
            _num(
                "Maximum line speed V",
                "km/h",
                None,
                "blank = max speed / 1.2",
                "Maximum permitted speed at the site (Figure A2.3, Figure 6.9).",
                "[analysis] line_speed_kmh",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_track_type",
            _choice(
                "Track type",
                ("slab", "ballasted"),
                "slab",
                "Deck acceleration limit 5.0 m/s² (slab) or 3.5 m/s² "
                "(ballasted), EN 1990 A2.4.4.2.1; default track mass.",
                "[analysis] track",
            ),
        ),
        (
            "in_comfort",
            _choice(
                "Level of passenger comfort",
                ("very good", "good", "acceptable"),
                "very good",
                "EN 1990 Table A2.9: coach-body acceleration b_v 1.0 / 1.3 / "
                "2.0 m/s² (comfort deflection limit).",
                "[analysis] comfort",
            ),
        ),
    ],
)

# ----------------------------------------------------------------------------- Bridge
_bridge_fields, _bridge_heads, _bridge_end = _layout(
    SHEET_BRIDGE,
    5,
    [
        "Structural system",
        (
            "in_continuous",
            _yesno(
                "Continuous over inner supports",
                YES,
                "yes: continuous beam; no: simply supported spans in series.",
                "[bridge] continuous",
            ),
        ),
        (
            "in_element_length",
            _num(
                "Largest finite-element length",
                "m",
                1.0,
                "1.0",
                "At least 10 elements per span are used in any case.",
                "[bridge] element_length",
                maximum=10.0,
                number_format="0.00",
            ),
        ),
        "Damping (EN 1991-2 6.4.6.3)",
        (
            "in_damping",
            _choice(
                "Damping",
                (DAMPING_TABLE, DAMPING_USER),
                DAMPING_TABLE,
                "Table 6.6 lower limit for the material and the longest span, or the value below.",
                "[bridge] damping",
            ),
        ),
        (
            "in_damping_percent",
            _num(
                "Damping ratio (user value)",
                "%",
                None,
                "blank (used when Damping = user value)",
                "Modal damping ratio of every mode, in % of critical.",
                "[bridge] damping",
                minimum=0.0,
                maximum=20.0,
                min_open=False,
                number_format="0.000",
                scale=0.01,
                case_unit="- (ratio)",
            ),
        ),
        (
            "in_material",
            _choice(
                "Material (Table 6.6)",
                ("auto", "steel", "composite", "prestressed", "reinforced", "filler beam"),
                "auto",
                "auto: from the sections (composite → composite; concrete: "
                "prestressed above 30 m, else reinforced).",
                "[bridge] material",
            ),
        ),
        (
            "in_additional_damping",
            _yesno(
                "Additional damping Δζ (Figure 6.15)",
                NO,
                "Add Δζ for spans below 30 m (a stand-in for vehicle–bridge interaction).",
                "[bridge] additional_damping",
            ),
        ),
    ],
)


def _dim(key: str, header: str, description: str, unit: str = "m", **kw: object) -> Column:
    opts: dict[str, object] = {"number_format": "0.000"}
    opts.update(kw)
    return Column(key, header, unit, "number", "report section", description, **opts)  # type: ignore[arg-type]


SPANS = InputTable(
    name="in_spans",
    sheet=SHEET_BRIDGE,
    top=_bridge_end + 1,
    col=VALUE_COL,
    n_rows=10,
    title="Spans, left to right (one row per span)",
    description=(
        "Give each span a length and either a section type with its height (slab, beam, "
        "composite: the KTH report sections of docs/sections.md, any dimension may be "
        "overridden) or type 'direct' with EI and mass. Leave unused rows empty."
    ),
    row_label="Span {i}",
    columns=(
        Column(
            "length",
            "Length L",
            "m",
            "number",
            "required",
            "Span length.",
            minimum=0.0,
            maximum=300.0,
            number_format="0.00",
        ),
        Column(
            "type",
            "Section type",
            "",
            "choice",
            "direct",
            "slab, beam, composite (report sections) or direct (EI and mass below).",
            choices=SECTION_KINDS,
            width=12.0,
        ),
        Column(
            "height",
            "Height",
            "m",
            "number",
            "required for slab, beam, composite",
            "Slab thickness, total beam depth or steel box depth.",
            minimum=0.0,
            maximum=20.0,
            number_format="0.000",
        ),
        Column(
            "tracks",
            "Tracks",
            "-",
            "integer",
            "2",
            "1 or 2: single- or double-track report section carrying that many tracks.",
            minimum=1,
            maximum=2,
            min_open=False,
            number_format="0",
        ),
        Column(
            "EI",
            "EI",
            "GN·m²",
            "number",
            "required for direct",
            "Bending stiffness (direct sections).",
            number_format="0.000",
            scale=1e9,
            case_unit="N m²",
        ),
        Column(
            "mass",
            "Mass",
            "t/m",
            "number",
            "required for direct",
            "Mass per length of a direct section; includes the track unless a track "
            "mass is given in this row.",
            number_format="0.000",
            scale=1e3,
            case_unit="kg/m",
        ),
        Column(
            "track_mass",
            "Track mass",
            "t/m per track",
            "number",
            "Track sheet value",
            "Mass of one track on this span.",
            minimum=0.0,
            min_open=False,
            number_format="0.0000",
            scale=1e3,
            case_unit="kg/m",
        ),
        _dim("deck_width", "Deck width B", "Deck width (all types)."),
        _dim("slab_width", "Slab width", "Slab: width of the full-depth slab."),
        _dim("edge_thickness", "Cantilever thickness", "Slab: cantilever plate thickness."),
        _dim("deck_thickness", "Deck thickness", "Beam, composite: deck plate thickness."),
        Column(
            "n_beams",
            "Beams",
            "-",
            "integer",
            "report section",
            "Beam: number of beams.",
            minimum=1,
            maximum=20,
            min_open=False,
            number_format="0",
        ),
        _dim("beam_width", "Beam width", "Beam: width of each beam (default h/2)."),
        _dim("top_width", "Box top width", "Composite: distance of the top flanges."),
        _dim("top_flange_width", "Top flange width", "Composite: each top flange."),
        _dim("bottom_flange_width", "Bottom flange width", "Composite: bottom flange."),
        _dim("top_flange_thickness", "Top flange t", "Composite: top flange plates."),
        _dim("bottom_flange_thickness", "Bottom flange t", "Composite: bottom flange plate."),
        _dim("web_thickness", "Web t", "Composite: each web."),
        _dim(
            "E",
            "E concrete",
            "Slab, beam: concrete modulus.",
            unit="GPa",
            scale=1e9,
            case_unit="Pa",
            number_format="0.0",
        ),
        _dim(
            "density", "Density", "Slab, beam: concrete density.", unit="kg/m³", number_format="0"
        ),
        _dim(
            "E_steel",
            "E steel",
            "Composite: steel modulus.",
            unit="GPa",
            scale=1e9,
            case_unit="Pa",
            number_format="0.0",
        ),
        _dim(
            "density_steel",
            "Density steel",
            "Composite: steel density.",
            unit="kg/m³",
            number_format="0",
        ),
        _dim(
            "E_concrete",
            "E deck",
            "Composite: concrete deck modulus.",
            unit="GPa",
            scale=1e9,
            case_unit="Pa",
            number_format="0.0",
        ),
        _dim(
            "density_concrete",
            "Density deck",
            "Composite: concrete deck density.",
            unit="kg/m³",
            number_format="0",
        ),
    ),
)
"""The spans table: one row per span, with its section."""

SECTION_DIMENSIONS = tuple(c.key for c in SPANS.columns[7:])
"""Span-table columns that override a report-section dimension (case-file section keys)."""

SUPPORTS = InputTable(
    name="in_supports",
    sheet=SHEET_BRIDGE,
    top=SPANS.first_row + SPANS.n_rows + 1,
    col=VALUE_COL,
    n_rows=SPANS.n_rows + 1,
    title="Support springs, left to right (optional)",
    description=(
        "Leave empty for rigid pinned supports. A filled table needs one row per support "
        "(spans + 1): blank vertical = rigid, blank rotational = 0 (pin)."
    ),
    row_label="Support {i}",
    columns=(
        Column(
            "k_vertical",
            "Vertical stiffness",
            "MN/m",
            "number",
            "rigid",
            "Vertical support spring; a number >= 0 or the word rigid.",
            minimum=0.0,
            number_format="0.000E+00",
            scale=1e6,
            case_unit="N/m",
            width=14.0,
        ),
        Column(
            "k_rotation",
            "Rotational stiffness",
            "MN·m/rad",
            "number",
            "0 (pin)",
            "Rotational support spring; a number >= 0 or the word clamped.",
            minimum=0.0,
            min_open=False,
            number_format="0.000E+00",
            scale=1e6,
            case_unit="N m/rad",
            width=14.0,
        ),
    ),
)

# ----------------------------------------------------------------------------- Track
_track_fields, _track_heads, _ = _layout(
    SHEET_TRACK,
    5,
    [
        "Track mass on the bridge",
        (
            "in_track_mass",
            _num(
                "Track mass per track",
                "t/m",
                None,
                f"blank = {_T_SLAB:.4f} (slab) / {_T_BALLAST:.4f} (ballasted)",
                "Added to every slab/beam/composite span (per track on the "
                "section) unless the span row gives its own.",
                None,
                min_open=False,
                number_format="0.0000",
                scale=1e3,
                case_unit="kg/m",
            ),
        ),
        "Slab-track model of the interaction analysis (report Table 2.2)",
        (
            "in_rail_E",
            _num(
                "Rail modulus E_r",
                "GPa",
                210.0,
                "210",
                "Young's modulus of the rails.",
                None,
                number_format="0.0",
            ),
        ),
        (
            "in_rail_A",
            _num(
                "Rail area A_r (two rails)",
                "cm²",
                153.8,
                "153.8",
                "Cross-section area of both rails.",
                None,
                number_format="0.0",
            ),
        ),
        (
            "in_rail_I",
            _num(
                "Rail inertia I_r (two rails)",
                "cm⁴",
                6110.0,
                "6110",
                "Second moment of area of both rails.",
                None,
                number_format="0",
            ),
        ),
        (
            "in_rail_density",
            _num(
                "Rail density", "kg/m³", 7850.0, "7850", "Steel density.", None, number_format="0"
            ),
        ),
        (
            "in_slab_E",
            _num(
                "Track slab modulus E_s",
                "GPa",
                34.0,
                "34",
                "Concrete of the track slab.",
                None,
                number_format="0.0",
            ),
        ),
        (
            "in_slab_A",
            _num(
                "Track slab area A_s",
                "m²",
                0.96,
                "0.96",
                "Cross-section area of the track slab.",
                None,
                number_format="0.000",
            ),
        ),
        (
            "in_slab_I",
            _num(
                "Track slab inertia I_s",
                "m⁴",
                7.2e-3,
                "0.0072",
                "Second moment of area of the track slab.",
                None,
                number_format="0.0000",
            ),
        ),
        (
            "in_slab_density",
            _num(
                "Track slab density",
                "kg/m³",
                2400.0,
                "2400",
                "Concrete density.",
                None,
                number_format="0",
            ),
        ),
        (
            "in_pad_k",
            _num(
                "Rail pad stiffness (both rails)",
                "MN/m",
                45.0,
                "45 (2 × 22.5)",
                "Per rail support, both rails.",
                "[interaction] pad_stiffness_MN_per_m",
                number_format="0.0",
            ),
        ),
        (
            "in_pad_c",
            _num(
                "Rail pad damping (both rails)",
                "kN·s/m",
                10.94,
                "10.94 (2 × 5.47)",
                "Per rail support, both rails.",
                None,
                number_format="0.00",
            ),
        ),
        (
            "in_pad_spacing",
            _num(
                "Rail support spacing",
                "m",
                0.6,
                "0.6",
                "Distance between rail pads.",
                None,
                number_format="0.00",
            ),
        ),
        (
            "in_bed_modulus",
            _num(
                "Bed modulus K_bed",
                "MN/m³",
                100.0,
                "100",
                "Elastic layer under the slab.",
                None,
                number_format="0.0",
            ),
        ),
        (
            "in_bed_width_embankment",
            _num(
                "Bed width on the embankment",
                "m",
                3.2,
                "3.2",
                "Width of the slab bed off the bridge.",
                None,
                number_format="0.00",
            ),
        ),
        (
            "in_bed_width_bridge",
            _num(
                "Bed width on the bridge",
                "m",
                2.4,
                "2.4",
                "Width of the mortar layer on the bridge.",
                None,
                number_format="0.00",
            ),
        ),
    ],
)

# ----------------------------------------------------------------------------- Trains
TRAINS = InputTable(
    name="in_trains",
    sheet=SHEET_TRAINS,
    top=4,
    col=VALUE_COL,
    n_rows=12,
    title="Trains to run",
    description=(
        "HSLM-A = all ten HSLM-A trains; HSLM-A1 … HSLM-A10; HSLM-B (one simply supported "
        "span only; placeholder curves); or the name of a user train defined below. "
        "An empty list runs HSLM-A."
    ),
    row_label="Train {i}",
    columns=(
        Column(
            "name",
            "Train",
            "",
            "choice",
            "HSLM-A when the list is empty",
            "A train name (list) or a user train's name.",
            width=16.0,
        ),
    ),
    default_rows=(("HSLM-A",),),
)

USER_TRAINS = InputTable(
    name="in_user_trains",
    sheet=SHEET_TRAINS,
    top=TRAINS.first_row + TRAINS.n_rows + 1,
    col=VALUE_COL,
    n_rows=8,
    title="User trains",
    description=(
        "Name a train here, list its axles in the axle table below, and add the name to the "
        "trains to run."
    ),
    row_label="User train {i}",
    columns=(
        Column("name", "Name", "", "text", "required", "Train name (unique).", width=16.0),
        Column(
            "coach_length",
            "Coach length",
            "m",
            "number",
            "blank = none",
            "Regular coach length, for the resonance refinement (optional).",
            number_format="0.00",
        ),
    ),
)

USER_AXLES = InputTable(
    name="in_user_axles",
    sheet=SHEET_TRAINS,
    top=USER_TRAINS.first_row + USER_TRAINS.n_rows + 1,
    col=VALUE_COL,
    n_rows=400,
    title="Axles of the user trains",
    description="One row per axle: the user train's name, the axle position and its load.",
    row_label="Axle {i}",
    columns=(
        Column("train", "Train", "", "text", "required", "Name of a user train above.", width=16.0),
        Column(
            "position",
            "Position",
            "m",
            "number",
            "required",
            "Axle position along the train (any origin; front to rear).",
            minimum=None,
            number_format="0.000",
        ),
        Column(
            "load",
            "Axle load",
            "kN",
            "number",
            "required",
            "Static axle load.",
            number_format="0.0",
        ),
    ),
)

# ----------------------------------------------------------------------------- Analysis
_analysis_fields, _analysis_heads, _analysis_end = _layout(
    SHEET_ANALYSIS,
    5,
    [
        "Method",
        (
            "in_method",
            _choice(
                "Method",
                METHODS,
                METHOD_EUROCODE,
                "Eurocode moving force (HSLM design check), interaction "
                "(train–track–bridge study of the critical HSLM-A train) or "
                "both.",
                None,
            ),
        ),
        "Speeds",
        (
            "in_speed_min",
            _num(
                "Lowest speed",
                "km/h",
                144.0,
                "144 (40 m/s)",
                "Start of the speed range.",
                "[analysis] speed_kmh min",
                number_format="0.0",
            ),
        ),
        (
            "in_speed_max",
            _num(
                "Highest speed",
                "km/h",
                None,
                "blank = 1.2 × line speed",
                "End of the speed range (EN 1991-2 6.4.6.2: up to 1.2 × V).",
                "[analysis] speed_kmh max",
                number_format="0.0",
            ),
        ),
        (
            "in_speed_step",
            _num(
                "Speed step",
                "km/h",
                5.0,
                "5",
                "Step of the speed grid; refined around resonances.",
                "[analysis] speed_kmh step",
                number_format="0.00",
            ),
        ),
        (
            "in_refine",
            _yesno(
                "Refine around resonances",
                YES,
                "Add speeds at 1/5 of the step around every response peak.",
                "[analysis] refine",
            ),
        ),
        "Modes and numerics",
        (
            "in_f_max",
            _num(
                "Highest mode frequency",
                "Hz",
                None,
                "blank = max(30 Hz, 1.5 f1, f3)",
                "Modes up to this frequency (EN 1990 A2.4.4.2.1(4)).",
                "[analysis] f_max",
                number_format="0.0",
            ),
        ),
        (
            "in_n_modes",
            _num(
                "Number of modes",
                "-",
                None,
                "blank = from the frequency",
                "Overrides the highest mode frequency.",
                "[analysis] n_modes",
                kind="integer",
                minimum=1,
                min_open=False,
                maximum=200,
                number_format="0",
            ),
        ),
        (
            "in_points_per_span",
            _num(
                "Deck output intervals per span",
                "-",
                10,
                "10",
                "Envelope points; check values use a 5× finer grid.",
                "[analysis] points_per_span",
                kind="integer",
                minimum=2,
                min_open=False,
                maximum=200,
                number_format="0",
            ),
        ),
        (
            "in_samples_per_period",
            _num(
                "Time samples per period",
                "-",
                12.0,
                "12",
                "Of the highest mode (moving-force time step).",
                "[analysis] samples_per_period",
                minimum=4.0,
                min_open=False,
                maximum=1000.0,
                number_format="0.0",
            ),
        ),
        "Static load model LM71 (deflection checks)",
        (
            "in_alpha",
            _num(
                "Classification factor α",
                "-",
                1.0,
                "1.0",
                "α on LM71 for the L/600 check (EN 1991-2 6.3.2).",
                "[analysis] alpha",
                maximum=10.0,
                number_format="0.00",
            ),
        ),
        (
            "in_dynamic_factor",
            _choice(
                "Dynamic factor on LM71",
                ("Phi3", "Phi2"),
                "Phi3",
                "Phi3: standard maintenance; Phi2: carefully maintained track (EN 1991-2 6.4.5.2).",
                "[analysis] dynamic_factor",
            ),
        ),
        "Interaction analysis (train–track–bridge, docs/interaction.md)",
        (
            "in_realisations",
            _num(
                "Irregularity realisations",
                "-",
                24,
                "24",
                "Track profiles per speed, each the worst of 1000 samples "
                "(the KTH report uses 24).",
                "[interaction] realisations",
                kind="integer",
                minimum=1,
                min_open=False,
                maximum=1000,
                number_format="0",
            ),
        ),
        (
            "in_track_quality",
            _choice(
                "Track quality",
                ("lower", "higher"),
                "lower",
                "Irregularity level: lower (σ 3–25 m = 1.0 mm) or higher (0.4 mm).",
                "[interaction] qualities",
            ),
        ),
        (
            "in_seed",
            _num(
                "Random seed",
                "-",
                2017,
                "2017",
                "Master seed of the profile generator; the same seed gives the same "
                "profiles (each profile's own seed is in the Log).",
                "[interaction] seed",
                kind="integer",
                minimum=0,
                min_open=False,
                maximum=2**31 - 1,
                number_format="0",
            ),
        ),
        (
            "in_int_speed_min",
            _num(
                "Lowest interaction speed",
                "km/h",
                148.0,
                "148",
                "Start of the interaction speed range.",
                "[interaction] speed_kmh min",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_int_speed_max",
            _num(
                "Highest interaction speed",
                "km/h",
                400.0,
                "400",
                "End of the interaction speed range; the checks use the "
                "speeds up to 1.2 × line speed.",
                "[interaction] speed_kmh max",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_int_speed_step",
            _num(
                "Interaction speed step",
                "km/h",
                5.04,
                "5.04 (51 speeds)",
                "Step of the interaction speed grid (the highest speed is "
                "added when the step does not reach it).",
                "[interaction] speed_kmh step",
                maximum=600.0,
                number_format="0.00",
            ),
        ),
    ],
)

# ----------------------------------------------------------------------------- Limits
_limits_fields, _limits_heads, _limits_end = _layout(
    SHEET_LIMITS,
    5,
    [
        "Bridge deck (EN 1990 A2.4.4.2.1)",
        (
            "in_acc_limit",
            _num(
                "Deck acceleration limit",
                "m/s²",
                None,
                "blank = 5.0 (slab) / 3.5 (ballasted)",
                "Peak deck acceleration permitted.",
                "[analysis] acceleration_limit",
                number_format="0.00",
            ),
        ),
        "Running safety and comfort (interaction analysis)",
        (
            "in_lim_unloading",
            _num(
                "Wheel unloading ΔQ/Q0 (20 Hz filtered)",
                "-",
                0.6,
                "0.6",
                "EN 14363 running-safety limit.",
                None,
                maximum=1.0,
                number_format="0.00",
            ),
        ),
        (
            "in_lim_unloading_unfiltered",
            _num(
                "Wheel unloading ΔQ/Q0 (unfiltered)",
                "-",
                0.8,
                "0.8",
                "Japanese practice, for comparison.",
                None,
                maximum=1.0,
                number_format="0.00",
            ),
        ),
        (
            "in_lim_contact_loss",
            _num(
                "Duration of contact loss",
                "ms",
                15.0,
                "15",
                "Longest permitted loss of wheel–rail contact.",
                None,
                number_format="0.0",
            ),
        ),
        (
            "in_lim_carbody",
            _num(
                "Car-body acceleration",
                "m/s²",
                None,
                "blank = b_v of the comfort level",
                "Comfort: largest car-body acceleration.",
                None,
                number_format="0.00",
            ),
        ),
    ],
)


def _figure_rows() -> tuple[tuple[CellValue, ...], ...]:
    rows: list[tuple[CellValue, ...]] = []
    for c in FIGURE_A2_3_DEFAULT.curves:
        src = f"ttbi default ({c.provenance.status})"
        for L, y in zip(c.L.tolist(), c.l_over_delta.tolist(), strict=True):
            rows.append(
                (round(ms_to_kmh(c.V), 6), float(L), float(y), YES if c.provisional else NO, src)
            )
    return tuple(rows)


FIGURE_A2_3 = InputTable(
    name="in_fig_a23",
    sheet=SHEET_LIMITS,
    top=_limits_end + 1,
    col=VALUE_COL,
    n_rows=200,
    title="EN 1990 Figure A2.3: L/δ against span, one curve per speed",
    description=(
        "Very good comfort, three or more simply supported spans, before the floor of 600. "
        "One row per breakpoint; the rows of one curve share its speed. The default curves "
        "above 220 km/h are PROVISIONAL placeholders (docs/eurocode-data.md): replace the "
        "table with values read from the standard. Unchanged, ttbi uses its built-in table."
    ),
    row_label="{i}",
    columns=(
        Column(
            "speed_kmh",
            "Curve speed V",
            "km/h",
            "number",
            "required",
            "Speed of the curve.",
            number_format="0.0",
        ),
        Column(
            "L",
            "Span L",
            "m",
            "number",
            "required",
            "Breakpoint span (every curve must reach 120 m).",
            minimum=0.0,
            min_open=False,
            number_format="0.0",
        ),
        Column(
            "L_over_delta", "L/δ", "-", "number", "required", "Minimum L/δ at L.", number_format="0"
        ),
        Column(
            "provisional",
            "Provisional",
            "",
            "yesno",
            "no",
            "yes: label every result that uses this curve provisional.",
            choices=(YES, NO),
        ),
        Column(
            "source", "Source", "", "text", "user data", "Where the values come from.", width=30.0
        ),
    ),
    default_rows=_figure_rows(),
)

INPUT_FIELDS: tuple[InputField, ...] = (
    *_project_fields,
    *_bridge_fields,
    *_track_fields,
    *_analysis_fields,
    *_limits_fields,
)
"""Every input cell, by sheet."""

INPUT_TABLES: tuple[InputTable, ...] = (
    SPANS,
    SUPPORTS,
    TRAINS,
    USER_TRAINS,
    USER_AXLES,
    FIGURE_A2_3,
)
"""Every input table."""

HEADINGS: tuple[Heading, ...] = (
    *_project_heads,
    *_bridge_heads,
    *_track_heads,
    *_analysis_heads,
    *_limits_heads,
)

FIELDS_BY_NAME = {f.name: f for f in INPUT_FIELDS}
TABLES_BY_NAME = {t.name: t for t in INPUT_TABLES}


def input_field(name: str) -> InputField:
    """The input field with defined name ``name``."""
    return FIELDS_BY_NAME[name]


# ----------------------------------------------------------------------------- previews
PREVIEW_COL = 8  # column H on the scalar-input sheets

PREVIEWS: tuple[Preview, ...] = (
    Preview(
        SHEET_ANALYSIS,
        input_field("in_speed_max").row,
        "Highest speed used",
        "km/h",
        "=IF(ISNUMBER({in_speed_max}),{in_speed_max},"
        f'IF(ISNUMBER({{in_line_speed}}),{MAXIMUM_SPEED_FACTOR:g}*{{in_line_speed}},""))',
        "Preview: the highest speed the run will use.",
        "0.0",
    ),
    Preview(
        SHEET_ANALYSIS,
        input_field("in_speed_step").row,
        "Number of speeds",
        "-",
        "=IF(AND(ISNUMBER({in_speed_min}),ISNUMBER({in_speed_step}),"
        "ISNUMBER(H{max_row})),IF(AND({in_speed_step}>0,H{max_row}>={in_speed_min}),"
        "FLOOR((H{max_row}-{in_speed_min})/{in_speed_step}+1E-9,1)+1"
        "+IF(H{max_row}-({in_speed_min}+FLOOR((H{max_row}-{in_speed_min})/{in_speed_step}"
        '+1E-9,1)*{in_speed_step})>1E-9*MAX(H{max_row},1),1,0),""),"")',
        "Preview: speeds of the grid before the refinement (the highest speed is "
        "added when the step does not reach it).",
        "0",
    ),
    Preview(
        SHEET_ANALYSIS,
        input_field("in_int_speed_step").row,
        "Interaction passages",
        "-",
        "=IF(AND(ISNUMBER({in_int_speed_min}),ISNUMBER({in_int_speed_max}),"
        "ISNUMBER({in_int_speed_step}),ISNUMBER({in_realisations})),"
        "IF(AND({in_int_speed_step}>0,{in_int_speed_max}>={in_int_speed_min}),"
        "(FLOOR(({in_int_speed_max}-{in_int_speed_min})/{in_int_speed_step}+1E-9,1)+1"
        "+IF({in_int_speed_max}-({in_int_speed_min}+FLOOR(({in_int_speed_max}"
        "-{in_int_speed_min})/{in_int_speed_step}+1E-9,1)*{in_int_speed_step})>1E-6,1,0))"
        '*(2*{in_realisations}+1),""),"")',
        "Preview: passages of the interaction study (speeds × (2 × realisations + 1): "
        "the bridge and the plain track for each profile, and the smooth rail).",
        "0",
    ),
    Preview(
        SHEET_LIMITS,
        input_field("in_acc_limit").row,
        "Limit used",
        "m/s²",
        '=IF(ISNUMBER({in_acc_limit}),{in_acc_limit},IF({in_track_type}="ballasted",3.5,5))',
        "Preview: the deck acceleration limit the check will use.",
        "0.00",
    ),
    Preview(
        SHEET_LIMITS,
        input_field("in_lim_carbody").row,
        "Limit used",
        "m/s²",
        "=IF(ISNUMBER({in_lim_carbody}),{in_lim_carbody},"
        'IF({in_comfort}="good",1.3,IF({in_comfort}="acceptable",2,1)))',
        "Preview: b_v of EN 1990 Table A2.9 for the comfort level.",
        "0.00",
    ),
)
"""Locked preview formulas next to input cells (column H)."""

SPAN_PREVIEWS = (
    ("Right support x", "m", '=IF(ISNUMBER({length}),SUM({length_first}:{length}),"")', "0.00"),
    (
        "f1 alone (direct)",
        "Hz",
        "=IF(AND(ISNUMBER({length}),ISNUMBER({EI}),ISNUMBER({mass}),"
        'OR({type}="direct",{type}="")),PI()/(2*{length}^2)*SQRT({EI}*1E9/({mass}*1E3)),"")',
        "0.000",
    ),
)
"""Preview columns right of the spans table: label, unit, formula, format. The f1 preview is
the first frequency of the span alone, simply supported, from its direct EI and mass."""


# ----------------------------------------------------------------------------- results
@dataclass(frozen=True)
class ResultBlock:
    """A fixed-size result range that Python fills with values.

    The header row (``headers``) sits on the row above the body.

    Attributes
    ----------
    name : str
        Defined name of the body.
    sheet : str
    row, col : int
        Top-left of the body.
    n_rows : int
        Capacity; unused rows are cleared.
    headers : tuple of str
    number_formats : tuple of str
        One per column.
    widths : tuple of float
        Column widths (0: leave as is).
    header : bool
        Whether the template writes ``headers`` above the body.
    """

    name: str
    sheet: str
    row: int
    col: int
    n_rows: int
    headers: tuple[str, ...]
    number_formats: tuple[str, ...] = ()
    widths: tuple[float, ...] = ()
    header: bool = True

    @property
    def n_cols(self) -> int:
        """Number of columns."""
        return len(self.headers)

    @property
    def ref(self) -> Ref:
        """The body range in the template."""
        return Ref(
            self.sheet, self.row, self.col, self.row + self.n_rows - 1, self.col + self.n_cols - 1
        )

    def format_of(self, j: int) -> str:
        """Number format of column j."""
        return self.number_formats[j] if j < len(self.number_formats) else "General"


MAX_TRAINS = 12
"""Trains the envelope blocks and charts hold (HSLM-A1..A10 and two more)."""

MAX_SPEEDS = 600
"""Speed runs per train the envelope block holds (coarse grid plus refinement)."""

MESSAGES = ResultBlock(
    "msg_list",
    SHEET_MESSAGES,
    7,
    2,
    300,
    ("Level", "Where", "Value found", "Expected / message", "Case-file key"),
    widths=(10, 22, 26, 90, 34),
)
STATUS = Ref(SHEET_MESSAGES, 4, 3, 4, 3)
STATUS_NAME = "msg_status"
STATUS_NOT_RUN = "not run yet"

SUMMARY_INFO = ResultBlock(
    "out_summary_info",
    SHEET_SUMMARY,
    5,
    2,
    16,
    ("Item", "Value"),
    widths=(34, 60),
    header=False,
)
OVERALL_FORMULA = Ref(SHEET_SUMMARY, 3, 3, 3, 3)
OVERALL_NAME = "out_overall"
CHECKS = ResultBlock(
    "out_checks",
    SHEET_SUMMARY,
    24,
    2,
    40,
    (
        "Check",
        "Span",
        "Value",
        "Limit",
        "Unit",
        "Utilisation",
        "Result",
        "Provisional",
        "Governing train",
        "Speed [km/h]",
        "Position [m]",
        "Clause",
        "Note",
    ),
    (
        "General",
        "0",
        "0.000",
        "0.000",
        "General",
        "0.000",
        "General",
        "General",
        "General",
        "0.0",
        "0.00",
        "General",
        "General",
    ),
    (34, 6, 10, 10, 7, 11, 9, 11, 16, 12, 12, 30, 60),
)
CHECK_NAME_COL = 0  # 0-based column "Check" in CHECKS
CHECK_RESULT_COL = 6  # 0-based column "Result" in CHECKS
COMPARISON_MARK = "(comparison)"
"""Text in a check's name marking a comparison only: shown with PASS/FAIL, never part of
the overall verdict (the unfiltered wheel unloading of the interaction analysis)."""
DYNAMIC_FACTORS = ResultBlock(
    "out_dynamic_factors",
    SHEET_SUMMARY,
    67,
    2,
    16,
    ("Train", "φ'dyn", "Speed [km/h]", "Span", "Static deflection [mm]"),
    ("General", "0.000", "0.0", "0", "0.000"),
)
FREQUENCY_LIMITS = ResultBlock(
    "out_frequency_limits",
    SHEET_SUMMARY,
    86,
    2,
    10,
    ("Span", "L [m]", "n0 [Hz]", "Lower limit [Hz]", "Upper limit [Hz]", "Within Figure 6.10"),
    ("0", "0.00", "0.000", "0.000", "0.000", "General"),
)

ENV_TOP = 26
ENV_TRAINS = ResultBlock(
    "out_env_trains",
    SHEET_ENVELOPES,
    ENV_TOP,
    3,
    1,
    tuple(f"train {i + 1}" for i in range(MAX_TRAINS * 3)),
    header=False,
)
ENVELOPE = ResultBlock(
    "out_envelope",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    3,
    MAX_SPEEDS,
    tuple(
        h
        for _ in range(MAX_TRAINS)
        for h in ("Speed [km/h]", "Deck acc. [m/s²]", "Deck disp. [mm]")
    ),
    tuple(f for _ in range(MAX_TRAINS) for f in ("0.00", "0.000", "0.000")),
    tuple(w for _ in range(MAX_TRAINS) for w in (10, 10, 10)),
)
ACC_LIMIT_LINE = ResultBlock(
    "out_acc_limit_line",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    ENVELOPE.col + ENVELOPE.n_cols + 1,
    2,
    ("Speed [km/h]", "Acc. limit [m/s²]"),
    ("0.0", "0.00"),
    (10, 10),
)
DISP_LIMIT_LINE = ResultBlock(
    "out_disp_limit_line",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    ACC_LIMIT_LINE.col + 3,
    MAX_SPEEDS,
    ("Speed [km/h]", "Comfort limit [mm]"),
    ("0.0", "0.000"),
    (10, 12),
)
DECK_ENVELOPE = ResultBlock(
    "out_deck_envelope",
    SHEET_ENVELOPES,
    ENV_TOP + 2,
    DISP_LIMIT_LINE.col + 3,
    501,
    (
        "x [m]",
        "Max acc. [m/s²]",
        "Train",
        "Speed [km/h]",
        "Max disp. [mm]",
        "Train",
        "Speed [km/h]",
    ),
    ("0.00", "0.000", "General", "0.0", "0.000", "General", "0.0"),
    (9, 10, 11, 10, 10, 11, 10),
)

MODES = ResultBlock(
    "out_modes",
    SHEET_MODES,
    26,
    2,
    50,
    ("Mode", "f [Hz]", "ω [rad/s]", "ζ [%]"),
    ("0", "0.000", "0.00", "0.000"),
)
MODE_SHAPE_MODES = 6
MODE_SHAPES = ResultBlock(
    "out_mode_shapes",
    SHEET_MODES,
    26,
    8,
    401,
    ("x [m]", *(f"mode {j + 1}" for j in range(MODE_SHAPE_MODES))),
    ("0.00", *("0.0000" for _ in range(MODE_SHAPE_MODES))),
)

INTERACTION_STATUS = Ref(SHEET_INTERACTION, 3, 2, 3, 2)
INTERACTION_STATUS_NAME = "out_interaction_status"
INTERACTION_CASES_ROW = 26
"""Row of the group labels above the Interaction block (the case, the two references)."""
INTERACTION = ResultBlock(
    "out_interaction",
    SHEET_INTERACTION,
    28,
    2,
    200,
    (
        "Speed [km/h]",
        # the bridge case: worst of the realisations, with the limits of the checks
        "ΔQ/Q0 20 Hz [-]",
        "ΔQ/Q0 20 Hz limit [-]",
        "ΔQ/Q0 unfiltered [-]",
        "ΔQ/Q0 unfiltered limit [-]",
        "Contact loss [ms]",
        "Contact loss limit [ms]",
        "Car-body acc. [m/s²]",
        "Car-body acc. limit [m/s²]",
        "Deck acc. 20 Hz [m/s²]",
        "Deck acc. limit [m/s²]",
        "Deck disp. 20 Hz [mm]",
        # plain track: the same profiles without the bridge
        "Plain track ΔQ/Q0 20 Hz [-]",
        "Plain track ΔQ/Q0 unfiltered [-]",
        "Plain track contact loss [ms]",
        "Plain track car-body acc. [m/s²]",
        # the bridge with a smooth rail
        "Smooth ΔQ/Q0 20 Hz [-]",
        "Smooth ΔQ/Q0 unfiltered [-]",
        "Smooth contact loss [ms]",
        "Smooth car-body acc. [m/s²]",
        "Smooth deck acc. 20 Hz [m/s²]",
        "Smooth deck disp. 20 Hz [mm]",
    ),
    (
        "0.0",
        "0.000",
        "0.00",
        "0.000",
        "0.00",
        "0.0",
        "0.0",
        "0.000",
        "0.00",
        "0.000",
        "0.00",
        "0.000",
        "0.000",
        "0.000",
        "0.0",
        "0.000",
        "0.000",
        "0.000",
        "0.0",
        "0.000",
        "0.000",
        "0.000",
    ),
    tuple(12 for _ in range(22)),
)
INTERACTION_GROUPS = (
    (0, "Speed"),
    (1, "Bridge (the case): worst of the realisations"),
    (12, "Plain track (reference: the same profiles, no bridge)"),
    (16, "Smooth rail (reference: the bridge without irregularities)"),
)
"""Group labels above the Interaction block: first column (0-based) and text."""

REPORT_TITLE = ResultBlock(
    "out_report_title",
    SHEET_REPORT,
    1,
    2,
    3,
    ("title",),
    header=False,
)
REPORT_INFO = ResultBlock(
    "out_report_info",
    SHEET_REPORT,
    5,
    2,
    11,
    ("Item", "Value"),
    header=False,
)
REPORT_CHECKS = ResultBlock(
    "out_report_checks",
    SHEET_REPORT,
    18,
    2,
    16,
    (
        "Check",
        "Span",
        "Value",
        "Limit",
        "Unit",
        "Util.",
        "Result",
        "Governing",
        "v [km/h]",
        "x [m]",
    ),
    ("General", "0", "0.000", "0.000", "General", "0.000", "General", "General", "0.0", "0.00"),
    (36, 5, 8, 8, 6, 6, 9, 11, 8, 7),
)
REPORT_CHARTS_ROW = 35
REPORT_PAGE_BREAK = REPORT_CHARTS_ROW + 18
"""Last row of the Report's first printed page (the second chart starts page 2)."""
REPORT_NOTES = ResultBlock(
    "out_report_notes",
    SHEET_REPORT,
    74,
    2,
    20,
    ("Notes and warnings",),
)

LOG = ResultBlock(
    "out_log",
    SHEET_LOG,
    5,
    2,
    900,
    ("Section", "Item", "Value", "Unit / note"),
    widths=(14, 34, 40, 40),
)
CASE_TEXT = ResultBlock(
    "out_case_file",
    SHEET_LOG,
    5,
    7,
    600,
    ("Equivalent case file (TOML, docs/case-file.md)",),
    widths=(100,),
)

RESULT_BLOCKS: tuple[ResultBlock, ...] = (
    MESSAGES,
    SUMMARY_INFO,
    CHECKS,
    DYNAMIC_FACTORS,
    FREQUENCY_LIMITS,
    ENV_TRAINS,
    ENVELOPE,
    ACC_LIMIT_LINE,
    DISP_LIMIT_LINE,
    DECK_ENVELOPE,
    MODES,
    MODE_SHAPES,
    INTERACTION,
    REPORT_TITLE,
    REPORT_INFO,
    REPORT_CHECKS,
    REPORT_NOTES,
    LOG,
    CASE_TEXT,
)
"""Every result block; each is a defined name."""

RESULT_CELLS: dict[str, Ref] = {
    STATUS_NAME: STATUS,
    INTERACTION_STATUS_NAME: INTERACTION_STATUS,
}
"""Single result cells written by Python (defined names)."""

FORMULA_CELLS: dict[str, Ref] = {OVERALL_NAME: OVERALL_FORMULA}
"""Result-sheet formula cells (PASS/FAIL flags) with a defined name."""


@dataclass(frozen=True)
class ChartSpec:
    """A scatter chart of the template (data from result blocks).

    ``series``: (title, x block, x column, y block, y column, colour) per series; an empty
    title takes the name from the envelope train-name cell above the series. The last series
    is a limit line (dashed) when ``dashed_last``; ``dashed`` lists further dashed series
    (0-based), e.g. a second limit.
    """

    sheet: str
    anchor: str
    title: str
    x_title: str
    y_title: str
    series: tuple[tuple[str, str, int, str, int, str], ...]
    width: float = 16.0
    height: float = 8.5
    dashed_last: bool = True
    dashed: tuple[int, ...] = ()


TRAIN_COLOURS = (
    "1F77B4",
    "FF7F0E",
    "2CA02C",
    "9467BD",
    "8C564B",
    "E377C2",
    "7F7F7F",
    "BCBD22",
    "17BECF",
    "AEC7E8",
    "FFBB78",
    "98DF8A",
)
"""Series colours of the trains (tab10 and light variants); limit lines are red, dashed."""
LIMIT_COLOUR = "D62728"
COMPARISON_COLOUR = "FF9896"
"""Colour of a comparison limit line (the unfiltered wheel unloading)."""
REFERENCE_COLOUR = "7F7F7F"
"""Colour of the plain-track reference series on the Interaction charts."""
SMOOTH_COLOUR = "2CA02C"
"""Colour of the smooth-rail reference series on the Interaction charts."""


def _train_series(y_col: int) -> tuple[tuple[str, str, int, str, int, str], ...]:
    return tuple(
        ("", ENVELOPE.name, 3 * i, ENVELOPE.name, 3 * i + y_col, TRAIN_COLOURS[i])
        for i in range(MAX_TRAINS)
    )


CHARTS: tuple[ChartSpec, ...] = (
    ChartSpec(
        SHEET_ENVELOPES,
        "B3",
        "Deck acceleration against speed",
        "Speed [km/h]",
        "Max deck acceleration [m/s²]",
        (
            *_train_series(1),
            ("limit", ACC_LIMIT_LINE.name, 0, ACC_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
    ),
    ChartSpec(
        SHEET_ENVELOPES,
        "L3",
        "Deck displacement against speed",
        "Speed [km/h]",
        "Max deck displacement [mm]",
        (
            *_train_series(2),
            ("comfort limit", DISP_LIMIT_LINE.name, 0, DISP_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
    ),
    ChartSpec(
        SHEET_MODES,
        "B3",
        "Mode shapes (scaled to a unit maximum)",
        "x [m]",
        "Shape [-]",
        tuple(
            (f"mode {j + 1}", MODE_SHAPES.name, 0, MODE_SHAPES.name, j + 1, TRAIN_COLOURS[j])
            for j in range(MODE_SHAPE_MODES)
        ),
        width=24.0,
        dashed_last=False,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "B5",
        "Wheel unloading against speed",
        "Speed [km/h]",
        "ΔQ/Q0 [-]",
        (
            ("ΔQ/Q0 20 Hz", INTERACTION.name, 0, INTERACTION.name, 1, TRAIN_COLOURS[0]),
            ("ΔQ/Q0 unfiltered", INTERACTION.name, 0, INTERACTION.name, 3, TRAIN_COLOURS[1]),
            ("plain track, 20 Hz", INTERACTION.name, 0, INTERACTION.name, 12, REFERENCE_COLOUR),
            (
                "limit unfiltered (comparison)",
                INTERACTION.name,
                0,
                INTERACTION.name,
                4,
                COMPARISON_COLOUR,
            ),
            ("limit 20 Hz", INTERACTION.name, 0, INTERACTION.name, 2, LIMIT_COLOUR),
        ),
        width=12.0,
        dashed=(3,),
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "H5",
        "Contact loss against speed",
        "Speed [km/h]",
        "Duration [ms]",
        (
            ("contact loss", INTERACTION.name, 0, INTERACTION.name, 5, TRAIN_COLOURS[0]),
            ("plain track", INTERACTION.name, 0, INTERACTION.name, 14, REFERENCE_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 6, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "N5",
        "Car-body acceleration against speed",
        "Speed [km/h]",
        "Acceleration [m/s²]",
        (
            ("car body", INTERACTION.name, 0, INTERACTION.name, 7, TRAIN_COLOURS[0]),
            ("plain track", INTERACTION.name, 0, INTERACTION.name, 15, REFERENCE_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 8, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_INTERACTION,
        "T5",
        "Deck acceleration (20 Hz) against speed",
        "Speed [km/h]",
        "Acceleration [m/s²]",
        (
            ("deck, 20 Hz", INTERACTION.name, 0, INTERACTION.name, 9, TRAIN_COLOURS[0]),
            ("smooth rail", INTERACTION.name, 0, INTERACTION.name, 20, SMOOTH_COLOUR),
            ("limit", INTERACTION.name, 0, INTERACTION.name, 10, LIMIT_COLOUR),
        ),
        width=12.0,
    ),
    ChartSpec(
        SHEET_REPORT,
        f"B{REPORT_CHARTS_ROW}",
        "Deck acceleration against speed",
        "Speed [km/h]",
        "Max deck acceleration [m/s²]",
        (
            *_train_series(1),
            ("limit", ACC_LIMIT_LINE.name, 0, ACC_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
        width=17.5,
        height=9.0,
    ),
    ChartSpec(
        SHEET_REPORT,
        f"B{REPORT_PAGE_BREAK + 1}",
        "Deck displacement against speed",
        "Speed [km/h]",
        "Max deck displacement [mm]",
        (
            *_train_series(2),
            ("comfort limit", DISP_LIMIT_LINE.name, 0, DISP_LIMIT_LINE.name, 1, LIMIT_COLOUR),
        ),
        width=17.5,
        height=9.0,
    ),
)
"""Native charts of the template, all drawing from result blocks."""


# ============================================================================ Study sheet
# A parametric study over many bridges (docs/excel.md "The Study sheet"): the same inputs as
# a study file (docs/studies.md), read by ttbi_excel.excel.study_sheet into the study-file mapping.
# These fields are not part of INPUT_FIELDS: the single-bridge run never reads them.

STUDY_TRAINS = ("HSLM-A", *(f"HSLM-A{i}" for i in range(1, 11)))
"""Trains a study runs (the study file's ``[analysis] trains``)."""
STUDY_INTERACTION_TRAINS = ("critical", *(f"HSLM-A{i}" for i in range(1, 11)))
STUDY_MATERIALS = ("reinforced", "prestressed", "steel", "composite", "filler beam")
STUDY_EXECUTORS = ("serial", "local", "dask")
STUDY_CRITERIA = (
    ("in_study_size_acc", DECK_ACCELERATION, YES),
    ("in_study_size_comfort", COMFORT_HSLM, YES),
    ("in_study_size_lm71", COMFORT_LM71, NO),
    ("in_study_size_l600", DEFLECTION_L600, NO),
)
"""Sizing criteria: yes/no field → the check (its key goes to the study file), and its
default."""

_study_fields, _study_heads, _study_end = _layout(
    SHEET_STUDY,
    5,
    [
        "Study (docs/studies.md)",
        (
            "in_study_name",
            _text("Study name", "the workbook name", "Shown in every output.", "[study] name"),
        ),
        (
            "in_study_description",
            _text("Description", "blank", "Free text.", "[study] description"),
        ),
        "Bridges: every combination of the types, spans, numbers of spans and heights below",
        (
            "in_study_tracks",
            _num(
                "Tracks on the deck",
                "-",
                2,
                "2",
                "Each track adds its track mass to the section.",
                "[bridges] tracks",
                kind="integer",
                minimum=1,
                min_open=False,
                maximum=2,
                number_format="0",
            ),
        ),
        (
            "in_study_track",
            _choice(
                "Track type",
                ("slab", "ballasted"),
                "slab",
                "Track mass, deck acceleration limit (5.0 / 3.5 m/s²) and the interaction "
                "track model.",
                "[bridges] track",
            ),
        ),
        (
            "in_study_material",
            _choice(
                "Damping material (EN 1991-2 Table 6.6)",
                STUDY_MATERIALS,
                None,
                "Blank: steel for composite, prestressed above 30 m, reinforced otherwise "
                "(the report's rule).",
                "[bridges] material",
            ),
        ),
        (
            "in_study_continuous",
            _yesno(
                "Continuous over inner supports",
                YES,
                "no: simply supported spans in series.",
                "[bridges] continuous",
            ),
        ),
        "Moving-force design check (EN 1990 A2, every train of the list below)",
        (
            "in_study_eurocode",
            _yesno(
                "Run the moving-force check",
                YES,
                "Needed for sizing and for the critical train of the interaction stage.",
                "[analysis] enabled",
            ),
        ),
        (
            "in_study_speed_min",
            _num(
                "Lowest speed",
                "km/h",
                144.0,
                "144",
                "Start of the speed range.",
                "[analysis] speed_kmh min",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_study_speed_max",
            _num(
                "Highest speed",
                "km/h",
                None,
                "blank = 1.2 × line speed",
                "End of the speed range.",
                "[analysis] speed_kmh max",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_study_speed_step",
            _num(
                "Speed step",
                "km/h",
                5.0,
                "5",
                "Step of the speed grid (the highest speed is added when the step does not "
                "reach it).",
                "[analysis] speed_kmh step",
                maximum=600.0,
                number_format="0.00",
            ),
        ),
        (
            "in_study_line_speed",
            _num(
                "Maximum line speed V",
                "km/h",
                320.0,
                "320",
                "Figure A2.3 and the 1.2 × V limit of the checks.",
                "[analysis] line_speed_kmh",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_study_comfort",
            _choice(
                "Level of passenger comfort",
                ("very good", "good", "acceptable"),
                "very good",
                "EN 1990 Table A2.9 (b_v 1.0 / 1.3 / 2.0 m/s²).",
                "[analysis] comfort",
            ),
        ),
        (
            "in_study_points_per_span",
            _num(
                "Deck output intervals per span",
                "-",
                10,
                "10",
                "Envelope points per span.",
                "[analysis] points_per_span",
                kind="integer",
                minimum=2,
                min_open=False,
                maximum=200,
                number_format="0",
            ),
        ),
        "Sizing (bridges without a height: the shallowest section that passes, report 3.1.1)",
        *(
            (
                name,
                _yesno(
                    f"Size for: {check.name}",
                    default,
                    "yes: the sized section meets this check for every train of the list.",
                    "[sizing] criteria",
                ),
            )
            for name, check, default in STUDY_CRITERIA
        ),
        (
            "in_study_height_min",
            _num(
                "Lowest height searched",
                "m",
                0.3,
                "0.3",
                "Start of the height search.",
                "[sizing] height_min",
                maximum=20.0,
                number_format="0.000",
            ),
        ),
        (
            "in_study_height_max",
            _num(
                "Highest height searched",
                "m",
                6.0,
                "6.0",
                "End of the height search.",
                "[sizing] height_max",
                maximum=20.0,
                number_format="0.000",
            ),
        ),
        (
            "in_study_scan_ratio",
            _num(
                "Scan ratio between heights",
                "-",
                1.1,
                "1.1",
                "Heights scanned upwards in this ratio, then bisected.",
                "[sizing] scan_ratio",
                minimum=1.0,
                maximum=2.0,
                number_format="0.00",
            ),
        ),
        (
            "in_study_tolerance",
            _num(
                "Relative tolerance of the height",
                "-",
                0.005,
                "0.005",
                "Width of the final bracket relative to the height.",
                "[sizing] tolerance",
                maximum=0.04,
                number_format="0.000",
            ),
        ),
        "Interaction (train–track–bridge, running safety and comfort, docs/interaction.md)",
        (
            "in_study_interaction",
            _yesno(
                "Run the interaction stage",
                NO,
                "One passage per bridge, speed, track quality, realisation and reference "
                "(about 2–4 s each).",
                "[interaction] enabled",
            ),
        ),
        (
            "in_study_int_train",
            _choice(
                "Interaction train",
                STUDY_INTERACTION_TRAINS,
                "critical",
                "critical: the HSLM-A train governing the moving-force check of each bridge.",
                "[interaction] train",
            ),
        ),
        (
            "in_study_int_speed_min",
            _num(
                "Lowest interaction speed",
                "km/h",
                148.0,
                "148",
                "Start of the interaction speed range.",
                "[interaction] speed_kmh min",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_study_int_speed_max",
            _num(
                "Highest interaction speed",
                "km/h",
                400.0,
                "400",
                "End of the interaction speed range (the summary uses the speeds up to "
                "1.2 × line speed).",
                "[interaction] speed_kmh max",
                maximum=600.0,
                number_format="0.0",
            ),
        ),
        (
            "in_study_int_speed_step",
            _num(
                "Interaction speed step",
                "km/h",
                5.04,
                "5.04 (51 speeds)",
                "Step of the interaction speed grid.",
                "[interaction] speed_kmh step",
                maximum=600.0,
                number_format="0.00",
            ),
        ),
        (
            "in_study_realisations",
            _num(
                "Irregularity realisations",
                "-",
                24,
                "24",
                "Track profiles per speed and quality (the report uses 24).",
                "[interaction] realisations",
                kind="integer",
                minimum=1,
                min_open=False,
                maximum=1000,
                number_format="0",
            ),
        ),
        (
            "in_study_seed",
            _num(
                "Random seed",
                "-",
                2017,
                "2017",
                "Master seed of the profile generator.",
                "[interaction] seed",
                kind="integer",
                minimum=0,
                min_open=False,
                maximum=2**31 - 1,
                number_format="0",
            ),
        ),
        (
            "in_study_references",
            _yesno(
                "Run the references",
                YES,
                "The same profiles on plain track (no bridge) and the bridge with a smooth rail.",
                "[interaction] references",
            ),
        ),
        "Run",
        (
            "in_study_executor",
            _choice(
                "Executor",
                STUDY_EXECUTORS,
                "local",
                "serial: this process; local: local processes; dask: a Dask cluster.",
                "[run] executor",
            ),
        ),
        (
            "in_study_workers",
            _num(
                "Local processes",
                "-",
                0,
                "0 = all cores",
                "Processes of the local executor.",
                "[run] workers",
                kind="integer",
                minimum=0,
                min_open=False,
                maximum=1024,
                number_format="0",
            ),
        ),
        (
            "in_study_scheduler",
            _text(
                "Dask scheduler address",
                "blank",
                "For executor = dask, e.g. tcp://host:8786.",
                "[run] scheduler",
            ),
        ),
        (
            "in_study_retry",
            _yesno(
                "Run failed cases again",
                NO,
                "By default a failed case counts as finished when the study is resumed.",
                "[run] retry_failed",
            ),
        ),
    ],
)

STUDY_LISTS = InputTable(
    "in_study_lists",
    SHEET_STUDY,
    _study_end + 1,
    3,
    16,
    "Lists of the study",
    "Each column is its own list, filled from the top (blank cells are skipped). The bridges "
    "are every combination of the first four columns; heights all blank = sized.",
    (
        Column(
            "types",
            "Section type",
            "",
            "choice",
            "slab",
            "The report's sections (Figure 3.1): slab, beam or composite box.",
            choices=("slab", "beam", "composite"),
        ),
        Column(
            "spans",
            "Span",
            "m",
            "number",
            "(required)",
            "Length of every span.",
            minimum=0.0,
            maximum=500.0,
            number_format="0.00",
        ),
        Column(
            "n_spans",
            "Number of spans",
            "-",
            "integer",
            "1",
            "Equal spans in a row.",
            minimum=1,
            min_open=False,
            maximum=10,
            number_format="0",
        ),
        Column(
            "heights",
            "Height",
            "m",
            "number",
            "all blank = sized",
            "Slab thickness, beam depth or steel box depth.",
            minimum=0.0,
            maximum=20.0,
            number_format="0.000",
        ),
        Column(
            "trains",
            "Train",
            "",
            "choice",
            "HSLM-A (all ten)",
            "Trains of the moving-force check and the sizing (one case per train).",
            choices=STUDY_TRAINS,
            width=13.0,
        ),
        Column(
            "qualities",
            "Track quality",
            "",
            "choice",
            "lower",
            "Irregularity levels of the interaction stage: lower (σ3–25 = 1.0 mm) or "
            "higher (0.4 mm).",
            choices=("lower", "higher"),
            width=13.0,
        ),
    ),
    row_label="{i}",
    default_rows=(("slab", 20.0, 1, None, "HSLM-A", "lower"),),
)

STUDY_FIELDS: tuple[InputField, ...] = tuple(_study_fields)
"""Every input cell of the Study sheet."""
STUDY_HEADINGS: tuple[Heading, ...] = tuple(_study_heads)
STUDY_FIELDS_BY_NAME = {f.name: f for f in STUDY_FIELDS}


def study_field(name: str) -> InputField:
    """The Study-sheet field with defined name ``name``."""
    return STUDY_FIELDS_BY_NAME[name]


# ----------------------------------------------------------------------------- study results
@dataclass(frozen=True)
class StudyColumn:
    """One column of the study summary: a ``StudyResult.summary()`` column shown with its
    unit (cell value = summary value × ``scale``)."""

    key: str
    header: str
    scale: float = 1.0
    number_format: str = "General"
    width: float = 11.0


STUDY_SUMMARY_COLUMNS: tuple[StudyColumn, ...] = (
    StudyColumn("bridge", "Bridge", width=44.0),
    StudyColumn("kind", "Section type"),
    StudyColumn("span_m", "Span [m]", number_format="0.00"),
    StudyColumn("n_spans", "Spans [-]", number_format="0"),
    StudyColumn("height_m", "Height [m]", number_format="0.000"),
    StudyColumn("sized", "Sized"),
    StudyColumn("sizing_governing", "Sizing governed by", width=22.0),
    StudyColumn("n0_hz", "n0 [Hz]", number_format="0.00"),
    StudyColumn("n0_in_band", "n0 in Figure 6.10 band"),
    StudyColumn("governing_check", "Governing check", width=22.0),
    StudyColumn("utilisation", "Utilisation [-]", number_format="0.000"),
    StudyColumn("critical_train", "Critical train"),
    StudyColumn("critical_speed_kmh", "Critical speed [km/h]", number_format="0.0"),
    StudyColumn("mf_deck_acceleration", "Deck acceleration, moving force [m/s²]", 1.0, "0.000"),
    StudyColumn("mf_deck_acceleration_limit", "Deck acceleration limit [m/s²]", 1.0, "0.00"),
    StudyColumn("mf_deck_acceleration_utilisation", "Deck acceleration util. [-]", 1.0, "0.000"),
    StudyColumn("mf_deck_acceleration_train", "Deck acceleration train"),
    StudyColumn("mf_deck_acceleration_speed_kmh", "Deck acceleration at [km/h]", 1.0, "0.0"),
    StudyColumn("mf_comfort_deflection", "Comfort deflection [mm]", 1e3, "0.00"),
    StudyColumn("mf_comfort_deflection_limit", "Comfort deflection limit [mm]", 1e3, "0.00"),
    StudyColumn("mf_comfort_deflection_utilisation", "Comfort deflection util. [-]", 1.0, "0.000"),
    StudyColumn("mf_comfort_deflection_train", "Comfort deflection train"),
    StudyColumn("mf_comfort_deflection_speed_kmh", "Comfort deflection at [km/h]", 1.0, "0.0"),
    StudyColumn("eurocode_passed", "Moving-force check"),
    StudyColumn("quality", "Track quality"),
    StudyColumn("interaction_train", "Interaction train"),
    StudyColumn("delta_q_filtered", "ΔQ/Q0 20 Hz, bridge [-]", 1.0, "0.000"),
    StudyColumn("delta_q_filtered_plain", "ΔQ/Q0 20 Hz, plain track [-]", 1.0, "0.000"),
    StudyColumn("delta_q_filtered_smooth", "ΔQ/Q0 20 Hz, smooth rail [-]", 1.0, "0.000"),
    StudyColumn("delta_q_unfiltered", "ΔQ/Q0 unfiltered, bridge [-]", 1.0, "0.000"),
    StudyColumn("delta_q_unfiltered_plain", "ΔQ/Q0 unfiltered, plain track [-]", 1.0, "0.000"),
    StudyColumn("contact_loss_duration", "Contact loss, bridge [ms]", 1e3, "0.0"),
    StudyColumn("contact_loss_duration_plain", "Contact loss, plain track [ms]", 1e3, "0.0"),
    StudyColumn("car_body_acceleration", "Car-body acceleration, bridge [m/s²]", 1.0, "0.000"),
    StudyColumn(
        "car_body_acceleration_plain", "Car-body acceleration, plain track [m/s²]", 1.0, "0.000"
    ),
    StudyColumn(
        "car_body_acceleration_smooth", "Car-body acceleration, smooth rail [m/s²]", 1.0, "0.000"
    ),
    StudyColumn("deck_acceleration", "Deck acceleration 20 Hz, bridge [m/s²]", 1.0, "0.000"),
    StudyColumn(
        "deck_acceleration_smooth", "Deck acceleration 20 Hz, smooth rail [m/s²]", 1.0, "0.000"
    ),
    StudyColumn("deck_displacement", "Deck displacement, bridge [mm]", 1e3, "0.00"),
    StudyColumn("running_safety_passed", "Running safety"),
    StudyColumn("comfort_passed", "Comfort"),
    StudyColumn("delta_q_unfiltered_passed", "ΔQ/Q0 unfiltered ≤ 0.8 (comparison)"),
    StudyColumn("comfort_limit", "Car-body limit b_v [m/s²]", 1.0, "0.00"),
    StudyColumn("bridge_id", "Bridge id", width=16.0),
)
"""The summary table per bridge and track quality (``StudyResult.summary()``), in order."""

STUDY_VERDICT_KEYS = (
    "eurocode_passed",
    "running_safety_passed",
    "comfort_passed",
    "delta_q_unfiltered_passed",
)
"""Summary columns shown as PASS / FAIL."""

STUDY_LINE_HEADERS = (
    "deck limit: ΔQ/Q0 [-]",
    "deck limit [m/s²]",
    "ΔQ/Q0 limit [-]",
    "ΔQ/Q0 limit: deck [m/s²]",
    "util. 1.0: car body [m/s²]",
    "util. 1.0 [-]",
    "b_v [m/s²]",
    "b_v: util. [-]",
)
"""The chart limit lines (two points per line, x and y columns)."""

STUDY_FAILURE_HEADERS = (
    "Case id",
    "Stage",
    "Bridge",
    "Train",
    "Speed [km/h]",
    "Error",
)

MAX_STUDY_ROWS = 300
"""Summary rows (bridges × track qualities) the template holds."""
MAX_STUDY_CASES = 5000
"""Cases the template's Study cases sheet holds (the results table and the export hold all)."""
MAX_STUDY_CASE_COLUMNS = 60
MAX_STUDY_FAILURES = 1000


@dataclass(frozen=True)
class StudyLayout:
    """Where the study results go: the template's study sheets, or an export workbook.

    Attributes
    ----------
    status : Ref
        One cell: what the results are.
    info, summary, lines, cases, failures : ResultBlock
        Key facts, the summary per bridge, the chart limit lines, every case (its own
        header row first), the failed cases.
    chart_anchors : tuple of str
        Top-left cells of the two charts (summary sheet).
    """

    status: Ref
    info: ResultBlock
    summary: ResultBlock
    lines: ResultBlock
    cases: ResultBlock
    failures: ResultBlock
    chart_anchors: tuple[str, str]

    @property
    def blocks(self) -> tuple[ResultBlock, ...]:
        """Every block."""
        return (self.info, self.summary, self.lines, self.cases, self.failures)

    def names(self) -> dict[str, Ref]:
        """Defined name → range."""
        out = {b.name: b.ref for b in self.blocks}
        out[STUDY_STATUS_NAME] = self.status
        return out


STUDY_STATUS_NAME = "out_study_status"
STUDY_CHART_ROW = 15
STUDY_SUMMARY_ROW = 36


def study_layout(
    summary_sheet: str,
    cases_sheet: str,
    failures_sheet: str,
    n_summary: int = MAX_STUDY_ROWS,
    n_cases: int = MAX_STUDY_CASES,
    n_case_columns: int = MAX_STUDY_CASE_COLUMNS,
    n_failures: int = MAX_STUDY_FAILURES,
) -> StudyLayout:
    """The study result blocks on the given sheets, with the given capacities."""
    return StudyLayout(
        status=Ref(summary_sheet, 3, 3, 3, 3),
        info=ResultBlock(
            "out_study_info", summary_sheet, 6, 2, 8, ("Item", "Value"), widths=(44, 60)
        ),
        summary=ResultBlock(
            "out_study_summary",
            summary_sheet,
            STUDY_SUMMARY_ROW,
            2,
            max(1, n_summary),
            tuple(c.header for c in STUDY_SUMMARY_COLUMNS),
            tuple(c.number_format for c in STUDY_SUMMARY_COLUMNS),
        ),
        lines=ResultBlock(
            "out_study_lines", summary_sheet, 6, 5, 5, STUDY_LINE_HEADERS, ("0.000",) * 8
        ),
        cases=ResultBlock(
            "out_study_cases",
            cases_sheet,
            4,
            2,
            max(1, n_cases) + 1,
            tuple(f"column {j + 1}" for j in range(n_case_columns)),
            header=False,
        ),
        failures=ResultBlock(
            "out_study_failures",
            failures_sheet,
            5,
            2,
            max(1, n_failures),
            STUDY_FAILURE_HEADERS,
            widths=(16, 12, 44, 11, 12, 90),
        ),
        chart_anchors=(f"B{STUDY_CHART_ROW}", f"J{STUDY_CHART_ROW}"),
    )


STUDY_LAYOUT = study_layout(SHEET_STUDY_SUMMARY, SHEET_STUDY_CASES, SHEET_STUDY_FAILURES)
"""The study result sheets of the template (the Run-study button writes them)."""


def defined_names() -> dict[str, Ref]:
    """Every defined name of the template and the range it refers to."""
    out: dict[str, Ref] = {VERSION_NAME: VERSION_CELL}
    out.update({f.name: f.ref for f in INPUT_FIELDS})
    out.update({t.name: t.ref for t in INPUT_TABLES})
    out.update({b.name: b.ref for b in RESULT_BLOCKS})
    out.update(RESULT_CELLS)
    out.update(FORMULA_CELLS)
    out.update({f.name: f.ref for f in STUDY_FIELDS})
    out[STUDY_LISTS.name] = STUDY_LISTS.ref
    out.update(STUDY_LAYOUT.names())
    return out
