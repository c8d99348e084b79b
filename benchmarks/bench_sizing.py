"""Benchmark: a sizing search whose evaluations skip the internal forces, side by side with
the same search evaluating every height whole.

Case: the slab section of a 25 m simply supported span, two tracks, HSLM-A1..A10 at 145–385
km/h in 10 km/h steps (refined around resonances), stiff-side search with a 2 % bracket and a
scan ratio of 1.2 (the sizing tests' settings). The two ways take turns in one process; the
sized height and the search's history are compared.

Run:  python -m benchmarks.bench_sizing [--repeat 3]
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import solver.studies.sizing as sizing
from solver.studies.parametric import BridgeVariant, EurocodeOptions
from solver.units import kmh_to_ms


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    options = EurocodeOptions(speeds=tuple(kmh_to_ms(v) for v in range(145, 390, 10)))
    variant = BridgeVariant("slab", 25.0, 1, tracks=2)
    check = options.check_input(variant.bridge(1.0), options.trains, variant.track)
    search = sizing.SizingOptions(tolerance=0.02, scan_ratio=1.2)
    light = sizing.run_eurocode_check

    def whole(inp, *a, **k):  # type: ignore[no-untyped-def]
        return light(dataclasses.replace(inp, load_effects=True), *a, **k)

    sizing.size_section(variant.bridge, check, search)  # compile and warm up
    times: dict[str, list[float]] = {"limit checks on the way": [], "every height whole": []}
    results = {}
    try:
        for _ in range(args.repeat):
            for name, fn in zip(times, (light, whole), strict=True):
                sizing.run_eurocode_check = fn
                t0 = time.perf_counter()
                results[name] = sizing.size_section(variant.bridge, check, search)
                times[name].append(time.perf_counter() - t0)
    finally:
        sizing.run_eurocode_check = light
    a, b = (results[n] for n in times)
    print(
        f"evaluations: {len(a.history)}; same height: {a.height == b.height}; "
        f"same history: {a.history == b.history}"
    )
    for name, ts in times.items():
        print(f"{name}: " + ", ".join(f"{t:.2f}" for t in ts) + " s")
    first, second = times.values()
    print(f"ratio (best): {min(first) / min(second):.2f}")


if __name__ == "__main__":
    main()
