"""The one parameter base of the time-dependent models: config parsing and the shared options.

Every model's parameter dataclass (``Avalanche2DParams``, ``ConeParams``,
``RollWaves1DParams``) derives from :class:`ModelParams`, which gives it

* :meth:`ModelParams.from_dict` - a config dict of one run to parameters: the material as a
  preset name of :data:`thesislib.materials.PRESETS` or a dict of
  :class:`~thesislib.materials.Material` fields (angles in degrees), the slope ``zeta_deg``,
  the model's unit-converting keys (:meth:`ModelParams._convert`), sequences to tuples; an
  unknown key at any level (top level or inside the material dict) is refused with one line
  naming it and listing the valid keys, a renamed key (:data:`RENAMED`) with the key that
  replaces it;
* :meth:`ModelParams.check_types` - every field of the type its annotation names (run on
  construction): a bool a bool (``viscous: no_thanks`` is refused), a number a number (not a
  string such as ``"1e-4"``, not a bool), an integer an integer, a string a string, the
  sequences sequences of numbers, each error naming the parameter;
* :meth:`ModelParams.check_common` - the numerical options (``cfl``, ``theta``, ``h_dry``,
  ``dt_max`` through :func:`thesislib.numerics.options.check_options`), ``t_end``,
  ``output_times`` and ``output_dtype``, validated in one place;
* :meth:`ModelParams.to_json` - the JSON parameter record stored in result files and
  checked on restart (material as a dict with angles in degrees, tuples as lists).

:class:`FaceRules` is the one definition of the two face-rule switches (``held_face``,
``slow_face``) shared by the models whose solver uses :func:`thesislib.numerics.core.face_speeds`
(avalanche2d, cone, rollwaves1d).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from typing import ClassVar

import numpy as np

from ..materials import PRESETS, Material, deg
from ..numerics.options import check_options

# keys of another notation (the thesis's symbols, other codes) -> the parameter that holds the value
RENAMED = {
    "zeta": "zeta_deg",  # the slope is given in degrees
    "slope_deg": "zeta_deg",
    "dt_cap": "dt_max",
    "phi_0": "phi0",
    "CFL": "cfl",
}
MATERIAL_FIELDS = tuple(f.name for f in dataclasses.fields(Material))
MATERIAL_ANGLES = ("zeta", "zeta1", "zeta2", "zeta3")
OUTPUT_DTYPES = ("float32", "float64")


def _refuse_unknown(what: str, keys, known, renamed: dict | None = None) -> None:
    bad = sorted(set(keys) - set(known))
    if not bad:
        return
    for k in bad:
        new = (renamed or {}).get(k)
        if new is not None and new in known:
            raise ValueError(f"unknown {what} parameter {k!r}: it is now called {new!r}")
    raise ValueError(f"unknown {what} parameters {bad}; valid: {sorted(known)}")


def parse_material(mat) -> Material:
    """A :class:`Material` from a preset name, a dict of Material fields (angles in degrees) or a Material."""
    if isinstance(mat, Material):
        return mat
    if isinstance(mat, str):
        if mat not in PRESETS:
            raise ValueError(f"material must be one of {sorted(PRESETS)}, got {mat!r}")
        return PRESETS[mat]
    if isinstance(mat, dict):
        _refuse_unknown("material", mat, MATERIAL_FIELDS)
        for k, v in mat.items():
            if k in ("name", "source"):
                if not isinstance(v, str):
                    raise ValueError(f"material {k} must be a string, got {v!r}")
            elif not (v is None or (_is_real(v) and math.isfinite(v))):
                raise ValueError(f"material parameter {k} must be a finite number"
                                 f"{' of degrees' if k in MATERIAL_ANGLES else ''}, got {v!r}")
        md = dict(mat)
        for k in MATERIAL_ANGLES:
            if md.get(k) is not None:
                md[k] = deg(md[k])
        return Material(**md)
    raise ValueError(f"material must be a preset name {sorted(PRESETS)} or a dict of {list(MATERIAL_FIELDS)}, "
                     f"got {type(mat).__name__}")


def _is_real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _is_int(v) -> bool:
    return isinstance(v, numbers.Integral) and not isinstance(v, (bool, np.bool_))


def _as_tuple(v, name: str = "the parameter"):
    """A config sequence (of numbers or of sequences of numbers) as a tuple; ValueError naming ``name``."""
    if v is None:
        return None
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if not isinstance(v, (list, tuple)):
        raise ValueError(f"{name} must be a list, got {v!r}")
    for a in v:
        ok = all(_is_real(b) for b in a) if isinstance(a, (list, tuple)) else _is_real(a)
        if not ok:
            raise ValueError(f"{name} must be a list of numbers (or of lists of numbers), got {v!r}")
    return tuple(tuple(a) if isinstance(a, (list, tuple)) else float(a) for a in v)


# annotation (as written in the dataclasses) -> (test, what the value must be)
_TYPES = {
    "float": (_is_real, "a number"),
    "float | None": (lambda v: v is None or _is_real(v), "a number or null"),
    "int": (_is_int, "an integer"),
    "bool": (lambda v: isinstance(v, (bool, np.bool_)), "true or false"),
    "bool | None": (lambda v: v is None or isinstance(v, (bool, np.bool_)), "true, false or null"),
    "str": (lambda v: isinstance(v, str), "a string"),
    "tuple": (lambda v: isinstance(v, tuple), "a list"),
    "Material": (lambda v: isinstance(v, Material), "a material preset name or a dict of Material fields"),
}


def _jsonable(v):
    if isinstance(v, Material):
        return v.as_dict(degrees=True)
    if isinstance(v, (tuple, list)):
        return [_jsonable(a) for a in v]
    return v


@dataclasses.dataclass(frozen=True)
class ModelParams:
    """Base of the models' frozen parameter dataclasses (fields are declared by each model).

    Every model declares ``t_end``, ``output_times``, ``cfl``, ``theta``, ``h_dry``, ``dt_max``,
    ``output_dtype`` and ``name``; a model with a ``material`` field gets the material parsing
    and ``zeta_deg`` of :meth:`from_dict`."""

    MODEL: ClassVar[str] = "model"
    TUPLE_FIELDS: ClassVar[tuple] = ("output_times",)  # config sequences stored as tuples
    CONFIG_KEYS: ClassVar[tuple] = ()  # config keys converted by _convert (e.g. in other units)

    # ------------------------------------------------------------ config dict
    @classmethod
    def _convert(cls, d: dict) -> None:
        """Model-specific keys in other units (e.g. ``Q_cm3s``), converted in place to fields."""

    @classmethod
    def config_keys(cls) -> tuple:
        """Every key a config dict of this model may hold: the fields and the converted keys."""
        names = [f.name for f in dataclasses.fields(cls)]
        if "material" in names and "zeta_deg" not in names:
            names.append("zeta_deg")
        return tuple(names) + tuple(k for k in cls.CONFIG_KEYS if k not in names)

    @classmethod
    def from_dict(cls, d: dict):
        """Parameters from a config dict of one run (see the module docstring)."""
        d = dict(d or {})
        fields = {f.name: f for f in dataclasses.fields(cls)}
        _refuse_unknown(cls.MODEL, d, cls.config_keys(), RENAMED)
        extra = {}
        if "material" in fields:
            mat = parse_material(d.pop("material", fields["material"].default))
            if "zeta_deg" in d and "zeta_deg" not in fields:
                z = d.pop("zeta_deg")
                if not (_is_real(z) and math.isfinite(z)):
                    raise ValueError(f"zeta_deg (the slope) must be a finite number of degrees, got {z!r}")
                mat = mat.at_slope(float(z))
            extra["material"] = mat
        cls._convert(d)
        for k in cls.TUPLE_FIELDS:
            if k in d:
                d[k] = _as_tuple(d[k], k)
        return cls(**extra, **d)

    def to_json(self) -> dict:
        """JSON record of every field (material as a dict with angles in degrees, tuples as lists)."""
        return {f.name: _jsonable(getattr(self, f.name)) for f in dataclasses.fields(self)}

    # ------------------------------------------------------------- validation
    def __post_init__(self) -> None:
        self.check_types()

    def check_types(self) -> None:
        """Every field of the type of its annotation: ValueError naming the parameter."""
        for f in dataclasses.fields(self):
            test, what = _TYPES.get(f.type if isinstance(f.type, str) else getattr(f.type, "__name__", ""),
                                    (None, None))
            v = getattr(self, f.name)
            if test is not None and not test(v):
                raise ValueError(f"{self.MODEL} parameter {f.name} must be {what}, got {v!r}")

    def check_common(self) -> None:
        """The options every model shares: ValueError naming the parameter and its valid range."""
        check_options(cfl=self.cfl, theta=self.theta, h_dry=self.h_dry, dt_max=self.dt_max)
        if not (isinstance(self.t_end, (int, float)) and math.isfinite(self.t_end) and self.t_end > 0):
            raise ValueError(f"t_end must be a positive finite number of seconds, got {self.t_end!r}")
        for t in self.output_times:
            if not (0.0 <= t <= self.t_end):
                raise ValueError(f"output_times must lie in [0, t_end = {self.t_end!r}] s, got {t!r}")
        if self.output_dtype not in OUTPUT_DTYPES:
            raise ValueError(f"output_dtype must be one of {OUTPUT_DTYPES}, got {self.output_dtype!r}")
        if not isinstance(self.name, str):
            raise ValueError(f"name (the run's name) must be a string, got {self.name!r}")
        if not isinstance(getattr(self, "viscous", True), bool):
            raise ValueError(f"viscous must be true or false, got {self.viscous!r}")


@dataclasses.dataclass(frozen=True)
class FaceRules:
    """The face rules of the central scheme as run parameters (a mixin of the models' parameter
    dataclasses; :func:`thesislib.numerics.core.face_speeds`, docs/architecture.md, face rules).

    ``held_face`` (default true): on a face with no moving cell (two cells at rest or dry) there
    is no mass diffusion, and between a moving cell and a wet cell held at rest the mass diffuses
    at the moving cell's own normal speed instead of the KT local speed |u| + c; this keeps
    levees exactly static.  ``slow_face`` (default true; acts with the basal law only, whose
    threshold is beta*): between two moving cells both below Fr = beta* the mass diffusion is
    scaled by max(Fr)/beta*.  Both false: the standard KT local speeds on every face (the
    thesis's scheme, ch. 3 section 4.1).  The defaults are the scheme of the committed results;
    in the stick-slip erosion-deposition regime (Q_M = 16 g/s) the choice changes the period
    that a grid reaches (chapter-3 scheme study).  Validated by :meth:`ModelParams.check_types`
    (a non-boolean value is refused in one line naming the parameter)."""

    held_face: bool = True
    slow_face: bool = True

    def apply_face_rules(self, solver) -> None:
        """Set the switches on a :class:`thesislib.numerics.driver.Solver`."""
        solver.set_face_rules(held_face=self.held_face, slow_face=self.slow_face)
