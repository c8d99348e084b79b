"""The Report and Log sheets: the printable report (title, key facts, checks, notes) and the
Log (run, versions, seeds, messages, derived values, every input, the equivalent case file)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from solver.eurocode.checks import DECK_ACCELERATION
from solver.moving_force.check import EurocodeCheckResult
from solver.units import ms_to_kmh
from ttbi_excel.excel import schema as sc
from ttbi_excel.excel.convert import Conversion, Message
from ttbi_excel.excel.writer import report_sections as rs
from ttbi_excel.excel.writer.cells import Rows, RunInfo, _rows, cell_value
from ttbi_excel.excel.writer.interaction import (
    INTERACTION_NOT_RUN,
    InteractionRun,
    _requested,
    _study_text,
    is_comparison,
)
from ttbi_excel.excel.writer.summary import (
    _bridge_text,
    _lm71_text,
    _modes_text,
    _phi_text,
    _speeds_text,
    _trains_text,
    _verdict,
    check_records,
)
from ttbi_excel.io.toml import dumps


# ----------------------------------------------------------------------------- report
def _sections_text(conv: Conversion, result: EurocodeCheckResult) -> str:
    """Per span: section type (and height), EI [GN·m²] and mass [t/m], equal spans merged."""
    secs = conv.mapping.get("bridge", {}).get("sections")
    parts: list[str] = []
    for i, span in enumerate(result.input.bridge.spans):
        seg = span.segments[0]
        kind = "direct"
        if isinstance(secs, list) and i < len(secs):
            kind = str(secs[i].get("type", "direct"))
            if "height" in secs[i]:
                kind += f" h = {secs[i]['height']:g} m"
        text = f"{kind}, EI = {seg.EI / 1e9:.2f} GN·m², m = {seg.mass / 1e3:.2f} t/m"
        if len(span.segments) > 1:
            text += " (varying)"
        if parts and parts[-1].endswith(text):
            continue
        parts.append(f"span {i + 1}: {text}" if result.input.bridge.n_spans > 1 else text)
    return "; ".join(parts) + (
        " (every span)" if len(parts) == 1 and result.input.bridge.n_spans > 1 else ""
    )


def _deck_limit(result: EurocodeCheckResult) -> float | None:
    """The deck acceleration limit of the moving-force check [m/s²]."""
    return next((c.limit for c in result.checks if c.key == DECK_ACCELERATION.key), None)


def _damping_text(note: str, damping: float) -> str:
    """The damping ratio with its rule (Table 6.6, Δζ of Figure 6.15, or a user value)."""
    if note.endswith("%") and "Δζ" not in note:
        return note  # the rule ends with the value
    return f"ζ = {damping * 100:.3f} % — {note}" if note else f"ζ = {damping * 100:.3f} %"


def _overall_text(
    conv: Conversion, result: EurocodeCheckResult, interaction: InteractionRun | None
) -> str:
    """The Report's verdict line (short: it prints on one line of the page)."""
    if not _requested(conv):
        return _verdict(result)
    if interaction is None:
        return f"NOT RUN — {INTERACTION_NOT_RUN}"
    main = [c for c in interaction.checks if not is_comparison(c)]
    n_int = sum(c.passed for c in main)
    inter = f"interaction {n_int}/{len(main)} pass"
    if conv.method == sc.METHOD_INTERACTION:
        ok = interaction.passed
        return f"{'PASS' if ok else 'FAIL'} — {inter} (moving force: information only)"
    n_mf = sum(c.passed for c in result.checks)
    ok = result.passed and interaction.passed
    return f"{'PASS' if ok else 'FAIL'} — moving force {n_mf}/{len(result.checks)} pass, {inter}"


def _study_short(run: InteractionRun | None, conv: Conversion) -> str:
    """The Report's line on the study."""
    if run is None:
        return _study_text(None, conv)
    st = run.study.study
    v = [ms_to_kmh(x) for x in st.speeds]
    qual = ", ".join(q.name for q in st.qualities)
    return (
        f"{_train_name(run)}, {st.n_realisations} × {qual} quality (seed {st.seed}), "
        f"{len(v)} speeds {min(v):.0f}–{max(v):.0f} km/h, {len(run.study.passages)} "
        "passages"
    )


def _train_name(run: InteractionRun) -> str:
    train = run.study.study.train
    return f"HSLM-A{train}" if isinstance(train, int) else train.name


def report_blocks(
    conv: Conversion,
    result: EurocodeCheckResult,
    info: RunInfo,
    notes: Sequence[str],
    interaction: InteractionRun | None = None,
) -> dict[str, Rows]:
    """Every block of the printable Report sheet: title, title block, key facts, input per
    span, modes, frequency decisions, resonance speeds, checks with their clauses and
    notes, design load effects and notes (:mod:`~ttbi_excel.excel.writer.report_sections`)."""
    case = conv.case
    assert case is not None
    inp = result.input
    ref = " · ".join(
        x for x in (conv.report.get("reference", ""), conv.report.get("engineer", "")) if x
    )
    title = [
        [f"Dynamic design check — {case.name}"],
        [ref or " "],
        [f"Run {info.stamp} · ttbi {info.ttbi} · template {sc.TEMPLATE_VERSION} · {info.source}"],
    ]
    facts = [
        ("Verdict", _overall_text(conv, result, interaction)),
        (
            "Line",
            f"V = {ms_to_kmh(inp.line_speed):.0f} km/h, {inp.track} track, "
            f"{inp.comfort_level} comfort",
        ),
        ("Bridge", _bridge_text(result)),
        ("Sections", _sections_text(conv, result)),
        ("Damping", _damping_text(case.damping_note, inp.bridge.damping)),
        ("Modes", _modes_text(result)),
        ("Trains", _trains_text(result)),
        ("Speeds", _speeds_text(result)),
        ("LM71", _lm71_text(result)),
        ("Largest φ'dyn", _phi_text(result)),
        ("Interaction", _study_short(interaction, conv)),
    ]
    recs = check_records(conv, result, interaction)
    short = (
        {}
        if interaction is None
        else {c.train: _train_name(interaction) for c in interaction.checks}
    )
    checks: list[list[Any]] = [
        [
            r["check"],
            r["span"],
            r["value"],
            r["limit"],
            r["unit"],
            r["utilisation"],
            r["result"] + (" *" if r["provisional"] else ""),
            short.get(r["train"], r["train"]),
            r["speed_kmh"],
            r["position_m"],
        ]
        for r in recs
    ]
    cap = sc.REPORT_CHECKS.n_rows
    if len(checks) > cap:
        more = len(checks) - (cap - 1)
        checks = [*checks[: cap - 1], [f"… {more} more checks on the Summary sheet"]]
    n = list(notes)
    if any(bool(r["provisional"]) for r in recs):
        n.insert(0, "* provisional: the limit rests on a PROVISIONAL Figure A2.3 curve.")
    if interaction is not None:
        n.insert(
            0,
            "Interaction: indices against speed and their charts on the Interaction "
            f"sheet; the {sc.COMPARISON_MARK} check is not part of the verdict.",
        )
    return {
        sc.REPORT_TITLE.name: _rows(title),
        sc.REPORT_TITLE_BLOCK.name: rs.title_block_rows(conv, info),
        sc.REPORT_INFO.name: _rows(facts),
        sc.REPORT_SPANS.name: rs.span_rows(conv, result),
        sc.REPORT_MODES.name: rs.report_mode_rows(result),
        sc.REPORT_DECISIONS.name: rs.decision_rows(result),
        sc.REPORT_RESONANCE.name: rs.resonance_rows(result),
        sc.REPORT_CHECKS.name: _rows(checks),
        sc.REPORT_CHECK_NOTES.name: rs.check_note_rows(recs),
        sc.REPORT_DESIGN.name: rs.design_rows(result),
        sc.REPORT_INTERACTION.name: rs.interaction_rows(conv, interaction, _deck_limit(result)),
        sc.REPORT_NOTES.name: _rows([[x] for x in n]),
    }


# ----------------------------------------------------------------------------- log
def _interaction_log(conv: Conversion, interaction: InteractionRun | None) -> list[tuple[Any, ...]]:
    it = conv.interaction
    if it is None:
        return []
    seed_cell = sc.input_field("in_seed")
    where = f"{seed_cell.sheet}!{seed_cell.ref.local}"
    if not it.requested:
        return [
            (
                "Seeds",
                "interaction profiles",
                it.seed,
                f"master seed ({where}); not used: Method = {conv.method}",
            )
        ]
    if interaction is None:
        return [
            (
                "Seeds",
                "interaction profiles",
                it.seed,
                f"master seed ({where}); {INTERACTION_NOT_RUN}",
            )
        ]
    res, st = interaction.study, interaction.study.study
    rows: list[tuple[Any, ...]] = [
        (
            "Seeds",
            "interaction profiles",
            st.seed,
            f"master seed ({where}); realisation j uses SeedSequence(seed).spawn(n)[j]",
        ),
    ]
    for quality, seeds in res.seeds.items():
        for j, s in enumerate(seeds):
            rows.append(
                (
                    "Seeds",
                    f"{quality} profile {j + 1}",
                    "" if s is None else str(s),
                    f"realisation {j + 1} of {len(seeds)} (worst of 1000 samples)",
                )
            )
    rows += [
        ("Run", "interaction run time", round(res.elapsed, 3), "s"),
        (
            "Run",
            "interaction passages",
            len(res.passages),
            "bridge and plain track per profile and speed, smooth rail per speed",
        ),
        (
            "Derived",
            "interaction train",
            st.vehicle().name,
            "critical: largest deck acceleration of the moving-force check",
        ),
        (
            "Derived",
            "interaction speeds",
            ", ".join(f"{ms_to_kmh(v):.2f}" for v in st.speeds),
            "km/h",
        ),
        ("Derived", "interaction track length", st.track_length, "m"),
        (
            "Derived",
            "interaction time step",
            st.settings.step_length,
            "m travelled per step (dt = step / v)",
        ),
    ]
    return rows


def log_rows(
    conv: Conversion,
    result: EurocodeCheckResult,
    info: RunInfo,
    messages: Sequence[Message],
    interaction: InteractionRun | None = None,
) -> Rows:
    """The Log: run, versions, seeds, messages, derived values, and every input."""
    rows: list[tuple[Any, ...]] = [
        ("Run", "started", info.started.isoformat(timespec="seconds"), "local time"),
        ("Run", "run time", round(info.run_time, 3), "s"),
        ("Run", "workbook", info.source, ""),
        ("Run", "method", conv.method, ""),
        ("Run", "passages", int(result.sweep.computed.sum()), "moving-force train passages"),
    ]
    rows += [("Versions", k, v, "") for k, v in info.versions.items()]
    rows.append(("Versions", "template", sc.TEMPLATE_VERSION, ""))
    rows.append(("Seeds", "moving force", "none", "deterministic (no random numbers)"))
    rows += _interaction_log(conv, interaction)
    case = conv.case
    assert case is not None
    rows.append(("Derived", "damping", case.damping_note, ""))
    rows += [("Derived", "section", s, "") for s in case.section_notes]
    rows += [
        ("Derived", "frequency", float(f), f"Hz, mode {j + 1}")
        for j, f in enumerate(result.basis.frequencies)
    ]
    rows += [("Message", m.level, m.text, m.where) for m in messages]
    rows += [("Input", f"{e.where} {e.item}", e.value, e.unit) for e in conv.echo]
    return _rows(rows)


def case_text_rows(conv: Conversion) -> Rows:
    """The equivalent case file (TOML), one line per row."""
    text = dumps(conv.mapping)
    return [[cell_value(line) if line else None] for line in text.splitlines()]
