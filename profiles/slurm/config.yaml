# Cluster profile (SLURM).  Install the executor plugin (`pip install -e ".[cluster]"`), then
#   snakemake --workflow-profile profiles/slurm --configfile config/paper.yaml
# Each simulation is its own job, one rule per model (simulate_<model>); figures, tables,
# notebooks and summaries are short single-core jobs.  Checkpoints every 2 minutes mean a job
# that hits its runtime limit resumes where it stopped when resubmitted (`--rerun-incomplete`).
#
# Sizes for the thesis resolution (config/paper.yaml).  Measured where the runs have been made,
# scaled from measured runs on finer-than-default grids otherwise (a run's cost scales with cells
# times steps; the step with the smallest cell), on the project's 2-core machine:
#   cone nr = 2000 (measured, reproduced/paper/ch04_comparison.csv): 1-13 s per run, 139 s for all 33;
#   avalanche2d 500 x 150 (measured, reproduced/scheme_study/ch03_scheme_study.csv, 2 threads):
#     qm16 to 200 s 764 s, qm85 (110 s) 510-527 s;  1000 x 300, the thesis grid (measured,
#     reproduced/paper/ch03_comparison.csv): qm85 2918 s (237 006 steps; one thread to t = 50 s,
#     then 2), mangeney2007 (400 x 300) 1418 s on one thread; qm85 cost 3.7 times its 500 x 150 run
#     (792 s), not the 8 times assumed before; qm16 3931 s on 2 threads (552 687 steps, 3.9 times its
#     500 x 150 run); flux_change (200 s) 8349 s (439 853 steps; 2 threads and one thread, partly beside
#     another run; about 1.6 h on 2 threads alone, docs/performance.md section 4);
#   rollwaves1d 50 000 cells (measured, reproduced/paper/ch05_comparison.csv): a01 4529 s
#     (663 927 steps) and a05 4728 s (711 103 steps) side by side, one thread each, on a busy machine (6.6-6.8 ms per
#     step), random_phi08 2807 s (1 098 242 steps, 2.6 ms per step, beside one other run),
#     random_phi04 4153 s on 2 threads; the fully coupled twins <run>_local (measured,
#     reproduced/paper/ch05_coupling_comparison.csv, one thread beside one or two other runs): a01_local
#     3518 s, a05_local 4711 s, random_phi08_local 7930 s (1 047 861 steps), random_phi04_local 6614 s (1 044 926 steps; its last 15 s on 2 threads).
#     At nx >= 20 000 the model runs its parallel kernels, whose
#     results do not depend on the thread count (tests/models/test_rollwaves1d.py), so more threads
#     may be set here;
#   cone2d 508 x 512 (measured, reproduced/cone2d_study/, one thread): about 22 min per 30-s run;
#     508 x 768 (measured, reproduced/paper/ch04_cone2d_comparison.csv, one thread beside another run):
#     26-38 min per 30-s run, 0.44 GB resident;  dambreak: seconds.
# The runtimes below leave a factor 2-4 over these.  The wall time of every run is recorded in its
# result file (info: wall_s_total, summed over checkpoint restarts) and in the headers of the
# committed summaries reproduced/paper/*.csv; the runtimes here are 4-7 times the longest measured run.  Memory:
# the 2-D runs keep their output frames (qm16: 90 frames x 3 fields x 300 000 cells in float32 =
# 0.32 GB) until the result is written.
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
