"""The charts an engineer hands in (issue 12): each span against speed with its own limits,
the line speed and 1.2 × it marked, legends without series that have no data, tick labels
in plain formats, mode shapes only of the modes there are.

References: the sweep of the run itself (each span's curve is the largest over the trains,
so its largest value is the largest computed value in the span, and at every speed it is at
least every train run there); the Summary's comfort check of each span (its limit is the
span's curve limit at the governing speed, EN 1990 A2.4.4.3.1 read at that speed); EN 1991-2
6.4.6.2 for 1.2 × the line speed. The bridge: continuous 20 m + 32 m slab spans, whose
comfort limits differ.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from helpers.workbook_faults import span_row
from openpyxl import load_workbook
from openpyxl.workbook.workbook import Workbook

from solver.eurocode.checks import COMFORT_HSLM
from solver.model.bridge import in_span
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.app import RunOutcome, run_file
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.template import write_template

SPANS_M = (20.0, 32.0)


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunOutcome, Workbook]:
    """The two-span bridge run headless; the results workbook loaded back."""
    tmp = tmp_path_factory.mktemp("charts")
    port = build_example(EXAMPLES[2])
    fill_inputs(
        port,
        {"in_speed_step": 10.0, "in_continuous": "yes"},
        {"in_spans": [span_row(length=L, type="slab", height=1.6, tracks=2) for L in SPANS_M]},
    )
    src = port.save(tmp / "two_spans.xlsx")
    outcome, saved = run_file(src)
    assert outcome.ok and saved is not None
    return outcome, load_workbook(saved)


@pytest.fixture(scope="module")
def fresh(tmp_path_factory: pytest.TempPathFactory) -> Workbook:
    return load_workbook(write_template(tmp_path_factory.mktemp("t") / "t.xlsx"))


def _block(wb: Workbook, b: sc.ResultBlock) -> np.ndarray:
    """The block's values as floats (NaN for blanks)."""
    ref = b.ref
    rows = wb[ref.sheet].iter_rows(
        min_row=ref.row,
        max_row=ref.last_row,
        min_col=ref.col,
        max_col=ref.last_col,
        values_only=True,
    )
    return np.array(
        [[np.nan if not isinstance(v, int | float) else float(v) for v in r] for r in rows]
    )


def _ref(text: str) -> Ref:
    """A chart's range formula as a Ref (the sheet quoted or not)."""
    ref = parse_ref(text)
    assert ref is not None, text
    return ref


def _hidden(ch: Any) -> set[int]:
    return {e.idx for e in ch.legend.legendEntry if e.delete}


def _spec_charts(wb: Workbook, sheet: str) -> list[tuple[sc.ChartSpec, Any]]:
    specs = [c for c in sc.CHARTS if c.sheet == sheet]
    charts = wb[sheet]._charts
    assert len(charts) == len(specs)
    return list(zip(specs, charts, strict=True))


def test_each_span_curve_is_its_largest_over_the_trains(run: tuple[RunOutcome, Workbook]) -> None:
    """Per span: the acceleration and displacement curves reach exactly the largest value
    the sweep computed in that span and are at every speed at least every train run there."""
    outcome, wb = run
    res = outcome.result
    assert res is not None
    sw = res.sweep
    data = _block(wb, sc.SPAN_CURVES)
    supports = res.input.bridge.support_positions
    assert supports.size - 1 == len(SPANS_M)
    for s in range(len(SPANS_M)):
        cols = data[:, sc.SPAN_CURVE_COLS * s : sc.SPAN_CURVE_COLS * (s + 1)]
        used = np.isfinite(cols[:, 0])
        v_kmh, acc, disp = cols[used, 0], cols[used, 1], cols[used, 3]
        inside = in_span(sw.x, supports, s)
        for curve, env, scale in (
            (acc, sw.max_acceleration, 1.0),
            (disp, sw.max_displacement, 1e3),
        ):
            sub = np.where(inside, np.nan_to_num(env, nan=-np.inf), -np.inf)
            assert np.nanmax(curve) == pytest.approx(sub.max() * scale, rel=1e-9)
            per_run = sub.max(axis=2) * scale  # (n_trains, n_speeds)
            for k, v in enumerate(sw.speeds):
                row = np.flatnonzero(np.isclose(v_kmh, ms_to_kmh(float(v))))
                ran = sw.computed[:, k]
                if ran.any():
                    assert row.size == 1
                    assert curve[row[0]] >= np.max(per_run[ran, k]) * (1 - 1e-9)
    # the spans the bridge lacks stay blank
    assert np.isnan(data[:, sc.SPAN_CURVE_COLS * len(SPANS_M) :]).all()


def test_each_span_has_its_own_comfort_limit(run: tuple[RunOutcome, Workbook]) -> None:
    """The comfort limit of each span's chart is the limit its Summary check reads at the
    governing speed; the two spans' limits differ (one smallest limit for all spans was the
    defect); the limit stops at the line speed, and the acceleration limit is the check's."""
    outcome, wb = run
    res = outcome.result
    assert res is not None
    data = _block(wb, sc.SPAN_CURVES)
    checks = {c.span: c for c in res.checks if c.key == COMFORT_HSLM.key}
    v_line = ms_to_kmh(res.input.line_speed)
    firsts = []
    for s in range(len(SPANS_M)):
        c = checks[s + 1]
        v, lim = data[:, sc.SPAN_CURVE_COLS * s], data[:, sc.SPAN_CURVE_COLS * s + 4]
        row = int(np.flatnonzero(np.isclose(v, ms_to_kmh(c.speed)))[0])
        assert lim[row] == pytest.approx(c.limit * 1e3, rel=1e-9)
        # the check's value comes from the fine deck grid at the governing run, the curve
        # from the sweep's deck points: within 3 %
        assert data[row, sc.SPAN_CURVE_COLS * s + 3] == pytest.approx(c.value * 1e3, rel=0.03)
        assert np.isnan(lim[v > v_line + 1e-6]).all() and np.isfinite(lim[v <= v_line]).all()
        firsts.append(lim[0])
    assert firsts[0] != pytest.approx(firsts[1], rel=1e-3)
    acc = next(c for c in res.checks if c.key == "deck_acceleration")
    used = np.isfinite(data[:, 0])
    assert np.allclose(data[used, 2], acc.limit)


def test_line_speed_markers(run: tuple[RunOutcome, Workbook]) -> None:
    """The markers stand at V and 1.2 V (EN 1991-2 6.4.6.2) from 0 to the top of each
    chart's data, and every chart against speed on Envelopes, Spans and Report draws them
    dotted from that block (the Interaction charts too)."""
    outcome, wb = run
    res = outcome.result
    assert res is not None
    lines = _block(wb, sc.CHART_LINES)
    v = ms_to_kmh(res.input.line_speed)
    assert lines[:, sc.CHART_LINES_V] == pytest.approx([v, v])
    assert lines[:, sc.CHART_LINES_V12] == pytest.approx([1.2 * v, 1.2 * v])
    curves = _block(wb, sc.SPAN_CURVES)
    for s in range(len(SPANS_M)):
        for j, cols in ((0, (1, 2)), (1, (3, 4))):
            top = lines[1, sc.span_marker_col(s, j)]
            assert lines[0, sc.span_marker_col(s, j)] == 0.0
            data = curves[:, [sc.SPAN_CURVE_COLS * s + c for c in cols]]
            assert top == pytest.approx(np.nanmax(data), rel=1e-9)
    assert lines[1, sc.CHART_LINES_ACC_TOP] >= np.nanmax(res.sweep.max_acceleration)
    assert np.isnan(lines[:, sc.span_marker_col(len(SPANS_M), 0) :]).all()
    # no interaction in this run: the Interaction charts' markers stay blank
    assert np.isnan(lines[:, sc.CHART_LINES_INTERACTION_TOP :]).all()
    for sheet in (sc.SHEET_ENVELOPES, sc.SHEET_SPANS, sc.SHEET_INTERACTION, sc.SHEET_REPORT):
        for spec, ch in _spec_charts(wb, sheet):
            if spec.x_title != "Speed [km/h]":
                continue
            dotted = [s for s in ch.series if s.graphicalProperties.line.prstDash == "sysDot"]
            assert len(dotted) == 2, spec.title
            x_cols = {_ref(s.xVal.numRef.f) for s in dotted}
            assert x_cols == {
                sc.CHART_LINES.ref.sub(0, j, 2, 1) for j in (sc.CHART_LINES_V, sc.CHART_LINES_V12)
            }


def test_legends_show_only_series_with_data(run: tuple[RunOutcome, Workbook]) -> None:
    """After a run: no legend entry for the two unused train slots (10 HSLM trains of 12),
    for modes beyond those computed ("mode 6" with 5 modes was the defect), for spans the
    bridge lacks; every series with data keeps its entry."""
    outcome, wb = run
    res = outcome.result
    assert res is not None
    n_trains = len(res.sweep.train_names)
    (env_acc, acc_chart), (_, disp_chart) = _spec_charts(wb, sc.SHEET_ENVELOPES)
    assert _hidden(acc_chart) == set(range(n_trains, sc.MAX_TRAINS))
    assert _hidden(disp_chart) == set(range(n_trains, sc.MAX_TRAINS))
    ((_, modes_chart),) = _spec_charts(wb, sc.SHEET_MODES)
    n_modes = min(res.basis.n_modes, sc.MODE_SHAPE_MODES)
    assert _hidden(modes_chart) == set(range(n_modes, sc.MODE_SHAPE_MODES))
    spans = _spec_charts(wb, sc.SHEET_SPANS)
    for i, (spec, ch) in enumerate(spans):
        # two deck charts, then two per span
        empty = i >= 2 + 2 * len(SPANS_M)
        assert _hidden(ch) == (set(range(len(spec.series))) if empty else set()), spec.title
    (_, rep_acc), (_, rep_spans) = _spec_charts(wb, sc.SHEET_REPORT)
    assert _hidden(rep_acc) == set(range(n_trains, sc.MAX_TRAINS))
    assert _hidden(rep_spans) == set(range(2 * len(SPANS_M), 2 * sc.MAX_SPAN_CHARTS))
    assert env_acc.series[-1][0] == "limit"
    # the study sheets' charts (filled by a study run, not this one) keep every entry
    for sheet in (sc.SHEET_STUDY_SUMMARY,):
        assert all(not _hidden(ch) for ch in wb[sheet]._charts) and wb[sheet]._charts


def test_template_charts_formats_and_per_span_slots(fresh: Workbook) -> None:
    """Tick labels in their own plain formats (not the cells' "100.00" and "4.000"), no
    hidden legend entry in the template, and on the Spans sheet two deck charts and two
    charts per span slot whose curves and limits are that span's columns."""
    for sheet in {c.sheet for c in sc.CHARTS}:
        for spec, ch in _spec_charts(fresh, sheet):
            for axis, fmt in ((ch.x_axis, spec.x_format), (ch.y_axis, spec.y_format)):
                assert axis.numFmt is not None and axis.numFmt.sourceLinked is False
                assert axis.numFmt.formatCode == fmt and "0.0" not in fmt
            assert ch.x_axis.tickLblPos == "low"  # below the plot where y < 0
            assert not _hidden(ch)
    spans = _spec_charts(fresh, sc.SHEET_SPANS)
    assert len(spans) == 2 + 2 * sc.MAX_SPAN_CHARTS
    for k in range(sc.MAX_SPAN_CHARTS):
        for j, (y, lim) in enumerate(((1, 2), (3, 4))):
            spec, ch = spans[2 + 2 * k + j]
            assert f"Span {k + 1}:" in spec.title
            first, last = ch.series[0], ch.series[-1]
            b = sc.SPAN_CURVES.ref
            col = sc.SPAN_CURVE_COLS * k
            assert _ref(first.yVal.numRef.f) == b.sub(0, col + y, b.n_rows, 1)
            assert _ref(last.yVal.numRef.f) == b.sub(0, col + lim, b.n_rows, 1)
            assert last.graphicalProperties.line.prstDash == "dash"


def test_report_keeps_its_chart_anchors(fresh: Workbook) -> None:
    """The Report's two charts stay at REPORT_CHARTS_ROW and after REPORT_PAGE_BREAK; the
    second is every span against its own limit."""
    (a, _), (d, ch) = _spec_charts(fresh, sc.SHEET_REPORT)
    assert a.anchor == f"B{sc.REPORT_CHARTS_ROW}" and d.anchor == f"B{sc.REPORT_PAGE_BREAK + 1}"
    titles = [s.tx.v for s in ch.series]
    assert titles[:4] == ["span 1", "span 1 limit", "span 2", "span 2 limit"]
    assert len(titles) == 2 * sc.MAX_SPAN_CHARTS + 2


def test_spans_sheet_prints_only_the_spans_there_are(
    run: tuple[RunOutcome, Workbook], fresh: Workbook
) -> None:
    """After a run the Spans sheet prints the deck charts and the two spans' charts; the
    template prints every slot."""
    _, wb = run

    def last_row(ws: Any) -> int:
        return int(str(ws.print_area).rsplit("$", 1)[1])

    rows = sc.SPAN_CHART_ROWS
    assert last_row(wb[sc.SHEET_SPANS]) == sc.SPAN_CHARTS_TOP + (len(SPANS_M) + 1) * rows - 1
    full = sc.SPAN_CHARTS_TOP + (sc.MAX_SPAN_CHARTS + 1) * rows - 1
    assert last_row(fresh[sc.SHEET_SPANS]) == full < sc.SPAN_CURVES.row - 1


def test_a_span_beyond_figure_a2_3_runs_without_comfort_limit_lines(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A 130 m span is beyond Figure A2.3 (L ≤ 120 m): the run completes, the check says the
    comfort deflection was not checked, and no chart draws a comfort limit for it, and the
    Report says the span lies outside Figure 6.10 (before, the span curves raised the figure's
    ValueError and the Report's band text formatted a missing band: internal errors)."""
    port = build_example(EXAMPLES[0])
    fill_inputs(
        port,
        {"in_speed_step": 50.0},
        {"in_spans": [span_row(length=130.0, EI=5000.0, mass=60.0)], "in_trains": [["HSLM-A1"]]},
    )
    outcome, saved = run_file(port.save(tmp_path / "long.xlsx"))
    assert outcome.ok and saved is not None, [m.text for m in outcome.messages]
    assert outcome.result is not None
    assert any("comfort deflection not checked" in w for w in outcome.result.warnings)
    wb = load_workbook(saved)
    data = _block(wb, sc.SPAN_CURVES)
    assert np.isfinite(data[:, 3]).any() and not np.isfinite(data[:, 4]).any()
    lines = _block(wb, sc.DISP_LIMIT_LINE)
    assert not np.isfinite(lines).any()
    decisions = [str(v) for r in wb[sc.SHEET_REPORT].iter_rows(values_only=True) for v in r if v]
    assert any("L = 130 m outside the figure's 4–100 m range" in t for t in decisions)
