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
# # Chapter 3 — Self-channelisation and levee formation: the steady theory
#
# Rocha, Johnson & Gray (2019) model a self-channelised leveed flow with the
# depth-averaged avalanche equations (2.2)–(2.4), a hysteretic basal friction
# law (2.7)–(2.12) and the depth-averaged viscous terms of Gray & Edwards (2014)
# with coefficient $\nu$ (2.15).  This notebook reproduces the *steady* part of
# the chapter (section 3 and appendices A, B): why the inviscid problem is
# degenerate, how viscosity selects a unique thickness $H$, width $W$ and
# velocity profile $\bar u(y)$ for a given mass flux $Q_M$, the boundary-layer
# structure next to the levees, and the comparisons with Takagi et al. (2011)
# (sand) and Félix & Thomas (2004) (glass beads).  It ends with a table of every
# steady-state number that the thesis states, next to the reproduced value.
#
# Everything is computed by `thesislib.channel` (the steady theory) on top of
# `thesislib.friction` (the one implementation of the friction law and $\nu$).
# Units are SI inside the library; the figures convert to mm, cm and g/s.

# %%
import math

import numpy as np
import pandas as pd
from IPython.display import display

from thesislib import channel as ch
from thesislib import data
from thesislib import friction as fr
from thesislib import profiles, tables
from thesislib.analysis import ch03 as an3
from thesislib.figures import ch03 as figs
from thesislib.materials import GLASS_FELIX2004 as GLASS
from thesislib.materials import GLASS_MANGENEY2007
from thesislib.materials import SAND_TAKAGI2011 as SAND
from thesislib.paths import load_config
from thesislib.render import show

cfg = load_config()
pd.set_option("display.precision", 4)
pd.set_option("display.width", 160)

# %% [markdown]
# ## Materials (table 3.1) and the friction law
#
# The friction coefficient is dynamic, $\mu_D$ (2.10), for $Fr \ge \beta_*$,
# intermediate, $\mu_I$ (2.12), for $0 < Fr < \beta_*$ and static (up to
# $\mu_{start}(h)$, 2.11) at rest, with $Fr = |\bar u|/\sqrt{gh\cos\zeta}$,
# $\beta_* = \Lambda\beta - \Gamma$ and $h_* = \Lambda h_{stop}$.  With
# $\kappa = 1$ the intermediate friction is linear in $Fr$.  Table 3.1 and the
# derived thresholds:

# %%
display(tables.get("ch03", "table3_1_parameters").func(cfg))
derived = tables.get("ch03", "derived_steady").func(cfg)
display(derived.set_index("material").T)

# %%
show(figs.fig3_6(cfg))

# %% [markdown]
# ## The steady problem in the channel (section 3.1)
#
# For a steady flow uniform in $x$, (2.2) and the no-flux condition (3.2) give
# $\bar v = 0$, the cross-slope balance gives a constant thickness $h = H$
# (3.3)–(3.4), and the downslope balance (2.3) reduces to
#
# $$\frac{d^2\bar u}{dy^2} = \frac{2 g\cos\zeta}{\nu\sqrt H}\bigl(\mu_b(H,\bar u) - \tan\zeta\bigr), \tag{3.5}$$
#
# with no slip and no lateral shear at the levee–channel interfaces,
# $\bar u = d\bar u/dy = 0$ at $y = \pm W/2$ (3.6)–(3.7), and the flux
# constraint $Q_M = \rho H\int_{-W/2}^{W/2}\bar u\,dy$ (3.8).  A second-order ODE
# with two unknown constants ($H$, $W$) and four conditions: a closed problem.
#
# ## The inviscid degeneracy (section 3.2)
#
# With $\nu = 0$, (3.5) collapses to $\mu_b(H,\bar u) = \tan\zeta$: plug flow at
#
# $$\bar u_{steady} = \sqrt{gH\cos\zeta}\Bigl(\frac{H\beta}{\gamma L} - \Gamma\Bigr),\qquad
#   \gamma = \frac{\mu_2 - \tan\zeta}{\tan\zeta - \mu_1}, \tag{3.9, 3.10}$$
#
# and the flux fixes only $W = Q_M/(\rho H\bar u_{steady}(H))$ (3.11).  Both
# velocity boundary conditions are lost (contact discontinuities at the edges);
# the only remaining constraint is that static and moving grains coexist at the
# same thickness, $h_* \le H \le h_{start}$.  Every $H$ in that range is a
# solution: figure 3.7 shows three for glass beads at $Q_M = 12$ g/s, each with
# the *minimal levees* of appendix B (static grains on the brink of yield,
# $dh/dy = \mp\sqrt{\mu_{start}(h)^2 - \tan^2\zeta}$, (B 4)).

# %%
show(figs.fig3_7(cfg))

# %%
hs, hst = fr.h_star(GLASS), fr.h_start(GLASS)
inv = {name: ch.inviscid_channel(GLASS, 0.012, H)
       for name, H in (("h*", hs), ("mid", 0.5 * (hs + hst)), ("h_start", hst))}
display(
    pd.DataFrame(
        {k: {"H [mm]": c.H * 1e3, "W [cm]": c.W * 100, "u_steady [m/s]": c.u, "W_total [cm]": c.W_total * 100}
         for k, c in inv.items()}
    )
)
print(f"widest/narrowest channel: {inv['h*'].W / inv['h_start'].W:.3f}")

# %% [markdown]
# The widest channel ($H = h_*$) is 1.64 times wider than the narrowest
# ($H = h_{start}$), yet the total widths with minimal levees are almost equal,
# and the total width is *smallest* in between — non-monotonic in $H$, as the
# thesis states — because $dh/dy \to 0$ in (B 4) as $h \to h_{start}$.
#
# ## The viscous channel (section 3.3)
#
# Measure $\hat y = y + W/2$ from the levee (3.12).  Next to the levee the flow is
# slow and the friction intermediate; with $\kappa = 1$, (3.5) is linear,
#
# $$\frac{d^2\bar u}{d\hat y^2} = b - a\bar u,\quad
#  b = K\bigl(\mu_{start}(H) - \tan\zeta\bigr),\quad
#  a = \frac{K\bigl(\mu_{start}(H) - \mu_D(H,\beta_*)\bigr)}{\bar u_{transition}},\quad
#  K = \frac{2g\cos\zeta}{\nu\sqrt H} \tag{3.13–3.15}$$
#
# so that $\bar u = (b/a)(1-\cos\sqrt a\,\hat y)$ (3.16) up to the transition
# $\bar u_{transition} = \beta_*\sqrt{gH\cos\zeta}$ (3.17) at
# $\hat y_t = a^{-1/2}\cos^{-1}(1 - a\bar u_t/b)$ (3.18), where the slope is
# $\sqrt{\bar u_t(2b - a\bar u_t)}$ (3.19).  In the core the friction is dynamic:
#
# $$\frac{d^2\bar u}{d\hat y^2} = \frac{\bar u - \bar u_{steady}}{c\bar u + d},\qquad
#  c = \frac{\nu\sqrt H}{2g(\mu_2 - \tan\zeta)\cos\zeta},\quad
#  d = \frac{\nu H(\Gamma L + H\beta)}{2(\mu_2-\tan\zeta)L\sqrt{g\cos\zeta}}, \tag{3.20, 3.21}$$
#
# (a saddle at $\bar u_{steady}$), with first integral, for zero slope at the
# centre-line velocity $\bar u_c$,
#
# $$\Bigl(\frac{d\bar u}{d\hat y}\Bigr)^2
# = \frac{2}{c^2}\Bigl[(c\bar u_{steady}+d)\ln\frac{c\bar u_c + d}{c\bar u + d} - c(\bar u_c - \bar u)\Bigr].
# \tag{3.23}$$
#
# Equating the two slopes at $\bar u_t$ (3.24) gives $\bar u_c(H)$; the width is
# the quadrature (3.25) and the flux follows from (3.8).  Solutions exist for
# $H\in[H_{min}, H_{max}]$: $H_{max}$ where the intermediate orbit just reaches
# $\bar u_t$ ($2b = a\bar u_t$), $H_{min}$ where the orbit is homoclinic
# ($\bar u_c = \bar u_{steady}$).  Below $Q_{min} = Q_M(H_{max})$ only the
# intermediate law acts: one period of the cosine, $W = 2\pi/\sqrt a$.
#
# **Conditioning.**  On the dynamic branch $H - H_{min} = O(\bar u_{steady} - \bar u_c)$,
# which is below round-off at the fluxes of figure 3.9, while $W$ and $Q_M$ grow
# like $\ln(1/(\bar u_{steady} - \bar u_c))$.  `thesislib.channel` therefore
# parameterises the branch by the *log gap*
# $\ell = \ln\bigl[(\bar u_{steady}-\bar u_c)/(\bar u_{steady}-\bar u_t)\bigr]\in(-\infty,0]$,
# solves (3.24) for $H$ at given $\ell$, and inverts the monotonic $Q_M(\ell)$.
# The core quadrature uses $\bar u = \bar u_{steady} - \delta\cosh\theta$, the exact
# solution of the linearisation (3.26): the width is
# $\sqrt{D}\,\theta_m$ plus a rapidly decaying correction, so neither the
# integrable singularity at $\bar u_c$ nor the wide plateau needs resolving, and
# (3.23) is rewritten with $\mathrm{log1p}$ so that nothing cancels near $\bar u_c$.

# %%
for m in (SAND, GLASS):
    Hmin, Hmax = ch.existence_range(m)
    print(
        f"{m.name:34s} h_stop = {fr.h_stop(m) * 1e3:.3f} mm, h* = {fr.h_star(m) * 1e3:.3f} mm, "
        f"[H_min, H_max] = [{Hmin * 1e3:.4f}, {Hmax * 1e3:.4f}] mm, h_start = {fr.h_start(m) * 1e3:.3f} mm, "
        f"Q_min = {ch.Q_min(m) * 1e3:.3f} g/s"
    )
for Q in (0.01, 0.05, 0.25):
    s = ch.steady_channel(SAND, Q)
    print(f"sand {Q * 1e3:5.0f} g/s: H = {s.H * 1e3:.6f} mm, W = {s.W * 100:6.2f} cm, log gap = {s.log_gap:8.3f}, "
          f"u_c = {s.u_centre:.5f} m/s, flux check {s.Q_check / Q - 1:+.1e}")

# %% [markdown]
# ### Phase plane (figure 3.8)
#
# Closed orbits for sand: the intermediate part is an ellipse about $b/a$, the
# dynamic part bends towards the saddle at $\bar u_{steady}$.  A thinner channel
# gives a larger orbit — wider and faster — so the flux *increases* as $H$
# *decreases* towards $H_{min}$.

# %%
show(figs.fig3_8(cfg))

# %% [markdown]
# ### An independent check: the boundary-value problem solved directly
#
# `scipy.integrate.solve_bvp` on (3.5)–(3.8) over the half channel, with $H$ and
# $W$ as unknown parameters and $\mu_b$ from `thesislib.friction.mu_basal`
# (`thesislib.channel.bvp.direct_bvp`; the test-suite repeats this at five fluxes for each material).

# %%
from scipy.optimize import brentq  # noqa: E402

from thesislib.channel.bvp import direct_bvp  # noqa: E402

for m, Q in ((SAND, 0.02), (GLASS, 0.005)):
    s = ch.steady_channel(m, Q)
    r = direct_bvp(m, [Q], 1.002 * s.H, 1.1 * s.W)[0]
    print(f"{m.name:34s} Q = {Q * 1e3:4.1f} g/s: semi-analytic H = {s.H * 1e3:.6f} mm, W = {s.W * 100:.4f} cm; "
          f"solve_bvp H = {r.p[0] * 1e3:.6f} mm, W = {r.p[1] * 100:.4f} cm "
          f"(rel. diff {r.p[0] / s.H - 1:+.1e}, {r.p[1] / s.W - 1:+.1e})")

# %% [markdown]
# ## Boundary layers and the force balance (section 3.4, figure 3.9)
#
# At large flux $H \to H_{min}$, the orbits are almost identical and the profiles
# collapse onto one another in the levee-centred coordinate.  The shear band
# has an inner (intermediate-friction) layer of width $W_{inner} = \hat y_t$
# (3.27) and an outer (dynamic) layer of width $W_{outer} = \sqrt{c\bar u_{steady} + d}$
# (3.28).  Panel (d): next to the levee the friction exceeds gravity and the
# viscous force drives the flow; beyond the inflection point (green) viscosity
# brakes it; in the plateau friction balances gravity.  The viscous force is the
# numerical second derivative of the returned profile, so its balance with
# gravity + friction is a check, not a definition.

# %%
show(figs.fig3_9(cfg))

# %%
s150 = ch.steady_channel(SAND, 0.15, n=2001)
half = s150.yhat <= s150.W / 2
Fr150 = s150.u / math.sqrt(SAND.g * s150.H * math.cos(SAND.zeta))
net150 = (SAND.tan_zeta - np.asarray(fr.mu_basal(s150.H, Fr150, SAND))) / SAND.tan_zeta  # = -viscous force
flat = s150.yhat[half][np.where(np.abs(net150[half]) > 1e-4)[0][-1] + 1]
print(f"sand, W_inner = {s150.W_inner * 100:.3f} cm, W_outer = {s150.W_outer * 100:.3f} cm; at 150 g/s the viscous "
      f"force is below 1e-4 rho g H sin(zeta) beyond yhat = {flat * 100:.2f} cm "
      "(thesis: 'extremely small' for yhat > 5 cm)")

# %% [markdown]
# ## Comparison with Takagi et al. (2011): sand at 32° (figures 3.10, 3.11)
#
# Two branches: the physically realised one with a dynamic core above $Q_{min}$,
# nearly constant $H \to H_{min}$, and the intermediate-only branch below, with
# $H$ rising steeply to $h_{start}$.  The band is Takagi et al.'s measured
# thickness $H = 8.3 \pm 0.4$ mm (the individual $H$, $W$ points of their
# figure are not quoted in the thesis text, so they are not drawn).  The
# approximate width (3.29),
# $W \approx 2\sqrt{c\bar u_{steady}+d}\cosh^{-1}[\bar u_{steady}/(\bar u_{steady}-\bar u_c)]$,
# runs parallel to the exact width, about $2W_{inner}$ narrower.

# %%
show(figs.fig3_10(cfg))

# %%
show(figs.fig3_11(cfg))

# %% [markdown]
# The surface velocity uses the exponential profile (A 2) with $u_s = 2.35\bar u$,
# i.e. $\lambda$ from (A 3):

# %%
lam = profiles.exponential_lambda(2.35)
print(f"lambda(u_s/u = 2.35) = {lam:.4f};  lambda(2.7) = {profiles.exponential_lambda(2.7):.4f};  "
      f"Bagnold u_s/u = {profiles.BAGNOLD_SURFACE_RATIO:.4f}")

# %% [markdown]
# ## Comparison with Félix & Thomas (2004): glass beads at 25° (figures 3.12, 3.13)
#
# The channel thickness is almost independent of the flux.  The thesis quotes
# two measured thicknesses (3.12 mm at 8 g/s, 3.37 mm at 17.5 g/s); their total
# widths and laser profiles are not quoted in the text, so panel (b) shows the
# theory only.

# %%
show(figs.fig3_12(cfg))

# %%
show(figs.fig3_13(cfg))

# %% [markdown]
# ## The red-sand channels of figures 3.1–3.4
#
# The thesis's own experiments (160–200 µm red sand at 34°) quote channel and
# total widths, but **no friction parameters** for this sand; the model cannot
# be evaluated for it without fitting, which we do not do.  The data are shown
# as measured.

# %%
display(data.load("ch3_red_sand_channels").raw)
show(figs.fig_red_sand(cfg))

# %% [markdown]
# ## The $\kappa = 10^{-3}$ check
#
# With the Pouliquen & Forterre (2002) value $\kappa = 10^{-3}$ the intermediate
# friction drops almost at once to $\mu_D(h, \beta_*)$, the phase-plane orbit
# has almost no intermediate part, and $[H_{min}, H_{max}]$ collapses onto $h_*$
# (section 3.5.1; section 4.5 for the law of Mangeney et al. 2007, where $h_* = h_{stop}$).

# %%
show(figs.fig_kappa(cfg))
kc = an3.kappa_check_rows((1.0, 1e-3))
display(kc)

# %% [markdown]
# ## Steady-state numbers: thesis against reproduction
#
# Every steady-state number that the thesis states, the reproduced value and the
# relative difference; then the values that read `[withheld]` in this copy of
# the thesis, computed here.

# %%
def g(mat, Q):
    return ch.steady_channel(mat, Q, n=2)


sand_lo, sand_hi = ch.existence_range(SAND)
glass_lo, glass_hi = ch.existence_range(GLASS)
kc_s = kc[(kc["material"] == SAND.name) & (kc["kappa [-]"] == 1e-3)].iloc[0]
kc_g = kc[(kc["material"] == GLASS.name) & (kc["kappa [-]"] == 1e-3)].iloc[0]
kc_m = kc[(kc["material"] == GLASS_MANGENEY2007.name) & (kc["kappa [-]"] == 1e-3)].iloc[0]
H8, H175 = g(GLASS, 0.008).H, g(GLASS, 0.0175).H
hstop_M = fr.h_stop(GLASS_MANGENEY2007)
u50 = g(SAND, 0.05)

rows = [
    ("sand H (Takagi et al. 2011), 32°", "8.3 ± 0.4 mm", 8.3, g(SAND, 0.05).H * 1e3,
     "H at 50 g/s (H_min = %.3f mm for Q -> inf); inside the measured band (7.9-8.7 mm)" % (sand_lo * 1e3)),
    ("glass H at 8 g/s (Félix & Thomas 2004)", "3.12 mm", 3.12, H8 * 1e3, "model H is almost flux-independent"),
    ("glass H at 17.5 g/s (Félix & Thomas 2004)", "3.37 mm", 3.37, H175 * 1e3,
     "differs: the model's H decreases with Q_M (-> H_min) and cannot rise from 3.12 to 3.37 mm; "
     "the slope angle of these measurements is not stated with them"),
    ("kappa = 1e-3, sand: H_min/h* - 1", "~0.1 %", 0.1, kc_s["H_min/h* - 1 [%]"],
     "order of magnitude as stated ('slightly, ~0.1 %')"),
    ("kappa = 1e-3, sand: H_max/h* - 1", "~0.1 %", 0.1, kc_s["H_max/h* - 1 [%]"], "order of magnitude as stated"),
    ("kappa = 1e-3, sand with the full Pouliquen & Forterre law (Gamma = 0, beta* = beta)", "~0.1 %", 0.1,
     (ch.existence_range(SAND.pouliquen_forterre_2002())[1] / fr.h_star(SAND.pouliquen_forterre_2002()) - 1) * 100,
     "[%]; which variant the thesis used is not stated; both are 'slightly (~0.1 %)' above h*"),
    ("kappa = 1e-3, glass: H_min, H_max / h* - 1", "extremely close to h*", float("nan"), kc_g["H_max/h* - 1 [%]"],
     "[%] above h*"),
    ("kappa = 1e-3, Mangeney et al. law: [H_min, H_max]/h_stop - 1 (§4.5)", "~0.1 %", 0.1, kc_m["H_max/h* - 1 [%]"],
     "h* = h_stop for this law"),
    ("lambda for u_s = 2.35 u (A 3)", "2.05", 2.05, lam, "rounding"),
    ("lambda for u_s = 2.7 u (Russell et al. 2019)", "2.45", 2.45, profiles.exponential_lambda(2.7),
     "thesis value is 1 % low"),
    ("Bagnold u_s/u", "1.67", 1.67, profiles.BAGNOLD_SURFACE_RATIO, "5/3, rounding"),
    ("(2.7 - 2.35)/2.35 'within 15 %'", "< 15 %", 15.0, (2.7 - 2.35) / 2.35 * 100, "14.9 %"),
    ("Mangeney et al.: 1.03 h_stop (L = 0.8 mm) (§4.5)", "2.754 mm", 2.754, 1.03 * hstop_M * 1e3,
     "h_stop from friction.h_stop"),
    ("Mangeney h_stop vs experimental-fit h_stop (L 0.8 vs 0.65 mm)", "about 25 % larger", 25.0,
     (hstop_M / fr.h_stop(GLASS) - 1) * 100, "'about'"),
    ("Mangeney shear layer in grid cells, (ny/Ly) W_boundary", "3.3", 3.3, 300 / 0.2 * 0.0022, "arithmetic"),
    ("sand 150 g/s: viscous force negligible for yhat > (fig 3.9d)", "5 cm", 5.0, flat * 100,
     "|viscous| < 1e-4 rho g H sin(zeta)"),
    ("sand, 100 g/s: steeper slope (31.5 -> 32.5 deg) gives a thinner, slower channel", "H, u decrease", float("nan"),
     ch.steady_channel(SAND.at_slope(32.5), 0.1, n=2).H / ch.steady_channel(SAND.at_slope(31.5), 0.1, n=2).H,
     "ratio H(32.5)/H(31.5); u_c ratio %.3f" % (ch.steady_channel(SAND.at_slope(32.5), 0.1, n=2).u_centre
                                                / ch.steady_channel(SAND.at_slope(31.5), 0.1, n=2).u_centre)),
    ("sand: max u saturates above 50 g/s (u_c(50)/u_steady(H_min))", "saturates", 1.0, u50.u_centre / u50.u_steady,
     "u_c within 2.4 % of its limit at 50 g/s"),
]
cmp = pd.DataFrame(rows, columns=["quantity", "thesis", "thesis value", "reproduced", "note"])
cmp["rel. diff"] = (cmp["reproduced"] - cmp["thesis value"]) / cmp["thesis value"]
display(cmp[["quantity", "thesis", "reproduced", "rel. diff", "note"]])

# %%
inv_c = inv
Ws = ch.steady_channel(SAND, 0.25, n=2)
withheld = [
    ("sand h_stop [mm]", fr.h_stop(SAND) * 1e3),
    ("sand h* [mm]", fr.h_star(SAND) * 1e3),
    ("sand H_min [mm]", sand_lo * 1e3),
    ("sand H_max [mm]", sand_hi * 1e3),
    ("sand Q_min [g/s]", ch.Q_min(SAND) * 1e3),
    ("sand W_inner = yhat_t(H_min) [cm]", Ws.W_inner * 100),
    ("sand W_outer(H_min) [cm]", Ws.W_outer * 100),
    ("glass h_stop [mm]", fr.h_stop(GLASS) * 1e3),
    ("glass h* [mm]", fr.h_star(GLASS) * 1e3),
    ("glass H_min [mm]", glass_lo * 1e3),
    ("glass H_max [mm]", glass_hi * 1e3),
    ("glass Q_min [g/s]", ch.Q_min(GLASS) * 1e3),
    ("glass 12 g/s inviscid: H = h* [mm]", inv_c["h*"].H * 1e3),
    ("glass 12 g/s inviscid: W(h*) [cm]", inv_c["h*"].W * 100),
    ("glass 12 g/s inviscid: u_steady(h*) [m/s]", inv_c["h*"].u),
    ("glass 12 g/s inviscid: H = h_start [mm]", inv_c["h_start"].H * 1e3),
    ("glass 12 g/s inviscid: W(h_start) [cm]", inv_c["h_start"].W * 100),
    ("glass 12 g/s inviscid: u_steady(h_start) [m/s]", inv_c["h_start"].u),
    ("glass 12 g/s inviscid: widest/narrowest width", inv_c["h*"].W / inv_c["h_start"].W),
    ("glass 12 g/s inviscid: W_total(h*) [cm]", inv_c["h*"].W_total * 100),
    ("glass 12 g/s inviscid: W_total(h_start) [cm]", inv_c["h_start"].W_total * 100),
    ("glass 12 g/s inviscid: W_total((h*+h_start)/2) [cm]", inv_c["mid"].W_total * 100),
    ("kappa = 1e-3 sand h* [mm]", kc_s["h* [mm]"]),
    ("kappa = 1e-3 glass h* [mm]", kc_g["h* [mm]"]),
    ("§4.5: thickest layer stopped by mu_I at Fr = 1e-16 (Mangeney law) [mm]",
     brentq(lambda h: fr.mu_intermediate(h, 1e-16, GLASS_MANGENEY2007) - GLASS_MANGENEY2007.tan_zeta,
            1e-5, 0.02) * 1e3),
]
wh = pd.DataFrame(withheld, columns=["quantity (withheld in this copy: computed)", "computed"])
display(wh)

# %% [markdown]
# ## Time-dependent simulations (section 4)
#
# ### Numerical method
#
# The 2-D runs solve the conservation laws (2.2)–(2.4) in the conservative form
# (4.1)–(4.5), $\partial_t U + \partial_x c_1 + \partial_y c_2 = S + \partial_x D_1 + \partial_y D_2$
# with $U = (h, h\bar u, h\bar v)$, the viscous fluxes $D$ of $\nu h^{3/2}$ times the
# symmetric strain rate and the inflow source
# $S_{inflow} = \tilde S (R^2 - (x - x_0)^2 - y^2)^2$ inside the circle of radius
# $R = 2.5$ cm at $x_0 = 15$ cm, $\tilde S = 3 Q_M / (\pi \rho R^6)$ (4.6)–(4.9),
# on $(L_x, L_y) = (2.5, 0.3)$ m starting from an empty chute, with outflow at the
# bottom.  As in the thesis (section 4.1) the scheme is the semi-discrete central
# scheme of Kurganov & Tadmor (2000): generalised minmod reconstruction with
# $\theta = 2$, second-order (SSP) Runge–Kutta, CFL number 0.225 and a thickness
# threshold of $10^{-5}$ m (`thesislib.numerics`, `thesislib.models.avalanche2d`).
#
# Where this differs from the thesis (the docstrings of those modules give the
# details):
#
# * **Exact static friction.** After the explicit part of each stage, friction
#   is applied as a vector projection of the momentum,
#   $q \leftarrow \max(0, 1 - \tau\mu g\cos\zeta\, h/|q^*|)\, q^*$.  For a cell at rest
#   $\mu$ is the maximum static friction $\mu_{start}(h)$, so the cell stays at
#   exactly zero momentum whenever the full discrete driving force (flux
#   divergence, gravity, viscous terms) is below $\mu_{start}(h) g\cos\zeta\, h$,
#   and otherwise starts to move in the direction of that force (2.6).  The
#   central scheme's numerical diffusion of mass between two cells that are
#   both at rest is switched off, so static material does not move.
# * **No time-step cap.** The thesis capped the step at $10^{-4}$ s because its
#   levees crept at a rate that scaled with the step.  Here the step is set by
#   the CFL condition alone; the explicit viscous limit
#   $\Delta t \le 1/(4\nu\sqrt{h_{max}}(\Delta x^{-2} + \Delta y^{-2}))$ is checked
#   at every step and recorded, and it never binds on these grids (printed below).
#   The cap is still available (`dt_max: 1.0e-4` in a run definition) for
#   comparison.
# * The tangential momentum flux is the KT mass flux times the upwind tangential
#   velocity, and below the threshold only the momentum is set to zero (the mass
#   is kept), so the mass budget closes to round-off.
#
# Each run is one Snakemake job (`results/ch03/avalanche2d/<run>.nc`, defined
# under `ch03: simulations: runs:` in the config).  The default config uses the
# grid 250 x 75 ($\Delta x$ = 1 cm, $\Delta y$ = 4 mm); `config/paper.yaml` uses
# the thesis grid 1000 x 300.  This notebook loads the results when they are
# present; without them it computes a small version of the $Q_M$ = 85 g/s run
# (a 1 m chute on an 80 x 30 grid, 34 s, a few seconds of computing) and says so.

# %%
import os

from thesislib import results
from thesislib.figures import ch03_sim as sim
from thesislib.models import avalanche2d as av

runs = {r: an3.load_run(r) for r in an3.SIM_RUNS if an3.result_path(r).is_file()}
small = "qm85" not in runs or os.environ.get("THESISLIB_CH03_SMALL") == "1"
if small:
    p_small = av.Avalanche2DParams(
        Lx=1.0, nx=80, ny=30, schedule=((0.0, 0.085), (30.0, 0.0)), t_end=34.0,
        output_times=(8, 10, 13, 16, 19, 22, 25, 28, 30, 31.5, 34), probes=((0.75, 0.0),), name="qm85_small")
    runs["qm85"] = av.run(p_small, progress=False)
    qm85_times = dict(field_times=(8.0, 25.0, 31.5), profile_times=(10.0, 13.0, 16.0, 19.0, 22.0, 25.0, 28.0))
    qm85_drain = (30.0, 31.5, 34.0)
    qm85_file = results.result_path("ch03", "avalanche2d", "qm85", relative=True)
    print(f"{qm85_file} not found: SMALL VERSION of the 85 g/s run computed here "
          "(1 m chute, inflow stopped at 30 s, section at x = 0.75 m, grid 80 x 30; too coarse and too close to "
          f"the source for the comparison with the steady theory: run `snakemake {qm85_file}`)")
else:
    qm85_times = dict(field_times=sim.QM85_FIELD_TIMES, profile_times=sim.QM85_PROFILE_TIMES)
    qm85_drain = sim.QM85_DRAIN_TIMES
missing = [r for r in an3.SIM_RUNS if r not in runs]
print("runs loaded:", {r: an3.grid_label(d) for r, d in runs.items()})
if missing:
    print("missing (their figures are skipped; make them with snakemake):", missing)
for r, d in runs.items():
    i = d["info"]
    print(f"{r}: {i['nsteps']} steps, dt = {i['dt_min']:.3g}-{i['dt_max']:.3g} s "
          f"({i['dt_min'] / 1e-4:.0f}-{i['dt_max'] / 1e-4:.0f} x 1e-4 s), binding limit: {i['binding']}; "
          f"mass budget error {abs(i['final_volume'] - i['inflow_volume'] + i['outflow_volume']):.2e} m^3")

# %% [markdown]
# ### Formation and drainage of a channel, $Q_M$ = 85 g/s (figs 3.14, 3.15)
#
# Sand at 32°: a flow head propagates down the chute at constant speed and lays
# down static levees behind it; at $x$ = 1.75 m the whole width is mobile when the
# front passes (31 s) and the sides then solidify, the velocity profile tending
# to the steady solution of the boundary-value problem (3.5) of
# `thesislib.channel` (black line).  The inflow stops at 100 s; a deposition
# wave drains the channel, leaving super-elevated levees and a central deposit.

# %%
show(sim.plot_fig3_14(runs["qm85"], **qm85_times))

# %%
show(sim.plot_fig3_15(runs["qm85"], field_times=qm85_times["field_times"], drain_times=qm85_drain))

# %% [markdown]
# **Are the levees static?**  After the inflow stops the channel drains and
# the deposit comes to rest.  Every cell that never yielded holds exactly zero
# momentum throughout; the cells of the levee flanks that slumped during the
# drainage (where the discrete driving force exceeded
# $\mu_{start}(h)\,g\cos\zeta\,h$) decelerate and stop.  The check below
# continues the deposit of the last frame for 12 s, at the CFL step and with the
# step capped at $2.5\times10^{-4}$ s (ten times smaller), and counts the cells
# still faster than $10^{-12}$ m/s (cells with non-zero momentum below that sit at
# the floating-point floor of their force balance) and the change of the
# thickness; the sentence under the table is written from it.  On the default
# grid none is left and the thickness has stopped changing, at either step (on
# the finer grids the deposit still changes slowly after the drainage: the
# scheme study below).  An earlier version of the solver let a few hundred flank cells
# creep for ever at up to 1 % of the channel velocity, whatever the step: the
# central scheme's mass diffusion at the gravity-wave speed, next to cells held
# at rest or between two slowly moving cells, cancelled their mass transport.
# `thesislib.numerics.core` (moving/held faces, slow faces) explains the change
# and `tests/test_numerics.py` checks slumping flanks.

# %%
if not small:
    creep = an3.creep_check(runs["qm85"], duration=12.0)
    display(creep)
    fast = creep["cells faster than 1e-12 m/s"].tolist()
    print(f"On this {an3.grid_label(runs['qm85'])}, after 12 s: "
          + ("no cell is faster than 1e-12 m/s at either step" if max(fast) == 0 else
             f"{' and '.join(str(n) for n in fast)} cells are faster than 1e-12 m/s at the two steps "
             f"(max speed {creep['max speed [mm/s]'].max():.3g} mm/s)")
          + f"; the thickness changed by at most {creep['max |h change| [mm]'].max():.3g} mm.")

# %% [markdown]
# ### Narrowing and widening of the channel (fig. 3.16)
#
# The flux drops from 85 to 70 g/s at 100 s and rises to 100 g/s at 150 s.  The
# narrowing is a wave that deposits grains on the inside of the levees (the
# flowing regions pinch off briefly, panel a); the widening wave erodes the
# levees, grows and runs ahead of the flow behind it (panel c).  Panels (e, f)
# compare the sections at 100, 150 and 200 s with the steady theory at 85, 70 and
# 100 g/s.

# %%
if "flux_change" in runs:
    show(sim.plot_fig3_16(runs["flux_change"]))

# %% [markdown]
# ### Erosion-deposition waves at $Q_M$ = 16 g/s (figs 3.17-3.19)
#
# At this low flux the grains pile up near the source, fail and run down as
# erosion-deposition waves over an elliptical deposit laid down by the earlier
# waves, stopping where they overrun its front.  Fig. 3.19 records the
# thickness at $x$ = 1.25 m, $y$ = 0 every time step; the period is the median
# interval between up-crossings of the mid level after 150 s.  The thesis's own
# simulated period is withheld in this copy; it is computed here and compared
# with Takagi et al.'s (2011) experimental 11.5 s in the table below.  Note that
# the steady theory (`thesislib.channel`) has a channel solution at 16 g/s
# (its $Q_{min}$ is about 5 g/s): the unsteady regime is a property of the
# time-dependent problem, not of the absence of a steady state.

# %%
if "qm16" in runs:
    show(sim.plot_fig3_17_18(runs["qm16"], "u"))
    show(sim.plot_fig3_17_18(runs["qm16"], "h"))
    show(sim.plot_fig3_19(runs["qm16"]))
    per = an3.wave_period(*an3.probe_series(runs["qm16"]))
    print(f"period {per['period']:.3f} s (mean {per['period_mean']:.3f} +- {per['period_std']:.3f} s "
          f"over {per['n_waves']} waves)")
    print("steady theory at 16 g/s:", ch.steady_channel(SAND, 0.016, n=2).regime, "channel, Q_min =",
          f"{ch.Q_min(SAND) * 1e3:.2f} g/s")

# %% [markdown]
# ### Comparison with Mangeney et al.'s (2007) inviscid simulations (section 4.5)
#
# The inviscid model ($\nu = 0$) with the Pouliquen & Forterre (2002) law of
# Mangeney et al. (Γ = 0, β* = β, κ = 10⁻³, L = 0.8 mm), glass beads at 25°,
# $Q_M$ = 12 g/s, up to 145 s.  The inviscid steady problem has a whole family of
# channels with $H \in [h_*, h_{start}]$ (here $h_* = h_{stop}$); the time-dependent
# run selects one very close to the thinnest, $h_{stop}$, as Mangeney et al.'s did
# (1.03 $h_{stop}$ = 2.754 mm), much thinner than Félix & Thomas's (2004) measured
# 3.12 and 3.37 mm.  The velocity drops to zero over one or two cells at the
# channel edges: the shear layer is set by the grid, the point of the thesis's
# argument that without physical viscosity the scheme's own dissipation selects
# the solution.

# %%
if "mangeney2007" in runs:
    show(sim.plot_mangeney(runs["mangeney2007"]))

# %% [markdown]
# ### Simulations against the steady theory and the thesis
#
# Each computed value (column `computed`, on the grid of column `grid`) next to
# the steady theory, the thesis's statement or the quoted measurement.  Widths
# are measured two ways: the moving width (cells with non-zero momentum, exact
# because static cells hold zero momentum; resolution one cell $\Delta y$) and the
# width where $\bar u \ge 0.1\,\bar u_{max}$ (interpolated, sub-cell; the same measure
# of the BVP profile is the reference).  Where the runs differ from the thesis's
# description:
#
# * **Levee creep.** The thesis's levees crept at < 1 % of the channel velocity,
#   scaling with the time step, and it capped the step at $10^{-4}$ s.  Here
#   static cells are exactly static at the CFL step (about 6 times larger), and
#   the flank cells that slump during the drainage come to rest (creep check
#   above) on the default grid.  On the finer grids (500 × 150 and the thesis's
#   1000 × 300) some outer-flank cells keep a small non-zero momentum after the
#   drainage instead of exactly zero: a small open defect of the solver, which
#   grows under refinement (scheme study below: 10 s after the inflow stops
#   2 987 and 14 535 cells move, the largest at about 2e-3 % and 0.03 % of the
#   channel velocity, and the deposit's thickness changes at up to 0.14 and
#   2.4 µm/s, against 36 and 33 µm/s with the standard KT speeds).
# * **Moving width.** Cells at the channel edge where the BVP velocity is below
#   ~1 % of the centre value are held static, so the moving width is a cell or so
#   narrower than the BVP width on the default grid; the interpolated
#   $0.1\,\bar u_{max}$ width agrees to within 1–2 %.
# * **Central deposit after drainage.** The thesis describes it as "just above
#   $h_{stop}$"; the run leaves about 1.2 $h_{stop}$, between $h_{stop}$ and $h_*$.
# * **Wave period.** The computed period is much shorter than Takagi et al.'s
#   11.5 s, which the thesis also reports for its own simulation ("significantly
#   longer than the [withheld] period that emerges from the simulations",
#   attributed to the depth-averaged model's description of the failure of the
#   pile at the source).  The thesis gives two front arrival times at 1.25 m
#   (78 s in the caption, "approximately 90 s" in the text).  On a given grid
#   the period and the deposit also depend on the face rules of the scheme; their
#   rows quote the range over the schemes on their grid (scheme study below), and in the
#   workflow's table `ch03/simulation_comparison` also that on the thesis grid, for its column
#   `computed (thesis grid)`.

# %%
from thesislib.analysis import face_rules as fr_an  # noqa: E402

study = fr_an.study_rows()  # the scheme study's rows (shown in its section below)
sim_cmp = fr_an.with_scheme_notes(pd.DataFrame(an3.comparison_rows(runs)), study)
if small:
    print("qm85 rows come from the SMALL VERSION (grid 80 x 30, 1 m chute): not a test of the theory")
display(sim_cmp)
for _, r in sim_cmp[sim_cmp["quantity"].str.startswith(tuple(fr_an.NOTED_ROWS))].iterrows():
    print(f"{r['quantity']} ({r['grid']}): {r['note']}")

# %% [markdown]
# **Under grid refinement.**  The same rows on twice the default grid (500 × 150; the Mangeney et
# al. run on 440 × 200) and on the thesis grid come from the committed summaries
# `reproduced/grid2x/ch03_comparison.csv` and `reproduced/paper/ch03_comparison.csv` where these
# runs have been made (their headers record the commit, grid and wall time); table
# `ch03/convergence` puts each value on the three grids side by side, with the relative change
# from grid to grid and the observed order where three grids allow it.

# %%
from thesislib import reproduced  # noqa: E402
from thesislib import tables as thesis_tables  # noqa: E402

# every run is present, at the default resolution: the convergence table from them and the summaries
if not small and not missing and cfg.get("resolution", "default") == "default":
    with pd.option_context("display.float_format", "{:.4g}".format):
        display(thesis_tables.get("ch03", "convergence").func(config=cfg))
else:
    for line, table in reproduced.committed_summaries("ch03"):
        print(line)
        if table is not None:
            display(table[["quantity", "run", "grid", "reference value", "computed", "rel. diff"]])

# %% [markdown]
# **The qm85 section lies in the channel's development region.**  The comparison rows take the
# channel at the run's first probe, x = 1.75 m.  The BVP is the x-invariant channel, and the
# simulated one is still developing there: behind the source the centre velocity and thickness
# fall steadily along the chute towards the BVP while the mass flux stays at 85 g/s
# (`an3.development_rows`, printed below for the run present here).  Measured on the result files
# at t = 91 s, the excess of u_c over the BVP's u(0) is, from x = 1.0 m to 1.75 m and 2.4 m:
# 8.0, 1.0 and 0.31 % on 250 × 75, and 7.5, 1.5 and 0.20 % on the thesis's 1000 × 300 (H: 1.37,
# 0.18, 0.07 % and 1.30, 0.25, 0.03 %; W_10 % at 2.4 m 11.60 and 11.53 cm, BVP 11.54 cm).
# So the rise of u_c at x = 1.75 m under refinement (+1.0, +1.2, +1.5 % on the three grids, table
# `ch03/convergence`) is the development length changing with the grid, not a departure from the
# BVP: further downstream the finer grid is the closer one.

# %%
if "qm85" in runs and not small:
    with pd.option_context("display.float_format", "{:.4g}".format):
        print(an3.grid_label(runs["qm85"]), "- the channel along the chute at t = 91 s:")
        display(an3.development_rows(runs["qm85"], 91.0, an3.params_of(runs["qm85"]).schedule[0][1]))

# %% [markdown]
# ### The face rules of the scheme and the erosion-deposition period (scheme study)
#
# Two rules of the central scheme keep the levees exactly static at the CFL step
# (`thesislib.numerics.core.face_speeds`):
#
# * the **held-face rule**: no mass diffusion between two cells at rest, and between a moving
#   cell and a cell held at rest the mass diffuses at the moving cell's own speed $|u_n|$
#   instead of the local speed $|u| + c$;
# * the **slow-face rule**: between two moving cells both below $Fr = \beta_*$ the mass
#   diffusion is scaled by $\max(Fr)/\beta_*$.
#
# Both are conservative, positivity-preserving and vanish as $\Delta x \to 0$ in smooth flow,
# but the 16 g/s regime is a stick-slip one, and a rule that vanishes with the grid can still
# select which wave state a given grid reaches.  Both rules are run parameters
# (`held_face`, `slow_face`; both `true` by default); with both off every face has the
# standard Kurganov-Tadmor speeds, the thesis's scheme.  The study compares four schemes:
# both rules (the default), the slow-face rule off, the held-face rule off, and both off.
#
# **The 1-D analogue** (`thesislib.analysis.face_rules.line_run`): the same model on a line
# (the basal law of sand at 32°, $\nu$ of (2.15)), fed by the $y = 0$ section of the inflow
# (4.6) carrying $q = 10^{-4}$ m²/s, the time-mean centre-line flux of the 2-D run at the probe.
# Its uniform flow lies in the velocity-weakening range, and it forms periodic
# erosion-deposition waves.  Period, deposit (10th percentile) and crest at $x$ = 1.25 m over
# 100–200 s, on three grids, for every scheme (table `ch03/face_rules_1d`; read from the
# workflow's table, or from the committed summary of this study when it has not been made).
# `tests/analysis/test_face_rules_1d.py` records the state each scheme reaches on a 1 cm grid.

# %%
line, line_src = fr_an.line_rows()
if len(line):
    print(f"1-D analogue, q = {fr_an.LINE_Q:g} m^2/s (from {line_src}):")
    display(line.pivot_table(index="dx_mm", columns="scheme", values="period_s")[list(fr_an.SCHEMES)]
            .sort_index(ascending=False).rename_axis("period [s] / dx [mm]"))
    display(line[["scheme", "dx_mm", "period_s", "period_std_s", "n_waves", "deposit_mm", "crest_mm",
                  "arrival_s"]])
    fine = line[line["dx_mm"] == line["dx_mm"].min()].set_index("scheme")["period_s"]
    print(f"finest grid dx = {line['dx_mm'].min():g} mm: period {fine.min():.3f}-{fine.max():.3f} s over the "
          f"four schemes (spread {100 * (fine.max() - fine.min()) / fine.mean():.1f} %)")
else:
    print("the 1-D study has not been made: snakemake tables/ch03/face_rules_1d.csv")

# %% [markdown]
# **The 2-D runs.**  The runs `ss_<base>_<scheme>_<grid>` of `ch03: scheme_study:` in the config:
# qm16 with each scheme (to 200 s: period, deposit and crest at $x$ = 1.25 m over 100–200 s, front
# arrival), and qm85 with each scheme (the channel at 91 s: thickness $H$, moving width $W$ and
# $W_{10\%}$; the levee creep 10 s after the inflow stops: the largest speed anywhere, in % of the
# BVP centre velocity, how many cells still move, and the largest rate of change of $h$ when the
# deposit is continued for 2 s under the same scheme, which also shows mass that numerical
# diffusion moves between cells held at zero momentum).  They are not part of the default
# workflow: `config/scheme_study_default.yaml` runs them on 250 × 75,
# `config/scheme_study_2x.yaml` on 500 × 150 (qm16 under the four schemes, qm85 with both rules
# and with both off) and `config/scheme_study_thesis.yaml` on the thesis grid.  Rows whose result
# is not present here come from the committed summary `reproduced/scheme_study/` (column `source`).

# %%
if len(study):
    q16 = study[study["base"] == "qm16"]
    if len(q16):
        display(q16[["scheme", "grid", "nx", "ny", "period_s", "period_std_s", "n_waves", "deposit_mm",
                     "crest_mm", "arrival_s", "source"]])
    q85 = study[study["base"] == "qm85"]
    if len(q85):
        display(q85[["scheme", "grid", "nx", "ny", "H_mm", "W_cm", "W10_cm", "W_bvp_cm", "creep_pct",
                     "moving_cells", "dh_dt_um_s", "source"]])
else:
    print("no scheme-study run is present: snakemake scheme_study --cores all")

# %% [markdown]
# **What each rule does, and how it converges.**  Table `ch03/scheme_effects` (printed below)
# puts the study on each grid side by side: the range of the period, deposit and crest over the
# schemes, both rules minus the standard KT speeds, and, where all four schemes were run (both 2-D
# grids and every 1-D grid), the *main effect* of each rule, the mean change when it is switched on
# with the other rule on or off; the gap ratio is |rules − KT| over that on the next coarser grid.
#
# * The **held-face rule** carries the scheme dependence of the 2-D waves: it lengthens the period
#   and thickens the deposit, and both effects shrink when the grid is halved (gap ratios well below
#   one); on the thesis grid the period effect shrinks again (0.03 s), the deposit effect does not
#   (0.06 mm on 500 × 150, 0.08 mm on 1000 × 300).
# * The **slow-face rule** does little: on 500 × 150 and 1000 × 300 it moves the period by less
#   than the standard deviation of the wave intervals (table above).
# * The two quantities **converge from opposite sides**. With the standard speeds the period hardly
#   moves between 250 × 75 and 500 × 150, and the period with the rules falls towards it. With the
#   rules the deposit hardly moves, and the deposit with the standard speeds rises towards it. On a
#   coarse grid the rules are the better scheme for the deposit and the worse one for the period.
#
# **The scheme decision.**  What counts is whether the converged period and deposit depend on
# the rules.  In the 1-D analogue they do not: the spread between the four schemes, several
# per cent on a 1 cm grid (the regression test's), shrinks under refinement, and on the finest
# grid the periods agree to within a per cent and the deposits to a few micrometres.  In 2-D the
# scheme dependence shrinks the same way from 250 × 75 to 500 × 150, and that of the period again on
# 1000 × 300 (spread over the four schemes 10.6, 3.9 and 0.8 % of the mean); that of the deposit
# does not shrink further (10.7, 1.4 and 2.0 %: 5.44-5.55 mm on the thesis grid).  The candidate ways to keep
# static levees without touching the flowing dynamics come down to the split above:
# restricting the rules to faces that touch held cells *is* the held-face rule alone (scheme
# `slowoff`, which behaves nearly like both rules), and the held-face rule is at once what holds the
# drained qm85 deposit (without it, cells held at zero momentum still exchange mass by numerical
# diffusion and the deposit's thickness keeps changing: the rates printed below, on every grid) and
# the source of the coarse-grid period shift; the slow-face rule, the criterion on the flow rather
# than on the held cells, changes neither much.  No scheme was found that keeps the first without
# the second on a coarse grid.  Because the dependence shrinks under refinement and the rules are
# what keeps levees static at the CFL step (exactly on the default grid; after the drainage on the
# finer grids the deposit still changes, but 14 times or more slower than with the standard speeds,
# below), **the default stays both rules**.
# The trade-off: on a given grid the 16 g/s period and deposit carry the scheme dependence of
# the table below (the comparison rows of the period and deposit quote it for their grid), and
# `held_face: false, slow_face: false` (the standard KT speeds, the thesis's scheme) stays
# available.  The thesis ran the standard speeds on 1000 × 300; its period is withheld in this copy
# and is not compared.
#
# **On the thesis grid** (`config/scheme_study_thesis.yaml`, 1000 × 300; 28–48 min per qm16 run on
# 2 threads, docs/performance.md section 4) qm16 ran under all four schemes.  The period is 4.29 s
# with both rules, 4.29 s with the slow-face rule off, 4.26 s with the held-face rule off and
# 4.26 s with the standard KT speeds, over 22 waves with interval standard deviations of
# 0.03–0.04 s; the deposit 5.55, 5.54, 5.44 and 5.48 mm.  Both rules minus standard KT fall from
# 0.44 s to 0.17 s to 0.03 s (0.8 %) in the period over the three grids, about one standard
# deviation of the wave intervals on the thesis grid; in the deposit from 0.53 to 0.08 to 0.06 mm,
# so the deposit's scheme dependence (about 1 %; 2 % over the four schemes) hardly shrinks between
# the two finer grids.
# The held-face rule still carries it: its main effect is +0.03 s in the period (+0.38 and
# +0.16 s on the coarser grids) and +0.08 mm in the deposit (+0.49 and +0.06 mm); the slow-face
# rule's is -0.002 s and -0.02 mm.  With the standard speeds the period does not converge monotonically (4.22, 4.18,
# 4.26 s), with both rules it falls (4.66, 4.35, 4.29 s), and the deposit with the standard speeds
# rises towards that of the rules (5.03, 5.45, 5.48 mm against 5.57, 5.52, 5.55 mm).  The
# thesis-configuration run `qm16` (both rules, to 300 s; its 150–300 s period, 4.33 s, is in the
# comparison table) measured over the study's window on its result file (`fr_an.study_measure`)
# gives the study run's 4.29 s and 5.55 mm to three digits, although its other output times make it
# another trajectory.  For the levees, qm85 with the standard KT speeds on the thesis grid: 10 s
# after the inflow stops 17 618 cells still move (largest speed 0.16 % of the BVP centre velocity),
# and the deposit continued for 2 s changes its thickness at up to 33 µm/s, as on the coarser grids
# (55 and 36 µm/s): without the held-face rule the drained levees are not static on any grid.
# With both rules (the default) the thesis-grid qm85 channel at 91 s is that of the standard speeds to
# within a cell (H 7.93 against 7.92 mm, W 12.0 cm both, W_10% 11.43 against 11.41 cm; the BVP's
# 12.17 cm), and the drained deposit is not yet at rest 10 s after the inflow stops either: 14 535
# cells still move, the largest at 0.026 % of the BVP centre velocity (0.16 % with the standard
# speeds), outer-flank cells that slumped in the drainage (the thesis-configuration run, other output
# times, gives 14 446 cells and 0.016 %).  Continued for 2 s,
# its thickness changes at up to 2.4 µm/s, 14 times more slowly than with the standard speeds
# (33 µm/s), but faster than on the coarser grids (1e-4 and 0.14 µm/s, with 123 and 2 987 cells moving
# at 110 s): on a finer grid the slumped flank layers take longer to stop.  Whether they all come to
# rest later was not run (the study stops at 110 s).
# The thesis's own period (standard speeds, 1000 × 300, dt ≤ 1e-4 s) is withheld in
# this copy and is not compared.  Takagi et al.'s (2011) 11.5 s remains the experimental
# reference, and every scheme undershoots it.

# %%
effects = fr_an.effects_table()  # table ch03/scheme_effects
if len(effects):
    display(effects.drop(columns=["case", "nx"]).set_index(["model", "grid", "quantity"]).round(4))
if len(study):
    for nx, g in study[study["base"] == "qm85"].groupby("nx"):
        print(f"2-D qm85, {nx} x {int(g['ny'].iloc[0])}: largest rate of change of the deposit's thickness, "
              "continued 2 s [um/s]:", {k: float(f"{v:.3g}") for k, v in zip(g["scheme"], g["dh_dt_um_s"])})
