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
# # Chapter 4 — Granular fingering on a cone
#
# A monodisperse flow of 200–250 µm glass beads is fed at a constant volume
# flux $Q$ onto a rough cone of slope $\zeta = 28.6^\circ$.  As it spreads, the
# flow thins and slows down, the front decelerates and, at a critical radius
# $r_{crit}$, portions of the front stop and the interface splits into fingers,
# each of which then looks like a self-channelised leveed flow (chapter 3).  The
# thesis explains the onset by frictional hysteresis: the minimum Froude number
# behind the front decreases until it reaches $\beta_*$, where the basal
# friction becomes velocity-weakening.  This notebook reproduces
#
# * table 4.1 and the cone geometry, and the developed cone (fig. 4.6);
# * the axisymmetric depth-averaged model (3.3)–(3.4) with the gate condition
#   (4.3), its solution at $Q = 37$ cm³/s (fig. 4.7) and the critical radius;
# * $r_{crit}(Q)$ for $Q = 10 \ldots 37$ cm³/s and the number of fully developed
#   fingers from (4.4)–(4.6) with the chapter 3 channel solution (fig. 4.8);
#
# and ends with a table of computed values against what the thesis states and
# measures.  The model is `thesislib.models.cone` (numerics in
# `thesislib.numerics.ktradial`), the onset and finger number are in
# `thesislib.fingering`, the friction law and $\nu$ in `thesislib.friction`.

# %%
import dataclasses
import math
import time

import numpy as np
import pandas as pd
from IPython.display import display

from thesislib import data
from thesislib import fingering as fg
from thesislib import friction as fr
from thesislib import tables
from thesislib.analysis import ch04 as an4
from thesislib.analysis import velocity
from thesislib.config import load_config as load_config_files
from thesislib.figures import ch04 as figs
from thesislib.materials import GLASS_CONE as M
from thesislib.materials import rad
from thesislib.models import cone
from thesislib.paths import load_config, repo_root
from thesislib.render import show

T0 = time.perf_counter()
cfg = load_config()
pd.set_option("display.precision", 4)
pd.set_option("display.width", 160)

# %% [markdown]
# ## Parameters (table 4.1) and geometry
#
# The friction law (3.5)–(3.9) is the three-regime law of chapter 3 with
# $\Gamma = 0$ and $\kappa = 1$: dynamic $\mu_D(h, Fr) = \mu_1 + (\mu_2-\mu_1)/(1 + h\beta/(L Fr))$
# for $Fr \ge \beta_*$, intermediate (linear in $Fr$ between $\mu_{start}(h)$ and
# $\mu_D(h,\beta_*)$) for $0 < Fr < \beta_*$, and static friction up to
# $\mu_{start}(h) = \mu_3 + (\mu_2-\mu_1)/(1+h/L)$ at rest; here $\beta_* = 0.2$
# is given directly (Russell et al. 2019).  The derived thresholds on the cone's
# slope follow.

# %%
display(tables.get("ch04", "table4_1_parameters").func(cfg).T)
th = fr.thresholds(M)
print(f"h_stop = {th['h_stop'] * 1e3:.3f} mm, h* = {th['h_star'] * 1e3:.3f} mm, "
      f"h_start = {th['h_start'] * 1e3:.3f} mm, nu = {th['nu']:.4g} m^1.5/s")

# %% [markdown]
# A circle at distance $r$ from the apex, measured along the generatrix, has
# horizontal radius $r\cos\zeta$ and perimeter $2\pi r\cos\zeta$.  Cutting the
# cone along a generatrix and unrolling it therefore gives a flat disk of
# radius $L_r$ with a wedge of angle $2\pi - 2\pi\cos\zeta = 2\pi(1-\cos\zeta)$
# removed (fig. 4.6), and the polar angle runs over $0 \le \theta \le 2\pi\cos\zeta$:
# this is where the factor $\cos\zeta$ of the gate flux (4.2) comes from.  The
# quoted base radius and height give a slightly different slope and slant
# length than the quoted $\zeta$ and $L_r$ (a small inconsistency of the text,
# kept as quoted):

# %%
display(tables.get("ch04", "cone_geometry").func(cfg))
show(figs.fig4_6(cfg))

# %% [markdown]
# ## The axisymmetric model
#
# The cone is developable, so in $(r,\theta)$ the depth-averaged equations are
# the planar ones in polar coordinates, with gravity $g\sin\zeta$ along $e_r$
# and $g\cos\zeta$ normal to the bed.  With $\partial_\theta = 0$ and
# $u_\theta = 0$ (eqs 3.3–3.4):
#
# $$\partial_t h + \frac{1}{r}\partial_r(r h\bar u) = 0,$$
#
# $$\partial_t(h\bar u) + \frac{1}{r}\partial_r(r h\bar u^2) + \partial_r\!\left(\tfrac12 g h^2\cos\zeta\right)
#   = g h\cos\zeta\,(\tan\zeta - \mu_b(h, Fr)) + \frac{1}{r}\partial_r\!\left(r\nu h^{3/2}\partial_r\bar u\right)
#   - \frac{\nu h^{3/2}\bar u}{r^2},$$
#
# $Fr = |\bar u|/\sqrt{g h\cos\zeta}$.  The two viscous terms are the radial
# divergence of the in-plane stress, $\frac1r\partial_r(r\tau_{rr}) - \tau_{\theta\theta}/r$,
# with $\tau_{rr} = \nu h^{3/2}\partial_r\bar u$ and $\tau_{\theta\theta} = \nu h^{3/2}\bar u/r$
# (the strain rates of a radial flow); $\nu$ is (3.10), the same coefficient as in
# chapter 3.  The thesis keeps them ("incorporated in our model for the radial
# spreading"), and so do we; below we check that they hardly change $r_{crit}$.
#
# **Numerics.**  Multiplying by $r$ gives a conservative system for $(rh, rh\bar u)$
# whose flux is $r$ times the planar one and whose only geometric source is the
# hoop pressure $\tfrac12 g h^2\cos\zeta$.  It is discretised by finite volumes on
# annuli (area $r_i\,\Delta r$ per radian), with the Kurganov–Tadmor (2000) central
# fluxes of the shared core (generalised minmod, $\theta = 2$), SSP-RK2, CFL 0.225
# and the friction projection of `thesislib.numerics` (a cell at rest stays at
# exactly zero momentum unless the full discrete force exceeds
# $\mu_{start}(h) g h\cos\zeta$).  The face radii telescope, so the volume
# $2\pi\cos\zeta\sum_i h_i r_i\Delta r$ changes only by the boundary fluxes, and
# a flat layer feels no net pressure.  `tests/test_cone.py` checks round-off
# mass conservation with inflow and outflow, an exactly static pile, second-order
# convergence to the analytic frictionless steady radial flow (mass $rh\bar u$ and
# Bernoulli $\bar u^2/2 + gh\cos\zeta - gr\sin\zeta$ constant), the gate state and
# the error messages.
#
# **Gate (4.1)–(4.3).** The flux through the gate circle is
# $Q = 2\pi R_{gate} h_{gate}\bar u_{gate}\cos\zeta$; with $Fr = 1$ there,
# $h\cos\zeta = \bar u^2/g$, so $Q = 2\pi R_{gate}\bar u^3/g$, i.e.
# $\bar u_{gate} = (Q\,Fr^2 g/(2\pi R_{gate}))^{1/3}$ and
# $h_{gate} = Q/(2\pi R_{gate}\bar u_{gate}\cos\zeta)$ — (4.3a,b).  The gate face
# carries the physical flux of that state, so exactly $Q$ enters.

# %%
for Qc in (10, 37):
    hg, ug = cone.gate_state(Qc * 1e-6, 0.085, M.zeta, M.g)
    print(f"Q = {Qc} cm^3/s: h_gate = {hg * 1e3:.3f} mm, u_gate = {ug * 1e3:.1f} mm/s, "
          f"Fr = {ug / math.sqrt(M.g * hg * math.cos(M.zeta)):.3f}, "
          f"2 pi R h u cos(zeta) = {2 * math.pi * 0.085 * hg * ug * math.cos(M.zeta) * 1e6:.3f} cm^3/s")

# %% [markdown]
# ## Fig. 4.7: the run at $Q = 37$ cm³/s
#
# The cone starts empty; the domain is the cone beyond the gate, with the
# thesis's cell width $\Delta r = L_r/n_r$.  Runs are Snakemake jobs
# (`results/ch04/cone/<run>.nc`, defined under `ch04: simulations: runs:` of the
# config); this notebook loads them when present and otherwise computes the run
# of the active configuration here (config/test.yaml: $n_r = 1000$, shorter).

# %%
def load_or_compute(name):
    src = "results" if an4.result_path(name).is_file() else "computed here"
    d = an4.get_run(cfg, name, compute_missing=True)
    print(f"{name}: {src}, {an4.grid_label(d)}, t_end = {d['info']['t_final']:g} s, "
          f"steps = {d['info']['nsteps']}, dt limits: {d['info']['binding']}")
    return d


q37 = load_or_compute("q37")
crit37 = fg.critical_radius(q37)
print(f"r_crit = {crit37.r_crit * 1e3:.1f} mm at t = {crit37.t_crit:.2f} s; the minimum of Fr then lies at "
      f"r = {crit37.r_Fr_min * 1e3:.1f} mm, {(crit37.r_crit - crit37.r_Fr_min) * 1e3:.1f} mm behind the front")
info = q37["info"]
print(f"volume budget: V = {info['final_volume'] * 1e6:.4f} cm^3, inflow - outflow = "
      f"{(info['inflow_volume'] - info['outflow_volume']) * 1e6:.4f} cm^3")
show(figs.plot_axisymmetric(q37, crit37))

# %% [markdown]
# As in the thesis, $h$ and $\bar u$ decrease with $r$ behind the front
# (beyond a thin adjustment layer at the gate, where the flow thickens as it
# decelerates), $Fr$ drops sharply from 1 at the gate, decreases to a minimum a few centimetres
# behind the front and rises steeply at the front, where $h \to 0$ at finite
# speed.  The minimum decreases with time; when it reaches $\beta_* = 0.2$
# the cells there feel the velocity-weakening intermediate friction and stop,
# the stop spreads to the front, which halts, and a deposition wave runs
# upstream (the curves after $t_{crit}$).  With the inflow kept on, the material
# arriving behind the deposit eventually pushes through it (last times): the
# thesis defines $r_{crit}$ at the first stop and does not discuss this later
# stage.  The front in these diagnostics is where the layer is one grain
# (0.2 mm) thick; thinner cells at the tip are the scheme's wet/dry precursor,
# and the result does not depend on that choice (below).

# %%
def monotone_before(d, crit, skip_gate=2e-3, skip_tip=1e-3):
    """h and u decrease with r at every output before t_crit, between the end of the
    gate adjustment (skip_gate beyond R_gate) and skip_tip behind the front."""
    p = an4.params_of(d)
    ok = []
    for k, t in enumerate(d["t"]):
        if t >= crit.t_crit:
            continue
        h = d["h"][k].astype(float)
        wet = np.flatnonzero(h > p.h_front)
        r_front = d["r"][wet[-1]]
        sel = wet[(d["r"][wet] > p.R_gate + skip_gate) & (d["r"][wet] < r_front - skip_tip)]
        u = velocity(h, d["hu"][k].astype(float), p.h_dry)
        ok.append(bool(np.all(np.diff(h[sel]) < 0) and np.all(np.diff(u[sel]) < 0)))
    return all(ok), len(ok)


h0 = q37["h"][0].astype(float)
k_max = int(np.argmax(h0[:40]))
print(f"gate adjustment: h rises from h_gate = {info['h_gate'] * 1e3:.2f} mm to {h0[k_max] * 1e3:.2f} mm "
      f"over the first {(q37['r'][k_max] - 0.085) * 1e3:.1f} mm (Fr drops from 1 to "
      f"{an4.froude_profile(h0, q37['hu'][0], M)[k_max]:.2f})")
mono, nmono = monotone_before(q37, crit37)
print(f"h(r) and u(r) strictly decreasing beyond the gate adjustment at all {nmono} outputs before t_crit: {mono}")

# %% [markdown]
# ### Convergence and sensitivity of $r_{crit}$
#
# On coarse grids the adjustment at the gate — a drop of $Fr$ from 1 to about
# 0.3 within a few millimetres, thinner the smaller $Q$ (the gate layer is
# $h_{gate} \propto Q^{2/3}$ thick) — puts a spurious $Fr < \beta_*$ in the first
# cell behind the gate, and the "critical radius" is then a few millimetres
# from the gate.  `fingering`/`analysis.ch04` flag such a crossing
# (`gate_crossing`).  On the thesis grid ($n_r = 2000$) no flux of the sweep has
# it; measured on this machine, $r_{crit}(Q{=}10)$ = 129.49, 129.40, 129.49 mm at
# $n_r$ = 2000, 3000, 4000, and $r_{crit}(Q{=}37)$ = 392.07 mm at both 1000 and
# 2000.  Here we redo the check at $Q = 28$ cm³/s and vary the modelling choices
# that the thesis does not pin down.

# %%
base = cone.ConeParams(Q=28e-6, nr=1000, t_end=60.0, stop_after_crit=0.0)
variants = [
    ("nr = 1000 (half the thesis grid)", {}),
    ("nr = 2000 (thesis grid)", {"nr": 2000}),
    ("gate Froude number 1.5 instead of 1", {"Fr_gate": 1.5}),
    ("front threshold 0.1 mm instead of 0.2 mm", {"h_front": 1e-4}),
    ("inviscid (nu = 0), first 3 mm after the gate left out", {"viscous": False, "diag_skip": 3e-3}),
    ("inviscid (nu = 0), all cells", {"viscous": False}),
]
rows = []
for lab, kw in variants:
    p = dataclasses.replace(base, **kw)
    c = fg.critical_radius(cone.run(p, progress=False))
    rows.append({"variant (Q = 28 cm^3/s)": lab, "r_crit [mm]": c.r_crit * 1e3, "t_crit [s]": c.t_crit,
                 "r of Fr_min [mm]": c.r_Fr_min * 1e3})
sens = pd.DataFrame(rows)
display(sens)

# %% [markdown]
# $r_{crit}$ is insensitive to the grid (once the gate is resolved), to the gate
# Froude number ("regardless of the values set at the gate", as the thesis
# says), to the front threshold and to the viscous terms ("the viscous terms do
# not play an important role in the initial axisymmetric spreading").  Without
# viscosity the drop at the gate is a jump inside the first cell, whose Fr is a
# grid artefact (last row), so that cell must be left out of the minimum.  The
# thesis's cap $\Delta t \le 10^{-4}$ s changes $r_{crit}(28)$ by 0.4 mm (306.15
# instead of 305.71 mm, measured outside this notebook because the cap makes the
# run six times longer); here the CFL and viscous limits alone set the step.

# %% [markdown]
# ## Fig. 4.8: critical radius and number of fingers
#
# Each flux of the sweep is its own run (`rcrit_q10` … `rcrit_q37`), stopped at
# the crossing.  The number of fingers follows from (4.4)–(4.6): $Q = nQ_{finger}$,
# $2\pi r_{crit}\cos\zeta = nW_{total}$, hence
# $Q/(2\pi r_{crit}\cos\zeta) = Q_{finger}/W_{total}(Q_{finger})$, where
# $W_{total}$ is the width of the chapter 3 steady leveed channel (moving channel
# plus two minimal levees) on a plane at $\zeta = 28.6^\circ$, carrying
# $Q_{finger}$.  $Q_f/W_{total}(Q_f)$ increases monotonically towards the
# uniform-layer limit $H\bar u(H)$, so (4.6) has one root.

# %%
default_cfg = load_config_files([str(repo_root() / "config" / "config.yaml")])
full = all(an4.result_path(r).is_file() for r in an4.sweep_runs(default_cfg))
sweep_cfg = default_cfg if full else cfg
print("sweep:", "results of config/config.yaml (all fluxes)" if full else
      "active config (a few fluxes; computed here unless results/ holds them)")
sw = an4.sweep(sweep_cfg, compute_missing=True)
display(an4.rcrit_fingers_rows(sw))
show(figs.plot_rcrit_fingers(sw))

# %% [markdown]
# ## The two measured critical radii
#
# The text quotes $r_{crit}$ at two fluxes (fig. 4.5): 172.2 mm at 11.93 cm³/s
# and 302.7 mm at 35.16 cm³/s.  The model runs at exactly these fluxes
# (`meas_q11_93`, `meas_q35_16`):

# %%
meas = an4.measured_critical_radius()
mrows = []
for name, (_, m) in zip(("meas_q11_93", "meas_q35_16"), meas.iterrows()):
    d = load_or_compute(name)
    c = fg.critical_radius(d)
    f = fg.finger_number(c.Q, c.r_crit, M)
    fm = fg.finger_number(c.Q, float(m["critical_radius"]), M)
    mrows.append({"Q [cm3/s]": c.Q * 1e6, "r_crit measured [mm]": m["critical_radius"] * 1e3,
                  "r_crit model [mm]": c.r_crit * 1e3, "model/measured": c.r_crit / m["critical_radius"],
                  "n (model r_crit)": f.n, "W_total (model r_crit) [mm]": f.W_total * 1e3,
                  "n (measured r_crit)": fm.n, "W_total (measured r_crit) [mm]": fm.W_total * 1e3})
mtab = pd.DataFrame(mrows)
display(mtab)
slope_meas = float(np.diff(mtab["r_crit measured [mm]"])[0] / np.diff(mtab["Q [cm3/s]"])[0])
slope_model = float(np.diff(mtab["r_crit model [mm]"])[0] / np.diff(mtab["Q [cm3/s]"])[0])
print(f"gradient dr_crit/dQ between the two fluxes: measured {slope_meas:.2f}, model {slope_model:.2f} mm/(cm^3/s)")

# %% [markdown]
# ## Comparison with the thesis
#
# The thesis states its model results qualitatively (the values of figs 4.7 and
# 4.8 are not quoted), so the comparison is with its statements and with the
# quoted measurements.

# %%
ok_sw = sw[~sw["gate_crossing"]]
lin = fg.linear_fit(ok_sw["Q"] * 1e6, ok_sw["r_crit"] * 1e3) if len(ok_sw) >= 2 else (math.nan, math.nan)
resid = (ok_sw["r_crit"] * 1e3 - (lin[0] * ok_sw["Q"] * 1e6 + lin[1])).abs().max() if len(ok_sw) >= 2 else math.nan
wmeas = float(data.load("ch4_finger_width").table.iloc[0]["mean_finger_width"]) * 1e3
gz, slant = cone.cone_slope_from_geometry(0.4464, 0.2444)
rows = [
    ("developed cone: removed wedge [deg]", "2 pi (1 - cos zeta) (fig. 4.6)",
     f"{rad(cone.removed_wedge_angle(M.zeta)):.2f}", "formula checked: perimeter 2 pi r cos zeta"),
    ("slope from base radius and height [deg]", "28.6 (quoted)", f"{rad(gz):.2f}",
     "quoted geometry slightly inconsistent"),
    ("slant length [mm]", "508.4 (L_r, 'same length as the cone')", f"{slant * 1e3:.1f}", "as above"),
    ("gate at Q = 37 cm3/s: Fr, flux", "Fr = 1, Q (4.3)",
     f"Fr = 1, h = {info['h_gate'] * 1e3:.3f} mm, u = {info['u_gate'] * 1e3:.1f} mm/s", "exact"),
    ("h(r), u(r) before the stop", "strictly decreasing", "yes" if mono else "no",
     f"{nmono} outputs of run q37, beyond the first 2 mm (gate adjustment, where h rises) and the front's last 1 mm"),
    ("Fr(r) profile", "drop from 1, minimum behind the front, -> inf at the front", "same (fig. 4.7c)", ""),
    ("position of the Fr minimum at the onset", "'just behind' the front",
     f"{(crit37.r_crit - crit37.r_Fr_min) * 1e3:.0f} mm behind", "Q = 37 cm3/s"),
    ("after Fr_min = beta*", "flow stops, front halts, deposition wave", "same; later overrun by the inflow",
     "the thesis does not describe the later stage"),
    ("r_crit(Q)", "linear", f"linear: {lin[0]:.2f} mm per cm3/s, max residual {resid:.1f} mm",
     f"{len(ok_sw)} fluxes"),
    ("r_crit at Q = 11.93 cm3/s [mm]", "172.2 (measured)", f"{mtab['r_crit model [mm]'][0]:.1f}",
     f"{(mtab['model/measured'][0] - 1) * 100:+.0f} %"),
    ("r_crit at Q = 35.16 cm3/s [mm]", "302.7 (measured)", f"{mtab['r_crit model [mm]'][1]:.1f}",
     f"{(mtab['model/measured'][1] - 1) * 100:+.0f} %"),
    ("gradient dr_crit/dQ [mm per cm3/s]", f"{slope_meas:.2f} (measured, 2 points)", f"{slope_model:.2f}",
     "thesis: model gradient 'slightly' higher"),
    ("number of fingers n(Q)", "linear in Q, gradient above experiment",
     f"{ok_sw['n'].min():.0f}-{ok_sw['n'].max():.0f} "
     f"over Q = {ok_sw['Q'].min() * 1e6:.0f}-{ok_sw['Q'].max() * 1e6:.0f} cm3/s", "measured numbers not quoted"),
    ("finger width W_total [mm]", f"{wmeas:.0f} (measured mean)",
     f"{ok_sw['W_total'].min() * 1e3:.1f}-{ok_sw['W_total'].max() * 1e3:.1f}", "ch. 3 channel + minimal levees"),
]
comparison = pd.DataFrame(rows, columns=["quantity", "thesis / experiment", "computed", "note"])
display(comparison)

# %% [markdown]
# **Deviations and their causes.**
#
# * *Critical radius.*  The model reproduces the mechanism and the linear
#   trend of $r_{crit}(Q)$, but on our implementation of (3.3)–(3.5) the radii
#   and their gradient are larger than the two measured ones (table above);
#   the thesis reports a "slightly" higher gradient than the experiments.  The
#   value is converged in the grid and insensitive to the gate state, the front
#   threshold, the viscous terms and the time-step cap, so the difference is not
#   numerical.  What sets it is the friction law: $r_{crit}$ is where
#   $Fr_{min}$, which decreases slowly with $r$ ($\approx 0.21$ at 350 mm for
#   $Q = 37$), crosses $\beta_*$, so it is very sensitive to $\beta_*$ and to the
#   flow rule; $\beta_* = 0.2$ and $\kappa = 1$ are taken from Russell et al.
#   (2019) rather than measured on this bed.  The thesis's own curve is not
#   quoted, so we cannot tell whether it differs from ours.
# * *Number of fingers.*  With the model's $r_{crit}$ the predicted $Q_{finger}$
#   is below 1 cm³/s and $W_{total} \approx 25$–31 mm, wider than the measured
#   mean of 18 mm; with the measured $r_{crit}$ (table above) the fingers are
#   also wider than 18 mm.  $W_{total}$ counts the minimal levees on both sides
#   (appendix B of chapter 3): neighbouring fingers share levees, and the
#   measured "width" may be the channel alone, so the 18 mm is not strictly the
#   same quantity.  The measured finger numbers are not quoted in the text.
# * *Late stage.*  After the first stop, the continuous inflow remobilises the
#   deposit in the axisymmetric model; in the experiment the stop is local and
#   the flow continues in fingers, which a 1-D axisymmetric model cannot
#   represent (the thesis suggests 2-D simulations).

# %% [markdown]
# ## Beyond the thesis (1): steady axisymmetric solutions and the offset of $r_{crit}(Q)$
#
# The conclusions (section 5) propose to compute "steady axisymmetric
# solutions" of (3.3)–(3.4) and to compare them with the time-dependent runs
# "aiming to reveal the origin of the offset in the $r_{crit}(Q)$ curve".
# Steady mass conservation gives $r h \bar u_r = Q/(2\pi\cos\zeta)$; the steady
# momentum balance is then an ODE for $\bar u_r(r)$ (viscous: second order),
# singular at $Fr = 1$ (`thesislib.models.cone_steady`).  At the gate
# $\mu_D(h_{gate}, 1) > \tan\zeta$, so no steady flow stays supercritical: the
# flow becomes subcritical at once, and a subcritical steady flow is set from
# downstream, so that integrating upstream every solution collapses onto one
# curve (the slow manifold).  Without inertia, pressure gradient and hoop stress
# this curve is the local flow rule $\mu_D(h, Fr) = \tan\zeta$, which reaches
# $Fr = \beta_*$ at $r_{eq} = Q/(2\pi\cos\zeta\, h_*\beta_*\sqrt{g h_*\cos\zeta})$,
# exactly proportional to $Q$; at first order those terms shift the onset by a
# constant, $\frac{3}{10}(2 + 3\beta_*^2)/|\partial_h\mu_D|$ (tested).  The viscous
# solution starts from the gate state (4.3) and joins the inviscid one within
# a millimetre.  For each flux of the sweep: the steady onset radius $r_*$ where
# the steady $Fr$ first falls to $\beta_*$, against the time-dependent runs.

# %%
from thesislib.analysis import ch04_steady as an4s  # noqa: E402

st_rows = []
for _, row in sw.iterrows():
    st_rows.append({**an4s.steady_onset(float(row["Q"]), M), "run": row["run"], "r_crit": row["r_crit"],
                    "r_Fr_min": row["r_Fr_min"], "t_crit": row["t_crit"], "nr": row["nr"], "dr": row["dr"]})
st = pd.DataFrame(st_rows)
st["delay"] = st["r_Fr_min"] - st["r_star_viscous"]
st["front_lag"] = st["r_crit"] - st["r_Fr_min"]
display(an4s.table_rows(st).round(2))
st_fits = an4s.fits(st)
display(st_fits.round(2))
f = st_fits.set_index("quantity")
show(figs.ch04_beyond.plot_steady_onset(st, q37))

# %% [markdown]
# **What the steady solutions say.**  Their onset radius is nearly the flow
# rule's, proportional to $Q$: the fits above give the slope (mm per cm³/s) and
# the intercept of each curve.  The time-dependent $r_{crit}$ is the steady
# onset, plus the distance by which the minimum of $Fr$ lags behind it in the
# still-unsteady flow behind the front ("delay", almost constant), plus the
# distance from that minimum to the front ("front lag", growing with $Q$).  The
# intercept of the model's $r_{crit}(Q)$ is therefore of the order of the
# front's length (the thesis's suspicion in its conclusions), and its slope is
# set by the flow rule at $Fr = \beta_*$: a steeper model gradient than the
# experiments' cannot be removed by the transient, only by the friction
# parameters ($\beta_*$, $\beta$, $L$).  The two measured radii (their slope and
# intercept are printed below) lie off all of these curves.
#
# A consequence used below: since the flow adjusts to the steady solution
# whatever the gate state (section 4.1), the gate may be placed *on* the steady
# solution (same $Q$, the steady $Fr$ at $R_{gate}$ in (4.3)).  On the thesis's
# grid this gives the same $r_{crit}$; on coarse grids it removes the spurious
# $Fr < \beta_*$ of the Fr = 1 gate's adjustment jump inside the first cell.

# %%
print(f"steady onset: slope {f.loc['steady onset r* (viscous)', 'slope [mm per cm3/s]']:.2f} mm per cm3/s, "
      f"intercept {f.loc['steady onset r* (viscous)', 'intercept [mm]']:.1f} mm; time-dependent r_crit: slope "
      f"{f.loc['time-dependent r_crit', 'slope [mm per cm3/s]']:.2f}, intercept "
      f"{f.loc['time-dependent r_crit', 'intercept [mm]']:.1f} mm; measured: slope "
      f"{f.loc['measured r_crit (2 points)', 'slope [mm per cm3/s]']:.2f}, intercept "
      f"{f.loc['measured r_crit (2 points)', 'intercept [mm]']:.1f} mm")

# %% [markdown]
# ## Beyond the thesis (2): the 2-D flow on the developed cone
#
# `thesislib.models.cone2d` solves the depth-averaged equations with the
# azimuthal velocity on the whole developed cone (fig. 4.6: polar angle over
# $2\pi\cos\zeta$, the two edges of the removed wedge identified), on the shared
# Kurganov–Tadmor driver with the same friction, static friction and face rules
# (`thesislib.numerics.ktpolar`).  The gate carries the state (4.3) on the
# steady solution with its thickness perturbed by a few per cent in random-phase
# azimuthal modes (amplitude, number of modes and seed are parameters).  For
# azimuthally uniform data it reproduces the axisymmetric solver bit for bit
# (tested).  The runs of the active config (the test config: one tiny run
# computed here) and their measurements: break-up (the first material at rest;
# $r_{crit}$ is the mean front then, as measured), fingers reaching the bottom
# (20 mm inside the rim), their width and spacing.

# %%
from thesislib.analysis import ch04_cone2d as an4c  # noqa: E402

c2_runs = {r: an4c.get_run(cfg, r, compute_missing=True) for r in an4c.runs(cfg)}
c2_df = pd.DataFrame([an4c.row(r, d, an4c.axisymmetric_rcrit(sweep_cfg, an4c.params_of(d).Q))
                      for r, d in c2_runs.items()])
display(an4c.table_rows(c2_df).T)
if an4c.MOVIE_RUN in c2_runs:
    show(figs.ch04_beyond.plot_cone2d_fields(c2_runs[an4c.MOVIE_RUN]))

# %% [markdown]
# `config/paper.yaml` runs this model on a finer grid, 508 × 768 cells (dr = 1 mm,
# $r\,\mathrm{d}\theta \le 3.6$ mm) with gate modes up to $k = 96$, at ten fluxes from
# 10 to 37 cm³/s (26–38 min each, measured on one core beside another run).  Their
# rows are committed, as they are made, in `reproduced/paper/ch04_cone2d_comparison.csv` (`thesislib summarise
# ch04_cone2d --config config/config.yaml config/paper.yaml --out
# reproduced/paper/ch04_cone2d_comparison.csv`, whose header records each run's
# commit, grid and wall time and the runs still missing); table
# `ch04/cone2d_fingers` and its figure show them below the runs of the active
# config.

# %%
c2_paper = an4c.load_paper_summary()
if c2_paper is None:
    print("no cone2d run of config/paper.yaml summarised yet")
else:
    display(an4c.table_rows(an4c.paper_rows(c2_df, c2_paper)).T)
    print("made by:", c2_paper[1].get("made_by"), "| wall time [s]:", c2_paper[1].get("wall_s"),
          "| not made yet:", c2_paper[1].get("missing", []))

# %% [markdown]
# Each row also runs the axisymmetric model on the 2-D run's own radial grid, with
# its gate (`an4c.axisymmetric_same_grid`, columns "axisymmetric on this radial
# grid"): with azimuthally uniform data the 2-D model is that run column by column
# (tested), so where the 2-D crossing of $\mathrm{Fr}_{min} = eta_*$ agrees with it,
# the radial grid and the gate set the break-up, not the azimuthal dynamics.  On
# 508 × 768 (dr = 1 mm) the low fluxes break up near the gate, far inside the
# $r_{crit}$ of the axisymmetric sweep (nr = 2000), and the same-grid axisymmetric
# run does the same: the thin flow behind the gate needs the finer radial grid there.

# %%
if c2_paper is not None and "r_Fr_beta_axi_grid" in c2_paper[0]:
    g = c2_paper[0]
    print(pd.DataFrame({
        "Q [cm3/s]": g["Q"] * 1e6, "2-D front at Fr_min = beta* [mm]": g["r_front_Fr_beta"] * 1e3,
        "axisymmetric, same radial grid [mm]": g["r_Fr_beta_axi_grid"] * 1e3,
        "relative difference": g["r_front_Fr_beta"] / g["r_Fr_beta_axi_grid"] - 1,
        "axisymmetric sweep r_crit [mm]": g["r_crit_axi"] * 1e3}).round(4).to_string(index=False))

# %% [markdown]
# ### How robust is it? Grid, gate perturbation, seed, length and flux
#
# Table `ch04/cone2d_study` repeats the $Q = 37$ cm³/s run on half and on twice
# the grid (dr = 4, 2, 1 mm), with the gate perturbation at 0.5 %, 10 % and 30 %
# instead of 2 %, with 8 instead of 32 modes, with other random phases, and three
# times as long (90 s, also at $Q = 15$ cm³/s).  The 30 % perturbation, the only
# one that breaks the front, is run again on the three grids, with another seed,
# for 90 s, with modes up to $k = 96$ (wavelength 23 mm at 400 mm, the spacing of
# (4.4)-(4.6)) on the fine grid, and at 15, 22 and 29 cm³/s.  The rows come from
# `results/` where the runs are present (`snakemake
# reproduced/cone2d_study/ch04_cone2d_study.csv --cores all --configfile
# config/cone2d_study.yaml`), otherwise from the committed summary
# `reproduced/cone2d_study/ch04_cone2d_study.csv`, whose header records the
# commit, the configs, the grid and the wall time of every run (column
# `source`).  "Fingers at the bottom" counts the azimuthal runs of flowing cells
# 20 mm inside the rim on the last frame; "most flowing streams" is the largest
# such count on any circle between the gate and there; the "narrowest flowing
# passage" is the smallest total flowing width on the way from the gate to the
# bottom where something flows on every circle.  Table
# `ch04/cone2d_study_findings` condenses it.

# %%
study = an4c.study_rows(cfg)
findings = an4c.study_findings(study)
fd = findings.set_index("quantity")["value"] if len(findings) else pd.Series(dtype=float)
if len(study):
    key = ["run", "variant", "Q [cm3/s]", "grid nr x ntheta", "perturbation", "modes", "seed", "t_end [s]",
           "r_crit 2-D (mean front at t*) [mm]", "fingers at the bottom", "their mean flowing width [mm]",
           "narrowest flowing passage to the bottom [mm]", "wall time [s]"]
    compact = an4c.study_table_rows(study)[key].set_index("run")  # all columns: tables/ch04/cone2d_study.csv
    compact["perturbation"] *= 100
    display(compact.rename(columns={"perturbation": "gate amplitude [%]"}).round(1))
    with pd.option_context("display.max_colwidth", None, "display.max_rows", None):
        display(findings[["quantity", "value"]].round(2))
else:
    print("no cone2d study result and no committed summary")

# %% [markdown]
# What the study shows (numbers in the tables above).
#
# * **The break-up radius is converged and set by the axisymmetric flow.** With
#   the 2 % gate it is the same on the three grids to within a radial cell of
#   the coarsest, and the same for 0.5 % amplitude, 8 modes and other phases;
#   the front is circular to a cell when the first material stops.  A larger
#   amplitude moves it upstream (10 %, and by about 25 mm at 30 %, again the
#   same on the three grids): the thinnest sectors of the front stop first.
# * **Small perturbations make no fingers.** Up to 10 % nothing flows at the
#   bottom after 30 s, on any grid.  The ring that stops is remobilised by a
#   surge from upstream, the whole cone then comes to rest from the rim inwards,
#   and at 30 s only the region inside about 200 mm still flows, with a wavy
#   edge whose stream count depends on the grid ("most flowing streams").
#   Three times as long, the flow at 15 cm³/s keeps forming axisymmetric
#   surges and static rings; at 37 cm³/s the flowing region re-advances over
#   the deposit and by 90 s crosses it in one broad channel (its "narrowest
#   passage"), after which the flow near the open rim runs off all round (the
#   single, nearly circumference-wide "finger at the bottom" of that row).
# * **A 30 % perturbation breaks the front into a few broad channels**
#   separated by static deposit.  A few reach the bottom at 30 s on every grid,
#   with either seed and with modes up to the theory's spacing, tens to hundreds
#   of millimetres wide, against the tens of fingers of (4.4)-(4.6) (table
#   `ch04/cone2d_fingers`) and the measured mean width of 18 mm.  How many
#   changes with the grid, the seed and the modes (the findings table): the
#   count is not converged, but it is an order of magnitude below the theory's
#   on every grid.  The channels start where the deposit front has retreated
#   to on the last frame, well upstream of the first stop.
# * **The gradient stays steep.** The 2-D break-up radius against $Q$ has a
#   slope of about 10 mm per cm³/s with the 2 % gate and about 12 with the 30 %
#   gate (fits in the findings table; at 15 cm³/s the 30 % gate's thinnest
#   sector stops 2 cm from the gate), against 5.6 measured (two points).
#
# So the 2-D model, with the thesis's friction law and a perturbed gate, has no
# adjustment region between a broken front and developed fingers of the
# theory's size: small perturbations do not break the front at all, and large
# ones make a few channels an order of magnitude wider than the fingers, which
# form upstream of the first stop.  Neither shifts the gradient of
# $r_{crit}(Q)$ towards the measured one.  The steeper $r_{crit}$ and
# finger-number gradients of the theory are therefore not explained by the 2-D
# dynamics of this model; what is left is what it leaves out (bed roughness and
# heterogeneity, the experiment's unsteady inflow, segregation, lateral
# stresses at the finger scale), or a break-up mechanism other than the velocity
# weakening of the friction law.

# %% [markdown]
# The rows these two sections add to the comparison table of this chapter (the
# thesis proposes both computations in its conclusions without doing them):

# %%
fv = f.loc["steady onset r* (viscous)"]
ft = f.loc["time-dependent r_crit"]
beyond_rows = [
    ("steady onset r*(Q) [mm]", "proposed (section 5), not computed",
     f"{fv['slope [mm per cm3/s]']:.2f} Q + {fv['intercept [mm]']:.1f}",
     "viscous = inviscid to < 0.02 mm; Q in cm3/s"),
    ("offset of the model's r_crit(Q) [mm]", "related to the front's length (section 5)",
     f"{ft['intercept [mm]']:.1f} = {fv['intercept [mm]']:.1f} (steady) + "
     f"{f.loc['delay r_Fr_min - r*', 'intercept [mm]']:.1f} (unsteady delay) + "
     f"{f.loc['front lag r_crit - r_Fr_min', 'intercept [mm]']:.1f} (front length)", "intercepts of the fits"),
    ("gradient of r_crit(Q) [mm per cm3/s]", f"{f.loc['measured r_crit (2 points)', 'slope [mm per cm3/s]']:.2f} "
     "(measured, 2 points)", f"{ft['slope [mm per cm3/s]']:.2f} (steady alone: {fv['slope [mm per cm3/s]']:.2f})",
     "set by the flow rule at Fr = beta*"),
]
for _, r2 in c2_df.iterrows():
    beyond_rows += [
        (f"2-D break-up radius at Q = {r2['Q'] * 1e6:g} cm3/s [mm]", "2-D simulation proposed (sections 4.2, 5)",
         f"{r2['r_crit_2d'] * 1e3:.1f} (axisymmetric {r2['r_crit_axi'] * 1e3:.1f})",
         f"grid {r2['nr']} x {r2['ntheta']}, gate perturbation {r2['perturbation']:g}, {r2['t_end']:g} s"),
        (f"2-D fingers reaching the bottom at Q = {r2['Q'] * 1e6:g} cm3/s", "(4.4)-(4.6)",
         f"{r2['n_bottom']} ((4.4)-(4.6): {r2['n_theory_axi']:.0f})",
         "front reached the rim" if r2["front_reached_rim"] else "front has not reached the rim"),
    ]
def _fd(q, fmt="{:.1f}"):
    return fmt.format(fd[q]) if q in fd.index else "n/a"


if len(fd):
    for label in an4c.STUDY_GRID_SETS:
        beyond_rows += [
            (f"2-D break-up radius at Q = 37 cm3/s, {label}, dr = 4 / 2 / 1 mm [mm]",
             "2-D simulation proposed (sections 4.2, 5)",
             " / ".join(_fd(f"r_crit 2-D, Q = 37, {label}, dr = {g} mm [mm]") for g in (4, 2, 1)),
             "grid refinement: 127 x 128, 254 x 256, 508 x 512"),
            (f"2-D fingers at the bottom at Q = 37 cm3/s, {label}, dr = 4 / 2 / 1 mm", "(4.4)-(4.6); measured",
             " / ".join(_fd(f"fingers at the bottom, Q = 37, {label}, dr = {g} mm", "{:.0f}") for g in (4, 2, 1)),
             "30 s; counted 20 mm inside the rim"),
        ]
    beyond_rows += [
        ("2-D fingers at the bottom at Q = 37 cm3/s, 30 % gate, all grids, seeds and modes",
         "(4.4)-(4.6): tens of fingers, 30 mm wide; measured width 18 mm",
         f"{_fd('fingers at the bottom min, Q = 37, 30 s, amplitude 30 %', '{:.0f}')}-"
         f"{_fd('fingers at the bottom max, Q = 37, 30 s, amplitude 30 %', '{:.0f}')}, "
         f"{_fd('flowing width at the bottom min, Q = 37, 30 s, amplitude 30 % [mm]', '{:.0f}')}-"
         f"{_fd('flowing width at the bottom max, Q = 37, 30 s, amplitude 30 % [mm]', '{:.0f}')} mm wide",
         "a few broad channels through static deposit"),
        ("2-D fingers at the bottom at Q = 37 cm3/s, gate amplitude <= 10 %", "(4.4)-(4.6); measured",
         _fd("fingers at the bottom max, Q = 37, 30 s, amplitude <= 10 %", "{:.0f}"),
         "no break-up into fingers in 30 s on any grid"),
        ("gradient of the 2-D r_crit(Q) [mm per cm3/s]",
         f"{f.loc['measured r_crit (2 points)', 'slope [mm per cm3/s]']:.2f} (measured, 2 points)",
         f"{_fd('r_crit 2-D(Q) slope, 2 % gate (reference runs) [mm per cm3/s]', '{:.2f}')} (2 % gate), "
         + "; ".join(f"{fd[q]:.2f} ({q.split(', ')[1]})" for q in fd.index
                     if q.startswith("r_crit 2-D(Q) slope") and "reference" not in q),
         "fits over Q = 15-37 cm3/s; the adjustment region does not explain the steeper gradient"),
    ]
    for r3 in study[study["variant"].isin(["long", "a30long"])].itertuples():
        beyond_rows.append((
            f"2-D flow at the bottom after {r3.t_end:g} s, Q = {r3.Q * 1e6:g} cm3/s, gate {r3.perturbation * 100:g} %",
            "fingers (section 4)", f"{r3.n_bottom} flowing run(s), mean width {r3.width_bottom * 1e3:.0f} mm",
            f"narrowest flowing passage to the bottom {r3.passage_width * 1e3:.0f} mm at {r3.r_passage * 1e3:.0f} mm"))
comparison_beyond = pd.concat([comparison, pd.DataFrame(beyond_rows, columns=comparison.columns)],
                              ignore_index=True)
display(comparison_beyond.tail(len(beyond_rows)))

# %%
print(f"notebook run time: {time.perf_counter() - T0:.1f} s")
