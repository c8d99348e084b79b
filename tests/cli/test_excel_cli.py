"""The workbook commands of ``ttbi``: template, run, report (CSV, Markdown, PDF errors),
excel build-addin / install — outputs and exit codes (0 done, 1 a check fails with
--strict, 2 input or usage problems); unreadable files and outputs that cannot be written
(the wider corpus of ``ttbi run``: tests/excel/test_workbook_corpus.py)."""

from __future__ import annotations

import csv
import errno
import os
import stat
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pandas as pd
import pytest
from helpers.workbook_faults import encrypted_bytes, read_only_folder
from openpyxl import load_workbook

from ttbi_excel.cli.main import main
from ttbi_excel.excel import ports, report
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.examples import EXAMPLES, build_example, fill_inputs

FAST = {"in_speed_step": 20.0}
FAST_TRAINS = {"in_trains": [["HSLM-A1"], ["HSLM-A4"]]}


@pytest.fixture(scope="module")
def small(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The 20 m slab example with two trains and a coarse speed grid (fast)."""
    port = build_example(EXAMPLES[0])
    fill_inputs(port, FAST, FAST_TRAINS)
    return port.save(tmp_path_factory.mktemp("cli") / "small.xlsx")


@pytest.fixture(scope="module")
def results(small: Path) -> Path:
    """``ttbi run small.xlsx --strict``: every check passes, exit 0, the default name."""
    assert main(["run", str(small), "-q", "--strict"]) == 0
    out = small.with_name("small_results.xlsx")
    assert out.is_file()
    return out


def test_template(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "t.xlsx"
    assert main(["template", str(out)]) == 0
    assert sc.TEMPLATE_VERSION in capsys.readouterr().out
    wb = load_workbook(out)
    assert wb.sheetnames == list(sc.SHEETS)
    assert main(["template", str(out)]) == 2  # exists
    assert "--force" in capsys.readouterr().err
    assert main(["template", str(out), "--force"]) == 0
    assert main(["template", str(tmp_path / "t.xls")]) == 2


def test_run_prints_the_checks(
    small: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The checks on stdout, -o OUT, a results workbook whose status says PASS."""
    out = tmp_path / "again.xlsx"
    assert main(["run", str(small), "-q", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "deck acceleration" in text and "PASS" in text
    assert f"Results  : {out}" in text
    wb = load_workbook(out)
    assert wb[sc.SHEET_MESSAGES][sc.STATUS.local].value.startswith("OK — PASS")


def test_run_says_when_its_first_run_compiles(
    small: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """``ttbi run`` says on stderr that it compiles the solver's loops first when numba's
    cache has no kernel (as the kernel answers, patched), once, as its passages start: not
    for a file that is no workbook, nothing of it with ``-q``, and nothing when the answer is
    unknown (``None``)."""
    from solver.moving_force import _kernel

    notice = "compiling the solver's loops"
    monkeypatch.setattr(_kernel, "compiled_code_cached", lambda: False)
    bad = tmp_path / "not_a_workbook.xlsx"
    bad.write_text("not a workbook", encoding="utf-8")
    assert main(["run", str(bad), "-o", str(tmp_path / "x.xlsx")]) == 2
    assert notice not in capsys.readouterr().err
    assert main(["run", str(small), "-o", str(tmp_path / "a.xlsx")]) == 0
    assert capsys.readouterr().err.count(notice) == 1
    assert main(["run", str(small), "-q", "-o", str(tmp_path / "b.xlsx")]) == 0
    assert notice not in capsys.readouterr().err
    monkeypatch.setattr(_kernel, "compiled_code_cached", lambda: None)
    assert main(["run", str(small), "-o", str(tmp_path / "c.xlsx")]) == 0
    assert notice not in capsys.readouterr().err


def test_run_strict_fails_a_failing_bridge(tmp_path: Path) -> None:
    """--strict: exit 1 when a check fails (a light direct section); 0 is in ``results``."""
    port = build_example(EXAMPLES[0])
    row = [None] * len(sc.SPANS.columns)
    row[sc.SPANS.index("length")] = 20.0
    row[sc.SPANS.index("type")] = "direct"
    row[sc.SPANS.index("EI")] = 8.0  # GN·m²
    row[sc.SPANS.index("mass")] = 5.0  # t/m
    fill_inputs(port, FAST, {**FAST_TRAINS, "in_spans": [row]})
    light = port.save(tmp_path / "light.xlsx")
    assert main(["run", str(light), "-q", "--strict", "-o", str(tmp_path / "b.xlsx")]) == 1
    wb = load_workbook(tmp_path / "b.xlsx")
    assert "FAIL" in wb[sc.SHEET_MESSAGES][sc.STATUS.local].value


def test_run_missing_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["run", str(tmp_path / "nope.xlsx")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_report_csv_and_markdown(
    results: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """CSV files and one Markdown file of the report tables, read back from the workbook."""
    csv_dir, md = tmp_path / "csv", tmp_path / "r.md"
    assert main(["report", str(results), "--csv", str(csv_dir), "--md", str(md)]) == 0
    names = {p.stem for p in csv_dir.glob("*.csv")}
    assert names == {
        "summary",
        "checks",
        "dynamic_factors",
        "frequency_limits",
        "modes",
        "deck_envelope",
        "envelope",
    }
    checks = pd.read_csv(csv_dir / "checks.csv")
    assert list(checks.columns) == list(sc.CHECKS.headers)
    assert set(checks["Result"]) <= {"PASS", "FAIL"} and len(checks) >= 4
    env = pd.read_csv(csv_dir / "envelope.csv")
    assert set(env["train"]) == {"HSLM-A1", "HSLM-A4"}
    text = md.read_text(encoding="utf-8")
    assert text.startswith("# Slab bridge 20 m, double track")
    assert "## Design checks" in text and "| deck acceleration |" in text


def test_report_without_results(
    small: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """An input workbook that never ran: exit 2, 'run it first'."""
    assert main(["report", str(small), "--csv", str(tmp_path / "c")]) == 2
    assert "run it first" in capsys.readouterr().err


def test_report_pdf_without_libreoffice(
    results: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """No LibreOffice: exit 2 with what to install (the PDF itself: test_excel_libreoffice)."""
    monkeypatch.setattr(report, "find_soffice", lambda: None)
    assert main(["report", str(results), "--pdf", str(tmp_path / "r.pdf")]) == 2
    assert "libreoffice-calc-nogui" in capsys.readouterr().err
    assert main(["report", str(results), "--pdf", "--sheets", "Nope"]) == 2


def test_excel_build_addin(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["excel", "build-addin", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert (tmp_path / "ttbi_excel.excel.addin.xlam").is_file()
    assert "import ttbi_excel.excel.addin;ttbi_excel.excel.addin.main()" in out
    assert main(["excel", "build-addin", str(tmp_path / "other.xlam")]) == 2
    assert "must be named" in capsys.readouterr().err


def test_excel_install_off_windows(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["excel", "install"]) == 2
    err = capsys.readouterr().err
    assert "Windows" in err and "build-addin" in err


# ----------------------------------------------------------------------------- bad files, outputs
@pytest.mark.parametrize(
    ("content", "says"),
    [
        (b"", "(an empty file, 0 bytes)"),
        (b"PK\x03\x04 cut", "incomplete zip archive"),
        (b"speed;span\n320;20\n", "a text file"),
        (encrypted_bytes(), "password to open"),
    ],
    ids=["empty", "cut short", "text", "encrypted"],
)
@pytest.mark.parametrize("command", ["report", "run", "study"])
def test_unreadable_workbook_is_one_line(
    command: str, content: bytes, says: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``ttbi run``, ``report`` and ``study`` on a file that is no readable workbook: exit 2,
    one line naming the file and what is wrong (the same words for the three commands)."""
    bad = tmp_path / "bad.xlsx"
    bad.write_bytes(content)
    args = {"report": ["--csv", str(tmp_path / "c")], "run": ["-q"], "study": ["-q"]}[command]
    assert main([command, str(bad), *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"{bad}: ") and says in err and "\n" not in err
    assert bad.read_bytes() == content
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.xlsx"]


def test_report_outputs_checked_first(
    results: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Every output of ``ttbi report`` is checked before anything is written: the workbook
    itself, a folder for a file, a file for the CSV folder, another extension."""
    before = results.read_bytes()
    (tmp_path / "a.pdf").mkdir()
    (tmp_path / "f").write_text("a file")
    cases = [
        (["--md", str(results)], f"--md {results}: '.xlsx'"),
        (["--pdf", str(tmp_path / "a.pdf")], f"--pdf {tmp_path / 'a.pdf'}: (an existing folder)"),
        (["--pdf", str(tmp_path / "r.xlsx")], "a file name ending in .pdf"),
        (["--csv", str(tmp_path / "f")], f"--csv {tmp_path / 'f'}: (an existing file)"),
    ]
    for args, says in cases:
        assert main(["report", str(results), *args]) == 2, args
        err = capsys.readouterr().err
        assert says in err and "Traceback" not in err, err
    assert results.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.pdf", "f"]


def test_report_full_disk(
    results: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    """A full disk while writing the Markdown or the CSV: exit 2 naming the option and path;
    an earlier Markdown file stays whole."""
    md = tmp_path / "r.md"
    md.write_text("earlier report", encoding="utf-8")

    def full(*args: Any, **kwargs: Any) -> Any:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(Path, "write_text", full)
    assert main(["report", str(results), "--md", str(md)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (
        f"--md {md}: (could not write: No space left on device) — expected free space on the "
        "drive (it is full); nothing was written"
    )
    monkeypatch.undo()
    assert md.read_text(encoding="utf-8") == "earlier report"
    # the CSV tables are written row by row by the csv module's writer
    monkeypatch.setattr(csv, "writer", lambda *a, **k: SimpleNamespace(writerow=full))
    assert main(["report", str(results), "--csv", str(tmp_path / "c")]) == 2
    assert f"--csv {tmp_path / 'c'}: (could not write: No space left" in capsys.readouterr().err


def test_template_outputs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """``ttbi template OUT``: a folder, a read-only file (even with --force), a read-only
    folder and a full disk are refused with the path; nothing is left behind."""
    (tmp_path / "d.xlsx").mkdir()
    ro = tmp_path / "ro.xlsx"
    ro.write_bytes(b"kept")
    os.chmod(ro, stat.S_IRUSR)
    assert main(["template", str(tmp_path / "d.xlsx")]) == 2
    assert "(an existing folder)" in capsys.readouterr().err
    assert main(["template", str(ro), "--force"]) == 2
    assert f"{ro}: (a read-only file)" in capsys.readouterr().err
    assert ro.read_bytes() == b"kept"
    with read_only_folder(tmp_path / "locked") as works:
        if works:
            assert main(["template", str(tmp_path / "locked" / "t.xlsx")]) == 2
            assert "cannot write in the folder" in capsys.readouterr().err

    def full(wb: Any, path: str) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(ports, "_save", full)
    assert main(["template", str(tmp_path / "t.xlsx")]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 't.xlsx'}: (could not write: No space left on device)" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.xlsx", "locked", "ro.xlsx"]
