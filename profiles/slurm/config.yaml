# Cluster profile (SLURM).  Install the executor plugin (`pip install -e ".[cluster]"`), then
#   snakemake --workflow-profile profiles/slurm --configfile config/paper.yaml
# Each simulation is its own job, one rule per model (simulate_<model>); figures, tables,
# notebooks and summaries are short single-core jobs.  Checkpoints every 2 minutes mean a job
# that hits its runtime limit resumes where it stopped when resubmitted (`--rerun-incomplete`).
#
# Sizes for the thesis resolution (config/paper.yaml).  The runtimes are ESTIMATES until the
# paper runs have been made: cell updates per second from `thesislib bench` on a 2-core machine
# (2-D: 2.2e7/s on 2 threads, 1.2e7/s on one; 1-D: 1.1e7-1.4e7/s on one thread) times cells times
# steps (the time step scales with the smallest cell: 4x the default grid's steps for the 2-D
# thesis grid, 10x for the 1-D one), with a factor 2 margin:
#   avalanche2d 1000 x 300: qm85 ~1 h, flux_change ~1.6 h, qm16 ~1.8 h, mangeney2007 ~0.5 h on 2 cores;
#   rollwaves1d 50 000 cells: 0.7-1.1 h on one core (docs/performance.md);  cone nr = 2000: under 10 s;
#   cone2d 508 x 768: ~20x the default 212 x 256 run's 2 CPU minutes, ~40 min;  dambreak: seconds.
# The wall time of every run made is recorded in its result file (info: wall_s_total, summed over
# checkpoint restarts) and in the headers of the committed summaries reproduced/paper/*.csv: set
# the runtimes from those once they exist.  Memory: the 2-D runs keep their output frames
# (qm16: 90 frames x 3 fields x 300 000 cells in float32 = 0.32 GB) until the result is written.
executor: slurm
jobs: 100
cores: 256          # at most this many cores requested from the scheduler at once (and the cap on a job's threads)
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: "standard"
  runtime: 30        # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-threads:
  simulate_avalanche2d: 4
  simulate_rollwaves1d: 1
  simulate_cone: 1
  simulate_cone2d: 1
  simulate_dambreak: 1
set-resources:
  simulate_avalanche2d:
    runtime: 480
    mem_mb: 4000
    cpus_per_task: 4
  simulate_rollwaves1d:
    runtime: 300
    mem_mb: 2000
    cpus_per_task: 1
  simulate_cone:
    runtime: 15
    mem_mb: 1000
    cpus_per_task: 1
  simulate_cone2d:
    runtime: 180
    mem_mb: 4000
    cpus_per_task: 1
  simulate_dambreak:
    runtime: 5
    mem_mb: 1000
    cpus_per_task: 1
  notebook:
    runtime: 60
    mem_mb: 8000
    cpus_per_task: 1
