"""The KTH report's plain-track finding (3.1.3), reproduced with the full HSLM-A1 train.

HSLM-A1 (articulated multibody, 50 wheelsets) on 400 m of plain slab track (no bridge),
German low-disturbance PSD, 6 profiles per quality (each the worst of 1000, largest
deviation at 200 m), speeds 250–360 km/h; indices over the central carriages' windows as if
a 20 m bridge lay at 190–210 m. The report: on the lower quality, contact loss
(ΔQ/Q0 = 1) just below 300 km/h while the filtered unloading and the contact-loss duration
stay under their limits, car-body acceleration about 1 m/s²; on the higher quality no
contact loss and about 0.5 m/s².

Run: ``python -m benchmarks.report_plain_track`` (about a minute on 2 cores).
"""

from __future__ import annotations

import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd

from solver.interaction import passage_end, reduce_structure, simulate
from solver.irregularity import GERMAN_LOW, HIGHER_QUALITY, LOWER_QUALITY, Profile, realisations
from solver.study import passage_indices
from solver.track import SlabTrack, build_structure
from solver.vehicle import hslm_a_vehicle

STRUCTURE = reduce_structure(build_structure(None, SlabTrack(), track_length=400.0))
VEHICLE = hslm_a_vehicle(1)
X_END = passage_end(VEHICLE, 210.0)


def _run(job: tuple[str, float, Profile]) -> tuple[str, float, float, float, float, float]:
    quality, v, profile = job
    res = simulate(STRUCTURE, VEHICLE, v / 3.6, profile, x_front_end=X_END)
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
    jobs: list[tuple[str, float, Profile]] = []
    for q in (LOWER_QUALITY, HIGHER_QUALITY):
        profiles = realisations(GERMAN_LOW, q, 6, 2017, x_target=200.0, cut_length=400.0)
        for v in (250.0, 280.0, 300.0, 320.0, 360.0):
            jobs += [(q.name, v, p) for p in profiles]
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
