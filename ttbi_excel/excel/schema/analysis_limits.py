"""The Analysis and Limits sheets: method, speeds, modes and numerics, the LM71 factors, the
interaction settings; the limits of the checks and the EN 1990 Figure A2.3 table."""

from __future__ import annotations

from solver.eurocode.en1990_a2 import FIGURE_A2_3_DEFAULT
from solver.units import ms_to_kmh
from ttbi_excel.excel.schema.base import (
    NO,
    VALUE_COL,
    YES,
    CellValue,
    Column,
    InputTable,
    _choice,
    _layout,
    _num,
    _yesno,
)
from ttbi_excel.excel.schema.sheets import SHEET_ANALYSIS, SHEET_LIMITS

METHOD_EUROCODE = "Eurocode moving force"
METHOD_INTERACTION = "Interaction"
METHOD_BOTH = "Both"
METHODS = (METHOD_EUROCODE, METHOD_INTERACTION, METHOD_BOTH)

DECK_END_SINCE = "2.4.0"
"""The template version that added the deck-end inputs (``in_deck_end_*``)."""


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
                maximum=1000.0,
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
        "Deck-end displacements under LM71 (EN 1991-2 6.5.4.5.2; blank = not checked)",
        (
            "in_deck_end_e",
            {
                **_num(
                    "Neutral axis to top of deck e",
                    "m",
                    None,
                    "blank = δH not checked",
                    "δH = θ·e at every deck end, θ the end rotation under α·LM71·Φ.",
                    "[bridge] deck_end e",
                    maximum=10.0,
                    number_format="0.000",
                ),
                "since": DECK_END_SINCE,
            },
        ),
        (
            "in_deck_end_overhang",
            {
                **_num(
                    "Deck overhang beyond the end bearing a",
                    "m",
                    None,
                    "blank = δV not checked",
                    "δV = θ·a at every deck end (the overhang turns with the end).",
                    "[bridge] deck_end overhang",
                    minimum=0.0,
                    min_open=False,
                    maximum=20.0,
                    number_format="0.000",
                ),
                "since": DECK_END_SINCE,
            },
        ),
        (
            "in_deck_end_interaction",
            {
                **_yesno(
                    "Track–bridge interaction taken into account",
                    YES,
                    "The δH limit: yes 8 mm, no 10 mm (δV: 2 mm above 160 km/h, else 3 mm).",
                    "[bridge] deck_end track_bridge_interaction",
                ),
                "since": DECK_END_SINCE,
            },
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
                maximum=1000.0,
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
                maximum=20.0,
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


def _rows_2_1() -> tuple[tuple[float, float, float, str], ...]:
    bacadra = (
        (120.0, (0, 10, 22, 35, 120), (800, 800, 900, 600, 600)),
        (160.0, (0, 12, 29, 63, 120), (900, 900, 1200, 600, 600)),
        (200.0, (0, 14, 37, 90, 120), (1000, 1000, 1550, 600, 600)),
        (220.0, (0, 17, 40, 102, 120), (1200, 1200, 1700, 600, 600)),
    )
    spans = (5, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120)
    derived = (
        (250.0, (1422, 1422, 1446, 1534, 1623, 1802, 1823, 1632, 1441, 1305, 1127, 969, 791,
                 793)),
        (280.0, (1592, 1592, 1595, 1664, 1753, 1933, 2112, 1966, 1775, 1584, 1454, 1277, 1099,
                 943)),
        (300.0, (1706, 1706, 1706, 1751, 1840, 2019, 2198, 2188, 1997, 1806, 1672, 1495, 1317,
                 1163)),
        (350.0, (1990, 1990, 1990, 1993, 2058, 2237, 2416, 2595, 2552, 2361, 2170, 1979, 1862,
                 1685)),
    )  # fmt: skip
    rows = [
        (v, float(L), float(y), NO) for v, Ls, ys in bacadra for L, y in zip(Ls, ys, strict=True)
    ]
    rows += [
        (v, float(L), float(y), YES) for v, ys in derived for L, y in zip(spans, ys, strict=True)
    ]
    return tuple(rows)


FIGURE_A2_3_ROWS_2_1 = _rows_2_1()
"""The default rows (speed [km/h], L [m], L/δ [-], provisional) of the Figure A2.3 table in
templates before 2.2: the crude 120–220 km/h breakpoints and the provisional 250–350 km/h
placeholder that the current built-in curves replace. A workbook that still holds them
unchanged gets the current built-in curves."""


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
        "are a digitisation of the figure, UNVERIFIED (each curve's status in the Source "
        "column and docs/eurocode-data.md): replace them with values read from the standard. "
        "Unchanged, ttbi uses its built-in table."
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

VARIANTS = InputTable(
    name="in_variants",
    sheet=SHEET_ANALYSIS,
    top=_analysis_end + 1,
    col=VALUE_COL,
    n_rows=8,
    title="Bounds of mass and stiffness (EN 1991-2 6.4.6.3): variants of the bridge",
    description=(
        "Optional. One row per variant: the check runs the nominal bridge and every variant, "
        "and each result is the largest over them, naming its variant. Mass × factor + added "
        "mass, EI × factor, on every segment. The bounds are your design basis (the standard "
        "gives the principle, not the numbers). Empty: the nominal bridge only."
    ),
    row_label="{i}",
    since="2.3.0",
    columns=(
        Column("name", "Name", "", "text", "required", "The variant's name.", width=18.0),
        Column(
            "mass_factor",
            "Mass factor",
            "-",
            "number",
            "1",
            "Multiplies the mass per metre, 0.5–2.0.",
            minimum=0.5,
            maximum=2.0,
            min_open=False,
            number_format="0.000",
        ),
        Column(
            "added_mass",
            "Added mass",
            "kg/m",
            "number",
            "0",
            "Added to the mass per metre after the factor (e.g. a future track lift).",
            number_format="0",
        ),
        Column(
            "stiffness_factor",
            "EI factor",
            "-",
            "number",
            "1",
            "Multiplies EI, 0.5–2.0.",
            minimum=0.5,
            maximum=2.0,
            min_open=False,
            number_format="0.000",
        ),
        Column(
            "source", "Source", "", "text", "workbook", "Where the values come from.", width=30.0
        ),
    ),
)
