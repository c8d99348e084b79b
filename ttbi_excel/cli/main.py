"""The ``ttbi`` command: its parser, and the dispatch to the command that runs.

::

    ttbi modes CASE.toml [--json] [-o DIR]     natural frequencies and mode shapes
    ttbi check CASE.toml [--json] [-o DIR]     HSLM moving-force design check, PASS/FAIL
    ttbi study STUDY.toml [--executor ...]     parametric study over many bridges (resumes)
    ttbi template | run | report | excel ...   the workbook commands (docs/excel.md)

Exit codes: 0 the run completed (whatever the verdict; with ``--strict``, only when every
check passes), 1 a check fails and ``--strict`` was given, 2 invalid input or usage, 3 an
internal error (reported without a traceback unless ``--debug``).

This module imports neither the solver nor the workbook code: each command's module
(:mod:`~ttbi_excel.cli.check`, :mod:`~ttbi_excel.cli.study`, :mod:`~ttbi_excel.cli.excel`) is
imported when that command runs, so ``ttbi --version`` and ``ttbi CMD --help`` answer at once.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
import traceback
from collections.abc import Sequence
from importlib.metadata import PackageNotFoundError, version

from solver.executors import EXECUTORS
from solver.limits import WorkLimitError
from ttbi_excel.io.errors import EXIT_INPUT, EXIT_INTERNAL, InputError


def ttbi_version() -> str:
    """Installed version of ttbi."""
    try:
        return version("ttbi")
    except PackageNotFoundError:  # running from a source tree
        return "unknown"


class _Command:
    """A command function of a ``ttbi_excel.cli`` module, imported when it runs."""

    def __init__(self, module: str, name: str) -> None:
        self.module = f"ttbi_excel.cli.{module}"
        self.name = name

    def __call__(self, args: argparse.Namespace) -> int:
        return int(getattr(importlib.import_module(self.module), self.name)(args))


def _case_commands(sub: argparse._SubParsersAction) -> None:
    """``modes`` and ``check``: a case file."""

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("case", help="case file (TOML), see docs/case-file.md")
        p.add_argument("-o", "--out", help="folder for the CSV tables (default CASE_results/)")
        p.add_argument("--json", action="store_true", help="print machine-readable results")

    p_modes = sub.add_parser("modes", help="natural frequencies and mode shapes of the bridge")
    common(p_modes)
    p_modes.set_defaults(func=_Command("check", "cmd_modes"))
    p_check = sub.add_parser("check", help="HSLM moving-force design check (EN 1990 A2)")
    common(p_check)
    p_check.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p_check.add_argument(
        "--strict", action="store_true", help="exit with code 1 when a check fails"
    )
    p_check.set_defaults(func=_Command("check", "cmd_check"))


def _study_command(sub: argparse._SubParsersAction) -> None:
    """``study``: a study file or a workbook's Study sheet."""
    p = sub.add_parser("study", help="run a parametric study file over many bridges (resumes)")
    p.add_argument(
        "study", help="study file (TOML, docs/studies.md) or workbook with a Study sheet (.xlsx)"
    )
    p.add_argument(
        "--executor", choices=EXECUTORS, help="where cases run (default: [run] or local)"
    )
    p.add_argument("--workers", type=int, help="local processes (0 = all cores)")
    p.add_argument("--scheduler", help="Dask scheduler address, e.g. tcp://host:8786")
    p.add_argument("--results", help="results table (default STUDY.results.sqlite)")
    p.add_argument("--retry-failed", action="store_true", help="run failed cases again")
    p.add_argument("-o", "--out", help="folder for the CSV tables (default STUDY_results/)")
    p.add_argument(
        "--xlsx",
        help="results workbook with charts (default for a workbook: WORKBOOK_study_results.xlsx)",
    )
    p.add_argument("--json", action="store_true", help="print machine-readable results")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--strict",
        action="store_true",
        help="exit with code 1 when a case failed or a bridge fails its checks",
    )
    p.add_argument(
        "--wait",
        action="store_true",
        help="wait while another run holds the results table, then run what is missing",
    )
    p.add_argument(
        "--trust-scheduler",
        action="store_true",
        help="connect to the Dask scheduler the study file names",
    )
    p.set_defaults(func=_Command("study", "cmd_study"))


def _workbook_commands(sub: argparse._SubParsersAction) -> None:
    """``template``, ``run``, ``report`` and ``excel``: the workbook and the add-in."""
    p = sub.add_parser("template", help="write a fresh ttbi workbook template (.xlsx)")
    p.add_argument("out", help="file to write, e.g. my_bridge.xlsx")
    p.add_argument("--force", action="store_true", help="overwrite an existing file")
    p.set_defaults(func=_Command("excel", "cmd_template"))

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
    p.set_defaults(func=_Command("excel", "cmd_run"))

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
        default=None,
        help="comma-separated sheets for the PDF (default: the Report sheet)",
    )
    p.add_argument("--csv", metavar="DIR", help="write the report tables as CSV files")
    p.add_argument("--md", metavar="FILE", help="write the report as Markdown")
    p.set_defaults(func=_Command("excel", "cmd_report"))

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
    q.set_defaults(func=_Command("excel", "cmd_build_addin"))
    q = xsub.add_parser("install", help="build the add-in and install it into Excel (Windows only)")
    q.add_argument(
        "--interpreter", metavar="PY", help="Python for the button (default: this one, pythonw.exe)"
    )
    q.set_defaults(func=_Command("excel", "cmd_install"))


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``ttbi``."""
    parser = argparse.ArgumentParser(
        prog="ttbi",
        description="Train–track–bridge interaction and Eurocode HSLM checks of railway bridges.",
    )
    parser.add_argument("--version", action="version", version=f"ttbi {ttbi_version()}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _case_commands(sub)
    _workbook_commands(sub)
    _study_command(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``ttbi`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s: %(message)s")
    try:
        return int(args.func(args))
    except InputError as exc:
        print(exc.message(), file=sys.stderr)
        return EXIT_INPUT
    except WorkLimitError as exc:
        source = getattr(args, "case", None) or getattr(args, "workbook", None) or "ttbi"
        print(f"{source}: the analysis is too large to run: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERNAL
    except Exception as exc:
        if args.debug:
            traceback.print_exc()
        print(
            f"ttbi: internal error: {type(exc).__name__}: {exc}\n"
            "Please report it with the case file; run with --debug for details.",
            file=sys.stderr,
        )
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
