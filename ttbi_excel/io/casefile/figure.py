"""The ``[[figure_a2_3]]`` tables: a user's EN 1990 Figure A2.3 (L/δ against L per speed).

Each curve gives the speed [km/h], span lengths L [m] and the limits L/δ [-]; without the
tables the built-in curves are used.
"""

from __future__ import annotations

import numpy as np

from solver.eurocode.en1990_a2 import FIGURE_A2_3_DEFAULT, FigureA23Curve, FigureA23Table
from solver.provenance import USER_DATA, Provenance
from solver.units import kmh_to_ms
from ttbi_excel.io.casefile.reader import _KEYS, _KeyReader


class _FigureReader(_KeyReader):
    """The Figure A2.3 table of a case."""

    def figure_a23(self) -> FigureA23Table:
        """The Figure A2.3 table of ``[[figure_a2_3]]`` (the built-in one if absent)."""
        items = self.data.get("figure_a2_3")
        if items is None:
            return FIGURE_A2_3_DEFAULT
        if not isinstance(items, list) or not items:
            self.p.add("[[figure_a2_3]]", items, "an array of tables {speed_kmh, L, L_over_delta}")
            return FIGURE_A2_3_DEFAULT
        curves = []
        for j, c in enumerate(items):
            where = f"[[figure_a2_3]] #{j + 1}"
            if not isinstance(c, dict):
                self.p.add(where, c, "a table {speed_kmh, L, L_over_delta}")
                continue
            self.unknown_keys(c, _KEYS["figure_a2_3"], where)
            v = self.number(f"{where} speed_kmh", c.get("speed_kmh"), "km/h")
            try:
                curves.append(
                    FigureA23Curve(
                        V=kmh_to_ms(v if v is not None else float("nan")),
                        L=np.asarray(c.get("L"), dtype=float),
                        l_over_delta=np.asarray(c.get("L_over_delta"), dtype=float),
                        provenance=Provenance(
                            status=USER_DATA,
                            source=str(c.get("source", "case file")),
                            clause="EN 1990 A2.4.4.3.2, Figure A2.3",
                        ),
                        provisional=bool(c.get("provisional", False)),
                    )
                )
            except (ValueError, TypeError) as exc:
                self.p.add(where, "(curve)", str(exc))
        try:
            return FigureA23Table(tuple(sorted(curves, key=lambda c: c.V)))
        except ValueError as exc:
            self.p.add("[[figure_a2_3]]", "(table)", str(exc))
            return FIGURE_A2_3_DEFAULT
