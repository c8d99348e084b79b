"""Study files: a TOML description of a parametric study over many bridges.

A study file spans bridge types × spans × numbers of spans × sections (given heights or
"sized") and names the analyses to run on every bridge; ``ttbi study FILE`` expands it into
independent cases and runs them (``docs/studies.md``)::

    [study]
    name = "Slab bridges 10-30 m"

    [bridges]
    types = ["slab", "beam"]        # the report's sections (Figure 3.1)
    spans = [10.0, 20.0, 30.0]      # m
    n_spans = [1, 2]
    heights = "sized"               # or a list of heights [m]

    [analysis]                      # the moving-force check, keys as in a case file
    trains = ["HSLM-A"]             # one case per train
    line_speed_kmh = 320

    [sizing]
    criteria = ["deck_acceleration", "comfort_deflection_hslm"]

    [interaction]                   # keys as in a case file
    qualities = ["lower", "higher"]
    realisations = 24

    [run]
    executor = "local"              # serial | local | dask
    workers = 0                     # local processes, 0 = all cores
    scheduler = ""                  # Dask scheduler address, e.g. "tcp://host:8786"

Every problem is reported at once in one :class:`~ttbi_excel.io.errors.InputError`, each naming
its key.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from solver.eurocode.checks import MOVING_FORCE_CHECKS
from solver.executors import EXECUTORS
from solver.interaction.settings import APPROACH_LENGTH, minimum_track_length
from solver.model.trains import train_names, trains_by_name
from solver.studies.parametric import (
    BridgeVariant,
    EurocodeOptions,
    InteractionOptions,
    ParametricStudy,
    default_results_path,
)
from solver.studies.sizing import CRITERIA, DEFAULT_CRITERIA, SEARCHES, SizingOptions
from solver.units import kmh_to_ms
from ttbi_excel.io.casefile import _Reader, read_toml
from ttbi_excel.io.errors import InputError, InputProblem

__all__ = ["RunOptions", "StudyFile", "load_study", "parse_study"]

CRITERION_NAMES = {k.name: k.key for k in MOVING_FORCE_CHECKS}
"""The name of each sizing criterion → its key (a study file may give either)."""

_KEYS: dict[str, set[str]] = {
    "": {"study", "bridges", "analysis", "sizing", "interaction", "run"},
    "study": {"name", "description"},
    "bridges": {
        "types",
        "spans",
        "n_spans",
        "heights",
        "tracks",
        "track",
        "material",
        "continuous",
        "non_structural_mass",
        "direct",
    },
    "direct": {"name", "EI", "mass"},
    "analysis": {"enabled", "trains", "speed_kmh", "line_speed_kmh", "comfort", "points_per_span"},
    "sizing": {
        "criteria",
        "height_min",
        "height_max",
        "scan_ratio",
        "tolerance",
        "search",
        "below_band",
    },
    "run": {"executor", "workers", "scheduler", "results", "retry_failed"},
}
_REPORT_KINDS = ("slab", "beam", "composite")
_MATERIALS = ("reinforced", "prestressed", "steel", "composite", "filler beam")


@dataclass(frozen=True)
class RunOptions:
    """The ``[run]`` table: where the cases run and where the results go.

    Attributes
    ----------
    executor : str
        ``"serial"``, ``"local"`` or ``"dask"``.
    workers : int
        Local processes (0 = all cores).
    scheduler : str
        Dask scheduler address named in the file. Dask exchanges pickled data, so the
        command line connects to it only when asked to (docs/reliability.md).
    results : Path
        The results table (default ``<study file>.results.sqlite`` beside the file).
    retry_failed : bool
        Run failed cases again.
    """

    executor: str
    workers: int
    scheduler: str
    results: Path
    retry_failed: bool


@dataclass(frozen=True)
class StudyFile:
    """A study read from a file: the solver's study and how to run it."""

    study: ParametricStudy
    run: RunOptions
    source: str
    notes: tuple[str, ...] = ()


class _StudyReader(_Reader):
    def __init__(
        self, data: Mapping[str, Any], source: str, path: Path | None, scheduler: str = ""
    ) -> None:
        super().__init__(data, source)
        self.path = path
        self.cli_scheduler = scheduler

    # -- helpers -------------------------------------------------------------------------
    def number_list(self, where: str, value: object, unit: str) -> list[float]:
        vals = value if isinstance(value, list) else [value]
        if not vals:
            self.p.add(where, value, f"one or more numbers [{unit}]")
            return []
        out = []
        for i, v in enumerate(vals):
            x = self.number(f"{where}[{i}]" if isinstance(value, list) else where, v, unit)
            if x is not None:
                out.append(x)
        return out

    def integer(self, where: str, value: object, lo: int, hi: int) -> int | None:
        if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
            self.p.add(where, value, f"an integer {lo}..{hi}")
            return None
        return value

    # -- sections ------------------------------------------------------------------------
    def bridges(self) -> list[BridgeVariant]:
        w = "[bridges]"
        b = self.table(self.data, "bridges", w)
        if not b:
            self.p.add(w, "(missing)", "a [bridges] table with types and spans")
            return []
        self.unknown_keys(b, _KEYS["bridges"], w)
        types_raw = b.get("types", ["slab"] if "direct" not in b else [])
        types = types_raw if isinstance(types_raw, list) else [types_raw]
        kinds: list[str] = []
        for i, k in enumerate(types):
            if isinstance(k, str) and k.strip().lower() in _REPORT_KINDS:
                kinds.append(k.strip().lower())
            else:
                self.p.add(f"{w} types[{i}]", k, "'slab', 'beam' or 'composite'")
        spans = self.number_list(f"{w} spans", b.get("spans"), "m") if "spans" in b else []
        if "spans" not in b:
            self.p.add(f"{w} spans", "(missing)", "a list of span lengths [m]")
        ns_raw = b.get("n_spans", [1])
        ns_list = ns_raw if isinstance(ns_raw, list) else [ns_raw]
        n_spans = [
            n
            for i, v in enumerate(ns_list)
            if (n := self.integer(f"{w} n_spans[{i}]", v, 1, 10)) is not None
        ]
        h_raw = b.get("heights", "sized")
        heights: list[float] | None
        if isinstance(h_raw, str) and h_raw.strip().lower() == "sized":
            heights = None
        else:
            heights = self.number_list(f"{w} heights", h_raw, "m")
        tracks = self.integer(f"{w} tracks", b.get("tracks", 2), 1, 2) or 2
        track = self.choice(f"{w} track", b.get("track"), ("slab", "ballasted"), "slab")
        material = b.get("material")
        if material is not None and (
            not isinstance(material, str) or material.strip().lower() not in _MATERIALS
        ):
            self.p.add(f"{w} material", material, "one of " + ", ".join(_MATERIALS))
            material = None
        continuous = self.boolean(f"{w} continuous", b.get("continuous"), True)
        nsm = self.number(
            f"{w} non_structural_mass", b.get("non_structural_mass", 0.0), "kg/m", lo_open=False
        )
        common: dict[str, Any] = {
            "tracks": tracks,
            "track": track,
            "material": material.strip().lower() if isinstance(material, str) else None,
            "continuous": continuous,
            "non_structural_mass": 0.0 if nsm is None else nsm,
        }
        out: list[BridgeVariant] = []
        hs: list[float | None] = [None] if heights is None else list(heights)
        for k in kinds:
            for L in spans:
                for n in n_spans:
                    for h in hs:
                        out.append(BridgeVariant(k, L, n, h, **common))
        direct = b.get("direct", [])
        if not isinstance(direct, list):
            self.p.add(f"{w} direct", direct, "an array of tables [[bridges.direct]]")
            direct = []
        for j, d in enumerate(direct):
            dw = f"[[bridges.direct]] {j + 1}"
            if not isinstance(d, dict):
                self.p.add(dw, d, "a table with name, EI [N m²] and mass [kg/m]")
                continue
            self.unknown_keys(d, _KEYS["direct"], dw)
            EI = self.number(f"{dw} EI", d.get("EI"), "N m²")
            mass = self.number(f"{dw} mass", d.get("mass"), "kg/m")
            name = str(d.get("name", f"direct {j + 1}"))
            if EI is None or mass is None:
                continue
            for L in spans:
                for n in n_spans:
                    out.append(
                        BridgeVariant("direct", L, n, None, EI=EI, mass=mass, label=name, **common)
                    )
        if not out and not self.p.items:
            self.p.add(w, "(no bridge)", "at least one type (or direct section) and one span")
        ids = [v.id for v in out]
        if len(set(ids)) != len(ids):
            self.p.add(w, "(duplicates)", "each span, number of spans and height listed once")
        return out

    def eurocode(self) -> EurocodeOptions | None:
        w = "[analysis]"
        a = self.table(self.data, "analysis", w)
        self.unknown_keys(a, _KEYS["analysis"], w)
        if not self.boolean(f"{w} enabled", a.get("enabled"), True):
            return None
        names = a.get("trains", ["HSLM-A"])
        names = [names] if isinstance(names, str) else names
        trains: list[str] = []
        valid = ", ".join(train_names())
        if not isinstance(names, list) or not names:
            self.p.add(f"{w} trains", names, "a list of train names: " + valid)
            names = []
        for i, nm in enumerate(names):
            try:
                trains.extend(t.name for t in trains_by_name(str(nm)))
            except ValueError:
                self.p.add(f"{w} trains[{i}]", nm, "a train name: " + valid)
        sp = self.speeds({"line_speed_kmh": 320.0, **a})
        comfort = a.get("comfort", "very good")
        ppsp = self.integer(f"{w} points_per_span", a.get("points_per_span", 10), 2, 200)
        if sp is None or not trains or ppsp is None:
            return None
        speeds, line = sp
        try:
            return EurocodeOptions(
                trains=tuple(dict.fromkeys(trains)),
                speeds=tuple(kmh_to_ms(v) for v in speeds),
                line_speed=kmh_to_ms(line),
                comfort_level=str(comfort),
                points_per_span=ppsp,
            )
        except ValueError as exc:
            self.p.add(f"{w} comfort", comfort, str(exc))
            return None

    def sizing(self, needed: bool) -> SizingOptions | None:
        w = "[sizing]"
        s = self.table(self.data, "sizing", w)
        self.unknown_keys(s, _KEYS["sizing"], w)
        if not needed:
            if s:
                self.notes.append("[sizing] is ignored: every bridge has its heights")
            return None
        crit = s.get("criteria", list(DEFAULT_CRITERIA))
        # a check by its key, or by the name shown for it (study files written before keys)
        crit = [CRITERION_NAMES.get(c, c) for c in crit] if isinstance(crit, list) else crit
        crit = [crit] if isinstance(crit, str) else crit
        ok = isinstance(crit, list) and bool(crit) and all(c in CRITERIA for c in crit)
        if not ok:
            self.p.add(f"{w} criteria", crit, "a list of: " + ", ".join(repr(c) for c in CRITERIA))
            crit = list(DEFAULT_CRITERIA)
        lo = self.number(f"{w} height_min", s.get("height_min", 0.3), "m")
        hi = self.number(f"{w} height_max", s.get("height_max", 6.0), "m")
        ratio = self.number(f"{w} scan_ratio", s.get("scan_ratio", 1.1), "-", 1.0, 2.0)
        tol = self.number(f"{w} tolerance", s.get("tolerance", 0.005), "-", 0.0, 0.04)
        search = self.choice(f"{w} search", s.get("search"), SEARCHES, "stiff-side")
        below = self.boolean(f"{w} below_band", s.get("below_band"), False)
        if lo is None or hi is None or ratio is None or tol is None:
            return None
        if hi <= lo:
            self.p.add(f"{w} height_max", hi, f"a height above height_min = {lo:g} [m]")
            return None
        return SizingOptions(tuple(crit), lo, hi, ratio, tol, below_band=below, search=search)

    def interaction_options(self) -> InteractionOptions | None:
        inter = self.interaction()
        if inter is None:
            return None
        given = self.given("interaction", "track_length")
        return InteractionOptions(
            train=inter.train,
            speeds=inter.speeds,
            qualities=inter.qualities,
            n_realisations=inter.n_realisations,
            seed=inter.seed,
            psd=inter.psd,
            track=inter.track,
            track_length=None if given is None else inter.track_length,
            settings=inter.settings,
            references=inter.references,
        )

    def run_options(self) -> RunOptions:
        w = "[run]"
        r = self.table(self.data, "run", w)
        self.unknown_keys(r, _KEYS["run"], w)
        executor = self.choice(f"{w} executor", r.get("executor"), EXECUTORS, "local")
        workers = self.integer(f"{w} workers", r.get("workers", 0), 0, 1024)
        scheduler = r.get("scheduler", "")
        if not isinstance(scheduler, str):
            self.p.add(
                f"{w} scheduler", scheduler, "a Dask scheduler address such as 'tcp://host:8786'"
            )
            scheduler = ""
        if executor == "dask" and not scheduler and not self.cli_scheduler:
            self.p.add(
                f"{w} scheduler",
                scheduler,
                "the Dask scheduler address, e.g. "
                "'tcp://host:8786' (or --scheduler on the command line)",
            )
        res = r.get("results")
        if res is not None and not isinstance(res, str):
            self.p.add(f"{w} results", res, "a file name for the results table")
            res = None
        base = self.path if self.path is not None else Path(self.p.source)
        if res is None:
            results = default_results_path(base)
        else:
            results = Path(res) if Path(res).is_absolute() else base.parent / res
        retry = self.boolean(f"{w} retry_failed", r.get("retry_failed"), False)
        return RunOptions(executor, workers or 0, scheduler, results, retry)

    def read_study(self) -> StudyFile:
        self.unknown_keys(self.data, _KEYS[""], "")
        st = self.table(self.data, "study", "[study]")
        self.unknown_keys(st, _KEYS["study"], "[study]")
        name = st.get("name", self.p.source)
        bridges = self.bridges()
        eurocode = self.eurocode()
        sizing = self.sizing(any(b.sized for b in bridges))
        inter = self.interaction_options()
        run = self.run_options()
        if any(b.sized for b in bridges) and eurocode is None and not self.p.items:
            self.p.add("[analysis] enabled", False, "true: sizing needs the moving-force check")
        if inter is not None and inter.train is None and eurocode is None and not self.p.items:
            self.p.add(
                "[interaction] train",
                "critical",
                "a named train (HSLM-A1 … HSLM-A10) when [analysis] is disabled",
            )
        if inter is not None and bridges and inter.track_length is not None:
            need = max(minimum_track_length(b.bridge(1.0)) for b in bridges)
            if inter.track_length < need - 1e-9:
                self.p.add(
                    "[interaction] track_length",
                    inter.track_length,
                    f"at least the longest bridge + 2 × {APPROACH_LENGTH:g} m = {need:g} [m]",
                )
        self.p.raise_if_any()
        try:
            study = ParametricStudy(str(name), tuple(bridges), eurocode, sizing, inter)
        except ValueError as exc:
            raise InputError(
                self.p.source, [InputProblem("[study]", "(definition)", str(exc))]
            ) from None
        return StudyFile(study, run, self.p.source, tuple(self.notes))


def parse_study(
    data: Mapping[str, Any], source: str = "study", path: Path | None = None, scheduler: str = ""
) -> StudyFile:
    """Check a parsed study mapping and build the solver's study.

    Parameters
    ----------
    data : mapping
        The parsed study file.
    source : str
        Its name in messages.
    path : Path, optional
        The file (the results table defaults to a file beside it).
    scheduler : str
        A Dask scheduler given on the command line: ``executor = "dask"`` then needs no
        ``[run] scheduler`` (``RunOptions.scheduler`` stays the file's).

    Raises
    ------
    InputError
        With every problem found (key, value, expectation).
    """
    return _StudyReader(data, source, path, scheduler).read_study()


def load_study(path: str | Path, scheduler: str = "") -> StudyFile:
    """Read and check a TOML study file (``scheduler``: as for :func:`parse_study`)."""
    p = Path(path)
    return parse_study(read_toml(p), p.name, p, scheduler)
