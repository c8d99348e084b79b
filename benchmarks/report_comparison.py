"""The KTH report's quantitative findings, reproduced side by side (docs/interaction.md).

Each part prints a Markdown table; ``docs/interaction.md`` ("ttbi against the report")
holds their output. Passages run on local processes (two on the 2-core machine), each
passage at the default step with the default model.

- ``bed-change`` (report 2.8.1): HSLM-A1 at 384 km/h on 400 m of plain slab track with an
  abrupt change from 100 MN/m³ to an (almost) rigid bed at 200.3 m with a slab joint there;
  the wheel–rail force near the change on a smooth and on an irregular rail, against the
  same track without the change (with and without the joint). About 20 s.
- ``slab20`` (report 3.2): the sized 20 m double-track slab (1.517 m, n0 6.15 Hz, deck
  acceleration governed by HSLM-A1 at 384 km/h), HSLM-A1 at 148–400 km/h, 6 lower-quality
  profiles, the bridge and the plain-track reference. About 5 minutes.
- ``deck`` (abstract, 3.2.5): deck acceleration against running safety and comfort. 20 m
  single spans of 15, 10, 7 and 5 t/m whose first frequency puts HSLM-A1's resonance at
  320 km/h (1 % damping), HSLM-A1 at 300–340 km/h, 4 lower-quality profiles. About 4 minutes.
- ``hertz``: the classical (default) and the empirical Hertz constant, HSLM-A1 on the 20 m
  benchmark bridge (EI 2.4317e10 N m², 15 t/m, 1 %) at 260 and 320 km/h, 3 lower-quality
  profiles. About 30 s.
- ``approach``: the report's 500 m track against 400 m for a three-span bridge (3 × 20 m
  continuous slab, 1.5 m), HSLM-A1 at 300 km/h, 3 lower-quality profiles. About 40 s.
- ``profiles`` (report 2.3, 3.1.3): zero-to-peak values of the D1, D2 and D3 bands of the 24
  study profiles of each quality (400 m cuts, seed 2017), of 1000 plain candidates (400 m of
  each), and of the candidate with the largest D1 peak among 1000, against the EN 13848-5
  alert limits the report quotes. About 20 s.
- ``long-span`` (report 3.1.2, Figure 3.4): the sized 50 m double-track slab, HSLM-A1..A10
  at 148–260 km/h, 3 lower-quality profiles: the car-body acceleration at the resonances
  against the plain track. About 6 minutes.

Run: ``python -m benchmarks.report_comparison PART [PART ...]`` (``all`` for every part).
"""

from __future__ import annotations

import argparse
import math
import time
from functools import cache

import numpy as np
import pandas as pd

from solver.executors import LocalExecutor
from solver.interaction.contact import ContactLaw
from solver.interaction.indices import lowpass
from solver.interaction.irregularity import GERMAN_LOW, LOWER_QUALITY, Profile, realisation
from solver.interaction.passage import InteractionSettings, reduce_structure, simulate
from solver.interaction.study import (
    InteractionStudy,
    passage_indices,
    profile_target,
    run_interaction_study,
)
from solver.interaction.track import SlabTrack, build_structure
from solver.interaction.vehicle import hslm_a_vehicle
from solver.model.bridge import Bridge
from solver.studies.parametric import BridgeVariant
from solver.units import kmh_to_ms

SEED = 2017


def markdown(df: pd.DataFrame, index: bool = True, digits: int = 3) -> str:
    """A Markdown table of ``df`` (floats rounded to ``digits``)."""
    d = df.reset_index() if index else df
    cells = [
        [f"{v:.{digits}f}" if isinstance(v, float) else str(v) for v in row]
        for row in d.itertuples(index=False)
    ]
    head = [str(c) for c in d.columns]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in cells])


# ----------------------------------------------------------------- bed change (2.8.1)

CHANGE_AT = 200.3  # m, on a pad
TRACKS = {
    "no change, continuous slab": SlabTrack(),
    "no change, slab joint": SlabTrack(slab_joints=(CHANGE_AT,)),
    "100 MN/m³ → rigid, slab joint": SlabTrack(
        bed_changes=((CHANGE_AT, 1e4),), slab_joints=(CHANGE_AT,)
    ),
}


@cache
def _plain(name: str):  # type: ignore[no-untyped-def]
    return reduce_structure(build_structure(None, TRACKS[name], track_length=400.0))


def _bed_change(job: tuple[str, bool]) -> dict[str, object]:
    name, rough = job
    prof = (
        realisation(GERMAN_LOW, LOWER_QUALITY, SEED, 0, x_target=CHANGE_AT, cut_length=400.0)
        if rough
        else None
    )
    res = simulate(_plain(name), hslm_a_vehicle(1), kmh_to_ms(384.0), prof)
    near = np.abs(res.wheel_x - CHANGE_AT) <= 10.0
    q, q0 = res.wheel_forces, res.static_wheel_loads[:, None]
    qf = lowpass(q, res.dt)
    return {
        "track": name,
        "rail": "irregular" if rough else "smooth",
        "max |Q − Q0| [kN]": float(np.max(np.abs(q - q0)[near])) / 1e3,
        "max Q [kN]": float(np.max(q[near])) / 1e3,
        "max Q 20 Hz [kN]": float(np.max(qf[near])) / 1e3,
    }


def bed_change() -> None:
    jobs = [(name, rough) for rough in (False, True) for name in TRACKS]
    with LocalExecutor() as pool:
        rows = [r for _, r in pool.map_unordered(_bed_change, jobs)]
    df = pd.DataFrame(rows).sort_values(["rail", "track"])
    print("wheels within 10 m of the change, all wheelsets of HSLM-A1 at 384 km/h\n")
    print(markdown(df, index=False, digits=1))


# ----------------------------------------------------------------- 20 m slab (3.2)


def slab20() -> None:
    bridge = BridgeVariant("slab", 20.0, 1, 1.517).bridge()
    study = InteractionStudy(
        bridge,
        train=1,
        speeds=tuple(kmh_to_ms(v) for v in np.linspace(148.0, 400.0, 19)),
        n_realisations=6,
        seed=SEED,
    )
    res = run_interaction_study(study)
    env = {c: res.envelope(c).set_index("speed_kmh") for c in ("bridge", "plain track")}
    b, p = env["bridge"], env["plain track"]
    out = pd.DataFrame(
        {
            "deck 20 Hz [m/s²]": b["deck_acceleration"],
            "ΔQ/Q0 20 Hz bridge": b["delta_q_filtered"],
            "ΔQ/Q0 20 Hz plain": p["delta_q_filtered"],
            "ΔQ/Q0 unfiltered bridge": b["delta_q_unfiltered"],
            "ΔQ/Q0 unfiltered plain": p["delta_q_unfiltered"],
            "contact loss bridge [ms]": 1e3 * b["contact_loss_duration"],
            "car body bridge [m/s²]": b["car_body_acceleration"],
            "car body plain [m/s²]": p["car_body_acceleration"],
        }
    )
    print(f"{bridge.name}: n0 {_n0(bridge):.2f} Hz; maxima over 6 profiles; {res.elapsed:.0f} s\n")
    print(markdown(out))


def _n0(bridge: Bridge) -> float:
    from solver.moving_force.modal import compute_modes

    return float(compute_modes(bridge, n_modes=1).frequencies[0])


# ----------------------------------------------------------------- deck acceleration


def _light_bridge(mass: float) -> Bridge:
    """20 m span of ``mass`` [kg/m] whose n0 puts HSLM-A1's first resonance at 320 km/h."""
    n0 = kmh_to_ms(320.0) / 18.0
    EI = mass * (2.0 * n0 * 20.0**2 / math.pi) ** 2
    return Bridge.uniform([20.0], EI=EI, mass=mass, damping=0.01, name=f"20 m, {mass:g} kg/m")


@cache
def _bridge_model(mass: float):  # type: ignore[no-untyped-def]
    return reduce_structure(build_structure(_light_bridge(mass), SlabTrack(), track_length=400.0))


@cache
def _profile(j: int, x_target: float) -> Profile:
    return realisation(GERMAN_LOW, LOWER_QUALITY, SEED, j, x_target=x_target, cut_length=400.0)


def _deck(job: tuple[float, float, int]) -> dict[str, object]:
    mass, kmh, j = job
    red = _bridge_model(mass)
    s = red.structure
    bridge = _light_bridge(mass)
    prof = _profile(j, profile_target(bridge, s.x_bridge))
    res = simulate(red, hslm_a_vehicle(1), kmh_to_ms(kmh), prof)
    ind = passage_indices(res, s.x_bridge, s.x_bridge + bridge.length)
    return {
        "mass [t/m]": mass / 1e3,
        "speed [km/h]": kmh,
        "profile": j,
        "deck 20 Hz [m/s²]": ind.deck_acceleration,
        "ΔQ/Q0 20 Hz": ind.delta_q_filtered,
        "contact loss [ms]": 1e3 * ind.contact_loss_duration,
        "ΔQ/Q0 unfiltered": ind.delta_q_unfiltered,
        "car body [m/s²]": ind.car_body_acceleration,
    }


def deck() -> None:
    jobs = [
        (m, v, j)
        for m in (15e3, 10e3, 7e3, 5e3)
        for v in np.linspace(300.0, 340.0, 9)
        for j in range(4)
    ]
    with LocalExecutor() as pool:
        rows = [r for _, r in pool.map_unordered(_deck, jobs)]
    df = pd.DataFrame(rows)
    env = df.groupby(["mass [t/m]", "speed [km/h]"]).max().drop(columns="profile")
    print("maxima over 4 profiles per bridge and speed\n")
    print(markdown(env))
    safe = df[(df["ΔQ/Q0 20 Hz"] <= 0.6) & (df["contact loss [ms]"] <= 15.0)]
    unsafe = df.drop(safe.index)
    print(
        f"\nlargest deck acceleration with ΔQ/Q0 20 Hz ≤ 0.6 and contact loss ≤ 15 ms: "
        f"{safe['deck 20 Hz [m/s²]'].max():.1f} m/s²; passages beyond a running-safety limit: "
        f"{len(unsafe)} of {len(df)}"
        + (
            f" (smallest deck acceleration among them {unsafe['deck 20 Hz [m/s²]'].min():.1f} m/s²)"
            if len(unsafe)
            else ""
        )
    )
    comfort = df[df["car body [m/s²]"] > 1.0]
    print(
        f"car body above 1.0 m/s² in {len(comfort)} passages, the smallest deck acceleration "
        f"among them {comfort['deck 20 Hz [m/s²]'].min():.1f} m/s²"
        if len(comfort)
        else "car body at most 1.0 m/s² in every passage"
    )


# ----------------------------------------------------------------- Hertz form, approach

BENCH_BRIDGE = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)


@cache
def _model(bridge: Bridge, length: float):  # type: ignore[no-untyped-def]
    return reduce_structure(build_structure(bridge, SlabTrack(), track_length=length))


def _variant(job: tuple[str, Bridge, float, str, float, int]) -> dict[str, object]:
    label, bridge, length, hertz, kmh, j = job
    red = _model(bridge, length)
    s = red.structure
    prof = realisation(
        GERMAN_LOW,
        LOWER_QUALITY,
        SEED,
        j,
        x_target=profile_target(bridge, s.x_bridge),
        cut_length=length,
    )
    st = InteractionSettings(contact=ContactLaw(hertz=hertz))
    res = simulate(red, hslm_a_vehicle(1), kmh_to_ms(kmh), prof, st)
    ind = passage_indices(res, s.x_bridge, s.x_bridge + bridge.length)
    return {
        "case": label,
        "speed [km/h]": kmh,
        "ΔQ/Q0 20 Hz": ind.delta_q_filtered,
        "ΔQ/Q0 unfiltered": ind.delta_q_unfiltered,
        "contact loss [ms]": 1e3 * ind.contact_loss_duration,
        "car body [m/s²]": ind.car_body_acceleration,
        "deck 20 Hz [m/s²]": ind.deck_acceleration,
    }


def _variants(jobs: list[tuple[str, Bridge, float, str, float, int]]) -> None:
    with LocalExecutor() as pool:
        rows = [r for _, r in pool.map_unordered(_variant, jobs)]
    df = pd.DataFrame(rows).groupby(["speed [km/h]", "case"]).max()
    print(markdown(df))


def hertz() -> None:
    _variants(
        [
            (f"{h} Hertz", BENCH_BRIDGE, 400.0, h, v, j)
            for h in ("classical", "empirical")
            for v in (260.0, 320.0)
            for j in range(3)
        ]
    )


def approach() -> None:
    three = BridgeVariant("slab", 20.0, 3, 1.5).bridge()
    _variants(
        [
            (f"{L:g} m of track", three, L, "classical", 300.0, j)
            for L in (400.0, 500.0)
            for j in range(3)
        ]
    )


# ----------------------------------------------------------------- profiles (2.3)


def profiles() -> None:
    from solver.interaction.irregularity import (
        D1,
        D2,
        D3,
        HIGHER_QUALITY,
        band_filter,
        band_statistics,
        candidate,
    )

    rows = []
    for q in (LOWER_QUALITY, HIGHER_QUALITY):
        peaks = []
        for j in range(24):
            st = band_statistics(realisation(GERMAN_LOW, q, SEED, j, x_target=200.0))
            peaks.append([st.max_abs_of(b) for b in ("D1", "D2", "D3")])
        p = 1e3 * np.array(peaks)
        rows.append(
            {
                "profiles": f"24 study profiles, {q.name} quality",
                **{
                    f"{b} zero to peak [mm]": f"{p[:, k].min():.1f}–{p[:, k].max():.1f}"
                    for k, b in enumerate(("D1", "D2", "D3"))
                },
            }
        )
    # 1000 plain candidates of the lower quality: the first 400 m of each
    cands = [candidate(GERMAN_LOW, LOWER_QUALITY, SEED, i) for i in range(1000)]
    x = cands[0].x
    r = np.stack([c.r for c in cands])
    band_peaks = {}
    for name, (lo, hi) in (("D1", D1), ("D2", D2), ("D3", D3)):
        f = band_filter(x, r, lo, hi, period=cands[0].period)
        band_peaks[name] = 1e3 * np.max(np.abs(f[:, x <= 400.0]), axis=-1)
    rows.append(
        {
            "profiles": "1000 candidates, lower quality: median (99.9 %)",
            **{
                f"{b} zero to peak [mm]": f"{np.median(v):.1f} ({np.quantile(v, 0.999):.1f})"
                for b, v in band_peaks.items()
            },
        }
    )
    k = int(np.argmax(band_peaks["D1"]))
    rows.append(
        {
            "profiles": "the candidate with the largest D1 peak of 1000",
            **{f"{b} zero to peak [mm]": f"{v[k]:.1f}" for b, v in band_peaks.items()},
        }
    )
    rows.append(
        {
            "profiles": "EN 13848-5 alert limit, 300–360 km/h (report Table 2.3)",
            "D1 zero to peak [mm]": "6–8",
            "D2 zero to peak [mm]": "8–10",
            "D3 zero to peak [mm]": "–",
        }
    )
    print(markdown(pd.DataFrame(rows), index=False))


# ----------------------------------------------------------------- 50 m span (3.1.2)


def long_span() -> None:
    bridge = BridgeVariant("slab", 50.0, 1, 3.482).bridge()
    rows = []
    t0 = time.perf_counter()
    for n in range(1, 11):
        study = InteractionStudy(
            bridge,
            train=n,
            speeds=tuple(kmh_to_ms(v) for v in np.linspace(148.0, 260.0, 15)),
            n_realisations=3,
            seed=SEED,
        )
        res = run_interaction_study(study)
        b = res.envelope("bridge").set_index("speed_kmh")
        p = res.envelope("plain track").set_index("speed_kmh")
        k = int(np.argmax(b["car_body_acceleration"].to_numpy()))
        rows.append(
            {
                "train": f"HSLM-A{n}",
                "car body max [m/s²]": float(b["car_body_acceleration"].iloc[k]),
                "at [km/h]": float(b.index[k]),
                "plain track there [m/s²]": float(p["car_body_acceleration"].iloc[k]),
                "deck 20 Hz max [m/s²]": float(b["deck_acceleration"].max()),
                "deck displacement max [mm]": 1e3 * float(b["deck_displacement"].max()),
                "ΔQ/Q0 20 Hz max": float(b["delta_q_filtered"].max()),
            }
        )
    print(
        f"{bridge.name}: n0 {_n0(bridge):.2f} Hz; maxima over 3 profiles at 148–260 km/h; "
        f"{time.perf_counter() - t0:.0f} s\n"
    )
    print(markdown(pd.DataFrame(rows), index=False))


PARTS = {
    "bed-change": bed_change,
    "slab20": slab20,
    "deck": deck,
    "hertz": hertz,
    "approach": approach,
    "profiles": profiles,
    "long-span": long_span,
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("parts", nargs="+", choices=[*PARTS, "all"])
    args = ap.parse_args()
    for part in PARTS if "all" in args.parts else args.parts:
        print(f"\n## {part}\n")
        PARTS[part]()


if __name__ == "__main__":
    main()
