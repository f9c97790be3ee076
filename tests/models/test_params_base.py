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
