r"""Chapter 4 beyond the thesis: the steady axisymmetric onset and the 2-D cone model (figures).

Registered through :mod:`thesislib.figures.ch04` (which imports this module):

* ``steady_onset``: (a) the steady onset radius r*(Q) where the steady Froude number reaches beta*
  (inviscid and viscous, :mod:`thesislib.analysis.ch04_steady`) with the flow-rule limit, against
  the time-dependent r_Fr_min and r_crit of the sweep and the two measured critical radii; (b) the
  steady Fr(r) at Q = 37 cm^3/s against the time-dependent profiles of run ``q37``;
* ``cone2d_fields``: thickness and speed of the 2-D run ``q37`` (:mod:`thesislib.analysis.ch04_cone2d`) on
  the developed cone and seen from above, at three times;
* ``cone2d_fingers``: the 2-D r_crit, finger number, width and spacing against Q with the axisymmetric
  theory (4.4)-(4.6) and the measurements;
* :func:`write_movie`: a GIF of one 2-D run (Snakemake rule ``cone2d_movie``).
"""

from __future__ import annotations

import math

import numpy as np

from ..analysis import CM3
from ..analysis import ch04 as an4
from ..analysis import ch04_cone2d as c2
from ..analysis import ch04_steady as st
from . import register
from .style import MM, new_figure, panel_label


def plot_steady_onset(df, q37: dict | None):
    fits = st.fits(df).set_index("quantity")
    meas = an4.measured_critical_radius()
    fig, (a, b) = new_figure(2, 1, width=3.4, height=2.9)
    Q = df["Q"].to_numpy() * CM3
    qq = np.linspace(min(Q.min(), 10.0), max(Q.max(), 37.0), 20)

    def fitline(label):
        return fits.loc[label, "slope [mm per cm3/s]"] * qq + fits.loc[label, "intercept [mm]"]

    a.plot(Q, df["r_crit"] * MM, "o", color="0.5", mec="k", ms=3.5, label="time-dependent $r_{crit}$ (front)")
    a.plot(Q, df["r_Fr_min"] * MM, "s", color="C0", ms=2.5, label=r"time-dependent $r$ of $Fr_{min}$")
    a.plot(Q, df["r_star_viscous"] * MM, "-", color="C3", lw=1.2, label=r"steady $r_*$ (viscous)")
    a.plot(Q, df["r_star_inviscid"] * MM, "--", color="k", lw=0.8, label=r"steady $r_*$ (inviscid)")
    a.plot(qq, fitline("flow-rule onset r_eq"), ":", color="C2", lw=1.0, label=r"flow rule $Fr = \beta_*$")
    a.plot(meas["volume_flux"] * CM3, meas["critical_radius"] * MM, "^", color="C2", mec="k", ms=6,
           label="experiment (quoted)")
    if len(df) >= 2:
        a.plot(qq, fitline("measured r_crit (2 points)"), color="C2", lw=0.6, alpha=0.6)
    a.set_xlabel(r"Q [cm$^3$/s]")
    a.set_ylabel("radius [mm]")
    a.legend(fontsize=6, loc="lower right")
    panel_label(a, "a")
    Qp = 37e-6
    pr = st.profiles(Qp)
    if q37 is not None:
        p = an4.params_of(q37)
        m = p.material
        cmap = __import__("matplotlib").colormaps["viridis"]
        nt = len(q37["t"])
        for k in range(nt):
            h = q37["h"][k].astype(float)
            F = np.where(h > p.h_front, an4.froude_profile(h, q37["hu"][k].astype(float), m, p.h_dry), np.nan)
            b.plot(q37["r"] * MM, F, color=cmap(k / max(nt - 1, 1)), lw=0.7,
                   label=f"t = {q37['t'][k]:g} s" if k in (0, nt - 1) else None)
    v, i = pr["viscous"], pr["inviscid"]
    b.plot(v.r * MM, v.Fr, color="C3", lw=1.4, label="steady, viscous")
    b.plot(i.r * MM, i.Fr, "--", color="k", lw=0.9, label="steady, inviscid")
    b.axhline(pr["beta_star"], color="k", lw=0.6, ls=":")
    b.axvline(v.r_star * MM, color="C3", lw=0.6, ls=":")
    b.text(v.r_star * MM, 0.11, f" $r_*$ = {v.r_star * MM:.0f} mm", color="C3", fontsize=7)
    b.set_yscale("log")
    b.set_ylim(0.1, 5)
    b.set_xlim(80, 520)
    b.set_xlabel("r [mm]")
    b.set_ylabel("Fr")
    b.legend(fontsize=6, loc="upper right")
    b.set_title(f"Q = {Qp * CM3:g} cm$^3$/s", fontsize=8)
    panel_label(b, "b")
    if len(df):
        fig.suptitle(f"time-dependent runs: nr = {int(df['nr'].iloc[0])} (dr = {df['dr'].iloc[0] * MM:.3g} mm)",
                     fontsize=8)
    return fig


@register("ch04", "steady_onset", inputs=lambda config: st.inputs(config) + an4.inputs_main(config),
          caption="Beyond the thesis (ch. 4 section 5): (a) the steady axisymmetric onset radius r*(Q), where the "
                  "steady Froude number first falls to beta* = 0.2 (inviscid and viscous, gate state 4.3), and its "
                  "flow-rule limit, against the time-dependent runs (front r_crit and the position of Fr_min at the "
                  "crossing) and the two quoted measurements; (b) the steady Fr(r) at Q = 37 cm^3/s over the "
                  "time-dependent profiles of run q37.")
def fig_steady_onset(config=None):
    q37 = an4.get_run(config, an4.MAIN_RUN) if an4.inputs_main(config) else None
    return plot_steady_onset(st.comparison(config), q37)


# ------------------------------------------------------------------ the 2-D developed cone
def _polar_axes(fig, spec, r_out):
    ax = fig.add_subplot(spec, projection="polar")
    ax.set_ylim(0, r_out * MM)
    ax.set_yticklabels([])
    ax.set_xticklabels([])
    ax.grid(False)
    return ax


def _frames(d, times):
    """Indices of the frames nearest to ``times`` (distinct)."""
    t = np.asarray(d["t"], float)
    return sorted({int(np.argmin(np.abs(t - x))) for x in times})


def plot_cone2d_fields(d: dict, n_times: int = 3):
    """Thickness and speed at several times on the developed cone (the pac-man domain: polar angle theta
    in [0, 2 pi cos zeta), the removed wedge blank) and seen from above as the camera sees it (azimuth
    phi = theta / cos zeta over the full turn, horizontal radius r cos zeta)."""
    import matplotlib.pyplot as plt

    from .style import RC

    p = c2.params_of(d)
    cz = math.cos(p.material.zeta)
    r = d["r"]
    dth = float(d["info"]["dtheta"])
    th_f = np.arange(p.ntheta + 1) * dth
    r_f = np.concatenate([[p.R_gate], r + 0.5 * p.dr])
    nt = len(d["t"])
    t_stop = c2.break_up(d)["t_stop"]
    want = np.linspace(d["t"][0], d["t"][-1], n_times)
    if math.isfinite(t_stop) and n_times >= 3:  # the first stop among the times shown
        want[n_times // 2] = t_stop
    ks = _frames(d, want) if nt else []
    with plt.rc_context(RC):
        fig = plt.figure(figsize=(2.6 * len(ks), 2.6 * 4), constrained_layout=True)
        gs = fig.add_gridspec(4, max(len(ks), 1))
        hmax = float(np.nanmax([np.max(d["h"][k]) for k in ks])) * MM if ks else 1.0
        smax = 1.0
        for k in ks:
            hk = d["h"][k].astype(float)
            wet = hk > p.h_front
            if wet.any():
                smax = max(smax, float(np.max(np.hypot(d["hu"][k][wet], d["hv"][k][wet]) / hk[wet])) * 1e3)
        for c, k in enumerate(ks):
            h = d["h"][k].astype(float)
            sp = np.hypot(d["hu"][k].astype(float), d["hv"][k].astype(float)) / np.where(h > p.h_dry, h, np.inf)
            hp = np.where(h > p.h_front, h * MM, np.nan)
            spp = np.where(h > p.h_front, sp * 1e3, np.nan)
            for row, (field, cmap, vmax, lab) in enumerate(((hp, "viridis", hmax, "h [mm]"),
                                                            (spp, "magma", smax, "|u| [mm/s]"))):
                ax = _polar_axes(fig, gs[row, c], p.r_outer)
                ax.set_thetamin(0)
                ax.set_thetamax(math.degrees(2 * math.pi * cz))
                m = ax.pcolormesh(th_f, r_f * MM, field, cmap=cmap, vmin=0, vmax=vmax, shading="flat", rasterized=True)
                ax.set_title(f"developed, t = {d['t'][k]:g} s", fontsize=7)
                if c == len(ks) - 1:
                    fig.colorbar(m, ax=ax, shrink=0.6, label=lab)
                axt = _polar_axes(fig, gs[row + 2, c], p.r_outer * cz)
                mt = axt.pcolormesh(th_f / cz, r_f * cz * MM, field, cmap=cmap, vmin=0, vmax=vmax, shading="flat",
                                    rasterized=True)
                axt.set_title(f"from above, t = {d['t'][k]:g} s", fontsize=7)
                if c == len(ks) - 1:
                    fig.colorbar(mt, ax=axt, shrink=0.6, label=lab)
        fig.suptitle(f"2-D cone, Q = {p.Q * CM3:g} cm$^3$/s, grid {p.nr} (dr = {p.dr * MM:.2g} mm) x "
                     f"{p.ntheta}; gate perturbation {p.perturbation:g} in {p.perturbation_modes} modes", fontsize=8)
    return fig


@register("ch04", "cone2d_fields", inputs=lambda config: c2.inputs_movie(config),
          caption="Beyond the thesis: the 2-D depth-averaged flow at Q = 37 cm^3/s on the developed cone (the "
                  "'pac-man' domain of fig. 4.6, polar angle over 2 pi cos zeta; rows 1-2: thickness, speed) and "
                  "seen from above as the camera sees it (rows 3-4), at three times; cells thinner than h_front "
                  "blank.")
def fig_cone2d_fields(config=None):
    return plot_cone2d_fields(c2.get_run(config, c2.MOVIE_RUN))


def plot_cone2d_fingers(df, sw, study=None, paper=None):
    """``df``: :func:`thesislib.analysis.ch04_cone2d.comparison`; ``sw``: the axisymmetric sweep (or None);
    ``study``: rows of :func:`thesislib.analysis.ch04_cone2d.study_rows` of one variant across Q (or None);
    ``paper``: rows of the paper config's runs on their own grid (:func:`~thesislib.analysis.ch04_cone2d.paper_rows`;
    open squares), or None."""
    meas = an4.measured_critical_radius()
    wmeas = float(an4.data.load("ch4_finger_width").table.iloc[0]["mean_finger_width"])
    fig, (a, b, c) = new_figure(3, 1, width=2.8, height=3.9)
    Q = df["Q"].to_numpy() * CM3
    if sw is not None and len(sw):
        a.plot(sw["Q"] * CM3, sw["r_crit"] * MM, "o", color="0.6", ms=3, label="axisymmetric $r_{crit}$")
        ok = np.isfinite(sw["n"].to_numpy(float))
        b.plot(sw["Q"][ok] * CM3, sw["n"][ok], "o", color="0.6", ms=3, label="(4.4)-(4.6), axisymmetric $r_{crit}$")
    a.plot(Q, df["r_crit_2d"] * MM, "s", color="C3", mec="k", ms=5, label="2-D: mean front at first stop")
    a.plot(Q, df["r_front_Fr_beta"] * MM, "x", color="C0", label=r"2-D: mean front at $Fr_{min} = \beta_*$")
    has_study = study is not None and len(study) > 0
    if has_study:
        Qs = study["Q"].to_numpy() * CM3
        lab_s = f"2-D, gate perturbation {study['perturbation'].iloc[0]:g} (study)"
        a.plot(Qs, study["r_crit_2d"] * MM, "D", color="C4", mec="k", ms=4, label=lab_s)
    has_paper = paper is not None and len(paper) > 0
    if has_paper:
        Qp = paper["Q"].to_numpy(float) * CM3
        lab_p = (f"2-D, {int(paper['nr'].iloc[0])} x {int(paper['ntheta'].iloc[0])}, "
                 f"{int(paper['modes'].iloc[0])} modes (config/paper.yaml)")
        a.plot(Qp, paper["r_crit_2d"].to_numpy(float) * MM, "s", mfc="none", mec="C3", ms=7, label=lab_p)
        if "r_Fr_beta_axi_grid" in paper:  # (absent from a summary written before it)
            a.plot(Qp, paper["r_Fr_beta_axi_grid"].to_numpy(float) * MM, "o", mfc="none", mec="C0", ms=4,
                   label=rf"axisymmetric on their radial grid ({int(paper['nr'].iloc[0])}): $Fr_{{min}} = \beta_*$")
    a.plot(meas["volume_flux"] * CM3, meas["critical_radius"] * MM, "^", color="C2", mec="k", ms=6,
           label="experiment (quoted)")
    a.set_xlabel(r"Q [cm$^3$/s]")
    a.set_ylabel(r"$r_{crit}$ [mm]")
    a.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    panel_label(a, "a")
    b.plot(Q, df["n_bottom"], "s", color="C3", mec="k", ms=5, label="2-D: fingers reaching the bottom")
    b.plot(Q, df["n_theory_2d"], "+", color="C3", ms=7, label="(4.4)-(4.6) with the 2-D $r_{crit}$")
    if has_study:
        b.plot(Qs, study["n_bottom"], "D", color="C4", mec="k", ms=4, label=lab_s)
    if has_paper:
        b.plot(Qp, paper["n_bottom"].to_numpy(float), "s", mfc="none", mec="C3", ms=7, label=lab_p)
    b.set_xlabel(r"Q [cm$^3$/s]")
    b.set_ylabel("number of fingers")
    b.text(0.03, 0.5, "measured numbers not\nquoted in the text", transform=b.transAxes, fontsize=6, ha="left",
           va="center")
    b.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    panel_label(b, "b")
    c.plot(Q, df["width_bottom"] * MM, "s", color="C3", mec="k", ms=5, label="2-D: flowing width")
    c.plot(Q, df["wet_width_bottom"] * MM, "o", color="C1", ms=4, label="2-D: width incl. levees")
    c.plot(Q, df["spacing_bottom"] * MM, "x", color="C0", label="2-D: spacing")
    if has_study:
        c.plot(Qs, study["width_bottom"] * MM, "D", color="C4", mec="k", ms=4, label=lab_s + ": flowing width")
    if has_paper:
        c.plot(Qp, paper["width_bottom"].to_numpy(float) * MM, "s", mfc="none", mec="C3", ms=7,
               label=lab_p + ": flowing width")
    c.axhline(wmeas * MM, color="C2", ls="--", label=f"measured mean width {wmeas * MM:g} mm")
    c.set_xlabel(r"Q [cm$^3$/s]")
    c.set_ylabel("at the bottom [mm]")
    c.set_yscale("log")  # from the measured 18 mm to the wet circumference (metres)
    c.set_xlim(a.get_xlim())
    c.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2))
    panel_label(c, "c")
    if len(df):
        fig.suptitle(f"2-D grid {int(df['nr'].iloc[0])} x {int(df['ntheta'].iloc[0])} (dr = "
                     f"{df['dr'].iloc[0] * MM:.2g} mm); fingers counted {c2.R_COUNT_FROM_RIM * MM:g} mm inside the rim",
                     fontsize=8)
    return fig


@register("ch04", "cone2d_fingers",
          inputs=lambda config: (c2.inputs(config) + an4.inputs_sweep(config) + c2.study_summary_inputs()
                                 + c2.paper_summary_inputs(config)),
          caption="Beyond the thesis: the 2-D runs against the axisymmetric theory and the experiments: (a) r_crit "
                  "(2-D: mean front when the first material stops, as measured), (b) the number of fingers reaching "
                  "the bottom against (4.4)-(4.6), (c) their width and spacing against the measured mean width; "
                  "diamonds: the study's runs with the 30 % gate perturbation (table ch04/cone2d_study); open "
                  "squares: the runs of config/paper.yaml on 508 x 768 cells with 96 gate modes, where committed "
                  "(reproduced/paper/ch04_cone2d_comparison.csv), with open circles in (a) where the axisymmetric "
                  "model on their radial grid and with their gate reaches Fr_min = beta*.")
def fig_cone2d_fingers(config=None):
    df = c2.comparison(config)
    try:
        sw = an4.sweep(config)
    except an4.results.MissingResultError:
        sw = None
    paper = c2.with_paper_rows(df, config, c2.load_paper_summary())
    paper = paper[paper["source"] != c2.PAPER_SOURCE]
    return plot_cone2d_fingers(df, sw, c2.study_flux_rows(config), paper)


def write_movie(result_path, out_path, fps: int = 4, provenance=None) -> None:
    """GIF of one run (thickness from above, every frame) with matplotlib's PillowWriter; ``provenance``
    (a :class:`thesislib.provenance.Record`) goes into the GIF comment."""
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    from .. import results

    from .style import RC

    d = results.load(result_path)
    p = c2.params_of(d)
    cz = math.cos(p.material.zeta)
    dth = float(d["info"]["dtheta"])
    th_f = np.arange(p.ntheta + 1) * dth / cz
    r_f = np.concatenate([[p.R_gate], d["r"] + 0.5 * p.dr]) * cz * MM
    hmax = float(np.max(d["h"])) * MM
    with plt.rc_context(RC):
        fig = plt.figure(figsize=(4, 4.2))
        ax = fig.add_subplot(projection="polar")
        ax.set_yticklabels([])
        ax.set_xticklabels([])
        ax.grid(False)
        h0 = d["h"][0].astype(float)
        mesh = ax.pcolormesh(th_f, r_f, np.where(h0 > p.h_front, h0 * MM, np.nan), cmap="viridis", vmin=0,
                             vmax=hmax, shading="flat")
        fig.colorbar(mesh, ax=ax, shrink=0.7, label="h [mm]")
        title = ax.set_title("")

        def draw(k):
            h = d["h"][k].astype(float)
            mesh.set_array(np.where(h > p.h_front, h * MM, np.nan).ravel())
            title.set_text(f"Q = {p.Q * CM3:g} cm$^3$/s, t = {d['t'][k]:g} s (from above)")
            return mesh, title

        anim = FuncAnimation(fig, draw, frames=len(d["t"]), blit=False)
        anim.save(str(out_path), writer=PillowWriter(fps=fps))
        plt.close(fig)
    if provenance is not None:
        from PIL import Image, ImageSequence

        with Image.open(out_path) as im:
            frames = [f.copy() for f in ImageSequence.Iterator(im)]
            info = dict(im.info)
        frames[0].save(out_path, save_all=True, append_images=frames[1:], duration=info.get("duration", 1000 // fps),
                       loop=info.get("loop", 0), comment=provenance.line().encode("utf-8"))
