"""Parameter presets against the thesis's tables, and the mixture rules."""

import dataclasses
import math

import pytest

from thesislib.materials import (
    CH5_TABLE1,
    GLASS_CONE,
    GLASS_FELIX2004,
    GLASS_MANGENEY2007,
    SAND_TAKAGI2011,
    bidisperse_mixture,
    deg,
    rad,
)


def test_chapter3_table1_values():
    s = SAND_TAKAGI2011.as_dict()
    assert (s["zeta"], s["zeta1"], s["zeta2"], s["zeta3"]) == pytest.approx((32.0, 29.0, 45.5, 31.0))
    assert (s["beta"], s["L"], s["d"], s["Gamma"], s["Lambda"], s["rho"]) == pytest.approx(
        (0.71, 0.9e-3, 0.45e-3, 0.84, 1.34, 1500)
    )
    g = GLASS_FELIX2004.as_dict()
    assert (g["zeta"], g["zeta1"], g["zeta2"], g["zeta3"]) == pytest.approx((25.0, 22.0, 34.0, 23.0))
    assert (g["beta"], g["L"], g["d"], g["Gamma"], g["Lambda"]) == pytest.approx((0.143, 0.65e-3, 0.35e-3, 0, 1.34))


def test_chapter4_table1_values():
    c = GLASS_CONE.as_dict()
    assert (c["zeta"], c["zeta1"], c["zeta2"], c["zeta3"]) == pytest.approx((28.6, 23.57, 34.97, 26.25))
    assert (c["beta"], c["L"], GLASS_CONE.beta_star) == pytest.approx((0.136, 0.5e-3, 0.2))


def test_mangeney_variant():
    m = GLASS_MANGENEY2007
    assert m.Gamma == 0 and m.beta_star == m.beta == 0.143 and m.kappa == 1e-3 and m.L == 0.8e-3


def test_presets_are_immutable_and_replace_copies():
    with pytest.raises(dataclasses.FrozenInstanceError):
        SAND_TAKAGI2011.zeta = deg(30)  # type: ignore[misc]
    other = SAND_TAKAGI2011.at_slope(33.0)
    assert rad(other.zeta) == pytest.approx(33.0) and rad(SAND_TAKAGI2011.zeta) == pytest.approx(32.0)
    assert SAND_TAKAGI2011.replace(L=1e-3).L == 1e-3 and SAND_TAKAGI2011.L == 0.9e-3


def test_derived_quantities():
    s = SAND_TAKAGI2011
    assert s.mu1 == pytest.approx(math.tan(deg(29.0)))
    assert s.gamma == pytest.approx((math.tan(deg(45.5)) - math.tan(deg(32))) / (math.tan(deg(32)) - math.tan(deg(29))))
    assert s.beta_star == pytest.approx(1.34 * 0.71 - 0.84)


def test_mixture_rules_3_14_to_3_17():
    c = CH5_TABLE1
    small, large = bidisperse_mixture(1.0), bidisperse_mixture(0.0)
    assert (small.zeta1, small.zeta2, small.beta, small.L) == pytest.approx((c.zeta1_S, c.zeta2_S, c.beta_S, c.L_S))
    assert (large.zeta1, large.zeta2, large.beta, large.L) == pytest.approx((c.zeta1_L, c.zeta2_L, c.beta_L, c.L_L))
    m = bidisperse_mixture(0.8)
    # angles are weighted, then the tangent taken (3.14)-(3.15)
    assert m.mu1 == pytest.approx(math.tan(deg(0.8 * 20 + 0.2 * 23)))
    assert m.mu2 == pytest.approx(math.tan(deg(0.8 * 31 + 0.2 * 34)))
    assert m.L == pytest.approx(0.8 * 3e-4 + 0.2 * 5e-4)
    assert rad(m.zeta) == pytest.approx(29.0)
    # (3.18): zeta1S < zeta1L < zeta < zeta2S < zeta2L
    assert c.zeta1_S < c.zeta1_L < c.zeta < c.zeta2_S < c.zeta2_L


def test_material_errors():
    with pytest.raises(ValueError, match=r"phi0 .* must lie in \[0, 1\]"):
        bidisperse_mixture(1.2)
    with pytest.raises(ValueError, match="zeta1 must be smaller than zeta2"):
        SAND_TAKAGI2011.replace(zeta1=deg(46.0))
    with pytest.raises(ValueError, match="L must be a positive"):
        SAND_TAKAGI2011.replace(L=-1.0)
    with pytest.raises(ValueError, match=r"beta\* = Lambda beta - Gamma must be > 0"):
        SAND_TAKAGI2011.replace(Lambda=1.0)  # 0.71 - 0.84 < 0: sand needs Lambda > Gamma/beta


def test_gamma_is_refused_outside_zeta1_zeta2():
    # gamma = (mu2 - tan zeta)/(tan zeta - mu1) divided by zero at zeta1 (ch. 3 eq. 3.10)
    m = SAND_TAKAGI2011
    for z in (rad(m.zeta1), rad(m.zeta2), 15.0, 50.0):
        with pytest.raises(ValueError, match=r"gamma \(h_stop = gamma L\) needs zeta1 < zeta < zeta2: .* "
                                             r"must lie in \(29, 45\.5\) deg"):
            _ = m.at_slope(z).gamma
    # inside: gamma = (tan 45.5 - tan 32)/(tan 32 - tan 29) (table 3.1), computed independently
    t = math.tan(math.radians(32.0))
    g = (math.tan(math.radians(45.5)) - t) / (t - math.tan(math.radians(29.0)))
    assert m.at_slope(32.0).gamma == pytest.approx(g, rel=1e-12)
