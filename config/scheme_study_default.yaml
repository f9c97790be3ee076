# The face-rule scheme study on the default grid (issue 16): the 8 runs ss_<base>_<scheme>_default
# (qm16 to 200 s and qm85, each under the four schemes; about 25 min on 2 cores) and the 1-D analogue on
# dx = 2.5, 1.25, 0.625 mm (about 25 min on one core).  Use with
#   snakemake --cores all --configfile config/scheme_study_default.yaml
# (with config/scheme_study_2x.yaml after it for the 500 x 150 runs too).
ch03:
  scheme_study:
    grids:
      default: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, slowoff, heldoff, kt]}
    line_dx_mm: [2.5, 1.25, 0.625]
