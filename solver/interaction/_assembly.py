"""Finite-element assembly of the track model (:func:`solver.interaction.track.build_structure`).

The parts that do not depend on the kind of track: the :class:`Assembler` of element
matrices on global DOF numbers, the node grid along the track (:func:`grid`,
:func:`pad_positions`, :func:`bridge_pads`), where the parts of the model lie
(:class:`Layout`) and which nodes each layer has at each grid point (:class:`Nodes`), the
clamped rail ends and the bearings (:func:`clamp_rail_ends`, :func:`add_bearings`) and the
classical damping of the bridge beam (:func:`bridge_nodes`, :func:`add_bridge_damping`).
Units are SI; DOFs are numbered in the full numbering (fixed DOFs included) until
:func:`solver.interaction.track.build_structure` removes the fixed ones.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import scipy.linalg as sla
import scipy.sparse as sp

from solver.model.bridge import Bridge

__all__ = [
    "BRIDGE",
    "RAIL",
    "SLAB",
    "SLEEPER",
    "Assembler",
    "Layout",
    "Node",
    "Nodes",
    "add_bearings",
    "add_bridge_damping",
    "bed_factor",
    "bridge_nodes",
    "bridge_pads",
    "clamp_rail_ends",
    "deck_point",
    "grid",
    "pad_positions",
]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

#: Layer of a DOF (:attr:`solver.interaction.track.Structure.layer_of_dof`).
RAIL, SLAB, BRIDGE, SLEEPER = 0, 1, 2, 3

#: The ``[w, theta]`` DOFs of a beam node.
Node = tuple[int, int]


class Assembler:
    """Collects element matrices on global DOF numbers (full numbering, then reduced)."""

    def __init__(self) -> None:
        self.n = 0
        self.rows: dict[str, list[IntArray]] = {"K": [], "M": [], "C": []}
        self.cols: dict[str, list[IntArray]] = {"K": [], "M": [], "C": []}
        self.vals: dict[str, list[FloatArray]] = {"K": [], "M": [], "C": []}
        self.fixed: set[int] = set()
        self.layer: list[int] = []
        self.rotation: list[bool] = []

    def new_node(self, layer: int) -> Node:
        self.n += 2
        self.layer.extend([layer, layer])
        self.rotation.extend([False, True])
        return self.n - 2, self.n - 1

    def new_dof(self, layer: int) -> int:
        self.n += 1
        self.layer.append(layer)
        self.rotation.append(False)
        return self.n - 1

    def add(self, which: str, dofs: list[int] | IntArray, mat: FloatArray) -> None:
        d = np.asarray(dofs, dtype=np.int64)
        rr, cc = np.meshgrid(d, d, indexing="ij")
        self.rows[which].append(rr.ravel())
        self.cols[which].append(cc.ravel())
        self.vals[which].append(np.asarray(mat, dtype=float).ravel())

    def matrix(self, which: str) -> sp.csr_matrix:
        if not self.vals[which]:
            return sp.csr_matrix((self.n, self.n))
        return sp.coo_matrix(
            (
                np.concatenate(self.vals[which]),
                (np.concatenate(self.rows[which]), np.concatenate(self.cols[which])),
            ),
            shape=(self.n, self.n),
        ).tocsr()


@dataclass(frozen=True, eq=False)
class Layout:
    """Where the parts of the model lie along the track.

    Attributes
    ----------
    length : float
        Modelled length [m] (the bridge's without a track).
    x_bridge : float
        Track position of the bridge's left end [m].
    bridge_length : float
        Bridge length [m] (0 without a bridge).
    supports : ndarray, shape (n_spans + 1,)
        Track positions of the bridge supports [m] (empty without a bridge).
    grid : ndarray, shape (n_grid,)
        The node grid along the track [m].
    pads : set of float
        Pad positions rounded to 1e-9 m, the keys of their grid points.
    joints : set of float
        Positions of the slab joints (the supports and the track's further joints) rounded
        to 1e-9 m.
    """

    length: float
    x_bridge: float
    bridge_length: float
    supports: FloatArray
    grid: FloatArray
    pads: set[float]
    joints: set[float]


@dataclass(frozen=True, eq=False)
class Nodes:
    """The nodes of each layer at each grid point ``g`` (None where the layer has none) and
    the DOFs of the bridge zone, in the full numbering.

    Attributes
    ----------
    rail : list of Node or None
        Rail node at each grid point.
    slab_left, slab_right : list of Node or None
        Slab node at the left and the right of each grid point (two nodes at a joint).
    bridge_left, bridge_right : list of Node or None
        Bridge-beam node at the left and the right of each grid point (two nodes at a hinge
        of a simply supported span).
    on_bridge : ndarray of bool, shape (n_grid,)
        Grid points on the bridge, its ends included.
    sleeper : dict of int to int
        Sleeper DOF at each pad grid point of a ballasted track.
    component : set of int
        DOFs strictly inside the bridge zone (bridge beam, slab and rail on the bridge).
    interface : list of int
        The rail DOFs over the two bridge ends.
    """

    rail: list[Node | None]
    slab_left: list[Node | None]
    slab_right: list[Node | None]
    bridge_left: list[Node | None]
    bridge_right: list[Node | None]
    on_bridge: npt.NDArray[np.bool_]
    sleeper: dict[int, int]
    component: set[int]
    interface: list[int]


def grid(points: list[float], h_max: float) -> FloatArray:
    """Sorted unique points, each interval subdivided to at most ``h_max``."""
    p = np.unique(np.round(np.asarray(points, dtype=float), 9))
    out = [p[0]]
    for a, b in itertools.pairwise(p):
        n = max(1, math.ceil((b - a) / h_max - 1e-9))
        out.extend(a + (b - a) * np.arange(1, n + 1) / n)
    return np.asarray(out)


def pad_positions(x0: float, x1: float, spacing: float, offset: float) -> list[float]:
    """Pads from ``x0 + offset`` on, one ``spacing`` apart, strictly inside ``[x0, x1]``."""
    n = math.floor((x1 - x0 - offset) / spacing + 1e-9)
    return [x0 + offset + i * spacing for i in range(n + 1) if x0 + offset + i * spacing < x1]


def bridge_pads(x0: float, span: float, spacing: float) -> list[float]:
    """Pads on one span: the span divided into equal bays close to ``spacing``, half-bay
    from each joint."""
    n = max(1, round(span / spacing))
    s = span / n
    return [x0 + (i + 0.5) * s for i in range(n)]


def bed_factor(changes: Iterable[tuple[float, float]]) -> Callable[[float], float]:
    """Function ``x -> factor`` of the embankment bed modulus with the abrupt changes
    ``(x, factor)`` (:attr:`solver.interaction.track.SlabTrack.bed_changes`)."""
    ordered = sorted(changes)

    def factor(x: float) -> float:
        f = 1.0
        for xc, fc in ordered:
            if x >= xc:
                f = fc
        return f

    return factor


def deck_point(
    g: int,
    x_grid: FloatArray,
    br_left: list[Node | None],
    br_right: list[Node | None],
) -> tuple[list[int], FloatArray]:
    """The bridge DOFs and weights of the deck displacement at grid point ``g``."""
    node = br_left[g] if br_left[g] is not None else br_right[g]
    assert node is not None
    return [node[0]], np.array([1.0])


def clamp_rail_ends(asm: Assembler, nodes: Nodes) -> None:
    """Rail ends clamped: the wheels come from (and go on to) rigid ground, and a clamped
    end lets the rail deflection under them grow smoothly from zero."""
    for g in (0, len(nodes.rail) - 1):
        r = nodes.rail[g]
        assert r is not None
        asm.fixed.update(r)


def add_bearings(asm: Assembler, nodes: Nodes, layout: Layout, bridge: Bridge) -> None:
    """The bearings of ``bridge``: a rigid bearing fixes its DOF, an elastic one adds its
    spring [N/m, N m/rad] to the bridge-beam node(s) over the support."""
    br_left, br_right = nodes.bridge_left, nodes.bridge_right
    for i, xs in enumerate(layout.supports):
        g = int(np.argmin(np.abs(layout.grid - xs)))
        sup = bridge.supports[i]
        for node in {br_left[g], br_right[g]}:
            assert node is not None
            if math.isinf(sup.k_vertical):
                asm.fixed.add(node[0])
            else:
                asm.add("K", [node[0]], np.array([[sup.k_vertical]]))
            if math.isinf(sup.k_rotation):
                asm.fixed.add(node[1])
            elif sup.k_rotation > 0:
                asm.add("K", [node[1]], np.array([[sup.k_rotation]]))


def bridge_nodes(
    nodes: Nodes, layout: Layout
) -> tuple[list[Node], list[float], list[tuple[int, int]]]:
    """The bridge-beam nodes along the deck: their DOFs, their deck coordinates from the
    bridge's left end [m] and the node pairs (indices into that list) of the elements."""
    br_left, br_right, on_bridge = nodes.bridge_left, nodes.bridge_right, nodes.on_bridge
    grid_, xb = layout.grid, layout.x_bridge
    br_nodes_full: list[Node] = []
    br_x: list[float] = []
    br_el: list[tuple[int, int]] = []
    idx_of: dict[Node, int] = {}
    for g in range(len(grid_)):
        for node in (br_left[g], br_right[g]):
            if node is not None and node not in idx_of:
                idx_of[node] = len(br_nodes_full)
                br_nodes_full.append(node)
                br_x.append(float(grid_[g] - xb))
    for g in range(len(grid_) - 1):
        if on_bridge[g] and on_bridge[g + 1]:
            b1, b2 = br_right[g], br_left[g + 1]
            assert b1 is not None and b2 is not None
            br_el.append((idx_of[b1], idx_of[b2]))
    return br_nodes_full, br_x, br_el


def add_bridge_damping(
    asm: Assembler, M: sp.csr_matrix, br_nodes: list[Node], damping: float
) -> None:
    """Classical damping of the bridge beam: ratio ``damping`` [-] in every mode of the
    beam alone (its own stiffness and the mass ``M`` on its free DOFs; the track bed
    excluded), added to the assembler's ``C``."""
    bdofs = np.array([d for node in br_nodes for d in node if d not in asm.fixed])
    Mb = M[bdofs][:, bdofs].toarray()
    Kb_beam = _beam_only(asm, bdofs, "K", exclude_layers=(SLAB, SLEEPER))
    w2, phi = sla.eigh(Kb_beam, Mb)
    omega = np.sqrt(np.maximum(w2, 0.0))
    mphi = Mb @ phi
    Cb = (mphi * (2.0 * damping * omega)) @ mphi.T
    Cb = 0.5 * (Cb + Cb.T)
    asm.add("C", bdofs, Cb)


def _beam_only(
    asm: Assembler, dofs: IntArray, which: str, exclude_layers: tuple[int, ...]
) -> FloatArray:
    """Matrix ``which`` of the element contributions that touch only ``dofs`` (bridge beam
    elements and bearings), without the bed or ballast couplings to other layers."""
    layer = np.asarray(asm.layer)
    pos = -np.ones(asm.n, dtype=np.int64)
    pos[dofs] = np.arange(len(dofs))
    out = np.zeros((len(dofs), len(dofs)))
    for rr, cc, vv in zip(asm.rows[which], asm.cols[which], asm.vals[which], strict=True):
        if np.any(np.isin(layer[rr], exclude_layers)):
            continue
        keep = (pos[rr] >= 0) & (pos[cc] >= 0)
        if not np.any(keep):
            continue
        if np.any((pos[rr] < 0) & ~np.isin(rr, list(asm.fixed))):
            continue  # touches a DOF of another part of the structure
        np.add.at(out, (pos[rr[keep]], pos[cc[keep]]), vv[keep])
    return out
