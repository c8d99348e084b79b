"""Side-by-side runs of one benchmark worker with two versions of ``solver``.

One worker process per source tree (``PYTHONPATH`` set to it) builds its case and prints
``ready``; then the two workers take turns, one line of input each (an output file for the
first repetition, empty after), so that the load of a shared machine falls on both alike. The
workers answer each line with one line of text (their timings), which is returned as given.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any


def run_side_by_side(
    script: str, dirs: list[str], reps: int, worker_args: tuple[str, ...] = ()
) -> tuple[list[list[str]], list[Path], tempfile.TemporaryDirectory[str]]:
    """Run ``script --worker [worker_args]`` once per tree, ``reps`` turns each.

    Returns the answer lines per tree and repetition, the output files of the first
    repetition (one per tree), and the temporary directory holding them (clean it up when
    done reading).
    """
    procs = []
    for d in dirs:
        env = dict(os.environ, PYTHONPATH=str(Path(d).resolve()))
        procs.append(
            subprocess.Popen(
                [sys.executable, str(Path(script).resolve()), "--worker", *worker_args],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
                env=env,
            )
        )
    for p in procs:
        assert p.stdin is not None and p.stdout is not None
        p.stdout.readline()
    tmp = tempfile.TemporaryDirectory()
    files = [Path(tmp.name) / f"out{k}.npz" for k in range(len(dirs))]
    answers: list[list[str]] = [[] for _ in dirs]
    for r in range(reps):
        for k, p in enumerate(procs):
            assert p.stdin is not None and p.stdout is not None
            p.stdin.write((str(files[k]) if r == 0 else "") + "\n")
            p.stdin.flush()
            answers[k].append(p.stdout.readline().strip())
    for p in procs:
        assert p.stdin is not None
        p.stdin.write("quit\n")
        p.stdin.flush()
        p.wait()
    return answers, files, tmp


def print_comparison(per: list[list[float]], old: Any, new: Any, digits: int = 2) -> None:
    """The best and median ratios of the times per passage ``per`` (old, new) and the largest
    relative difference of the envelopes ``u`` and ``a`` of the two output files."""
    import numpy as np

    print(
        f"ratio new/old: best {min(per[1]) / min(per[0]):.{digits}f}, "
        f"median {np.median(per[1]) / np.median(per[0]):.{digits}f}"
    )
    for key in ("u", "a"):
        dev = np.nanmax(np.abs(old[key] - new[key])) / np.nanmax(np.abs(old[key]))
        print(f"  {key}: max |new - old| / max |old| = {dev:.1e}")
