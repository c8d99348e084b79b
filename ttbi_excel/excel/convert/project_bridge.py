"""The Project and Bridge sheets → the case mapping's ``[project]`` and ``[bridge]`` tables.

The spans table gives the span lengths and either direct EI [N m²] and mass [kg/m] per span
or a section per span (docs/case-file.md); the supports table the support stiffnesses
(``rigid`` for a blank vertical stiffness, 0 for a blank rotational one). Cell values are
scaled to the case file's units (t/m → kg/m, GN·m² → N m², GPa → Pa, MN/m → N/m, % → ratio).
"""

from __future__ import annotations

from typing import Any

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert.cells import _blank, _FieldReader, _number, _text_value
from ttbi_excel.excel.convert.messages import Loc


def _report_text(v: sc.CellValue) -> str:
    """A report-only cell as text: blank → "", a date typed as a date → ``YYYY-MM-DD``."""
    if v is None:
        return ""
    text = str(v)
    return text[:10] if text.endswith("T00:00:00") else text


class _ProjectBridgeSheets(_FieldReader):
    """The project, bridge, spans and supports of the case mapping."""

    def project(self, m: dict[str, Any]) -> dict[str, str]:
        """The ``[project]`` table; returns the Report's texts (name, reference, engineer,
        structure, checker, revision, date)."""
        p: dict[str, Any] = {}
        self.put(p, "name", "in_project_name", "[project] name")
        self.put(p, "description", "in_description", "[project] description")
        if p:
            m["project"] = p
        self.locs["[project]"] = Loc(f"{sc.SHEET_PROJECT} (sheet)")
        rep = {
            k: _report_text(self.raw(n))
            for k, n in (
                ("name", "in_project_name"),
                ("reference", "in_project_ref"),
                ("engineer", "in_engineer"),
                ("structure", "in_structure"),
                ("checker", "in_checker"),
                ("revision", "in_revision"),
                ("date", "in_report_date"),
            )
        }
        return rep

    def bridge(self, m: dict[str, Any]) -> None:
        """The ``[bridge]`` table: continuity, elements, damping (Table 6.6 or a ratio in %),
        material, the spans."""
        b: dict[str, Any] = {}
        m["bridge"] = b
        spans = self.table("in_spans")
        self.locs["[bridge]"] = Loc(str(sc.SPANS.ref if spans is None else spans.ref))
        self.put(b, "continuous", "in_continuous", "[bridge] continuous")
        self.put(b, "element_length", "in_element_length", "[bridge] element_length")
        self.put(b, "additional_damping", "in_additional_damping", "[bridge] additional_damping")
        # damping: Table 6.6 or a user value in %
        method = self.raw("in_damping")
        pct = self.fv("in_damping_percent")
        if self.fv("in_damping") is not None:
            if isinstance(method, str) and method.lower() == sc.DAMPING_TABLE.lower():
                b["damping"] = "EN1991-2"
                self.loc_field("[bridge] damping", "in_damping")
                if pct is not None and not _blank(pct.value):
                    self.note(
                        f"the damping ratio is not used: Damping = {sc.DAMPING_TABLE}", pct.where
                    )
            elif isinstance(method, str) and method.lower() == sc.DAMPING_USER.lower():
                if pct is not None:
                    self.loc_field("[bridge] damping", "in_damping_percent")
                    b["damping"] = _number(pct.value, "number", pct.spec.scale)
            elif method is None:
                self.loc_field("[bridge] damping", "in_damping")
            else:
                self.loc_field("[bridge] damping", "in_damping")
                b["damping"] = method
        mat = self.raw("in_material")
        self.loc_field("[bridge] material", "in_material")
        if mat is not None and not (isinstance(mat, str) and mat.lower() == "auto"):
            b["material"] = mat.lower() if isinstance(mat, str) else mat
        self.spans(b)

    def spans(self, b: dict[str, Any]) -> None:
        """The span lengths [m] and either direct EI [N m²] and mass [kg/m] or a section per span,
        then the supports."""
        t = self.table("in_spans")
        if t is None:
            return
        self.locs["[bridge] spans"] = Loc(t.ref.column(0))
        self.locs["[bridge] sections"] = Loc(str(t.ref))
        rows = [i for i, r in enumerate(t.rows) if self.used(r)]
        spans: list[Any] = []
        kept: list[int] = []
        for i in rows:
            length = _text_value(t.value(i, "length"))
            if length is None:
                self.err(
                    t.cell(i, "length"),
                    None,
                    "a span length [m]: this row has other entries (clear the row or "
                    "give its length)",
                )
                continue
            self.col_loc(t, "length", i, f"[bridge] spans[{len(spans)}]")
            spans.append(_number(length, "number", 1.0))
            kept.append(i)
        b["spans"] = spans
        if not spans:
            return
        track_mass = self.fv("in_track_mass")
        direct_only = all(
            (_text_value(t.value(i, "type")) in (None, "direct", "Direct", "DIRECT"))
            and _blank(t.value(i, "track_mass"))
            and all(_blank(t.value(i, k)) for k in (*sc.SECTION_DIMENSIONS, "height", "tracks"))
            for i in kept
        )
        if direct_only:
            b["EI"] = []
            b["mass"] = []
            for n, i in enumerate(kept):
                for key in ("EI", "mass"):
                    c = t.spec.columns[t.spec.index(key)]
                    self.col_loc(t, key, i, f"[bridge] {key}[{n}]")
                    b[key].append(_number(t.value(i, key), "number", c.scale))
            self.locs["[bridge] EI"] = Loc(t.ref.column(t.spec.index("EI")))
            self.locs["[bridge] mass"] = Loc(t.ref.column(t.spec.index("mass")))
            if track_mass is not None and not _blank(track_mass.value):
                self.note(
                    "the track mass is not used: every span is a direct section whose "
                    "mass includes the track",
                    track_mass.where,
                )
            return
        secs: list[dict[str, Any]] = []
        for n, i in enumerate(kept):
            where = f"[bridge] sections[{n}]"
            self.locs[where] = Loc(str(t.ref.sub(i, 0, 1, len(t.spec.columns))))
            kind = _text_value(t.value(i, "type"))
            sec: dict[str, Any] = {
                "type": kind.lower()
                if isinstance(kind, str)
                else ("direct" if kind is None else kind)
            }
            self.col_loc(t, "type", i, f"{where} type")
            for c in t.spec.columns:
                if c.key in ("length", "type"):
                    continue
                self.col_loc(t, c.key, i, f"{where} {c.key}")
                v = _text_value(t.value(i, c.key))
                if v is not None:
                    sec[c.key] = _number(v, c.kind, c.scale)
            if (
                "track_mass" not in sec
                and sec["type"] != "direct"
                and track_mass is not None
                and not _blank(track_mass.value)
            ):
                s = track_mass.spec
                sec["track_mass"] = _number(track_mass.value, "number", s.scale)
                self.locs[f"{where} track_mass"] = Loc(
                    track_mass.where, track_mass.value, True, s.unit, s.case_unit, s.scale
                )
            secs.append(sec)
        b["sections"] = secs
        self.supports(b, len(spans))

    def supports(self, b: dict[str, Any], n: int) -> None:
        """``[bridge] supports`` of ``n`` spans: vertical [N/m] and rotational [N m/rad] stiffness
        per support."""
        t = self.table("in_supports")
        if t is None:
            return
        used = [i for i, r in enumerate(t.rows) if self.used(r)]
        if not used:
            return
        for i in used:
            if i > n:
                self.err(
                    t.ref.cell(i, 0),
                    t.rows[i][0] if not _blank(t.rows[i][0]) else t.rows[i][1],
                    f"an empty row: {n} span(s) have {n + 1} supports",
                )
        sup: dict[str, list[Any]] = {}
        for key, blank in (("k_vertical", "rigid"), ("k_rotation", 0.0)):
            c = t.spec.columns[t.spec.index(key)]
            vals: list[Any] = []
            for i in range(min(n + 1, len(t.rows))):
                self.col_loc(t, key, i, f"[bridge] supports {key}[{i}]")
                v = _text_value(t.value(i, key))
                vals.append(
                    blank
                    if v is None
                    else (v.lower() if isinstance(v, str) else _number(v, "number", c.scale))
                )
            self.locs[f"[bridge] supports {key}"] = Loc(t.ref.column(t.spec.index(key)))
            sup[key] = vals
        b["supports"] = sup
