# Overlay of config/config.yaml: the face-rule scheme study on the thesis grid 1000 x 300 (about
# an hour or more per run on 2 cores; made so far: ss_qm16_kt_thesis, 363 390 steps in 5153 s on one
# thread beside another run, in reproduced/scheme_study/ch03_scheme_study.csv):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml config/scheme_study_thesis.yaml \
#       -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      thesis: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, kt]}
