"""The summary of a study: one row per bridge and track quality (:func:`summarise`) and reading
a results table (:func:`load_results`).
"""

from __future__ import annotations

import logging
import math
import os

import numpy as np
import pandas as pd

from solver.design import rules
from solver.design.rules import DECIDING_CHECKS
from solver.eurocode.en1990_a2 import b_v
from solver.interaction.indices import (
    CONTACT_LOSS_LIMIT,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_UNFILTERED,
)
from solver.interaction.study import (
    InteractionStudyResult,
)
from solver.studies.parametric.definition import ParametricStudy
from solver.studies.parametric.stages import CHECK_COLUMN_PREFIX
from solver.studies.store import STATUS_DONE, ResultsStore
from solver.units import ms_to_kmh

__all__ = ["critical_train", "load_results", "summarise"]

log = logging.getLogger(__name__)

_INDICES = InteractionStudyResult.INDICES
_SUFFIX = {"bridge": "", "plain track": "_plain", "smooth": "_smooth"}


def critical_train(rows: pd.DataFrame) -> int | None:
    """The critical HSLM-A train (:func:`solver.design.rules.critical_train`) of one
    bridge's Eurocode rows, one row per train; None if none is an HSLM-A train."""
    ok = rows[rows["status"] == STATUS_DONE]
    utilisations = [
        (str(r["train"]), key, float(r.get(f"{CHECK_COLUMN_PREFIX[key]}_utilisation", math.nan)))
        for _, r in ok.iterrows()
        for key in DECIDING_CHECKS
    ]
    return rules.critical_train(utilisations)


def summarise(cases: pd.DataFrame, study: ParametricStudy) -> pd.DataFrame:
    """One row per bridge and track quality.

    Columns: the bridge (``bridge_id``, ``bridge``, ``kind``, ``span_m``, ``n_spans``,
    ``height_m``, ``sized``), the moving-force check over all trains (``n0_hz``,
    ``governing_check``, ``utilisation``, ``critical_train``, ``critical_speed_kmh``,
    ``mf_deck_acceleration`` [m/s²] and its ``mf_deck_acceleration_limit``,
    ``mf_comfort_deflection`` [m] and ``mf_comfort_deflection_utilisation``,
    ``eurocode_passed``), and for the interaction study the maximum over speeds up to
    1.2 × line speed and realisations of every index for the bridge, the plain track
    (``_plain``) and the smooth rail (``_smooth``), with ``running_safety_passed`` (filtered
    ΔQ/Q0 ≤ 0.6 and contact loss ≤ 15 ms) and ``comfort_passed`` (car body ≤ b_v).
    """
    done = cases[cases["status"] == STATUS_DONE] if "status" in cases else cases
    out: list[dict[str, object]] = []
    eu = done[done["stage"] == "eurocode"]
    si = done[done["stage"] == "sizing"]
    it = done[done["stage"] == "interaction"]
    max_speed = (
        ms_to_kmh(rules.maximum_design_speed(study.eurocode.line_speed))
        if study.eurocode
        else math.inf
    )
    comfort = b_v(study.eurocode.comfort_level) if study.eurocode else b_v("very good")
    for b in study.bridges:
        base: dict[str, object] = {
            "bridge_id": b.id,
            "kind": b.kind,
            "span_m": b.span,
            "n_spans": b.n_spans,
            "sized": b.sized,
        }
        s = si[si["bridge_id"] == b.id]
        height = b.height
        if not s.empty:
            height = float(s.iloc[0]["sized_height_m"])
            base["sizing_governing"] = s.iloc[0]["governing_check"]
            base["n0_in_band"] = s.iloc[0].get("n0_in_band", "")
        base["height_m"] = math.nan if height is None else height
        base["bridge"] = b.describe(height)
        e = eu[eu["bridge_id"] == b.id]
        if not e.empty:
            base["n0_hz"] = float(e.iloc[0]["n0_hz"])
            gi = int(np.nanargmax(e["governing_utilisation"].to_numpy(dtype=float)))
            base["governing_check"] = e.iloc[gi]["governing_check"]
            governing_key = e.iloc[gi]["governing_key"]
            base["utilisation"] = float(e.iloc[gi]["governing_utilisation"])
            crit = critical_train(e)
            base["critical_train"] = "" if crit is None else f"HSLM-A{crit}"
            for prefix in ("deck_acceleration", "comfort_deflection"):
                col = f"{prefix}_utilisation"
                if col in e and not e[col].isna().all():
                    k = int(np.nanargmax(e[col].to_numpy(dtype=float)))
                    base[f"mf_{prefix}"] = float(e.iloc[k][prefix])
                    base[f"mf_{prefix}_limit"] = float(e.iloc[k][f"{prefix}_limit"])
                    base[f"mf_{prefix}_utilisation"] = float(e.iloc[k][col])
                    base[f"mf_{prefix}_train"] = e.iloc[k]["train"]
                    base[f"mf_{prefix}_speed_kmh"] = float(e.iloc[k][f"{prefix}_speed_kmh"])
            if crit is not None:
                crow = e[e["train"] == f"HSLM-A{crit}"].iloc[0]
                prefix = CHECK_COLUMN_PREFIX.get(governing_key, "comfort_deflection")
                base["critical_speed_kmh"] = float(crow.get(f"{prefix}_speed_kmh", math.nan))
            base["eurocode_passed"] = bool(e["passed"].astype(bool).all())
        mine = it[(it["bridge_id"] == b.id) & (it["speed_kmh"] <= max_speed + 1e-6)]
        qualities = [q for q in dict.fromkeys(mine["quality"]) if q != "smooth"] or [""]
        for q in qualities:
            row = dict(base)
            if q:
                row["quality"] = q
                row["interaction_train"] = str(mine["train"].iloc[0])
                for ref, suffix in _SUFFIX.items():
                    sel = mine[mine["reference"] == ref]
                    if ref != "smooth":
                        sel = sel[sel["quality"] == q]
                    for ind in _INDICES:
                        vals = sel[ind].to_numpy(dtype=float) if ind in sel else np.empty(0)
                        if vals.size and not np.isnan(vals).all():
                            row[f"{ind}{suffix}"] = float(np.nanmax(vals))
                dq = float(row.get("delta_q_filtered", math.nan))  # type: ignore[arg-type]
                cl = float(row.get("contact_loss_duration", math.nan))  # type: ignore[arg-type]
                cb = float(row.get("car_body_acceleration", math.nan))  # type: ignore[arg-type]
                du = float(row.get("delta_q_unfiltered", math.nan))  # type: ignore[arg-type]
                row["running_safety_passed"] = (
                    dq <= DELTA_Q_LIMIT_FILTERED and cl <= CONTACT_LOSS_LIMIT
                )
                row["delta_q_unfiltered_passed"] = du <= DELTA_Q_LIMIT_UNFILTERED
                row["comfort_passed"] = cb <= comfort
                row["comfort_limit"] = comfort
            out.append(row)
    return pd.DataFrame(out)


def load_results(path: str | os.PathLike[str]) -> pd.DataFrame:
    """Every row of a results table (see :mod:`solver.studies.store`)."""
    with ResultsStore(path) as store:
        return store.frame()
