"""The one parameter base of the models (thesislib.models.base): material parsing, the shared
numerical options and unknown or renamed keys, the same for every model."""

from __future__ import annotations

import math

import pytest

from thesislib.materials import GLASS_CONE, PRESETS, SAND_TAKAGI2011, deg
from thesislib.models import avalanche2d as av
from thesislib.models import base, cone
from thesislib.models import rollwaves1d as rw1

PARAMS = [av.Avalanche2DParams, cone.ConeParams, rw1.RollWaves1DParams]


@pytest.mark.parametrize("cls", PARAMS)
def test_unknown_top_level_key_names_it_and_lists_the_valid_ones(cls):
    with pytest.raises(ValueError, match=r"unknown \w+ parameters \['t_ned'\]; valid: \[.*'t_end'") as e:
        cls.from_dict({"t_ned": 3.0})
    assert "\n" not in str(e.value)


@pytest.mark.parametrize("cls", PARAMS)
def test_renamed_key_names_the_new_one(cls):
    with pytest.raises(ValueError, match="'dt_cap': it is now called 'dt_max'"):
        cls.from_dict({"dt_cap": 1e-4})
    with pytest.raises(ValueError, match="'zeta': it is now called 'zeta_deg'"):
        cls.from_dict({"zeta": 30.0})


def test_converted_config_keys_are_listed_as_valid():
    with pytest.raises(ValueError, match=r"valid: \[.*'Q_cm3s'.*'zeta_deg'"):
        cone.ConeParams.from_dict({"Qx": 1})
    with pytest.raises(ValueError, match=r"valid: \[.*'schedule_gs'.*'zeta_deg'"):
        av.Avalanche2DParams.from_dict({"schedul": 1})
    # Q_cm3s = 37 cm^3/s = 3.7e-5 m^3/s, R_gate_mm = 85 mm = 0.085 m
    p = cone.ConeParams.from_dict({"Q_cm3s": 37, "R_gate_mm": 85})
    assert p.Q == pytest.approx(3.7e-5, rel=1e-15) and p.R_gate == pytest.approx(0.085, rel=1e-15)


@pytest.mark.parametrize("cls", [av.Avalanche2DParams, cone.ConeParams])
def test_unknown_material_key_is_refused(cls):
    # the cone used to drop unknown material keys silently; every model refuses them now
    d = GLASS_CONE.as_dict(degrees=True)
    d["mu_1"] = 0.4
    with pytest.raises(ValueError, match=r"unknown material parameters \['mu_1'\]; valid: \[.*'zeta1'"):
        cls.from_dict({"material": d})


@pytest.mark.parametrize("cls", [av.Avalanche2DParams, cone.ConeParams])
def test_material_dict_in_degrees_is_the_preset(cls):
    for name, m in PRESETS.items():
        got = cls.from_dict({"material": m.as_dict(degrees=True)}).material.as_dict(degrees=False)
        for k, v in m.as_dict(degrees=False).items():  # angles: radians -> degrees -> radians, to round-off
            assert got[k] == (pytest.approx(v, rel=1e-15) if k in base.MATERIAL_ANGLES and v is not None else v), k
        assert cls.from_dict({"material": name}).material is m
    # a slope given in degrees: zeta = 30 deg = pi/6 rad
    p = cls.from_dict({"material": "sand", "zeta_deg": 30.0})
    assert p.material.zeta == pytest.approx(math.pi / 6, rel=1e-15)
    assert p.material.zeta1 == SAND_TAKAGI2011.zeta1 == deg(29.0)


def test_unknown_preset_lists_the_presets():
    with pytest.raises(ValueError, match=r"material must be one of \['glass'"):
        av.Avalanche2DParams.from_dict({"material": "basalt"})


@pytest.mark.parametrize("cls", PARAMS)
@pytest.mark.parametrize("kw, match", [
    ({"cfl": 0.6}, r"cfl must lie in \(0, 0.5\]"),
    ({"theta": 2.5}, r"theta .*must lie in \[1, 2\]"),
    ({"h_dry": 0.0}, r"h_dry .*must be > 0 m"),
    ({"dt_max": -1.0}, "dt_max must be > 0 s"),
    ({"t_end": -1.0}, "t_end must be a positive"),
    ({"output_dtype": "float16"}, "output_dtype must be one of"),
    ({"output_times": (0.5, 1e9)}, r"output_times must lie in \[0, t_end"),
    ({"name": 3}, "name .*must be a string"),
])
def test_shared_options_are_validated_once_for_every_model(cls, kw, match):
    with pytest.raises(ValueError, match=match):
        cls(**kw).validate()


@pytest.mark.parametrize("cls", PARAMS)
def test_to_json_round_trips_through_from_dict(cls):
    p = cls()
    d = p.to_json()
    q = cls.from_dict(d).to_json()
    mat_p, mat_q = d.pop("material", {}), q.pop("material", {})
    assert q == d
    for k, v in mat_p.items():  # angles: degrees -> radians -> degrees, to round-off
        assert mat_q[k] == (pytest.approx(v, rel=1e-15) if isinstance(v, float) else v), k
    assert base.ModelParams.to_json is cls.to_json


# ------------------------------------------------------------------ types (issue 11, item 3)
@pytest.mark.parametrize("cls", PARAMS)
@pytest.mark.parametrize("key, value, what", [
    ("t_end", "1e-4", "a number"),  # PyYAML 1.1 read 1e-4 as a string; the comparison's TypeError named nothing
    ("dt_max", "1e-4", "a number or null"),
    ("cfl", True, "a number"),
    ("output_dtype", 32, "a string"),
    ("name", ["a"], "a string"),
])
def test_wrong_types_are_refused_naming_the_parameter(cls, key, value, what):
    with pytest.raises(ValueError, match=rf"{cls.MODEL} parameter {key} must be {what}, got "):
        cls.from_dict({key: value})


@pytest.mark.parametrize("cls", [av.Avalanche2DParams, cone.ConeParams])
def test_viscous_must_be_a_bool(cls):
    # `viscous: no_thanks` was accepted as true
    for bad in ("no_thanks", "false", 0, 1.0, None):
        with pytest.raises(ValueError, match=rf"{cls.MODEL} parameter viscous must be true or false"):
            cls.from_dict({"viscous": bad})
    assert cls.from_dict({"viscous": False}).viscous is False


@pytest.mark.parametrize("cls, key", [(av.Avalanche2DParams, "nx"), (cone.ConeParams, "nr"),
                                      (rw1.RollWaves1DParams, "nx")])
def test_integers_must_be_integers(cls, key):
    for bad in (100.5, 100.0, "100", True):
        with pytest.raises(ValueError, match=rf"parameter {key} must be an integer, got "):
            cls.from_dict({key: bad})


def test_material_values_and_sequences_are_typed():
    with pytest.raises(ValueError, match=r"material parameter zeta1 must be a finite number of degrees, got '29'"):
        av.Avalanche2DParams.from_dict({"material": {**SAND_TAKAGI2011.as_dict(degrees=True), "zeta1": "29"}})
    with pytest.raises(ValueError, match=r"output_times must be a list of numbers"):
        av.Avalanche2DParams.from_dict({"output_times": [1.0, "2"]})
    with pytest.raises(ValueError, match=r"probes must be a list, got 3"):
        av.Avalanche2DParams.from_dict({"probes": 3})
    with pytest.raises(ValueError, match=r"zeta_deg \(the slope\) must be a finite number of degrees"):
        cone.ConeParams.from_dict({"zeta_deg": math.nan})


def test_inviscid_avalanche2d_refuses_a_slope_outside_zeta1_zeta2():
    # the viscous model refused it through nu; the inviscid one accepted it, unlike everything else
    small = {"Lx": 0.3, "Ly": 0.2, "nx": 30, "ny": 20, "t_end": 1.0}
    for viscous in (True, False):
        for z in (20.0, 50.0):
            p = av.Avalanche2DParams.from_dict({**small, "zeta_deg": z, "viscous": viscous})
            with pytest.raises(ValueError, match=r"zeta must lie in \(zeta1, zeta2\) = \(29, 45\.5\) deg"):
                p.validate()
        av.Avalanche2DParams.from_dict({**small, "zeta_deg": 32.0, "viscous": viscous}).validate()
