"""Wheel–rail contact laws (report 2.4).

Hertz's law for the normal contact of a wheel on the rail is ``F = C_H δ^{3/2}`` with the
compression ``δ`` [m]. ttbi linearises it at the static wheel load ``F0``:

``k_H = dF/dδ |_{F0} = 3/2 · C_H^{2/3} · F0^{1/3} = 3 F0^{1/3} / (2 G)``, with
``C_H = G^{-3/2}``,

where ``G`` [m/N^{2/3}] is the contact constant of a worn-profile wheel on a rail,
``G = 4.57e-8 · R^{-0.149}`` for a wheel of radius ``R`` [m] (Jenkins et al. 1974, the
form used in train–track interaction texts; ttbi data, UNVERIFIED against the report,
whose equation was lost). A 2-D model carries one wheelset per wheel DOF, i.e. two
wheels in parallel, each at half the axle load: ``k_C = 2 · k_H(F0/2)``.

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
    "HERTZ_G_COEFFICIENT",
    "HERTZ_G_EXPONENT",
    "ContactLaw",
    "hertz_constant",
    "hertz_stiffness",
]

FloatArray = npt.NDArray[np.float64]

#: ``G = HERTZ_G_COEFFICIENT · R^HERTZ_G_EXPONENT`` [m/N^{2/3}], R in m (UNVERIFIED).
HERTZ_G_COEFFICIENT = 4.57e-8
HERTZ_G_EXPONENT = -0.149
CONTACT_KINDS = ("hertz", "bilateral", "rigid")


def hertz_constant(wheel_radius: float) -> float:
    """Hertz contact constant ``G`` [m/N^{2/3}] of one wheel of radius ``R`` [m]."""
    positive("wheel_radius", wheel_radius, "m")
    return HERTZ_G_COEFFICIENT * wheel_radius**HERTZ_G_EXPONENT


def hertz_stiffness(wheel_load: float, wheel_radius: float = 0.46) -> float:
    """Linearised Hertz stiffness ``dF/dδ`` of ONE wheel at its static load [N/m].

    Parameters
    ----------
    wheel_load : float
        Static load of the wheel ``F0`` [N] (half the axle load).
    wheel_radius : float
        Wheel radius [m].
    """
    positive("wheel_load", wheel_load, "N")
    return 1.5 * wheel_load ** (1.0 / 3.0) / hertz_constant(wheel_radius)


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
    """

    kind: str = "hertz"
    wheel_radius: float = 0.46
    stiffness: float | None = None
    max_iterations: int = 30

    def __post_init__(self) -> None:
        if self.kind not in CONTACT_KINDS:
            raise ValueError(
                f"contact.kind = {self.kind!r}: expected one of {', '.join(CONTACT_KINDS)}"
            )
        positive("contact.wheel_radius", self.wheel_radius, "m")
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
        return np.array([2.0 * hertz_stiffness(p / 2.0, self.wheel_radius) for p in P])
