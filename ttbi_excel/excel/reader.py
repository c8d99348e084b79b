"""Read the input sheets of a workbook through a port: cells → plain values with addresses.

The reader knows the workbook *structure* (sheets and defined names of
:mod:`ttbi_excel.excel.schema`) and nothing about what the values mean: it finds every input cell
and table through its defined name, reads it, and reports structural problems — a missing
sheet, a deleted or broken defined name, a table whose width changed, a template of another
major version. What the values mean, and whether they are valid, is
:mod:`ttbi_excel.excel.convert`'s business (which hands them to the case-file parser).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, parse_ref
from ttbi_excel.excel.ports import WorkbookPort
from ttbi_excel.io.errors import InputProblem

CellValue = sc.CellValue


@dataclass(frozen=True)
class FieldValue:
    """The value of one input cell and where it was found."""

    spec: sc.InputField
    value: CellValue
    ref: Ref

    @property
    def where(self) -> str:
        """``Sheet!C5``."""
        return f"{self.ref.sheet}!{self.ref.local}"


@dataclass(frozen=True)
class TableValue:
    """The body of one input table as rows, with its range in the workbook."""

    spec: sc.InputTable
    rows: list[list[CellValue]]
    ref: Ref

    def cell(self, i: int, key: str) -> str:
        """``Sheet!A1`` of row i (0-based) in column ``key``."""
        return self.ref.cell(i, self.spec.index(key))

    def value(self, i: int, key: str) -> CellValue:
        """Value in row i (0-based), column ``key``."""
        return self.rows[i][self.spec.index(key)]


@dataclass
class WorkbookInput:
    """Everything read from the input sheets.

    Attributes
    ----------
    label : str
        Workbook name for messages.
    fields : dict
        Defined name → :class:`FieldValue`, for the fields that could be read.
    tables : dict
        Defined name → :class:`TableValue`.
    problems : list of InputProblem
        Structural problems (missing sheet or name, wrong shape, version).
    unreadable : set of str
        ``Sheet!Cell`` addresses (template positions) of inputs that could not be read;
        problems the converter finds there are consequences and are dropped.
    template_version : str or None
    """

    label: str
    fields: dict[str, FieldValue] = field(default_factory=dict)
    tables: dict[str, TableValue] = field(default_factory=dict)
    problems: list[InputProblem] = field(default_factory=list)
    unreadable: set[str] = field(default_factory=set)
    template_version: str | None = None


def _major(version: str) -> str:
    return version.split(".")[0]


def resolve_names(
    port: WorkbookPort, wanted: dict[str, Ref], what: dict[str, str]
) -> tuple[dict[str, Ref], list[InputProblem], set[str]]:
    """Find defined names in the workbook and check them against the template.

    Parameters
    ----------
    port : WorkbookPort
    wanted : dict
        Name → its range in the template (gives the expected shape and the address shown
        when the name is missing).
    what : dict
        Name → a short description for messages.

    Returns
    -------
    found : dict
        Name → its range in the workbook, for names that resolve with the template's shape
        (tables may have more rows).
    problems : list of InputProblem
        One per missing sheet, and one per missing or broken name on an existing sheet.
    missing : set of str
        Template addresses of the names not found.
    """
    sheets = set(port.sheet_names())
    names = port.defined_names()
    found: dict[str, Ref] = {}
    problems: list[InputProblem] = []
    missing: set[str] = set()
    reported_sheets: set[str] = set()
    for name, tref in wanted.items():
        desc = what.get(name, name)
        if tref.sheet not in sheets:
            missing.add(str(tref))
            if tref.sheet not in reported_sheets:
                reported_sheets.add(tref.sheet)
                problems.append(
                    InputProblem(
                        f"{tref.sheet} (sheet)",
                        "(sheet missing)",
                        f"the sheet {tref.sheet!r} of the ttbi template; copy it from a fresh "
                        "template (ttbi template NEW.xlsx) without renaming it",
                    )
                )
            continue
        text = names.get(name)
        ref = None if text is None else parse_ref(text)
        if ref is None or ref.sheet not in sheets:
            missing.add(str(tref))
            found_txt = (
                "(defined name missing)" if text is None else f"(defined name {name} = {text})"
            )
            problems.append(
                InputProblem(
                    str(tref),
                    found_txt,
                    f"the defined name {name} referring to {desc} ({tref.absolute} in the "
                    "template); restore it with Formulas ▸ Name Manager or copy the sheet from "
                    "a fresh template",
                )
            )
            continue
        shape_ok = ref.n_cols == tref.n_cols and (
            ref.n_rows == tref.n_rows if tref.n_rows == 1 else ref.n_rows >= 1
        )
        if not shape_ok:
            missing.add(str(tref))
            problems.append(
                InputProblem(
                    str(ref),
                    f"(defined name {name} covers {ref.n_rows} × {ref.n_cols} cells)",
                    f"{desc}: {tref.n_rows} × {tref.n_cols} cells as in the template "
                    f"({tref.absolute})",
                )
            )
            continue
        found[name] = ref
    return found, problems, missing


def read_inputs(port: WorkbookPort) -> WorkbookInput:
    """Read every input field and table of the workbook behind ``port``.

    Parameters
    ----------
    port : WorkbookPort

    Returns
    -------
    WorkbookInput
        Values with their addresses, and the structural problems found.
    """
    out = WorkbookInput(label=port.label)
    wanted: dict[str, Ref] = {sc.VERSION_NAME: sc.VERSION_CELL}
    what: dict[str, str] = {sc.VERSION_NAME: "the template version cell"}
    for f in sc.INPUT_FIELDS:
        wanted[f.name] = f.ref
        what[f.name] = f"the input {f.label!r}"
    for t in sc.INPUT_TABLES:
        wanted[t.name] = t.ref
        what[t.name] = f"the table {t.title!r}"
    found, problems, missing = resolve_names(port, wanted, what)
    out.problems.extend(problems)
    out.unreadable |= missing
    # a missing table makes every cell of it unreadable
    for t in sc.INPUT_TABLES:
        if t.name not in found:
            out.unreadable.add(str(t.ref))
    vref = found.get(sc.VERSION_NAME)
    if vref is not None:
        v = port.read(vref.sheet, vref.local)[0][0]
        out.template_version = None if v is None else str(v).strip()
        if out.template_version is None or _major(out.template_version) != _major(
            sc.TEMPLATE_VERSION
        ):
            out.problems.append(
                InputProblem(
                    f"{vref.sheet}!{vref.local}",
                    repr(v),
                    f"a ttbi template of version {_major(sc.TEMPLATE_VERSION)}.x (this ttbi "
                    f"writes {sc.TEMPLATE_VERSION}); copy the inputs into a fresh template",
                )
            )
    for f in sc.INPUT_FIELDS:
        ref = found.get(f.name)
        if ref is not None:
            out.fields[f.name] = FieldValue(f, port.read(ref.sheet, ref.local)[0][0], ref)
    for t in sc.INPUT_TABLES:
        ref = found.get(t.name)
        if ref is not None:
            out.tables[t.name] = TableValue(t, port.read(ref.sheet, ref.local), ref)
    return out
