"""Stored outputs of every shipped example: a change of layout must not change a number.

Reference: the outputs stored in ``tests/data/snapshots/`` — ``ttbi check --json`` of each
example case file and the numbers of the result sheets of ``ttbi run`` on each example
workbook, as the last deliberate change of results left them. A restructuring of the code
must reproduce them to round-off. A change that means to move a result (new physics, a
corrected constant) regenerates them and says so in its commit:

    UPDATE_SNAPSHOTS=1 python -m pytest tests/test_snapshots.py -n0

Volatile fields (run times, paths of written tables, the version string, time stamps) are
left out of the comparison.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from openpyxl import load_workbook

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
STORE = Path(__file__).resolve().parent / "data" / "snapshots"
UPDATE = os.environ.get("UPDATE_SNAPSHOTS") == "1"

CASES = sorted(p.name for p in EXAMPLES.glob("*.toml") if not p.name.endswith("study.toml"))
WORKBOOKS = sorted(p.name for p in EXAMPLES.glob("*.xlsx"))
RESULT_SHEETS = ("Summary", "Envelopes", "Spans", "Modes", "Interaction", "Report")
VOLATILE = {"run_time_s", "tables", "ttbi_version"}
LONG = {"interaction_slab_bridge_20m.toml": 60, "composite_bridge_50m.xlsx": 17}
"""Rough single-core run times [s] of the longest examples: started first (tests/conftest.py)."""


def _params(names: list[str]) -> list[object]:
    return [
        pytest.param(n, marks=pytest.mark.slow(cost=LONG[n])) if n in LONG else n for n in names
    ]


RTOL, ATOL = 1e-9, 1e-12


def _strip(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {k: _strip(v) for k, v in obj.items() if k not in VOLATILE}
    if isinstance(obj, list):
        return [_strip(v) for v in obj]
    return obj


def _compare(got: Any, want: Any, where: str = "") -> None:
    if isinstance(want, dict):
        assert isinstance(got, dict) and set(got) == set(want), f"{where}: keys differ"
        for k in want:
            _compare(got[k], want[k], f"{where}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), f"{where}: length differs"
        for i, (g, w) in enumerate(zip(got, want, strict=True)):
            _compare(g, w, f"{where}[{i}]")
    elif isinstance(want, float) and not isinstance(want, bool):
        assert isinstance(got, int | float), f"{where}: {got!r} is not a number"
        assert math.isclose(got, want, rel_tol=RTOL, abs_tol=ATOL), f"{where}: {got!r} != {want!r}"
    else:
        assert got == want, f"{where}: {got!r} != {want!r}"


def _check_or_store(name: str, got: Any) -> None:
    path = STORE / name
    if UPDATE or not path.exists():
        if not UPDATE:
            pytest.fail(f"no stored output {path}: run with UPDATE_SNAPSHOTS=1 to create it")
        STORE.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(got, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        return
    _compare(got, json.loads(path.read_text(encoding="utf-8")), name)


def _ttbi(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    run = subprocess.run(
        [sys.executable, "-m", "ttbi_excel.cli.main", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
    )
    assert run.returncode == 0, run.stderr[-2000:]
    return run


@pytest.mark.parametrize("case", _params(CASES))
def test_check_json_of_every_example_case_is_unchanged(case: str, tmp_path: Path) -> None:
    """``ttbi check CASE --json`` against the stored output of the same case."""
    run = _ttbi("check", str(EXAMPLES / case), "--json", "-q", "-o", str(tmp_path), cwd=tmp_path)
    _check_or_store(case.replace(".toml", ".check.json"), _strip(json.loads(run.stdout)))


@pytest.mark.parametrize("book", _params(WORKBOOKS))
def test_result_sheets_of_every_example_workbook_are_unchanged(book: str, tmp_path: Path) -> None:
    """The numbers of the result sheets that ``ttbi run`` writes for an example workbook."""
    out = tmp_path / "results.xlsx"
    _ttbi("run", str(EXAMPLES / book), "-o", str(out), "-q", cwd=tmp_path)
    wb = load_workbook(out)
    cells: dict[str, list[list[Any]]] = {}
    for sheet in RESULT_SHEETS:
        ws = wb[sheet]
        cells[sheet] = [
            [c.coordinate, float(c.value)]
            for row in ws.iter_rows()
            for c in row
            if isinstance(c.value, int | float) and not isinstance(c.value, bool)
        ]
    _check_or_store(book.replace(".xlsx", ".results.json"), cells)
