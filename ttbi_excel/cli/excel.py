"""The workbook subcommands of ``ttbi`` (their parser is in :mod:`ttbi_excel.cli.main`).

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
from ttbi_excel.io.outputs import check_output_dir, check_output_file, write_error


class _Bar:
    def __init__(self, enabled: bool) -> None:
        self.enabled = enabled
        self.bar: tqdm[Any] | None = None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            # the passages start (the workbook was read and checked): the first run compiles
            from ttbi_excel.cli.check import first_run_notice

            first_run_notice(enabled=True)
            self.bar = tqdm(total=total, unit="passage", desc="HSLM passages", file=sys.stderr)
        elif done < self.bar.n:  # a second stage (the interaction study) starts from 0
            self.bar.close()
            from ttbi_excel.cli.check import interaction_notice

            interaction_notice(enabled=True)
            self.bar = tqdm(total=total, unit="passage", desc="interaction", file=sys.stderr)
        self.bar.total = total
        self.bar.n = done
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def cmd_template(args: argparse.Namespace) -> int:
    """``ttbi template OUT.xlsx``: a new file (an existing one only with ``--force``)."""
    from ttbi_excel.excel.template import write_template

    out = Path(args.out)
    if out.suffix.lower() == ".xlsx" and out.is_file() and not args.force:
        raise InputError(
            str(out), [InputProblem(str(out), "(file exists)", "a new file, or --force")]
        )
    check_output_file(out, "", (".xlsx",))
    try:
        write_template(out)
    except OSError as exc:
        raise write_error(out, "", exc) from None
    print(f"ttbi template {sc.TEMPLATE_VERSION} written to {out}")
    return EXIT_OK


def cmd_run(args: argparse.Namespace) -> int:
    """``ttbi run IN.xlsx``: read, check, solve, write the results workbook."""
    from ttbi_excel.excel.app import run_file

    src = Path(args.workbook)
    if args.in_place and args.out:
        raise InputError(str(src), [InputProblem("-o/--in-place", "(both given)", "one of them")])
    bar = _Bar(enabled=not args.quiet)  # says when the first run compiles, as it starts
    try:
        outcome, saved = run_file(src, args.out, in_place=args.in_place, progress=bar)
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


MARKDOWN_SUFFIXES = (".md", ".markdown", ".txt")
"""Names ``ttbi report --md`` writes (anything else is refused: ``--md results.xlsx`` would
replace a workbook with text)."""


def cmd_report(args: argparse.Namespace) -> int:
    """``ttbi report OUT.xlsx``: PDF of the Report sheet, CSV and Markdown tables.

    Every output is checked before anything is read or written (an existing folder for a
    file, a file for the CSV folder, the workbook itself, a read-only file or folder, the
    extension); a write that fails (a full disk) is an input problem naming the option.
    """
    from ttbi_excel.excel import report
    from ttbi_excel.excel.ports import OpenpyxlPort, load_file

    src = Path(args.workbook)
    # an unreadable file is an input problem here; for the PDF alone, in export_pdf
    load = load_file(src) if args.csv or args.md else None
    if args.pdf is None and not args.csv and not args.md:
        args.pdf = ""
    pdf = None
    if args.pdf is not None:
        pdf = Path(args.pdf) if args.pdf else src.with_suffix(".pdf")
        check_output_file(pdf, "--pdf", (".pdf",), inputs=(src,))
    if args.csv:
        check_output_dir(args.csv, "--csv")
    if args.md:
        check_output_file(args.md, "--md", MARKDOWN_SUFFIXES, inputs=(src,))
    done = []
    if load is not None:
        port = OpenpyxlPort(load, src.name, src)
        try:
            tables = report.report_tables(port)
        except (ValueError, KeyError) as exc:
            raise InputError(
                str(src), [InputProblem(str(src), "(no results)", str(exc).strip("'\""))]
            ) from None
        if args.csv:
            try:
                paths = rt.export_csv(tables, args.csv)
            except OSError as exc:
                raise write_error(args.csv, "--csv", exc) from None
            done.append(f"CSV      : {Path(args.csv)}/ ({', '.join(p.name for p in paths)})")
        if args.md:
            name = str(tables["summary"].set_index("item")["value"].get("Project", src.stem))
            try:
                sections = report.report_sections(port)
                md = report.export_markdown(tables, args.md, name, sections)
                done.append(f"Markdown : {md}")
            except OSError as exc:
                raise write_error(args.md, "--md", exc) from None
    if pdf is not None:
        sheets = [s.strip() for s in (args.sheets or sc.SHEET_REPORT).split(",") if s.strip()]
        try:
            done.append(f"PDF      : {report.export_pdf(src, pdf, sheets)}")
        except report.LibreOfficeError as exc:
            raise InputError(src.name, [InputProblem("--pdf", "(LibreOffice)", str(exc))]) from None
        except ValueError as exc:
            option = "--sheets" if args.sheets else "--pdf"
            shown = args.sheets if args.sheets else f"(the default sheet {sc.SHEET_REPORT})"
            raise InputError(src.name, [InputProblem(option, shown, str(exc))]) from None
        except OSError as exc:
            raise write_error(pdf, "--pdf", exc) from None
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
