r"""Chapter 3 steady theory: the unique leveed channel (Rocha, Johnson & Gray 2019).

A fully developed, steady, parallel-sided leveed flow on a slope zeta carries a
mass flux Q_M down a central channel of constant thickness H (3.4) and width
W.  The depth-averaged downslope velocity u(y) obeys (3.5)

    d2u/dy2 = 2 g cos(zeta) / (nu sqrt(H)) (mu_b(H, u) - tan zeta),

with no slip and no lateral shear stress at the levee-channel interfaces,
u = du/dy = 0 at y = +-W/2 (3.6)-(3.7), and the flux constraint
Q_M = rho H int u dy (3.8).  With yhat = y + W/2 (3.12) and kappa = 1:

* next to the levee the friction is intermediate and (3.5) is linear,
  d2u/dyhat2 = b - a u (3.13), with (3.14)-(3.15)

      K = 2 g cos(zeta)/(nu sqrt(H)),  b = K (mu_start(H) - tan zeta),
      a = K (mu_start(H) - mu_D(H, beta*)) / u_transition,

  so u = (b/a)(1 - cos(sqrt(a) yhat)) (3.16), up to the transition
  u_transition = beta* sqrt(g H cos zeta) (3.17) at yhat_t (3.18), where
  du/dyhat = sqrt(u_t (2b - a u_t)) (3.19);
* in the core the friction is dynamic and d2u/dyhat2 = (u - u_steady)/(c u + d)
  (3.20), with u_steady (3.9) and (3.21)

      c = nu sqrt(H) / (2 g (mu2 - tan zeta) cos zeta),
      d = nu H (Gamma L + H beta) / (2 (mu2 - tan zeta) L sqrt(g cos zeta)),

  whose first integral (3.23), with du/dyhat = 0 at u = u_centre, is
  p^2 = (2/c^2) [(c u_s + d) ln((c u_c + d)/(c u + d)) - c (u_c - u)];
* matching the two slopes at u_t (3.24) fixes u_centre(H); the width follows
  from the quadrature (3.25), the flux from (3.8).

Solutions exist for H in [H_min, H_max]: H_max where u_centre = u_transition
(2b = a u_t), H_min where the orbit is homoclinic (u_centre = u_steady).  For
Q_M below Q_min = Q(H_max) only the intermediate law is active, u is one period
of the cosine and W = 2 pi/sqrt(a) (H in [H_max, h_start]).

Conditioning (why the construction is not "root-find H")
-------------------------------------------------------
On the dynamic branch H differs from H_min by O(u_steady - u_centre), which at
the fluxes of fig. 3.9 is far below round-off, while W and Q_M grow like
log(1/(u_steady - u_centre)).  The branch is therefore parameterised by the
*log gap*

    ell = ln(delta / X),   delta = u_steady - u_centre,   X = u_steady - u_transition,

ell in (-inf, 0]: ell = 0 is H_max (u_centre = u_t), ell -> -inf is H_min.
Given ell, H solves (3.24) by Brent's method on [H_min, H_max]; the flux
Q_M(ell) is monotonic and is inverted for ell.  The dynamic quadrature uses the
variable theta with u = u_steady - delta cosh(theta), which is exact for the
linearisation (3.26) about the saddle: the width is sqrt(D) theta_m plus an
integral of r - 1 = (p_lin/p) - 1, which decays like exp(theta - theta_m), so
neither the integrable singularity at u_centre nor the logarithmically wide
plateau needs to be resolved; (3.23) is evaluated as
p^2 = (2 w/(c (c u + d))) [c (delta + w) + (c u_s + d) phi(s)], with
w = u_c - u, s = c w/(c u + d) and phi(s) = (log1p(s) - s)/s by its series for
small s, so nothing cancels near u = u_centre.

Levees and velocity reconstruction
----------------------------------
Minimal levees (appendix B): static grains everywhere on the brink of yield,
mu_b = mu_start(h) (B 3), so dh/dy = -+sqrt(mu_start(h)^2 - tan^2 zeta) (B 4),
integrated from h = H at the channel edge to h = 0; W_total = W + 2 W_levee.
Velocity (appendix A): u(y, z) = f(z/H) u_bar(y) (A 1) with the exponential
profile f (A 2) of :mod:`thesislib.profiles` (lambda = 2.05 <-> u_s = 2.35 u (A 3)).

Inviscid family (section 3.2): for nu = 0, u = u_steady(H) (3.9),
W = Q_M/(rho H u_steady) (3.11), for any H in [h*, h_start].

Every friction value comes from :mod:`thesislib.friction` (its numba kernels
inside the kernels here); nu is :func:`thesislib.friction.nu`.

Modules
-------
:mod:`.kernels`   numba kernels (packed parameters, coefficients, matching, quadrature, Brent)
:mod:`.levees`    minimal levees (appendix B) and the velocity reconstruction (appendix A)
:mod:`.steady`    the viscous channel: existence range, H(Q_M), solutions, branches, orbits
:mod:`.inviscid`  the inviscid family and its cross-section
:mod:`.bvp`       the independent check: scipy ``solve_bvp`` of (3.5)-(3.8)
"""

from __future__ import annotations

from .inviscid import InviscidChannel, inviscid_channel, inviscid_section
from .kernels import LOG_GAP_MIN
from .levees import LeveeProfile, minimal_levee, reconstruct_velocity
from .steady import (
    ChannelSolution,
    Coefficients,
    Q_min,
    coefficients,
    dynamic_branch,
    existence_range,
    flux_from_thickness,
    intermediate_branch,
    phase_orbit,
    steady_channel,
    thickness_from_flux,
    velocity_section,
)

__all__ = [
    "Coefficients",
    "ChannelSolution",
    "InviscidChannel",
    "LeveeProfile",
    "coefficients",
    "existence_range",
    "Q_min",
    "flux_from_thickness",
    "thickness_from_flux",
    "steady_channel",
    "dynamic_branch",
    "intermediate_branch",
    "inviscid_channel",
    "minimal_levee",
    "reconstruct_velocity",
    "velocity_section",
    "inviscid_section",
    "phase_orbit",
    "LOG_GAP_MIN",
]


def warm() -> None:
    """Compile (or load from the numba cache) every kernel of this module."""
    from ..materials import SAND_TAKAGI2011

    steady_channel(SAND_TAKAGI2011, 0.003, n=4)
    steady_channel(SAND_TAKAGI2011, 0.05, n=4)
    dynamic_branch(SAND_TAKAGI2011, 0.02, n=3)
    flux_from_thickness(SAND_TAKAGI2011, 0.008)
    phase_orbit(SAND_TAKAGI2011, 0.008, n=4)
