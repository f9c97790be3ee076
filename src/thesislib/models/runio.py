"""Run-file plumbing shared by the models (``avalanche2d``, ``cone``, ``rollwaves1d``).

Atomic ``.npz`` writes, reading a result file back, the tqdm progress bar over
simulated time, and the per-step bookkeeping of a run loop: a checkpoint every
``checkpoint_every`` wall-clock seconds, and an optional step budget that
interrupts the run after writing a checkpoint (used by the restart tests).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Callable

import numpy as np


def atomic_savez(path, **arrays) -> None:
    """``np.savez_compressed`` to a temporary file, then an atomic rename (no half-written results)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, path)


def load_result(path) -> dict:
    """Read a result file; ``info`` holds the parsed JSON parameter record (key ``params``)."""
    with np.load(path, allow_pickle=False) as z:
        d = {k: z[k] for k in z.files}
    d["info"] = json.loads(str(d.pop("params")))
    return d


class RunLoop:
    """Progress bar, wall-clock checkpoints and step budget of one run.

    Call :meth:`after_step` once per solver step with the simulated time it
    advanced; it returns True when ``stop_after_steps`` interrupts the run (the
    checkpoint is then written and the bar closed).  ``write_checkpoint(path)``
    writes the model's checkpoint."""

    def __init__(self, *, progress: bool, t_end: float, t0: float, desc: str, checkpoint,
                 checkpoint_every: float, stop_after_steps: int | None,
                 write_checkpoint: Callable[[object], None]):
        self.bar = None
        if progress:
            from tqdm import tqdm

            self.bar = tqdm(total=float(t_end), initial=t0, unit="s", desc=desc,
                            bar_format="{l_bar}{bar}| {n:.2f}/{total:.2f} s [{elapsed}<{remaining}]", mininterval=1.0)
        self.checkpoint = checkpoint
        self.checkpoint_every = checkpoint_every
        self.stop_after_steps = stop_after_steps
        self.write_checkpoint = write_checkpoint
        self.wall0 = time.monotonic()
        self._last_ck = self.wall0
        self.steps = 0

    def after_step(self, advanced: float, unfinished: bool) -> bool:
        if self.bar is not None:
            self.bar.update(advanced)
        self.steps += 1
        now = time.monotonic()
        if self.checkpoint is not None and now - self._last_ck >= self.checkpoint_every:
            self.write_checkpoint(self.checkpoint)
            self._last_ck = now
        if self.stop_after_steps is not None and self.steps >= self.stop_after_steps and unfinished:
            self.close()
            if self.checkpoint is not None:
                self.write_checkpoint(self.checkpoint)
            return True
        return False

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None

    def wall_s(self) -> float:
        """Wall-clock seconds since the loop started (this session)."""
        return time.monotonic() - self.wall0
