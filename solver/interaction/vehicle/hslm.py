"""HSLM vehicle data and rules: Table 2.1 of the report and its extension to A1 … A10.

This module owns the vehicle data of the KTH report (Arvidsson & Andersson 2017, §2.1):
:class:`ReportTable21` / :data:`REPORT_TABLE_2_1` (the A1 and A10 columns of Table 2.1),
the rules derived by ttbi that extend them to every HSLM-A train
(:class:`HSLMVehicleRules` / :data:`HSLM_VEHICLE_RULES`, with the two damping definitions
:data:`DAMPING_DEFINITIONS` and :func:`bounce_damping_ratios`), and the result,
:func:`hslm_vehicle_properties` and :data:`HSLM_VEHICLE_TABLE` (the three car types of
each train as :class:`HSLMVehicleProperties`). The articulated train built from these
properties is :func:`solver.interaction.vehicle.hslm_train.hslm_a_vehicle`; the rules are
explained in ``docs/vehicles.md``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
import numpy.typing as npt
import scipy.optimize

from solver._validate import in_range, positive
from solver.interaction.vehicle.builders import CarProperties
from solver.model.trains import HSLM_A_TABLE, HSLMAParameters
from solver.units import GRAVITY

__all__ = [
    "DAMPING_DEFINITIONS",
    "HSLM_VEHICLE_RULES",
    "HSLM_VEHICLE_TABLE",
    "REPORT_TABLE_2_1",
    "HSLMVehicleProperties",
    "HSLMVehicleRules",
    "ReportTable21",
    "bounce_damping_ratios",
    "hslm_vehicle_properties",
]

FloatArray = npt.NDArray[np.float64]

_REPORT = "Arvidsson & Andersson (2017), KTH TRITA-BKN Report 165"
_FROM_TABLE = f"Table 2.1 of the report ({_REPORT})"
_FROM_TEXT = "report §2.1 text"
_DERIVED = "derived by ttbi"


@dataclass(frozen=True)
class ReportTable21:
    """Table 2.1 of the report: the HSLM vehicle properties given for A1 and A10.

    Pairs are ``(A1, A10)``. Arvidsson & Andersson (2017), KTH TRITA-BKN Report 165, §2.1.

    Parameters
    ----------
    numbers : tuple of int
        The HSLM-A numbers of the two columns. Default (1, 10).
    D : tuple of float
        Coach length D of those trains [m] (EN 1991-2 Table 6.3). Default (18, 27).
    P : tuple of float
        Axle load P of those trains [N] (EN 1991-2 Table 6.3). Default (170e3, 210e3).
    mc_central, mc_side, mc_power : tuple of float
        Car-body masses [kg]. Defaults (27 160, 35 310), (40 740, 52 970), (54 320, 70 630).
    Ic_central, Ic_side, Ic_power : tuple of float
        Car-body pitch inertias [kg m²]. Defaults (0.91e6, 2.49e6), (1.02e6, 3.06e6),
        (1.33e6, 1.72e6).
    mb : float
        Bogie mass, all car types [kg]. Default 3500.
    Ib : float
        Bogie pitch inertia, central and side cars [kg m²]. Default 1240.
    Ib_power : float
        Bogie pitch inertia, power cars [kg m²]. Default 2700.
    mw : float
        Wheelset mass [kg]. Default 2000.
    kp : tuple of float
        Primary stiffness per wheelset [N/m] (see :class:`CarProperties`).
        Default (1.4e6, 1.3e6).
    source : str
        Provenance string.
    """

    numbers: tuple[int, int] = (1, 10)
    D: tuple[float, float] = (18.0, 27.0)
    P: tuple[float, float] = (170e3, 210e3)
    mc_central: tuple[float, float] = (27160.0, 35310.0)
    mc_side: tuple[float, float] = (40740.0, 52970.0)
    mc_power: tuple[float, float] = (54320.0, 70630.0)
    Ic_central: tuple[float, float] = (0.91e6, 2.49e6)
    Ic_side: tuple[float, float] = (1.02e6, 3.06e6)
    Ic_power: tuple[float, float] = (1.33e6, 1.72e6)
    mb: float = 3500.0
    Ib: float = 1240.0
    Ib_power: float = 2700.0
    mw: float = 2000.0
    kp: tuple[float, float] = (1.4e6, 1.3e6)
    source: str = _FROM_TABLE

    def __post_init__(self) -> None:
        if self.numbers[0] == self.numbers[1]:
            raise ValueError(f"numbers = {self.numbers!r}: expected two different trains")
        if self.D[0] == self.D[1]:
            raise ValueError(f"D = {self.D!r}: expected two different coach lengths [m]")
        for fname, unit in (
            ("D", "m"),
            ("P", "N"),
            ("mc_central", "kg"),
            ("mc_side", "kg"),
            ("mc_power", "kg"),
            ("Ic_central", "kg m²"),
            ("Ic_side", "kg m²"),
            ("Ic_power", "kg m²"),
            ("kp", "N/m"),
        ):
            pair = getattr(self, fname)
            if len(pair) != 2:
                raise ValueError(f"{fname} = {pair!r}: expected a pair (A1, A10) [{unit}]")
            positive(f"{fname}[0]", pair[0], unit)
            positive(f"{fname}[1]", pair[1], unit)
        positive("mb", self.mb, "kg")
        positive("Ib", self.Ib, "kg m²")
        positive("Ib_power", self.Ib_power, "kg m²")
        positive("mw", self.mw, "kg")


REPORT_TABLE_2_1 = ReportTable21()
"""Table 2.1 of the report (A1 and A10 columns). Pass a modified copy
(``dataclasses.replace``) to :func:`hslm_vehicle_properties` to override."""


DAMPING_DEFINITIONS: tuple[str, ...] = ("element", "modal")
"""The allowed values of :attr:`HSLMVehicleRules.damping_definition`."""


@dataclass(frozen=True)
class HSLMVehicleRules:
    """The rules that turn Table 2.1 into properties for every HSLM-A train.

    Targets quoted from the text of report §2.1; rules derived by ttbi (see
    ``docs/vehicles.md``).

    Parameters
    ----------
    body_bounce_frequency : float
        Car-body bounce target [Hz] (report §2.1: 0.7 Hz); sets ks. Default 0.7.
    zeta_primary : float
        Primary damping ratio [-] (report §2.1: 20 %). Default 0.20.
    zeta_secondary : float
        Secondary damping ratio [-] (report §2.1: 15 %). Default 0.15.
    damping_definition : str
        How the two ratios become dashpots (docs/vehicles.md, "Damping definition"):
        ``"element"`` (default): each suspension stage as a single oscillator on its own,
        ``cp = 2 ζp √(kp·mb/2)``, ``cs = 2 ζs √(ks·m1)``; ``"modal"``: cp and cs tuned so
        that the damped uniform-bounce modes of the train on clamped wheels have the ratios
        −Re λ/|λ| = ζs (car-body bounce) and ζp (bogie bounce). The report's pair 20 % /
        15 % is not reachable as modal ratios with non-negative dashpots (the secondary
        damper that gives the body 15 % alone gives the bogie 26–42 %), so ``"modal"``
        with the report's values raises ``ValueError``.
    side_mass_factor : float
        mc_side / mc_central [-] (derived by ttbi from Table 2.1). Default 1.5.
    power_mass_factor : float
        mc_power / mc_central [-] (derived by ttbi from Table 2.1). Default 2.0.
    kcc : float
        Vertical coupling stiffness between adjacent car-body ends at an articulation [N/m]
        (report: kcc ≫ ks; value chosen by ttbi). Default 1e8.
    bogie_reference_wheelbase : float
        Wheelbase of the bogies that Table 2.1's trailer Ib belongs to [m] (A1 and A10,
        d = 2 m). Default 2.0.
    scale_bogie_inertia : bool
        True (default): trailer Ib = Table Ib · (d / bogie_reference_wheelbase)², the
        rigid-rectangle formula with a length proportional to the wheelbase d, so trains
        with d ≠ 2 m keep the 7–8 Hz bogie pitch; False: Table Ib for every train.
    """

    body_bounce_frequency: float = 0.7
    zeta_primary: float = 0.20
    zeta_secondary: float = 0.15
    damping_definition: str = "element"
    side_mass_factor: float = 1.5
    power_mass_factor: float = 2.0
    kcc: float = 1e8
    bogie_reference_wheelbase: float = 2.0
    scale_bogie_inertia: bool = True

    def __post_init__(self) -> None:
        positive("body_bounce_frequency", self.body_bounce_frequency, "Hz")
        in_range("zeta_primary", self.zeta_primary, 0.0, 1.0, "-")
        in_range("zeta_secondary", self.zeta_secondary, 0.0, 1.0, "-")
        if self.damping_definition not in DAMPING_DEFINITIONS:
            raise ValueError(
                f"damping_definition = {self.damping_definition!r}: expected one of "
                f"{DAMPING_DEFINITIONS!r}"
            )
        positive("side_mass_factor", self.side_mass_factor, "-")
        positive("power_mass_factor", self.power_mass_factor, "-")
        positive("kcc", self.kcc, "N/m")
        positive("bogie_reference_wheelbase", self.bogie_reference_wheelbase, "m")


HSLM_VEHICLE_RULES = HSLMVehicleRules()
"""The default derivation rules of :func:`hslm_vehicle_properties`."""


@dataclass(frozen=True)
class HSLMVehicleProperties:
    """Properties of the three car types of one HSLM-A train, with their provenance.

    Parameters
    ----------
    central : CarProperties
        Central (intermediate) articulated carriage; its ks, cs are per Jacobs bogie.
    side : CarProperties
        Side (end) carriage: conventional bogie at the outer end, Jacobs bogie inside.
    power : CarProperties
        Leading/trailing power car (conventional, two bogies).
    kcc : float
        Vertical coupling stiffness between car-body ends at each Jacobs bogie [N/m].
    side_cg_fraction : float
        Position of the side car's centre of mass behind its outer bogie centre, as a
        fraction of the distance from the outer bogie centre to the Jacobs bogie centre
        [-], in (0, 1).
    provenance : Mapping[str, str]
        Field name (``"mc"``, ``"Ic"``, ``"mb"``, ``"Ib"``, ``"mw"``, ``"kp"``, ``"cp"``,
        ``"ks"``, ``"cs"``, ``"kcc"``, ``"side_cg_fraction"``) → where the value comes from.
    """

    central: CarProperties
    side: CarProperties
    power: CarProperties
    kcc: float
    side_cg_fraction: float
    provenance: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for fname in ("central", "side", "power"):
            if not isinstance(getattr(self, fname), CarProperties):
                raise ValueError(f"{fname} = {getattr(self, fname)!r}: expected CarProperties")
        positive("kcc", self.kcc, "N/m")
        positive("side_cg_fraction", self.side_cg_fraction, "-")
        if not self.side_cg_fraction < 1.0:
            raise ValueError(
                f"side_cg_fraction = {self.side_cg_fraction!r}: expected a number in (0, 1) [-]"
            )
        object.__setattr__(self, "provenance", MappingProxyType(dict(self.provenance)))


def _derived_central_mass(P: float, report: ReportTable21) -> float:
    """mc_central = 2 (P/g − mw) − mb: the mass that gives axle load P at a Jacobs bogie."""
    return 2.0 * (P / GRAVITY - report.mw) - report.mb


def _secondary_stiffness(f: float, m_body: float, mb: float, kp: float) -> float:
    """ks per bogie whose bounce quarter-model has its lower frequency at f [Hz].

    Two masses on clamped wheels: m_body (car-body mass per bogie) on ks over mb on 2·kp.
    The lower root of det(K − ω²M) = 0 is ω when ks = ω² m_body (k2 − ω² mb) /
    (k2 − ω² (m_body + mb)), k2 = 2 kp.
    """
    w2 = (2.0 * math.pi * f) ** 2
    k2 = 2.0 * kp
    den = k2 - w2 * (m_body + mb)
    if not den > 0.0:
        raise ValueError(
            f"kp = {kp!r}: the primary suspension is too soft for a car-body bounce of "
            f"{f!r} Hz (expected 2 kp > (2π f)² (m_body + mb)) [N/m]"
        )
    return w2 * m_body * (k2 - w2 * mb) / den


def bounce_damping_ratios(
    m_body: float, mb: float, kp: float, ks: float, cp: float, cs: float
) -> tuple[float, float]:
    """Damping ratios (car-body bounce, bogie bounce) of the uniform-bounce subsystem [-].

    The two-mass model "m_body on ks, cs over mb on 2 kp, 2 cp" on clamped wheels; in an
    HSLM-A train built by the rules every body bounces on this subsystem when the whole
    train bounces uniformly, so its two damped modes are exact modes of the train. Ratios
    ``−Re λ / |λ|`` of its state-space eigenvalues ``λ``, ordered by ``|λ|``.

    Parameters
    ----------
    m_body : float
        Car-body mass per bogie [kg].
    mb : float
        Bogie mass [kg].
    kp, cp : float
        Primary stiffness [N/m] and damping [N s/m] per wheelset.
    ks, cs : float
        Secondary stiffness [N/m] and damping [N s/m] per bogie.
    """
    M = np.array([m_body, mb])
    K = np.array([[ks, -ks], [-ks, ks + 2.0 * kp]])
    C = np.array([[cs, -cs], [-cs, cs + 2.0 * cp]])
    A = np.zeros((4, 4))
    A[:2, 2:] = np.eye(2)
    A[2:, :2] = -K / M[:, None]
    A[2:, 2:] = -C / M[:, None]
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0.0]
    if lam.size != 2:
        # an overdamped pair: no oscillating mode to give a ratio to
        return (math.inf, math.inf)
    lam = lam[np.argsort(np.abs(lam))]
    z = -lam.real / np.abs(lam)
    return float(z[0]), float(z[1])


def _modal_suspension_damping(
    m_body: float, mb: float, kp: float, ks: float, zeta_body: float, zeta_bogie: float
) -> tuple[float, float]:
    """(cp, cs) [N s/m] that give :func:`bounce_damping_ratios` = (zeta_body, zeta_bogie).

    Solved with ``scipy.optimize.least_squares`` on cp, cs ≥ 0 from the element values;
    raises ``ValueError`` when the pair is not reachable with non-negative dashpots.
    """
    scale_p = 2.0 * math.sqrt(kp * mb / 2.0)
    scale_s = 2.0 * math.sqrt(ks * m_body)
    target = np.array([zeta_body, zeta_bogie])

    def residual(x: FloatArray) -> FloatArray:
        z = bounce_damping_ratios(m_body, mb, kp, ks, x[0] * scale_p, x[1] * scale_s)
        return np.minimum(np.asarray(z), 10.0) - target

    sol = scipy.optimize.least_squares(
        residual,
        x0=np.array([max(zeta_bogie, 1e-3), max(zeta_body, 1e-3)]),
        bounds=(0.0, np.inf),
        xtol=1e-15,
        ftol=1e-15,
        gtol=1e-15,
    )
    if np.max(np.abs(sol.fun)) > 1e-9:
        # with cp = 0 the bogie ratio is the smallest the body target allows
        z_min = _bogie_ratio_without_primary_damping(m_body, mb, kp, ks, zeta_body)
        raise ValueError(
            f"zeta_primary = {zeta_bogie!r}: with damping_definition = 'modal' and "
            f"zeta_secondary = {zeta_body!r}, the bogie bounce ratio cannot be below "
            f"{z_min:.3f} with non-negative dampers (the secondary damper that gives the "
            "car body its ratio already damps the bogie); expected a reachable pair, or "
            "damping_definition = 'element' [-]"
        )
    return float(sol.x[0] * scale_p), float(sol.x[1] * scale_s)


def _bogie_ratio_without_primary_damping(
    m_body: float, mb: float, kp: float, ks: float, zeta_body: float
) -> float:
    """Bogie-bounce ratio [-] when cs alone gives the car-body bounce ``zeta_body``."""
    scale_s = 2.0 * math.sqrt(ks * m_body)

    def body(x: float) -> float:
        return bounce_damping_ratios(m_body, mb, kp, ks, 0.0, x * scale_s)[0] - zeta_body

    # the body ratio grows with cs from 0 up to a maximum; search its rising branch
    xs = np.linspace(0.0, 4.0, 401)
    vals = np.array([body(float(x)) for x in xs])
    above = np.nonzero(vals >= 0.0)[0]
    if len(above) == 0 or above[0] == 0:
        return math.nan
    x = scipy.optimize.brentq(body, xs[above[0] - 1], xs[above[0]], xtol=1e-14)
    return bounce_damping_ratios(m_body, mb, kp, ks, 0.0, x * scale_s)[1]


def hslm_vehicle_properties(
    number: int,
    table: Mapping[int, HSLMAParameters] = HSLM_A_TABLE,
    report: ReportTable21 = REPORT_TABLE_2_1,
    rules: HSLMVehicleRules = HSLM_VEHICLE_RULES,
) -> HSLMVehicleProperties:
    """Vehicle properties of HSLM-A ``number`` from Table 2.1 of the report and ttbi's rules.

    Rules (all "derived by ttbi" except where Table 2.1 or the report's text is cited):

    * mc_central = 2 (P/g − mw) − mb (Jacobs axle load = P); mc_side =
      ``side_mass_factor``·mc_central; mc_power = ``power_mass_factor``·mc_central.
    * Ic = mc L²/12 with an equivalent length L linear in the coach length D through the
      lengths that reproduce Table 2.1's Ic at A1 and A10 (with the derived masses), per car
      type.
    * mb, mw, power-car Ib: Table 2.1. Trailer Ib: Table 2.1 × (d / 2 m)² (see
      :class:`HSLMVehicleRules`).
    * kp linear in the train number between Table 2.1's A1 and A10 values.
    * ks per bogie such that the two-mass bounce model "m1 on ks over mb on 2 kp" (wheels
      clamped) has its lower frequency at the target f = ω/2π:
      ks = ω² m1 (2 kp − ω² mb) / (2 kp − ω² (m1 + mb)), with the car-body mass per bogie
      m1 = mc/2 (power), mc/1.5 (side: one full bogie plus half a Jacobs bogie), mc/1
      (central: two halves of Jacobs bogies).
    * ``damping_definition = "element"``: cp = 2 ζp √(kp·mb/2) (bogie mass per
      wheelset); cs = 2 ζs √(ks·m1). ``"modal"``: cp, cs such that
      :func:`bounce_damping_ratios` (the uniform-bounce modes) gives ζs and ζp.
    * side_cg_fraction = 1/3: the side car puts twice the weight on its outer bogie as on
      its Jacobs bogie, as one full bogie against half a Jacobs bogie.

    Parameters
    ----------
    number : int
        HSLM-A number, a key of ``table``.
    table : Mapping[int, HSLMAParameters], optional
        EN 1991-2 Table 6.3 data (P, D, d); default :data:`solver.model.trains.HSLM_A_TABLE`.
    report : ReportTable21, optional
        Table 2.1 data; default :data:`REPORT_TABLE_2_1`.
    rules : HSLMVehicleRules, optional
        Derivation rules; default :data:`HSLM_VEHICLE_RULES`.

    Returns
    -------
    HSLMVehicleProperties
    """
    _check_hslm_number(number, table)
    p = table[number]
    anchors = report.numbers
    is_anchor = number in anchors and math.isclose(p.D, report.D[anchors.index(number)])
    cars = _derived_cars(number, p, report, rules)
    return HSLMVehicleProperties(
        central=cars["central"],
        side=cars["side"],
        power=cars["power"],
        kcc=rules.kcc,
        side_cg_fraction=0.5 / 1.5,
        provenance=_derived_provenance(number, p, is_anchor, rules),
    )


def _check_hslm_number(number: int, table: Mapping[int, HSLMAParameters]) -> None:
    """``number`` must be an integer key of ``table`` (an HSLM-A number)."""
    if isinstance(number, bool) or not isinstance(number, int) or number not in table:
        raise ValueError(f"number = {number!r}: expected one of {sorted(table)} [-]")


def _derived_cars(
    number: int, p: HSLMAParameters, report: ReportTable21, rules: HSLMVehicleRules
) -> dict[str, CarProperties]:
    """Central, side and power car of HSLM-A ``number`` by the rules of the properties.

    The rules are those of :func:`hslm_vehicle_properties`; keys ``"central"``, ``"side"``,
    ``"power"``.
    """
    anchors = report.numbers
    factors = {"central": 1.0, "side": rules.side_mass_factor, "power": rules.power_mass_factor}
    supports = {"central": 1.0, "side": 1.5, "power": 2.0}
    inertia_pairs = {
        "central": report.Ic_central,
        "side": report.Ic_side,
        "power": report.Ic_power,
    }
    mcc = _derived_central_mass(p.P, report)
    if not mcc > 0.0:
        raise ValueError(
            f"P = {p.P!r}: gives a central car-body mass 2 (P/g − mw) − mb = {mcc!r} kg, "
            "expected a positive mass (a vehicle without mass) [N]"
        )
    anchor_mcc = [_derived_central_mass(P, report) for P in report.P]
    s = (p.D - report.D[0]) / (report.D[1] - report.D[0])
    t = (number - anchors[0]) / (anchors[1] - anchors[0])
    kp = report.kp[0] + t * (report.kp[1] - report.kp[0])
    positive("kp (interpolated)", kp, "N/m")
    cp_element = 2.0 * rules.zeta_primary * math.sqrt(kp * report.mb / 2.0)
    Ib_trailer = report.Ib * (
        (p.d / rules.bogie_reference_wheelbase) ** 2 if rules.scale_bogie_inertia else 1.0
    )
    cars: dict[str, CarProperties] = {}
    for kind, factor in factors.items():
        mc = factor * mcc
        lengths = [
            math.sqrt(12.0 * inertia_pairs[kind][i] / (factor * anchor_mcc[i])) for i in (0, 1)
        ]
        L = lengths[0] + s * (lengths[1] - lengths[0])
        positive(f"equivalent length of the {kind} car body (interpolated)", L, "m")
        m1 = mc / supports[kind]
        ks = _secondary_stiffness(rules.body_bounce_frequency, m1, report.mb, kp)
        if rules.damping_definition == "modal":
            cp, cs = _modal_suspension_damping(
                m1, report.mb, kp, ks, rules.zeta_secondary, rules.zeta_primary
            )
        else:
            cp, cs = cp_element, 2.0 * rules.zeta_secondary * math.sqrt(ks * m1)
        cars[kind] = CarProperties(
            mc=mc,
            Ic=mc * L * L / 12.0,
            mb=report.mb,
            Ib=report.Ib_power if kind == "power" else Ib_trailer,
            mw=report.mw,
            kp=kp,
            cp=cp,
            ks=ks,
            cs=cs,
        )
    return cars


def _derived_provenance(
    number: int, p: HSLMAParameters, is_anchor: bool, rules: HSLMVehicleRules
) -> dict[str, str]:
    """Field name → where the value of :func:`hslm_vehicle_properties` comes from.

    ``is_anchor``: HSLM-A ``number`` is a column of Table 2.1 (A1 or A10), whose Ic and kp
    the rules reproduce exactly.
    """
    anchor = f"{_FROM_TABLE}, A{number}; reproduced exactly by the rule " if is_anchor else ""
    return {
        "mc": (
            f"{_DERIVED}: mc_central = 2 (P/g − mw) − mb with P = {p.P:g} N (report §2.1: "
            "car-body mass adjusted to the axle load), mc_side = "
            f"{rules.side_mass_factor:g} mc_central, mc_power = {rules.power_mass_factor:g} "
            "mc_central; reproduces Table 2.1 at A1 and A10 within 0.02 %"
        ),
        "Ic": (
            f"{anchor}{_DERIVED}: Ic = mc L²/12 (rigid rectangle, report §2.1), L linear in "
            "D between the A1 and A10 lengths of Table 2.1"
        ),
        "mb": _FROM_TABLE,
        "Ib": (
            f"{_FROM_TABLE} (power cars; trailers at d = {rules.bogie_reference_wheelbase:g} "
            "m)"
            + (
                f"; trailers {_DERIVED}: Ib·(d/{rules.bogie_reference_wheelbase:g} m)² with "
                f"d = {p.d:g} m"
                if rules.scale_bogie_inertia and p.d != rules.bogie_reference_wheelbase
                else ""
            )
        ),
        "mw": _FROM_TABLE,
        "kp": (
            f"{anchor}{_DERIVED}: per wheelset, linear in the train number between Table "
            "2.1's A1 and A10"
        ),
        "ks": (
            f"{_DERIVED}: per bogie, car-body bounce {rules.body_bounce_frequency:g} Hz "
            f"({_FROM_TEXT}) of m1 on ks over mb on 2 kp; m1 = mc/2, mc/1.5, mc (power, "
            "side, central)"
        ),
        "cp": (
            f"{_DERIVED}: 2 ζp √(kp mb/2), ζp = {rules.zeta_primary:g} ({_FROM_TEXT})"
            if rules.damping_definition == "element"
            else f"{_DERIVED}: bogie-bounce modal ratio ζp = {rules.zeta_primary:g} "
            f"({_FROM_TEXT}) of the uniform-bounce modes on clamped wheels"
        ),
        "cs": (
            f"{_DERIVED}: 2 ζs √(ks m1), ζs = {rules.zeta_secondary:g} ({_FROM_TEXT})"
            if rules.damping_definition == "element"
            else f"{_DERIVED}: car-body-bounce modal ratio ζs = {rules.zeta_secondary:g} "
            f"({_FROM_TEXT}) of the uniform-bounce modes on clamped wheels"
        ),
        "kcc": f"{_DERIVED}: kcc ≫ ks (report Figure 2.2), value {rules.kcc:g} N/m",
        "side_cg_fraction": (
            f"{_DERIVED}: outer bogie carries twice the Jacobs share of the side car body, so "
            "every axle carries P"
        ),
    }


HSLM_VEHICLE_TABLE: Mapping[int, HSLMVehicleProperties] = MappingProxyType(
    {n: hslm_vehicle_properties(n) for n in sorted(HSLM_A_TABLE)}
)
"""HSLM-A number → :class:`HSLMVehicleProperties` from :data:`REPORT_TABLE_2_1` and
:data:`HSLM_VEHICLE_RULES`. Read-only; pass ``properties=`` to :func:`hslm_a_vehicle` (e.g.
``dataclasses.replace`` of an entry) to override."""
