"""skillseq.train writes the run `skillseq train` writes; load_run reads it back."""

import os
import subprocess
import time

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


def test_python_train_takes_the_run_lock(tmp_path, capfd):
    # One run, one process: while a CLI train holds the run, skillseq.train skips
    # it with one line naming the holder; wait=True waits and then finds it done.
    if CLI is None:
        pytest.skip("the skillseq CLI is not built")
    out = tmp_path / "held"
    holder = subprocess.Popen([CLI, "train", "--method", "improved", "--seed", "2", "--steps", "200",
                               "--out", str(out), "--quiet"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(600):
            if (out / "run.lock").exists() and (out / "run.lock").read_text():
                break
            time.sleep(0.05)
        skipped = skillseq.train(method="improved", seed=2, steps=200, out=out, resume=True)
        assert skipped["skipped"].startswith(f"{out} is taken by pid {holder.pid} on host ")
        assert not skipped["finished"]
        err = capfd.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("skillseq.train: skipped: ") and "wait=True" in err[0]
        waited = skillseq.train(out=out, resume=True, method=None, wait=True)
        assert waited["skipped"] is None and waited["finished"] and waited["steps"] >= 200
    finally:
        holder.wait(timeout=120)
    assert holder.returncode == 0 and not (out / "run.lock").exists()


def test_a_runs_config_yaml_trains_the_same_run_again(python_run, tmp_path):
    # config.yaml says `train --config` takes it: its run: section is the record of
    # that run, not settings, so the same seed and steps give the same files.
    out, _ = python_run
    again = tmp_path / "again"
    skillseq.train(method=None, seed=1, steps=STEPS, out=again, config=out / "config.yaml")
    for name in ("episodes.csv", "eval.csv", "sources.csv"):
        assert (again / name).read_bytes() == (out / name).read_bytes(), name
    assert "`train --config` takes it" in (out / "config.yaml").read_text().splitlines()[0]
