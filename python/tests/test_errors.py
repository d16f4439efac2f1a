"""Bad actions raise ValueError with the C++ message; skillseq::Error and
ConfigError arrive as Python exceptions, never an abort."""

import math

import numpy as np
import pytest

import skillseq


@pytest.fixture(scope="module")
def started():
    env = skillseq.TaskEnv()
    env.reset(seed=1)
    return env


@pytest.mark.parametrize("action, message", [
    (("lift", 0.6, -0.5), r"unknown skill 'lift' for this task; its skill instances: pull:drawer, grasp:block, push:drawer, put:drawer"),
    ((7, 0.6, -0.5), r"unknown skill index 7"),
    ((-1, 0.6, -0.5), r"unknown skill index -1"),
    ((2**40, 0.6, -0.5), r"unknown skill index 1099511627776"),
    ((0, math.nan, -0.5), r"action parameter x must be finite"),
    ((0, 0.6, math.inf), r"action parameter y must be finite"),
    ((0, 0.6), r"action must be \(skill, x, y\)"),
    ((0, 0.6, -0.5, 1.0), r"action must be"),
    ((0, np.array([0.6, -0.5, 0.0])), r"action must be"),
    (np.zeros(4), r"action must be"),
    ("pull", r"action must be"),
    ((1.5, 0.6, -0.5), r"skill must be an int"),
    ((True, 0.6, -0.5), r"skill must be an int"),
    ((0, "far", -0.5), r"action must be"),
])
def test_bad_actions_raise_value_error(started, action, message):
    with pytest.raises(ValueError, match=message):
        started.step(action)
    assert started.steps == 0  # nothing ran


def test_accepted_action_forms_parse_alike():
    expect = (1, 0.5, -0.1)
    for a in [(1, 0.5, -0.1), ("grasp", 0.5, -0.1), (np.int64(1), np.array([0.5, -0.1])),
              np.array([1.0, 0.5, -0.1]), [1, 0.5, -0.1], {"skill": "grasp", "x": 0.5, "y": -0.1}]:
        assert skillseq.parse_action(a) == expect


def test_step_before_reset_raises():
    env = skillseq.TaskEnv()
    with pytest.raises(skillseq.Error, match="call reset first"):
        env.step((0, 0.7, -0.5))
    assert issubclass(skillseq.Error, RuntimeError)


def test_config_errors_are_python_exceptions(tmp_path):
    with pytest.raises(skillseq.ConfigError):
        skillseq.TaskEnv(task=tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"scene: {skillseq.data_dir()}/scenes/drawer.yaml\nenv:\n  max_steps: 0\n")
    with pytest.raises(skillseq.ConfigError, match="max_steps"):
        skillseq.TaskEnv(task=bad)
    # An override's error names it by key ("override: planner.planner: ..."), not by a line of the file.
    with pytest.raises(skillseq.ConfigError, match="^override: planner.planner: unknown planner 'RRTconect'"):
        skillseq.TaskEnv(overrides={"planner.planner": "RRTconect"})
    with pytest.raises(skillseq.ConfigError, match=r"^override: env.max_steps: expected an integer in \[1, 1000\]"):
        skillseq.TaskEnv(overrides={"env.max_steps": -4})
    with pytest.raises(skillseq.ConfigError, match="name"):
        skillseq.TaskEnv(overrides={"planner.name": "PRM"})  # not a task key
    with pytest.raises(ValueError):  # ConfigError is a ValueError too
        skillseq.TaskEnv(overrides={"env.max_steps": "ten"})
    with pytest.raises(TypeError):
        skillseq.TaskEnv(overrides=[("env.max_steps", 3)])


def test_world_and_train_errors(tmp_path):
    w = skillseq.World()
    with pytest.raises(ValueError, match="needs 7 values"):
        w.set_arm_target([0.0] * 6)
    with pytest.raises(ValueError, match="n >= 0"):
        w.step(-1)
    with pytest.raises(skillseq.ConfigError, match="unknown method 'nope'"):
        skillseq.train(method="nope", steps=1, out=tmp_path / "run")
    with pytest.raises(skillseq.Error, match="not a training run"):
        skillseq.load_run(tmp_path)
    with pytest.raises(ValueError):
        skillseq.train(steps=1)  # no out=
    with pytest.raises(skillseq.ConfigError, match=r"no such file \(not a training run directory\?\)"):
        skillseq.train(out=tmp_path / "empty", resume=True, method=None)  # nothing to resume, nothing to start from
    run = tmp_path / "run1"
    skillseq.train(method="random", seed=1, steps=3, out=run)
    with pytest.raises(skillseq.Error, match="has seed 1"):
        skillseq.train(method=None, seed=2, out=run, resume=True)  # a resume must repeat the run's flags
    with pytest.raises(skillseq.Error, match="was started from"):
        skillseq.train(method=None, out=run, resume=True, config=skillseq.data_dir() + "/experiments/toy.yaml")


def test_normalized_actions_keep_the_errors():
    env = skillseq.TaskEnv(normalize_actions=True)
    env.reset(seed=1)
    with pytest.raises(ValueError, match="action parameter x must be finite"):
        env.step((0, math.nan, 0.0))
    with pytest.raises(ValueError, match="unknown skill 'lift'"):
        env.step(("lift", 0.0, 0.0))
    with pytest.raises(ValueError, match="action must be"):
        env.step((0, 0.5))
    assert env.steps == 0
