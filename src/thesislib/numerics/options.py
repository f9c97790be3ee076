"""The numerical options shared by every solver and model, validated in one place, and the
packing of the friction parameters for the kernels (:func:`pack_friction`)."""

from __future__ import annotations

import math

import numpy as np

from ..friction import N_PARAMS, P_MU3, P_TAN_DELTA
from .core import LAWS


def check_options(*, cfl, theta, h_dry, nu=0.0, law="none", dt_max=None) -> None:
    """Validate the numerical options of every solver and model (one line per error, naming
    the parameter and its valid range)."""
    if not (0.0 < cfl <= 0.5) or not math.isfinite(cfl):
        raise ValueError(f"cfl must lie in (0, 0.5] (positivity of the KT scheme with SSP-RK2), got {cfl!r}")
    if not (1.0 <= theta <= 2.0):
        raise ValueError(f"theta (generalised minmod) must lie in [1, 2], got {theta!r}")
    if not (h_dry > 0.0) or not math.isfinite(h_dry):
        raise ValueError(f"h_dry (wet/dry threshold) must be > 0 m, got {h_dry!r}")
    if not (nu >= 0.0) or not math.isfinite(nu):
        raise ValueError(f"nu (viscosity coefficient) must be >= 0 m^1.5/s (valid range [0, inf)), got {nu!r}")
    if law not in LAWS:
        raise ValueError(f"friction law must be one of {sorted(LAWS)}, got {law!r}")
    if dt_max is not None and not (dt_max > 0.0):
        raise ValueError(f"dt_max must be > 0 s or None, got {dt_max!r}")


def pack_friction(law: str, params) -> np.ndarray:
    """The float64 array of N_PARAMS friction parameters that the kernels index with the
    ``thesislib.friction.P_*`` constants: zeros for law ``"none"``, else ``params`` (those of
    :func:`thesislib.friction.friction_params`; for ``"coulomb"``: ``[tan delta]``) padded
    with zeros.  Raises ValueError for missing or invalid parameters of ``law``."""
    if law == "none":
        return np.zeros(N_PARAMS)
    if params is None:
        raise ValueError(f"friction law {law!r} needs params (thesislib.friction.friction_params(material))")
    p = np.zeros(N_PARAMS)
    a = np.asarray(params, dtype=np.float64).ravel()
    if a.size > N_PARAMS:
        raise ValueError(f"params must hold at most {N_PARAMS} numbers (friction_params order), got {a.size}")
    p[: a.size] = a
    if law == "coulomb" and not (p[P_TAN_DELTA] >= 0.0):
        raise ValueError(f"the Coulomb coefficient tan(delta) (params[0]) must be >= 0, got {p[P_TAN_DELTA]!r}")
    if law == "basal" and not np.isfinite(p[P_MU3]):
        raise ValueError("friction law 'basal' needs a static law (mu3 is NaN): use law 'dynamic'")
    return p
