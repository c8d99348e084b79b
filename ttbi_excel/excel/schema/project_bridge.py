"""The Project and Bridge sheets: project data, line and track, the structural system,
damping, the spans table (each span with its section) and the support springs."""

from __future__ import annotations

from ttbi_excel.excel.schema.base import (
    NO,
    VALUE_COL,
    YES,
    Column,
    InputTable,
    _choice,
    _layout,
    _num,
    _text,
    _yesno,
)
from ttbi_excel.excel.schema.sheets import SHEET_BRIDGE, SHEET_PROJECT
from ttbi_excel.io.casefile.bridge import EI_RANGE, MASS_RANGE, SPAN_RANGE_M

_GN_M2 = 1e9
"""N m² per GN·m² (the EI column's unit)."""
_T_M = 1e3
"""kg/m per t/m (the mass columns' unit)."""

DAMPING_TABLE = "EN 1991-2 Table 6.6"
DAMPING_USER = "user value"

SECTION_KINDS = ("slab", "beam", "composite", "direct")

TITLE_BLOCK_SINCE = "2.5.0"
"""The template version that added the report title-block fields (structure, checker,
revision, date)."""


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
                "Engineer",
                "blank",
                "Author of the report: printed in its title block (not used in the analysis).",
                None,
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
        "Report title block (printed on the Report sheet; not used in the analysis)",
        *(
            (name, {**_text(label, blank, desc, None), "since": TITLE_BLOCK_SINCE})
            for name, label, blank, desc in (
                (
                    "in_structure",
                    "Structure",
                    "blank",
                    "Structure or element the report is about (e.g. a bridge number).",
                ),
                ("in_checker", "Checker", "blank", "Name of the checking engineer."),
                ("in_revision", "Revision", "blank", "Revision of the report (e.g. A, P01)."),
                (
                    "in_report_date",
                    "Date",
                    "blank = the run date",
                    "Date of the report revision (a date or text).",
                ),
            )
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
    # every section dimension, modulus and density is > 0 (solver.model.sections)
    opts: dict[str, object] = {"number_format": "0.000", "minimum": 0.0}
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
            minimum=SPAN_RANGE_M[0],
            maximum=SPAN_RANGE_M[1],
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
            minimum=EI_RANGE[0] / _GN_M2,
            maximum=EI_RANGE[1] / _GN_M2,
            number_format="0.000",
            scale=_GN_M2,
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
            minimum=MASS_RANGE[0] / _T_M,
            maximum=MASS_RANGE[1] / _T_M,
            number_format="0.000",
            scale=_T_M,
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
            "Vertical support spring; a number > 0 or the word rigid.",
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
