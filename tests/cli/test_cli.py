"""The ``ttbi`` command: tables, JSON, exit codes and clear messages for bad input."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from ttbi_excel.cli.main import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

SMALL = """
[project]
name = "small"
[bridge]
spans = [20.0]
EI = 2.4317e10
mass = 15000
damping = 0.01
[analysis]
trains = ["HSLM-A1", "HSLM-A4"]
speed_kmh = { min = 280, max = 340, step = 10 }
line_speed_kmh = 280
"""


@pytest.fixture
def small_case(tmp_path: Path) -> Path:
    p = tmp_path / "small.toml"
    p.write_text(SMALL)
    return p


def test_check_json_contract(
    small_case: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The documented JSON fields (docs/cli.md) are present with SI values."""
    out = tmp_path / "res"
    code = main(["check", str(small_case), "--json", "-q", "-o", str(out)])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert data["frequencies_hz"][0] == pytest.approx(5.0, rel=1e-4)
    names = {c["name"] for c in data["checks"]}
    assert {"deck acceleration", "deflection L/600 (LM71)"} <= names
    for c in data["checks"]:
        assert {"name", "value", "limit", "utilisation", "passed", "governing"} <= set(c)
        assert {"train", "speed_kmh", "position_m"} <= set(c["governing"])
        assert c["passed"] == (c["value"] <= c["limit"])
    rec = data["envelope"][0]
    assert {"train", "speed_kmh", "max_deck_acceleration", "max_deck_displacement"} <= set(rec)
    assert {r["train"] for r in data["envelope"]} == {"HSLM-A1", "HSLM-A4"}
    # the envelope holds displacements in m: a 20 m bridge deflects millimetres
    assert 1e-4 < max(r["max_deck_displacement"] for r in data["envelope"]) < 0.1
    acc = next(c for c in data["checks"] if c["name"] == "deck acceleration")
    assert acc["value"] >= max(r["max_deck_acceleration"] for r in data["envelope"]) - 1e-9
    for name in ("checks", "envelope", "deck_envelope", "dynamic_factors", "modes"):
        assert (out / f"{name}.csv").exists()
    env = pd.read_csv(out / "envelope.csv")
    assert {"speed_kmh", "max_deck_acceleration_ms2", "max_deck_displacement_mm"} <= set(env)


def test_json_text_is_the_indented_json(
    small_case: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The ``--json`` text reads back as ``json.dumps(payload, indent=2)`` does (NaN, nested
    and empty containers, non-ASCII text, keys that are not strings included), one envelope
    record per line."""
    from ttbi_excel.cli.check import json_text

    payload = {
        "a": [1.5, float("nan"), None],
        "b": {"c": [], "d": {}, "e": [{"f": "m/s²", "g": [1, {"h": 2}]}]},
        "": "x",
        "i": [[1, 2], [3]],
        1: {None: True, 2.5: "y"},  # keys as json writes them
    }
    text = json_text(payload)
    assert text == json_text(json.loads(text))
    assert json.dumps(json.loads(text), indent=2) == json.dumps(payload, indent=2)
    assert main(["check", str(small_case), "--json", "-q", "-o", str(tmp_path / "r")]) == 0
    out = capsys.readouterr().out
    data = json.loads(out)
    lines = out.splitlines()
    records = [ln for ln in lines if '"max_deck_acceleration": ' in ln]
    assert len(records) == len(data["envelope"]) > 0
    assert json.loads(records[0].rstrip(",")) == data["envelope"][0]


def test_check_with_a_real_train(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``ttbi check`` runs a real train named next to an HSLM train (docs/real-trains.md): it
    has its own envelope rows and the run notes its status."""
    p = tmp_path / "real.toml"
    p.write_text(SMALL.replace('trains = ["HSLM-A1", "HSLM-A4"]', 'trains = ["ICE2", "HSLM-A1"]'))
    code = main(["check", str(p), "--json", "-q", "-o", str(tmp_path / "r")])
    data = json.loads(capsys.readouterr().out)
    assert code == 0
    assert {r["train"] for r in data["envelope"]} == {"ICE2", "HSLM-A1"}
    ice = [r for r in data["envelope"] if r["train"] == "ICE2"]
    assert all(r["max_deck_acceleration"] > 0 and r["max_deck_displacement"] > 0 for r in ice)
    assert any("ICE2: real-train axle loads, UNVERIFIED" in n for n in data["notes"])


def test_check_prints_tables(
    small_case: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["check", str(small_case), "-q", "-o", str(tmp_path / "r")])
    text = capsys.readouterr().out
    assert code == 0
    assert "deck acceleration" in text and "Overall" in text
    assert "m/s²" in text and "mm" in text


def test_strict_exit_code(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """--strict returns 1 when a check fails (this light bridge fails the acceleration)."""
    p = tmp_path / "light.toml"
    p.write_text(SMALL.replace("mass = 15000", "mass = 5000").replace("EI = 2.4317e10", "EI = 8e9"))
    assert main(["check", str(p), "-q", "--strict", "-o", str(tmp_path / "r")]) == 1


def test_modes_json(small_case: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["modes", str(small_case), "--json", "-o", str(tmp_path / "m")])
    data = json.loads(capsys.readouterr().out)
    assert code == 0
    assert len(data["frequencies_hz"]) == 3  # 5, 20, 45 Hz: up to max(30, 1.5 f1, f3)
    shapes = pd.read_csv(tmp_path / "m" / "mode_shapes.csv")
    assert list(shapes.columns) == ["x_m", "mode_1", "mode_2", "mode_3"]


@pytest.mark.parametrize(
    ("bad", "field"),
    [
        ("spans = [20.0]", "spans = [-20.0]"),
        ("EI = 2.4317e10", "EI = 0"),
        ("mass = 15000", "mass = -3"),
        ('trains = ["HSLM-A1", "HSLM-A4"]', 'trains = ["HSLM-Z"]'),
        ("speed_kmh = { min = 280, max = 340, step = 10 }", "speed_kmh = { min = 340, max = 280 }"),
        ("line_speed_kmh = 280", "line_speed_kmh = 280\nspeeed = 1"),
    ],
)
def test_bad_input_message(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], bad: str, field: str
) -> None:
    """Each bad input gives exit code 2 and a message naming the field, without traceback."""
    p = tmp_path / "bad.toml"
    p.write_text(SMALL.replace(bad, field))
    code = main(["check", str(p), "-q", "-o", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert code == 2
    assert "Traceback" not in err
    key = field.split("=")[0].strip().split("\n")[-1]
    assert key.split()[0] in err or "speeed" in err
    assert "expected" in err


def test_missing_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["check", str(tmp_path / "nope.toml")])
    err = capsys.readouterr().err
    assert code == 2
    assert "nope.toml" in err and "Traceback" not in err


def test_shipped_example_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The README's main job."""
    code = main(["check", str(EXAMPLES / "slab_bridge_20m.toml"), "-q", "-o", str(tmp_path / "r")])
    assert code == 0
    assert "Overall  : PASS" in capsys.readouterr().out


def test_the_parser_imports_no_solver_or_workbook_code() -> None:
    """``ttbi --version`` and ``ttbi CMD --help`` load the parser only: importing
    ``ttbi_excel.cli.main`` pulls in no numerical or workbook library (each command's module
    is imported when it runs). Checked in a fresh interpreter, by module, not by time."""
    import subprocess
    import sys

    heavy = ("numpy", "scipy", "pandas", "numba", "openpyxl", "solver.design", "ttbi_excel.excel")
    code = (
        "import sys, ttbi_excel.cli.main as m; m.build_parser(); "
        f"print([n for n in {heavy!r} if n in sys.modules])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout


def test_a_check_without_interaction_loads_no_passage_code(tmp_path: Path) -> None:
    """``ttbi check`` of a case without ``[interaction]`` imports neither the interaction
    passage (its compiled kernel, the vehicles) nor the study: they are imported where an
    interaction study runs. Checked in a fresh interpreter, by module, not by time."""
    import subprocess
    import sys

    p = tmp_path / "small.toml"
    p.write_text(SMALL)
    heavy = (
        "solver.interaction.passage",
        "solver.interaction.study",
        "solver.interaction._kernel",
        "solver.interaction.vehicle",
    )
    code = (
        "import sys\n"
        "from ttbi_excel.cli.main import main\n"
        f"try:\n    main(['check', {str(p)!r}, '-q', '-o', {str(tmp_path / 'out')!r}])\n"
        "except SystemExit:\n    pass\n"
        f"print([n for n in {heavy!r} if n in sys.modules])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]", out.stdout + out.stderr


def test_check_reports_design_load_effects(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """``ttbi check --json`` gives each envelope row its largest moment and shear and a
    ``design_load_effects`` table per span and effect (docs/cli.md); design_load_effects.csv
    holds the same in kN m / kN; a real train gets the Annex C information value. On two
    continuous spans the hogging moment is compared too, and every design value is the larger
    of Φ·LM71 and (1 + φ'_dyn + φ''/2) × static (EN 1991-2 6.4.6.5(3))."""
    p = tmp_path / "two.toml"
    p.write_text(
        SMALL.replace("spans = [20.0]", "spans = [20.0, 20.0]").replace(
            'trains = ["HSLM-A1", "HSLM-A4"]', 'trains = ["ICE2", "HSLM-A1"]'
        )
    )
    out = tmp_path / "r"
    assert main(["check", str(p), "--json", "-q", "-o", str(out)]) == 0
    data = json.loads(capsys.readouterr().out)
    for r in data["envelope"]:
        assert r["max_moment_Nm"] > 0 and r["max_shear_N"] > 0
    effects = data["design_load_effects"]
    assert {(e["span"], e["effect"]) for e in effects} == {
        (s, k) for s in (1, 2) for k in ("sagging moment", "hogging moment", "shear")
    }
    from solver.provenance import STATUSES

    for c in data["checks"]:  # every limit names its clause and the status of its data
        assert c["clause"] and c["data_status"]
        assert set(c["data_status"].split("; ")) <= set(STATUSES)
    for e in effects:
        assert e["clause"] == "EN 1991-2 6.4.6.5(3)"
        assert e["status"] == "UNVERIFIED – recollection"
        want = (1 + e["phi_dyn"] + e["phi_double_prime"] / 2) * e["static"]
        assert e["dynamic_design"] == pytest.approx(want, rel=1e-12)
        assert e["design_value"] == pytest.approx(max(e["lm71"], e["dynamic_design"]))
        assert e["governing"] == ("dynamic" if e["dynamic_design"] > e["lm71"] else "LM71")
        assert e["annex_c"] is not None and e["annex_c"] > 0  # ICE2 is a real train
    sag = max(e["lm71"] for e in effects if e["effect"] == "sagging moment")
    assert sag > 1e6  # N m: LM71 on 20 m spans gives some MN m
    peaks = data["span_peaks"]
    assert [(p["span"], p["quantity"]) for p in peaks] == [
        (s, q) for s in (1, 2) for q in ("deck acceleration", "deck displacement")
    ]
    acc = next(c for c in data["checks"] if c["key"] == "deck_acceleration")
    assert acc["value"] == pytest.approx(max(p["value"] for p in peaks if p["unit"] == "m/s²"))
    assert len(pd.read_csv(out / "span_peaks.csv")) == 4
    csv = pd.read_csv(out / "design_load_effects.csv")
    assert set(csv["unit"]) == {"kN m", "kN"}
    first = effects[0]
    assert csv["design_value"].iloc[0] == pytest.approx(first["design_value"] * 1e-3)
    env = pd.read_csv(out / "envelope.csv")
    assert env["max_moment_knm"].max() == pytest.approx(
        max(r["max_moment_Nm"] for r in data["envelope"]) * 1e-3
    )


def test_check_with_deck_ends(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """With ``[bridge] deck_end`` the δH and δV checks of both ends of the span appear in the
    printed table, the JSON checks and checks.csv, in mm in the tables. Reference: δH = Φ3·θ·e
    and δV = Φ3·θ·a with θ = 1.594433 mrad, LM71 on this 20 m simply supported span by the
    direct search of placements with the closed-form rotation influence line
    (tests/moving_force/test_deck_ends.py)."""
    p = tmp_path / "ends.toml"
    p.write_text(
        SMALL.replace("damping = 0.01", "damping = 0.01\ndeck_end = { e = 1.1, overhang = 0.4 }")
    )
    out = tmp_path / "r"
    assert main(["check", str(p), "-q", "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert text.count("deck-end displacement δH (LM71)") == 2
    assert text.count("deck-end displacement δV (LM71)") == 2
    assert main(["check", str(p), "--json", "-q", "-o", str(out)]) == 0
    data = json.loads(capsys.readouterr().out)
    ends = [c for c in data["checks"] if c["key"].startswith("deck_end")]
    assert [c["key"] for c in ends] == ["deck_end_horizontal"] * 2 + ["deck_end_vertical"] * 2
    assert [c["governing"]["position_m"] for c in ends] == [0.0, 20.0, 0.0, 20.0]
    assert all(c["clause"] == "EN 1991-2 6.5.4.5.2" and c["role"] == "limit" for c in ends)
    h, v = ends[0], ends[2]
    assert h["limit"] == 0.008 and v["limit"] == 0.002  # SI in the JSON; 280 km/h > 160
    theta = 1.594433e-3 * data["Phi"]
    assert data["Phi"] == pytest.approx(2.16 / (20**0.5 - 0.2) + 0.73)  # Φ3, L_Φ = 20 m
    assert h["value"] == pytest.approx(theta * 1.1, rel=2e-5)
    assert v["value"] == pytest.approx(theta * 0.4, rel=2e-5)
    csv = pd.read_csv(out / "checks.csv")
    rows = csv[csv["key"] == "deck_end_horizontal"]
    assert list(rows["unit"]) == ["mm", "mm"] and list(rows["limit"]) == [8.0, 8.0]
    assert rows["value"].iloc[0] == pytest.approx(h["value"] * 1e3, rel=1e-5)


def test_csv_tables_are_those_pandas_writes(tmp_path: Path) -> None:
    """``export_csv`` writes its tables with the csv module a column at a time; pandas'
    ``DataFrame.to_csv(index=False, float_format="%.6g")`` (a second writer, the one it
    replaced) gives the same bytes: for every table of a check with design load effects and
    for a table of every kind of cell (floats with NaN, integers, booleans, nullable integers,
    strings that need quoting, missing strings, objects mixing floats and text, and a table
    whose columns repeat a name, as the report's tables may)."""
    from solver.moving_force.check import run_eurocode_check
    from ttbi_excel.io import tables as rt
    from ttbi_excel.io.casefile import load_case

    p = tmp_path / "small.toml"
    p.write_text(SMALL)
    result = run_eurocode_check(load_case(p).check)
    tables = {
        **rt.check_tables(result),
        "mode_shapes": rt.mode_shapes_table(result.basis),
        "kinds": pd.DataFrame(
            {
                "float": [1.23456789, float("nan"), -1e-7, 3.0],
                "int": [1, -2, 3, 4],
                "bool": [True, False, True, False],
                "nullable": pd.array([1, None, 3, 4], dtype="Int64"),
                "text": ["a,b", 'q"x', None, "line\nbreak"],
                "mixed": [1.23456789, None, "x", float("nan")],
            }
        ),
        "repeated_names": pd.DataFrame([[1.5, "a"], [2.5, "b"]], columns=["x", "x"]),
    }
    written = rt.export_csv(tables, tmp_path / "csv")
    assert [f.name for f in written] == [f"{name}.csv" for name in tables]
    for (name, df), f in zip(tables.items(), written, strict=True):
        expected = tmp_path / f"{name}.pandas.csv"
        df.to_csv(expected, index=False, float_format="%.6g")
        assert f.read_bytes() == expected.read_bytes(), name


def _fresh_answer(code: str, cache: Path | None = None) -> str:
    """What ``code`` prints in a fresh interpreter (with numba's cache in ``cache``)."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache)) if cache is not None else None
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env
    )
    return out.stdout.strip()


def test_the_first_run_says_it_compiles(
    small_case: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Before the first check after installing (numba's cache without the kernel: an empty
    ``NUMBA_CACHE_DIR``, read in a fresh interpreter) the kernel answers that it is not
    cached; after a check in this process it is. ``ttbi check`` says on stderr that it
    compiles first exactly when the answer is no, and with ``-q`` never."""
    from solver.moving_force import _kernel

    code = "from solver.moving_force._kernel import compiled_code_cached as c; print(c())"
    assert _fresh_answer(code, tmp_path / "empty-cache") == "False"

    notice = "compiling the solver's loops"
    assert main(["check", str(small_case), "-q", "-o", str(tmp_path / "r")]) == 0
    assert _kernel.compiled_code_cached() is True
    assert _fresh_answer(code) == "True"  # a fresh interpreter, the session's cache
    assert main(["check", str(small_case), "-o", str(tmp_path / "r")]) == 0
    assert notice not in capsys.readouterr().err
    monkeypatch.setattr(_kernel, "compiled_code_cached", lambda: False)
    assert main(["check", str(small_case), "-o", str(tmp_path / "r")]) == 0
    assert notice in capsys.readouterr().err
    assert main(["check", str(small_case), "-q", "-o", str(tmp_path / "r")]) == 0
    assert notice not in capsys.readouterr().err


def test_the_first_interaction_study_says_it_compiles(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The interaction passage's kernel answers that it is not cached in a fresh interpreter
    with an empty numba cache; the notice (which ``ttbi check`` gives as its interaction
    bar opens) is said on stderr exactly when the answer is no and not when told to be
    quiet, and ``ttbi run``'s bar gives it as its second stage starts."""
    from solver.interaction import _kernel
    from ttbi_excel.cli.check import interaction_notice
    from ttbi_excel.cli.excel import _Bar

    code = "from solver.interaction._kernel import compiled_code_cached as c; print(c())"
    assert _fresh_answer(code, tmp_path / "empty-cache") == "False"

    notice = "compiling the passage's loops"
    for cached in (True, None):  # cached, or numba's cache unreadable: nothing said
        monkeypatch.setattr(_kernel, "compiled_code_cached", lambda c=cached: c)
        interaction_notice(enabled=True)
        assert notice not in capsys.readouterr().err
    monkeypatch.setattr(_kernel, "compiled_code_cached", lambda: False)
    interaction_notice(enabled=False)
    assert notice not in capsys.readouterr().err
    interaction_notice(enabled=True)
    assert notice in capsys.readouterr().err
    bar = _Bar(enabled=True)
    bar(0, 10)
    bar(10, 10)
    assert notice not in capsys.readouterr().err  # the moving-force stage
    bar(0, 6)  # the interaction study starts
    bar.close()
    assert notice in capsys.readouterr().err
