r"""Chapter 4 beyond the thesis: the steady axisymmetric onset and the 2-D cone model (figures).

Registered through :mod:`thesislib.figures.ch04` (which imports this module):

* ``steady_onset``: (a) the steady onset radius r*(Q) where the steady Froude number reaches beta*
  (inviscid and viscous, :mod:`thesislib.analysis.ch04_steady`) with the flow-rule limit, against
  the time-dependent r_Fr_min and r_crit of the sweep and the two measured critical radii; (b) the
  steady Fr(r) at Q = 37 cm^3/s against the time-dependent profiles of run ``q37``.
"""

from __future__ import annotations

import numpy as np

from ..analysis import CM3
from ..analysis import ch04 as an4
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
