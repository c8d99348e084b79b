"""Assembly of a vehicle from rigid bodies and spring–dashpot elements (private to the builders).

This module owns the accumulator :class:`_Assembly` that the builders of
:mod:`solver.interaction.vehicle.builders` and :mod:`solver.interaction.vehicle.hslm_train`
fill: DOFs with their masses, bodies (bounce and pitch about the centre of mass), wheelsets,
and springs and dashpots between points of bodies; :meth:`_Assembly.build` renumbers the DOFs
to the package's order and assembles M, C and K into a :class:`VehicleModel`. :func:`_bogie`
adds a two-axle bogie on its primary suspension.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from solver.interaction.vehicle.model import CarriageInfo, VehicleModel


class _Body(NamedTuple):
    bounce: int
    pitch: int  # -1: no pitch DOF
    x: float  # reference point, behind the first wheelset [m]


_Point = tuple[tuple[int, float], ...]


@dataclass
class _Assembly:
    """Private accumulator of DOFs and spring–dashpot elements (used inside the builders)."""

    labels: list[str] = field(default_factory=list)
    masses: list[float] = field(default_factory=list)
    rotational: list[bool] = field(default_factory=list)
    elements: list[tuple[float, float, _Point, _Point]] = field(default_factory=list)
    wheel_dofs: list[int] = field(default_factory=list)
    wheel_x: list[float] = field(default_factory=list)
    blocks: list[int] = field(default_factory=list)

    def dof(self, label: str, mass: float, rotational: bool = False) -> int:
        self.labels.append(label)
        self.masses.append(float(mass))
        self.rotational.append(rotational)
        return len(self.labels) - 1

    def body(self, part: str, mass: float, inertia: float | None, x: float) -> _Body:
        bounce = self.dof(f"{part}.z", mass)
        pitch = -1 if inertia is None else self.dof(f"{part}.theta", inertia, rotational=True)
        return _Body(bounce, pitch, float(x))

    def wheel(self, mass: float, x: float) -> int:
        i = len(self.wheel_dofs)
        dof = self.dof(f"wheel-{i}.z", mass)
        self.wheel_dofs.append(dof)
        self.wheel_x.append(float(x))
        return i

    @staticmethod
    def at(body: _Body, x: float) -> _Point:
        """Vertical displacement of the point of ``body`` at ``x``: z_c + (x_c − x)·θ."""
        if body.pitch < 0:
            return ((body.bounce, 1.0),)
        return ((body.bounce, 1.0), (body.pitch, body.x - float(x)))

    def wheel_point(self, i: int) -> _Point:
        return ((self.wheel_dofs[i], 1.0),)

    def connect(self, k: float, c: float, a: _Point, b: _Point) -> None:
        """Spring k [N/m] and dashpot c [N s/m] in parallel between points a and b."""
        self.elements.append((float(k), float(c), a, b))

    def new_block(self) -> None:
        """Start the DOF block of the next carriage (see :meth:`build`)."""
        self.blocks.append(len(self.labels))

    def build(
        self,
        name: str,
        carriages: Sequence[CarriageInfo],
        massless_wheels: bool = False,
        coach_length: float | None = None,
        provenance: str = "",
    ) -> VehicleModel:
        """Renumber to the package's DOF order and build the model.

        Within each block (one per carriage, started by :meth:`new_block`) the non-wheel
        DOFs keep their order and the wheelset DOFs follow them, front to rear.
        """
        n = len(self.labels)
        is_wheel = np.zeros(n, dtype=bool)
        is_wheel[self.wheel_dofs] = True
        starts = sorted({0, *self.blocks})
        order: list[int] = []
        for lo, hi in zip(starts, [*starts[1:], n], strict=True):
            block = range(lo, hi)
            order += [i for i in block if not is_wheel[i]] + [i for i in block if is_wheel[i]]
        new = np.empty(n, dtype=np.int64)
        new[np.array(order, dtype=np.int64)] = np.arange(n)
        K = np.zeros((n, n))
        C = np.zeros((n, n))
        for k, c, a, b in self.elements:
            g = np.zeros(n)
            for dof, coef in a:
                g[new[dof]] += coef
            for dof, coef in b:
                g[new[dof]] -= coef
            gg = np.outer(g, g)
            K += k * gg
            C += c * gg
        M = np.diag(np.array(self.masses)[order])
        renumbered = [
            dataclasses.replace(
                car,
                bounce_dof=int(new[car.bounce_dof]),
                pitch_dof=-1 if car.pitch_dof < 0 else int(new[car.pitch_dof]),
            )
            for car in carriages
        ]
        x = np.array(self.wheel_x)
        return VehicleModel.from_matrices(
            name=name,
            M=M,
            C=C,
            K=K,
            dof_labels=[self.labels[i] for i in order],
            wheel_dofs=new[np.array(self.wheel_dofs, dtype=np.int64)],
            wheel_offsets=x - x[0],
            rotational_dofs=[int(new[i]) for i, r in enumerate(self.rotational) if r],
            carriages=renumbered,
            massless_wheels=massless_wheels,
            coach_length=coach_length,
            provenance=provenance or "ttbi builder",
        )


def _bogie(
    asm: _Assembly,
    part: str,
    mb: float,
    Ib: float,
    mw: float,
    kp: float,
    cp: float,
    x_centre: float,
    wheelbase: float,
) -> tuple[_Body, list[int]]:
    """A bogie (bounce, pitch) with two wheelsets on primary springs kp, cp each."""
    bogie = asm.body(part, mb, Ib, x_centre)
    wheels = []
    for xw in (x_centre - 0.5 * wheelbase, x_centre + 0.5 * wheelbase):
        i = asm.wheel(mw, xw)
        asm.connect(kp, cp, asm.at(bogie, xw), asm.wheel_point(i))
        wheels.append(i)
    return bogie, wheels
