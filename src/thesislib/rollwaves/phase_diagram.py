r"""Phase diagram of the travelling-wave solution classes over frequency and shear (ch. 5 figure 11).

For an inflow (h0, phi0), each frequency f = u_w/wavelength picks one member
of the same-flux bulk family (:func:`thesislib.rollwaves.wave_at_frequency`);
for each shear A the concentration solution with the inflow's small-particle
flux is classified (:func:`thesislib.rollwaves.solution_class`).  Frequencies
below that of the longest family member (``max_wavelength``, the chute-length cut of
:func:`thesislib.rollwaves.h_star_at_wavelength`) have no bulk travelling wave.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..materials import Material
from .bulk import DEFAULT_SUBINTERVALS, critical_state, wave_moments_eps
from .checks import check_count, check_phi, check_positive, check_shear
from .concentration import KINDS, solution_class
from .families import (
    DEFAULT_MAX_WAVELENGTH,
    h_star_at_wavelength,
    inflow_flux,
    trough_for_flux,
    wave_at_frequency,
)

NO_WAVE = "no travelling wave"
CLASSES = (NO_WAVE,) + KINDS


@dataclass(frozen=True)
class PhaseDiagram:
    h0: float
    phi0: float
    frequency: np.ndarray  # [Hz], shape (nf,)
    A: np.ndarray  # shape (nA,)
    classes: np.ndarray  # int index into CLASSES, shape (nA, nf)
    f_min: float  # lowest frequency with a bulk wave [Hz]
    h_star: np.ndarray  # critical thickness of the wave at each f (NaN: none)

    def name(self, i: int, j: int) -> str:
        return CLASSES[int(self.classes[i, j])]


def phase_diagram(material: Material, h0: float, phi0: float, frequency, A,
                  max_wavelength: float = DEFAULT_MAX_WAVELENGTH, nsub: int = DEFAULT_SUBINTERVALS) -> PhaseDiagram:
    """Classes of the flux-matched solutions for the inflow (h0 [m], phi0) over ``frequency`` [Hz] x ``A``.

    Frequencies must be finite and > 0 Hz, A in [0, 1], ``max_wavelength`` (the family's longest
    member, :func:`thesislib.rollwaves.h_star_at_wavelength`) finite and > 0 m."""
    phi0 = check_phi(phi0)
    A = np.atleast_1d(np.asarray(A, dtype=float))
    for a in A:
        check_shear(a)
    f = np.atleast_1d(np.asarray(frequency, dtype=float))
    for fj in f:
        check_positive(fj, "frequency", "Hz")
    max_wavelength = check_positive(max_wavelength, "max_wavelength", "m")
    nsub = check_count(nsub, "nsub (quadrature sub-intervals)", 1)
    q0 = inflow_flux(material, h0)
    hsm = h_star_at_wavelength(material, h0, max_wavelength, nsub)
    cs = critical_state(material, hsm)
    lam_end = wave_moments_eps(cs, trough_for_flux(material, hsm, q0, nsub), nsub)[0]
    f_min = cs.speed / lam_end
    classes = np.zeros((A.size, f.size), dtype=np.int64)
    hstar = np.full(f.size, np.nan)
    for j, fj in enumerate(f):
        if fj <= f_min:
            continue
        try:
            w = wave_at_frequency(material, h0, fj, n=2, nsub=nsub, h_star_end=hsm)
        except ValueError:  # above the highest frequency resolvable near h* -> h0
            continue
        hstar[j] = w.h_star
        for i, a in enumerate(A):
            classes[i, j] = CLASSES.index(solution_class(w, a, phi0, q0))
    return PhaseDiagram(float(h0), phi0, f, A, classes, float(f_min), hstar)
