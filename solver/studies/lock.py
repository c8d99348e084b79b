"""One writer at a time on a results table: a lock file beside it (``RESULTS.lock``).

:func:`solver.studies.parametric.run_study` holds the lock of its results table for the
whole run. A second run on the same table is refused with :class:`ResultsLockedError`, which
names the holder (host, process id, since when, its command), or waits for the first to end
and then runs only what is still missing.

The lock is the operating system's lock on the file (``flock`` on Linux and macOS, a locked
byte on Windows), so it ends with the process that holds it, however that process ends (a
crash, SIGKILL, a power cut); a lock file left behind by such a run names its holder and is
taken over with a note. The holder's description is text at the start of the file, read by
whoever finds the table locked; the locked byte on Windows lies far beyond it so that the
text stays readable. The lock holds across hosts where the file system passes locks on (local
disks, SMB shares, NFS with its lock service).
"""

from __future__ import annotations

import contextlib
import json
import os
import shlex
import socket
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path

__all__ = ["LOCK_SUFFIX", "LockHolder", "ResultsLock", "ResultsLockedError"]

LOCK_SUFFIX = ".lock"
"""The lock file is the results table's name with this suffix added."""

_WINDOWS_LOCK_OFFSET = 1 << 30
"""The byte locked on Windows: beyond any holder text, which other processes must read."""


@dataclass(frozen=True)
class LockHolder:
    """Who holds a results table.

    Attributes
    ----------
    host : str
    pid : int
    since : str
        When the lock was taken, ``"2026-05-04 09:12:03 UTC"``.
    command : str
        The holder's command line (shortened), or empty.
    """

    host: str
    pid: int
    since: str
    command: str = ""

    def describe(self) -> str:
        """``"process 4711 on host pc-12 since 2026-05-04 09:12:03 UTC (ttbi study …)"``."""
        cmd = f" ({self.command})" if self.command else ""
        return f"process {self.pid} on host {self.host} since {self.since}{cmd}"

    @classmethod
    def me(cls, command: str | None = None) -> LockHolder:
        """This process."""
        now = datetime.now(UTC).strftime("%Y-%m-%d %H:%M:%S UTC")
        cmd = _command() if command is None else command
        return cls(socket.gethostname(), os.getpid(), now, cmd)


def _command() -> str:
    """This process's command line, shortened: ``"ttbi study my_study.toml --workers 2"``."""
    if not sys.argv or not sys.argv[0]:
        return ""
    text = shlex.join([Path(sys.argv[0]).name, *sys.argv[1:]])
    return text if len(text) <= 200 else text[:197] + "..."


class ResultsLockedError(RuntimeError):
    """Another run holds the results table.

    Attributes
    ----------
    results : Path
    holder : LockHolder or None
        None when the holder has not written its description (yet).
    """

    def __init__(self, results: Path, holder: LockHolder | None) -> None:
        self.results = results
        self.holder = holder
        who = holder.describe() if holder is not None else "a process that has not said which"
        super().__init__(f"{results}: the results table is in use by another run: {who}")


def _read_holder(text: str) -> LockHolder | None:
    try:
        data = json.loads(text)
        return LockHolder(
            str(data["host"]), int(data["pid"]), str(data["since"]), str(data.get("command", ""))
        )
    except (ValueError, KeyError, TypeError):
        return None


if sys.platform == "win32":  # pragma: no cover - Windows
    import msvcrt

    def _try_lock(fd: int) -> bool:
        os.lseek(fd, _WINDOWS_LOCK_OFFSET, os.SEEK_SET)
        try:
            msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            return False
        return True

    def _unlock(fd: int) -> None:
        os.lseek(fd, _WINDOWS_LOCK_OFFSET, os.SEEK_SET)
        msvcrt.locking(fd, msvcrt.LK_UNLCK, 1)

else:
    import fcntl

    def _try_lock(fd: int) -> bool:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return False
        return True

    def _unlock(fd: int) -> None:
        fcntl.flock(fd, fcntl.LOCK_UN)


class ResultsLock:
    """The lock of one results table (see the module docstring).

    Parameters
    ----------
    results : str or Path
        The results table; the lock file is ``results`` + :data:`LOCK_SUFFIX`.
    command : str, optional
        The holder's command line shown to a second run (default: this process's).

    Attributes
    ----------
    notes : list of str
        What happened on the way to the lock (a lock file left by an ended run taken over).
    """

    def __init__(self, results: str | os.PathLike[str], command: str | None = None) -> None:
        self.results = Path(results)
        # beside the file itself, whichever way (a link, another relative path) it is named
        real = self.results.resolve()
        self.path = real.with_name(real.name + LOCK_SUFFIX)
        self._command = command
        self._fd: int | None = None
        self.notes: list[str] = []

    @property
    def held(self) -> bool:
        """Whether this object holds the lock."""
        return self._fd is not None

    def holder(self) -> LockHolder | None:
        """The holder described in the lock file (None if there is none or it is unreadable)."""
        try:
            return _read_holder(self.path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError):
            return None

    def acquire(
        self,
        wait: bool = False,
        notify: Callable[[str], None] | None = None,
        poll: float = 1.0,
    ) -> None:
        """Take the lock, or raise :class:`ResultsLockedError` (``wait``: wait for it).

        Parameters
        ----------
        wait : bool
            Wait while another run holds it (checking every ``poll`` seconds) instead of
            raising.
        notify : callable, optional
            Called once with a sentence when this run starts waiting.
        poll : float
            Seconds between two attempts while waiting [s].

        Raises
        ------
        ResultsLockedError
            Another run holds the table and ``wait`` is false.
        OSError
            The lock file cannot be created (a read-only folder).
        """
        if self._fd is not None:
            return
        told = False
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | getattr(os, "O_BINARY", 0), 0o666)
            if _try_lock(fd) and self._still_there(fd):
                break
            os.close(fd)
            holder = self.holder()
            if not wait:
                raise ResultsLockedError(self.results, holder)
            if notify is not None and not told:
                who = holder.describe() if holder is not None else "another run"
                notify(f"{self.results} is in use by {who}; waiting for it to end")
                told = True
            time.sleep(poll)
        self._fd = fd
        os.lseek(fd, 0, os.SEEK_SET)
        left = _read_holder(os.read(fd, 4096).decode("utf-8", "replace"))
        if left is not None:
            self.notes.append(
                f"the lock of {self.results} was left by a run that ended without releasing "
                f"it ({left.describe()}); taken over"
            )
        me = LockHolder.me(self._command)
        os.ftruncate(fd, 0)
        os.lseek(fd, 0, os.SEEK_SET)
        os.write(fd, json.dumps(asdict(me)).encode("utf-8"))
        os.fsync(fd)

    def _still_there(self, fd: int) -> bool:
        """Whether the locked file is still the lock file (not removed by its last holder)."""
        if sys.platform == "win32":  # pragma: no cover - an open file cannot be removed there
            return True
        try:
            return os.path.samestat(os.fstat(fd), os.stat(self.path))
        except OSError:
            return False

    def release(self) -> None:
        """Release the lock and remove the lock file."""
        fd, self._fd = self._fd, None
        if fd is None:
            return
        try:
            os.ftruncate(fd, 0)
            if sys.platform != "win32":
                # removed while still locked: a waiting run that opened it sees it is gone
                self.path.unlink(missing_ok=True)
            _unlock(fd)
        finally:
            os.close(fd)
        if sys.platform == "win32":  # pragma: no cover - Windows
            # fails while another run has it open: it stays, empty
            with contextlib.suppress(OSError):
                self.path.unlink(missing_ok=True)

    def __enter__(self) -> ResultsLock:
        self.acquire()
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()
