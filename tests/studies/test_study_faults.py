"""Studies under concurrency and faults (docs/reliability.md): one writer per results table,
workers that end with their study, a killed Dask scheduler, a case that kills its worker,
files that are not results tables, and schedulers named only in a study file."""

from __future__ import annotations

import json
import os
import re
import signal
import sqlite3
import subprocess
import sys
import time
from concurrent.futures import Future
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from helpers.faults import CRASH_CODE, CRASH_TRAIN, crash_on_train, descendants, running

import ttbi_excel.cli.study as study_cli
from solver.executors import DaskExecutor, ExecutorError, LocalExecutor, SerialExecutor
from solver.studies.lock import ResultsLock, ResultsLockedError
from solver.studies.parametric import (
    EurocodeOptions,
    ParametricStudy,
    bridge_grid,
    load_results,
    run_study,
)
from solver.studies.store import ResultsFileError, ResultsStore
from solver.units import kmh_to_ms
from ttbi_excel.cli.main import build_parser, main
from ttbi_excel.io.studyfile import load_study

ROOT = Path(__file__).resolve().parents[2]
COARSE = tuple(kmh_to_ms(v) for v in range(150, 390, 10))


def _study_file(tmp_path: Path, trains: str, run: str = 'executor = "serial"') -> Path:
    """A study of four slab bridges (20 and 25 m, h = 1.0 and 1.6 m) and the given trains."""
    f = tmp_path / "faults_study.toml"
    f.write_text(
        f"""
[study]
name = "faults"
[bridges]
types = ["slab"]
spans = [20.0, 25.0]
heights = [1.0, 1.6]
[analysis]
trains = {trains}
speed_kmh = {{ min = 150, max = 380, step = 10 }}
[run]
{run}
""",
        encoding="utf-8",
    )
    return f


def _env() -> dict[str, str]:
    """Subprocesses import this source tree."""
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _ttbi(*args: str, **kw: object) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "ttbi_excel.cli.main", *args],
        cwd=ROOT,
        env=_env(),
        text=True,
        **kw,  # type: ignore[call-overload]
    )


def _rows(results: Path) -> int:
    if not results.exists():
        return 0
    try:
        with sqlite3.connect(results, timeout=5) as con:
            return int(con.execute("SELECT COUNT(*) FROM cases").fetchone()[0])
    except sqlite3.OperationalError:
        return 0


def _wait_for(condition, timeout: float, what: str, proc=None) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if proc is not None and proc.poll() is not None:
            pytest.fail(f"the run ended before {what}")
        if time.monotonic() > deadline:
            pytest.fail(f"no {what} within {timeout} s")
        time.sleep(0.05)


def _one_case_study() -> ParametricStudy:
    return ParametricStudy(
        "one", bridge_grid(["slab"], [20.0], [1], heights=[1.6]), EurocodeOptions(("HSLM-A1",))
    )


# ------------------------------------------------------------------ one writer at a time


@pytest.mark.slow(cost=10)
def test_a_second_run_is_refused_or_waits_and_every_case_runs_once(tmp_path, capsys):
    """Two runs on one results table: while the first runs, a second one exits with 2 and
    names the holder (host, process, since when, its command); with ``--wait`` it waits,
    then runs what is missing: nothing, so every case ran once (20 runs for 20 cases)."""
    f = _study_file(tmp_path, '["HSLM-A1", "HSLM-A3", "HSLM-A5", "HSLM-A7", "HSLM-A9"]')
    results = tmp_path / "faults_study.results.sqlite"
    first = _ttbi("study", str(f), "--json", stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        _wait_for(lambda: _rows(results) >= 1, 120, "stored case", first)
        assert main(["study", str(f), "-q"]) == 2
        err = capsys.readouterr().err
        assert "the results table is in use by another run" in err
        assert f"process {first.pid} on host " in err and " since " in err
        assert "UTC (main.py study" in err  # the holder's command
        assert "or add --wait to wait for it" in err
        args = build_parser().parse_args(["study", str(f), "-q", "--json", "--wait"])
        assert study_cli.cmd_study(args) == 0
        captured = capsys.readouterr()
        second = json.loads(captured.out)
        assert "waiting for it to end" in captured.err
        out, _ = first.communicate(timeout=120)
    finally:
        if first.poll() is None:
            first.kill()
    assert first.returncode == 0
    ran_first = json.loads(out)["ran"]
    assert ran_first + second["ran"] == 20 == _rows(results)
    assert second["ran"] == 0 and second["cases"] == 20
    assert not (tmp_path / "faults_study.results.sqlite.lock").exists()


def test_a_lock_left_by_a_killed_run_is_taken_over_with_a_note(tmp_path):
    """The lock is the operating system's: it ends with its holder, and the description the
    killed holder left in the lock file becomes a note."""
    results = tmp_path / "t.results.sqlite"
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time; from solver.studies.lock import ResultsLock; "
            f"lock = ResultsLock({str(results)!r}); lock.acquire(); "
            "print('held', flush=True); time.sleep(60)",
        ],
        cwd=ROOT,
        env=_env(),
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        with pytest.raises(ResultsLockedError, match=f"process {holder.pid} on host"):
            run_study(_one_case_study(), results, executor=SerialExecutor())
        os.kill(holder.pid, signal.SIGKILL)
        holder.wait(timeout=30)
    finally:
        if holder.poll() is None:
            holder.kill()
    notes: list[str] = []
    res = run_study(_one_case_study(), results, executor=SerialExecutor(), notify=notes.append)
    assert res.ran == 1
    assert len(notes) == 1
    assert f"left by a run that ended without releasing it (process {holder.pid}" in notes[0]
    assert notes[0].endswith("taken over")


def test_adding_a_column_another_connection_has_added_is_fine(tmp_path):
    """Two connections that both add a column (what a second concurrent run did: "duplicate
    column name: bridge_id"): the second finds it there and writes its row."""
    path = tmp_path / "x.sqlite"
    with ResultsStore(path) as a, ResultsStore(path) as b:
        a.write({"case_id": "1", "bridge_id": "b1", "value": 1.5})
        b.write({"case_id": "2", "bridge_id": "b2", "value": 2.5})
        b.write({"case_id": "3", "other": "x"})
        a.write({"case_id": "4", "other": "y", "value": 3.5})
    df = load_results(path)
    assert list(df["case_id"]) == ["1", "2", "3", "4"]
    assert list(df["bridge_id"].fillna("")) == ["b1", "b2", "", ""]
    np.testing.assert_array_equal(df["value"], [1.5, 2.5, np.nan, 3.5])


def test_a_held_lock_refuses_even_in_the_same_process(tmp_path):
    results = tmp_path / "t.results.sqlite"
    with ResultsLock(results) as lock:
        assert lock.held and lock.holder() is not None
        other = ResultsLock(results)
        with pytest.raises(ResultsLockedError, match=f"process {os.getpid()}"):
            other.acquire()
    assert not lock.path.exists()
    other.acquire()
    other.release()


# ------------------------------------------------------------------ workers end with the study


def test_workers_end_when_the_study_is_killed(tmp_path):
    """SIGKILL of ``ttbi study`` on local processes: its workers, the fork server and the
    resource tracker end within seconds (they used to stay forever)."""
    f = _study_file(tmp_path, '["HSLM-A"]', 'executor = "local"\nworkers = 2')
    results = tmp_path / "faults_study.results.sqlite"
    proc = _ttbi("study", str(f), "-q", stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    started: list[int] = []
    try:
        _wait_for(lambda: _rows(results) >= 1, 180, "stored case", proc)
        started = descendants(proc.pid)
        # the resource tracker, the fork server and its two workers
        assert len(started) >= 4, started
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
        deadline = time.monotonic() + 30.0
        while running(started) and time.monotonic() < deadline:
            time.sleep(0.1)
        left = running(started)
        assert not left, f"{len(left)} processes of the killed study still run after 30 s"
    finally:
        if proc.poll() is None:
            proc.kill()
        for p in running(started):
            os.kill(p, signal.SIGKILL)


# ------------------------------------------------------------------ a case that kills its worker


class _CrashingLocal(LocalExecutor):
    """Local processes running :func:`helpers.faults.crash_on_train` instead of the case."""

    def map_unordered(self, fn, items, crashed=None):
        return super().map_unordered(crash_on_train, items, crashed)


def test_a_case_that_kills_its_worker_is_a_failed_case_and_the_study_goes_on(tmp_path):
    """The cases of HSLM-A10 end their worker process (``os._exit``): each is stored as
    failed with how its worker ended, the pool starts afresh and the others run, with the
    numbers a serial run gives; ``retry_failed`` runs the failed ones again."""
    study = ParametricStudy(
        "crash",
        bridge_grid(["slab"], [20.0, 25.0], [1], heights=[1.6]),
        EurocodeOptions(trains=("HSLM-A1", CRASH_TRAIN), speeds=COARSE),
    )
    path = tmp_path / "c.sqlite"
    with _CrashingLocal(2) as ex:
        res = run_study(study, path, executor=ex)
    assert res.ran == 4
    fails = res.failures()
    assert len(fails) == 2 and set(fails["train"]) == {CRASH_TRAIN}
    assert set(fails["error"]) == {f"worker process died: exit code {CRASH_CODE}"}
    done = res.cases[res.cases["status"] == "done"]
    assert set(done["train"]) == {"HSLM-A1"}
    serial = run_study(study, tmp_path / "s.sqlite", executor=SerialExecutor())
    ref = serial.cases.set_index("case_id").loc[done["case_id"]]
    np.testing.assert_allclose(done["deck_acceleration"], ref["deck_acceleration"], rtol=1e-12)
    again = run_study(study, path, executor=SerialExecutor(), retry_failed=True)
    assert again.ran == 2 and set(again.cases["status"]) == {"done"}


def test_a_worker_death_without_a_recorder_is_an_executor_error():
    """Without a recorder of crashed cases, a worker's death stops the run with an
    ExecutorError naming how the worker ended, every time. Thirty deaths in a row: while the
    exit code was read as the pool's manager thread joined the same process, the two threads
    raced for the fork server's one status message and about one death in seven was reported
    as "exit code 255" (9 of 60 measured); the code is now read after the pool's shutdown."""
    messages = set()
    with LocalExecutor(1) as ex:
        for _ in range(30):
            with pytest.raises(ExecutorError) as err:
                list(ex.map_unordered(os._exit, [CRASH_CODE]))
            messages.add(str(err.value))
    assert messages == {f"a local worker process died: exit code {CRASH_CODE}"}


# ------------------------------------------------------------------ Dask faults


class _FakeClient:
    """A Dask client whose futures are already settled (a result or an error)."""

    status = "running"
    scheduler = SimpleNamespace(address="tcp://cluster:8786")

    def __init__(self, errors: dict[int, Exception]) -> None:
        self.errors = errors

    def scheduler_info(self) -> dict[str, object]:
        return {"workers": {"w1": {}, "w2": {}}}

    def submit(self, fn, item, pure=False):
        f: Future[object] = Future()
        if item in self.errors:
            f.set_exception(self.errors[item])
        else:
            f.set_result(fn(item))
        return f


def _fake_dask(errors: dict[int, Exception]) -> DaskExecutor:
    pytest.importorskip("distributed")
    ex = DaskExecutor(client=_FakeClient(errors))
    ex._distributed = SimpleNamespace(wait=lambda fs, return_when: SimpleNamespace(done=set(fs)))
    return ex


def test_dask_killed_worker_is_a_failed_case_and_a_lost_scheduler_an_executor_error():
    """The distributed error types: KilledWorker (every worker that ran the case died) gives
    the case's crash result; a cancelled future (the scheduler is gone) stops the run with
    an ExecutorError naming the scheduler."""
    pytest.importorskip("distributed")
    from distributed.client import FuturesCancelledError
    from distributed.scheduler import KilledWorker

    ex = _fake_dask({2: KilledWorker("task", "tcp://w2", 3)})
    got = dict(ex.map_unordered(abs, [1, 2, 3], crashed=lambda item, msg: msg))
    assert got[1] == 1 and got[3] == 3
    assert got[2].startswith("worker process died: every Dask worker that ran it died")
    ex = _fake_dask({2: FuturesCancelledError([])})
    with pytest.raises(ExecutorError, match="the Dask scheduler tcp://cluster:8786 no longer"):
        list(ex.map_unordered(abs, [1, 2, 3]))


def _start(cmd: list[str]) -> subprocess.Popen[bytes]:
    return subprocess.Popen(
        [sys.executable, "-m", *cmd],
        cwd=ROOT,
        env=_env(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


@pytest.mark.slow(cost=14)
def test_a_killed_dask_scheduler_stops_the_study_with_a_message_and_keeps_its_cases(tmp_path):
    """A scheduler and a worker of their own; the scheduler is killed (SIGKILL) once three
    cases are stored. ``ttbi study`` exits with 2 and says what happened, with no traceback;
    the stored cases are kept and the same study resumes with the rest."""
    pytest.importorskip("distributed")
    scheduler_file = tmp_path / "scheduler.json"
    scheduler = _start(
        [
            "distributed.cli.dask_scheduler",
            *("--host", "127.0.0.1", "--port", "0", "--no-dashboard"),
            *("--scheduler-file", str(scheduler_file)),
        ]
    )
    worker = None
    try:
        _wait_for(scheduler_file.exists, 60, "scheduler", scheduler)
        time.sleep(0.2)  # the file is written in one go, but not atomically
        address = json.loads(scheduler_file.read_text())["address"]
        worker = _start(
            [
                "distributed.cli.dask_worker",
                address,
                *("--nworkers", "1", "--nthreads", "1", "--no-dashboard"),
            ]
        )
        f = _study_file(tmp_path, '["HSLM-A"]', 'executor = "dask"')
        results = tmp_path / "faults_study.results.sqlite"
        proc = _ttbi(
            "study",
            str(f),
            "-q",
            "--scheduler",
            address,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        try:
            _wait_for(lambda: _rows(results) >= 3, 180, "three stored cases", proc)
            os.killpg(scheduler.pid, signal.SIGKILL)
            _, err = proc.communicate(timeout=120)
        finally:
            if proc.poll() is None:
                proc.kill()
    finally:
        for p in (scheduler, worker):
            if p is not None and p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
    assert proc.returncode == 2, err
    assert "Traceback" not in err and "ERROR" not in err, err
    assert f"the study stopped: the Dask scheduler {address} no longer answers" in err
    assert f"Every finished case is kept in {results}" in err
    assert "run the same command to resume" in err
    kept = load_results(results)
    assert 3 <= len(kept) < 40 and set(kept["status"]) == {"done"}
    res = run_study(load_study(f, scheduler=address).study, results, executor=SerialExecutor())
    assert res.ran == 40 - len(kept) and len(load_results(results)) == 40


# ------------------------------------------------------------ files that are not results tables


def _foreign(path: Path, sql: list[str]) -> bytes:
    with sqlite3.connect(path) as con:
        for q in sql:
            con.execute(q)
    con.close()
    return path.read_bytes()


@pytest.mark.parametrize(
    ("sql", "said"),
    [
        (["CREATE TABLE customers (name TEXT)"], "with other tables (customers)"),
        (
            ["CREATE TABLE cases (case_id TEXT)", "CREATE TABLE meta (key TEXT, value TEXT)"],
            "without the ttbi marker",
        ),
        (
            [
                "CREATE TABLE cases (case_id TEXT)",
                "CREATE TABLE meta (key TEXT, value TEXT)",
                "INSERT INTO meta VALUES ('format', 'ttbi study results 1')",
                "CREATE TABLE orders (n INTEGER)",
            ],
            "with other tables (orders)",
        ),
    ],
    ids=["other tables", "no marker", "marker and other tables"],
)
def test_a_database_that_is_not_a_results_table_is_refused_and_left_alone(tmp_path, sql, said):
    path = tmp_path / "data.sqlite"
    before = _foreign(path, sql)
    with pytest.raises(ResultsFileError, match=re.escape(said)):
        run_study(_one_case_study(), path, executor=SerialExecutor())
    with pytest.raises(ResultsFileError, match="not a ttbi results table"):
        load_results(path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data.sqlite"]  # no lock file left


def test_ttbi_study_refuses_other_files_and_names_a_damaged_one(tmp_path, capsys):
    """Exit 2 with the file named and no traceback: another database, a file that is not
    SQLite, a results table cut in half."""
    f = _study_file(tmp_path, '["HSLM-A1"]')
    other = tmp_path / "other.sqlite"
    _foreign(other, ["CREATE TABLE customers (name TEXT)"])
    assert main(["study", str(f), "-q", "--results", str(other)]) == 2
    err = capsys.readouterr().err
    assert f"--results: {other} — expected a ttbi results table or a new file" in err
    assert "an SQLite database with other tables (customers)" in err
    text = tmp_path / "notes.sqlite"
    text.write_text("not a database\n", encoding="utf-8")
    assert main(["study", str(f), "-q", "--results", str(text)]) == 2
    assert "the file is not an SQLite database" in capsys.readouterr().err
    assert text.read_text(encoding="utf-8") == "not a database\n"
    # a results table cut in half (a full disk, a copy that stopped)
    damaged = tmp_path / "damaged.sqlite"
    with ResultsStore(damaged) as store:
        store.write({"case_id": "c", "stage": "eurocode", "note": "x"})
    with sqlite3.connect(damaged) as con:
        con.executemany(
            "INSERT INTO cases (case_id, note) VALUES (?, ?)",
            [(f"c{i}", "x" * 100) for i in range(2000)],
        )
    con.close()
    size = damaged.stat().st_size
    os.truncate(damaged, size // 2)
    assert main(["study", str(f), "-q", "--results", str(damaged)]) == 2
    err = capsys.readouterr().err
    assert f"--results: {damaged}" in err and "the file is damaged" in err
    assert "Traceback" not in err and "internal error" not in err


def test_a_damaged_index_page_is_named_when_the_table_is_opened(tmp_path, capsys):
    """A results table whose case-id index page is overwritten (the file header, the schema
    and the table pages intact) is refused when opened, with the file named and left as it
    is: before, it was accepted and the study failed at its next write (PRAGMA quick_check)."""
    f = _study_file(tmp_path, '["HSLM-A1"]')
    damaged = tmp_path / "index.sqlite"
    with ResultsStore(damaged) as store:
        store.write({"case_id": "c", "stage": "eurocode", "note": "x"})
    with sqlite3.connect(damaged) as con:
        con.executemany(
            "INSERT INTO cases (case_id, note) VALUES (?, ?)",
            [(f"c{i:04d}", "x" * 100) for i in range(2000)],
        )
        (root,) = con.execute(
            "SELECT rootpage FROM sqlite_master WHERE type = 'index' AND tbl_name = 'cases'"
        ).fetchone()
        (page,) = con.execute("PRAGMA page_size").fetchone()
    con.close()
    with open(damaged, "r+b") as fh:  # an interior index page: garbage after its header
        fh.seek((root - 1) * page + 12)
        fh.write(b"\xa5" * (page - 12))
    with sqlite3.connect(damaged) as con:  # SQLite itself still opens and lists the tables
        assert {r[0] for r in con.execute("SELECT name FROM sqlite_master")} >= {"cases"}
    con.close()
    before = damaged.read_bytes()
    with pytest.raises(ResultsFileError, match="damaged"):
        ResultsStore(damaged)
    assert main(["study", str(f), "-q", "--results", str(damaged)]) == 2
    err = capsys.readouterr().err
    assert f"--results: {damaged}" in err and "the file is damaged" in err
    assert "Traceback" not in err
    assert damaged.read_bytes() == before


# ------------------------------------------------------------------ schedulers and trust


def _record_executor(monkeypatch) -> list[tuple[object, ...]]:
    """``make_executor`` of ``ttbi study`` records its arguments and goes no further."""
    calls: list[tuple[object, ...]] = []

    def fake(name, workers, scheduler):
        calls.append((name, workers, scheduler))
        raise RuntimeError("(recorded)")

    monkeypatch.setattr(study_cli, "make_executor", fake)
    return calls


def test_a_scheduler_named_only_in_the_study_file_needs_the_command_line(
    tmp_path, capsys, monkeypatch
):
    """Dask exchanges pickled data: the file's scheduler is used only when the command line
    names it (``--scheduler``) or confirms it (``--trust-scheduler``)."""
    calls = _record_executor(monkeypatch)
    f = _study_file(tmp_path, '["HSLM-A1"]', 'executor = "dask"\nscheduler = "tcp://10.9.8.7:8786"')
    assert main(["study", str(f), "-q"]) == 2
    err = capsys.readouterr().err
    assert "[run] scheduler: 'tcp://10.9.8.7:8786' — expected a scheduler you name yourself" in err
    assert "--scheduler tcp://10.9.8.7:8786" in err and "pickled data" in err
    assert calls == []  # no connection was tried
    assert main(["study", str(f), "-q", "--scheduler", "tcp://10.9.8.7:8786"]) == 2
    assert calls == [("dask", 0, "tcp://10.9.8.7:8786")]
    assert "(or --trust-scheduler)" in err
    args = build_parser().parse_args(["study", str(f), "-q", "--trust-scheduler"])
    with pytest.raises(study_cli.InputError, match="recorded"):
        study_cli.cmd_study(args)
    assert calls[-1] == ("dask", 0, "tcp://10.9.8.7:8786")
    # another executor on the command line: no Dask, nothing to confirm
    with pytest.raises(study_cli.InputError, match="recorded"):
        study_cli.cmd_study(build_parser().parse_args(["study", str(f), "--executor", "serial"]))
    assert calls[-1] == ("serial", 0, "tcp://10.9.8.7:8786")


def test_dask_in_the_file_with_the_scheduler_on_the_command_line(tmp_path, capsys, monkeypatch):
    """``[run] executor = "dask"`` without a scheduler, ``--scheduler`` on the command line:
    the run goes to that scheduler (it used to be refused: "[run] scheduler: ''")."""
    calls = _record_executor(monkeypatch)
    f = _study_file(tmp_path, '["HSLM-A1"]', 'executor = "dask"')
    assert main(["study", str(f), "-q", "--scheduler", "tcp://127.0.0.1:8786"]) == 2
    assert calls == [("dask", 0, "tcp://127.0.0.1:8786")]
    assert "[run] scheduler" not in capsys.readouterr().err
    # without it, the file's problem is named as before
    assert main(["study", str(f), "-q"]) == 2
    assert "[run] scheduler: ''" in capsys.readouterr().err


def test_a_dask_study_sheet_with_the_scheduler_on_the_command_line(tmp_path, capsys, monkeypatch):
    """A workbook whose Study sheet says executor dask and names no scheduler runs with
    ``ttbi study WORKBOOK.xlsx --scheduler ADDRESS`` (as a study file does); without it the
    sheet's scheduler cell is named."""
    from ttbi_excel.excel import schema as sc
    from ttbi_excel.excel.examples import fill_inputs
    from ttbi_excel.excel.ports import OpenpyxlPort
    from ttbi_excel.excel.template import build_template

    calls = _record_executor(monkeypatch)
    wb = build_template()
    fields = {
        "in_study_name": "sheet",
        "in_study_speed_min": 200.0,
        "in_study_speed_max": 320.0,
        "in_study_speed_step": 20.0,
        "in_study_line_speed": 250.0,
        "in_study_executor": "dask",
    }
    lists = {sc.STUDY_LISTS.name: [["slab", 15.0, 1, 0.9, "HSLM-A1", "lower"]]}
    fill_inputs(OpenpyxlPort(wb, "study.xlsx"), fields, lists)
    f = tmp_path / "study.xlsx"
    wb.save(f)
    assert main(["study", str(f), "-q", "--scheduler", "tcp://127.0.0.1:8786"]) == 2
    assert calls == [("dask", 0, "tcp://127.0.0.1:8786")]
    capsys.readouterr()
    assert main(["study", str(f), "-q"]) == 2
    assert "scheduler" in capsys.readouterr().err
    assert len(calls) == 1
