"""Moving-force modal analysis: many trains over many speeds, fast and exact per mode.

Each axle is a constant vertical force moving at speed ``v``. Mode ``j`` obeys

    q_j'' + 2 zeta_j omega_j q_j' + omega_j² q_j = F_j(t),  F_j(t) = sum_k P_k phi_j(v t - a_k)

The modal force and its rate of change are sampled at front-axle positions ``s_n = n dx``:
functions of position only, so one table serves every speed of a speed band. Between samples
the load is the cubic Hermite interpolant of those values, and the response of a damped mode
to a cubic load has an exact one-step recurrence (:func:`hold_matrices`). The compiled loop
(:mod:`solver.moving_force._kernel`) runs that recurrence for every train and speed and keeps only
the maxima at the deck points.

The deck displacement is ``sum_j phi_j(x) q_j`` plus, by default, the static residual of the
truncated modes (mode-acceleration method), so that displacements converge with few modes;
the deck acceleration is ``sum_j phi_j(x) q_j''`` over the retained modes, as the Eurocode
asks (modes up to the cut-off frequency). Maxima over time are taken on the samples and
refined by a bounded parabolic fit through the three samples around the peak.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike, NDArray

from solver.limits import MAX_LOAD_STEPS, MAX_TABLE_ENTRIES, WorkLimitError
from solver.model.bridge import Bridge
from solver.model.trains import Train
from solver.moving_force._kernel import envelope_band, hold_coefficients
from solver.moving_force._train_load import (
    front_positions_count,
    loaded_fields_into,
)
from solver.moving_force.forces import ForceOutputs, element_fields, force_outputs
from solver.moving_force.modal import ModalBasis

__all__ = [
    "Envelopes",
    "MovingForceSolver",
    "PassageHistory",
    "SweepResult",
    "SweepSettings",
    "deck_points",
    "hold_matrices",
    "resonance_refinement_speeds",
    "sweep",
]


FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

log = logging.getLogger(__name__)

ProgressCallback = Callable[[int, int], None]
"""Called as ``progress(done, total)`` with the number of passages computed so far."""


@dataclass(frozen=True)
class SweepSettings:
    """Numerical settings of the moving-force sweep.

    Parameters
    ----------
    samples_per_period : float
        Time samples per period of the highest retained mode, at every speed [-].
    speed_band_ratio : float
        Speeds within this ratio share one spatial load step (one modal-load table) [-].
    max_tail_periods : float
        Longest free vibration followed after the last axle has left, in periods of mode 1;
        the tail normally ends earlier, as soon as the decaying modal amplitudes cannot raise
        any maximum [-].
    static_correction : bool
        Add the static residual of the truncated modes to the displacement.
    peak_refinement : bool
        Refine maxima between time samples by a bounded parabolic fit.
    internal_forces : bool
        Also the envelopes of bending moment and shear (:mod:`solver.moving_force.forces`),
        always with the static correction of the truncated modes.
    """

    samples_per_period: float = 12.0
    speed_band_ratio: float = 1.5
    max_tail_periods: float = 10.0
    static_correction: bool = True
    peak_refinement: bool = True
    internal_forces: bool = False

    def __post_init__(self) -> None:
        if not (self.samples_per_period >= 4):
            raise ValueError(f"samples_per_period = {self.samples_per_period!r}: expected >= 4 [-]")
        if not (self.speed_band_ratio >= 1):
            raise ValueError(f"speed_band_ratio = {self.speed_band_ratio!r}: expected >= 1 [-]")
        if not (self.max_tail_periods >= 0):
            raise ValueError(f"max_tail_periods = {self.max_tail_periods!r}: expected >= 0 [-]")


def deck_points(bridge: Bridge, per_span: int = 10) -> FloatArray:
    """Evenly spaced deck output points, ``per_span`` intervals per span, supports included [m]."""
    if per_span < 2:
        raise ValueError(f"per_span = {per_span!r}: expected an integer >= 2")
    s = bridge.support_positions
    pts = [np.linspace(s[i], s[i + 1], per_span + 1) for i in range(bridge.n_spans)]
    return np.unique(np.round(np.concatenate(pts), 9))


@dataclass(frozen=True, eq=False)
class SweepResult:
    """Envelopes of a moving-force sweep.

    Attributes
    ----------
    train_names : tuple of str
        Trains, in the order of the first array axis.
    speeds : ndarray, shape (n_speeds,)
        Speeds, ascending [m/s].
    x : ndarray, shape (n_points,)
        Deck output points [m].
    max_displacement : ndarray, shape (n_trains, n_speeds, n_points)
        Maximum absolute vertical deck displacement over the passage [m].
    max_acceleration : ndarray, shape (n_trains, n_speeds, n_points)
        Maximum absolute vertical deck acceleration over the passage [m/s²].
    frequencies : ndarray, shape (n_modes,)
        Frequencies of the modes used [Hz].
    refined : ndarray of bool, shape (n_speeds,)
        True for speeds added by the resonance refinement.
    computed : ndarray of bool, shape (n_trains, n_speeds)
        True where the train was run at the speed; refined speeds are run only for the
        train whose peak they refine, and the envelopes are NaN elsewhere.
    forces : ForceOutputs or None
        Where moments and shears were evaluated (None without ``internal_forces``).
    max_moment, min_moment : ndarray, shape (n_trains, n_speeds, n_moment_points) or None
        Largest sagging (>= 0) and hogging (<= 0) bending moment over the passage [N m].
    max_shear : ndarray, shape (n_trains, n_speeds, n_shear_points) or None
        Largest absolute shear force over the passage [N].
    """

    train_names: tuple[str, ...]
    speeds: FloatArray
    x: FloatArray
    max_displacement: FloatArray
    max_acceleration: FloatArray
    frequencies: FloatArray
    refined: NDArray[np.bool_]
    computed: NDArray[np.bool_]
    forces: ForceOutputs | None = None
    max_moment: FloatArray | None = None
    min_moment: FloatArray | None = None
    max_shear: FloatArray | None = None

    def peak(self, quantity: str) -> tuple[int, int, int]:
        """Indices (train, speed, point) of the largest ``"displacement"`` or ``"acceleration"``."""
        arr = self.max_displacement if quantity == "displacement" else self.max_acceleration
        flat = np.where(np.isnan(arr), -np.inf, arr)
        i, k, p = np.unravel_index(int(np.argmax(flat)), arr.shape)
        return int(i), int(k), int(p)

    def to_frame(self) -> pd.DataFrame:
        """One row per train and speed run: maxima over the deck and where (SI units)."""
        n_tr, n_sp, _ = self.max_displacement.shape
        iu = np.argmax(np.nan_to_num(self.max_displacement, nan=-np.inf), axis=2)
        ia = np.argmax(np.nan_to_num(self.max_acceleration, nan=-np.inf), axis=2)
        frame = pd.DataFrame(
            {
                "train": np.repeat(np.array(self.train_names, dtype=object), n_sp),
                "speed_ms": np.tile(self.speeds, n_tr),
                "max_deck_displacement_m": np.take_along_axis(
                    self.max_displacement, iu[..., None], axis=2
                ).ravel(),
                "x_displacement_m": self.x[iu].ravel(),
                "max_deck_acceleration_ms2": np.take_along_axis(
                    self.max_acceleration, ia[..., None], axis=2
                ).ravel(),
                "x_acceleration_m": self.x[ia].ravel(),
                "refined": np.tile(self.refined, n_tr),
            }
        )
        if self.max_moment is not None and self.max_shear is not None:
            frame["max_moment_Nm"] = np.nan_to_num(self.max_moment, nan=-np.inf).max(axis=2).ravel()
            frame["max_shear_N"] = np.nan_to_num(self.max_shear, nan=-np.inf).max(axis=2).ravel()
        return frame[self.computed.ravel()].reset_index(drop=True)


@dataclass(frozen=True, eq=False)
class PassageHistory:
    """Time histories of one train passage (time last).

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        Time from the front axle entering the bridge [s].
    front : ndarray, shape (n_t,)
        Front-axle position from the left bridge end [m].
    x : ndarray, shape (n_points,)
        Deck points [m].
    q, q_dot, q_ddot : ndarray, shape (n_modes, n_t)
        Modal coordinate [kg^1/2 m] and its first and second time derivatives.
    displacement, acceleration : ndarray, shape (n_points, n_t)
        Deck displacement [m] (static residual included when enabled) and acceleration [m/s²].
    moment, shear : ndarray, shape (n_moment_points, n_t) and (n_shear_points, n_t) or None
        Bending moment [N m] and shear [N] at the force outputs (with ``internal_forces``).
    """

    t: FloatArray
    front: FloatArray
    x: FloatArray
    q: FloatArray
    q_dot: FloatArray
    q_ddot: FloatArray
    displacement: FloatArray
    acceleration: FloatArray
    moment: FloatArray | None = None
    shear: FloatArray | None = None


class Envelopes(NamedTuple):
    """Envelopes of passages, shape (n_trains, n_speeds, n_outputs); forces None unless
    ``SweepSettings.internal_forces``."""

    displacement: FloatArray  # max |deck displacement| [m]
    acceleration: FloatArray  # max |deck acceleration| [m/s²]
    max_moment: FloatArray | None  # largest sagging moment [N m]
    min_moment: FloatArray | None  # largest hogging moment (<= 0) [N m]
    max_shear: FloatArray | None  # max |shear| [N]


def hold_matrices(
    omega: FloatArray, zeta: FloatArray, h: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Exact one-step recurrence of damped unit-mass modes under a cubic Hermite load.

    With the state ``s = [q, q']`` and the load over the step given by its end values and end
    slopes (``F_n, h F'_n, F_{n+1}, h F'_{n+1}``, cubic Hermite in between),

        s_{n+1} = Phi s_n + W[0] F_n + W[1] h F'_n + W[2] F_{n+1} + W[3] h F'_{n+1}

    holds exactly. In closed form (no matrix exponential): with the poles
    ``λ = −ζω + iω_d``, ``ω_d = ω √(1 − ζ²)``, the impulse response is ``g(t) = Im e^{λt} /
    ω_d``; ``Phi = [[g' + 2ζω g, g], [−ω² g, g']](h)``, and the responses to the polynomial
    inputs ``τ^k / k!`` are ``J_k = ∫_0^h [g, g'](s) (h − s)^k / k! ds = Im([1, λ] h^{k+1}
    φ_{k+1}(λh)) / ω_d`` with the φ-functions of exponential integrators, ``φ_0 = e^z``,
    ``φ_{j+1}(z) = (φ_j(z) − 1/j!) / z``, summed as their series ``Σ_m z^m / (m + j)!`` for
    ``|z| < 1``, where the recurrence loses digits (compiled:
    :func:`solver.moving_force._kernel.hold_coefficients`).
    tests/moving_force/test_moving_force.py compares it with the quadrature of the impulse
    response.

    Parameters
    ----------
    omega, zeta : ndarray, shape (n_modes,)
        Circular frequency [rad/s] (> 0) and damping ratio [-] (0 ≤ ζ < 1) of each mode.
    h : ndarray, shape (n_speeds,)
        Time step of each speed [s].

    Returns
    -------
    Phi : ndarray, shape (n_speeds, n_modes, 2, 2)
    W : ndarray, shape (n_speeds, n_modes, 4, 2)
    """
    return hold_coefficients(
        np.ascontiguousarray(omega, dtype=np.float64),
        np.ascontiguousarray(zeta, dtype=np.float64),
        np.ascontiguousarray(h, dtype=np.float64).reshape(-1),
    )


def _iir(Phi: FloatArray, w_now: FloatArray, w_next: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Numerators (for q and q') of one input with weights on its current and next sample.

    ``Phi`` shape (n_modes, 2, 2); ``w_now``, ``w_next`` shape (n_modes, 2). Returns two arrays
    of shape (n_modes, 3); the common denominator is ``[1, -tr(Phi), det(Phi)]``.
    """
    p11, p12, p21, p22 = Phi[:, 0, 0], Phi[:, 0, 1], Phi[:, 1, 0], Phi[:, 1, 1]
    g0, g1 = w_now, w_next
    b_q = np.stack(
        (g1[:, 0], g0[:, 0] - p22 * g1[:, 0] + p12 * g1[:, 1], -p22 * g0[:, 0] + p12 * g0[:, 1]),
        axis=1,
    )
    b_qd = np.stack(
        (g1[:, 1], p21 * g1[:, 0] + g0[:, 1] - p11 * g1[:, 1], p21 * g0[:, 0] - p11 * g0[:, 1]),
        axis=1,
    )
    return b_q, b_qd


@dataclass(frozen=True)
class _Band:
    speeds: FloatArray
    index: IntArray
    dx: float


def _speed_bands(speeds: FloatArray, h_max: float, ratio: float) -> list[_Band]:
    """Group speeds into bands of ratio <= ``ratio``; the slowest speed sets the band's step."""
    order = np.argsort(speeds)
    bands: list[_Band] = []
    start = 0
    while start < len(order):
        v0 = speeds[order[start]]
        stop = start
        while stop < len(order) and speeds[order[stop]] <= ratio * v0 * (1 + 1e-12):
            stop += 1
        idx = order[start:stop]
        bands.append(_Band(speeds[idx], idx.astype(np.int64), float(v0 * h_max)))
        start = stop
    return bands


@dataclass(frozen=True, eq=False)
class _Tables:
    """Load tables of a speed band in the layouts the compiled sweep reads: the modal loads
    step-major (one contiguous row per front position, read step by step), the residuals
    point-major (one contiguous row per output, read block by block along the time)."""

    F: FloatArray  # (n_trains, n_steps, n_modes) modal loads
    S: FloatArray  # (n_trains, n_steps, n_modes) dx × d(modal load)/d(position)
    R: FloatArray | None  # (n_trains, n_points, n_steps) static residual
    n_on: int
    Rf: FloatArray | None  # (n_trains, n_forces, n_steps) static forces minus modal part


class _Buffer:
    """Memory for the load tables, kept from train to train, band to band and call to call:
    a check's tables add up to tens of megabytes, and writing memory the process has not
    used before costs several times as much as writing memory it uses again (a page fault
    per 4 kB). ``take`` gives a C-contiguous array of the shape asked in the memory of its
    name, grown (by a quarter at least) when too small, never shrunk (a solver keeps the
    memory of its largest tables while it lives: a megabyte or two for the check's); the
    values are left as they were: the caller writes every entry."""

    def __init__(self) -> None:
        self._flat: dict[str, FloatArray] = {}

    def take(self, name: str, shape: tuple[int, ...]) -> FloatArray:
        n = math.prod(shape)
        flat = self._flat.get(name)
        if flat is None or flat.size < n:
            grown = 0 if flat is None else flat.size + flat.size // 4
            flat = self._flat[name] = np.empty(max(n, grown))
        return flat[:n].reshape(shape)


class MovingForceSolver:
    """Moving-force response of one bridge (its modes computed once) to many trains and speeds.

    Parameters
    ----------
    basis : ModalBasis
        Modes of the bridge (frequencies, shapes, damping).
    x : array_like, shape (n_points,), optional
        Deck output points [m]; default :func:`deck_points` (10 intervals per span).
    settings : SweepSettings
        Numerical settings.
    """

    def __init__(
        self, basis: ModalBasis, x: ArrayLike | None = None, settings: SweepSettings | None = None
    ) -> None:
        self.basis = basis
        self.settings = settings or SweepSettings()
        self.x = deck_points(basis.bridge) if x is None else np.asarray(x, dtype=float)
        mesh = basis.mesh
        self._phi_x = np.ascontiguousarray(basis.shape(self.x))  # (n_points, n_modes)
        self._omega = basis.omega
        self._zeta = basis.damping
        self._h_max = 1.0 / (float(basis.frequencies.max()) * self.settings.samples_per_period)
        self._peak_bound = 1.0 / math.cos(math.pi / self.settings.samples_per_period) - 1.0
        self._residual: FloatArray | None = None
        if self.settings.static_correction:
            # influence lines of the output points minus their modal part (Maxwell reciprocity)
            N_p = mesh.interpolation_matrix(self.x)  # (n_points, n_dof)
            lu = spla.splu(mesh.K.tocsc())
            G = mesh.expand(lu.solve(np.asarray(N_p[:, mesh.free_dofs].T.toarray())))
            modal = basis.nodal_shapes @ (self._phi_x / self._omega**2).T
            self._residual = G - modal  # (n_dof, n_points)
        self.forces: ForceOutputs | None = None
        self._force_residual: FloatArray | None = None
        self._elem_fields: FloatArray | None = None
        self._nodal: FloatArray | None = None  # the mode shapes and the residual lines
        self._spare_tables: _Buffer | None = None  # memory of the load tables, for reuse
        self._phi_f = np.zeros((0, basis.n_modes))
        bridge = basis.bridge
        # hogging moments are tracked on continuous decks only (on simply supported spans
        # only the free vibration makes them, and they are not a design value)
        self._hogging = bool(bridge.continuous and bridge.n_spans > 1)
        if self.settings.internal_forces:
            self.forces = force_outputs(basis, self.x)
            self._force_residual = self.forces.residual_lines(basis)  # (4 n_el, n_forces)
            self._phi_f = np.ascontiguousarray(
                np.vstack((self.forces.modal_moment, self.forces.modal_shear))
            )

    def _check_work(self, n_steps: int, n_entries: int, dx: float) -> None:
        """Refuse a speed band whose passages or load tables exceed :mod:`solver.limits`."""
        if n_steps <= MAX_LOAD_STEPS and n_entries <= MAX_TABLE_ENTRIES:
            return
        f_top = float(self.basis.frequencies.max())
        raise WorkLimitError(
            f"a passage would take {n_steps} load steps of {dx:.3g} m ({n_entries:.3g} table "
            f"entries; limits {MAX_LOAD_STEPS} steps, {MAX_TABLE_ENTRIES:.3g} entries): the "
            f"highest mode, {f_top:.4g} Hz, sampled {self.settings.samples_per_period:g} times "
            f"per period, on {self.basis.bridge.length:g} m of bridge. Check the units of EI "
            "[N m²], mass [kg/m] and the spans [m], or lower f_max / n_modes"
        )

    def _table_steps(self, trains: Sequence[Train], dx: float) -> int:
        """Front positions of a band's tables: until the last axle of every train has left
        the bridge (refused beyond :mod:`solver.limits`, counting every train's tables)."""
        L = self.basis.bridge.length
        n_on = max(front_positions_count(t, L, dx) for t in trains)
        n_modes = self.basis.n_modes
        n_fields = n_modes + (0 if self._residual is None else self._residual.shape[1])
        n_fields += self._phi_f.shape[0]
        self._check_work(n_on, len(trains) * (n_fields + n_modes) * n_on, dx)
        return n_on

    def _tables(
        self,
        trains: Sequence[Train],
        dx: float,
        n_on: int | None = None,
        into: _Buffer | None = None,
    ) -> _Tables:
        """The load tables of ``trains`` over ``n_on`` front positions (by default until the
        last axle of every train has left the bridge), in the memory of ``into`` where
        given."""
        if n_on is None:
            n_on = self._table_steps(trains, dx)
        mesh = self.basis.mesh
        shapes = self.basis.nodal_shapes
        n_modes = shapes.shape[1]
        if self._nodal is None:
            self._nodal = shapes if self._residual is None else np.hstack((shapes, self._residual))
        nodal = self._nodal
        n_nodal = nodal.shape[1]
        n_tr = len(trains)
        buf = into if into is not None else _Buffer()
        F = buf.take("F", (n_tr, n_on, n_modes))
        S = buf.take("S", (n_tr, n_on, n_modes))
        # the residual tables point-major (a row per output), the layout the sweep reads
        R = None if self._residual is None else buf.take("R", (n_tr, n_nodal - n_modes, n_on))
        Rf = None
        if self._force_residual is not None:
            # one element-wise load operator per train serves the nodal fields and the forces
            if self._elem_fields is None:
                self._elem_fields = np.hstack((element_fields(mesh, nodal), self._force_residual))
            Rf = buf.take("Rf", (n_tr, self._force_residual.shape[1], n_on))
        no_rows = np.empty((0, n_on))
        for i, t in enumerate(trains):
            # each table written in the layout the sweep reads, without a whole table first
            Ri = R[i] if R is not None else no_rows
            if Rf is not None and self._elem_fields is not None:
                loaded_fields_into(
                    F[i], (Ri, Rf[i]), mesh, t, dx, self._elem_fields, element_wise=True
                )
            else:
                loaded_fields_into(F[i], (Ri,), mesh, t, dx, nodal)
            loaded_fields_into(S[i], (), mesh, t, dx, shapes, derivative=1)
            S[i] *= dx
        return _Tables(F, S, R, n_on, Rf)

    def _cap_steps(self, v: float, dx: float) -> int:
        t_tail = self.settings.max_tail_periods / float(self.basis.frequencies[0])
        return math.ceil(t_tail * v / dx)

    def envelopes(
        self,
        trains: Sequence[Train],
        speeds: ArrayLike,
        progress: ProgressCallback | None = None,
    ) -> tuple[FloatArray, FloatArray]:
        """Max |displacement| and max |acceleration| per train, speed and deck point.

        As :meth:`envelopes_all`, without the internal forces.
        """
        env = self.envelopes_all(trains, speeds, progress)
        return env.displacement, env.acceleration

    def envelopes_all(
        self,
        trains: Sequence[Train],
        speeds: ArrayLike,
        progress: ProgressCallback | None = None,
    ) -> Envelopes:
        """Envelopes per train, speed and output point: deck displacement and acceleration,
        and, with ``settings.internal_forces``, bending moment and shear.

        Parameters
        ----------
        trains : sequence of Train
        speeds : array_like, shape (n_speeds,)
            Train speeds [m/s], all > 0.
        progress : callable, optional
            ``progress(done, total)`` in passages, at the start and after each speed band.

        Returns
        -------
        Envelopes
            Arrays of shape (n_trains, n_speeds, n_outputs) in [m], [m/s²], [N m] and [N].
        """
        v = np.asarray(speeds, dtype=float)
        if v.size == 0 or np.any(~np.isfinite(v)) or np.any(v <= 0):
            raise ValueError(f"speeds = {v!r}: expected one or more positive speeds [m/s]")
        if not trains:
            raise ValueError("trains = []: expected at least one train")
        n_tr, n_p = len(trains), len(self.x)
        Umax = np.zeros((n_tr, v.size, n_p))
        Amax = np.zeros((n_tr, v.size, n_p))
        n_f = self._phi_f.shape[0]
        n_m = 0 if self.forces is None else self.forces.x_moment.size
        Fmax = np.zeros((n_tr, v.size, n_f))
        Fmin = np.zeros((n_tr, v.size, n_m))
        done = 0
        if progress is not None:
            # at the start as well: a progress bar then counts from here (the first band
            # also compiles the kernel on the first run after installing)
            progress(0, n_tr * v.size)
        # one train at a time, its tables (a megabyte or two) in memory used again for every
        # train, band and call: new memory costs a page fault per 4 kB, and the tables of all
        # trains of a band would be tens of megabytes (the kernel takes the same time either
        # way). The memory is taken for the call: a call from another thread meanwhile gets
        # its own.
        buffer = self.__dict__.pop("_spare_tables", None) or _Buffer()
        no_table = np.zeros((1, 1, 1))
        try:
            for band in _speed_bands(v, self._h_max, self.settings.speed_band_ratio):
                n_on = self._table_steps(trains, band.dx)
                Phi, W = hold_matrices(self._omega, self._zeta, band.dx / band.speeds)
                n_cap = np.array(
                    [n_on + self._cap_steps(float(s), band.dx) for s in band.speeds],
                    dtype=np.int64,
                )
                out_u = np.empty((n_tr, band.speeds.size, n_p))
                out_a = np.empty((n_tr, band.speeds.size, n_p))
                out_fmax = np.empty((n_tr, band.speeds.size, n_f))
                out_fmin = np.zeros((n_tr, band.speeds.size, n_m))
                for i, train in enumerate(trains):
                    tab = self._tables([train], band.dx, n_on, buffer)
                    envelope_band(
                        tab.F,
                        tab.S,
                        tab.R if tab.R is not None else no_table,
                        n_on,
                        n_cap,
                        Phi,
                        W,
                        self._omega,
                        self._zeta,
                        self._phi_x,
                        tab.R is not None,
                        self.settings.peak_refinement,
                        self._peak_bound,
                        out_u[i : i + 1],
                        out_a[i : i + 1],
                        self._phi_f,
                        tab.Rf if tab.Rf is not None else no_table,
                        n_m,
                        self._hogging,
                        out_fmax[i : i + 1],
                        out_fmin[i : i + 1],
                    )
                Umax[:, band.index] = out_u
                Amax[:, band.index] = out_a
                Fmax[:, band.index] = out_fmax
                Fmin[:, band.index] = out_fmin
                done += n_tr * band.speeds.size
                if progress is not None:
                    progress(done, n_tr * v.size)
        finally:
            self._spare_tables = buffer
        if self.forces is None:
            return Envelopes(Umax, Amax, None, None, None)
        return Envelopes(
            Umax, Amax, Fmax[..., :n_m], Fmin if self._hogging else None, Fmax[..., n_m:]
        )

    def history(self, train: Train, speed: float, tail_periods: float = 2.0) -> PassageHistory:
        """Time histories of one passage at ``speed`` [m/s], with ``tail_periods`` periods of
        mode 1 of free vibration after the last axle has left.

        Evaluated with :func:`scipy.signal.lfilter` from the same recurrence as the compiled
        sweep, and so an independent check of it.
        """
        if not (speed > 0):
            raise ValueError(f"speed = {speed!r}: expected a positive speed [m/s]")
        dx = float(speed) * self._h_max
        tab = self._tables([train], dx)
        n_tail = math.ceil(tail_periods / float(self.basis.frequencies[0]) * speed / dx)
        n_t = tab.n_on + n_tail
        pad = ((0, 0), (0, n_tail))
        F = np.pad(tab.F[0].T, pad)
        S = np.pad(tab.S[0].T, pad)
        Phi, W = (arr[0] for arr in hold_matrices(self._omega, self._zeta, np.array([dx / speed])))
        bq_f, bqd_f = _iir(Phi, W[:, 0], W[:, 2])
        bq_s, bqd_s = _iir(Phi, W[:, 1], W[:, 3])
        import scipy.signal as sig  # on use: importing scipy.signal takes about a second

        q = np.empty((self.basis.n_modes, n_t))
        qd = np.empty_like(q)
        steps = np.arange(n_t)
        for j in range(self.basis.n_modes):
            a = np.array([1.0, -(Phi[j, 0, 0] + Phi[j, 1, 1]), np.linalg.det(Phi[j])])
            q[j] = sig.lfilter(bq_f[j], a, F[j]) + sig.lfilter(bq_s[j], a, S[j])
            qd[j] = sig.lfilter(bqd_f[j], a, F[j]) + sig.lfilter(bqd_s[j], a, S[j])
            # The transfer function treats sample 0 as the end of a step from rest before
            # the train arrives, i.e. it starts from s0 = W2 F_0 + W3 S_0 instead of rest;
            # remove the free response Phi^n s0 of that state (exact, by eigen-decomposition).
            s0 = W[j, 2] * F[j, 0] + W[j, 3] * S[j, 0]
            lam, V = np.linalg.eig(Phi[j])
            c = np.linalg.solve(V, s0.astype(complex))
            free = np.real(V @ (c[:, None] * lam[:, None] ** steps[None, :]))
            q[j] -= free[0]
            qd[j] -= free[1]
        qdd = F - (2.0 * self._zeta * self._omega)[:, None] * qd - (self._omega**2)[:, None] * q
        u = self._phi_x @ q
        if tab.R is not None:
            u = u + np.pad(tab.R[0], pad)
        moment = shear = None
        if tab.Rf is not None and self.forces is not None:
            forces = self._phi_f @ q + np.pad(tab.Rf[0], pad)
            n_m = self.forces.x_moment.size
            moment, shear = forces[:n_m], forces[n_m:]
        return PassageHistory(
            t=(dx / float(speed)) * np.arange(n_t, dtype=np.float64),
            front=dx * np.arange(n_t, dtype=np.float64),
            x=self.x,
            q=q,
            q_dot=qd,
            q_ddot=qdd,
            displacement=u,
            acceleration=self._phi_x @ qdd,
            moment=moment,
            shear=shear,
        )


def resonance_refinement_speeds(
    speeds: FloatArray,
    response: FloatArray,
    candidates: FloatArray,
    step: float,
    n_fine: int = 5,
    significance: float = 0.5,
) -> FloatArray:
    """Extra speeds near resonance peaks of one train's response curves.

    Parameters
    ----------
    speeds : ndarray, shape (n_speeds,)
        Coarse speeds, ascending [m/s].
    response : ndarray, shape (n_series, n_speeds)
        Response curves of the train on the coarse speeds (e.g. its largest deck
        acceleration and displacement).
    candidates : ndarray, shape (n_candidates,)
        Theoretical resonance speeds ``f1 D / i`` [m/s].
    step : float
        Coarse speed step [m/s]; the fine step is ``step / n_fine``.
    n_fine : int
        Fine speeds per coarse step.
    significance : float
        Only local maxima of at least this fraction of the curve's maximum are refined [-].

    Returns
    -------
    ndarray
        New speeds within one coarse step of each significant local maximum and of each
        candidate, strictly inside the coarse range, not already present, ascending [m/s].
    """
    centres: list[float] = []
    for r in np.atleast_2d(response):
        top = float(np.max(r))
        if len(r) >= 3 and top > 0:
            mid = r[1:-1]
            peaks = (mid >= r[:-2]) & (mid >= r[2:]) & (mid >= significance * top)
            centres.extend(speeds[np.flatnonzero(peaks) + 1].tolist())
    centres.extend(np.asarray(candidates, dtype=float).tolist())
    if not centres:
        return np.empty(0)
    fine = step / n_fine
    offsets = fine * np.arange(-n_fine + 1, n_fine)
    extra = (np.asarray(centres)[:, None] + offsets[None, :]).ravel()
    lo, hi = float(speeds.min()), float(speeds.max())
    extra = np.unique(np.round(extra[(extra > lo) & (extra < hi)], 9))
    if extra.size == 0:
        return extra
    dist = np.min(np.abs(extra[:, None] - speeds[None, :]), axis=1)
    return np.asarray(extra[dist > 1e-3 * fine])


def sweep(
    basis: ModalBasis,
    trains: Sequence[Train],
    speeds: ArrayLike,
    x: ArrayLike | None = None,
    settings: SweepSettings | None = None,
    refine: bool = True,
    progress: ProgressCallback | None = None,
) -> SweepResult:
    """Moving-force envelopes of every train at every speed, refined around resonances.

    Parameters
    ----------
    basis : ModalBasis
        Modes of the bridge, computed once.
    trains : sequence of Train
        Trains to run (e.g. HSLM-A1..A10).
    speeds : array_like, shape (n_speeds,)
        Speed grid [m/s] (e.g. 5 km/h steps up to 1.2 × line speed).
    x : array_like, optional
        Deck output points [m]; default 10 intervals per span.
    settings : SweepSettings, optional
        Numerical settings.
    refine : bool
        For each train, add speeds at one fifth of the smallest step within one step of
        every significant local maximum (>= 50 % of the curve's maximum) of its acceleration
        and displacement curves, and of its first-mode resonance speeds ``f1 D / i``
        (i = 1..4) when it has a regular coach length. Refined speeds are run for that
        train only (the other trains are NaN there; see ``SweepResult.computed``).
    progress : callable, optional
        ``progress(done, total)`` in passages; the total grows when refinement adds speeds.

    Returns
    -------
    SweepResult
    """
    if not trains:
        raise ValueError("trains = []: expected at least one train")
    solver = MovingForceSolver(basis, x, settings)
    v = np.unique(np.asarray(speeds, dtype=float))
    if v.size == 0:
        raise ValueError("speeds = []: expected at least one speed [m/s]")
    n_tr = len(trains)
    n_first = n_tr * v.size

    def report(offset: int, total: int) -> ProgressCallback:
        def cb(done: int, _total: int) -> None:
            if progress is not None:
                progress(offset + done, total)

        return cb

    first = solver.envelopes_all(trains, v, report(0, n_first))
    Umax, Amax = first.displacement, first.acceleration
    extras: list[FloatArray] = [np.empty(0)] * n_tr
    if refine and v.size >= 3:
        step = float(np.min(np.diff(v)))
        f1 = float(basis.frequencies[0])
        for i, t in enumerate(trains):
            cands = (
                f1 * t.coach_length / np.arange(1, 5) if t.coach_length is not None else np.empty(0)
            )
            curves = np.stack((Amax[i].max(axis=1), Umax[i].max(axis=1)))
            extras[i] = resonance_refinement_speeds(v, curves, cands, step)
    n_total = n_first + sum(e.size for e in extras)
    all_v = np.unique(np.concatenate([v, *extras]))
    col = {float(s): k for k, s in enumerate(all_v)}
    names = ("displacement", "acceleration", "max_moment", "min_moment", "max_shear")
    out: dict[str, FloatArray] = {}
    coarse_cols = np.array([col[float(s)] for s in v])
    for name, arr in zip(names, first, strict=True):
        if arr is not None:
            out[name] = np.full((n_tr, all_v.size, arr.shape[2]), np.nan)
            out[name][:, coarse_cols] = arr
    computed = np.zeros((n_tr, all_v.size), dtype=bool)
    computed[:, coarse_cols] = True
    done = n_first
    for i, t in enumerate(trains):
        if extras[i].size == 0:
            continue
        more = solver.envelopes_all([t], extras[i], report(done, n_total))
        cols = np.array([col[float(s)] for s in extras[i]])
        for name, arr in zip(names, more, strict=True):
            if arr is not None:
                out[name][i, cols] = arr[0]
        computed[i, cols] = True
        done += extras[i].size
    refined = np.ones(all_v.size, dtype=bool)
    refined[coarse_cols] = False
    return SweepResult(
        train_names=tuple(t.name for t in trains),
        speeds=all_v,
        x=solver.x,
        max_displacement=out["displacement"],
        max_acceleration=out["acceleration"],
        frequencies=basis.frequencies.copy(),
        refined=refined,
        computed=computed,
        forces=solver.forces,
        max_moment=out.get("max_moment"),
        min_moment=out.get("min_moment"),
        max_shear=out.get("max_shear"),
    )
