"""skillseq.train and skillseq.load_run: `skillseq train` runs from Python."""

import csv
import os
import re

import numpy as np

from . import _skillseq as _core
from ._env import resolve_path


def train(method="improved", seed=None, steps=None, out=None, config=None, *, resume=False, overwrite=False,
          progress=False, wait=False):
    """Trains `method` as ``skillseq train --method M --seed S --steps N --out DIR
    [--config FILE]`` does (the same files, byte for byte; seed 1 and 10000 steps
    unless given); returns a summary dict (episodes, steps, finished,
    wall_seconds, last_eval, skipped). ``resume=True`` continues the run in `out`
    from its config.yaml (method may be None; config, seed and steps, if given,
    must be the run's), or starts it there if `out` holds no run yet.
    ``progress``: progress lines on stderr. The GIL is released while it runs.

    One run, one process: `out` is locked (``out/run.lock``) while the run
    trains. If another process holds it, nothing runs: one line on stderr and
    ``skipped`` says who holds it (``wait=True`` waits for it instead).
    """
    if out is None:
        raise ValueError("train needs out=, the run directory")
    config_path = resolve_path(config, _core.default_learner_config_path())
    return _core.train(config_path, config is not None, method or "", 1 if seed is None else int(seed),
                       seed is not None, 10000 if steps is None else int(steps), steps is not None,
                       os.path.abspath(os.fspath(out)), bool(resume), bool(overwrite), bool(progress), bool(wait))


# Column types of episodes.csv and eval.csv (learning/trainer.cpp); a column
# not listed here is typed by its values (int, else float, else str).
_FLOAT_COLUMNS = {"return", "mean_return", "mean_steps", "success_1", "success_2", "success_3", "success_4"}
_STR_COLUMNS = {"end_reason", "explored"}


def _value(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def _column_type(name, texts):
    if name in _FLOAT_COLUMNS:
        return float
    if name in _STR_COLUMNS:
        return str
    kinds = {type(_value(t)) for t in texts}
    return int if kinds == {int} else float if kinds <= {int, float} else str


def _read_csv(path):
    """Rows as dicts of typed values, and the column types."""
    if not os.path.exists(path):
        return [], {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        names = reader.fieldnames or []
    types = {k: _column_type(k, [r[k] for r in rows]) for k in names}
    return [{k: types[k](v) for k, v in r.items()} for r in rows], types


def _structured(rows, types):
    dtypes = {int: np.int64, float: np.float64}
    fields = [(k, dtypes[t] if t in dtypes else f"U{max([len(r[k]) for r in rows] + [1])}")
              for k, t in types.items()]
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

    (episodes, episode_types), (evals, eval_types) = (_read_csv(os.path.join(directory, name))
                                                      for name in ("episodes.csv", "eval.csv"))
    if as_numpy:
        episodes, evals = _structured(episodes, episode_types), _structured(evals, eval_types)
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
