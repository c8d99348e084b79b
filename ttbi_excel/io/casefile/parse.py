"""A case mapping → :class:`~ttbi_excel.io.casefile.case.Case`; TOML files read.

:class:`_Reader` reads every table of a case (the study-file reader builds on it);
:func:`parse_case` checks a mapping, :func:`read_toml` reads a file, :func:`load_case` both.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from solver.eurocode.en1990_a2 import COMFORT_LEVELS
from solver.eurocode.en1991_2 import ALPHA_VALUES
from solver.limits import MAX_MODES, MAX_PASSAGES
from solver.moving_force.check import EurocodeCheckInput
from solver.moving_force.solver import SweepSettings
from solver.units import kmh_to_ms
from ttbi_excel.io.casefile.bridge import _BridgeReader
from ttbi_excel.io.casefile.case import Case
from ttbi_excel.io.casefile.decision import _DecisionReader
from ttbi_excel.io.casefile.deck_end import _DeckEndReader
from ttbi_excel.io.casefile.figure import _FigureReader
from ttbi_excel.io.casefile.interaction import _InteractionReader
from ttbi_excel.io.casefile.reader import _KEYS
from ttbi_excel.io.casefile.trains import DEFAULT_SPEED_MIN_KMH, _TrainReader
from ttbi_excel.io.casefile.variants import _VariantReader
from ttbi_excel.io.errors import InputError, InputProblem

F_MAX_HZ = 1000.0
"""Highest cut-off frequency of the modes a case may give [Hz] (far above what EN 1991-2
6.4.6.5 asks for; each mode near it costs thousands of load steps per passage)."""

ALPHA_RANGE = (0.5, 2.0)
"""Classification factors α a case may give [-] (the standard's values lie within)."""


class _Reader(
    _BridgeReader,
    _TrainReader,
    _InteractionReader,
    _FigureReader,
    _DecisionReader,
    _VariantReader,
    _DeckEndReader,
):
    """A case mapping, read table by table into a :class:`Case`; every problem is collected
    and raised at once."""

    def read(self, for_modes: bool = False) -> Case:
        """The whole case; raises :class:`InputError` with every problem found.

        ``for_modes``: the case serves the bridge's modes only, so it needs no speed range
        (without one, the check input holds a single placeholder speed).
        """
        self.unknown_keys(self.data, _KEYS[""], "")
        proj = self.table(self.data, "project", "[project]")
        self.unknown_keys(proj, _KEYS["project"], "[project]")
        a = self.table(self.data, "analysis", "[analysis]")
        self.unknown_keys(a, _KEYS["analysis"], "[analysis]")
        self.damping_note = ""
        self.section_notes = []
        self.sections = []
        track = self.choice("[analysis] track", a.get("track"), ("slab", "ballasted"), "slab")
        bridge = self.bridge(track)
        trains = self.trains(
            None if bridge is None else bridge.span_lengths.tolist(),
            True if bridge is None else bridge.continuous,
        )
        if for_modes and "speed_kmh" not in a and "line_speed_kmh" not in a:
            sp: tuple[list[float], float] | None = ([DEFAULT_SPEED_MIN_KMH], DEFAULT_SPEED_MIN_KMH)
        else:
            sp = self.speeds(a)
        comfort = self.choice(
            "[analysis] comfort", a.get("comfort"), tuple(COMFORT_LEVELS), "very good"
        )
        dyn = a.get("dynamic_factor", "Phi3")
        if dyn not in ("Phi2", "Phi3"):
            self.p.add("[analysis] dynamic_factor", dyn, "'Phi2' (carefully maintained) or 'Phi3'")
        f_max = a.get("f_max")
        f_max_v = None if f_max is None else self.f_max(f_max)
        n_modes = a.get("n_modes")
        if n_modes is not None and (
            isinstance(n_modes, bool)
            or not isinstance(n_modes, int)
            or not 1 <= n_modes <= MAX_MODES
        ):
            self.p.add("[analysis] n_modes", n_modes, f"an integer 1..{MAX_MODES}")
            n_modes = None
        alpha = self.number(
            "[analysis] alpha",
            a.get("alpha", 1.0),
            "-",
            *ALPHA_RANGE,
            lo_open=False,
            hint="EN 1991-2 6.3.2(3) gives " + ", ".join(f"{v:g}" for v in ALPHA_VALUES),
        )
        pps = a.get("points_per_span", 10)
        if isinstance(pps, bool) or not isinstance(pps, int) or not 2 <= pps <= 200:
            self.p.add("[analysis] points_per_span", pps, "an integer 2..200 (intervals per span)")
            pps = 10
        refine = self.boolean("[analysis] refine", a.get("refine"), True)
        acc = a.get("acceleration_limit")
        acc_v = None if acc is None else self.number("[analysis] acceleration_limit", acc, "m/s²")
        spp = self.number(
            "[analysis] samples_per_period",
            a.get("samples_per_period", SweepSettings().samples_per_period),
            "-",
            4.0,
            lo_open=False,
        )
        fig = self.figure_a23()
        decision = self.decision_inputs(a)
        variants = self.variants()
        if bridge is not None:
            for v in variants:
                try:
                    v.apply(bridge)
                except ValueError as exc:
                    self.p.add("[[variant]] added_mass", v.added_mass, str(exc))
        deck_end = self.deck_end_inputs()
        inter = self.interaction()
        if inter is not None and bridge is not None:
            inter = self._fit_track(inter, bridge)
        if sp is not None and trains:
            self.passages(len(trains), len(sp[0]), len(variants))
        self.p.raise_if_any()
        if bridge is None or sp is None or alpha is None or spp is None or not trains:
            # every path that leaves one of these unset has recorded a problem
            raise InputError(self.p.source, self.p.items)
        speeds_kmh, line_kmh = sp
        check = EurocodeCheckInput(
            bridge=bridge,
            trains=trains,
            speeds=tuple(kmh_to_ms(v) for v in speeds_kmh),
            line_speed=kmh_to_ms(line_kmh),
            track=track,  # type: ignore[arg-type]
            comfort_level=comfort,
            f_max=f_max_v,
            n_modes=n_modes,
            alpha=alpha,
            dynamic_factor=dyn,
            points_per_span=pps,
            refine=refine,
            acceleration_limit=acc_v,
            figure_a23=fig,
            settings=SweepSettings(samples_per_period=spp),
            variants=variants,
            speeds_listed=isinstance(a.get("speed_kmh"), list),
            **decision,
            **deck_end,
        )
        return Case(
            name=str(proj.get("name", "") or Path(self.p.source).stem),
            source=self.p.source,
            check=check,
            damping_note=self.damping_note,
            section_notes=tuple(self.section_notes),
            sections=tuple(self.sections),
            notes=tuple(self.notes),
            raw=self.data,
            interaction=inter,
        )

    def f_max(self, value: object) -> float | None:
        """``[analysis] f_max`` in (0, F_MAX_HZ] [Hz]; None after reporting."""
        return self.number(
            "[analysis] f_max",
            value,
            "Hz",
            0.0,
            F_MAX_HZ,
            hint="the modes' cut-off; EN 1991-2 6.4.6.5 asks for max(30 Hz, 1.5 n0, n3)",
        )

    def passages(self, n_trains: int, n_speeds: int, n_variants: int) -> None:
        """Report a check of more than MAX_PASSAGES passages at ``[analysis] trains``."""
        passages = n_trains * n_speeds * (1 + n_variants)
        if passages > MAX_PASSAGES:
            self.p.add(
                "[analysis] trains",
                f"({n_trains} trains × {n_speeds} speeds"
                + (f" × {1 + n_variants} bridges" if n_variants else "")
                + f" = {passages} passages)",
                f"at most {MAX_PASSAGES} passages: fewer trains, a coarser speed step "
                "or fewer variants",
            )


def parse_case(data: Mapping[str, Any], source: str = "case", for_modes: bool = False) -> Case:
    """Check a parsed case mapping and build the solver input (``for_modes``: for the modes
    only, no speed range needed).

    Raises
    ------
    InputError
        With every problem found (field, value, expectation).
    """
    return _Reader(data, source).read(for_modes)


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML input file; an unreadable file or bad syntax is an :class:`InputError`."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(
            str(p), [InputProblem(str(p), "(file)", f"a readable file ({exc.strerror})")]
        ) from None
    try:
        # TOML is UTF-8; a byte-order mark (as some Windows editors write) is accepted
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        encoding = "UTF-16" if raw[:2] in (b"\xff\xfe", b"\xfe\xff") else "not UTF-8"
        raise InputError(
            str(p),
            [
                InputProblem(
                    str(p),
                    f"(text {encoding}, byte {exc.start + 1})",
                    "a UTF-8 text file (TOML is UTF-8): save it as UTF-8 in the editor",
                )
            ],
        ) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(
            str(p), [InputProblem(str(p), "(TOML syntax)", f"valid TOML: {exc}")]
        ) from None
    except RecursionError:
        raise InputError(
            str(p), [InputProblem(str(p), "(nesting)", "tables and arrays nested less deeply")]
        ) from None


def load_case(path: str | Path, for_modes: bool = False) -> Case:
    """Read and check a TOML case file (``for_modes``: for the modes only, no speeds needed).

    Raises
    ------
    InputError
        If the file cannot be read or parsed, or holds invalid input (all problems listed).
    """
    return parse_case(read_toml(path), Path(path).name, for_modes)
