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
4. the state check (:meth:`thesislib.numerics.driver.Solver.invalid_cell`): h < 0 or a value
   that is not finite stops the run with :class:`StateError` naming the time, the cell and the
   variable (before anything records the state; no result file is written);
5. every tracker's :meth:`Tracker.after_step`, in the declared order;
6. the progress bar, a checkpoint every ``checkpoint_every`` wall-clock seconds and every
   ``checkpoint_every_sim`` seconds of simulated time, and the step budget
   ``stop_after_steps`` (writes a checkpoint and interrupts the run);
7. SIGINT or SIGTERM received during the step (the handlers, installed for the duration of
   :meth:`Runner.run`, only set a flag): the checkpoint is written at the end of the step and
   :class:`Interrupted` (a ``KeyboardInterrupt``) is raised; a second signal interrupts at once.
   The previous handlers are restored when ``run`` returns.

A checkpoint (internal ``.npz``) holds the parameter record, the solver state and
``state_dict``, the trackers' records, ``dt_min``/``dt_max`` and :attr:`Runner.record`
(JSON-serialisable values of the run, e.g. the initial volumes); restarting from it gives
bit-for-bit the result of an uninterrupted run (same thread count).  It is written atomically
(a temporary file, then a rename; stale temporary files of killed writers are removed); a
truncated or foreign checkpoint raises :class:`CheckpointError`, one line saying what to delete.
"""

from __future__ import annotations

import json
import math
import os
import signal
import threading
import time
import zipfile
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..results import remove_stale_tmp, tmp_path


class StateError(ArithmeticError):
    """The solver state became inadmissible (h < 0 or a value that is not finite)."""


class CheckpointError(ValueError):
    """A checkpoint that cannot be restarted from (truncated, unreadable or of another run)."""


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM stopped a run at the end of a step (``signum``, ``t``, ``checkpoint``)."""

    def __init__(self, signum: int, t: float, checkpoint):
        self.signum, self.t, self.checkpoint = int(signum), float(t), checkpoint
        where = f"checkpoint written to {checkpoint}" if checkpoint is not None else "no checkpoint file given"
        super().__init__(f"interrupted by {signal.Signals(signum).name} at t = {t:.6g} s; {where}")


def atomic_savez(path, **arrays) -> None:
    """``np.savez_compressed`` to a temporary file, then an atomic rename (no half-written files;
    the temporary file is removed if the write fails)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = tmp_path(path, ".tmp.npz")
    try:
        np.savez_compressed(tmp, **arrays)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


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
    """A checkpoint every ``every`` wall-clock seconds and every ``every_sim`` seconds of simulated
    time (0: none; counted from the start of this session); after ``stop_after_steps`` steps of
    this session (when the run is not finished) a last checkpoint and the interruption of the run."""

    name = "checkpoint"

    def __init__(self, path, every: float, stop_after_steps: int | None, every_sim: float = 0.0):
        self.path, self.every, self.stop_after_steps = path, float(every), stop_after_steps
        self.every_sim = float(every_sim)
        self.steps = 0

    def start(self, run):
        self._last = time.monotonic()
        self._last_sim = run.solver.t

    def after_step(self, run):
        self.steps += 1
        now = time.monotonic()
        t = run.solver.t
        due_sim = self.every_sim > 0.0 and t >= self._last_sim + self.every_sim and t < run.t_stop
        if self.path is not None and (now - self._last >= self.every or due_sim):
            run.write_checkpoint(self.path)
            self._last = now
            self._last_sim = t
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
        self._signal = None
        self._bar = None
        self.wall0 = time.monotonic()
        self.wall_before = 0.0  # wall-clock seconds of the sittings before a restart (from the checkpoint)

    # ------------------------------------------------------------ checkpoints
    def write_checkpoint(self, path) -> None:
        arrays = {"params": np.array(self.pj), "solver": np.array(json.dumps(self.solver.state_dict())),
                  "record": np.array(json.dumps(self.record)), "dt_range": np.array([self.dt_min, self.dt_max]),
                  "wall_s": np.array(self.wall_before + self.wall_s())}
        arrays.update({f"state__{k}": v for k, v in self._get_state().items()})
        for tr in self.trackers:
            arrays.update({f"{tr.name}__{k}": v for k, v in tr.state().items()})
        atomic_savez(path, **arrays)

    def _restart(self, path) -> None:
        try:
            with np.load(path, allow_pickle=False) as z:
                ck = {k: z[k] for k in z.files}
        except (zipfile.BadZipFile, EOFError, ValueError, OSError, KeyError) as exc:
            raise CheckpointError(f"checkpoint {path} is truncated or unreadable ({type(exc).__name__}); "
                                  "delete it to start afresh") from None
        if "params" not in ck or str(ck["params"]) != self.pj:
            raise CheckpointError(f"checkpoint {path} was written by another run/model (different parameters); "
                                  "delete it to start afresh")
        try:
            self._put_state({k[7:]: v for k, v in ck.items() if k.startswith("state__")})
            self.solver.load_state_dict(json.loads(str(ck["solver"])))
            self.record = json.loads(str(ck["record"]))
            self.dt_min, self.dt_max = float(ck["dt_range"][0]), float(ck["dt_range"][1])
            self.wall_before = float(ck["wall_s"]) if "wall_s" in ck else 0.0  # (older checkpoints: unknown)
            for tr in self.trackers:
                pre = f"{tr.name}__"
                tr.load({k[len(pre):]: v for k, v in ck.items() if k.startswith(pre)})
        except (KeyError, ValueError, TypeError, IndexError) as exc:
            raise CheckpointError(f"checkpoint {path} is incomplete or of another version "
                                  f"({type(exc).__name__}: {exc}); delete it to start afresh") from None

    def check_state(self) -> None:
        """Raise :class:`StateError` if the solver's state holds h < 0 or a non-finite value."""
        check = getattr(self.solver, "invalid_cell", None)
        bad = check() if check is not None else None
        if bad is None:
            return
        var, cell, value = bad
        what = "not finite" if not math.isfinite(value) else f"{var} < 0"
        raise StateError(f"{self.desc}: at t = {self.solver.t!r} s (step {self.solver.nsteps}) {var} = {value!r} "
                         f"in cell {cell} ({what}); the run is stopped and no result is written")

    # --------------------------------------------------------------- signals
    def _install_handlers(self):
        """SIGINT/SIGTERM handlers that set a flag (main thread only); returns the old ones."""
        self._signal = None
        if threading.current_thread() is not threading.main_thread():
            return {}

        def handler(signum, frame):
            if self._signal is not None:  # a second signal: stop at once
                raise KeyboardInterrupt(f"second {signal.Signals(signum).name}: stopped mid-step")
            self._signal = signum

        old = {}
        for sig in (signal.SIGINT, signal.SIGTERM):
            old[sig] = signal.signal(sig, handler)
        return old

    # ------------------------------------------------------------------- loop
    def run(self, *, checkpoint=None, checkpoint_every: float = 600.0, restart=None, progress: bool = True,
            stop_after_steps: int | None = None, checkpoint_every_sim: float = 0.0) -> bool:
        """Run to ``t_stop``; True when finished, False when ``stop_after_steps`` interrupted it.

        Raises :class:`Interrupted` after SIGINT/SIGTERM (checkpoint written), :class:`StateError`
        for an inadmissible state, :class:`CheckpointError` for a bad ``restart`` file."""
        if not (checkpoint_every > 0.0):
            raise ValueError(f"checkpoint_every must be > 0 s (wall clock), got {checkpoint_every!r}")
        if not (checkpoint_every_sim >= 0.0) or not math.isfinite(checkpoint_every_sim):
            raise ValueError(f"checkpoint_every_sim must be >= 0 s of simulated time (0: off), "
                             f"got {checkpoint_every_sim!r}")
        if checkpoint is not None:
            remove_stale_tmp(checkpoint)
            Path(str(checkpoint) + ".tmp.npz").unlink(missing_ok=True)  # the temporary name of earlier versions
        if restart is not None:
            self._restart(restart)
        old = self._install_handlers()
        try:
            return self._loop(checkpoint, checkpoint_every, checkpoint_every_sim, progress, stop_after_steps)
        finally:
            for sig, h in old.items():
                signal.signal(sig, h)
            self.close()

    def _loop(self, checkpoint, checkpoint_every, checkpoint_every_sim, progress, stop_after_steps) -> bool:
        s = self.solver
        self.check_state()
        for tr in self.trackers:
            tr.start(self)
        loop = [Checkpointer(checkpoint, checkpoint_every, stop_after_steps, checkpoint_every_sim)]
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
            self.check_state()
            if reason != "event":  # steps shortened to land on an event are not representative
                self.dt_min, self.dt_max = min(self.dt_min, dt), max(self.dt_max, dt)
            for tr in self.trackers:
                tr.after_step(self)
            for tr in loop:
                tr.after_step(self)
            if self.interrupted:
                return False
            if self._signal is not None and s.t < self.t_stop:
                self.close()
                if checkpoint is not None:
                    run_sig, self._signal = self._signal, None  # (a signal during the write: ignored)
                    self.write_checkpoint(checkpoint)
                    self._signal = run_sig
                raise Interrupted(self._signal, s.t, checkpoint)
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
            "wall_s_total": self.wall_before + self.wall_s(),  # every sitting, across checkpoint restarts
        }
