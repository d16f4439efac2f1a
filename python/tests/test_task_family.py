"""The task family from Python: TaskEnv(task=NAME) takes its spaces, skill
instances and stages from the task file, names act on instances, the expert
finishes a multi-object task, and VectorEnv runs one."""

import numpy as np
import pytest

import skillseq


def test_shipped_tasks_are_listed_and_resolved_by_name():
    names = skillseq._skillseq.shipped_tasks()
    assert len(names) >= 10 and "drawer_block" in names and names == sorted(names)
    with pytest.raises(skillseq.ConfigError, match="shipped: .*two_blocks"):
        skillseq.TaskEnv(task="no_such_task")


def test_spaces_and_names_come_from_the_task():
    env = skillseq.TaskEnv(task="two_blocks")
    assert env.skill_names == ("pull:drawer", "grasp:red", "grasp:blue", "push:drawer", "put:drawer")
    assert len(env.stage_names) == 6 and env.stage_names[-1] == "drawer_closed"
    assert env.action_space[0].n == 5
    obs, _ = env.reset(seed=4)
    assert obs.shape == (9,)  # two blocks and one handle, xyz each
    assert env.observation_space.contains(obs)
    # Every position entry is widened alike (a falling block stays inside).
    low = env.observation_space.low
    assert np.all(low[2::3] == low[2])


def test_the_expert_finishes_a_two_drawer_task_and_infos_name_instances():
    env = skillseq.TaskEnv(task="sort_by_colour")
    env.reset(seed=2)
    skills_seen = []
    while True:
        obs, reward, terminated, truncated, info = env.step(env.expert_action())
        skills_seen.append(info["skill"])
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            break
    assert info["stage"] == 8 and terminated
    assert skills_seen[:2] == ["pull:right", "pull:left"]


def test_names_pick_instances_and_an_ambiguous_skill_is_refused():
    env = skillseq.TaskEnv(task="two_blocks")
    env.reset(seed=1)
    assert env.expert_parameters("grasp:blue") == env.expert_parameters(2)
    assert env.expert_parameters("pull") == env.expert_parameters(0)  # the one pull instance
    with pytest.raises(ValueError, match="grasp:red, grasp:blue"):
        env.expert_parameters("grasp")


def test_vector_env_runs_a_named_task():
    vec = skillseq.VectorEnv(2, task="stack_blocks")
    try:
        obs, _ = vec.reset(seed=[5, 6])
        assert obs.shape == (2, 6)
        assert vec.single_action_space[0].n == 4
    finally:
        vec.close()
