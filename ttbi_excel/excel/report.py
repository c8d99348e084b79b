"""Report output of a results workbook: PDF through LibreOffice, CSV and Markdown tables.

- :func:`export_pdf` renders chosen sheets (default: the Report sheet) to PDF with
  LibreOffice headless, using a private ``-env:UserInstallation`` profile so that it never
  clashes with a running office or a parallel test. The workbook itself is not changed:
  a temporary copy with the other sheets hidden is converted.
- :func:`report_tables` reads the result blocks back from a results workbook (through a
  port, so it works on any workbook ttbi has written) into DataFrames, and
  :func:`report_sections` the Report sheet's blocks; :func:`export_markdown` writes both
  as the Markdown report, :func:`ttbi_excel.io.tables.export_csv` the tables as CSV.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import parse_ref
from ttbi_excel.excel.ports import WorkbookPort, load_file, save_atomic
from ttbi_excel.excel.reader import ttbi_sheets_problem
from ttbi_excel.excel.rows import fit_wrapped_rows

SOFFICE_NAMES = ("soffice", "libreoffice")


class LibreOfficeError(RuntimeError):
    """LibreOffice is missing or a conversion failed."""


def find_soffice() -> str | None:
    """Path of the LibreOffice executable (``$TTBI_SOFFICE``, else ``soffice`` or
    ``libreoffice`` on PATH), or None when it is not installed."""
    env = os.environ.get("TTBI_SOFFICE")
    if env:
        return shutil.which(env)
    for name in SOFFICE_NAMES:
        path = shutil.which(name)
        if path:
            return path
    return None


def convert(
    files: Sequence[Path],
    target: str,
    outdir: Path,
    profile: Path | None = None,
    timeout: float = 180.0,
) -> list[Path]:
    """Convert files with one LibreOffice headless call.

    Parameters
    ----------
    files : sequence of Path
        Input documents (batched: one process for all).
    target : str
        ``--convert-to`` argument, e.g. ``"pdf"`` or ``"xlsx:Calc MS Excel 2007 XML"``.
    outdir : Path
    profile : Path, optional
        LibreOffice user profile directory (a temporary one by default).
    timeout : float
        Seconds before the conversion is abandoned.

    Returns
    -------
    list of Path
        The converted files, in the order of ``files``.
    """
    soffice = find_soffice()
    if soffice is None:
        raise LibreOfficeError(
            "LibreOffice (soffice) not found: install it (Debian: apt-get install "
            "libreoffice-calc-nogui) or open the workbook in Excel and print the Report sheet"
        )
    outdir.mkdir(parents=True, exist_ok=True)
    ext = target.split(":")[0]
    with tempfile.TemporaryDirectory(prefix="ttbi-lo-") as tmp:
        prof = profile if profile is not None else Path(tmp) / "profile"
        cmd = [
            soffice,
            f"-env:UserInstallation={prof.resolve().as_uri()}",
            "--headless",
            "--norestore",
            "--nologo",
            "--convert-to",
            target,
            "--outdir",
            str(outdir),
            *(str(f) for f in files),
        ]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired as exc:
            raise LibreOfficeError(f"LibreOffice timed out after {timeout:g} s") from exc
    out = [outdir / f"{Path(f).stem}.{ext}" for f in files]
    missing = [p for p in out if not p.exists()]
    if proc.returncode != 0 or missing:
        raise LibreOfficeError(
            f"LibreOffice conversion failed (exit {proc.returncode}): "
            f"{(proc.stderr or proc.stdout).strip()[-500:]}"
        )
    return out


def export_pdf(
    workbook: str | Path,
    pdf: str | Path | None = None,
    sheets: Sequence[str] = (sc.SHEET_REPORT,),
    profile: Path | None = None,
) -> Path:
    """Render sheets of a workbook to PDF with LibreOffice (the workbook is not changed).

    Parameters
    ----------
    workbook : path
        A results workbook.
    pdf : path, optional
        Output file; default: the workbook's name with ``.pdf``.
    sheets : sequence of str
        Sheets to print, in tab order (default: the Report sheet).
    profile : Path, optional
        LibreOffice profile directory.

    Returns
    -------
    Path
        The PDF.

    Raises
    ------
    InputError
        The workbook is not a readable file (:func:`~ttbi_excel.excel.ports.load_file`).
    ValueError
        A sheet that the workbook does not have.
    LibreOfficeError
        LibreOffice is missing or the conversion failed.
    OSError
        The PDF could not be written.
    """
    src = Path(workbook)
    dst = Path(pdf) if pdf is not None else src.with_suffix(".pdf")
    wb = load_file(src)
    unknown = [s for s in sheets if s not in wb.sheetnames]
    if unknown:
        raise ValueError(f"sheets {unknown!r}: expected sheets of the workbook {wb.sheetnames}")
    for ws in wb.worksheets:
        if ws.title in sheets:
            ws.sheet_state = "visible"
        else:
            # LibreOffice prints a hidden sheet that has a print area: drop it too
            ws.sheet_state = "hidden"
            ws.print_area = None
    wb.active = wb.sheetnames.index(sheets[0])
    for name in sheets:
        fit_wrapped_rows(wb[name])
    with tempfile.TemporaryDirectory(prefix="ttbi-pdf-") as tmp:
        copy = Path(tmp) / src.name
        save_atomic(wb, copy)
        (out,) = convert([copy], "pdf", Path(tmp) / "out", profile)
        out = out.with_name(f"{copy.stem}.pdf")
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(out), dst)
    return dst


# ----------------------------------------------------------------------------- tables
REPORT_TABLES: dict[str, sc.ResultBlock] = {
    "checks": sc.CHECKS,
    "dynamic_factors": sc.DYNAMIC_FACTORS,
    "frequency_limits": sc.FREQUENCY_LIMITS,
    "modes": sc.MODES,
    "deck_envelope": sc.DECK_ENVELOPE,
}
"""Report tables read from single blocks: file stem → block."""


def _block_frame(port: WorkbookPort, block: sc.ResultBlock) -> pd.DataFrame:
    text = port.defined_names().get(block.name)
    ref = None if text is None else parse_ref(text)
    if ref is None or ref.sheet not in port.sheet_names():
        found = "missing" if text is None else f"= {text}"
        raise ValueError(
            f"the result block {block.name} of a ttbi workbook (its defined name is {found}; "
            "run the workbook again from a fresh template)"
        )
    rows = port.read(ref.sheet, ref.local)
    rows = [r for r in rows if any(v is not None and v != "" for v in r)]
    return pd.DataFrame(rows, columns=list(block.headers))


def report_tables(port: WorkbookPort) -> dict[str, pd.DataFrame]:
    """The report tables of a results workbook (as written by the last run).

    Returns
    -------
    dict
        ``summary`` (item, value), ``checks``, ``dynamic_factors``, ``frequency_limits``,
        ``modes``, ``deck_envelope`` and ``envelope`` (long format: train, speed [km/h],
        deck acceleration [m/s²], deck displacement [mm]); ``interaction`` (the indices
        against speed of the Interaction sheet, units in the headers) when the interaction
        analysis ran.

    Raises
    ------
    ValueError
        When the workbook holds no results (never run, or the last run had input problems
        and wrote nothing), is no ttbi workbook, or lacks a result block.
    """
    foreign = ttbi_sheets_problem(port)
    if foreign is not None:
        raise ValueError(
            f"a results workbook written by ttbi run, not another workbook {foreign.value}"
        )
    tables: dict[str, pd.DataFrame] = {}
    info = _block_frame(port, sc.SUMMARY_INFO)
    tables["summary"] = info.rename(columns={"Item": "item", "Value": "value"})
    for stem, block in REPORT_TABLES.items():
        tables[stem] = _block_frame(port, block)
    if tables["checks"].empty:
        raise ValueError("a workbook with results: it has none (run it first: ttbi run)")
    names = parse_ref(port.defined_names().get(sc.ENV_TRAINS.name, ""))
    env = parse_ref(port.defined_names().get(sc.ENVELOPE.name, ""))
    if names is None or env is None:
        raise ValueError("the envelope blocks of a ttbi workbook (their defined names are broken)")
    train_row = port.read(names.sheet, names.local)[0]
    data = port.read(env.sheet, env.local)
    recs = []
    for i in range(0, len(train_row), 3):
        train = train_row[i]
        if train is None or train == "":
            continue
        for r in data:
            if r[i] is None:
                continue
            recs.append(
                {
                    "train": train,
                    "speed_kmh": r[i],
                    "max_deck_acceleration_ms2": r[i + 1],
                    "max_deck_displacement_mm": r[i + 2],
                }
            )
    tables["envelope"] = pd.DataFrame(recs)
    inter = _block_frame(port, sc.INTERACTION)
    if not inter.empty:  # the interaction analysis ran
        tables["interaction"] = inter
    return tables


def _md_cell(v: object) -> str:
    if v is None or (isinstance(v, float) and v != v):
        return ""
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v).replace("|", "\\|").replace("\n", " ")


def markdown_table(df: pd.DataFrame) -> str:
    """A GitHub-flavoured Markdown table of a DataFrame."""
    head = "| " + " | ".join(str(c) for c in df.columns) + " |"
    sep = "|" + "|".join(" --- " for _ in df.columns) + "|"
    body = [
        "| " + " | ".join(_md_cell(v) for v in row) + " |" for row in df.itertuples(index=False)
    ]
    return "\n".join([head, sep, *body])


MARKDOWN_SECTIONS = (
    ("summary", "Summary"),
    ("checks", "Design checks"),
    ("dynamic_factors", "Dynamic increment φ'dyn"),
    ("frequency_limits", "First frequency against EN 1991-2 Figure 6.10"),
    ("modes", "Modes"),
    ("interaction", "Interaction: running safety and comfort against speed"),
)
"""The sections of a Markdown report of a workbook without the Report sheet's sections
(a template older than 2.5.0): key → heading."""

REPORT_SECTIONS: dict[str, sc.ResultBlock] = {
    "title": sc.REPORT_TITLE,
    "title_block": sc.REPORT_TITLE_BLOCK,
    "facts": sc.REPORT_INFO,
    "spans": sc.REPORT_SPANS,
    "modes": sc.REPORT_MODES,
    "decisions": sc.REPORT_DECISIONS,
    "resonance": sc.REPORT_RESONANCE,
    "checks": sc.REPORT_CHECKS,
    "check_notes": sc.REPORT_CHECK_NOTES,
    "design": sc.REPORT_DESIGN,
    "interaction_summary": sc.REPORT_INTERACTION,
    "notes": sc.REPORT_NOTES,
}
"""The Report sheet's blocks the Markdown report holds: key → block."""

REPORT_MARKDOWN = (
    ("title_block", "Title block", None),
    ("facts", "Key facts", None),
    ("spans", "Input per span", None),
    ("modes", "Modes", "modes"),
    ("decisions", "Speed range, Figure 6.9 and Figure 6.10", None),
    ("resonance", "Resonance speeds v = f·D/i (EN 1991-2 6.4.6.2)", None),
    ("checks", "Design checks", None),
    ("design", "Design load effects (EN 1991-2 6.4.6.5(3))", None),
    ("dynamic_factors", "Dynamic increment φ'dyn", "dynamic_factors"),
    ("frequency_limits", "First frequency against EN 1991-2 Figure 6.10", "frequency_limits"),
    (
        "interaction_summary",
        "Interaction study: worst over its speeds, with the plain-track and smooth-rail references",
        None,
    ),
    ("interaction", "Interaction: running safety and comfort against speed", "interaction"),
    ("notes", "Notes and warnings", None),
)
"""The Markdown report in the Report sheet's order: key, heading and the key of the
:func:`report_tables` table used instead of the Report's block (None: the Report's)."""


def report_sections(port: WorkbookPort) -> dict[str, pd.DataFrame]:
    """The Report sheet's blocks of a results workbook (:data:`REPORT_SECTIONS`), those a
    workbook of an older template lacks left out; ``checks`` holds the clause, the note
    and the data status of each check too. Empty blocks are left out."""
    names = port.defined_names()
    out: dict[str, pd.DataFrame] = {}
    for key, block in REPORT_SECTIONS.items():
        if block.name in names:
            df = _block_frame(port, block)
            if not df.empty:
                out[key] = df
    notes = out.pop("check_notes", None)
    if "checks" in out and notes is not None:
        out["checks"] = pd.concat([out["checks"], notes.reindex(range(len(out["checks"])))], axis=1)
    return out


def _report_markdown(
    tables: dict[str, pd.DataFrame], sections: dict[str, pd.DataFrame]
) -> list[str]:
    """The Markdown of the Report sheet's sections (and the tables it refers to)."""
    parts: list[str] = []
    title = sections.get("title")
    if title is not None:
        parts += [f"_{v}_  " for v in title.iloc[1:, 0] if isinstance(v, str) and v.strip()]
        parts.append("")
    for key, heading, table in REPORT_MARKDOWN:
        df = tables.get(table) if table is not None else sections.get(key)
        if df is None or df.empty:
            continue
        if key in ("title_block", "facts", "decisions", "notes", "interaction_summary"):
            df = df.fillna("")
        parts += [f"## {heading}", "", markdown_table(df), ""]
    return parts


def export_markdown(
    tables: dict[str, pd.DataFrame],
    path: str | Path,
    title: str = "ttbi design check",
    sections: dict[str, pd.DataFrame] | None = None,
) -> Path:
    """Write the report as one Markdown file: the Report sheet's sections in its order
    (:func:`report_sections`: title block, key facts, input per span, modes, speed range
    and Figure 6.9/6.10, resonance speeds, checks with clause, note and data status, design
    load effects, φ'dyn, Figure 6.10, interaction, notes), or the report tables alone
    (without the long envelopes) for a workbook without those sections."""
    parts = [f"# {title}", ""]
    if sections:
        parts += _report_markdown(tables, sections)
    else:
        for key, heading in MARKDOWN_SECTIONS:
            if key in tables:
                df = tables[key]
                if key == "checks":
                    df = df.drop(columns=["Note"])
                parts += [f"## {heading}", "", markdown_table(df), ""]
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(f".{p.name}.tmp")
    try:  # through a temporary file: a failed write leaves an earlier report whole
        tmp.write_text("\n".join(parts), encoding="utf-8")
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        raise
    return p
