"""Architecture rules of docs/architecture.md that a test can enforce."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FORBIDDEN = ("ttbi_excel", "openpyxl", "xlwings")


def test_solver_never_imports_the_excel_layer() -> None:
    """solver/ must not import ttbi_excel, openpyxl or xlwings (in any form)."""
    offenders = []
    for path in (ROOT / "solver").rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            names: list[str] = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for n in names:
                if n.split(".")[0] in FORBIDDEN:
                    offenders.append(f"{path.relative_to(ROOT)}: {n}")
    assert not offenders, offenders


def test_no_absolute_machine_paths_in_sources() -> None:
    """Committed text speaks of the project alone: no absolute paths of a work machine."""
    bad = []
    for path in ROOT.rglob("*"):
        if path.suffix not in {".py", ".md", ".toml"} or ".venv" in path.parts:
            continue
        text = path.read_text(encoding="utf-8", errors="ignore")
        for marker in ("/work/", "/root/", "/home/"):
            if marker in text and path.name != "test_architecture.py":
                bad.append(f"{path.relative_to(ROOT)} contains {marker}")
    assert not bad, bad
