"""The look of the template: fonts, fills, borders, and the small helpers every sheet uses
(titles, result blocks with their headers and formats, PASS/FAIL conditional formats, the
print setup)."""

from __future__ import annotations

from typing import Any

from openpyxl.comments import Comment
from openpyxl.formatting.rule import CellIsRule, FormulaRule
from openpyxl.styles import Alignment, Border, Font, PatternFill, Protection, Side
from openpyxl.worksheet.header_footer import HeaderFooterItem
from openpyxl.worksheet.properties import PageSetupProperties
from openpyxl.worksheet.worksheet import Worksheet

from ttbi_excel.excel import schema as sc
from ttbi_excel.excel._refs import Ref, cell

FONT = "Calibri"
"""Document timestamps of the template (fixed, so that builds are reproducible)."""

F_TITLE = Font(name=FONT, size=16, bold=True, color="1F3864")
F_SUB = Font(name=FONT, size=10, italic=True, color="595959")
F_HEAD = Font(name=FONT, size=11, bold=True, color="1F3864")
F_BOLD = Font(name=FONT, size=10, bold=True)
F_BODY = Font(name=FONT, size=10)
F_NOTE = Font(name=FONT, size=9, italic=True, color="595959")
FILL_INPUT = PatternFill("solid", fgColor="FFF2CC")
FILL_HEAD = PatternFill("solid", fgColor="D9E1F2")
FILL_PREVIEW = PatternFill("solid", fgColor="EDEDED")
FILL_PASS = PatternFill("solid", fgColor="C6EFCE")
FILL_FAIL = PatternFill("solid", fgColor="FFC7CE")
FILL_GREY = PatternFill("solid", fgColor="E7E6E6")
FILL_WARN = PatternFill("solid", fgColor="FFEB9C")
THIN = Side(style="thin", color="BFBFBF")
BOX = Border(left=THIN, right=THIN, top=THIN, bottom=THIN)
UNLOCKED = Protection(locked=False)


def _font_all(ws: Worksheet, row: int, col: int, value: Any, font: Font = F_BODY) -> None:
    c = ws.cell(row, col, value)
    c.font = font


def _cell(ws: Worksheet, row: int, col: int) -> Any:
    return ws.cell(row, col)


def _fit_page(ws: Worksheet) -> None:
    if ws.sheet_properties.pageSetUpPr is None:
        ws.sheet_properties.pageSetUpPr = PageSetupProperties()
    ws.sheet_properties.pageSetUpPr.fitToPage = True


def _header(ws: Worksheet, footer: bool = False) -> HeaderFooterItem:
    item = ws.oddFooter if footer else ws.oddHeader
    assert item is not None
    return item


def _title(ws: Worksheet, title: str, subtitle: str) -> None:
    _font_all(ws, 1, 2, title, F_TITLE)
    _font_all(ws, 2, 2, subtitle, F_SUB)


def _abs(ref: Ref) -> str:
    return ref.absolute


def _comment(text: str) -> Comment:
    c = Comment(text, "ttbi")
    c.width = 260
    c.height = 90
    return c


def _block(ws: Worksheet, b: sc.ResultBlock, names: dict[str, str]) -> None:
    ref = b.ref
    if b.header:
        for j, h in enumerate(b.headers):
            c = ws.cell(ref.row - 1, ref.col + j, h)
            c.font = F_BOLD
            c.fill = FILL_HEAD
            c.alignment = Alignment(wrap_text=True, vertical="top")
    # the body stays unformatted: the writer sets each column's number format with the
    # values (schema.block_formats), so the unused rows do not exist as cells
    for j in range(b.n_cols):
        if j < len(b.widths) and b.widths[j]:
            ws.column_dimensions[cell(1, ref.col + j)[:-1]].width = b.widths[j]
    names[b.name] = _abs(ref)


def _pass_fail(ws: Worksheet, rng: str) -> None:
    ws.conditional_formatting.add(
        rng,
        CellIsRule(
            operator="equal",
            formula=['"PASS"'],
            fill=FILL_PASS,
            font=Font(name=FONT, color="006100", bold=True),
        ),
    )
    ws.conditional_formatting.add(
        rng,
        CellIsRule(
            operator="equal",
            formula=['"FAIL"'],
            fill=FILL_FAIL,
            font=Font(name=FONT, color="9C0006", bold=True),
        ),
    )
    ws.conditional_formatting.add(
        rng, CellIsRule(operator="equal", formula=['"NOT RUN"'], fill=FILL_GREY)
    )


def _pass_fail_prefix(ws: Worksheet, rng: str) -> None:
    """PASS green, FAIL red, NOT RUN grey for cells that begin with the word: exact
    verdicts, provisional ones (``PASS *``) and verdict lines (``PASS — all 10 …``)."""
    top = rng.split(":")[0].replace("$", "")
    for word, fill, colour in (
        ("PASS", FILL_PASS, "006100"),
        ("FAIL", FILL_FAIL, "9C0006"),
        ("NOT RUN", FILL_GREY, "3A3838"),
    ):
        ws.conditional_formatting.add(
            rng,
            FormulaRule(
                formula=[f'LEFT({top},{len(word)})="{word}"'],
                fill=fill,
                font=Font(name=FONT, color=colour, bold=True),
            ),
        )


def _wrap(
    ws: Worksheet, b: sc.ResultBlock, cols: tuple[int, ...], indent: tuple[int, ...] = ()
) -> None:
    """Wrap the text of columns ``cols`` (0-based) of a block's body, so that a long note
    prints whole on its row, and align every cell of the body to the top; ``indent``
    columns start one character in (a clause next to a right-aligned number)."""
    top = Alignment(vertical="top")
    for j in range(b.n_cols):
        al = (
            Alignment(wrap_text=True, vertical="top", indent=1 if j in indent else 0)
            if j in cols
            else top
        )
        for i in range(b.n_rows):
            ws.cell(b.row + i, b.col + j).alignment = al


def _print_setup(ws: Worksheet, area: str, landscape: bool = True) -> None:
    ws.page_setup.orientation = "landscape" if landscape else "portrait"
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = 0
    _fit_page(ws)
    ws.print_area = area
    _header(ws, footer=True).left.text = "&F ▸ &A"
    _header(ws, footer=True).right.text = "Page &P of &N"
