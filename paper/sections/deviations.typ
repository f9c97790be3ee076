#import "/paper/lib.typ": *

#let steady = gencsv("/tables/ch03/derived_steady.csv")
#let inv = gencsv("/tables/ch03/inviscid_glass.csv")
#let study = gencsv("/tables/ch03/scheme_study.csv")
#let sand = "sand (Takagi et al. 2011)"
#let glass = "glass beads (Felix & Thomas 2004)"
#let ratio(a, b) = sig(str(a / b), digits: 3)
#let qs = float(cell(steady, sand, "Q_min [g/s]", digits: 6))
#let qg = float(cell(steady, glass, "Q_min [g/s]", digits: 6))

= Where the reproduction differs from the thesis, and why <sec-deviations>
Every deviation found so far, with its cause as far as it is known. The thesis's values are
quoted with their place in the thesis; the reproduced values come from the generated tables
named in each paragraph.

== The steady minimum flux (chapter 3, sections 3.5.1–3.5.2)
The thesis gives $Q_"min"$ = 5.045 g/s for sand (section 3.5.1) and 3.6 g/s for glass beads
(section 3.5.2). With the parameters of ch. 3 table 1 this reproduction finds
#cell(steady, sand, "Q_min [g/s]", digits: 4) and #cell(steady, glass, "Q_min [g/s]", digits: 4) g/s
(@tab-ch3-steady): the thesis's values are #ratio(5.045, qs) and #ratio(3.6, qg) times the
reproduced ones, the same factor for both materials within the precision of the quotes, while
the thicknesses agree: the reproduced sand range $[H_"min", H_"max"]$ =
[#cell(steady, sand, "H_min [mm]", digits: 2), #cell(steady, sand, "H_max [mm]", digits: 2)] mm
is the thesis's [7.9, 9.2] mm. A mass flux is $rho H integral overline(u) d y$, and $H$, $W$ and
$overline(u)$ of the steady channel do not depend on $rho$, so $Q_"min"$ is proportional to the
density: one uniform factor on every flux — for instance a density of
#sig(str(1500 * 5.045 / qs), digits: 3) kg/m#super[3] instead of the 1500 kg/m#super[3] of table 1
(the value that matches the sand quote) — would explain both values. The thesis does not say
which density its fluxes use, so the repository keeps table 1. For glass beads the thesis's
thickness range [3.152, 3.166] mm lies
#sig(str(100 * (1 - 3.152 / float(cell(steady, glass, "H_min [mm]", digits: 6)))), digits: 2) % below the
reproduced [#cell(steady, glass, "H_min [mm]", digits: 4), #cell(steady, glass, "H_max [mm]", digits: 4)] mm,
as its $h_"stop" approx 2.16$ mm lies
#sig(str(100 * (1 - 2.16 / float(cell(steady, glass, "h_stop [mm]", digits: 6)))), digits: 2) % below the
reproduced #cell(steady, glass, "h_stop [mm]", digits: 4) mm; the cause of this small offset is
not identified.

== The parameters that reproduce the inviscid glass values (section 3.2, fig. 3.7)
For glass beads at 25° and 12 g/s the thesis quotes the widest channel, $W$ = 9.42 cm and
$overline(u)_"steady"$ = 2.93 cm/s at $H = h_* = 2.9$ mm, and the narrowest, $W$ = 5.73 cm and
3.94 cm/s at $H = h_"start"$ = 3.54 mm. With ch. 3 table 1 (@tab-inviscid, first row) the
velocities are higher by
#sig(str(100 * (float(cell(inv, "ch. 3 table 1", "u_steady(h*) [cm/s]", digits: 6)) / 2.93 - 1)), digits: 2) and
#sig(str(100 * (float(cell(inv, "ch. 3 table 1", "u_steady(h_start) [cm/s]", digits: 6)) / 3.94 - 1)), digits: 2) %
and the widths smaller by
#sig(str(100 * (1 - float(cell(inv, "ch. 3 table 1", "W(h*) [cm]", digits: 6)) / 9.42)), digits: 2) and
#sig(str(100 * (1 - float(cell(inv, "ch. 3 table 1", "W(h_start) [cm]", digits: 6)) / 5.73)), digits: 2) %;
the ratio of the widths (1.64) and the thicknesses agree. The thesis's four values are
consistent with $W = Q_M \/ (rho H overline(u)_"steady")$ (3.11) for $rho$ = 1500 kg/m#super[3]
and its rounded $H$, so the difference lies in $overline(u)_"steady"$ (3.9), which is
proportional to $beta$ at fixed $H$. With $beta$ = 0.136, the value of ch. 4 table 1 for the
glass beads on the cone, instead of the 0.143 of ch. 3 table 1 (second row), the velocities are
#cell(inv, "beta = 0.136 (ch. 4 table 1)", "u_steady(h*) [cm/s]") and
#cell(inv, "beta = 0.136 (ch. 4 table 1)", "u_steady(h_start) [cm/s]") cm/s and the widths
#cell(inv, "beta = 0.136 (ch. 4 table 1)", "W(h*) [cm]") and
#cell(inv, "beta = 0.136 (ch. 4 table 1)", "W(h_start) [cm]") cm, all within
#{
  let b = "beta = 0.136 (ch. 4 table 1)"
  let pairs = (("u_steady(h*) [cm/s]", 2.93), ("u_steady(h_start) [cm/s]", 3.94), ("W(h*) [cm]", 9.42),
    ("W(h_start) [cm]", 5.73))
  sig(str(calc.max(..pairs.map(((c, q)) => 100 * calc.abs(float(cell(inv, b, c, digits: 6)) / q - 1)))), digits: 1)
} % of the quotes. The fig. 3.7 numbers are therefore consistent with $beta$ = 0.136; the thesis does not
say so, and the repository keeps table 1 (the shape of the inviscid family does not depend on
$beta$).

#figure(gentable(inv, size: 6.5pt),
  caption: [The inviscid glass channels of fig. 3.7 with ch. 3 table 1 and with $beta$ = 0.136
  (`tables/ch03/inviscid_glass.csv`).]) <tab-inviscid>

== The same-flux family's bound (chapter 5, eq. 4.27)
The thesis states that the roll waves with the flux of a steady uniform inflow $h_0$ form a
family bounded by a finite $h^*_"max"$ (4.27), without its value. The limit (4.26) is
$q_"min" (h^*) = h_"min" overline(u)(h_"min")$, the steady uniform flux at the wave's minimum
thickness, so $h^*_"max"$ is where $h_"min" (h^*_"max") = h_0$; with $h_c = L gamma \/ beta$,
$h_"min" \/ h_c$ rises from 2/3 towards 1 as $h^*$ grows, so a finite bound exists only when
the inflow's Froude number in the flow rule, $F r_0 = beta h_0 \/ (L gamma)$, lies in
$(2\/3, 1)$ (`thesislib.rollwaves.h_star_max`). At $h_0$ = 2 mm this holds only for the
mixtures poorest in small particles (the chapter-5 notebook, section 3, computes the limiting
concentration); for $phi_0 = 0.5$ and for both experimental mixtures there is no finite bound:
the family continues to ever longer and larger waves. The figures therefore
end every family at the smaller of $h^*_"max"$ and the $h^*$ whose wavelength reaches the 3.3 m
of the experimental chute, a choice of this repository (`max_wavelength_m` in the config); the
minimum frequency of fig. 5.11 follows from that cut. The chapter-5 notebook (section 3)
computes the bound for each family.

== The chapter-5 wave speeds against the experiments
The model needs the thickness $h_0$ of the steady uniform flow from which the waves grow, which
was not measured; the thesis's own simulations (section 6) use $h_0$ = 2 mm for both mixtures,
and so does the reproduction. The travelling-wave theory (chapter-5 notebook, section 6)
then reproduces the ordering (the small-rich 80/20 mixture is faster) and the 40/60 speed within
its uncertainty, but overpredicts the 80/20 speed: even the slowest, infinitesimal wave of that
inflow is faster than the measurement; with the gate height $h_0$ = 3 mm both speeds are far
too high. The PDE runs with a random inflow perturbation (@tab-speeds) give the same picture:
their 80/20 waves are faster than measured and their 40/60 waves slightly slower. Their
amplitudes exceed the measured ones, as the thesis also finds for its simulations (the
experimental waves were still growing at the end of the chute).

#figure(gentable(gencsv("/tables/ch05/pde_wave_comparison.csv"), size: 6.5pt,
    where: r => r.at("run", default: "").starts-with("random"),
    widths: ("run": 0.9fr, "quantity": 1.6fr, "PDE": 1.1fr, "PDE (thesis grid)": 1.1fr,
      "inviscid travelling wave": 1fr, "experiment": 0.8fr, "note": 2.2fr),
    keep: ("run", "quantity", "PDE", "PDE (thesis grid)", "inviscid travelling wave", "experiment", "note"),
    lenient: true),
  caption: [The random-inflow runs against the travelling waves and the measured speeds and
  amplitudes (rows of `tables/ch05/pde_wave_comparison.csv`).]) <tab-speeds>

== The erosion–deposition period (chapter 3, section 4.4, fig. 3.19)
At 16 g/s the thesis's simulation gives erosion–deposition waves whose period it calls
"significantly" shorter than the 11.5 s that Takagi et al. (2011) measured (section 4.4); its own
value reads `[withheld]` in the copy used here, so it is computed, not copied. The computed
period (@tab-period, with its grid) is much shorter than the measured one, in line with the
thesis's statement, which attributes the difference to the depth-averaged model's description of the
failure of the pile at the source. The front arrival time at $x$ = 1.25 m is given twice by the
thesis (78 s in the caption of fig. 3.19, "approximately 90 s" in the text), and the deposit
between waves lies between $h_"stop"$ and $h_*$. On a given grid the period and the deposit also
depend on the face rules of the scheme, by the amounts of @tab-fr-effects, which shrink under
refinement (@sec-face-rules); the rows of @tab-period quote them for their grid and for the thesis grid.

#figure(gentable(gencsv("/tables/ch03/simulation_comparison.csv"), size: 6pt,
    where: r => r.at("run", default: "") == "qm16",
    widths: ("quantity": 2.1fr, "run": 1fr, "grid": 0.6fr, "thesis / reference": 1.9fr, "reference value": 0.7fr,
      "computed": 0.7fr, "computed (thesis grid)": 0.7fr, "rel. diff": 0.7fr, "note": 2.5fr),
    keep: ("quantity", "run", "grid", "thesis / reference", "reference value", "computed",
      "computed (thesis grid)", "rel. diff", "note"), lenient: true),
  caption: [The 16 g/s run (rows of `tables/ch03/simulation_comparison.csv`).]) <tab-period>

#include "/paper/sections/face_rules.typ"

== Other differences
/ Static levees (ch. 3 section 4): the thesis's levees crept at less than 1 % of the channel
  velocity, at a rate that scaled with the step, and it capped the step at $10^(-4)$ s. Here cells
  held by friction keep exactly zero momentum at the CFL step (several times the thesis's cap: @tab-ch3-sim, @tab-perf), and on
  the default grid the levee-flank cells that slump after the inflow stops come to rest
  (@tab-ch3-sim). Open defect: on the finer grids some outer-flank cells that slumped in the
  drainage still move 10 s after the inflow stops, more of them the finer the grid: on 1000 × 300
  #cell(study, "ss_qm85_rules_thesis", "moving_cells", key: "run") cells, and the deposit's
  thickness changes at up to #cell(study, "ss_qm85_rules_thesis", "dh_dt_um_s", key: "run") µm/s
  (@tab-fr-2d; #cell(study, "ss_qm85_kt_thesis", "dh_dt_um_s", key: "run") µm/s with the standard
  speeds).
/ Channel width (ch. 3 section 4): cells at the channel edge where the steady velocity is below
  about 1 % of the centre value are held static, so the moving width is a cell or so narrower
  than the steady width; the interpolated width where $overline(u) >= 0.1 overline(u)_"max"$
  agrees much more closely (@tab-ch3-sim).
/ Central deposit after drainage (fig. 3.15): "just above $h_"stop"$" in the thesis; the run
  leaves a deposit between $h_"stop"$ and $h_*$ (@tab-ch3-sim).
/ Glass thickness at 17.5 g/s (fig. 3.12a): the model's $H$ decreases slightly with $Q_M$ towards
  $H_"min"$ and cannot rise from the measured 3.12 mm at 8 g/s to 3.37 mm at 17.5 g/s; the slope
  of those measurements is not stated with them.
/ Mangeney et al. (2007) (ch. 3 section 4.5): the inviscid run selects a channel just above
  $h_"stop"$, as theirs did, much thinner than Félix & Thomas's measurements; its shear layer is
  one or two cells wide, set by the grid, which is the thesis's point.
/ Critical radius (ch. 4 fig. 4.8a): the model reproduces the mechanism and the linear trend,
  but its radii and their gradient are larger than the two measured ones (@tab-rcrit); the
  value is converged in the grid and insensitive to the gate state, the front threshold, the
  viscous terms and the time-step cap, so the difference is not numerical. $r_"crit"$ is where a
  slowly decreasing $F r_"min"$ crosses $beta_*$, so it is very sensitive to $beta_*$ = 0.2 and the
  flow rule, which are taken from Russell et al. (2019) rather than measured on this bed. The
  thesis's own curve is not quoted.
/ Number of fingers (ch. 4 fig. 4.8b, c): the predicted fingers are wider than the measured
  mean of 18 mm; $W_"total"$ counts the minimal levees on both sides, which neighbouring fingers
  share, so the measured width may not be the same quantity.
/ Late stage on the cone: after the first stop the continuous inflow remobilises the deposit in
  the axisymmetric model; in the experiment the flow continues in fingers, which a 1-D model
  cannot represent.
/ Chapter-5 numerics: the thesis uses a WENO reconstruction and a Runge–Kutta–Chebyshev stepper
  on 50 000 cells; here it is the KT minmod scheme with SSP-RK2 on 5000 cells by default (50 000 in
  `config/paper.yaml`). The thesis describes its random perturbation only as "a random sum of
  Fourier modes and coefficients"; here it is 16 seeded sines of 0.5–3 Hz. The tracer regions and
  snapshot times of fig. 5.13 are not given by the thesis and are chosen here.
