# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Chapter 5 — The kinematics of bidisperse granular roll waves: travelling-wave theory
#
# This notebook follows the theory of chapter 5 of F. M. Rocha's thesis
# (Viroulet, Baker, Rocha, Johnson, Kokelaar & Gray 2018, *J. Fluid Mech.*
# 848): inviscid travelling roll waves of the bulk flow (section 4), the
# travelling-wave solutions for the concentration of small particles and their
# three regimes (section 5), the viscous travelling waves of appendix A, and a
# comparison of the predicted wave speeds with the two experimental mixtures.
# The time-dependent simulations of section 6 (figs 5.12-5.15) are in section 8 of this notebook.
#
# Everything is computed by `thesislib.rollwaves`, which calls the single
# friction implementation in `thesislib.friction`. SI units inside; figures
# convert to mm.

# %%
import math

import numpy as np
import pandas as pd

import thesislib.rollwaves as rw
from thesislib import friction as fr
from thesislib.data import load
from thesislib.figures import ch05
from thesislib.materials import bidisperse_mixture
from thesislib.paths import load_config
from thesislib.render import show
from thesislib.tables import get as get_table

config = load_config()
opts = config.get("figures", {}).get("ch05", {})
print("configuration:", config.get("resolution"))

# %% [markdown]
# ## 1. The model
#
# The bulk flow obeys the depth-averaged mass and momentum balances (3.9)-(3.10)
# with $\chi = 1$,
#
# $$\partial_t h + \partial_x(h\bar u) = 0,\qquad
# \partial_t(h\bar u) + \partial_x\!\left(h\bar u^2 + \tfrac12 g h^2\cos\zeta\right)
# = g h \cos\zeta\,(\tan\zeta - \mu_b) + \partial_x\!\left(\nu h^{3/2}\partial_x\bar u\right),$$
#
# with the dynamic friction law of Pouliquen & Forterre (2002)
#
# $$\mu_b(h, Fr) = \mu_1 + \frac{\mu_2 - \mu_1}{\beta h/(L\,Fr) + 1},\qquad
# Fr = \frac{|\bar u|}{\sqrt{g h\cos\zeta}}, \qquad (3.12)$$
#
# whose coefficients are concentration-weighted averages of the two pure
# phases (3.14)-(3.17) with the parameters of table 5.1. The
# small-particle concentration obeys the large-particle transport equation
# (3.7) with the flux $G(\bar\phi) = A\bar\phi(1-\bar\phi)$, which follows from a
# perfectly inversely graded state and the linear velocity profile
# $u = \bar u[(1-A) + 2Az/h]$; it is decoupled from the bulk.

# %%
get_table("ch05", "table5_1_parameters").func(config)

# %%
pd.DataFrame(
    [
        {
            "phi0": phi,
            "zeta1 [deg]": math.degrees(m.zeta1),
            "zeta2 [deg]": math.degrees(m.zeta2),
            "L [mm]": m.L * 1e3,
            "gamma (3.20)": m.gamma,
            "h*_min (4.21) [mm]": rw.h_star_min(m) * 1e3,
            "nu (3.19) [m^1.5/s]": fr.nu(m),
        }
        for phi in (0.0, 0.2, 0.4, 0.5, 0.6, 0.8, 1.0)
        for m in [bidisperse_mixture(phi)]
    ]
)

# %% [markdown]
# ## 2. Inviscid travelling waves (section 4.1)
#
# In the frame $\xi = x - u_w t$ and with $\nu = 0$ the mass balance integrates to
# $h(u_w - \bar u) = Q_1$ (4.3) and the momentum balance becomes the autonomous ODE
#
# $$\frac{dh}{d\xi} = \frac{g h^3\cos\zeta\,(\tan\zeta - \mu_b)}{g h^3\cos\zeta - Q_1^2}. \qquad (4.4)$$
#
# *Derivation.* $h\bar u(\bar u - u_w) = -Q_1\bar u = -Q_1u_w + Q_1^2/h$, so the
# momentum flux derivative is $(g h\cos\zeta - Q_1^2/h^2)\,h'$; dividing by it gives (4.4).
#
# **Jumps.** Mass and momentum conservation across a shock moving at $u_w$,
# (4.5)-(4.6), keep $Q_1$ and, eliminating the velocities, give
# $g h^+h^-\cos\zeta\,(h^+ + h^-) = 2Q_1^2$ (4.7), i.e. the peak
# $h^- = \tfrac12\bigl(-h^+ + \sqrt{(h^+)^2 + 8Q_1^2/(g h^+\cos\zeta)}\bigr)$ (4.9).
#
# **Critical point.** Since $h^+ < h^-$ the profile crosses
# $h^* = (Q_1^2/g\cos\zeta)^{1/3}$ (4.10), where the denominator vanishes; a smooth
# profile needs $\mu_b(h^*, Fr^*) = \tan\zeta$ (4.11). With
# $\gamma = (\mu_2 - \tan\zeta)/(\tan\zeta - \mu_1)$ this gives
#
# $$Fr^* = \frac{\beta h^*}{L\gamma},\quad \bar u^* = Fr^*\sqrt{g h^*\cos\zeta},\quad
# u_w = \bar u^*\Bigl(1 + \frac{1}{Fr^*}\Bigr),\quad Q_1 = h^{*3/2}\sqrt{g\cos\zeta},\quad
# \bar u = \bar u^*\Bigl(1 + \frac1{Fr^*} - \frac{h^*}{Fr^* h}\Bigr). \qquad (4.12)\text{-}(4.16)$$
#
# Writing $\tan\zeta - \mu_b = (\tan\zeta - \mu_1)(\beta h - \gamma L Fr)/(\beta h + L Fr)$
# and eliminating $\bar u$, $Fr$ with (4.16), the ODE is
#
# $$\frac{dh}{d\xi} = \frac{(\mu_2 - \tan\zeta)\,h^3 f_1(h)}{(h^3 - h^{*3}) f_2(h)},\quad
# f_1 = s^{5/2} - \Bigl(1+\frac1{Fr^*}\Bigr)s + \frac1{Fr^*},\quad
# f_2 = \gamma s^{5/2} + \Bigl(1+\frac1{Fr^*}\Bigr)s - \frac1{Fr^*},\quad s = h/h^*, \qquad (4.17)\text{-}(4.19)$$
#
# and L'Hôpital's rule gives the slope at the critical point,
#
# $$\left.\frac{dh}{d\xi}\right|_{h^*} = \frac{\mu_2 - \tan\zeta}{2Fr^*(\gamma + 1)}\Bigl(Fr^* - \frac23\Bigr),
# \qquad (4.20)$$
#
# positive only for $h^* > h^*_{min} = 2L\gamma/(3\beta)$ (4.21), the
# Forterre & Pouliquen (2003) instability threshold $Fr > 2/3$.
#
# *How the library integrates it.* With $t = \sqrt{s}$ and $a = 1/Fr^*$ both
# $f_1 = (t-1)(t^4 + t^3 + t^2 - at - a)$ and $s^3 - 1 = (t-1)(t^5 + \dots + 1)$
# contain the factor $t - 1$, which is cancelled exactly: the resulting
# expression equals (4.17) everywhere and (4.20) at $h^*$, with no round-off
# loss near the critical point. Its quartic factor has a single root in
# $(0, 1)$, the trough bound $h_{min}$. Because $dh/d\xi > 0$ on $(h_{min}, \infty)$,
# the profile is the quadrature $\xi(h) = \int_{h^+}^h (dh/d\xi)^{-1}dh$, taken with
# Gauss–Legendre rules in $\log(h - h_{min})$; means over a wave are quadratures
# in $h$ and the mean flux (4.24) is $q = u_w\langle h\rangle - Q_1$.
# The tests check the jump conditions to round-off, (4.17) against (4.4)
# evaluated with `thesislib.friction`, the profile against an independent
# integration of (4.4) in $\xi$, and (4.20) against a finite difference.

# %%
m5 = bidisperse_mixture(0.5)
cs = rw.critical_state(m5, 2e-3)
pd.Series(
    {
        "Fr* (4.12)": cs.Fr_star,
        "u* (4.13) [m/s]": cs.u_star,
        "u_w (4.14) [m/s]": cs.speed,
        "Q1 (4.15) [cm^2/s]": cs.Q1 * 1e4,
        "dh/dxi at h* (4.20)": cs.slope_critical,
        "h_min [mm]": cs.h_min * 1e3,
        "h_max [mm]": cs.h_max * 1e3,
        "h_zero (4.22) [mm]": cs.h_zero * 1e3,
    },
    name="h* = 2 mm, phi0 = 0.5",
)

# %% [markdown]
# Figure 6: for a fixed $h^*$ every trough $h^+ \in (h_{min}, h^*)$ gives a wave
# travelling at the same $u_w$; small troughs close to $h^*$ give small, short
# waves; as $h^+ \to h_{min}$ the amplitude tends to $h_{max} - h_{min}$ while
# the wavelength grows without bound (logarithmically, since $dh/d\xi$ has a simple
# zero at $h_{min}$).

# %%
show(ch05.fig5_6(config))

# %% [markdown]
# ## 3. Waves with the flux of a steady uniform inflow (section 4.2)
#
# A steady uniform inflow $h_0$ carries $q_0 = \beta\sqrt{g\cos\zeta}\,h_0^{5/2}/(L\gamma)$ (4.23).
# The mean flux $q(h^*, h^+)$ of a wave increases with $h^+$ from
# $q_{min}(h^*)$ to $q_{max}(h^*) = h^*\bar u^*$ (4.25) and with $h^*$, so for
# $h^* > h_0$ there is exactly one trough with $q = q_0$.
#
# **The bound (4.27), and a difference from the thesis.** The limit (4.26) is
# $q_{min}(h^*) = h_{min}\bar u(h_{min})$, the steady uniform flux (4.23) at the
# wave's minimum thickness (as $h^+ \to h_{min}$ the wave spends a logarithmically
# growing length near $h_{min}$). So $h^*_{max}$ is where $h_{min}(h^*_{max}) = h_0$.
# With $h_c = L\gamma/\beta$, $h_{min}/h_c$ rises from 2/3 towards 1 as $h^*$ grows,
# so a finite bound exists only when the inflow's Froude number in the flow rule,
# $Fr_0 = \beta h_0/(L\gamma)$, lies in (2/3, 1); then
# $h^*_{max} = h_0/t^2$ with $t = ((1 - Fr_0) + \sqrt{(1 - Fr_0)(1 + 3Fr_0)})/(2Fr_0)$
# (`rw.h_star_max`, `math.inf` where there is none). At $h_0 = 2$ mm that holds
# only for $\phi_0 < 0.278$ (e.g. $h^*_{max} = 10.42$ mm for the $\phi_0 = 0.2$ family
# of fig. 8); for $\phi_0 = 0.5$ and the 40/60 and 80/20 mixtures there is no finite
# bound: the family continues to ever longer and larger waves. The thesis states a
# finite $h^*_{max}$ without its value; here every family ends at the smaller of
# $h^*_{max}$ and the $h^*$ whose wavelength reaches the 3.3 m length of the
# experimental chute (`rw.h_star_at_wavelength`, `max_wavelength_m`: a choice of
# this repository).

# %%
q0 = rw.inflow_flux(m5, 2e-3)
pd.DataFrame(
    [
        {"h* [mm]": hs * 1e3, "q_min/q0": rw.q_min(m5, hs) / q0, "q_max/q0": rw.q_max(m5, hs) / q0}
        for hs in (2.1e-3, 3e-3, 5e-3, 1e-2, 1e-1)
    ]
)

# %%
show(ch05.fig5_7(config))

# %% [markdown]
# Figure 8: larger waves travel faster and are longer; for a given amplitude
# small-rich mixtures travel faster and have shorter wavelengths, and reach
# larger amplitudes. $\phi_0 = 0$ is absent because $h^*_{min} = 2.057$ mm
# exceeds $h_0 = 2$ mm (table above).

# %%
show(ch05.fig5_8(config))

# %% [markdown]
# ## 4. Concentration travelling waves (section 5)
#
# In the wave frame the transport equation integrates to
# $Q_1\bar\phi + h\bar u\,G(\bar\phi) = Q_2$ (5.2), a quadratic with roots
#
# $$\bar\phi^{(1,2)} = \frac{(Ah\bar u + Q_1) \mp \sqrt{D}}{2Ah\bar u},\qquad
# D = (Ah\bar u + Q_1)^2 - 4Ah\bar u\,Q_2. \qquad (5.3)\text{-}(5.5)$$
#
# The roots meet at $Ah\bar u = Q_1$ when $Q_2 = Q_1$, at the bifurcation
# thickness $h_b = h^*(1 + A)/(A(1 + Fr^*))$ (5.14), where the free-surface
# velocity $\bar u(1+A)$ equals $u_w$ (5.15). The characteristic speeds
# $\bar u(1 - G'(\bar\phi))$ of the two roots are $u_w \mp \sqrt D/h$
# (5.18)-(5.19): an internal shock is causal only with $\bar\phi^{(2)}$ behind
# and $\bar\phi^{(1)}$ ahead.

# %%
show(ch05.fig5_9(config))

# %% [markdown]
# The three regimes (figure 10) on the wave $h^* = 2.05$ mm, $h^+ = 1.38$ mm,
# $\phi_0 = 0.8$ (its mean flux is within 0.5 % of that of the $h_0 = 2$ mm inflow):
#
# 1. $h < h_b$ everywhere ($A = 0.2$): continuous solutions $\bar\phi^{(1)}$, $0 \le Q_2 \le Q_1$;
# 2. $h_b$ inside the wave ($A = 0.6$): continuous solutions and *full internal
#    shocks* (5.20): $\bar\phi = 1$ behind a shock at $\xi_s \ge \xi_b$, $Q_1/(Ah\bar u)$ ahead;
# 3. $h > h_b$ everywhere ($A = 0.9$): continuous solutions up to
#    $Q_2^* = \tfrac14 Ah^+\bar u^+(1 + Q_1/(Ah^+\bar u^+))^2$ (5.21), where $D(h^+) = 0$,
#    *partial internal shocks* (5.22) at $Q_2^*$, and continuous solutions on the second root.
#
# The realised solution has the inflow's small-particle flux
# $q_0^S = q_0(\phi_0 - G(\phi_0))$ (section 5.4); along a wave
# $h\bar u(\bar\phi - G) = hu_w\bar\phi - Q_2$, so the mean (5.23) is
# $q^S = u_w\langle h\bar\phi\rangle - Q_2$, monotone in $Q_2$ and in the
# shock position, and each match is a single root (green in the figure).

# %%
m8 = bidisperse_mixture(0.8)
w10 = rw.inviscid_wave(m8, 2.05e-3, 1.38e-3)
print(f"mean flux of the fig. 10 wave / q0(h0 = 2 mm) = {w10.mean_flux / rw.inflow_flux(m8, 2e-3):.4f}")
rows = []
for A in (0.2, 0.6, 0.9):
    s = rw.flux_matched_solution(w10, A, 0.8)
    rows.append(
        {
            "A": A,
            "case": rw.regime(w10, A),
            "h_b [mm]": rw.bifurcation_thickness(w10, A) * 1e3,
            "solution": s.kind,
            "Q2/Q1": s.Q2 / w10.Q1,
            "shock at xi [mm]": s.xi_shock * 1e3 if math.isfinite(s.h_shock) else np.nan,
            "q^S/q0^S": s.mean_small_flux / rw.inflow_small_flux(w10.mean_flux, 0.8, A),
        }
    )
pd.DataFrame(rows)

# %%
show(ch05.fig5_10(config))

# %% [markdown]
# Figure 11: each frequency $f = u_w/\Lambda$ selects one member of the $h_0 = 2$ mm
# family and each $A$ one flux-matched concentration solution. Low shear gives
# continuous profiles, higher shear full internal shocks, the highest shear
# (at high frequency, i.e. short, slow waves) partial internal shocks. At
# $f = 2$ Hz, $A = 0.1$ lies in the continuous region and $A = 0.5$ in the full-shock
# region, the two regimes of the simulations of figure 12. Below $f_{min}$ (set by
# the 3.3 m cut of the family) there is no bulk wave.

# %%
show(ch05.fig5_11(config))

# %%
pdg = rw.phase_diagram(m8, 2e-3, 0.8, [2.0], [0.1, 0.5])
{f"A = {a}": pdg.name(i, 0) for i, a in enumerate(pdg.A)}

# %% [markdown]
# ## 5. Viscous travelling waves (appendix A)
#
# With the viscous term the travelling-wave equations become the second-order ODE
# (A 4), $h'' = h'^2/(2h) + g h^{3/2}\cos\zeta/(\nu Q_1)\,[(1 - Q_1^2/(g h^3\cos\zeta))h' - \tan\zeta + \mu_b(h)]$;
# *derivation:* $\bar u = u_w - Q_1/h$ gives $\nu h^{3/2}\bar u' = \nu Q_1 h'/h^{1/2}$, whose
# derivative is $\nu Q_1 h^{-1/2}(h'' - h'^2/2h)$. As the first-order system (A 6)-(A 7)
# with the running flux $m' = (hu_w - Q_1)/\Lambda$ (A 9) and the conditions
# $h(0) = h(\Lambda)$, $n(0) = n(\Lambda) = 0$, $m(0) = 0$, $m(\Lambda) = q_0$ (A 10), it is a
# boundary-value problem for $h, n, m$ and the unknowns $u_w, Q_1$.
#
# The first guess is a limit cycle (Gray & Edwards 2014): with $Q_1 = h_0(u_w - u_0)$
# the uniform flow is a fixed point, which has a supercritical Hopf bifurcation
# at $u_w = u_0 + \sqrt{gh_0\cos\zeta}$; just below it a small stable cycle exists.
# Near the bifurcation the uniform flow (a solution for every $\Lambda$) is close
# to the small waves, and plain continuation in $\Lambda$ falls onto it; the
# library therefore first follows the branch by lowering the trough (with $\Lambda$
# unknown) to twice the cycle's wavelength, then continues in $\Lambda$ as the
# thesis does. $\nu$ is the coefficient (3.19) of the mixture (the PDE runs of
# section 6 use $10^{-3}$ m$^{3/2}$/s).

# %%
show(ch05.fig5_16(config))

# %%
show(ch05.fig5_17(config))

# %% [markdown]
# ## 6. Wave speeds against the experiments
#
# The two mixtures, 80/20 and 40/60 small/large by volume, are modelled with
# $\phi_0 = 0.8$ and $0.4$. The model needs the thickness $h_0$ of the steady
# uniform flow from which the waves grow, which was not measured: the
# hopper gate is 3 mm above the bed, but the flow leaving a gate thins
# downstream, and the thesis's own simulations of these experiments (section 6)
# use $h_0 = 2$ mm for both mixtures. **The comparison below therefore assumes
# $h_0 = 2$ mm**, and lists $h_0 = 3$ mm (the gate height, an upper bound) for
# contrast. The theory gives a family of speeds for each inflow; we report the
# slowest (infinitesimal) wave, $u_0 + \sqrt{gh_0\cos\zeta}$, and the member whose
# wavelength equals the measured $\sim 0.2$ m.

# %%
exp = load("ch5_rollwave_experiments").table
rows = []
for _, r in exp.iterrows():
    phi = r["small_fraction"]  # the dataset is in SI: a fraction
    m = bidisperse_mixture(phi)
    for h0 in (2e-3, 3e-3):
        u0 = fr.u_steady(m, h0)
        w = rw.wave_at_wavelength(m, h0, r["wavelength"])
        rows.append(
            {
                "mixture": r["mixture"],
                "h0 [mm]": h0 * 1e3,
                "measured u_w [m/s]": f"{r['wave_speed']:.2f} +- {r['wave_speed_unc']:.3f}",
                "slowest wave [m/s]": u0 + math.sqrt(m.g * h0 * math.cos(m.zeta)),
                "u_w at 0.2 m [m/s]": w.speed,
                "amplitude at 0.2 m [mm]": w.amplitude * 1e3,
                "measured amplitude [mm]": r["rollwave_amplitude"] * 1e3,
            }
        )
speeds = pd.DataFrame(rows)
speeds

# %% [markdown]
# With $h_0 = 2$ mm the theory reproduces the ordering (the small-rich mixture is
# faster) and the 40/60 speed within its uncertainty; it overpredicts the 80/20
# speed by about a quarter: even the slowest wave of that inflow is faster than
# the measurement. With the gate height $h_0 = 3$ mm both speeds are far too high.
# The amplitudes of the 0.2 m waves (2–3 mm) exceed the measured ~1 and ~0.5 mm,
# consistent with the thesis's remark that its computed waves are larger than the
# experimental ones, which were still growing at the end of the chute.

# %% [markdown]
# ## 7. Comparison with the thesis
#
# | quantity | thesis | reproduction | note |
# |---|---|---|---|
# | $h^*_{min}$ for $\phi_0 = 0$ | $> h_0 = 2$ mm (fig. 8 omits it) | 2.057 mm | agrees |
# | regimes of the fig. 10 wave, $A = 0.2, 0.6, 0.9$ | cases 1, 2, 3 | 1, 2, 3 | agrees |
# | classes at $f = 2$ Hz, $A = 0.1$ / $0.5$ | continuous / full internal shock (figs 11, 12) | same | agrees |
# | phase diagram ordering in $A$ | continuous < full shock < partial shock | same | agrees |
# | $h^*_{max}$ (4.27) | finite, value not stated | finite only for $Fr_0 = \beta h_0/(L\gamma) \in (2/3, 1)$ ($\phi_0 < 0.278$ at $h_0 = 2$ mm; 10.42 mm for $\phi_0 = 0.2$); none for $\phi_0 = 0.5$, 40/60, 80/20 | families end at the smaller of $h^*_{max}$ and the 3.3 m wavelength cut |
# | minimum frequency of fig. 11 | exists, value not stated | $f_{min}$ set by the 3.3 m cut | follows from the row above |
# | viscous vs inviscid wave, $\Lambda = 0.3$ m, $\phi_0 = 0.4$ | "almost identical" | see below (test config: shorter wave) | agrees |
# | 80/20 wave speed | 0.42 ± 0.035 m/s (measured) | see section 6 | overpredicted with $h_0 = 2$ mm |
# | 40/60 wave speed | 0.34 ± 0.02 m/s (measured) | see section 6 | within the uncertainty |
# | viscous guess | continuation in $\Lambda$ from a limit cycle | trough continuation first, then $\Lambda$ | plain $\Lambda$ steps fall onto the uniform flow near the Hopf point |

# %%
mv, steps_v = ch05.viscous_family(float(opts.get("viscous_wavelength_m", 0.3)), int(opts.get("viscous_steps", 8)))
vw = steps_v[-1]
iw = rw.wave_at_wavelength(mv, 2e-3, vw.wavelength)
pd.DataFrame(
    {
        "viscous": [vw.speed, vw.amplitude * 1e3, vw.mean_flux * 1e4],
        "inviscid": [iw.speed, iw.amplitude * 1e3, iw.mean_flux * 1e4],
    },
    index=["u_w [m/s]", "amplitude [mm]", "mean flux [cm^2/s]"],
)

# %% [markdown]
# ## 8. Time-dependent simulations (section 6, figures 12-15)
#
# **What is solved.** The full system — mass and momentum (3.9)-(3.10) with
# $\chi = 1$, the dynamic friction law (3.12) with the mixture coefficients
# (3.14)-(3.17) of the inflow concentration $\bar\phi_0$, the viscous term
# $\partial_x(\nu h^{3/2}\partial_x\bar u)$, and the large-particle transport
# equation (3.7)
#
# $$\partial_t(h\bar\phi) + \partial_x\bigl(h\bar u\,g(\bar\phi)\bigr) = 0,\qquad
# g(\bar\phi) = \bar\phi - G(\bar\phi) = \bar\phi\bigl(1 - A(1 - \bar\phi)\bigr)$$
#
# — on $0 \le x \le 5$ m from the steady uniform state (6.1) $h_0 = 2$ mm,
# $\bar u_0$ from the flow rule, $\bar\phi_0$, with the inflow (6.2)
# $h(0,t) = h_0 + \delta h_1(t)$, $\bar u(0,t) = \bar u_0$, $\bar\phi(0,t) = \bar\phi_0$,
# $\delta = h_0/100$, and free outflow at $x = 5$ m
# (`thesislib.models.rollwaves1d`). The thesis states
# $\nu = 0.001$ m$^{3/2}$/s for these runs (the mixture value (3.19) would be
# $2.8\times10^{-4}$ for $\bar\phi_0 = 0.8$); we use its value.
# The red tracer field $\bar\phi_R$ obeys the same equation from $t = 20$ s on,
# with $\bar\phi_R = \bar\phi$ inside the tracer region and 1 elsewhere (6.3),
# $\bar\phi_R(0,t) = 1$ (6.4): the red grains lie between $\eta_R = h\bar\phi_R$
# and $h$. Surface particles move with $dx/dt = u_s = (1 + A)\bar u$ (6.5), the
# linear profile (3.5) at $z = h$.
#
# **Numerics.** The bulk uses the shared Kurganov–Tadmor core
# (`thesislib.numerics.KT1D`: generalised minmod with $\theta = 2$, SSP-RK2, CFL
# 0.225, explicit viscous flux, friction as the projection of the core) with
# Dirichlet inflow ghost cells at the stage's time. The concentrations use the
# kernels of `thesislib.numerics.kt1d_scalars`: the face flux is the KT mass
# flux times $g(\bar\phi)$ at the upwind reconstructed value. For $0 \le A \le 1$,
# $g$ increases on $[0, 1]$ ($g' = 1 - A + 2A\bar\phi$), so every concentration
# characteristic, $\bar u\,g'(\bar\phi)$, moves downslope, and the fastest is the
# free-surface velocity $(1 + A)\bar u$. That speed exceeds $|\bar u| + c$ when
# $(1 + A)Fr > 1 + Fr$ (for example $A = 0.5$, $Fr_0 = 2.6$), so it is included in the
# CFL step. The update is written in increment form,
# $\bar\phi^{new} = r + \{\dots\}/h^{new}$ with $r$ the cell's own value. It is
# algebraically conservative, and with $A = 0$ a uniform $\bar\phi$ stays uniform bit for bit. The tests
# (`tests/test_rollwaves1d.py`) check the steady uniform flow (bit for bit),
# the budgets of bulk, small, large and red volume to round-off with inflow and
# outflow, $0 \le \bar\phi \le 1$, passive advection at $A = 0$, the surface
# speed $(1 + A)\bar u_0$, and the wave speed against the travelling wave of the
# same flux and wavelength under grid refinement (relative error $-1.37\,\%$,
# $-0.83\,\%$, $-0.48\,\%$ at $\Delta x = 8, 4, 2$ mm on a 4 m chute, decreasing like
# $\Delta x^{0.8}$).
#
# **Differences from the thesis.** (i) The thesis uses a WENO reconstruction and a
# Runge–Kutta–Chebyshev stepper; here it is KT with minmod and SSP-RK2. (ii) The
# thesis describes the random perturbation only as "a random sum of Fourier modes
# and coefficients". Here it is 16 sines with random frequencies in
# [0.5, 3] Hz, random amplitudes and phases (seed 1), normalised so that
# $|h_1| \le 1$. (iii) The thesis gives neither the tracer regions nor the snapshot
# times of figure 13. Here the region is 5 cm long and ends 1 cm behind the first
# front past $x = 2.5$ m, and the snapshots are 0, 0.6, 1.2 and 1.8 s after it is
# introduced. In figures 14 and 15 the region is $0.2 < x < 0.4$ m at 20 s.
# (iv) The default grid is 5000 cells ($\Delta x$ = 1 mm, 270 cells per 2 Hz
# wave). At 20 s the last wave's wavelength is within 0.2 % of the
# $\Delta x$ = 0.5 mm run, and its amplitude within 1.6 %. `config/paper.yaml`
# runs the thesis's 50 000 cells; the convergence table after the comparison of
# section 8 puts the three grids side by side.
#
# This notebook loads `results/ch05/rollwaves1d/<run>.nc` when present and
# otherwise computes the runs of the active configuration here (under
# `config/test.yaml`: 1000 cells, short runs, a few seconds in all).

# %%
import os

from thesislib.analysis import ch05 as an5
from thesislib.models import rollwaves1d as rw1
from thesislib.simulate import run_params

PDE_RUNS = ("a01", "a05", "random_phi08", "random_phi04")
pde, computed_here = {}, []


def load_or_run(r):
    """The result of run r when present (unless THESISLIB_CH05_SMALL=1), else computed here."""
    try:
        if os.environ.get("THESISLIB_CH05_SMALL") == "1":
            raise FileNotFoundError(r)
        return an5.load_sim(r)
    except FileNotFoundError:
        computed_here.append(r)
        return rw1.run(rw1.RollWaves1DParams.from_dict(run_params(config, "rollwaves1d", r)), progress=False)


for r in PDE_RUNS:
    pde[r] = load_or_run(r)
if computed_here:
    print("results not found, computed here with the active configuration:", computed_here)
for r, d in pde.items():
    i = d["info"]
    v0, v, b = i["initial_volumes"], i["final_volumes"], i["budget"]
    err = (v["h"] - v0["h"] - b["in_h"] + b["out_h"]) / b["in_h"]
    print(f"{r}: {an5.sim_grid_label(d)}; {i['nsteps']} steps, dt {i['dt_min']:.3g}-{i['dt_max']:.3g} s, "
          f"binding {({k: n for k, n in i['binding'].items() if n})}; mass budget error {err:.1e}")

# %% [markdown]
# ### Periodic inflow, $f$ = 2 Hz (figure 12)
#
# The thickness profiles of the two runs are identical (the bulk does not depend on
# $\bar\phi$). The waves grow downslope and saturate after about 2 m into a
# periodic train. For $A = 0.1$ the interface follows the wave (the *continuous*
# class of section 5); for $A = 0.5$ a full internal concentration shock forms, with
# only small grains behind it. In panels (c, d) the last wave is compared with the
# inviscid travelling wave that has the inflow flux $q_0$, the inflow small-particle
# flux $q_0^S$ and the forcing frequency (red): the two agree closely in both regimes,
# as the thesis finds.

# %%
show(ch05.plot_fig5_12(pde["a01"], pde["a05"]))

# %% [markdown]
# ### Tracer region and surface particles (figure 13)
#
# For $A = 0.1$ the waves overtake the red region, which is compressed as a front
# passes through it and then dilates along the wave's back; the two surface particles
# stay a finite distance apart (the concertina effect). For $A = 0.5$ the region, which
# starts just behind a front, is sheared forward onto the front and then travels with it.
# Both particles reach the crest and move with the wave.

# %%
show(ch05.plot_fig5_13(pde["a01"], pde["a05"]))

# %% [markdown]
# ### Random inflow perturbation (figures 14, 15)
#
# Waves of different speeds and amplitudes form and merge. The large grains gather at
# the wave fronts, and the waves are slower in the mixture with more large grains
# ($\bar\phi_0 = 0.4$). The red region moves more slowly than the waves in both mixtures,
# with the concertina effect. At $x = 3.25$ m the waves of $\bar\phi_0 = 0.4$ are
# smaller, but both are larger than the measured ~1 and ~0.5 mm, as the thesis also
# finds for its own simulations.

# %%
show(ch05.plot_fig5_14(pde["random_phi08"], pde["random_phi04"]))

# %%
show(ch05.plot_fig5_15(pde["random_phi08"], pde["random_phi04"]))

# %% [markdown]
# ### Simulated waves against the travelling waves and the experiments
#
# The table below (also `tables/ch05/pde_wave_comparison`) compares the simulated
# waves with the inviscid travelling waves of `thesislib.rollwaves`. For the periodic
# runs the reference wave has the inflow flux and the forcing frequency; for the
# random runs it has the inflow flux and the median front spacing. The random runs
# are also compared with the measured speeds and amplitudes. Front speeds come from
# fronts (downward crossings of the mean thickness) tracked across the space-time
# frames; the $\pm$ is their spread over the waves.

# %%
pde_table = an5.pde_comparison(pde)
pde_table

# %% [markdown]
# **Under grid refinement.**  The same comparison on 10 000 cells ($\Delta x$ = 0.5 mm) and on
# the thesis's 50 000 cells ($\Delta x$ = 0.1 mm) comes from the committed summaries
# `reproduced/grid2x/ch05_comparison.csv` and `reproduced/paper/ch05_comparison.csv` (their
# headers record the commit, config, grid and wall time of every run); table `ch05/convergence`
# puts each value on the three grids side by side, with the relative change from grid to grid
# and the observed order $p$ of $f(n) = f_* + C n^{-p}$ where three grids give one (the grids
# are not refined by one ratio: $n$ = 5000, 10 000, 50 000).

# %%
from IPython.display import display  # noqa: E402

from thesislib import reproduced  # noqa: E402
from thesislib import tables as thesis_tables  # noqa: E402

if not computed_here and config.get("resolution", "default") == "default":
    conv = thesis_tables.get("ch05", "convergence").func(config=config)
    with pd.option_context("display.float_format", "{:.4g}".format, "display.max_columns", None):
        display(conv)
else:  # results computed here or another resolution: the committed summaries as they are
    for line, table in reproduced.committed_summaries("ch05"):
        print(line)
        if table is not None:
            display(table)

# %% [markdown]
# **Rows for the comparison table of section 7** (default configuration; the
# computed table above gives the values of the active configuration):
#
# | quantity | thesis | reproduction | note |
# |---|---|---|---|
# | last wave vs inviscid wave, $A = 0.1$ and $0.5$ (fig. 12c, d) | "excellent agreement" | speed 0.3 % and wavelength 0.3 % below the $f$-matched wave; crest 3.5 % lower | the viscous crest is rounded; the error shrinks under refinement |
# | concentration class at $f$ = 2 Hz | continuous ($A$ = 0.1), full internal shock ($A$ = 0.5) | same, in the PDE and the ODE | agrees |
# | tracer kinematics (fig. 13) | concertina ($A$ = 0.1); tracer and particles carried to the front ($A$ = 0.5) | same | agrees |
# | simulated wave speed, $\bar\phi_0 = 0.8$, random inflow | not stated | 0.49 ± 0.03 m/s | above the measured 0.42 ± 0.035 m/s, like the travelling-wave theory with $h_0$ = 2 mm (section 6) |
# | simulated wave speed, $\bar\phi_0 = 0.4$, random inflow | not stated | 0.31 ± 0.01 m/s | slightly below the measured 0.34 ± 0.02 m/s |
# | ordering of speeds between mixtures | slower with more large grains | same | agrees |
# | amplitude at $x$ = 3.25 m | smaller for $\bar\phi_0 = 0.4$, both larger than the experiments | 3.4 and 2.2 mm (medians) vs ~1 and ~0.5 mm | agrees with the thesis's remark |
# | numerical method | WENO + RKC, 50 000 cells | KT minmod + SSP-RK2, 5000 cells (paper config: 50 000) | convergence table above (5000, 10 000, 50 000 cells) |
# | random perturbation | "random sum of Fourier modes" | 16 seeded sines, 0.5–3 Hz, $\lvert h_1\rvert \le 1$ | the thesis's modes are not stated |

# %% [markdown]
# ## 9. Beyond the thesis: friction set by the local concentration
#
# The model of section 3 is *effectively monodisperse*: the friction and flow-rule
# parameters $\mu_1, \mu_2, \beta, L$ are the mixture values (3.14)–(3.17) of the inflow
# concentration $\bar\phi_0$, everywhere and at all times, so the bulk (3.9)–(3.10) does
# not feel the segregation. The thesis says this "does not correspond to reality, where
# local accumulation of a given species affects the granular rheology locally", and
# proposes time-dependent simulations of the fully coupled system, with the basal
# friction a function of the local concentration (chapter 5 section 7; the paper's
# conclusions: "using the local depth-averaged concentration $\bar\phi(x, t)$ in our
# friction law").
#
# `RollWaves1DParams(coupling="local")` does this: at every stage the parameters
# (3.14)–(3.17) are computed cell by cell from the local $\bar\phi(x, t)$, by the same
# weighting as `thesislib.materials.bidisperse_mixture` (`materials.mixture_weight`,
# compiled by numba for the cells). The viscosity stays $\nu = 10^{-3}$ m$^{3/2}$/s as in
# the thesis's runs; the inflow is the steady uniform flow of the $\bar\phi_0$ mixture in
# both models. Large grains have the higher friction angles and the longer $L$ (table 5.1),
# so a wave front, where the large grains gather, brakes harder than under the
# effective model, and the small-grain-rich tail less.
#
# The runs `<run>_local` of the configuration are the four runs of section 8 with this
# option. They are loaded when present, otherwise computed here with the active
# configuration. The 10 000-cell runs of `config/ch05_grid2.yaml` (`<run>_nx10000`) are
# added to the table when their result files exist, and the thesis grid's (50 000 cells,
# `config/paper.yaml`) from the committed summary `reproduced/paper/ch05_coupling_comparison.csv`
# (`thesislib summarise ch05_coupling`; its header records the commit, grid and wall time of each
# run) when it has been made: the columns stay empty until then.

# %%
coupled = dict(pde)
for r in an5.COUPLED_RUNS.values():
    coupled[r] = load_or_run(r)
    if r in computed_here:
        print("computed here:", r, an5.sim_grid_label(coupled[r]))
for r in list(coupled):
    g2 = an5.load_optional(r + an5.GRID2_SUFFIX) if os.environ.get("THESISLIB_CH05_SMALL") != "1" else None
    if g2 is not None:
        coupled[r + an5.GRID2_SUFFIX] = g2
coupling_table = an5.with_thesis_grid(an5.coupling_comparison(coupled), an5.load_coupling_summary())
coupling_table

# %% [markdown]
# Whether the effect of the coupling depends on the grid: the wave-speed change on this grid
# beside the thesis grid's, for the pairs of the committed summary.

# %%
change_q = "wave speed change, local / effective - 1 [%]"
for r in an5.COUPLED_RUNS:
    row = coupling_table[(coupling_table["run"] == r) & (coupling_table["quantity"] == change_q)]
    if len(row) and row["local (50 000 cells)"].iloc[0]:
        print(f"{r}: local / effective - 1 = {row['local'].iloc[0]} % here "
              f"({an5.sim_grid_label(coupled[r]).split(',')[0]}), {row['local (50 000 cells)'].iloc[0]} % on 50 000 cells")
    else:
        print(f"{r}: not yet made on the thesis grid")

# %% [markdown]
# The answer, computed from the runs above: the change of the wave speed, wavelength and
# amplitude under the local coupling, and where the wave speeds of the random runs lie
# relative to the measured ones (in units of the quoted uncertainty).

# %%
exp_v = an5.experiment_speeds()
for r, rl in an5.COUPLED_RUNS.items():
    me, ml = an5.coupling_measures(coupled[r]), an5.coupling_measures(coupled[rl])
    line = (f"{r}: wave speed {me['speed']:.3f} -> {ml['speed']:.3f} m/s ({100 * (ml['speed'] / me['speed'] - 1):+.1f} %), "
            f"wavelength {100 * (ml['wavelength'] / me['wavelength'] - 1):+.1f} %, "
            f"amplitude {100 * (ml['amplitude'] / me['amplitude'] - 1):+.1f} %, "
            f"phi at the crest {me['crest_phi']:.3f} -> {ml['crest_phi']:.3f}, "
            f"particle speed / wave speed {me['particles']['speed_ratio']:.2f} -> {ml['particles']['speed_ratio']:.2f}")
    e = exp_v.get(me["phi0"]) if r.startswith("random") else None
    if e:
        line += (f"; measured {e[0]:.2f} +- {e[1]:.3f} m/s: effective {(me['speed'] - e[0]) / e[1]:+.1f}, "
                 f"local {(ml['speed'] - e[0]) / e[1]:+.1f} uncertainties away")
    print(line)

# %%
show(ch05.plot_coupled_periodic({r: (coupled[r], coupled[r + "_local"]) for r in ("a01", "a05")}))

# %%
show(ch05.plot_coupled_speeds({r: (coupled[r], coupled[rl]) for r, rl in an5.COUPLED_RUNS.items()},
                              {r: coupled[r + an5.GRID2_SUFFIX] for r in list(an5.COUPLED_RUNS) + list(an5.COUPLED_RUNS.values())
                               if r + an5.GRID2_SUFFIX in coupled}))

# %%
show(ch05.plot_coupled_particles({r: (coupled[r], coupled[rl]) for r, rl in an5.COUPLED_RUNS.items()}))

# %%
show(ch05.plot_fig5_14(coupled["random_phi08_local"], coupled["random_phi04_local"]))
