// Chapter 4, beyond the thesis: steady axisymmetric solutions and the 2-D "pac-man" cone model.
// Every number below is read from the generated tables (tables/ch04/*.csv; comment rows dropped).
#import "/paper/lib.typ": gencsv
#let rows(path) = gencsv(path).filter(r => r.len() > 0)
#let num(x, d: 1) = str(calc.round(x, digits: d))
#let fmt(x, d: 1) = if x.match(regex("^-?[0-9]+([.][0-9]+)?([eE][-+]?[0-9]+)?$")) != none { num(float(x), d: d) } else { x }
#let fits = rows("/tables/ch04/steady_onset_fits.csv")
// (a table made without results, e.g. the test's stand-in, lacks the rows: NaN / n/a, never an error)
#let fit(name, col) = {
  let r = fits.find(r => r.at(0) == name)
  if r == none or r.len() <= col { float.nan } else { float(r.at(col)) }
}
#let onset = rows("/tables/ch04/steady_onset.csv")
#let col(tab, name) = tab.at(0).position(h => h == name)
#let pick(tab, names) = {
  let idx = names.map(n => col(tab, n))
  tab.slice(1).map(r => idx.map(i => if i == none or r.len() <= i { "n/a" } else { fmt(r.at(i)) }))
}

== Steady axisymmetric solutions and the offset of $r_"crit" (Q)$

The thesis closes chapter 4 by asking for steady axisymmetric solutions of (3.3)–(3.4), viscous and
inviscid, to reveal the origin of the offset in the $r_"crit" (Q)$ curve. Steady mass conservation
gives $r h u = Q\/(2 pi cos zeta)$, and the steady momentum balance becomes an ordinary differential
equation for $u(r)$, singular at $"Fr" = 1$. At the gate the dynamic friction at $"Fr" = 1$ exceeds
$tan zeta$, so no steady flow can stay supercritical. The flow turns subcritical at once, and a
subcritical steady flow is set from downstream: integrated upstream, every solution collapses onto
one curve, which we compute. The viscous solution starts from the gate state (4.3) and joins it within
about a millimetre. Without inertia, pressure gradient and hoop stress, this curve is the local flow rule
$mu_D(h, "Fr") = tan zeta$. The flow rule reaches $"Fr" = beta_*$ at a radius exactly proportional to
$Q$. To first order, the neglected terms shift the onset by a constant,
$(3\/10)(2 + 3 beta_*^2)\/|partial_h mu_D|$ (a test checks this limit). A second test checks that
the time-dependent model, on a cone cut short of the onset, settles onto the viscous steady solution
to within $10^(-4)$.

Fitting $r = a Q + b$ over the sweep (#(onset.len() - 1) runs, $Q$ in cm³/s, $r$ in mm):

#table(
  columns: 3,
  [], [slope $a$ \[mm per cm³/s\]], [intercept $b$ \[mm\]],
  ..fits.slice(1).filter(r => r.len() >= 3).map(r => (r.at(0), fmt(r.at(1), d: 2), fmt(r.at(2), d: 1))).flatten(),
)

The steady onset radius $r_*$ (viscous and inviscid agree to well under a grain diameter) has slope
#num(fit("steady onset r* (viscous)", 1), d: 2) and intercept
#num(fit("steady onset r* (viscous)", 2)) mm. The time-dependent $r_"crit"$ has slope
#num(fit("time-dependent r_crit", 1), d: 2) and intercept #num(fit("time-dependent r_crit", 2)) mm.
The difference splits in two. The first part is the lag of the Froude minimum behind $r_*$ in the
still unsteady flow (intercept #num(fit("delay r_Fr_min - r*", 2)) mm, slope
#num(fit("delay r_Fr_min - r*", 1), d: 2)). The second is the distance from that minimum to the front
(intercept #num(fit("front lag r_crit - r_Fr_min", 2)) mm, slope
#num(fit("front lag r_crit - r_Fr_min", 1), d: 2)), the "length of the front relative to the minimum
point" that the thesis suspects.

So the axisymmetric model's offset comes from inertia and the front's length and is a few
centimetres. Its gradient comes from the flow rule at $"Fr" = beta_*$: the transient adds only
#num(fit("time-dependent r_crit", 1) - fit("steady onset r* (viscous)", 1), d: 2) mm per cm³/s. The
two measured radii have slope #num(fit("measured r_crit (2 points)", 1), d: 2) and intercept
#num(fit("measured r_crit (2 points)", 2)) mm. Neither can come from the axisymmetric transient. A
gentler gradient requires different friction parameters ($beta_*$, $beta$, $L$) or a break-up
criterion other than the first arrival of $"Fr" = beta_*$.

A by-product is that the gate state hardly matters. Since the flow adjusts to the steady solution,
the gate can be placed on it (same $Q$, the steady Froude number at $R_"gate"$ in (4.3)). On the
thesis grid $r_"crit"$ is then unchanged. On much coarser grids the spurious stop just behind a
$"Fr" = 1$ gate, where the adjustment jump falls inside the first cell, disappears for the larger
fluxes. The 2-D model below uses this gate.

#figure(image("/figures/ch04/steady_onset.png"),
  caption: [Steady onset radius against the time-dependent $r_"crit"$ and the measurements (a); steady
  Froude profile over the time-dependent ones at $Q = 37$ cm³/s (b).])

== The 2-D flow on the developed cone ("pac-man" domain)

#let c2 = rows("/tables/ch04/cone2d_fingers.csv")
The model `cone2d` solves the depth-averaged equations with the azimuthal velocity on the whole
developed cone. This is the disk with the wedge $2 pi (1 - cos zeta)$ removed and the two edges
identified (fig. 4.6). It runs on the same Kurganov–Tadmor driver, with the same friction, exact
static friction and face rules. The gate thickness is perturbed by a few per cent in random-phase
azimuthal modes. With azimuthally uniform data the model reproduces the axisymmetric solver bit for
bit.

#table(
  columns: 7,
  [$Q$ \[cm³/s\]], [grid], [$r_"crit"$ 2-D \[mm\]], [$r_"crit"$ axisym. \[mm\]],
  [fingers at the bottom], [$n$ (4.4)–(4.6)], [finger width \[mm\]],
  ..pick(c2, ("Q [cm3/s]", "grid nr x ntheta", "r_crit 2-D (mean front at t*) [mm]", "r_crit axisymmetric [mm]",
              "fingers at the bottom (2-D)", "n (4.4)-(4.6), axisymmetric r_crit",
              "finger width at the bottom [mm]")).flatten(),
)

#let scol = col(c2, "source")
#let summarised = if scol == none { () } else { c2.slice(1).filter(r => r.at(scol) != "results/") }
#let gcol = col(c2, "grid nr x ntheta")
// the rows the paragraph below reads: those of the committed thesis-grid summary or, when the workflow
// ran config/paper.yaml itself (every row from results/, all on one grid), all of them
#let one_grid = c2.len() > 1 and gcol != none and c2.slice(1).all(r => r.at(gcol) == c2.at(1).at(gcol))
#let fine = if summarised.len() > 0 { summarised } else if one_grid and scol != none { c2.slice(1) } else { () }
#if fine.len() > 0 [
  #if summarised.len() > 0 [The rows on #fine.at(0).at(gcol) cells (dr = 1 mm, gate modes up to $k =$
  #fine.at(0).at(col(c2, "modes"))) are the runs of `config/paper.yaml` made so far
  (#fine.len() of ten), read from the committed summary `reproduced/paper/ch04_cone2d_comparison.csv`.] else [
  All #fine.len() rows are runs of this configuration on #fine.at(0).at(gcol) cells (gate modes up to $k =$
  #fine.at(0).at(col(c2, "modes"))), from `results/`.]
  #let fv(r, name) = { let i = col(c2, name); if i == none or r.len() <= i { float.nan } else {
    let x = r.at(i); if x.match(regex("^-?[0-9]+([.][0-9]+)?([eE][-+]?[0-9]+)?$")) != none { float(x) } else { float.nan } } }
  #let nf = fine.filter(r => fv(r, "fingers at the bottom (2-D)") > 0)
  // a first stop more than 10 % inside the axisymmetric r_crit: the ring stops before the front has spread
  #let early = fine.filter(r => fv(r, "r_crit 2-D (mean front at t*) [mm]") < 0.9 * fv(r, "r_crit axisymmetric [mm]"))
  #let finite(x) = calc.abs(x) < float.inf
  #let near = fine.filter(r => not early.contains(r) and finite(fv(r, "r_crit 2-D (mean front at t*) [mm]"))
    and finite(fv(r, "r_crit axisymmetric [mm]")))
  #let dev = near.map(r => calc.abs(fv(r, "r_crit 2-D (mean front at t*) [mm]") / fv(r, "r_crit axisymmetric [mm]") - 1))
  #let wmeas = fv(fine.at(0), "measured mean finger width [mm]")
  #if nf.len() == 0 [No finger reaches the bottom in any of them.] else [Flowing regions (runs of flowing
    cells around the cone, the measure of the finger count) reach the bottom in
    #nf.len() of them: #nf.map(r => [#fmt(r.at(col(c2, "fingers at the bottom (2-D)")), d: 0) of mean width
    #fmt(r.at(col(c2, "finger width at the bottom [mm]")), d: 0) mm at #fmt(r.at(col(c2, "Q [cm3/s]"))) cm³/s
    (#num(fv(r, "finger width at the bottom [mm]") / wmeas, d: 0) times the
    #fmt(fine.at(0).at(col(c2, "measured mean finger width [mm]")), d: 0) mm of a measured finger)]).join("; ").
    #let wide = nf.filter(r => fv(r, "finger width at the bottom [mm]") > 3 * wmeas)
    #if wide.len() == nf.len() [Each is a flowing sheet several fingers wide, not a finger.] else if wide.len() > 0 [
      #wide.len() of them are flowing sheets several fingers wide, not fingers.]]
  #if near.len() > 0 [In #near.len() of them the mean front at the first stop lies within
    #num(100 * calc.max(..dev), d: 1) % of the axisymmetric $r_"crit"$.]
  #for r in early {
    let g(name) = r.at(col(c2, name))
    [
      At #fmt(g("Q [cm3/s]")) cm³/s the first material stops at $t^* =$ #fmt(g("t* first stop [s]"), d: 2) s,
      with the mean front at #fmt(g("r_crit 2-D (mean front at t*) [mm]")) mm (between
      #g("front min-max at t* [mm]") mm), short of the axisymmetric #fmt(g("r_crit axisymmetric [mm]")) mm.
      The axisymmetric model on the same radial grid, with the same gate, reaches $"Fr"_"min" = beta_*$
      with its front at #fmt(g("axisymmetric on this radial grid: front at Fr_min = beta* [mm]")) mm
      ($t =$ #fmt(g("axisymmetric on this radial grid: its time [s]"), d: 2) s); the 2-D run at
      #fmt(g("mean front at Fr_min = beta* [mm]")) mm.
      #let ra = fv(r, "axisymmetric on this radial grid: front at Fr_min = beta* [mm]")
      #let r2 = fv(r, "mean front at Fr_min = beta* [mm]")
      #if calc.abs(ra / r2 - 1) < 0.02 [So this early break-up comes from the radial grid near the gate,
        not from the azimuthal dynamics: at this low flux the thin flow behind the gate needs a finer
        radial grid, which the axisymmetric sweep has.] else [The two differ, so the radial grid alone does
        not explain this early break-up; its cause is open.]
    ]
  }
] else [The ten runs of `config/paper.yaml` on 508 × 768 cells have not been summarised yet.]

#let qcol = col(c2, "Q [cm3/s]")
#let cq = if qcol == none { () } else { c2.slice(1).filter(r => float(r.at(qcol)) == 37.0) }
#if cq.len() > 0 {
  let r = cq.at(0)
  let v(name) = r.at(col(c2, name))
  let fv(name) = float(v(name))
  [
    *What the 2-D run at $Q = 37$ cm³/s shows* (grid #v("grid nr x ntheta"), gate perturbation
    #v("perturbation") in #v("modes") modes, #fmt(v("t_end [s]")) s simulated). The minimum Froude number
    reaches $beta_*$ when the mean front is at #fmt(v("mean front at Fr_min = beta* [mm]")) mm. The
    axisymmetric model gives #fmt(v("r_crit axisymmetric [mm]")) mm. The first material stops at
    $t^* =$ #fmt(v("t* first stop [s]"), d: 2) s, with the mean front at
    #fmt(v("r_crit 2-D (mean front at t*) [mm]")) mm (front between #v("front min-max at t* [mm]") mm).
    The break-up is thus where the axisymmetric theory puts it, and the front is still circular to
    within about one radial cell.
    #if fv("fingers at the bottom (2-D)") == 0 [
      No finger reaches the bottom. The part of the front behind which $"Fr" < beta_*$ stops as a
      whole ring; the inflow then piles up behind it and remobilises it as an axisymmetric surge. The
      small gate perturbations do not grow into fingers on this grid. In this run the 2-D model
      therefore shows no adjustment region between the first stop and developed fingers, because no
      fingers develop. It cannot yet explain the steeper $r_"crit"$ and finger-number gradients. Any
      explanation must come from what this model leaves out (bed heterogeneity, larger or different
      seeds) or from finer azimuthal grids.
    ] else [
      #fmt(v("fingers at the bottom (2-D)"), d: 0) fingers reach the bottom. The theory (4.4)–(4.6)
      gives #fmt(v("n (4.4)-(4.6), axisymmetric r_crit")) with the axisymmetric $r_"crit"$. Their
      width is #fmt(v("finger width at the bottom [mm]")) mm (#fmt(v("wet width at the bottom [mm]"))
      mm with the levees), against the measured mean of #fmt(v("measured mean finger width [mm]"), d: 0)
      mm. The finger number settles beyond #fmt(v("n settled beyond r [mm]")) mm: this is the
      adjustment region.
    ]
  ]
} else [The 2-D run at $Q = 37$ cm³/s has not been made.]

=== How robust is it? Grid, gate perturbation, seed, length and flux

#let cs = rows("/tables/ch04/cone2d_study.csv")
#let fnd = rows("/tables/ch04/cone2d_study_findings.csv")
#let isnum(x) = x.match(regex("^-?[0-9]+([.][0-9]+)?([eE][-+]?[0-9]+)?$")) != none
#let ccol(name) = if cs.len() == 0 { none } else { col(cs, name) }
#let cget(r, name) = { let i = ccol(name); if i == none or r.len() <= i { "n/a" } else { r.at(i) } }
// a finding by its quantity, as text with d decimals ("n/a" when absent)
#let fd(q, d: 1) = {
  let r = fnd.find(r => r.len() >= 2 and r.at(0) == q)
  if r == none or not isnum(r.at(1)) { "n/a" } else { num(float(r.at(1)), d: d) }
}
#if cs.len() > 1 and ccol("Q [cm3/s]") != none {
  let body = cs.slice(1)
  let c2v(name, d) = {
    let i = col(c2, name)
    if cq.len() == 0 or i == none or cq.at(0).len() <= i { "n/a" } else { fmt(cq.at(0).at(i), d: d) }
  }
  let n_th = c2v("n (4.4)-(4.6), axisymmetric r_crit", 0)
  let wm = c2v("measured mean finger width [mm]", 0)
  [
    The study (table below; #body.len() runs, from the committed summary `reproduced/cone2d_study/`
    where the results are absent) repeats the run at $Q = 37$ cm³/s on half and twice the grid, with
    gate amplitudes from 0.5 to 30 %, 8 instead of 32 modes and other random phases, and for 90 s. The
    30 % amplitude, the only one that breaks the front, is run again on the three grids, with another
    seed, for 90 s, with modes up to $k = 96$ (the spacing of (4.4)–(4.6)) on the fine grid, and at
    15–29 cm³/s.

    #let paren(x) = if isnum(x) { " (" + fmt(x, d: 0) + ")" } else { "" }
    #let orbar(x) = if isnum(x) { fmt(x, d: 0) } else { "–" }
    #text(size: 7.5pt, table(
      columns: (auto, auto, auto, auto, auto, auto, auto, 1fr, 1fr),
      [run], [grid], [ampl.], [modes], [seed], [$t_"end"$ \[s\]], [$r_"crit"$ 2-D \[mm\]],
      [fingers at the bottom (mean width \[mm\])], [narrowest passage \[mm\] (at $r$ \[mm\])],
      ..body.map(r => (cget(r, "run"), cget(r, "grid nr x ntheta"), fmt(cget(r, "perturbation"), d: 3),
                       cget(r, "modes"), cget(r, "seed"), fmt(cget(r, "t_end [s]"), d: 0),
                       fmt(cget(r, "r_crit 2-D (mean front at t*) [mm]")),
                       cget(r, "fingers at the bottom") + paren(cget(r, "their mean flowing width [mm]")),
                       orbar(cget(r, "narrowest flowing passage to the bottom [mm]"))
                         + paren(cget(r, "passage at r [mm]")))).flatten(),
    ))

    *The break-up radius is converged and set by the axisymmetric flow.* With the 2 % gate it is
    #fd("r_crit 2-D, Q = 37, 2 % gate, dr = 4 mm [mm]"), #fd("r_crit 2-D, Q = 37, 2 % gate, dr = 2 mm [mm]")
    and #fd("r_crit 2-D, Q = 37, 2 % gate, dr = 1 mm [mm]") mm for dr = 4, 2 and 1 mm, and lies between
    #fd("r_crit 2-D min, Q = 37, 30 s, amplitude <= 2 % [mm]") and
    #fd("r_crit 2-D max, Q = 37, 30 s, amplitude <= 2 % [mm]") mm over every run with amplitude up to 2 %
    (modes, phases). A larger amplitude moves it upstream: down to
    #fd("r_crit 2-D min, Q = 37, 30 s, amplitude <= 10 % [mm]") mm at 10 % and
    #fd("r_crit 2-D, Q = 37, 30 % gate, dr = 4 mm [mm]"), #fd("r_crit 2-D, Q = 37, 30 % gate, dr = 2 mm [mm]")
    and #fd("r_crit 2-D, Q = 37, 30 % gate, dr = 1 mm [mm]") mm at 30 % on the three grids: the thinnest
    sectors of the front stop first.

    #let nb10 = fd("fingers at the bottom max, Q = 37, 30 s, amplitude <= 10 %", d: 0)
    *Small perturbations make no fingers.* Up to 10 %
    #if nb10 == "0" [no flowing stream reaches] else [at most #nb10 flowing streams reach] the bottom in
    30 s, on any grid. The ring that stops is remobilised by a surge from upstream, the cone
    then comes to rest from the rim inwards, and at 30 s only the region near the gate still flows.
    Three times as long, the flow at 15 cm³/s keeps forming axisymmetric surges and static rings; at
    37 cm³/s it re-advances over the deposit and by 90 s crosses it in one broad channel (its narrowest
    passage in the table), after which the flow near the open rim runs off all round.

    *A 30 % perturbation breaks the front into a few broad channels* separated by static deposit:
    #fd("fingers at the bottom, Q = 37, 30 % gate, dr = 4 mm", d: 0),
    #fd("fingers at the bottom, Q = 37, 30 % gate, dr = 2 mm", d: 0) and
    #fd("fingers at the bottom, Q = 37, 30 % gate, dr = 1 mm", d: 0) reach the bottom at 30 s for
    dr = 4, 2 and 1 mm, and between #fd("fingers at the bottom min, Q = 37, 30 s, amplitude 30 %", d: 0)
    and #fd("fingers at the bottom max, Q = 37, 30 s, amplitude 30 %", d: 0) over every 30 % run (seeds,
    modes up to $k = 96$), #fd("flowing width at the bottom min, Q = 37, 30 s, amplitude 30 % [mm]", d: 0)
    to #fd("flowing width at the bottom max, Q = 37, 30 s, amplitude 30 % [mm]", d: 0) mm wide. The theory
    (4.4)–(4.6) gives #n_th fingers at 37 cm³/s with the axisymmetric $r_"crit"$ (first table of this
    section), and the measured mean width is #wm mm. The
    channels start where the deposit front has retreated to on the last frame, well upstream of the
    first stop.

    *The gradient stays steep.* Fitted over 15–37 cm³/s, the 2-D break-up radius has slope
    #fd("r_crit 2-D(Q) slope, 2 % gate (reference runs) [mm per cm3/s]", d: 2) mm per cm³/s with the 2 %
    gate and #fd("r_crit 2-D(Q) slope, 30 % gate (a30 runs) [mm per cm3/s]", d: 2) with the 30 % gate
    (whose thinnest sector at 15 cm³/s stops just beyond the gate), against
    #num(fit("measured r_crit (2 points)", 1), d: 2) measured.

    So the 2-D model, with the thesis's friction law and a perturbed gate, has no adjustment region
    between a broken front and developed fingers of the theory's size: small perturbations do not
    break the front, and large ones make a few channels an order of magnitude wider than the fingers,
    which form upstream of the first stop. Neither moves the gradient of $r_"crit" (Q)$ towards the
    measured one, so the steeper $r_"crit"$ and finger-number gradients of the theory are not explained
    by the 2-D dynamics of this model. What is left is what it leaves out (bed roughness and
    heterogeneity, the experiment's unsteady inflow, segregation), or a break-up mechanism other than
    the velocity weakening of the friction law.
  ]
} else [The 2-D cone study has not been made (`snakemake reproduced/cone2d_study/ch04_cone2d_study.csv
  --cores all --configfile config/cone2d_study.yaml`).]

#figure(image("/figures/ch04/cone2d_fingers.png"),
  caption: [2-D runs against the axisymmetric theory and the experiments: break-up radius, fingers
  reaching the bottom, finger width and spacing.])
#figure(image("/figures/ch04/cone2d_fields.png"),
  caption: [Thickness and speed at $Q = 37$ cm³/s on the developed cone and seen from above.])
