"""Property tests (hypothesis) over the public API: valid inputs never give NaN, invalid ones
always raise a ValueError naming the parameter and its valid range (issue 11, item 7).

Friction (ch. 2 section 2.1; ch. 3 eqs 2.7-2.15), profiles (ch. 5 eqs 3.5, 3.8; appendix A),
materials, the steady channel (ch. 3 section 3.3), the models' ``Params.from_dict`` and the
config loader."""

from __future__ import annotations

import math

import pytest
import yaml
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from thesislib import channel as ch
from thesislib import friction as fr
from thesislib import profiles as pr
from thesislib.config import ConfigError, check_shape, loads
from thesislib.materials import GLASS_FELIX2004, SAND_TAKAGI2011, Material, deg
from thesislib.models import avalanche2d as av
from thesislib.models import cone
from thesislib.models import rollwaves1d as rw1
from thesislib.models.base import RENAMED

FAST = settings(max_examples=50, deadline=None)
MATS = st.sampled_from([SAND_TAKAGI2011, GLASS_FELIX2004])
NAN_OR_INF = st.sampled_from([math.nan, math.inf, -math.inf])


def _inside(m: Material):
    """Slopes zeta1 < zeta < zeta2 [rad] of material m."""
    return st.floats(m.zeta1, m.zeta2, exclude_min=True, exclude_max=True)


# ---------------------------------------------------------------------------- friction
@FAST
@given(data=st.data(), mat=MATS)
def test_thresholds_are_finite_and_ordered_inside_the_slope_range(data, mat):
    z = data.draw(_inside(mat))
    assume(mat.mu1 < math.tan(z) < mat.mu2)  # the limits' own rounding (check_slope refuses those)
    hs, hst, nu = fr.h_stop(mat, z), fr.h_star(mat, z), fr.nu(mat, z)
    assert all(math.isfinite(v) and v > 0 for v in (hs, hst, nu))
    assert hst == pytest.approx(mat.Lambda_effective * hs, rel=1e-14)  # h* = Lambda h_stop (2.13)
    hstart = fr.h_start(mat, z)
    assert not math.isnan(hstart)
    assert (hstart == math.inf) == (math.tan(z) <= mat.mu3)  # no layer starts below zeta3
    assert mat.replace(zeta=z).gamma == pytest.approx(hs / mat.L, rel=1e-14)  # h_stop = gamma L


@FAST
@given(mat=MATS, z=st.one_of(st.floats(-10.0, 10.0), NAN_OR_INF))
def test_slopes_outside_the_range_are_refused(mat, z):
    assume(not (mat.zeta1 < z < mat.zeta2 and mat.mu1 < math.tan(z) < mat.mu2))
    for f in (fr.h_stop, fr.h_star, fr.h_start, fr.gamma, fr.nu):
        with pytest.raises(ValueError, match=r"zeta must lie in \(zeta1, zeta2\) = \(.*\) deg"):
            f(mat, z)


@FAST
@given(mat=MATS, h=st.floats(0.0, 1.0), Fr=st.floats(0.0, 100.0))
def test_basal_friction_is_finite_and_bounded(mat, h, Fr):
    # mu_D = mu1 + (mu2 - mu1)/(1 + beta h/(L (Fr + Gamma))) lies in [mu1, mu2] and
    # mu_start = mu3 + (mu2 - mu1)/(1 + h/L) in [mu3, mu3 + mu2 - mu1] (ch. 3 eqs 2.10-2.11); the
    # intermediate law interpolates between them (2.12): mu_b lies in [mu1, mu3 + mu2 - mu1]
    mu = fr.mu_basal(h, Fr, mat)
    assert math.isfinite(mu) and mat.mu1 - 1e-15 <= mu <= mat.mu3 + mat.mu2 - mat.mu1 + 1e-15
    assert mat.mu1 - 1e-15 <= fr.mu_dynamic(h, Fr, mat) <= mat.mu2 + 1e-15


@FAST
@given(mat=MATS, h=st.one_of(st.floats(max_value=0.0, exclude_max=True, allow_nan=False), NAN_OR_INF),
       Fr=st.floats(0.0, 10.0))
def test_negative_or_non_finite_thickness_is_refused(mat, h, Fr):
    match = r"thickness h must be (finite|>= 0 m \(valid range \[0, inf\)\))"
    for f in (lambda: fr.mu_basal(h, Fr, mat), lambda: fr.mu_dynamic(h, Fr, mat), lambda: fr.mu_start(h, mat),
              lambda: fr.froude_flow_rule(mat, h), lambda: fr.u_steady(mat, h), lambda: fr.froude(mat, h, 0.1)):
        with pytest.raises(ValueError, match=match):
            f()


@FAST
@given(mat=MATS, s=st.floats(1.0, 1e3))
def test_flow_rule_is_positive_at_and_above_h_star(mat, s):
    # Fr = beta h/h_stop - Gamma >= beta* > 0 for h >= h* (2.9, 2.13); u = Fr sqrt(g h cos zeta) (3.9)
    h = s * fr.h_star(mat)
    Fr, u = fr.froude_flow_rule(mat, h), fr.u_steady(mat, h)
    assert Fr >= mat.beta_star * (1 - 1e-12) and math.isfinite(Fr)
    assert u == pytest.approx(Fr * math.sqrt(mat.g * h * math.cos(mat.zeta)), rel=1e-12)
    assert fr.h_flow_rule(mat, Fr) == pytest.approx(h, rel=1e-12)  # the inverse flow rule


@FAST
@given(mat=MATS, s=st.floats(0.0, 1.0, exclude_max=True))
def test_flow_rule_below_h_star_is_refused(mat, s):
    h = s * fr.h_star(mat) * (1 - 1e-9)
    with pytest.raises(ValueError, match=r"thickness h = .* mm is below h\* = .* \(valid range \[h\*, inf\)\)"):
        fr.froude_flow_rule(mat, h)


@FAST
@given(mat=MATS, h=st.floats(1e-6, 1.0), u=st.one_of(st.floats(-100.0, 100.0), NAN_OR_INF))
def test_froude_number(mat, h, u):
    if math.isfinite(u):
        assert fr.froude(mat, h, u) == pytest.approx(abs(u) / math.sqrt(mat.g * h * math.cos(mat.zeta)), rel=1e-14)
    else:
        with pytest.raises(ValueError, match="velocity u must be finite"):
            fr.froude(mat, h, u)


# ---------------------------------------------------------------------------- materials
@st.composite
def _materials(draw):
    z1 = draw(st.floats(5.0, 40.0))
    z2 = draw(st.floats(z1 + 1.0, 60.0))
    z3 = draw(st.floats(z1, z2))
    beta = draw(st.floats(0.1, 1.0))
    Gamma = draw(st.floats(0.0, 1.0))
    Lam = draw(st.floats(Gamma / beta + 0.05, Gamma / beta + 3.0))
    return dict(name="m", zeta=deg(0.5 * (z1 + z2)), zeta1=deg(z1), zeta2=deg(z2), zeta3=deg(z3), beta=beta,
                L=draw(st.floats(1e-4, 1e-2)), Gamma=Gamma, Lambda=Lam)


@FAST
@given(kw=_materials())
def test_valid_materials_give_finite_thresholds(kw):
    m = Material(**kw)
    assert math.isfinite(m.gamma) and m.gamma > 0
    assert m.beta_star == pytest.approx(m.Lambda * m.beta - m.Gamma, rel=1e-14) and m.beta_star > 0
    for v in (fr.h_stop(m), fr.h_star(m), fr.nu(m), fr.mu_basal(fr.h_star(m), m.beta_star, m)):
        assert math.isfinite(v) and v > 0
    assert not math.isnan(fr.h_start(m))


@FAST
@given(kw=_materials(), key=st.sampled_from(["zeta1", "zeta2", "beta", "L", "rho", "g", "kappa", "Lambda"]),
       bad=st.one_of(st.floats(max_value=0.0, allow_nan=False), NAN_OR_INF))
def test_invalid_material_parameters_are_refused(kw, key, bad):
    with pytest.raises(ValueError, match=rf"{key} must be a positive finite number, got"):
        Material(**{**kw, key: bad})


@FAST
@given(kw=_materials())
def test_swapped_friction_angles_are_refused(kw):
    with pytest.raises(ValueError, match="zeta1 must be smaller than zeta2"):
        Material(**{**kw, "zeta1": kw["zeta2"], "zeta2": kw["zeta1"], "zeta3": None})


# ---------------------------------------------------------------------------- profiles
@FAST
@given(A=st.floats(0.0, 1.0), z=st.floats(0.0, 1.0), phi=st.floats(0.0, 1.0), lam=st.floats(1e-6, pr.LAMBDA_MAX))
def test_profiles_are_finite_and_bounded(A, z, phi, lam):
    lin = pr.linear(z, A)
    assert lin == pytest.approx((1 - A) + 2 * A * z, abs=1e-15) and 1 - A - 1e-15 <= lin <= 1 + A + 1e-15  # (3.5)
    assert 0.0 <= pr.bagnold(z) <= 5.0 / 3.0 + 1e-15
    assert 0.0 <= pr.G_quadratic(phi, A) <= A / 4 + 1e-16  # A phi (1 - phi) <= A/4 (3.8)
    assert 0.0 <= pr.G_bagnold(phi) <= 2.0 / 3.0
    r = pr.exponential_surface_ratio(lam)
    assert math.isfinite(r) and r > 1.0 and math.isfinite(pr.exponential(z, lam))
    assert pr.exponential_shape_factor(lam) >= 1.0 - 1e-12  # chi = int f^2 >= (int f)^2 = 1


@FAST
@given(A=st.one_of(st.floats(1.0, exclude_min=True, allow_infinity=True, allow_nan=False),
                   st.floats(max_value=0.0, exclude_max=True, allow_nan=False), st.just(math.nan)))
def test_shear_parameter_outside_0_1_is_refused(A):
    for f in (lambda: pr.linear(0.5, A), lambda: pr.G_quadratic(0.5, A), lambda: pr.linear_shape_factor(A)):
        with pytest.raises(ValueError, match=r"shear parameter A must lie in \[0, 1\]"):
            f()


@FAST
@given(lam=st.one_of(st.floats(max_value=0.0, allow_nan=False), st.floats(pr.LAMBDA_MAX, exclude_min=True),
                     st.just(math.nan)))
def test_exponential_parameter_outside_its_range_is_refused(lam):
    with pytest.raises(ValueError, match=r"lambda must be > 0 and <= 700 \(valid range \(0, 700\]\)"):
        pr.exponential(0.5, lam)


# ---------------------------------------------------------------------------- channel
@FAST
@given(mat=MATS, QM=st.floats(1e-4, 0.25))
def test_steady_channel_is_finite(mat, QM):
    s = ch.steady_channel(mat, QM, n=2)
    assert all(math.isfinite(v) and v > 0 for v in (s.H, s.W_total, s.u_centre))
    assert s.regime in ("intermediate", "dynamic")


@FAST
@given(mat=MATS, QM=st.one_of(st.floats(max_value=0.0, allow_nan=False), NAN_OR_INF))
def test_non_positive_flux_is_refused(mat, QM):
    with pytest.raises(ValueError, match=r"mass flux QM must be > 0 kg/s \(valid range \(0, inf\) kg/s\)"):
        ch.steady_channel(mat, QM)


# ---------------------------------------------------------------------------- Params.from_dict
SMALL_AV = {"Lx": 0.3, "Ly": 0.2, "nx": 30, "ny": 20}


@FAST
@given(z=st.floats(29.01, 45.49), t_end=st.floats(1e-3, 1e3), cfl=st.floats(1e-3, 0.5),
       dt_max=st.one_of(st.none(), st.floats(1e-6, 1.0)), viscous=st.booleans())
def test_valid_avalanche2d_parameters_validate(z, t_end, cfl, dt_max, viscous):
    p = av.Avalanche2DParams.from_dict({**SMALL_AV, "zeta_deg": z, "t_end": t_end, "cfl": cfl, "dt_max": dt_max,
                                        "viscous": viscous, "output_times": [t_end]})
    p.validate()
    assert math.isfinite(p.nu()) and p.nu() >= 0 and (p.nu() > 0) == viscous


@FAST
@given(cls=st.sampled_from([av.Avalanche2DParams, cone.ConeParams, rw1.RollWaves1DParams]),
       cfl=st.one_of(st.floats(max_value=0.0, allow_nan=False), st.floats(0.5, exclude_min=True), st.just(math.nan)))
def test_cfl_outside_its_range_is_refused(cls, cfl):
    p = cls.from_dict({"cfl": cfl})
    with pytest.raises(ValueError, match=r"cfl must lie in \(0, 0.5\]"):
        p.validate()


@FAST
@given(cls=st.sampled_from([av.Avalanche2DParams, cone.ConeParams, rw1.RollWaves1DParams]),
       key=st.text("abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12))
def test_unknown_keys_are_refused_naming_the_valid_ones(cls, key):
    assume(key not in cls.config_keys() and key not in RENAMED)
    with pytest.raises(ValueError, match=rf"unknown {cls.MODEL} parameters \[{key!r}\]; valid: \["):
        cls.from_dict({key: 1.0})


@FAST
@given(cls=st.sampled_from([av.Avalanche2DParams, cone.ConeParams, rw1.RollWaves1DParams]),
       key=st.sampled_from(["t_end", "cfl", "theta", "h_dry"]),
       bad=st.one_of(st.text(max_size=5), st.booleans(), st.lists(st.floats(), max_size=2)))
def test_numbers_of_the_wrong_type_are_refused(cls, key, bad):
    with pytest.raises(ValueError, match=rf"{cls.MODEL} parameter {key} must be a number, got"):
        cls.from_dict({key: bad})


# ---------------------------------------------------------------------------- config loader
@FAST
@given(x=st.floats(allow_nan=False, allow_infinity=False))
def test_every_float_written_by_python_reads_back_as_that_float(x):
    # repr gives e.g. 1e-05 or 1e+16: YAML 1.2 floats, which YAML 1.1 read as strings
    assert loads(f"x: {x!r}")["x"] == x
    assert loads(yaml.safe_dump({"x": x}))["x"] == x


@FAST
@given(d=st.dictionaries(st.text("abcdefgh_", min_size=1, max_size=6),
                         st.one_of(st.integers(), st.floats(allow_nan=False), st.booleans(), st.none(),
                                   st.text("abcdefgh ", max_size=6)), max_size=6))
def test_config_mappings_round_trip(d):
    assert (loads(yaml.safe_dump({"ch03": {"simulations": {"defaults": d}}})) or {}) == \
        {"ch03": {"simulations": {"defaults": d}}}


@FAST
@given(bad=st.one_of(st.integers(), st.floats(allow_nan=False), st.text(max_size=5),
                     st.lists(st.integers(), max_size=3)))
def test_sections_of_the_wrong_shape_are_refused(bad):
    for cfg, match in (({"figures": bad}, "figures: must be a mapping"), ({"ch03": bad}, "ch03: must be a mapping"),
                       ({"ch03": {"simulations": bad}}, "ch03: simulations: must be a mapping"),
                       ({"ch04": {"simulations": {"runs": bad}}}, "runs: must be a mapping")):
        with pytest.raises(ConfigError, match=match):
            check_shape(cfg)
