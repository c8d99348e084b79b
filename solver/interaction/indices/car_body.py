"""Vertical car-body accelerations at the centre and the ends of rigid car bodies.

Bounce ``z`` positive downward [m], pitch ``θ`` positive when the front end goes down
[rad], so ``z_front = z + l_front θ`` and ``z_rear = z − l_rear θ`` (KTH report §2.7,
§3.1.4). Histories have shape (n_bodies, n_t), time last.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "CarBodyAcceleration",
    "car_body_acceleration",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class CarBodyAcceleration:
    """Vertical car-body accelerations at the centre and the ends, positive downward.

    Attributes
    ----------
    centre, front, rear : ndarray, shape (n_bodies, n_t)
        Acceleration [m/s²] at the centre of mass and at the front and rear points.
    """

    centre: FloatArray
    front: FloatArray
    rear: FloatArray

    def __post_init__(self) -> None:
        shapes = {np.shape(self.centre), np.shape(self.front), np.shape(self.rear)}
        if len(shapes) != 1 or np.ndim(self.centre) != 2:
            raise ValueError(
                f"centre, front, rear: expected equal shapes (n_bodies, n_t), got {shapes}"
            )

    def peak(self, mask: ArrayLike | None = None) -> FloatArray:
        """max |a| over the three points and the (masked) time [m/s²], shape (n_bodies,).

        ``mask`` shape (n_bodies, n_t) or (n_t,); a body with no sample selected gives NaN.
        """
        a = np.maximum(np.maximum(np.abs(self.centre), np.abs(self.front)), np.abs(self.rear))
        if mask is None:
            return np.asarray(a.max(axis=-1))
        m = np.broadcast_to(np.asarray(mask, dtype=bool), a.shape)
        out = np.where(m, a, -np.inf).max(axis=-1)
        return np.asarray(np.where(np.isfinite(out), out, np.nan))


def car_body_acceleration(
    acc_bounce: ArrayLike, acc_pitch: ArrayLike, lever_arms: ArrayLike
) -> CarBodyAcceleration:
    """Accelerations at the centre and the ends of rigid car bodies (KTH report §2.7, §3.1.4).

    ``a_front = a_z + l_front · a_θ``, ``a_rear = a_z − l_rear · a_θ`` (z positive downward,
    θ positive when the front end goes down). Unfiltered and unweighted, as in the report.

    Parameters
    ----------
    acc_bounce : array_like, shape (n_bodies, n_t)
        Bounce acceleration at the centre of mass [m/s²].
    acc_pitch : array_like, shape (n_bodies, n_t)
        Pitch acceleration [rad/s²].
    lever_arms : array_like, shape (2,) or (n_bodies, 2)
        ``(l_front, l_rear)``: distances from the centre of mass to the front and rear
        evaluation points [m], ≥ 0 (e.g. half the car-body length).

    Returns
    -------
    CarBodyAcceleration
    """
    az = np.asarray(acc_bounce, dtype=np.float64)
    ap = np.asarray(acc_pitch, dtype=np.float64)
    if az.ndim != 2 or ap.shape != az.shape:
        raise ValueError(
            f"acc_bounce, acc_pitch: expected equal shapes (n_bodies, n_t), got {az.shape} "
            f"and {ap.shape}"
        )
    arms = np.asarray(lever_arms, dtype=np.float64)
    if arms.shape == (2,):
        arms = np.broadcast_to(arms, (az.shape[0], 2))
    if arms.shape != (az.shape[0], 2):
        raise ValueError(
            f"lever_arms: expected shape (2,) or ({az.shape[0]}, 2), got {arms.shape} [m]"
        )
    if not np.all(np.isfinite(arms) & (arms >= 0)):
        raise ValueError(f"lever_arms = {arms!r}: expected distances ≥ 0 [m]")
    l_front, l_rear = arms[:, :1], arms[:, 1:]
    return CarBodyAcceleration(az.copy(), az + l_front * ap, az - l_rear * ap)
