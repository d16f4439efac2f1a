"""skillseq.VectorEnv: n worker processes give the results of n envs stepped
one after another, with Gymnasium's NEXT_STEP autoreset."""

import numpy as np
import pytest

import skillseq
from conftest import next_step_rows

SEEDS = [11, 12]


def _actions(env, steps):
    rng = np.random.default_rng(3)
    return [[env.sample_action(rng) for _ in SEEDS] for _ in range(steps)]


def test_vector_env_equals_sequential_envs():
    env = skillseq.TaskEnv()
    actions = _actions(env, 2)
    expected = []
    for i, seed in enumerate(SEEDS):  # each sub-env alone, one after another
        obs, _ = env.reset(seed=seed)
        rows = [obs]
        for step in actions:
            obs, reward, terminated, truncated, info = env.step(step[i])
            rows.append((obs, reward, terminated, truncated, info["result_hash"]))
        expected.append(rows)
    with skillseq.VectorEnv(2, seeds=SEEDS) as venv:
        assert venv.num_envs == 2 and venv.observation_space.shape == (2, 6)
        obs, infos = venv.reset()
        assert obs.shape == (2, 6) and obs.dtype == np.float64
        assert list(infos["scene_seed"]) == SEEDS and infos["_scene_seed"].all()
        for i in range(2):
            assert np.array_equal(obs[i], expected[i][0])
        for t, step in enumerate(actions):
            obs, rewards, terminated, truncated, infos = venv.step(step)
            assert rewards.shape == terminated.shape == truncated.shape == (2,)
            for i in range(2):
                e_obs, e_reward, e_term, e_trunc, e_hash = expected[i][t + 1]
                assert np.array_equal(obs[i], e_obs) and rewards[i] == e_reward
                assert terminated[i] == e_term and truncated[i] == e_trunc
                assert infos["result_hash"][i] == e_hash


def test_next_step_autoreset_and_worker_errors():
    with skillseq.VectorEnv(2, overrides={"env.max_steps": 1}) as venv:
        obs0, _ = venv.reset(seed=20)  # seeds 20, 21
        experts = venv.expert_actions()
        _, _, terminated, truncated, _ = venv.step(experts)
        assert (terminated | truncated).all()
        obs, rewards, terminated, truncated, infos = venv.step(experts)  # actions ignored: resets
        assert (rewards == 0).all() and not terminated.any() and not truncated.any()
        assert "scene_seed" in infos and not np.array_equal(obs, obs0)
        assert venv.action_space.contains(batched := venv.action_space.sample())
        _, rewards, terminated, truncated, _ = venv.step(batched)  # Gymnasium's batched form
        assert rewards.shape == (2,) and (terminated | truncated).all()
        venv.step(experts)  # autoresets both again
        with pytest.raises(ValueError, match="unknown skill 'lift'"):
            venv.step([("lift", 0.6, -0.5), experts[1]])
    with pytest.raises(skillseq.ConfigError, match="max_steps"):
        skillseq.VectorEnv(1, overrides={"env.max_steps": 0})


def test_a_dead_worker_is_reported_not_hung():
    venv = skillseq.VectorEnv(1)
    venv._procs[0].kill()
    venv._procs[0].join()
    with pytest.raises(RuntimeError, match="worker 0 died"):
        venv.reset(seed=1)
    venv.close()
    venv.close()  # safe twice


def _stream_alone(env, seed, n, overrides_rng_seed):
    """What env i of the async loop below runs, alone: n iterations of a random
    action from its own Generator; an ended episode resets at the next one."""
    rng = np.random.default_rng(overrides_rng_seed)
    return next_step_rows(env, seed, [env.sample_action(rng) for _ in range(n)], reset_key="scene_seed")[1]


def test_send_recv_equals_sequential_envs_whatever_order_they_finish_in():
    overrides = {"env.max_steps": 2}  # short episodes: autoresets inside the streams
    lengths = [7, 4]  # env 1 stops early, env 0 runs on alone
    env = skillseq.TaskEnv(overrides=overrides)
    expected = [_stream_alone(env, seed, n, 100 + i) for i, (seed, n) in enumerate(zip(SEEDS, lengths))]
    got = [[], []]
    with skillseq.VectorEnv(2, seeds=SEEDS, overrides=overrides) as venv:
        venv.reset()
        rngs = [np.random.default_rng(100 + i) for i in range(2)]
        venv.send([env.sample_action(r) for r in rngs])
        probe = env.expert_action()  # not from the streams' generators
        with pytest.raises(RuntimeError, match="already have a step in flight"):
            venv.send([probe], env_ids=[0])
        with pytest.raises(RuntimeError, match="in flight; recv"):
            venv.step([probe, probe])
        while venv._in_flight.any():
            obs, rewards, terminated, truncated, infos, ids = venv.recv()
            assert len(ids) >= 1 and obs.shape == (len(ids), 6) and list(ids) == sorted(ids)
            for j, i in enumerate(ids):
                was_reset = "_scene_seed" in infos and infos["_scene_seed"][j]
                tag = infos["scene_seed"][j] if was_reset else infos["result_hash"][j]
                got[i].append((obs[j], rewards[j], terminated[j], truncated[j], tag))
                if len(got[i]) < lengths[i]:
                    venv.send([env.sample_action(rngs[i])], env_ids=[i])
        with pytest.raises(RuntimeError, match="no env has a step in flight"):
            venv.recv()
        assert [len(g) for g in got] == lengths
        for i in range(2):
            assert any(row[2] or row[3] for row in expected[i]), "the stream should cross an episode end"
            for (e_obs, e_rew, e_term, e_trunc, e_tag), (g_obs, g_rew, g_term, g_trunc, g_tag) in zip(expected[i], got[i]):
                assert np.array_equal(e_obs, g_obs) and e_rew == g_rew
                assert e_term == g_term and e_trunc == g_trunc and e_tag == g_tag
        # Lockstep stepping works again once nothing is in flight.
        _, rewards, _, _, _ = venv.step(venv.expert_actions())
        assert rewards.shape == (2,)
        with pytest.raises(ValueError, match="out of range"):
            venv.send([env.expert_action()], env_ids=[2])
