"""Interaction study, its indices and its command-line entry (issue 3, items 6, 7, 9)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from solver.interaction import vehicle as V  # noqa: N812
from solver.interaction.indices import lowpass
from solver.interaction.irregularity import HIGHER_QUALITY, LOWER_QUALITY
from solver.interaction.passage import InteractionSettings, passage_end, reduce_structure, simulate
from solver.interaction.study import (
    InteractionStudy,
    passage_indices,
    profile_target,
    run_interaction_study,
)
from solver.interaction.track import SlabTrack, build_structure
from solver.model.bridge import Bridge
from ttbi_excel.io.casefile import parse_case
from ttbi_excel.io.errors import InputError

BRIDGE = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)


@pytest.fixture(scope="module")
def small_study():  # type: ignore[no-untyped-def]
    """One car, two speeds, three profiles of each quality, serial."""
    st = InteractionStudy(
        BRIDGE,
        train=V.carriage_10dof(),
        speeds=(200 / 3.6, 300 / 3.6),
        qualities=(LOWER_QUALITY, HIGHER_QUALITY),
        n_realisations=3,
        seed=11,
        track_length=320.0,
        settings=InteractionSettings(step_length=0.075),
        workers=1,
    )
    return run_interaction_study(st)


def test_study_table_envelope_and_references(small_study) -> None:  # type: ignore[no-untyped-def]
    """Every passage is one row; the envelope is the maximum over the realisations (a
    second computation with pandas on the raw rows); the three cases are present; the
    rougher track unloads the wheels more on average (report 3.1.3: higher quality →
    smaller ΔQ/Q0), and a smooth rail less than either."""
    df = small_study.passages
    assert len(df) == 2 * (3 * 2 * 2 + 1)
    assert set(df["case"]) == {"bridge", "plain track", "smooth"}
    env = small_study.envelope()
    bridge = df[df["case"] == "bridge"]
    for r in env.to_dict("records"):
        sel = bridge[(bridge["quality"] == r["quality"]) & (bridge["speed_kmh"] == r["speed_kmh"])]
        assert r["delta_q_filtered"] == pytest.approx(sel["delta_q_filtered"].max())
    mean = bridge.groupby("quality")["delta_q_filtered"].mean()
    assert mean["lower"] > mean["higher"]
    smooth = df[df["case"] == "smooth"]["delta_q_filtered"].max()
    assert smooth < bridge["delta_q_filtered"].min()
    assert all(len(s) == 3 for s in small_study.seeds.values())
    assert bridge["seed"].str.len().min() > 0
    names = [c.name for c in small_study.checks()]
    assert "filtered wheel unloading ΔQ/Q0" in names


def test_same_seed_same_numbers(small_study) -> None:  # type: ignore[no-untyped-def]
    """Reference: the study itself — the same seed reproduces every profile and index."""
    st = small_study.study
    one = InteractionStudy(
        st.bridge,
        train=st.train,
        speeds=st.speeds[:1],
        qualities=st.qualities[:1],
        n_realisations=1,
        seed=st.seed,
        track_length=st.track_length,
        settings=st.settings,
        references=False,
        workers=1,
    )
    again = run_interaction_study(one).passages.iloc[0]
    first = small_study.passages
    row = first[
        (first["case"] == "bridge")
        & (first["quality"] == "lower")
        & (first["realisation"] == 0)
        & (first["speed_kmh"] == again["speed_kmh"])
    ]
    assert row["delta_q_filtered"].iloc[0] == again["delta_q_filtered"]
    assert row["seed"].iloc[0] == again["seed"]


def test_passage_indices_match_hand_evaluation() -> None:
    """Reference: ΔQ/Q0 evaluated by hand from the force history over the extraction
    window of each carriage (report 3.1.4) and the 20 Hz filter."""
    s = build_structure(BRIDGE, SlabTrack(), track_length=120.0)
    red = reduce_structure(s, 200.0)
    veh = V.carriage_10dof()
    res = simulate(red, veh, 70.0, None, InteractionSettings(step_length=0.075), x_front_end=110.0)
    xb0, xb1 = s.x_bridge, s.x_bridge + 20.0
    ind = passage_indices(res, xb0, xb1)
    car = veh.carriages[0]
    lo = (xb0 + veh.wheel_offsets[0]) / res.speed
    hi = (xb1 + car.length + veh.wheel_offsets[-1]) / res.speed
    m = (res.t >= lo) & (res.t <= hi)
    Qf = lowpass(res.wheel_forces, res.dt, 20.0)
    hand = np.max(1 - Qf[:, m].min(axis=1) / res.static_wheel_loads)
    assert ind.delta_q_filtered == pytest.approx(hand, rel=1e-6)
    assert math.isfinite(ind.deck_acceleration)


def test_profile_target_positions() -> None:
    """Report 3.1.3: mid-span of one span, of the first of two, of the middle of three."""
    assert profile_target(Bridge.uniform([20.0], 1e10, 1e4, 0.01), 190.0) == 200.0
    assert profile_target(Bridge.uniform([20.0, 30.0], 1e10, 1e4, 0.01), 100.0) == 110.0
    three = Bridge.uniform([20.0, 30.0, 20.0], 1e10, 1e4, 0.01)
    assert profile_target(three, 100.0) == 135.0


def test_bad_study_inputs_are_named() -> None:
    with pytest.raises(ValueError, match="track_length"):
        InteractionStudy(BRIDGE, track_length=200.0)
    with pytest.raises(ValueError, match="HSLM-A number"):
        InteractionStudy(BRIDGE, train=11)
    with pytest.raises(ValueError, match=r"speeds\[0\]"):
        InteractionStudy(BRIDGE, speeds=(-1.0,))


def _case(extra: str = "") -> dict[str, object]:
    import tomllib

    return tomllib.loads(
        """
[bridge]
spans = [20.0]
EI = 2.4317e10
mass = 15000
damping = 0.01
[analysis]
trains = ["HSLM-A1", "HSLM-A4"]
speed_kmh = { min = 200, max = 360, step = 10 }
line_speed_kmh = 300
"""
        + extra
    )


def test_case_file_interaction_section_and_errors() -> None:
    """The [interaction] section builds the study; bad values are all listed."""
    case = parse_case(_case('[interaction]\ntrain = "HSLM-A3"\nrealisations = 5\n'), "c.toml")
    assert case.interaction is not None
    st = case.interaction.study(case.check.bridge, 3)
    assert st.n_realisations == 5 and len(st.speeds) == 51
    assert abs(st.speeds[0] * 3.6 - 148.0) < 1e-9 and abs(st.speeds[-1] * 3.6 - 400.0) < 1e-6
    with pytest.raises(InputError) as e:
        parse_case(
            _case(
                '[interaction]\ntrain = "TGV"\nqualities = ["medium"]\nrealisations = 0\n'
                "speed_kmh = { min = 300, max = 200 }\nwhatever = 1\n"
            ),
            "c.toml",
        )
    text = str(e.value)
    for field in ("[interaction] train", "qualities[0]", "realisations", "speed_kmh", "whatever"):
        assert field in text


_CLI_INTERACTION_CASE = """
[bridge]
spans = [20.0]
EI = 2.4317e10
mass = 15000
damping = 0.01
[analysis]
trains = ["HSLM-A1"]
speed_kmh = { min = 250, max = 300, step = 25 }
line_speed_kmh = 250
[interaction]
train = "critical"
speed_kmh = [280.0]
realisations = 1
references = false
step_length = 0.075
workers = 1
"""


def test_cli_check_with_interaction_text(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``ttbi check CASE`` with [interaction] prints the interaction checks, the comparison
    shown without a verdict, the contact loss in ms like its table, and the overall verdict last,
    over every check that decides (moving force and interaction)."""
    from ttbi_excel.cli.main import main

    case = tmp_path / "c.toml"
    case.write_text(_CLI_INTERACTION_CASE, encoding="utf-8")
    assert main(["check", str(case), "-q", "-o", str(tmp_path / "out")]) == 0
    lines = capsys.readouterr().out.splitlines()
    overall = [i for i, line in enumerate(lines) if line.startswith("Overall  :")]
    interaction = [i for i, line in enumerate(lines) if line.startswith("Interaction :")]
    assert len(overall) == 1 and len(interaction) == 1 and overall[0] > interaction[0]
    loss = next(line for line in lines if "duration of contact loss" in line)
    assert " ms = " in loss
    unfiltered = next(line for line in lines if "ΔQ/Q0" in line and "unfiltered" in line)
    assert unfiltered.startswith("comparison ") and "PASS" not in unfiltered
    assert "FAIL" not in unfiltered


def test_cli_check_with_interaction_json(tmp_path: Path) -> None:
    """``ttbi check CASE --json`` with [interaction]: indices per speed in the output."""
    text = Path(tmp_path / "c.toml")
    text.write_text(_CLI_INTERACTION_CASE, encoding="utf-8")
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "ttbi_excel.cli.main",
            "check",
            str(text),
            "--json",
            "-q",
            "-o",
            str(tmp_path / "out"),
        ],
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    inter = data["interaction"]
    assert inter["train"].startswith("HSLM-A1")
    rec = inter["indices"][0]
    assert rec["speed_kmh"] == pytest.approx(280.0)
    for key in (
        "delta_q_filtered",
        "delta_q_unfiltered",
        "contact_loss_duration",
        "car_body_acceleration",
        "deck_acceleration",
    ):
        assert isinstance(rec[key], float)
    assert {c["name"] for c in inter["checks"]} >= {"duration of contact loss"}
    assert (tmp_path / "out" / "interaction_envelope.csv").is_file()


def test_plain_track_behaves_as_the_report_describes() -> None:
    """Reference: the KTH report 3.1.3 (plain track, no bridge): with the lower track
    quality the unfiltered wheel unloading grows with speed towards contact loss while
    the filtered unloading stays far below 0.6 and any contact loss far below 15 ms; the
    car body sees about 1 m/s² on the lower and about 0.5 m/s² on the higher quality."""
    from solver.interaction.irregularity import GERMAN_LOW, realisations

    s = build_structure(None, SlabTrack(), track_length=300.0)
    red = reduce_structure(s)
    veh = V.carriage_10dof()
    out: dict[str, list[tuple[float, float, float, float]]] = {}
    for q in (LOWER_QUALITY, HIGHER_QUALITY):
        profs = realisations(GERMAN_LOW, q, 3, 5, x_target=150.0, cut_length=300.0)
        rows = []
        for v in (200.0, 300.0, 400.0):
            per = [
                passage_indices(simulate(red, veh, v / 3.6, p, x_front_end=250.0), 140.0, 160.0)
                for p in profs
            ]
            rows.append(
                (
                    max(i.delta_q_filtered for i in per),
                    max(i.delta_q_unfiltered for i in per),
                    max(i.contact_loss_duration for i in per),
                    max(i.car_body_acceleration for i in per),
                )
            )
        out[q.name] = rows
    low, high = np.array(out["lower"]), np.array(out["higher"])
    assert low[0, 1] < low[1, 1] < low[2, 1]  # unfiltered unloading grows with speed
    assert low[2, 1] > 0.8  # close to (or at) loss of contact at the top speed
    assert np.all(low[:, 0] < 0.4) and np.all(low[:, 2] < 0.015)
    assert np.all(high[:, 1] < 0.6 * low[:, 1])
    assert 0.7 < low[1, 3] < 2.0 and 0.3 < high[1, 3] < 0.8


def test_case_file_track_length_fits_the_bridge() -> None:
    """The default track is the report's section (3.1.3): 400 m, 500 m for three spans, and
    at least the bridge + 2 × 150 m (2 × 60 m: 420 m); a given length that is too short is
    named with the field, value and minimum."""
    import tomllib

    long = tomllib.loads(
        """
[bridge]
spans = [40.0, 40.0, 40.0]
EI = 2.4317e11
mass = 20000
damping = 0.01
[analysis]
trains = ["HSLM-A1"]
speed_kmh = { min = 200, max = 300, step = 50 }
line_speed_kmh = 250
[interaction]
"""
    )
    case = parse_case(long, "c.toml")
    assert case.interaction is not None and case.interaction.track_length == 500.0
    long["interaction"]["track_length"] = 400.0
    with pytest.raises(InputError, match=r"\[interaction\] track_length.*420"):
        parse_case(long, "c.toml")
    del long["interaction"]["track_length"]
    long["bridge"]["spans"] = [60.0, 60.0]
    case = parse_case(long, "c.toml")
    assert case.interaction is not None and case.interaction.track_length == 420.0
    long["bridge"]["spans"] = [20.0]
    case = parse_case(long, "c.toml")
    assert case.interaction is not None and case.interaction.track_length == 400.0


def test_contact_loss_is_flagged_and_can_be_refined() -> None:
    """Where contact is lost the default step is not converged (docs/interaction.md,
    full-train table): the indices carry an explicit warning, and refine_contact_loss runs
    the passage again at 0.01875 m. Reference: simulate at that step directly."""
    from solver.interaction.irregularity import GERMAN_LOW, realisations
    from solver.interaction.study import CONVERGED_CONTACT_LOSS_STEP, run_passage

    red = reduce_structure(build_structure(None, SlabTrack(), track_length=300.0))
    veh = V.carriage_10dof()
    profs = realisations(GERMAN_LOW, LOWER_QUALITY, 3, 5, x_target=150.0, cut_length=300.0)
    coarse = InteractionSettings()
    lost = []
    for p in profs:
        ind, step = run_passage(red, veh, 400 / 3.6, p, coarse, (140.0, 160.0))
        assert step == coarse.step_length
        flagged = any("contact was lost" in w for w in ind.warnings)
        assert flagged == (ind.contact_loss_duration > 0)
        if flagged:
            lost.append(p)
    assert lost, "no profile loses contact: the test would check nothing"
    p = lost[0]
    refined = InteractionSettings(refine_contact_loss=True)
    ind, step = run_passage(red, veh, 400 / 3.6, p, refined, (140.0, 160.0))
    assert step == CONVERGED_CONTACT_LOSS_STEP
    fine = InteractionSettings(step_length=CONVERGED_CONTACT_LOSS_STEP)
    end = passage_end(veh, 160.0, 400 / 3.6)
    ref = passage_indices(simulate(red, veh, 400 / 3.6, p, fine, x_front_end=end), 140.0, 160.0)
    assert ind.delta_q_filtered == pytest.approx(ref.delta_q_filtered, rel=1e-12)
    assert ind.contact_loss_duration == pytest.approx(ref.contact_loss_duration, rel=1e-12)
    assert not any("contact was lost" in w for w in ind.warnings)


@pytest.fixture(scope="module")
def full_train_models():  # type: ignore[no-untyped-def]
    """HSLM-A1 with 400 m of plain slab track and with the 20 m bridge in 400 m of track."""
    plain = reduce_structure(build_structure(None, SlabTrack(), track_length=400.0))
    bs = build_structure(BRIDGE, SlabTrack(), track_length=400.0)
    return V.hslm_a_vehicle(1), plain, reduce_structure(bs)


@pytest.mark.parametrize(
    ("case", "kmh", "quality", "j"),
    [
        ("plain", 384.0, LOWER_QUALITY, 3),  # once 0.965 at the default end, 0.110 extended
        ("plain", 300.0, HIGHER_QUALITY, 0),
        ("bridge", 320.0, LOWER_QUALITY, 1),
    ],
)
def test_indices_do_not_depend_on_where_the_record_ends(
    full_train_models,  # type: ignore[no-untyped-def]
    case: str,
    kmh: float,
    quality: object,
    j: int,
) -> None:
    """Invariance: the same passage simulated 60 m further gives the same indices of every
    central carriage (≤ 1 %): the filtered ΔQ/Q0 per wheel, the unfiltered one, the
    contact loss and the car-body acceleration per carriage, and the deck. Reference: the
    longer record itself. Once the record ended with the last carriage's window, and the
    filter's end padding pinned the filtered force to the raw one there (plain track,
    384 km/h, realisation 3: 0.965 instead of 0.110)."""
    from solver.interaction.irregularity import GERMAN_LOW, realisation
    from solver.interaction.study import passage_running_safety, run_passage

    veh, plain, bridge = full_train_models
    model = plain if case == "plain" else bridge
    s = model.structure
    x0, x1 = (190.0, 210.0) if case == "plain" else (s.x_bridge, s.x_bridge + BRIDGE.length)
    target = 200.0 if case == "plain" else profile_target(BRIDGE, s.x_bridge)
    prof = realisation(GERMAN_LOW, quality, 2017, j, x_target=target, cut_length=400.0)  # type: ignore[arg-type]
    v = kmh / 3.6
    ind, _ = run_passage(model, veh, v, prof, InteractionSettings(), (x0, x1))
    short = simulate(model, veh, v, prof, x_front_end=passage_end(veh, x1, v))
    long = simulate(model, veh, v, prof, x_front_end=passage_end(veh, x1, v) + 60.0)
    assert long.t[-1] > short.t[-1] + 0.5  # 60 m at ≤ 384 km/h
    a, b = passage_running_safety(short, x0, x1), passage_running_safety(long, x0, x1)
    used = ~np.isnan(b.per_wheel_delta_q_filtered)
    assert used.sum() >= 36  # the wheelsets of the 18 central carriages
    np.testing.assert_allclose(
        a.per_wheel_delta_q_filtered[used], b.per_wheel_delta_q_filtered[used], rtol=0.01
    )
    np.testing.assert_allclose(
        a.per_wheel_delta_q_unfiltered[used], b.per_wheel_delta_q_unfiltered[used], rtol=0.01
    )
    np.testing.assert_allclose(
        a.per_wheel_contact_loss[used], b.per_wheel_contact_loss[used], rtol=0.01, atol=1e-5
    )
    body = ~np.isnan(b.per_body_car_body_acceleration)
    np.testing.assert_allclose(
        a.per_body_car_body_acceleration[body], b.per_body_car_body_acceleration[body], rtol=0.01
    )
    assert not a.warnings and not ind.warnings
    assert ind.delta_q_filtered == pytest.approx(b.delta_q_filtered, rel=0.01)
    pl = passage_indices(long, x0, x1)
    if case == "bridge":
        assert ind.deck_acceleration == pytest.approx(pl.deck_acceleration, rel=0.01)
        assert ind.deck_displacement == pytest.approx(pl.deck_displacement, rel=0.01)


def test_a_record_ending_with_a_window_is_flagged() -> None:
    """A record that ends when the last carriage's window ends (the filter's settling time
    cut off) carries a warning in the indices instead of a silently pinned value."""
    red = reduce_structure(build_structure(None, SlabTrack(), track_length=300.0))
    veh = V.carriage_10dof()
    v = 300 / 3.6
    end = passage_end(veh, 160.0, v)
    from solver.interaction.indices import filter_settling_time

    cut = simulate(red, veh, v, None, x_front_end=end - v * filter_settling_time())
    assert any("settling time" in w for w in passage_indices(cut, 140.0, 160.0).warnings)
    full = simulate(red, veh, v, None, x_front_end=end)
    assert not any("settling time" in w for w in passage_indices(full, 140.0, 160.0).warnings)


_THREADS_SCRIPT = """
import json
from solver.interaction import vehicle as V
from solver.model.bridge import Bridge
from solver.interaction.passage import reduce_structure, simulate
from solver.interaction.irregularity import GERMAN_LOW, LOWER_QUALITY, realisation
from solver.interaction.study import passage_indices
from solver.interaction.track import SlabTrack, build_structure
bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
s = build_structure(bridge, SlabTrack(), track_length=320.0)
red = reduce_structure(s)
p = realisation(GERMAN_LOW, LOWER_QUALITY, 3, 0, x_target=160.0, cut_length=320.0)
res = simulate(red, V.carriage_10dof(), 300 / 3.6, p)
i = passage_indices(res, s.x_bridge, s.x_bridge + 20.0)
print(json.dumps([i.delta_q_filtered, i.car_body_acceleration, i.deck_acceleration,
                  float(red.frequencies.sum()), float(abs(s.C).sum())]))
"""


@pytest.mark.slow(cost=14)
def test_results_do_not_depend_on_the_number_of_blas_threads() -> None:
    """Invariance: the same passage with one and with two BLAS threads (the environment's
    OPENBLAS_NUM_THREADS) gives the same numbers to round-off: the model is built and reduced
    with one BLAS thread whatever the environment (solver._threads). Once the bridge
    damping and the Craig–Bampton modes differed in the last digits, and the car body by
    1e-8."""
    out = []
    for n in ("1", "2"):
        env = {**os.environ, "OPENBLAS_NUM_THREADS": n, "OMP_NUM_THREADS": n}
        run = subprocess.run(
            [sys.executable, "-c", _THREADS_SCRIPT], capture_output=True, text=True, env=env
        )
        assert run.returncode == 0, run.stderr
        out.append(json.loads(run.stdout))
    np.testing.assert_allclose(out[0], out[1], rtol=1e-13)
