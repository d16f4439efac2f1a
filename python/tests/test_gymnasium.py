"""skillseq with the real Gymnasium (the version python/requirements-test.txt
pins): the registered id, the env checker, Gymnasium's own vector envs (equal
to skillseq.VectorEnv and to a lone env), the wrappers, and the package without
gymnasium."""

import functools
import os
import subprocess
import sys
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import skillseq
import skillseq.wrappers as wrappers
from conftest import next_step_rows

ENV_ID = "skillseq/DrawerBlock-v0"
SHORT = {"env.max_steps": 3}  # episodes of 3 skills: the vector tests pass two autoresets
SEED = 5


def _warnings_of(f, *args, **kwargs):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = f(*args, **kwargs)
    return result, [str(w.message) for w in caught]


def test_import_registers_the_drawer_task_with_its_step_limit():
    assert ENV_ID in gymnasium.registry and skillseq.ENV_IDS[ENV_ID] is None
    spec = gymnasium.spec(ENV_ID)
    assert spec.max_episode_steps == skillseq.TaskEnv().max_steps == 10  # data/task.yaml env.max_steps
    env = gymnasium.make(ENV_ID, normalize_actions=True)
    assert isinstance(env.unwrapped, skillseq.TaskEnv) and env.unwrapped.normalize_actions
    assert env.spec.max_episode_steps == 10 and env.unwrapped.spec.id == ENV_ID
    obs, info = env.reset(seed=1)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(env.unwrapped.expert_action())
        steps += 1
        if terminated or truncated:
            break
    assert info["stage"] == 4 and terminated and steps <= 10
    assert skillseq.register_envs() == list(skillseq.ENV_IDS)  # idempotent


def test_every_shipped_task_has_an_id_with_its_own_step_limit_and_spaces():
    names = [t for t in skillseq.shipped_tasks() if t != "drawer_block"]  # drawer_block is DrawerBlock-v0's task
    assert sorted(skillseq.ENV_IDS.values(), key=str) == sorted([None] + names, key=str)
    env = gymnasium.make("skillseq/TwoBlocks-v0")
    direct = skillseq.TaskEnv(task="two_blocks")
    assert env.spec.max_episode_steps == direct.max_steps == 12
    assert env.unwrapped.skill_names == direct.skill_names and env.observation_space == direct.observation_space
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step(env.unwrapped.expert_action())
        if terminated or truncated:
            break
    assert terminated and info["stage"] == len(direct.stage_names) == 6


NO_SPEC = "not having a spec"  # the render check looks up other render modes in the spec; we have none
METRE_BOX = "symmetric and normalized space"  # Gymnasium's advice for Box actions


def test_check_env_warns_only_about_the_metre_box_and_not_when_normalized():
    # gymnasium.make's env (it has a spec, so check_env also compares the
    # observations of equal seeds): the metric default draws one warning,
    # Gymnasium's advice to use a [-1, 1] (or [0, 1]) action Box;
    # normalize_actions=True draws none.
    metric, at_make = _warnings_of(gymnasium.make, ENV_ID)
    assert at_make == []  # the passive checker leaves the Box's range to check_env
    _, found = _warnings_of(check_env, metric.unwrapped)
    assert len(found) == 1 and METRE_BOX in found[0], found
    normalized, at_make = _warnings_of(gymnasium.make, ENV_ID, normalize_actions=True)
    assert at_make == []
    _, found = _warnings_of(check_env, normalized.unwrapped)
    assert found == [] and normalized.unwrapped.spec is not None
    # A TaskEnv built directly has no spec: the render check says it cannot look
    # up other render modes there (the env has none), and that is all.
    _, found = _warnings_of(check_env, skillseq.TaskEnv(normalize_actions=True))
    assert len(found) == 1 and NO_SPEC in found[0], found


def test_normalized_actions_are_the_skills_own_boxes():
    metric, norm = skillseq.TaskEnv(), skillseq.TaskEnv(normalize_actions=True)
    assert norm.action_space[1] == gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float64)
    for skill, ((x_lo, x_hi), (y_lo, y_hi)) in enumerate(norm.param_bounds):
        assert norm.to_metres(skill, -1, -1) == (x_lo, y_lo)
        assert norm.to_metres(skill, 1, 1) == pytest.approx((x_hi, y_hi), abs=1e-15)
        u, v = norm.to_normalized(skill, 0.25 * x_lo + 0.75 * x_hi, 0.5 * (y_lo + y_hi))
        assert u == pytest.approx(0.5) and v == pytest.approx(0.0)
    # The expert through either form plays the same episode (same result hashes).
    hashes = []
    for env in (metric, norm):
        env.reset(seed=2)
        row, done = [], False
        while not done:
            _, _, terminated, truncated, info = env.step(env.expert_action())
            row.append(info["result_hash"])
            done = terminated or truncated
        hashes.append(row)
    assert hashes[0] == hashes[1] and len(hashes[0]) >= 4


def _actions(steps, n):
    """Per step, one (skill, [u, v]) per env from a fixed stream (normalized form)."""
    rng = np.random.default_rng(7)
    return [[(int(rng.integers(4)), rng.uniform(-1, 1, 2)) for _ in range(n)] for _ in range(steps)]


def _alone(seed, actions):
    """A lone env with NEXT_STEP autoreset written out (conftest.next_step_rows)."""
    env = skillseq.TaskEnv(overrides=SHORT, normalize_actions=True)
    (obs, info), rows = next_step_rows(env, seed, actions)
    return [(obs, 0.0, False, False, info["result_hash"])] + rows


def _vector_rows(venv, actions):
    obs, infos = venv.reset(seed=SEED)
    n = len(actions[0])
    rows = [[(obs[i], 0.0, False, False, infos["result_hash"][i])] for i in range(n)]
    for step in actions:
        batched = (np.array([a[0] for a in step]), np.array([a[1] for a in step]))
        obs, rewards, terminated, truncated, infos = venv.step(batched)
        assert infos["_result_hash"].all()
        for i in range(n):
            rows[i].append((obs[i], rewards[i], terminated[i], truncated[i], infos["result_hash"][i]))
    venv.close()
    return rows


def _same(a, b):
    assert len(a) == len(b)
    for (o1, r1, te1, tr1, h1), (o2, r2, te2, tr2, h2) in zip(a, b):
        assert np.array_equal(o1, o2) and r1 == r2 and bool(te1) == bool(te2) and bool(tr1) == bool(tr2)
        assert h1 == h2 and isinstance(h1, str) and len(h1) == 16


def test_gymnasium_vector_envs_equal_skillseq_vector_env_and_lone_envs():
    steps = 8
    actions = _actions(steps, 2)
    alone = [_alone(SEED + i, [s[i] for s in actions]) for i in range(2)]
    assert sum(bool(r[2] or r[3]) for r in alone[0]) >= 2  # the run passes episode ends
    make = functools.partial(gymnasium.make, "skillseq:" + ENV_ID, overrides=SHORT, normalize_actions=True,
                             max_episode_steps=3)
    sync = _vector_rows(gymnasium.vector.SyncVectorEnv([make, make]), actions)
    # spawn: each worker a fresh process (ODE and OMPL keep process-global state);
    # the "skillseq:" prefix makes the worker import skillseq, which registers the id.
    async_ = _vector_rows(gymnasium.vector.AsyncVectorEnv([make, make], context="spawn"), actions)
    ours = _vector_rows(skillseq.VectorEnv(2, overrides=SHORT, normalize_actions=True), actions)
    for i in range(2):
        _same(sync[i], alone[i])
        _same(async_[i], alone[i])
        _same(ours[i], alone[i])


def test_flat_box_action_splits_back_and_plays_the_same_episode():
    env = wrappers.FlatBoxAction(skillseq.TaskEnv(normalize_actions=True))
    assert env.action_space == gymnasium.spaces.Box(-1.0, 1.0, (4 + 4 * 2,), np.float32)
    flat = np.array([0.1, 0.9, 0.9, -1, 0, 0, 0.5, -0.5, 0, 0, 0, 0], dtype=np.float32)
    skill, params = env.split(flat)  # the first of the highest scores: grasp, its own slot
    assert skill == 1 and np.array_equal(params, np.float32([0.5, -0.5]))
    assert env.action_space.contains(env.join((2, 0.25, -0.75)))
    assert env.split(env.join((2, 0.25, -0.75)))[0] == 2
    np.testing.assert_allclose(env.split(env.join((2, 0.25, -0.75)))[1], [0.25, -0.75])
    with pytest.raises(ValueError, match="shape"):
        env.split(np.zeros(3))
    shared = wrappers.FlatBoxAction(skillseq.TaskEnv(normalize_actions=True), per_skill_params=False)
    assert shared.action_space.shape == (6,) and shared.split(np.float32([0, 0, 1, 0, 0.5, 0.5]))[0] == 2
    # The expert through join/split plays the episode the bare env plays (equal hashes,
    # up to the float32 rounding of the parameters, which the bare env also gets).
    bare = skillseq.TaskEnv(normalize_actions=True)
    env.reset(seed=3)
    bare.reset(seed=3)
    done = False
    while not done:
        a = env.unwrapped.expert_action()
        _, _, terminated, truncated, info = env.step(env.join(a))
        _, _, _, _, bare_info = bare.step((a[0], np.float32(a[1]), np.float32(a[2])))
        assert info["result_hash"] == bare_info["result_hash"]
        done = terminated or truncated
    assert info["stage"] == 4
    with pytest.raises(TypeError, match="Tuple"):
        wrappers.FlatBoxAction(wrappers.FlatBoxAction(skillseq.TaskEnv()))


def test_float32_observation():
    env = wrappers.Float32Observation(skillseq.TaskEnv())
    assert env.observation_space.dtype == np.float32
    obs, _ = env.reset(seed=1)
    assert obs.dtype == np.float32 and obs in env.observation_space
    # check_env on a wrapper says only that it is one (and, without a spec, the render note).
    _, found = _warnings_of(check_env, wrappers.Float32Observation(skillseq.TaskEnv(normalize_actions=True)))
    assert len(found) == 2 and "different from the unwrapped version" in found[0] and NO_SPEC in found[1], found

    class NoBox(gymnasium.Env):
        observation_space = gymnasium.spaces.Discrete(2)
        action_space = gymnasium.spaces.Discrete(2)

    with pytest.raises(TypeError, match="Box observation"):
        wrappers.Float32Observation(NoBox())


def test_the_package_works_without_gymnasium():
    blocker = os.path.join(os.path.dirname(os.path.abspath(__file__)), "no_gymnasium")
    package_dir = os.path.dirname(os.path.dirname(os.path.abspath(skillseq.__file__)))
    code = """
import skillseq, skillseq._spaces as s
assert s.gymnasium is None and skillseq.register_envs() == []
env = skillseq.TaskEnv(normalize_actions=True)
assert type(env.action_space) is s.Tuple and env.action_space[1].low.tolist() == [-1.0, -1.0]
obs, info = env.reset(seed=1)
obs, reward, terminated, truncated, info = env.step(env.expert_action())
assert info["stage"] == 1 and len(info["result_hash"]) == 16
try:
    import skillseq.wrappers
except ImportError as e:
    assert "needs gymnasium" in str(e)
else:
    raise AssertionError("skillseq.wrappers imported without gymnasium")
print("ok")
"""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([blocker, package_dir]))
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
