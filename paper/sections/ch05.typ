#import "/paper/lib.typ": *

= Bidisperse roll waves (thesis chapter 5) <sec-ch05>

== What the thesis claims
Chapter 5 (Viroulet, Baker, Rocha, Johnson, Kokelaar & Gray 2018) studies roll waves in a
mixture of small and large grains on a 3.3 m chute: the waves segregate the mixture, the large
grains gather at the wave fronts, and mixtures richer in large grains are slower (section 2;
measured speeds 0.42 ± 0.035 m/s for the 80/20 and 0.34 ± 0.02 m/s for the 40/60
small/large mixture). The model couples the depth-averaged bulk equations (3.9)–(3.10) with the
dynamic friction law of Pouliquen & Forterre (2002) (3.12), mixture coefficients (3.14)–(3.17)
(table 5.1) and the large-particle transport equation (3.7) with the segregation flux
$G = A phi (1 - phi)$ of a linear velocity profile with shear $A$. The claims:

- *Inviscid travelling roll waves* (section 4): the waves of a fixed critical thickness $h^*$
  all travel at $u_w$ (4.14) (fig. 5.6); waves above $h^*_"min" = 2 L gamma \/(3 beta)$ (4.21)
  exist (the Forterre & Pouliquen 2003 threshold $F r > 2\/3$); waves with the flux of a steady
  uniform inflow $h_0$ form a one-parameter family bounded by $h^*_"max"$ (4.27) (figs 5.7–5.8).
- *Concentration waves* (section 5): the concentration has three regimes on a wave —
  continuous, full internal shock and partial internal shock — depending on where the
  bifurcation thickness $h_b$ (5.14) lies (figs 5.9–5.10), and a phase diagram in frequency
  and shear (fig. 5.11).
- *Time-dependent simulations* (section 6, figs 5.12–5.15) agree with the travelling waves, show
  the concertina motion of tracers and, for random forcing, waves larger than the experiments'.
- *Viscous travelling waves* (appendix A, figs 5.16–5.17) are almost identical to the inviscid
  ones.

== How it is reproduced
The travelling-wave theory is `thesislib.rollwaves`: the profile ODE (4.17) with the factor of
the critical point cancelled exactly, the quadrature $xi(h)$ in $log(h - h_"min")$, the flux
matching (4.23)–(4.26), the concentration roots (5.3)–(5.5) and the viscous boundary-value
problem (A 6)–(A 10) by continuation. The PDE runs are the model `rollwaves1d` on the shared
core (KT1D with Dirichlet inflow and free outflow, the small-particle and tracer
concentrations advected with the KT mass flux times the upwind $g(phi) = phi - G(phi)$; the
free-surface speed $(1 + A) overline(u)$ enters the CFL step) on 5 m with 5000 cells by
default and the thesis's 50 000 in `config/paper.yaml`, $nu = 10^(-3)$ m#super[3/2]/s as the
thesis states for these runs.

#figure(gentable(gencsv("/tables/ch05/table5_1_parameters.csv")),
  caption: [Chapter 5 table 1: pure-phase parameters of the small and large particles
  (`tables/ch05/table5_1_parameters.csv`).])

== Reproduced figures
#genfig("/figures/ch05/fig5_7_same_flux_family.png", [Fig. 5.7 reproduced: the family of
  roll waves with the flux of a steady uniform inflow $h_0$ = 2 mm, $phi_0$ = 0.5; crosses:
  $h^*$; dashed: $h_"min"$, $h_"max"$. The family is cut where the wavelength reaches the
  3.3 m of the chute (@sec-deviations) (`figures/ch05/fig5_7_same_flux_family`).], width: 70%)

#genfig("/figures/ch05/fig5_8_amplitude_speed_wavelength.png", [Fig. 5.8 reproduced: amplitude
  against (a) wave speed and (b) wavelength for the families from $h_0$ = 2 mm; shaded: the
  measured speeds of the two mixtures (`figures/ch05/fig5_8_amplitude_speed_wavelength`).])

#genfig("/figures/ch05/fig5_10_concentration_regimes.png", [Fig. 5.10 reproduced: the three
  concentration regimes on one wave for $A$ = 0.2, 0.6 and 0.9
  (`figures/ch05/fig5_10_concentration_regimes`).], width: 62%)

#genfig("/figures/ch05/fig5_11_phase_diagram.png", [Fig. 5.11 reproduced: classes of
  travelling-wave solutions from the inflow $h_0$ = 2 mm, $phi_0$ = 0.8 against frequency and
  shear (`figures/ch05/fig5_11_phase_diagram`).], width: 58%)

#genfig("/figures/ch05/fig5_12_pde_periodic.png", [Fig. 5.12 reproduced: PDE runs at $t$ = 20 s
  with a 2 Hz inflow perturbation, (a) $A$ = 0.1, (b) $A$ = 0.5; (c, d) the last wave against
  the flux- and frequency-matched inviscid travelling wave (red)
  (`figures/ch05/fig5_12_pde_periodic`).])

#genfig("/figures/ch05/fig5_14_pde_random_spacetime.png", [Fig. 5.14 reproduced: space–time
  plots of runs with a pseudo-random inflow perturbation, (a) $phi_0$ = 0.8, (b) $phi_0$ = 0.4
  (`figures/ch05/fig5_14_pde_random_spacetime`).], width: 85%)

#genfig("/figures/ch05/fig5_17_viscous_vs_inviscid.png", [Fig. 5.17 reproduced: viscous
  against inviscid travelling waves of wavelength 0.3 m and the same inflow flux
  (`figures/ch05/fig5_17_viscous_vs_inviscid`).])

== Comparison
@tab-ch5-pde compares the simulated waves with the inviscid travelling waves of the same inflow
flux and forcing frequency (periodic runs) or front spacing (random runs), and the random runs
with the measured speeds and amplitudes.

#figure(gentable(gencsv("/tables/ch05/pde_wave_comparison.csv"), size: 6.5pt,
    widths: ("run": 0.9fr, "quantity": 1.6fr, "PDE": 1.1fr, "PDE (thesis grid)": 1.1fr,
      "inviscid travelling wave": 1fr, "experiment": 0.8fr, "note": 2.2fr),
    keep: ("run", "quantity", "PDE", "PDE (thesis grid)", "inviscid travelling wave", "experiment", "note"),
    lenient: true),
  caption: [Section 6: PDE runs against the inviscid travelling waves and the experiments
  (`tables/ch05/pde_wave_comparison.csv`; grid in column `note`). `PDE (thesis grid)`: the same
  runs on the thesis's 50 000 cells, from the committed summary `reproduced/paper/ch05_comparison.csv`
  (empty where it has not been made).]) <tab-ch5-pde>
