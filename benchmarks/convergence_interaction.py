"""Time-step convergence of the interaction solver (docs/interaction.md).

Default: one HSLM-A1 central-carriage-like 10-DOF car over the 20 m benchmark bridge on
120 m of slab track, a lower-quality profile placed on the bridge, 320 km/h; the step
length ``dx = v·dt`` is halved from 0.15 m to 0.009375 m and the indices of the passage over
the report's window are printed.

``--full-train``: the study's case instead — HSLM-A1 (all carriages) over the 20 m bridge
on 400 m of slab track, ``--profiles`` lower-quality profiles of the study (seed 2017), at
``--speeds`` [km/h] and ``--steps`` [m]; prints the maxima over the profiles per speed and
step and, per step, the largest deviation of each index from the finest step over all
speeds and profiles. Two local processes.

Run: ``python -m benchmarks.convergence_interaction [--full-train]``.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd

from solver.interaction.irregularity import (
    GERMAN_LOW,
    LOWER_QUALITY,
    Profile,
    place_on_bridge,
    realisations,
    worst_of,
)
from solver.interaction.passage import InteractionSettings, passage_end, reduce_structure, simulate
from solver.interaction.study import passage_indices, profile_target
from solver.interaction.track import SlabTrack, build_structure
from solver.interaction.vehicle import carriage_10dof, hslm_a_vehicle
from solver.model.bridge import Bridge

BRIDGE = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
INDICES = (
    "delta_q_filtered",
    "contact_loss_duration",
    "delta_q_unfiltered",
    "car_body_acceleration",
    "deck_acceleration",
)


def single_car() -> None:
    s = build_structure(BRIDGE, SlabTrack(), track_length=120.0)
    red = reduce_structure(s, 400.0)
    veh = carriage_10dof()
    prof = place_on_bridge(
        worst_of(GERMAN_LOW, LOWER_QUALITY, seed=3, n_samples=50, sample_length=400.0),
        x_target=60.0,
        cut_length=120.0,
    )
    v = 320 / 3.6
    print(
        "| step dx [m] | dt [ms] | peak Q [kN] | ΔQ/Q0 20 Hz | ΔQ/Q0 unfiltered | "
        "car body [m/s²] | deck 20 Hz [m/s²] |"
    )
    print("|---|---|---|---|---|---|---|")
    for dx in (0.15, 0.075, 0.0375, 0.01875, 0.009375):
        res = simulate(red, veh, v, prof, InteractionSettings(step_length=dx))
        ind = passage_indices(res, s.x_bridge, s.x_bridge + 20.0)
        assert not any("settling time" in w for w in ind.warnings)
        m = (res.wheel_x > 40) & (res.wheel_x < 100)
        print(
            f"| {dx:g} | {res.dt * 1e3:.3f} | {np.where(m, res.wheel_forces, 0).max() / 1e3:.1f} "
            f"| {ind.delta_q_filtered:.4f} | {ind.delta_q_unfiltered:.4f} | "
            f"{ind.car_body_acceleration:.4f} | {ind.deck_acceleration:.4f} |"
        )


_STRUCTURE = build_structure(BRIDGE, SlabTrack(), track_length=400.0)
_REDUCED = reduce_structure(_STRUCTURE, 400.0)
_TRAIN = hslm_a_vehicle(1)


def _passage(job: tuple[float, float, int, Profile]) -> dict[str, float]:
    kmh, dx, j, prof = job
    xb0 = _STRUCTURE.x_bridge
    xb1 = xb0 + BRIDGE.length
    res = simulate(
        _REDUCED,
        _TRAIN,
        kmh / 3.6,
        prof,
        InteractionSettings(step_length=dx),
        x_front_end=passage_end(_TRAIN, xb1, kmh / 3.6),
    )
    ind = passage_indices(res, xb0, xb1)
    return {"speed_kmh": kmh, "dx": dx, "profile": j, **{k: getattr(ind, k) for k in INDICES}}


def full_train(n_profiles: int, speeds: list[float], steps: list[float]) -> None:
    profiles = realisations(
        GERMAN_LOW,
        LOWER_QUALITY,
        n_profiles,
        2017,
        x_target=profile_target(BRIDGE, _STRUCTURE.x_bridge),
        cut_length=400.0,
    )
    jobs = [(v, dx, j, p) for v in speeds for dx in steps for j, p in enumerate(profiles)]
    with ProcessPoolExecutor(2) as pool:
        df = pd.DataFrame(list(pool.map(_passage, jobs)))
    cols = list(INDICES)
    print(df.groupby(["speed_kmh", "dx"])[cols].max().round(4).to_string())
    finest = df[df.dx == min(steps)].set_index(["speed_kmh", "profile"])[cols]
    for dx in sorted(steps, reverse=True):
        d = df[df.dx == dx].set_index(["speed_kmh", "profile"])[cols]
        dev = (d - finest).abs().max()
        print(f"dx = {dx:g} m, largest |deviation| from {min(steps):g} m:", dev.round(4).to_dict())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full-train", action="store_true", help="the study's case, see above")
    ap.add_argument("--profiles", type=int, default=6)
    ap.add_argument("--speeds", type=float, nargs="+", default=[148.0, 200.0, 260.0, 320.0, 400.0])
    ap.add_argument("--steps", type=float, nargs="+", default=[0.075, 0.0375, 0.01875])
    args = ap.parse_args()
    if args.full_train:
        full_train(args.profiles, args.speeds, args.steps)
    else:
        single_car()


if __name__ == "__main__":
    main()
