// The face rules of the central scheme and the erosion-deposition period (helper `facerules`).
// Numbers come from the generated tables ch03/scheme_study and ch03/face_rules_1d.
#import "/paper/lib.typ": *

#let study = gencsv("/tables/ch03/scheme_study.csv")
#let line = gencsv("/tables/ch03/face_rules_1d.csv")
#let eff = gencsv("/tables/ch03/scheme_effects.csv")

== The face rules and the erosion–deposition period <sec-face-rules>

The time-dependent runs keep levees exactly static at the CFL step on the default grid
250 × 75 (on the finer grids the deposit still changes slowly after the drainage: below) with two
rules of the central scheme (`thesislib.numerics.core.face_speeds`). The *held-face rule*: no mass diffusion
between two cells at rest, and between a moving cell and a cell held at rest by friction the
mass diffuses at the moving cell's own normal speed $|u_n|$ instead of the local speed
$|u| + c$. The *slow-face rule*: between two moving cells both below $"Fr" = beta_*$, the
velocity-weakening range of the basal law, the mass diffusion is scaled by
$max("Fr") \/ beta_*$. Both are conservative and positivity-preserving and vanish as
$Delta x -> 0$ in smooth flow, and the momentum diffusion keeps the local speed. They are run
parameters (`held_face`, `slow_face`, both on by default); with both off every face has the
standard Kurganov–Tadmor local speeds, the scheme of the thesis (section 4.1), which capped the
step at $10^(-4)$ s instead. The 16 g/s regime is a stick-slip one, where a rule that vanishes
with the grid can still select which wave state a grid reaches, so the study measures the
erosion–deposition waves under four schemes: both rules, the slow-face rule off, the held-face
rule off, and both off.

=== A 1-D analogue, where convergence is affordable
The chapter-3 model on a line: the basal law of sand at 32° with $nu$ of (2.15), fed from an
empty line by the $y = 0$ section of the inflow (4.6), carrying $q = 10^(-4)$ m²/s, the
time-mean centre-line flux of the 2-D run at its probe. @tab-fr-1d gives the period, deposit
(10th percentile of $h$) and crest (90th percentile) at $x = 1.25$ m over 100–200 s for every
scheme on three grids. On the finest grid, $Delta x = 0.625$ mm, the period is
#cell(line, "rules 0.625 mm", "period_s", key: "case") s with both rules,
#cell(line, "slowoff 0.625 mm", "period_s", key: "case") s with the slow-face rule off,
#cell(line, "heldoff 0.625 mm", "period_s", key: "case") s with the held-face rule off and
#cell(line, "kt 0.625 mm", "period_s", key: "case") s with both off; on $Delta x = 2.5$ mm
the same four read #cell(line, "rules 2.5 mm", "period_s", key: "case"),
#cell(line, "slowoff 2.5 mm", "period_s", key: "case"),
#cell(line, "heldoff 2.5 mm", "period_s", key: "case") and
#cell(line, "kt 2.5 mm", "period_s", key: "case") s. A regression test
(`tests/analysis/test_face_rules_1d.py`) records the state each scheme reaches on a 1 cm grid.

#figure(gentable(line, keep: ("scheme", "dx_mm", "period_s", "period_std_s", "n_waves", "deposit_mm",
  "crest_mm", "arrival_s"), size: 6.5pt),
  caption: [The 1-D analogue of the 16 g/s run under each scheme and grid: wave period (median
  interval), its standard deviation and the number of intervals, deposit and crest [mm] at
  $x = 1.25$ m over 100–200 s, and the front arrival [s] (`tables/ch03/face_rules_1d.csv`).])
  <tab-fr-1d>

=== The 2-D runs
@tab-fr-2d gives the 2-D measurements: for qm16 the period, deposit and crest at
$x = 1.25$ m, $y = 0$ over 100–200 s and the front arrival; for qm85 the channel at 91 s and the
levee creep after the inflow stops. On the default 250 × 75 grid the period
is #cell(study, "ss_qm16_rules_default", "period_s", key: "run") s with both rules,
#cell(study, "ss_qm16_slowoff_default", "period_s", key: "run") s with the slow-face rule off,
#cell(study, "ss_qm16_heldoff_default", "period_s", key: "run") s with the held-face rule off and
#cell(study, "ss_qm16_kt_default", "period_s", key: "run") s with the standard KT speeds.
The rules exist for the static levees of qm85: continued for 2 s after the drainage under the
same scheme, the deposit's thickness changes at most at
#cell(study, "ss_qm85_rules_default", "dh_dt_um_s", key: "run") µm/s with both rules,
#cell(study, "ss_qm85_slowoff_default", "dh_dt_um_s", key: "run") µm/s with the slow-face rule
off, and #cell(study, "ss_qm85_kt_default", "dh_dt_um_s", key: "run") µm/s with both off, where
cells held at zero momentum still exchange mass by numerical diffusion.
The thesis's own simulated period is withheld in this copy of the thesis, so it is not
compared here; the experimental reference stays Takagi et al.'s (2011) 11.5 s, which every
scheme undershoots by a factor of two or more, as the thesis reports for its own simulation.
On twice the grid, 500 × 150, where all four schemes were run too, the period is
#cell(study, "ss_qm16_rules_2x", "period_s", key: "run") s with both rules,
#cell(study, "ss_qm16_slowoff_2x", "period_s", key: "run") s with the slow-face rule off,
#cell(study, "ss_qm16_heldoff_2x", "period_s", key: "run") s with the held-face rule off and
#cell(study, "ss_qm16_kt_2x", "period_s", key: "run") s with both off, and the deposit
#cell(study, "ss_qm16_rules_2x", "deposit_mm", key: "run"),
#cell(study, "ss_qm16_slowoff_2x", "deposit_mm", key: "run"),
#cell(study, "ss_qm16_heldoff_2x", "deposit_mm", key: "run") and
#cell(study, "ss_qm16_kt_2x", "deposit_mm", key: "run") mm. On the thesis grid, 1000 × 300
(`config/scheme_study_thesis.yaml`), qm16 ran under the four schemes as well: the period is
#cell(study, "ss_qm16_rules_thesis", "period_s", key: "run") s with both rules,
#cell(study, "ss_qm16_slowoff_thesis", "period_s", key: "run") s with the slow-face rule off,
#cell(study, "ss_qm16_heldoff_thesis", "period_s", key: "run") s with the held-face rule off and
#cell(study, "ss_qm16_kt_thesis", "period_s", key: "run") s with both off, and the deposit
#cell(study, "ss_qm16_rules_thesis", "deposit_mm", key: "run"),
#cell(study, "ss_qm16_slowoff_thesis", "deposit_mm", key: "run"),
#cell(study, "ss_qm16_heldoff_thesis", "deposit_mm", key: "run") and
#cell(study, "ss_qm16_kt_thesis", "deposit_mm", key: "run") mm. With the standard speeds the period
does not converge monotonically over the three grids, with both rules it falls, and the deposit with
the standard speeds rises towards that of the rules. With the standard speeds the drained qm85
levees are not static on the thesis grid either: 10 s after the inflow stops
#cell(study, "ss_qm85_kt_thesis", "moving_cells", key: "run") cells still move, and the
deposit continued for 2 s changes its thickness at up to
#cell(study, "ss_qm85_kt_thesis", "dh_dt_um_s", key: "run") µm/s.
With both rules the thesis-grid deposit is not yet at rest 10 s after the stop either:
#cell(study, "ss_qm85_rules_thesis", "moving_cells", key: "run") outer-flank cells that slumped in the
drainage still move, and its thickness changes at up to
#cell(study, "ss_qm85_rules_thesis", "dh_dt_um_s", key: "run") µm/s, more slowly than with the
standard speeds but faster than on 500 × 150
(#cell(study, "ss_qm85_rules_2x", "dh_dt_um_s", key: "run") µm/s) and 250 × 75
(#cell(study, "ss_qm85_rules_default", "dh_dt_um_s", key: "run") µm/s): a small defect of the held
levees that grows under refinement. Whether these cells come to rest later was not run.

#figure(gentable(study, keep: ("run", "nx", "ny", "period_s", "period_std_s", "deposit_mm", "crest_mm",
  "arrival_s", "H_mm", "W_cm", "W10_cm", "creep_pct", "dh_dt_um_s"), size: 6pt, lenient: true,
  widths: (2.6fr,) + (1fr,) * 12),
  caption: [The 2-D scheme study (`tables/ch03/scheme_study.csv`): runs
  `ss_<base>_<scheme>_<grid>` of `ch03: scheme_study:` in the config. qm16: period [s], its
  standard deviation, deposit and crest [mm] at $x = 1.25$ m over 100–200 s, front arrival [s];
  qm85: thickness $H$ [mm], moving width $W$ and $W_(10%)$ [cm] at 91 s, the largest speed at
  110 s [% of the BVP $overline(u)(0)$] and the largest rate of change of the deposit's
  thickness [µm/s] when it is continued for 2 s under the same scheme.]) <tab-fr-2d>

=== What each rule does, and how it converges
@tab-fr-effects separates the two rules. Where all four schemes were run, the main effect of a
rule is the mean change when it is switched on, with the other rule on or off. On 250 × 75 the
held-face rule lengthens the period by
#cell(eff, "2-D qm16, 250 x 75, period", "held effect", key: "case", digits: 2) s and thickens the
deposit by #cell(eff, "2-D qm16, 250 x 75, deposit", "held effect", key: "case", digits: 2) mm;
the slow-face rule by #cell(eff, "2-D qm16, 250 x 75, period", "slow effect", key: "case", digits: 2) s
and #cell(eff, "2-D qm16, 250 x 75, deposit", "slow effect", key: "case", digits: 2) mm. On
500 × 150 the held-face rule's effects fall to
#cell(eff, "2-D qm16, 500 x 150, period", "held effect", key: "case", digits: 2) s and
#cell(eff, "2-D qm16, 500 x 150, deposit", "held effect", key: "case", digits: 2) mm, and the
slow-face rule moves the period by
#cell(eff, "2-D qm16, 500 x 150, period", "slow effect", key: "case", digits: 1) s, less than the
spread of the wave intervals. Both rules together minus the standard speeds fall by the factors
#cell(eff, "2-D qm16, 500 x 150, period", "gap ratio", key: "case", digits: 2) (period) and
#cell(eff, "2-D qm16, 500 x 150, deposit", "gap ratio", key: "case", digits: 2) (deposit) when the
grid is halved. The two quantities converge from opposite sides. The period with the standard
speeds hardly moves between the grids, and the period with the rules falls towards it. The deposit
with the rules hardly moves, and the deposit with the standard speeds rises towards it. On a coarse
grid the rules are the better scheme for the deposit and the worse one for the period.

#figure(gentable(eff, keep: ("model", "grid", "quantity", "schemes", "min", "max", "spread_pct",
  "rules - kt", "held effect", "slow effect", "gap ratio"), size: 6pt, lenient: true,
  widths: (1.2fr, 2.4fr, 1.1fr, 2fr) + (0.8fr,) * 7),
  caption: [The face rules' effect per grid (`tables/ch03/scheme_effects.csv`): range of the
  period [s], deposit and crest [mm] over the schemes run, its spread in % of the mean, both rules
  minus the standard KT speeds, the main effect of each rule where all four schemes were run, and
  the ratio of |rules − KT| to that on the next coarser grid.]) <tab-fr-effects>

=== The default scheme
What counts is whether the converged period and deposit depend on the rules. In the 1-D
analogue they do not: the spread between the schemes, several per cent on a 1 cm grid, shrinks
under refinement, and on $Delta x = 0.625$ mm the four periods agree to within a per cent and the
deposits, #cell(line, "rules 0.625 mm", "deposit_mm", key: "case", digits: 4) mm with both rules
and #cell(line, "kt 0.625 mm", "deposit_mm", key: "case", digits: 4) mm with both off, to a few
micrometres. In 2-D the scheme dependence shrinks the same way from 250 × 75 to 500 × 150
(@tab-fr-effects). The candidate ways to keep the levees static without touching the flowing
dynamics come down to the split of @tab-fr-effects. Restricting the rules to faces that touch
held cells is the held-face rule alone (scheme `slowoff`), which behaves nearly like both rules.
The held-face rule is at once what holds the drained qm85 deposit and the source of the
coarse-grid period shift. Continued for 2 s after the drainage on 500 × 150, the deposit's
thickness changes at most at #cell(study, "ss_qm85_rules_2x", "dh_dt_um_s", key: "run") µm/s with
both rules and at #cell(study, "ss_qm85_kt_2x", "dh_dt_um_s", key: "run") µm/s with both off.
The slow-face rule, a criterion on the flow rather than on the held cells, changes neither much.
No scheme was found that keeps the first effect without the second on a coarse grid. The rules
also bring the moving width at 91 s closer to the steady theory's
#cell(study, "ss_qm85_rules_2x", "W_bvp_cm", key: "run") cm on the two coarser grids:
#cell(study, "ss_qm85_rules_default", "W_cm", key: "run") and
#cell(study, "ss_qm85_rules_2x", "W_cm", key: "run") cm with both rules,
#cell(study, "ss_qm85_kt_default", "W_cm", key: "run") and
#cell(study, "ss_qm85_kt_2x", "W_cm", key: "run") cm with both off (on 250 × 75 and 500 × 150); on
1000 × 300 the two schemes give the same channel
(#cell(study, "ss_qm85_rules_thesis", "W_cm", key: "run") and
#cell(study, "ss_qm85_kt_thesis", "W_cm", key: "run") cm).
The scheme dependence shrinks under refinement, and the rules are what keeps levees static at the
CFL step (exactly on 250 × 75; after the drainage on the finer grids the deposit still changes, but
at a small fraction of the rate with the standard speeds), so *the default stays both rules*. The trade-off: on a given grid the 16 g/s
period and deposit carry the scheme dependence of @tab-fr-effects, and the comparison rows of the
period and deposit quote it for their grid. `held_face: false, slow_face: false`, the standard KT
speeds of the thesis, stays available for comparison. With them the period is
#cell(study, "ss_qm16_kt_default", "period_s", key: "run") s on 250 × 75,
#cell(study, "ss_qm16_kt_2x", "period_s", key: "run") s on 500 × 150 and
#cell(study, "ss_qm16_kt_thesis", "period_s", key: "run") s on 1000 × 300, where the thesis's own
value is withheld in this copy. Both rules minus the standard speeds are
#cell(eff, "2-D qm16, 1000 x 300, period", "rules - kt", key: "case", digits: 2) s in the period and
#cell(eff, "2-D qm16, 1000 x 300, deposit", "rules - kt", key: "case", digits: 2) mm in the deposit on
1000 × 300, against
#cell(eff, "2-D qm16, 500 x 150, period", "rules - kt", key: "case", digits: 2) s and
#cell(eff, "2-D qm16, 500 x 150, deposit", "rules - kt", key: "case", digits: 2) mm on 500 × 150 and
#cell(eff, "2-D qm16, 250 x 75, period", "rules - kt", key: "case", digits: 2) s and
#cell(eff, "2-D qm16, 250 x 75, deposit", "rules - kt", key: "case", digits: 2) mm on 250 × 75. On
the thesis grid the period's gap is about one standard deviation of the wave intervals; the
deposit's, about 1 %, hardly shrank from 500 × 150. The thesis-configuration run with both rules
(to 300 s, other output times; its period over 150–300 s is in @tab-ch3-sim), measured over the
study's 100–200 s on its result file, gives the study run's period and deposit to three digits.
