#import "/paper/lib.typ": *

#let steady = gencsv("/tables/ch03/derived_steady.csv")
#let sand = "sand (Takagi et al. 2011)"
#let glass = "glass beads (Felix & Thomas 2004)"

= Self-channelisation and levee formation (thesis chapter 3) <sec-ch03>

== What the thesis claims
Chapter 3 (Rocha, Johnson & Gray 2019) explains why a steady granular flow on a rough slope
confines itself to a channel between static levees of its own deposit, and what sets the
channel's thickness $H$ and width $W$ for a given mass flux $Q_M$. Its claims:

- *The inviscid problem is degenerate* (section 3.2, fig. 3.7): with $nu = 0$ the channel is a
  plug flow at $overline(u)_"steady" (H)$ (3.9)–(3.10), the flux fixes only $W = Q_M \/ (rho H
  overline(u)_"steady")$ (3.11), and every $H in [h_*, h_"start"]$ is a solution; for glass beads
  at 12 g/s the widest channel is 1.64 times wider than the narrowest.
- *Viscosity selects one solution* (section 3.3): with the depth-averaged viscous term the
  cross-channel problem (3.5)–(3.8) has a unique $H$, $W$ and profile $overline(u)(y)$ for each
  $Q_M$, with an intermediate-friction layer next to the levees (3.16)–(3.19) and a dynamic
  core (3.20)–(3.23). Solutions with a dynamic core exist for $H in [H_"min", H_"max"]$, above
  a minimum flux $Q_"min"$; the boundary layers have widths (3.27)–(3.28) (fig. 3.9).
- *It agrees with the experiments* (section 3.5): for Takagi et al.'s (2011) sand at 32° the
  thickness is almost constant, $H in [H_"min", H_"max"] approx [7.9, 9.2]$ mm above
  $Q_"min" = 5.045$ g/s, against a measured $8.3 plus.minus 0.4$ mm (fig. 3.10); for Félix &
  Thomas's (2004) glass beads at 25° $H approx [3.152, 3.166]$ mm above $Q_"min" = 3.6$ g/s
  (fig. 3.12). With the Pouliquen & Forterre (2002) value $kappa = 10^(-3)$ instead of
  $kappa = 1$ both collapse onto $h_*$ (section 3.5.1), against the measurements.
- *Time-dependent simulations* (section 4, figs 3.14–3.19) form the channel behind a front that
  lays down static levees, drain it when the inflow stops (super-elevated levees, a central
  deposit just above $h_"stop"$), narrow and widen it when the flux changes (fig. 3.16), and at
  a low flux of 16 g/s turn the steady flow into periodic erosion–deposition waves
  (figs 3.17–3.19), as Takagi et al. observed. The inviscid model of Mangeney et al. (2007)
  selects a channel just above $h_"stop"$, set by the numerical dissipation (section 4.5).

== How it is reproduced
The steady theory is `thesislib.channel`: the closed-form intermediate layer, the first
integral (3.23) of the core, and the matching (3.24) at the transition velocity. The dynamic
branch is ill-conditioned ($H - H_"min"$ falls below round-off at large flux while $W$ grows
like a logarithm), so the library parameterises it by the logarithm of the gap between the
centre-line and the steady velocity and integrates the core with the exact solution of the
linearisation (3.26); an independent `scipy.integrate.solve_bvp` solution of (3.5)–(3.8)
checks it. The minimal levees of appendix B are integrated from (B 4).

The time-dependent runs are the model `avalanche2d` (eqs 4.1–4.9: conservative form, the
inflow source inside a circle of radius 2.5 cm at $x_0 = 15$ cm) on the core of @sec-ch02,
with the exact static friction and the held- and slow-face rules, on the grids of
@tab-grids, from an empty chute. @tab-ch3-params gives the friction parameters (ch. 3
table 1) and @tab-ch3-steady what follows from them; in this reproduction the sand channel
exists above $Q_"min"$ = #cell(steady, sand, "Q_min [g/s]", digits: 4) g/s with
$H in [#cell(steady, sand, "H_min [mm]"), #cell(steady, sand, "H_max [mm]")]$ mm, the glass
channel above #cell(steady, glass, "Q_min [g/s]", digits: 4) g/s with
$H in [#cell(steady, glass, "H_min [mm]", digits: 4), #cell(steady, glass, "H_max [mm]", digits: 4)]$ mm.

#figure(gentable(gencsv("/tables/ch03/table3_1_parameters.csv"), size: 6.5pt),
  caption: [Chapter 3 table 1: friction parameters of sand (Takagi et al. 2011) and glass beads
  (Félix & Thomas 2004) (`tables/ch03/table3_1_parameters.csv`).]) <tab-ch3-params>

#figure(gentable(gencsv("/tables/ch03/derived_steady.csv"), size: 6.5pt),
  caption: [Derived steady-channel quantities (sections 3.3–3.5): thresholds, $nu$, the
  existence range $[H_"min", H_"max"]$, $Q_"min"$ and the boundary-layer widths (3.27)–(3.28)
  at $H_"min"$ (`tables/ch03/derived_steady.csv`).]) <tab-ch3-steady>

== Reproduced figures: the steady theory
#genfig("/figures/ch03/fig3_7_inviscid.png", [Fig. 3.7 reproduced: inviscid channels of glass
  beads at 25°, $Q_M$ = 12 g/s, for $H = h_*$, $(h_* + h_"start")\/2$ and $h_"start"$ with
  minimal levees, and the widths $W(H)$, $W_"total" (H)$ (`figures/ch03/fig3_7_inviscid`).],
  width: 62%)

#genfig("/figures/ch03/fig3_8_phase_plane.png", [Fig. 3.8 reproduced: closed orbits of
  (3.5) for sand in the phase plane $(overline(u), d overline(u) \/ d y)$ and the limiting
  orbits at $H_"min"$ (homoclinic) and $H_"max"$; (b) the same solutions across the channel
  (`figures/ch03/fig3_8_phase_plane`).])

#genfig("/figures/ch03/fig3_10_sand_thickness_width.png", [Fig. 3.10 reproduced: sand at 32°,
  (a) $H$ and (b) $W$ against $Q_M$; blue: dynamic core present, red dashed: intermediate
  friction only; magenta: the approximate width (3.29); band: Takagi et al.'s (2011)
  $H = 8.3 plus.minus 0.4$ mm (`figures/ch03/fig3_10_sand_thickness_width`).])

#genfig("/figures/ch03/fig3_12_glass.png", [Fig. 3.12 reproduced: glass beads at 25°,
  (a) $H(Q_M)$ with Félix & Thomas's (2004) thicknesses at 8 and 17.5 g/s, (b) $W$ and
  $W_"total"$ with minimal levees, (c) cross-sections at 3.7, 8.0, 17.5 and 38 g/s
  (`figures/ch03/fig3_12_glass`).])

#genfig("/figures/ch03/fig3_kappa_check.png", [The $kappa$ check of section 3.5.1: the
  existence range relative to $h_*$ against $kappa$; for $kappa = 10^(-3)$ it collapses onto
  $h_*$ (`figures/ch03/fig3_kappa_check`).], width: 50%)

== Reproduced figures: the time-dependent runs
#genfig("/figures/ch03/fig3_14_qm85_velocity.png", [Fig. 3.14 reproduced: sand at 32°,
  $Q_M$ = 85 g/s, inflow stopped at 100 s; downslope velocity at 20, 80 and 105 s and (d)
  $overline(u)(y)$ at $x$ = 1.75 m against the steady solution of (3.5)–(3.8) (line). The grid
  is printed on the figure (`figures/ch03/fig3_14_qm85_velocity`).], width: 80%)

#genfig("/figures/ch03/fig3_15_qm85_thickness.png", [Fig. 3.15 reproduced: as fig. 3.14, the
  thickness; (d) $h(y)$ at $x$ = 1.75 m during the drainage, with the steady $H$ and
  $h_"stop"$ (`figures/ch03/fig3_15_qm85_thickness`).], width: 80%)

#genfig("/figures/ch03/fig3_16_flux_changes.png", [Fig. 3.16 reproduced: $Q_M$ = 85 → 70 g/s
  at 100 s and 70 → 100 g/s at 150 s; the channel narrows by deposition on the inside of the
  levees and widens by eroding them; (e, f) sections against the steady theory at 85, 70 and
  100 g/s (`figures/ch03/fig3_16_flux_changes`).], width: 78%)

#genfig("/figures/ch03/fig3_17_qm16_velocity.png", [Fig. 3.17 reproduced: $Q_M$ = 16 g/s,
  velocity at 125.5, 127.3 and 250 s: erosion–deposition waves run over the deposit of earlier
  waves (`figures/ch03/fig3_17_qm16_velocity`).], width: 85%)

#genfig("/figures/ch03/fig3_19_qm16_probe.png", [Fig. 3.19 reproduced: thickness at
  $x$ = 1.25 m, $y$ = 0 against time at 16 g/s, with $h_"stop"$, $h_*$ and the computed
  period (`figures/ch03/fig3_19_qm16_probe`).], width: 85%)

#genfig("/figures/ch03/fig3_mangeney2007.png", [Section 4.5 reproduced: the inviscid model
  with the Pouliquen & Forterre (2002) law of Mangeney et al. (2007), glass beads at 25°,
  12 g/s, $t$ = 145 s (`figures/ch03/fig3_mangeney2007`).], width: 75%)

== Comparison
@tab-ch3-sim compares every measured quantity of the runs with the steady theory, the
thesis's statements and the quoted experiments; the grid of each value is in the column
`grid`. The differences are discussed in @sec-deviations.

#show figure: set block(breakable: true)
#figure(
  gentable(gencsv("/tables/ch03/simulation_comparison.csv"), size: 6pt, digits: 4,
    widths: ("quantity": 2.1fr, "run": 1fr, "grid": 0.6fr, "thesis / reference": 1.9fr, "reference value": 0.7fr,
      "computed": 0.7fr, "computed (thesis grid)": 0.7fr, "rel. diff": 0.7fr, "note": 2.5fr),
    keep: ("quantity", "run", "grid", "thesis / reference", "reference value", "computed",
      "computed (thesis grid)", "rel. diff", "note"), lenient: true),
  caption: [Chapter 3 section 4: the 2-D runs against the steady theory, the thesis and the
  data (`tables/ch03/simulation_comparison.csv`; `rel. diff` = computed / reference − 1).
  `computed (thesis grid)`: the same runs on 1000 × 300, from the committed summary
  `reproduced/paper/ch03_comparison.csv` (empty where it has not been made).],
) <tab-ch3-sim>
