"""The ``ttbi modes`` and ``ttbi check`` commands: a case file through the design service.

Loaded only when one of these commands runs (the parser is in :mod:`ttbi_excel.cli.main`).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TextIO

import pandas as pd
from tqdm import tqdm

from solver.design.service import DesignResult, InteractionInputError, run_design
from solver.eurocode.checks import CheckResult
from solver.model.trains import is_hslm
from solver.moving_force.check import EurocodeCheckResult
from solver.moving_force.modal import ModalBasis, compute_modes
from solver.units import ms_to_kmh
from ttbi_excel.cli.main import ttbi_version
from ttbi_excel.io import tables as rt
from ttbi_excel.io.casefile import Case, load_case
from ttbi_excel.io.errors import (
    EXIT_FAIL,
    EXIT_OK,
    InputError,
    InputProblem,
)
from ttbi_excel.io.outputs import check_output_dir, write_error


def _export(tables: dict[str, pd.DataFrame], out: Path) -> list[Path]:
    """Write the CSV tables into ``out``; a failed write is an input problem naming ``-o``."""
    try:
        return rt.export_csv(tables, out)
    except OSError as exc:
        raise write_error(out, "-o", exc) from None


def _out_dir(case_path: Path, out: str | None) -> Path:
    return Path(out) if out else case_path.with_name(case_path.stem + "_results")


def _fmt_table(df: pd.DataFrame, formats: dict[str, str]) -> str:
    shown = df.copy()
    for col, fmt in formats.items():
        if col in shown:
            shown[col] = [("" if v is None or v != v else format(v, fmt)) for v in shown[col]]
    shown = shown.fillna("")
    return shown.to_string(index=False)


def _describe(case: Case, basis: ModalBasis, stream: TextIO) -> None:
    inp = case.check
    b = inp.bridge
    spans = " + ".join(f"{L:g}" for L in b.span_lengths)
    kind = (
        "continuous"
        if b.continuous and b.n_spans > 1
        else ("simply supported" if b.n_spans == 1 else "simply supported spans")
    )
    word = "span" if b.n_spans == 1 else "spans"
    print(f"Bridge   : {b.n_spans} {word} {spans} m, {kind}", file=stream)
    for note in case.section_notes:
        print(f"           {note}", file=stream)
    print(f"Damping  : {b.damping * 100:.3f} % — {case.damping_note}", file=stream)
    cut = "n_modes given" if basis.f_cutoff == float("inf") else f"f <= {basis.f_cutoff:.1f} Hz"
    print(f"Modes    : {basis.n_modes} ({cut}), f1 = {basis.frequencies[0]:.3f} Hz", file=stream)


def cmd_modes(args: argparse.Namespace) -> int:
    """``ttbi modes``: frequencies and shapes of the bridge of a case (no speeds needed)."""
    case = load_case(args.case, for_modes=True)
    out = check_output_dir(_out_dir(Path(args.case), args.out), "-o")
    inp = case.check
    basis = compute_modes(inp.bridge, f_max=inp.f_max, n_modes=inp.n_modes)
    modes = rt.modes_table(basis)
    written = _export({"modes": modes, "mode_shapes": rt.mode_shapes_table(basis)}, out)
    if args.json:
        json.dump(
            {
                "frequencies_hz": [float(f) for f in basis.frequencies],
                "damping_ratio": [float(z) for z in basis.damping],
                "f_cutoff_hz": None if basis.f_cutoff == float("inf") else basis.f_cutoff,
                "tables": [str(p) for p in written],
            },
            sys.stdout,
            indent=2,
        )
        print()
        return EXIT_OK
    print(f"ttbi {ttbi_version()} — modes of {case.name} ({case.source})")
    _describe(case, basis, sys.stdout)
    print()
    print(
        _fmt_table(
            modes.rename(
                columns={
                    "frequency_hz": "f [Hz]",
                    "omega_rad_s": "ω [rad/s]",
                    "damping_percent": "ζ [%]",
                }
            ),
            {"f [Hz]": ".3f", "ω [rad/s]": ".2f", "ζ [%]": ".3f"},
        )
    )
    print(f"\nTables written to {out}/ (modes.csv, mode_shapes.csv)")
    return EXIT_OK


def _compiling_notice(enabled: bool, cached: Callable[[], bool | None], text: str) -> None:
    """``ttbi: TEXT`` on stderr where ``enabled`` and numba's cache lacks the code
    (``cached()`` is False; None, unknown, says nothing)."""
    if enabled and cached() is False:
        print(f"ttbi: {text}", file=sys.stderr, flush=True)


def first_run_notice(enabled: bool) -> None:
    """Tell the engineer on stderr, before ``ttbi check``, ``ttbi run`` or ``ttbi study``
    runs the moving-force passages, when they will first compile the solver's loops (the
    first run after installing or updating): the progress bar stays at 0 for that minute."""
    from solver.moving_force._kernel import compiled_code_cached

    _compiling_notice(
        enabled,
        compiled_code_cached,
        "first run after installing or updating: compiling the solver's loops (about a "
        "minute, once; later runs load them from numba's cache)",
    )


def interaction_notice(enabled: bool) -> None:
    """Tell the engineer on stderr, as ``ttbi check`` or ``ttbi run`` starts an interaction
    study, when its passages will first compile their loops (the first study after
    installing or updating): its progress bar stays at 0 for that half minute."""
    from solver.interaction._kernel import compiled_code_cached

    _compiling_notice(
        enabled,
        compiled_code_cached,
        "first interaction study after installing or updating: compiling the passage's "
        "loops (about half a minute, once; later runs load them from numba's cache)",
    )


class _Progress:
    def __init__(self, enabled: bool, desc: str = "HSLM passages") -> None:
        self.bar: tqdm[Any] | None = None
        self.enabled = enabled
        self.desc = desc

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.bar is None:
            self.bar = tqdm(total=total, unit="passage", desc=self.desc, file=sys.stderr)
        self.bar.total = total
        self.bar.n = done
        self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _verdict(checks: Sequence[CheckResult]) -> str:
    """PASS, or FAIL with how many of the checks that decide fail (comparisons aside)."""
    deciding = [c for c in checks if c.decides]
    n_fail = sum(not c.passed for c in deciding)
    return "PASS" if n_fail == 0 else f"FAIL ({n_fail} of {len(deciding)} checks fail)"


def _print_check(case: Case, result: EurocodeCheckResult, elapsed: float) -> None:
    inp = case.check
    sw = result.sweep
    hslm = all(is_hslm(n) for n in sw.train_names)
    kind = "HSLM" if hslm else "moving-force"
    print(f"ttbi {ttbi_version()} — Eurocode {kind} check of {case.name} ({case.source})")
    _describe(case, result.basis, sys.stdout)
    names = (
        ", ".join(sw.train_names)
        if len(sw.train_names) <= 4
        else (f"{sw.train_names[0]} … {sw.train_names[-1]} ({len(sw.train_names)} trains)")
    )
    n_ref = int(sw.computed[:, sw.refined].sum())
    coarse = [v for v, r in zip(sw.speeds, sw.refined, strict=True) if not r]
    print(f"Trains   : {names}")
    print(
        f"Speeds   : {ms_to_kmh(min(coarse)):.1f}–{ms_to_kmh(max(coarse)):.1f} km/h, "
        f"{len(coarse)} speeds + {n_ref} refined passages near resonance; "
        f"line speed {ms_to_kmh(inp.line_speed):.1f} km/h; {inp.track} track"
    )
    print(
        f"LM71     : α = {inp.alpha:g}, {inp.dynamic_factor} = {result.Phi:.3f} "
        f"(L_Φ = {result.L_phi:.2f} m)"
    )
    for note in case.notes:
        print(f"Note     : {note}")
    print()
    table = rt.checks_table(result)
    shown = table[
        [
            "check",
            "span",
            "value",
            "limit",
            "unit",
            "utilisation",
            "result",
            "train",
            "speed_kmh",
            "position_m",
        ]
    ].rename(columns={"utilisation": "util", "speed_kmh": "v [km/h]", "position_m": "x [m]"})
    shown["span"] = [("" if s is None or s != s else str(int(s))) for s in shown["span"]]
    shown["result"] = [
        r + (" (provisional)" if p else "")
        for r, p in zip(shown["result"], table["provisional"], strict=True)
    ]
    print(
        _fmt_table(
            shown,
            {"value": ".4g", "limit": ".4g", "util": ".3f", "v [km/h]": ".1f", "x [m]": ".2f"},
        )
    )
    print(f"\nMoving force: {_verdict(result.checks)}")
    d = result.decision
    print(
        f"Dynamic analysis required (EN 1991-2 Figure 6.9, {d.reading} reading): "
        f"{rt.decision_word(d)} — {d.reason}. Information only: the analysis was run."
    )
    print(f"Fig. 6.9 : path {' → '.join(d.path[1:])}")
    if result.annex_f is not None:
        print(f"Annex F  : {result.annex_f.text} (information)")
    for fl in result.frequency_limits:
        if fl.within is None:
            print(f"Fig. 6.10: span {fl.span} ({fl.L:g} m) outside the figure's 4–100 m range")
        else:
            where = "within" if fl.within else "OUTSIDE"
            print(
                f"Fig. 6.10: n0 = {fl.n0:.2f} Hz {where} the limits "
                f"[{fl.n0_lower:.2f}, {fl.n0_upper:.2f}] Hz of span {fl.span} ({fl.L:g} m)"
            )
    worst = max(result.dynamic_factors, key=lambda f: f.phi_dyn)
    print(
        f"φ'_dyn   : largest {worst.phi_dyn:.3f} ({worst.train} at "
        f"{ms_to_kmh(worst.speed):.1f} km/h, span {worst.span})"
    )
    _print_variants(result)
    _print_span_peaks(result)
    _print_load_effects(result)
    for w in result.warnings:
        print(f"Warning  : {w}")
    runs = f" × {len(result.variants)} bridge variants" if result.variants else ""
    print(f"Run time : {elapsed:.2f} s for {int(sw.computed.sum())} passages{runs}")


def _print_variants(result: EurocodeCheckResult) -> None:
    """The bridge variants (EN 1991-2 6.4.6.3) each with its verdict; the checks above are
    their envelope."""
    if not result.variants:
        return
    print("Variants (EN 1991-2 6.4.6.3): the checks above are the envelope over them")
    for o in result.variants:
        verdict = "PASS" if o.passed else "FAIL"
        print(
            f"  {o.variant.describe()}: f1 = {o.f1:.3f} Hz, {verdict}, largest utilisation "
            f"{o.max_utilisation:.3f} ({o.governing_check})"
        )


def _print_span_peaks(result: EurocodeCheckResult) -> None:
    """Each span's largest deck acceleration and displacement, with train, speed, position."""
    for p in result.span_peaks:
        value, unit = (p.value * 1e3, "mm") if p.unit == "m" else (p.value, p.unit)
        limit = "" if p.limit is None else f" / {p.limit:.2f} {unit} = {p.utilisation:.3f}"
        print(
            f"Span {p.span:<4}: {p.quantity} {value:.3f} {unit}{limit} — {p.train} at "
            f"{ms_to_kmh(p.speed):.1f} km/h, x = {p.position:.2f} m"
            + (f", variant {p.variant}" if p.variant else "")
        )


def _print_load_effects(result: EurocodeCheckResult) -> None:
    """The design moments and shears per span (EN 1991-2 6.4.6.5(3)), in kN m and kN."""
    if not result.design_load_effects:
        return
    print(
        "Design load effects (EN 1991-2 6.4.6.5(3)): the larger of Φ·LM71 and "
        "(1 + φ'_dyn + φ''/2) × static HSLM"
    )
    print(
        f"  {'span':>4} {'effect':<15} {'Φ·LM71':>9} {'dynamic':>9} {'φ_dyn':>6} "
        f"{'design':>9} {'unit':<5} governing"
    )
    for e in result.design_load_effects:
        unit = "kN m" if e.unit == "N m" else "kN"
        print(
            f"  {e.span:>4} {e.effect:<15} {e.lm71 * 1e-3:9.0f} {e.dynamic_design * 1e-3:9.0f} "
            f"{e.phi_dyn:6.3f} {e.design_value * 1e-3:9.0f} {unit:<5} "
            + (
                f"dynamic ({e.train} at {ms_to_kmh(e.speed):.1f} km/h)"
                if e.governing == "dynamic"
                else "Φ·LM71"
            )
            + (f", variant {e.variant}" if e.variant else "")
        )


def json_text(obj: Any, depth: int = 2) -> str:
    """``obj`` as JSON indented by two spaces down to ``depth`` levels, anything deeper and
    a list of plain values on one line (a record of the envelope, a check, the
    frequencies): the same JSON as ``json.dumps(obj, indent=2)``, written by json's compiled
    encoder, which ``indent`` turns off (for the benchmark case's 1630 envelope records 0.6
    of the time, docs/performance.md)."""

    def text(value: Any, level: int) -> str:
        flat = isinstance(value, list) and not any(isinstance(v, dict | list) for v in value)
        if level >= depth or flat or not isinstance(value, dict | list) or not value:
            return json.dumps(value)
        pad = "  " * (level + 1)
        if isinstance(value, dict):
            # each key as json writes it (a number or None as its JSON text, quoted)
            items = [
                f"{pad}{json.dumps({k: 0})[1:-4]}: {text(v, level + 1)}" for k, v in value.items()
            ]
        else:
            items = [pad + text(v, level + 1) for v in value]
        opening, closing = ("{", "}") if isinstance(value, dict) else ("[", "]")
        return opening + "\n" + ",\n".join(items) + "\n" + "  " * level + closing

    return text(obj, 0)


def cmd_check(args: argparse.Namespace) -> int:
    """``ttbi check``: the moving-force HSLM design check of a case (and its interaction
    study when the case asks for one), through the design service."""
    case = load_case(args.case)
    out = check_output_dir(_out_dir(Path(args.case), args.out), "-o")
    progress = _Progress(enabled=not args.quiet)
    bars: list[_Progress] = []
    first_run_notice(enabled=not args.quiet)

    def interaction_bar(train: int) -> _Progress:
        progress.close()
        interaction_notice(enabled=not args.quiet)
        bars.append(_Progress(enabled=not args.quiet, desc=f"interaction HSLM-A{train}"))
        return bars[-1]

    try:
        design = run_design(case.design(), progress=progress, interaction_progress=interaction_bar)
    except InteractionInputError as exc:
        problem = InputProblem("[interaction]", "(study)", str(exc))
        raise InputError(case.source, [problem]) from None
    finally:
        progress.close()
        for bar in bars:
            bar.close()
    result, study = design.check, design.interaction
    tables = rt.check_tables(result)
    if study is not None:
        tables["interaction_passages"] = study.passages
        tables["interaction_envelope"] = study.envelope()
    written = _export(tables, out)
    if args.json:
        payload = {
            "ttbi_version": ttbi_version(),
            "case": case.source,
            "name": case.name,
            **rt.result_json(result),
            "interaction": None if study is None else _interaction_json(design),
            "notes": list(case.notes),
            "run_time_s": design.elapsed,
            "tables": [str(p) for p in written],
        }
        # one string, one write (json.dump to the stream writes each piece: a quarter slower)
        sys.stdout.write(json_text(payload) + "\n")
    else:
        _print_check(case, result, design.elapsed)
        if study is not None:
            _print_interaction(design)
        print(f"\nOverall  : {_verdict(design.checks)}")
        print(f"Tables   : {out}/ ({', '.join(p.name for p in written)})")
    return EXIT_FAIL if args.strict and not design.passed else EXIT_OK


def _interaction_json(design: DesignResult) -> dict[str, Any]:
    """The interaction study for ``--json`` (docs/cli.md): indices per speed in SI units."""
    study = design.interaction
    assert study is not None
    return {
        "train": study.study.vehicle().name,
        "n_realisations": study.study.n_realisations,
        "qualities": [q.name for q in study.study.qualities],
        "seed": study.study.seed,
        "seeds": {k: [str(x) for x in v] for k, v in study.seeds.items()},
        "checks": [c.to_dict() for c in design.interaction_checks],
        "indices": study.records(),
        "run_time_s": study.elapsed,
    }


def _print_interaction(design: DesignResult) -> None:
    study = design.interaction
    assert study is not None
    st = study.study
    print()
    print(
        f"Interaction: {st.vehicle().name}, {st.n_realisations} profiles per quality "
        f"({', '.join(q.name for q in st.qualities)}), seed {st.seed}, "
        f"{len(st.speeds)} speeds, {study.elapsed:.0f} s"
    )
    env = study.envelope()
    print(f"  {'speed':>7} {'ΔQ/Q0 20Hz':>10} {'ΔQ/Q0':>7} {'loss':>7} {'car body':>9} {'deck':>7}")
    print(f"  {'km/h':>7} {'-':>10} {'-':>7} {'ms':>7} {'m/s²':>9} {'m/s²':>7}")
    for r in env.to_dict("records"):
        print(
            f"  {r['speed_kmh']:7.1f} {r['delta_q_filtered']:10.3f} {r['delta_q_unfiltered']:7.3f} "
            f"{1e3 * r['contact_loss_duration']:7.1f} {r['car_body_acceleration']:9.3f} "
            f"{r['deck_acceleration']:7.2f}"
        )
    for c in design.interaction_checks:
        # a comparison is shown, never judged: its line carries no PASS/FAIL
        verdict = "comparison" if not c.decides else ("PASS" if c.passed else "FAIL")
        speed = "" if c.speed is None else f" at {ms_to_kmh(c.speed):.1f} km/h"
        scale, unit = (1e3, "ms") if c.unit == "s" else (1.0, "" if c.unit == "-" else c.unit)
        print(
            f"{verdict:18} {c.name}: {scale * c.value:.4g} / {scale * c.limit:.4g}"
            f"{' ' + unit if unit else ''} = {c.utilisation:.3f} — {c.train}{speed}"
        )
    print(f"Interaction : {_verdict(design.interaction_checks)}")
