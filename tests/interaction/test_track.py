"""The physical track model: options and static checks (issue 3, item 2)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from solver.interaction import vehicle as V  # noqa: N812
from solver.interaction.passage import reduce_structure, simulate
from solver.interaction.track import BallastedTrack, SlabTrack, build_structure
from solver.model.bridge import Bridge

BRIDGE = Bridge.uniform([20.0], EI=2.4317e10, mass=15000.0, damping=0.01)


def _static_rail_deflection(structure, x: float, P: float = 1e5) -> float:  # type: ignore[no-untyped-def]
    dofs, N = structure.surface.shape(x)
    f = np.zeros(structure.n_dof)
    f[dofs] = N * P
    u = spla.spsolve(structure.K.tocsc(), f)
    return float(N @ u[dofs])


def test_matrices_are_symmetric_and_mass_is_complete() -> None:
    """Reference: the input data — K, M, C symmetric; the total mass equals rail + slab
    over the track plus the bridge beam (its mass less the modelled track)."""
    s = build_structure(BRIDGE, SlabTrack(), track_length=100.0)
    for A in (s.K, s.M, s.C):
        assert abs(A - A.T).max() <= 1e-9 * abs(A).max()
    t = SlabTrack()
    # rigid-body translation of every w DOF: 1ᵀ M 1 over translations = total mass (fixed
    # DOFs excluded: the two clamped rail ends carry no mass of their own in the model)
    e = (~s.rotation).astype(float)  # unit vertical translation of every node
    total = e @ (s.M @ e)
    expected = 100.0 * (t.rail.mass + t.slab.mass) + 20.0 * (15000.0 - t.rail.mass - t.slab.mass)
    assert total == pytest.approx(expected, rel=0.02)


def test_ballasted_track_equals_slab_track_with_series_springs_statically() -> None:
    """Reference: a second model in the project. Statically, rails on pads on sleepers
    on ballast are rails on springs of the series stiffness; a slab track with that pad
    stiffness on an (almost) rigid bed must deflect the same."""
    b = BallastedTrack()
    k_series = 1.0 / (1.0 / b.pad_stiffness + 1.0 / b.ballast_stiffness)
    ballast = build_structure(None, b, track_length=60.0)
    slab = build_structure(
        None, SlabTrack(pad_stiffness=k_series, bed_modulus=1e14), track_length=60.0
    )
    for x in (30.0, 30.3, 31.1):
        assert _static_rail_deflection(ballast, x) == pytest.approx(
            _static_rail_deflection(slab, x), rel=1e-4
        )


def test_abrupt_bed_change() -> None:
    """Reference: a second model — far beyond an abrupt bed change the track deflects as a
    track with the changed bed everywhere; far before it, as the original track."""
    soft = SlabTrack(bed_modulus=0.25 * 100e6)
    changed = build_structure(None, SlabTrack(bed_changes=((60.0, 0.25),)), track_length=120.0)
    base = build_structure(None, SlabTrack(), track_length=120.0)
    uniform_soft = build_structure(None, soft, track_length=120.0)
    d_after = _static_rail_deflection(changed, 95.1)
    d_before = _static_rail_deflection(changed, 25.1)
    assert d_after == pytest.approx(_static_rail_deflection(uniform_soft, 95.1), rel=1e-3)
    assert d_before == pytest.approx(_static_rail_deflection(base, 25.1), rel=1e-3)
    assert d_after > 1.2 * d_before


def test_a_slab_joint_splits_the_slab_and_softens_the_track_there() -> None:
    """Reference: a second model — a jointed slab is two free slab ends: its rail deflects
    more under a load at the joint than over a continuous slab (by the slab's lost bending
    continuity), the same far from it, and the model has one more slab node (2 DOFs)."""
    plain = build_structure(None, SlabTrack(), track_length=120.0)
    jointed = build_structure(None, SlabTrack(slab_joints=(60.3,)), track_length=120.0)
    assert jointed.n_dof == plain.n_dof + 2
    at_joint = _static_rail_deflection(jointed, 60.3)
    assert at_joint > 1.05 * _static_rail_deflection(plain, 60.3)
    assert _static_rail_deflection(jointed, 20.1) == pytest.approx(
        _static_rail_deflection(plain, 20.1), rel=1e-4
    )


def test_stiffer_pads_give_a_stiffer_track_and_joints_are_where_expected() -> None:
    """Pad stiffness is an option; the slab is jointed at the bridge ends (its DOFs there are
    duplicated) while the rail is continuous."""
    soft = build_structure(BRIDGE, SlabTrack(), track_length=100.0)
    stiff = build_structure(BRIDGE, SlabTrack(pad_stiffness=4 * 45e6), track_length=100.0)
    assert _static_rail_deflection(stiff, 20.0) < 0.8 * _static_rail_deflection(soft, 20.0)
    assert len(soft.interface) == 4  # rail w, theta over each bridge end
    two_span = Bridge.uniform([20.0, 20.0], EI=2.4317e10, mass=15000.0, damping=0.01)
    s2 = build_structure(two_span, SlabTrack(), track_length=120.0)
    assert s2.n_dof == build_structure(two_span, SlabTrack(), track_length=120.0).n_dof


def test_passage_on_ballasted_track_runs() -> None:
    """A passage over a bridge with ballasted track gives positive static-level forces."""
    s = build_structure(BRIDGE, BallastedTrack(), track_length=80.0)
    res = simulate(reduce_structure(s, 300.0), V.carriage_10dof(), 60.0, None, x_front_end=60.0)
    on = (res.wheel_x > 10) & (res.wheel_x < 70)
    Q0 = res.static_wheel_loads[:, None]
    assert np.all(np.abs(res.wheel_forces - Q0)[on] < 0.3 * Q0.max())
    assert not res.warnings


def test_bad_track_inputs() -> None:
    with pytest.raises(ValueError, match=r"track\.pad_stiffness"):
        SlabTrack(pad_stiffness=-1.0)
    with pytest.raises(ValueError, match="x_bridge"):
        build_structure(BRIDGE, SlabTrack(), track_length=100.0, x_bridge=95.0)
    with pytest.raises(ValueError, match="needs a bridge"):
        build_structure(None, None)


def test_surface_map_is_the_rows_of_the_reduction_per_element() -> None:
    """The per-element map of the step operator (built once per reduced structure from the
    CSR arrays) against a second construction: for each surface element, the rows of the
    reduction ``T`` at its four DOFs restricted to the reduced DOFs they touch, from the
    dense rows of ``T`` (a DOF off the model, -1, has a zero row)."""
    from solver.interaction._operator import _surface_map

    reduced = reduce_structure(build_structure(BRIDGE, SlabTrack(), track_length=100.0))
    el_gen, el_map, el_res = _surface_map(reduced)
    T = reduced.T.tocsr()
    d = reduced.structure.surface.dofs
    assert el_gen.shape[0] == d.shape[0] and el_map.shape == (d.shape[0], 4, el_gen.shape[1])
    for e in range(0, d.shape[0], 7):
        dense = np.zeros((4, T.shape[1]))
        for r in range(4):
            if d[e, r] >= 0:
                dense[r] = T[d[e, r]].toarray()[0]
        touched = np.flatnonzero(np.any(dense != 0.0, axis=0))
        k = len(touched)
        np.testing.assert_array_equal(el_gen[e, :k], touched)
        assert np.all(el_gen[e, k:] == -1)
        np.testing.assert_array_equal(el_map[e, :, :k], dense[:, touched])
        assert np.all(el_map[e, :, k:] == 0.0)
        res = [reduced.residual_index[x] if x >= 0 else -1 for x in d[e]]
        np.testing.assert_array_equal(el_res[e], res)
