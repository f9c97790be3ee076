"""The workflow configuration: YAML files merged in order (later files override, recursively).

``thesislib.paths`` (the active configuration), ``thesislib.simulate`` and
``thesislib.cli`` read configurations through :func:`load_config`.
"""

from __future__ import annotations

import yaml


def merge(a: dict, b: dict) -> dict:
    """``a`` updated by ``b``; nested dicts are merged key by key, every other value is replaced."""
    out = dict(a)
    for k, v in b.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def load_config(paths: list[str] | None) -> dict:
    """Merge YAML config files in order (later files override, recursively)."""
    cfg: dict = {}
    for p in paths or []:
        with open(p) as fh:
            cfg = merge(cfg, yaml.safe_load(fh) or {})
    return cfg
