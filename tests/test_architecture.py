"""Architecture rules of docs/architecture.md that a test can enforce.

The solver is a house of wings stacked in one order (:data:`WINGS`, lowest first) over shared
leaves (:data:`LEAVES`); a wing imports leaves and the wings below it, never one above it, and
never the front ends. In ``ttbi_excel``, ``io`` (case files, study files, errors, tables)
imports no Excel library, so the CLI runs without one.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FORBIDDEN = ("ttbi_excel", "openpyxl", "xlwings")

#: The solver's wings, lowest first: each may import only the wings before it.
WINGS = ("model", "eurocode", "moving_force", "interaction", "design", "studies")
#: Shared leaves of the solver: modules every wing may import; they import no wing.
LEAVES = (
    "units",
    "provenance",
    "_validate",
    "_threads",
    "_numba_cache",
    "newmark",
    "executors",
    "limits",
)


def _imports(path: Path) -> Iterator[str]:
    """Absolute module names imported by one file (relative imports resolved)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = ".".join(path.relative_to(ROOT).with_suffix("").parts[:-1])
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                yield ".".join([*base, node.module] if node.module else base)
            elif node.module:
                yield node.module


def _part(path: Path, root: str) -> str:
    """The wing (or leaf) of ``root`` that a file belongs to."""
    rel = path.relative_to(ROOT / root)
    return rel.parts[0].removesuffix(".py")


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


def test_every_solver_module_belongs_to_a_wing_or_a_leaf() -> None:
    """A new module goes into a wing (docs/architecture.md says which); nothing floats free."""
    stray = {
        _part(p, "solver")
        for p in (ROOT / "solver").rglob("*.py")
        if _part(p, "solver") not in (*WINGS, *LEAVES, "__init__")
    }
    assert not stray, f"modules outside the wings and leaves: {sorted(stray)}"


def test_a_wing_imports_only_leaves_and_the_wings_below_it() -> None:
    """model < eurocode < moving_force < interaction < design < studies; leaves import no wing."""
    offenders = []
    for path in (ROOT / "solver").rglob("*.py"):
        own = _part(path, "solver")
        if own == "__init__":
            continue
        allowed = set(LEAVES)
        if own in WINGS:
            allowed |= set(WINGS[: WINGS.index(own) + 1])
        for name in _imports(path):
            parts = name.split(".")
            if parts[0] != "solver":
                continue
            if len(parts) == 1:
                offenders.append(f"{path.relative_to(ROOT)}: imports the lazy top-level solver")
            elif parts[1] not in allowed and parts[1] != own:
                offenders.append(f"{path.relative_to(ROOT)} ({own}) imports {name}")
    assert not offenders, offenders


def test_io_imports_no_excel_library() -> None:
    """ttbi_excel.io (case and study files, errors, tables) never imports an Excel library."""
    offenders = []
    for path in (ROOT / "ttbi_excel" / "io").rglob("*.py"):
        for name in _imports(path):
            if name.split(".")[0] in ("openpyxl", "xlwings") or name.startswith("ttbi_excel.excel"):
                offenders.append(f"{path.relative_to(ROOT)}: {name}")
    assert not offenders, offenders


def test_no_package_name_shadows_one_of_its_modules() -> None:
    """A name re-exported by a package is never also the name of one of its modules.

    Otherwise ``import solver.x.y as m`` binds the re-exported object instead of module ``y``
    (``IMPORT_FROM`` reads the package attribute first) and ``monkeypatch.setattr("solver.x.y.z",
    ...)`` patches the wrong object.
    """
    import importlib
    import pkgutil
    import types

    clashes = []
    for root in ("solver", "ttbi_excel"):
        for init in (ROOT / root).rglob("__init__.py"):
            name = ".".join(init.parent.relative_to(ROOT).parts)
            pkg = importlib.import_module(name)
            for mod in pkgutil.iter_modules(pkg.__path__):
                value = getattr(pkg, mod.name, None)
                if value is not None and not isinstance(value, types.ModuleType):
                    clashes.append(f"{name}.{mod.name}")
    assert not clashes, clashes
