"""Faults for the study tests: a case that kills its worker process, the processes of a run.

The case function is imported by the worker processes, so it lives in a module on the
tests' path rather than in a test module.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from solver.studies.parametric import StudyCase, execute_case

CRASH_TRAIN = "HSLM-A10"
"""The train whose cases kill their worker."""
CRASH_CODE = 70
"""The exit code they kill it with."""


def crash_on_train(case: StudyCase) -> dict[str, object]:
    """:func:`execute_case`, except that a case of :data:`CRASH_TRAIN` ends its process at
    once, as a crash in compiled code or the out-of-memory killer would."""
    if case.param.get("train") == CRASH_TRAIN:
        os._exit(CRASH_CODE)
    return execute_case(case)


def _children_map() -> dict[int, list[int]]:
    """Parent pid → child pids of every process, from /proc (Linux)."""
    out: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        out.setdefault(ppid, []).append(int(entry.name))
    return out


def descendants(pid: int) -> list[int]:
    """Every process started by ``pid``, directly or not (psutil if installed, else /proc)."""
    try:
        import psutil
    except ImportError:
        if not sys.platform.startswith("linux"):
            raise
        children = _children_map()
        found: list[int] = []
        todo = list(children.get(pid, []))
        while todo:
            p = todo.pop()
            found.append(p)
            todo += children.get(p, [])
        return found
    try:
        return [c.pid for c in psutil.Process(pid).children(recursive=True)]
    except psutil.NoSuchProcess:
        return []


def running(pids: list[int]) -> list[int]:
    """Those of ``pids`` that still run (a zombie, dead but not yet reaped, does not)."""
    try:
        import psutil
    except ImportError:
        alive = []
        for p in pids:
            try:
                state = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0]
            except OSError:
                continue
            if state != "Z":
                alive.append(p)
        return alive
    alive = []
    for p in pids:
        try:
            if psutil.Process(p).status() != psutil.STATUS_ZOMBIE:
                alive.append(p)
        except psutil.NoSuchProcess:
            pass
    return alive
