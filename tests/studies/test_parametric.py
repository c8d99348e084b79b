"""Parametric studies: case expansion, executors, the results table, resume, sizing."""

from __future__ import annotations

import dataclasses
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from solver.executors import (
    DaskExecutor,
    LocalExecutor,
    SerialExecutor,
    make_executor,
    usable_cores,
)
from solver.interaction.irregularity import LOWER_QUALITY
from solver.interaction.study import InteractionStudy, InteractionStudyResult, run_interaction_study
from solver.moving_force.check import run_eurocode_check
from solver.studies.parametric import (
    BridgeVariant,
    EurocodeOptions,
    InteractionOptions,
    ParametricStudy,
    StudyProgress,
    bridge_grid,
    critical_train,
    load_results,
    run_study,
)
from solver.studies.parametric.cases import eurocode_cases, interaction_cases, sizing_cases
from solver.studies.sizing import DEFAULT_CRITERIA, SizingOptions
from solver.studies.store import ResultsStore
from solver.units import kmh_to_ms

COARSE = tuple(kmh_to_ms(v) for v in range(150, 390, 10))
"""150–380 km/h in 10 km/h steps: coarse, but the sweep refines around resonances."""

INDEX_COLUMNS = InteractionStudyResult.INDICES


def _eurocode_study(name: str = "t", spans=(20.0, 25.0), trains=("HSLM-A1", "HSLM-A10")):
    return ParametricStudy(
        name,
        bridge_grid(["slab"], spans, [1], heights=[1.6]),
        EurocodeOptions(trains=trains, speeds=COARSE),
    )


def _interaction_study() -> ParametricStudy:
    return ParametricStudy(
        "interaction",
        (BridgeVariant("slab", 20.0, 1, 1.6),),
        EurocodeOptions(trains=("HSLM-A1",), speeds=COARSE),
        interaction=InteractionOptions(
            train=1, speeds=(kmh_to_ms(320.0),), n_realisations=1, references=False
        ),
    )


# ------------------------------------------------------------------ definition and ids


def test_case_ids_are_stable_and_follow_the_parameters():
    """The same study expanded twice, or with its grid listed in another order, gives the
    same case ids; changing what determines a case's result changes its id."""
    a = _eurocode_study()
    b = ParametricStudy(
        "other name",
        tuple(reversed(a.bridges)),
        EurocodeOptions(trains=("HSLM-A10", "HSLM-A1"), speeds=COARSE),
    )
    ids_a = {c.id for c in eurocode_cases(a, {v.id: v.height for v in a.bridges})}
    ids_b = {c.id for c in eurocode_cases(b, {v.id: v.height for v in b.bridges})}
    assert len(ids_a) == 4
    assert ids_a == ids_b
    c = ParametricStudy(
        "t", a.bridges, EurocodeOptions(trains=("HSLM-A1", "HSLM-A10"), speeds=COARSE[:-1])
    )
    ids_c = {x.id for x in eurocode_cases(c, {v.id: v.height for v in c.bridges})}
    assert ids_c.isdisjoint(ids_a)
    # interaction: adding a speed or a realisation adds cases and keeps the others' ids
    s = _interaction_study()
    assert s.interaction is not None
    h = {s.bridges[0].id: 1.6}
    base = {x.id for x in interaction_cases(s, h, {s.bridges[0].id: 1})}
    more = dataclasses.replace(
        s.interaction, speeds=(kmh_to_ms(300.0), kmh_to_ms(320.0)), n_realisations=2
    )
    grown = {
        x.id
        for x in interaction_cases(
            dataclasses.replace(s, interaction=more), h, {s.bridges[0].id: 1}
        )
    }
    assert len(grown) == 4 and base < grown
    # the track quality's σ is part of the case
    other = dataclasses.replace(
        s.interaction, qualities=(dataclasses.replace(LOWER_QUALITY, sigma_3_25=0.9e-3),)
    )
    moved = {
        x.id
        for x in interaction_cases(
            dataclasses.replace(s, interaction=other), h, {s.bridges[0].id: 1}
        )
    }
    assert moved.isdisjoint(base)


def test_grid_expands_every_combination_and_rejects_bad_variants():
    grid = bridge_grid(["slab", "beam"], [20.0, 30.0], [1, 2], heights=None)
    assert len(grid) == 8 and all(v.sized for v in grid)
    assert len({v.id for v in grid}) == 8
    s = ParametricStudy("g", grid, EurocodeOptions(), sizing=SizingOptions())
    assert len(sizing_cases(s)) == 8
    with pytest.raises(ValueError, match="span"):
        BridgeVariant("slab", -20.0)
    with pytest.raises(ValueError, match="kind"):
        BridgeVariant("truss", 20.0)
    with pytest.raises(ValueError, match="sizing"):
        ParametricStudy("x", grid, EurocodeOptions())
    with pytest.raises(ValueError, match="several trains"):
        EurocodeOptions(trains=("HSLM-A",))


def test_variant_damping_follows_the_report_rule():
    """EN 1991-2 Table 6.6 lower limit; concrete spans over 30 m prestressed (report 3.1.1)."""
    assert BridgeVariant("slab", 20.0).damping_material == "reinforced"
    assert BridgeVariant("slab", 40.0).damping_material == "prestressed"
    assert BridgeVariant("composite", 40.0).damping_material == "steel"
    b = BridgeVariant("slab", 20.0, 2, 1.0).bridge()
    assert b.n_spans == 2 and b.continuous
    # 20 m reinforced concrete: ζ = 1.5 + 0.07 (20 − 20) = 1.5 % (Table 6.6, L >= 20 m)
    assert b.damping == pytest.approx(0.015)


# ------------------------------------------------------------------ results table


def test_results_table_is_plain_sqlite_that_pandas_reads(tmp_path):
    """One row per case, readable with pandas.read_sql_query (the documented format)."""
    study = _eurocode_study()
    path = tmp_path / "t.results.sqlite"
    res = run_study(study, path, executor=SerialExecutor())
    with sqlite3.connect(path) as con:
        df = pd.read_sql_query("SELECT * FROM cases", con)
        meta = dict(con.execute("SELECT key, value FROM meta").fetchall())
    assert len(df) == 4 == len(res.cases)
    assert set(df["status"]) == {"done"}
    assert meta["study"] == "t"
    # each row is the check of one bridge and train, as a single-bridge check gives it
    row = df[(df["span_m"] == 20.0) & (df["train"] == "HSLM-A10")].iloc[0]
    v = study.bridges[0]
    assert study.eurocode is not None
    single = run_eurocode_check(study.eurocode.check_input(v.bridge(), ["HSLM-A10"], "slab"))
    acc = next(c for c in single.checks if c.key == "deck_acceleration")
    assert row["deck_acceleration"] == pytest.approx(acc.value, rel=1e-12)
    assert row["n0_hz"] == pytest.approx(single.basis.frequencies[0], rel=1e-12)


def test_a_second_run_runs_nothing(tmp_path):
    study = _eurocode_study()
    path = tmp_path / "t.sqlite"
    first = run_study(study, path, executor=SerialExecutor())
    seen: list[StudyProgress] = []
    again = run_study(study, path, executor=SerialExecutor(), progress=seen.append)
    assert first.ran == 4 and again.ran == 0
    pd.testing.assert_frame_equal(first.cases, again.cases)
    assert seen and seen[-1].done == seen[-1].total == 4
    assert "4 / 4 cases" in seen[-1].text()


def test_resume_after_a_killed_run_loses_no_finished_case(tmp_path):
    """A study killed with SIGKILL keeps every case it had stored; the next run runs only the
    missing ones and leaves the stored rows untouched."""
    study_file = tmp_path / "kill.toml"
    study_file.write_text(
        """
[study]
name = "kill test"
[bridges]
types = ["slab"]
spans = [20.0, 25.0]
heights = [1.6]
[analysis]
trains = ["HSLM-A1", "HSLM-A3", "HSLM-A5", "HSLM-A7", "HSLM-A9"]
speed_kmh = { min = 150, max = 380, step = 10 }
[run]
executor = "serial"
""",
        encoding="utf-8",
    )
    results = tmp_path / "kill.results.sqlite"
    proc = subprocess.Popen(
        [sys.executable, "-m", "ttbi_excel.cli.main", "study", str(study_file), "-q"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        n = 0
        while time.monotonic() < deadline and proc.poll() is None:
            if results.exists():
                try:
                    with sqlite3.connect(results, timeout=5) as con:
                        n = con.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
                except sqlite3.OperationalError:
                    n = 0
                if n >= 2:
                    break
            time.sleep(0.05)
        assert proc.poll() is None, "the study finished before it could be killed"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    before = load_results(results)
    assert 2 <= len(before) < 10
    from ttbi_excel.io.studyfile import load_study

    sf = load_study(study_file)
    res = run_study(sf.study, results, executor=SerialExecutor())
    assert res.ran == 10 - len(before)
    after = load_results(results).set_index("case_id")
    assert len(after) == 10 and set(after["status"]) == {"done"}
    kept = after.loc[before["case_id"]]
    for col in ("finished_utc", "elapsed_s", "worker", "deck_acceleration"):
        assert list(kept[col]) == list(before[col]), col


def test_a_failing_case_is_recorded_and_the_others_run(tmp_path):
    """A 30 m slab cannot meet the limits with at most 0.6 m: its sizing fails with a
    message, is stored as failed, and its later stages are skipped; the other bridge runs."""
    study = ParametricStudy(
        "failing",
        (BridgeVariant("slab", 30.0), BridgeVariant("slab", 20.0, 1, 1.6)),
        EurocodeOptions(trains=("HSLM-A1",), speeds=COARSE),
        sizing=SizingOptions(height_min=0.3, height_max=0.6),
    )
    path = tmp_path / "f.sqlite"
    res = run_study(study, path, executor=SerialExecutor())
    fails = res.failures()
    assert len(fails) == 1
    assert fails.iloc[0]["stage"] == "sizing"
    assert "no section height between 0.3 m and 0.6 m" in fails.iloc[0]["error"]
    eu = res.stage("eurocode")
    assert len(eu) == 1 and eu.iloc[0]["status"] == "done" and eu.iloc[0]["span_m"] == 20.0
    assert len(res.skipped) == 1 and "sizing failed" in res.skipped[0]
    # a failed case counts as finished; retry_failed runs it again
    assert run_study(study, path, executor=SerialExecutor()).ran == 0
    assert run_study(study, path, executor=SerialExecutor(), retry_failed=True).ran == 1


# ------------------------------------------------------------------ executors


@pytest.fixture(scope="module")
def serial_interaction(tmp_path_factory):
    path = tmp_path_factory.mktemp("serial") / "s.sqlite"
    return run_study(_interaction_study(), path, executor=SerialExecutor())


def _numbers(df: pd.DataFrame) -> pd.DataFrame:
    cols = [c for c in df.columns if df[c].dtype.kind == "f" and c != "elapsed_s"]
    return df.set_index("case_id").sort_index()[cols]


def test_local_processes_give_the_same_numbers_as_serial(serial_interaction, tmp_path):
    with LocalExecutor(2) as ex:
        local = run_study(_interaction_study(), tmp_path / "l.sqlite", executor=ex)
    assert local.executor == "local"
    assert set(local.cases["status"]) == {"done"}
    pd.testing.assert_frame_equal(
        _numbers(local.cases), _numbers(serial_interaction.cases), rtol=1e-12
    )


def test_all_cores_are_the_cores_the_process_may_run_on(monkeypatch):
    """``workers = 0`` (all cores) counts the cores of the process's CPU affinity (taskset, a
    container's or a batch job's cpuset), not every core of the machine: a study confined to
    one core runs one process, the interaction study its single-process path."""
    if not hasattr(os, "sched_getaffinity"):
        pytest.skip("no CPU affinity on this system")
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {3})
    assert usable_cores() == 1
    assert LocalExecutor(0).workers == 1
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0, 1, 2, 5})
    assert LocalExecutor(0).workers == 4 and LocalExecutor(2).workers == 2


def test_dask_gives_the_same_numbers_as_serial(serial_interaction, tmp_path):
    distributed = pytest.importorskip("distributed")
    with (
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        ex = DaskExecutor(client=client)
        assert ex.workers == 2
        res = run_study(_interaction_study(), tmp_path / "d.sqlite", executor=ex)
        # the address path of the executor reaches the same scheduler
        with make_executor("dask", scheduler=cluster.scheduler_address) as by_address:
            assert by_address.workers == 2
    assert res.executor == "dask"
    assert set(res.cases["status"]) == {"done"}
    pd.testing.assert_frame_equal(
        _numbers(res.cases), _numbers(serial_interaction.cases), rtol=1e-12
    )


def test_dask_executor_without_a_scheduler_says_so():
    pytest.importorskip("distributed")
    with pytest.raises(RuntimeError, match="no Dask scheduler answered"):
        DaskExecutor("tcp://127.0.0.1:9", timeout=2.0)
    with pytest.raises(ValueError, match="executor = 'cloud'"):
        make_executor("cloud")


def test_interaction_case_is_the_single_bridge_study_passage(serial_interaction):
    """Reference: solver.interaction.study.run_interaction_study (the single-bridge study of
    issue 3) with the same bridge, train, speed and seed; realisation 0 is regenerated in the
    case from the seed alone, so the indices must agree to round-off."""
    rows = serial_interaction.stage("interaction")
    assert len(rows) == 1
    s = _interaction_study()
    assert s.interaction is not None
    ref = run_interaction_study(
        InteractionStudy(
            bridge=s.bridges[0].bridge(),
            train=1,
            speeds=s.interaction.speeds,
            n_realisations=1,
            seed=s.interaction.seed,
            references=False,
            workers=1,
        )
    ).passages
    assert str(ref.iloc[0]["seed"]) == str(rows.iloc[0]["profile_seed"])
    for col in INDEX_COLUMNS:
        assert rows.iloc[0][col] == pytest.approx(ref.iloc[0][col], rel=1e-9, abs=1e-12), col


# ------------------------------------------------------------------ sizing and summary


@pytest.mark.slow(cost=20)
def test_sizing_gives_a_passing_section_and_a_5_percent_shallower_one_fails(tmp_path):
    """Report 3.1.1: the minimum height meeting the deck-acceleration and comfort-deflection
    limits for HSLM A1–A10. Checked independently with run_eurocode_check at the sized
    height and at 0.95 of it."""
    v = BridgeVariant("slab", 20.0)
    eurocode = EurocodeOptions()  # HSLM-A1..A10, 144–384 km/h in 5 km/h
    study = ParametricStudy(
        "sizing", (v,), eurocode, sizing=SizingOptions(height_min=1.2, height_max=3.0)
    )
    res = run_study(study, tmp_path / "s.sqlite", executor=SerialExecutor())
    row = res.stage("sizing").iloc[0]
    assert row["status"] == "done", row["error"]
    h = float(row["sized_height_m"])
    assert 1.2 < h < 3.0

    def criteria(height: float):
        r = run_eurocode_check(eurocode.check_input(v.bridge(height), eurocode.trains, "slab"))
        return [c for c in r.checks if c.key in DEFAULT_CRITERIA]

    at = criteria(h)
    shallower = criteria(0.95 * h)
    assert all(c.passed for c in at)
    assert not all(c.passed for c in shallower)
    gov = max(at, key=lambda c: c.utilisation)
    assert row["governing_check"] == gov.name
    assert row["governing_utilisation"] == pytest.approx(gov.utilisation, rel=1e-12)
    assert row["governing_train"] == gov.train
    assert not bool(row["shallower_passed"])
    # the eurocode stage ran on the sized bridge: the summary reports the sized height
    summary = res.summary()
    assert summary.iloc[0]["height_m"] == pytest.approx(h)
    assert len(res.stage("eurocode")) == 10
    assert bool(summary.iloc[0]["eurocode_passed"]) == all(
        bool(p) for p in res.stage("eurocode")["passed"]
    )


def test_summary_takes_the_maxima_over_trains_and_names_the_critical_train(tmp_path):
    study = _eurocode_study(trains=("HSLM-A1", "HSLM-A4", "HSLM-A10"))
    res = run_study(study, tmp_path / "s.sqlite", executor=SerialExecutor())
    summary = res.summary()
    assert len(summary) == 2
    for _, s in summary.iterrows():
        rows = res.cases[res.cases["bridge_id"] == s["bridge_id"]]
        assert s["mf_deck_acceleration"] == pytest.approx(rows["deck_acceleration"].max())
        assert s["utilisation"] == pytest.approx(rows["governing_utilisation"].max())
        # the critical train governs the larger-utilised of the two criteria
        ua = rows["deck_acceleration_utilisation"].to_numpy()
        ud = rows["comfort_deflection_utilisation"].to_numpy()
        col = ua if ua.max() >= ud.max() else ud
        assert s["critical_train"] == rows.iloc[int(np.argmax(col))]["train"]
        assert critical_train(rows) == int(str(s["critical_train"])[6:])


def test_results_store_rejects_rows_without_id(tmp_path):
    with ResultsStore(tmp_path / "x.sqlite") as store:
        with pytest.raises(ValueError, match="case_id"):
            store.write({"stage": "eurocode"})
        store.write({"case_id": "a", "value": 1.5, "note": "x"})
        store.write({"case_id": "b", "value": float("nan"), "other": 2})
        df = store.frame()
    assert list(df["case_id"]) == ["a", "b"]
    assert df["value"].iloc[0] == 1.5 and np.isnan(df["value"].iloc[1])
    with pytest.raises(FileNotFoundError, match="does not exist"):
        ResultsStore(Path(tmp_path) / "missing" / "x.sqlite")


def test_later_stages_use_only_the_current_definitions_rows(tmp_path):
    """A results table that also holds the rows of an earlier definition of the study
    (another sizing range, so another sized height): the eurocode stage runs on the height
    of the current sizing case, not on a stale row of the same bridge."""
    v = BridgeVariant("slab", 20.0)
    eurocode = EurocodeOptions(trains=("HSLM-A1",), speeds=COARSE)
    path = tmp_path / "s.sqlite"
    # a sizing whose 5 % check fails far above the minimum: the lowest height passes
    first = ParametricStudy("s", (v,), eurocode, sizing=SizingOptions(height_min=2.5))
    a = run_study(first, path, executor=SerialExecutor())
    second = ParametricStudy("s", (v,), eurocode, sizing=SizingOptions(height_min=1.2))
    b = run_study(second, path, executor=SerialExecutor())
    assert len(load_results(path)) == 4  # both definitions' rows are kept
    for res in (a, b):
        h = float(res.stage("sizing").iloc[0]["sized_height_m"])
        assert res.stage("eurocode").iloc[0]["height_m"] == pytest.approx(h)
        assert res.summary().iloc[0]["height_m"] == pytest.approx(h)
