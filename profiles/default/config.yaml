# Workflow profile picked up automatically by `snakemake` in this folder.
cores: all
printshellcmds: true
rerun-incomplete: true
show-failed-logs: true
