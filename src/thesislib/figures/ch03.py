"""Chapter 3 figures (steady theory: figs 3.6-3.13, the kappa = 1e-3 check).

Every curve comes from :mod:`thesislib.channel` and :mod:`thesislib.friction`;
experimental values from :mod:`thesislib.data`.  Options are read from
``config["figures"]["ch03"]``: ``n_branch`` (points per H(Q_M) curve),
``n_profile`` (points of a velocity profile), ``nz`` (points through the depth),
``Q_max_sand`` / ``Q_max_glass`` [g/s] (right end of the flux axes).
"""

from __future__ import annotations

import math

import numpy as np

from .. import channel as ch
from .. import data
from .. import friction as fr
from .. import profiles
from ..analysis.ch03 import GLASS, SAND, fig3_10_data, kappa_check_rows
from ..analysis.ch03 import options as _opts
from ..materials import GLASS_MANGENEY2007, rad
from ..analysis.digitised import inputs as digitised_inputs
from . import register
from .digitised import overlay as overlay_digitised
from .style import CM, G_PER_S, GLASS_COLOUR, MM, SAND_COLOUR, new_figure, panel_label

LAMBDA = profiles.exponential_lambda(2.35)  # (A 3): u_s = 2.35 u  <->  lambda ~ 2.05
GLASS_FLUXES = (0.0037, 0.008, 0.0175, 0.038)  # figs 3.12(c), 3.13 [kg/s]
FIG9_FLUXES = (0.05, 0.10, 0.15, 0.20, 0.25)  # fig 3.9 [kg/s]


# ------------------------------------------------------------------ fig 3.6
@register("ch03", "fig3_6_friction",
          caption="(a) h_stop, h* and h_start against slope for sand and glass beads (table 3.1); (b) basal friction "
                  "mu_b against Fr at h = 8 mm, 32 deg (sand) and h = 3.2 mm, 25 deg (glass).")
def fig3_6(config=None):
    o = _opts(config)
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    for m, col, lab in ((SAND, SAND_COLOUR, "sand"), (GLASS, GLASS_COLOUR, "glass beads")):
        z = np.linspace(m.zeta1 + 1e-3, m.zeta2 - 1e-3, o["n_branch"])
        a.plot(np.degrees(z), fr.h_stop(m, z) * MM, color=col, label=f"{lab}: $h_{{stop}}$")
        a.plot(np.degrees(z), fr.h_star(m, z) * MM, color=col, ls="--", lw=1, label=r"$h_*=\Lambda h_{stop}$")
        zs = z[z > m.zeta3 + 1e-3]
        a.plot(np.degrees(zs), fr.h_start(m, zs) * MM, color=col, ls=":", lw=1, label=r"$h_{start}$")
        a.axvline(rad(m.zeta), color=col, lw=0.5, alpha=0.5)
    a.set_ylim(0, 20)
    a.set_xlabel(r"$\zeta$ [deg]")
    a.set_ylabel("thickness [mm]")
    a.legend(ncol=2, fontsize=6)
    a.text(0.98, 0.6, "experimental $h_{stop}$ points\nare not quoted in the text", transform=a.transAxes, ha="right",
           fontsize=6)
    panel_label(a, "a")
    Fr = np.linspace(0, 1.2, 1200)
    for m, h, col, lab in ((SAND, 0.008, SAND_COLOUR, "sand, 8 mm, 32°"),
                           (GLASS, 0.0032, GLASS_COLOUR, "glass, 3.2 mm, 25°")):
        b.plot(Fr, fr.mu_basal(h, Fr, m), color=col, label=lab)
        b.axhline(m.tan_zeta, color=col, lw=0.6, ls="--")
        b.plot([m.beta_star], [fr.mu_basal(h, m.beta_star, m)], "o", color=col, ms=3)
    b.set_xlabel("Fr")
    b.set_ylabel(r"$\mu_b$")
    b.legend()
    panel_label(b, "b")
    return fig


# ------------------------------------------------------------------ fig 3.7
def _section_axes(ax, sec, vmax, cmap="viridis"):
    Y, Z = np.meshgrid(sec["y"] * CM, sec["z"] * MM)
    pc = ax.pcolormesh(Y, Z, np.ma.masked_invalid(sec["u"]), shading="gouraud", vmin=0, vmax=vmax, cmap=cmap,
                       rasterized=True)
    ax.plot(sec["y"] * CM, sec["h"] * MM, "k-", lw=0.8)
    ax.set_xlabel("y [cm]")
    ax.set_ylabel("z [mm]")
    return pc


@register("ch03", "fig3_7_inviscid",
          caption="Inviscid channels of glass beads at 25 deg, Q_M = 12 g/s: u(y, z) (exponential profile, "
                  "lambda = 2.05) for H = h*, (h* + h_start)/2, h_start with minimal levees, and the widths W(H), "
                  "W_total(H).")
def fig3_7(config=None):
    o = _opts(config)
    Q = 0.012
    hs, hst = fr.h_star(GLASS), fr.h_start(GLASS)
    Hs = (hs, 0.5 * (hs + hst), hst)
    chans = [ch.inviscid_channel(GLASS, Q, H) for H in Hs]
    secs = [ch.inviscid_section(GLASS, c, nz=o["nz"], lam=LAMBDA) for c in chans]
    vmax = max(np.nanmax(s["u"]) for s in secs)
    fig, axes = new_figure(1, 4, width=6.4, height=1.6)
    for k, (ax, c, s) in enumerate(zip(axes[:3], chans, secs)):
        pc = _section_axes(ax, s, vmax)
        ax.set_xlim(-15, 15)
        ax.set_title(f"H = {c.H * MM:.3f} mm: W = {c.W * CM:.2f} cm, $W_{{total}}$ = {c.W_total * CM:.2f} cm",
                     fontsize=7)
        panel_label(ax, "abc"[k])
    fig.colorbar(pc, ax=axes[:3], label="u [m/s]", shrink=0.8)
    H = np.linspace(hs, hst, o["n_branch"])
    cs = [ch.inviscid_channel(GLASS, Q, h) for h in H]
    ax = axes[3]
    ax.plot(H * MM, [c.W * CM for c in cs], color=GLASS_COLOUR, label="W (3.11)")
    ax.plot(H * MM, [c.W_total * CM for c in cs], "k-.", label=r"$W_{total}$ (B 4)")
    ax.set_xlabel("H [mm]")
    ax.set_ylabel("width [cm]")
    ax.legend()
    panel_label(ax, "d")
    return fig


# ------------------------------------------------------------------ fig 3.8
def _fig8_fluxes(mat):
    Qmin = ch.Q_min(mat)
    return [Qmin * f for f in (1.15, 1.6, 2.5, 5.0)]


@register("ch03", "fig3_8_phase_plane",
          caption="Sand, 32 deg: (a) closed orbits in the phase plane (u, du/dy) with transition (yellow), inflection "
                  "(green) and centre-line (red) points, the saddle (light blue), and the limiting orbits at H_min "
                  "(homoclinic, green dashed) and H_max (black dashed); (b) the same solutions across the channel.")
def fig3_8(config=None):
    o = _opts(config)
    mat = SAND
    Hmin, Hmax = ch.existence_range(mat)
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    cols = ["tab:purple", "tab:blue", "tab:cyan", "tab:olive"]
    for Q, col in zip(_fig8_fluxes(mat)[::-1], cols):
        s = ch.steady_channel(mat, Q, n=o["n_profile"])
        a.plot(s.u, s.du_dy, color=col, lw=1, label=f"H = {s.H * MM:.3f} mm ($Q_M$ = {Q * G_PER_S:.1f} g/s)")
        b.plot(s.y * CM, s.u, color=col, lw=1)
        pt = s.du_dy_transition
        a.plot([s.u_transition] * 2, [pt, -pt], "o", color="gold", ms=3, zorder=5)
        co = s.coefficients
        a.plot([co.b / co.a] * 2, [co.b / math.sqrt(co.a), -co.b / math.sqrt(co.a)], "o", color="green", ms=3, zorder=5)
        a.plot([s.u_centre], [0], "o", color="red", ms=3, zorder=5)
        yt = s.transition_points
        b.plot([yt[0] * CM, yt[1] * CM], [yt[2]] * 2, "o", color="gold", ms=3)
    for H, sty, lab in ((Hmin, "g--", "$H_{min}$ (homoclinic)"), (Hmax, "k--", "$H_{max}$")):
        orb = ch.phase_orbit(mat, H, n=o["n_profile"])
        a.plot(orb["u"], orb["p"], sty, lw=0.9, label=f"{lab} = {H * MM:.3f} mm")
        a.plot(orb["u"], -orb["p"], sty, lw=0.9)
        if H == Hmax:  # u_centre = u_transition on the H_max orbit
            a.plot([orb["u_transition"]], [0], "o", color="gold", mec="k", ms=4, zorder=6)
    usm = float(fr.u_steady(mat, Hmin))
    a.plot([usm], [0], "o", color="lightblue", mec="k", ms=4, zorder=6)
    a.axvline(usm, color="tab:blue", ls=":", lw=0.8)
    a.set_xlabel(r"$\bar u$ [m/s]")
    a.set_ylabel(r"$d\bar u/dy$ [1/s]")
    a.legend(fontsize=5.5, loc="lower left")
    panel_label(a, "a")
    b.axhline(usm, color="tab:blue", ls=":", lw=0.8, label=r"$\bar u_{steady}(H_{min})$")
    b.set_xlabel("y [cm]")
    b.set_ylabel(r"$\bar u$ [m/s]")
    b.legend(fontsize=6)
    panel_label(b, "b")
    return fig


# ------------------------------------------------------------------ fig 3.9
@register("ch03", "fig3_9_boundary_layers",
          caption="Sand, Q_M = 50-250 g/s: (a) phase plane with centre and saddle (inset near the saddle), (b) "
                  "profiles across the channel, (c) profiles against the levee-centred yhat with the inner (pink, "
                  "3.27) and outer (green, 3.28) boundary-layer widths, (d) forces over rho g H sin(zeta) at 150 g/s.")
def fig3_9(config=None):
    o = _opts(config)
    mat = SAND
    sols = [ch.steady_channel(mat, Q, n=o["n_profile"]) for Q in FIG9_FLUXES]
    fig, axes = new_figure(2, 2, width=3.4, height=2.6)
    a, b, c, d = axes.ravel()
    cmap = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    ins = a.inset_axes([0.55, 0.08, 0.4, 0.35])
    for s, col in zip(sols, cmap):
        lab = f"{s.QM * G_PER_S:.0f} g/s"
        a.plot(s.u, s.du_dy, color=col, lw=0.9, label=lab)
        ins.plot(s.u, s.du_dy, color=col, lw=0.9)
        b.plot(s.y * CM, s.u, color=col, lw=0.9, label=lab)
        c.plot(s.yhat * CM, s.u, color=col, lw=0.9)
    s = sols[-1]
    co = s.coefficients
    a.plot([co.b / co.a], [0], "o", color="tab:blue", ms=4)
    a.plot([s.u_steady], [0], "o", mfc="white", mec="tab:blue", ms=4)
    ins.plot([s.u_steady], [0], "o", mfc="white", mec="tab:blue", ms=4)
    ins.set_xlim(s.u_steady * 0.97, s.u_steady * 1.003)
    ins.set_ylim(-0.15, 0.15)
    ins.tick_params(labelsize=5)
    ins.set_xticks([round(s.u_steady * 0.98, 4), round(s.u_steady, 4)])
    a.set_xlabel(r"$\bar u$ [m/s]")
    a.set_ylabel(r"$d\bar u/dy$ [1/s]")
    a.legend(fontsize=6, loc="upper center")
    panel_label(a, "a")
    b.set_xlabel("y [cm]")
    b.set_ylabel(r"$\bar u$ [m/s]")
    panel_label(b, "b")
    Wi, Wo = s.W_inner, s.W_outer
    c.axvspan(0, Wi * CM, color="pink", alpha=0.6, label=r"$W_{inner}$ (3.27)")
    c.axvspan(Wi * CM, (Wi + Wo) * CM, color="lightgreen", alpha=0.6, label=r"$W_{outer}$ (3.28)")
    c.set_xlim(0, 8)
    c.set_xlabel(r"$\hat y$ [cm]")
    c.set_ylabel(r"$\bar u$ [m/s]")
    c.legend(fontsize=6)
    panel_label(c, "c")
    # (d) force balance at 150 g/s: gravity + friction against the viscous force, both / (rho g H sin zeta)
    s = sols[2]
    H = s.H
    Fr = s.u / math.sqrt(mat.g * H * math.cos(mat.zeta))
    net = (mat.tan_zeta - np.asarray(fr.mu_basal(H, Fr, mat))) / mat.tan_zeta
    upp = np.gradient(s.du_dy, s.y)  # numerical second derivative of the returned profile
    visc = fr.nu(mat) * math.sqrt(H) * upp / (2 * mat.g * math.sin(mat.zeta))
    half = s.yhat <= s.W / 2
    d.plot(s.yhat[half] * CM, net[half], color="magenta", label="gravity + friction")
    d.plot(s.yhat[half] * CM, visc[half], color="tab:blue", label="viscous")
    ms = (mat.tan_zeta - float(fr.mu_start(H, mat))) / mat.tan_zeta
    d.axhline(ms, color="k", ls="-.", lw=0.8, label="max static friction")
    d.axhline(0, color="grey", lw=0.5)
    d.plot([s.yhat[np.argmin(np.abs(s.u[half] - co.b / co.a))] * CM], [0], "o", color="green", ms=3)
    d.set_xlim(0, s.W / 2 * CM)
    d.set_xlabel(r"$\hat y$ [cm]")
    d.set_ylabel(r"force / $\rho g H \sin\zeta$")
    d.legend(fontsize=6)
    panel_label(d, "d")
    return fig


# ------------------------------------------------------------------ fig 3.10


def _HW_axes(ax_H, ax_W, mat, col, config):
    d = fig3_10_data(config, mat)
    dy, it = d["dynamic"], d["intermediate"]
    ax_H.plot(dy["QM"] * G_PER_S, dy["H"] * MM, color="tab:blue", label="dynamic + intermediate")
    ax_H.plot(it["QM"] * G_PER_S, it["H"] * MM, "r--", label="intermediate only")
    ax_H.axhline(fr.h_star(mat) * MM, color="grey", ls=":", lw=0.8)
    ax_H.text(dy["QM"][-1] * G_PER_S, fr.h_star(mat) * MM, "$h_*$", va="bottom", ha="right", fontsize=7)
    ax_H.axhline(fr.h_stop(mat) * MM, color="grey", ls="-.", lw=0.8)
    ax_H.text(dy["QM"][-1] * G_PER_S, fr.h_stop(mat) * MM, "$h_{stop}$", va="bottom", ha="right", fontsize=7)
    Qmin = ch.Q_min(mat)
    ax_H.axvline(Qmin * G_PER_S, color="k", lw=0.5, ls="--")
    ax_H.set_xlabel(r"$Q_M$ [g/s]")
    ax_H.set_ylabel("H [mm]")
    ax_W.plot(dy["QM"] * G_PER_S, dy["W"] * CM, color="tab:blue", label="W")
    ax_W.plot(it["QM"] * G_PER_S, it["W"] * CM, "r--")
    ax_W.set_xlabel(r"$Q_M$ [g/s]")
    ax_W.set_ylabel("W [cm]")
    return d


@register("ch03", "fig3_10_sand_thickness_width", inputs=digitised_inputs("fig3_10_sand_thickness_width"),
          caption="Sand, 32 deg: (a) thickness H and (b) channel width W against Q_M; blue: dynamic core present, red "
                  "dashed: intermediate only; magenta dashed: approximate width (3.29); band: Takagi et al. (2011) "
                  "H = 8.3 +- 0.4 mm (their W(Q_M) points are not quoted in the text).")
def fig3_10(config=None):
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    d = _HW_axes(a, b, SAND, SAND_COLOUR, config)
    tk = data.load("ch3_takagi2011_thickness")
    H0, dH = float(tk.column("max_thickness")[0]), float(tk.uncertainty("max_thickness")[0])
    a.axhspan((H0 - dH) * MM, (H0 + dH) * MM, color="grey", alpha=0.25, label="Takagi et al. (2011)")
    a.axhline(H0 * MM, color="grey", lw=0.8)
    a.set_ylim(4, 17)
    a.legend(fontsize=6)
    panel_label(a, "a")
    dy = d["dynamic"]
    b.plot(dy["QM"] * G_PER_S, dy["W_approx"] * CM, "m--", label="approximation (3.29)")
    b.legend(fontsize=6)
    panel_label(b, "b")
    overlay_digitised((a, b), "fig3_10_sand_thickness_width")  # data/digitised/<figure>.csv, when present
    return fig


# ------------------------------------------------------------------ fig 3.11
@register("ch03", "fig3_11_surface_velocity",
          caption="Sand: (a) maximum depth-averaged velocity (blue) and maximum surface velocity u_s = 2.35 u (green) "
                  "against Q_M; (b) surface velocity across the channel at 50 g/s (Takagi et al.'s PIV data are not "
                  "quoted in the text).")
def fig3_11(config=None):
    o = _opts(config)
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.8)
    dy = ch.dynamic_branch(SAND, o["Q_max_sand"] / G_PER_S, n=int(o["n_branch"]))
    a.plot(dy["QM"] * G_PER_S, dy["u_centre"], color="tab:blue", label=r"max $\bar u$")
    a.plot(dy["QM"] * G_PER_S, 2.35 * dy["u_centre"], color="tab:green", label=r"$u_s = 2.35\,\bar u$")
    a.set_xlabel(r"$Q_M$ [g/s]")
    a.set_ylabel("velocity [m/s]")
    a.set_ylim(0, None)
    a.legend(fontsize=6)
    panel_label(a, "a")
    s = ch.steady_channel(SAND, 0.05, n=o["n_profile"])
    b.plot(s.y * CM, s.surface_velocity(2.35), color="tab:green", label=r"$u_s = 2.35\,\bar u$, 50 g/s")
    b.plot(s.y * CM, s.u, color="tab:blue", lw=0.8, label=r"$\bar u$")
    b.set_xlabel("y [cm]")
    b.set_ylabel("velocity [m/s]")
    b.legend(fontsize=6)
    panel_label(b, "b")
    return fig


# ------------------------------------------------------------------ fig 3.12
@register("ch03", "fig3_12_glass", inputs=digitised_inputs("fig3_12_glass"),
          caption="Glass beads, 25 deg: (a) H(Q_M) with Felix & Thomas's (2004) thicknesses at 8 and 17.5 g/s, (b) W "
                  "(solid) and W_total with minimal levees (dot-dash), (c) whole cross-section thickness profiles "
                  "with minimal levees at 3.7, 8.0, 17.5, 38 g/s (the measured laser profiles are not quoted in the "
                  "text).")
def fig3_12(config=None):
    o = _opts(config)
    fig, (a, b, c) = new_figure(3, 1, width=3.0, height=2.6)
    d = _HW_axes(a, b, GLASS, GLASS_COLOUR, config)
    ft = data.load("ch3_felix_thomas2004_thickness")
    a.plot(ft.column("mass_flux") * G_PER_S, ft.column("thickness") * MM, "ks", ms=4, label="Félix & Thomas (2004)")
    a.set_ylim(2.0, 3.7)
    a.legend(fontsize=6)
    panel_label(a, "a")
    dy = d["dynamic"]
    Wlev = np.array([ch.minimal_levee(GLASS, h, n=2).width for h in dy["H"]])
    b.plot(dy["QM"] * G_PER_S, (dy["W"] + 2 * Wlev) * CM, "k-.", label=r"$W_{total}$")
    b.legend(fontsize=6)
    b.text(0.98, 0.05, "measured $W_{total}$ points\nnot quoted in the text", transform=b.transAxes, ha="right",
           fontsize=6)
    panel_label(b, "b")
    for Q in GLASS_FLUXES:
        s = ch.steady_channel(GLASS, Q, n=o["n_profile"])
        sec = ch.velocity_section(s, nz=2, lam=LAMBDA)
        c.plot(sec["y"] * CM, sec["h"] * MM, label=f"{Q * G_PER_S:g} g/s")
    c.set_xlabel("y [cm]")
    c.set_ylabel("h [mm]")
    c.legend(fontsize=6)
    panel_label(c, "c")
    overlay_digitised((a, b), "fig3_12_glass")  # data/digitised/<figure>.csv, when present
    return fig


# ------------------------------------------------------------------ fig 3.13
@register("ch03", "fig3_13_glass_velocity",
          caption="Glass beads, 25 deg: reconstructed downslope velocity u(y, z) (exponential profile, lambda = 2.05) "
                  "with minimal levees at Q_M = 3.7, 8.0, 17.5, 38 g/s.")
def fig3_13(config=None):
    o = _opts(config)
    sols = [ch.steady_channel(GLASS, Q, n=o["n_profile"]) for Q in GLASS_FLUXES]
    secs = [ch.velocity_section(s, nz=o["nz"], lam=LAMBDA) for s in sols]
    vmax = max(np.nanmax(s["u"]) for s in secs)
    wmax = max(s["W_total"] for s in secs) / 2 * CM
    fig, axes = new_figure(1, 4, width=6.4, height=1.25)
    for ax, s, sec in zip(axes, sols, secs):
        pc = _section_axes(ax, sec, vmax, cmap="viridis")
        ax.set_xlim(-wmax, wmax)
        ax.set_title(f"$Q_M$ = {s.QM * G_PER_S:g} g/s", fontsize=7)
    fig.colorbar(pc, ax=axes, label="u [m/s]", shrink=0.8)
    return fig


# ------------------------------------------------------------------ kappa check


@register("ch03", "fig3_kappa_check",
          caption="Existence range [H_min, H_max] relative to h* against the intermediate-friction power kappa: for "
                  "kappa = 1e-3 (Pouliquen & Forterre 2002) both collapse onto h* (sections 3.5.1, 4.5).")
def fig_kappa(config=None):
    k = np.logspace(-3, 0, 25)
    df = kappa_check_rows(tuple(k))
    fig, ax = new_figure(1, 1, width=3.6, height=2.8)
    for m, col in ((SAND, SAND_COLOUR), (GLASS, GLASS_COLOUR), (GLASS_MANGENEY2007, "tab:grey")):
        sub = df[df["material"] == m.name]
        ax.plot(sub["kappa [-]"], sub["H_min/h* - 1 [%]"], color=col, label=f"{m.name}: $H_{{min}}$")
        ax.plot(sub["kappa [-]"], sub["H_max/h* - 1 [%]"], color=col, ls="--", label="$H_{max}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(0.1, color="k", lw=0.5, ls=":")
    ax.set_xlabel(r"$\kappa$")
    ax.set_ylabel(r"$H/h_* - 1$ [%]")
    ax.legend(fontsize=5)
    return fig


# ------------------------------------------------------------------ derived table


# ------------------------------------------------------------------ red sand (figs 3.1-3.4): data only
@register("ch03", "fig3_4_red_sand_widths",
          caption="Red sand at 34 deg (figs 3.1-3.4): measured channel width W and total width W_total against Q_M. "
                  "The thesis gives no friction parameters for the red sand, so no model curve is drawn.")
def fig_red_sand(config=None):
    ds = data.load("ch3_red_sand_channels")
    Q = ds.column("mass_flux") * G_PER_S
    fig, ax = new_figure(1, 1, width=3.4, height=2.6)
    ax.errorbar(Q, ds.column("channel_width") * CM, xerr=ds.uncertainty("mass_flux") * G_PER_S,
                yerr=ds.uncertainty("channel_width") * CM, fmt="o", color="firebrick", label="W (figs 3.1-3.4)")
    ok = np.isfinite(ds.column("total_width"))
    ax.errorbar(Q[ok], ds.column("total_width")[ok] * CM, yerr=ds.uncertainty("total_width")[ok] * CM, fmt="s",
                mfc="white", color="firebrick", label=r"$W_{total}$ (figs 3.1-3.3)")
    for q, w, lab in zip(Q, ds.column("channel_width") * CM, ds.table["figure"]):
        ax.annotate(str(lab), (q, w), textcoords="offset points", xytext=(4, -8), fontsize=6)
    ax.set_xlim(0, 30)
    ax.set_ylim(0, 7)
    ax.set_xlabel(r"$Q_M$ [g/s]")
    ax.set_ylabel("width [cm]")
    ax.text(0.03, 0.97, "no friction parameters given for\nthe red sand: no model curve", transform=ax.transAxes,
            va="top", fontsize=6)
    ax.legend(fontsize=6, loc="lower right")
    return fig
