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
# # Chapter 2 — Stepping into the maths: the depth-averaged avalanche model
#
# This notebook follows chapter 2 of F. M. Rocha's thesis: the depth-averaged
# mass and momentum balances of a shallow granular avalanche, the viscous term
# that the $\mu(I)$-rheology adds at second order, the hysteretic basal
# friction law, and the depth-averaged segregation equation. Every curve is
# computed by `thesislib`, the same code that the steady theories and the
# solvers of chapters 3–5 call: the friction law lives in
# `thesislib.friction`, the through-depth profiles and segregation fluxes in
# `thesislib.profiles`, the parameter sets in `thesislib.materials`.
#
# Units are SI inside the library (lengths in m, angles in rad); the figures
# and tables convert to mm and degrees.

# %%
import math

import numpy as np
import pandas as pd

from thesislib import friction as fr
from thesislib import profiles as pr
from thesislib.figures import ch02
from thesislib.materials import GLASS_FELIX2004, GLASS_MANGENEY2007, SAND_TAKAGI2011, rad
from thesislib.paths import load_config
from thesislib.render import show
from thesislib.tables import derived_thresholds

config = load_config()
print("configuration:", config.get("resolution"))

# %% [markdown]
# ## 1. The $\mu(I)$-rheology
#
# In simple shear at pressure $p$ and shear rate $\dot\gamma$ the friction
# coefficient $\mu = \tau/p$ depends only on the inertial number
# $I = \dot\gamma d/\sqrt{p/\rho_*}$ (GDR MiDi 2004; Jop et al. 2005, 2006),
#
# $$\mu(I) = \mu_1 + \frac{\mu_2 - \mu_1}{1 + I_0/I}, \qquad (1.2.2)$$
#
# rising from the yield value $\mu_1$ at $I \to 0$ to $\mu_2$ as $I\to\infty$.
# The thesis does not tabulate $I_0$; the figure uses the glass-bead values of
# Jop et al. (2005) ($\mu_1 = \tan 20.9^\circ$, $\mu_2 = \tan 32.76^\circ$,
# $I_0 = 0.279$) as an illustration.

# %%
show(ch02.fig2a_mu_of_I(config))

# %% [markdown]
# ## 2. Shallow flow: lithostatic pressure and the Bagnold profile
#
# With a small aspect ratio $\epsilon = H/L$, the normal momentum balance gives
# a lithostatic pressure $p = \rho g (s - z)\cos\zeta$ and the downslope balance
# a shear stress $\tau_{xz} = \rho g (s - z)\sin\zeta$ (2.1.28)–(2.1.29). Their
# ratio is $\tan\zeta$, so $\mu(I) = \tan\zeta$ and the inertial number is the
# constant $I_\zeta = I_0(\tan\zeta-\mu_1)/(\mu_2-\tan\zeta)$ (2.1.33). Inverting
# the definition of $I$ gives $\partial u/\partial z \propto (s-z)^{1/2}$, and
# with no slip at the base the Bagnold profile
#
# $$ u = \frac{2 I_\zeta}{3 d}\sqrt{\Phi g\cos\zeta}\,\left(h^{3/2} - (s-z)^{3/2}\right),
# \qquad \frac{u}{\bar u} = \frac53\left(1-(1-\hat z)^{3/2}\right). \qquad (2.1.36)$$
#
# Near $h_*$ the profile becomes concave; chapter 3 uses the exponential
# profile of Wiederseiner et al. (2011), $f(\hat z) = \lambda e^{\lambda \hat z}/(e^\lambda-1)$
# (A 2), whose surface-to-mean ratio is $u_s/\bar u = \lambda e^\lambda/(e^\lambda-1)$
# (A 3), and chapter 5 the linear profile $f = (1-A) + 2A\hat z$ (3.5) with a shear
# parameter $A\in[0,1]$. All are normalised, $\int_0^1 f\,d\hat z = 1$.

# %%
show(ch02.fig2b_velocity_profiles(config))

# %%
lam = pr.exponential_lambda(2.35)
shape = pd.DataFrame(
    {
        "profile": ["Bagnold", f"exponential, lambda = {lam:.3f}", "linear, A = 0", "linear, A = 6/7", "linear, A = 1"],
        "u_s / u_bar": [
            pr.BAGNOLD_SURFACE_RATIO,
            pr.exponential_surface_ratio(lam),
            pr.linear_surface_ratio(0.0),
            pr.linear_surface_ratio(6 / 7),
            pr.linear_surface_ratio(1.0),
        ],
        "shape factor chi": [
            pr.shape_factor(pr.bagnold),
            pr.exponential_shape_factor(lam),
            pr.linear_shape_factor(0.0),
            pr.linear_shape_factor(6 / 7),
            pr.linear_shape_factor(1.0),
        ],
    }
)
shape

# %% [markdown]
# The surface velocity of Takagi et al. (2011) used in chapter 3,
# $u_s = 2.35\,\bar u$, gives $\lambda = 2.05$ as the thesis states; the shape
# factor $\chi = \overline{u^2}/\bar u^2$ is $5/4$ for Bagnold and $1 + A^2/3$ for
# the linear profile ($4/3$ for simple shear, $1$ for plug flow). The thesis
# sets $\chi = 1$ throughout.

# %%
assert abs(lam - 2.05) < 0.005

# %% [markdown]
# ## 3. Depth-averaged balances and the viscous term
#
# Depth-averaging with Leibniz' rule and the kinematic conditions gives, in one
# dimension,
#
# $$\partial_t h + \partial_x(h\bar u) = 0, \qquad
# \partial_t(h\bar u) + \partial_x\left(\chi h\bar u^2 + \tfrac12 g h^2\cos\zeta\right)
# = g h S + \partial_x\left(\nu h^{3/2}\partial_x\bar u\right), \qquad (2.1.58)\text{–}(2.1.59)$$
#
# with $S = \cos\zeta(\tan\zeta - \mu_b\,\mathrm{sgn}\,\bar u - \partial_x b)$. Gray &
# Edwards (2014) kept the in-plane deviatoric stress
# $h\tau_{xx} = \tfrac13 h^2\sin\zeta\,\partial_x h$ and used the Bagnold scaling
# $\bar u \propto h^{3/2}$ to write it as $\nu h^{3/2}\partial_x\bar u$, with
#
# $$ \nu = \frac{2L\sqrt g\,\sin\zeta}{9\beta\sqrt{\cos\zeta}}\;
# \frac{\tan\zeta_2-\tan\zeta}{\tan\zeta-\tan\zeta_1}\quad[\mathrm{m^{3/2}\,s^{-1}}]. \qquad (2.1.61)$$
#
# No new parameter enters: $\nu$ follows from the friction law. It is positive
# only on $(\zeta_1, \zeta_2)$, where steady uniform flows exist; outside it
# changes sign and the viscous model does not hold, which is why
# `thesislib.friction.nu` refuses such slopes with a `ValueError`. In two
# dimensions Baker et al. (2016a) use the symmetric form
# $h\bar\tau = \tfrac12\nu h^{3/2}(\nabla\bar{\boldsymbol u} + \nabla\bar{\boldsymbol u}^T)$ (2.2.5).

# %%
show(ch02.fig2e_nu(config))

# %%
# An independent check of (2.1.61): for Gamma = 0 the flow rule gives u = C h^{3/2}, and
# matching nu h^{3/2} du/dx = (1/3) g h^2 sin(zeta) dh/dx gives nu = 2 g sin(zeta) / (9 C).
mat = GLASS_FELIX2004
C = fr.u_steady(mat, 4e-3) / (4e-3) ** 1.5
print(f"nu from (2.1.61): {fr.nu(mat):.6e}, from the Bagnold scaling: {2 * mat.g * math.sin(mat.zeta) / (9 * C):.6e}")
assert math.isclose(fr.nu(mat), 2 * mat.g * math.sin(mat.zeta) / (9 * C), rel_tol=1e-12)
try:
    fr.nu(SAND_TAKAGI2011.at_slope(28.0))
except ValueError as err:
    print("ValueError:", err)

# %% [markdown]
# ## 4. The hysteretic basal friction law
#
# Steady uniform flows on rough inclines define $h_{stop}(\zeta)$, the deposit
# a flow leaves, and $h_{start}(\zeta)$, the thickness at which a static layer
# fails (Pouliquen & Forterre 2002):
#
# $$\tan\zeta = \mu_1 + \frac{\mu_2-\mu_1}{1+h_{stop}/L}, \qquad
# \tan\zeta = \mu_3 + \frac{\mu_2-\mu_1}{1+h_{start}/L}, \qquad (2.1.62)\text{–}(2.1.63)$$
#
# so that $h_{stop} = \gamma L$ with $\gamma = (\mu_2-\tan\zeta)/(\tan\zeta-\mu_1)$
# (ch. 3, 3.10). The flow rule $Fr = \beta h/h_{stop} - \Gamma$ (2.1.65) turns
# (2.1.62) into the dynamic friction
#
# $$\mu_D = \mu_1 + \frac{\mu_2-\mu_1}{1 + h\beta/(L(Fr+\Gamma))}, \qquad Fr \ge \beta_*, \qquad (2.10)$$
#
# the static layer resists up to $\mu_{start}(h) = \mu_3 + (\mu_2-\mu_1)/(1+h/L)$
# (2.11), and between them the intermediate friction interpolates,
#
# $$\mu_I = \left(\frac{Fr}{\beta_*}\right)^{\kappa}\left(\mu_D(h,\beta_*) - \mu_{start}(h)\right) + \mu_{start}(h),
# \qquad 0 < Fr < \beta_*. \qquad (2.12)$$
#
# Edwards et al. (2019) set the transition at $h_* = \Lambda h_{stop}$, i.e.
# $\beta_* = \Lambda\beta - \Gamma$ (2.13)–(2.14), with $\Lambda = 1.34$ and $\kappa = 1$
# in chapter 3; Pouliquen & Forterre (2002) had $\beta_* = \beta$, $\Gamma = 0$,
# $\kappa = 10^{-3}$ (available as `Material.pouliquen_forterre_2002()`). The
# friction is continuous at $Fr = \beta_*$ and velocity-weakening below it: this
# is the hysteresis that lets static levees coexist with a flowing channel.

# %%
show(ch02.fig2c_friction_law(config))

# %%
show(ch02.fig2d_hstop_hstart(config))

# %%
# Steady uniform flow on the flow rule balances gravity for every h >= h*:
for mat in (SAND_TAKAGI2011, GLASS_FELIX2004):
    h = fr.h_star(mat) * np.array([1.0, 2.0, 5.0])
    resid = fr.mu_basal(h, fr.froude_flow_rule(mat, h), mat) - math.tan(mat.zeta)
    print(f"{mat.name}: max |mu_b - tan zeta| on the flow rule = {np.abs(resid).max():.1e}")
    assert np.abs(resid).max() < 1e-12

# %% [markdown]
# ## 5. Depth-averaged segregation
#
# For a bidisperse mixture with small-particle concentration $\phi$, an
# inversely graded profile (large over small) and a velocity profile
# $u = \bar u f(\hat z)$ turn the depth-averaged segregation equation into
#
# $$\partial_t(h\bar\phi) + \partial_x(h\bar\phi\bar u) - \partial_x\left(h\bar u\,G(\bar\phi)\right) = 0,
# \qquad G(\bar\phi) = \bar\phi - \int_0^{\bar\phi} f(\hat z)\,d\hat z \qquad (2.3.12)\text{–}(2.3.13)$$
#
# (Gray & Kokelaar 2010; Baker et al. 2016b). The linear profile gives the
# quadratic flux $G = A\bar\phi(1-\bar\phi)$, the Bagnold profile
# $G = \tfrac23(1-\bar\phi)\left(1-(1-\bar\phi)^{3/2}\right)$, skewed towards low
# concentrations of fines. The thesis notes that $A = 6/7$ makes the linear
# profile close to Bagnold's: it is exactly the least-squares fit,
# $A/3 = \int_0^1 f_B(2\hat z-1)\,d\hat z = 2/7$.

# %%
show(ch02.fig2f_segregation_flux(config))

# %%
phi = np.linspace(0, 1, 201)
print("max |G_quadratic(6/7) - G_Bagnold| =", float(np.max(np.abs(pr.G_quadratic(phi, 6 / 7) - pr.G_bagnold(phi)))))
print("max G_Bagnold =", float(pr.G_bagnold(phi).max()), "at phi =", float(phi[np.argmax(pr.G_bagnold(phi))]))

# %% [markdown]
# ## 6. Derived thresholds of the chapter-3 materials
#
# The thresholds below follow from chapter 3, table 1 (sand of Takagi et al.
# 2011 at $32^\circ$, glass beads of Félix & Thomas 2004 at $25^\circ$). The copy
# of the thesis used here withholds the values of $h_{stop}$, $h_*$ and
# $h_{start}$; they are computed, not copied. The one threshold the text does
# state is for the Mangeney et al. (2007) glass-bead law ($L = 0.8$ mm):
# "$H \approx 1.03\,h_{stop} = 2.754$ mm" (ch. 3, section 4.5).

# %%
table = derived_thresholds(config)
table

# %%
h_m = fr.h_stop(GLASS_MANGENEY2007)
comparison = pd.DataFrame(
    [
        {
            "quantity": "1.03 h_stop, Mangeney et al. (2007) law, L = 0.8 mm [mm]",
            "thesis": 2.754,
            "reproduced": 1.03 * h_m * 1e3,
        },
        {"quantity": "lambda for u_s = 2.35 u (appendix A)", "thesis": 2.05, "reproduced": pr.exponential_lambda(2.35)},
        {
            "quantity": "h_stop increase from L = 0.65 to 0.8 mm (section 4.5: 'about 25%') [%]",
            "thesis": 25.0,
            "reproduced": (h_m / fr.h_stop(GLASS_FELIX2004) - 1) * 100,
        },
    ]
)
for mat in (SAND_TAKAGI2011, GLASS_FELIX2004):
    for key, val in (("h_stop", fr.h_stop(mat)), ("h*", fr.h_star(mat)), ("h_start", fr.h_start(mat))):
        comparison.loc[len(comparison)] = {
            "quantity": f"{key}, {mat.name}, zeta = {rad(mat.zeta):g} deg [mm] (withheld in this copy: computed)",
            "thesis": np.nan,
            "reproduced": val * 1e3,
        }
comparison["relative difference"] = (comparison["reproduced"] - comparison["thesis"]) / comparison["thesis"]
comparison

# %%
stated = comparison.dropna(subset=["thesis"])
# each stated value is reproduced to the precision it is quoted with
assert abs(stated["relative difference"].iloc[0]) < 0.005 / 1.03
assert abs(stated["reproduced"].iloc[1] - 2.05) < 0.005
assert abs(stated["reproduced"].iloc[2] - 25.0) < 2.5  # 'about 25%': quoted to the nearest 5%

# %% [markdown]
# The three stated values are reproduced to the precision with which they are
# quoted: $1.03\,h_{stop} = 2.7546$ mm against 2.754 mm (the factor 1.03 has three
# significant figures), $\lambda = 2.053$ against 2.05, and a 23.1 % larger
# $h_{stop}$ against "about 25 %" (the ratio is exactly $0.8/0.65$).

# %% [markdown]
# ## Verification: the frictionless dam break (Ritter 1892)
#
# With $\zeta = 0$, a flat bed, no friction ($\mu = 0$ in $S$) and no viscous
# term ($\nu = 0$), the balances (2.1.58)–(2.1.59) with $\chi = 1$ are the
# shallow-water equations. A dam at $x_d$ holding a depth $h_0$ over a dry bed
# breaks at $t = 0$; with $c_0 = \sqrt{g h_0}$ Ritter's similarity solution is
#
# $$h = \frac{\bigl(2c_0 - (x - x_d)/t\bigr)^2}{9g},\qquad
# \bar u = \tfrac23\Bigl(c_0 + \frac{x - x_d}{t}\Bigr)\qquad (-c_0 t < x - x_d < 2c_0 t),$$
#
# $h = h_0$ behind the rarefaction and a dry bed ahead of the front
# $x_d + 2c_0 t$. The model `thesislib.models.dambreak` (the worked example of
# `docs/architecture.md`: one physics file and one registration) solves it with
# the same Kurganov–Tadmor driver as chapters 3–5. The run `ritter` of the
# configuration is read from `results/ch02/dambreak/ritter.nc` when the workflow
# has made it, and computed here otherwise (well under a second).

# %%
from thesislib import results
from thesislib.analysis import ch02 as an2
from thesislib.models import dambreak
from thesislib.simulate import run_params

try:
    run = an2.load_ritter()
except results.MissingResultError:
    run = dambreak.run(dambreak.DamBreakParams.from_dict(run_params(config, "dambreak", "ritter")))
    print("results/ch02/dambreak/ritter.nc not found: computed here with the active configuration")
cmp = an2.ritter_comparison(run)
show(ch02.plot_ritter_dambreak(cmp))
info = run["info"]
print(f"{cmp['params']['nx']} cells, {info['nsteps']} steps (binding limits {info['binding']}); "
      f"volume change {info['final_volume'] - info['initial_volume']:.1e} m^2 of {info['initial_volume']:.4g} m^2")
pd.DataFrame({"t [s]": cmp["t"], "L1(h) / (h0 L)": cmp["l1_rel"]})

# %%
assert abs(info["final_volume"] - info["initial_volume"]) <= 1e-14 * info["initial_volume"]  # mass to round-off
assert info["outflow_volume"] == 0.0
assert np.all(cmp["l1_rel"] < 1.2e-3 * 400 / cmp["params"]["nx"])  # first order: 1.0e-3 h0 L on 400 cells

# %% [markdown]
# The $L^1$ error of $h$ is about $10^{-3}\,h_0 L$ on 400 cells and halves with
# each halving of $\Delta x$ (first order, the rate a limited second-order scheme
# reaches at the kinks of the rarefaction and at the dry front;
# `tests/models/test_dambreak.py` measures orders 1.05, 1.02, 1.01 on 100–800
# cells), and no volume is lost. The wet/dry threshold matters at the front: with
# the thesis's $h_{dry} = 10^{-5}$ m, $10^{-3} h_0$ here, cells thinner than it
# carry no momentum, and the error falls ever more slowly (measured:
# $1.5, 1.1, 0.96\times10^{-3}\,h_0 L$ on 400, 800, 1600 cells), which is why
# this run sets $h_{dry} = 10^{-8}$ m.
