"""Study files and ``ttbi study``: parsing, input problems named by key, the command."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pandas as pd
import pytest

from solver.studies.parametric import load_results
from ttbi_excel.cli.main import main
from ttbi_excel.io.errors import InputError
from ttbi_excel.io.studyfile import load_study, parse_study

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
STUDY_EXAMPLES = sorted(EXAMPLES.glob("*study.toml"))

TINY = """
[study]
name = "tiny"
[bridges]
types = ["slab"]
spans = [20.0, 25.0]
heights = [1.0, 1.6]
[analysis]
trains = ["HSLM-A1", "HSLM-A10"]
speed_kmh = { min = 150, max = 380, step = 10 }
[run]
executor = "serial"
"""


def test_real_trains_in_a_study() -> None:
    """A study runs real trains named like HSLM trains (docs/real-trains.md), one case each."""
    data = tomllib.loads(TINY.replace('"HSLM-A1", "HSLM-A10"', '"ice 2", "HSLM-A1"'))
    assert parse_study(data).study.eurocode.trains == ("ICE2", "HSLM-A1")


def problems(data: dict) -> list[str]:
    with pytest.raises(InputError) as err:
        parse_study(data, "study.toml")
    return [str(p) for p in err.value.problems]


@pytest.mark.parametrize("path", STUDY_EXAMPLES, ids=lambda p: p.name)
def test_study_examples_read(path: Path) -> None:
    sf = load_study(path)
    assert sf.study.bridges
    assert sf.run.results.name == path.stem + ".results.sqlite"


def test_report_scale_example_expands_to_72_sized_bridges() -> None:
    sf = load_study(EXAMPLES / "report_parametric_study.toml")
    s = sf.study
    assert len(s.bridges) == 3 * 8 * 3 and all(b.sized for b in s.bridges)
    assert s.eurocode is not None and len(s.eurocode.trains) == 10
    assert s.interaction is not None and s.interaction.n_realisations == 24
    assert [q.name for q in s.interaction.qualities] == ["lower", "higher"]
    assert sf.run.executor == "dask"


def test_grid_and_units() -> None:
    data = {
        "bridges": {
            "types": ["slab", "beam"],
            "spans": [20, 30],
            "n_spans": [1, 2],
            "heights": [1.2],
        },
        "analysis": {
            "trains": ["HSLM-A"],
            "speed_kmh": {"min": 150, "max": 300, "step": 50},
            "line_speed_kmh": 250,
        },
    }
    sf = parse_study(data, "s.toml")
    assert len(sf.study.bridges) == 8
    eu = sf.study.eurocode
    assert eu is not None
    assert eu.trains == tuple(f"HSLM-A{i}" for i in range(1, 11))
    assert eu.speeds == pytest.approx([150 / 3.6, 200 / 3.6, 250 / 3.6, 300 / 3.6])
    assert eu.line_speed == pytest.approx(250 / 3.6)
    assert sf.study.sizing is None and sf.study.interaction is None


def test_problems_name_the_key_value_and_expectation() -> None:
    got = problems(
        {
            "bridges": {
                "types": ["truss"],
                "spans": [20, -5],
                "n_spans": [0],
                "heights": "tall",
                "colour": "red",
            },
            "analysis": {"trains": ["TGV"]},
            "sizing": {"criteria": ["looks"]},
            "run": {"executor": "cloud", "workers": -1},
        }
    )
    text = "\n".join(got)
    assert "[bridges] types[0]: 'truss' — expected 'slab', 'beam' or 'composite'" in text
    assert "[bridges] spans[1]: -5 — expected a number > 0 [m]" in text
    assert "[bridges] n_spans[0]: 0 — expected an integer 1..10" in text
    assert "[bridges] heights: 'tall'" in text
    assert "[bridges] colour" in text
    assert "[analysis] trains[0]: 'TGV' — expected a train name" in text
    assert "HSLM-A10, ICE2, Talgo 350" in text  # the real trains are listed too
    assert "[run] executor: 'cloud'" in text
    assert "[run] workers: -1 — expected an integer 0..1024" in text


def test_sizing_interaction_and_dask_need_their_inputs() -> None:
    got = problems({"bridges": {"spans": [20]}, "sizing": {"criteria": ["looks"]}})
    assert any(p.startswith("[sizing] criteria") for p in got)
    got = problems({"bridges": {"spans": [20], "heights": [1.0]}, "run": {"executor": "dask"}})
    assert any(p.startswith("[run] scheduler") for p in got)
    got = problems(
        {
            "bridges": {"spans": [20], "heights": [1.0]},
            "analysis": {"enabled": False},
            "interaction": {"train": "critical"},
        }
    )
    assert any(p.startswith("[interaction] train") for p in got)
    got = problems(
        {"bridges": {"spans": [150], "heights": [1.0]}, "interaction": {"track_length": 400}}
    )
    assert any("track_length" in p and "450" in p for p in got)


def test_ttbi_study_runs_writes_tables_and_resumes(tmp_path, capsys) -> None:
    f = tmp_path / "tiny_study.toml"
    f.write_text(TINY, encoding="utf-8")
    assert main(["study", str(f), "-q"]) == 0
    out = capsys.readouterr().out
    assert "8 cases (8 run now, 0 from the results table)" in out
    assert "governing check" in out
    res = tmp_path / "tiny_study.results.sqlite"
    assert len(load_results(res)) == 8
    summary = pd.read_csv(tmp_path / "tiny_study_results" / "summary.csv")
    assert len(summary) == 4
    cases = pd.read_csv(tmp_path / "tiny_study_results" / "cases.csv")
    assert len(cases) == 8 and set(cases["status"]) == {"done"}
    # a second run reads everything back
    assert main(["study", str(f), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["cases"] == 8 and data["ran"] == 0 and data["failed"] == 0
    assert len(data["summary"]) == 4
    # the 20 m bridge with h = 1.0 m fails its deck acceleration: --strict says so
    assert not summary["eurocode_passed"].all()
    assert main(["study", str(f), "-q", "--strict"]) == 1


def test_ttbi_study_says_when_its_first_run_compiles(tmp_path, capsys, monkeypatch) -> None:
    """A study run on this machine says on stderr that it compiles the solver's loops first
    when numba's cache has no kernel (here: as the kernel answers, patched) and a case is
    left to run; it says nothing of it with ``--json`` or ``-q``, nor when a resumed study
    has every case in its results already."""
    from solver.moving_force import _kernel

    f = tmp_path / "tiny_study.toml"
    f.write_text(TINY, encoding="utf-8")
    monkeypatch.setattr(_kernel, "compiled_code_cached", lambda: False)
    notice = "compiling the solver's loops"
    assert main(["study", str(f), "--json"]) == 0
    assert notice not in capsys.readouterr().err
    assert main(["study", str(f)]) == 0  # resumed: nothing left to run
    assert notice not in capsys.readouterr().err
    other = tmp_path / "other.results.sqlite"
    assert main(["study", str(f), "--results", str(other)]) == 0
    assert notice in capsys.readouterr().err


def test_ttbi_study_bad_file_is_an_input_problem(tmp_path, capsys) -> None:
    f = tmp_path / "bad_study.toml"
    f.write_text('[bridges]\nspans = ["long"]\n', encoding="utf-8")
    assert main(["study", str(f)]) == 2
    err = capsys.readouterr().err
    assert "[bridges] spans[0]: 'long' — expected a number > 0 [m]" in err
    assert main(["study", str(tmp_path / "missing.toml")]) == 2
    assert main(["study", str(f.with_name("x.toml")), "--executor", "dask"]) == 2


def test_a_section_that_is_not_a_table_is_an_input_problem() -> None:
    got = problems({"bridges": {"spans": [20], "heights": [1.0]}, "interaction": 5})
    assert "[interaction]: 5 — expected a table" in got
