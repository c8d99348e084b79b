"""The articulated HSLM-A multibody train: power cars, side and central carriages on Jacobs bogies.

This module owns :func:`hslm_a_vehicle`, which lays out an HSLM-A train along x from
EN 1991-2 Table 6.3 (eurocode-facts §1.2: the axles coincide with
:func:`solver.model.trains.hslm_a`) and assembles it, car by car, from the properties of
:mod:`solver.interaction.vehicle.hslm` (report §2.1, Figure 2.2).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

from solver.interaction.vehicle.assembly import _Assembly, _Body, _bogie
from solver.interaction.vehicle.builders import CarProperties, _conventional_car
from solver.interaction.vehicle.hslm import (
    _FROM_TABLE,
    HSLMVehicleProperties,
    _check_hslm_number,
    hslm_vehicle_properties,
)
from solver.interaction.vehicle.model import CarriageInfo, VehicleModel
from solver.model.trains import HSLM_A_TABLE, HSLMAParameters

__all__ = ["hslm_a_vehicle"]

logger = logging.getLogger(__name__)

# HSLM-A layout constants, eurocode-facts §1.2 (the same numbers build solver.model.trains.hslm_a):
_POWER_WHEELBASE = Fraction(3)  # power-car bogie axle spacing [m]
_POWER_BOGIE_DISTANCE = Fraction(14)  # power-car bogie centres [m]
_HALF_COUPLING = Fraction("3.525") / 2  # last power-car axle → coupling point [m]
_POWER_LENGTH = float(_POWER_BOGIE_DISTANCE + _POWER_WHEELBASE + 2 * _HALF_COUPLING)
"""Power-car body length, coupling point to coupling point [m] (20.525)."""


def hslm_a_vehicle(
    number: int,
    table: Mapping[int, HSLMAParameters] = HSLM_A_TABLE,
    properties: HSLMVehicleProperties | None = None,
) -> VehicleModel:
    """The articulated HSLM-A multibody train of report §2.1 (Figure 2.2).

    Front to rear: leading power car (conventional, two 2-axle bogies), side carriage (outer
    conventional bogie, inner end on the first Jacobs bogie), N central carriages between
    Jacobs bogies, side carriage, trailing power car. The wheelsets coincide with the axles
    of :func:`solver.model.trains.hslm_a` (eurocode-facts §1.2).

    Parameters
    ----------
    number : int
        HSLM-A number, a key of ``table``.
    table : Mapping[int, HSLMAParameters], optional
        EN 1991-2 Table 6.3 data; default :data:`solver.model.trains.HSLM_A_TABLE`.
    properties : HSLMVehicleProperties, optional
        Masses and suspensions; default ``hslm_vehicle_properties(number, table)``.

    Returns
    -------
    VehicleModel
        ``36 + 6 N`` DOFs, ``14 + 2 N`` wheelsets, carriages ``power-1``, ``side-1``,
        ``central-1`` .. ``central-N``, ``side-2``, ``power-2``; ``coach_length`` = D.

    Notes
    -----
    Geometry (x behind the first axle; c0 = 17 + 1.7625 m, the front coupling point):

    * power car: axles 0, 3, 14, 17 (bogie centres 1.5 and 15.5 m), body centre 8.5 m,
      body length 20.525 m (coupling point to coupling point);
    * side car: body from the coupling point c0 to the first Jacobs bogie centre c0 + D
      (length D); outer bogie centre c0 + 1.7625 + d/2; centre of mass
      ``side_cg_fraction`` of the way from the outer bogie to the Jacobs bogie;
    * Jacobs bogie k = 1 .. N+1: centre c0 + k·D, axles ± d/2;
    * central car k = 1 .. N: body between Jacobs centres k and k+1, length D;
    * the rear half mirrors the front.

    Connections: primary kp, cp per wheelset; secondary ks, cs between each conventional
    bogie centre and the body above it; at a Jacobs bogie each of the two body ends connects
    through ks/2, cs/2 to the bogie centre and the two ends are joined by kcc (no damper).
    Jacobs bogies take mb, Ib, mw, kp, cp from ``properties.central``; each body end takes
    ks/2, cs/2 from its own car type.
    The power cars are **not** coupled to the side cars: they run on their own bogies, and,
    as in the report's conventional trains, the interaction through the coupler is
    neglected.

    ::

        <-- travel
         power-1         side-1      central-1 ... central-N    side-2          power-2
        [===body===]  [===body===|===body===|...|===body===|===body===]  [===body===]
         [bg]   [bg]   [bg]     [J1]       [J2] [JN]     [JN+1]    [bg]   [bg]   [bg]
         o o    o o    o o       oo         oo   oo        oo      o o    o o    o o
    """
    _check_hslm_number(number, table)
    props = hslm_vehicle_properties(number, table) if properties is None else properties
    if not isinstance(props, HSLMVehicleProperties):
        raise ValueError(f"properties = {props!r}: expected HSLMVehicleProperties")
    lay = _layout(table[number], props.side_cg_fraction)
    asm = _Assembly()
    infos = [_power_car(asm, props.power, "power-1", Fraction(0))]
    side_1, prev_body, prev_jac = _leading_side_car(asm, props, lay)
    infos.append(side_1)
    for k in range(1, lay.N + 1):
        central, prev_body, prev_jac = _central_car(asm, props, lay, k, prev_body, prev_jac)
        infos.append(central)
    infos.append(_trailing_side_car(asm, props, lay, prev_body, prev_jac))
    infos.append(_power_car(asm, props.power, "power-2", lay.c1 + _HALF_COUPLING))
    model = asm.build(
        f"HSLM-A{number} multibody",
        infos,
        coach_length=float(lay.D),
        provenance=(
            f"HSLM-A{number}: layout EN 1991-2 Table 6.3 (eurocode-facts §1.2); masses and "
            f"suspensions {_FROM_TABLE} and rules derived by ttbi (docs/vehicles.md)"
        ),
    )
    logger.debug("built %s: %d DOFs, %d wheelsets", model.name, model.n_dof, model.n_wheels)
    return model


# =========================================================================== layout


@dataclass(frozen=True)
class _Layout:
    """Exact positions along an HSLM-A train, behind its first axle [m] (as fractions).

    Parameters
    ----------
    N : int
        Number of central carriages [-].
    D : Fraction
        Coach length [m].
    d : Fraction
        Bogie axle spacing of the trailers [m].
    side_cg : Fraction
        ``side_cg_fraction`` of :class:`HSLMVehicleProperties` [-].
    c0, c1 : Fraction
        Front and rear coupling points (power car to side car) [m].
    bogie_span : Fraction
        Side car: outer bogie centre → Jacobs bogie centre [m].
    jacobs_x : tuple of Fraction
        Centre of Jacobs bogie ``k`` at index ``k`` = 1 .. N+1 (index 0 is ``c0``) [m].
    """

    N: int
    D: Fraction
    d: Fraction
    side_cg: Fraction
    c0: Fraction
    c1: Fraction
    bogie_span: Fraction
    jacobs_x: tuple[Fraction, ...]


def _layout(p: HSLMAParameters, side_cg_fraction: float) -> _Layout:
    """The layout of the HSLM-A train with Table 6.3 data ``p`` (see :func:`hslm_a_vehicle`)."""
    D = Fraction(p.D)
    d = Fraction(p.d)
    c0 = _POWER_BOGIE_DISTANCE + _POWER_WHEELBASE + _HALF_COUPLING
    return _Layout(
        N=p.N,
        D=D,
        d=d,
        side_cg=Fraction(side_cg_fraction),
        c0=c0,
        c1=c0 + (p.N + 2) * D,
        bogie_span=D - _HALF_COUPLING - d / 2,
        jacobs_x=tuple(c0 + k * D for k in range(p.N + 2)),
    )


# =========================================================================== cars and bogies


def _power_car(asm: _Assembly, pw: CarProperties, name: str, x_first: Fraction) -> CarriageInfo:
    """A power car (conventional, two bogies) whose first axle is at ``x_first`` [m]."""
    return _conventional_car(
        asm,
        pw,
        name,
        "power",
        float(x_first),
        float(_POWER_BOGIE_DISTANCE),
        float(_POWER_WHEELBASE),
        _POWER_LENGTH,
    )


def _jacobs(asm: _Assembly, cen: CarProperties, k: int, x: Fraction, d: Fraction) -> _Body:
    """Jacobs bogie ``k`` centred at ``x`` [m], axles ± d/2, with the central car's data."""
    jac, _ = _bogie(asm, f"jacobs-{k}", cen.mb, cen.Ib, cen.mw, cen.kp, cen.cp, float(x), float(d))
    return jac


def _body_end_on_jacobs(
    asm: _Assembly, body: _Body, car: CarProperties, jac: _Body, x: float
) -> None:
    """One car-body end on a Jacobs bogie at ``x`` [m]: half the car's ks and cs."""
    asm.connect(0.5 * car.ks, 0.5 * car.cs, asm.at(body, x), asm.at(jac, x))


def _articulation(
    asm: _Assembly,
    car: CarProperties,
    prev_body: _Body,
    prev_jac: _Body,
    body: _Body,
    x: float,
    kcc: float,
) -> None:
    """An articulation at ``x`` [m]: ``body``'s front end on the Jacobs bogie ``prev_jac``.

    The front end of ``body`` rests on ``prev_jac`` through half its car's ks and cs and is
    joined by ``kcc`` [N/m] (no damper) to the rear end of the car body in front,
    ``prev_body``.
    """
    _body_end_on_jacobs(asm, body, car, prev_jac, x)
    asm.connect(kcc, 0.0, asm.at(prev_body, x), asm.at(body, x))


def _outer_bogie(
    asm: _Assembly, side: CarProperties, name: str, body: _Body, x: Fraction, d: Fraction
) -> None:
    """The side car's conventional bogie centred at ``x`` [m], under ``body`` by ks, cs."""
    bogie, _ = _bogie(
        asm, f"{name}.bogie-1", side.mb, side.Ib, side.mw, side.kp, side.cp, float(x), float(d)
    )
    asm.connect(side.ks, side.cs, asm.at(body, float(x)), asm.at(bogie, float(x)))


def _leading_side_car(
    asm: _Assembly, props: HSLMVehicleProperties, lay: _Layout
) -> tuple[CarriageInfo, _Body, _Body]:
    """Side car 1: outer bogie, then Jacobs bogie 1. Returns its info, body and Jacobs bogie."""
    side = props.side
    x_outer = lay.c0 + _HALF_COUPLING + lay.d / 2
    x_cg = x_outer + lay.side_cg * lay.bogie_span
    asm.new_block()
    body = asm.body("side-1.body", side.mc, side.Ic, float(x_cg))
    first = len(asm.wheel_dofs)
    _outer_bogie(asm, side, "side-1", body, x_outer, lay.d)
    jac = _jacobs(asm, props.central, 1, lay.jacobs_x[1], lay.d)
    _body_end_on_jacobs(asm, body, side, jac, float(lay.jacobs_x[1]))
    info = CarriageInfo(
        "side-1",
        "side",
        body.bounce,
        body.pitch,
        float(lay.D),
        float(x_cg),
        (float(x_cg - lay.c0), float(lay.jacobs_x[1] - x_cg)),
        tuple(range(first, first + 4)),
    )
    return info, body, jac


def _central_car(
    asm: _Assembly,
    props: HSLMVehicleProperties,
    lay: _Layout,
    k: int,
    prev_body: _Body,
    prev_jac: _Body,
) -> tuple[CarriageInfo, _Body, _Body]:
    """Central car ``k``: from Jacobs bogie k (already built) to Jacobs bogie k+1.

    Returns its info, body and rear Jacobs bogie.
    """
    cen = props.central
    x_c = lay.c0 + (k + Fraction(1, 2)) * lay.D
    asm.new_block()
    body = asm.body(f"central-{k}.body", cen.mc, cen.Ic, float(x_c))
    _articulation(asm, cen, prev_body, prev_jac, body, float(lay.jacobs_x[k]), props.kcc)
    w_front = len(asm.wheel_dofs) - 2
    jac = _jacobs(asm, cen, k + 1, lay.jacobs_x[k + 1], lay.d)
    _body_end_on_jacobs(asm, body, cen, jac, float(lay.jacobs_x[k + 1]))
    info = CarriageInfo(
        f"central-{k}",
        "central",
        body.bounce,
        body.pitch,
        float(lay.D),
        float(x_c),
        (float(lay.D / 2), float(lay.D / 2)),
        (w_front, w_front + 1, w_front + 2, w_front + 3),
    )
    return info, body, jac


def _trailing_side_car(
    asm: _Assembly,
    props: HSLMVehicleProperties,
    lay: _Layout,
    prev_body: _Body,
    prev_jac: _Body,
) -> CarriageInfo:
    """Side car 2: Jacobs bogie N+1 (already built), then its outer bogie."""
    side = props.side
    x_outer = lay.c1 - _HALF_COUPLING - lay.d / 2
    x_cg = x_outer - lay.side_cg * lay.bogie_span
    xj = float(lay.jacobs_x[lay.N + 1])
    asm.new_block()
    body = asm.body("side-2.body", side.mc, side.Ic, float(x_cg))
    _articulation(asm, side, prev_body, prev_jac, body, xj, props.kcc)
    w_front = len(asm.wheel_dofs) - 2
    _outer_bogie(asm, side, "side-2", body, x_outer, lay.d)
    return CarriageInfo(
        "side-2",
        "side",
        body.bounce,
        body.pitch,
        float(lay.D),
        float(x_cg),
        (float(x_cg - lay.jacobs_x[lay.N + 1]), float(lay.c1 - x_cg)),
        (w_front, w_front + 1, w_front + 2, w_front + 3),
    )
