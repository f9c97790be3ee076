#import "/paper/lib.typ": *

= The model and the numerics (thesis chapter 2) <sec-ch02>

== What the thesis states
Chapter 2 ("Stepping into the maths") derives the depth-averaged mass and momentum balances
of a shallow granular avalanche on a slope of inclination $zeta$ (section 2.1.6, eqs
(2.1.58)–(2.1.60); in the papers of chapters 3–5 they are ch. 3 eqs 2.2–2.4, ch. 4 eqs
3.3–3.4 and ch. 5 eqs 3.9–3.10):
$ partial_t h + nabla dot (h bold(u)) = 0, quad
  partial_t (h bold(u)) + nabla dot (chi h bold(u) times.o bold(u)) + nabla (1/2 g h^2 cos zeta)
  = g h cos zeta (tan zeta bold(e)_x - mu_b bold(u)/(|bold(u)|)) + nabla dot (nu h^(3/2) bold(D)), $
with thickness $h$, depth-averaged velocity $bold(u)$, shape factor $chi$ (here 1), the
depth-averaged $mu(I)$ viscosity $nu h^(3/2)$ of Gray & Edwards (2014) with the coefficient
$nu$ of (2.1.61) and the strain-rate tensor $bold(D)$. The basal friction $mu_b(h, F r)$,
$F r = |bold(u)|\/sqrt(g h cos zeta)$, is the three-regime hysteretic law of ch. 3
eqs 2.7–2.12: dynamic ($F r >= beta_*$), intermediate ($0 < F r < beta_*$, linear in $F r$
for $kappa = 1$) and static up to $mu_"start" (h)$ at rest (2.6), with the thresholds
$h_"stop" = gamma L$ (2.1.62), $h_* = Lambda h_"stop"$ and $h_"start"$ (2.1.63).
@tab-thresholds gives these derived values for the materials of chapter 3
(`tables/ch02/derived_thresholds.csv`), and @fig-friction the law itself.

#figure(gentable(gencsv("/tables/ch02/derived_thresholds.csv")),
  caption: [Derived thresholds $h_"stop" = gamma L$, $h_* = Lambda h_"stop"$, $h_"start"$ and the
  viscosity coefficient $nu$ (2.1.61) of the chapter-3 materials at their slopes
  (`tables/ch02/derived_thresholds.csv`).]) <tab-thresholds>

#genfig("/figures/ch02/fig2c_friction_law.png", [The friction law $mu_b(h, F r)$ (ch. 3 eqs
  2.7–2.12) for sand at 32° and glass beads at 25°: static ($F r = 0$), intermediate (grey,
  $0 < F r < beta_*$) and dynamic regimes at several thicknesses
  (`figures/ch02/fig2c_friction_law`).], width: 88%) <fig-friction>

== How it is reproduced: one finite-volume core
All time-dependent models of the repository (the dam break of this chapter, the 2-D avalanche
model of chapter 3, the axisymmetric cone model of chapter 4 and the 1-D roll-wave model of
chapter 5) are advanced by one driver, `thesislib.numerics.driver.Solver`: the semi-discrete
central scheme of Kurganov & Tadmor (2000), as in the thesis (ch. 3 section 4.1), with the
generalised minmod reconstruction of the primitive variables ($theta = 2$), the local speed
$a = max(|u| + c)$ of the two neighbouring cells ($c = sqrt(g h cos zeta)$), second-order
strong-stability-preserving Runge–Kutta stages, CFL number 0.225 and the thesis's wet/dry
threshold $h = 10^(-5)$ m. The friction laws have one implementation
(`thesislib.friction`), used by the steady theories, the solvers and the figures alike.
Three rules are this repository's own, and they decide whether static levees stay static:

/ Exact static friction: After the explicit part of each stage the momentum $bold(q)^*$ of a
  cell is projected, $bold(q) <- max(0, 1 - tau mu g cos zeta h \/ |bold(q)^*|) bold(q)^*$
  (`numerics.core.project_cell`). For a cell at rest at the start of the stage $mu$ is the
  maximum static friction $mu_"start" (h)$, so the cell keeps exactly zero momentum while the
  full discrete driving force (flux divergence, gravity, viscous terms) is at most
  $mu_"start" (h) g cos zeta h$, and otherwise starts to move in the direction of that force
  (ch. 3 eq. 2.6). For a moving cell $mu = mu_b(h, F r)$; a steady state balances exactly,
  whatever the step. The thesis capped its step at $10^(-4)$ s because its levees crept at a
  rate that scaled with the step; here the CFL condition alone sets it.
/ Held faces: Between two cells at rest the central scheme's numerical mass diffusion
  $-a (h^+ - h^-)\/2$ is dropped: mass never diffuses between static cells. Between a moving
  cell and a wet cell held at rest the mass diffusion acts at the moving cell's own normal
  speed $|u_n|$ instead of $a$ (the momentum diffusion keeps $a$). With the full speed, a
  levee-flank cell marginally above yield found a spurious equilibrium in which the mass
  diffusion cancelled its advective mass flux, and it crept for ever.
/ Slow faces: Between two moving cells that are both slower than $F r = beta_*$ (the
  velocity-weakening regime of the law) the mass diffusion is scaled by $max(F r)\/beta_*$,
  so it tends continuously to the held-face rule as the flow stops and is the standard one
  from $F r = beta_*$ up (`numerics.core.face_speeds`).

The tangential momentum flux is the mass flux times the upwind tangential velocity, and below
the wet/dry threshold only the momentum is set to zero, so the mass budget closes to
round-off. Every run checks its state after every step and redoes a step whose second stage
would make $h$ negative.

== Grids
The default configuration (`config/config.yaml`) is sized for a laptop; `config/paper.yaml`
runs the thesis's resolution; `config/test.yaml` is the small configuration of the test suite.
The comparison tables of the following chapters name the grid of every computed value.

#figure(
  {
    set text(size: 8pt)
    table(columns: (1.4fr, 1fr, 1fr, 1.6fr), inset: 3pt, align: left,
      stroke: (x, y) => if y == 0 { (bottom: 0.6pt) } else { (bottom: 0.2pt + luma(200)) },
      table.header[*model*][*default*][*thesis*][*domain*],
      [ch. 3 avalanche (2-D)], [250 × 75], [1000 × 300], [2.5 m × 0.3 m],
      [ch. 3 §4.5 Mangeney et al.], [220 × 100], [400 × 300], [2.2 m × 0.2 m],
      [ch. 4 cone (radial)], [$n_r$ = 2000], [$n_r$ = 2000], [$L_r$ = 508.4 mm from the apex],
      [ch. 5 roll waves (1-D)], [5000 cells], [50 000 cells], [5 m],
      [ch. 2 dam break (1-D)], [400 cells], [—], [1 m],
    )
  },
  caption: [The grids of the runs (from `config/config.yaml` and `config/paper.yaml`).],
) <tab-grids>

== Verification: the frictionless dam break
With $zeta = 0$, $mu = 0$ and $nu = 0$ the 1-D system has Ritter's (1892) analytic solution.
The same driver, run as the registered model `dambreak`, reproduces it
(@fig-ritter); the test suite checks the order of convergence and the volume budget.

#genfig("/figures/ch02/fig2_ritter_dambreak.png", [The frictionless dam break
  (2.1.58)–(2.1.59) over a dry bed against Ritter's (1892) solution (dashed), with the $L^1$
  error of $h$ (`figures/ch02/fig2_ritter_dambreak`).], width: 55%) <fig-ritter>
