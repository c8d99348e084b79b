"""The Study sheet: a parametric study over many bridges (docs/excel.md "The Study sheet").

The same inputs as a study file (docs/studies.md), read by :mod:`ttbi_excel.excel.study_sheet`
into the study-file mapping: the study's fields (:data:`STUDY_FIELDS`, :func:`study_field`),
their headings, the lists of the study (:data:`STUDY_LISTS`) and the choices they allow.
These fields are not part of :data:`~ttbi_excel.excel.schema.INPUT_FIELDS`: the single-bridge
run never reads them.
"""

from __future__ import annotations

from solver.eurocode.checks import COMFORT_HSLM, COMFORT_LM71, DECK_ACCELERATION, DEFLECTION_L600
from solver.model.real_trains import real_train_names
from solver.studies.sizing import SEARCHES
from ttbi_excel.excel.schema.base import (
    NO,
    YES,
    Column,
    Heading,
    InputField,
    InputTable,
    _choice,
    _layout,
    _num,
    _text,
    _yesno,
)
from ttbi_excel.excel.schema.sheets import SHEET_STUDY

SIZING_SINCE = "2.5.0"
"""The template version that added the sizing search and below-band cells."""

STUDY_TRAINS = ("HSLM-A", *(f"HSLM-A{i}" for i in range(1, 11)), *real_train_names())
"""Trains a study runs (the study file's ``[analysis] trains``): HSLM-A and the real trains
(docs/real-trains.md)."""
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
                "Heights scanned in this ratio (down from the highest, or up from the lowest "
                "with search = lowest), then bisected.",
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
        (
            "in_study_search",
            {
                **_choice(
                    "Height search",
                    SEARCHES,
                    "stiff-side",
                    "stiff-side: down from the highest height, the lower end of the passing "
                    "range that contains it; lowest: up from the lowest height, the shallowest "
                    "passing height anywhere (may lie below a failing band, docs/studies.md).",
                    "[sizing] search",
                ),
                "since": SIZING_SINCE,
            },
        ),
        (
            "in_study_below_band",
            {
                **_yesno(
                    "Allow a first frequency below the Figure 6.10 band",
                    NO,
                    "no: n0 ≥ n0,lower of the longest span is a sizing criterion; yes: a "
                    "section with every resonance under the speed range may be returned.",
                    "[sizing] below_band",
                ),
                "since": SIZING_SINCE,
            },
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
