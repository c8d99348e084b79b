"""Eurocode clauses for railway-bridge dynamics: one pure function per clause.

:mod:`~solver.eurocode.en1991_2` (EN 1991-2: damping, Φ, L_Φ, LM71, n0 limits, Figure 6.9,
Annex C), :mod:`~solver.eurocode.en1990_a2` (EN 1990 A2.4.4: deck acceleration, comfort,
deflection limits) and :mod:`~solver.provenance`. Every table is module-level data
with a :class:`Provenance` and can be overridden; see ``docs/eurocode-data.md``.
"""

from solver.eurocode.en1990_a2 import (
    DeflectionLimit,
    b_v,
    delta_limit_comfort,
    delta_limit_l600,
    gamma_deck,
    span_factor,
)
from solver.eurocode.en1991_2 import (
    DynamicAnalysisDecision,
    LoadModel71,
    Phi2,
    Phi3,
    delta_zeta,
    determinant_length,
    dynamic_analysis_required,
    n0_lower,
    n0_simply_supported_from_deflection,
    n0_upper,
    n0_within_limits,
    phi_double_prime,
    phi_dyn_prime,
    phi_prime,
    resonance_speeds,
    zeta_design,
    zeta_table_6_6,
)
from solver.provenance import Provenance

__all__ = [
    "DeflectionLimit",
    "DynamicAnalysisDecision",
    "LoadModel71",
    "Phi2",
    "Phi3",
    "Provenance",
    "b_v",
    "delta_limit_comfort",
    "delta_limit_l600",
    "delta_zeta",
    "determinant_length",
    "dynamic_analysis_required",
    "gamma_deck",
    "n0_lower",
    "n0_simply_supported_from_deflection",
    "n0_upper",
    "n0_within_limits",
    "phi_double_prime",
    "phi_dyn_prime",
    "phi_prime",
    "resonance_speeds",
    "span_factor",
    "zeta_design",
    "zeta_table_6_6",
]
