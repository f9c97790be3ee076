# Example cluster profile: `pip install snakemake-executor-plugin-slurm`, then
#   snakemake --workflow-profile profiles/slurm --configfile config/paper.yaml
# Each simulation is its own job; figures and tables are cheap local rules.
executor: slurm
jobs: 100
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: "standard"
  runtime: 120        # minutes
  mem_mb: 4000
  cpus_per_task: 2
set-resources:
  simulate:
    runtime: 720
    cpus_per_task: 4
