"""Multibody vehicles in the vertical plane: M, C, K of carriages and whole trains.

A :class:`VehicleModel` holds the mass, damping and stiffness matrices of a 2-D vehicle
(rigid bodies on spring–dashpot suspensions), the degrees of freedom (DOFs) of its
wheelsets, where those wheelsets sit along the train, and the static wheel loads that go
with it. The builders assemble the usual vehicles of the KTH report (Arvidsson & Andersson
2017, §2.1):

* :func:`carriage_10dof` — one conventional carriage, 10 DOFs;
* :func:`conventional_train` — independent carriages one after another;
* :func:`hslm_a_vehicle` — an articulated HSLM-A train (power cars, side carriages,
  central carriages on Jacobs bogies) whose axles coincide with :func:`solver.model.trains.hslm_a`;
* :func:`quarter_car`, :func:`sprung_mass`, :func:`moving_mass` — the classic one- and
  two-mass vehicles of benchmark problems.

The package re-exports the public names of its modules:

* :mod:`~solver.interaction.vehicle.model` — :class:`VehicleModel`, :class:`CarriageInfo`,
  :class:`VehicleModes` and the checks of their fields;
* :mod:`~solver.interaction.vehicle.assembly` — the private accumulator of DOFs and
  spring–dashpot elements that the builders share;
* :mod:`~solver.interaction.vehicle.builders` — the generic builders and their car
  properties (:class:`CarProperties`, :class:`CarriageParameters`);
* :mod:`~solver.interaction.vehicle.hslm` — the HSLM vehicle data and the rules that derive
  every HSLM-A train's properties from Table 2.1 of the report;
* :mod:`~solver.interaction.vehicle.hslm_train` — :func:`hslm_a_vehicle`, the articulated
  HSLM-A train assembled from those properties.

Conventions
-----------
* SI units: m, s, kg, N, rad.
* Vertical displacement ``z`` is positive **downward** (the project's beam convention).
* Pitch ``θ`` is positive when the **front** end goes down: a point a distance ``l`` ahead
  of a body's reference point moves ``z = z_c + l·θ``.
* Along the train, ``x`` is measured **backwards** from the first wheelset (as the axle
  positions of :class:`solver.model.trains.Train`); wheelsets are ordered front to rear.
* A body's bounce and pitch DOFs refer to its centre of mass, so ``M`` is diagonal.
* DOFs are numbered carriage by carriage, front to rear; within a carriage: body (bounce,
  pitch), then its bogies front to rear (bounce, pitch), then its wheelsets front to rear.
  A Jacobs bogie and its wheelsets are numbered with the carriage in front of it.
* DOF labels read ``"<part>.z"`` (bounce, [m]) or ``"<part>.theta"`` (pitch, [rad]) with
  parts ``"<car>.body"``, ``"<car>.bogie-<j>"``, ``"jacobs-<k>"`` and ``"wheel-<i>"``, where
  ``i`` is the wheel index (0-based) and cars and bogies count from 1.
"""

from __future__ import annotations

from solver.interaction.vehicle.builders import (
    CarProperties,
    CarriageParameters,
    carriage_10dof,
    conventional_train,
    moving_mass,
    quarter_car,
    sprung_mass,
)
from solver.interaction.vehicle.hslm import (
    DAMPING_DEFINITIONS,
    HSLM_VEHICLE_RULES,
    HSLM_VEHICLE_TABLE,
    REPORT_TABLE_2_1,
    HSLMVehicleProperties,
    HSLMVehicleRules,
    ReportTable21,
    bounce_damping_ratios,
    hslm_vehicle_properties,
)
from solver.interaction.vehicle.hslm_train import hslm_a_vehicle
from solver.interaction.vehicle.model import (
    CARRIAGE_KINDS,
    CarriageInfo,
    VehicleModel,
    VehicleModes,
)

__all__ = [
    "CARRIAGE_KINDS",
    "DAMPING_DEFINITIONS",
    "HSLM_VEHICLE_RULES",
    "HSLM_VEHICLE_TABLE",
    "REPORT_TABLE_2_1",
    "CarProperties",
    "CarriageInfo",
    "CarriageParameters",
    "HSLMVehicleProperties",
    "HSLMVehicleRules",
    "ReportTable21",
    "VehicleModel",
    "VehicleModes",
    "bounce_damping_ratios",
    "carriage_10dof",
    "conventional_train",
    "hslm_a_vehicle",
    "hslm_vehicle_properties",
    "moving_mass",
    "quarter_car",
    "sprung_mass",
]
