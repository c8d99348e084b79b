"""What one case computes, on whatever worker runs it: the sizing, the moving-force check and
the interaction passage of a case, as a row of the results table (:func:`execute_case`; an
error becomes the row's ``error``).
"""

from __future__ import annotations

import logging
import math
import os
import socket
import time
import traceback
from collections.abc import Callable, Iterable
from datetime import UTC, datetime
from functools import lru_cache

from solver._threads import one_thread
from solver.eurocode.checks import (
    COMFORT_HSLM,
    COMFORT_LM71,
    DECK_ACCELERATION,
    DEFLECTION_L600,
    CheckResult,
)
from solver.interaction.irregularity import (
    GermanPSD,
    Profile,
    TrackQuality,
    realisation,
)
from solver.interaction.study import (
    bridge_model,
    plain_track_model,
    profile_target,
    run_passage,
)
from solver.interaction.vehicle import VehicleModel, hslm_a_vehicle
from solver.moving_force.check import run_eurocode_check
from solver.studies.parametric.cases import StudyCase
from solver.studies.parametric.definition import EurocodeOptions, InteractionOptions
from solver.studies.sizing import size_section
from solver.studies.store import STATUS_DONE, STATUS_FAILED
from solver.units import ms_to_kmh

__all__ = ["crashed_case", "execute_case"]

log = logging.getLogger(__name__)


def _check_columns(prefix: str, checks: Iterable[CheckResult]) -> dict[str, object]:
    """The governing check of a name as value / limit / utilisation / speed columns."""
    checks = list(checks)
    if not checks:
        return {}
    c = max(checks, key=lambda r: r.utilisation)
    return {
        prefix: c.value,
        f"{prefix}_limit": c.limit,
        f"{prefix}_utilisation": c.utilisation,
        f"{prefix}_speed_kmh": math.nan if c.speed is None else ms_to_kmh(c.speed),
        f"{prefix}_span": c.span if c.span is not None else -1,
    }


CHECK_COLUMN_PREFIX = {
    DECK_ACCELERATION.key: "deck_acceleration",
    COMFORT_HSLM.key: "comfort_deflection",
    COMFORT_LM71.key: "lm71_comfort_deflection",
    DEFLECTION_L600.key: "l600_deflection",
}
"""Column prefix of each moving-force check in the results table (check key → prefix)."""


def _run_eurocode(case: StudyCase) -> dict[str, object]:
    opt: EurocodeOptions = case.options
    bridge = case.bridge()
    train = str(case.param["train"])
    res = run_eurocode_check(opt.check_input(bridge, [train], case.variant.track))
    out: dict[str, object] = {"n0_hz": float(res.basis.frequencies[0])}
    for key, prefix in CHECK_COLUMN_PREFIX.items():
        out.update(_check_columns(prefix, [c for c in res.checks if c.key == key]))
    gov = max(res.checks, key=lambda c: c.utilisation)
    out.update(
        governing_check=gov.name,
        governing_key=gov.key,
        governing_utilisation=gov.utilisation,
        passed=res.passed,
        provisional=any(c.provisional for c in res.checks),
        phi_dyn=res.dynamic_factors[0].phi_dyn,
        warnings="; ".join(res.warnings),
    )
    return out


def _run_sizing(case: StudyCase) -> dict[str, object]:
    sizing, eurocode = case.options
    v = case.variant
    inp = eurocode.check_input(v.bridge(1.0), eurocode.trains, v.track)
    res = size_section(v.bridge, inp, sizing)
    band = res.frequency_band
    out: dict[str, object] = {
        "sized_height_m": res.height,
        "n0_hz": res.n0,
        "n0_lower_hz": math.nan if band.n0_lower is None else band.n0_lower,
        "n0_upper_hz": math.nan if band.n0_upper is None else band.n0_upper,
        "n0_in_band": "" if band.within is None else ("yes" if band.within else "no"),
        "search": res.search,
        "governing_check": res.governing.name,
        "governing_key": res.governing.key,
        "governing_utilisation": res.governing.utilisation,
        "governing_train": res.governing.train or "",
        "governing_speed_kmh": math.nan
        if res.governing.speed is None
        else ms_to_kmh(res.governing.speed),
    }
    for key, prefix in CHECK_COLUMN_PREFIX.items():
        out.update(_check_columns(prefix, [c for c in res.checks if c.key == key]))
    out.update(
        shallower_height_m=res.shallower.height,
        shallower_utilisation=res.shallower.utilisation,
        shallower_passed=res.shallower.passed,
        shallower_governing=res.shallower.governing,
        evaluations=len(res.history),
        warnings="; ".join(res.warnings),
    )
    return out


@lru_cache(maxsize=16)
def _vehicle(number: int) -> VehicleModel:
    return hslm_a_vehicle(number)


@lru_cache(maxsize=512)
def _profile(
    psd: GermanPSD, quality: TrackQuality, seed: int, j: int, x_target: float, length: float
) -> Profile:
    """Realisation ``j`` of the study seed (cached: a worker reuses it at every speed)."""
    return realisation(psd, quality, seed, j, x_target=x_target, cut_length=length)


def _run_interaction(case: StudyCase) -> dict[str, object]:
    opt: InteractionOptions = case.options
    p = case.param
    bridge = case.bridge()
    track = opt.track_for(case.variant)
    length = opt.length_for(bridge)
    st = opt.settings
    red = bridge_model(bridge, track, length, st.f_cut, st.residual_flexibility)
    veh = _vehicle(int(str(p["train"]).removeprefix("HSLM-A")))
    xb0 = red.structure.x_bridge
    xb1 = xb0 + bridge.length
    prof: Profile | None = None
    if p["reference"] != "smooth":
        quality = next(q for q in opt.qualities if q.name == p["quality"])
        target = profile_target(bridge, xb0)
        prof = _profile(opt.psd, quality, opt.seed, int(p["realisation"]), target, length)  # type: ignore[call-overload]
    model = plain_track_model(track, length) if p["reference"] == "plain track" else red
    speed = float(p["speed"])  # type: ignore[arg-type]
    ind, step = run_passage(model, veh, speed, prof, st, (xb0, xb1))
    return {
        "step_length_m": step,
        "profile_seed": "" if prof is None or prof.seed is None else str(prof.seed),
        "delta_q_filtered": ind.delta_q_filtered,
        "delta_q_unfiltered": ind.delta_q_unfiltered,
        "contact_loss_duration": ind.contact_loss_duration,
        "car_body_acceleration": ind.car_body_acceleration,
        "deck_acceleration": ind.deck_acceleration,
        "deck_displacement": ind.deck_displacement,
        "governing_carriage": ind.governing_carriage,
        "warnings": "; ".join(ind.warnings),
    }


_RUNNERS: dict[str, Callable[[StudyCase], dict[str, object]]] = {
    "sizing": _run_sizing,
    "eurocode": _run_eurocode,
    "interaction": _run_interaction,
}


def case_columns(case: StudyCase) -> dict[str, object]:
    """The parameter columns of a case's row."""
    v = case.variant
    p = case.param
    speed = p.get("speed")
    real = p.get("realisation")
    return {
        "case_id": case.id,
        "stage": case.stage,
        "bridge_id": v.id,
        "bridge": v.describe(case.height),
        "kind": v.kind,
        "span_m": v.span,
        "n_spans": v.n_spans,
        "height_m": math.nan if case.height is None else case.height,
        "tracks": v.tracks,
        "track": v.track,
        "train": str(p.get("train", "")),
        "speed_kmh": math.nan if speed is None else round(ms_to_kmh(float(speed)), 6),  # type: ignore[arg-type]
        "reference": str(p.get("reference", "")),
        "quality": str(p.get("quality", "")),
        "realisation": -1 if real is None else int(real),  # type: ignore[call-overload]
    }


def execute_case(case: StudyCase) -> dict[str, object]:
    """Run one case and return its row; an error becomes the row's ``error`` (never raises).

    Every case runs on one thread (the executor runs cases side by side)."""
    t0 = time.perf_counter()
    row = case_columns(case)
    try:
        with one_thread():
            row.update(_RUNNERS[case.stage](case))
        row["status"], row["error"] = STATUS_DONE, ""
    except Exception as exc:  # a failing case is recorded and does not stop the others
        row["status"] = STATUS_FAILED
        row["error"] = f"{type(exc).__name__}: {exc}"
        log.debug("case %s failed:\n%s", case.id, traceback.format_exc())
    row["elapsed_s"] = time.perf_counter() - t0
    row["finished_utc"] = datetime.now(UTC).isoformat(timespec="seconds")
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row


def crashed_case(case: StudyCase, error: str) -> dict[str, object]:
    """The row of a case whose worker process died while running it (a failed case).

    ``error`` says how the worker ended (``"worker process died: killed by SIGKILL …"``);
    the case counts as finished like any failed case, and ``retry_failed`` runs it again.
    """
    row = case_columns(case)
    row["status"], row["error"] = STATUS_FAILED, error
    row["elapsed_s"] = math.nan
    row["finished_utc"] = datetime.now(UTC).isoformat(timespec="seconds")
    row["worker"] = ""
    return row
