"""The compiled accumulation of the modal-load tables against the sparse train-load operator
(a second method in the project: the operator is built from the same axle positions and
Hermite shapes with scipy.sparse and applied by a sparse product)."""

from __future__ import annotations

import numpy as np
import pytest

from solver.model.bridge import Bridge, BridgeMesh, mesh_bridge
from solver.model.trains import Train, hslm_a
from solver.moving_force._train_load import (
    front_positions_count,
    loaded_extremes,
    loaded_fields,
    loaded_fields_by_step,
    loaded_fields_into,
    train_load_operator,
)


def _case(
    element_wise: bool, seed: int, n_fields: int
) -> tuple[Bridge, BridgeMesh, np.ndarray, Train]:
    """Three spans of unequal elements, random nodal (or, ``element_wise``, element) fields
    and a two-axle train shorter than an element."""
    bridge = Bridge.uniform([13.0, 21.5, 8.25], EI=2.0e10, mass=12000.0, damping=0.01)
    mesh = mesh_bridge(bridge)
    rng = np.random.default_rng(seed)
    n_rows = 4 * len(mesh.lengths) if element_wise else mesh.n_dof
    fields = rng.standard_normal((n_rows, n_fields))
    short = Train("short", np.array([0.0, 0.4]), np.array([1.0e5, 2.0e5]))
    return bridge, mesh, fields, short


@pytest.mark.parametrize("element_wise", [False, True])
@pytest.mark.parametrize("derivative", [0, 1])
def test_compiled_sums_equal_the_sparse_operator(derivative: int, element_wise: bool) -> None:
    """Three spans of unequal elements, a train longer than the bridge and one shorter than an
    element, steps that do and do not divide the spans: the same sums to round-off."""
    bridge, mesh, fields, short = _case(element_wise, seed=7, n_fields=9)
    for train in (hslm_a(3), short):
        for dx in (0.25, 0.0731):
            n = front_positions_count(train, bridge.length, dx)
            op = train_load_operator(mesh, train, dx, n, derivative, element_wise)
            ref = np.asarray((op @ fields).T)
            got = loaded_fields(mesh, train, dx, n, fields, derivative, element_wise)
            assert got.shape == ref.shape == (9, n)
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-13 * np.abs(ref).max())


_THREADS_SCRIPT = """
import numba, numpy as np
from solver.model.bridge import Bridge, mesh_bridge
from solver.model.trains import hslm_a
from solver.moving_force._train_load import front_positions_count, loaded_fields
bridge = Bridge.uniform([20.0, 20.0], EI=2.4e10, mass=15000.0, damping=0.01)
mesh = mesh_bridge(bridge)
fields = np.random.default_rng(3).standard_normal((mesh.n_dof, 7))
train = hslm_a(1)
n = front_positions_count(train, bridge.length, 0.05)
got = []
for k in (1, 2):
    numba.set_num_threads(k)
    got.append(loaded_fields(mesh, train, 0.05, n, fields))
print(n, bool(np.array_equal(got[0], got[1])))
"""


def test_compiled_sums_do_not_depend_on_the_threads() -> None:
    """The rows are shared out among the threads in blocks, each block summing the axles in
    their order: one and two threads give the same sums to the last bit (in a process of its
    own with two numba threads; the test processes may run with one)."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, NUMBA_NUM_THREADS="2")
    run = subprocess.run(
        [sys.executable, "-c", _THREADS_SCRIPT], env=env, capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr
    n, same = run.stdout.split()
    assert int(n) > 512  # more than one block of rows
    assert same == "True"


@pytest.mark.parametrize("element_wise", [False, True])
def test_extremes_are_those_of_the_table(element_wise: bool) -> None:
    """The largest and smallest sums of each field, reduced block by block where they are
    made, against the extremes of the whole table of :func:`loaded_fields` (a second path
    in the project): equal to the bit, with more than one block of rows and with fewer rows
    than one block."""
    bridge, mesh, fields, short = _case(element_wise, seed=11, n_fields=5)
    for train, dx in ((hslm_a(3), 0.05), (short, 0.9)):
        n = front_positions_count(train, bridge.length, dx)
        table = loaded_fields(mesh, train, dx, n, fields, element_wise=element_wise)
        top, bottom = loaded_extremes(mesh, train, dx, n, fields, element_wise=element_wise)
        assert np.array_equal(top, table.max(axis=1))
        assert np.array_equal(bottom, table.min(axis=1))
    assert front_positions_count(hslm_a(3), bridge.length, 0.05) > 512
    assert front_positions_count(short, bridge.length, 0.9) < 256


@pytest.mark.parametrize("element_wise", [False, True])
@pytest.mark.parametrize("derivative", [0, 1])
def test_tables_written_in_place_are_those_of_the_table(
    derivative: int, element_wise: bool
) -> None:
    """The sums written where the sweep reads them (the first fields a row per step, the
    others in one or two groups a row per field) against the whole step-major table of
    :func:`loaded_fields_by_step` (the same sums written whole): equal to the bit, with more
    than one block of rows, fewer rows than one block, and empty groups. (The sums themselves
    are checked against the sparse operator above.)"""
    bridge, mesh, fields, short = _case(element_wise, seed=13, n_fields=9)
    for train, dx in ((hslm_a(3), 0.05), (short, 0.9)):
        n = front_positions_count(train, bridge.length, dx)
        table = loaded_fields_by_step(
            mesh, train, dx, n, fields, derivative=derivative, element_wise=element_wise
        )
        for m, m1 in ((4, 6), (4, 4), (9, 9), (0, 3)):
            first = np.full((n, m), np.nan)
            groups = (np.full((m1 - m, n), np.nan), np.full((9 - m1, n), np.nan))
            loaded_fields_into(
                first, groups, mesh, train, dx, fields, element_wise, derivative=derivative
            )
            assert np.array_equal(first, table[:, :m])
            assert np.array_equal(groups[0], table[:, m:m1].T)
            assert np.array_equal(groups[1], table[:, m1:].T)
        with pytest.raises(ValueError, match="fields"):
            loaded_fields_into(np.empty((n, 4)), (np.empty((2, n)),), mesh, train, dx, fields)
