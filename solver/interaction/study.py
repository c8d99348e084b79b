"""Interaction studies: speeds × track-profile realisations for one bridge (report 3.1).

For one bridge, the critical HSLM train and a speed range, every realisation of each track
quality is run over the bridge, and over the two reference cases of the report:

- ``"bridge"``: the bridge with the irregular profile (the case itself);
- ``"plain track"``: the same passage and profile on plain track without the bridge,
  evaluated over the same window (the bridge's contribution is the difference);
- ``"smooth"``: the bridge with a smooth rail (the irregularities' contribution).

Each passage gives :class:`PassageIndices` (running safety, comfort and the deck); the
study keeps every passage in a table and derives the envelope (maximum over the
realisations) and statistics per speed. Passages run on local processes.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import numpy.typing as npt
import pandas as pd

from solver.eurocode.checks import CheckResult
from solver.eurocode.en1990_a2 import b_v
from solver.executors import LocalExecutor, usable_cores
from solver.interaction.indices import (
    CAR_BODY_ACCELERATION,
    CONTACT_LOSS,
    CONTACT_LOSS_LIMIT,
    DELTA_Q_FILTERED,
    DELTA_Q_LIMIT_FILTERED,
    DELTA_Q_LIMIT_UNFILTERED,
    DELTA_Q_UNFILTERED,
    CarBodyAcceleration,
    RunningSafetyIndices,
    TimeWindow,
    extraction_window,
    lowpass,
    running_safety_indices,
)
from solver.interaction.irregularity import (
    GERMAN_LOW,
    LOWER_QUALITY,
    GermanPSD,
    Profile,
    TrackQuality,
    realisations,
)
from solver.interaction.passage import (
    InteractionResult,
    InteractionSettings,
    ReducedStructure,
    passage_end,
    reduce_structure,
    simulate,
)
from solver.interaction.settings import (
    APPROACH_LENGTH,
    check_track_length,
    default_study_speeds,
    default_track_length,
    minimum_track_length,
)
from solver.interaction.track import BallastedTrack, SlabTrack, build_structure
from solver.interaction.vehicle import VehicleModel, hslm_a_vehicle
from solver.model.bridge import Bridge
from solver.units import kmh_to_ms, ms_to_kmh

__all__ = [
    "APPROACH_LENGTH",
    "CASES",
    "InteractionStudy",
    "InteractionStudyResult",
    "PassageIndices",
    "PassageWindows",
    "bridge_model",
    "check_track_length",
    "default_study_speeds",
    "default_track_length",
    "minimum_track_length",
    "passage_indices",
    "passage_running_safety",
    "passage_windows",
    "plain_track_model",
    "profile_target",
    "run_interaction_study",
    "run_passage",
]

log = logging.getLogger(__name__)
FloatArray = npt.NDArray[np.float64]
ProgressCallback = Callable[[int, int], None]

CASES = ("bridge", "plain track", "smooth")
CONVERGED_CONTACT_LOSS_STEP = 0.01875
"""Step length at which the full-train contact-loss duration is within 0.2 ms of the finest
step's where contact is lost (docs/interaction.md, full-train convergence table) [m]."""
DECK_FILTER_CUTOFF = 20.0  # Hz, report 2.6: deck results filtered at 20 Hz
COMFORT_DAMPING_NOTE = (
    "; vehicle damping by the element rule: the modal-ratio reading of the report's damping "
    "gives up to 19 % more car-body acceleration (docs/vehicles.md)"
)
"""The sensitivity of the car-body acceleration to the vehicle's damping definition,
measured on plain track (7–19 %, docs/vehicles.md), stated with every comfort check."""


@dataclass(frozen=True)
class PassageIndices:
    """Indices of one passage (KTH report 2.6, 2.7, 3.1.4), over the extraction windows of
    the central carriages.

    Attributes
    ----------
    speed : float
        Train speed [m/s].
    delta_q_filtered, delta_q_unfiltered : float
        Largest wheel unloading ΔQ/Q0, 20 Hz-filtered and unfiltered force [-].
    contact_loss_duration : float
        Longest contact loss [s].
    car_body_acceleration : float
        Largest |a| at the centre and ends of the car bodies [m/s²].
    deck_acceleration, deck_displacement : float
        Largest |a| and |w| of the deck, 20 Hz-filtered [m/s²], [m] (NaN without bridge).
    governing_carriage : int
        Carriage index of the filtered ΔQ/Q0.
    warnings : tuple of str
        From the passage.
    """

    speed: float
    delta_q_filtered: float
    delta_q_unfiltered: float
    contact_loss_duration: float
    car_body_acceleration: float
    deck_acceleration: float
    deck_displacement: float
    governing_carriage: int
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class PassageWindows:
    """The report's extraction windows of a passage (KTH report §3.1.4).

    Attributes
    ----------
    wheels : tuple of (TimeWindow or None), length n_wheels
        Window of each wheel: its carriage's; None for wheels of carriages not evaluated.
    bodies : tuple of (TimeWindow or None), length n_carriages
        Window of each car body.
    wheel_carriage : tuple of int, length n_wheels
        Carriage index of each evaluated wheel, -1 for the others.
    """

    wheels: tuple[TimeWindow | None, ...]
    bodies: tuple[TimeWindow | None, ...]
    wheel_carriage: tuple[int, ...]


def passage_windows(
    result: InteractionResult,
    window_start: float,
    window_end: float,
    kinds: Sequence[str] = ("central",),
) -> PassageWindows:
    """Extraction windows of the carriages of ``kinds`` (all carriages when the train has
    none of them) over the track positions ``window_start``–``window_end`` [m]."""
    veh = result.vehicle
    cars = [i for i, c in enumerate(veh.carriages) if c.kind in kinds] or list(
        range(len(veh.carriages))
    )
    x0 = float(result.x_front[0] - result.speed * result.t[0])
    windows: list[TimeWindow | None] = [None] * veh.n_wheels
    body_windows: list[TimeWindow | None] = [None] * len(veh.carriages)
    wheel_car = [-1] * veh.n_wheels
    offs = veh.wheel_offsets
    for i in cars:
        c = veh.carriages[i]
        w = extraction_window(
            result.speed,
            x0,
            float(offs[min(c.wheel_indices)]),
            float(offs[max(c.wheel_indices)]),
            c.length,
            window_start,
            window_end,
        )
        body_windows[i] = w
        for j in c.wheel_indices:
            windows[j] = w
            wheel_car[j] = i
    return PassageWindows(tuple(windows), tuple(body_windows), tuple(wheel_car))


def passage_running_safety(
    result: InteractionResult,
    window_start: float,
    window_end: float,
    kinds: Sequence[str] = ("central",),
) -> RunningSafetyIndices:
    """Running-safety and comfort indices of a passage over :func:`passage_windows`, with
    the per-wheel and per-car-body values."""
    win = passage_windows(result, window_start, window_end, kinds)
    ba = result.body_acceleration
    return running_safety_indices(
        result.wheel_forces,
        result.static_wheel_loads,
        result.t,
        result.dt,
        win.wheels,
        wheel_carriage=win.wheel_carriage,
        car_body=CarBodyAcceleration(ba[:, 0], ba[:, 1], ba[:, 2]),
        body_windows=win.bodies,
    )


def passage_indices(
    result: InteractionResult,
    window_start: float,
    window_end: float,
    kinds: Sequence[str] = ("central",),
) -> PassageIndices:
    """Indices of a passage over the report's extraction windows.

    Parameters
    ----------
    result : InteractionResult
    window_start, window_end : float
        Track positions of the bridge ends [m] (the same on plain track).
    kinds : sequence of str
        Carriage kinds evaluated (the report: the central articulated carriages); all
        carriages when the train has none of these kinds.
    """
    idx = passage_running_safety(result, window_start, window_end, kinds)
    if result.deck_acceleration.shape[0]:
        da = float(np.max(np.abs(lowpass(result.deck_acceleration, result.dt, DECK_FILTER_CUTOFF))))
        du = float(np.max(np.abs(lowpass(result.deck_displacement, result.dt, DECK_FILTER_CUTOFF))))
    else:
        da = du = math.nan
    gov = idx.at_delta_q_filtered.carriage
    warnings = tuple(result.warnings) + idx.warnings
    step = result.speed * result.dt
    if idx.contact_loss_duration > 0 and step > CONVERGED_CONTACT_LOSS_STEP * (1 + 1e-9):
        warnings += (
            f"contact was lost ({idx.contact_loss_duration * 1e3:.1f} ms): at step_length = "
            f"{step:g} m the contact-loss duration may be underestimated (by up to 0.5 ms in "
            "the convergence study, docs/interaction.md); rerun with step_length = "
            f"{CONVERGED_CONTACT_LOSS_STEP:g} m or refine_contact_loss",
        )
    return PassageIndices(
        speed=result.speed,
        delta_q_filtered=idx.delta_q_filtered,
        delta_q_unfiltered=idx.delta_q_unfiltered,
        contact_loss_duration=idx.contact_loss_duration,
        car_body_acceleration=float(idx.car_body_acceleration or 0.0),
        deck_acceleration=da,
        deck_displacement=du,
        governing_carriage=-1 if gov is None else int(gov),
        warnings=warnings,
    )


@dataclass(frozen=True)
class InteractionStudy:
    """An interaction study of one bridge.

    Parameters
    ----------
    bridge : Bridge
        The bridge (its mass includes the track, as for the moving-force check).
    train : int or VehicleModel
        HSLM-A number of the critical train (1..10), or a vehicle.
    speeds : tuple of float
        Train speeds [m/s]; default 148–400 km/h (:func:`default_study_speeds`).
    qualities : tuple of TrackQuality
        Track qualities, each with ``n_realisations`` profiles.
    n_realisations : int
        Profiles per quality (the report: 24).
    seed : int
        Master seed of the profiles (reported with each profile's own seed).
    psd : GermanPSD
        Irregularity spectrum.
    track : SlabTrack or BallastedTrack
        The track.
    track_length : float, optional
        Modelled track length [m]; default :func:`default_track_length` (the report: 400 m,
        500 m for three spans, at least 150 m of approach track on each side).
    settings : InteractionSettings
        Time step, modes, contact.
    references : bool
        Also run the plain-track and smooth-rail reference cases.
    workers : int
        Local processes (0: all cores).
    """

    bridge: Bridge
    train: int | VehicleModel = 1
    speeds: tuple[float, ...] = field(default_factory=default_study_speeds)
    qualities: tuple[TrackQuality, ...] = (LOWER_QUALITY,)
    n_realisations: int = 24
    seed: int = 2017
    psd: GermanPSD = GERMAN_LOW
    track: SlabTrack | BallastedTrack = field(default_factory=SlabTrack)
    track_length: float | None = None
    settings: InteractionSettings = field(default_factory=InteractionSettings)
    references: bool = True
    workers: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        if not self.speeds:
            raise ValueError("study.speeds = (): expected at least one speed [m/s]")
        for i, v in enumerate(self.speeds):
            if not (v > 0 and math.isfinite(v)):
                raise ValueError(f"study.speeds[{i}] = {v!r}: expected a positive speed [m/s]")
        if isinstance(self.train, int) and not 1 <= self.train <= 10:
            raise ValueError(f"study.train = {self.train!r}: expected an HSLM-A number 1..10")
        if self.n_realisations < 1:
            raise ValueError(
                f"study.n_realisations = {self.n_realisations!r}: expected an integer >= 1"
            )
        if self.track_length is None:
            object.__setattr__(self, "track_length", default_track_length(self.bridge))
        check_track_length(self.bridge, self.length, "study.track_length")

    @property
    def length(self) -> float:
        """The modelled track length [m]."""
        assert self.track_length is not None  # set in __post_init__
        return float(self.track_length)

    def vehicle(self) -> VehicleModel:
        """The train as a multibody vehicle."""
        return hslm_a_vehicle(self.train) if isinstance(self.train, int) else self.train


def profile_target(bridge: Bridge, x_bridge: float) -> float:
    """Where the profile's largest deviation is placed: mid-span of the only span, of the
    first of two, of the middle of three (report 3.1.3) [m, track coordinate]."""
    spans = bridge.span_lengths
    i = {1: 0, 2: 0}.get(len(spans), len(spans) // 2)
    return float(x_bridge + np.sum(spans[:i]) + spans[i] / 2)


@dataclass(frozen=True, eq=False)
class InteractionStudyResult:
    """Every passage of a study and its envelopes.

    Attributes
    ----------
    study : InteractionStudy
    passages : pandas.DataFrame
        One row per passage: ``case``, ``quality``, ``realisation``, ``seed``,
        ``speed_kmh`` and the :class:`PassageIndices` fields (SI units, speed in km/h).
    seeds : dict
        Quality name → the seed of each realisation.
    elapsed : float
        Wall-clock time [s].
    """

    study: InteractionStudy
    passages: pd.DataFrame
    seeds: dict[str, tuple[int | None, ...]]
    elapsed: float

    INDICES = (
        "delta_q_filtered",
        "delta_q_unfiltered",
        "contact_loss_duration",
        "car_body_acceleration",
        "deck_acceleration",
        "deck_displacement",
    )

    def envelope(self, case: str = "bridge") -> pd.DataFrame:
        """Maximum over the realisations per quality and speed (one row per speed)."""
        df = self.passages[self.passages["case"] == case]
        return df.groupby(["quality", "speed_kmh"])[list(self.INDICES)].max().reset_index()

    def statistics(self, case: str = "bridge") -> pd.DataFrame:
        """Mean, standard deviation and maximum over the realisations per speed."""
        df = self.passages[self.passages["case"] == case]
        g = df.groupby(["quality", "speed_kmh"])[list(self.INDICES)]
        return g.agg(["mean", "std", "max"]).reset_index()

    def checks(
        self, comfort_level: str = "very good", max_speed: float | None = None
    ) -> list[CheckResult]:
        """The envelope of the bridge case against the running-safety and comfort limits.

        Maximum over realisations, qualities and the speeds up to ``max_speed`` [m/s]
        (default all; the report uses 1.2 × the line speed): filtered ΔQ/Q0 ≤ 0.6,
        contact loss ≤ 15 ms, car-body acceleration ≤ the comfort level, and the
        unfiltered ΔQ/Q0 ≤ 0.8 as a comparison.
        """
        df = self.passages[self.passages["case"] == "bridge"]
        if max_speed is not None:
            df = df[df["speed_kmh"] <= ms_to_kmh(max_speed) + 1e-9]
        train = self.study.vehicle().name
        out: list[CheckResult] = []
        for kind, limit, unit in (
            (DELTA_Q_FILTERED, DELTA_Q_LIMIT_FILTERED, "-"),
            (CONTACT_LOSS, CONTACT_LOSS_LIMIT, "s"),
            (CAR_BODY_ACCELERATION, b_v(comfort_level), "m/s²"),
            (DELTA_Q_UNFILTERED, DELTA_Q_LIMIT_UNFILTERED, "-"),
        ):
            if df.empty:
                continue
            col = kind.key
            row = df.iloc[int(np.argmax(df[col].to_numpy()))]
            out.append(
                CheckResult.of(
                    kind,
                    float(row[col]),
                    limit,
                    unit,
                    train=train,
                    speed=kmh_to_ms(float(row["speed_kmh"])),
                    note=f"maximum over {self.study.n_realisations} realisations "
                    f"({row['quality']} quality, seed {row['seed']}), central carriages"
                    + (COMFORT_DAMPING_NOTE if kind is CAR_BODY_ACCELERATION else ""),
                )
            )
        return out

    def records(self) -> list[dict[str, object]]:
        """Envelope per case, quality and speed as JSON-ready records."""
        out: list[dict[str, object]] = []
        for case in sorted(set(self.passages["case"])):
            for r in self.envelope(case).to_dict("records"):
                out.append({"case": case, **{str(k): _plain(v) for k, v in r.items()}})
        return out


def _plain(v: object) -> object:
    if isinstance(v, float | np.floating):
        f = float(v)
        return None if math.isnan(f) else f
    if isinstance(v, np.integer):
        return int(v)
    return v


# ------------------------------------------------------------------ worker side


@lru_cache(maxsize=4)
def bridge_model(
    bridge: Bridge,
    track: SlabTrack | BallastedTrack,
    track_length: float,
    f_cut: float,
    residual_flexibility: bool,
) -> ReducedStructure:
    """The reduced track + bridge model of a study (cached: once per worker and bridge)."""
    s = build_structure(bridge, track, track_length=track_length)
    return reduce_structure(s, f_cut, residual_flexibility)


@lru_cache(maxsize=4)
def plain_track_model(track: SlabTrack | BallastedTrack, track_length: float) -> ReducedStructure:
    """The reduced plain-track model of the reference case (cached)."""
    return reduce_structure(build_structure(None, track, track_length=track_length))


def _models(study: InteractionStudy) -> tuple[ReducedStructure, ReducedStructure | None]:
    st = study.settings
    red = bridge_model(study.bridge, study.track, study.length, st.f_cut, st.residual_flexibility)
    plain = plain_track_model(study.track, study.length) if study.references else None
    return red, plain


def run_passage(
    model: ReducedStructure,
    vehicle: VehicleModel,
    speed: float,
    profile: Profile | None,
    settings: InteractionSettings,
    window: tuple[float, float],
) -> tuple[PassageIndices, float]:
    """One passage of a study and its indices over the bridge window ``(x0, x1)`` [m].

    With ``settings.refine_contact_loss``, a passage that loses contact inside the windows
    is run again with half the step (at most down to the converged 0.01875 m); returns the
    indices and the step length used [m].
    """
    x0, x1 = window
    x_end = passage_end(vehicle, x1, speed)
    res = simulate(model, vehicle, speed, profile, settings, x_front_end=x_end)
    ind = passage_indices(res, x0, x1)
    step = settings.step_length
    if (
        settings.refine_contact_loss
        and ind.contact_loss_duration > 0
        and step > CONVERGED_CONTACT_LOSS_STEP * (1 + 1e-9)
    ):
        step = max(step / 2, CONVERGED_CONTACT_LOSS_STEP)
        fine = dataclasses.replace(settings, step_length=step)
        res = simulate(model, vehicle, speed, profile, fine, x_front_end=x_end)
        ind = passage_indices(res, x0, x1)
    return ind, step


def _run_speed(
    study: InteractionStudy, speed: float, jobs: list[tuple[str, str, int, Profile | None]]
) -> list[dict[str, object]]:
    red, plain = _models(study)
    veh = study.vehicle()
    s = red.structure
    xb0 = s.x_bridge
    xb1 = xb0 + study.bridge.length
    rows: list[dict[str, object]] = []
    for case, quality, j, prof in jobs:
        model = plain if case == "plain track" else red
        assert model is not None
        ind, step = run_passage(model, veh, speed, prof, study.settings, (xb0, xb1))
        rows.append(
            {
                "case": case,
                "quality": quality,
                "realisation": j,
                "seed": "" if prof is None or prof.seed is None else str(prof.seed),
                "speed_kmh": round(ms_to_kmh(speed), 6),
                **{k: getattr(ind, k) for k in InteractionStudyResult.INDICES},
                "governing_carriage": ind.governing_carriage,
                "step_length_m": step,
                "warnings": "; ".join(ind.warnings),
            }
        )
    return rows


def _run_task(
    task: tuple[InteractionStudy, float, list[tuple[str, str, int, Profile | None]]],
) -> list[dict[str, object]]:
    return _run_speed(*task)


def run_interaction_study(
    study: InteractionStudy, progress: ProgressCallback | None = None
) -> InteractionStudyResult:
    """Run every passage of ``study`` (local processes) and collect the indices."""
    import time

    t0 = time.perf_counter()
    red, _ = _models(study)  # the bridge position, for the profiles; workers build their own
    s = red.structure
    target = profile_target(study.bridge, s.x_bridge)
    profiles: dict[str, tuple[Profile, ...]] = {}
    for q in study.qualities:
        profiles[q.name] = realisations(
            study.psd,
            q,
            study.n_realisations,
            study.seed,
            x_target=target,
            cut_length=study.length,
        )
    jobs: list[tuple[str, str, int, Profile | None]] = []
    for q in study.qualities:
        for j, p in enumerate(profiles[q.name]):
            jobs.append(("bridge", q.name, j, p))
            if study.references:
                jobs.append(("plain track", q.name, j, p))
    if study.references:
        jobs.append(("smooth", "smooth", 0, None))
    total = len(jobs) * len(study.speeds)
    workers = study.workers or usable_cores()
    rows: list[dict[str, object]] = []
    done = 0
    if progress:
        # at the start as well: a progress bar then counts from here (the first passages
        # also compile the kernel on the first run after installing)
        progress(0, total)
    if workers == 1:
        for v in study.speeds:
            rows += _run_speed(study, v, jobs)
            done += len(jobs)
            if progress:
                progress(done, total)
    else:
        # one task per speed and a share of the jobs: each worker factorises once per speed
        # (the processes start clean, single-threaded BLAS: solver.executors.LocalExecutor)
        chunks = max(1, min(len(jobs), math.ceil(workers * 2 / len(study.speeds))))
        parts = [jobs[i::chunks] for i in range(chunks)]
        tasks = [(study, v, part) for v in study.speeds for part in parts]
        with LocalExecutor(workers) as pool:
            for task, out in pool.map_unordered(_run_task, tasks):
                rows += out
                done += len(task[2])
                if progress:
                    progress(done, total)
    df = pd.DataFrame(rows).sort_values(["case", "quality", "speed_kmh", "realisation"])
    seeds = {k: tuple(p.seed for p in v) for k, v in profiles.items()}
    return InteractionStudyResult(study, df.reset_index(drop=True), seeds, time.perf_counter() - t0)
