"""SI convention of the solver and the few conversions allowed at its edge.

Everything inside :mod:`solver` is in SI base units: metre [m], second [s], kilogram [kg],
newton [N], pascal [Pa], radian [rad]. Frequencies are given in hertz [Hz] where they are
named ``f``/``freq`` and in rad/s where they are named ``omega``. Damping ratios are
fractions of critical (0.01 = 1 %), never percent.

Symbol glossary (used across the package)

=========  ==========================================  ========
symbol     meaning                                     unit
=========  ==========================================  ========
``EI``     bending stiffness                           N m²
``m``      mass per unit length                        kg/m
``L``      span length                                 m
``v``      train speed                                 m/s
``P``      axle load                                   N
``zeta``   modal damping ratio                         –
``f``      natural frequency                           Hz
``phi``    mass-normalised mode shape                  kg^-1/2
``q``      modal coordinate                            kg^1/2 m
=========  ==========================================  ========

Unit conversions for people (km/h, kN, t, mm) belong to the Excel and CLI layers; the
helpers below exist so that those layers convert in one place.
"""

from __future__ import annotations

GRAVITY = 9.81
"""Standard acceleration of gravity used for weights [m/s²]."""

KMH_PER_MS = 3.6
"""km/h in one m/s."""


def kmh_to_ms(v_kmh: float) -> float:
    """Convert a speed from km/h to m/s."""
    return v_kmh / KMH_PER_MS


def ms_to_kmh(v_ms: float) -> float:
    """Convert a speed from m/s to km/h."""
    return v_ms * KMH_PER_MS
