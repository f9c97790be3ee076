"""Chapter 5 travelling-wave theory of bidisperse roll waves (SI units).

- :mod:`.bulk`: inviscid bulk waves (4.1)-(4.22);
- :mod:`.families`: waves with the mean flux of a steady uniform inflow (4.23)-(4.27);
- :mod:`.concentration`: concentration travelling waves and their three regimes (5.1)-(5.23);
- :mod:`.phase_diagram`: classes over perturbation frequency and shear A (figure 11);
- :mod:`.viscous`: viscous travelling waves as a boundary-value problem (A 1)-(A 10);
- :mod:`.checks`: the input validation shared by all of them (ValueError naming the parameter and range).
"""

from .bulk import (
    CriticalState,
    InviscidWave,
    critical_slope,
    critical_state,
    dh_dxi_friction,
    dh_dxi_thesis,
    froude_star,
    h_max,
    h_min,
    h_star_min,
    inviscid_wave,
    jump_peak,
    jump_trough,
    mean_flux,
    q_max,
    q_min,
    velocity,
)
from .concentration import (
    CONTINUOUS,
    CONTINUOUS_ROOT2,
    FULL_SHOCK,
    KINDS,
    PARTIAL_SHOCK,
    ConcentrationSolution,
    Q2_star,
    bifurcation_thickness,
    concentration_roots,
    continuous_solution,
    discriminant,
    flux_matched_solution,
    flux_thresholds,
    full_shock_solution,
    inflow_small_flux,
    partial_shock_solution,
    regime,
    root2_solution,
    shear_at_bifurcation,
    solution_class,
)
from .families import (
    DEFAULT_MAX_WAVELENGTH,
    WaveFamily,
    h_star_at_wavelength,
    h_star_max,
    inflow_flux,
    same_flux_family,
    trough_for_flux,
    wave_at_frequency,
    wave_at_wavelength,
)
from .phase_diagram import CLASSES, NO_WAVE, PhaseDiagram, phase_diagram

try:  # the viscous BVP is optional until written
    from .viscous import ViscousWave, viscous_continuation, viscous_wave  # noqa: F401
except ImportError:  # pragma: no cover
    pass

__all__ = [
    "CLASSES",
    "CONTINUOUS",
    "CONTINUOUS_ROOT2",
    "DEFAULT_MAX_WAVELENGTH",
    "FULL_SHOCK",
    "KINDS",
    "NO_WAVE",
    "PARTIAL_SHOCK",
    "ConcentrationSolution",
    "CriticalState",
    "InviscidWave",
    "PhaseDiagram",
    "Q2_star",
    "ViscousWave",
    "WaveFamily",
    "bifurcation_thickness",
    "concentration_roots",
    "continuous_solution",
    "critical_slope",
    "critical_state",
    "dh_dxi_friction",
    "dh_dxi_thesis",
    "discriminant",
    "flux_matched_solution",
    "flux_thresholds",
    "froude_star",
    "full_shock_solution",
    "h_max",
    "h_min",
    "h_star_at_wavelength",
    "h_star_max",
    "h_star_min",
    "inflow_flux",
    "inflow_small_flux",
    "inviscid_wave",
    "jump_peak",
    "jump_trough",
    "mean_flux",
    "partial_shock_solution",
    "phase_diagram",
    "q_max",
    "q_min",
    "regime",
    "root2_solution",
    "same_flux_family",
    "shear_at_bifurcation",
    "solution_class",
    "trough_for_flux",
    "velocity",
    "viscous_continuation",
    "viscous_wave",
    "wave_at_frequency",
    "wave_at_wavelength",
]
