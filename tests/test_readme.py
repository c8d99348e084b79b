"""The README's Python examples run as written (one namespace, in the order shown)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from solver.eurocode.checks import DECK_ACCELERATION
from solver.interaction.indices import CONTACT_LOSS, DELTA_Q_FILTERED

README = Path(__file__).resolve().parents[1] / "README.md"


def _python_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)


def test_readme_has_python_examples() -> None:
    """The README shows the Python API (the check and the design service)."""
    blocks = _python_blocks()
    assert len(blocks) >= 2
    assert any("run_eurocode_check" in b for b in blocks)
    assert any("run_design" in b for b in blocks)


@pytest.mark.slow(cost=15)
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_readme_python_examples_run(capsys: pytest.CaptureFixture[str]) -> None:
    """Every Python block runs; the check prints its table and the design its checks by key."""
    namespace: dict[str, object] = {}
    for block in _python_blocks():
        exec(compile(block, str(README), "exec"), namespace)  # the README's own code
    out = capsys.readouterr().out
    assert DECK_ACCELERATION.key in out
    design = namespace["design"]
    assert design.train in range(1, 11)  # type: ignore[attr-defined]
    keys = {c.key for c in design.checks}  # type: ignore[attr-defined]
    assert {DECK_ACCELERATION.key, DELTA_Q_FILTERED.key, CONTACT_LOSS.key} <= keys


def test_the_readme_commands_leave_the_repository_clean() -> None:
    """The README's commands write their results beside the example (``CASE_results/``,
    ``NAME_results.xlsx``): git ignores those, so a new user's run never shows up as a change
    of the repository, and no such output is committed (issue 12: a stale
    examples/two_span_viaduct_results/ was)."""
    import subprocess

    root = README.parent
    if not (root / ".git").exists():
        pytest.skip("not a git checkout")
    commands = re.findall(r"ttbi (?:check|modes) (examples/\S+\.toml)", README.read_text("utf-8"))
    assert commands
    outputs = [f"{Path(c).with_suffix('')}_results/summary.csv" for c in commands]
    outputs += ["examples/slab_bridge_20m_results.xlsx"]
    ignored = subprocess.run(
        ["git", "check-ignore", "--no-index", *outputs],
        cwd=root,
        capture_output=True,
        text=True,
    ).stdout.split()
    assert sorted(ignored) == sorted(outputs)
    tracked = subprocess.run(
        ["git", "ls-files", "examples"], cwd=root, capture_output=True, text=True, check=True
    ).stdout.split()
    assert tracked and not [t for t in tracked if "_results" in t]
