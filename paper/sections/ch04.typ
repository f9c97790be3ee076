#import "/paper/lib.typ": *

= Granular fingering on a cone (thesis chapter 4) <sec-ch04>

== What the thesis claims
A monodisperse flow of 200–250 µm glass beads fed at a constant volume flux $Q$ onto a rough
cone of slope $zeta = 28.6°$ thins and slows as it spreads; at a critical radius $r_"crit"$
parts of the front stop and the front splits into fingers, each of which then resembles a
self-channelised leveed flow (section 2, figs 4.1–4.5). The thesis explains the onset by the
frictional hysteresis of chapter 3: in an axisymmetric depth-averaged model (section 3,
eqs 3.3–3.4, gate condition 4.1–4.3) the minimum Froude number behind the front decreases
until it reaches $beta_*$, where the friction becomes velocity-weakening (fig. 4.7); this
defines $r_"crit" (Q)$, which grows linearly with $Q$ with a gradient "slightly" higher than the
experiments' (fig. 4.8a). Combining $r_"crit"$ with the chapter-3 leveed channel gives the
number of fully developed fingers, $Q = n Q_"finger"$ and $2 pi r_"crit" cos zeta = n W_"total"$
(4.4)–(4.6) (fig. 4.8b, c).

== How it is reproduced
The cone is developable (fig. 4.6): in the developed plane the axisymmetric equations are the
planar ones in polar coordinates with gravity $g sin zeta$ along the generatrix. Multiplied by
$r$ they are a conservative system for $(r h, r h overline(u))$ with the hoop pressure as the only
geometric source; the model `cone` discretises it by finite volumes on annuli with the
Kurganov–Tadmor fluxes, SSP-RK2, CFL 0.225 and the friction projection of @sec-ch02
(`numerics.ktradial`), on the thesis's $n_r$ = 2000 cells over $L_r$ = 508.4 mm. The gate at
$R_"gate"$ = 85 mm carries the state of (4.3) with $F r = 1$, so exactly $Q$ enters. The
viscous terms $1/r partial_r (r nu h^(3/2) partial_r overline(u)) - nu h^(3/2) overline(u) \/ r^2$
are kept, as in the thesis. One run per flux (10–37 cm³/s) stops at the crossing
$F r_"min" = beta_* = 0.2$; the number of fingers follows from (4.4)–(4.6) with the chapter-3
channel and minimal levees on a plane at $zeta = 28.6°$ (`thesislib.fingering`).

#figure(gentable(gencsv("/tables/ch04/table4_1_parameters.csv"), size: 6pt),
  caption: [Chapter 4 table 1 with the derived thresholds
  (`tables/ch04/table4_1_parameters.csv`).])

#figure(gentable(gencsv("/tables/ch04/cone_geometry.csv"), size: 7.5pt, widths: (2fr, 0.8fr, 2fr)),
  caption: [The cone geometry as quoted (section 2) and what follows from it
  (`tables/ch04/cone_geometry.csv`).])

== Reproduced figures
#genfig("/figures/ch04/fig4_6_developed_cone.png", [Fig. 4.6 reproduced: the cone and its
  development, a disk of radius $L_r$ with a removed wedge of angle $2 pi (1 - cos zeta)$
  (`figures/ch04/fig4_6_developed_cone`).], width: 80%)

#genfig("/figures/ch04/fig4_7_axisymmetric_q37.png", [Fig. 4.7 reproduced: the axisymmetric
  run at $Q$ = 37 cm³/s: (a) thickness, (b) velocity, (c) Froude number against $r$ at several
  times; $r_"crit"$ is the front when the minimum of $F r$ behind it reaches $beta_*$ = 0.2
  (`figures/ch04/fig4_7_axisymmetric_q37`).])

#genfig("/figures/ch04/fig4_8_rcrit_fingers.png", [Fig. 4.8 reproduced: (a) $r_"crit" (Q)$ of
  the model against the two critical radii quoted in the text, (b) the number of fully
  developed fingers (4.4)–(4.6), (c) their width $W_"total" (Q_"finger")$ against the measured
  mean (`figures/ch04/fig4_8_rcrit_fingers`).])

== Comparison
The thesis quotes its model results only qualitatively (the values of figs 4.7 and 4.8 are not
in the text), so the comparison is with its statements and with the two measured critical
radii (172.2 mm at 11.93 cm³/s and 302.7 mm at 35.16 cm³/s, fig. 4.5) and the measured mean
finger width of 18 mm. @tab-rcrit lists the model's critical radius and fingers for every flux
of the sweep.

#show figure: set block(breakable: true)
#figure(gentable(gencsv("/tables/ch04/rcrit_fingers.csv"), size: 6.5pt),
  caption: [Critical radius and fully developed fingers of the axisymmetric model for each
  flux (grid in column `nr`; `tables/ch04/rcrit_fingers.csv`).]) <tab-rcrit>
