# Overlay of config/config.yaml: the face-rule scheme study on the thesis grid 1000 x 300 (hours
# per run on 2 cores; not run yet):
#   snakemake --cores all --configfile config/scheme_study_2x.yaml config/scheme_study_thesis.yaml \
#       -- tables/ch03/scheme_study.csv
ch03:
  scheme_study:
    grids:
      thesis: {qm16: [rules, slowoff, heldoff, kt], qm85: [rules, kt]}
