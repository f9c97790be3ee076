"""The cluster path: a dry run of the thesis-resolution workflow through the SLURM profile.

`snakemake -n --workflow-profile profiles/slurm --configfile config/paper.yaml` with
snakemake-executor-plugin-slurm (the ``cluster`` extra, also in ``test``): every job is
planned, and each model's simulations get the threads, runtime and memory the profile sets."""

import re
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def test_slurm_profile_dry_run_sizes_every_simulation():
    prof = yaml.safe_load((ROOT / "profiles/slurm/config.yaml").read_text())
    res = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--workflow-profile", "profiles/slurm",
         "--configfile", "config/paper.yaml"],
        cwd=ROOT, capture_output=True, text=True, timeout=300,
    )
    out = res.stdout + res.stderr
    assert res.returncode == 0, out[-3000:]
    jobs = re.split(r"\n(?=rule \S+:)", out)
    seen = set()
    for block in jobs:
        m = re.match(r"rule (simulate_\w+):", block)
        if not m:
            continue
        rule = m.group(1)
        seen.add(rule)
        want = prof["set-resources"][rule]
        res_line = next(ln for ln in block.splitlines() if ln.strip().startswith("resources:"))
        assert f"runtime={want['runtime']}" in res_line, (rule, res_line)
        assert f"mem_mb={want['mem_mb']}" in res_line, (rule, res_line)
        assert f"cpus_per_task={want['cpus_per_task']}" in res_line, (rule, res_line)
        threads = re.search(r"--threads (\d+)", block)
        assert threads and int(threads.group(1)) == prof["set-threads"][rule], (rule, block[-400:])
    # every model with runs in the paper config is planned, and the profile sizes every model rule
    assert {"simulate_avalanche2d", "simulate_rollwaves1d", "simulate_cone"} <= seen
    assert seen <= set(prof["set-resources"]) and seen <= set(prof["set-threads"])
