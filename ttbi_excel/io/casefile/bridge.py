"""The ``[bridge]`` table: spans, stiffness and mass (direct or from sections), segments,
supports and damping.

SI units: lengths m, EI N m², mass kg/m, support stiffnesses N/m and N m/rad, the damping a
ratio (or EN 1991-2 Table 6.6, with Δζ of Figure 6.15 if asked); a section's track mass is
in kg/m per track.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from solver.design.rules import CONCRETE_PRESTRESSED_FROM, damping_material
from solver.eurocode.en1991_2 import TABLE_6_6, delta_zeta, zeta_table_6_6
from solver.limits import MAX_ELEMENTS, MAX_SPANS
from solver.model.bridge import Bridge, Segment, Span, Support
from solver.model.sections import (
    BALLASTED_TRACK_MASS_PER_TRACK,
    SLAB_TRACK_MASS_PER_TRACK,
    BeamSection,
    CompositeBoxSection,
    DirectSection,
    SlabSection,
    TrackMass,
    report_section,
)
from ttbi_excel.io.casefile.reader import _KEYS, _is_number, _KeyReader

SECTION_TYPES = ("direct", "slab", "beam", "composite")
"""The section types of ``[bridge] section`` and ``sections`` (key ``type``)."""

_SECTION_FIELDS: dict[str, set[str]] = {
    "direct": {"EI", "mass", "height"},
    "slab": {"height", "slab_width", "deck_width", "edge_thickness", "E", "density"},
    "beam": {
        "height",
        "n_beams",
        "beam_width",
        "deck_width",
        "deck_thickness",
        "E",
        "density",
    },
    "composite": {
        "height",
        "top_flange_thickness",
        "bottom_flange_thickness",
        "web_thickness",
        "top_flange_width",
        "bottom_flange_width",
        "top_width",
        "deck_width",
        "deck_thickness",
        "E_steel",
        "density_steel",
        "E_concrete",
        "density_concrete",
    },
}
"""The keys of each section type, in SI units (docs/case-file.md)."""

_SECTION_COMMON = {"type", "tracks", "track_mass"}
"""The keys every section may hold (besides those of its type, :data:`_SECTION_FIELDS`)."""


SPAN_RANGE_M = (0.5, 1000.0)
"""Span lengths a case may give [m]: ``(lo, hi]``."""
EI_RANGE = (1e3, 1e16)
"""Bending stiffness a case may give [N m²]: ``(lo, hi]``."""
MASS_RANGE = (1.0, 1e7)
"""Mass per length a case may give [kg/m]: ``(lo, hi]``."""
_SPAN_HINT = "spans are in m"
SPAN_PLAUSIBLE_M = 300.0
"""Longest span a railway bridge checked with the HSLM plausibly has [m]; a longer one is run
with a note asking whether spans are in m."""
_EI_HINT = "EI is in N m²: 1 kN m² = 1e3 N m², 1 MN m² = 1e6 N m²"
_MASS_HINT = "mass is in kg/m: 1 t/m = 1000 kg/m"


class _BridgeReader(_KeyReader):
    """The bridge of a case: its spans, sections, segments, supports and damping."""

    damping_note: str
    """How the damping ratio was obtained."""
    section_notes: list[str]
    """EI and mass of each span where they come from a section."""
    sections: list[Any]
    """The section of each span (a :mod:`solver.model.sections` section), when the spans
    are given by sections."""

    def section(
        self, where: str, sec: object, track_type: str
    ) -> tuple[float, float, str, str, Any] | None:
        """EI [N m²], mass [kg/m], description, the concrete/steel kind and the section
        object of one section."""
        if not isinstance(sec, dict):
            self.p.add(where, sec, "a table with at least 'type'")
            return None
        kind = sec.get("type")
        if kind not in SECTION_TYPES:
            self.p.add(f"{where} type", kind, "one of " + ", ".join(repr(t) for t in SECTION_TYPES))
            return None
        self.unknown_keys(sec, _SECTION_FIELDS[kind] | _SECTION_COMMON, where)
        tracks = sec.get("tracks", 2)
        if isinstance(tracks, bool) or tracks not in (1, 2):
            self.p.add(f"{where} tracks", tracks, "1 or 2 (tracks on the section)")
            return None
        default_track = (
            BALLASTED_TRACK_MASS_PER_TRACK
            if track_type == "ballasted"
            else SLAB_TRACK_MASS_PER_TRACK
        )
        tm_val = sec.get("track_mass", default_track)
        tm = self.number(f"{where} track_mass", tm_val, "kg/m per track", 0.0, lo_open=False)
        if tm is None:
            return None
        fields = {k: v for k, v in sec.items() if k not in _SECTION_COMMON}
        for k, v in fields.items():
            if k in _SECTION_FIELDS[kind] and not _is_number(v):
                self.p.add(f"{where} {k}", v, "a number (SI units, see docs/case-file.md)")
                return None
        try:
            if kind == "direct":
                lacking = [k for k in ("EI", "mass") if k not in fields]
                for k in lacking:
                    unit = "N m²" if k == "EI" else "kg/m"
                    self.p.add(f"{where} {k}", "(missing)", f"{k!r} [{unit}] for type 'direct'")
                if lacking:
                    return None
                section: Any = DirectSection(
                    EI=float(fields["EI"]),
                    mass=float(fields["mass"]),
                    track=TrackMass(tm, tracks) if "track_mass" in sec else None,
                    height=fields.get("height"),
                )
            else:
                if "height" not in fields:
                    self.p.add(f"{where} height", "(missing)", f"'height' [m] for type {kind!r}")
                    return None
                base = report_section(kind, float(fields["height"]), tracks)
                cls = {"slab": SlabSection, "beam": BeamSection, "composite": CompositeBoxSection}[
                    kind
                ]
                args = {f: getattr(base, f) for f in base.__dataclass_fields__}
                args.update(
                    {k: (int(v) if k == "n_beams" else float(v)) for k, v in fields.items()}
                )
                args["track"] = TrackMass(tm, tracks)
                section = cls(**args)
            props = section.properties()
        except ValueError as exc:
            # name the field the message is about (``height = …: expected …``) where it is one
            msg = str(exc)
            key = msg.split(" =", 1)[0].split(".")[-1].strip()
            if key in fields:
                # "height = -1.6: expected a positive number [m]" → "a positive number [m]"
                text = msg.split(": expected ", 1)[1] if ": expected " in msg else msg
                self.p.add(f"{where} {key}", fields[key], text)
            else:
                self.p.add(where, "(section)", str(exc))
            return None
        material = "composite" if kind == "composite" else "concrete"
        desc = (
            f"{kind} section: EI = {props.EI:.4g} N m², mass = {props.mass:.1f} kg/m "
            f"(structure {props.mass_structure:.1f} + track {props.mass_track:.1f})"
        )
        return props.EI, props.mass, desc, material, section

    def bridge(self, track_type: str) -> Bridge | None:
        """The bridge of ``[bridge]`` (SI units); None after reporting its problems."""
        b = self.table(self.data, "bridge", "[bridge]")
        self.unknown_keys(b, _KEYS["bridge"], "[bridge]")
        spans_v = b.get("spans")
        if not isinstance(spans_v, list) or not spans_v:
            self.p.add("[bridge] spans", spans_v, "a list of one or more span lengths [m]")
            return None
        if len(spans_v) > MAX_SPANS:
            self.p.add("[bridge] spans", f"({len(spans_v)} spans)", f"at most {MAX_SPANS} spans")
            return None
        spans = [
            self.number(f"[bridge] spans[{i}]", v, "m", *SPAN_RANGE_M, hint=_SPAN_HINT)
            for i, v in enumerate(spans_v)
        ]
        # every problem of the table is reported at once: after a bad span the sections,
        # supports and damping are still checked (with a stand-in length), then None
        spans_ok = all(s is not None for s in spans)
        L = [1.0 if s is None else float(s) for s in spans]
        n = len(L)
        for i, s in enumerate(L):
            if s > SPAN_PLAUSIBLE_M:
                self.notes.append(
                    f"span {i + 1} is {s:g} m, longer than {SPAN_PLAUSIBLE_M:g} m "
                    "(few railway bridges span as far): check that spans are in m"
                )
        # stiffness and mass: direct values or sections
        EI: list[float] | None = None
        mass: list[float] | None = None
        self.section_notes = []
        self.sections = []
        kinds: list[str] = []
        if "section" in b or "sections" in b:
            if "EI" in b or "mass" in b:
                self.p.add("[bridge]", "(EI/mass and section)", "either EI and mass, or section(s)")
            secs = b.get("sections") if "sections" in b else [b.get("section")] * n
            if not isinstance(secs, list) or len(secs) != n:
                self.p.add("[bridge] sections", secs, f"{n} section tables (one per span)")
                return None
            EI, mass = [], []
            sections_ok = True
            for i, sec in enumerate(secs):
                where = f"[bridge] sections[{i}]" if "sections" in b else "[bridge] section"
                got = self.section(where, sec, track_type)
                if got is None:
                    sections_ok = False
                    if "sections" not in b:
                        break  # one section for every span: reported once
                    continue
                EI.append(got[0])
                mass.append(got[1])
                self.section_notes.append(f"span {i + 1}: {got[2]}")
                self.sections.append(got[4])
                kinds.append(got[3])
            if not sections_ok:
                EI = mass = None
        else:
            EI = self.per_span("[bridge] EI", b.get("EI"), n, "N m²", *EI_RANGE, hint=_EI_HINT)
            mass = self.per_span(
                "[bridge] mass", b.get("mass"), n, "kg/m", *MASS_RANGE, hint=_MASS_HINT
            )
        span_objs: list[Span] = []
        if EI is not None and mass is not None and spans_ok:
            span_objs = [Span.uniform(L[i], EI[i], mass[i]) for i in range(n)]
            self.segments(b, L, span_objs)
        # supports
        sup = self.table(b, "supports", "[bridge] supports")
        self.unknown_keys(sup, _KEYS["supports"], "[bridge] supports")
        kv = self.support_list(
            "[bridge] supports k_vertical", sup.get("k_vertical"), n + 1, math.inf
        )
        kr = self.support_list("[bridge] supports k_rotation", sup.get("k_rotation"), n + 1, 0.0)
        supports = tuple(Support(a, c) for a, c in zip(kv, kr, strict=True))
        # damping
        continuous = self.boolean("[bridge] continuous", b.get("continuous"), True)
        zeta = self.damping(b, L, kinds)
        el = b.get("element_length", 1.0)
        el_v = self.number("[bridge] element_length", el, "m")
        if el_v is not None and spans_ok and sum(L) / el_v > MAX_ELEMENTS:
            self.p.add(
                "[bridge] element_length",
                el,
                f"at least {sum(L) / MAX_ELEMENTS:.3g} m: {sum(L):g} m of bridge in elements of "
                f"{el_v:g} m would be more than {MAX_ELEMENTS} elements",
            )
            el_v = None
        if zeta is None or el_v is None or not span_objs:
            return None
        try:
            return Bridge(
                tuple(span_objs),
                zeta,
                continuous=continuous,
                supports=supports,
                element_length=el_v,
                name=self.project_name(),
            )
        except ValueError as exc:
            self.p.add("[bridge]", "(bridge)", str(exc))
            return None

    def segments(self, b: Mapping[str, Any], L: list[float], span_objs: list[Span]) -> None:
        """Piecewise spans: the ``[bridge] segments`` of a span (length [m], EI [N m²], mass
        [kg/m]) replace its uniform span when their lengths sum to the span length."""
        n = len(L)
        segs = b.get("segments", [])
        if not isinstance(segs, list):
            self.p.add("[bridge] segments", segs, "a list of tables {span, length, EI, mass}")
            segs = []
        by_span: dict[int, list[Segment]] = {}
        for j, seg in enumerate(segs):
            where = f"[bridge] segments[{j}]"
            if not isinstance(seg, dict):
                self.p.add(where, seg, "a table {span, length, EI, mass}")
                continue
            self.unknown_keys(seg, _KEYS["segment"], where)
            k = seg.get("span")
            if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= n:
                self.p.add(f"{where} span", k, f"a span number 1..{n}")
                continue
            vals = [
                self.number(f"{where} {f}", seg.get(f), u)
                for f, u in (("length", "m"), ("EI", "N m²"), ("mass", "kg/m"))
            ]
            if all(v is not None for v in vals):
                by_span.setdefault(k, []).append(
                    Segment(*(float(v) for v in vals if v is not None))
                )
        for k, lst in by_span.items():
            total = sum(s.length for s in lst)
            if abs(total - L[k - 1]) > 1e-6 * L[k - 1]:
                self.p.add(
                    f"[bridge] segments of span {k}",
                    f"(lengths summing to {total:g} m)",
                    f"segment lengths summing to the span length {L[k - 1]:g} m",
                )
            else:
                span_objs[k - 1] = Span(tuple(lst))

    def support_list(self, where: str, value: object, n: int, default: float) -> list[float]:
        """Support stiffnesses [N/m or N m/rad], one value or one per support; 'rigid' = ∞."""
        if value is None:
            return [default] * n
        items = value if isinstance(value, list) else [value] * n
        if len(items) != n:
            self.p.add(where, value, f"one value or {n} values (one per support, left to right)")
            return [default] * n
        out = []
        for i, v in enumerate(items):
            if isinstance(v, str) and v.strip().lower() in ("rigid", "inf", "clamped"):
                out.append(math.inf)
            elif _is_number(v) and float(v) >= 0 and not (default == math.inf and float(v) == 0):
                out.append(float(v))
            else:
                # a vertical spring must carry the deck (> 0); a rotational one may be 0 (a pin)
                rule = "> 0 [N/m]" if default == math.inf else ">= 0 [N m/rad]"
                self.p.add(f"{where}[{i}]", v, f"a stiffness {rule} or 'rigid'")
                out.append(default)
        return out

    def damping(self, b: Mapping[str, Any], L: list[float], kinds: list[str]) -> float | None:
        """The damping ratio [-]: a user value or EN 1991-2 Table 6.6 (+ Δζ of Figure 6.15 if
        asked)."""
        d = b.get("damping", "EN1991-2")
        extra = self.boolean("[bridge] additional_damping", b.get("additional_damping"), False)
        if _is_number(d):
            z = float(d)
            if not 0 <= z < 0.2:
                self.p.add(
                    "[bridge] damping", d, "a damping ratio in [0, 0.2) (0.01 = 1 %), or 'EN1991-2'"
                )
                return None
            self.damping_note = f"damping ratio {z:.4g} (user value)"
            if extra:
                dz = delta_zeta(max(L))
                self.damping_note += f" + Δζ {dz * 100:.3f} % (EN 1991-2 Figure 6.15)"
                z += dz
            return z
        if not (isinstance(d, str) and d.replace("-", "").replace(" ", "").upper() == "EN19912"):
            self.p.add(
                "[bridge] damping", d, "'EN1991-2' (Table 6.6 lower limit) or a ratio such as 0.01"
            )
            return None
        Lmax = max(L)
        material = b.get("material")
        if material is None:
            if kinds and all(k == "composite" for k in kinds):
                material = "composite"
            elif kinds and all(k == "concrete" for k in kinds):
                material = damping_material(False, Lmax)
                self.notes.append(
                    f"damping: concrete taken as {material} (spans > "
                    f"{CONCRETE_PRESTRESSED_FROM:g} m prestressed, as in the KTH report); set "
                    "[bridge] material to choose"
                )
            else:
                self.p.add(
                    "[bridge] material",
                    None,
                    "one of 'steel', 'composite', 'prestressed', 'reinforced', 'filler beam' "
                    "with damping = 'EN1991-2'",
                )
                return None
        try:
            z = zeta_table_6_6(str(material), Lmax, TABLE_6_6)
        except ValueError as exc:
            self.p.add("[bridge] material", material, str(exc))
            return None
        self.damping_note = (
            f"EN 1991-2 Table 6.6 lower limit, {material}, L = {Lmax:g} m (longest span): "
            f"{z * 100:.3f} %"
        )
        if extra:
            dz = delta_zeta(Lmax)
            z += dz
            self.damping_note += f" + Δζ {dz * 100:.3f} % (EN 1991-2 Figure 6.15)"
        return z
