"""Chapter 2 illustrations, figures 2.a-2.f of this repository (chapter 2 of the thesis, the governing
equations, has no numbered figures of these curves; the letters are this repository's numbering).

Every curve is computed by :mod:`thesislib.friction` and :mod:`thesislib.profiles`; the
verification figure ``fig2_ritter_dambreak`` plots the run ``results/ch02/dambreak/ritter.nc``
through :mod:`thesislib.analysis.ch02`.
"""

from __future__ import annotations

import numpy as np

from .. import friction as fr
from .. import profiles as pr
from ..analysis import ch02 as an2
from ..materials import GLASS_FELIX2004, SAND_TAKAGI2011, deg, rad
from . import register
from .style import GLASS_COLOUR, MM, SAND_COLOUR, new_figure, panel_label

# Jop, Forterre & Pouliquen (2005, 2006) glass-bead values of the mu(I) law
# (mu_s = tan 20.9 deg, mu_2 = tan 32.76 deg, I0 = 0.279): an illustration of
# (1.2.2), whose constants the thesis does not tabulate.
JOP_MU1 = float(np.tan(np.radians(20.9)))
JOP_MU2 = float(np.tan(np.radians(32.76)))
JOP_I0 = 0.279

MATERIALS = ((SAND_TAKAGI2011, SAND_COLOUR, "sand"), (GLASS_FELIX2004, GLASS_COLOUR, "glass beads"))


def _n(config, default=400) -> int:
    return int(((config or {}).get("figures", {}).get("ch02", {}) or {}).get("n_points", default))


@register("ch02", "fig2a_mu_of_I", "The mu(I) friction law (1.2.2) with the glass-bead constants of Jop et al. (2005).")
def fig2a_mu_of_I(config=None):
    n = _n(config)
    I = np.logspace(-4, 1.5, n)
    fig, ax = new_figure()
    ax.semilogx(I, fr.mu_of_I(I, JOP_MU1, JOP_MU2, JOP_I0), color="k")
    ax.axhline(JOP_MU1, ls=":", color="0.4")
    ax.axhline(JOP_MU2, ls=":", color="0.4")
    ax.text(I[0] * 1.5, JOP_MU1 + 0.005, r"$\mu_1$", va="bottom")
    ax.text(I[0] * 1.5, JOP_MU2 - 0.005, r"$\mu_2$", va="top")
    ax.axvline(JOP_I0, ls="--", color="0.6", lw=0.8)
    ax.text(JOP_I0 * 1.1, 0.5 * (JOP_MU1 + JOP_MU2), r"$I_0$")
    ax.set_xlabel("inertial number $I$")
    ax.set_ylabel(r"friction coefficient $\mu(I)$")
    ax.set_title(r"$\mu(I)=\mu_1+(\mu_2-\mu_1)/(1+I_0/I)$", fontsize=9)
    return fig


@register("ch02", "fig2b_velocity_profiles",
          "Through-depth velocity profiles u/u_bar: Bagnold (2.1.36), exponential (A 2) with lambda = 2.05, and "
          "linear with shear parameter A (ch. 5, 3.5).")
def fig2b_velocity_profiles(config=None):
    n = _n(config)
    z = np.linspace(0.0, 1.0, n)
    fig, ax = new_figure(width=5.2)
    ax.plot(pr.bagnold(z), z, color="k", label="Bagnold")
    lam = 2.05
    ax.plot(pr.exponential(z, lam), z, color="tab:purple", label=rf"exponential, $\lambda$ = {lam}")
    for A, ls, c in ((0.0, ":", "tab:olive"), (0.5, "-.", "tab:green"), (6 / 7, "--", "tab:cyan"),
                     (1.0, "--", "tab:blue")):
        lab = "6/7" if abs(A - 6 / 7) < 1e-12 else f"{A:g}"
        ax.plot(pr.linear(z, A), z, color=c, ls=ls, label=f"linear, A = {lab}")
    ax.set_xlabel(r"$u/\bar u$")
    ax.set_ylabel("$z/h$")
    ax.set_xlim(0, 2.5)
    ax.set_ylim(0, 1)
    ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), frameon=False)
    return fig


@register("ch02", "fig2c_friction_law",
          "The non-monotonic friction law mu_b(h, Fr) (ch. 3 eqs 2.7-2.12) for sand (32 deg) and glass beads "
          "(25 deg): static (Fr = 0), intermediate (grey, 0 < Fr < beta*) and dynamic regimes, at h = h*, 8 mm / "
          "3.2 mm (the experiments' thicknesses) and 2 h*.")
def fig2c_friction_law(config=None):
    n = _n(config)
    fig, axes = new_figure(ncols=2, width=3.4, height=3.1)
    for ax, (mat, colour, label), h_exp, lab in zip(axes, MATERIALS, (8e-3, 3.2e-3), "ab"):
        Fr = np.linspace(0.0, 3.0 * mat.beta_star + 0.5, n)
        Fr = np.unique(np.concatenate([Fr, [mat.beta_star]]))
        hs = fr.h_star(mat)
        for h, ls in ((hs, ":"), (h_exp, "-"), (2 * hs, "--")):
            ax.plot(Fr, fr.mu_basal(h, Fr, mat), color=colour, ls=ls, label=f"h = {h * MM:.2f} mm")
        ax.axvline(mat.beta_star, color="0.5", lw=0.8)
        ax.axhline(np.tan(mat.zeta), color="0.5", lw=0.8, ls="-.")
        ax.text(mat.beta_star, ax.get_ylim()[1], r" $\beta_*$", va="top")
        ax.text(0.98 * Fr[-1], np.tan(mat.zeta), r"$\tan\zeta$", ha="right", va="bottom")
        ax.axvspan(0, mat.beta_star, color="0.92", zorder=-1)
        ax.set_xlabel("Froude number $Fr$")
        ax.set_ylabel(r"$\mu_b(h, Fr)$")
        ax.set_title(f"{label}, $\\zeta$ = {rad(mat.zeta):g}$^\\circ$", fontsize=9)
        ax.legend(frameon=False, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3, fontsize=7)
        panel_label(ax, lab)
    return fig


@register("ch02", "fig2d_hstop_hstart",
          "h_stop(zeta) (2.1.62), h*(zeta) = Lambda h_stop and h_start(zeta) (2.1.63) for sand and glass beads.")
def fig2d_hstop_hstart(config=None):
    n = _n(config)
    fig, ax = new_figure(width=3.8)
    for mat, colour, label in MATERIALS:
        eps = 1e-4
        zeta = np.linspace(mat.zeta1 + eps, mat.zeta2 - eps, n)
        ax.plot(np.degrees(zeta), fr.h_stop(mat, zeta) * MM, color=colour, label=f"{label}: $h_{{stop}}$")
        ax.plot(np.degrees(zeta), fr.h_star(mat, zeta) * MM, color=colour, ls=":", label=f"{label}: $h_*$")
        zs = zeta[zeta > mat.zeta3 + deg(0.05)]
        ax.plot(np.degrees(zs), fr.h_start(mat, zs) * MM, color=colour, ls="--", label=f"{label}: $h_{{start}}$")
        ax.plot([rad(mat.zeta)], [fr.h_stop(mat) * MM], "o", color=colour, ms=3)
    ax.set_ylim(0, 30)
    ax.set_xlabel(r"slope angle $\zeta$ (deg)")
    ax.set_ylabel("thickness (mm)")
    ax.legend(frameon=False, fontsize=7, ncol=2)
    return fig


@register("ch02", "fig2e_nu",
          "The viscosity coefficient nu(zeta) (2.1.61): positive on (zeta1, zeta2), negative outside, where the "
          "viscous model does not hold.")
def fig2e_nu(config=None):
    n = _n(config)
    fig, axes = new_figure(ncols=2, width=3.3)
    for ax, (mat, colour, label), lab in zip(axes, MATERIALS, "ab"):
        inside = np.linspace(mat.zeta1 + 1e-3, mat.zeta2, n)
        lo = np.linspace(mat.zeta1 - deg(3.0), mat.zeta1 - deg(0.4), n // 4)
        hi = np.linspace(mat.zeta2, mat.zeta2 + deg(3.0), n // 4)
        ax.plot(np.degrees(inside), fr.nu(mat, inside, check=False), color=colour,
                label=r"$\nu$ on $(\zeta_1,\zeta_2)$")
        for part in (lo, hi):
            ax.plot(np.degrees(part), fr.nu(mat, part, check=False), color=colour, ls="--")
        ax.axhline(0, color="k", lw=0.6)
        for z, name in ((mat.zeta1, r"$\zeta_1$"), (mat.zeta2, r"$\zeta_2$")):
            ax.axvline(rad(z), color="0.5", lw=0.8, ls=":")
            ax.text(rad(z), 0.2, name, ha="center", va="bottom")
        ax.plot([rad(mat.zeta)], [fr.nu(mat)], "o", color=colour, ms=3)
        ax.set_yscale("symlog", linthresh=1e-4)
        ax.set_ylim(-1.0, 1.0)
        ax.set_xlabel(r"$\zeta$ (deg)")
        ax.set_ylabel(r"$\nu$ (m$^{3/2}$ s$^{-1}$)")
        ax.set_title(label, fontsize=9)
        panel_label(ax, lab)
    return fig


@register("ch02", "fig2f_segregation_flux",
          "Segregation flux G(phi) (2.3.13): quadratic A phi (1 - phi) for several A against the Bagnold flux; "
          "A = 6/7 is the least-squares linear fit to Bagnold.")
def fig2f_segregation_flux(config=None):
    n = _n(config)
    phi = np.linspace(0.0, 1.0, n)
    fig, ax = new_figure(width=3.6)
    ax.plot(phi, pr.G_bagnold(phi), color="k", label="Bagnold")
    for A, ls in ((6 / 7, "--"), (0.5, ":"), (1.0, "-.")):
        lab = "6/7" if abs(A - 6 / 7) < 1e-12 else f"{A:g}"
        ax.plot(phi, pr.G_quadratic(phi, A), color="tab:green", ls=ls, label=f"quadratic, A = {lab}")
    ax.set_xlabel(r"small-particle concentration $\bar\phi$")
    ax.set_ylabel(r"$G(\bar\phi)$")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, None)
    ax.legend(frameon=False)
    return fig


# ------------------------------------------------------------------ verification: Ritter's dam break
def plot_ritter_dambreak(cmp: dict):
    """h(x) of a dam-break run (:func:`thesislib.analysis.ch02.ritter_comparison`) against Ritter's solution."""
    p = cmp["params"]
    fig, ax = new_figure(width=3.6)
    for k, t in enumerate(cmp["t"]):
        c = f"C{k}"
        ax.plot(cmp["x"], cmp["h"][k] * MM, color=c, lw=1.2, label=f"t = {t:g} s, L1 = {cmp['l1_rel'][k]:.1e} h0 L")
        ax.plot(cmp["x"], cmp["h_exact"][k] * MM, color="k", lw=0.7, ls="--")
    ax.axvline(p["x_dam"], color="0.6", lw=0.6, ls=":")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("h (mm)")
    ax.set_xlim(0, p["L"])
    ax.set_ylim(0, None)
    ax.set_title(f"KT1D, {p['nx']} cells, h_dry = {p['h_dry']:g} m; dashed: Ritter (1892)", fontsize=7)
    ax.legend(frameon=False, fontsize=6)
    return fig


@register("ch02", "fig2_ritter_dambreak",
          "Verification of the shared solver: the frictionless dam break (2.1.58)-(2.1.59) with zeta = 0, mu = 0, "
          "nu = 0 (run ch02/dambreak/ritter) against Ritter's (1892) solution (dashed), with the L1 error of h.",
          inputs=an2.inputs)
def fig2_ritter_dambreak(config=None):
    return plot_ritter_dambreak(an2.ritter_comparison(an2.load_ritter()))
