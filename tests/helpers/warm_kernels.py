"""Compile the solver's numba kernels into numba's cache before the test workers start.

With a cold cache (a fresh clone, or a kernel's source changed), every process that first
runs a kernel compiles it: both xdist workers at once, and the processes the tests start
(command-line runs, study workers) until one of them has written the cache. The session's
controller (tests/conftest.py) therefore runs this script first, two processes side by side,
so that the workers and their subprocesses load the compiled code. With a warm cache each
process only loads it (a few seconds, mostly imports).

The moving-force kernels take longest (about 55 s with a cold cache, the interaction kernel
about 18 s), so the second process compiles a share of them first: the free vibration's
chunks (:func:`solver.moving_force._kernel._free_chunks`, about 14 s of its own), for the
signature :data:`FREE_CHUNKS` with which the passage calls it, then the interaction kernel.
The first process, which runs the README's check, waits for those chunks before it would
compile them itself (numba then loads them from its cache) and goes on with the rest.

Run: ``python tests/helpers/warm_kernels.py moving_force|interaction|chunks [MARKER]`` (with
a marker file's path, ``chunks`` creates it when the chunks are in the cache and then
compiles the interaction kernel; ``moving_force`` waits for it).
"""

from __future__ import annotations

import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
from numba import types

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "slab_bridge_20m.toml"

#: The longest the moving-force process waits for the chunks of the other [s].
WAIT = 180.0

_i, _b = types.int64, types.boolean
_f1, _f2, _i1 = types.float64[::1], types.float64[:, ::1], types.int64[::1]
#: The argument types with which ``_passage`` calls ``_free_chunks`` (checked by
#: tests/moving_force/test_kernel_cache.py against numba's cache index).
FREE_CHUNKS = (
    (_i, _i, _f1, _f1, _f1, _i)
    + (_f2,) * 7
    + (_i, _b, _f1, _f1, _f1, _f1, _f2, _f2)
    + (_f1, _i1) * 3
    + (_f1,) * 4
)


def chunks() -> None:
    """Compile the free vibration's chunks into numba's cache, for :data:`FREE_CHUNKS`."""
    from solver.moving_force import _kernel

    _kernel._free_chunks.compile(FREE_CHUNKS)


def _wait_for(marker: Path) -> None:
    """Make the chunks' first cache look-up in this process wait until ``marker`` exists
    (at most :data:`WAIT` seconds): numba looks in its cache before compiling a function a
    kernel calls. Reaches into numba's dispatcher (not a public interface): if that fails,
    nothing waits and this process compiles the chunks itself, as without the helper."""
    from solver.moving_force import _kernel

    try:
        cache: Any = _kernel._free_chunks._cache  # type: ignore[attr-defined]
        load = cache.load_overload
    except AttributeError:
        return

    def waiting(*args: Any, **kwargs: Any) -> Any:
        deadline = time.monotonic() + WAIT
        while not marker.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        return load(*args, **kwargs)

    cache.load_overload = waiting


def moving_force(marker: Path | None = None) -> None:
    """The README's check of the shipped example through ``ttbi check`` (its tables into a
    temporary folder): the sweep's kernel, the load tables and the step coefficients; with a
    ``marker``, the chunks loaded from the cache once the other process has compiled them."""
    from ttbi_excel.cli.main import main

    if marker is not None:
        _wait_for(marker)
    with tempfile.TemporaryDirectory() as tmp:
        main(["check", str(EXAMPLE), "-q", "-o", tmp])


def interaction() -> None:
    """One short passage of a 10-DOF car over a reduced 20 m bridge: the passage kernel and
    the structure operator's loops."""
    from solver.interaction import vehicle as V  # noqa: N812
    from solver.interaction.irregularity import Profile
    from solver.interaction.passage import InteractionSettings, reduce_structure, simulate
    from solver.interaction.track import SlabTrack, build_structure
    from solver.model.bridge import Bridge

    bridge = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    structure = build_structure(bridge, SlabTrack(), track_length=60.0)
    x = np.linspace(-1.0, 61.0, 1241)
    profile = Profile(x=x, r=1e-3 * np.sin(2 * math.pi * x / 6.1))
    reduced = reduce_structure(structure, 400.0)
    simulate(
        reduced,
        V.carriage_10dof(),
        70.0,
        profile,
        InteractionSettings(step_length=0.2),
        x_front0=0.0,
        x_front_end=30.0,
    )


def chunks_then_interaction(marker: Path | None = None) -> None:
    """:func:`chunks`, then ``marker`` created (also when they failed: the other process
    then compiles them itself), then :func:`interaction` in any case."""
    try:
        chunks()
    except Exception as exc:  # the kernel's own tests say what is wrong
        # on stderr, which a run by hand shows (the test session's controller does not)
        print(f"warm-up: the chunks did not compile: {exc!r}", file=sys.stderr)
    finally:
        if marker is not None:
            marker.touch()
    interaction()


if __name__ == "__main__":
    mark = Path(sys.argv[2]) if len(sys.argv) > 2 else None
    if sys.argv[1] == "moving_force":
        moving_force(mark)
    elif sys.argv[1] == "chunks":
        chunks_then_interaction(mark)
    elif sys.argv[1] == "interaction":
        interaction()
    else:
        sys.exit(f"unknown part {sys.argv[1]!r}: expected moving_force, chunks or interaction")
