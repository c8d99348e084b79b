"""Generic vehicle builders: conventional carriages and trains, and the one- and two-mass vehicles.

This module owns the car descriptions :class:`CarProperties` (masses, inertias and
suspension of one car type) and :class:`CarriageParameters` (plus the geometry of a
conventional carriage), and the builders that turn them into a :class:`VehicleModel`:

* :func:`carriage_10dof` — one conventional carriage, 10 DOFs (report §2.1);
* :func:`conventional_train` — independent carriages one after another;
* :func:`quarter_car`, :func:`sprung_mass`, :func:`moving_mass` — the classic one- and
  two-mass vehicles of benchmark problems.

The articulated HSLM-A train is built in :mod:`solver.interaction.vehicle.hslm_train`;
user matrices go through :meth:`VehicleModel.from_matrices`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from solver._validate import non_negative, positive
from solver.interaction.vehicle.assembly import _Assembly, _bogie
from solver.interaction.vehicle.model import CarriageInfo, VehicleModel

__all__ = [
    "CarProperties",
    "CarriageParameters",
    "carriage_10dof",
    "conventional_train",
    "moving_mass",
    "quarter_car",
    "sprung_mass",
]


# =========================================================================== carriages


@dataclass(frozen=True)
class CarProperties:
    """Masses, inertias and suspension of one car type (no geometry).

    The defaults are the HSLM-A1 leading/trailing power car of :data:`HSLM_VEHICLE_TABLE`
    (mc, Ic, mb, Ib, mw, kp from Table 2.1 of the report; ks, cp, cs derived by ttbi,
    rounded).

    Parameters
    ----------
    mc : float
        Car-body mass [kg]. Default 54 320.
    Ic : float
        Car-body pitch inertia about its centre of mass [kg m²]. Default 1.33e6.
    mb : float
        Mass of one bogie frame [kg]. Default 3500.
    Ib : float
        Pitch inertia of one bogie frame [kg m²]. Default 2700.
    mw : float
        Mass of one wheelset (the 2-D model carries the full axle) [kg], > 0. Default 2000.
    kp : float
        Primary suspension stiffness **per wheelset** (both axle boxes together; one spring
        per wheelset in the 2-D model) [N/m]. Default 1.4e6.
    cp : float
        Primary damping per wheelset [N s/m], >= 0. Default 19 800.
    ks : float
        Secondary suspension stiffness **per bogie** [N/m]; at a Jacobs bogie each of the
        two car-body ends connects through ks/2. Default 650 000.
    cs : float
        Secondary damping per bogie [N s/m], >= 0 (cs/2 per body end at a Jacobs bogie).
        Default 39 900.
    """

    mc: float = 54320.0
    Ic: float = 1.33e6
    mb: float = 3500.0
    Ib: float = 2700.0
    mw: float = 2000.0
    kp: float = 1.4e6
    cp: float = 19800.0
    ks: float = 650000.0
    cs: float = 39900.0

    def __post_init__(self) -> None:
        positive("mc", self.mc, "kg")
        positive("Ic", self.Ic, "kg m²")
        positive("mb", self.mb, "kg")
        positive("Ib", self.Ib, "kg m²")
        positive("mw", self.mw, "kg")
        positive("kp", self.kp, "N/m")
        non_negative("cp", self.cp, "N s/m")
        positive("ks", self.ks, "N/m")
        non_negative("cs", self.cs, "N s/m")


@dataclass(frozen=True)
class CarriageParameters(CarProperties):
    """A conventional carriage: :class:`CarProperties` plus a symmetric geometry.

    The car body's centre of mass lies midway between the bogie centres, and each bogie's
    centre midway between its wheelsets. Geometry defaults: the HSLM-A power car (bogie
    centres 14 m apart, wheelbase 3 m, eurocode-facts §1.2).

    Parameters
    ----------
    bogie_distance : float
        Distance between the bogie centres, 2·lc [m]. Default 14.
    wheelbase : float
        Axle spacing within a bogie, 2·lb [m], < bogie_distance. Default 3.
    body_length : float
        Car-body length [m], >= bogie_distance: sets the body-end lever arms (±length/2)
        and the result window. Default 20.525 (coupling point to coupling point).
    """

    bogie_distance: float = 14.0
    wheelbase: float = 3.0
    body_length: float = 20.525

    def __post_init__(self) -> None:
        super().__post_init__()
        positive("bogie_distance", self.bogie_distance, "m")
        positive("wheelbase", self.wheelbase, "m")
        positive("body_length", self.body_length, "m")
        if not self.wheelbase < self.bogie_distance:
            raise ValueError(
                f"wheelbase = {self.wheelbase!r}: expected less than bogie_distance = "
                f"{self.bogie_distance!r} (bogies must not overlap) [m]"
            )
        if self.body_length < self.bogie_distance:
            raise ValueError(
                f"body_length = {self.body_length!r}: expected >= bogie_distance = "
                f"{self.bogie_distance!r} [m]"
            )


def _conventional_car(
    asm: _Assembly,
    p: CarProperties,
    name: str,
    kind: str,
    x_first_wheel: float,
    bogie_distance: float,
    wheelbase: float,
    body_length: float,
) -> CarriageInfo:
    asm.new_block()
    x_c = x_first_wheel + 0.5 * wheelbase + 0.5 * bogie_distance
    body = asm.body(f"{name}.body", p.mc, p.Ic, x_c)
    first = len(asm.wheel_dofs)
    for j, xb in enumerate((x_c - 0.5 * bogie_distance, x_c + 0.5 * bogie_distance), start=1):
        bogie, _ = _bogie(asm, f"{name}.bogie-{j}", p.mb, p.Ib, p.mw, p.kp, p.cp, xb, wheelbase)
        asm.connect(p.ks, p.cs, asm.at(body, xb), asm.at(bogie, xb))
    half = 0.5 * body_length
    return CarriageInfo(
        name=name,
        kind=kind,
        bounce_dof=body.bounce,
        pitch_dof=body.pitch,
        length=body_length,
        centre_offset=x_c,
        end_lever_arms=(half, half),
        wheel_indices=tuple(range(first, first + 4)),
    )


def carriage_10dof(
    params: CarriageParameters = CarriageParameters(), name: str = "carriage"
) -> VehicleModel:
    """The standard 10-DOF conventional carriage of report §2.1.

    Parameters
    ----------
    params : CarriageParameters, optional
        Masses, suspension and geometry; default the HSLM-A1 power car.
    name : str, optional
        Name of the vehicle and of its carriage.

    Returns
    -------
    VehicleModel
        10 DOFs, 4 wheelsets at offsets ``0, 2lb, 2lc, 2lc + 2lb``.

    Notes
    -----
    DOF order (direction of travel to the left; z positive down, θ positive front down)::

        0 z_c, 1 θ_c  car body, reference at its centre of mass
        2 z_b1, 3 θ_b1  front bogie        4 z_b2, 5 θ_b2  rear bogie
        6 z_w1 .. 9 z_w4  wheelsets, front to rear

        <-- travel
                 +--------------------(z_c, th_c)--------------------+
                 |                        mc, Ic                     |
                 +-------+-----------------------------------+-------+
                         | ks, cs                     ks, cs |
                  +------+------+                     +------+------+
                  | z_b1, th_b1 |  mb, Ib             | z_b2, th_b2 |
                  +--+-------+--+                     +--+-------+--+
               kp,cp |       | kp,cp               kp,cp |       | kp,cp
                    (o)     (o)                         (o)     (o)   mw
                   z_w1    z_w2                        z_w3    z_w4
                    |<-2lb->|
                        |<-------------- 2lc -------------->|

    Each primary spring kp and dashpot cp joins a wheelset to the bogie point above it; each
    secondary pair ks, cs joins the bogie centre to the body point above it.
    """
    asm = _Assembly()
    info = _conventional_car(
        asm,
        params,
        name,
        "conventional",
        0.0,
        params.bogie_distance,
        params.wheelbase,
        params.body_length,
    )
    return asm.build(name, [info], provenance="user carriage parameters")


def conventional_train(
    carriages: Sequence[CarriageParameters],
    gaps: float | Sequence[float],
    name: str = "conventional train",
) -> VehicleModel:
    """Independent 10-DOF carriages one after another (report §2.1, conventional trains).

    The carriages do not interact, so ``M``, ``C`` and ``K`` are block diagonal with one
    10 x 10 block per carriage in the order of :func:`carriage_10dof`.

    Parameters
    ----------
    carriages : sequence of CarriageParameters
        The carriages, front to rear (at least one).
    gaps : float or sequence of float
        Distance from the last wheelset of each carriage to the first wheelset of the next
        [m], >= 0: one value for every junction or ``len(carriages) − 1`` values.
    name : str, optional
        Vehicle name; the carriages are named ``"car-1"``, ``"car-2"``, ...

    Returns
    -------
    VehicleModel
        ``10·n`` DOFs and ``4·n`` wheelsets with offsets continuous across the train.
    """
    cars = list(carriages)
    if not cars:
        raise ValueError("carriages: expected at least one CarriageParameters, got none")
    for i, c in enumerate(cars):
        if not isinstance(c, CarriageParameters):
            raise ValueError(f"carriages[{i}] = {c!r}: expected a CarriageParameters")
    if isinstance(gaps, int | float):
        gap_list = [float(gaps)] * (len(cars) - 1)
    else:
        gap_list = [float(g) for g in gaps]
    if len(gap_list) != len(cars) - 1:
        raise ValueError(
            f"gaps: expected a number or {len(cars) - 1} values (one per junction), got "
            f"{len(gap_list)} [m]"
        )
    for i, g in enumerate(gap_list):
        non_negative(f"gaps[{i}]", g, "m")
    asm = _Assembly()
    infos = []
    x = 0.0
    for i, c in enumerate(cars):
        infos.append(
            _conventional_car(
                asm,
                c,
                f"car-{i + 1}",
                "conventional",
                x,
                c.bogie_distance,
                c.wheelbase,
                c.body_length,
            )
        )
        x += c.bogie_distance + c.wheelbase
        if i < len(gap_list):
            x += gap_list[i]
    return asm.build(name, infos, provenance="user carriage parameters")


# =========================================================================== simple vehicles


def quarter_car(m_s: float, m_u: float, k_s: float, c_s: float = 0.0) -> VehicleModel:
    """Two-mass quarter car: a sprung mass on a spring–dashpot over an unsprung wheel mass.

    Parameters
    ----------
    m_s : float
        Sprung mass [kg].
    m_u : float
        Unsprung (wheel) mass [kg], > 0.
    k_s : float
        Suspension stiffness [N/m].
    c_s : float, optional
        Suspension damping [N s/m]; default 0.

    Returns
    -------
    VehicleModel
        DOFs ``0 body.z`` (sprung mass), ``1 wheel-0.z``; one wheelset at offset 0.

    Notes
    -----
    ::

          [ m_s ]  z_s (0)
             |
          k_s, c_s
             |
          [ m_u ]  z_w (1)   <- contact point
    """
    positive("m_s", m_s, "kg")
    positive("m_u", m_u, "kg")
    positive("k_s", k_s, "N/m")
    non_negative("c_s", c_s, "N s/m")
    asm = _Assembly()
    body = asm.body("body", m_s, None, 0.0)
    w = asm.wheel(m_u, 0.0)
    asm.connect(k_s, c_s, asm.at(body, 0.0), asm.wheel_point(w))
    info = _point_carriage(body.bounce, (w,))
    return asm.build("quarter car", [info], provenance="quarter car")


def sprung_mass(m_s: float, k_s: float, c_s: float = 0.0) -> VehicleModel:
    """A sprung mass whose spring–dashpot rests directly on the contact point.

    The contact point is a **massless** wheel DOF (``massless_wheels=True``): with rigid
    contact the interaction solver prescribes it to follow the rail; with a contact spring it
    condenses it statically (the suspension and the contact spring act in series).

    Parameters
    ----------
    m_s : float
        Sprung mass [kg].
    k_s : float
        Suspension stiffness [N/m].
    c_s : float, optional
        Suspension damping [N s/m]; default 0.

    Returns
    -------
    VehicleModel
        DOFs ``0 body.z``, ``1 wheel-0.z`` (massless); one wheel at offset 0 with static
        load ``m_s·g``.

    Notes
    -----
    ::

          [ m_s ]  z_s (0)
             |
          k_s, c_s
             |
             o   z_w (1), massless contact point
    """
    positive("m_s", m_s, "kg")
    positive("k_s", k_s, "N/m")
    non_negative("c_s", c_s, "N s/m")
    asm = _Assembly()
    body = asm.body("body", m_s, None, 0.0)
    w = asm.wheel(0.0, 0.0)
    asm.connect(k_s, c_s, asm.at(body, 0.0), asm.wheel_point(w))
    info = _point_carriage(body.bounce, (w,))
    return asm.build("sprung mass", [info], massless_wheels=True, provenance="sprung mass")


def moving_mass(m: float) -> VehicleModel:
    """A single unsprung mass riding on the contact point (the moving-mass problem).

    Parameters
    ----------
    m : float
        Mass [kg].

    Returns
    -------
    VehicleModel
        One DOF ``0 wheel-0.z``, which is also the (point) car body; static load ``m·g``.
        On clamped wheels it has no mode.
    """
    positive("m", m, "kg")
    asm = _Assembly()
    w = asm.wheel(m, 0.0)
    info = _point_carriage(asm.wheel_dofs[w], (w,))
    return asm.build("moving mass", [info], provenance="moving mass")


def _point_carriage(bounce: int, wheels: tuple[int, ...]) -> CarriageInfo:
    return CarriageInfo(
        name="body",
        kind="simple",
        bounce_dof=bounce,
        pitch_dof=-1,
        length=0.0,
        centre_offset=0.0,
        end_lever_arms=(0.0, 0.0),
        wheel_indices=wheels,
    )
