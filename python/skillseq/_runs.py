"""skillseq.train and skillseq.load_run: `skillseq train` runs from Python."""

import csv
import os
import re

import numpy as np

from . import _skillseq as _core
from ._env import resolve_path


def train(method="improved", seed=1, steps=10000, out=None, config=None, *, resume=False, overwrite=False,
          progress=False):
    """Trains `method` as ``skillseq train --method M --seed S --steps N --out DIR
    [--config FILE]`` does (the same files, byte for byte); returns a summary dict
    (episodes, steps, finished, wall_seconds, last_eval). ``resume=True`` continues
    the run in `out` from its config.yaml (method may be None). ``progress``:
    progress lines on stderr. The GIL is released while it runs.
    """
    if out is None:
        raise ValueError("train needs out=, the run directory")
    config = resolve_path(config, _core.default_learner_config_path())
    return _core.train(config, method or "", int(seed), int(steps), os.path.abspath(os.fspath(out)),
                       bool(resume), bool(overwrite), bool(progress))


def _value(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return [{k: _value(v) for k, v in row.items()} for row in csv.DictReader(f)]


def _structured(rows):
    if not rows:
        return np.zeros(0)
    fields = []
    for key in rows[0]:
        values = [r[key] for r in rows]
        if all(isinstance(v, int) for v in values):
            fields.append((key, np.int64))
        elif all(isinstance(v, (int, float)) for v in values):
            fields.append((key, np.float64))
        else:
            fields.append((key, f"U{max(len(str(v)) for v in values) or 1}"))
    return np.array([tuple(r[k] for k, _ in fields) for r in rows], dtype=fields)


def load_run(directory, as_numpy=False):
    """A `skillseq train` run directory as a dict: ``episodes`` (episodes.csv)
    and ``eval`` (eval.csv) as lists of dicts, or numpy structured arrays with
    ``as_numpy=True``; ``method``, ``seed``, ``steps`` and ``git_revision`` from
    config.yaml, whose text is ``config``.
    """
    directory = os.fspath(directory)
    config_path = os.path.join(directory, "config.yaml")
    if not os.path.exists(config_path):
        raise _core.Error(f"{directory}: not a training run (no config.yaml)")
    with open(config_path) as f:
        text = f.read()

    def top(key, section=None):
        block = text
        if section is not None:
            m = re.search(rf"^{section}:\n((?:[ \t]+.*\n?)*)", text, re.M)
            block = m.group(1) if m else ""
            m = re.search(rf"^[ \t]+{key}:[ \t]*(.*?)[ \t]*$", block, re.M)
        else:
            m = re.search(rf"^{key}:[ \t]*(.*?)[ \t]*(#.*)?$", block, re.M)
        return _value(m.group(1).strip('"')) if m else None

    episodes = _read_csv(os.path.join(directory, "episodes.csv"))
    evals = _read_csv(os.path.join(directory, "eval.csv"))
    if as_numpy:
        episodes, evals = _structured(episodes), _structured(evals)
    return {
        "dir": os.path.abspath(directory),
        "method": top("method"),
        "seed": top("seed", "run"),
        "steps": top("steps", "run"),
        "git_revision": top("git_revision", "run"),
        "config": text,
        "episodes": episodes,
        "eval": evals,
    }
