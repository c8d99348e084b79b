"""Benchmark of the interaction solver (issue 3, item 10).

Case: HSLM-A1 (all carriages, articulated multibody), 20 m simply supported slab bridge
(m = 15 t/m, EI = 2.4317e10 N m², 1 % damping), 400 m of slab track, a lower-quality
profile (German low-disturbance PSD, σ3–25 = 1 mm, worst of 1000, largest deviation at
mid-span), 320 km/h.

Measured in one run, side by side:

1. the product: ``simulate`` on the reduced model (bridge zone by Craig–Bampton up to
   400 Hz + residual flexibility, physical approach tracks), the model built once and
   the per-speed operator once (reported separately), the passage timed, and the fixed
   cost of each call (its time outside the compiled time loop);
2. the project's full-FE reference (``reference_simulate``: one sparse solve of the whole
   physical model per step), on the same case, and the deviations of the product from
   it (peak wheel–rail force, deck displacement and acceleration, car-body acceleration);
3. the per-step cost of the alternative we rejected for the approach tracks: one modal
   basis of the whole 400 m track + bridge up to the same cut-off, whose contact
   compliance between ~50 wheels is dense (``n_wheels² × n_modes`` per step);
4. a slice of the study (24 profiles at ``--study-speeds`` speeds, 2 local processes)
   and its extrapolation to 51 speeds (the profiles are drawn once per study, so their
   time, measured separately, is not scaled with the speeds).

Run: ``python -m benchmarks.bench_interaction [--no-reference] [--study-speeds N]``.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from unittest import mock

import numpy as np
import scipy.linalg as sla

from solver.interaction import passage
from solver.interaction.irregularity import (
    GERMAN_LOW,
    LOWER_QUALITY,
    place_on_bridge,
    realisations,
    worst_of,
)
from solver.interaction.passage import InteractionSettings, reduce_structure, simulate
from solver.interaction.reference import reference_simulate
from solver.interaction.study import InteractionStudy, profile_target, run_interaction_study
from solver.interaction.track import SlabTrack, build_structure
from solver.interaction.vehicle import hslm_a_vehicle
from solver.model.bridge import Bridge

SPEED = 320 / 3.6


def _peak_dev(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a)) / np.max(np.abs(b)) - 1.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-reference", action="store_true", help="skip the full-FE reference")
    ap.add_argument(
        "--study-speeds", type=int, default=2, help="speeds of the study slice (0: no study)"
    )
    ap.add_argument(
        "--study-steps",
        type=float,
        nargs="+",
        default=None,
        help="step lengths of the study slice [m] (default: the default step and twice it)",
    )
    ap.add_argument(
        "--calls", type=int, default=3, help="timed simulate calls of the product (default 3)"
    )
    args = ap.parse_args()
    print(
        f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"python {platform.python_version()}"
    )
    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    t0 = time.perf_counter()
    structure = build_structure(bridge, SlabTrack(), track_length=400.0)
    reduced = reduce_structure(structure, 400.0)
    t_model = time.perf_counter() - t0
    vehicle = hslm_a_vehicle(1)
    base = worst_of(GERMAN_LOW, LOWER_QUALITY, seed=2017)
    profile = place_on_bridge(base, x_target=200.0, cut_length=400.0)
    settings = InteractionSettings()
    # warm-up: numba compile/cache load, operator of this time step
    t0 = time.perf_counter()
    simulate(reduced, vehicle, SPEED, profile, settings, x_front_end=1.0)
    t_setup = time.perf_counter() - t0
    times = []
    fixed = []  # the part of each call outside the compiled time loop
    kernel = passage.run_kernel
    spent: list[float] = []

    def timed_kernel(*a: object) -> None:
        t = time.perf_counter()
        kernel(*a)
        spent.append(time.perf_counter() - t)

    for _ in range(args.calls):
        spent.clear()
        with mock.patch.object(passage, "run_kernel", timed_kernel):
            t0 = time.perf_counter()
            res = simulate(reduced, vehicle, SPEED, profile, settings)
            times.append(time.perf_counter() - t0)
        fixed.append(times[-1] - sum(spent))
    t_prod = min(times)
    print(
        f"model: {structure.n_dof} physical DOFs -> {reduced.n_dof} reduced "
        f"({len(reduced.frequencies)} bridge-zone modes ≤ 400 Hz); built in {t_model:.2f} s"
    )
    print(f"operator of the time step + compile/cache load: {t_setup:.2f} s (once per speed)")
    print(
        "fixed cost of a simulate call (outside the time loop, operator cached): "
        + ", ".join(f"{x * 1e3:.1f}" for x in fixed)
        + f" ms (best {min(fixed) * 1e3:.1f}, median {np.median(fixed) * 1e3:.1f} ms)"
    )
    print(
        f"product passage: {t_prod:.2f} s (best of {args.calls}: "
        f"{', '.join(f'{t:.2f}' for t in times)}), {res.t.size} steps of "
        f"{res.dt * 1e3:.3f} ms, {vehicle.n_wheels} wheelsets, {vehicle.n_dof} vehicle DOFs"
    )

    # alternative rejected: a global modal basis of track + bridge, dense contact coupling
    n_w = vehicle.n_wheels
    K = structure.K.toarray() if structure.n_dof < 4000 else None
    if K is not None:
        M = structure.M.toarray()
        t0 = time.perf_counter()
        w2 = sla.eigh(K, M, eigvals_only=True, subset_by_value=(-np.inf, (2 * np.pi * 400) ** 2))
        t_eig = time.perf_counter() - t0
        n_modes = len(w2)
        phi_c = np.random.default_rng(0).standard_normal((n_w, n_modes))
        d = np.random.default_rng(1).random(n_modes) + 1.0
        t0 = time.perf_counter()
        reps = 200
        for _ in range(reps):
            (phi_c / d) @ phi_c.T
        t_g = (time.perf_counter() - t0) / reps
        print(
            f"rejected alternative: {n_modes} modes of the whole track ≤ 400 Hz "
            f"(eigen-analysis {t_eig:.1f} s); the dense {n_w}×{n_w} contact compliance "
            f"alone costs {t_g * 1e6:.0f} µs per step = {t_g * res.t.size:.2f} s per passage"
        )

    if not args.no_reference:
        t0 = time.perf_counter()
        ref = reference_simulate(structure, vehicle, SPEED, profile)
        t_ref = time.perf_counter() - t0
        print(
            f"full-FE reference passage: {t_ref:.1f} s -> ratio reference/product "
            f"{t_ref / t_prod:.1f}"
        )
        for name, a, b in [
            ("peak wheel-rail force", res.wheel_forces, ref.wheel_forces),
            ("peak deck displacement", res.deck_displacement, ref.deck_displacement),
            ("peak deck acceleration", res.deck_acceleration, ref.deck_acceleration),
            ("peak car-body acceleration", res.body_acceleration, ref.body_acceleration),
        ]:
            print(
                f"  {name}: product {np.max(np.abs(a)):.5g}, reference "
                f"{np.max(np.abs(b)):.5g}, deviation {100 * _peak_dev(a, b):+.3f} %"
            )

    n = args.study_speeds
    if n < 1:
        return  # --study-speeds 0: the passage and the reference only
    speeds = tuple(np.linspace(148.0, 400.0, 51)[:: max(1, 51 // n)][:n] / 3.6)
    # the study draws its 24 profiles (each the worst of 1000 samples) once, before the
    # speeds: time that separately, so that only the per-speed part is scaled to 51 speeds
    t0 = time.perf_counter()
    realisations(
        GERMAN_LOW,
        LOWER_QUALITY,
        24,
        InteractionStudy(bridge, train=1).seed,
        x_target=profile_target(bridge, structure.x_bridge),
        cut_length=400.0,
    )
    t_profiles = time.perf_counter() - t0
    print(f"study profiles (24 × worst of 1000, once per study): {t_profiles:.1f} s")
    for step in args.study_steps or (settings.step_length, 2 * settings.step_length):
        st = InteractionStudy(
            bridge,
            train=1,
            speeds=speeds,
            n_realisations=24,
            references=False,
            workers=2,
            settings=InteractionSettings(step_length=step),
        )
        t0 = time.perf_counter()
        out = run_interaction_study(st)
        t_study = time.perf_counter() - t0
        n_pass = len(out.passages)
        per_speed = (t_study - t_profiles) / n
        print(
            f"study slice, step {step:g} m: {n_pass} passages ({n} speeds × 24 profiles, "
            f"2 processes) in {t_study:.0f} s = {(t_study - t_profiles) / n_pass:.2f} s per "
            f"passage -> 51 speeds ≈ {(t_profiles + 51 * per_speed) / 60:.1f} min "
            "(profiles once + 51 × the per-speed time; without the reference cases)"
        )


if __name__ == "__main__":
    main()
