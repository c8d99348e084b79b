"""The KTH report's plain-track finding (3.1.3), reproduced with the full HSLM-A1 train.

HSLM-A1 (articulated multibody, 50 wheelsets) on 400 m of plain slab track (no bridge),
German low-disturbance PSD, 6 profiles per quality (each the worst of 1000, largest
deviation at 200 m), speeds 250–360 km/h; indices over the central carriages' windows as if
a 20 m bridge lay at 190–210 m. The report: on the lower quality, contact loss
(ΔQ/Q0 = 1) just below 300 km/h while the filtered unloading and the contact-loss duration
stay under their limits, car-body acceleration about 1 m/s²; on the higher quality no
contact loss and about 0.5 m/s².

Run: ``python -m benchmarks.report_plain_track`` (about a minute on 2 cores). Options
``--damping-definition modal --zeta-primary Z`` build the train with the modal damping
definition of docs/vehicles.md (car-body bounce 15 %, bogie bounce Z); ``--trains 1 2 …
10`` runs those HSLM-A trains and reports the upper limit over them, as the report's
Figure 3.5 does (about 8 minutes for all ten).
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from solver.interaction.irregularity import (
    GERMAN_LOW,
    HIGHER_QUALITY,
    LOWER_QUALITY,
    Profile,
    realisations,
)
from solver.interaction.passage import passage_end, reduce_structure, simulate
from solver.interaction.study import passage_indices
from solver.interaction.track import SlabTrack, build_structure
from solver.interaction.vehicle import HSLM_VEHICLE_RULES, hslm_a_vehicle, hslm_vehicle_properties

STRUCTURE = reduce_structure(build_structure(None, SlabTrack(), track_length=400.0))
VEHICLES = {1: hslm_a_vehicle(1)}


def _set_vehicles(
    trains: list[int], damping_definition: str, zeta_primary: float | None
) -> tuple[float, float]:
    """Build the module's trains with the given damping rules (before the pool forks);
    returns (cp, cs) [N s/m] of the first."""
    rules = dataclasses.replace(
        HSLM_VEHICLE_RULES,
        damping_definition=damping_definition,
        zeta_primary=HSLM_VEHICLE_RULES.zeta_primary if zeta_primary is None else zeta_primary,
    )
    VEHICLES.clear()
    for n in trains:
        VEHICLES[n] = hslm_a_vehicle(n, properties=hslm_vehicle_properties(n, rules=rules))
    props = hslm_vehicle_properties(trains[0], rules=rules)
    return props.central.cp, props.central.cs


def _run(job: tuple[str, float, Profile, int]) -> tuple[str, float, float, float, float, float]:
    quality, v, profile, n = job
    speed = v / 3.6
    veh = VEHICLES[n]
    res = simulate(STRUCTURE, veh, speed, profile, x_front_end=passage_end(veh, 210.0, speed))
    i = passage_indices(res, 190.0, 210.0)
    return (
        quality,
        v,
        i.delta_q_filtered,
        i.delta_q_unfiltered,
        1e3 * i.contact_loss_duration,
        i.car_body_acceleration,
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--damping-definition", default=HSLM_VEHICLE_RULES.damping_definition)
    ap.add_argument("--zeta-primary", type=float, default=None)
    ap.add_argument("--trains", type=int, nargs="+", default=[1], help="HSLM-A numbers")
    args = ap.parse_args()
    cp, cs = _set_vehicles(args.trains, args.damping_definition, args.zeta_primary)
    print(
        f"HSLM-A{', A'.join(map(str, args.trains))}; damping: {args.damping_definition}, "
        f"cp = {cp:.0f} N s/m, cs = {cs:.0f} N s/m"
    )
    jobs: list[tuple[str, float, Profile, int]] = []
    for q in (LOWER_QUALITY, HIGHER_QUALITY):
        profiles = realisations(GERMAN_LOW, q, 6, 2017, x_target=200.0, cut_length=400.0)
        for v in (250.0, 280.0, 300.0, 320.0, 360.0):
            jobs += [(q.name, v, p, n) for p in profiles for n in args.trains]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(2) as pool:
        rows = list(pool.map(_run, jobs))
    df = pd.DataFrame(
        rows,
        columns=[
            "quality",
            "speed_kmh",
            "dQ/Q0 20 Hz",
            "dQ/Q0 unfiltered",
            "contact loss ms",
            "car body m/s2",
        ],
    )
    print(df.groupby(["quality", "speed_kmh"]).max().round(3).to_string())
    print(f"{len(rows)} passages in {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
