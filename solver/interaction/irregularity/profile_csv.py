"""Profiles in CSV files: :func:`read_profile_csv` and :func:`write_profile_csv`.

Two columns, x [m] and r (metres, or millimetres with an ``r_mm`` header), ``#`` comment
lines; errors name the file, the line and the value.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType

import numpy as np

from solver.interaction.irregularity.profile import Profile, check_profile_points
from solver.limits import MAX_PROFILE_POINTS

__all__ = [
    "read_profile_csv",
    "write_profile_csv",
]

_MM = 1.0e-3
"""Metres in one millimetre (CSV files with an ``r_mm`` column only)."""

_X_NAMES = frozenset({"x", "x_m", "x [m]", "x (m)"})
_R_UNITS: Mapping[str, float] = MappingProxyType(
    {"r": 1.0, "r_m": 1.0, "r [m]": 1.0, "r (m)": 1.0, "r_mm": _MM, "r [mm]": _MM, "r (mm)": _MM}
)


def read_profile_csv(path: str | os.PathLike[str]) -> Profile:
    """Read a profile from a CSV file of two columns, x [m] and r.

    Format: comma-separated; blank lines and lines starting with ``#`` are ignored; an
    optional header row names the columns, ``x`` or ``x_m`` (metres) and ``r`` / ``r_m``
    (metres) or ``r_mm`` (millimetres, converted to metres); without a header both columns
    are in metres. x must increase strictly; at least two rows, at most
    :data:`solver.limits.MAX_PROFILE_POINTS` (reading stops there with a
    :class:`~solver.limits.WorkLimitError`). ``r`` is positive downward. Errors name the
    file, the line and the value.
    """
    name = os.fspath(path)
    factor = 1.0
    header_seen = False
    xs: list[float] = []
    rs: list[float] = []
    with Path(path).open(newline="", encoding="utf-8-sig") as fh:
        for lineno, row in enumerate(csv.reader(fh), start=1):
            cells = [c.strip() for c in row]
            if not cells or all(not c for c in cells) or cells[0].startswith("#"):
                continue
            if len(cells) != 2:
                raise ValueError(
                    f"{name}, line {lineno}: expected 2 columns (x, r), got {len(cells)}: "
                    f"{','.join(cells)!r}"
                )
            if not xs and not header_seen and not _is_number(cells[0]):
                factor = _header_factor(cells, name, lineno)
                header_seen = True
                continue
            x = _number(cells[0], "x", name, lineno)
            r = _number(cells[1], "r", name, lineno)
            if xs and x <= xs[-1]:
                raise ValueError(
                    f"{name}, line {lineno}: x = {x!r} m is not greater than the previous "
                    f"x = {xs[-1]!r} m (x must increase strictly)"
                )
            xs.append(x)
            rs.append(r * factor)
            if len(xs) > MAX_PROFILE_POINTS:
                check_profile_points(len(xs), f"{name}, line {lineno}")
    if len(xs) < 2:
        raise ValueError(f"{name}: expected at least 2 data rows (x, r), found {len(xs)}")
    return Profile(np.array(xs), np.array(rs), None, name)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _number(text: str, column: str, name: str, lineno: int) -> float:
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{name}, line {lineno}: {column} = {text!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{name}, line {lineno}: {column} = {text!r} is not a finite number")
    return value


def _header_factor(cells: list[str], name: str, lineno: int) -> float:
    x_name, r_name = (" ".join(c.lower().split()) for c in cells)
    if x_name not in _X_NAMES or r_name not in _R_UNITS:
        raise ValueError(
            f"{name}, line {lineno}: header {','.join(cells)!r} not understood: expected the "
            f"columns {sorted(_X_NAMES)} and {sorted(_R_UNITS)}"
        )
    return _R_UNITS[r_name]


def write_profile_csv(profile: Profile, path: str | os.PathLike[str]) -> None:
    """Write ``profile`` as CSV: ``#`` comment lines (source, seed), header ``x_m,r_m``, then
    one row per point in metres with round-trip precision (:func:`read_profile_csv` reads
    it back exactly)."""
    source = " ".join(profile.source.split())
    with Path(path).open("w", newline="", encoding="utf-8") as fh:
        fh.write("# ttbi track irregularity profile; r positive downward\n")
        fh.write(f"# source: {source}\n")
        fh.write(f"# seed: {profile.seed}\n")
        fh.write("x_m,r_m\n")
        for x, r in zip(profile.x.tolist(), profile.r.tolist(), strict=True):
            fh.write(f"{x!r},{r!r}\n")
