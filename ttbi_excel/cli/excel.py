"""The workbook subcommands of ``ttbi`` (registered by :func:`register`).

::

    ttbi template OUT.xlsx [--force]                 a fresh workbook template
    ttbi run IN.xlsx [-o OUT.xlsx | --in-place] [-q] [--strict]
                                                     run a workbook headless
    ttbi report OUT.xlsx [--pdf [PDF]] [--sheets S,…] [--csv DIR] [--md FILE]
                                                     PDF (LibreOffice), CSV and Markdown
    ttbi excel build-addin [OUT] [--interpreter PY]  the ribbon add-in ttbi_excel.excel.addin.xlam
    ttbi excel install [--interpreter PY]            build and install it (Windows + Excel)

Exit codes as for the other commands (docs/cli.md): 0 done, 1 a check fails with
``--strict``, 2 input problems (every problem listed with its ``Sheet!Cell``) or usage,
3 internal error.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from tqdm import tqdm

from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.io import tables as rt
from ttbi_excel.io.errors import EXIT_FAIL, EXIT_INPUT, EXIT_OK, InputError, InputProblem


class _Bar:
    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled
        self.bar: tqdm[Any] | None = None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            self.bar = tqdm(total=total, unit="passage", desc="HSLM passages", file=sys.stderr)
        elif done < self.bar.n:  # a second stage (the interaction study) starts from 0
            self.bar.close()
            self.bar = tqdm(total=total, unit="passage", desc="interaction", file=sys.stderr)
        self.bar.total = total
        self.bar.n = done
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def cmd_template(args: argparse.Namespace) -> int:
    """``ttbi template OUT.xlsx``."""
    from ttbi_excel.excel.template import write_template

    out = Path(args.out)
    if out.suffix.lower() != ".xlsx":
        raise InputError(str(out), [InputProblem(str(out), repr(out.suffix), "a .xlsx file")])
    if out.exists() and not args.force:
        raise InputError(
            str(out), [InputProblem(str(out), "(file exists)", "a new file, or --force")]
        )
    write_template(out)
    print(f"ttbi template {sc.TEMPLATE_VERSION} written to {out}")
    return EXIT_OK


def cmd_run(args: argparse.Namespace) -> int:
    """``ttbi run IN.xlsx``: read, check, solve, write the results workbook."""
    from ttbi_excel.excel.app import run_file

    src = Path(args.workbook)
    if not src.is_file():
        raise InputError(str(src), [InputProblem(str(src), "(no such file)", "a workbook file")])
    if args.in_place and args.out:
        raise InputError(str(src), [InputProblem("-o/--in-place", "(both given)", "one of them")])
    bar = _Bar(enabled=not args.quiet)
    try:
        outcome, saved = run_file(src, args.out, in_place=args.in_place, progress=bar)
    except ValueError as exc:
        raise InputError(str(src), [InputProblem(str(src), "(output)", str(exc))]) from None
    finally:
        bar.close()
    if not outcome.ok:
        if saved is not None:
            print(f"Messages written into {saved}", file=sys.stderr)
        outcome.raise_for_problems(src.name)
    result = outcome.result
    assert result is not None
    print(
        f"ttbi — {outcome.conversion.case.name if outcome.conversion.case else src.name}"
        f" ({src.name})"
    )
    for m in outcome.messages:
        if m.level in ("WARNING", "NOTE"):
            print(f"{m.level.capitalize():8} : {m.text}" + (f" [{m.where}]" if m.where else ""))
    table = rt.checks_table(result)
    print()
    for r in table.to_dict("records"):
        span = "" if r["span"] is None or r["span"] != r["span"] else f" span {int(r['span'])}"
        gov = r["train"] or ""
        if r["speed_kmh"] is not None and r["speed_kmh"] == r["speed_kmh"]:
            gov += f" at {r['speed_kmh']:.1f} km/h"
        prov = " (provisional)" if r["provisional"] else ""
        print(
            f"{r['result'] + prov:18} {r['check']}{span}: {r['value']:.4g} / {r['limit']:.4g} "
            f"{r['unit']} = {r['utilisation']:.3f} — {gov}"
        )
    if outcome.interaction is not None:
        st = outcome.interaction.study
        print(
            f"\nInteraction: {st.study.vehicle().name}, {st.study.n_realisations} profiles, "
            f"seed {st.study.seed}, {len(st.study.speeds)} speeds, {st.elapsed:.0f} s"
        )
        for c in outcome.interaction.checks:
            verdict = "PASS" if c.passed else "FAIL"
            speed = "" if c.speed is None else f" at {ms_to_kmh(c.speed):.1f} km/h"
            print(
                f"{verdict:18} {c.name}: {c.value:.4g} / {c.limit:.4g} {c.unit} = "
                f"{c.utilisation:.3f} — {c.train}{speed}"
            )
    print(f"\n{outcome.status_text}")
    print(f"Results  : {saved}")
    return EXIT_FAIL if args.strict and not outcome.passed else EXIT_OK


def cmd_report(args: argparse.Namespace) -> int:
    """``ttbi report OUT.xlsx``: PDF of the Report sheet, CSV and Markdown tables."""
    from ttbi_excel.excel import report
    from ttbi_excel.excel.ports import OpenpyxlPort

    src = Path(args.workbook)
    if not src.is_file():
        raise InputError(str(src), [InputProblem(str(src), "(no such file)", "a workbook file")])
    if args.pdf is None and not args.csv and not args.md:
        args.pdf = ""
    done = []
    if args.csv or args.md:
        port = OpenpyxlPort.open(src)
        try:
            tables = report.report_tables(port)
        except (ValueError, KeyError) as exc:
            raise InputError(src.name, [InputProblem(src.name, "(no results)", str(exc))]) from None
        if args.csv:
            paths = rt.export_csv(tables, args.csv)
            done.append(f"CSV      : {Path(args.csv)}/ ({', '.join(p.name for p in paths)})")
        if args.md:
            name = str(tables["summary"].set_index("item")["value"].get("Project", src.stem))
            done.append(f"Markdown : {report.export_markdown(tables, args.md, name)}")
    if args.pdf is not None:
        sheets = [s.strip() for s in args.sheets.split(",") if s.strip()]
        pdf = Path(args.pdf) if args.pdf else src.with_suffix(".pdf")
        try:
            done.append(f"PDF      : {report.export_pdf(src, pdf, sheets)}")
        except report.LibreOfficeError as exc:
            raise InputError(src.name, [InputProblem("--pdf", "(LibreOffice)", str(exc))]) from None
        except ValueError as exc:
            raise InputError(src.name, [InputProblem("--sheets", args.sheets, str(exc))]) from None
    print("\n".join(done))
    return EXIT_OK


def cmd_build_addin(args: argparse.Namespace) -> int:
    """``ttbi excel build-addin [OUT]``: the ribbon add-in from the installed xlwings."""
    from ttbi_excel.excel.addin import AddinError, build_addin

    try:
        built = build_addin(args.out, args.interpreter)
    except AddinError as exc:
        print(f"ttbi excel build-addin: {exc}", file=sys.stderr)
        return EXIT_INPUT
    print(f"ttbi add-in written to {built.path}")
    print(f"  built from : {built.source} (xlwings {built.xlwings_version}; VBA unchanged)")
    print("  ribbon     : tab 'ttbi' ▸ button 'Run check' → RibbonMyAddin.RunMain")
    print(f'  runs       : RunPython "{built.command}" on the active workbook')
    if built.interpreter:
        print(
            f"  interpreter: {built.interpreter} (add-in sheet myaddin.conf; UDF Modules = "
            "ttbi_excel.excel.udfs)"
        )
    else:
        print(
            "  interpreter: from xlwings' configuration (%USERPROFILE%\\.myaddin\\"
            "myaddin.conf), or give --interpreter"
        )
    print(f"Install on Windows: ttbi excel install, or xlwings addin install -f {built.path.name}")
    return EXIT_OK


def cmd_install(args: argparse.Namespace) -> int:
    """``ttbi excel install``: build the add-in and install it into Excel (Windows)."""
    from ttbi_excel.excel.addin import AddinError, install_addin

    try:
        path = install_addin(args.interpreter)
    except AddinError as exc:
        print(f"ttbi excel install: {exc}", file=sys.stderr)
        return EXIT_INPUT
    print(
        f"ttbi add-in installed into Excel (from {path}); restart Excel and use the "
        "'ttbi' ribbon tab"
    )
    return EXIT_OK


def register(sub: Any) -> None:
    """Add ``template``, ``run``, ``report`` and ``excel`` to the ``ttbi`` subparsers."""
    p = sub.add_parser("template", help="write a fresh ttbi workbook template (.xlsx)")
    p.add_argument("out", help="file to write, e.g. my_bridge.xlsx")
    p.add_argument("--force", action="store_true", help="overwrite an existing file")
    p.set_defaults(func=cmd_template)

    p = sub.add_parser("run", help="run a ttbi workbook headless (results in IN_results.xlsx)")
    p.add_argument("workbook", help="the filled-in workbook (.xlsx or .xlsm)")
    p.add_argument("-o", "--out", help="results workbook (default IN_results.xlsx)")
    p.add_argument(
        "--in-place",
        action="store_true",
        help="write the results (or the Messages) into the input workbook",
    )
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.add_argument("--strict", action="store_true", help="exit with code 1 when a check fails")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("report", help="PDF (LibreOffice), CSV and Markdown of a results workbook")
    p.add_argument("workbook", help="a results workbook written by ttbi run")
    p.add_argument(
        "--pdf",
        nargs="?",
        const="",
        default=None,
        metavar="PDF",
        help="render the Report sheet to PDF (default name: WORKBOOK.pdf)",
    )
    p.add_argument(
        "--sheets",
        default=sc.SHEET_REPORT,
        help=f"comma-separated sheets for the PDF (default {sc.SHEET_REPORT})",
    )
    p.add_argument("--csv", metavar="DIR", help="write the report tables as CSV files")
    p.add_argument("--md", metavar="FILE", help="write the report tables as Markdown")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("excel", help="the Excel add-in: build-addin, install")
    xsub = p.add_subparsers(dest="excel_command", required=True, metavar="ACTION")
    q = xsub.add_parser(
        "build-addin", help="build the ttbi ribbon add-in from the installed xlwings' ribbon add-in"
    )
    q.add_argument(
        "out",
        nargs="?",
        default=None,
        help="directory, or a path ending in ttbi_excel.excel.addin.xlam (default: here)",
    )
    q.add_argument(
        "--interpreter",
        metavar="PY",
        help="Python for the button, written into "
        "the add-in's configuration sheet (e.g. a venv's pythonw.exe)",
    )
    q.set_defaults(func=cmd_build_addin)
    q = xsub.add_parser("install", help="build the add-in and install it into Excel (Windows only)")
    q.add_argument(
        "--interpreter", metavar="PY", help="Python for the button (default: this one, pythonw.exe)"
    )
    q.set_defaults(func=cmd_install)
