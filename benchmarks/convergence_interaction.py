"""Time-step convergence of the interaction solver (docs/interaction.md).

One HSLM-A1 central-carriage-like 10-DOF car over the 20 m benchmark bridge on 120 m of
slab track, a lower-quality profile placed on the bridge, 320 km/h; the step length
``dx = v·dt`` is halved from 0.15 m to 0.009375 m and the indices of the passage over the
report's window are printed.

Run: ``python -m benchmarks.convergence_interaction``.
"""

from __future__ import annotations

import numpy as np

from solver.bridge import Bridge
from solver.interaction import InteractionSettings, reduce_structure, simulate
from solver.irregularity import GERMAN_LOW, LOWER_QUALITY, place_on_bridge, worst_of
from solver.study import passage_indices
from solver.track import SlabTrack, build_structure
from solver.vehicle import carriage_10dof


def main() -> None:
    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    s = build_structure(bridge, SlabTrack(), track_length=120.0)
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
        res = simulate(red, veh, v, prof, InteractionSettings(step_length=dx), x_front_end=110.0)
        ind = passage_indices(res, s.x_bridge, s.x_bridge + 20.0)
        m = (res.wheel_x > 40) & (res.wheel_x < 100)
        print(
            f"| {dx:g} | {res.dt * 1e3:.3f} | {np.where(m, res.wheel_forces, 0).max() / 1e3:.1f} "
            f"| {ind.delta_q_filtered:.4f} | {ind.delta_q_unfiltered:.4f} | "
            f"{ind.car_body_acceleration:.4f} | {ind.deck_acceleration:.4f} |"
        )


if __name__ == "__main__":
    main()
