"""The numerical options shared by every solver and model, validated in one place."""

from __future__ import annotations

import math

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
