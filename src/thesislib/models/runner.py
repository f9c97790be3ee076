"""The one run loop of the time-dependent models, with trackers (as py-pde's ``trackers/``
and PyClaw's ``Controller``).

A model's ``run()`` builds its solver, declares what is recorded - :class:`Frames` at output
times, :class:`Series` every step (probes, diagnostics), :class:`Callback` for events that
change the state (e.g. releasing a tracer) - and calls :meth:`Runner.run`.  The runner owns
the step loop, in this order every step:

1. the next event time ``nxt``: the first of ``events`` (output times, schedule changes, the
   end) after ``t``, capped by ``t_stop`` (a tracker may lower ``t_stop``);
2. ``dt, reason = step(nxt - t)`` (the solver's step with ``dt_limit``); a step that lands
   within 1e-12 (relative) of ``nxt`` snaps ``t = nxt`` exactly;
3. ``dt_min``/``dt_max`` over the steps not shortened to land on an event;
4. every tracker's :meth:`Tracker.after_step`, in the declared order;
5. the progress bar, a checkpoint every ``checkpoint_every`` wall-clock seconds, and the
   step budget ``stop_after_steps`` (writes a checkpoint and interrupts the run).

A checkpoint (internal ``.npz``) holds the parameter record, the solver state and
``state_dict``, the trackers' records, ``dt_min``/``dt_max`` and :attr:`Runner.record`
(JSON-serialisable values of the run, e.g. the initial volumes); restarting from it gives
bit-for-bit the result of an uninterrupted run (same thread count).
"""

from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path
from typing import Callable, Sequence

import numpy as np


def atomic_savez(path, **arrays) -> None:
    """``np.savez_compressed`` to a temporary file, then an atomic rename (no half-written files)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)


def stack(rows: Sequence, tail: tuple, dtype) -> np.ndarray:
    """Rows as one array of shape (len(rows), *tail) (also when there are none)."""
    return np.array(rows, dtype=dtype) if len(rows) else np.zeros((0, *tail), dtype=dtype)


# ---------------------------------------------------------------------------
# trackers
class Tracker:
    """What a run records.  ``start`` runs before the first step (also after a restart),
    ``after_step`` after every step; ``state``/``load`` carry the record through a checkpoint
    (arrays by name); ``result`` gives the recorded arrays by their result names."""

    name = "tracker"

    def start(self, run: "Runner") -> None:
        pass

    def after_step(self, run: "Runner") -> None:
        pass

    def state(self) -> dict:
        return {}

    def load(self, ck: dict) -> None:
        pass

    def result(self) -> dict:
        return {}


class Frames(Tracker):
    """Records ``record()`` (a dict of arrays or numbers by result name) at each of ``times``
    (sorted) as soon as ``t >= time``; with ``slack`` as soon as ``t (1 + 1e-12) + 1e-12 >= time``
    (frames on a fine periodic grid of times that are not events).  ``items`` gives each
    result's (shape of one record, dtype)."""

    def __init__(self, name: str, times, items: dict, record: Callable[[], dict], slack: bool = False):
        self.name = name
        self.times = sorted(float(t) for t in times)
        self.items = dict(items)
        self.record = record
        self.slack = slack
        self.k = 0
        self.rows = {k: [] for k in self.items}

    def _due(self, t: float) -> bool:
        if self.k >= len(self.times):
            return False
        if self.slack:
            return self.times[self.k] <= t * (1 + 1e-12) + 1e-12
        return self.times[self.k] <= t

    def start(self, run):
        self.after_step(run)

    def after_step(self, run):
        while self._due(run.solver.t):
            rec = self.record()
            for k in self.items:
                self.rows[k].append(rec[k])
            self.k += 1

    def state(self):
        st = {"k": np.array(self.k)}
        st.update(self.result())
        return st

    def load(self, ck):
        self.k = int(ck["k"])
        self.rows = {k: list(ck[k])[: self.k] for k in self.items}

    def result(self):
        return {k: stack(self.rows[k], tail, dtype) for k, (tail, dtype) in self.items.items()}


class Series(Tracker):
    """A time series: ``record()`` (one row of shape ``shape``, float64) and the time ``t``
    after every ``every_steps``-th step (and the step that reaches ``t_stop`` when ``at_stop``),
    at most once per ``every_s`` seconds of simulated time (0: no limit).  ``on_record(row, run)``
    runs after each record.  Results: ``<t_key>`` (times) and ``<v_key>`` (rows)."""

    def __init__(self, name: str, record: Callable[[], object], shape: tuple, *, t_key: str, v_key: str,
                 every_steps: int = 1, every_s: float = 0.0, at_stop: bool = False, on_record=None,
                 enabled: bool = True):
        self.name = name
        self.record = record
        self.shape = tuple(shape)
        self.t_key, self.v_key = t_key, v_key
        self.every_steps = int(every_steps)
        self.every_s = float(every_s)
        self.at_stop = at_stop
        self.on_record = on_record
        self.enabled = enabled
        self.t: list = []
        self.rows: list = []

    def after_step(self, run):
        if not self.enabled:
            return
        s = run.solver
        if not (self.every_steps == 1 or s.nsteps % self.every_steps == 0 or (self.at_stop and s.t >= run.t_stop)):
            return
        if self.every_s > 0.0 and self.t and not (s.t >= self.t[-1] + self.every_s):
            return
        row = self.record()
        self.t.append(s.t)
        self.rows.append(row)
        if self.on_record is not None:
            self.on_record(row, run)

    def state(self):
        return self.result()

    def load(self, ck):
        self.t = list(ck[self.t_key])
        self.rows = list(ck[self.v_key])

    def result(self):
        v = np.array(self.rows, dtype=np.float64).reshape(len(self.rows), *self.shape)
        return {self.t_key: np.array(self.t, dtype=np.float64), self.v_key: v}


class Callback(Tracker):
    """Calls ``func(run)`` before the first step and after every step (an event that acts on
    the state, e.g. releasing a tracer once ``t`` passes its time); records nothing."""

    def __init__(self, name: str, func: Callable[["Runner"], None]):
        self.name = name
        self.func = func

    def start(self, run):
        self.func(run)

    def after_step(self, run):
        self.func(run)


class ProgressBar(Tracker):
    """tqdm bar over simulated time (seconds)."""

    name = "progress"

    def __init__(self, t_end: float, desc: str):
        self.t_end, self.desc = float(t_end), desc
        self.bar = None

    def start(self, run):
        from tqdm import tqdm

        self._t = run.solver.t
        self.bar = tqdm(total=self.t_end, initial=self._t, unit="s", desc=self.desc,
                        bar_format="{l_bar}{bar}| {n:.2f}/{total:.2f} s [{elapsed}<{remaining}]", mininterval=1.0)

    def after_step(self, run):
        t = run.solver.t
        self.bar.update(t - self._t)
        self._t = t

    def close(self):
        if self.bar is not None:
            self.bar.close()
            self.bar = None


class Checkpointer(Tracker):
    """A checkpoint every ``every`` wall-clock seconds; after ``stop_after_steps`` steps of this
    session (when the run is not finished) a last checkpoint and the interruption of the run."""

    name = "checkpoint"

    def __init__(self, path, every: float, stop_after_steps: int | None):
        self.path, self.every, self.stop_after_steps = path, float(every), stop_after_steps
        self.steps = 0

    def start(self, run):
        self._last = time.monotonic()

    def after_step(self, run):
        self.steps += 1
        now = time.monotonic()
        if self.path is not None and now - self._last >= self.every:
            run.write_checkpoint(self.path)
            self._last = now
        if self.stop_after_steps is not None and self.steps >= self.stop_after_steps and run.solver.t < run.t_stop:
            run.close()
            if self.path is not None:
                run.write_checkpoint(self.path)
            run.interrupted = True


# ---------------------------------------------------------------------------
def _default_state(solver):
    def get():
        return {f"u{i}": a for i, a in enumerate(solver.get_state())}

    def put(d):
        solver.set_state(*[d[f"u{i}"] for i in range(len(d))])

    return get, put


class Runner:
    """Drives one run of ``solver`` (see the module docstring for the step order).

    ``params``: the model's parameters (``to_json``, ``t_end``, ``name``); ``events``: the
    times a step must land on (including ``t_end``); ``step(run, dt_limit)``: one solver step
    (default ``solver.step(dt_limit=dt_limit)``); ``state``: (get, put) of the solver state as a
    dict of arrays (default: ``get_state``/``set_state``); ``record``: JSON-serialisable values
    of the run kept through checkpoints."""

    def __init__(self, solver, params, *, trackers: Sequence[Tracker], events, step=None, state=None,
                 record: dict | None = None, desc: str = ""):
        self.solver = solver
        self.params = params
        self.pj = json.dumps(params.to_json(), sort_keys=True)
        self.trackers = list(trackers)
        self.events = np.asarray(sorted(float(t) for t in events))
        self._step = step if step is not None else (lambda run, dt_limit: run.solver.step(dt_limit=dt_limit))
        self._get_state, self._put_state = state if state is not None else _default_state(solver)
        self.record = dict(record or {})
        self.desc = desc or params.name
        self.t_stop = params.t_end
        self.dt_min, self.dt_max = math.inf, 0.0
        self.interrupted = False
        self._bar = None
        self.wall0 = time.monotonic()

    # ------------------------------------------------------------ checkpoints
    def write_checkpoint(self, path) -> None:
        arrays = {"params": np.array(self.pj), "solver": np.array(json.dumps(self.solver.state_dict())),
                  "record": np.array(json.dumps(self.record)), "dt_range": np.array([self.dt_min, self.dt_max])}
        arrays.update({f"state__{k}": v for k, v in self._get_state().items()})
        for tr in self.trackers:
            arrays.update({f"{tr.name}__{k}": v for k, v in tr.state().items()})
        atomic_savez(path, **arrays)

    def _restart(self, path) -> None:
        with np.load(path, allow_pickle=False) as z:
            ck = {k: z[k] for k in z.files}
        if str(ck["params"]) != self.pj:
            raise ValueError(f"restart file {path} was written for different parameters")
        self._put_state({k[7:]: v for k, v in ck.items() if k.startswith("state__")})
        self.solver.load_state_dict(json.loads(str(ck["solver"])))
        self.record = json.loads(str(ck["record"]))
        self.dt_min, self.dt_max = float(ck["dt_range"][0]), float(ck["dt_range"][1])
        for tr in self.trackers:
            pre = f"{tr.name}__"
            tr.load({k[len(pre):]: v for k, v in ck.items() if k.startswith(pre)})

    # ------------------------------------------------------------------- loop
    def run(self, *, checkpoint=None, checkpoint_every: float = 600.0, restart=None, progress: bool = True,
            stop_after_steps: int | None = None) -> bool:
        """Run to ``t_stop``; True when finished, False when ``stop_after_steps`` interrupted it."""
        if restart is not None:
            self._restart(restart)
        s = self.solver
        for tr in self.trackers:
            tr.start(self)
        loop = [Checkpointer(checkpoint, checkpoint_every, stop_after_steps)]
        if progress:
            self._bar = ProgressBar(self.params.t_end, self.desc)
            loop.insert(0, self._bar)
        for tr in loop:
            tr.start(self)
        ev = self.events
        while s.t < self.t_stop:
            nxt = min(float(ev[int(np.searchsorted(ev, s.t, side="right"))]), self.t_stop)
            dt, reason = self._step(self, nxt - s.t)
            if abs(nxt - s.t) <= 1e-12 * max(1.0, nxt):
                s.t = nxt
            if reason != "event":  # steps shortened to land on an event are not representative
                self.dt_min, self.dt_max = min(self.dt_min, dt), max(self.dt_max, dt)
            for tr in self.trackers:
                tr.after_step(self)
            for tr in loop:
                tr.after_step(self)
            if self.interrupted:
                return False
        self.close()
        return True

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    # ----------------------------------------------------------------- record
    def wall_s(self) -> float:
        """Wall-clock seconds since the runner was made (this session)."""
        return time.monotonic() - self.wall0

    def interruption(self) -> dict:
        """The return value of an interrupted ``run()``."""
        return {"interrupted": True, "t": self.solver.t, "nsteps": self.solver.nsteps}

    def results(self) -> dict:
        """Every tracker's arrays by result name."""
        out = {}
        for tr in self.trackers:
            out.update(tr.result())
        return out

    def info(self, fmt: str) -> dict:
        """The run record every model stores: format, parameters, steps, binding limits, dt range."""
        import numba

        return {
            "format": fmt,
            "params": self.params.to_json(),
            "nsteps": self.solver.nsteps,
            "binding": self.solver.binding,
            "dt_min": self.dt_min,  # over steps not shortened to land on an output/schedule time
            "dt_max": self.dt_max,
            "threads": numba.get_num_threads(),
            "wall_s_this_session": self.wall_s(),
        }
