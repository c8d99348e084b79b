"""The vehicle model: matrices, wheelsets, carriages and static loads of a 2-D vehicle.

This module owns :class:`VehicleModel` (M, C, K, DOF labels, wheelsets and static wheel
loads, with the checks that keep them consistent), :class:`CarriageInfo` (where a car body
sits in the model), :class:`VehicleModes` and the model's own analyses: static equilibrium
on rigid support or on contact springs, and the undamped modes. The sign and numbering
conventions are those of the package, :mod:`solver.interaction.vehicle`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import scipy.linalg

from solver._validate import non_negative, positive, readonly_vector
from solver.model.trains import Train
from solver.units import GRAVITY

__all__ = ["CARRIAGE_KINDS", "CarriageInfo", "VehicleModel", "VehicleModes"]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

CARRIAGE_KINDS: tuple[str, ...] = ("power", "side", "central", "conventional", "simple")
"""The allowed values of :attr:`CarriageInfo.kind`."""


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
    the package: z positive downward, pitch positive front down, x backwards from the first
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
        One label per DOF (see the package notes).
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
        M, C, K = _checked_matrices(self.M, self.C, self.K)
        n = M.shape[0]
        labels = _checked_labels(self.dof_labels, n)
        wheel_dofs = _checked_wheel_dofs(self.wheel_dofs, n)
        nw = wheel_dofs.size
        offsets, masses, loads, gravity = _checked_vectors(
            self.wheel_offsets, self.wheel_masses, self.static_wheel_loads, self.gravity_load, nw, n
        )
        _check_wheel_order(offsets)
        _check_matrix_properties(M, C, K)
        _check_masses(M, labels, wheel_dofs, masses, self.massless_wheels)
        _check_static_loads(K, gravity, wheel_dofs, loads)
        carriages = _checked_carriages(self.carriages, n, nw)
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


# =========================================================================== checks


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


# ------------------------------------------------------------- the fields of VehicleModel
# The checks of VehicleModel.__post_init__, in the order it runs them (the first failing
# check names the field in its ValueError).


def _checked_matrices(
    M: npt.ArrayLike, C: npt.ArrayLike, K: npt.ArrayLike
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Read-only copies of M, C and K: finite, square, of one size n_dof >= 1."""
    Mr = _readonly_square(M, "M")
    n = Mr.shape[0]
    if n == 0:
        raise ValueError("M: expected at least one DOF, got a 0 x 0 matrix [kg]")
    return Mr, _readonly_square(C, "C", n), _readonly_square(K, "K", n)


def _checked_labels(dof_labels: Sequence[str], n: int) -> tuple[str, ...]:
    """The DOF labels as a tuple of ``n`` non-empty strings."""
    labels = tuple(dof_labels)
    if len(labels) != n or not all(isinstance(s, str) and s for s in labels):
        raise ValueError(
            f"dof_labels: expected {n} non-empty strings (one per DOF), got {len(labels)}"
        )
    return labels


def _checked_wheel_dofs(wheel_dofs: npt.ArrayLike, n: int) -> IntArray:
    """The wheelset DOFs: at least one, distinct indices into the ``n`` DOFs."""
    dofs = _readonly_index_vector(wheel_dofs, "wheel_dofs", n)
    nw = dofs.size
    if nw == 0:
        raise ValueError("wheel_dofs: expected at least one wheelset, got none")
    if np.unique(dofs).size != nw:
        raise ValueError(f"wheel_dofs = {dofs!r}: expected distinct DOF indices")
    return dofs


def _checked_vectors(
    wheel_offsets: npt.ArrayLike,
    wheel_masses: npt.ArrayLike,
    static_wheel_loads: npt.ArrayLike,
    gravity_load: npt.ArrayLike,
    nw: int,
    n: int,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Read-only, finite wheel vectors (``nw`` entries) and gravity load (``n`` entries)."""
    offsets = readonly_vector(wheel_offsets, "wheel_offsets")
    masses = readonly_vector(wheel_masses, "wheel_masses")
    loads = readonly_vector(static_wheel_loads, "static_wheel_loads")
    gravity = readonly_vector(gravity_load, "gravity_load")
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
    return offsets, masses, loads, gravity


def _check_wheel_order(offsets: FloatArray) -> None:
    """The first wheelset at offset 0, the others front to rear (non-decreasing) [m]."""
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


def _check_matrix_properties(M: FloatArray, C: FloatArray, K: FloatArray) -> None:
    """M, C, K symmetric; K and C positive semi-definite."""
    _check_symmetric("M", M, "kg")
    _check_symmetric("C", C, "N s/m")
    _check_symmetric("K", K, "N/m")
    _check_positive_semidefinite("K", K, "a negative stiffness", "N/m")
    _check_positive_semidefinite("C", C, "a negative damping", "N s/m")


def _check_masses(
    M: FloatArray,
    labels: Sequence[str],
    wheel_dofs: IntArray,
    masses: FloatArray,
    massless_wheels: bool,
) -> None:
    """Wheel masses = diag(M) at the wheel DOFs; M positive definite (on the massive DOFs).

    With ``massless_wheels`` the wheel masses and the wheel rows of M must be zero and M
    positive definite on the other DOFs; otherwise every wheel mass must be positive and M
    positive definite.
    """
    n = M.shape[0]
    diag = np.diag(M)
    if not np.allclose(diag[wheel_dofs], masses, rtol=1e-12, atol=0.0):
        raise ValueError(
            f"wheel_masses = {masses!r}: expected the diagonal of M at wheel_dofs, "
            f"{diag[wheel_dofs]!r} [kg]"
        )
    if massless_wheels:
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


def _check_static_loads(
    K: FloatArray, gravity: FloatArray, wheel_dofs: IntArray, loads: FloatArray
) -> None:
    """Static wheel loads positive, summing to the weight, in equilibrium on rigid support [N]."""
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


def _checked_carriages(
    carriages: Sequence[CarriageInfo], n: int, nw: int
) -> tuple[CarriageInfo, ...]:
    """The carriages as a tuple, each a CarriageInfo whose indices fit the model."""
    cars = tuple(carriages)
    for i, car in enumerate(cars):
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
    return cars
