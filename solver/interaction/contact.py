"""Wheel–rail contact laws (report 2.4).

Hertz's law for the normal contact of a wheel on the rail is ``F = C_H δ^{3/2}`` with the
compression ``δ`` [m]. ttbi linearises it at the static wheel load ``F0``:

``k_H = dF/dδ |_{F0} = 3/2 · C_H^{2/3} · F0^{1/3}``.

Two forms of ``C_H`` are offered (``ContactLaw.hertz``):

- ``"classical"`` (default), the report's eqs. (2.3)–(2.4): the Hertz solution for a wheel
  of radius ``R_w`` on a rail head of transverse radius ``R_r``, both of modulus ``E`` and
  Poisson's ratio ``ν``, with the equivalent radius ``√(R_w R_r)`` of the crossed
  cylinders (Johnson, *Contact Mechanics*, 1985, §4.2):
  ``C_H = 2 E (R_w R_r)^{1/4} / (3 (1 − ν²))``. The report's text keeps only the symbols
  of these equations (E, ν, R_w, R_r, the 2, 3 and 1/4 of this form); its values are not
  printed. ttbi's data: E = 210 GPa, ν = 0.3, R_w = 0.46 m, R_r = 0.30 m (the UIC60
  head), giving ``C_H`` = 9.38e10 N/m^{3/2}. It is the default because the project follows
  the report and every input is a checkable material or geometry value.
- ``"empirical"``: ``C_H = G^{-3/2}`` with ``G = 4.57e-8 · R_w^{-0.149}`` m/N^{2/3} for a
  worn-profile wheel (Jenkins et al. 1974, the form of many train–track texts; UNVERIFIED
  single source). Its stiffness is 5.5 % below the classical one for the data above.

A 2-D model carries one wheelset per wheel DOF, i.e. two wheels in parallel, each at half
the axle load: ``k_C = 2 · k_H(F0/2)``.

The laws, with ``δ = u_wheel − u_rail − r`` (all positive downward, ``r`` the rail
irregularity, positive for a dip):

- ``"hertz"`` (default): ``F = k_C δ`` while ``δ > 0``, else 0 — the wheel can lift off;
- ``"bilateral"``: ``F = k_C δ`` always (no loss of contact);
- ``"rigid"``: ``δ = 0`` enforced, no loss of contact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from solver._validate import positive

__all__ = [
    "CONTACT_KINDS",
    "HERTZ_FORMS",
    "HERTZ_G_COEFFICIENT",
    "HERTZ_G_EXPONENT",
    "RAIL_HEAD_RADIUS",
    "WHEEL_RADIUS",
    "ContactLaw",
    "hertz_coefficient",
    "hertz_constant",
    "hertz_stiffness",
]

FloatArray = npt.NDArray[np.float64]

#: ``G = HERTZ_G_COEFFICIENT · R^HERTZ_G_EXPONENT`` [m/N^{2/3}], R in m (UNVERIFIED).
HERTZ_G_COEFFICIENT = 4.57e-8
HERTZ_G_EXPONENT = -0.149
CONTACT_KINDS = ("hertz", "bilateral", "rigid")
HERTZ_FORMS = ("classical", "empirical")
WHEEL_RADIUS = 0.46
"""Wheel radius of the HSLM vehicles [m] (ttbi data)."""
RAIL_HEAD_RADIUS = 0.30
"""Transverse radius of the rail head [m] (UIC60 head, 300 mm)."""
STEEL_E = 210e9
STEEL_POISSON = 0.3


def hertz_constant(wheel_radius: float) -> float:
    """Empirical Hertz contact constant ``G`` [m/N^{2/3}] of one wheel of radius ``R`` [m]."""
    positive("wheel_radius", wheel_radius, "m")
    return HERTZ_G_COEFFICIENT * wheel_radius**HERTZ_G_EXPONENT


def hertz_coefficient(
    form: str = "classical",
    wheel_radius: float = WHEEL_RADIUS,
    rail_radius: float = RAIL_HEAD_RADIUS,
    E: float = STEEL_E,
    poisson: float = STEEL_POISSON,
) -> float:
    """Hertz coefficient ``C_H`` of ``F = C_H δ^{3/2}`` for one wheel [N/m^{3/2}].

    ``"classical"``: ``2 E (R_w R_r)^{1/4} / (3 (1 − ν²))`` (report eqs. 2.3–2.4);
    ``"empirical"``: ``G^{-3/2}``, ``G`` of :func:`hertz_constant` (see the module notes).
    """
    if form not in HERTZ_FORMS:
        raise ValueError(f"contact.hertz = {form!r}: expected one of {', '.join(HERTZ_FORMS)}")
    if form == "empirical":
        return float(hertz_constant(wheel_radius) ** -1.5)
    positive("wheel_radius", wheel_radius, "m")
    positive("rail_radius", rail_radius, "m")
    positive("E", E, "Pa")
    if not 0.0 <= poisson < 0.5:
        raise ValueError(f"poisson = {poisson!r}: expected 0 ≤ ν < 0.5 [-]")
    return 2.0 * E * (wheel_radius * rail_radius) ** 0.25 / (3.0 * (1.0 - poisson**2))


def hertz_stiffness(
    wheel_load: float,
    wheel_radius: float = WHEEL_RADIUS,
    form: str = "classical",
    rail_radius: float = RAIL_HEAD_RADIUS,
) -> float:
    """Linearised Hertz stiffness ``dF/dδ = 3/2 C_H^{2/3} F0^{1/3}`` of ONE wheel at its
    static load [N/m].

    Parameters
    ----------
    wheel_load : float
        Static load of the wheel ``F0`` [N] (half the axle load).
    wheel_radius, rail_radius : float
        Wheel radius and transverse radius of the rail head [m].
    form : {"classical", "empirical"}
        The Hertz coefficient (:func:`hertz_coefficient`).
    """
    positive("wheel_load", wheel_load, "N")
    c = hertz_coefficient(form, wheel_radius, rail_radius)
    return 1.5 * c ** (2.0 / 3.0) * wheel_load ** (1.0 / 3.0)


@dataclass(frozen=True)
class ContactLaw:
    """How the wheels touch the rail.

    Parameters
    ----------
    kind : {"hertz", "bilateral", "rigid"}
        Linearised Hertz with loss of contact (default), linearised Hertz that never
        separates, or rigid contact.
    wheel_radius : float
        Wheel radius [m] for the Hertz constant.
    stiffness : float, optional
        Contact stiffness per wheelset [N/m]; overrides the Hertz value.
    max_iterations : int
        Largest number of contact-state iterations within one time step.
    hertz : {"classical", "empirical"}
        Form of the Hertz coefficient (module notes); default the report's classical one.
    rail_radius : float
        Transverse radius of the rail head [m] (classical form).
    """

    kind: str = "hertz"
    wheel_radius: float = WHEEL_RADIUS
    stiffness: float | None = None
    max_iterations: int = 30
    hertz: str = "classical"
    rail_radius: float = RAIL_HEAD_RADIUS

    def __post_init__(self) -> None:
        if self.kind not in CONTACT_KINDS:
            raise ValueError(
                f"contact.kind = {self.kind!r}: expected one of {', '.join(CONTACT_KINDS)}"
            )
        positive("contact.wheel_radius", self.wheel_radius, "m")
        positive("contact.rail_radius", self.rail_radius, "m")
        if self.hertz not in HERTZ_FORMS:
            raise ValueError(
                f"contact.hertz = {self.hertz!r}: expected one of {', '.join(HERTZ_FORMS)}"
            )
        if self.stiffness is not None:
            positive("contact.stiffness", self.stiffness, "N/m")
        if self.max_iterations < 1:
            raise ValueError(
                f"contact.max_iterations = {self.max_iterations!r}: expected an integer >= 1"
            )

    @property
    def unilateral(self) -> bool:
        """True when the wheel can lose contact."""
        return self.kind == "hertz"

    def wheelset_stiffness(self, axle_loads: npt.ArrayLike) -> FloatArray:
        """Contact stiffness per wheelset [N/m] (``inf`` for rigid contact).

        Parameters
        ----------
        axle_loads : array_like, shape (n_wheels,)
            Static load of each wheelset [N].
        """
        P = np.asarray(axle_loads, dtype=float)
        if self.kind == "rigid":
            return np.full(P.shape, math.inf)
        if self.stiffness is not None:
            return np.full(P.shape, float(self.stiffness))
        return np.array(
            [
                2.0 * hertz_stiffness(p / 2.0, self.wheel_radius, self.hertz, self.rail_radius)
                for p in P
            ]
        )
