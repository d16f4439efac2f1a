"""skillseq.TaskEnv: Gymnasium's env-checker rules (gymnasium-api.md), parity with
the C++ TaskEnvironment, overrides, state, recording and World."""

import json
import math
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import skillseq
from conftest import CLI, Replay


def _np_state(env):
    return env.np_random.bit_generator.state


# -- Env-checker rules --------------------------------------------------------------

def test_reset_returns_obs_in_space_and_a_dict(env):
    out = env.reset(seed=123)
    assert isinstance(out, tuple) and len(out) == 2
    obs, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == (6,)
    assert env.observation_space.contains(obs)
    assert isinstance(info, dict) and info["scene_seed"] == 123 and info["stage"] == 0


def test_seeded_resets_repeat_and_other_seeds_differ(env):
    # check_env's sequence: reset(seed=123), reset(), reset(seed=123), reset(), reset(seed=456).
    obs1, _ = env.reset(seed=123)
    s1 = _np_state(env)
    obs2, info2 = env.reset()
    obs3, _ = env.reset(seed=123)
    s3 = _np_state(env)
    obs4, info4 = env.reset()
    obs5, _ = env.reset(seed=456)
    s5 = _np_state(env)
    for obs in (obs1, obs2, obs3, obs4, obs5):
        assert env.observation_space.contains(obs)
    assert np.array_equal(obs1, obs3) and np.array_equal(obs2, obs4)
    assert info2["scene_seed"] == info4["scene_seed"] != 123
    assert s1 == s3 and s1 != s5
    assert not np.allclose(obs1, obs5)  # another seed, another scene
    assert not np.allclose(obs1, obs2)


def test_step_returns_five_typed_values_and_repeats_from_the_same_seed(env):
    env.action_space.seed(123)
    action = env.action_space.sample()
    results = []
    for _ in range(2):
        env.reset(seed=123)
        results.append(env.step(action))
    (obs, reward, terminated, truncated, info), again = results
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == (6,)
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and math.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool) and not truncated
    assert isinstance(info, dict)
    for key in ("stage", "new_stage", "invalid", "collision", "end_reason", "status", "reason", "sim_steps"):
        assert key in info
    # Step determinism: equal obs, reward, flags and info (no clocks in info).
    assert np.array_equal(obs, again[0]) and reward == again[1] and terminated == again[2]
    assert info == again[4]
    assert set(env.last_timing) == {"ik_ms", "plan_ms", "physics_ms", "skill_ms", "step_ms"}


def test_metadata_render_and_close(env):
    assert env.render_mode is None and env.render() is None
    assert "render_modes" in env.metadata
    env.close()
    env.close()  # a second close is safe


# -- Parity with C++ ----------------------------------------------------------------

def _python_episode(env, seed, actions):
    obs, info = env.reset(seed=seed)
    rows = [{"observation": obs.tolist(), "result_hash": info["result_hash"]}]
    for a in actions:
        if a == "oracle":
            a = env.expert_action()
        obs, reward, terminated, truncated, info = env.step(a)
        rows.append({"observation": obs.tolist(), "reward": reward, "stage": info["stage"],
                     "new_stage": info["new_stage"], "result_hash": info["result_hash"],
                     "state_hash": env.state_hash, "done": terminated or truncated})
        if terminated or truncated:
            break
    return rows


def _cpp_episode(replay, seed, actions):
    r = replay.reset(seed)
    rows = [{"observation": r["observation"], "result_hash": r["result_hash"]}]
    for a in actions:
        s = replay.oracle() if a == "oracle" else replay.step(*skillseq.parse_action(a))
        rows.append({k: s[k] for k in ("observation", "reward", "stage", "new_stage", "result_hash",
                                        "state_hash", "done")})
        if s["done"]:
            break
    return rows


def test_oracle_and_random_episodes_match_cpp(env, replay):
    rng = np.random.default_rng(7)
    random_actions = [env.sample_action(rng) for _ in range(3)]
    for seed, actions in ((1, ["oracle"] * 10), (2, random_actions)):
        py, cpp = _python_episode(env, seed, actions), _cpp_episode(replay, seed, actions)
        assert py == cpp  # observations, rewards, stages and hashes, bit for bit
    assert py[-1]["stage"] == cpp[-1]["stage"]


def test_oracle_solves_a_scene_and_a_second_env_repeats_it(env):
    first = _python_episode(env, 1, ["oracle"] * 10)
    assert first[-1]["stage"] == 4 and sum(r.get("reward", 0) for r in first) == 310
    other = skillseq.TaskEnv()  # a second env in the same process, same results
    assert _python_episode(other, 1, ["oracle"] * 10) == first


# -- Overrides, planners ------------------------------------------------------------

def test_task_paths_resolve_from_the_project_root(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # data/task.yaml is not here: found from the project root
    assert skillseq.TaskEnv(task="data/task.yaml").task == os.path.normpath(skillseq.default_task_path())
    assert skillseq.TaskEnv().task == skillseq.default_task_path()


def test_planners_lists_the_registry():
    assert skillseq.__version__.count(".") == 2 and "improved" in skillseq.methods()
    names = skillseq.planners()
    assert "RRTConnect" in names and "PRM" in names and names == sorted(names)


def test_overrides_swap_the_planner_and_the_step_limit():
    env = skillseq.TaskEnv(overrides={"planner.planner": "PRM", "env.max_steps": 1})
    assert env.planner == "PRM" and env.max_steps == 1
    env.reset(seed=3)
    _, _, terminated, truncated, info = env.step(env.expert_action())  # Pull, planned by PRM
    assert info["status"] == "completed" and info["stage"] == 1
    assert truncated and not terminated and info["end_reason"] == "step_limit"
    with pytest.raises(skillseq.Error, match="finished episode"):
        env.step(env.expert_action())


def test_overrides_equal_to_the_file_change_nothing(env):
    # The merged YAML is re-read: every number must come back bit for bit.
    same = skillseq.TaskEnv(overrides={"planner.planner": "RRTConnect", "env.max_steps": 10})
    hashes = []
    for e in (env, same):
        e.reset(seed=6)
        e.step(e.expert_action())
        hashes.append(e.result_hash)
    assert hashes[0] == hashes[1]


# -- State, recording, World --------------------------------------------------------

def test_state_has_block_drawer_arm_and_hashes(env):
    obs, _ = env.reset(seed=5)
    s = env.state()
    assert np.array_equal(s["block"]["position"], obs[:3]) and np.array_equal(s["drawer"]["handle"], obs[3:])
    assert s["arm"]["q"].shape == (7,) and s["arm"]["q"].dtype == np.float64
    assert s["block"]["quaternion"].shape == (4,) and s["drawer"]["opening"] == pytest.approx(0.0, abs=1e-3)
    assert s["state_hash"] == env.state_hash and s["result_hash"] == env.result_hash
    assert s["stage"] == 0 and s["steps"] == 0 and not s["done"] and s["seed"] == 5
    assert set(s["stages"]) >= {"drawer_open", "block_grasped", "block_in_drawer", "task_done"}


def test_record_writes_an_episode_file_the_viewer_opens(tmp_path):
    env = skillseq.TaskEnv(overrides={"env.max_steps": 1})
    env.reset(seed=1)
    path = env.record(tmp_path / "episode.json")
    assert env._core.recording
    env.step(env.expert_action())  # the episode ends: the file is written
    assert not env._core.recording
    episode = json.loads(open(path).read())
    assert episode["format"] == "skillseq-episode" and len(episode["skills"]) == 1
    assert episode["skills"][0]["name"] == "pull:drawer" and episode["meta"]["seed"] == 1
    with pytest.raises(skillseq.Error, match="after reset"):
        env.record(tmp_path / "late.json")  # not at an episode's beginning
    if CLI is None:
        pytest.skip("the skillseq CLI is not built")
    page = tmp_path / "episode.html"
    r = subprocess.run([CLI, "viewer", path, "--out", str(page)], capture_output=True, text=True)
    if r.returncode != 0 and "bundle not found" in r.stderr:
        pytest.skip("the viewer bundle is not built")
    assert r.returncode == 0, r.stderr
    assert page.stat().st_size > 0


def test_world_steps_deterministically_and_follows_targets():
    w = skillseq.World()
    w.reset(4)
    h0 = w.state_hash
    target = w.home.copy()
    target[0] += 0.2
    w.set_arm_target(target)
    w.step(150)
    q = w.state()["arm"]["q"]
    assert abs(q[0] - target[0]) < 0.05 and w.state()["step"] == 150
    h1 = w.state_hash
    w.reset(4)
    assert w.state_hash == h0
    w.set_arm_target(target)
    w.step(150)
    assert w.state_hash == h1
    w.reset(9)
    assert w.state_hash != h0
    assert "block" in w.part_names()


def test_the_gil_is_released_while_a_skill_runs(env):
    # A Python thread keeps running in the middle of a step only if the C++
    # skill runs without the GIL. A whole expert episode (a skill is a few
    # milliseconds since the free-motion physics): some step must see the
    # thread run inside its middle half, which a step holding the GIL rules out.
    env.reset(seed=1)
    stamps, stop = [], threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.0002)

    thread = threading.Thread(target=spin)
    thread.start()
    time.sleep(0.01)
    spans = []
    done = False
    while not done:
        t0 = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(env.expert_action())
        spans.append((t0, time.perf_counter()))
        done = terminated or truncated
    stop.set()
    thread.join()
    assert len(spans) >= 4
    assert max(t1 - t0 for t0, t1 in spans) > 0.001  # the slowest skill, over a millisecond
    inside = [any(t0 + (t1 - t0) / 4 < t < t1 - (t1 - t0) / 4 for t in stamps) for t0, t1 in spans]
    assert any(inside)
