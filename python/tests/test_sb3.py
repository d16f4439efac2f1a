"""stable-baselines3's PPO (the pinned release, on Debian's torch) trains on
TaskEnv through skillseq.wrappers (SB3 takes no Tuple actions), seeded: the
same seed gives the same weights, another seed others."""

import warnings

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.env_checker import check_env
from stable_baselines3.common.logger import Logger

import skillseq
import skillseq.wrappers as wrappers

STEPS = 256


def _env():
    return wrappers.Float32Observation(wrappers.FlatBoxAction(skillseq.TaskEnv(normalize_actions=True)))


def test_sb3_checker_takes_the_wrapped_env_without_warnings():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(_env(), warn=True)
    assert [str(w.message) for w in caught] == []


def _train(seed):
    torch.set_num_threads(1)  # the same sums in the same order every run
    model = PPO("MlpPolicy", _env(), n_steps=64, batch_size=32, n_epochs=2, seed=seed, device="cpu")
    model.set_logger(Logger(folder=None, output_formats=[]))  # SB3's default leaves a /tmp/SB3-DATE folder per run
    before = [p.detach().clone() for p in model.policy.parameters()]
    model.learn(total_timesteps=STEPS)
    return model, before, [p.detach().clone() for p in model.policy.parameters()]


def test_sb3_ppo_trains_seeded_through_the_wrappers():
    model, before, after = _train(1)
    assert model.num_timesteps == STEPS and len(model.ep_info_buffer) >= STEPS // 10  # episodes of <= 10 skills
    assert any(not torch.equal(a, b) for a, b in zip(before, after))  # four updates moved the weights
    _, _, again = _train(1)
    assert all(torch.equal(a, b) for a, b in zip(after, again))
    _, _, other = _train(2)
    assert any(not torch.equal(a, b) for a, b in zip(after, other))
    # The trained policy acts on the task: a greedy episode of valid skills.
    env = _env()
    obs, _ = env.reset(seed=1000000000)
    for _ in range(10):
        action, _ = model.predict(obs, deterministic=True)
        assert env.action_space.contains(np.clip(action, -1, 1))
        obs, reward, terminated, truncated, info = env.step(action)
        assert info["skill"] in env.unwrapped.skill_names  # the task's instances ("grasp:block")
        if terminated or truncated:
            break
    assert truncated or terminated
