"""Worksheet functions: the values of the solver functions they wrap, in the units of the
cells (m, km/h, Hz, %, GN·m², t/m, mm), and a text instead of a traceback for a bad
argument.

References: the solver functions called directly (second call, SI), and for the first
frequency also the closed form f1 = π/(2L²)·√(EI/m) of a simply supported beam.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import xlwings as xw

from solver.eurocode.en1990_a2 import delta_limit_comfort
from solver.eurocode.en1991_2 import (
    Phi2,
    Phi3,
    delta_zeta,
    n0_lower,
    n0_upper,
    resonance_speeds,
    zeta_table_6_6,
)
from solver.model.bridge import Bridge
from solver.moving_force.modal import compute_modes
from ttbi_excel.excel import udfs


def test_decorators_leave_plain_functions_off_windows() -> None:
    """On Linux xlwings' @func is a no-op: the UDFs are the Python functions."""
    assert xw.func(len) is len
    for name in udfs.__all__:
        f = getattr(udfs, name)
        assert callable(f) and f.__name__ == name and f.__doc__


def test_first_frequency_simply_supported_closed_form() -> None:
    """One 20 m span, EI 100.62 GN·m², 36.6 t/m: π/(2L²)√(EI/m); the FE modes agree to
    1e-6 (Hermite elements, 20 of them: eigenvalue error O(h⁴))."""
    L, EI, m = 20.0, 100.62, 36.6
    exact = math.pi / (2 * L**2) * math.sqrt(EI * 1e9 / (m * 1e3))
    assert udfs.ttbi_first_frequency(L, EI, m) == pytest.approx(exact, rel=1e-6)


def test_first_frequency_of_spans_equals_the_solver() -> None:
    """Three continuous 25 m spans given as a range, as the modal solver computes them."""
    spans = [[25.0, 25.0, 25.0]]
    got = udfs.ttbi_first_frequency(spans, 80.0, 30.0, True)
    b = Bridge.uniform([25.0] * 3, EI=80e9, mass=30e3, damping=0.0, continuous=True)
    # the same solver call; ARPACK's start vector leaves ~1e-15 differences
    assert got == pytest.approx(compute_modes(b, n_modes=1).frequencies[0], rel=1e-12)
    chain = udfs.ttbi_first_frequency([25.0, 25.0, None], 80.0, 30.0, "no")
    assert chain == pytest.approx(udfs.ttbi_first_frequency(25.0, 80.0, 30.0), rel=1e-9)


@pytest.mark.parametrize(
    "material", ["steel", "composite", "prestressed", "reinforced", "filler beam"]
)
@pytest.mark.parametrize("L", [5.0, 15.0, 20.0, 40.0])
def test_damping_table_6_6(material: str, L: float) -> None:
    assert udfs.ttbi_damping(material, L) == 100 * zeta_table_6_6(material, L)


def test_damping_values_in_percent() -> None:
    """Table 6.6 read in %: steel 0.5 + 0.125 (20 − L), prestressed 1.0 + 0.07 (20 − L)."""
    assert udfs.ttbi_damping("steel", 10.0) == pytest.approx(1.75)
    assert udfs.ttbi_damping("prestressed", 30.0) == pytest.approx(1.0)
    assert udfs.ttbi_damping("reinforced", 10.0) == pytest.approx(2.2)


@pytest.mark.parametrize("L", [5.0, 10.0, 20.0, 29.0, 35.0])
def test_delta_zeta(L: float) -> None:
    assert udfs.ttbi_delta_zeta(L) == 100 * delta_zeta(L)


@pytest.mark.parametrize("L", [2.0, 4.0, 10.0, 20.0, 50.0, 100.0])
def test_phi2_phi3(L: float) -> None:
    assert udfs.ttbi_phi2(L) == Phi2(L)
    assert udfs.ttbi_phi3(L) == Phi3(L)


@pytest.mark.parametrize(
    ("L", "V", "n", "cont", "comfort"),
    [
        (20.0, 200.0, 1, False, "very good"),
        (20.0, 320.0, 1, False, "good"),
        (25.0, 300.0, 3, True, "acceptable"),
        (40.0, 160.0, 3, False, "very good"),
    ],
)
def test_deflection_limit(L: float, V: float, n: int, cont: bool, comfort: str) -> None:
    from solver.eurocode.en1990_a2 import b_v

    want = delta_limit_comfort(L, V / 3.6, n, cont, b_v(comfort))
    assert udfs.ttbi_deflection_limit(L, V, float(n), cont, comfort) == pytest.approx(
        1e3 * want.delta_max, rel=1e-12
    )
    assert udfs.ttbi_deflection_limit_provisional(L, V, float(n), cont, comfort) is want.provisional
    assert udfs.ttbi_deflection_l600(L) == pytest.approx(1e3 * L / 600, rel=1e-12)


def test_resonance_speeds_row_in_kmh() -> None:
    """v_i = f·D/i: 5 Hz, 25 m coaches → 450, 225, 150, 112.5 km/h as one row."""
    got = udfs.ttbi_resonance_speeds(5.0, 25.0)
    assert np.allclose(got, [[450.0, 225.0, 150.0, 112.5]])
    assert np.allclose(got[0], 3.6 * resonance_speeds(5.0, 25.0, 4))
    assert len(udfs.ttbi_resonance_speeds(5.0, 25.0, 2.0)[0]) == 2


@pytest.mark.parametrize("L", [4.0, 10.0, 20.0, 21.0, 60.0, 100.0])
def test_frequency_limits(L: float) -> None:
    assert udfs.ttbi_n0_lower(L) == n0_lower(L)
    assert udfs.ttbi_n0_upper(L) == n0_upper(L)
    mid = 0.5 * (n0_lower(L) + n0_upper(L))
    assert udfs.ttbi_n0_within(mid, L) is True
    assert udfs.ttbi_n0_within(2 * n0_upper(L), L) is False


@pytest.mark.parametrize(
    ("call", "needle"),
    [
        (lambda: udfs.ttbi_first_frequency(-20.0, 100.0, 36.0), "spans = -20.0: expected > 0"),
        (lambda: udfs.ttbi_first_frequency(20.0, 100.0, 0.0), "mass = 0.0: expected > 0"),
        (lambda: udfs.ttbi_first_frequency(20.0, "stiff", 36.0), "EI = 'stiff'"),
        (lambda: udfs.ttbi_first_frequency([None, None], 100.0, 36.0), "all cells empty"),
        (lambda: udfs.ttbi_damping("wood", 20.0), "material = 'wood'"),
        (lambda: udfs.ttbi_damping("steel", None), "L = (empty cell)"),
        (lambda: udfs.ttbi_deflection_limit(20.0, 320.0, 1.5), "whole number"),
        (lambda: udfs.ttbi_deflection_limit(20.0, 320.0, 1, "maybe"), "TRUE/FALSE"),
        (lambda: udfs.ttbi_deflection_limit(20.0, 500.0), "V = 500.0: expected <= 350 [km/h]"),
        (lambda: udfs.ttbi_n0_lower(150.0), "4 <= L <= 100"),
        (lambda: udfs.ttbi_resonance_speeds(5.0, 0.0), "D = 0.0"),
    ],
)
def test_bad_arguments_give_text(call: object, needle: str) -> None:
    """A bad cell gives 'ttbi error: name = value: expected …', never an exception."""
    got = call()  # type: ignore[operator]
    assert isinstance(got, str) and got.startswith(udfs.ERROR_PREFIX), got
    assert needle in got, got


def test_version() -> None:
    assert isinstance(udfs.ttbi_version(), str) and udfs.ttbi_version()
