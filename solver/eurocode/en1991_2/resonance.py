"""Resonance speeds of a regular train (EN 1991-2 6.4.6.2, Annex E).

SI units: lengths in m, speeds in m/s, frequencies in Hz, damping ratios as fractions
of critical. Sources and statuses: ``docs/eurocode-data.md``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from solver._validate import positive

FloatArray = npt.NDArray[np.float64]


def resonance_speeds(f: float, D: float, i_max: int = 4) -> FloatArray:
    """Resonance speeds v_i = f·D/i (EN 1991-2 6.4.6.2, Annex E).

    Parameters
    ----------
    f : float
        Natural frequency [Hz].
    D : float
        Regular spacing of the axle groups (coach length) [m].
    i_max : int, optional
        Highest order i (default 4).

    Returns
    -------
    ndarray, shape (i_max,)
        v_i for i = 1 .. i_max [m/s], decreasing.
    """
    positive("f", f, "Hz")
    positive("D", D, "m")
    if isinstance(i_max, bool) or not isinstance(i_max, int) or i_max < 1:
        raise ValueError(f"i_max = {i_max!r}: expected an integer >= 1 [-]")
    return f * D / np.arange(1, i_max + 1, dtype=np.float64)
