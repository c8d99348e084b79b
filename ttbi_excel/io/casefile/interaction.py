"""The ``[interaction]`` table: the train–track–bridge interaction study of a case.

Speeds in km/h, lengths in m, the cut-off frequency in Hz, the pad stiffness in MN/m
(``pad_stiffness_MN_per_m``); the request holds SI units. The modelled track is the report's
section holding the bridge and its approach track (:meth:`_InteractionReader._fit_track`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

from solver.design.rules import hslm_a_number
from solver.design.service import InteractionRequest
from solver.interaction.contact import CONTACT_KINDS, HERTZ_FORMS, ContactLaw
from solver.interaction.irregularity import (
    GERMAN_HIGH,
    GERMAN_LOW,
    TRACK_QUALITIES,
    TrackQuality,
)
from solver.interaction.settings import (
    APPROACH_LENGTH,
    TRACK_SECTION,
    InteractionSettings,
    check_track_length,
    default_track_length,
    minimum_track_length,
)
from solver.interaction.track import SlabTrack
from solver.model.bridge import Bridge
from solver.units import kmh_to_ms
from ttbi_excel.io.casefile.reader import _KEYS, _KeyReader

TRACK_LENGTH_MAX = 20_000.0
"""Longest modelled track a case may give [m]."""
STEP_LENGTH_MIN = 0.001
"""Shortest travel per time step a case may give [m]."""


class _InteractionReader(_KeyReader):
    """The interaction request of a case and the track it models."""

    def interaction(self) -> InteractionRequest | None:
        """The ``[interaction]`` section (None when absent or ``enabled = false``)."""
        if "interaction" not in self.data:
            return None
        w = "[interaction]"
        t = self.table(self.data, "interaction", w)
        self.unknown_keys(t, _KEYS["interaction"], w)
        if not self.boolean(f"{w} enabled", t.get("enabled"), True):
            return None
        train_raw = t.get("train", "critical")
        train: int | None = None
        if isinstance(train_raw, str) and train_raw.strip().lower() == "critical":
            train = None
        elif isinstance(train_raw, str) and hslm_a_number(train_raw) is not None:
            train = hslm_a_number(train_raw)
        else:
            self.p.add(f"{w} train", train_raw, "'critical' or 'HSLM-A1' … 'HSLM-A10'")
        speeds = self.interaction_speeds(t, w)
        qual_raw = t.get("qualities", ["lower"])
        qualities: list[TrackQuality] = []
        if not isinstance(qual_raw, list) or not qual_raw:
            self.p.add(f"{w} qualities", qual_raw, "a list of 'lower' and/or 'higher'")
        else:
            for i, q in enumerate(qual_raw):
                if isinstance(q, str) and q.strip().lower() in TRACK_QUALITIES:
                    qualities.append(TRACK_QUALITIES[q.strip().lower()])
                else:
                    self.p.add(f"{w} qualities[{i}]", q, "'lower' or 'higher'")
        n_real = t.get("realisations", 24)
        if isinstance(n_real, bool) or not isinstance(n_real, int) or not 1 <= n_real <= 1000:
            self.p.add(f"{w} realisations", n_real, "an integer 1..1000")
            n_real = 24
        seed = t.get("seed", 2017)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            self.p.add(f"{w} seed", seed, "an integer >= 0")
            seed = 2017
        workers = t.get("workers", 0)
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
            self.p.add(f"{w} workers", workers, "an integer >= 0 (0 = all cores)")
            workers = 0
        psd_name = self.choice(f"{w} psd", t.get("psd"), ("low", "high"), "low")
        length = self.number(
            f"{w} track_length",
            t.get("track_length", TRACK_SECTION),
            "m",
            0.0,
            TRACK_LENGTH_MAX,
            hint="the modelled track is a few hundred metres",
        )
        step_l = self.number(
            f"{w} step_length", t.get("step_length", 0.0375), "m", STEP_LENGTH_MIN, 0.6, False
        )
        f_cut = self.number(f"{w} f_cut", t.get("f_cut", 400.0), "Hz", 20.0)
        kp = self.number(
            f"{w} pad_stiffness_MN_per_m", t.get("pad_stiffness_MN_per_m", 45.0), "MN/m"
        )
        contact = self.choice(f"{w} contact", t.get("contact"), CONTACT_KINDS, "hertz")
        hertz = self.choice(f"{w} hertz", t.get("hertz"), HERTZ_FORMS, "classical")
        refs = self.boolean(f"{w} references", t.get("references"), True)
        refine = self.boolean(f"{w} refine_contact_loss", t.get("refine_contact_loss"), False)
        if length is None or step_l is None or f_cut is None or kp is None or self.p.items:
            return None  # the problems are reported; the request is not built from them
        return InteractionRequest(
            train=train,
            speeds=tuple(kmh_to_ms(v) for v in speeds),
            qualities=tuple(qualities),
            n_realisations=n_real,
            seed=seed,
            psd=GERMAN_LOW if psd_name == "low" else GERMAN_HIGH,
            track_length=length,
            settings=InteractionSettings(
                step_length=step_l,
                f_cut=f_cut,
                contact=ContactLaw(contact, hertz=hertz),
                refine_contact_loss=refine,
            ),
            references=refs,
            workers=workers,
            track=SlabTrack(pad_stiffness=kp * 1e6),
        )

    def interaction_speeds(self, t: Mapping[str, Any], w: str) -> list[float]:
        """The speeds [km/h] of ``[interaction] speed_kmh``: a list, or a range {min, max,
        step} (148 to 400 km/h in steps of 5.04 km/h by default)."""
        sp = t.get("speed_kmh", {"min": 148.0, "max": 400.0, "step": 5.04})
        speeds: list[float] = []
        if isinstance(sp, list):
            for i, v in enumerate(sp):
                x = self.number(f"{w} speed_kmh[{i}]", v, "km/h")
                if x is not None:
                    speeds.append(x)
            if not sp:
                self.p.add(f"{w} speed_kmh", sp, "one or more speeds [km/h]")
        elif isinstance(sp, dict):
            self.unknown_keys(sp, _KEYS["speed_kmh"], f"{w} speed_kmh")
            lo = self.number(f"{w} speed_kmh min", sp.get("min", 148.0), "km/h")
            hi = self.number(f"{w} speed_kmh max", sp.get("max", 400.0), "km/h")
            step = self.number(f"{w} speed_kmh step", sp.get("step", 5.04), "km/h")
            if lo is not None and hi is not None and step is not None:
                if hi < lo:
                    self.p.add(
                        f"{w} speed_kmh",
                        f"(min = {lo:g}, max = {hi:g})",
                        "max >= min (the speed range is upside down or empty)",
                    )
                else:
                    n = math.floor((hi - lo) / step + 1e-9)
                    speeds = [lo + i * step for i in range(n + 1)]
                    if hi - speeds[-1] > 1e-6:
                        speeds.append(hi)
        else:
            self.p.add(f"{w} speed_kmh", sp, "a table {min, max, step} or a list [km/h]")
        return speeds

    def _fit_track(self, inter: InteractionRequest, bridge: Bridge) -> InteractionRequest:
        """The modelled track: the report's section (400 m, 500 m for three or more spans)
        holding the bridge and 150 m of approach on each side (report 3.1.3,
        :func:`solver.interaction.study.default_track_length`) unless given; a given length
        that is too short is a problem."""
        given = self.given("interaction", "track_length")
        if given is None:
            length = default_track_length(bridge)
            if length != inter.track_length:
                self.notes.append(
                    f"[interaction] track_length: {length:g} m (the report's section, holding "
                    f"the {bridge.length:g} m bridge and {APPROACH_LENGTH:g} m of approach "
                    "track on each side)"
                )
            return dataclasses.replace(inter, track_length=length)
        try:
            length = TRACK_SECTION if inter.track_length is None else inter.track_length
            check_track_length(bridge, length, "[interaction] track_length")
        except ValueError:
            need = minimum_track_length(bridge)
            self.p.add(
                "[interaction] track_length",
                given,
                f"at least the bridge length + 2 × {APPROACH_LENGTH:g} m of approach track = "
                f"{need:g} [m]",
            )
        return inter
