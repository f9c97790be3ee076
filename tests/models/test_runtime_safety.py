"""No silent nonsense, no lost progress (thesislib.models.runner):

* the state check stops a run whose state holds h < 0 or a value that is not finite, with an
  error naming the time, the cell and the variable, and no result file;
* SIGINT/SIGTERM during ``thesislib simulate`` write a checkpoint at the end of the step and
  exit non-zero, leaving no temporary files; ``--restart`` completes the run bit for bit;
* a simulated-time cadence writes checkpoints without changing the result;
* a truncated or foreign checkpoint gives one line saying what to delete (exit 2)."""

from __future__ import annotations

import json
import math
import re
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from thesislib import results
from thesislib.models import avalanche2d as av
from thesislib.models.runner import CheckpointError, Runner, StateError
from thesislib.numerics.solver import KT2D

from test_runner import Clock, ClockParams  # tests/models is on sys.path (pytest rootdir mode)

# a 40 x 8 chute fed at 85 g/s: ~50 steps per simulated second, ~1 ms each
RUN = dict(material="sand", zeta_deg=32.0, Lx=2.5, Ly=0.3, nx=40, ny=8, R=0.13, x0=0.3,
           schedule_gs=[[0, 85]], output_times=[1.0], probes=[[1.0, 0.0]])


def _params(**kw):
    return av.Avalanche2DParams.from_dict({**RUN, "t_end": 2.0, **kw})


def _break_at(monkeypatch, t_bad, cell, field, value):
    """Make the KT2D update write ``value`` into interior ``cell`` of ``field`` (0: h, 1: hu)
    in the second stage of the first step that ends after ``t_bad``."""
    orig = KT2D._stage_update

    def broken(self, U0, U, a0, a1, dt, qsrc, Uout):
        orig(self, U0, U, a0, a1, dt, qsrc, Uout)
        if a0 == 0.5 and self.t + dt > t_bad:
            Uout[field][cell[0] + 2, cell[1] + 2] = value

    monkeypatch.setattr(KT2D, "_stage_update", broken)


@pytest.mark.parametrize("field, value, text", [(0, -1e-3, "h = -0.001 in cell (7, 3) (h < 0)"),
                                                (1, math.nan, "hu = nan in cell (7, 3) (not finite)"),
                                                (0, math.inf, "h = inf in cell (7, 3) (not finite)")])
def test_state_check_stops_the_run_and_writes_no_result(tmp_path, monkeypatch, field, value, text):
    _break_at(monkeypatch, 0.5, (7, 3), field, value)
    out = tmp_path / "r.nc"
    with pytest.raises(StateError) as err:
        av.run(_params(), out=out, progress=False)
    msg = str(err.value)
    assert text in msg and "\n" not in msg
    t = float(msg.split("at t = ")[1].split(" s")[0])
    assert 0.5 < t < 0.6  # the end of the step that made the state (steps of ~0.02 s)
    assert not out.exists() and not list(tmp_path.iterdir())


def test_state_check_passes_an_admissible_run():
    res = av.run(_params(), progress=False)
    assert res["final_h"].min() >= 0.0 and np.all(np.isfinite(res["final_hu"]))


def _cli(tmp_path, *extra, t_end=20.0):
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"ch03": {"simulations": {"defaults": RUN, "runs": {"r": {"t_end": t_end}}}}}))
    env = {**os.environ, "NUMBA_NUM_THREADS": "1"}
    return [sys.executable, "-m", "thesislib.cli", "simulate", "avalanche2d", "--config", str(cfg), "--run", "r",
            "--no-progress", "--threads", "1", *extra], env


def _arrays(path):
    d = results.load(path)
    d.pop("info")
    return d


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_signal_writes_a_checkpoint_and_restart_is_bit_for_bit(tmp_path, sig):
    ck, out = tmp_path / "r.ckpt.npz", tmp_path / "r.nc"
    cmd, env = _cli(tmp_path, "--out", str(out), "--checkpoint", str(ck), "--checkpoint-every-sim", "0.5")
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not ck.exists() and proc.poll() is None and time.monotonic() - t0 < 120:
        time.sleep(0.02)
    mtime = ck.stat().st_mtime_ns
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + sig, err
    last = err.strip().splitlines()[-1]
    assert f"interrupted by {signal.Signals(sig).name} at t = " in last and "--restart" in last
    assert ck.is_file() and ck.stat().st_mtime_ns >= mtime and not out.exists()
    assert not [f for f in tmp_path.iterdir() if ".tmp" in f.name]
    t_int = float(last.split("at t = ")[1].split(" s")[0])
    assert 0.0 < t_int < 20.0
    with np.load(ck) as z:  # the checkpoint holds the state at the end of the interrupted step
        assert json.loads(str(z["solver"]))["t"] == pytest.approx(t_int, rel=1e-5)
    # --restart completes the run: the same result as an uninterrupted one
    res = subprocess.run(cmd + ["--restart"], env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert out.is_file() and not ck.exists()
    full = tmp_path / "full.nc"
    res = subprocess.run(_cli(tmp_path, "--out", str(full))[0], env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    a, b = _arrays(full), _arrays(out)
    assert sorted(a) == sorted(b)
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert not [f for f in tmp_path.iterdir() if ".tmp" in f.name]


def test_simulated_time_cadence_checkpoints_and_changes_nothing(tmp_path):
    ck = tmp_path / "ck.npz"
    written = []
    orig = Runner.write_checkpoint

    def spy(self, path):
        written.append(self.solver.t)
        orig(self, path)

    p = _params(t_end=3.0)
    plain = av.run(p, progress=False)
    Runner.write_checkpoint = spy
    try:
        ckd = av.run(p, progress=False, checkpoint=ck, checkpoint_every=1e9, checkpoint_every_sim=1.0)
    finally:
        Runner.write_checkpoint = orig
    # one checkpoint at the first step at or after 1 s and 2 s (not at the end: the run is complete)
    assert len(written) == 2 and 1.0 <= written[0] < 1.05 and 2.0 <= written[1] < 2.05
    for k, v in plain.items():
        if isinstance(v, np.ndarray):
            assert np.array_equal(v, ckd[k]), k


def _clock_checkpoint(tmp_path):
    s = Clock()
    r = Runner(s, ClockParams(t_end=1.0), trackers=[], events=(1.0,))
    r.run(checkpoint=tmp_path / "ck.npz", progress=False, stop_after_steps=3)
    return tmp_path / "ck.npz"


def test_foreign_and_truncated_checkpoints_give_one_line(tmp_path):
    ck = _clock_checkpoint(tmp_path)
    cmd, env = _cli(tmp_path, "--out", str(tmp_path / "r.nc"), "--checkpoint", str(ck), "--restart", t_end=1.0)
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 2
    assert res.stderr.strip().splitlines() == [
        f"thesislib: error: checkpoint {ck} was written by another run/model (different parameters); "
        "delete it to start afresh"]
    data = ck.read_bytes()
    for cut in (len(data) // 2, 10, 0):
        ck.write_bytes(data[:cut])
        res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        assert res.returncode == 2
        lines = res.stderr.strip().splitlines()
        assert len(lines) == 1 and f"checkpoint {ck} is truncated or unreadable" in lines[0], res.stderr
        assert lines[0].endswith("delete it to start afresh")
    assert not (tmp_path / "r.nc").exists()


def test_runner_refuses_a_truncated_checkpoint_in_process(tmp_path):
    ck = _clock_checkpoint(tmp_path)
    ck.write_bytes(ck.read_bytes()[:-40])
    r = Runner(Clock(), ClockParams(t_end=1.0), trackers=[], events=(1.0,))
    with pytest.raises(CheckpointError, match="truncated or unreadable"):
        r.run(restart=ck, progress=False)


def test_stale_tmp_files_of_dead_writers_are_removed(tmp_path):
    ck = tmp_path / "ck.npz"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".ck.npz.{dead.pid}.tmp.npz"
    stale.write_bytes(b"half")
    live = tmp_path / f".ck.npz.{os.getppid()}.tmp.npz"  # a writer that still runs: kept
    live.write_bytes(b"busy")
    r = Runner(Clock(), ClockParams(t_end=1.0), trackers=[], events=(1.0,))
    r.run(checkpoint=ck, progress=False, stop_after_steps=2)
    assert ck.is_file() and not stale.exists() and live.exists()


@pytest.mark.parametrize("model", ["cone", "rollwaves1d"])
def test_state_check_in_the_1d_models(tmp_path, monkeypatch, model):
    """The same check in the radial (cone) and 1-D (roll waves) models: the variable names are theirs."""
    from thesislib.models import cone
    from thesislib.models import rollwaves1d as rw1
    from thesislib.numerics.ktradial import KTRadial

    # the stage hook that writes the new state: the driver's _stage_update for the cone; the roll-wave
    # model's own _stage (one blocked pass, kt1d_scalars.stage)
    cls, hook = (KTRadial, "_stage_update") if model == "cone" else (rw1.RollWaveSolver, "_stage")
    orig = getattr(cls, hook)
    field, value, text = (1, math.nan, "hu = nan in cell (17,) (not finite)") if model == "cone" else \
        (0, -2e-3, "h = -0.002 in cell (17,) (h < 0)")

    def broken(self, U0, U, a0, a1, dt, qsrc, Uout):
        rates = orig(self, U0, U, a0, a1, dt, qsrc, Uout)
        if a0 == 0.5 and self.t + dt > 0.1:
            Uout[field][17 + 2] = value
        return rates

    monkeypatch.setattr(cls, hook, broken)
    out = tmp_path / "r.nc"
    if model == "cone":
        p = cone.ConeParams(Q=30e-6, nr=400, t_end=0.3)
        run = cone.run
    else:
        p = rw1.RollWaves1DParams(nx=200, Lx=0.5, perturbation="none", t_end=0.3)
        run = rw1.run
    with pytest.raises(StateError, match=re.escape(text)):
        run(p, out=out, progress=False)
    assert not out.exists()


@pytest.mark.parametrize("flag, value", [("--checkpoint-every", "0"), ("--checkpoint-every-sim", "-1")])
def test_checkpoint_intervals_are_validated(tmp_path, capsys, flag, value):
    from thesislib.cli import main

    cmd, _ = _cli(tmp_path, "--out", str(tmp_path / "r.nc"), flag, value)
    assert main(cmd[3:]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"thesislib: error: {flag} must be")
