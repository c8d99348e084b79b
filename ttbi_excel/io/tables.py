"""Result tables in engineering units, shared by the CLI, CSV/JSON export and the workbook.

Everything the engineer reads is converted here, once: speeds in km/h, displacements in mm,
accelerations in m/s², frequencies in Hz, damping in %, moments in kN m, forces in kN.
"""

from __future__ import annotations

import csv
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from solver.eurocode.en1991_2 import AnnexFVerdict, DynamicAnalysisDecision
from solver.moving_force.check import EurocodeCheckResult
from solver.moving_force.modal import ModalBasis
from solver.units import ms_to_kmh


def _speed(v: float | None) -> float | None:
    return None if v is None or (isinstance(v, float) and math.isnan(v)) else round(ms_to_kmh(v), 6)


def modes_table(basis: ModalBasis) -> pd.DataFrame:
    """Mode number, frequency [Hz], circular frequency [rad/s], damping [%]."""
    return pd.DataFrame(
        {
            "mode": np.arange(1, basis.n_modes + 1),
            "frequency_hz": basis.frequencies,
            "omega_rad_s": basis.omega,
            "damping_percent": 100.0 * basis.damping,
        }
    )


def mode_shapes_table(basis: ModalBasis, per_span: int = 20) -> pd.DataFrame:
    """Mass-normalised mode shapes at deck points [kg^-1/2], one column per mode."""
    b = basis.bridge
    s = b.support_positions
    x = np.unique(
        np.concatenate([np.linspace(s[i], s[i + 1], per_span + 1) for i in range(b.n_spans)])
    )
    phi = basis.shape(x)
    data: dict[str, Any] = {"x_m": x}
    for j in range(basis.n_modes):
        data[f"mode_{j + 1}"] = phi[:, j]
    return pd.DataFrame(data)


def checks_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """One row per check; value and limit in mm for deflections, m/s² for acceleration."""
    rows = []
    for c in result.checks:
        scale, unit = (1e3, "mm") if c.unit == "m" else (1.0, c.unit)
        rows.append(
            {
                "check": c.name,
                "key": c.key,
                "role": c.role,
                "span": c.span,
                "value": c.value * scale,
                "limit": c.limit * scale,
                "unit": unit,
                "utilisation": c.utilisation,
                "result": "PASS" if c.passed else "FAIL",
                "train": c.train,
                "speed_kmh": _speed(c.speed),
                "position_m": c.position,
                "clause": c.clause,
                "provisional": c.provisional,
                "note": c.note,
                "data_status": c.status,
            }
        )
    return pd.DataFrame(rows)


def envelope_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """Per train and speed run: largest deck acceleration [m/s²] and displacement [mm], and
    the largest sagging moment [kN m] and shear [kN] over the deck where computed."""
    f = result.sweep.to_frame()
    table = pd.DataFrame(
        {
            "train": f["train"],
            "speed_kmh": f["speed_ms"] * 3.6,
            "refined": f["refined"],
            "max_deck_acceleration_ms2": f["max_deck_acceleration_ms2"],
            "x_acceleration_m": f["x_acceleration_m"],
            "max_deck_displacement_mm": f["max_deck_displacement_m"] * 1e3,
            "x_displacement_m": f["x_displacement_m"],
        }
    )
    if "max_moment_Nm" in f:
        table["max_moment_knm"] = f["max_moment_Nm"] * 1e-3
        table["max_shear_kn"] = f["max_shear_N"] * 1e-3
    return table


def variants_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """The nominal bridge and each mass/stiffness variant: factors, added mass [kg/m], first
    frequency [Hz], verdict and largest utilisation (empty without variants)."""
    return pd.DataFrame(
        [
            {
                "variant": o.variant.name,
                "mass_factor": o.variant.mass_factor,
                "added_mass_kg_m": o.variant.added_mass,
                "stiffness_factor": o.variant.stiffness_factor,
                "source": o.variant.source,
                "f1_hz": o.f1,
                "result": "PASS" if o.passed else "FAIL",
                "max_utilisation": o.max_utilisation,
                "governing_check": o.governing_check,
            }
            for o in result.variants
        ]
    )


def span_peaks_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """Each span's largest deck acceleration [m/s²] and displacement [mm], with the
    governing train, speed and position (the acceleration against its limit)."""
    rows = []
    for p in result.span_peaks:
        scale, unit = (1e3, "mm") if p.unit == "m" else (1.0, p.unit)
        rows.append(
            {
                "span": p.span,
                "quantity": p.quantity,
                "value": p.value * scale,
                "limit": None if p.limit is None else p.limit * scale,
                "unit": unit,
                "utilisation": p.utilisation,
                "train": p.train,
                "speed_kmh": _speed(p.speed),
                "position_m": p.position,
                "clause": p.clause,
                "data_status": p.status,
                "variant": p.variant,
            }
        )
    return pd.DataFrame(rows)


def design_load_effects_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """Design moments [kN m] and shears [kN] per span and effect (EN 1991-2 6.4.6.5(3)):
    Φ·LM71 against (1 + φ'_dyn + φ''/2) × the static effect of the governing train."""
    rows = []
    for e in result.design_load_effects:
        scale, unit = (1e-3, "kN m") if e.unit == "N m" else (1e-3, "kN")
        rows.append(
            {
                "span": e.span,
                "effect": e.effect,
                "unit": unit,
                "phi_lm71": e.lm71 * scale,
                "x_lm71_m": e.lm71_position,
                "train": e.train,
                "speed_kmh": _speed(e.speed),
                "dynamic_max": e.dynamic * scale,
                "x_dynamic_m": e.position,
                "static": e.static * scale,
                "phi_dyn": e.phi_dyn,
                "phi_double_prime": e.phi_double_prime,
                "dynamic_design": e.dynamic_design * scale,
                "annex_c_real_trains": None if e.annex_c is None else e.annex_c * scale,
                "governing": e.governing,
                "design_value": e.design_value * scale,
                "clause": e.clause,
                "data_status": e.status,
                "variant": e.variant,
            }
        )
    return pd.DataFrame(rows)


def deck_envelope_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """Per train and deck point: largest acceleration and displacement over all speeds."""
    sw = result.sweep
    rows = []
    acc = np.nan_to_num(sw.max_acceleration, nan=-np.inf)
    dis = np.nan_to_num(sw.max_displacement, nan=-np.inf)
    for i, name in enumerate(sw.train_names):
        ka = np.argmax(acc[i], axis=0)
        ku = np.argmax(dis[i], axis=0)
        for p, x in enumerate(sw.x):
            rows.append(
                {
                    "train": name,
                    "x_m": x,
                    "max_deck_acceleration_ms2": acc[i, ka[p], p],
                    "speed_acceleration_kmh": sw.speeds[ka[p]] * 3.6,
                    "max_deck_displacement_mm": dis[i, ku[p], p] * 1e3,
                    "speed_displacement_kmh": sw.speeds[ku[p]] * 3.6,
                }
            )
    return pd.DataFrame(rows)


def dynamic_factors_table(result: EurocodeCheckResult) -> pd.DataFrame:
    """φ'_dyn per train with the governing speed and span."""
    return pd.DataFrame(
        [
            {
                "train": d.train,
                "phi_dyn": d.phi_dyn,
                "speed_kmh": ms_to_kmh(d.speed),
                "span": d.span,
                "static_deflection_mm": d.static_deflection * 1e3,
            }
            for d in result.dynamic_factors
        ]
    )


def check_tables(result: EurocodeCheckResult) -> dict[str, pd.DataFrame]:
    """The tables of a check by their CSV names (docs/cli.md): checks, envelope, deck
    envelope, dynamic factors, design load effects, span peaks, modes, and the variants where
    the case has them."""
    tables = {
        "checks": checks_table(result),
        "envelope": envelope_table(result),
        "deck_envelope": deck_envelope_table(result),
        "dynamic_factors": dynamic_factors_table(result),
        "design_load_effects": design_load_effects_table(result),
        "span_peaks": span_peaks_table(result),
        "modes": modes_table(result.basis),
    }
    if result.variants:
        tables["variants"] = variants_table(result)
    return tables


def decision_word(decision: DynamicAnalysisDecision) -> str:
    """The Figure 6.9 outcome as the reports show it: "yes", "no" or "undecided"."""
    return {"required": "yes", "not required": "no"}.get(decision.outcome, decision.outcome)


def decision_text(result: EurocodeCheckResult) -> str:
    """The Figure 6.9 decision in one line, with its reading and the Annex F verdict (both
    information)."""
    d = result.decision
    text = f"{decision_word(d)} — {d.reason} ({d.reading} reading)"
    if result.annex_f is not None:
        text += f"; Annex F: {result.annex_f.text}"
    return text


def annex_f_json(verdict: AnnexFVerdict | None) -> dict[str, Any] | None:
    """The EN 1991-2 Annex F verdict (information; ``docs/cli.md``), None where it does not
    apply; (v/n0) in m, mass class in t/m, ζ class as a fraction."""
    if verdict is None:
        return None
    lk = verdict.lookup

    def num(x: float) -> float | None:
        return None if math.isnan(x) else float(x)

    return {
        "required": verdict.required,
        "applicable": verdict.applicable,
        "within": verdict.within,
        "v_over_n0_m": verdict.v_over_n0,
        "v_over_n0_lim_m": lk.value,
        "table": lk.table,
        "a_max": lk.a_max,
        "span_class_m": num(lk.span_class),
        "zeta_class": num(lk.zeta_class),
        "mass_class_t_per_m": None if math.isnan(lk.mass_class) else lk.mass_class / 1e3,
        "user_cell": lk.user_cell,
        "conditions": [
            {"name": c.name, "holds": c.holds, "text": c.text} for c in verdict.conditions
        ],
        "text": verdict.text,
        "provenance": verdict.provenance,
    }


def _envelope_records(frame: pd.DataFrame) -> list[dict[str, Any]]:
    """The sweep's rows (:meth:`SweepResult.to_frame`) as the JSON's ``envelope`` records: SI
    values, speeds in km/h (the columns read once as Python values, not row by row)."""
    c = {name: frame[name].tolist() for name in frame.columns}
    forces = "max_moment_Nm" in c
    rows = []
    for n in range(len(frame)):
        row: dict[str, Any] = {
            "train": str(c["train"][n]),
            "speed_kmh": round(c["speed_ms"][n] * 3.6, 6),
            "max_deck_acceleration": c["max_deck_acceleration_ms2"][n],
            "max_deck_displacement": c["max_deck_displacement_m"][n],
            "x_acceleration_m": c["x_acceleration_m"][n],
            "x_displacement_m": c["x_displacement_m"][n],
            "refined": bool(c["refined"][n]),
        }
        if forces:
            row["max_moment_Nm"] = c["max_moment_Nm"][n]
            row["max_shear_N"] = c["max_shear_N"][n]
        rows.append(row)
    return rows


def result_json(result: EurocodeCheckResult) -> dict[str, Any]:
    """Machine-readable results (documented in ``docs/cli.md``); values in SI, speeds in km/h."""
    sw = result.sweep
    frame = sw.to_frame()
    inp = result.input
    return {
        "frequencies_hz": [float(f) for f in result.basis.frequencies],
        "damping_ratio": [float(z) for z in result.basis.damping],
        "all_passed": result.passed,
        "checks": [
            {
                "key": c.key,
                "name": c.name,
                "role": c.role,
                "clause": c.clause,
                "value": c.value,
                "limit": c.limit,
                "unit": c.unit,
                "utilisation": c.utilisation,
                "passed": c.passed,
                "provisional": c.provisional,
                "data_status": c.status,
                "governing": {
                    "train": c.train,
                    "speed_kmh": _speed(c.speed),
                    "position_m": c.position,
                    "span": c.span,
                },
                "note": c.note,
            }
            for c in result.checks
        ],
        "envelope": _envelope_records(frame),
        "design_load_effects": [e.to_dict() for e in result.design_load_effects],
        "variants": [o.to_dict() for o in result.variants],
        "span_peaks": [{**p.to_dict(), "speed_kmh": _speed(p.speed)} for p in result.span_peaks],
        "dynamic_factors": [
            {
                "train": d.train,
                "phi_dyn": d.phi_dyn,
                "speed_kmh": ms_to_kmh(d.speed),
                "span": d.span,
            }
            for d in result.dynamic_factors
        ],
        "dynamic_analysis_required": {
            "required": result.decision.required,
            "reason": result.decision.reason,
            "clause": result.decision.clause,
            "outcome": result.decision.outcome,
            "reading": result.decision.reading,
            "path": list(result.decision.path),
            "torsion_modes": result.decision.torsion_modes,
            "conditions": result.decision.conditions,
        },
        "annex_f": annex_f_json(result.annex_f),
        "frequency_limits": [
            {
                "span": f.span,
                "L_m": f.L,
                "n0_hz": f.n0,
                "n0_lower_hz": f.n0_lower,
                "n0_upper_hz": f.n0_upper,
                "within": f.within,
            }
            for f in result.frequency_limits
        ],
        "Phi": result.Phi,
        "L_phi_m": result.L_phi,
        "line_speed_kmh": ms_to_kmh(inp.line_speed),
        "track": inp.track,
        "warnings": list(result.warnings),
    }


def _csv_column(column: pd.Series) -> list[str]:
    """A column's cells as ``DataFrame.to_csv(float_format="%.6g")`` writes them: floats to 6
    significant digits, a missing value empty, anything else as ``str``."""
    values = column.tolist()
    if isinstance(column.dtype, np.dtype) and column.dtype.kind == "f":
        return ["" if v != v else format(v, ".6g") for v in values]
    if isinstance(column.dtype, np.dtype) and column.dtype.kind in "iub":
        return [str(v) for v in values]
    missing = pd.isna(column).tolist()
    return ["" if m else str(v) for v, m in zip(values, missing, strict=True)]


def export_csv(tables: dict[str, pd.DataFrame], directory: str | Path) -> list[Path]:
    """Write each table to ``DIR/<name>.csv`` (6 significant digits); return the paths.

    The cells are those of ``DataFrame.to_csv(index=False, float_format="%.6g")`` (tested
    byte for byte), written by the csv module a column at a time: pandas formats each float
    through Python calls of its own, about 1.7 times as long for the tables of the benchmark
    case of docs/performance.md (``benchmarks/bench_cli_outputs.py``)."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    out = []
    for name, df in tables.items():
        p = d / f"{name}.csv"
        with p.open("w", encoding="utf-8", newline="") as fh:
            writer = csv.writer(fh, lineterminator=os.linesep)
            writer.writerow([str(c) for c in df.columns])
            columns = (_csv_column(df.iloc[:, j]) for j in range(df.shape[1]))  # names may repeat
            writer.writerows(zip(*columns, strict=True))
        out.append(p)
    return out
