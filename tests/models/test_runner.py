"""The one run loop (thesislib.models.runner) on a solver whose state is its own time, u(t) = t
(du/dt = 1, exact for any step): steps land on the event times exactly, frames are taken at
the output times, series at every step or every given interval, and a run interrupted by
the step budget and restarted from its checkpoint gives the uninterrupted record bit for bit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from thesislib.models.base import ModelParams
from thesislib.models.runner import Callback, Frames, Runner, Series


@dataclasses.dataclass(frozen=True)
class ClockParams(ModelParams):
    MODEL = "clock"
    t_end: float = 1.0
    output_times: tuple = ()
    cfl: float = 0.225
    theta: float = 2.0
    h_dry: float = 1e-5
    dt_max: float | None = None
    output_dtype: str = "float64"
    name: str = ""


class Clock:
    """du/dt = 1 with a fixed step 0.07 s (shortened to land on an event)."""

    def __init__(self):
        self.t, self.u, self.nsteps, self.binding = 0.0, np.zeros(1), 0, {"cfl": 0, "event": 0}

    def step(self, dt_limit=None):
        dt, reason = (0.07, "cfl") if dt_limit is None or dt_limit > 0.07 else (dt_limit, "event")
        self.u = self.u + dt
        self.t += dt
        self.nsteps += 1
        self.binding[reason] += 1
        return dt, reason

    def get_state(self):
        return (self.u.copy(),)

    def set_state(self, u):
        self.u = np.array(u)

    def state_dict(self):
        return {"t": self.t, "nsteps": self.nsteps, "binding": dict(self.binding)}

    def load_state_dict(self, d):
        self.t, self.nsteps, self.binding = d["t"], d["nsteps"], dict(d["binding"])


def _run(tmp_path=None, stop=None, restart=None):
    p = ClockParams(t_end=1.0, output_times=(0.0, 0.25, 0.5, 1.0))
    s = Clock()
    released = []

    def release(run):
        if not run.record["released"] and s.t >= 0.3:
            run.record["released"] = s.t
            released.append(s.t)

    tr = [Series("every", lambda: s.u.copy(), (1,), t_key="s_t", v_key="s_v"),
          Series("coarse", lambda: s.u.copy(), (1,), t_key="c_t", v_key="c_v", every_s=0.2),
          Callback("release", release),
          Frames("frames", p.output_times, record=lambda: {"t": s.t, "u": s.u[0]},
                 items={"t": ((), float), "u": ((), float)})]
    r = Runner(s, p, trackers=tr, events=(0.25, 0.3, 0.5, 1.0), record={"released": 0.0})
    ck = None if tmp_path is None else tmp_path / "ck.npz"
    done = r.run(checkpoint=ck, restart=restart, progress=False, stop_after_steps=stop)
    return done, r, ck


def test_steps_land_on_events_and_frames_record_the_exact_state():
    done, r, _ = _run()
    assert done and r.solver.t == 1.0
    res = r.results()
    assert list(res["t"]) == [0.0, 0.25, 0.5, 1.0]  # snapped exactly onto the output times
    np.testing.assert_allclose(res["u"], res["t"], rtol=0, atol=1e-15)  # u(t) = t
    assert r.record["released"] == pytest.approx(0.3, abs=1e-15)  # at the event 0.3 s
    assert r.dt_max == 0.07 and r.dt_min == 0.07  # steps shortened to an event are left out
    # every step: 0.25/0.07 -> 4 steps, 0.05 -> 1, 0.2 -> 3, 0.5 -> 8: 16 records
    assert len(res["s_t"]) == r.solver.nsteps == 16
    assert np.all(np.diff(res["c_t"]) >= 0.2 - 1e-12) and res["c_t"][0] == res["s_t"][0]


def test_interrupted_and_restarted_run_is_bit_for_bit(tmp_path):
    _, full, _ = _run()
    done, part, ck = _run(tmp_path, stop=6)
    assert not done and part.interruption()["nsteps"] == 6 and ck.is_file()
    done, rest, _ = _run(tmp_path, restart=ck)
    assert done
    a, b = full.results(), rest.results()
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert rest.record == full.record and rest.solver.nsteps == full.solver.nsteps


def test_restart_refuses_other_parameters(tmp_path):
    _, _, ck = _run(tmp_path, stop=3)
    s = Clock()
    r = Runner(s, ClockParams(t_end=2.0), trackers=[], events=(2.0,))
    with pytest.raises(ValueError, match="different parameters"):
        r.run(restart=ck, progress=False)
