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

import dataclasses
import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
import numpy.typing as npt
import scipy.linalg
import scipy.optimize

from solver._validate import in_range, non_negative, positive, readonly_vector
from solver.model.trains import HSLM_A_TABLE, HSLMAParameters, Train
from solver.units import GRAVITY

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

logger = logging.getLogger(__name__)

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

CARRIAGE_KINDS: tuple[str, ...] = ("power", "side", "central", "conventional", "simple")
"""The allowed values of :attr:`CarriageInfo.kind`."""

_REPORT = "Arvidsson & Andersson (2017), KTH TRITA-BKN Report 165"
_FROM_TABLE = f"Table 2.1 of the report ({_REPORT})"
_FROM_TEXT = "report §2.1 text"
_DERIVED = "derived by ttbi"

# HSLM-A layout constants, eurocode-facts §1.2 (the same numbers build solver.model.trains.hslm_a):
_POWER_WHEELBASE = Fraction(3)  # power-car bogie axle spacing [m]
_POWER_BOGIE_DISTANCE = Fraction(14)  # power-car bogie centres [m]
_HALF_COUPLING = Fraction("3.525") / 2  # last power-car axle → coupling point [m]


# =========================================================================== the model


@dataclass(frozen=True)
class CarriageInfo:
    """Where one carriage (car body) sits in a :class:`VehicleModel`.

    Parameters
    ----------
    name : str
        Carriage name, e.g. ``"central-3"``.
    kind : str
        One of :data:`CARRIAGE_KINDS`: ``"power"``, ``"side"``, ``"central"`` (HSLM-A),
        ``"conventional"`` (a 10-DOF car) or ``"simple"`` (sprung mass, quarter car,
        moving mass).
    bounce_dof : int
        Index of the car-body bounce DOF [m].
    pitch_dof : int
        Index of the car-body pitch DOF [rad], or -1 for a body without pitch.
    length : float
        Car-body length used for the result window of report §2.6 (first wheel on the
        bridge until the last wheel is one carriage length past it) [m]; 0 for a point
        vehicle.
    centre_offset : float
        Distance of the car-body reference point (its centre of mass) behind the first
        wheelset of the whole vehicle [m].
    end_lever_arms : tuple of float
        ``(front, rear)`` distances from the reference point to the front and rear ends of
        the car body [m], both >= 0. The end accelerations are
        ``z̈_c + front·θ̈`` and ``z̈_c − rear·θ̈``.
    wheel_indices : tuple of int
        Indices of the wheelsets (into :attr:`VehicleModel.wheel_dofs`) that carry this
        car body; a Jacobs bogie's wheelsets belong to both of its car bodies.
    """

    name: str
    kind: str
    bounce_dof: int
    pitch_dof: int
    length: float
    centre_offset: float
    end_lever_arms: tuple[float, float]
    wheel_indices: tuple[int, ...]

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name = {self.name!r}: expected a non-empty string")
        if self.kind not in CARRIAGE_KINDS:
            raise ValueError(f"kind = {self.kind!r}: expected one of {CARRIAGE_KINDS}")
        _check_index("bounce_dof", self.bounce_dof, lowest=0)
        _check_index("pitch_dof", self.pitch_dof, lowest=-1)
        non_negative("length", self.length, "m")
        offset = self.centre_offset
        if not (isinstance(offset, int | float) and math.isfinite(offset)):
            raise ValueError(f"centre_offset = {offset!r}: expected a finite number [m]")
        arms = tuple(self.end_lever_arms)
        if len(arms) != 2:
            raise ValueError(
                f"end_lever_arms = {self.end_lever_arms!r}: expected (front, rear) [m]"
            )
        non_negative("end_lever_arms[0]", arms[0], "m")
        non_negative("end_lever_arms[1]", arms[1], "m")
        wheels = tuple(self.wheel_indices)
        for i, w in enumerate(wheels):
            _check_index(f"wheel_indices[{i}]", w, lowest=0)
        object.__setattr__(self, "end_lever_arms", (float(arms[0]), float(arms[1])))
        object.__setattr__(self, "wheel_indices", wheels)


@dataclass(frozen=True, eq=False)
class VehicleModes:
    """Undamped modes of a vehicle (result of :meth:`VehicleModel.modes`).

    Parameters
    ----------
    frequencies : ndarray, shape (n_modes,)
        Natural frequencies [Hz], ascending.
    shapes : ndarray, shape (n_dof, n_modes)
        Mass-normalised mode shapes [kg^-1/2] (``shapes.T @ M @ shapes = I``); rows of
        clamped wheel DOFs are zero, rows of massless wheel DOFs hold their static response.
    """

    frequencies: FloatArray
    shapes: FloatArray


@dataclass(frozen=True, eq=False)
class VehicleModel:
    """A linear 2-D multibody vehicle: matrices, wheelsets and static loads.

    Use a builder (:func:`carriage_10dof`, :func:`conventional_train`,
    :func:`hslm_a_vehicle`, :func:`quarter_car`, :func:`sprung_mass`, :func:`moving_mass`) or
    :meth:`from_matrices`, which computes the derived fields. Sign conventions are those of
    the module: z positive downward, pitch positive front down, x backwards from the first
    wheelset.

    Parameters
    ----------
    name : str
        Display name.
    M : ndarray, shape (n_dof, n_dof)
        Mass matrix [kg; kg m² on pitch DOFs]; symmetric, positive definite (positive
        definite on the non-wheel DOFs with zero wheel rows if ``massless_wheels``).
    C : ndarray, shape (n_dof, n_dof)
        Damping matrix [N s/m; N s m on pitch DOFs]; symmetric, positive semi-definite.
    K : ndarray, shape (n_dof, n_dof)
        Stiffness matrix [N/m; N m/rad on pitch DOFs]; symmetric, positive semi-definite,
        and positive definite once the wheel DOFs are clamped.
    dof_labels : tuple of str, length n_dof
        One label per DOF (see the module notes).
    wheel_dofs : ndarray of int, shape (n_wheels,)
        Index of each wheelset's bounce DOF, front to rear.
    wheel_offsets : ndarray, shape (n_wheels,)
        Distance of each wheelset behind the first one [m]: starts at 0, non-decreasing.
    wheel_masses : ndarray, shape (n_wheels,)
        Mass of each wheelset [kg] (the diagonal of ``M`` at ``wheel_dofs``); 0 for a
        massless wheel.
    static_wheel_loads : ndarray, shape (n_wheels,)
        Wheel loads on a rigid, level support under gravity [N], each > 0; they sum to the
        total weight.
    gravity_load : ndarray, shape (n_dof,)
        Gravity load vector [N; 0 on pitch DOFs]: ``M @ t · g`` with ``t`` = 1 on bounce
        DOFs, 0 on pitch DOFs.
    carriages : tuple of CarriageInfo
        The car bodies, front to rear.
    massless_wheels : bool, optional
        True if every wheel DOF is massless (:func:`sprung_mass`). An interaction solver must
        then eliminate the wheel DOFs: with rigid contact they follow the rail, with a
        contact spring they are condensed statically. Default False.
    coach_length : float or None, optional
        Regular coach length D [m] handed on by :meth:`to_train`.
    provenance : str, optional
        Where the vehicle data come from.
    """

    name: str
    M: FloatArray
    C: FloatArray
    K: FloatArray
    dof_labels: tuple[str, ...]
    wheel_dofs: IntArray
    wheel_offsets: FloatArray
    wheel_masses: FloatArray
    static_wheel_loads: FloatArray
    gravity_load: FloatArray
    carriages: tuple[CarriageInfo, ...] = ()
    massless_wheels: bool = False
    coach_length: float | None = None
    provenance: str = "user-defined vehicle"

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"name = {self.name!r}: expected a non-empty string")
        M = _readonly_square(self.M, "M")
        n = M.shape[0]
        if n == 0:
            raise ValueError("M: expected at least one DOF, got a 0 x 0 matrix [kg]")
        C = _readonly_square(self.C, "C", n)
        K = _readonly_square(self.K, "K", n)
        labels = tuple(self.dof_labels)
        if len(labels) != n or not all(isinstance(s, str) and s for s in labels):
            raise ValueError(
                f"dof_labels: expected {n} non-empty strings (one per DOF), got {len(labels)}"
            )
        wheel_dofs = _readonly_index_vector(self.wheel_dofs, "wheel_dofs", n)
        nw = wheel_dofs.size
        if nw == 0:
            raise ValueError("wheel_dofs: expected at least one wheelset, got none")
        if np.unique(wheel_dofs).size != nw:
            raise ValueError(f"wheel_dofs = {wheel_dofs!r}: expected distinct DOF indices")
        offsets = readonly_vector(self.wheel_offsets, "wheel_offsets")
        masses = readonly_vector(self.wheel_masses, "wheel_masses")
        loads = readonly_vector(self.static_wheel_loads, "static_wheel_loads")
        gravity = readonly_vector(self.gravity_load, "gravity_load")
        for fname, arr, size, unit in (
            ("wheel_offsets", offsets, nw, "m"),
            ("wheel_masses", masses, nw, "kg"),
            ("static_wheel_loads", loads, nw, "N"),
            ("gravity_load", gravity, n, "N"),
        ):
            if arr.size != size:
                raise ValueError(f"{fname}: expected shape ({size},), got {arr.shape} [{unit}]")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{fname} = {arr!r}: expected finite numbers [{unit}]")
        if offsets[0] != 0.0:
            raise ValueError(
                f"wheel_offsets[0] = {float(offsets[0])!r}: expected 0 (first wheelset at the "
                "origin) [m]"
            )
        steps = np.diff(offsets)
        if np.any(steps < 0.0):
            i = int(np.argmax(steps < 0.0)) + 1
            raise ValueError(
                f"wheel_offsets[{i}] = {float(offsets[i])!r} < wheel_offsets[{i - 1}] = "
                f"{float(offsets[i - 1])!r}: expected wheelsets ordered front to rear [m]"
            )
        _check_symmetric("M", M, "kg")
        _check_symmetric("C", C, "N s/m")
        _check_symmetric("K", K, "N/m")
        _check_positive_semidefinite("K", K, "a negative stiffness", "N/m")
        _check_positive_semidefinite("C", C, "a negative damping", "N s/m")
        diag = np.diag(M)
        if not np.allclose(diag[wheel_dofs], masses, rtol=1e-12, atol=0.0):
            raise ValueError(
                f"wheel_masses = {masses!r}: expected the diagonal of M at wheel_dofs, "
                f"{diag[wheel_dofs]!r} [kg]"
            )
        if self.massless_wheels:
            if np.any(masses != 0.0) or np.any(M[wheel_dofs, :] != 0.0):
                raise ValueError(
                    f"wheel_masses = {masses!r}: massless_wheels is True, expected zero wheel "
                    "masses and zero wheel rows of M [kg]"
                )
            massive = np.setdiff1d(np.arange(n), wheel_dofs)
            _check_positive_definite_mass(M[np.ix_(massive, massive)], labels, massive)
        else:
            bad = ~(masses > 0.0)
            if np.any(bad):
                i = int(np.argmax(bad))
                raise ValueError(
                    f"wheel_masses[{i}] = {float(masses[i])!r}: expected a positive mass (a "
                    "vehicle without wheel mass needs massless_wheels=True) [kg]"
                )
            _check_positive_definite_mass(M, labels, np.arange(n))
        bad = ~(loads > 0.0)
        if np.any(bad):
            i = int(np.argmax(bad))
            raise ValueError(
                f"static_wheel_loads[{i}] = {float(loads[i])!r}: expected a positive load (wheel "
                "pressed on the rail under gravity) [N]"
            )
        weight = float(np.sum(gravity))
        if not weight > 0.0:
            raise ValueError(
                f"gravity_load: total weight {weight!r} N, expected a positive weight "
                "(a vehicle without mass?) [N]"
            )
        if not math.isclose(float(np.sum(loads)), weight, rel_tol=1e-8):
            raise ValueError(
                f"static_wheel_loads: sum {float(np.sum(loads))!r} N, expected the total "
                f"weight sum(gravity_load) = {weight!r} N"
            )
        check = _rigid_support_loads(K, gravity, wheel_dofs)
        if not np.allclose(check, loads, rtol=1e-8, atol=1e-8 * weight):
            raise ValueError(
                f"static_wheel_loads = {loads!r}: expected the static equilibrium on rigid "
                f"support of K and gravity_load, {check!r} [N]"
            )
        carriages = tuple(self.carriages)
        for i, car in enumerate(carriages):
            if not isinstance(car, CarriageInfo):
                raise ValueError(f"carriages[{i}] = {car!r}: expected a CarriageInfo")
            if car.bounce_dof >= n or car.pitch_dof >= n:
                raise ValueError(
                    f"carriages[{i}] ({car.name}): bounce_dof = {car.bounce_dof}, pitch_dof = "
                    f"{car.pitch_dof}, expected indices < n_dof = {n}"
                )
            if any(w >= nw for w in car.wheel_indices):
                raise ValueError(
                    f"carriages[{i}] ({car.name}): wheel_indices = {car.wheel_indices}, "
                    f"expected indices < n_wheels = {nw}"
                )
        if self.coach_length is not None:
            positive("coach_length", self.coach_length, "m")
        object.__setattr__(self, "M", M)
        object.__setattr__(self, "C", C)
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "dof_labels", labels)
        object.__setattr__(self, "wheel_dofs", wheel_dofs)
        object.__setattr__(self, "wheel_offsets", offsets)
        object.__setattr__(self, "wheel_masses", masses)
        object.__setattr__(self, "static_wheel_loads", loads)
        object.__setattr__(self, "gravity_load", gravity)
        object.__setattr__(self, "carriages", carriages)

    @classmethod
    def from_matrices(
        cls,
        name: str,
        M: npt.ArrayLike,
        C: npt.ArrayLike,
        K: npt.ArrayLike,
        dof_labels: Sequence[str],
        wheel_dofs: npt.ArrayLike,
        wheel_offsets: npt.ArrayLike,
        rotational_dofs: Sequence[int] = (),
        carriages: Sequence[CarriageInfo] = (),
        massless_wheels: bool = False,
        coach_length: float | None = None,
        provenance: str = "user-defined vehicle",
    ) -> VehicleModel:
        """Build a :class:`VehicleModel` from its matrices, computing the derived fields.

        ``wheel_masses`` is read from the diagonal of ``M``, ``gravity_load`` is
        ``M @ t · g`` (``t`` = 1 except on ``rotational_dofs``) and ``static_wheel_loads``
        comes from the static equilibrium with the wheel DOFs held on a rigid level support.

        Parameters
        ----------
        name : str
            Display name.
        M, C, K : array_like, shape (n_dof, n_dof)
            Mass [kg], damping [N s/m] and stiffness [N/m] matrices (rotational rows in
            kg m², N s m, N m/rad).
        dof_labels : sequence of str, length n_dof
            DOF labels.
        wheel_dofs : array_like of int, shape (n_wheels,)
            Wheelset bounce DOFs, front to rear.
        wheel_offsets : array_like, shape (n_wheels,)
            Wheelset positions behind the first wheelset [m].
        rotational_dofs : sequence of int, optional
            Indices of the pitch DOFs (no gravity load).
        carriages : sequence of CarriageInfo, optional
            The car bodies.
        massless_wheels : bool, optional
            See :class:`VehicleModel`.
        coach_length : float, optional
            Regular coach length [m].
        provenance : str, optional
            Where the data come from.

        Returns
        -------
        VehicleModel
        """
        Ma = np.array(M, dtype=np.float64)
        Ka = np.array(K, dtype=np.float64)
        if Ma.ndim != 2 or Ma.shape[0] != Ma.shape[1]:
            raise ValueError(f"M: expected a square matrix, got shape {Ma.shape} [kg]")
        n = Ma.shape[0]
        wd = _readonly_index_vector(wheel_dofs, "wheel_dofs", n)
        t = np.ones(n)
        rot = list(rotational_dofs)
        for i, r in enumerate(rot):
            _check_index(f"rotational_dofs[{i}]", r, lowest=0)
            if r >= n:
                raise ValueError(f"rotational_dofs[{i}] = {r!r}: expected an index < {n}")
        t[rot] = 0.0
        gravity = Ma @ t * GRAVITY
        if Ka.shape != Ma.shape:
            raise ValueError(f"K: expected shape {Ma.shape}, got {Ka.shape} [N/m]")
        loads = _rigid_support_loads(Ka, gravity, wd)
        return cls(
            name=name,
            M=Ma,
            C=np.array(C, dtype=np.float64),
            K=Ka,
            dof_labels=tuple(dof_labels),
            wheel_dofs=wd,
            wheel_offsets=np.asarray(wheel_offsets, dtype=np.float64),
            wheel_masses=np.diag(Ma)[wd],
            static_wheel_loads=loads,
            gravity_load=gravity,
            carriages=tuple(carriages),
            massless_wheels=massless_wheels,
            coach_length=coach_length,
            provenance=provenance,
        )

    @property
    def n_dof(self) -> int:
        """Number of DOFs."""
        return int(self.M.shape[0])

    @property
    def n_wheels(self) -> int:
        """Number of wheelsets (contact points)."""
        return int(self.wheel_dofs.size)

    @property
    def total_mass(self) -> float:
        """Total mass: the weight ``sum(gravity_load)`` divided by g [kg]."""
        return float(np.sum(self.gravity_load)) / GRAVITY

    def to_train(self) -> Train:
        """The vehicle as a row of moving forces: the static wheel loads at the wheel offsets.

        Returns
        -------
        Train
            ``positions = wheel_offsets`` [m], ``loads = static_wheel_loads`` [N], so the
            moving-force solver can run the same vehicle.
        """
        return Train(
            name=self.name,
            positions=self.wheel_offsets,
            loads=self.static_wheel_loads,
            coach_length=self.coach_length,
            provenance=f"static wheel loads of the multibody vehicle; {self.provenance}",
        )

    def _contact_matrix(self, contact_stiffness: float | npt.ArrayLike) -> FloatArray:
        kc = np.array(contact_stiffness, dtype=np.float64)
        if kc.ndim == 0:
            kc = np.full(self.n_wheels, float(kc))
        if kc.shape != (self.n_wheels,):
            raise ValueError(
                f"contact_stiffness: expected a scalar or shape ({self.n_wheels},), got "
                f"{kc.shape} [N/m]"
            )
        bad = ~(np.isfinite(kc) & (kc > 0.0))
        if np.any(bad):
            i = int(np.argmax(bad))
            raise ValueError(
                f"contact_stiffness[{i}] = {float(kc[i])!r}: expected a positive number [N/m]"
            )
        Kc = np.zeros((self.n_dof, self.n_dof))
        Kc[self.wheel_dofs, self.wheel_dofs] = kc
        return Kc

    def static_state(self, contact_stiffness: float | npt.ArrayLike) -> FloatArray:
        """Static displacement under gravity on contact springs over a rigid level ground.

        Solves ``(K + Kc) u = gravity_load`` where ``Kc`` adds ``contact_stiffness`` on the
        wheel DOFs.

        Parameters
        ----------
        contact_stiffness : float or array_like, shape (n_wheels,)
            Contact spring stiffness, one value for all wheels or one per wheel [N/m], > 0.

        Returns
        -------
        ndarray, shape (n_dof,)
            Static displacements [m on bounce DOFs, rad on pitch DOFs], positive downward.
        """
        A = self.K + self._contact_matrix(contact_stiffness)
        return np.asarray(scipy.linalg.solve(A, self.gravity_load, assume_a="sym"))

    def modes(self, contact_stiffness: float | npt.ArrayLike | None = None) -> VehicleModes:
        """Undamped natural modes, on clamped wheels or on contact springs.

        Parameters
        ----------
        contact_stiffness : float or array_like, shape (n_wheels,), optional
            ``None`` (default): the wheel DOFs are clamped (rigid wheels on a rigid rail) and
            ``n_dof − n_wheels`` modes result. Otherwise contact springs [N/m] tie each
            wheel DOF to the ground; massless wheel DOFs are then condensed statically.

        Returns
        -------
        VehicleModes
        """
        n = self.n_dof
        if contact_stiffness is None:
            free = np.setdiff1d(np.arange(n), self.wheel_dofs)
            K = self.K
        else:
            K = self.K + self._contact_matrix(contact_stiffness)
            free = (
                np.setdiff1d(np.arange(n), self.wheel_dofs)
                if self.massless_wheels
                else np.arange(n)
            )
        shapes = np.zeros((n, free.size))
        if free.size == 0:
            return VehicleModes(frequencies=np.zeros(0), shapes=shapes)
        Kff = K[np.ix_(free, free)]
        condensed: FloatArray = np.zeros((0, free.size))
        zero: IntArray = np.zeros(0, dtype=np.int64)
        if contact_stiffness is not None and self.massless_wheels:
            zero = self.wheel_dofs
            K0f = K[np.ix_(zero, free)]
            condensed = np.asarray(-np.linalg.solve(K[np.ix_(zero, zero)], K0f), dtype=np.float64)
            Kff = Kff + K0f.T @ condensed
        Mff = self.M[np.ix_(free, free)]
        eigval, vec = scipy.linalg.eigh(0.5 * (Kff + Kff.T), Mff)
        eigval = np.clip(eigval, 0.0, None)
        shapes[free, :] = vec
        if zero.size:
            shapes[zero, :] = condensed @ vec
        return VehicleModes(frequencies=np.sqrt(eigval) / (2.0 * np.pi), shapes=shapes)

    def frequencies(self, contact_stiffness: float | npt.ArrayLike | None = None) -> FloatArray:
        """Undamped natural frequencies [Hz], ascending.

        Parameters
        ----------
        contact_stiffness : float or array_like, shape (n_wheels,), optional
            ``None`` (default) clamps the wheel DOFs; otherwise contact springs [N/m]
            (see :meth:`modes`).

        Returns
        -------
        ndarray, shape (n_modes,)
            ``n_modes = n_dof − n_wheels`` on clamped wheels or with massless wheels,
            ``n_dof`` otherwise [Hz].
        """
        return self.modes(contact_stiffness).frequencies


# =========================================================================== assembly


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
        """Renumber to the module's DOF order and build the model.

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


def _check_index(name: str, value: object, lowest: int) -> None:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < lowest:
        raise ValueError(f"{name} = {value!r}: expected an integer >= {lowest}")


def _readonly_square(values: npt.ArrayLike, name: str, n: int | None = None) -> FloatArray:
    arr = np.array(values, dtype=np.float64, copy=True)
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1] or (n is not None and arr.shape[0] != n):
        want = f"({n}, {n})" if n is not None else "square"
        raise ValueError(f"{name}: expected shape {want}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: expected finite entries")
    arr.setflags(write=False)
    return arr


def _readonly_index_vector(values: npt.ArrayLike, name: str, n: int) -> IntArray:
    raw = np.asarray(values)
    if raw.ndim != 1 or (raw.size and not np.issubdtype(raw.dtype, np.integer)):
        raise ValueError(f"{name} = {values!r}: expected a 1-D array of integer DOF indices")
    arr = np.array(raw, dtype=np.int64, copy=True)
    if np.any(arr < 0) or np.any(arr >= n):
        raise ValueError(f"{name} = {arr!r}: expected indices in [0, {n - 1}]")
    arr.setflags(write=False)
    return arr


def _check_symmetric(name: str, A: FloatArray, unit: str) -> None:
    scale = float(np.max(np.abs(A))) if A.size else 0.0
    asym = float(np.max(np.abs(A - A.T))) if A.size else 0.0
    if asym > 1e-10 * scale:
        i, j = np.unravel_index(int(np.argmax(np.abs(A - A.T))), A.shape)
        raise ValueError(
            f"{name}[{i}, {j}] = {float(A[i, j])!r} != {name}[{j}, {i}] = "
            f"{float(A[j, i])!r}: expected a symmetric matrix [{unit}]"
        )


def _check_positive_semidefinite(name: str, A: FloatArray, what: str, unit: str) -> None:
    eig = np.linalg.eigvalsh(0.5 * (A + A.T))
    scale = float(np.max(np.abs(eig))) if eig.size else 0.0
    if eig.size and eig[0] < -1e-9 * scale:
        raise ValueError(
            f"{name}: smallest eigenvalue {float(eig[0])!r}, expected a positive "
            f"semi-definite matrix ({what}?) [{unit}]"
        )


def _check_positive_definite_mass(M: FloatArray, labels: Sequence[str], dofs: IntArray) -> None:
    diag = np.diag(M)
    bad = ~(diag > 0.0)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ValueError(
            f"M[{int(dofs[i])}, {int(dofs[i])}] = {float(diag[i])!r} "
            f"({labels[int(dofs[i])]}): expected a positive mass or inertia (a vehicle "
            "without mass?) [kg, kg m²]"
        )
    try:
        np.linalg.cholesky(0.5 * (M + M.T))
    except np.linalg.LinAlgError:
        raise ValueError("M: expected a positive definite mass matrix [kg]") from None


def _rigid_support_loads(K: FloatArray, gravity: FloatArray, wheel_dofs: IntArray) -> FloatArray:
    """Wheel loads [N] with the wheel DOFs held at zero: g_w − K_wf K_ff⁻¹ g_f."""
    n = K.shape[0]
    free = np.setdiff1d(np.arange(n), wheel_dofs)
    if free.size == 0:
        return np.asarray(gravity[wheel_dofs], dtype=np.float64)
    Kff = K[np.ix_(free, free)]
    try:
        u = scipy.linalg.solve(Kff, gravity[free], assume_a="sym")
    except (np.linalg.LinAlgError, scipy.linalg.LinAlgError):
        raise ValueError(
            "K: singular once the wheel DOFs are clamped; expected every body to be held by "
            "the suspension (a zero stiffness?) [N/m]"
        ) from None
    return np.asarray(gravity[wheel_dofs] - K[np.ix_(wheel_dofs, free)] @ u)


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


# =========================================================================== HSLM-A data


@dataclass(frozen=True)
class ReportTable21:
    """Table 2.1 of the report: the HSLM vehicle properties given for A1 and A10.

    Pairs are ``(A1, A10)``. Arvidsson & Andersson (2017), KTH TRITA-BKN Report 165, §2.1.

    Parameters
    ----------
    numbers : tuple of int
        The HSLM-A numbers of the two columns. Default (1, 10).
    D : tuple of float
        Coach length D of those trains [m] (EN 1991-2 Table 6.3). Default (18, 27).
    P : tuple of float
        Axle load P of those trains [N] (EN 1991-2 Table 6.3). Default (170e3, 210e3).
    mc_central, mc_side, mc_power : tuple of float
        Car-body masses [kg]. Defaults (27 160, 35 310), (40 740, 52 970), (54 320, 70 630).
    Ic_central, Ic_side, Ic_power : tuple of float
        Car-body pitch inertias [kg m²]. Defaults (0.91e6, 2.49e6), (1.02e6, 3.06e6),
        (1.33e6, 1.72e6).
    mb : float
        Bogie mass, all car types [kg]. Default 3500.
    Ib : float
        Bogie pitch inertia, central and side cars [kg m²]. Default 1240.
    Ib_power : float
        Bogie pitch inertia, power cars [kg m²]. Default 2700.
    mw : float
        Wheelset mass [kg]. Default 2000.
    kp : tuple of float
        Primary stiffness per wheelset [N/m] (see :class:`CarProperties`).
        Default (1.4e6, 1.3e6).
    source : str
        Provenance string.
    """

    numbers: tuple[int, int] = (1, 10)
    D: tuple[float, float] = (18.0, 27.0)
    P: tuple[float, float] = (170e3, 210e3)
    mc_central: tuple[float, float] = (27160.0, 35310.0)
    mc_side: tuple[float, float] = (40740.0, 52970.0)
    mc_power: tuple[float, float] = (54320.0, 70630.0)
    Ic_central: tuple[float, float] = (0.91e6, 2.49e6)
    Ic_side: tuple[float, float] = (1.02e6, 3.06e6)
    Ic_power: tuple[float, float] = (1.33e6, 1.72e6)
    mb: float = 3500.0
    Ib: float = 1240.0
    Ib_power: float = 2700.0
    mw: float = 2000.0
    kp: tuple[float, float] = (1.4e6, 1.3e6)
    source: str = _FROM_TABLE

    def __post_init__(self) -> None:
        if self.numbers[0] == self.numbers[1]:
            raise ValueError(f"numbers = {self.numbers!r}: expected two different trains")
        if self.D[0] == self.D[1]:
            raise ValueError(f"D = {self.D!r}: expected two different coach lengths [m]")
        for fname, unit in (
            ("D", "m"),
            ("P", "N"),
            ("mc_central", "kg"),
            ("mc_side", "kg"),
            ("mc_power", "kg"),
            ("Ic_central", "kg m²"),
            ("Ic_side", "kg m²"),
            ("Ic_power", "kg m²"),
            ("kp", "N/m"),
        ):
            pair = getattr(self, fname)
            if len(pair) != 2:
                raise ValueError(f"{fname} = {pair!r}: expected a pair (A1, A10) [{unit}]")
            positive(f"{fname}[0]", pair[0], unit)
            positive(f"{fname}[1]", pair[1], unit)
        positive("mb", self.mb, "kg")
        positive("Ib", self.Ib, "kg m²")
        positive("Ib_power", self.Ib_power, "kg m²")
        positive("mw", self.mw, "kg")


REPORT_TABLE_2_1 = ReportTable21()
"""Table 2.1 of the report (A1 and A10 columns). Pass a modified copy
(``dataclasses.replace``) to :func:`hslm_vehicle_properties` to override."""


DAMPING_DEFINITIONS: tuple[str, ...] = ("element", "modal")
"""The allowed values of :attr:`HSLMVehicleRules.damping_definition`."""


@dataclass(frozen=True)
class HSLMVehicleRules:
    """The rules that turn Table 2.1 into properties for every HSLM-A train.

    Targets quoted from the text of report §2.1; rules derived by ttbi (see
    ``docs/vehicles.md``).

    Parameters
    ----------
    body_bounce_frequency : float
        Car-body bounce target [Hz] (report §2.1: 0.7 Hz); sets ks. Default 0.7.
    zeta_primary : float
        Primary damping ratio [-] (report §2.1: 20 %). Default 0.20.
    zeta_secondary : float
        Secondary damping ratio [-] (report §2.1: 15 %). Default 0.15.
    damping_definition : str
        How the two ratios become dashpots (docs/vehicles.md, "Damping definition"):
        ``"element"`` (default): each suspension stage as a single oscillator on its own,
        ``cp = 2 ζp √(kp·mb/2)``, ``cs = 2 ζs √(ks·m1)``; ``"modal"``: cp and cs tuned so
        that the damped uniform-bounce modes of the train on clamped wheels have the ratios
        −Re λ/|λ| = ζs (car-body bounce) and ζp (bogie bounce). The report's pair 20 % /
        15 % is not reachable as modal ratios with non-negative dashpots (the secondary
        damper that gives the body 15 % alone gives the bogie 26–42 %), so ``"modal"``
        with the report's values raises ``ValueError``.
    side_mass_factor : float
        mc_side / mc_central [-] (derived by ttbi from Table 2.1). Default 1.5.
    power_mass_factor : float
        mc_power / mc_central [-] (derived by ttbi from Table 2.1). Default 2.0.
    kcc : float
        Vertical coupling stiffness between adjacent car-body ends at an articulation [N/m]
        (report: kcc ≫ ks; value chosen by ttbi). Default 1e8.
    bogie_reference_wheelbase : float
        Wheelbase of the bogies that Table 2.1's trailer Ib belongs to [m] (A1 and A10,
        d = 2 m). Default 2.0.
    scale_bogie_inertia : bool
        True (default): trailer Ib = Table Ib · (d / bogie_reference_wheelbase)², the
        rigid-rectangle formula with a length proportional to the wheelbase d, so trains
        with d ≠ 2 m keep the 7–8 Hz bogie pitch; False: Table Ib for every train.
    """

    body_bounce_frequency: float = 0.7
    zeta_primary: float = 0.20
    zeta_secondary: float = 0.15
    damping_definition: str = "element"
    side_mass_factor: float = 1.5
    power_mass_factor: float = 2.0
    kcc: float = 1e8
    bogie_reference_wheelbase: float = 2.0
    scale_bogie_inertia: bool = True

    def __post_init__(self) -> None:
        positive("body_bounce_frequency", self.body_bounce_frequency, "Hz")
        in_range("zeta_primary", self.zeta_primary, 0.0, 1.0, "-")
        in_range("zeta_secondary", self.zeta_secondary, 0.0, 1.0, "-")
        if self.damping_definition not in DAMPING_DEFINITIONS:
            raise ValueError(
                f"damping_definition = {self.damping_definition!r}: expected one of "
                f"{DAMPING_DEFINITIONS!r}"
            )
        positive("side_mass_factor", self.side_mass_factor, "-")
        positive("power_mass_factor", self.power_mass_factor, "-")
        positive("kcc", self.kcc, "N/m")
        positive("bogie_reference_wheelbase", self.bogie_reference_wheelbase, "m")


HSLM_VEHICLE_RULES = HSLMVehicleRules()
"""The default derivation rules of :func:`hslm_vehicle_properties`."""


@dataclass(frozen=True)
class HSLMVehicleProperties:
    """Properties of the three car types of one HSLM-A train, with their provenance.

    Parameters
    ----------
    central : CarProperties
        Central (intermediate) articulated carriage; its ks, cs are per Jacobs bogie.
    side : CarProperties
        Side (end) carriage: conventional bogie at the outer end, Jacobs bogie inside.
    power : CarProperties
        Leading/trailing power car (conventional, two bogies).
    kcc : float
        Vertical coupling stiffness between car-body ends at each Jacobs bogie [N/m].
    side_cg_fraction : float
        Position of the side car's centre of mass behind its outer bogie centre, as a
        fraction of the distance from the outer bogie centre to the Jacobs bogie centre
        [-], in (0, 1).
    provenance : Mapping[str, str]
        Field name (``"mc"``, ``"Ic"``, ``"mb"``, ``"Ib"``, ``"mw"``, ``"kp"``, ``"cp"``,
        ``"ks"``, ``"cs"``, ``"kcc"``, ``"side_cg_fraction"``) → where the value comes from.
    """

    central: CarProperties
    side: CarProperties
    power: CarProperties
    kcc: float
    side_cg_fraction: float
    provenance: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for fname in ("central", "side", "power"):
            if not isinstance(getattr(self, fname), CarProperties):
                raise ValueError(f"{fname} = {getattr(self, fname)!r}: expected CarProperties")
        positive("kcc", self.kcc, "N/m")
        positive("side_cg_fraction", self.side_cg_fraction, "-")
        if not self.side_cg_fraction < 1.0:
            raise ValueError(
                f"side_cg_fraction = {self.side_cg_fraction!r}: expected a number in (0, 1) [-]"
            )
        object.__setattr__(self, "provenance", MappingProxyType(dict(self.provenance)))


def _derived_central_mass(P: float, report: ReportTable21) -> float:
    """mc_central = 2 (P/g − mw) − mb: the mass that gives axle load P at a Jacobs bogie."""
    return 2.0 * (P / GRAVITY - report.mw) - report.mb


def _secondary_stiffness(f: float, m_body: float, mb: float, kp: float) -> float:
    """ks per bogie whose bounce quarter-model has its lower frequency at f [Hz].

    Two masses on clamped wheels: m_body (car-body mass per bogie) on ks over mb on 2·kp.
    The lower root of det(K − ω²M) = 0 is ω when ks = ω² m_body (k2 − ω² mb) /
    (k2 − ω² (m_body + mb)), k2 = 2 kp.
    """
    w2 = (2.0 * math.pi * f) ** 2
    k2 = 2.0 * kp
    den = k2 - w2 * (m_body + mb)
    if not den > 0.0:
        raise ValueError(
            f"kp = {kp!r}: the primary suspension is too soft for a car-body bounce of "
            f"{f!r} Hz (expected 2 kp > (2π f)² (m_body + mb)) [N/m]"
        )
    return w2 * m_body * (k2 - w2 * mb) / den


def bounce_damping_ratios(
    m_body: float, mb: float, kp: float, ks: float, cp: float, cs: float
) -> tuple[float, float]:
    """Damping ratios (car-body bounce, bogie bounce) of the uniform-bounce subsystem [-].

    The two-mass model "m_body on ks, cs over mb on 2 kp, 2 cp" on clamped wheels; in an
    HSLM-A train built by the rules every body bounces on this subsystem when the whole
    train bounces uniformly, so its two damped modes are exact modes of the train. Ratios
    ``−Re λ / |λ|`` of its state-space eigenvalues ``λ``, ordered by ``|λ|``.

    Parameters
    ----------
    m_body : float
        Car-body mass per bogie [kg].
    mb : float
        Bogie mass [kg].
    kp, cp : float
        Primary stiffness [N/m] and damping [N s/m] per wheelset.
    ks, cs : float
        Secondary stiffness [N/m] and damping [N s/m] per bogie.
    """
    M = np.array([m_body, mb])
    K = np.array([[ks, -ks], [-ks, ks + 2.0 * kp]])
    C = np.array([[cs, -cs], [-cs, cs + 2.0 * cp]])
    A = np.zeros((4, 4))
    A[:2, 2:] = np.eye(2)
    A[2:, :2] = -K / M[:, None]
    A[2:, 2:] = -C / M[:, None]
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0.0]
    if lam.size != 2:
        # an overdamped pair: no oscillating mode to give a ratio to
        return (math.inf, math.inf)
    lam = lam[np.argsort(np.abs(lam))]
    z = -lam.real / np.abs(lam)
    return float(z[0]), float(z[1])


def _modal_suspension_damping(
    m_body: float, mb: float, kp: float, ks: float, zeta_body: float, zeta_bogie: float
) -> tuple[float, float]:
    """(cp, cs) [N s/m] that give :func:`bounce_damping_ratios` = (zeta_body, zeta_bogie).

    Solved with ``scipy.optimize.least_squares`` on cp, cs ≥ 0 from the element values;
    raises ``ValueError`` when the pair is not reachable with non-negative dashpots.
    """
    scale_p = 2.0 * math.sqrt(kp * mb / 2.0)
    scale_s = 2.0 * math.sqrt(ks * m_body)
    target = np.array([zeta_body, zeta_bogie])

    def residual(x: FloatArray) -> FloatArray:
        z = bounce_damping_ratios(m_body, mb, kp, ks, x[0] * scale_p, x[1] * scale_s)
        return np.minimum(np.asarray(z), 10.0) - target

    sol = scipy.optimize.least_squares(
        residual,
        x0=np.array([max(zeta_bogie, 1e-3), max(zeta_body, 1e-3)]),
        bounds=(0.0, np.inf),
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
    )
    if np.max(np.abs(sol.fun)) > 1e-9:
        # with cp = 0 the bogie ratio is the smallest the body target allows
        z_min = _bogie_ratio_without_primary_damping(m_body, mb, kp, ks, zeta_body)
        raise ValueError(
            f"zeta_primary = {zeta_bogie!r}: with damping_definition = 'modal' and "
            f"zeta_secondary = {zeta_body!r}, the bogie bounce ratio cannot be below "
            f"{z_min:.3f} with non-negative dampers (the secondary damper that gives the "
            "car body its ratio already damps the bogie); expected a reachable pair, or "
            "damping_definition = 'element' [-]"
        )
    return float(sol.x[0] * scale_p), float(sol.x[1] * scale_s)


def _bogie_ratio_without_primary_damping(
    m_body: float, mb: float, kp: float, ks: float, zeta_body: float
) -> float:
    """Bogie-bounce ratio [-] when cs alone gives the car-body bounce ``zeta_body``."""
    scale_s = 2.0 * math.sqrt(ks * m_body)

    def body(x: float) -> float:
        return bounce_damping_ratios(m_body, mb, kp, ks, 0.0, x * scale_s)[0] - zeta_body

    # the body ratio grows with cs from 0 up to a maximum; search its rising branch
    xs = np.linspace(0.0, 4.0, 401)
    vals = np.array([body(float(x)) for x in xs])
    above = np.nonzero(vals >= 0.0)[0]
    if len(above) == 0 or above[0] == 0:
        return math.nan
    x = scipy.optimize.brentq(body, xs[above[0] - 1], xs[above[0]], xtol=1e-14)
    return bounce_damping_ratios(m_body, mb, kp, ks, 0.0, x * scale_s)[1]


def hslm_vehicle_properties(
    number: int,
    table: Mapping[int, HSLMAParameters] = HSLM_A_TABLE,
    report: ReportTable21 = REPORT_TABLE_2_1,
    rules: HSLMVehicleRules = HSLM_VEHICLE_RULES,
) -> HSLMVehicleProperties:
    """Vehicle properties of HSLM-A ``number`` from Table 2.1 of the report and ttbi's rules.

    Rules (all "derived by ttbi" except where Table 2.1 or the report's text is cited):

    * mc_central = 2 (P/g − mw) − mb (Jacobs axle load = P); mc_side =
      ``side_mass_factor``·mc_central; mc_power = ``power_mass_factor``·mc_central.
    * Ic = mc L²/12 with an equivalent length L linear in the coach length D through the
      lengths that reproduce Table 2.1's Ic at A1 and A10 (with the derived masses), per car
      type.
    * mb, mw, power-car Ib: Table 2.1. Trailer Ib: Table 2.1 × (d / 2 m)² (see
      :class:`HSLMVehicleRules`).
    * kp linear in the train number between Table 2.1's A1 and A10 values.
    * ks per bogie such that the two-mass bounce model "m1 on ks over mb on 2 kp" (wheels
      clamped) has its lower frequency at the target f = ω/2π:
      ks = ω² m1 (2 kp − ω² mb) / (2 kp − ω² (m1 + mb)), with the car-body mass per bogie
      m1 = mc/2 (power), mc/1.5 (side: one full bogie plus half a Jacobs bogie), mc/1
      (central: two halves of Jacobs bogies).
    * ``damping_definition = "element"``: cp = 2 ζp √(kp·mb/2) (bogie mass per
      wheelset); cs = 2 ζs √(ks·m1). ``"modal"``: cp, cs such that
      :func:`bounce_damping_ratios` (the uniform-bounce modes) gives ζs and ζp.
    * side_cg_fraction = 1/3: the side car puts twice the weight on its outer bogie as on
      its Jacobs bogie, as one full bogie against half a Jacobs bogie.

    Parameters
    ----------
    number : int
        HSLM-A number, a key of ``table``.
    table : Mapping[int, HSLMAParameters], optional
        EN 1991-2 Table 6.3 data (P, D, d); default :data:`solver.model.trains.HSLM_A_TABLE`.
    report : ReportTable21, optional
        Table 2.1 data; default :data:`REPORT_TABLE_2_1`.
    rules : HSLMVehicleRules, optional
        Derivation rules; default :data:`HSLM_VEHICLE_RULES`.

    Returns
    -------
    HSLMVehicleProperties
    """
    if isinstance(number, bool) or not isinstance(number, int) or number not in table:
        raise ValueError(f"number = {number!r}: expected one of {sorted(table)} [-]")
    p = table[number]
    anchors = report.numbers
    is_anchor = number in anchors and math.isclose(p.D, report.D[anchors.index(number)])
    factors = {"central": 1.0, "side": rules.side_mass_factor, "power": rules.power_mass_factor}
    supports = {"central": 1.0, "side": 1.5, "power": 2.0}
    inertia_pairs = {
        "central": report.Ic_central,
        "side": report.Ic_side,
        "power": report.Ic_power,
    }
    mcc = _derived_central_mass(p.P, report)
    if not mcc > 0.0:
        raise ValueError(
            f"P = {p.P!r}: gives a central car-body mass 2 (P/g − mw) − mb = {mcc!r} kg, "
            "expected a positive mass (a vehicle without mass) [N]"
        )
    anchor_mcc = [_derived_central_mass(P, report) for P in report.P]
    s = (p.D - report.D[0]) / (report.D[1] - report.D[0])
    t = (number - anchors[0]) / (anchors[1] - anchors[0])
    kp = report.kp[0] + t * (report.kp[1] - report.kp[0])
    positive("kp (interpolated)", kp, "N/m")
    cp_element = 2.0 * rules.zeta_primary * math.sqrt(kp * report.mb / 2.0)
    Ib_trailer = report.Ib * (
        (p.d / rules.bogie_reference_wheelbase) ** 2 if rules.scale_bogie_inertia else 1.0
    )
    cars: dict[str, CarProperties] = {}
    for kind, factor in factors.items():
        mc = factor * mcc
        lengths = [
            math.sqrt(12.0 * inertia_pairs[kind][i] / (factor * anchor_mcc[i])) for i in (0, 1)
        ]
        L = lengths[0] + s * (lengths[1] - lengths[0])
        positive(f"equivalent length of the {kind} car body (interpolated)", L, "m")
        m1 = mc / supports[kind]
        ks = _secondary_stiffness(rules.body_bounce_frequency, m1, report.mb, kp)
        if rules.damping_definition == "modal":
            cp, cs = _modal_suspension_damping(
                m1, report.mb, kp, ks, rules.zeta_secondary, rules.zeta_primary
            )
        else:
            cp, cs = cp_element, 2.0 * rules.zeta_secondary * math.sqrt(ks * m1)
        cars[kind] = CarProperties(
            mc=mc,
            Ic=mc * L * L / 12.0,
            mb=report.mb,
            Ib=report.Ib_power if kind == "power" else Ib_trailer,
            mw=report.mw,
            kp=kp,
            cp=cp,
            ks=ks,
            cs=cs,
        )
    anchor = f"{_FROM_TABLE}, A{number}; reproduced exactly by the rule " if is_anchor else ""
    provenance = {
        "mc": (
            f"{_DERIVED}: mc_central = 2 (P/g − mw) − mb with P = {p.P:g} N (report §2.1: "
            "car-body mass adjusted to the axle load), mc_side = "
            f"{rules.side_mass_factor:g} mc_central, mc_power = {rules.power_mass_factor:g} "
            "mc_central; reproduces Table 2.1 at A1 and A10 within 0.02 %"
        ),
        "Ic": (
            f"{anchor}{_DERIVED}: Ic = mc L²/12 (rigid rectangle, report §2.1), L linear in "
            "D between the A1 and A10 lengths of Table 2.1"
        ),
        "mb": _FROM_TABLE,
        "Ib": (
            f"{_FROM_TABLE} (power cars; trailers at d = {rules.bogie_reference_wheelbase:g} "
            "m)"
            + (
                f"; trailers {_DERIVED}: Ib·(d/{rules.bogie_reference_wheelbase:g} m)² with "
                f"d = {p.d:g} m"
                if rules.scale_bogie_inertia and p.d != rules.bogie_reference_wheelbase
                else ""
            )
        ),
        "mw": _FROM_TABLE,
        "kp": (
            f"{anchor}{_DERIVED}: per wheelset, linear in the train number between Table "
            "2.1's A1 and A10"
        ),
        "ks": (
            f"{_DERIVED}: per bogie, car-body bounce {rules.body_bounce_frequency:g} Hz "
            f"({_FROM_TEXT}) of m1 on ks over mb on 2 kp; m1 = mc/2, mc/1.5, mc (power, "
            "side, central)"
        ),
        "cp": (
            f"{_DERIVED}: 2 ζp √(kp mb/2), ζp = {rules.zeta_primary:g} ({_FROM_TEXT})"
            if rules.damping_definition == "element"
            else f"{_DERIVED}: bogie-bounce modal ratio ζp = {rules.zeta_primary:g} "
            f"({_FROM_TEXT}) of the uniform-bounce modes on clamped wheels"
        ),
        "cs": (
            f"{_DERIVED}: 2 ζs √(ks m1), ζs = {rules.zeta_secondary:g} ({_FROM_TEXT})"
            if rules.damping_definition == "element"
            else f"{_DERIVED}: car-body-bounce modal ratio ζs = {rules.zeta_secondary:g} "
            f"({_FROM_TEXT}) of the uniform-bounce modes on clamped wheels"
        ),
        "kcc": f"{_DERIVED}: kcc ≫ ks (report Figure 2.2), value {rules.kcc:g} N/m",
        "side_cg_fraction": (
            f"{_DERIVED}: outer bogie carries twice the Jacobs share of the side car body, so "
            "every axle carries P"
        ),
    }
    return HSLMVehicleProperties(
        central=cars["central"],
        side=cars["side"],
        power=cars["power"],
        kcc=rules.kcc,
        side_cg_fraction=0.5 / 1.5,
        provenance=provenance,
    )


HSLM_VEHICLE_TABLE: Mapping[int, HSLMVehicleProperties] = MappingProxyType(
    {n: hslm_vehicle_properties(n) for n in sorted(HSLM_A_TABLE)}
)
"""HSLM-A number → :class:`HSLMVehicleProperties` from :data:`REPORT_TABLE_2_1` and
:data:`HSLM_VEHICLE_RULES`. Read-only; pass ``properties=`` to :func:`hslm_a_vehicle` (e.g.
``dataclasses.replace`` of an entry) to override."""


# =========================================================================== HSLM-A train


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
    if isinstance(number, bool) or not isinstance(number, int) or number not in table:
        raise ValueError(f"number = {number!r}: expected one of {sorted(table)} [-]")
    props = hslm_vehicle_properties(number, table) if properties is None else properties
    if not isinstance(props, HSLMVehicleProperties):
        raise ValueError(f"properties = {props!r}: expected HSLMVehicleProperties")
    p = table[number]
    N = p.N
    D = Fraction(p.D)
    d = Fraction(p.d)
    cen, side, pw = props.central, props.side, props.power
    f = props.side_cg_fraction
    asm = _Assembly()
    infos: list[CarriageInfo] = []

    power_length = float(_POWER_BOGIE_DISTANCE + _POWER_WHEELBASE + 2 * _HALF_COUPLING)

    def power_car(name: str, x_first: Fraction) -> None:
        info = _conventional_car(
            asm,
            pw,
            name,
            "power",
            float(x_first),
            float(_POWER_BOGIE_DISTANCE),
            float(_POWER_WHEELBASE),
            power_length,
        )
        infos.append(info)

    def jacobs(k: int, x: Fraction) -> tuple[_Body, list[int]]:
        return _bogie(
            asm, f"jacobs-{k}", cen.mb, cen.Ib, cen.mw, cen.kp, cen.cp, float(x), float(d)
        )

    def body_end_on_jacobs(body: _Body, props_car: CarProperties, jac: _Body, x: float) -> None:
        asm.connect(0.5 * props_car.ks, 0.5 * props_car.cs, asm.at(body, x), asm.at(jac, x))

    power_car("power-1", Fraction(0))
    c0 = _POWER_BOGIE_DISTANCE + _POWER_WHEELBASE + _HALF_COUPLING  # front coupling point
    bogie_span = D - _HALF_COUPLING - d / 2  # side car: outer bogie centre → Jacobs centre
    jac_x = [c0 + k * D for k in range(N + 2)]  # index k = 1..N+1 used

    # leading side car: outer bogie, then Jacobs 1
    x_outer = c0 + _HALF_COUPLING + d / 2
    x_cg = x_outer + Fraction(f) * bogie_span
    asm.new_block()
    body = asm.body("side-1.body", side.mc, side.Ic, float(x_cg))
    first = len(asm.wheel_dofs)
    bogie, _ = _bogie(
        asm, "side-1.bogie-1", side.mb, side.Ib, side.mw, side.kp, side.cp, float(x_outer), float(d)
    )
    asm.connect(side.ks, side.cs, asm.at(body, float(x_outer)), asm.at(bogie, float(x_outer)))
    jac, _ = jacobs(1, jac_x[1])
    body_end_on_jacobs(body, side, jac, float(jac_x[1]))
    infos.append(
        CarriageInfo(
            "side-1",
            "side",
            body.bounce,
            body.pitch,
            float(D),
            float(x_cg),
            (float(x_cg - c0), float(jac_x[1] - x_cg)),
            tuple(range(first, first + 4)),
        )
    )
    prev_body, prev_jac = body, jac

    for k in range(1, N + 1):
        x_c = c0 + (k + Fraction(1, 2)) * D
        asm.new_block()
        body = asm.body(f"central-{k}.body", cen.mc, cen.Ic, float(x_c))
        xj = float(jac_x[k])
        body_end_on_jacobs(body, cen, prev_jac, xj)
        asm.connect(props.kcc, 0.0, asm.at(prev_body, xj), asm.at(body, xj))
        w_front = len(asm.wheel_dofs) - 2
        jac, _ = jacobs(k + 1, jac_x[k + 1])
        body_end_on_jacobs(body, cen, jac, float(jac_x[k + 1]))
        infos.append(
            CarriageInfo(
                f"central-{k}",
                "central",
                body.bounce,
                body.pitch,
                float(D),
                float(x_c),
                (float(D / 2), float(D / 2)),
                (w_front, w_front + 1, w_front + 2, w_front + 3),
            )
        )
        prev_body, prev_jac = body, jac

    # trailing side car: Jacobs N+1 (already built), then its outer bogie
    c1 = c0 + (N + 2) * D  # rear coupling point
    x_outer = c1 - _HALF_COUPLING - d / 2
    x_cg = x_outer - Fraction(f) * bogie_span
    xj = float(jac_x[N + 1])
    asm.new_block()
    body = asm.body("side-2.body", side.mc, side.Ic, float(x_cg))
    body_end_on_jacobs(body, side, prev_jac, xj)
    asm.connect(props.kcc, 0.0, asm.at(prev_body, xj), asm.at(body, xj))
    w_front = len(asm.wheel_dofs) - 2
    bogie, _ = _bogie(
        asm, "side-2.bogie-1", side.mb, side.Ib, side.mw, side.kp, side.cp, float(x_outer), float(d)
    )
    asm.connect(side.ks, side.cs, asm.at(body, float(x_outer)), asm.at(bogie, float(x_outer)))
    infos.append(
        CarriageInfo(
            "side-2",
            "side",
            body.bounce,
            body.pitch,
            float(D),
            float(x_cg),
            (float(x_cg - jac_x[N + 1]), float(c1 - x_cg)),
            (w_front, w_front + 1, w_front + 2, w_front + 3),
        )
    )
    power_car("power-2", c1 + _HALF_COUPLING)
    model = asm.build(
        f"HSLM-A{number} multibody",
        infos,
        coach_length=float(D),
        provenance=(
            f"HSLM-A{number}: layout EN 1991-2 Table 6.3 (eurocode-facts §1.2); masses and "
            f"suspensions {_FROM_TABLE} and rules derived by ttbi (docs/vehicles.md)"
        ),
    )
    logger.debug("built %s: %d DOFs, %d wheelsets", model.name, model.n_dof, model.n_wheels)
    return model
