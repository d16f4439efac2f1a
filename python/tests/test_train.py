"""skillseq.train writes the run `skillseq train` writes; load_run reads it back."""

import os
import subprocess

import numpy as np
import pytest

import skillseq
from conftest import CLI

STEPS = 40


@pytest.fixture(scope="module")
def python_run(tmp_path_factory):
    """`skillseq train --method improved --seed 1 --steps 40` (default learner config), from Python."""
    out = tmp_path_factory.mktemp("py") / "run"
    summary = skillseq.train(method="improved", seed=1, steps=STEPS, out=out)
    return out, summary


def test_python_train_writes_the_cli_run(python_run, tmp_path):
    if CLI is None:
        pytest.skip("the skillseq CLI is not built")
    py_out, summary = python_run
    cli_out = tmp_path / "cli"
    subprocess.run([CLI, "train", "--method", "improved", "--seed", "1", "--steps", str(STEPS),
                    "--out", str(cli_out), "--quiet"],
                   check=True, capture_output=True)
    for name in ("episodes.csv", "eval.csv", "checkpoint.txt"):
        assert (py_out / name).read_bytes() == (cli_out / name).read_bytes(), name

    def config(path):  # the revision is the build's: a CLI not relinked since may differ
        return [line for line in path.read_text().splitlines() if "git_revision:" not in line]
    assert config(py_out / "config.yaml") == config(cli_out / "config.yaml")
    assert summary["finished"] and summary["steps"] >= STEPS and summary["method"] == "improved"
    assert summary["last_eval"]["episodes"] == 10


def test_load_run_reads_episodes_and_eval(python_run):
    out, summary = python_run
    run = skillseq.load_run(out)
    assert run["method"] == "improved" and run["seed"] == 1 and run["steps"] == STEPS
    assert len(run["episodes"]) == summary["episodes"]
    first = run["episodes"][0]
    assert first["episode"] == 1 and isinstance(first["return"], float) and isinstance(first["end_reason"], str)
    assert run["episodes"][-1]["env_steps"] == summary["steps"]
    assert len(run["eval"]) == 1 and run["eval"][0]["env_steps"] == summary["steps"]
    arrays = skillseq.load_run(out, as_numpy=True)
    assert arrays["episodes"].dtype["env_steps"] == np.int64 and arrays["episodes"].shape == (summary["episodes"],)
    assert np.array_equal(arrays["episodes"]["return"], [r["return"] for r in run["episodes"]])


def test_train_refuses_an_existing_run_and_resumes_it(python_run):
    out, summary = python_run
    with pytest.raises(skillseq.Error, match="already holds a run"):
        skillseq.train(method="improved", seed=1, steps=STEPS, out=out)
    again = skillseq.train(out=out, resume=True, method=None)  # finished: nothing left to do
    assert again["steps"] == summary["steps"] and again["episodes"] == summary["episodes"]
    assert os.path.exists(os.path.join(out, "checkpoint.txt"))
