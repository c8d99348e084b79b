"""The inputs of the passage kernel (:func:`solver.interaction._kernel.run_kernel`).

Named tuples of arrays, so that a reader sees which array is which and numba compiles each
field access to a plain load: :class:`Motion` (time grid, wheels, profile),
:class:`SurfaceCoupling` (the contact surface per element), :class:`StructureOperator`
(:class:`LUFactors`, :class:`SweepRows` and the residual flexibility),
:class:`VehicleOperator`, :class:`ContactSystem`, :class:`State` (updated in place) and
:class:`Outputs` (filled in place); :class:`TruncatedColumns` is an intermediate of the
operator (:mod:`solver.interaction._operator`). Units are SI; ``n`` is the number of reduced
structure DOFs, ``nv`` of vehicle DOFs, ``nw`` of wheelsets.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from solver.newmark import AVERAGE_ACCELERATION, NewmarkScheme

__all__ = [
    "ELL_WIDTH",
    "SWEEP_BAND",
    "ContactSystem",
    "LUFactors",
    "Motion",
    "Outputs",
    "State",
    "StructureOperator",
    "SurfaceCoupling",
    "SweepRows",
    "TruncatedColumns",
    "VehicleOperator",
    "newmark_constants",
]

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]

#: Entries per row of the mass/damping product in fixed-width (ELL) storage; longer rows
#: continue in an overflow CSR (see :class:`SweepRows`).
ELL_WIDTH = 6
#: Half-bandwidth of the triangular rows kept in registers during the sweeps; rows that
#: reach further use the envelope storage.
SWEEP_BAND = 5


def newmark_constants(dt: float, scheme: NewmarkScheme = AVERAGE_ACCELERATION) -> FloatArray:
    """``[a0, a1, a2, a3, a4, a5, gamma]`` of the displacement form of Newmark's method."""
    b, g = scheme.beta, scheme.gamma
    return np.array(
        [
            1.0 / (b * dt * dt),
            g / (b * dt),
            1.0 / (b * dt),
            1.0 / (2.0 * b) - 1.0,
            g / b - 1.0,
            dt / 2.0 * (g / b - 2.0),
            g,
        ]
    )


class LUFactors(NamedTuple):
    """SuperLU factors of ``K̂s`` (``Pr K̂s Pc = L U``), ``n`` reduced DOFs.

    L and U are strictly triangular in envelope form: row ``i`` holds the contiguous values
    ``L_val[L_ptr[i]:L_ptr[i + 1]]`` of the columns from ``L_start[i]`` on.

    Attributes
    ----------
    L_ptr : ndarray of int64, shape (n + 1,)
        Start of each row of L in ``L_val``.
    L_start : ndarray of int64, shape (n,)
        First column of each row of L.
    L_val : ndarray, shape (nnz_L,)
        Envelope values of the strictly lower triangle of L.
    L_inv_diag : ndarray, shape (n,)
        ``1 / diag(L)``.
    U_ptr, U_start, U_val, U_inv_diag
        The same for U (strictly upper triangle, ``1 / diag(U)``).
    perm_r, perm_c : ndarray of int64, shape (n,)
        Row and column permutations of SuperLU.
    """

    L_ptr: IntArray
    L_start: IntArray
    L_val: FloatArray
    L_inv_diag: FloatArray
    U_ptr: IntArray
    U_start: IntArray
    U_val: FloatArray
    U_inv_diag: FloatArray
    perm_r: IntArray
    perm_c: IntArray


class SweepRows(NamedTuple):
    """The per-step structure data in the layouts the sweeps want (see
    :func:`solver.interaction._operator.structure_rows`), ``n`` reduced DOFs.

    Attributes
    ----------
    ell_col : ndarray of int64, shape (n, ELL_WIDTH)
        Columns of the first ``ELL_WIDTH`` entries of each row of the mass/damping product
        ``M tmp1 + C tmp2``, row ``i`` being the right-hand-side row the forward sweep needs
        at its row ``i`` (``perm_r`` applied); padding points at column 0.
    ell_mass, ell_damping : ndarray, shape (n, ELL_WIDTH)
        Their values in M [kg] and C [N s/m] (zero-padded).
    overflow_ptr : ndarray of int64, shape (n + 1,)
        Rows of the overflow CSR holding the entries past ``ELL_WIDTH``.
    overflow_col : ndarray of int64, shape (n_overflow,)
        Their columns.
    overflow_mass, overflow_damping : ndarray, shape (n_overflow,)
        Their values in M [kg] and C [N s/m].
    L_band : ndarray, shape (n, SWEEP_BAND)
        ``L_band[i, d - 1] = L[i, i - d]`` for the rows of L that reach at most
        ``SWEEP_BAND`` columns from the diagonal.
    L_banded : ndarray of bool, shape (n,)
        Those rows (the sweep keeps their last results in registers); the other rows use
        the envelope storage of :class:`LUFactors`.
    U_band, U_banded
        The same for U: ``U_band[i, d - 1] = U[i, i + d]``.
    """

    ell_col: IntArray
    ell_mass: FloatArray
    ell_damping: FloatArray
    overflow_ptr: IntArray
    overflow_col: IntArray
    overflow_mass: FloatArray
    overflow_damping: FloatArray
    L_band: FloatArray
    L_banded: BoolArray
    U_band: FloatArray
    U_banded: BoolArray


class StructureOperator(NamedTuple):
    """The reduced structure for one time step.

    Attributes
    ----------
    lu : LUFactors
        Factors of ``K̂s = K + a0 M + a1 C``.
    rows : SweepRows
        The mass/damping product and the short triangular rows in the sweeps' layouts.
    residual : ndarray, shape (n_res, n_res)
        Residual static flexibility of the truncated modes on the surface DOFs [m/N]
        (``(0, 0)`` without one).
    """

    lu: LUFactors
    rows: SweepRows
    residual: FloatArray


class TruncatedColumns(NamedTuple):
    """Columns ``K̂s⁻¹ e_k`` of the contact DOFs, each cut to the window where it exceeds a
    fraction of its peak, indexed by reduced DOF ``k`` (``n`` reduced DOFs; DOFs without a
    column have length 0).

    Attributes
    ----------
    lo : ndarray of int64, shape (n,)
        First row of the window.
    length : ndarray of int64, shape (n,)
        Rows in the window.
    ptr : ndarray of int64, shape (n,)
        Start of the window's values in ``values``.
    values : ndarray, shape (n_values,)
        The windows one after another [m/N].
    """

    lo: IntArray
    length: IntArray
    ptr: IntArray
    values: FloatArray


class SurfaceCoupling(NamedTuple):
    """The contact surface per element, as the wheels need it (``n_el`` elements, at most
    ``m`` reduced DOFs per element).

    A wheel at local coordinate ``s ∈ [0, 1]`` of element ``e`` couples to the reduced DOFs
    ``gen[e, k]`` with weights ``c_k(s) = Σ_p coef[e, k, p] s^p`` (cubic Hermite
    interpolation of the rail), and its structure column ``K̂s⁻¹ g(s) = Σ_p s^p V_p`` has the
    rows ``col_lo[e] .. col_lo[e] + col_len[e]``
    (:func:`solver.interaction._operator.element_vectors`).

    Attributes
    ----------
    x_start : ndarray, shape (n_el,)
        Left end of each element [m] (track coordinate).
    length : ndarray, shape (n_el,)
        Element lengths [m].
    gen : ndarray of int64, shape (n_el, m)
        Reduced DOFs of each element, ``-1``-padded.
    n_gen : ndarray of int64, shape (n_el,)
        How many of them.
    coef : ndarray, shape (n_el, m, 4)
        Polynomial coefficients of the coupling weights [-].
    gen_min, gen_max : ndarray of int64, shape (n_el,)
        Smallest and largest of the element's reduced DOFs.
    col_lo, col_len : ndarray of int64, shape (n_el,)
        First row and number of rows of the element's column window.
    col_ptr : ndarray of int64, shape (n_el + 1,)
        ``V_p`` of element ``e`` is ``col_val[col_ptr[e] + p·col_len[e] :][:col_len[e]]``.
    col_val : ndarray, shape (col_ptr[-1],)
        The vectors ``V_p`` [m/N].
    residual_row : ndarray of int64, shape (n_el, 4)
        Row of the residual flexibility of each element DOF ``[w1, θ1, w2, θ2]``, -1 where
        none.
    """

    x_start: FloatArray
    length: FloatArray
    gen: IntArray
    n_gen: IntArray
    coef: FloatArray
    gen_min: IntArray
    gen_max: IntArray
    col_lo: IntArray
    col_len: IntArray
    col_ptr: IntArray
    col_val: FloatArray
    residual_row: IntArray


class VehicleOperator(NamedTuple):
    """The train for one time step (``nv`` DOFs, ``nw`` wheelsets).

    Attributes
    ----------
    mass_ptr, mass_col, mass_val : ndarray
        The mass matrix in CSR (int64 indices) [kg].
    damping_ptr, damping_col, damping_val : ndarray
        The damping matrix in CSR [N s/m].
    stiffness_band : ndarray, shape (u + 1, nv)
        Upper banded Cholesky factor of ``K̂v = K + a0 M + a1 C`` (scipy layout).
    compliance : ndarray, shape (nw, nw)
        ``K̂v⁻¹`` at the wheel DOFs [m/N], negligible couplings set to zero.
    wheel_dof : ndarray of int64, shape (nw,)
        Vehicle DOF of each wheelset.
    gravity : ndarray, shape (nv,)
        Gravity load [N].
    """

    mass_ptr: IntArray
    mass_col: IntArray
    mass_val: FloatArray
    damping_ptr: IntArray
    damping_col: IntArray
    damping_val: FloatArray
    stiffness_band: FloatArray
    compliance: FloatArray
    wheel_dof: IntArray
    gravity: FloatArray


class ContactSystem(NamedTuple):
    """The contact law in the kernel's terms (``nw`` wheelsets).

    Attributes
    ----------
    inv_stiffness : ndarray, shape (nw,)
        Contact compliance ``1 / k`` of each wheelset [m/N] (0 for rigid contact).
    unilateral : bool
        Wheels may lose contact (the active set is iterated).
    max_iterations : int
        Limit of the active-set iterations per step.
    """

    inv_stiffness: FloatArray
    unilateral: bool
    max_iterations: int


class Motion(NamedTuple):
    """The time grid and the wheels' positions (``nw`` wheelsets, ``n_steps`` steps).

    Attributes
    ----------
    n_steps : int
        Time steps.
    dt : float
        Time step [s].
    newmark : ndarray, shape (7,)
        ``[a0, a1, a2, a3, a4, a5, gamma]`` (:func:`newmark_constants`).
    x_wheel0 : ndarray, shape (nw,)
        Track position of each wheelset at t = 0 [m].
    speed : float
        Train speed [m/s].
    profile_x, profile_r : ndarray, shape (np,)
        The rail irregularity profile: positions, strictly increasing [m], and values
        (positive down) [m]; empty for a smooth rail. The kernel interpolates it linearly
        under each wheel at each step, as ``np.interp`` with 0 outside the profile.
    profile_slope : ndarray, shape (np - 1,)
        ``diff(profile_r) / diff(profile_x)`` [-].
    taper : ndarray, shape (3,)
        ``[x_min, x_max, length]`` [m]: the profile is faded in and out by a cosine ramp of
        ``length`` from each end of the modelled track ``[x_min, x_max]``, 0 off it
        (:func:`solver.interaction.passage.wheel_irregularity`).
    """

    n_steps: int
    dt: float
    newmark: FloatArray
    x_wheel0: FloatArray
    speed: float
    profile_x: FloatArray
    profile_r: FloatArray
    profile_slope: FloatArray
    taper: FloatArray


class State(NamedTuple):
    """Displacements, velocities and accelerations, updated in place (``n`` reduced
    structure DOFs, ``nv`` vehicle DOFs, ``nw`` wheelsets).

    Attributes
    ----------
    z, z_vel, z_acc : ndarray, shape (n,)
        Reduced structure coordinates and their rates.
    u, u_vel, u_acc : ndarray, shape (nv,)
        Vehicle DOFs [m, rad] and their rates.
    forces : ndarray, shape (nw,)
        Contact forces of the initial state [N] (not modified: the kernel works on a copy).
    """

    z: FloatArray
    z_vel: FloatArray
    z_acc: FloatArray
    u: FloatArray
    u_vel: FloatArray
    u_acc: FloatArray
    forces: FloatArray


class Outputs(NamedTuple):
    """What the kernel records at the end of each step, and where (filled in place;
    ``n_steps`` steps, time the last axis).

    Attributes
    ----------
    deck_ptr, deck_col, deck_val : ndarray
        Deck interpolation ``w = H z`` in CSR, shape (n_points, n) (int64 indices) [-].
    vehicle_dofs : ndarray of int64, shape (n_vout,)
        Vehicle DOFs whose accelerations are recorded.
    modal_index : ndarray of int64, shape (n_modes,)
        Reduced coordinates recorded as modal coordinates.
    wheel_forces : ndarray, shape (nw, n_steps)
        Contact forces [N].
    deck_displacement, deck_acceleration : ndarray, shape (n_points, n_steps)
        ``H z`` [m] and ``H z̈`` [m/s²].
    vehicle_acceleration : ndarray, shape (n_vout, n_steps)
        Accelerations of ``vehicle_dofs`` [m/s², rad/s²].
    modal_coordinates : ndarray, shape (n_modes, n_steps)
        ``z[modal_index]`` [kg^½ m].
    iterations : ndarray of int64, shape (n_steps,)
        Active-set iterations per step.
    """

    deck_ptr: IntArray
    deck_col: IntArray
    deck_val: FloatArray
    vehicle_dofs: IntArray
    modal_index: IntArray
    wheel_forces: FloatArray
    deck_displacement: FloatArray
    deck_acceleration: FloatArray
    vehicle_acceleration: FloatArray
    modal_coordinates: FloatArray
    iterations: IntArray
