"""Friction and material parameters of the thesis, as immutable presets.

Every angle is stored in radians and every length in metres (SI inside the
library); the presets are built from the degrees and millimetres quoted in the
thesis's parameter tables, and :func:`deg` / :func:`rad` are the only
conversions.  A preset is never mutated: ``material.replace(zeta=deg(30))`` (or
``material.at_slope(30)``) returns a new object.

Presets
-------
``SAND_TAKAGI2011``, ``GLASS_FELIX2004``
    Chapter 3, table 1 (Rocha, Johnson & Gray 2019): angular sand calibrated on
    Takagi et al. (2011) and glass beads of Felix & Thomas (2004).
``GLASS_MANGENEY2007``
    The glass-bead friction law of Mangeney et al. (2007), chapter 3 section 4.5:
    the Pouliquen & Forterre (2002) law (Gamma = 0, beta* = beta, kappa = 1e-3)
    with L = 0.8 mm.
``GLASS_CONE``
    Chapter 4, table 1: glass beads on the cone, with beta* given directly.
:func:`bidisperse_mixture`
    Chapter 5, table 1 with the concentration weightings (3.14)-(3.17).

Derived quantities (chapter 3 unless stated)
--------------------------------------------
``mu1, mu2, mu3`` = tan(zeta1), tan(zeta2), tan(zeta3);
``gamma`` = (mu2 - tan zeta)/(tan zeta - mu1)  (ch. 3 eq. 3.10, ch. 5 eq. 3.20);
``beta_star`` = Lambda beta - Gamma (ch. 3 eq. 2.14), or the value given
directly (ch. 4 table 1, or beta* = beta in the Pouliquen & Forterre variant).
The thickness thresholds h_stop, h*, h_start and the viscosity coefficient nu
are in :mod:`thesislib.friction`, which owns every friction formula.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

G_EARTH = 9.81  # m s^-2


def deg(angle_deg: float) -> float:
    """Degrees -> radians (the library's angle unit)."""
    return math.radians(angle_deg)


def rad(angle_rad: float) -> float:
    """Radians -> degrees (for figures and tables only)."""
    return math.degrees(angle_rad)


@dataclass(frozen=True)
class Material:
    """Parameters of the basal friction law and of the granular material.

    Parameters
    ----------
    name : str
        Human-readable label.
    zeta : float
        Slope angle [rad].
    zeta1, zeta2 : float
        Friction angles of the h_stop curve, mu1 = tan zeta1, mu2 = tan zeta2 [rad].
    zeta3 : float or None
        Friction angle of the h_start curve, mu3 = tan zeta3 [rad]; ``None`` when
        the source gives no static law (chapter 5 uses the dynamic law only).
    beta : float
        Flow-rule coefficient, Fr = beta h/h_stop - Gamma [-].
    L : float
        Characteristic length of the h_stop curve [m].
    Gamma : float
        Flow-rule offset (Forterre & Pouliquen 2003) [-].
    Lambda : float or None
        h* = Lambda h_stop (Edwards et al. 2019); used when ``beta_star_given`` is
        ``None`` to set beta* = Lambda beta - Gamma.
    beta_star_given : float or None
        Transition Froude number given directly (chapter 4 table 1; the
        Pouliquen & Forterre 2002 variant sets beta* = beta).
    kappa : float
        Power of the intermediate-friction interpolation (ch. 3 eq. 2.12).
    d : float or None
        Particle diameter [m].
    rho : float
        Bulk density [kg m^-3].
    g : float
        Gravitational acceleration [m s^-2].
    source : str
        Where the values come from.
    """

    name: str
    zeta: float
    zeta1: float
    zeta2: float
    zeta3: float | None
    beta: float
    L: float
    Gamma: float = 0.0
    Lambda: float | None = None
    beta_star_given: float | None = None
    kappa: float = 1.0
    d: float | None = None
    rho: float = 1500.0
    g: float = G_EARTH
    source: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        def _positive(pname: str, value: float | None) -> None:
            if value is not None and not (np.isfinite(value) and value > 0):
                raise ValueError(f"{pname} must be a positive finite number, got {value!r}")

        for pname in ("zeta", "zeta1", "zeta2", "beta", "L", "rho", "g", "kappa"):
            _positive(pname, getattr(self, pname))
        _positive("zeta3", self.zeta3)
        _positive("d", self.d)
        _positive("Lambda", self.Lambda)
        _positive("beta_star_given", self.beta_star_given)
        if not self.Gamma >= 0:
            raise ValueError(f"Gamma must be >= 0, got {self.Gamma!r}")
        for pname in ("zeta", "zeta1", "zeta2", "zeta3"):
            v = getattr(self, pname)
            if v is not None and v >= math.pi / 2:
                raise ValueError(f"{pname} must lie in (0, 90) degrees, got {rad(v):.4g} deg")
        if not self.zeta1 < self.zeta2:
            raise ValueError(
                f"zeta1 must be smaller than zeta2, got zeta1 = {rad(self.zeta1):.4g} deg, "
                f"zeta2 = {rad(self.zeta2):.4g} deg"
            )
        if self.zeta3 is not None and not (self.zeta1 <= self.zeta3 <= self.zeta2):
            raise ValueError(
                f"zeta3 must lie in [zeta1, zeta2] = [{rad(self.zeta1):.4g}, {rad(self.zeta2):.4g}] deg, "
                f"got {rad(self.zeta3):.4g} deg"
            )
        if self.Lambda is None and self.beta_star_given is None:
            raise ValueError("give either Lambda (beta* = Lambda beta - Gamma) or beta_star_given")
        if self.beta_star <= 0:
            raise ValueError(
                f"beta* = Lambda beta - Gamma must be > 0 (Edwards et al. 2019), got {self.beta_star:.4g}; "
                f"Lambda must exceed (Gamma/beta) = {self.Gamma / self.beta:.4g}"
            )

    # ------------------------------------------------------------------ derived
    @property
    def mu1(self) -> float:
        return math.tan(self.zeta1)

    @property
    def mu2(self) -> float:
        return math.tan(self.zeta2)

    @property
    def mu3(self) -> float:
        if self.zeta3 is None:
            raise ValueError(f"material {self.name!r} has no static friction law (zeta3 is not given)")
        return math.tan(self.zeta3)

    @property
    def tan_zeta(self) -> float:
        return math.tan(self.zeta)

    @property
    def gamma(self) -> float:
        """gamma = (mu2 - tan zeta)/(tan zeta - mu1) (ch. 3 eq. 3.10); h_stop = gamma L.

        Defined (finite and > 0) for zeta1 < zeta < zeta2; another slope raises ValueError."""
        if not (self.zeta1 < self.zeta < self.zeta2 and self.mu1 < self.tan_zeta < self.mu2):
            raise ValueError(
                f"gamma (h_stop = gamma L) needs zeta1 < zeta < zeta2: zeta = {rad(self.zeta):.4g} deg must lie in "
                f"({rad(self.zeta1):.4g}, {rad(self.zeta2):.4g}) deg for {self.name!r}"
            )
        return (self.mu2 - self.tan_zeta) / (self.tan_zeta - self.mu1)

    @property
    def beta_star(self) -> float:
        """Transition Froude number between intermediate and dynamic friction."""
        if self.beta_star_given is not None:
            return self.beta_star_given
        return self.Lambda * self.beta - self.Gamma

    @property
    def Lambda_effective(self) -> float:
        """h*/h_stop implied by beta*: (beta* + Gamma)/beta (equals Lambda when given)."""
        return (self.beta_star + self.Gamma) / self.beta

    # --------------------------------------------------------------- modifiers
    def replace(self, **changes) -> "Material":
        """A copy with some parameters changed (the preset is left untouched)."""
        return dataclasses.replace(self, **changes)

    def at_slope(self, zeta_deg: float) -> "Material":
        """A copy at another slope angle, given in degrees."""
        return dataclasses.replace(self, zeta=deg(zeta_deg))

    def pouliquen_forterre_2002(self) -> "Material":
        """The Pouliquen & Forterre (2002) variant: Gamma = 0, beta* = beta, kappa = 1e-3."""
        return dataclasses.replace(
            self,
            name=f"{self.name} (Pouliquen & Forterre 2002 law)",
            Gamma=0.0,
            beta_star_given=self.beta,
            kappa=1e-3,
        )

    def as_dict(self, degrees: bool = True) -> dict:
        """Parameters as a flat dict (angles in degrees when ``degrees``)."""
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if degrees and f.name.startswith("zeta") and v is not None:
                v = rad(v)
            out[f.name] = v
        return out


# ---------------------------------------------------------------------------
# Chapter 3, table 1
SAND_TAKAGI2011 = Material(
    name="sand (Takagi et al. 2011)",
    zeta=deg(32.0),
    zeta1=deg(29.0),
    zeta2=deg(45.5),
    zeta3=deg(31.0),
    beta=0.71,
    L=0.9e-3,
    Gamma=0.84,
    Lambda=1.34,
    kappa=1.0,
    d=0.45e-3,
    rho=1500.0,
    source="thesis ch. 3 table 1 (Rocha, Johnson & Gray 2019, JFM 876)",
)

GLASS_FELIX2004 = Material(
    name="glass beads (Felix & Thomas 2004)",
    zeta=deg(25.0),
    zeta1=deg(22.0),
    zeta2=deg(34.0),
    zeta3=deg(23.0),
    beta=0.143,
    L=0.65e-3,
    Gamma=0.0,
    Lambda=1.34,
    kappa=1.0,
    d=0.35e-3,
    rho=1500.0,
    source="thesis ch. 3 table 1 (Rocha, Johnson & Gray 2019, JFM 876)",
)

# Chapter 3 section 4.5: Mangeney et al. (2007), Pouliquen & Forterre (2002) law with L = 0.8 mm
GLASS_MANGENEY2007 = GLASS_FELIX2004.pouliquen_forterre_2002().replace(
    name="glass beads, Mangeney et al. (2007) inviscid model",
    L=0.8e-3,
    source="thesis ch. 3 section 4.5 (Mangeney et al. 2007 parameters)",
)

# Chapter 4, table 1 (beta* given directly; no Gamma)
GLASS_CONE = Material(
    name="glass beads on the cone",
    zeta=deg(28.6),
    zeta1=deg(23.57),
    zeta2=deg(34.97),
    zeta3=deg(26.25),
    beta=0.136,
    L=0.5e-3,
    Gamma=0.0,
    beta_star_given=0.2,
    kappa=1.0,
    d=None,
    rho=1500.0,
    source="thesis ch. 4 table 1 (kappa and beta* after Russell et al. 2019)",
)


# ---------------------------------------------------------------------------
# Chapter 5, table 1 and the mixture rules (3.14)-(3.17)
@dataclass(frozen=True)
class BidisperseConstituents:
    """Pure-phase parameters of chapter 5 table 1 (S: small, L: large particles)."""

    zeta: float = deg(29.0)
    zeta1_S: float = deg(20.0)
    zeta1_L: float = deg(23.0)
    zeta2_S: float = deg(31.0)
    zeta2_L: float = deg(34.0)
    beta_S: float = 0.150
    beta_L: float = 0.150
    L_S: float = 3.0e-4
    L_L: float = 5.0e-4
    chi: float = 1.0
    source: str = field(default="thesis ch. 5 table 1 (Viroulet et al. 2018)", compare=False)


CH5_TABLE1 = BidisperseConstituents()


# The weighted parameters of (3.14)-(3.17), in this order: zeta1, zeta2 (whose tangents are mu1, mu2),
# beta, L.  The weighting is written once, in mixture_weight; bidisperse_mixture applies it to a
# scalar phi0, and the "local" coupling of thesislib.models.rollwaves1d compiles the same function
# with numba and applies it cell by cell to the local concentration phi(x, t).
MIXTURE_PARAMETERS = ("zeta1", "zeta2", "beta", "L")


def mixture_weight(phi, small, large):
    """The concentration weighting of (3.14)-(3.17): phi small + (1 - phi) large.

    Plain arithmetic, so that the same source serves Python floats (here) and numba kernels."""
    return phi * small + (1.0 - phi) * large


def constituent_table(constituents: BidisperseConstituents = CH5_TABLE1) -> np.ndarray:
    """(small, large) values of :data:`MIXTURE_PARAMETERS`, one row each (angles in rad, L in m)."""
    c = constituents
    return np.array([[c.zeta1_S, c.zeta1_L], [c.zeta2_S, c.zeta2_L], [c.beta_S, c.beta_L], [c.L_S, c.L_L]],
                    dtype=np.float64)


def bidisperse_mixture(phi0: float, constituents: BidisperseConstituents = CH5_TABLE1) -> Material:
    """Chapter 5 mixture with small-particle concentration ``phi0`` in [0, 1].

    mu1 = tan(phi0 zeta1_S + (1 - phi0) zeta1_L)   (3.14)
    mu2 = tan(phi0 zeta2_S + (1 - phi0) zeta2_L)   (3.15)
    beta = phi0 beta_S + (1 - phi0) beta_L          (3.16)
    L = phi0 L_S + (1 - phi0) L_L                   (3.17)

    Chapter 5 uses only the dynamic law of Pouliquen & Forterre (2002) (Gamma =
    0, beta* = beta); no static law (zeta3) is given.
    """
    phi0 = float(phi0)
    if not (0.0 <= phi0 <= 1.0) or not np.isfinite(phi0):
        raise ValueError(f"phi0 (small-particle concentration) must lie in [0, 1], got {phi0!r}")
    c = constituents
    zeta1, zeta2, beta, L = (mixture_weight(phi0, s, l) for s, l in constituent_table(c).tolist())
    return Material(
        name=f"bidisperse mixture phi0 = {phi0:g}",
        zeta=c.zeta,
        zeta1=zeta1,
        zeta2=zeta2,
        zeta3=None,
        beta=beta,
        L=L,
        Gamma=0.0,
        beta_star_given=beta,
        kappa=1.0,
        source=f"{c.source}, mixture rules (3.14)-(3.17)",
    )


PRESETS = {
    "sand": SAND_TAKAGI2011,
    "glass": GLASS_FELIX2004,
    "glass_mangeney2007": GLASS_MANGENEY2007,
    "glass_cone": GLASS_CONE,
}
