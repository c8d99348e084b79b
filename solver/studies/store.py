"""The results table of a parametric study on disk: one SQLite file per study.

Every finished case is written as one row the moment it completes, in its own transaction,
so a study that is interrupted (Ctrl+C, a killed process, a power cut) keeps every case that
had finished; :func:`solver.studies.parametric.run_study` then runs only the missing ones.

The file is a plain SQLite database that pandas reads directly::

    import sqlite3, pandas as pd
    with sqlite3.connect("study.results.sqlite") as con:
        cases = pd.read_sql_query("SELECT * FROM cases", con)

Table ``cases`` (one row per case; the columns are documented in ``docs/studies.md``):

- ``case_id`` (primary key), ``stage``, ``status`` (``"done"`` or ``"failed"``), ``error``,
  ``elapsed_s``, ``finished_utc``, ``worker``;
- the case's parameters (``bridge_id``, ``kind``, ``span_m``, ``train``, ``speed_kmh``, …);
- its results (``deck_acceleration``, ``delta_q_filtered``, …), in SI units unless the column
  name gives the unit.

Table ``meta`` holds key/value text: the study name, its definition and the ttbi version,
and the marker ``format = "ttbi study results 1"`` that tells a results table from any other
SQLite database. Columns are added as new result fields appear, so one file can hold every
stage of a study; adding them is idempotent (a column another connection has just added is
fine).

A file that is not a results table is never changed: an SQLite database with other tables,
or without the marker, a file that is not SQLite at all, or a damaged one raise
:class:`ResultsFileError`, which names the file. One writer at a time is the business of
:mod:`solver.studies.lock`.
"""

from __future__ import annotations

import math
import os
import re
import sqlite3
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path

import pandas as pd

__all__ = ["FORMAT", "STATUS_DONE", "STATUS_FAILED", "ResultsFileError", "ResultsStore"]

STATUS_DONE = "done"
STATUS_FAILED = "failed"

FORMAT = "ttbi study results 1"
"""The marker of a results table: ``meta`` key ``format``."""

_TABLES = ("cases", "meta")
_BASE_COLUMNS = (
    ("case_id", "TEXT PRIMARY KEY"),
    ("stage", "TEXT"),
    ("status", "TEXT"),
    ("error", "TEXT"),
    ("elapsed_s", "REAL"),
    ("finished_utc", "TEXT"),
    ("worker", "TEXT"),
)
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_SQLITE_HEADER = b"SQLite format 3\x00"
_LEFT = "it is left as it is: name another file for the results"


class ResultsFileError(RuntimeError):
    """The results file is not a ttbi results table, or cannot be read or written.

    Attributes
    ----------
    path : Path
    problem : str
        What the file is, for people: ``"not an SQLite database; …"`` (the message reads
        ``"PATH: the file is PROBLEM"``).
    """

    def __init__(self, path: Path, problem: str) -> None:
        self.path = path
        self.problem = problem
        super().__init__(f"{path}: the file is {problem}")


def _damaged(detail: str) -> str:
    return f"damaged ({detail}); restore it from a copy, or move it away to start the study afresh"


def _file_problem(exc: sqlite3.Error) -> str | None:
    """What an SQLite error says about the file, or None when it is not about the file."""
    code = getattr(exc, "sqlite_errorcode", -1) & 0xFF
    if code in (11, 26):  # SQLITE_CORRUPT, SQLITE_NOTADB
        return _damaged(str(exc))
    if code in (5, 6):  # SQLITE_BUSY, SQLITE_LOCKED
        return f"locked by another program ({exc}); close that program and run again"
    if code == 13:  # SQLITE_FULL
        return f"on a full disk ({exc})"
    if code in (3, 8, 10, 14):  # SQLITE_PERM, SQLITE_READONLY, SQLITE_IOERR, SQLITE_CANTOPEN
        return f"not readable or not writable ({exc})"
    return None


def _sql_type(value: object) -> str:
    if isinstance(value, bool | int):
        return "INTEGER"
    if isinstance(value, float):
        return "REAL"
    return "TEXT"


def _sql_value(value: object) -> object:
    if value is None or isinstance(value, str | bool | int):
        return value
    if isinstance(value, float):
        return None if math.isnan(value) else value
    try:  # numpy scalars
        item = value.item()  # type: ignore[attr-defined]
    except AttributeError:
        return str(value)
    return _sql_value(item)


class ResultsStore:
    """One study's results table in a SQLite file (created on first use).

    Parameters
    ----------
    path : str or Path
        The file, conventionally ``<study>.results.sqlite``.

    Raises
    ------
    FileNotFoundError
        The folder does not exist.
    ResultsFileError
        The file is not a results table (another database, not SQLite, damaged).
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        if self.path.parent and not self.path.parent.exists():
            raise FileNotFoundError(
                f"results = {str(self.path)!r}: the folder {str(self.path.parent)!r} does not exist"
            )
        self._check_header()
        self._con = sqlite3.connect(self.path, timeout=30.0)
        try:
            with self._guard():
                self._open()
        except BaseException:
            self._con.close()
            raise

    # ------------------------------------------------------------------ schema
    @contextmanager
    def _guard(self) -> Iterator[None]:
        """Errors about the file (damaged, locked, full) as :class:`ResultsFileError`."""
        try:
            yield
        except (sqlite3.DatabaseError, pd.errors.DatabaseError) as exc:
            inner = exc if isinstance(exc, sqlite3.Error) else exc.__cause__
            problem = _file_problem(inner) if isinstance(inner, sqlite3.Error) else None
            if problem is None:
                raise
            raise ResultsFileError(self.path, problem) from None

    def _check_header(self) -> None:
        """A non-empty file must start as SQLite does (read before SQLite touches it)."""
        try:
            with open(self.path, "rb") as f:
                head = f.read(len(_SQLITE_HEADER))
        except FileNotFoundError:
            return
        except OSError as exc:
            raise ResultsFileError(self.path, f"not readable ({exc})") from None
        if head and head != _SQLITE_HEADER:
            raise ResultsFileError(
                self.path, f"not an SQLite database, so not a ttbi results table; {_LEFT}"
            )

    def _tables(self) -> set[str]:
        rows = self._con.execute(
            "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') "
            "AND name NOT LIKE 'sqlite_%'"
        )
        return {r[0] for r in rows}

    def _open(self) -> None:
        """Create the tables in an empty database; check that a filled one is ours."""
        if not self._tables():
            # one transaction, so a second process creating the same file at the same time
            # finds either nothing or the finished tables
            self._con.execute("BEGIN IMMEDIATE")
            try:
                if not self._tables():
                    cols = ", ".join(f'"{n}" {t}' for n, t in _BASE_COLUMNS)
                    self._con.execute(f"CREATE TABLE cases ({cols})")
                    self._con.execute("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT)")
                    self._con.execute("INSERT INTO meta VALUES ('format', ?)", (FORMAT,))
                self._con.commit()
            except BaseException:
                self._con.rollback()
                raise
        else:
            self._check_integrity()
        tables = self._tables()
        foreign = sorted(tables - set(_TABLES))
        marker = (
            self._con.execute("SELECT value FROM meta WHERE key = 'format'").fetchone()
            if "meta" in tables
            else None
        )
        if foreign or marker is None or not str(marker[0]).startswith("ttbi study results"):
            what = (
                f"with other tables ({', '.join(foreign)})"
                if foreign
                else "without the ttbi marker (table meta, format = 'ttbi study results …')"
            )
            raise ResultsFileError(
                self.path, f"an SQLite database {what}, not a ttbi results table; {_LEFT}"
            )
        if "cases" not in tables:
            cols = ", ".join(f'"{n}" {t}' for n, t in _BASE_COLUMNS)
            with self._con:
                self._con.execute(f"CREATE TABLE IF NOT EXISTS cases ({cols})")
        self._columns = self._read_columns()

    def _check_integrity(self) -> None:
        """A filled file is checked page by page (``PRAGMA quick_check``: tables and indexes)
        before anything is written into it, so that a damaged index is named now and not by the
        next write of a study that has already run cases."""
        rows = self._con.execute("PRAGMA quick_check(5)").fetchall()
        if [r[0] for r in rows] != ["ok"]:
            first = "; ".join(str(r[0]) for r in rows[:2])
            raise ResultsFileError(self.path, _damaged(first))

    def _read_columns(self) -> set[str]:
        return {row[1] for row in self._con.execute("PRAGMA table_info(cases)")}

    def _ensure_columns(self, record: Mapping[str, object]) -> None:
        missing = [k for k in record if k not in self._columns]
        if not missing:
            return
        for k in missing:
            if not _NAME.match(k):
                raise ValueError(f"result field {k!r}: expected a plain identifier")
        # check and add in one write transaction; another connection may have added a
        # column since this one read them
        self._con.execute("BEGIN IMMEDIATE")
        try:
            have = self._read_columns()
            for k in missing:
                if k in have:
                    continue
                try:
                    self._con.execute(f'ALTER TABLE cases ADD COLUMN "{k}" {_sql_type(record[k])}')
                except sqlite3.OperationalError as exc:
                    if "duplicate column name" not in str(exc):
                        raise
            self._con.commit()
        except BaseException:
            self._con.rollback()
            raise
        self._columns = self._read_columns()

    # ------------------------------------------------------------------ writing
    def write(self, record: Mapping[str, object]) -> None:
        """Store one finished case (replacing an earlier row of the same ``case_id``)."""
        if not record.get("case_id"):
            raise ValueError("a result record needs a 'case_id'")
        names = list(record)
        cols = ", ".join(f'"{n}"' for n in names)
        marks = ", ".join("?" for _ in names)
        values = [_sql_value(record[n]) for n in names]
        with self._guard():
            self._ensure_columns(record)
            with self._con:
                self._con.execute(f"INSERT OR REPLACE INTO cases ({cols}) VALUES ({marks})", values)

    def set_meta(self, items: Mapping[str, str]) -> None:
        """Store study metadata (text values)."""
        with self._guard(), self._con:
            self._con.executemany(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", list(items.items())
            )

    # ------------------------------------------------------------------ reading
    def meta(self) -> dict[str, str]:
        """The metadata table as a dict."""
        with self._guard():
            return dict(self._con.execute("SELECT key, value FROM meta").fetchall())

    def statuses(self) -> dict[str, str]:
        """``case_id`` → status of every stored case."""
        with self._guard():
            return dict(self._con.execute("SELECT case_id, status FROM cases").fetchall())

    def frame(
        self, case_ids: Iterable[str] | None = None, stage: str | None = None
    ) -> pd.DataFrame:
        """The stored rows (all, those of one ``stage``, and/or those of ``case_ids``)."""
        where, args = ("", ()) if stage is None else (" WHERE stage = ?", (stage,))
        with self._guard():
            df = pd.read_sql_query(
                f"SELECT * FROM cases{where} ORDER BY rowid", self._con, params=args
            )
            info = list(self._con.execute("PRAGMA table_info(cases)"))
        for _, name, kind, *_rest in info:
            if kind == "REAL" and name in df:
                df[name] = pd.to_numeric(df[name], errors="coerce").astype(float)
        if case_ids is not None:
            wanted = set(case_ids)
            df = df[df["case_id"].isin(wanted)].reset_index(drop=True)
        return df

    def close(self) -> None:
        """Close the database connection."""
        self._con.close()

    def __enter__(self) -> ResultsStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
