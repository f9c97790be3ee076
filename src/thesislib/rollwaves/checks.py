"""Input validation of the chapter 5 travelling-wave helpers (the lowest module of :mod:`thesislib.rollwaves`).

Each check raises a ValueError of one line naming the parameter, its valid
range and the offending value, and returns the value converted to float (or
to a float array for the thickness checks, which accept arrays).
"""

from __future__ import annotations

import math

import numpy as np


def _first_bad(x: np.ndarray, ok: np.ndarray):
    return x[~ok].flat[0] if x.ndim else x[()]


def check_thickness(h, name: str = "h") -> np.ndarray:
    """A thickness (scalar or array) [m]: every value finite and > 0."""
    if isinstance(h, float):  # fast path for the scalars of the root-finding loops
        if not (math.isfinite(h) and h > 0.0):
            raise ValueError(f"thickness {name} must be finite and > 0 m, got {h!r}")
        return np.asarray(h, dtype=float)
    a = np.asarray(h, dtype=float)
    ok = np.isfinite(a) & (a > 0.0)
    if not np.all(ok):
        raise ValueError(f"thickness {name} must be finite and > 0 m, got {float(_first_bad(a, ok))!r}")
    return a


def check_positive(x, name: str, unit: str, allow_inf: bool = False) -> float:
    """A scalar > 0 (finite unless ``allow_inf``)."""
    x = float(x)
    if not ((math.isfinite(x) or (allow_inf and x == math.inf)) and x > 0.0):
        rng = f"(0, inf] {unit}" if allow_inf else f"(0, inf) {unit} (finite)"
        raise ValueError(f"{name} must lie in {rng}, got {x!r}")
    return x


def check_nonnegative(x, name: str, unit: str) -> float:
    """A finite scalar >= 0."""
    x = float(x)
    if not (math.isfinite(x) and x >= 0.0):
        raise ValueError(f"{name} must lie in [0, inf) {unit} (finite), got {x!r}")
    return x


def check_shear(A) -> float:
    """Shear parameter A of the segregation flux, which must lie in [0, 1] (ch. 5 eq. 3.5)."""
    A = float(A)
    if not (math.isfinite(A) and 0.0 <= A <= 1.0):
        raise ValueError(f"shear parameter A must lie in [0, 1] (3.5), got {A!r}")
    return A


def check_phi(phi0, name: str = "phi0") -> float:
    """A small-particle concentration in [0, 1]."""
    phi0 = float(phi0)
    if not (math.isfinite(phi0) and 0.0 <= phi0 <= 1.0):
        raise ValueError(f"{name} (small-particle concentration) must lie in [0, 1], got {phi0!r}")
    return phi0


def check_count(n, name: str, minimum: int) -> int:
    """An integer count >= ``minimum``."""
    try:
        ok = not isinstance(n, bool) and float(n) == int(n) and int(n) >= minimum
    except (TypeError, ValueError, OverflowError):
        ok = False
    if not ok:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {n!r}")
    return int(n)
