"""The trains of ``[analysis]`` (HSLM-A, HSLM-B, real trains by name, ``[[train]]`` user
trains) and the speeds of the check.

Speeds are in km/h (``speed_kmh``, ``line_speed_kmh``), axle positions in m, axle loads in N
(``loads``) or kN (``loads_kN``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from solver.design.rules import maximum_design_speed
from solver.limits import MAX_AXLES, MAX_SPEEDS
from solver.model.real_trains import find_real_train, real_train_names
from solver.model.trains import (
    Train,
    hslm_b_for_span,
    hslm_selection_rule,
    train_names,
    trains_by_name,
    user_train,
)
from ttbi_excel.io.casefile.reader import _KEYS, _is_number, _KeyReader

DEFAULT_SPEED_MIN_KMH = 144.0
"""Default lowest speed: 40 m/s (EN 1991-2 6.4.6.2, UNVERIFIED – recollection) [km/h]."""

DEFAULT_SPEED_STEP_KMH = 5.0
"""Default speed step [km/h]."""


SPEED_MAX_KMH = 1000.0
"""Highest speed a case may give [km/h]."""
_SPEED_HINT = "speeds are in km/h"
SPEED_PLAUSIBLE_KMH = 504.0
"""Highest speed a check plausibly asks for [km/h]: 1.2 × 420 km/h, above the design speed of
any high-speed line; a faster speed is run with a note asking whether it is in km/h."""


class _TrainReader(_KeyReader):
    """The trains and the speed range of a case."""

    def user_trains(self) -> dict[str, Train]:
        """The ``[[train]]`` user trains by name (positions [m], loads [N] or [kN])."""
        out: dict[str, Train] = {}
        items = self.data.get("train", [])
        if not isinstance(items, list):
            self.p.add("[[train]]", items, "an array of tables [[train]]")
            return out
        for j, t in enumerate(items):
            where = f"[[train]] #{j + 1}"
            if not isinstance(t, dict):
                self.p.add(where, t, "a table")
                continue
            self.unknown_keys(t, _KEYS["train"], where)
            name = t.get("name")
            if not isinstance(name, str) or not name.strip():
                self.p.add(f"{where} name", name, "a non-empty name")
                continue
            pos = t.get("positions")
            if "loads_kN" in t:
                loads_raw, scale, unit = t.get("loads_kN"), 1e3, "kN"
            else:
                loads_raw, scale, unit = t.get("loads"), 1.0, "N"
            if not isinstance(pos, list) or not pos or not all(_is_number(v) for v in pos):
                self.p.add(f"{where} positions", pos, "a list of axle positions [m]")
                continue
            if (
                not isinstance(loads_raw, list)
                or len(loads_raw) != len(pos)
                or not all(_is_number(v) and v > 0 for v in loads_raw)
            ):
                self.p.add(
                    f"{where} loads{'_kN' if unit == 'kN' else ''}",
                    loads_raw,
                    f"{len(pos)} positive axle loads [{unit}] (one per position)",
                )
                continue
            cl = t.get("coach_length")
            if cl is not None and not (_is_number(cl) and cl > 0):
                self.p.add(f"{where} coach_length", cl, "a positive length [m]")
                continue
            if len(pos) > MAX_AXLES:
                self.p.add(f"{where} positions", f"({len(pos)} axles)", f"at most {MAX_AXLES}")
                continue
            try:
                out[name] = user_train(
                    name,
                    [float(v) for v in pos],
                    [float(v) * scale for v in loads_raw],
                    coach_length=None if cl is None else float(cl),
                )
            except (ValueError, TypeError) as exc:
                self.p.add(where, "(train)", str(exc))
        return out

    def table_6_4(self, spans: list[float] | None, continuous: bool) -> list[str] | None:
        """The HSLM of EN 1991-2 Table 6.4 for the bridge, as train names, with a note; None
        where the bridge is unknown. A deck that is not continuous has simply supported
        spans; HSLM-B is run on a single span only (else a note asks for it)."""
        if not spans:
            return None
        simply = len(spans) == 1 or not continuous
        rule = hslm_selection_rule(min(spans), simply)
        names = ["HSLM-B"] if rule.model == "HSLM-B" and len(spans) == 1 else ["HSLM-A"]
        self.notes.append(
            f"trains per {rule.clause}: {rule.reason} ({rule.provenance})"
            + (
                "; ttbi runs HSLM-B on a single span only: give the short spans' HSLM-B check "
                "as separate single-span cases"
                if rule.model == "HSLM-B" and len(spans) > 1
                else ""
            )
        )
        return names

    def trains(self, spans: list[float] | None, continuous: bool = True) -> tuple[Train, ...]:
        """The trains of ``[analysis] trains`` (HSLM-B for the single span of ``spans`` [m]), each
        once; without the key, the HSLM of EN 1991-2 Table 6.4 for the bridge."""
        a = self.data.get("analysis", {})
        default = self.table_6_4(spans, continuous) if "trains" not in a else None
        names = a.get("trains", default or ["HSLM-A"])
        if isinstance(names, str):
            names = [names]
        if "trains" in a and spans and len(spans) == 1 and isinstance(names, list):
            rule = hslm_selection_rule(spans[0], True)
            given = {str(n).replace("-", "").replace(" ", "").upper() for n in names}
            if rule.model == "HSLM-B" and "HSLMB" not in given:
                self.notes.append(
                    f"{rule.clause} asks for HSLM-B here ({rule.reason}); the trains given are run"
                )
        user = self.user_trains()
        if not isinstance(names, list) or not names:
            self.p.add("[analysis] trains", names, "a list of train names")
            return ()
        out: list[Train] = []
        hslm = train_names(real={})
        valid = list(dict.fromkeys([*hslm, "HSLM-B", *real_train_names(), *user]))
        for i, nm in enumerate(names):
            where = f"[analysis] trains[{i}]"
            if not isinstance(nm, str):
                self.p.add(where, nm, "a train name: " + ", ".join(valid))
                continue
            if nm in user:
                out.append(user[nm])
                continue
            if nm.replace("-", "").replace(" ", "").upper() == "HSLMB":
                if spans is None or len(spans) != 1:
                    self.p.add(where, nm, "HSLM-B only on a single simply supported span")
                    continue
                try:
                    out.append(hslm_b_for_span(spans[0]))
                    self.notes.append(
                        "HSLM-B: N(L) and d(L) are a placeholder, not EN 1991-2 Figure 6.14"
                    )
                except ValueError as exc:
                    self.p.add(where, nm, str(exc))
                continue
            try:
                out.extend(trains_by_name(nm))
            except ValueError:
                self.p.add(where, nm, "a train name: " + ", ".join(valid))
                continue
            real = find_real_train(nm)
            note = (
                None
                if real is None
                else f"{real.name}: real-train axle loads, {real.provenance.status} "
                "(source and status: docs/real-trains.md)"
            )
            if note is not None and note not in self.notes:
                self.notes.append(note)
        seen: set[str] = set()
        unique = []
        for t in out:
            if t.name not in seen:
                seen.add(t.name)
                unique.append(t)
        return tuple(unique)

    def speeds(self, a: Mapping[str, Any]) -> tuple[list[float], float] | None:
        """Speeds [km/h] and the line speed [km/h]."""
        sp = a.get("speed_kmh", {})
        line = a.get("line_speed_kmh")
        line_v = (
            None
            if line is None
            else self.number(
                "[analysis] line_speed_kmh", line, "km/h", 0.0, SPEED_MAX_KMH, hint=_SPEED_HINT
            )
        )
        line_bad = line is not None and line_v is None  # reported; the speeds are still checked
        if isinstance(sp, list):
            if len(sp) > MAX_SPEEDS:
                self.p.add("[analysis] speed_kmh", f"({len(sp)} speeds)", f"at most {MAX_SPEEDS}")
                return None
            vals = [
                self.number(f"[analysis] speed_kmh[{i}]", v, "km/h", 0.0, SPEED_MAX_KMH)
                for i, v in enumerate(sp)
            ]
            if not vals:
                self.p.add("[analysis] speed_kmh", sp, "one or more speeds [km/h]")
                return None
            if any(v is None for v in vals):
                return None
            speeds = sorted({float(v) for v in vals if v is not None})
        elif isinstance(sp, dict):
            self.unknown_keys(sp, _KEYS["speed_kmh"], "[analysis] speed_kmh")
            lo = self.number(
                "[analysis] speed_kmh min",
                sp.get("min", DEFAULT_SPEED_MIN_KMH),
                "km/h",
                0.0,
                SPEED_MAX_KMH,
                hint=_SPEED_HINT,
            )
            default_max = None if line_v is None else maximum_design_speed(line_v)
            hi_raw = sp.get("max", default_max)
            if hi_raw is None:
                if line_bad:
                    return None
                self.p.add(
                    "[analysis] speed_kmh max",
                    None,
                    "a maximum speed [km/h], or line_speed_kmh (then max = 1.2 × line speed)",
                )
                return None
            hi = self.number(
                "[analysis] speed_kmh max", hi_raw, "km/h", 0.0, SPEED_MAX_KMH, hint=_SPEED_HINT
            )
            step = self.number(
                "[analysis] speed_kmh step", sp.get("step", DEFAULT_SPEED_STEP_KMH), "km/h"
            )
            if lo is None or hi is None or step is None:
                return None
            if hi < lo:
                self.p.add(
                    "[analysis] speed_kmh",
                    f"(min = {lo:g}, max = {hi:g})",
                    "max >= min (the speed range is upside down or empty)",
                )
                return None
            n = math.floor((hi - lo) / step + 1e-9)
            if n + 1 > MAX_SPEEDS:
                self.p.add(
                    "[analysis] speed_kmh step",
                    step,
                    f"at least {(hi - lo) / (MAX_SPEEDS - 1):.3g} km/h: {lo:g}–{hi:g} km/h in "
                    f"steps of {step:g} km/h would be {n + 1} speeds (at most {MAX_SPEEDS})",
                )
                return None
            speeds = [lo + i * step for i in range(n + 1)]
            if hi - speeds[-1] > 1e-9 * max(hi, 1.0):
                speeds.append(hi)
            if "max" not in sp:
                self.notes.append(f"speed range up to 1.2 × line speed = {hi:g} km/h")
        else:
            self.p.add("[analysis] speed_kmh", sp, "a table {min, max, step} or a list [km/h]")
            return None
        if line_bad:
            return None
        if line_v is None:
            line_v = max(speeds) / 1.2
            self.notes.append(f"line speed not given: taken as max speed / 1.2 = {line_v:.1f} km/h")
        fast = max(max(speeds), line_v)
        if fast > SPEED_PLAUSIBLE_KMH:
            self.notes.append(
                f"a speed of {fast:g} km/h is above 1.2 × 420 km/h = {SPEED_PLAUSIBLE_KMH:g} km/h, "
                "faster than any high-speed line is designed for: check that speeds are in km/h"
            )
        return speeds, line_v
