"""Output files and folders of the commands: checked before a run, write errors as input problems.

An output path can be wrong in ways that have nothing to do with the bridge: a folder that
is read-only, a name that is an existing folder, a file someone made read-only, a format the
command does not write, a full disk. :func:`check_output_file` and :func:`check_output_dir`
look before the run starts (a run can take minutes); :func:`write_error` turns an error
while writing into the same kind of problem. Each is an :class:`InputError` of one problem
whose location is the option and the path (``-o out.csv``), so the command prints one line,
``-o out.csv: '.csv' — expected …``, and exits with code 2 (docs/cli.md).

An existing file is replaced (a run again after changing inputs replaces its results),
unless it is read-only or it is the input.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from collections.abc import Sequence
from pathlib import Path

from ttbi_excel.io.errors import InputError, InputProblem


def _problem(option: str, path: Path, value: str, expected: str) -> InputError:
    where = f"{option} {path}" if option else str(path)
    return InputError(where, [InputProblem(where, value, expected)])


def _same(a: Path, b: Path) -> bool:
    """``a`` and ``b`` are the same file (a link, another spelling of the path)."""
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return a.resolve() == b.resolve()


def read_only(path: Path) -> bool:
    """An existing file that may not be written: no write permission for this user, or its
    read-only flag (no write bit, which also holds for the administrator)."""
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return not os.access(path, os.W_OK) or not mode & stat.S_IWUSR


def _existing_folder(path: Path) -> Path:
    """The nearest existing ancestor of ``path`` (the folder a write would create into)."""
    p = path.absolute()
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _folder_problem(folder: Path, option: str, path: Path) -> InputError | None:
    """A problem when nothing can be created in ``folder`` (probed with a temporary file:
    permissions, access lists, read-only drives)."""
    base = _existing_folder(folder)
    if not base.is_dir():
        return _problem(
            option, path, f"({base} is a file, not a folder)", "a path in a folder you can write to"
        )
    try:
        fd, probe = tempfile.mkstemp(prefix=".ttbi-probe-", dir=base)
    except OSError as exc:
        return _problem(
            option,
            path,
            f"(cannot write in the folder {base}: {exc.strerror or exc})",
            "a folder you can write to: choose another path",
        )
    os.close(fd)
    with contextlib.suppress(OSError):
        os.unlink(probe)
    return None


def check_output_file(
    path: str | Path,
    option: str,
    suffixes: Sequence[str],
    inputs: Sequence[Path] = (),
    input_hint: str = "",
    suffix_hint: str = "",
) -> Path:
    """Check an output file before anything runs.

    Parameters
    ----------
    path : path
        The file to write.
    option : str
        The option that named it, for the message (``"-o"``, ``"--pdf"``; ``""`` for a
        positional argument).
    suffixes : sequence of str
        The extensions accepted (``(".xlsx",)``), lower case.
    inputs : sequence of Path
        Files the command reads: never written.
    input_hint : str
        What to do instead of writing into an input (e.g. ``"use --in-place"``).
    suffix_hint : str
        Appended to the message on another extension (e.g. where CSV tables come from).

    Returns
    -------
    Path

    Raises
    ------
    InputError
        One problem naming the option and the path: the extension, an existing folder, an
        input file, a read-only file, a folder that cannot be written.
    """
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        shown = repr(p.suffix) if p.suffix else "(no extension)"
        kinds = suffixes[0] if len(suffixes) == 1 else ", ".join(suffixes[:-1])
        kinds += f" or {suffixes[-1]}" if len(suffixes) > 1 else ""
        raise _problem(option, p, shown, f"a file name ending in {kinds}{suffix_hint}")
    if p.is_dir():
        example = p / f"name{suffixes[0]}"
        raise _problem(option, p, "(an existing folder)", f"a file name, e.g. {example}")
    for src in inputs:
        if _same(p, Path(src)):
            hint = f": {input_hint}" if input_hint else ""
            raise _problem(option, p, "(the input file)", f"another file than the input{hint}")
    if p.exists() and read_only(p):
        raise _problem(
            option,
            p,
            "(a read-only file)",
            "a file ttbi may replace: clear its read-only flag, or choose another name",
        )
    err = _folder_problem(p.parent, option, p)
    if err is not None:
        raise err
    return p


def check_output_dir(path: str | Path, option: str) -> Path:
    """Check an output folder (created when missing) before anything runs.

    Raises
    ------
    InputError
        An existing file of that name, or a folder that cannot be written.
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise _problem(option, p, "(an existing file)", "a folder (it is created when missing)")
    err = _folder_problem(p, option, p)
    if err is not None:
        raise err
    return p


_WRITE_HINTS = {
    errno.ENOSPC: "free space on the drive (it is full); nothing was written",
    errno.EDQUOT: "free space within your disk quota; nothing was written",
    errno.EROFS: "a path on a drive that is not read-only",
    errno.EACCES: "a file and folder you may write (close the file if another program has it open)",
    errno.EPERM: "a file and folder you may write (close the file if another program has it open)",
    errno.EISDIR: "a file name, not a folder",
    errno.ENOTDIR: "a path whose folders are folders, not files",
    errno.ENAMETOOLONG: "a shorter path",
}


def write_error(path: str | Path, option: str, exc: OSError) -> InputError:
    """An error while writing an output, as the problem the command reports.

    Parameters
    ----------
    path : path
        The output being written.
    option : str
        The option that named it (``""`` for a positional argument).
    exc : OSError
        What the operating system said.

    Returns
    -------
    InputError
        One problem naming the option, the path and the reason (exit code 2).
    """
    reason = exc.strerror or str(exc) or type(exc).__name__
    hint = _WRITE_HINTS.get(exc.errno or 0, "a path that can be written")
    return _problem(option, Path(path), f"(could not write: {reason})", hint)
