"""Compile the solver's numba kernels into numba's cache before the test workers start.

With a cold cache (a fresh clone, or a kernel's source changed), every process that first
runs a kernel compiles it: both xdist workers at once, and the processes the tests start
(command-line runs, study workers) until one of them has written the cache. The session's
controller (tests/conftest.py) therefore runs this script first, one process per kernel
family side by side, so that the workers and their subprocesses load the compiled code. With
a warm cache each process only loads it (a few seconds, mostly imports).

Run: ``python tests/helpers/warm_kernels.py moving_force|interaction``
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

import numpy as np

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "slab_bridge_20m.toml"


def moving_force() -> None:
    """The README's check of the shipped example through ``ttbi check`` (its tables into a
    temporary folder): the sweep's kernel, the load tables and the step coefficients."""
    from ttbi_excel.cli.main import main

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


if __name__ == "__main__":
    {"moving_force": moving_force, "interaction": interaction}[sys.argv[1]]()
