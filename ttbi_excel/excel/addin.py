"""The live Excel path: the ribbon button's entry point, the xlwings port, the add-in build.

How the button reaches Python
-----------------------------
``ttbi excel build-addin`` (:func:`build_addin`) copies the ribbon add-in that ships inside
the *installed* xlwings (``quickstart_addin_ribbon.xlam``; its VBA always matches the
installed xlwings and its DLL) to a file named **``ttbi_excel.excel.addin.xlam``** and replaces
only its ribbon (``customUI/customUI.xml``): a tab *ttbi* with one button *Run check*. The
button calls the add-in's own VBA, unchanged::

    Sub RunMain(control As IRibbonControl)          ' module RibbonMyAddin of the xlam
        mymodule = Left(ThisWorkbook.Name, _
                        (InStrRev(ThisWorkbook.Name, ".", -1, vbTextCompare) - 1))
        RunPython "import " & mymodule & ";" & mymodule & ".main()"
    End Sub

(quoted from the add-in's VBA with one line wrapped here)
so with the add-in file named ``ttbi_excel.excel.addin.xlam`` it runs
``import ttbi_excel.excel.addin;ttbi_excel.excel.addin.main()`` — :func:`main` below, which takes
the active workbook (``xw.Book.caller()``; xlwings' custom add-in sets the caller to
``ActiveWorkbook``) and runs :func:`ttbi_excel.excel.app.run_workbook` on it through
:class:`XlwingsPort`: the same function the headless ``ttbi run`` calls on an
:class:`~ttbi_excel.excel.ports.OpenpyxlPort`. Keep the file name: renamed, the button imports
another module.

Progress goes to Excel's status bar; input problems to the Messages sheet (each with its
``Sheet!Cell``) and a message box; an internal error to the Messages status, a message box
and a log file (:data:`LOG_FILE`), never a raw traceback.

xlwings is imported lazily: this module imports and tests on Linux without Excel (the
tests drive :class:`XlwingsPort` over a small fake of the xlwings objects it uses).
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
import zipfile
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from datetime import datetime
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.etree import ElementTree
from xml.sax.saxutils import escape

from openpyxl.utils.cell import range_boundaries

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel import writer as wr
from ttbi_excel.excel._refs import cell_range
from ttbi_excel.excel.app import RunOutcome, run_workbook
from ttbi_excel.excel.ports import Formulas, Rows
from ttbi_excel.excel.schema import CellValue
from ttbi_excel.io.errors import InputError

if TYPE_CHECKING:
    from solver.studies.parametric import StudyProgress
    from ttbi_excel.excel.study_sheet import StudyRun

log = logging.getLogger(__name__)

ADDIN_FILE = "ttbi_excel.excel.addin.xlam"
"""File name of the built add-in. xlwings' ``RunMain`` imports the module named like the
add-in file without its extension, so this name makes the button call :func:`main`."""

XLWINGS_SOURCE = "quickstart_addin_ribbon.xlam"
"""The ribbon add-in inside the installed xlwings that the ttbi add-in is built from."""

RIBBON_PART = "customUI/customUI.xml"
CONF_SHEET_PART = "xl/worksheets/sheet1.xml"
WORKBOOK_PART = "xl/workbook.xml"
STRINGS_PART = "xl/sharedStrings.xml"
CONF_SHEET_OFF = "_myaddin.conf"
CONF_SHEET_ON = "myaddin.conf"
"""The add-in's own xlwings configuration sheet: disabled (leading underscore) as xlwings
ships it; enabled when :func:`build_addin` is given an interpreter."""

UDF_MODULES = "ttbi_excel.excel.udfs"

LOG_FILE = Path(tempfile.gettempdir()) / "ttbi-addin.log"
"""Where the add-in appends the traceback of an internal error."""

MAX_ALERT_PROBLEMS = 12
"""Input problems listed in the message box (all of them are on the Messages sheet)."""


class AddinError(RuntimeError):
    """The add-in cannot be built or installed, or :func:`main` runs outside Excel."""


def _version(pkg: str) -> str:
    try:
        return version(pkg)
    except PackageNotFoundError:
        return "unknown"


# ============================================================================ the port
def _plain(v: Any) -> CellValue:
    """A value xlwings read as a port value (anything unusual becomes text)."""
    if v is None or isinstance(v, str | int | float | bool | datetime):
        return v
    return str(v)


class XlwingsPort:
    """A :class:`~ttbi_excel.excel.ports.WorkbookPort` over a live Excel workbook (xlwings).

    Uses only: ``book.name``, ``book.sheets`` (iteration, ``[name]``, ``.name``),
    ``book.names`` (``.name``, ``.refers_to``), ``sheet.range(ref).options(ndim=2).value``
    (read), ``sheet.range(anchor).value = rows`` (write), ``range.number_format = text`` (the
    written blocks' number formats), ``range.clear_contents()``,
    ``sheet.api.PageSetup`` (the printed header, Windows), ``sheet.activate()`` and
    ``book.app`` (``status_bar``, ``screen_updating``, ``alert``).

    Parameters
    ----------
    book : xlwings.Book
        The workbook (``xw.Book.caller()`` from the ribbon button).
    """

    def __init__(self, book: Any) -> None:
        self.book = book
        self._last_progress = -1

    # -- WorkbookPort --------------------------------------------------------------------
    @property
    def label(self) -> str:
        """The workbook's name."""
        return str(self.book.name)

    def sheet_names(self) -> list[str]:
        """Names of all sheets, in tab order."""
        return [str(s.name) for s in self.book.sheets]

    def defined_names(self) -> dict[str, str]:
        """Workbook-scope defined names → reference text (sheet-scope names are skipped)."""
        out: dict[str, str] = {}
        for n in self.book.names:
            name = str(n.name)
            if "!" in name:  # sheet scope, e.g. Summary!Print_Area
                continue
            try:
                ref = n.refers_to
            except Exception:  # a name Excel cannot resolve
                ref = None
            out[name] = "" if ref is None else str(ref).lstrip("=")
        return out

    def read(self, sheet: str, ref: str) -> Rows:
        """Values of a range as rows (numbers come back as floats, as Excel stores them; a
        cell error as its text, ``"#DIV/0!"``, where xlwings would give None)."""
        value = self.book.sheets[sheet].range(ref).options(ndim=2, err_to_str=True).value
        return [[_plain(v) for v in row] for row in value]

    def formulas(self, sheet: str, ref: str) -> Formulas:
        """None for every cell: Excel calculates a formula as it is entered, so a live
        workbook never lacks a formula's value (its errors come through :meth:`read`)."""
        c0, r0, c1, r1 = range_boundaries(ref)
        n_rows = 1 if r0 is None or r1 is None else r1 - r0 + 1
        n_cols = 1 if c0 is None or c1 is None else c1 - c0 + 1
        return [[None] * n_cols for _ in range(n_rows)]

    def write(
        self,
        sheet: str,
        anchor: str,
        rows: Sequence[Sequence[CellValue]],
        formats: Sequence[str] = (),
    ) -> None:
        """Write rows from ``anchor`` in one call; text is written as text (``'`` prefix).
        The number formats (``formats``, one per column) are set on the written range, one
        call per run of neighbouring columns with the same format."""
        if not rows:
            return
        width = max(len(r) for r in rows)
        data = [[_text(v) for v in r] + [None] * (width - len(r)) for r in rows]
        ws = self.book.sheets[sheet]
        ws.range(anchor).value = data
        c0, r0, _, _ = range_boundaries(anchor)
        assert c0 is not None and r0 is not None
        r1 = r0 + len(rows) - 1
        for j0, j1, fmt in _format_runs(formats[:width]):
            ws.range(cell_range(r0, c0 + j0, r1, c0 + j1)).number_format = fmt

    def clear(self, sheet: str, ref: str) -> None:
        """Empty the values of a range (formats stay)."""
        self.book.sheets[sheet].range(ref).clear_contents()

    def set_page_header(self, sheet: str, left: str, center: str, right: str) -> None:
        """Set the printed page header (Windows Excel; elsewhere logged and skipped)."""
        try:
            ps = self.book.sheets[sheet].api.PageSetup
            ps.LeftHeader = left
            ps.CenterHeader = center
            ps.RightHeader = right
        except Exception as exc:  # macOS (AppleScript api) or a locked sheet: cosmetic only
            log.warning("page header of %s not set: %s", sheet, exc)

    # -- Excel's user interface ----------------------------------------------------------
    def status(self, text: str | None) -> None:
        """Show ``text`` in Excel's status bar; None hands the status bar back to Excel."""
        with contextlib.suppress(Exception):
            self.book.app.status_bar = False if text is None else text

    def progress(self, done: int, total: int) -> None:
        """Progress callback of :func:`run_workbook`: percent in the status bar."""
        pct = int(100 * done / total) if total else 100
        if pct != self._last_progress:
            self._last_progress = pct
            self.status(f"ttbi: HSLM passages {done} of {total} ({pct} %)")

    def alert(self, text: str, title: str, critical: bool = False) -> None:
        """A message box (xlwings ``App.alert``)."""
        try:
            self.book.app.alert(text, title=title, mode="critical" if critical else "info")
        except Exception as exc:
            log.warning("message box not shown: %s", exc)

    def ask_yes_no(self, text: str, title: str) -> bool:
        """A Yes/No message box (xlwings ``App.alert``); True only for Yes (False when the box
        cannot be shown)."""
        try:
            answer = self.book.app.alert(text, title=title, buttons="yes_no", mode="critical")
        except Exception as exc:
            log.warning("message box not shown: %s", exc)
            return False
        return str(answer).lower() == "yes"

    def confirm_scheduler(self, address: str) -> bool:
        """The Run-study button's question before it connects to the Study sheet's Dask
        scheduler (docs/reliability.md, trust model)."""
        return self.ask_yes_no(
            f"The Study sheet names the Dask scheduler {address}.\n\nDask exchanges pickled "
            "data, which can run code on this computer: connect only to a scheduler you or "
            "your IT run and trust.\n\nConnect to it and run the study?",
            "ttbi — connect to a Dask scheduler?",
        )

    def study_progress(self, p: StudyProgress) -> None:
        """Progress callback of a study: the study's own text (cases, elapsed, estimate)."""
        self.status(f"ttbi study — {p.text()}")

    def active_sheet(self) -> str | None:
        """Name of the active sheet (None when Excel does not say)."""
        try:
            return str(self.book.sheets.active.name)
        except Exception:
            return None

    def path(self) -> Path | None:
        """The workbook's file (None for a workbook never saved)."""
        try:
            p = Path(str(self.book.fullname))
        except Exception:
            return None
        return p if p.is_absolute() and p.parent.is_dir() else None

    def activate(self, sheet: str) -> None:
        """Bring a sheet to the front (ignored when it is missing)."""
        with contextlib.suppress(Exception):
            self.book.sheets[sheet].activate()

    @contextlib.contextmanager
    def quiet_screen(self) -> Iterator[None]:
        """Screen updating off while ttbi writes, restored afterwards."""
        app = self.book.app
        try:
            before = app.screen_updating
            app.screen_updating = False
        except Exception:
            yield
            return
        try:
            yield
        finally:
            with contextlib.suppress(Exception):
                app.screen_updating = before


def _format_runs(formats: Sequence[str]) -> list[tuple[int, int, str]]:
    """Runs of neighbouring columns with one number format: ``(first, last, format)``,
    ``"General"`` left out."""
    runs: list[tuple[int, int, str]] = []
    for j, fmt in enumerate(formats):
        if fmt == "General":
            continue
        if runs and runs[-1][1] == j - 1 and runs[-1][2] == fmt:
            runs[-1] = (runs[-1][0], j, fmt)
        else:
            runs.append((j, j, fmt))
    return runs


def _text(v: CellValue) -> CellValue:
    """Text for Excel: a leading apostrophe keeps Excel from reading it as a number or date
    (Excel stores the text without it)."""
    return "'" + v if isinstance(v, str) and v else v


# ============================================================================ entry points
def main() -> None:
    """Entry point of the ribbon button: run ttbi on the active workbook.

    The add-in runs ``import ttbi_excel.excel.addin;ttbi_excel.excel.addin.main()`` through xlwings'
    ``RunPython``. Outside Excel (no caller) this raises :class:`AddinError`.
    """
    import xlwings as xw

    try:
        book = xw.Book.caller()
    except Exception as exc:
        raise AddinError(
            "ttbi_excel.excel.addin.main() runs from the ttbi ribbon button in Excel (it needs the "
            "calling workbook); without Excel use `ttbi run WORKBOOK.xlsx`, from Python "
            "run_active_workbook(xw.Book(path))"
        ) from exc
    if XlwingsPort(book).active_sheet() in STUDY_SHEETS:
        run_study_active_workbook(book)
    else:
        run_active_workbook(book)


STUDY_SHEETS = (
    sc.SHEET_STUDY,
    sc.SHEET_STUDY_SUMMARY,
    sc.SHEET_STUDY_CASES,
    sc.SHEET_STUDY_FAILURES,
)
"""With one of these sheets active the ribbon runs the study (both buttons call xlwings'
``RunMain``, the only macro of the add-in; ttbi chooses by the active sheet)."""


def main_study() -> None:
    """Run the Study sheet of the calling workbook (for a RunPython macro of one's own:
    ``RunPython "import ttbi_excel.excel.addin;ttbi_excel.excel.addin.main_study()"``)."""
    import xlwings as xw

    try:
        book = xw.Book.caller()
    except Exception as exc:
        raise AddinError(
            "ttbi_excel.excel.addin.main_study() runs from Excel (it needs the calling workbook); "
            "without Excel use `ttbi study WORKBOOK.xlsx`"
        ) from exc
    run_study_active_workbook(book)


def _problem_box(port: XlwingsPort, problems: Sequence[Any], what: str) -> None:
    """List input problems in the Messages area and a message box."""
    from ttbi_excel.excel.convert import Message

    names = port.defined_names()
    if sc.MESSAGES.name in names and sc.STATUS_NAME in names:
        rows = [Message("ERROR", p.where, p.value, p.expected) for p in problems]
        wr.write_blocks(
            port,
            {sc.MESSAGES.name: [[m.level, m.where, m.value, m.text, ""] for m in rows]},
            {sc.STATUS_NAME: f"FAILED — {len(rows)} input problem(s) of the {what}"},
        )
    n = len(problems)
    _problem_alert(
        port,
        problems,
        f"{n} input problem{'s' if n != 1 else ''} of the {what}; nothing was run and no "
        "results were written.",
    )


def _problem_alert(port: XlwingsPort, problems: Sequence[Any], head: str) -> None:
    """A message box headed ``head`` listing the first problems; shows the Messages sheet."""
    lines = [
        f"• {p.where}: {p.value} — expected {p.expected}" for p in problems[:MAX_ALERT_PROBLEMS]
    ]
    if len(problems) > MAX_ALERT_PROBLEMS:
        lines.append(f"… and {len(problems) - MAX_ALERT_PROBLEMS} more")
    where = (
        "Every problem is listed on the Messages sheet"
        if sc.SHEET_MESSAGES in port.sheet_names()
        else "The Messages sheet is missing, so the problems are listed only here"
    )
    port.activate(sc.SHEET_MESSAGES)
    port.alert(f"{head} {where}:\n\n" + "\n".join(lines), "ttbi — input problems", critical=True)


def run_study_active_workbook(book: Any, results: Path | None = None) -> StudyRun | None:
    """Run the Study sheet of a live workbook; write the study result sheets; never raise.

    Progress (cases done, elapsed time, estimate left) shows in Excel's status bar. Only the
    result sheets Study summary, Study cases and Study failures are written (and Messages
    with the problems when the inputs are wrong); no input cell is touched. The results
    table (which lets a study resume) is ``<workbook>.results.sqlite`` beside a saved
    workbook, else in the temporary folder.

    Returns
    -------
    StudyRun or None
        None after input problems or an internal error (both reported in Excel).
    """
    from ttbi_excel.excel.study_export import write_study_results
    from ttbi_excel.excel.study_sheet import run_study_workbook

    port = XlwingsPort(book)
    port.status("ttbi study: reading the Study sheet …")
    path = port.path()
    table = results
    if table is None and path is None:
        table = Path(tempfile.gettempdir()) / f"{Path(port.label).stem}.results.sqlite"
    try:
        try:
            run = run_study_workbook(
                port,
                path,
                progress=port.study_progress,
                results=table,
                confirm_scheduler=port.confirm_scheduler,
            )
        except InputError as exc:
            _problem_box(port, exc.problems, "Study sheet")
            return None
        with port.quiet_screen():
            write_study_results(port, run.result, sc.STUDY_LAYOUT, run.study.source)
            if sc.STATUS_NAME in port.defined_names():
                wr.write_blocks(
                    port,
                    {sc.MESSAGES.name: []},
                    {sc.STATUS_NAME: f"OK — study {run.study.study.name}: see Study summary"},
                )
    except Exception as exc:
        _internal_error(port, exc)
        return None
    finally:
        port.status(None)
    port.activate(sc.SHEET_STUDY_SUMMARY)
    return run


def run_active_workbook(book: Any) -> RunOutcome | None:
    """Run ttbi on a live workbook; report every outcome in Excel, never raise.

    Parameters
    ----------
    book : xlwings.Book
        The workbook to run (read through :class:`XlwingsPort`, results written into it).

    Returns
    -------
    RunOutcome or None
        The outcome; None after an internal error (already reported in Excel).
    """
    port = XlwingsPort(book)
    port.status("ttbi: reading the inputs …")
    try:
        with port.quiet_screen():
            outcome = run_workbook(port, progress=port.progress)
    except Exception as exc:
        _internal_error(port, exc)
        return None
    finally:
        port.status(None)
    if not outcome.ok:
        problems = outcome.problems
        n = len(problems)
        sheets = port.sheet_names()
        if sc.SHEET_START not in sheets and sc.VERSION_NAME not in port.defined_names():
            port.alert(
                f"{port.label} is not a ttbi workbook (it has no ttbi template sheets). "
                "Open a workbook made from the ttbi template (`ttbi template NEW.xlsx`, or "
                "templates/ttbi_template.xlsx) and press Run check there.",
                "ttbi — not a ttbi workbook",
                critical=True,
            )
            return outcome
        _problem_alert(
            port, problems, f"{n} input problem{'s' if n != 1 else ''}; no results were written."
        )
    else:
        port.activate(sc.SHEET_SUMMARY)
    return outcome


def _internal_error(port: XlwingsPort, exc: BaseException) -> None:
    """Log the traceback to :data:`LOG_FILE`, write the status, show a message box."""
    text = f"{type(exc).__name__}: {exc}"
    logged = ""
    try:
        with LOG_FILE.open("a", encoding="utf-8") as fh:
            fh.write(f"--- {datetime.now():%Y-%m-%d %H:%M:%S} {port.label}\n")
            fh.write(traceback.format_exc())
        logged = f"\n\nDetails for a bug report: {LOG_FILE}"
    except OSError:
        pass
    status = f"FAILED — internal error: {text}"
    with contextlib.suppress(Exception):
        names = port.defined_names()
        if sc.STATUS_NAME in names:
            wr.write_blocks(port, {}, {sc.STATUS_NAME: status})
    port.activate(sc.SHEET_MESSAGES)
    port.alert(
        f"ttbi stopped with an internal error (not a problem of your inputs):\n{text}\n\n"
        "The result sheets may hold the previous run's results; the Messages status says "
        f"which run they belong to.{logged}",
        "ttbi — internal error",
        critical=True,
    )


# ============================================================================ add-in build
@dataclass(frozen=True)
class AddinBuild:
    """What :func:`build_addin` wrote.

    Attributes
    ----------
    path : Path
        The add-in file.
    source : Path
        The xlwings add-in it was copied from.
    xlwings_version : str
    command : str
        What the ribbon button runs (``RunPython`` argument).
    interpreter : str or None
        Interpreter written into the add-in's configuration sheet (None: not configured,
        xlwings' user configuration applies).
    """

    path: Path
    source: Path
    xlwings_version: str
    command: str
    interpreter: str | None


def xlwings_addin_source() -> Path:
    """Path of xlwings' own ribbon add-in in the installed xlwings."""
    import xlwings

    src = Path(xlwings.__file__).resolve().parent / XLWINGS_SOURCE
    if not src.is_file():
        raise AddinError(
            f"{XLWINGS_SOURCE} not found in the installed xlwings {_version('xlwings')} "
            f"({src.parent}): reinstall xlwings"
        )
    return src


def button_command(addin_name: str) -> str:
    """The Python command xlwings' ``RunMain`` builds from the add-in's file name."""
    module = addin_name[: addin_name.rfind(".")] if "." in addin_name else addin_name
    return f"import {module};{module}.main()"


def ribbon_xml() -> str:
    """The ribbon of the ttbi add-in (``customUI/customUI.xml``)."""
    ttbi, xlw = escape(_version("ttbi")), escape(_version("xlwings"))
    return (
        '<customUI xmlns="http://schemas.microsoft.com/office/2006/01/customui">\n'
        "  <ribbon>\n"
        "    <tabs>\n"
        '      <tab id="ttbiTab" label="ttbi">\n'
        '        <group id="ttbiCheck" label="Dynamic check">\n'
        '          <button id="ttbiRun" label="Run check" size="large" '
        'onAction="RibbonMyAddin.RunMain" imageMso="MacroPlay" '
        'screentip="Run the ttbi check on the active workbook" '
        'supertip="Reads the input sheets of the active ttbi workbook, runs the HSLM '
        "check and writes the result sheets. Input problems are listed on the Messages "
        'sheet." />\n'
        f'          <labelControl id="ttbiVersion" label="ttbi {ttbi} · xlwings {xlw}" />\n'
        "        </group>\n"
        '        <group id="ttbiStudy" label="Parametric study">\n'
        '          <button id="ttbiRunStudy" label="Run study" size="large" '
        'onAction="RibbonMyAddin.RunMain" imageMso="TableInsert" '
        'screentip="Run the Study sheet (select the Study sheet first)" '
        'supertip="With the Study sheet (or a study result sheet) active: reads the Study '
        "sheet, runs the study with its progress in the status bar and writes Study summary, "
        "Study cases and Study failures. Both ttbi buttons call the add-in&apos;s one macro; "
        'ttbi chooses by the active sheet." />\n'
        "        </group>\n"
        "      </tab>\n"
        "    </tabs>\n"
        "  </ribbon>\n"
        "</customUI>\n"
    )


def _conf_rows(sheet_xml: str, strings_xml: str) -> dict[str, int]:
    """Configuration key (upper case) → its row on the add-in's configuration sheet."""
    ns = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main"}
    sst = ElementTree.fromstring(strings_xml)
    texts = [
        "".join(t.text or "" for t in si.iter(f"{{{ns['m']}}}t")) for si in sst.findall("m:si", ns)
    ]
    rows: dict[str, int] = {}
    for m in re.finditer(r'<c r="A(\d+)"[^>]*t="s"[^>]*><v>(\d+)</v></c>', sheet_xml):
        rows[texts[int(m.group(2))].upper()] = int(m.group(1))
    return rows


def _set_conf(sheet_xml: str, rows: dict[str, int], values: dict[str, str]) -> str:
    """Write configuration values into column B of the configuration sheet's XML."""
    for key, value in values.items():
        r = rows.get(key.upper())
        if r is None:
            raise AddinError(f"the xlwings add-in's configuration sheet has no {key!r} row")
        m = re.search(rf'<row r="{r}"[^>]*>(.*?)</row>', sheet_xml)
        if m is None:
            raise AddinError(f"row {r} of the configuration sheet not found")
        body = re.sub(rf'<c r="B{r}"[^>]*?(/>|>.*?</c>)', "", m.group(1))
        cell = f'<c r="B{r}" s="1" t="inlineStr"><is><t>{escape(value)}</t></is></c>'
        row_open = sheet_xml[m.start() : m.start(1)].replace('spans="1:1"', 'spans="1:2"')
        sheet_xml = (
            sheet_xml[: m.start()] + row_open + body + cell + "</row>" + sheet_xml[m.end() :]
        )
    return sheet_xml


def build_addin(dst: str | Path | None = None, interpreter: str | None = None) -> AddinBuild:
    """Build the ttbi ribbon add-in from the installed xlwings' ribbon add-in.

    Parameters
    ----------
    dst : path, optional
        A directory (created when missing; the add-in is written into it as
        :data:`ADDIN_FILE`) or a file path ending in :data:`ADDIN_FILE` (any other ``.xlam``
        name is refused). Default: the current directory.
    interpreter : str, optional
        Python interpreter for the button (e.g. ``%USERPROFILE%\\ttbi\\.venv\\Scripts\\
        pythonw.exe``): enables the add-in's configuration sheet ``myaddin.conf`` with
        ``Interpreter_Win`` / ``Interpreter_Mac`` and ``UDF Modules = ttbi_excel.excel.udfs``.
        Default: the sheet stays disabled, and xlwings' configuration file
        (``%USERPROFILE%\\.myaddin\\myaddin.conf``) or a ``myaddin.conf`` sheet in the
        workbook applies.

    Returns
    -------
    AddinBuild

    Notes
    -----
    Every part of the xlwings add-in is copied unchanged (the VBA project byte for byte),
    except ``customUI/customUI.xml`` (the ribbon) and, with ``interpreter``, the
    configuration sheet and its name in ``xl/workbook.xml``.
    """
    target = Path.cwd() if dst is None else Path(dst)
    if target.is_dir() or target.suffix.lower() != ".xlam":
        target = target / ADDIN_FILE  # a folder, created when missing
    if target.name != ADDIN_FILE:
        raise AddinError(
            f"{target.name}: the add-in file must be named {ADDIN_FILE} (the ribbon button "
            f"imports the module named like the file: {button_command(ADDIN_FILE)!r}); "
            "give a directory or a path ending in that name"
        )
    src = xlwings_addin_source()
    with zipfile.ZipFile(src) as zin:
        infos = zin.infolist()
        parts = {i.filename: zin.read(i.filename) for i in infos}
    if RIBBON_PART not in parts:
        raise AddinError(f"{src}: no {RIBBON_PART}; this xlwings add-in layout is unknown")
    parts[RIBBON_PART] = ribbon_xml().encode("utf-8")
    if interpreter is not None:
        sheet = parts[CONF_SHEET_PART].decode("utf-8")
        rows = _conf_rows(sheet, parts[STRINGS_PART].decode("utf-8"))
        values = {"Interpreter_Win": interpreter, "UDF Modules": UDF_MODULES}
        if not interpreter.lower().endswith(".exe"):
            values["Interpreter_Mac"] = interpreter
        parts[CONF_SHEET_PART] = _set_conf(sheet, rows, values).encode("utf-8")
        book = parts[WORKBOOK_PART].decode("utf-8")
        if f'name="{CONF_SHEET_OFF}"' not in book:
            raise AddinError(f"{src}: no {CONF_SHEET_OFF} sheet; this add-in layout is unknown")
        parts[WORKBOOK_PART] = book.replace(
            f'name="{CONF_SHEET_OFF}"', f'name="{CONF_SHEET_ON}"'
        ).encode("utf-8")
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".ttbi-addin-", suffix=".xlam", dir=target.parent)
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as zout:
            for info in infos:
                zi = zipfile.ZipInfo(info.filename, date_time=info.date_time)
                zi.compress_type = zipfile.ZIP_DEFLATED
                zi.external_attr = info.external_attr
                zout.writestr(zi, parts[info.filename])
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as any file the user writes (mkstemp makes it 0600)
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return AddinBuild(target, src, _version("xlwings"), button_command(target.name), interpreter)


def default_interpreter() -> str:
    """The interpreter running ttbi, windowless on Windows (``pythonw.exe``)."""
    exe = Path(sys.executable)
    pythonw = exe.with_name("pythonw.exe")
    return str(pythonw if pythonw.exists() else exe)


def install_addin(interpreter: str | None = None) -> Path:
    """Build the add-in for this interpreter and install it into Excel (Windows only).

    The add-in is built with ``interpreter`` (default :func:`default_interpreter`) in its
    configuration sheet and installed with ``xlwings addin install -f`` (copied into
    Excel's XLSTART folder, so it opens with Excel).

    Returns
    -------
    Path
        The add-in file that was installed (a copy in a temporary folder).
    """
    if not sys.platform.startswith("win"):
        raise AddinError(
            f"`ttbi excel install` works on Windows with Excel only (this is {sys.platform}). "
            "Build the add-in here with `ttbi excel build-addin` and install it on the "
            f"Windows machine: `xlwings addin install -f {ADDIN_FILE}`, or run "
            "`ttbi excel install` there (docs/excel.md)"
        )
    build_dir = Path(tempfile.mkdtemp(prefix="ttbi-addin-"))
    built = build_addin(build_dir, interpreter or default_interpreter())
    if shutil.which("xlwings") is not None:
        cmd = ["xlwings", "addin", "install", "-f", str(built.path)]
    else:
        cmd = [sys.executable, "-m", "xlwings.cli", "addin", "install", "-f", str(built.path)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    out = (proc.stdout + proc.stderr).strip()
    if proc.returncode != 0 or "Error" in out or "Successfully" not in out:
        raise AddinError(
            f"xlwings addin install failed ({time.perf_counter() - t0:.0f} s): {out[-500:]}"
        )
    return built.path
