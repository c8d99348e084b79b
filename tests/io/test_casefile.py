"""Case files: the shipped examples read, bad input is reported field by field."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import pytest

from solver.eurocode.en1991_2 import zeta_table_6_6
from solver.model.real_trains import real_train
from solver.model.sections import report_section
from ttbi_excel.io.casefile import load_case, parse_case
from ttbi_excel.io.errors import InputError

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def base() -> dict:
    return {
        "bridge": {"spans": [20.0, 20.0], "EI": 30e9, "mass": 15000, "damping": 0.01},
        "analysis": {"trains": ["HSLM-A1"], "speed_kmh": {"min": 150, "max": 200, "step": 10}},
    }


def problems(data: dict) -> list[str]:
    with pytest.raises(InputError) as err:
        parse_case(data, "case.toml")
    return [str(p) for p in err.value.problems]


CASE_EXAMPLES = sorted(p for p in EXAMPLES.glob("*.toml") if not p.stem.endswith("study"))
"""The case files among the examples (``*study.toml`` are study files, docs/studies.md)."""


@pytest.mark.parametrize("path", CASE_EXAMPLES, ids=lambda p: p.name)
def test_examples_read(path: Path) -> None:
    case = load_case(path)
    assert case.check.trains
    assert case.check.speeds


def test_issue_example_fields() -> None:
    """The example of the case-file documentation, converted to SI."""
    data = {
        "bridge": {
            "spans": [20.0, 20.0],
            "EI": 30e9,
            "mass": 15000,
            "damping": "EN1991-2",
            "material": "prestressed",
        },
        "analysis": {
            "trains": ["HSLM-A1", "HSLM-A10"],
            "speed_kmh": {"min": 150, "max": 420, "step": 2.5},
            "track": "slab",
            "f_max": 30.0,
            "n_modes": 3,
        },
    }
    case = parse_case(data)
    c = case.check
    assert [t.name for t in c.trains] == ["HSLM-A1", "HSLM-A10"]
    assert c.speeds[0] == pytest.approx(150 / 3.6)
    assert c.speeds[-1] == pytest.approx(420 / 3.6)
    assert len(c.speeds) == 109  # 150, 152.5, …, 420
    assert c.line_speed == pytest.approx(420 / 3.6 / 1.2)
    assert c.n_modes == 3
    assert c.f_max == 30.0
    assert c.bridge.damping == pytest.approx(zeta_table_6_6("prestressed", 20.0))
    assert c.bridge.span_lengths.tolist() == [20.0, 20.0]
    assert any("line speed not given" in n for n in case.notes)


def test_all_ten_trains_and_defaults() -> None:
    d = base()
    d["analysis"]["trains"] = "HSLM-A"
    d["analysis"]["line_speed_kmh"] = 300
    d["analysis"]["speed_kmh"] = {}
    c = parse_case(d).check
    assert len(c.trains) == 10
    assert c.speeds[0] == pytest.approx(144 / 3.6)  # 40 m/s default lower end
    assert c.speeds[-1] == pytest.approx(360 / 3.6)  # 1.2 × line speed
    assert c.track == "slab"


def test_section_from_dimensions() -> None:
    """A slab section gives the section module's EI and mass (track mass by track type)."""
    d = base()
    del d["bridge"]["EI"], d["bridge"]["mass"]
    d["bridge"]["section"] = {"type": "slab", "height": 1.2, "tracks": 2}
    d["analysis"]["track"] = "ballasted"
    span = parse_case(d).check.bridge.spans[0].segments[0]
    from solver.model.sections import BALLASTED_TRACK_MASS_PER_TRACK, TrackMass

    ref = report_section("slab", 1.2, 2)
    props = type(ref)(**{**ref.__dict__, "track": TrackMass(BALLASTED_TRACK_MASS_PER_TRACK, 2)})
    assert pytest.approx(props.properties().EI) == span.EI
    assert span.mass == pytest.approx(props.properties().mass)


def test_segments_and_supports() -> None:
    d = base()
    d["bridge"]["segments"] = [
        {"span": 1, "length": 5.0, "EI": 40e9, "mass": 16000},
        {"span": 1, "length": 15.0, "EI": 30e9, "mass": 15000},
    ]
    d["bridge"]["supports"] = {"k_vertical": ["rigid", 2e9, "rigid"], "k_rotation": 0}
    b = parse_case(d).check.bridge
    assert [s.length for s in b.spans[0].segments] == [5.0, 15.0]
    assert b.supports[1].k_vertical == 2e9
    assert math.isinf(b.supports[0].k_vertical)


def test_user_train_in_kN() -> None:
    d = base()
    d["train"] = [{"name": "Test", "positions": [0, 3, 20, 23], "loads_kN": [200] * 4}]
    d["analysis"]["trains"] = ["Test", "HSLM-A2"]
    c = parse_case(d).check
    assert c.trains[0].name == "Test"
    assert c.trains[0].loads.tolist() == [200e3] * 4


def test_real_trains_by_name_next_to_hslm() -> None:
    """Real trains are named in [analysis] trains like HSLM trains (case, spaces, hyphens and
    aliases as in trains_by_name) and are the catalogue's trains (docs/real-trains.md); a
    note carries each one's status."""
    d = base()
    d["analysis"]["trains"] = ["ICE2", "HSLM-A1", "talgo", "Talgo 350"]
    case = parse_case(d)
    trains = case.check.trains
    assert [t.name for t in trains] == ["ICE2", "HSLM-A1", "Talgo 350"]
    for t in (trains[0], trains[2]):
        ref = real_train(t.name)
        assert t.positions.tolist() == ref.positions.tolist()
        assert t.loads.tolist() == ref.loads.tolist()
    notes = [n for n in case.notes if "real-train axle loads" in n]
    assert len(notes) == 2 and all("UNVERIFIED" in n for n in notes)


def test_unknown_train_lists_real_trains_too() -> None:
    """A train name found nowhere is named at its key; the message lists HSLM-A, HSLM-B, the
    real trains and the user trains of the file."""
    d = base()
    d["train"] = [{"name": "Mine", "positions": [0, 3], "loads_kN": [100, 100]}]
    d["analysis"]["trains"] = ["Eurostar"]
    (found,) = [p for p in problems(d) if p.startswith("[analysis] trains[0]:")]
    assert "'Eurostar'" in found
    assert "HSLM-A10, HSLM-B, ICE2, Talgo 350, Mine" in found


@pytest.mark.parametrize(
    ("path", "value", "where", "shown"),
    [
        (("bridge", "spans"), [20.0, -5.0], "[bridge] spans[1]", "-5.0"),
        (("bridge", "spans"), [], "[bridge] spans", "[]"),
        (("bridge", "EI"), 0.0, "[bridge] EI", "0.0"),
        (("bridge", "mass"), [15000, -1], "[bridge] mass[1]", "-1"),
        (("bridge", "mass"), "heavy", "[bridge] mass", "'heavy'"),
        (("analysis", "trains"), ["HSLM-A11"], "[analysis] trains[0]", "'HSLM-A11'"),
        (("analysis", "speed_kmh"), {"min": 300, "max": 200}, "[analysis] speed_kmh", "300"),
        (
            ("analysis", "speed_kmh"),
            {"min": 150, "max": 200, "step": 0},
            "[analysis] speed_kmh step",
            "0",
        ),
        (("analysis", "track"), "concrete", "[analysis] track", "'concrete'"),
        (("bridge", "damping"), 5.0, "[bridge] damping", "5.0"),
    ],
)
def test_bad_value_named(path: tuple[str, str], value: object, where: str, shown: str) -> None:
    """The message names the field, shows the value found and what is expected."""
    d = base()
    d[path[0]][path[1]] = value
    found = [p for p in problems(d) if p.startswith(where + ":")]
    assert found, problems(d)
    assert shown in found[0]
    assert "expected" in found[0]


def test_unknown_key_named() -> None:
    d = base()
    d["bridge"]["spam"] = 1
    d["analysis"]["speed"] = 300
    found = problems(d)
    assert any(p.startswith("[bridge] spam:") for p in found)
    assert any(p.startswith("[analysis] speed:") and "speed_kmh" in p for p in found)


def test_all_problems_listed_at_once() -> None:
    d = base()
    d["bridge"]["spans"] = [20.0, -1.0]
    d["analysis"]["trains"] = ["HSLM-X"]
    d["analysis"]["speed_kmh"] = {"min": 300, "max": 100}
    d["analysis"]["track"] = "gravel"
    found = problems(d)
    assert len(found) >= 4, found


def test_toml_syntax_error(tmp_path: Path) -> None:
    p = tmp_path / "broken.toml"
    p.write_text("[bridge\nspans = [20]\n")
    with pytest.raises(InputError) as err:
        load_case(p)
    assert "TOML" in str(err.value)


def test_interaction_that_is_not_a_table_is_an_input_problem() -> None:
    data = {
        "bridge": {"spans": [20.0], "EI": 1e10, "mass": 1e4, "damping": 0.01},
        "analysis": {"line_speed_kmh": 300},
        "interaction": 5,
    }
    assert "[interaction]: 5 — expected a table" in problems(data)


def test_figure_6_9_and_annex_f_inputs() -> None:
    """``[analysis]`` torsion_frequency [Hz], carefully_maintained_track,
    axle_loads_distributed and figure_6_9 reach the check input unchanged (Hz is SI);
    left out they are unknown and the detailed reading is used; bad values are reported by
    key (docs/case-file.md)."""
    d = base()
    assert parse_case(d).check.torsion_frequency is None
    assert parse_case(d).check.carefully_maintained_track is None
    assert parse_case(d).check.figure_6_9_reading == "detailed"
    d["analysis"].update(
        torsion_frequency=9.5,
        carefully_maintained_track=True,
        axle_loads_distributed=False,
        figure_6_9="Simplified",
    )
    c = parse_case(d).check
    assert c.torsion_frequency == 9.5
    assert c.carefully_maintained_track is True
    assert c.axle_loads_distributed is False
    assert c.figure_6_9_reading == "simplified"
    bad = base()
    bad["analysis"].update(torsion_frequency=-1.0, carefully_maintained_track="yes", figure_6_9="x")
    got = problems(bad)
    for key in ("torsion_frequency", "carefully_maintained_track", "figure_6_9"):
        assert any(f"[analysis] {key}" in p for p in got), (key, got)


def test_bridge_variants_read() -> None:
    """``[[variant]]`` tables become the check's bridge variants with their factors, added
    mass [kg/m] and source (defaults 1, 0 and "case file")."""
    text = """
[bridge]
spans = [20.0]
EI = 2.4317e10
mass = 15000
damping = 0.01
[analysis]
trains = ["HSLM-A1"]
line_speed_kmh = 250
[[variant]]
name = "lower mass"
mass_factor = 0.9
source = "dry ballast"
[[variant]]
name = "track lift"
added_mass = 1200
"""
    import tomllib

    from ttbi_excel.io.casefile import parse_case

    case = parse_case(tomllib.loads(text), "variants.toml")
    v = case.check.variants
    assert [x.name for x in v] == ["lower mass", "track lift"]
    assert (v[0].mass_factor, v[0].stiffness_factor, v[0].source) == (0.9, 1.0, "dry ballast")
    assert (v[1].added_mass, v[1].source) == (1200.0, "case file")


def _case_text(spans: str, trains: str = "", continuous: str = "") -> str:
    return f"""
[bridge]
spans = {spans}
EI = 1.5e9
mass = 12000
damping = 0.02
{continuous}
[analysis]
{trains}
line_speed_kmh = 250
"""


def test_default_trains_follow_table_6_4() -> None:
    """Without ``trains`` the HSLM of EN 1991-2 Table 6.4 (eurocode-facts Addendum 2, A2-3):
    HSLM-B on a simply supported span under 7 m, HSLM-A on longer or continuous ones, with a
    note naming the rule; trains given that leave out HSLM-B on such a span are run, noted."""
    import tomllib

    short = parse_case(tomllib.loads(_case_text("[5.0]")), "short.toml")
    assert [t.name for t in short.check.trains] == ["HSLM-B (N=13, d=3.16667 m)"]
    assert any("Table 6.4" in n and "apply HSLM-B" in n for n in short.notes)
    long = parse_case(tomllib.loads(_case_text("[12.0]")), "long.toml")
    assert [t.name for t in long.check.trains] == [f"HSLM-A{i}" for i in range(1, 11)]
    assert any("Table 6.4" in n and "HSLM-A" in n for n in long.notes)
    cont = parse_case(tomllib.loads(_case_text("[5.0, 5.0]")), "cont.toml")
    assert len(cont.check.trains) == 10
    assert any("continuous or complex" in n for n in cont.notes)
    given = parse_case(tomllib.loads(_case_text("[5.0]", 'trains = ["HSLM-A1"]')), "given.toml")
    assert [t.name for t in given.check.trains] == ["HSLM-A1"]
    assert any("asks for HSLM-B here" in n for n in given.notes)


def test_deck_end_inputs() -> None:
    """``[bridge] deck_end = { e, overhang, track_bridge_interaction }`` reaches the check
    input in m (SI, unchanged); left out, the deck ends are not checked; the δH variant is
    true by default (docs/case-file.md)."""
    d = base()
    c = parse_case(d).check
    assert c.deck_end_e is None and c.deck_end_overhang is None
    d["bridge"]["deck_end"] = {"e": 1.1, "overhang": 0.4}
    c = parse_case(d).check
    assert (c.deck_end_e, c.deck_end_overhang) == (1.1, 0.4)
    assert c.deck_end_track_bridge_interaction is True
    d["bridge"]["deck_end"] = {"overhang": 0, "track_bridge_interaction": False}
    c = parse_case(d).check
    assert c.deck_end_e is None and c.deck_end_overhang == 0.0
    assert c.deck_end_track_bridge_interaction is False
    d["bridge"]["deck_end"] = {"track_bridge_interaction": False}
    case = parse_case(d)
    assert any("neither e nor overhang" in n for n in case.notes)


@pytest.mark.parametrize(
    ("table", "where", "expected"),
    [
        ({"e": 0.0}, "[bridge] deck_end e: 0.0", "a number > 0 and <= 10 [m]"),
        ({"e": 1100}, "[bridge] deck_end e: 1100", "a number > 0 and <= 10 [m]"),
        ({"overhang": -0.2}, "[bridge] deck_end overhang: -0.2", "a number >= 0 and <= 20 [m]"),
        ({"overhang": "0.4 m"}, "[bridge] deck_end overhang: '0.4 m'", ">= 0 and <= 20 [m]"),
        ({"track_bridge_interaction": "no"}, "[bridge] deck_end track_bridge_interaction", "true"),
        ({"lever": 1.0}, "[bridge] deck_end lever: (unknown key 'lever')", "e, overhang"),
    ],
)
def test_bad_deck_end_named(table: dict, where: str, expected: str) -> None:
    """A bad deck-end value is reported at its key with the value, unit and range."""
    d = base()
    d["bridge"]["deck_end"] = table
    found = [p for p in problems(d) if p.startswith(where)]
    assert found and expected in found[0], problems(d)


def test_deck_end_that_is_not_a_table() -> None:
    d = base()
    d["bridge"]["deck_end"] = 1.1
    assert "[bridge] deck_end: 1.1 — expected a table" in problems(d)


def test_the_docs_deck_end_example_reads() -> None:
    """The ``deck_end`` line of docs/case-file.md reads as written, in m."""
    doc = (Path(__file__).resolve().parents[2] / "docs" / "case-file.md").read_text("utf-8")
    line = next(x for x in doc.splitlines() if x.startswith("deck_end = {"))
    d = base()
    d["bridge"].update(tomllib.loads(line))
    c = parse_case(d).check
    assert (c.deck_end_e, c.deck_end_overhang) == (1.1, 0.4)


def test_listed_speeds_get_no_step_warning() -> None:
    """A speed list is the user's choice: no warning about a step larger than 5 km/h, which
    a grid with such a step gets (the resonance refinement runs either way)."""
    import tomllib

    from solver.moving_force.check import _warnings
    from solver.moving_force.modal import compute_modes

    listed = parse_case(
        tomllib.loads(_case_text("[12.0]", "speed_kmh = [250, 280, 300]")), "list.toml"
    )
    grid = parse_case(
        tomllib.loads(_case_text("[12.0]", "speed_kmh = { min = 250, max = 300, step = 25 }")),
        "grid.toml",
    )
    assert listed.check.speeds_listed and not grid.check.speeds_listed
    basis = compute_modes(listed.check.bridge)
    step = "the speed step is larger than 5 km/h"
    assert not any(step in w for w in _warnings(listed.check, basis))
    assert any(step in w for w in _warnings(grid.check, basis))


@pytest.mark.parametrize(
    ("spans", "speeds", "expected"),
    [
        ([20.0], {"min": 150, "max": 384, "step": 8}, []),
        ([20.0, 400.0], {"min": 150, "max": 384, "step": 8}, ["span 2 is 400 m"]),
        ([20.0], {"min": 150, "max": 600, "step": 50}, ["a speed of 600 km/h"]),
    ],
)
def test_a_legal_value_that_is_likely_a_unit_slip_gets_a_note(
    spans: list[float], speeds: dict[str, float], expected: list[str]
) -> None:
    """A span over 300 m or a speed over 1.2 × 420 km/h is legal but almost surely a unit slip:
    the case runs with a note asking to check the unit; ordinary values get none."""
    data = {
        "bridge": {"spans": spans, "EI": 1e11, "mass": 20000.0, "damping": 0.01},
        "analysis": {"trains": ["HSLM-A1"], "speed_kmh": speeds, "line_speed_kmh": 320},
    }
    case = parse_case(data)
    slips = [n for n in case.notes if "check that" in n]
    assert len(slips) == len(expected)
    for text, note in zip(expected, slips, strict=True):
        assert text in note and ("in m" in note or "in km/h" in note)


def test_every_problem_of_the_bridge_is_reported_at_once() -> None:
    """A bad span no longer hides the sections, supports and damping after it: the negative
    span, the missing height of span 2 and the bad damping are listed together."""
    data = {
        "bridge": {
            "spans": [-20.0, 20.0],
            "sections": [
                {"type": "slab", "height": 1.6, "tracks": 2},
                {"type": "slab", "tracks": 2},
            ],
            "damping": -1,
        },
        "analysis": {"trains": ["HSLM-A1"], "line_speed_kmh": 320},
    }
    with pytest.raises(InputError) as err:
        parse_case(data)
    where = [p.where for p in err.value.problems]
    assert "[bridge] spans[0]" in where
    assert any(w.startswith("[bridge] sections[1]") and "height" in w for w in where), where
    assert "[bridge] damping" in where


def test_a_bad_line_speed_does_not_hide_the_speed_range() -> None:
    """A bad line speed and a bad speed step are reported together."""
    data = {
        "bridge": {"spans": [20.0], "EI": 1e11, "mass": 20000.0, "damping": 0.01},
        "analysis": {
            "trains": ["HSLM-A1"],
            "line_speed_kmh": -320,
            "speed_kmh": {"min": 150, "max": 384, "step": -5},
        },
    }
    with pytest.raises(InputError) as err:
        parse_case(data)
    where = {p.where for p in err.value.problems}
    assert {"[analysis] line_speed_kmh", "[analysis] speed_kmh step"} <= where


def test_the_workbook_cut_off_has_the_case_files_bound() -> None:
    """The Analysis sheet's f_max cell validates against the case file's bound."""
    from ttbi_excel.excel import schema as sc
    from ttbi_excel.io.casefile.parse import F_MAX_HZ

    assert sc.input_field("in_f_max").maximum == F_MAX_HZ
    data = {
        "bridge": {"spans": [20.0], "EI": 1e11, "mass": 20000.0, "damping": 0.01},
        "analysis": {"trains": ["HSLM-A1"], "line_speed_kmh": 320, "f_max": F_MAX_HZ},
    }
    assert parse_case(data).check.f_max == F_MAX_HZ
    data["analysis"]["f_max"] = 2 * F_MAX_HZ
    with pytest.raises(InputError, match=r"f_max"):
        parse_case(data)
