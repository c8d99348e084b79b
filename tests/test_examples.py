"""The verification scripts in examples/ state a problem and its reference answer; their
errors are checked here."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def load(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_fryba_single_force() -> None:
    """examples/fryba_single_force.py: ttbi against Frýba's series (undamped, 4 speeds)."""
    errors = load("fryba_single_force").errors()
    # measured ≤ 2.1e-5: sampling of the series (20001 points) and the hold's entry error
    assert max(errors.values()) < 1e-4, errors
