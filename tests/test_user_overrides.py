"""User overrides the docs offer, end to end from both front ends.

A user's EN 1990 Figure A2.3 table (``[[figure_a2_3]]`` in a case file, the Figure A2.3 table
on the workbook's Limits sheet) replaces the built-in curves in the comfort checks. References:
the figure value at (V, L) by hand (linear in L on each curve, then linear in V between the
curves), and the solver called directly with the same table (a second path through the
project). The user's damping, user trains and deck-acceleration limit, from a case file and
from the workbook, against the solver called directly with the same input.
"""

from __future__ import annotations

import re
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from solver.eurocode.checks import COMFORT_HSLM, COMFORT_LM71
from solver.eurocode.en1990_a2 import FIGURE_A2_3_DEFAULT, FigureA23Curve, FigureA23Table
from solver.moving_force.check import run_eurocode_check
from solver.provenance import USER_DATA, Provenance
from solver.units import kmh_to_ms
from ttbi_excel.cli.main import main
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.app import run_file
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.io.casefile import parse_case

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "slab_bridge_20m.toml"
L_SPAN = 20.0  # [m] the example's span

CURVE_300 = ([0, 15, 30, 50, 80, 120], [1700, 1700, 1840, 2200, 1810, 1160])
CURVE_400 = ([0, 15, 30, 50, 80, 120], [2000, 2000, 2100, 2400, 2000, 1300])
"""Two user curves [m], [-]: the docs' example at 300 km/h and a second one at 400 km/h."""

FIGURE_AT_320_KMH_20_M = 1804.0
"""By hand: L/δ at L = 20 m is 1700 + 140·5/15 = 1746.67 (300 km/h) and 2000 + 100·5/15 =
2033.33 (400 km/h); at V = 320 km/h: 1746.67 + 0.2·(2033.33 − 1746.67) = 1804.0."""


def _user_table_toml() -> str:
    out = []
    for v, (L, y) in ((300, CURVE_300), (400, CURVE_400)):
        out.append(
            f"[[figure_a2_3]]\nspeed_kmh = {v}\nL = {L}\nL_over_delta = {y}\n"
            f'source = "digitised for the test, {v} km/h"\n'
        )
    return "\n".join(out)


def _user_table() -> FigureA23Table:
    return FigureA23Table(
        tuple(
            FigureA23Curve(
                V=kmh_to_ms(v),
                L=np.array(L, dtype=float),
                l_over_delta=np.array(y, dtype=float),
                provenance=Provenance(USER_DATA, "test"),
                provisional=False,
            )
            for v, (L, y) in ((300, CURVE_300), (400, CURVE_400))
        )
    )


def _comfort(checks) -> dict[str, float]:  # type: ignore[no-untyped-def]
    return {c.key: c.limit for c in checks if c.key in (COMFORT_LM71.key, COMFORT_HSLM.key)}


def test_the_docs_figure_example_reads() -> None:
    """The ``[[figure_a2_3]]`` example of docs/case-file.md reads as written, its curve marked
    as user data with the source the user gave."""
    doc = (ROOT / "docs" / "case-file.md").read_text(encoding="utf-8")
    block = re.search(r"```toml\n(\[\[figure_a2_3\]\].*?)```", doc, re.S)
    assert block is not None
    case = parse_case(tomllib.loads(EXAMPLE.read_text() + "\n" + block.group(1)), "docs")
    (curve,) = case.check.figure_a23.curves
    assert curve.provenance.status == USER_DATA
    assert "digitised" in curve.provenance.source
    assert pytest.approx(kmh_to_ms(300.0)) == curve.V


def test_case_file_figure_table_sets_the_comfort_limits() -> None:
    """A case file's ``[[figure_a2_3]]`` gives the comfort limits of the hand-computed figure
    value, the same as the solver called with the same table, and not the built-in ones."""
    case = parse_case(tomllib.loads(EXAMPLE.read_text() + "\n" + _user_table_toml()), "t")
    user = _comfort(run_eurocode_check(case.check).checks)
    direct = _comfort(run_eurocode_check(replace(case.check, figure_a23=_user_table())).checks)
    builtin = _comfort(
        run_eurocode_check(replace(case.check, figure_a23=FIGURE_A2_3_DEFAULT)).checks
    )
    assert set(user) == {COMFORT_LM71.key, COMFORT_HSLM.key}
    assert user == pytest.approx(direct, rel=1e-12)
    reading = FIGURE_A2_3_DEFAULT.lookup(L_SPAN, case.check.line_speed).l_over_delta
    # the LM71 comfort limit is L / (figure · k / b_v): only the figure value changed
    assert user[COMFORT_LM71.key] * FIGURE_AT_320_KMH_20_M == pytest.approx(
        builtin[COMFORT_LM71.key] * reading, rel=1e-9
    )
    assert user[COMFORT_LM71.key] != pytest.approx(builtin[COMFORT_LM71.key], rel=1e-3)


def test_case_file_figure_table_runs_from_the_cli(tmp_path: Path) -> None:
    """``ttbi check`` of a case file with ``[[figure_a2_3]]`` completes (exit 0)."""
    path = tmp_path / "figure.toml"
    path.write_text(EXAMPLE.read_text() + "\n" + _user_table_toml(), encoding="utf-8")
    assert main(["check", str(path), "-q", "-o", str(tmp_path / "out")]) == 0


def test_workbook_figure_table_change_runs_and_sets_the_limits(tmp_path: Path) -> None:
    """One changed value of the Limits sheet's Figure A2.3 table: the workbook runs, the Log
    says the table replaces the built-in one, and the comfort limits are those of the solver
    called with the same table."""
    port = build_example(EXAMPLES[0])
    rows = [list(r) for r in sc.FIGURE_A2_3.default_rows]
    # an engineer corrects one breakpoint of the 300 km/h curve, the first at or beyond 20 m
    j = next(i for i, r in enumerate(rows) if r[0] == 300.0 and float(r[1]) >= L_SPAN)
    rows[j][2] = float(rows[j][2]) + 100.0
    fill_inputs(port, {}, {sc.FIGURE_A2_3.name: rows})
    src = port.save(tmp_path / "figure.xlsx")
    outcome, saved = run_file(src, tmp_path / "figure_results.xlsx")
    assert outcome.ok, [m.text for m in outcome.messages]
    assert saved is not None and outcome.result is not None
    assert any("Figure A2.3" in m.text and "replaces" in m.text for m in outcome.messages)
    case = outcome.conversion.case
    assert case is not None
    table = case.check.figure_a23
    assert table is not FIGURE_A2_3_DEFAULT
    assert all(c.provenance.status == USER_DATA for c in table.curves)
    direct = run_eurocode_check(replace(case.check, figure_a23=table))
    builtin = run_eurocode_check(replace(case.check, figure_a23=FIGURE_A2_3_DEFAULT))
    user = _comfort(outcome.result.checks)
    assert set(user) == {COMFORT_LM71.key, COMFORT_HSLM.key}
    assert user == pytest.approx(_comfort(direct.checks), rel=1e-12)
    assert user[COMFORT_LM71.key] != pytest.approx(
        _comfort(builtin.checks)[COMFORT_LM71.key], rel=1e-4
    )


def test_workbook_with_the_old_default_figure_table_gets_the_built_in_curves() -> None:
    """A workbook made from a template before 2.2 holds the old default Figure A2.3 rows
    (eurocode-facts §5.6 bacadra breakpoints and the Addendum 1 placeholder, marked
    provisional): it gets the current built-in curves and says so; one value changed there
    makes the table the user's, as for any other table."""
    from ttbi_excel.excel.convert import convert_inputs
    from ttbi_excel.excel.reader import read_inputs

    old = [[*r, "ttbi default"] for r in sc.FIGURE_A2_3_ROWS_2_1]
    assert (120.0, 35.0, 600.0, sc.NO) in sc.FIGURE_A2_3_ROWS_2_1  # bacadra, §5.6
    assert (300.0, 50.0, 2198.0, sc.YES) in sc.FIGURE_A2_3_ROWS_2_1  # Addendum 1 placeholder
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {}, {sc.FIGURE_A2_3.name: old})
    conv = convert_inputs(read_inputs(port))
    assert conv.case is not None
    assert conv.case.check.figure_a23 is FIGURE_A2_3_DEFAULT
    assert any("before 2.2" in m.text for m in conv.messages)
    old[5][2] = 950.0
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {}, {sc.FIGURE_A2_3.name: old})
    conv = convert_inputs(read_inputs(port))
    assert conv.case is not None
    table = conv.case.check.figure_a23
    assert table is not FIGURE_A2_3_DEFAULT
    assert any(c.provisional for c in table.curves)


# ------------------------------------------------------- damping, user trains, acceleration limit
USER_AXLES = ([0.0, 3.0, 14.0, 17.0, 28.0, 31.0], [170.0, 170.0, 170.0, 170.0, 170.0, 170.0])
"""A user train [m], [kN]: three two-axle bogies."""


def _case_text(**extra: str) -> str:
    """The 20 m slab example with one train and a coarse grid (and ``extra`` lines per table)."""
    bridge = extra.get("bridge", 'damping = "EN1991-2"')
    analysis = extra.get("analysis", 'trains = ["HSLM-A1"]')
    return (
        '[project]\nname = "override"\n\n[bridge]\nspans = [20.0]\n'
        'section = { type = "slab", height = 1.60, tracks = 2 }\nmaterial = "reinforced"\n'
        f"{bridge}\n\n[analysis]\nline_speed_kmh = 320\n"
        "speed_kmh = { min = 200, max = 384, step = 8 }\n"
        f'track = "slab"\ncomfort = "very good"\n{analysis}\n' + extra.get("tail", "")
    )


def _workbook_outcome(tmp_path: Path, fields: dict, tables: dict):  # type: ignore[no-untyped-def]
    port = build_example(EXAMPLES[0])
    base = {"in_speed_min": 200.0, "in_speed_max": 384.0, "in_speed_step": 8.0}
    fill_inputs(port, {**base, **fields}, {"in_trains": [["HSLM-A1"]], **tables})
    src = port.save(tmp_path / "override.xlsx")
    outcome, _ = run_file(src, tmp_path / "override_results.xlsx")
    assert outcome.ok, [m.text for m in outcome.messages]
    assert outcome.result is not None and outcome.conversion.case is not None
    return outcome


def _peak_acc(result) -> float:  # type: ignore[no-untyped-def]
    return float(np.nanmax(result.sweep.max_acceleration))


def test_user_damping_from_both_front_ends(tmp_path: Path) -> None:
    """``damping = 0.02`` in a case file and *user value* 2 % on the Bridge sheet: both give
    the solver's result for a bridge of damping 0.02 (the same check called directly), and
    not the Table 6.6 value's (a second path through the project)."""
    case = parse_case(tomllib.loads(_case_text(bridge="damping = 0.02")), "override.toml")
    assert case.check.bridge.damping == 0.02
    book = _workbook_outcome(tmp_path, {"in_damping": "user value", "in_damping_percent": 2.0}, {})
    assert book.conversion.case.check.bridge.damping == pytest.approx(0.02, rel=1e-12)
    direct = run_eurocode_check(case.check)
    table = run_eurocode_check(parse_case(tomllib.loads(_case_text()), "default.toml").check)
    assert _peak_acc(book.result) == pytest.approx(_peak_acc(direct), rel=1e-9)
    assert _peak_acc(direct) < _peak_acc(table)  # more damping than Table 6.6's 1.5 %


def test_user_train_from_both_front_ends(tmp_path: Path) -> None:
    """A ``[[train]]`` table and the same train on the Trains sheet (name, axles, loads in kN)
    run as the train the solver is given directly: same axles in N, same peak response."""
    from solver.model.trains import Train

    pos, loads = USER_AXLES
    tail = f'\n[[train]]\nname = "My train"\npositions = {pos}\nloads_kN = {loads}\n'
    case = parse_case(
        tomllib.loads(_case_text(analysis='trains = ["My train"]', tail=tail)), "t.toml"
    )
    (train,) = case.check.trains
    assert isinstance(train, Train)
    np.testing.assert_allclose(train.loads, np.array(loads) * 1e3, rtol=1e-12)
    book = _workbook_outcome(
        tmp_path,
        {},
        {
            "in_trains": [["My train"]],
            "in_user_trains": [["My train", None]],
            "in_user_axles": [["My train", x, q] for x, q in zip(pos, loads, strict=True)],
        },
    )
    (wtrain,) = book.conversion.case.check.trains
    np.testing.assert_allclose(wtrain.positions, train.positions, rtol=0, atol=1e-12)
    np.testing.assert_allclose(wtrain.loads, train.loads, rtol=1e-12)
    direct = run_eurocode_check(replace(case.check, trains=(train,)))
    assert _peak_acc(book.result) == pytest.approx(_peak_acc(direct), rel=1e-9)
    assert _peak_acc(run_eurocode_check(case.check)) == pytest.approx(_peak_acc(direct), rel=1e-12)


def test_user_acceleration_limit_from_both_front_ends(tmp_path: Path) -> None:
    """``acceleration_limit = 3.0`` in a case file and 3.0 m/s² on the Limits sheet replace the
    slab track's 5.0 m/s² in the deck-acceleration check (the value given, by definition)."""
    case = parse_case(
        tomllib.loads(_case_text(analysis='trains = ["HSLM-A1"]\nacceleration_limit = 3.0')),
        "a.toml",
    )
    book = _workbook_outcome(tmp_path, {"in_acc_limit": 3.0}, {})
    for result in (run_eurocode_check(case.check), book.result):
        acc = [c for c in result.checks if "acceleration" in c.key]
        assert acc and all(c.limit == pytest.approx(3.0, rel=1e-12) for c in acc)
