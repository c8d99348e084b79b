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

Table ``meta`` holds key/value text: the study name, its definition and the ttbi version.
Columns are added as new result fields appear, so one file can hold every stage of a study.
"""

from __future__ import annotations

import math
import os
import re
import sqlite3
from collections.abc import Iterable, Mapping
from pathlib import Path

import pandas as pd

__all__ = ["STATUS_DONE", "STATUS_FAILED", "ResultsStore"]

STATUS_DONE = "done"
STATUS_FAILED = "failed"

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
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        if self.path.parent and not self.path.parent.exists():
            raise FileNotFoundError(
                f"results = {str(self.path)!r}: the folder {str(self.path.parent)!r} does not exist"
            )
        self._con = sqlite3.connect(self.path, timeout=30.0)
        cols = ", ".join(f'"{n}" {t}' for n, t in _BASE_COLUMNS)
        with self._con:
            self._con.execute(f"CREATE TABLE IF NOT EXISTS cases ({cols})")
            self._con.execute("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT)")
        self._columns = self._read_columns()

    # ------------------------------------------------------------------ schema
    def _read_columns(self) -> set[str]:
        return {row[1] for row in self._con.execute("PRAGMA table_info(cases)")}

    def _ensure_columns(self, record: Mapping[str, object]) -> None:
        missing = [k for k in record if k not in self._columns]
        if not missing:
            return
        with self._con:
            for k in missing:
                if not _NAME.match(k):
                    raise ValueError(f"result field {k!r}: expected a plain identifier")
                self._con.execute(f'ALTER TABLE cases ADD COLUMN "{k}" {_sql_type(record[k])}')
        self._columns = self._read_columns()

    # ------------------------------------------------------------------ writing
    def write(self, record: Mapping[str, object]) -> None:
        """Store one finished case (replacing an earlier row of the same ``case_id``)."""
        if not record.get("case_id"):
            raise ValueError("a result record needs a 'case_id'")
        self._ensure_columns(record)
        names = list(record)
        cols = ", ".join(f'"{n}"' for n in names)
        marks = ", ".join("?" for _ in names)
        values = [_sql_value(record[n]) for n in names]
        with self._con:
            self._con.execute(f"INSERT OR REPLACE INTO cases ({cols}) VALUES ({marks})", values)

    def set_meta(self, items: Mapping[str, str]) -> None:
        """Store study metadata (text values)."""
        with self._con:
            self._con.executemany(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", list(items.items())
            )

    # ------------------------------------------------------------------ reading
    def meta(self) -> dict[str, str]:
        """The metadata table as a dict."""
        return dict(self._con.execute("SELECT key, value FROM meta").fetchall())

    def statuses(self) -> dict[str, str]:
        """``case_id`` → status of every stored case."""
        return dict(self._con.execute("SELECT case_id, status FROM cases").fetchall())

    def frame(
        self, case_ids: Iterable[str] | None = None, stage: str | None = None
    ) -> pd.DataFrame:
        """The stored rows (all, those of one ``stage``, and/or those of ``case_ids``)."""
        where, args = ("", ()) if stage is None else (" WHERE stage = ?", (stage,))
        df = pd.read_sql_query(f"SELECT * FROM cases{where} ORDER BY rowid", self._con, params=args)
        for _, name, kind, *_rest in self._con.execute("PRAGMA table_info(cases)"):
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
