"""Input problems reported to the engineer: where, what was found, what was expected.

Readers of case files and workbooks collect every problem they find and raise one
:class:`InputError` holding them all, so an engineer sees the whole list at once.
"""

from __future__ import annotations

from dataclasses import dataclass

EXIT_OK = 0
"""Every check passed (or ``--strict`` not asked)."""
EXIT_FAIL = 1
"""A check failed and ``--strict`` was asked."""
EXIT_INPUT = 2
"""An input problem: the message names the file and the key or cell."""
EXIT_INTERNAL = 3
"""An internal error (a bug): please report it."""
EXIT_INTERRUPTED = 130
"""Interrupted (Ctrl+C, SIGTERM); a study resumes where it stopped."""


@dataclass(frozen=True)
class InputProblem:
    """One problem with the input.

    Attributes
    ----------
    where : str
        Location: ``"Bridge!B5"`` in a workbook, ``"[bridge] spans[2]"`` in a case file.
    value : str
        What was found there, as text.
    expected : str
        What is expected, with unit and range.
    """

    where: str
    value: str
    expected: str

    def __str__(self) -> str:
        return f"{self.where}: {self.value} — expected {self.expected}"


class InputError(Exception):
    """One or more problems with the input; ``problems`` lists them all."""

    def __init__(self, source: str, problems: list[InputProblem]) -> None:
        self.source = source
        self.problems = list(problems)
        super().__init__(self.message())

    def message(self) -> str:
        """All problems, one per line, headed by the input's name.

        A single problem with the input as a whole (its ``where`` is the input's name: an
        unreadable file, an output path) is one line: ``name: value — expected …``.
        """
        n = len(self.problems)
        if n == 1 and self.problems[0].where == self.source:
            return str(self.problems[0])
        head = f"{self.source}: {n} input problem{'s' if n != 1 else ''}"
        return "\n".join([head, *(f"  - {p}" for p in self.problems)])


class Problems:
    """Collector of :class:`InputProblem` while reading one input."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.items: list[InputProblem] = []

    def add(self, where: str, value: object, expected: str) -> None:
        """Record a problem; ``value`` is shown with ``repr`` unless it is already text."""
        shown = value if isinstance(value, str) and value.startswith("(") else repr(value)
        self.items.append(InputProblem(where, shown, expected))

    def raise_if_any(self) -> None:
        """Raise :class:`InputError` if anything was recorded."""
        if self.items:
            raise InputError(self.source, self.items)
