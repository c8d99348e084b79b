"""The sized height against span for each section type (docs/studies.md, "The trend with span").

The report's sections (double track, single spans), HSLM-A1..A10 at 144–384 km/h in 5 km/h
steps, line speed 320 km/h, the default criteria and search (stiff side, Figure 6.10 floor),
heights between 0.3 and 6 m. Prints one Markdown row per section type and span: the sized
height, n0 and the Figure 6.10 band, the governing criterion with its train and speed, and
the utilisation of the deck acceleration and of the comfort deflection there. One sizing
after the other in this process.

Run:  python -m benchmarks.sizing_trend [--kinds slab beam composite] [--spans 10 15 ... 50]
      [--non-structural-mass KG_PER_M] [--search lowest] [--below-band]
"""

from __future__ import annotations

import argparse
import time

from solver.studies.parametric import BridgeVariant, EurocodeOptions
from solver.studies.sizing import SizingOptions, size_section


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kinds", nargs="+", default=["slab", "beam", "composite"])
    ap.add_argument("--spans", type=float, nargs="+", default=[10.0 + 5 * i for i in range(9)])
    ap.add_argument("--non-structural-mass", type=float, default=0.0, help="[kg/m]")
    ap.add_argument("--search", default="stiff-side")
    ap.add_argument("--below-band", action="store_true")
    args = ap.parse_args()
    eo = EurocodeOptions()
    opt = SizingOptions(search=args.search, below_band=args.below_band)
    print(
        "| section | span [m] | h [m] | n0 [Hz] | Figure 6.10 band [Hz] | governed by | "
        "util. | train | at [km/h] | acceleration util. | comfort deflection util. |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    t0 = time.perf_counter()
    for kind in args.kinds:
        for L in args.spans:
            v = BridgeVariant(kind, L, 1, tracks=2, non_structural_mass=args.non_structural_mass)
            check = eo.check_input(v.bridge(1.0), eo.trains, v.track)
            r = size_section(v.bridge, check, opt)
            b = r.frequency_band
            util = {c.name: c.utilisation for c in r.checks}
            gov = r.governing
            speed = "–" if gov.speed is None else f"{gov.speed * 3.6:.0f}"
            print(
                f"| {kind} | {L:g} | {r.height:.3f} | {r.n0:.2f} | "
                f"{b.n0_lower:.2f}–{b.n0_upper:.2f} | {gov.name} | {gov.utilisation:.3f} | "
                f"{gov.train or '–'} | {speed} | {util['deck acceleration']:.2f} | "
                f"{util['deflection for comfort (HSLM dynamic)']:.2f} |",
                flush=True,
            )
    print(f"\n{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
