"""Bad workbook inputs (issue 4 item 5): every problem named with its Sheet!cell, the value
found and what is expected, in the Messages area and on the CLI; no result written; the
input file byte-identical unless the user asked to write into it.

Each case starts from the 20 m slab example and breaks one thing, as an engineer might (the
cases: ``helpers.workbook_faults``; the wider corpus of faults: ``test_workbook_corpus``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from helpers.workbook_faults import CASES, Case, span_row
from openpyxl import load_workbook

from ttbi_excel.cli.main import main
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.app import run_file
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs
from ttbi_excel.excel.ports import OpenpyxlPort


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    """Each bad workbook, built once."""
    tmp = tmp_path_factory.mktemp("bad")
    out = {}
    for case in CASES:
        port = build_example(EXAMPLES[0])
        case.change(port)
        out[case.id] = port.save(tmp / "bad.xlsx").read_bytes()
    return out


def _bad(files: dict[str, bytes], case: Case, tmp_path: Path) -> tuple[Case, Path]:
    src = tmp_path / "bad.xlsx"
    src.write_bytes(files[case.id])
    return case, src


SOME = [
    c for c in CASES if c.id in ("several at once", "deleted input sheet", "deleted result sheet")
]


def _errors(messages: Any) -> list[tuple[str, str, str]]:
    return [(m.where, m.value, m.text) for m in messages if m.level == "ERROR"]


def _found(expected: tuple[str, str, str], errors: list[tuple[str, str, str]]) -> bool:
    w, v, t = expected
    return any(e[0] == w and v in e[1] and t in e[2] for e in errors)


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_every_problem_named_nothing_written(
    files: dict[str, bytes], case: Case, tmp_path: Path
) -> None:
    """``ttbi run`` (file → file): each problem with Sheet!cell, value and expectation; no
    results file; the input byte-identical."""
    case, src = _bad(files, case, tmp_path)
    before = src.read_bytes()
    dst = tmp_path / "out.xlsx"
    outcome, saved = run_file(src, dst)
    assert outcome.status == "input_error" and outcome.result is None
    errors = _errors(outcome.messages)
    assert len(errors) == len(case.expected), errors
    for e in case.expected:
        assert _found(e, errors), (e, errors)
    for _, value, text in errors:  # the cell's value as typed: no dict, no SI conversion
        assert not value.startswith("{") and "expected" not in text, (value, text)
    assert saved is None and not dst.exists()
    assert src.read_bytes() == before


@pytest.mark.parametrize("case", SOME, ids=[c.id for c in SOME])
def test_cli_lists_every_problem(
    files: dict[str, bytes], case: Case, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The CLI exits 2 and prints each problem as 'Sheet!cell: value — expected …'."""
    case, src = _bad(files, case, tmp_path)
    before = src.read_bytes()
    assert main(["run", str(src), "-q"]) == 2
    err = capsys.readouterr().err
    assert f"{len(case.expected)} input problem" in err
    for where, value, expected in case.expected:
        assert f"{where}: " in err and value in err and expected in err
    assert "Traceback" not in err
    assert src.read_bytes() == before
    assert not src.with_name("bad_results.xlsx").exists()


@pytest.mark.parametrize("case", SOME, ids=[c.id for c in SOME])
def test_in_place_writes_only_messages(files: dict[str, bytes], case: Case, tmp_path: Path) -> None:
    """--in-place (the user asked to write into the workbook): the Messages area lists the
    problems and the status says so; every result sheet is left exactly as it was."""
    case, src = _bad(files, case, tmp_path)
    wb0 = load_workbook(src)
    results_before = {
        s: [[c.value for c in r] for r in wb0[s].iter_rows()]
        for s in sc.RESULT_SHEETS
        if s in wb0.sheetnames
    }
    outcome, saved = run_file(src, in_place=True)
    assert saved == src and not outcome.ok
    wb = load_workbook(src)
    for s, cells in results_before.items():
        assert [[c.value for c in r] for r in wb[s].iter_rows()] == cells, s
    msgs = wb[sc.SHEET_MESSAGES]
    status = msgs[sc.STATUS.local].value
    assert status.startswith("INPUT PROBLEMS")
    ref = sc.MESSAGES.ref
    rows = [
        [msgs.cell(ref.row + i, ref.col + j).value for j in range(ref.n_cols)]
        for i in range(ref.n_rows)
    ]
    written = [(r[1], r[2], r[3]) for r in rows if r[0] == "ERROR"]
    for e in case.expected:
        assert _found(e, written), (e, written)


def test_earlier_results_survive_a_failed_run(tmp_path: Path) -> None:
    """A good run in place, then a bad input: the earlier results stay whole (never a
    half-written sheet) and the status tells they are not the current inputs' results."""
    port = build_example(EXAMPLES[0])
    fill_inputs(port, {"in_speed_step": 20.0}, {"in_trains": [["HSLM-A1"]]})
    src = port.save(tmp_path / "w.xlsx")
    ok, _ = run_file(src, in_place=True)
    assert ok.ok
    good = load_workbook(src)
    summary = [[c.value for c in r] for r in good[sc.SHEET_SUMMARY].iter_rows()]
    p = OpenpyxlPort.open(src)
    fill_inputs(p, {"in_line_speed": -1.0})
    p.save(src)
    bad, _ = run_file(src, in_place=True)
    assert not bad.ok
    wb = load_workbook(src)
    assert [[c.value for c in r] for r in wb[sc.SHEET_SUMMARY].iter_rows()] == summary
    assert wb[sc.SHEET_MESSAGES][sc.STATUS.local].value.startswith("INPUT PROBLEMS")


def test_internal_error_leaves_no_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A solver failure during the run: no results file at all (results are saved through a
    temporary file only after every block is written)."""

    def boom(*args: Any, **kwargs: Any) -> Any:
        raise RuntimeError("solver exploded")

    monkeypatch.setattr("solver.design.service.run_eurocode_check", boom)
    src = build_example(EXAMPLES[0]).save(tmp_path / "w.xlsx")
    before = src.read_bytes()
    with pytest.raises(RuntimeError, match="exploded"):
        run_file(src, tmp_path / "out.xlsx")
    assert not (tmp_path / "out.xlsx").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.xlsx"]
    assert src.read_bytes() == before


def test_output_onto_the_input_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src = build_example(EXAMPLES[0]).save(tmp_path / "w.xlsx")
    before = src.read_bytes()
    assert main(["run", str(src), "-o", str(src), "-q"]) == 2
    assert "--in-place" in capsys.readouterr().err
    assert src.read_bytes() == before


def test_an_analysis_too_large_to_run_is_an_input_problem(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A 1 m direct span of EI 1e7 GN·m² and 0.002 t/m (units slipped) would need 1e11 load steps
    per passage: ``ttbi run`` exits 2 with the Messages naming the Bridge sheet and the inputs
    to check, not an internal error (solver.limits.WorkLimitError); the input is unchanged."""
    port = build_example(EXAMPLES[0])
    fill_inputs(
        port, {}, {"in_spans": [span_row(length=1.0, type="direct", EI=1e7, mass=0.002, tracks=2)]}
    )
    src = port.save(tmp_path / "light.xlsx")
    before = src.read_bytes()
    assert main(["run", str(src), "-q", "-o", str(tmp_path / "out.xlsx")]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and "internal error" not in err
    assert "Bridge" in err and "too large to run" in err and "load steps" in err and "EI" in err
    assert src.read_bytes() == before
