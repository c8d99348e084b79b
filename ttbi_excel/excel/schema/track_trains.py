"""The Track and Trains sheets: the track mass on the bridge, the slab-track model of the
interaction analysis, the trains to run and the user trains with their axles."""

from __future__ import annotations

from solver.model.real_trains import real_train_names
from solver.model.sections import BALLASTED_TRACK_MASS_PER_TRACK, SLAB_TRACK_MASS_PER_TRACK
from ttbi_excel.excel.schema.base import VALUE_COL, Column, InputTable, _layout, _num
from ttbi_excel.excel.schema.sheets import SHEET_TRACK, SHEET_TRAINS

HSLM_CHOICES = ("HSLM-A", *(f"HSLM-A{i}" for i in range(1, 11)), "HSLM-B")
"""The HSLM names of the trains list."""

TRAIN_CHOICES = (*HSLM_CHOICES, *real_train_names())
"""The trains list of the Trains sheet (the hidden Lists sheet): the HSLM names, then the real
trains of the shipped catalogue (docs/real-trains.md); the user trains follow there."""


_T_SLAB = SLAB_TRACK_MASS_PER_TRACK / 1e3
_T_BALLAST = BALLASTED_TRACK_MASS_PER_TRACK / 1e3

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
                maximum=50.0,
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
                maximum=1000.0,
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
                maximum=2000.0,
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
                maximum=1e6,
            ),
        ),
        (
            "in_rail_density",
            _num(
                "Rail density",
                "kg/m³",
                7850.0,
                "7850",
                "Steel density.",
                None,
                number_format="0",
                maximum=30000.0,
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
                maximum=1000.0,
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
                maximum=50.0,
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
                maximum=100.0,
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
                maximum=30000.0,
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
                maximum=1e5,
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
                maximum=1e5,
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
                minimum=0.1,
                min_open=False,
                maximum=5.0,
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
                maximum=1e5,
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
                maximum=50.0,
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
                maximum=50.0,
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
        "span only; placeholder curves); a real train ("
        + ", ".join(real_train_names())
        + "; axle loads UNVERIFIED, docs/real-trains.md); or the name of a user train "
        "defined below. An empty list runs HSLM-A."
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
            minimum=0.0,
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
            minimum=0.0,
            number_format="0.0",
        ),
    ),
)
